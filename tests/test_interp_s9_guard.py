"""Session 9: the direction check (``directions.contradicted``), a second guard after the edits,
independent of the reading: from the request's own words, the direction it asks for in each aspect
(time, tilt, contact, height, stiffness, amount poured); where the edits went only the other way
(or both ways where the words said one way and named no step), the reading becomes a question
whose alternatives are the direction said and the reading as it was.

Every sentence here is our own. Expectations come from the start plans (``interp_cases``: VISION
2, 2.2, 1.6, 1.6, 1.8 s, steps 3 and 5 below, stiffness medium; POUR tilting 0, -45, -90, 0) and
from what each sentence plainly asks, never from the interpreter.

Probe set (``PROBES``: 42 requests written before any change, about a quarter each in four voices:
(a) a non-native speaker, (b) a researcher typing fast, (c) a chatty non-expert, (d) a voice
transcript; 10 of them set aside, run before and after, never studied). Scored by :func:`judge`
(right / asked / refused / silently wrong; asked and refused count only where an edit was wanted):

- studied 32, before: a 5/3/0/1, b 3/1/0/3, c 5/1/0/2, d 5/2/0/1: 18 right, 7 asked, 0 refused,
  7 silently wrong;
- studied 32, after:  a 5/4/0/0, b 3/1/0/3, c 5/2/0/1, d 5/3/0/0: 18 right, 10 asked, 0 refused,
  4 silently wrong. The guard turned 3 of the 7 silent errors into questions and no right reading
  into one; the 4 left are not errors of direction (a step or scope read wrongly: "s5 too slow ->
  faster" sped up every step, "s3 should hover, not touch" lifted steps 3 and 5, "s2 tilt more pls"
  added a deeper step, "the sponge shouldn't be so stiff, it kind of bangs the tray" also lifted
  steps 3 and 5), which a check of directions cannot see;
- set aside 10, before: 5 right, 3 asked, 0 refused, 2 silently wrong; after: the same.
"""

from __future__ import annotations

import pytest

from interp_cases import BACKEND, CAT, POUR, VISION, applied, asked, durations, interpret, labels, trajectory
from replan.bt import BehaviorTree, SemanticLabel
from replan.refine.interpreter.directions import Aspect, contradicted
from replan.refine.interpreter.text import normalize

# ----------------------------------------------------------------------------------- unit: the check itself

_A, _T, _B = (SemanticLabel("center", v, "turning", 0) for v in ("above", "touching", "below"))
_PLAN = [(_A, 2.0), (_A, 2.0), (_B, 2.0), (_A, 2.0)]
_SAME = [0, 0, 0, 0]


def _timed(factors: list[float]) -> list[tuple[SemanticLabel, float]]:
    return [(lab, d * f) for (lab, d), f in zip(_PLAN, factors, strict=True)]


def _check(text: str, after: list[tuple[SemanticLabel, float]], stiffness: tuple[str, str] = ("medium", "medium"),
           before: list[tuple[SemanticLabel, float]] = _PLAN) -> set[tuple[Aspect, int]]:
    """(aspect, direction asked) of every contradiction the check finds."""
    return {(c.aspect, c.asked) for c in contradicted(normalize(text), before, after, [1, 2, 3, 4], stiffness)}


@pytest.mark.parametrize(("text", "factors", "found"), [
    ("make step 3 slower and step 4 faster", [1, 1, 0.5, 0.5], {(Aspect.TIME, 1)}),  # step 3 went the other way
    ("step 1 faster, step 2 slower", [0.5, 0.5, 1, 1], {(Aspect.TIME, 1)}),
    ("it's not that I want step 2 faster, I'd like it slower", [1, 0.5, 1, 1], {(Aspect.TIME, 1)}),
    ("step 4 is way too slow", [1, 1, 1, 1.5], {(Aspect.TIME, -1)}),  # a complaint: it wants faster
    ("the second step goes really slowly", [1, 1.5, 1, 1], {(Aspect.TIME, -1)}),
    ("not so quick on step 1 please", [0.5, 1, 1, 1], {(Aspect.TIME, 1)}),
    ("make step 2 faster no wait slower", [1, 0.5, 1, 1], {(Aspect.TIME, 1)}),  # the repair is the wish
    ("make everything slower", [1.5, 1.5, 0.5, 1.5], {(Aspect.TIME, 1)}),  # both ways where one was said
])
def test_a_duration_against_the_words_is_found(text: str, factors: list[float], found: set[tuple[Aspect, int]]) -> None:
    assert _check(text, _timed(factors)) == found


