"""Session 7, second wave: silent errors of the cleaning (and pouring) reader, fixed at their cause.
Every sentence is our own (never a paraphrase suite's sentence or a light rewording of one).
Expectations come from the start plans' labels and durations (replan examples, listed in interp_cases.py) and
from what the sentence plainly asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, durations, interpret, labels, trajectory
from replan.bt import BehaviorTree
from replan.refine.interpreter.text import normalize


def _stiffness(tree: BehaviorTree) -> str:
    return trajectory(tree).stiffness


# --- stiffness named as the cause of damage: a softer arm, the steps where they are --------------------------------


@pytest.mark.parametrize("text", [
    "the arm is way too stiff, it could damage the tray",
    "it is too rigid, it will scratch the tray",
    "honestly the robot is far too stiff and it is going to break the tray",
])
def test_stiffness_said_as_the_cause_of_damage_softens_the_arm(text: str) -> None:
    sem, tree = applied(VISION, text)
    assert _stiffness(tree) == "low"
    assert labels(tree) == labels(sem)  # steps 3 and 5 stay below: no depth was complained about
    assert durations(tree) == durations(sem)


def test_damage_said_with_pressing_keeps_the_pressing_reading() -> None:
    _, tree = applied(VISION, "it presses so hard it will crack the tray")
    assert [label.vertical for label in labels(tree)] == ["above", "above", "touching", "above", "touching"]


def test_stiffness_said_with_a_word_of_depth_keeps_the_pressing_reading() -> None:
    _, tree = applied(VISION, "it is much too rigid and it keeps digging the sponge into the tray")
    assert [label.vertical for label in labels(tree)] == ["above", "above", "touching", "above", "touching"]


# --- "by N instead of M" where M is the step's present angle: the angle it should have -----------------------------


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    (STUDY, "rotate step 4 by 20 degrees instead of 45", 4, 20.0),
    (STUDY, "step 5 should turn by 60 rather than 90", 5, 60.0),
    (STUDY, "please turn step 3 by 15 not 45 degrees", 3, -15.0),  # its present angle is -45: the sign stays
    (POUR, "tilt step 3 by 70 degrees instead of 90", 3, -70.0),
])
def test_by_a_value_instead_of_the_present_angle_sets_the_angle(plan: str, text: str, step: int,
                                                                  angle: float) -> None:
    sem, tree = applied(plan, text)
    before, after = labels(sem), labels(tree)
    assert after[step - 1].angle_deg == angle
    assert after[step - 1].ip == before[step - 1].ip
    assert [a for k, a in enumerate(after, start=1) if k != step] == \
        [b for k, b in enumerate(before, start=1) if k != step]


def test_by_a_value_alone_still_turns_further() -> None:
    _, tree = applied(STUDY, "turn step 4 by 30 degrees")
    assert labels(tree)[3].angle_deg == 75.0  # 45 + 30: no old value said, the amount is added


# --- a step said by an ordinal without its noun as the topic, or by a synonym of "first" ---------------------------


@pytest.mark.parametrize(("text", "step", "seconds"), [
    ("the fourth: four seconds", 4, 4.0),
    ("the second - 1.5 seconds please", 2, 1.5),
    ("and the third: make it last 3 seconds", 3, 3.0),
    ("the opening move should take four seconds", 1, 4.0),
    ("I would like the initial step to last 3.5 seconds", 1, 3.5),
    ("the starting movement must take 4 seconds", 1, 4.0),
])
def test_a_step_said_by_a_topic_ordinal_or_a_word_of_first_gets_the_time(text: str, step: int,
                                                                          seconds: float) -> None:
    sem, tree = applied(VISION, text)
    before, after = durations(sem), durations(tree)
    assert after[step - 1] == seconds
    assert [d for k, d in enumerate(after, start=1) if k != step] == \
        [d for k, d in enumerate(before, start=1) if k != step]


def test_two_topic_ordinals_each_get_their_own_value() -> None:
    sem, tree = applied(VISION, "the second: 3 seconds, and the fifth: 1 second")
    assert durations(tree) == [durations(sem)[0], 3.0, *durations(sem)[2:4], 1.0]


def test_the_starting_position_is_not_the_first_step() -> None:
    assert "step 1" not in normalize("go back to the starting position at the end")


# --- "less" with an adjective: the comparative of its opposite -------------------------------------------------------


@pytest.mark.parametrize(("text", "step", "longer"), [
    ("step 4 should be less long", 4, False),
    ("make the third move less slow please", 3, False),
    ("step 5 ought to be less quick", 5, True),
    ("I would like step 2 to go less fast", 2, True),
])
def test_less_with_an_adjective_of_time_is_the_opposite_comparative(text: str, step: int, longer: bool) -> None:
    sem, tree = applied(STUDY, text)
    before, after = durations(sem), durations(tree)
    assert (after[step - 1] > before[step - 1]) if longer else (after[step - 1] < before[step - 1])
    assert [d for k, d in enumerate(after, start=1) if k != step] == \
        [d for k, d in enumerate(before, start=1) if k != step]


def test_two_steps_one_longer_one_less_long() -> None:
    sem, tree = applied(VISION, "step 2 needs more time but step 4 should be less long")
    before, after = durations(sem), durations(tree)
    assert after[1] > before[1] and after[3] < before[3]
    assert [after[0], after[2], after[4]] == [before[0], before[2], before[4]]


def test_less_stiff_softens_and_no_less_long_is_not_shorter() -> None:
    assert _stiffness(applied(VISION, "please make the arm less stiff")[1]) == "low"
    sem, r = interpret(STUDY, "step 5 should take no less long than step 4")
    assert r.question is not None or durations(r.tree)[4] >= durations(sem)[4]


# --- a check of the held object "before the wiping": the task named as a time, not a wish to wipe -----------------


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "check that it holds the sponge before the wiping"),
    (VISION, "before it begins to clean, verify the gripper still holds the sponge"),
    (VISION, "make sure the sponge is in the gripper before it starts cleaning"),
    (POUR, "before it starts pouring, make sure it is still holding the jug"),
])
def test_a_held_check_before_the_task_adds_only_the_check(plan: str, text: str) -> None:
    sem, r = interpret(plan, text)
    assert r.question is None and r.refusal is None, r.question
    assert len(r.edits) == 1 and type(r.edits[0]).__name__ == "AddCondition", r.descriptions
    assert labels(r.tree) == labels(sem) and _stiffness(r.tree) == _stiffness(sem)
    assert len(r.tree.root.children) == len(sem.root.children) + 1


@pytest.mark.parametrize("text", [
    "after the wiping, check that it is holding the sponge",  # after the task: not where the check goes
    "check that it holds the sponge before step 3",
])
def test_a_held_check_at_another_time_asks(text: str) -> None:
    _, r = interpret(VISION, text)
    assert r.question is not None and not r.edits


# --- "a multiple of what it is now" after a verb of time: the step's time, not a repetition -----------------------


@pytest.mark.parametrize(("text", "step", "factor"), [
    ("lengthen step 2 to three times what it is", 2, 3.0),
    ("shorten step 4 to half what it is", 4, 0.5),
    ("step 5 should take double what it takes now", 5, 2.0),
    ("please stretch the third step to twice what it is at the moment", 3, 2.0),
])
def test_a_multiple_of_what_it_is_after_a_verb_of_time_scales_the_time(text: str, step: int,
                                                                        factor: float) -> None:
    sem, tree = applied(STUDY, text)
    before, after = durations(sem), durations(tree)
    assert len(after) == len(before)  # nothing repeated
    assert after[step - 1] == pytest.approx(before[step - 1] * factor)
    assert [d for k, d in enumerate(after, start=1) if k != step] == \
        [d for k, d in enumerate(before, start=1) if k != step]


def test_run_twice_is_still_a_repetition() -> None:
    sem, tree = applied(STUDY, "run step 1 twice")
    assert len(durations(tree)) == len(durations(sem)) + 1
