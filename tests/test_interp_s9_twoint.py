"""Session 9: two wishes in one request, said in other voices (``interpreter/two_intents.py``,
``structure.py``).

Every sentence here is our own, written for this session in four voices (a non-native speaker,
a researcher typing fast, a chatty non-expert, a voice transcript). What each probe must give is
said in the canonical request language (``canonical.py``, a formal grammar that applies exactly
what it says, independent of the natural-language reader), from the start plans' labels and
durations (``interp_cases``) and the interpreter's documented conventions (a bare "slower" is x1.5,
"faster" x2/3, "a bit" x1.25 / x0.8; touching on the tray lowers the stiffness; pouring "more" holds
the deepest tilt longer, "a bit less" tilts 15 deg less).

Probe figures (right / asked / refused / silently wrong; "asked" and "refused" count as misses
only where an edit was expected), before (commit 939a801) -> after, per voice:

- studied (30):  (a) 3/0/0/4 -> 7/0/0/0; (b) 0/3/0/5 -> 8/0/0/0; (c) 3/1/1/2 -> 7/0/0/0;
  (d) 7/1/0/0 -> 8/0/0/0; all 13/5/1/11 -> 30/0/0/0;
- set aside (10, ``aside=True``: run before and after only, never studied nor tuned on):
  (a) 2/0/0/1 -> 2/0/0/1; (b) 0/1/0/1 -> 1/1/0/0; (c) 2/1/0/0 -> 2/1/0/0; (d) 0/2/0/0 -> 0/2/0/0;
  all 4/4/0/2 -> 5/4/0/1.
"""

from __future__ import annotations

import re
from typing import Literal, NamedTuple

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, durations, interpret, labels, refused, trajectory
from replan.bt import BehaviorTree, dumps

Kind = Literal["edit", "ask", "refuse", "edit_or_ask"]
Voice = Literal["a", "b", "c", "d"]
"""(a) non-native speaker, (b) researcher typing fast, (c) chatty non-expert, (d) voice transcript."""


class Want(NamedTuple):
    kind: Kind
    plans: tuple[str, ...] = ()
    """Canonical requests, each a right result (several where the sentence allows several)."""


def edit(*canonical: str) -> Want:
    return Want("edit", canonical)


def edit_or_ask(*canonical: str) -> Want:
    return Want("edit_or_ask", canonical)


ASK = Want("ask")

V2 = "bottom-left corner, above, turning 0°"
V4T = "left-edge mid point, touching, turning 0°"
S5T = "right-edge mid point, touching, turning 90°"
HOLD = 'insert "right rim, above, tilting -90°" for 0.8 s at step 4'
LOW = "set the stiffness to low"


class Probe(NamedTuple):
    voice: Voice
    plan: str
    text: str
    want: Want
    aside: bool = False
    """Set aside: run before and after only, never studied nor tuned on."""


