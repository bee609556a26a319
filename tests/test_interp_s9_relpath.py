"""Session 9: relative references and path edits, said in other voices. Each cause is tested on
sentences of our own (never the paraphrase suites' sentences nor light rewordings of them), with near
sentences that must still ask. Expectations come from the start plans' labels, durations and stiffness
(see interp_cases) and from what each sentence plainly asks, never from the interpreter.

Probe set (the ``PROBE`` table at the end of this file, both tasks), written before any change, in four
voices: (a) a non-native speaker, (b) a researcher typing fast, (c) a chatty non-expert, (d) a voice
transcript. ``ASIDE`` (marked in the table) were run before the work and then not studied nor tuned on.

Probe set, 32 requests (8 per voice) tuned on, before -> after (right / asked / refused / silently wrong):

    (a) non-native   3/3/0/2 -> 8/0/0/0
    (b) typing fast  0/5/1/2 -> 7/0/1/0
    (c) chatty       3/3/1/1 -> 4/3/1/0
    (d) transcript   6/1/0/1 -> 7/1/0/0
    all             12/12/2/6 -> 26/4/2/0

Set aside, 8 requests (2 per voice), run before and after only: 7/1/0/0 -> 8/0/0/0 (too easy to say
much: 7 were right before). ``FRESH``, 12 requests (3 per voice) written after the fixes and run once,
not tuned on: 6 right, 4 asked, 0 refused, 2 silently wrong ("del s4, s5 -> touching" deleted both;
"so start with um the left edge yeah" replaced the path by the left edge): the honest measure of how
far the fixes carry over.
"""

from __future__ import annotations

from collections.abc import Callable

import pytest

from interp_cases import (
    CAT,
    POUR,
    STUDY,
    VISION,
    applied,
    asked,
    changed,
    durations,
    interpret,
    labels,
    only_changed,
    start_plan,
)
from replan.bt import BehaviorTree
from replan.refine.backend import InterpreterAdapter, OutcomeKind
from replan.refine.refiner import RefineOutcome, Refiner

Check = Callable[[BehaviorTree, BehaviorTree], bool]


def _last(plan: str, *requests: str) -> tuple[BehaviorTree, RefineOutcome]:
    """The start plan and the outcome of the last of ``requests``, said in one session."""
    start = start_plan(plan)
    refiner, tree, done = Refiner(InterpreterAdapter(), CAT), start, list[str]()
    for text in requests[:-1]:
        out = refiner.refine(tree, text, done)
        assert out.kind is OutcomeKind.APPLIED, (text, out.error)
        tree, _ = out.tree, done.append(text)
    return start, refiner.refine(tree, requests[-1], done)


_only = only_changed


def _vert(o: BehaviorTree, k: int) -> str:
    return labels(o)[k - 1].vertical


def _ang(o: BehaviorTree, k: int) -> int:
    return labels(o)[k - 1].angle_deg


def _ips(o: BehaviorTree) -> list[str]:
    return [x.ip for x in labels(o)]


def _order(s: BehaviorTree, o: BehaviorTree, order: list[int]) -> bool:
    """The plan after is the start's steps (label and duration) in ``order`` (1-based)."""
    a = list(zip(labels(s), durations(s), strict=True))
    b = list(zip(labels(o), durations(o), strict=True))
    return b == [a[k - 1] for k in order]


def _touch(*ks: int) -> Check:
    return lambda s, o: _only(s, o, set(ks)) and all(_vert(o, k) == "touching" for k in ks)


def _slower(*ks: int) -> Check:
    return lambda s, o: _only(s, o, set(ks)) and all(durations(o)[k - 1] > durations(s)[k - 1] for k in ks)


def _faster(*ks: int) -> Check:
    return lambda s, o: _only(s, o, set(ks)) and all(durations(o)[k - 1] < durations(s)[k - 1] for k in ks)


def _lasts(k: int, d: float) -> Check:
    return lambda s, o: _only(s, o, {k}) and durations(o)[k - 1] == d


