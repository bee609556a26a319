"""Readings that come from how a clause's parts combine: gapping, definite descriptions of steps,
the scope of positions and negation, measure phrases, the verb that gentleness qualifies, step
pronouns without an antecedent. Sentences of our own (not in the paraphrase suite); expectations
from the start plan's labels and durations, never from the interpreter."""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.edits import RepeatRange
from replan.refine.interpreter import InterpreterBackend

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()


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


def _asked(plan: str, text: str) -> None:
    start = example(plan, CAT).sem
    r = BACKEND.refine(start, text, CAT)
    assert r.question is not None and r.edits == () and r.tree == start


def _only(start: BehaviorTree, out: BehaviorTree, changed: set[int]) -> None:
    """Steps outside ``changed`` (1-based) keep label and duration."""
    a, b = _labels(start), _labels(out)
    assert len(a) == len(b)
    for k in range(len(a)):
        if k + 1 not in changed:
            assert (a[k], _durations(start)[k]) == (b[k], _durations(out)[k]), k + 1


# ----------------------------------------------------------------------------- gapping


def test_each_step_of_a_gapped_coordination_gets_its_own_angle() -> None:
    start, out = _applied("cleaning-user-study", "turn step 2 to 30 degrees and step 4 to minus 20 degrees")
    b = _labels(out)
    assert (b[1].angle_deg, b[3].angle_deg) == (30, -20)
    _only(start, out, {2, 4})


def test_numbers_of_a_step_list_are_not_values() -> None:
    start, out = _applied("cleaning-user-study", "make step 2 and step 4 slower")
    a, b = _durations(start), _durations(out)
    assert b[1] > a[1] and b[3] > a[3]
    _only(start, out, {2, 4})


def test_two_angles_for_one_slot_ask() -> None:
    _asked("cleaning-user-study", "rotate steps 2 and 4 to 10 and 20 degrees")


# ----------------------------------------------------------------------------- descriptions


def test_the_deepest_tilt_is_the_most_inclined_pouring_pose() -> None:
    start, out = _applied("pouring-correct", "make the deepest tilt slower")
    a = _labels(start)
    deepest = max(range(len(a)), key=lambda k: abs(a[k].angle_deg))
    assert _durations(out)[deepest] > _durations(start)[deepest]
    _only(start, out, {deepest + 1})


def test_the_way_back_is_the_last_step_when_it_returns_to_the_start() -> None:
    start, out = _applied("pouring-correct", "delete the way back")
    a = _labels(start)
    assert a[-1] == a[0] and _labels(out) == a[:-1]


def test_the_tilted_steps_are_repeated_as_a_block() -> None:
    start = example("pouring-correct", CAT).sem
    r = BACKEND.refine(start, "repeat the tilted steps one more time", CAT)
    tilted = [k + 1 for k, l in enumerate(_labels(start)) if abs(l.angle_deg) >= 30]
    (op,) = r.edits
    assert isinstance(op, RepeatRange) and (op.start, op.end, op.times) == (tilted[0], tilted[-1], 1)


def test_one_more_time_is_a_count_not_a_duration() -> None:
    start, out = _applied("cleaning-user-study", "repeat step 3 one more time")
    assert _durations(out)[:3] == _durations(start)[:3]
    assert _labels(out)[3] == _labels(start)[2]


# ----------------------------------------------------------------------------- negation of a phrasal verb


@pytest.mark.parametrize("text", ["never tilt back", "please leave out tilting back"])
def test_a_negated_tilt_back_removes_the_return(text: str) -> None:
    start, out = _applied("pouring-correct", text)
    assert _labels(out) == _labels(start)[:-1]


# ----------------------------------------------------------------------------- scope of a position


def test_speed_between_two_steps_is_the_move_into_the_second() -> None:
    start, out = _applied("cleaning-user-study", "go slower between step 2 and step 3")
    assert _durations(out)[2] > _durations(start)[2]
    _only(start, out, {3})


def test_a_duration_to_get_to_a_step_is_that_step_s() -> None:
    start, out = _applied("cleaning-user-study", "it should take 4 seconds to get to step 2")
    assert _durations(out)[1] == pytest.approx(4.0)
    _only(start, out, {2})