@pytest.mark.parametrize(("text", "factors"), [
    ("make step 3 slower and step 4 faster", [1, 1, 1.5, 0.5]),
    ("step 4 is way too slow", [1, 1, 1, 0.5]),
    ("make step 2 faster no wait slower", [1, 1.5, 1, 1]),
    ("step 2 as fast as step 1", [1, 0.5, 1, 1]),  # an equative: no direction said
    ("step 3 is fast enough, slow down step 4", [1, 1, 1, 1.5]),
    ("make step 2 faster than step 4", [1, 1.5, 1, 1]),  # than another step: unclear, nothing said
    ("speed up the slow part and slow the quick one", [0.5, 1.5, 1, 1]),  # two ways, no step named
    ("give step 2 more time and take some off step 3", [1, 1.5, 0.5, 1]),  # a second way in other words
])
def test_a_duration_with_the_words_or_unclear_words_passes(text: str, factors: list[float]) -> None:
    assert _check(text, _timed(factors)) == set()


@pytest.mark.parametrize(("text", "after", "found"), [
    ("step 3 should stay above the tray, not touch it", [(_A, 2), (_A, 2), (_T, 2), (_A, 2)], {(Aspect.CONTACT, -1)}),
    ("lift step 3 off the tray", [(_A, 2), (_A, 2), (_T, 2), (_A, 2)], {(Aspect.CONTACT, -1)}),
    ("hover over the tray on step 2", [(_A, 2), (_T, 2), (_B, 2), (_A, 2)], {(Aspect.CONTACT, -1)}),
    ("step 1 must touch the tray", [(_A, 2), (_A, 2), (_A, 2), (_A, 2)], {(Aspect.CONTACT, 1)}),
    ("bring step 2 down, lower it", [(_A, 2), (_A, 2), (_A, 2), (_A, 2)], {(Aspect.HEIGHT, 1)}),
])
def test_a_contact_against_the_words_is_found(text: str, after: list[tuple[SemanticLabel, float]],
                                             found: set[tuple[Aspect, int]]) -> None:
    assert _check(text, after) == found


@pytest.mark.parametrize(("text", "after"), [
    ("raise step 3 so that it just touches", [(_A, 2), (_A, 2), (_T, 2), (_A, 2)]),  # up, into contact
    ("step 3 should rest on the tray rather than below it", [(_A, 2), (_A, 2), (_T, 2), (_A, 2)]),
    ("do not touch step 1, but step 2 should be on the tray", [(_A, 2), (_T, 2), (_B, 2), (_A, 2)]),
    ("it just waves above the tray, make it clean", [(_T, 2), (_T, 2), (_B, 2), (_T, 2)]),  # a description
    ("wipe the tray but do not press hard", [(_T, 2), (_T, 2), (_B, 2), (_T, 2)]),  # pressing hard: a force
    ("no contact with the tray at step 3", [(_A, 2), (_A, 2), (_A, 2), (_A, 2)]),
    ("do not ever raise the sponge off the tray", [(_T, 2), (_T, 2), (_T, 2), (_T, 2)]),  # one negated wish
    ("lower everything after step 1 onto the tray", [(_A, 2), (_T, 2), (_T, 2), (_T, 2)]),  # the end state
    ("step 3 sits under the tray, lift it so it is just touching", [(_A, 2), (_A, 2), (_T, 2), (_A, 2)]),
    ("the sponge does not even touch the tray at step 2", [(_A, 2), (_T, 2), (_B, 2), (_A, 2)]),  # a complaint
    ("the step after the lower right corner should touch", [(_A, 2), (_A, 2), (_T, 2), (_A, 2)]),  # a place
])
def test_a_contact_with_the_words_or_unclear_words_passes(text: str, after: list[tuple[SemanticLabel, float]]) -> None:
    assert _check(text, after) == set()


