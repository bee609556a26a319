"""Round-4 development half, cleaning: the general causes behind its silently wrong answers, each
tested on sentences of our own (not in the paraphrase suite). Expectations come from the start
plans' labels and durations (replan examples), never from the interpreter."""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.interpreter import InterpreterBackend

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()
VISION = "cleaning-vision"  # right-edge above 2 s; bottom-left above 2.2; center below 1.6; left-edge above 1.6;
#                             top-edge below 1.8; all turning 0
STUDY = "cleaning-user-study"  # top-left 0° 2 s; top-left 45° 1.5 s; top-right -45° 2 s; left-edge 45° 2 s;
#                                right-edge 90° 2 s; all above


def _traj(tree: BehaviorTree):  # type: ignore[no-untyped-def]
    return tree.trajectories()[0][1]


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in _traj(tree).waypoints]  # type: ignore[misc]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in _traj(tree).waypoints]


def _applied(plan: str, text: str) -> tuple[BehaviorTree, BehaviorTree]:
    start = example(plan, CAT).sem
    r = BACKEND.refine(start, text, CAT)
    assert r.question is None and r.refusal is None and r.edits, (r.question, r.refusal, r.not_understood)
    return start, r.tree


# ----------------------------------------------------------------------------- times said as a change


@pytest.mark.parametrize(("text", "step", "delta"), [
    ("step 3 should take a quarter of a second longer", 3, 0.25),
    ("make step 2 a tenth of a second longer", 2, 0.1),
    ("step 4 is 0.4 s too long", 4, -0.4),
    ("step 2 is half a second too short", 2, 0.5),
    ("step 5 takes 0.3 seconds too long", 5, -0.3),
])
def test_a_time_said_as_an_error_or_a_part_of_a_second_is_a_change(text: str, step: int, delta: float) -> None:
    start, out = _applied(VISION, text)
    want = list(_durations(start))
    want[step - 1] = round(want[step - 1] + delta, 3)
    assert [round(d, 3) for d in _durations(out)] == want


# ----------------------------------------------------------------------------- "and have step 5 ..."


@pytest.mark.parametrize(("text", "touch", "turned", "angle"), [
    ("make step 2 touch and have step 4 turn only 30 degrees", 2, 4, 30),
    ("let step 1 touch and get step 3 to rotate 20 degrees", 1, 3, 20),
    ("have step 5 touch and have step 2 turn 10 degrees", 5, 2, 10),
])
def test_a_causative_verb_after_and_starts_a_clause_of_its_own(text: str, touch: int, turned: int,
                                                                angle: int) -> None:
    start, out = _applied(STUDY, text)
    before, after = _labels(start), _labels(out)
    assert after[touch - 1].vertical == "touching" and after[touch - 1].angle_deg == before[touch - 1].angle_deg
    assert after[turned - 1].vertical == before[turned - 1].vertical and after[turned - 1].angle_deg == angle


# ----------------------------------------------------------------------------- back and forth


@pytest.mark.parametrize(("text", "a", "b", "runs"), [
    ("go back and forth between steps 2 and 3 three times", 2, 3, 3),
    ("move back and forth between step 1 and step 2 five times", 1, 2, 5),
    ("wipe back and forth over steps 4 and 5 twice", 4, 5, 2),
])
def test_back_and_forth_between_two_steps_repeats_them(text: str, a: int, b: int, runs: int) -> None:
    start, out = _applied(STUDY, text)
    before, after = _labels(start), _labels(out)
    pair = before[a - 1:b]
    want = before[:a - 1] + pair * runs + before[b:]
    assert after == want


# ----------------------------------------------------------------------------- "the move to X"


@pytest.mark.parametrize(("text", "step"), [
    ("the move to the center is way too jerky", 3),
    ("the motion towards the left edge is too abrupt", 4),
    ("slow down the move to the bottom left corner", 2),
])
def test_the_move_to_a_point_is_the_step_at_it(text: str, step: int) -> None:
    start, out = _applied(VISION, text)
    assert _labels(out) == _labels(start)  # no new visit of the point
    d0, d1 = _durations(start), _durations(out)
    assert d1[step - 1] > d0[step - 1]
    assert [d for k, d in enumerate(d1) if k != step - 1] == [d for k, d in enumerate(d0) if k != step - 1]


# ----------------------------------------------------------------------------- "a stop" as a noun


@pytest.mark.parametrize(("text", "position", "ip"), [
    ("between the center and the left edge, add a stop at the top left corner, touching", 4, "top-left corner"),
    ("put another stop at the top right corner after step 1, pressing down", 2, "top-right corner"),
    ("add a stop after step 2 at the top right corner, touching", 3, "top-right corner"),
])
def test_a_stop_with_a_place_is_a_new_step_that_keeps_its_manner(text: str, position: int, ip: str) -> None:
    start, out = _applied(VISION, text)
    before, after = _labels(start), _labels(out)
    assert len(after) == len(before) + 1
    new = after[position - 1]
    assert new.ip == ip and new.vertical == "touching"
    assert after[:position - 1] + after[position:] == before