def test_a_speed_at_the_end_is_the_last_move() -> None:
    start, out = _applied("cleaning-user-study", "it goes too quickly at the end")
    assert _durations(out)[-1] > _durations(start)[-1]
    _only(start, out, {len(_labels(start))})


# ----------------------------------------------------------------------------- measures and signs


def test_a_measure_before_a_comparative_is_a_difference_of_inclination() -> None:
    start, out = _applied("pouring-correct", "make step 3 ten degrees deeper")
    a = _labels(start)[2].angle_deg
    assert _labels(out)[2].angle_deg == (abs(a) + 10) * (1 if a > 0 else -1)
    _only(start, out, {3})


def test_an_unsigned_tilt_is_pouring_in_the_plan_s_direction() -> None:
    start, out = _applied("pouring-correct", "tilt step 3 to 100 degrees")
    sign = -1 if _labels(start)[2].angle_deg < 0 else 1
    assert _labels(out)[2].angle_deg == sign * 100
    _only(start, out, {3})


# ----------------------------------------------------------------------------- gentleness


def test_gently_qualifies_a_free_motion_as_slower() -> None:
    start, out = _applied("pouring-correct", "bring it back more gently at the end")
    assert _traj(out).stiffness == _traj(start).stiffness
    assert _durations(out)[-1] > _durations(start)[-1]
    _only(start, out, {len(_labels(start))})


def test_gently_qualifies_contact_as_softer() -> None:
    start, out = _applied("cleaning-user-study", "press more gently")
    assert (_traj(start).stiffness, _traj(out).stiffness) == ("medium", "low")


def test_a_bit_before_an_adverb_is_a_degree_not_an_amount() -> None:
    start, out = _applied("pouring-correct", "pour a bit more slowly")
    assert _labels(out) == _labels(start)  # the amount is not changed
    assert all(b > a for a, b in zip(_durations(start), _durations(out), strict=True))


# ----------------------------------------------------------------------------- step pronouns


@pytest.mark.parametrize("text", ["make the next one faster", "rotate that step by 10 degrees"])
def test_a_step_pronoun_without_antecedent_asks(text: str) -> None:
    _asked("cleaning-user-study", text)


# ----------------------------------------------------------------------------- triggers, redo, result descriptions


@pytest.mark.parametrize(("plan", "text"), [
    ("cleaning-user-study", "stop wiping as soon as the sponge is dry"),
    ("cleaning-user-study", "keep scrubbing until it looks shiny"),
    ("pouring-correct", "stop the pour the moment the glass is full"),
])
def test_an_event_the_motion_would_have_to_sense_asks(plan: str, text: str) -> None:
    _asked(plan, text)


def test_until_the_poured_amount_is_the_extent_of_the_pour() -> None:
    start, out = _applied("pouring-correct", "go on pouring until the glass is almost full")
    assert _pour_index(out) > _pour_index(start)


@pytest.mark.parametrize("text", ["that looks odd, just redo it", "redo this"])
def test_redo_with_only_a_pronoun_asks(text: str) -> None:
    _asked("pouring-correct", text)


def _pour_index(tree: BehaviorTree) -> float:
    from replan.eval.judges import pour_index, pour_onset_deg
    from replan.semantic import decode

    vision = example("pouring-correct", CAT).exe
    return pour_index(decode(tree, vision, CAT).trajectories()[0][1], pour_onset_deg(CAT, "jug"))  # type: ignore[arg-type]


def test_a_focus_particle_on_a_partial_result_is_a_complaint_of_too_little() -> None:
    start, out = _applied("pouring-correct", "the glass is barely a quarter full")
    assert _pour_index(out) > _pour_index(start)


def test_a_plain_description_of_a_partial_result_asks() -> None:
    _asked("pouring-correct", "the glass was half filled")


# ----------------------------------------------------------------------------- quantifiers, contrast, scope of "only"


def test_the_spelling_vocabulary_has_every_word_class_of_the_reader() -> None:
    from replan.refine.interpreter import spelling

    names = tuple(sorted({*CAT.names, *(ip for n in CAT.names for ip in CAT.ip_names(n))}))
    fixed, _ = spelling.correct("the hieghts are off", spelling.vocabulary(names))
    assert fixed == "the heights are off"