@pytest.mark.parametrize(("text", "stiffness", "found"), [
    ("it is not supposed to be that stiff", ("medium", "high"), {(Aspect.STIFFNESS, -1)}),
    ("the sponge is far too soft", ("medium", "low"), {(Aspect.STIFFNESS, 1)}),
    ("a bit firmer please", ("medium", "low"), {(Aspect.STIFFNESS, 1)}),
    ("it should not be so floppy", ("medium", "low"), {(Aspect.STIFFNESS, 1)}),
    ("make it softer", ("medium", "low"), set()),
    ("reduce the stiffness", ("medium", "low"), set()),  # a noun says no direction
    ("it is not stiff enough", ("medium", "high"), set()),
    ("could it be less gentle", ("medium", "high"), set()),  # less + a direction: the other way
    ("wipe a bit less gently", ("medium", "low"), {(Aspect.STIFFNESS, 1)}),
    ("it should be less loose", ("medium", "low"), {(Aspect.STIFFNESS, 1)}),
])
def test_stiffness_against_the_words(text: str, stiffness: tuple[str, str], found: set[tuple[Aspect, int]]) -> None:
    assert _check(text, _PLAN, stiffness) == found


_POUR = [(SemanticLabel("left rim", "above", "tilting", a), 2.0) for a in (0, -45, -90, 0)]


@pytest.mark.parametrize(("text", "deepest", "found"), [
    ("pour until it is nearly overflowing", -75, {(Aspect.AMOUNT, 1)}),
    ("it pours way too much", -100, {(Aspect.AMOUNT, -1)}),
    ("pour more no I mean pour less", -100, {(Aspect.AMOUNT, -1)}),
    ("step 3 tilts too far", -100, {(Aspect.TILT, -1)}),  # a complaint of the tilt, not of the amount
    ("tilt step 3 less", -100, {(Aspect.TILT, -1)}),
    ("pour less", -75, set()),
    ("watch out, the glass will overflow", -75, set()),  # a warning, no wish for more
    ("tip it further so more water comes out", -100, set()),  # "so more": no degree
    ("tilt it further", -100, set()),
])
def test_tilt_and_amount_against_the_words(text: str, deepest: int, found: set[tuple[Aspect, int]]) -> None:
    after = [*_POUR[:2], (SemanticLabel("left rim", "above", "tilting", deepest), 2.0), _POUR[3]]
    got = {(c.aspect, c.asked) for c in contradicted(normalize(text), _POUR, after, [1, 2, 3, 4],
                                                     ("medium", "medium"), pouring=True)}
    assert got == found


# ----------------------------------------------------------------------------- end to end: ask, then apply


def _longer(start: BehaviorTree, out: BehaviorTree) -> set[int]:
    return {k for k, (a, b) in enumerate(zip(durations(start), durations(out), strict=True), start=1) if b > a}


@pytest.mark.parametrize(("plan", "text", "alternative_does"), [
    (VISION, "step 3 stay above tray, not touch", "above:3"),
    (VISION, "make step three lift off the tray not press", "above:3"),
    (VISION, "lift step 5 up so it only touches the tray", "touch:5"),
    (VISION, "it's not that I want it faster, I'd actually like the fourth step slower", "slower:4"),
])
def test_a_reading_against_the_direction_asks_with_the_direction_as_alternative(plan: str, text: str,
                                                                                alternative_does: str) -> None:
    """Before, the first four were applied the wrong way round (step 3 made to touch, step 5 lifted above
    the tray, step 4 sped up)."""
    r = asked(plan, text)
    assert r.question is not None and len(r.question.alternatives) == 2
    start = labels(interpret(plan, "")[0])
    what, step = alternative_does.split(":")
    start_plan, out = applied(plan, r.question.alternatives[0])
    k = int(step)
    if what in ("above", "touch"):
        want = "above" if what == "above" else "touching"
        assert labels(out)[k - 1].vertical == want and start[k - 1].vertical != want
    elif what == "slower":
        assert _longer(start_plan, out) == {k}
    else:
        assert durations(out)[k - 1] < durations(start_plan)[k - 1]