PROBES: list[Probe] = [
    # (a) a non-native speaker
    Probe("a", VISION, "make more slow the step two and step four must touch on tray",
          edit(f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("a", POUR, "please to tilt little bit less and to do everything more slow",
          edit('set steps 3 to "right rim, above, tilting -75°"; scale the duration of all steps by 1.5')),
    Probe("a", STUDY, "step one go more fast, and step five it must be on the tray",
          edit(f'scale the duration of step 1 by 0.6667; set steps 5 to "{S5T}"; {LOW}')),
    Probe("a", VISION, "is needed to remove step three and also press more strong",
          edit("delete step 3; set the stiffness to high")),
    Probe("a", POUR, "the step two make it longer, two second more, and step four more quick",
          edit("set the duration of step 2 to 4 s; scale the duration of step 4 by 0.6667")),
    Probe("a", STUDY, "do two times the wiping and more fast please",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 0.6667")),
    Probe("a", VISION, "step 1 must go to center and step 5 is more slow",
          edit('set steps 1 to "center, above, turning 0°"; scale the duration of step 5 by 1.5')),
    Probe("a", POUR, "pour more long plus come back more slow",
          edit(f"{HOLD}; scale the duration of step 5 by 1.5"), aside=True),
    Probe("a", STUDY, "rotate step two to zero degree, and last step it must rotate to zero also",
          edit('set steps 2 to "top-left corner, above, turning 0°"; '
               'set steps 5 to "right-edge mid point, above, turning 0°"'), aside=True),
    Probe("a", VISION, "make step 2 more slow and make the tray shine like mirror", ASK, aside=True),
    # (b) a researcher typing fast
    Probe("b", VISION, "s2 slower + s4 touch",
          edit(f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("b", POUR, "s3 tilt -80, s4 faster",
          edit('set steps 3 to "right rim, above, tilting -80°"; scale the duration of step 4 by 0.6667')),
    Probe("b", STUDY, "s1->3s, s5->1s", edit("set the duration of step 1 to 3 s; set the duration of step 5 to 1 s")),
    Probe("b", VISION, "del s3; stiffer", edit("delete step 3; set the stiffness to high")),
    Probe("b", POUR, "pour more & slwr return", edit(f"{HOLD}; scale the duration of step 5 by 1.5")),
    Probe("b", STUDY, "rpt 2x, also faster",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 0.6667")),
    Probe("b", VISION, "s1 center, s5 touching",
          edit('set steps 1 to "center, above, turning 0°"; '
               f'set steps 5 to "top-edge mid point, touching, turning 0°"; {LOW}')),
    Probe("b", STUDY, "rot s2 to 0 & s4 to 90",
          edit('set steps 2 to "top-left corner, above, turning 0°"; set steps 4 to "left-edge mid point, above, '
               'turning 90°"'), aside=True),
    Probe("b", POUR, "s2 3s; s3 -80deg",
          edit('set the duration of step 2 to 3 s; set steps 3 to "right rim, above, tilting -80°"'), aside=True),
    Probe("b", POUR, "s2 faster + frobnicate s3", ASK),
    # (c) a chatty non-expert
    Probe("c", VISION, "honestly the second step feels a bit rushed, and I'd love it if step four actually touched "
          "the tray", edit(f'scale the duration of step 2 by 1.25; set steps 4 to "{V4T}"; {LOW}',
                           f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("c", POUR, "I think it could pour a little more, and maybe the whole thing could go a bit quicker too?",
          edit('insert "right rim, above, tilting -90°" for 0.5 s at step 4; scale the duration of all steps by 0.8',
               'scale the duration of all steps by 0.8; insert "right rim, above, tilting -90°" for 0.5 s at step 4')),
    Probe("c", STUDY, "it would be great if step 1 took its time, say 3 seconds, and oh, could step 5 be on the tray "
          "as well", edit(f'set the duration of step 1 to 3 s; set steps 5 to "{S5T}"; {LOW}')),
    Probe("c", VISION, "you know what, let's drop step 3 altogether, and while you're at it press a little harder",
          edit("delete step 3; set the stiffness to high")),
    Probe("c", POUR, "the pour itself is lovely but it takes ages to come back, and I'd rather it tilted a bit less",
          edit('scale the duration of step 4 by 0.6667; set steps 3 to "right rim, above, tilting -75°"')),
    Probe("c", STUDY, "could you maybe run it twice, and a bit slower if that's ok?",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 1.25")),
    Probe("c", VISION, "I'd like step 1 to start at the center, and the last one should take a bit longer I guess",
          edit('set steps 1 to "center, above, turning 0°"; scale the duration of step 5 by 1.25')),
    Probe("c", STUDY, "my colleague said step 2 should be turned to 0, and step 3 too, if that makes sense",
          edit('set steps 2 to "top-left corner, above, turning 0°"; set steps 3 to "top-right corner, above, '
               'turning 0°"'), aside=True),
    Probe("c", POUR, "it's a bit slow overall, so speed it up, and please skip the second step",
          edit("scale the duration of all steps by 0.6667; delete step 2", "delete step 2; scale the duration of "
               "all steps by 0.6667"), aside=True),
    Probe("c", STUDY, "could step 4 be a bit quicker, and also make it look more elegant somehow?", ASK, aside=True),
    # (d) a voice transcript
    Probe("d", VISION, "um so step two should be uh slower and and step for should like touch the the tray",
          edit(f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("d", POUR, "okay tilt a bit less and uh make it slower no wait faster",
          edit_or_ask('set steps 3 to "right rim, above, tilting -75°"; scale the duration of all steps by 0.6667')),
    Probe("d", STUDY, "step one three seconds and um step five one second",
          edit("set the duration of step 1 to 3 s; set the duration of step 5 to 1 s")),
    Probe("d", VISION, "get rid of step three and uh press harder", edit("delete step 3; set the stiffness to high")),
    Probe("d", POUR, "pour more and then uh come back slower", edit(f"{HOLD}; scale the duration of step 5 by 1.5")),
    Probe("d", STUDY, "do it twice and um faster",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 0.6667")),
    Probe("d", VISION, "step one should go to the center and uh the last one slower",
          edit('set steps 1 to "center, above, turning 0°"; scale the duration of step 5 by 1.5')),
    Probe("d", STUDY, "rotate step to to zero and step four to ninety",
          edit('set steps 2 to "top-left corner, above, turning 0°"; set steps 4 to "left-edge mid point, above, '
               'turning 90°"'), aside=True),
    Probe("d", POUR, "make step two take three seconds and step three tilt to eighty",
          edit('set the duration of step 2 to 3 s; set steps 3 to "right rim, above, tilting -80°"'), aside=True),
    Probe("d", POUR, "uh slow down and and also um the thing with the with the glass", ASK),
]

Outcome = Literal["right", "asked", "refused", "silently wrong"]


def _main_tree(tree: BehaviorTree) -> str:
    """The plan's main tree as XML, durations to 0.01 s (x2/3 is said as 0.6667 or 0.667)."""
    xml = dumps(tree)
    main = xml[xml.index("<BehaviorTree"):xml.index("</BehaviorTree>")]
    return re.sub(r'duration_(\d+)="([\d.]+)"', lambda m: f'duration_{m.group(1)}="{float(m.group(2)):.2f}"', main)


def expected(plan: str, canonical: str) -> str:
    """The main tree that the canonical request ``canonical`` gives on ``plan``."""
    _start, r = interpret(plan, canonical)
    assert r.question is None and r.refusal is None and r.edits, (canonical, r.question, r.refusal)
    return _main_tree(r.tree)


def outcome(probe: Probe) -> Outcome:
    """How the interpreter answers one probe, against what it must give."""
    _start, r = interpret(probe.plan, probe.text)
    want = probe.want
    if r.refusal is not None:
        return "right" if want.kind == "refuse" else "refused"
    if r.question is not None:
        return "right" if want.kind in ("ask", "edit_or_ask") else "asked"
    if want.kind in ("edit", "edit_or_ask") and r.edits and \
            _main_tree(r.tree) in {expected(probe.plan, c) for c in want.plans}:
        return "right"
    return "silently wrong"


def score(aside: bool) -> dict[Voice, dict[Outcome, int]]:
    """Per voice, the figures of the studied probes (``aside=False``) or of the set-aside ones."""
    out: dict[Voice, dict[Outcome, int]] = {}
    for p in PROBES:
        if p.aside == aside:
            row = out.setdefault(p.voice, {"right": 0, "asked": 0, "refused": 0, "silently wrong": 0})
            row[outcome(p)] += 1
    return out


@pytest.mark.parametrize("probe", [p for p in PROBES if not p.aside], ids=lambda p: p.text[:40])
def test_probe(probe: Probe) -> None:
    assert outcome(probe) == "right"


@pytest.mark.parametrize("probe", PROBES, ids=lambda p: p.text[:40])
def test_expectation_is_a_plan(probe: Probe) -> None:
    """Each expectation is a canonical request that applies (a check of the probe set itself)."""
    for c in probe.want.plans:
        expected(probe.plan, c)


def test_no_studied_probe_is_silently_wrong() -> None:
    assert all(row["silently wrong"] == 0 for row in score(aside=False).values())


# ------------------------------------------------------------------------------ helpers of the tests


def _fields(tree: BehaviorTree) -> list[tuple[str, str, float, float]]:
    """Each step's (point, vertical, angle, duration)."""
    return [(w.target.ip, w.target.vertical, w.target.angle_deg, round(w.duration_s, 3))
            for w in trajectory(tree).waypoints]


def _scaled(start: BehaviorTree, out: BehaviorTree) -> dict[int, float]:
    """Steps whose time changed -> the factor (to 0.01); the plans must have the same steps."""
    a, b = durations(start), durations(out)
    assert len(a) == len(b)
    return {k: round(y / x, 2) for k, (x, y) in enumerate(zip(a, b, strict=True), start=1) if abs(y - x) > 1e-6}


def _verticals(start: BehaviorTree, out: BehaviorTree) -> dict[int, str]:
    return {k: y.vertical for k, (x, y) in enumerate(zip(labels(start), labels(out), strict=True), start=1)
            if x.vertical != y.vertical}


# ------------------------------------------- two wishes, each said with its own step and predicate


@pytest.mark.parametrize(("plan", "text", "times", "vertical"), [
    (VISION, "the second step has to be slower and step 4 is touching the tray", {2: 1.5}, {4: "touching"}),
    (STUDY, "step 3 goes faster, and step 1 it should touch", {3: 0.67}, {1: "touching"}),
    (VISION, "make quicker the step 1 and the last step must touch", {1: 0.67}, {5: "touching"}),
    (STUDY, "i think step 5 is too slow and could step 2 be on the tray", {5: 0.67}, {2: "touching"}),
    (VISION, "step 4 must be on the tray and step 1 is more quick", {1: 0.67}, {4: "touching"}),
    (STUDY, "step 2 go more slow, and step 3 it has to touch", {2: 1.5}, {3: "touching"}),
])
def test_two_predicates_on_two_steps_are_two_wishes(plan: str, text: str, times: dict[int, float],
                                                    vertical: dict[int, str]) -> None:
    """Before, the second conjunct (its predicate not a modifier the structure tags: "is touching",
    "it should touch", "must touch", "be on the tray") was taken for one more member of the first
    conjunct's list, so both steps got both wishes (silently)."""
    start, out = applied(plan, text)
    assert _scaled(start, out) == times and _verticals(start, out) == vertical


def test_a_place_for_one_step_and_a_time_for_another() -> None:
    start, out = applied(POUR, "step 2 is too slow and step 4 must go over the right rim")
    assert _scaled(start, out) == {2: 0.67}
    assert [f[0] for f in _fields(out)] == ["left rim", "right rim", "right rim", "right rim"]


@pytest.mark.parametrize(("plan", "text", "times"), [
    (VISION, "make step 2 and step 4 slower", {2: 1.5, 4: 1.5}),
    (STUDY, "step 1 should be faster and step 3 too", {1: 0.67, 3: 0.67}),
    (VISION, "slow down step 2 and step 5 as well", {2: 1.5, 5: 1.5}),
])
def test_a_step_said_with_no_predicate_of_its_own_is_still_a_list(plan: str, text: str,
                                                                   times: dict[int, float]) -> None:
    start, out = applied(plan, text)
    assert _scaled(start, out) == times


@pytest.mark.parametrize(("plan", "text", "want"), [
    (POUR, "take 0.5 s off step 1 and 1 off step 4", [2.0, 2.0, 2.0, 1.5]),
    (VISION, "2 seconds for step 2 and 3 for step 4", [2.0, 2.0, 1.6, 3.0, 1.8]),
])
def test_a_second_value_said_before_its_step_shares_the_verb(plan: str, text: str, want: list[float]) -> None:
    """Before, the second amount was asked about (or given the first one's)."""
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


def test_a_second_value_after_a_rewritten_first_is_not_guessed() -> None:
    """'add 1 s to step 2, and 0.5 s to step 4': the first wish is read as "make step 2 1 s longer",
    so no verb is shared; the second amount is asked about, never set as step 4's time."""
    _, r = interpret(VISION, "add 1 s to step 2, and 0.5 s to step 4")
    assert r.question is not None or durations(r.tree)[3] == 2.1


def test_both_after_two_wishes_is_a_modifier_of_each() -> None:
    start, out = applied(STUDY, "step 2 has to be the top right corner and step 3 the left edge, both touching")
    got = [(f[0], f[1]) for f in _fields(out)][1:3]
    assert got == [("top-right corner", "touching"), ("left-edge mid point", "touching")]
    assert _fields(out)[3:] == _fields(start)[3:]


def test_a_list_before_a_place_moves_every_member() -> None:
    _start, out = applied(VISION, "move step 2 and step 4 to the center")
    assert [f[0] for f in _fields(out)][1:4:2] == ["center", "center"]


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "make step 2 faster and glorp step 3"),
    (VISION, "step 1 slower plus zorble step 4"),
])
def test_a_second_wish_with_an_unknown_verb_asks(plan: str, text: str) -> None:
    """Before, the unknown verb's step joined the first wish's list and got its change (silently)."""
    r = asked(plan, text)
    assert any("durations" in u for u in r.question.understood)


def test_a_second_wish_with_a_known_verb_applies() -> None:
    start, out = applied(STUDY, "speed up step 1 and delete step 3")
    assert len(labels(out)) == 4 and durations(out)[0] < durations(start)[0]


# ---------------------------------------- a bare speed after a wish that names no step nor place


@pytest.mark.parametrize(("plan", "text", "factor"), [
    (STUDY, "repeat it twice and slower", 1.5),
    (VISION, "could you run the wiping 2 times, and a bit quicker if that is ok", 0.8),
    (POUR, "do it twice plus faster please", 0.67),
])
def test_a_bare_speed_after_a_repetition_is_a_wish_of_its_own(plan: str, text: str, factor: float) -> None:
    """Before, "and faster" stayed in the repetition's clause, whose count was then left unexplained
    (asked about '2 times')."""
    _, r = interpret(plan, text)
    assert r.question is None and r.refusal is None
    assert any(d.startswith("repeat 2 times") for d in r.descriptions)
    start = interpret(plan, "")[0]
    assert _scaled(start, r.tree) == dict.fromkeys(range(1, len(labels(start)) + 1), factor)


def test_a_bare_speed_after_pressing_harder() -> None:
    start, out = applied(VISION, "press harder and a bit slower")
    assert _scaled(start, out) == dict.fromkeys(range(1, 6), 1.25)
    assert "high" in dumps(out)


@pytest.mark.parametrize(("text", "step"), [
    ("make step 2 touch and slower", 2),  # a step named: the speed is that step's
    ("step 4 should be lower and faster", 4),
])
def test_a_bare_speed_after_a_step_stays_that_steps(text: str, step: int) -> None:
    start, out = applied(VISION, text)
    assert set(_scaled(start, out)) == {step}


def test_a_bare_speed_after_a_place_is_not_the_whole_motion() -> None:
    start, out = applied(VISION, "go to the centre and faster")
    assert durations(out)[:5] == durations(start)


# ------------------------------------------------------------------- a researcher's shorthand


@pytest.mark.parametrize(("plan", "text", "want"), [
    (STUDY, "s4 -> 3s", "set the duration of step 4 to 3 s"),
    (VISION, "s1 touch + s3 faster", 'set steps 1 to "right-edge mid point, touching, turning 0°"; '
                                      'scale the duration of step 3 by 0.6667; set the stiffness to low'),
    (POUR, "del s2", "delete step 2"),
    (STUDY, "rot s5 to 0", 'set steps 5 to "right-edge mid point, above, turning 0°"'),
    (VISION, "rpt s2 to s3 once more", "repeat steps 2 to 3 1 more time"),
])
def test_step_shorthand_and_abbreviated_verbs(plan: str, text: str, want: str) -> None:
    """Before, "s4" was no step (the change went to every step: "s3 tilt -80, s4 faster" made all
    faster), "+" joined nothing and "del", "rot", "rpt" were unknown words (asked)."""
    _, r = interpret(plan, text)
    assert r.question is None and r.refusal is None, r.question
    assert _main_tree(r.tree) == expected(plan, want)


@pytest.mark.parametrize(("text", "seconds"), [("make step 2 take 3s", 3.0), ("step 2 3 s", 3.0)])
def test_seconds_written_after_a_number_stay_seconds(text: str, seconds: float) -> None:
    start, out = applied(VISION, text)
    assert durations(out)[1] == seconds and len(labels(out)) == len(labels(start))


def test_a_plus_before_a_number_is_no_conjunction() -> None:
    _start, out = applied(POUR, "tilt step 3 to -80 + 2 seconds longer")
    assert durations(out)[2] == 4.0 and labels(out)[2].angle_deg == -80


# ---------------------------------------------- a part of the pour said as a noun with a manner


@pytest.mark.parametrize(("text", "step", "factor"), [
    ("pour more and a quicker return", 5, 0.67),
    ("a slower approach please", 1, 1.5),
])
def test_a_manner_before_a_part_of_the_pour(text: str, step: int, factor: float | None) -> None:
    """Before, "a slower return" slowed every step, and after "pour more" the hold pose it inserted."""
    start, out = applied(POUR, text)
    changed = {k for k, (a, b) in enumerate(zip(durations(start), durations(out), strict=False), start=1) if a != b}
    if len(labels(out)) == len(labels(start)):
        assert changed == {step} and (factor is None or _scaled(start, out) == {step: factor})
    else:  # the hold pose is step 4: the return is step 5, 2.5 s x2/3
        assert durations(out)[step - 1] == pytest.approx(2.5 * factor, abs=0.01)
        assert durations(out)[:3] == durations(start)[:3]


def test_a_tilt_said_with_a_manner_of_the_return_asks_where_it_went_the_wrong_way() -> None:
    """"tilt a bit less" shares the clause of "the return" (step 4, at 0 deg): the return turned to 15 deg, more
    tilt, so the direction check asks (merged session 9: the return's time alone was tested before)."""
    asked(POUR, "tilt a bit less, plus a much faster return")


def test_a_return_to_a_place_is_not_rewritten() -> None:
    _, r = interpret(POUR, "a slower return to the right rim")
    assert not any("as making the return" in d for d in r.descriptions)


# ------------------------------------------------- "little bit", "little" said without the article


@pytest.mark.parametrize(("plan", "text", "same_as"), [
    (VISION, "make step 2 little bit slower", "make step 2 a bit slower"),
    (POUR, "please pour little less", "please pour a little less"),
    (STUDY, "turn step 2 little more", "turn step 2 a little more"),
])
def test_a_degree_without_its_article(plan: str, text: str, same_as: str) -> None:
    _, r = interpret(plan, text)
    _, s = interpret(plan, same_as)
    assert r.edits and _main_tree(r.tree) == _main_tree(s.tree) != _main_tree(interpret(plan, "")[0])


def test_a_bit_slower_is_a_quarter_longer() -> None:
    start, out = applied(VISION, "make step 2 little bit slower")
    assert _scaled(start, out) == {2: 1.25}


# ------------------------------------------------------------------ a reflexive pronoun is no thing


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "the pour itself is lovely but it should be slower"),
    (VISION, "the path itself is fine, just make step 2 slower"),
    (STUDY, "the wiping itself looks good, but please press harder"),
])
def test_a_reflexive_pronoun_names_no_object(plan: str, text: str) -> None:
    """Before, 'itself' was refused as a thing the plan does not have."""
    start, out = applied(plan, text)
    assert out != start


def test_an_object_the_plan_lacks_is_still_refused() -> None:
    r = refused(POUR, "the pour itself is fine but pour into the bowl")
    assert "bowl" in r.refusal.text


# ------------------------------------------ ", and i would rather ...": a new wish with its speaker


@pytest.mark.parametrize(("plan", "text", "times", "angle"), [
    (POUR, "it takes ages to come back, and i would rather it tilted a bit less", {4: 0.67}, (3, -75)),
    (POUR, "the return is too slow, and i would like step 2 to tilt to -30", {4: 0.67}, (2, -30)),
])
def test_a_wish_with_its_speaker_after_a_comma_is_a_clause(plan: str, text: str, times: dict[int, float],
                                                           angle: tuple[int, int]) -> None:
    """Before, the complaint and the wish were one clause and the complaint's remedy went to every step."""
    start, out = applied(plan, text)
    assert _scaled(start, out) == times and labels(out)[angle[0] - 1].angle_deg == angle[1]


def test_could_you_after_a_comma_is_a_clause() -> None:
    start, out = applied(VISION, "step 2 is too slow, and could you make step 4 touch the tray")
    assert _scaled(start, out) == {2: 0.67} and _verticals(start, out) == {4: "touching"}


# ------------------------------------------------------------------------ a pause at a step asks


@pytest.mark.parametrize(("text", "step", "moved", "seconds"), [
    ("wait 2 seconds at step 2", 2, 2, 2.0),
    ("pause at step 3 for 1.5 s", 3, 3, 1.5),
    ("make step 1 faster and rest 1 s after step 4", 4, 5, 1.0),  # after it: the move out of step 4
])
def test_a_pause_at_a_step_asks(text: str, step: int, moved: int, seconds: float) -> None:
    """A step's time is its move's time: before, "wait 2 seconds at step 2" set the move to 2 s."""
    r = asked(VISION, text)
    stay, move = r.question.alternatives
    start, out = applied(VISION, stay)  # the alternative applies: a copy of the step's pose, held that long
    assert labels(out)[step] == labels(start)[step - 1] and durations(out)[step] == seconds
    assert move == f"set the duration of step {moved} to {seconds:g} s"


def test_a_time_for_a_step_is_no_pause() -> None:
    _start, out = applied(VISION, "step 2 should take 2 seconds and step 4 3")
    assert durations(out)[1] == 2.0 and durations(out)[3] == 3.0
