"""Session 7, second wave: quantities and path-edit asks (path_edits.py, quantities.py).

Every sentence here is our own (not a paraphrase suite's sentence nor a light rewording of one).
Expectations come from the start plans' labels and durations (replan examples, listed in interp_cases.py) and
from what each sentence plainly asks, never from the interpreter."""

from __future__ import annotations

from interp_cases import BACKEND, CAT, POUR, STUDY, VISION, applied, asked, interpret, repeated, steps
from replan.bt import BehaviorTree, SemanticLabel
from replan.examples import example
from replan.refine.interpreter.backend import Interpretation

# ----------------------------------------------------------------------------- a repetition over bare numbers


def test_bare_number_range_after_a_repetition_verb_is_steps() -> None:
    start, tree = applied(STUDY, "redo 2 through 4 once more")
    assert steps(tree) == repeated(start, 2, 4, 1)
    start, tree = applied(VISION, "loop 1 to 2 two more times")
    assert steps(tree) == repeated(start, 1, 2, 2)
    start, tree = applied(POUR, "please repeat 2 to 3 again")
    assert steps(tree) == repeated(start, 2, 3, 1)


def test_extra_times_is_more_times() -> None:
    start, tree = applied(STUDY, "repeat steps 1 to 2 one extra time")
    assert steps(tree) == repeated(start, 1, 2, 1)
    start, tree = applied(VISION, "once it is finished, redo 3 to 4 two extra times")
    assert steps(tree) == repeated(start, 3, 4, 2, at=6)  # "once it is finished": after the last step
    start, tree = applied(POUR, "repeat step 2 to 3 1 additional time")
    assert steps(tree) == repeated(start, 2, 3, 1)


def test_count_range_and_range_past_the_end_are_not_steps() -> None:
    r = asked(STUDY, "repeat 4 to 8 once more")  # there is no step 8: asked, never the whole plan again
    assert "step 8" in r.question.text  # type: ignore[union-attr]
    _, r = interpret(STUDY, "repeat it 2 to 3 times")  # a count range: no steps 2 to 3 copied
    from replan.refine.edits import RepeatRange
    assert not any(isinstance(e, RepeatRange) for e in r.edits)


# ----------------------------------------------------------------------------- "then carry on" after a change


def _inserted(start: BehaviorTree, at: int, ip: str, vertical: str, angle: float) -> list[tuple[str, str, float]]:
    """The start plan's (point, height, angle) with one new pose as step ``at``."""
    rows = [(lab.ip, lab.vertical, lab.angle_deg) for lab, _ in steps(start)]
    return rows[:at - 1] + [(ip, vertical, angle)] + rows[at - 1:]


def _rows(tree: BehaviorTree) -> list[tuple[str, str, float]]:
    return [(lab.ip, lab.vertical, lab.angle_deg) for lab, _ in steps(tree)]


def test_then_carry_on_after_an_insertion_asks_nothing_more() -> None:
    start, tree = applied(POUR, "insert a pose before step 2 at the left rim, tilting -20, then continue")
    assert _rows(tree) == _inserted(start, 2, "left rim", "above", -20)
    start, tree = applied(VISION, "put a touching step at the top-left corner between steps 4 and 5, then "
                                   "continue like before")
    assert _rows(tree) == _inserted(start, 5, "top-left corner", "touching", 0)
    start, tree = applied(STUDY, "after step 1 go to the center, and then keep going as usual")
    assert _rows(tree) == _inserted(start, 2, "center", "above", 0)


def test_then_carry_on_after_other_changes() -> None:
    start, tree = applied(POUR, "make step 3 last 3 seconds, then proceed as planned")
    assert [d for _, d in steps(tree)] == [2.5, 2.0, 3.0, 2.5]
    start, tree = applied(STUDY, "add a step after step 4 at the bottom-left corner, 1 s, afterwards do the rest")
    assert _rows(tree) == _inserted(start, 5, "bottom-left corner", "above", 0)
    assert steps(tree)[4][1] == 1.0


def test_carry_on_with_a_destination_or_alone_is_not_dropped() -> None:
    asked(VISION, "then continue")
    r = asked(STUDY, "add a pose after step 2 at the center, then continue differently")
    assert any("differently" in said for said in r.not_understood)
    r = asked(POUR, "move step 3 to the left rim, then carry on with the new stuff")
    assert any("new stuff" in said for said in r.not_understood)


# ----------------------------------------------------------------------------- parts of a turn, added degrees


def _angles(tree: BehaviorTree) -> list[float]:
    return [lab.angle_deg for lab, _ in steps(tree)]


def _axes(tree: BehaviorTree) -> list[str]:
    return [lab.axis for lab, _ in steps(tree)]