def _moved(*order: int) -> Check:
    return lambda s, o: _order(s, o, list(order))


def _inserted(at: int, ip: str, vertical: str | None = None) -> Check:
    """A new step at ``ip`` is step ``at``; the start's steps keep their order around it."""
    def check(s: BehaviorTree, o: BehaviorTree) -> bool:
        a, b = labels(s), labels(o)
        return (len(b) == len(a) + 1 and b[:at - 1] == a[:at - 1] and b[at:] == a[at - 1:]
                and b[at - 1].ip == ip and (vertical is None or b[at - 1].vertical == vertical))
    return check


# --------------------------------------------------------------- a researcher's step notation


@pytest.mark.parametrize(
    ("plan", "text", "order"),
    [
        (STUDY, "rm s2", [1, 3, 4, 5]),  # before: asked
        (STUDY, "del st4 pls", [1, 2, 3, 5]),
        (STUDY, "swap 3<->4", [1, 2, 4, 3, 5]),  # before: asked
        (VISION, "s1 <-> s5", [5, 2, 3, 4, 1]),
        (STUDY, "mv s5 before s1", [5, 1, 2, 3, 4]),  # before: 'mv' read as 'mov', asked
    ],
)
def test_typed_step_notation_reorders(plan: str, text: str, order: list[int]) -> None:
    start, out = applied(plan, text)
    assert [(str(x), d) for x, d in zip(labels(out), durations(out), strict=True)] == [
        (str(labels(start)[k - 1]), durations(start)[k - 1]) for k in order]


@pytest.mark.parametrize(
    ("plan", "text", "step", "value"),
    [
        (POUR, "s3 -> 2.5s", 3, 2.5),  # before: every step set to 2.5 s, silently
        (STUDY, "s4: 3s", 4, 3.0),
        (VISION, "st2 -> 1s", 2, 1.0),
    ],
)
def test_typed_step_takes_a_time(plan: str, text: str, step: int, value: float) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] == value


@pytest.mark.parametrize(("plan", "text", "steps"), [
    (STUDY, "s2..s4 slwr", {2, 3, 4}),  # before: asked
    (VISION, "s1..3 slower", {1, 2, 3}),
    (POUR, "step 2...3 slwr pls", {2, 3}),
])
def test_typed_range_of_steps(plan: str, text: str, steps: set[int]) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == steps
    assert all(durations(out)[k - 1] > durations(start)[k - 1] for k in steps)


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "swap 3<->9"),  # no step 9
    (STUDY, "mv s5"),  # moved where?
    (POUR, "its 2 s too slow"),  # a time, no step
])
def test_typed_notation_near_sentences_still_ask(plan: str, text: str) -> None:
    _, r = interpret(plan, text)
    assert r.question is not None or r.refusal is not None or not r.edits


# --------------------------------------------------------------- positions said tersely


@pytest.mark.parametrize(("plan", "text", "steps"), [
    (STUDY, "last 2 -> touching", {4, 5}),  # before: steps 2-5, silently
    (VISION, "last two should touch", {4, 5}),
    (STUDY, "first 2: touching", {1, 2}),
    (STUDY, "ok and last 3 should touch", {3, 4, 5}),
])
def test_first_or_last_n_without_article(plan: str, text: str, steps: set[int]) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == steps and all(labels(out)[k - 1].vertical == "touching" for k in steps)


