"""Session 7: path edits and repetition (replan.refine.interpreter.path_edits and the wiping count).

Every sentence here is our own (not a paraphrase suite's sentence nor a light rewording of one).
Expectations come from the start plans' labels and durations (replan examples, listed in
interp_cases.py) and from what each sentence plainly asks, never from the interpreter."""

from __future__ import annotations

from interp_cases import BACKEND, CAT, POUR, STUDY, VISION, durations, repeated, start_plan, steps
from interp_cases import asked as _asked
from interp_cases import labels as _labels
from replan.bt import BehaviorTree
from replan.examples import example
from replan.refine.interpreter.backend import Interpretation


# this file's own interpret/applied: they may start from a given plan (one edited before) instead of the example
def _refine(plan: str, text: str, start: BehaviorTree | None = None) -> tuple[BehaviorTree, Interpretation]:
    start = start if start is not None else start_plan(plan)
    return start, BACKEND.refine(start, text, CAT)


def _applied(plan: str, text: str, start: BehaviorTree | None = None) -> tuple[BehaviorTree, BehaviorTree]:
    start, r = _refine(plan, text, start)
    assert r.question is None and r.refusal is None and r.edits, (r.question, r.refusal, r.not_understood)
    return start, r.tree


# ----------------------------------------------------------------------------- step lists in notation


def test_dotted_range_is_every_step_of_it() -> None:
    _, tree = _applied(VISION, "touching for tp3..tp5")
    assert [lab.vertical for lab in _labels(tree)] == ["above", "above", "touching", "touching", "touching"]
    _start, tree = _applied(STUDY, "TP2..TP4: rotation 0 deg")
    assert [lab.angle_deg for lab in _labels(tree)] == [0, 0, 0, 0, 90]


def test_slash_list_is_each_step() -> None:
    start, tree = _applied(VISION, "TP1/TP2 should go slower")
    before, after = durations(start), durations(tree)
    assert after[0] > before[0] and after[1] > before[1] and after[2:] == before[2:]


# ----------------------------------------------------------------------------- values distributed over steps


def test_list_of_durations_goes_one_each_in_order() -> None:
    _, tree = _applied(VISION, "timings 1, 2, 3 s for steps 1 to 3")
    assert durations(tree) == [1.0, 2.0, 3.0, 1.6, 1.8]
    _, tree = _applied(VISION, "make steps 4 and 5 take 3 and 1 seconds")
    assert durations(tree) == [2.0, 2.2, 1.6, 3.0, 1.0]
    _, tree = _applied(POUR, "steps 2-3: 1 s, 3 s")
    assert durations(tree) == [2.5, 1.0, 3.0, 2.5]


def test_list_of_angles_goes_one_each_in_order() -> None:
    _, tree = _applied(POUR, "set the tilts of steps 2 and 3 to -30 and -60 degrees")
    assert [lab.angle_deg for lab in _labels(tree)] == [0, -30, -60, 0]


def test_a_value_the_step_already_has_is_no_gap() -> None:
    _, tree = _applied(VISION, "durations -> 2, 3, 1, 1 s (TP1..TP4)")  # step 1 already takes 2 s
    assert durations(tree) == [2.0, 3.0, 1.0, 1.0, 1.8]


def test_fewer_values_than_steps_is_asked() -> None:
    r = _asked(VISION, "durations 2, 3 s for steps 1 to 3")
    assert "which value goes to which step" in r.question.text  # type: ignore[union-attr]
    assert len(r.question.alternatives) == 2  # type: ignore[union-attr]
    start = example(VISION, CAT).sem
    picked = BACKEND.refine(start, r.question.alternatives[0], CAT)  # type: ignore[union-attr]
    assert picked.question is None and durations(picked.tree) == [2.0, 3.0, 1.6, 1.6, 1.8]


# ----------------------------------------------------------------------------- a stretch named by its ends


def test_stretch_between_two_points_with_a_count() -> None:
    start, tree = _applied(VISION, "do the bottom left to center stretch 2 more times")
    assert steps(tree) == repeated(start, 2, 3, 2)
    start, tree = _applied(VISION, "the bit from the center to the top edge, three times")
    assert steps(tree) == repeated(start, 3, 5, 2)
    start, tree = _applied(STUDY, "repeat the part from the top right corner to the right edge twice")
    assert steps(tree) == repeated(start, 3, 5, 1)