def test_part_of_a_turn_is_its_angle() -> None:
    start, tree = applied(VISION, "give step 2 a quarter of a turn")  # 1/4 of 360 deg
    assert _angles(tree) == [0, 90, 0, 0, 0] and _axes(tree) == _axes(start)
    start, tree = applied(VISION, "rotate steps 1 and 3 half a turn")
    assert _angles(tree) == [180, 0, 180, 0, 0]
    start, tree = applied(STUDY, "step 1 should make a quarter rotation")
    assert _angles(tree) == [90, 45, -45, 45, 90]
    start, tree = applied(STUDY, "rotate step 3 by a quarter turn")  # "by": relative, -45 + 90
    assert _angles(tree) == [0, 45, 45, 45, 90]


def test_part_of_a_turn_out_of_range_is_asked() -> None:
    r = asked(VISION, "step 5 should twist three quarters of a turn")  # 270 deg
    assert any("270" in said for said in r.not_understood) or "270" in r.question.text  # type: ignore[union-attr]


def test_added_degrees_grow_the_steps_rotation() -> None:
    _, tree = applied(STUDY, "add 30 degrees of rotation to step 3")  # -45 deg, 30 more in its direction
    assert _angles(tree) == [0, 45, -75, 45, 90]
    _, tree = applied(STUDY, "please add another 15 degrees to the turn of step 2")
    assert _angles(tree) == [0, 60, -45, 45, 90]
    start, tree = applied(POUR, "add 10 degrees of tilt to step 2")  # -45, 10 deeper; step 3 untouched
    assert _angles(tree) == [0, -55, -90, 0] and _axes(tree) == _axes(start)
    _, tree = applied(POUR, "add 5 deg to step 3 's tilt")
    assert _angles(tree) == [0, -45, -95, 0]


def test_added_degrees_without_a_direction_are_asked() -> None:
    asked(STUDY, "add 20 deg of twist to steps 2 and 3")  # +45 and -45: no common direction
    asked(VISION, "add 45 degrees to step 2")  # an unturned step: which way?


# ----------------------------------------------------------------------------- a step given its place in the order


def _moved(start: BehaviorTree, step: int, to: int) -> list[tuple[SemanticLabel, float]]:
    rows = steps(start)
    row = rows.pop(step - 1)
    rows.insert(to - 1, row)
    return rows


def test_step_given_its_place_in_the_order_moves_there() -> None:
    start, tree = applied(STUDY, "step 4 should come first")
    assert steps(tree) == _moved(start, 4, 1)
    start, tree = applied(STUDY, "move step 1 back so that it is the third one")
    assert steps(tree) == _moved(start, 1, 3)
    start, tree = applied(VISION, "do step 2 last")
    assert steps(tree) == _moved(start, 2, 5)
    start, tree = applied(POUR, "make step 3 the 2nd step")
    assert steps(tree) == _moved(start, 3, 2)
    start, tree = applied(VISION, "step 3 should be visited fourth in the order")
    assert steps(tree) == _moved(start, 3, 4)


def test_place_in_the_order_that_changes_nothing_or_is_missing_is_asked() -> None:
    asked(STUDY, "bring step 4 forward")  # how far?
    asked(STUDY, "have step 1 done seventh")  # the plan has 5 steps
    asked(POUR, "step 2 should come second")  # it already does


# ----------------------------------------------------------------------------- the touching part, by its steps


def _after(plan: str, before: str, text: str) -> tuple[BehaviorTree, Interpretation]:
    start = BACKEND.refine(example(plan, CAT).sem, before, CAT).tree
    return start, BACKEND.refine(start, text, CAT)


def test_touching_part_is_the_steps_that_touch() -> None:
    start, r = _after(STUDY, "set steps 2 to 5 to touching", "repeat the part in contact twice")
    assert r.question is None and steps(r.tree) == repeated(start, 2, 5, 1)
    start, r = _after(VISION, "set steps 3 and 4 to touching", "do the contact steps 2 more times")
    assert r.question is None and steps(r.tree) == repeated(start, 3, 4, 2)
    start, r = _after(VISION, "set steps 3 and 4 to touching", "the part where it touches should be slower")
    assert r.question is None
    before, after = [d for _, d in steps(start)], [d for _, d in steps(r.tree)]
    assert after[2] > before[2] and after[3] > before[3] and after[:2] == before[:2] and after[4] == before[4]
    start, r = _after(STUDY, "make steps 1 to 3 touch", "loop the touching section until it has run 3 times")
    assert r.question is None and steps(r.tree) == repeated(start, 1, 3, 2)


def test_touching_part_the_plan_does_not_have_is_not_steps() -> None:
    from replan.refine.edits import RepeatRange
    _, r = interpret(STUDY, "repeat the touching part twice")  # no step touches: no stretch to repeat
    assert not any(isinstance(e, RepeatRange) for e in r.edits)