def test_everything_after_a_step_ranges_over_steps_not_the_surface() -> None:
    start, out = _applied("cleaning-user-study", "everything after step 2 should be touching")
    a, b = _labels(start), _labels(out)
    assert len(b) == len(a) and b[:2] == a[:2] and all(l.vertical == "touching" for l in b[2:])
    assert [l.ip for l in b] == [l.ip for l in a]


def test_both_distributes_a_modifier_over_a_sequence() -> None:
    text = "add the center at the end and then the bottom left corner, both touching"
    start, out = _applied("cleaning-user-study", text)
    new = _labels(out)[len(_labels(start)):]
    assert [(l.ip, l.vertical) for l in new] == [("center", "touching"), ("bottom-left corner", "touching")]


def test_the_complement_of_instead_of_is_the_rejected_alternative() -> None:
    start, out = _applied("cleaning-vision", "keep the sponge on the tray rather than hovering above it")
    b = _labels(out)
    assert b[0] == _labels(start)[0] and all(l.vertical == "touching" for l in b[1:])


def test_a_point_in_the_scope_of_a_negation_is_the_one_replaced() -> None:
    start, out = _applied("cleaning-user-study", "the sponge should not go to the top right corner, use the center")
    a, b = _labels(start), _labels(out)
    k = [l.ip for l in a].index("top-right corner")
    assert b[k].ip == "center" and len(b) == len(a)
    _only(start, out, {k + 1})


def test_the_rest_is_the_complement_of_the_judged_steps() -> None:
    start, out = _applied("cleaning-user-study", "step 1 and step 2 are ok but the remaining steps should be touching")
    a, b = _labels(start), _labels(out)
    assert b[:2] == a[:2] and all(l.vertical == "touching" for l in b[2:]) and len(b) == len(a)


def test_only_a_region_means_no_contact_outside_it() -> None:
    _, out = _applied("cleaning-user-study", "only the right half needs cleaning")
    touching = [l.ip for l in _labels(out) if l.vertical == "touching"]
    assert touching and not [ip for ip in touching if "left" in ip]


# ----------------------------------------------------------------------------- factors, increments, differences


@pytest.mark.parametrize(("text", "step", "factor"), [
    ("make step 2 three times as long", 2, 3.0),
    ("step 4 should be half as fast", 4, 2.0),
    ("step 3 should take 10 percent less time", 3, 0.9),
])
def test_an_equative_or_a_percentage_is_a_factor_on_the_duration(text: str, step: int, factor: float) -> None:
    start, out = _applied("cleaning-user-study", text)
    assert _durations(out)[step - 1] == pytest.approx(_durations(start)[step - 1] * factor, abs=0.01)
    assert len(_labels(out)) == len(_labels(start))  # no repetition
    _only(start, out, {step})


@pytest.mark.parametrize(("text", "step", "delta"), [
    ("add 1 second to step 3", 3, 1.0),
    ("take half a second off step 5", 5, -0.5),
])
def test_adding_or_taking_off_time_is_an_increment(text: str, step: int, delta: float) -> None:
    start, out = _applied("cleaning-user-study", text)
    assert _durations(out)[step - 1] == pytest.approx(_durations(start)[step - 1] + delta)
    _only(start, out, {step})


@pytest.mark.parametrize(("text", "step", "delta_abs"), [
    ("rotate step 4 a further 30 degrees", 4, 30),
    ("remove 15 degrees from the rotation of step 5", 5, -15),
    ("turn step 3 by another 20 degrees", 3, 20),
])
def test_a_difference_of_rotation_keeps_the_step_s_direction(text: str, step: int, delta_abs: int) -> None:
    start, out = _applied("cleaning-user-study", text)
    a = _labels(start)[step - 1].angle_deg
    sign = 1 if a > 0 else -1
    assert _labels(out)[step - 1].angle_deg == sign * (abs(a) + delta_abs)
    _only(start, out, {step})