def test_a_learner_complaint_the_reader_now_reads_is_applied() -> None:
    """"too much slow ... more quick" was read the wrong way round and caught by this check; since the
    speech reader's learner comparatives (session 9, merged) it is read as said: step 2 faster."""
    start, out = applied(VISION, "step 2 is too much slow, make it go more quick")
    assert durations(out)[1] < durations(start)[1] and durations(out)[2:] == durations(start)[2:]


@pytest.mark.parametrize(("plan", "text", "step", "vertical"), [
    (VISION, "step 3 should hover above the tray instead of pressing into it", 3, "above"),
    (VISION, "don't touch step 1, step 4 has to be on the tray", 4, "touching"),
    (VISION, "step 4 just hovers over the tray, it should touch", 4, "touching"),
    (VISION, "raise step 5 so that it touches the tray", 5, "touching"),  # up, into contact
])
def test_near_sentences_with_the_direction_still_apply(plan: str, text: str, step: int, vertical: str) -> None:
    _, out = applied(plan, text)
    assert labels(out)[step - 1].vertical == vertical


@pytest.mark.parametrize(("plan", "text"), [(VISION, "could it be less gentle"), (POUR, "pour less gently"),
                                            (VISION, "a little less gentle with the tray please")])
def test_less_before_a_direction_word_is_the_other_way(plan: str, text: str) -> None:
    """Before "less" was read as a degree, the check asked about these right readings (stiffer)."""
    _, out = applied(plan, text)
    assert trajectory(out).stiffness == "high"


@pytest.mark.parametrize(("plan", "text", "slower"), [
    (VISION, "step 2 is a bit too quick, and step 5 could be faster", {2}),
    (VISION, "make 4 slower, not faster", {4}),
    (POUR, "no wait, slow down step 3", {3}),
])
def test_near_duration_sentences_still_apply(plan: str, text: str, slower: set[int]) -> None:
    start, out = applied(plan, text)
    assert _longer(start, out) == slower


# ------------------------------------------------------------------------------------------- the probe set