@pytest.mark.parametrize(("plan", "text", "step"), [
    (VISION, "2nd-to-last: touch", 4),  # before: steps 2-5, silently
    (VISION, "the second to last should touch", 4),  # before: steps 2-5, silently
    (STUDY, "make the next to last slower", 4),
    (POUR, "second to last should take longer", 3),
])
def test_second_to_last_without_noun(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


@pytest.mark.parametrize(("text", "step"), [
    ("the second to last tilt should be slower", 2),  # before: every step, silently
    ("2nd-to-last tilt: 3s", 2),
    ("the next to last pour should go slower", 2),
])
def test_second_to_last_tilt(text: str, step: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {step}


def test_second_to_last_corner_still_asks() -> None:
    asked(VISION, "the second to last corner should touch")


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "the next one after step 2 should be slower", 3),  # before: steps 3-5, silently
    (STUDY, "the following step after step 3 should touch", 4),
    (POUR, "the previous step of the biggest tilt: 3 s", 2),  # before: step 3, silently
    (POUR, "prev step of max tilt -> 3s", 2),  # before: asked
    (POUR, "step before biggest tilt -> 3s", 2),  # before: step 3, silently
    (VISION, "the step previous to the centre should touch", 2),
])
def test_neighbour_said_with_its_direction_twice(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "the next one should be slower"),  # after what?
    (STUDY, "the previous one should touch"),
])
def test_neighbour_of_nothing_still_asks(plan: str, text: str) -> None:
    asked(plan, text)


def test_a_new_step_before_a_step_is_no_neighbour() -> None:
    _, out = applied(STUDY, "add a step before step 3 at the centre")
    assert len(labels(out)) == 6 and labels(out)[2].ip == "center"


# --------------------------------------------------------------- a wipe at a place in the path


def _added_only(start: BehaviorTree, out: BehaviorTree, at: int, ip: str) -> bool:
    """One step added as step ``at`` at ``ip``, touching; the start's steps as they were around it."""
    a, b = labels(start), labels(out)
    return (len(b) == len(a) + 1 and b[:at - 1] == a[:at - 1] and b[at:] == a[at - 1:] and b[at - 1].ip == ip
            and b[at - 1].vertical == "touching")


@pytest.mark.parametrize(("plan", "text", "at", "ip"), [
    (STUDY, "after step 2, wipe the centre", 3, "center"),  # before: steps 2-5 touched too, silently
    (STUDY, "scrub the bottom right corner after step 4", 5, "bottom-right corner"),
    (VISION, "after step 2 wipe the top right corner", 3, "top-right corner"),  # before: steps 2-5 touched too
    (VISION, "after step 4, the sponge should clean the centre", 5, "center"),  # a point visited already
    (STUDY, "at the end wipe the centre", 6, "center"),
])
def test_a_wipe_at_a_place_in_the_path_is_one_new_step(plan: str, text: str, at: int, ip: str) -> None:
    start, out = applied(plan, text)
    assert _added_only(start, out, at, ip)


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "after step 2 wipe the whole tray"),  # a region: the contact path, not one step
    (STUDY, "wipe the bottom half after step 2"),
])
def test_a_wipe_of_a_region_at_a_place_still_covers_it(plan: str, text: str) -> None:
    start, out = applied(plan, text)
    assert len(labels(out)) > len(labels(start)) + 1 or all(x.vertical == "touching" for x in labels(out)[1:])


# --------------------------------------------------------------- before / after the first or last step