def test_the_purpose_clause_says_the_vertical_wanted() -> None:
    start, out = _applied("cleaning-vision", "raise step 3 until it touches")
    assert _labels(out)[2].vertical == "touching" and _labels(out)[2].ip == _labels(start)[2].ip


# ----------------------------------------------------------------------------- relative references, sequences


def test_the_step_just_before_a_point_is_resolved_in_the_plan() -> None:
    start, out = _applied("cleaning-user-study", "the step just before the right edge mid point should be faster")
    k = [l.ip for l in _labels(start)].index("right-edge mid point")  # 0-based index of that step
    assert _durations(out)[k - 1] < _durations(start)[k - 1]
    _only(start, out, {k})


def test_while_approaching_is_the_approach() -> None:
    start, out = _applied("cleaning-user-study", "slow down while approaching the tray")
    assert _durations(out)[0] > _durations(start)[0]
    _only(start, out, {1})


def test_a_range_written_tp_dash_tp() -> None:
    start, out = _applied("cleaning-user-study", "TP3-TP4 touching")
    assert [l.vertical for l in _labels(out)[2:4]] == ["touching", "touching"]
    assert [l.ip for l in _labels(out)] == [l.ip for l in _labels(start)]


def test_again_at_a_position_is_a_copy_not_a_move() -> None:
    start, out = _applied("cleaning-user-study", "do the last step again at the beginning")
    a, b = _labels(start), _labels(out)
    assert b == [a[-1], *a]


def test_a_motion_then_a_touch_of_the_same_point_is_one_pose() -> None:
    start, out = _applied("cleaning-user-study", "go back to the center and press there")
    new = _labels(out)[len(_labels(start)):]
    assert [(l.ip, l.vertical) for l in new] == [("center", "touching")]


# ----------------------------------------------------------------------------- out of scope, vague


@pytest.mark.parametrize(("plan", "text", "named"), [
    ("pouring-correct", "do the same pour for another glass", "another glass"),
    ("pouring-correct", "put the jug back in the cupboard", "cupboard"),
])
def test_another_instance_or_an_unknown_place_is_refused(plan: str, text: str, named: str) -> None:
    start = example(plan, CAT).sem
    r = BACKEND.refine(start, text, CAT)
    assert r.refusal is not None and named in r.refusal.out_of_scope and r.tree == start


def test_more_before_an_adjective_is_its_degree_not_more_water() -> None:
    _asked("pouring-correct", "make it more elegant")


# ----------------------------------------------------------------------------- speech, complaints, equatives, ellipsis


def test_a_disfluent_repetition_is_read_once() -> None:
    start, out = _applied("cleaning-user-study", "make make step 2 slower")
    assert _durations(out)[1] > _durations(start)[1] and len(_labels(out)) == len(_labels(start))
    _only(start, out, {2})


def test_a_spelling_tie_goes_to_the_commoner_word() -> None:
    from replan.refine.interpreter import spelling

    names = tuple(sorted({*CAT.names, *(ip for n in CAT.names for ip in CAT.ip_names(n))}))
    assert spelling.correct("wipe teh tray", spelling.vocabulary(names))[0] == "wipe the tray"


@pytest.mark.parametrize(("text", "step", "slower"), [
    ("step 4 feels rushed", 4, True),
    ("step 1 is painfully slow", 1, False),
])
def test_a_speed_complaint_asks_for_the_other_way(text: str, step: int, slower: bool) -> None:
    start, out = _applied("cleaning-user-study", text)
    assert (_durations(out)[step - 1] > _durations(start)[step - 1]) is slower
    _only(start, out, {step})


def test_takes_forever_is_a_complaint_about_the_whole_motion() -> None:
    start, out = _applied("cleaning-user-study", "the whole wiping takes forever")
    assert all(b < a for a, b in zip(_durations(start), _durations(out), strict=True))


def test_as_long_as_before_a_noun_phrase_is_an_equative() -> None:
    start, out = _applied("cleaning-user-study", "step 3 should last as long as step 1")
    assert _durations(out)[2] == _durations(start)[0]
    _only(start, out, {3})


