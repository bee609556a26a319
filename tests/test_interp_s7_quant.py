"""Session 7: quantities and two intents. Each general cause behind the rounds' misses, tested on
sentences of our own (never the suites' sentences nor light rewordings of them). Expected values
come from the start plans' durations and angles (``replan examples``, listed in interp_cases.py)
and plain arithmetic on what the sentence says, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import CAT, POUR, STUDY, VISION, applied, interpret, trajectory
from replan.bt import BehaviorTree
from replan.examples import example
from replan.refine.interpreter.backend import Interpretation


def _durations(tree: BehaviorTree) -> list[float]:  # to 10 ms, not interp_cases.durations' 1 ms
    return [round(w.duration_s, 2) for w in trajectory(tree).waypoints]


def _angles(tree: BehaviorTree) -> list[int]:
    return [w.target.angle_deg for w in trajectory(tree).waypoints]


def _points(tree: BehaviorTree) -> list[tuple[str, str]]:
    return [(w.target.ip, w.target.vertical) for w in trajectory(tree).waypoints]


def _not_applied(plan: str, text: str) -> Interpretation:
    """The reading of ``text``; fails if it edits (a question or a refusal alike: neither is asserted)."""
    _, r = interpret(plan, text)
    assert not r.edits, (r.edits, r.descriptions)
    return r


def _changed(before: list[float] | list[int], after: list[float] | list[int]) -> dict[int, object]:
    """Step -> new value where ``after`` differs (interp_cases.changed compares whole plans)."""
    assert len(before) == len(after)
    return {k: a for k, (b, a) in enumerate(zip(before, after, strict=True), start=1) if b != a}


# ----------------------------------------------------------------------------- a factor of the current value


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (STUDY, "could step 4 take double its present time", 4, 4.0),
    (VISION, "step 3 should take half of its current duration", 3, 0.8),
    (POUR, "give the second move three times its usual length", 2, 6.0),
    (STUDY, "step 3 should take 150% of its current time", 3, 3.0),
    (VISION, "let step 5 take twice as long as it does now", 5, 3.6),
])
def test_a_factor_of_a_steps_time_sets_that_step(plan: str, text: str, step: int, seconds: float) -> None:
    start, out = applied(plan, text)
    assert _changed(_durations(start), _durations(out)) == {step: seconds}
    assert _points(out) == _points(start) and _angles(out) == _angles(start)


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    (STUDY, "have step 5 twist two thirds as much", 5, 60),
    (POUR, "the second tilt should only go two thirds as far", 3, -60),
    (STUDY, "step 3 ought to rotate only a third as much as it does now", 3, -15),
])
def test_a_factor_of_a_steps_rotation_keeps_its_direction(plan: str, text: str, step: int, angle: int) -> None:
    start, out = applied(plan, text)
    assert _changed(_angles(start), _angles(out)) == {step: angle}
    assert _durations(out) == _durations(start)


def test_a_factor_of_no_rotation_is_not_applied() -> None:
    # step 1 of the user-study plan does not turn: half of nothing names no change
    _not_applied(STUDY, "step 1 should turn half as much")


# ----------------------------------------------------------------------------- a part or an amount added or taken


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (POUR, "lengthen the first move by 20 percent", 1, 3.0),
    (VISION, "take 25% off the time of step 2", 2, 1.65),
    (POUR, "make the pour a tenth longer", 3, 2.2),  # the pour: the one deepest pose
    (STUDY, "step 2 a third longer please", 2, 2.0),
    (VISION, "speed step 2 up by a quarter", 2, 1.65),  # a part of its time, as "slower by 20 %" adds one
    (POUR, "slow step 1 down by 40 percent", 1, 3.5),
])
def test_a_part_of_a_steps_time_changes_it_by_that_part(plan: str, text: str, step: int, seconds: float) -> None:
    start, out = applied(plan, text)
    assert _changed(_durations(start), _durations(out)) == {step: seconds}
    assert len(_points(out)) == len(_points(start))


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    (STUDY, "cut the rotation of step 4 by a third", 4, 30),
    (POUR, "increase the tilt of step 2 by 10 deg", 2, -55),
    (STUDY, "decrease the turn of step 5 by 30 degrees", 5, 60),
    (POUR, "could the pouring angle be lowered by twenty degrees", 3, -70),
    (POUR, "tilt step 2 20 % further", 2, -54),
])
def test_a_part_or_amount_of_a_rotation_changes_its_size(plan: str, text: str, step: int, angle: int) -> None:
    start, out = applied(plan, text)
    assert _changed(_angles(start), _angles(out)) == {step: angle}
    assert _durations(out) == _durations(start)


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "change step 2 by a third"),  # no direction
    (STUDY, "turn step 2 by a third of its time"),  # two aspects
])
def test_an_amount_with_no_direction_or_two_aspects_is_asked(plan: str, text: str) -> None:
    assert _not_applied(plan, text).question is not None


def test_a_negated_multiple_is_not_applied_silently() -> None:
    assert _not_applied(STUDY, "don't make step 2 twice as long").question is not None


def test_an_amount_next_to_another_wish_keeps_both_apart() -> None:
    # "and step 4 at the center" is a wish of its own, not a second step for the time
    start, out = applied(STUDY, "make step 2 twice as long and step 4 at the center")
    assert _changed(_durations(start), _durations(out)) == {2: 3.0}
    assert _points(out)[3][0] == "center" and _points(out)[1] == _points(start)[1]


# ----------------------------------------------------------------------------- a comparative of a rotation


@pytest.mark.parametrize(("text", "step", "angle"), [
    ("turn step 2 less", 2, 30),
    ("step 5 should turn much less", 5, 45),
    ("could you rotate step 4 a bit more", 4, 60),
])
def test_a_comparative_of_a_turn_changes_its_size(text: str, step: int, angle: int) -> None:
    start, out = applied(STUDY, text)
    assert _changed(_angles(start), _angles(out)) == {step: angle}


def test_a_comparative_of_an_unturned_step_is_not_applied() -> None:
    _not_applied(STUDY, "turn step 1 more")  # no direction to turn further in


# ----------------------------------------------------------------------------- "than it is now"


@pytest.mark.parametrize(("plan", "text", "durations"), [
    (STUDY, "step 2 should be 0.5 s shorter than it is currently", [2.0, 1.0, 2.0, 2.0, 2.0]),
    (POUR, "step 3 should take 1 s longer than now", [2.5, 2.0, 3.0, 2.5]),
])
def test_a_comparison_with_the_plan_as_it_is_adds_nothing(plan: str, text: str, durations: list[float]) -> None:
    _, out = applied(plan, text)
    assert _durations(out) == durations


def test_a_total_than_now_changes_the_whole_motion() -> None:
    start, out = applied(VISION, "i want the entire sequence 1 s longer than it is right now")
    assert round(sum(_durations(out)), 1) == round(sum(_durations(start)) + 1, 1)


def test_a_comparison_with_another_step_still_asks() -> None:
    assert _not_applied(STUDY, "make step 2 faster than step 3").question is not None


# ----------------------------------------------------------------------------- two intents, opposite directions


@pytest.mark.parametrize(("plan", "text", "slower", "faster"), [
    (VISION, "faster on step 1, slower on step 5", 5, 1),
    (POUR, "quicker on the way in and slower on the way back", 4, 1),
    (STUDY, "step 4 needs more time, take some off step 5", 4, 5),
    (POUR, "slow down step 2 and take a little time away from step 3", 2, 3),
    (VISION, "give the first step extra time and take a bit away from the last one", 1, 5),
])
def test_opposite_time_wishes_on_two_steps(plan: str, text: str, slower: int, faster: int) -> None:
    start, out = applied(plan, text)
    before, after = _durations(start), _durations(out)
    assert set(_changed(before, after)) == {slower, faster}
    assert after[slower - 1] > before[slower - 1] and after[faster - 1] < before[faster - 1]


@pytest.mark.parametrize(("plan", "text", "more", "less"), [
    (STUDY, "turn less on step 2 and more on step 5", 5, 2),
    (POUR, "the second tilt deeper, the first one shallower", 3, 2),
    (STUDY, "rotate step 2 a bit more but step 4 less", 2, 4),
    (POUR, "tilt step 2 further and step 3 less", 2, 3),
])
def test_opposite_rotation_wishes_on_two_steps(plan: str, text: str, more: int, less: int) -> None:
    start, out = applied(plan, text)
    before, after = _angles(start), _angles(out)
    assert set(_changed(before, after)) == {more, less}
    assert abs(after[more - 1]) > abs(before[more - 1]) and abs(after[less - 1]) < abs(before[less - 1])
    assert len(after) == len(before)


def test_the_same_comparative_for_two_steps_stays_a_list() -> None:
    start, out = applied(STUDY, "slower on step 2 and slower on step 3")
    assert _changed(_durations(start), _durations(out)) == {2: 2.25, 3: 3.0}


def test_a_negated_side_of_two_intents_is_not_applied_silently() -> None:
    _, r = interpret(STUDY, "not slower on step 2 but faster on step 3")
    assert r.question is not None


# ----------------------------------------------------------------------------- "step N can stay" keeps it


@pytest.mark.parametrize(("plan", "text", "step", "point"), [
    (STUDY, "step 3 may remain as it is, but step 4 has to be at the center", 4, "center"),
    (VISION, "step 1 can stay, but step 2 should go to the top right corner", 2, "top-right corner"),
    (STUDY, "the first step can stay where it is, but step 5 needs to be at the center", 5, "center"),
])
def test_a_step_that_can_stay_is_kept_and_the_other_changes(plan: str, text: str, step: int, point: str) -> None:
    start, out = applied(plan, text)
    before, after = _points(start), _points(out)
    assert after[step - 1][0] == point
    assert [p for k, p in enumerate(after, start=1) if k != step] == \
        [p for k, p in enumerate(before, start=1) if k != step]


def test_a_kept_step_with_a_time_for_another() -> None:
    start, out = applied(POUR, "step 3 can stay as it is, step 2 should take 4 seconds")
    assert _changed(_durations(start), _durations(out)) == {2: 4.0}


def test_stay_with_a_place_is_no_keep() -> None:
    # "should stay above the center" says where: not a wish to keep it as it is
    _, r = interpret(STUDY, "step 2 should stay above the center")
    assert r.edits and _points(r.tree)[1] == ("center", "above")


# ----------------------------------------------------------------------------- a new pose with no point


@pytest.mark.parametrize(("plan", "text", "position", "points", "label_part"), [
    (POUR, "add a pose after step 2 tilted -60", 3, ("right rim",), "tilting -60°"),
    (STUDY, "insert one more step before step 3, touching", 3, ("top-left corner", "top-right corner"), "touching"),
    (VISION, "could you add an extra pose between steps 3 and 4 turned 20 deg", 4,
     ("center", "left-edge mid point"), "turning 20°"),
])
def test_a_new_pose_with_no_point_asks_which_neighbour(plan: str, text: str, position: int,
                                                        points: tuple[str, ...], label_part: str) -> None:
    r = _not_applied(plan, text)
    assert r.question is not None and len(r.question.alternatives) == len(points)
    for alternative, point in zip(r.question.alternatives, points, strict=True):
        assert alternative.startswith(f'insert "{point}, ') and alternative.endswith(f"at step {position}")
        assert label_part in alternative
        _, picked = interpret(plan, alternative)  # every alternative applies as said
        assert picked.question is None and len(_points(picked.tree)) == len(_points(example(plan, CAT).sem)) + 1


def test_a_new_pose_with_its_point_is_inserted() -> None:
    start, out = applied(STUDY, "add one more pose after step 2 at the center tilted 10")
    assert len(_points(out)) == len(_points(start)) + 1 and _points(out)[2] == ("center", "above")


def test_one_more_new_pose_at_the_end_is_one_pose() -> None:
    start, out = applied(VISION, "insert 1 extra step at the end above the center")
    assert _points(out) == [*_points(start), ("center", "above")]


# ----------------------------------------------------------------------------- "point 3" is a step; "finish with"


@pytest.mark.parametrize(("plan", "text", "expected"), [
    (STUDY, "move point three to the center", {3: ("center", "above")}),
    (VISION, "point 2 should touch", {2: ("bottom-left corner", "touching")}),
    (POUR, "lift point 2 so that it is above", {}),  # already above: nothing else changes
])
def test_a_point_by_its_number_is_that_step(plan: str, text: str, expected: dict[int, tuple[str, str]]) -> None:
    start, r = interpret(plan, text)
    before, after = _points(start), _points(r.tree)
    assert len(after) == len(before)
    assert {k: p for k, p in enumerate(after, start=1) if p != before[k - 1]} == expected


def test_a_point_name_before_a_number_stays_a_point() -> None:
    # "the top edge mid point 3 s": the point's name, then a time
    _, out = applied(VISION, "move step 1 to the top edge mid point, 3 seconds")
    assert _points(out)[0][0] == "top-edge mid point" and _durations(out)[0] == 3.0


@pytest.mark.parametrize(("plan", "text", "point"), [
    (STUDY, "finish with a pose at the center", ("center", "above")),
    (VISION, "end by touching the top left corner", ("top-left corner", "touching")),
    (POUR, "make step 3 take 3 s, then finish up with the jug upright over the right rim", ("right rim", "above")),
])
def test_finish_with_adds_the_last_pose(plan: str, text: str, point: tuple[str, str]) -> None:
    start, out = applied(plan, text)
    assert _points(out) == [*_points(start), point]


# ----------------------------------------------------------------------------- a factor of another step's value


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (VISION, "step 1 should take half as long as step 2", 1, 1.1),
    (STUDY, "step 2 should take three times as long as the last step", 2, 6.0),
    (STUDY, "step 2 twice as long as the time of step 4 please", 2, 4.0),
    (STUDY, "give step 3 double the time of step 2", 3, 3.0),
    (STUDY, "step 4 should go three times as fast as step 5", 4, 0.67),
])
def test_a_factor_of_another_steps_time_changes_only_the_first(plan: str, text: str, step: int,
                                                                 seconds: float) -> None:
    start, out = applied(plan, text)
    assert _changed(_durations(start), _durations(out)) == {step: seconds}


def test_a_factor_of_another_steps_rotation() -> None:
    start, out = applied(POUR, "tilt step 2 a third as far as the second tilt")  # a third of 90: 30
    assert _changed(_angles(start), _angles(out)) == {2: -30}


def test_a_factor_of_a_list_of_steps_is_each_steps_own() -> None:
    # "step 2 and step 4" is one list: each takes twice its own time (1.5 -> 3, 2 -> 4)
    start, out = applied(STUDY, "make step 2 and step 4 twice as long")
    assert _changed(_durations(start), _durations(out)) == {2: 3.0, 4: 4.0}