def test_stretch_through_three_points() -> None:
    start, tree = _applied(STUDY, "the top-left to top-right to left-edge part, two times")
    assert steps(tree) == repeated(start, 2, 4, 1)  # top-left is visited twice; the chain names steps 2-4


def test_one_point_twice_in_a_row() -> None:
    start, tree = _applied(VISION, "do the center point twice in a row")
    assert steps(tree) == repeated(start, 3, 3, 1)
    start, tree = _applied(STUDY, "the right edge, 3 times in a row")
    assert steps(tree) == repeated(start, 5, 5, 2)


def test_stretch_without_a_count_is_not_a_repetition() -> None:
    start, r = _refine(VISION, "the left edge to top edge stroke should be slower")
    assert len(_labels(r.tree)) == len(_labels(start))


def test_point_visited_twice_is_not_guessed() -> None:
    _start, r = _refine(STUDY, "the top left corner twice in a row")  # steps 1 and 2 are both there
    assert not any("read 'the top left corner' as" in d for d in r.descriptions)


# ----------------------------------------------------------------------------- starting over


def test_start_over_is_the_whole_task_once_more() -> None:
    start, tree = _applied(VISION, "once it is finished, start again from the top")
    assert steps(tree) == steps(start) * 2
    start, tree = _applied(POUR, "start over from the beginning 2 times")
    assert steps(tree) == steps(start) * 3


def test_a_numbered_round_of_the_task() -> None:
    from replan.bt import Repeat
    _start, tree = _applied(STUDY, "give it a third round of wiping")
    assert isinstance(tree.node_at(tree.trajectories()[0][0][:-1]), Repeat)
    assert tree.node_at(tree.trajectories()[0][0][:-1]).num_cycles == 3


def test_start_from_a_place_is_no_repetition() -> None:
    _start, r = _refine(VISION, "start from the center")
    assert not any("once more" in d for d in r.descriptions)


# ----------------------------------------------------------------------------- positions of new steps


def test_between_a_step_and_the_last_step() -> None:
    start, tree = _applied(VISION, "between step 4 and the last step, add a stop at the center")
    labels = _labels(tree)
    assert len(labels) == 6 and labels[4].ip == "center" and labels[5] == _labels(start)[4]


def test_between_the_first_step_and_a_step() -> None:
    start, tree = _applied(VISION, "between the first step and step 2, insert a stop at the top left corner")
    labels = _labels(tree)
    assert labels[1].ip == "top-left corner" and labels[0] == _labels(start)[0] and labels[2] == _labels(start)[1]


def test_one_more_step_with_its_fields() -> None:
    _start, tree = _applied(VISION, "after step 2 one more: center, touching, 1 s")
    labels = _labels(tree)
    assert len(labels) == 6 and (labels[2].ip, labels[2].vertical) == ("center", "touching")
    assert durations(tree)[2] == 1.0


def test_new_step_without_a_point_stays_where_the_arm_is() -> None:
    start, tree = _applied(VISION, "add one more pose between steps 3 and 4, turned 30 degrees")
    labels = _labels(tree)
    assert len(labels) == 6 and (labels[3].ip, labels[3].angle_deg) == ("center", 30)
    assert labels[4] == _labels(start)[3]
    start, tree = _applied(POUR, "add a new step after step 2, tilted -60")
    labels = _labels(tree)
    assert [lab.angle_deg for lab in labels] == [0, -45, -60, -90, 0] and labels[2].ip == "right rim"


def test_new_step_with_nothing_said_is_not_invented() -> None:
    _, r = _refine(VISION, "add a new step after step 2")
    assert not r.edits


# ----------------------------------------------------------------------------- order, point changes, copies


def test_reorder_so_a_step_comes_before_or_after() -> None:
    start, tree = _applied(VISION, "rearrange the steps so that step 4 comes after step 5")
    s = _labels(start)
    assert _labels(tree) == [s[0], s[1], s[2], s[4], s[3]]
    start, tree = _applied(POUR, "reorder so step 3 goes before step 2")
    s = _labels(start)
    assert _labels(tree) == [s[0], s[2], s[1], s[3]]