@pytest.mark.parametrize(("plan", "text", "at", "ip"), [
    (STUDY, "before the last step clean the bottom right corner", 5, "bottom-right corner"),  # before: step 5 moved
    (STUDY, "clean the bottom right corner before the last step", 5, "bottom-right corner"),  # before: as step 6
    (STUDY, "before the final pose go to the centre", 5, "center"),  # before: step 5 moved there, silently
    (VISION, "add the top right corner after the first step", 2, "top-right corner"),
])
def test_before_or_after_the_first_or_last_step_is_a_place(plan: str, text: str, at: int, ip: str) -> None:
    start, out = applied(plan, text)
    a, b = labels(start), labels(out)
    assert len(b) == len(a) + 1 and b[at - 1].ip == ip and b[:at - 1] == a[:at - 1]
    assert [x.ip for x in b[at:]] == [x.ip for x in a[at - 1:]]


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "the step before the last step should touch", 4),  # the neighbour, still
    (STUDY, "make the one after the first step slower", 2),
])
def test_the_neighbour_of_the_first_or_last_step_is_still_a_step(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


# --------------------------------------------------------------- the order of the visits


@pytest.mark.parametrize(("plan", "text", "order"), [
    (VISION, "go to the left edge first", [4, 1, 2, 3, 5]),  # before: a new step at the end, silently
    (VISION, "start with the left edge", [4, 1, 2, 3, 5]),  # before: the path replaced, silently
    (VISION, "start with the left edge please, then do the rest", [4, 1, 2, 3, 5]),  # before: the path replaced
    (VISION, "the sponge should visit the top edge first, then the rest", [5, 1, 2, 3, 4]),
    (VISION, "do the centre last", [1, 2, 4, 5, 3]),  # before: asked
    (VISION, "do the left edge before the corner", [1, 4, 2, 3, 5]),  # the one corner of the plan
    (STUDY, "go to the top right after the left edge", [1, 2, 4, 3, 5]),
    (POUR, "do the left rim first", None),  # two steps there: asked
])
def test_the_order_of_the_visits(plan: str, text: str, order: list[int] | None) -> None:
    if order is None:
        asked(plan, text)
        return
    start, out = applied(plan, text)
    assert [(str(x), d) for x, d in zip(labels(out), durations(out), strict=True)] == [
        (str(labels(start)[k - 1]), durations(start)[k - 1]) for k in order]


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "go to the centre first"),  # no step there: a new one at the start?
    (STUDY, "go to the top left first"),  # two steps there, one of them first already
    (VISION, "go to the right edge first"),  # already first
    (VISION, "do the centre before the left edge"),  # already so
    (STUDY, "do the corner first"),  # which corner?
])
def test_an_order_the_plan_does_not_settle_is_asked(plan: str, text: str) -> None:
    asked(plan, text)


@pytest.mark.parametrize("text", ["touch the left edge first", "wipe the left edge first", "scrub the top edge first"])
def test_an_order_said_with_a_verb_of_contact_on_a_step_that_hovers_is_asked(text: str) -> None:
    asked(VISION, text)  # the order, and contact too? (before: only moved, the contact dropped, silently)


def test_a_visit_at_a_step_is_still_an_insertion() -> None:
    _, out = applied(VISION, "go to the centre after step 4")
    assert len(labels(out)) == 6 and labels(out)[4].ip == "center"


# --------------------------------------------------------------- once more over a point


@pytest.mark.parametrize(("plan", "text", "at"), [
    (VISION, "go over the centre once more at the end", 6),  # before: step 3 raised and slowed, silently
    (VISION, "visit the centre one more time at the end", 6),  # before: step 3 slowed, silently
    (STUDY, "it went over the middle once more right at the end", 6),  # before: steps 2-5 repeated, silently
    (STUDY, "pass through the middle again after step 3", 4),
])
def test_once_more_over_a_point_is_one_more_visit(plan: str, text: str, at: int) -> None:
    start, out = applied(plan, text)
    a, b = labels(start), labels(out)
    assert len(b) == len(a) + 1 and b[at - 1].ip == "center"
    assert [x.ip for x in b[:at - 1] + b[at:]] == [x.ip for x in a]