# ----------------------------------------------------------------------------- a contrast said twice


@pytest.mark.parametrize(("text", "step", "ip"), [
    ("not the center, the top edge, step 3 belongs at the top edge", 3, "top-edge mid point"),
    ("no, not the left edge, the top edge, step 4 should be at the top edge", 4, "top-edge mid point"),
    ("not the bottom left corner but the top right corner: step 2 goes to the top right corner", 2,
     "top-right corner"),
])
def test_a_contrast_then_the_same_request_in_full_is_one_edit(text: str, step: int, ip: str) -> None:
    start, out = _applied(VISION, text)
    before, after = _labels(start), _labels(out)
    assert len(after) == len(before)
    assert after[step - 1].ip == ip
    assert [x for k, x in enumerate(after) if k != step - 1] == [x for k, x in enumerate(before) if k != step - 1]


# ----------------------------------------------------------------------------- stiffness said with a modal


@pytest.mark.parametrize(("text", "level"), [
    ("the stiffness should be high", "high"),
    ("stiffness must be low, not medium", "low"),
    ("the stiffness needs to be high please", "high"),
])
def test_a_stiffness_level_said_with_a_modal_is_set(text: str, level: str) -> None:
    start, out = _applied(VISION, text)
    assert _labels(out) == _labels(start) and _durations(out) == _durations(start)
    assert _traj(start).stiffness == "medium" and _traj(out).stiffness == level


# ----------------------------------------------------------------------------- ratios and "the first one"


@pytest.mark.parametrize(("text", "step", "factor"), [
    ("make step 4 take twice as long as it does now", 4, 2.0),
    ("step 3 should take half as long as it does now", 3, 0.5),
    ("cut the time of step 4 in half", 4, 0.5),
    ("cut step 2's duration in half please", 2, 0.5),
])
def test_a_ratio_against_now_and_in_half_scale_the_step(text: str, step: int, factor: float) -> None:
    start, out = _applied(VISION, text)
    want = list(_durations(start))
    want[step - 1] = round(want[step - 1] * factor, 3)
    assert [round(d, 3) for d in _durations(out)] == want
    assert _labels(out) == _labels(start)


@pytest.mark.parametrize(("text", "step"), [
    ("make step 3 the first one", 3), ("make step 5 the very first step", 5), ("let step 4 be the first", 4),
])
def test_make_a_step_the_first_one_moves_it_to_the_start(text: str, step: int) -> None:
    start, out = _applied(VISION, text)
    before = _labels(start)
    assert _labels(out) == [before[step - 1]] + before[:step - 1] + before[step:]


@pytest.mark.parametrize(("plan", "text", "step"), [
    # "forth" outside its idiom is still the ordinal
    pytest.param(STUDY, "remove the forth step", 4, id="remove-the-forth-step"),
    pytest.param(STUDY, "get rid of the forth one please", 4, id="rid-of-the-forth-one"),
    # "scrap" and "ditch" delete a step
    pytest.param(VISION, "scrap step 3", 3, id="scrap-step-3"),
    pytest.param(VISION, "ditch the third step please", 3, id="ditch-the-third"),
    pytest.param(VISION, "could you scrap the fifth step", 5, id="scrap-the-fifth"),
])
def test_a_step_named_with_a_verb_of_removing_is_deleted(plan: str, text: str, step: int) -> None:
    start, out = _applied(plan, text)
    before = _labels(start)
    assert _labels(out) == before[:step - 1] + before[step:]


@pytest.mark.parametrize("text", [
    pytest.param("scrap that", id="scrap-with-no-step"),
    pytest.param("move step 4 where step 2 is", id="move-where-another-is"),  # a place, or a position in the order
])
def test_an_unsure_edit_of_a_step_is_asked(text: str) -> None:
    start = example(VISION, CAT).sem
    r = BACKEND.refine(start, text, CAT)
    assert r.question is not None and r.edits == () and r.tree == start


@pytest.mark.parametrize(("text", "step", "other"), [
    ("put step 4 where step 2 is", 4, 2), ("send step 5 wherever step 1 is", 5, 1),
    ("place step 3 over to where step 5 sits", 3, 5),
])
def test_put_a_step_where_another_is_takes_its_place(text: str, step: int, other: int) -> None:
    start, out = _applied(VISION, text)
    before, after = _labels(start), _labels(out)
    assert after[step - 1].ip == before[other - 1].ip
    assert after[step - 1].vertical == before[step - 1].vertical
    assert [x for k, x in enumerate(after) if k != step - 1] == [x for k, x in enumerate(before) if k != step - 1]