def test_switch_over_to_a_point_changes_the_point() -> None:
    start, tree = _applied(VISION, "step 4/step 5 switch over to the center")
    assert [lab.ip for lab in _labels(tree)][3:] == ["center", "center"]
    assert [lab.vertical for lab in _labels(tree)] == [lab.vertical for lab in _labels(start)]
    start, tree = _applied(POUR, "step 2/step 3 switch the point to the left rim")
    assert [lab.ip for lab in _labels(tree)] == ["left rim"] * 4
    assert [lab.angle_deg for lab in _labels(tree)] == [0, -45, -90, 0]


def test_switch_of_two_steps_is_still_a_swap() -> None:
    start, tree = _applied(VISION, "switch steps 2 and 3")
    s = _labels(start)
    assert _labels(tree) == [s[0], s[2], s[1], s[3], s[4]]


def test_the_copy_goes_where_the_second_clause_puts_it() -> None:
    start, tree = _applied(VISION, "copy step 1 and put the copy at the end")
    assert steps(tree) == steps(start) + [steps(start)[0]]
    start, tree = _applied(VISION, "duplicate step 3 and insert the duplicate before step 2")
    p = steps(start)
    assert steps(tree) == [p[0], p[2], p[1], p[2], p[3], p[4]]


# ----------------------------------------------------------------------------- repetitions of the pour


def test_pour_again_with_the_tilt_back_between() -> None:
    _, tree = _applied(POUR, "pour two times and tip the jug back upright between the pours")
    assert [(lab.ip, lab.angle_deg) for lab in _labels(tree)] == [
        ("left rim", 0), ("right rim", -45), ("right rim", -90), ("left rim", 0),
        ("right rim", -45), ("right rim", -90), ("left rim", 0)]
    _start, tree2 = _applied(POUR, "pour, bring it back up, then pour once more")
    assert [(lab.ip, lab.angle_deg) for lab in _labels(tree2)] == [(lab.ip, lab.angle_deg) for lab in _labels(tree)]


def test_tilt_down_again_before_the_tilt_back() -> None:
    _start, tree = _applied(POUR, "tilt down three times before bringing it back")
    assert [lab.angle_deg for lab in _labels(tree)] == [0, -45, -90, -45, -90, -45, -90, 0]


def test_plain_pour_twice_is_unchanged() -> None:
    _start, r = _refine(POUR, "pour twice")
    assert not any("tilt back" in d for d in r.descriptions)


# ----------------------------------------------------------------------------- the wiping N more times


def test_wiping_n_more_times_on_a_plan_that_wipes() -> None:
    _start, contact = _applied(VISION, "make every step after the first touch the tray")
    _, tree = _applied(VISION, "scrub that three more times", contact)
    assert steps(tree) == repeated(contact, 2, 5, 3)
    _, tree = _applied(VISION, "wipe it once more", contact)
    assert steps(tree) == repeated(contact, 2, 5, 1)


# ----------------------------------------------------------------------------- the approach said to run once


def test_count_with_the_approach_once_repeats_the_rest() -> None:
    start, contact = _applied(VISION, "make every step after the first touch the tray")
    _, tree = _applied(VISION, "three times through the scrubbing, the first step just once", contact)
    assert steps(tree) == repeated(contact, 2, 5, 2)
    start, tree = _applied(POUR, "pour 2 times but the approach only once")
    assert steps(tree) == repeated(start, 2, 4, 1)


def test_approach_once_without_a_count_is_not_a_repetition() -> None:
    _, r = _refine(VISION, "the approach only once")
    assert not r.edits


# ----------------------------------------------------------------------------- a reading that changes nothing


def test_a_reading_that_changes_nothing_is_asked_not_failed() -> None:
    r = _asked(STUDY, "the sponge should hover above the tray the whole time")  # every study step is above
    assert "leaves the plan as it is" in r.question.text  # type: ignore[union-attr]
    r = _asked(POUR, "tip the jug back upright at the end")  # the plan already ends upright where it started
    assert "leaves the plan as it is" in r.question.text  # type: ignore[union-attr]
    assert r.question.alternatives  # type: ignore[union-attr]


def test_a_judgement_alone_is_still_no_question() -> None:
    _, r = _refine(VISION, "that looks fine")
    assert r.question is None and not r.edits


# ----------------------------------------------------------------------------- a new step's position number