@pytest.mark.parametrize(("plan", "text", "step"), [
    (VISION, "the centre one should touch", 3),  # "the centre one" is still the step there
    (STUDY, "the middle one should touch", 3),
])
def test_the_one_at_a_point_is_still_that_step(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


def test_repeating_the_whole_thing_once_more_still_repeats() -> None:
    start, out = applied(STUDY, "repeat the whole thing once more")
    assert len(labels(out)) == 2 * len(labels(start))


# --------------------------------------------------------------- the tilt before it goes back


@pytest.mark.parametrize(("text", "step"), [
    ("the tilt just before it goes back should be slower", 3),  # before: step 4, silently
    ("the tilt just before it go back, make it more slow", 3),  # before: step 4, silently
    ("the tilt right before the return should be slower", 3),  # before: every step, silently
    ("the tilt after step 2 should be slower", 3),
])
def test_the_tilt_beside_a_step_is_that_neighbour(text: str, step: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] > durations(start)[step - 1]


# --------------------------------------------------------------- a step described by the kind of its place


@pytest.mark.parametrize(("plan", "text", "step"), [
    (VISION, "please to remove the step in corner from the path", None),  # the one corner step: deleted
    (STUDY, "the last corner should touch", 3),  # before: asked
    (STUDY, "the first corner should be slower", 1),
    (VISION, "the step at the corner should take 3 seconds", 2),
])
def test_a_step_by_the_kind_of_its_place(plan: str, text: str, step: int | None) -> None:
    start, out = applied(plan, text)
    if step is None:
        assert [x.ip for x in labels(out)] == [x.ip for k, x in enumerate(labels(start), start=1) if k != 2]
        return
    assert changed(start, out) == {step}


def test_a_new_step_before_the_last_corner() -> None:
    start, out = applied(STUDY, "add a pass over the centre before the last corner")
    assert [x.ip for x in labels(out)] == [x.ip for x in labels(start)[:2]] + ["center"] + [
        x.ip for x in labels(start)[2:]]


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "remove the step at the corner"),  # three corner steps
    (POUR, "the last rim should be slower"),  # each rim visited twice
    (STUDY, "the step at the edge should touch"),  # two edge steps
])
def test_a_kind_the_plan_does_not_settle_is_asked(plan: str, text: str) -> None:
    asked(plan, text)