PROBES = [
    # (a) non-native
    ("a", VISION, "make more slow the step three please", "slower:3", False),
    ("a", VISION, "step 2 is too much slow, make it go more quick", "faster:2", False),
    ("a", POUR, "please to pour little bit less, the glass become too full", "less", False),
    ("a", POUR, "the jug must not tilt so much on step three", "tilt-:3", False),
    ("a", VISION, "sponge press too hard on tray, please more soft", "soft", False),
    ("a", VISION, "step four not touching, it must touch on tray", "touch:4", False),
    ("a", POUR, "not so fast the step 2, more slow please", "slower:2", True),
    ("a", VISION, "step 3 stay above tray, not touch", "above:3", False),
    ("a", POUR, "tilt is not enough in step two, more tilt please", "tilt+:2", False),
    ("a", VISION, "I want step one less quick than now", "slower:1", True),
    ("a", VISION, "step 2 more slow and step 5 more fast", "slower:2 faster:5", False),
    # (b) researcher
    ("b", VISION, "s3 slwr, s4 fstr", "slower:3 faster:4", False),
    ("b", POUR, "s2 tilt more pls", "tilt+:2", False),
    ("b", VISION, "stiffness down pls, too rigid", "soft", False),
    ("b", POUR, "pour less. way too much rn", "less", False),
    ("b", VISION, "s5 too slow -> faster", "faster:5", False),
    ("b", POUR, "s3 less steep", "tilt-:3", True),
    ("b", VISION, "s3 should hover, not touch", "above:3", False),
    ("b", VISION, "all steps slower, not faster", "slower:all", False),
    ("b", POUR, "s2: more time, not less", "slower:2", True),
    ("b", VISION, "firmer pls, not softer", "stiff", True),
    ("b", POUR, "slow s1, speed s4", "slower:1 faster:4", True),
    # (c) chatty
    ("c", VISION, "to be honest the last move feels really hurried, I'd love it to take its time", "slower:5", False),
    ("c", POUR, "my worry is it sort of overdoes the tilt on the third one, could it tip less there?", "tilt-:3",
     False),
    ("c", VISION, "I keep thinking the sponge is a bit too floppy with the tray, could it be firmer?", "stiff", False),
    ("c", POUR, "it seems to me that it pours quite a lot, I'd rather have a bit less in the glass", "less", False),
    ("c", VISION, "the second step isn't as slow as I'd like, if that makes sense", "slower:2", True),
    ("c", POUR, "I'm not sure why but step two goes way quicker than I'd expect, could it not rush?", "slower:2",
     False),
    ("c", VISION, "it's not that I want it faster, I'd actually like the fourth step slower", "slower:4", False),
    ("c", VISION, "oh and the sponge shouldn't be so stiff, it kind of bangs the tray", "soft", False),
    ("c", POUR, "I'd prefer the jug not tipping quite that far on step 3", "tilt-:3", True),
    ("c", VISION, "rather than touching at the centre, could step three float just above it?", "above:3", False),
    # (d) transcript
    ("d", VISION, "um so step for should uh like touch the the tray", "touch:4", False),
    ("d", VISION, "make step two faster no wait slower", "slower:2", False),
    ("d", POUR, "pour more no I mean pour less", "less", False),
    ("d", VISION, "uh the sponge is too soft make it um stiffer", "stiff", False),
    ("d", POUR, "so step three tilts too far can it tilt less", "tilt-:3", False),
    ("d", VISION, "step five is to slow speed it up", "faster:5", True),
    ("d", VISION, "step one is not fast enough", "faster:1", False),
    ("d", POUR, "uh step two dont go so quick", "slower:2", True),
    ("d", VISION, "make step three lift off the tray not press", "above:3", False),
    ("d", POUR, "um it should pour a bit more like not less more", "more", False),
]
"""(voice, plan, request, what it must do, set aside). What it must do: ``slower:K`` / ``faster:K``
(step K takes longer / less time, its label as it was), ``touch:K`` / ``above:K`` (step K's vertical;
touching may bring the compliant arm), ``tilt+:K`` / ``tilt-:K`` (step K tilts further / less),
``soft`` / ``stiff`` (the stiffness level), ``more`` / ``less`` (tilted steps tilt or hold further /
less, none the other way); every other step stays as it was."""


def judge(plan: str, text: str, spec: str) -> str:
    """'right', 'asked', 'refused' or 'wrong' for ``text`` on ``plan`` against ``spec`` (:data:`PROBES`)."""
    start, r = interpret(plan, text)
    if r.refusal is not None:
        return "refused"
    if r.question is not None or not r.edits:
        return "asked"
    a, b = trajectory(start), trajectory(r.tree)
    if len(a.waypoints) != len(b.waypoints):
        return "wrong"
    n, wa, wb = len(a.waypoints), a.waypoints, b.waypoints
    levels = ("low", "medium", "high")
    seen: set[int] = set()
    ok = True
    for item in spec.split():
        key, _, where = item.partition(":")
        ks = set(range(1, n + 1)) if where == "all" else {int(x) for x in where.split(",")} if where else set()
        seen |= ks
        for k in ks:
            x, y = wa[k - 1], wb[k - 1]
            assert isinstance(x.target, SemanticLabel) and isinstance(y.target, SemanticLabel)
            ok &= {"slower": y.duration_s > x.duration_s and y.target == x.target,
                   "faster": y.duration_s < x.duration_s and y.target == x.target,
                   "touch": y.target.vertical == "touching", "above": y.target.vertical == "above",
                   "tilt+": abs(y.target.angle_deg) > abs(x.target.angle_deg) and y.target.ip == x.target.ip,
                   "tilt-": abs(y.target.angle_deg) < abs(x.target.angle_deg) and y.target.ip == x.target.ip}[key]
        if key == "soft":
            ok &= levels.index(b.stiffness) < levels.index(a.stiffness)
        elif key == "stiff":
            ok &= levels.index(b.stiffness) > levels.index(a.stiffness)
        elif key in ("more", "less"):
            pairs = [(x, y) for x, y in zip(wa, wb, strict=True) if isinstance(x.target, SemanticLabel)
                     and isinstance(y.target, SemanticLabel)]
            up = sum(abs(y.target.angle_deg) > abs(x.target.angle_deg) or (
                y.duration_s > x.duration_s and x.target.angle_deg != 0) for x, y in pairs)
            down = sum(abs(y.target.angle_deg) < abs(x.target.angle_deg) or (
                y.duration_s < x.duration_s and x.target.angle_deg != 0) for x, y in pairs)
            ok &= (up > 0 and down == 0) if key == "more" else (down > 0 and up == 0)
            seen |= set(range(1, n + 1))
    touched = any(i.startswith("touch") for i in spec.split())
    if not any(i in ("soft", "stiff") for i in spec.split()) and a.stiffness != b.stiffness and \
            not (touched and b.stiffness == "low"):
        ok = False
    for k in range(1, n + 1):
        if k not in seen and (wa[k - 1].target != wb[k - 1].target or wa[k - 1].duration_s != wb[k - 1].duration_s):
            ok = False
    return "right" if ok else "wrong"