def test_new_step_at_a_position_with_a_tilt_is_not_asked() -> None:
    start, tree = _applied(POUR, "add a fifth pose: right rim, above, tilting -20, 2 s")
    labels = _labels(tree)
    assert len(labels) == 5 and (labels[4].ip, labels[4].angle_deg) == ("right rim", -20)
    assert labels[:4] == _labels(start)


# ----------------------------------------------------------------------------- the effect check reads the notation


def test_effect_check_reads_ranges_and_slash_lists() -> None:
    from replan.refine.effects import asked
    assert asked("make TP2..TP4 slower").steps == (2, 3, 4)
    assert asked("tp1/tp3 should be faster").steps == (1, 3)


# ----------------------------------------------------------------------------- the run order narrated


def test_a_stretch_narrated_again_runs_once_more_right_after() -> None:
    start, tree = _applied(VISION, "steps 2 and 3 then those again, then continue with the rest")
    assert steps(tree) == repeated(start, 2, 3, 1)
    start, tree = _applied(STUDY, "do step 4 then step 4 again")
    assert steps(tree) == repeated(start, 4, 4, 1)
    start, tree = _applied(POUR, "run steps 2 to 3, then them once more, then finish as usual")
    assert steps(tree) == repeated(start, 2, 3, 1)


def test_a_different_stretch_after_is_no_repetition() -> None:
    from replan.refine.edits import RepeatNodes, RepeatRange
    _, r = _refine(VISION, "steps 1 to 3, then step 5")
    assert not any(isinstance(e, RepeatNodes | RepeatRange) for e in r.edits)


# ----------------------------------------------------------------------------- an explicit copy is exact


def test_a_copy_of_steps_is_said_exactly() -> None:
    from replan.refine.interpreter.path_edits import exact_copy
    assert exact_copy("duplicate step 3 right after itself")
    assert exact_copy("make a copy of steps 2 to 3 at the end")
    assert not exact_copy("pour a bit more")


# ----------------------------------------------------------------------------- multiplicative number words


def test_a_multiplicative_word_over_a_steps_time() -> None:
    _, tree = _applied(POUR, "triple the time of step 2")
    assert durations(tree) == [2.5, 6.0, 2.0, 2.5]
    _, tree = _applied(VISION, "give step 4 double its current duration")
    assert durations(tree) == [2.0, 2.2, 1.6, 3.2, 1.8]
    _, tree = _applied(STUDY, "give steps 1 to 2 treble their time")
    assert durations(tree) == [6.0, 4.5, 2.0, 2.0, 2.0]


def test_doubling_the_water_is_no_time_factor() -> None:
    _, r = _refine(POUR, "double the water")
    assert not any("factor of the time" in d for d in r.descriptions)


def test_going_over_the_surface_is_no_start_over() -> None:
    _, contact = _applied(VISION, "make every step after the first touch the tray")
    _, r = _refine(VISION, "go over it twice", contact)
    assert not any("whole task once more" in d for d in r.descriptions)


# ----------------------------------------------------------------------------- third sentences of some causes


def test_more_sentences_of_the_same_causes() -> None:
    start, tree = _applied(STUDY, "two times in all please, step 1 just once")  # the approach once
    assert steps(tree) == repeated(start, 2, 5, 1)
    start, tree = _applied(STUDY, "between the last step and step 4, add a stop at the center")
    assert [lab.ip for lab in _labels(tree)][3:] == ["left-edge mid point", "center", "right-edge mid point"]
    start, tree = _applied(STUDY, "reorder the poses so that step 1 is after step 2")
    s = _labels(start)
    assert _labels(tree) == [s[1], s[0], s[2], s[3], s[4]]
    start, tree = _applied(STUDY, "clone step 5 and put the clone at the beginning")
    assert steps(tree) == [steps(start)[4], *steps(start)]
    start, tree = _applied(STUDY, "add a sixth pose: center, touching, rotation 30 deg")
    assert (_labels(tree)[5].ip, _labels(tree)[5].vertical, _labels(tree)[5].angle_deg) == ("center", "touching", 30)
    _, contact = _applied(STUDY, "make steps 2 to 5 touch the tray")
    _, tree = _applied(STUDY, "wipe it 2 more times", contact)
    assert steps(tree) == repeated(contact, 2, 5, 2)