# --------------------------------------------------------------- last session's known silent errors


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "step 2 ought to clean the middle", 2),  # before: step 2 touched and a zig-zag added, silently
    (VISION, "step 4 should wipe the middle of the tray", 4),
    (STUDY, "step 3 needs to scrub the very middle", 3),
])
def test_a_step_that_wipes_the_middle_goes_to_the_centre(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    assert labels(out)[step - 1].ip == "center" and labels(out)[step - 1].vertical == "touching"


def test_wiping_the_middle_without_a_step_is_still_the_region() -> None:
    start, out = applied(STUDY, "clean the middle")
    assert all(x.ip != "center" for x in labels(out)) or len(labels(out)) > len(labels(start))


@pytest.mark.parametrize("text", [
    "steps 2 and 4 touch and the one before it too",  # before: steps 2 and 4 only, 'the one before it' dropped
    "steps 2 and 4 should touch, and also the step after it",
    "steps 2 to 3 slower and the one after it as well",
])
def test_a_neighbour_of_it_where_it_is_several_steps_is_asked(text: str) -> None:
    asked(STUDY, text)


def test_a_neighbour_of_it_where_it_is_one_step_is_read() -> None:
    start, out = applied(STUDY, "step 2 should touch and the one before it too")
    assert changed(start, out) == {1, 2}


# ----------------------------------------------------------------------------------------- probes

PROBE: list[tuple[str, str, tuple[str, ...], object, bool]] = []
"""(voice, plan, requests said in one session, expectation: a check of (start, after), "ask" or
"refuse", or a tuple of acceptable ones; set aside?)"""


def add(voice: str, plan: str, text: str, exp: object, *, aside: bool = False, before: tuple[str, ...] = ()) -> None:
    PROBE.append((voice, plan, (*before, text), exp, aside))


# (a) a non-native speaker
add("a", STUDY, "make more slow the last one please", _slower(5))
add("a", STUDY, "the step before last one must touch on tray", _touch(4))
add("a", VISION, "please to remove the step in corner from the path", _moved(1, 3, 4, 5))
add("a", VISION, "sponge must go to centre before it go to the corner", _moved(1, 3, 2, 4, 5))
add("a", STUDY, "add one pass on centre before the last corner", _inserted(3, "center"))
add("a", POUR, "the tilt just before it go back, make it more slow", _slower(3))
add("a", STUDY, "swap please the two middle step", "ask")  # five steps: no two middle ones
add("a", VISION, "go first to the left edge, after do the rest", _moved(4, 1, 2, 3, 5))
add("a", POUR, "the step after the biggest tilt, make it more fast", _faster(4), aside=True)
add("a", STUDY, "the first two must to touch the tray", _touch(1, 2), aside=True)
# (b) a researcher typing fast
add("b", STUDY, "rm s2", _moved(1, 3, 4, 5))
add("b", STUDY, "swap 3<->4", _moved(1, 2, 4, 3, 5))
add("b", STUDY, "last 2 -> touching", _touch(4, 5))
add("b", POUR, "prev step of max tilt: 3s", _lasts(2, 3.0))
add("b", VISION, "visit ctr twice", (_inserted(4, "center"), "ask"))
add("b", STUDY, "mv s5 before s1", _moved(5, 1, 2, 3, 4))
add("b", STUDY, "s2..s4 slwr", _slower(2, 3, 4))
add("b", VISION, "2nd-to-last: touch", _touch(4))
add("b", POUR, "final tilt -> -80", lambda s, o: _only(s, o, {3}) and _ang(o, 3) == -80, aside=True)
add("b", VISION, "repl s4 w/ centre", lambda s, o: _only(s, o, {4}) and _ips(o)[3] == "center", aside=True)
# (c) a chatty non-expert
add("c", STUDY, "honestly the very end feels rushed, could the final move maybe take its time a bit more?",
    _slower(5))
add("c", VISION, "I'd love it if it went over the middle once more right at the end, if that's ok",
    _inserted(6, "center"))
add("c", STUDY, "the one right after the second corner, I think that one should actually press on the tray",
    "ask")  # the second corner: step 2 (a corner again) or the top right (the second corner visited)?
add("c", STUDY, "you know the bit where it goes to the left edge? I'd rather it skipped that entirely",
    _moved(1, 2, 3, 5))
add("c", POUR, "it's a shame it tips so far on the biggest tilt, maybe not quite that much?",
    lambda s, o: _only(s, o, {3}) and -90 < _ang(o, 3) < -45)
add("c", VISION, "could it maybe do the left edge before the corner? feels more natural to me",
    _moved(1, 4, 2, 3, 5))
add("c", STUDY, "I was wondering if the steps in between the first and the last could all go a touch slower",
    _slower(2, 3, 4))
add("c", STUDY, "I think it'd be nicer if it popped over to the centre right after the top right corner",
    _inserted(4, "center"))
add("c", POUR, "the tipping back at the end is kind of slow, can the last one hurry up a little?", _faster(4),
    aside=True)
add("c", VISION, "if it's not too much trouble, could the second to last one go a little slower?", _slower(4),
    aside=True)
# (d) a voice transcript
add("d", STUDY, "um so the the last step should uh like touch the tray", _touch(5))
add("d", VISION, "okay so step for should uh go a bit slower", _slower(4))
add("d", STUDY, "delete step to no wait step three", _moved(1, 2, 4, 5))
add("d", STUDY, "uh after step two wipe the centre", (_inserted(3, "center", "touching"), "ask"))
add("d", POUR, "the one before the the last one make it um slower", _slower(3))
add("d", STUDY, "swap the first and and the last steps", _moved(5, 2, 3, 4, 1))
add("d", STUDY, "so the next one after step too should be slower", _slower(3))
add("d", VISION, "and then like go back the way you came at the end",
    (_moved(1, 2, 3, 4, 5, 4, 3, 2, 1), "ask"))
add("d", POUR, "uh the second tilt i mean the the biggest one should last three seconds", _lasts(3, 3.0),
    aside=True)
add("d", VISION, "skip the the centre", _moved(1, 2, 4, 5), aside=True)


# FRESH: written after the fixes, run once, not tuned on (the measure of how far the fixes carry over)
FRESH: list[tuple[str, str, tuple[str, ...], object, bool]] = []


def fresh(voice: str, plan: str, text: str, exp: object) -> None:
    FRESH.append((voice, plan, (text,), exp, True))


fresh("a", VISION, "please the sponge go at first to the top edge, then others", _moved(5, 1, 2, 3, 4))
fresh("a", STUDY, "the step after of the second one must be more quick", _faster(3))
fresh("a", POUR, "make the tilt before it come back more long", _slower(3))
fresh("b", STUDY, "s1<->s2", _moved(2, 1, 3, 4, 5))
fresh("b", VISION, "last 3: 2s each", lambda s, o: _only(s, o, {3, 4, 5}) and durations(o)[2:] == [2.0, 2.0, 2.0])
fresh("b", STUDY, "del s4, s5 -> touching", lambda s, o: len(labels(o)) == 4 and labels(o)[3].vertical == "touching")
fresh("c", VISION, "honestly I'd prefer if it did the centre at the very end, after everything else",
      _moved(1, 2, 4, 5, 3))
fresh("c", STUDY, "the one just before the final move feels a bit quick to me, could it slow down?", _slower(4))
fresh("c", VISION, "could it have a little go at the middle once more after step 4?", _inserted(5, "center"))
fresh("d", STUDY, "okay um the the second to last one should uh touch", _touch(4))
fresh("d", VISION, "so start with um the left edge yeah", _moved(4, 1, 2, 3, 5))
fresh("d", POUR, "uh the step after the the big tilt should be faster", _faster(4))


FRESH_MISSED = {
    "please the sponge go at first to the top edge, then others": "asked",
    "make the tilt before it come back more long": "asked",
    "del s4, s5 -> touching": "silently wrong: both deleted",
    "honestly I'd prefer if it did the centre at the very end, after everything else": "asked",
    "could it have a little go at the middle once more after step 4?": "asked",
    "so start with um the left edge yeah": "silently wrong: the path replaced by the left edge",
}
"""The fresh requests not read, as they came out of their one run (left for the next session)."""


def outcome(voice_plan_req_exp: tuple[str, str, tuple[str, ...], object, bool]) -> str:
    """right / asked / refused / wrong for one probe."""
    _, plan, requests, exp, _ = voice_plan_req_exp
    start, out = _last(plan, *requests)
    accept = exp if isinstance(exp, tuple) else (exp,)
    if out.kind is OutcomeKind.QUESTION:
        return "right" if "ask" in accept else "asked"
    if out.kind is OutcomeKind.REFUSED:
        return "right" if "refuse" in accept else "refused"
    if out.kind is not OutcomeKind.APPLIED:
        return "asked"
    ok = any(callable(e) and e(start, out.tree) for e in accept)
    return "right" if ok else "wrong"


MISSED = {
    "visit ctr twice",  # 'ctr' is no word of the reader: refused as out of scope
    "you know the bit where it goes to the left edge? I'd rather it skipped that entirely",  # 'that': asked
    "could it maybe do the left edge before the corner? feels more natural to me",  # 'natural': refused
    "I was wondering if the steps in between the first and the last could all go a touch slower",  # asked
    "I think it'd be nicer if it popped over to the centre right after the top right corner",  # asked
    "so the next one after step too should be slower",  # 'step too': asked
}
"""Probe requests still not read (asked or refused, never applied: safe)."""


@pytest.mark.parametrize("probe", [p for p in PROBE if not p[4]], ids=[p[2][-1][:40] for p in PROBE if not p[4]])
def test_probe_set(probe: tuple[str, str, tuple[str, ...], object, bool]) -> None:
    got = outcome(probe)
    assert got == "right" or (probe[2][-1] in MISSED and got in ("asked", "refused")), got


@pytest.mark.parametrize("probe", [p for p in PROBE if p[4]], ids=[p[2][-1][:40] for p in PROBE if p[4]])
def test_set_aside_probes(probe: tuple[str, str, tuple[str, ...], object, bool]) -> None:
    assert outcome(probe) == "right"


@pytest.mark.parametrize("probe", [p for p in FRESH if p[2][-1] not in FRESH_MISSED],
                         ids=[p[2][-1][:40] for p in FRESH if p[2][-1] not in FRESH_MISSED])
def test_fresh_probes_read(probe: tuple[str, str, tuple[str, ...], object, bool]) -> None:
    assert outcome(probe) == "right"
