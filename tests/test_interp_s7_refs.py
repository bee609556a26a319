"""Session 7, relative references: steps named by their place in the plan, beside the last change,
by what they have in common with another step, or by a generic place noun that the plan settles.
Each cause is tested on sentences of our own (never the paraphrase suite's sentences nor light
rewordings of them). Expectations come from the start plans' labels and durations (replan
examples) and from what the sentence plainly asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import (
    POUR,
    POUR_VISION,
    STUDY,
    VISION,
    applied_in_session,
    durations,
    labels,
    not_applied_in_session,
    session_outcome,
)
from replan.bt import BehaviorTree
from replan.refine.backend import OutcomeKind

# ------------------------------------------------- the last change again, on a step named by its position


def test_the_same_for_the_final_one_repeats_the_last_change_on_the_last_step() -> None:
    start, tree = applied_in_session(VISION, "make step 2 touch the tray", "same for the final one")
    before, after = labels(start), labels(tree)
    assert after[4].vertical == "touching" and after[1].vertical == "touching"
    assert after[4].ip == before[4].ip and [after[k] for k in (0, 2, 3)] == [before[k] for k in (0, 2, 3)]


def test_the_closing_move_as_well_repeats_a_set_duration() -> None:
    start, tree = applied_in_session(POUR, "give step 2 four seconds", "and the closing move as well")
    assert durations(tree) == [2.5, 4.0, 2.0, 4.0]
    assert labels(tree) == labels(start)


def test_the_following_pose_too_repeats_a_turn_on_the_step_after_the_change() -> None:
    start, tree = applied_in_session(STUDY, "turn step 3 to 0 degrees", "now the following pose as well")
    before, after = labels(start), labels(tree)
    assert (after[2].angle_deg, after[3].angle_deg) == (0, 0)
    assert [after[k] for k in (0, 1, 4)] == [before[k] for k in (0, 1, 4)]


def test_the_preceding_one_repeats_a_relative_slowdown() -> None:
    start, tree = applied_in_session(POUR, "make step 4 slower", "do the same to the preceding one")
    d0, d = durations(start), durations(tree)
    assert d[2] > d0[2] and d[3] > d0[3] and d[:2] == d0[:2]


def test_the_second_to_last_step_is_the_one_before_the_last() -> None:
    _, tree = applied_in_session(VISION, "make step 1 take 3 seconds", "same thing for the second to last step")
    assert durations(tree) == [3.0, 2.2, 1.6, 3.0, 1.8]


def test_a_correction_to_the_step_before_the_changed_one_moves_the_change() -> None:
    _, tree = applied_in_session(STUDY, "make step 3 take 4 seconds", "no, not that one, the one before it")
    assert durations(tree) == [2.0, 4.0, 2.0, 2.0, 2.0]


def test_a_position_with_no_earlier_change_is_not_applied() -> None:
    not_applied_in_session(VISION, "same for the final one")


def test_the_next_one_past_the_end_of_the_plan_is_not_applied() -> None:
    not_applied_in_session(VISION, "make step 5 take 3 seconds", "same for the next one")


def test_a_position_with_its_own_change_keeps_its_own_reading() -> None:
    start, tree = applied_in_session(POUR, "make step 2 take 3 seconds", "make the last one faster too")
    d0, d = durations(start), durations(tree)
    assert d[3] < d0[3] and d[2] == d0[2] and d[0] == d0[0]


# ------------------------------------------- a step compared with another step, named any way the plan allows


def _one(plan: str, text: str) -> tuple[BehaviorTree, BehaviorTree]:
    return applied_in_session(plan, text)


def test_the_same_time_another_step_has_copies_its_duration() -> None:
    start, tree = _one(VISION, "give step 3 the same time step 1 has")
    assert durations(tree) == [2.0, 2.2, 2.0, 1.6, 1.8] and labels(tree) == labels(start)


def test_as_long_as_the_one_before_it_is_the_neighbour_of_the_step_named() -> None:
    _, tree = _one(VISION, "let step 3 last as long as the one before it")
    assert durations(tree) == [2.0, 2.2, 2.2, 1.6, 1.8]


def test_as_long_as_the_last_step_does_is_an_equative_not_a_condition() -> None:
    _, tree = _one(VISION, "step 1 should take as long as the last step does")
    assert durations(tree) == [1.8, 2.2, 1.6, 1.6, 1.8]


def test_where_another_step_is_is_that_step_s_place() -> None:
    start, tree = _one(VISION, "send step 2 to where the final step is")
    before, after = labels(start), labels(tree)
    assert after[1].ip == before[4].ip and after[1].vertical == before[1].vertical
    assert [after[k] for k in (0, 2, 3, 4)] == [before[k] for k in (0, 2, 3, 4)]


def test_moving_a_step_where_another_is_stays_a_question_of_place_or_order() -> None:
    not_applied_in_session(STUDY, "shift step 3 where step 1 is")


def test_the_angle_of_another_step_is_copied() -> None:
    start, tree = _one(POUR, "give step 2 the angle of step 3")
    before, after = labels(start), labels(tree)
    assert after[1].angle_deg == before[2].angle_deg and after[1].ip == before[1].ip


def test_the_step_after_it_with_two_steps_named_is_not_guessed() -> None:
    not_applied_in_session(VISION, "make steps 2 and 4 take as long as the step after it")


def test_as_long_as_with_a_clause_about_an_object_stays_a_condition() -> None:
    start, _, out = session_outcome(VISION, "keep wiping as long as the sponge is held")
    assert durations(out.tree) == durations(start)  # no step's time was copied from anything


# ---------------------------------------------------------- a generic place noun that the plan settles


def test_the_edge_where_the_motion_started_is_the_first_step_s_edge() -> None:
    start, tree = _one(VISION, "at the end, return to the edge where you started")
    after = labels(tree)
    assert len(after) == 6 and after[5].ip == labels(start)[0].ip == "right-edge mid point"
    assert after[:5] == labels(start)


def test_the_corner_a_named_step_leaves_is_the_corner_it_is_at() -> None:
    start, tree = _one(STUDY, "step 3 should go to the center rather than the corner")
    before, after = labels(start), labels(tree)
    assert after[2].ip == "center" and [after[k] for k in (0, 1, 3, 4)] == [before[k] for k in (0, 1, 3, 4)]


def test_the_rim_a_named_step_is_under_is_the_rim_it_is_at() -> None:
    start, tree = _one(POUR_VISION, "step 2 sits under the rim, lift it up")
    before, after = labels(start), labels(tree)
    assert (after[1].ip, after[1].vertical, after[1].angle_deg) == (before[1].ip, "above", before[1].angle_deg)
    assert [after[k] for k in (0, 2)] == [before[k] for k in (0, 2)]


def test_steps_named_by_the_kind_of_their_place_are_the_steps_there() -> None:
    start, tree = _one(VISION, "the three edge steps should turn 30 degrees")
    assert [label.angle_deg for label in labels(tree)] == [30, 0, 0, 30, 30]
    start, tree = _one(STUDY, "the corner steps should be slower")
    d0, d = durations(start), durations(tree)
    assert all(d[k] > d0[k] for k in (0, 1, 2)) and d[3:] == d0[3:]


def test_a_count_the_plan_does_not_have_is_not_guessed() -> None:
    not_applied_in_session(VISION, "both edge poses should be touching")  # three steps are at edges


def test_a_generic_place_as_a_destination_still_asks_which() -> None:
    out = not_applied_in_session(STUDY, "move step 2 to the corner")
    assert out.question is not None and len(out.question.alternatives) == 4


def test_the_corner_you_started_at_when_the_start_is_no_corner_asks() -> None:
    not_applied_in_session(VISION, "go back to the corner you started at")  # step 1 is at an edge


# ------------------------------------------------------------------- a step described by what happens there


def test_whichever_step_sits_halfway_along_an_edge_is_the_step_at_its_mid_point() -> None:
    _, tree = _one(VISION, "whichever pose sits halfway along the top edge should take 3 seconds")
    assert durations(tree) == [2.0, 2.2, 1.6, 1.6, 3.0]


def test_whatever_step_is_at_a_point_is_that_step() -> None:
    start, tree = _one(VISION, "whatever pose is at the center, make it slower")
    d0, d = durations(start), durations(tree)
    assert d[2] > d0[2] and [d[k] for k in (0, 1, 3, 4)] == [d0[k] for k in (0, 1, 3, 4)]


def test_the_step_where_the_jug_begins_to_tilt_is_the_first_tilting_step() -> None:
    _, tree = _one(POUR, "the move where it begins to tilt should take 3 seconds")
    assert durations(tree) == [2.5, 3.0, 2.0, 2.5]


def test_where_it_starts_tilting_in_a_plan_that_never_tilts_is_not_guessed() -> None:
    _, _, out = session_outcome(STUDY, "the step where it starts tilting should take 3 seconds")
    assert out.kind is not OutcomeKind.APPLIED or durations(out.tree).count(3.0) != 1


# ----------------------------------------------------- one of several visits of a point, picked by its order


def test_the_latter_of_the_two_steps_at_a_point_is_its_last_visit() -> None:
    _, tree = _one(POUR, "of the two left rim poses, make the latter one take 4 seconds")
    assert durations(tree) == [2.5, 2.0, 2.0, 4.0]


def test_the_first_time_a_recurring_point_comes_up_is_its_first_visit() -> None:
    _, tree = _one(POUR, "the right rim shows up two times, the first time should take 3 seconds")
    assert durations(tree) == [2.5, 3.0, 2.0, 2.5]


def test_the_second_visit_to_a_point_is_that_step() -> None:
    _, tree = _one(STUDY, "the second visit to the top left corner should take 3 seconds")
    assert durations(tree) == [2.0, 3.0, 2.0, 2.0, 2.0]


def test_of_two_steps_named_by_number_the_earlier_one_is_the_first() -> None:
    start, tree = _one(VISION, "of steps 2 and 4, make the earlier one touch the tray")
    before, after = labels(start), labels(tree)
    assert after[1].vertical == "touching" and after[3] == before[3]


def test_a_recurrence_the_plan_does_not_have_is_asked() -> None:
    out = not_applied_in_session(POUR, "the right rim comes up three times; the second time should take 3 seconds")
    assert out.question is not None and "2 times" in out.question.text


def test_a_count_of_steps_at_a_point_the_plan_does_not_have_is_asked() -> None:
    out = not_applied_in_session(VISION, "of the two center steps, make the first one touch")
    assert out.question is not None and "1 step at the center" in out.question.text


# ------------------------------------------ more of the last change, on its step ("a bit further than that")


def test_a_bit_further_than_that_after_a_tilt_deepens_that_step_s_tilt() -> None:
    start, tree = applied_in_session(POUR, "tilt step 2 to -30", "a bit further than that")
    before, after = labels(start), labels(tree)
    assert abs(after[1].angle_deg) > 30 and [after[k] for k in (0, 2, 3)] == [before[k] for k in (0, 2, 3)]


def test_slightly_further_than_before_after_a_shallower_pour_deepens_it_again() -> None:
    start, tree = applied_in_session(POUR, "make step 3 tilt to -60", "slightly further than before")
    assert 60 < abs(labels(tree)[2].angle_deg) <= 90 and durations(tree) == durations(start)


def test_even_longer_still_after_a_slowdown_slows_that_step_again() -> None:
    start, tree = applied_in_session(VISION, "make step 3 take longer", "even longer still")
    d0, d = durations(start), durations(tree)
    assert d[2] > 1.5 * d0[2] and [d[k] for k in (0, 1, 3, 4)] == [d0[k] for k in (0, 1, 3, 4)]


def test_further_after_a_change_of_place_is_not_guessed() -> None:
    not_applied_in_session(VISION, "move step 2 to the center", "a little further")


def test_further_with_no_earlier_change_is_not_guessed() -> None:
    not_applied_in_session(VISION, "a bit further than that")


# ------------------------------------------------ one mechanism for "the same for X", however X is named


@pytest.mark.parametrize("again", ["do the same for step 4", "and the next one too", "same for the following pose",
                                   "now the final one as well"])
def test_every_way_of_asking_for_the_same_again_repeats_the_change_from_the_plans(again: str) -> None:
    _, _, out = session_outcome(VISION, "make step 3 take 2.5 seconds", again)
    assert out.kind is OutcomeKind.APPLIED
    k = 5 if "final" in again else 4
    assert durations(out.tree)[k - 1] == 2.5 and durations(out.tree)[2] == 2.5
    assert any("the last change repeated" in m for m in out.messages)  # read from the two plans, not re-said