def test_as_much_as_copies_the_rotation() -> None:
    start, out = _applied("cleaning-user-study", "step 3 should turn as much as step 5")
    assert _labels(out)[2].angle_deg == _labels(start)[4].angle_deg
    _only(start, out, {3})


def test_leave_the_others_is_no_placing() -> None:
    _, out = _applied("cleaning-user-study", "set step 3 to touching and leave the others")
    assert _labels(out)[2].vertical == "touching"


def test_a_negated_force_adverb_keeps_the_contact_and_lowers_the_force() -> None:
    _, out = _applied("cleaning-user-study", "wipe everything but do not scrub so hard")
    assert _traj(out).stiffness == "low" and any(l.vertical == "touching" for l in _labels(out))


def test_a_comma_coordinates_gapped_predicates() -> None:
    start, out = _applied("cleaning-user-study", "step 2 slower, step 5 faster")
    a, b = _durations(start), _durations(out)
    assert b[1] > a[1] and b[4] < a[4]
    _only(start, out, {2, 5})


def test_a_bare_ordinal_after_a_tilt_description_is_another_tilt() -> None:
    start, out = _applied("pouring-correct", "second tilt to minus 70, first to minus 40")
    tilts = [k for k, l in enumerate(_labels(start)) if abs(l.angle_deg) >= 30]
    b = _labels(out)
    assert (b[tilts[1]].angle_deg, b[tilts[0]].angle_deg) == (-70, -40)


def test_tilting_a_named_step_further_deepens_it() -> None:
    start, out = _applied("pouring-correct", "step 3 should tilt a little further")
    assert abs(_labels(out)[2].angle_deg) > abs(_labels(start)[2].angle_deg)
    _only(start, out, {3})


def test_the_rest_after_an_edit_is_the_complement_of_its_steps() -> None:
    start, out = _applied("cleaning-user-study", "remove step 2; rotate the rest to 0 degrees")
    a, b = _labels(start), _labels(out)
    assert [l.ip for l in b] == [l.ip for k, l in enumerate(a) if k != 1]
    assert all(l.angle_deg == 0 for l in b)


# ----------------------------------------------------------------------------- keeping, permission, halving


def test_keeping_a_step_as_it_is_asks_no_change() -> None:
    start, out = _applied("cleaning-user-study", "keep step 3 as it is and make step 4 touch the tray")
    assert _labels(out)[2] == _labels(start)[2] and _labels(out)[3].vertical == "touching"


def test_okay_to_is_a_polite_request_not_a_judgement() -> None:
    _, out = _applied("pouring-correct", "would it be fine to tilt step 2 to minus 60?")
    assert _labels(out)[1].angle_deg == -60


def test_halving_is_a_factor_of_one_half() -> None:
    start, out = _applied("cleaning-user-study", "halve the duration of step 4")
    assert _durations(out)[3] == pytest.approx(_durations(start)[3] / 2)
    _only(start, out, {4})


def test_a_pronoun_across_a_contrast_is_the_kept_step() -> None:
    start, out = _applied("cleaning-user-study", "leave step 2 where it is, but rotate it to 10 degrees")
    assert _labels(out)[1].angle_deg == 10 and _labels(out)[1].ip == _labels(start)[1].ip
    _only(start, out, {2})


def test_a_simile_names_no_object() -> None:
    start, out = _applied("cleaning-user-study", "the arm feels like a rock, way too stiff")
    assert (_traj(start).stiffness, _traj(out).stiffness) == ("medium", "low")


def test_a_real_word_is_corrected_only_inside_a_known_name() -> None:
    from replan.refine.interpreter import spelling

    ips = tuple(CAT.ip_names("tray"))
    fixed, fixes = spelling.correct_phrases("touch the buttom left corner, then press the button", ips)
    assert fixed == "touch the bottom left corner, then press the button" and len(fixes) == 1


def test_over_to_is_a_path_not_a_height() -> None:
    _, out = _applied("cleaning-user-study", "wipe the tray and slide over to the center at the end")
    new = _labels(out)[-1]
    assert (new.ip, new.vertical) == ("center", "touching")


def test_a_self_repair_about_an_unseen_request_asks() -> None:
    _asked("cleaning-user-study", "oops, I meant to make that slower")