_CAUGHT = {"step 3 stay above tray, not touch", "make step three lift off the tray not press",
           "it's not that I want it faster, I'd actually like the fourth step slower"}
"""The probes read the wrong way round before the guard."""


@pytest.mark.parametrize(("voice", "plan", "text", "spec", "aside"), [p for p in PROBES if p[2] in _CAUGHT])
def test_probes_read_against_their_direction_now_ask(voice: str, plan: str, text: str, spec: str,
                                                     aside: bool) -> None:
    assert judge(plan, text, spec) == "asked"


_RIGHT_BEFORE = frozenset({
    'make more slow the step three please',
    'please to pour little bit less, the glass become too full',
    'sponge press too hard on tray, please more soft',
    'step four not touching, it must touch on tray',
    'not so fast the step 2, more slow please',
    'step 2 more slow and step 5 more fast',
    'stiffness down pls, too rigid',
    'pour less. way too much rn',
    's3 less steep',
    'all steps slower, not faster',
    'firmer pls, not softer',
    "to be honest the last move feels really hurried, I'd love it to take its time",
    'my worry is it sort of overdoes the tilt on the third one, could it tip less there?',
    'I keep thinking the sponge is a bit too floppy with the tray, could it be firmer?',
    "it seems to me that it pours quite a lot, I'd rather have a bit less in the glass",
    'rather than touching at the centre, could step three float just above it?',
    'um so step for should uh like touch the the tray',
    'make step two faster no wait slower',
    'uh the sponge is too soft make it um stiffer',
    'so step three tilts too far can it tilt less',
    'step five is to slow speed it up',
    'step one is not fast enough',
    'uh step two dont go so quick',
})
"""The probes the reader got right before the guard (18 studied, 5 set aside)."""


@pytest.mark.parametrize(("voice", "plan", "text", "spec", "aside"), [p for p in PROBES if p[2] in _RIGHT_BEFORE])
def test_no_probe_read_right_is_turned_into_a_question(voice: str, plan: str, text: str, spec: str,
                                                       aside: bool) -> None:
    assert judge(plan, text, spec) == "right"


def test_the_question_names_the_direction_and_the_reading() -> None:
    r = asked(VISION, "it's not that I want it faster, I'd actually like the fourth step slower")
    assert r.question is not None
    assert "slower" in r.question.text and "step 4" in r.question.text
    assert r.question.alternatives[0] == "make step 4 slower"
    start, again = interpret(VISION, r.question.alternatives[1])  # the reading as it was, applied as said
    assert again.question is None and durations(again.tree)[3] < durations(start)[3]
    assert BACKEND.refine(start, r.question.alternatives[0], CAT).question is None