def test_every_corner_is_no_ambiguity() -> None:
    _, out = _applied("cleaning-user-study", "clean the tray, each corner too")
    assert sum(l.vertical == "touching" for l in _labels(out)) >= 4


def test_no_trouble_is_a_politeness_formula_not_a_condition() -> None:
    start, out = _applied("cleaning-user-study", "if that is no bother, rotate step 3 to 0 degrees")
    assert _labels(out)[2].angle_deg == 0
    _only(start, out, {3})


def test_touching_a_step_means_altering_it() -> None:
    start, out = _applied("pouring-correct", "never touch step 3, just tilt step 2 to minus 50")
    assert _labels(out)[1].angle_deg == -50
    _only(start, out, {2})


def test_what_was_hit_is_no_point_to_go_to() -> None:
    start, out = _applied("pouring-vision", "it banged against the rim at step 2")
    b = _labels(out)
    assert b[1].vertical == "above" and b[1].ip == _labels(start)[1].ip and len(b) == len(_labels(start))


def test_keeping_clear_of_the_reference_is_no_contact() -> None:
    _, out = _applied("pouring-vision", "keep the jug away from the glass")
    assert all(l.vertical == "above" for l in _labels(out))


def test_a_means_said_for_an_amount_goal_asks() -> None:
    _asked("pouring-correct", "tip the jug further so that more water comes out")


def test_an_unknown_liquid_is_refused() -> None:
    start = example("pouring-correct", CAT).sem
    r = BACKEND.refine(start, "serve some lemonade instead", CAT)
    assert r.refusal is not None and "lemonade" in r.refusal.out_of_scope


@pytest.mark.parametrize("text", ["tweak the wiping a bit", "enhance it"])
def test_a_verb_of_unspecified_change_asks(text: str) -> None:
    _asked("cleaning-user-study", text)


def test_a_step_number_misheard_in_a_transcript() -> None:
    from replan.refine.interpreter import spelling

    assert spelling.correct_step_numbers("make step sevn slower")[0] == "make step seven slower"
    assert spelling.correct_step_numbers("slow the steps for the approach")[0] == "slow the steps for the approach"
    assert spelling.correct_step_numbers("stop two, then wait")[0] == "step two, then wait"
    assert spelling.correct_step_numbers("stop 3 seconds earlier")[0] == "stop 3 seconds earlier"


def test_the_hedge_like_before_a_number_is_dropped() -> None:
    start, out = _applied("pouring-correct", "um set step 2 to like minus 50 degrees")
    assert _labels(out)[1].angle_deg == -50
    _only(start, out, {2})


def test_a_rejected_level_with_a_comparative_is_the_next_level() -> None:
    start, out = _applied("cleaning-user-study", "not the medium stiffness, something higher")
    assert (_traj(start).stiffness, _traj(out).stiffness) == ("medium", "high")
    assert _labels(out) == _labels(start)


def test_a_rejected_level_alone_asks() -> None:
    _asked("cleaning-user-study", "I do not want high stiffness")


def test_going_under_the_surface_is_a_complaint_about_those_steps() -> None:
    start, out = _applied("cleaning-vision", "the sponge dips below the tray")
    a, b = _labels(start), _labels(out)
    below = [k for k, l in enumerate(a) if l.vertical == "below"]
    assert below and all(b[k].vertical == "touching" for k in below)
    assert [l.ip for l in b] == [l.ip for l in a]


def test_the_other_steps_in_the_same_clause_are_the_steps_it_did_not_name() -> None:
    # "step 2 slower and the other steps too": all four; the others after a named step in one clause
    start, out = _applied("pouring-correct", "slow down step 2 and the remaining steps too")
    a = [w.duration_s for _, t in start.trajectories() for w in t.waypoints]
    b = [w.duration_s for _, t in out.trajectories() for w in t.waypoints]
    assert all(y > x for x, y in zip(a, b, strict=True)), (a, b)


def test_the_other_one_with_nothing_to_contrast_asks() -> None:
    # "the other one" in a plan of four steps names no step: never dropped silently
    _asked("pouring-correct", "speed up step 3 and the other one as well")
