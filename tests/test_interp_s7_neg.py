"""Session 7: negation, contrast and self-repair said around a change (``interpreter/negation.py``).

Every sentence here is our own (none is a paraphrase-suite sentence nor a light rewording of one).
Expectations come from the start plans' labels, durations and stiffness (replan examples) and from
what the sentence plainly asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import (
    POUR,
    STUDY,
    VISION,
    applied,
    asked,
    changed,
    durations,
    interpret,
    labels,
    session,
    trajectory,
)

# ----------------------------------------------------------------------------- a number repaired in speech


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (POUR, "give step 4 3 seconds no sorry 4 seconds", 4, 4.0),
    (STUDY, "step 2 take 3 seconds, no wait, 2 seconds", 2, 2.0),  # the new value is the step's own number
    (VISION, "the third step should take 1 second or rather 3 seconds", 3, 3.0),
])
def test_a_number_after_a_repair_marker_replaces_the_number_not_the_step(plan: str, text: str, step: int,
                                                                         seconds: float) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] == seconds


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    (POUR, "set step 3 to -80 instead of -90 no wait -85", 3, -85),
    (STUDY, "turn step 4 to 30 degrees instead of 45 degrees i mean 20 degrees", 4, 20),
    (STUDY, "rotate step 3 to 10 degrees rather than -45 degrees sorry 20 degrees", 3, 20),
])
def test_a_repair_after_instead_of_replaces_the_new_value_not_the_old_one(plan: str, text: str, step: int,
                                                                          angle: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].angle_deg == angle
    assert labels(out)[step - 1].ip == labels(start)[step - 1].ip


# ----------------------------------------------------------------------------- a negated value and its replacement


@pytest.mark.parametrize(("plan", "text", "step", "angle", "seconds"), [
    (POUR, "not -45 for step 2, -50", 2, -50, None),
    (POUR, "it's not 2.5 seconds I want on step 1, it's 3 seconds", 1, None, 3.0),
    (STUDY, "not 45 degrees on step 4, 30 degrees", 4, 30, None),
])
def test_a_negated_value_followed_by_a_value_of_its_kind_is_replaced(plan: str, text: str, step: int,
                                                                     angle: int | None, seconds: float | None) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    if angle is not None:
        assert labels(out)[step - 1].angle_deg == angle
    if seconds is not None:
        assert durations(out)[step - 1] == seconds


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "not 2 seconds on step 1, 30 degrees"),  # a time negated, an angle said: not its replacement
    (POUR, "not -90 on step 3, and step 2 at -50"),  # the value after it belongs to another step
])
def test_a_negated_value_without_a_replacement_of_its_kind_is_still_asked(plan: str, text: str) -> None:
    asked(plan, text)


# ----------------------------------------------------------------------------- a negated step, then the step meant


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "not step 4 - step 1 should be faster", 1),
    (STUDY, "not the second step - the fourth one should be slower", 4),
    (VISION, "not step 2 - step 5 should take longer", 5),
])
def test_a_dash_after_a_negated_step_is_the_contrast_and_only_the_step_meant_changes(plan: str, text: str,
                                                                                     step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


# ----------------------------------------------------------------------------- a step that is not wanted


@pytest.mark.parametrize(("plan", "text", "gone"), [
    (POUR, "there is no need for step 1 anymore", 1),
    (VISION, "the fourth position, we don't need it", 4),
    (STUDY, "no need for the third pose, it does not clean anything", 3),
    (POUR, "I don't need step 3 anymore", 3),
    (STUDY, "step 5, i do not want it, is useless", 5),
])
def test_a_step_not_wanted_is_deleted_and_the_reason_given_asks_nothing_more(plan: str, text: str, gone: int) -> None:
    start, out = applied(plan, text)
    assert labels(out) == [lab for k, lab in enumerate(labels(start), start=1) if k != gone]


def test_a_step_not_wanted_to_do_something_is_no_deletion() -> None:
    _, r = interpret(STUDY, "I don't want step 2 to turn")
    assert len(labels(r.tree)) == 5 and not any("deleted" in d for d in r.descriptions)


# ----------------------------------------------------------------------------- a wish denied


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "we never asked for it to rotate at step 4", 4),
    (POUR, "I never asked for the jug to tilt at step 2", 2),
    (STUDY, "i did not want the sponge to turn at step 3", 3),
])
def test_a_motion_never_asked_for_is_taken_away(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].angle_deg == 0


# ----------------------------------------------------------------------------- a negated universal with an exception


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "except for step 1, no step should hover above the tray"),
    (STUDY, "no step should be in the air apart from the first one"),
    (STUDY, "other than the approach, no pose should stay above"),
])
def test_no_step_but_the_first_in_the_air_is_every_other_step_touching(plan: str, text: str) -> None:
    start, out = applied(plan, text)
    assert labels(out)[0] == labels(start)[0]
    assert [lab.vertical for lab in labels(out)[1:]] == ["touching"] * 4
    assert [lab.ip for lab in labels(out)] == [lab.ip for lab in labels(start)]


def test_no_step_in_the_air_without_the_exception_still_asks_about_the_approach() -> None:
    asked(STUDY, "no step should stay up in the air")


# ----------------------------------------------------------------------------- never let it go under


@pytest.mark.parametrize("text", [
    "do not let the sponge dip below the tray",
    "please never allow it to go beneath the tray",
    "never let the sponge sink under the surface of the tray",
])
def test_never_letting_it_go_under_lifts_only_the_steps_below(text: str) -> None:
    start, out = applied(VISION, text)  # steps 3 and 5 are below the tray
    assert changed(start, out) == {3, 5}
    assert labels(out)[2].vertical != "below" and labels(out)[4].vertical != "below"


# ----------------------------------------------------------------------------- a denied finish and the finish meant


@pytest.mark.parametrize(("plan", "text", "ip"), [
    (POUR, "do not end at the left rim, end over the right rim", "right rim"),
    (STUDY, "don't finish at the right edge; finish at the center", "center"),
    (VISION, "never stop at the top edge, stop at the bottom edge", "bottom-edge mid point"),
])
def test_a_denied_finish_moves_the_last_step_to_the_finish_meant(plan: str, text: str, ip: str) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {len(labels(start))} and labels(out)[-1].ip == ip


# ----------------------------------------------------------------------------- nothing except one setting


@pytest.mark.parametrize(("plan", "text", "level"), [
    (POUR, "do not touch anything except the stiffness, set it to low", "low"),
    (VISION, "don't alter anything apart from the stiffness: make it high", "high"),
    (STUDY, "please don't modify anything besides the stiffness, put it on high", "high"),
])
def test_nothing_changed_except_a_setting_changes_that_setting_only(plan: str, text: str, level: str) -> None:
    start, out = applied(plan, text)
    assert trajectory(out).stiffness == level and changed(start, out) == set()


def test_nothing_changed_except_a_setting_with_no_value_still_asks() -> None:
    asked(STUDY, "don't change anything except the stiffness")


# ----------------------------------------------------------------------------- keep-clauses in other shapes


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "step 1 should stay as it is, step 4 should take 3 seconds", 4),
    (VISION, "step 3 can remain unchanged, but step 4 needs to be at the center", 4),
    (STUDY, "do not change steps 2 and 3, just turn step 5 to 0", 5),
    (STUDY, "leave the timing alone and do not touch steps 2 and 3, just turn step 5 to 45", 5),
    (POUR, "never touch steps 1 and 4, just make step 2 slower", 2),
])
def test_a_kept_step_is_not_changed_by_the_change_said_next_to_it(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


@pytest.mark.parametrize(("plan", "text", "slower"), [
    (VISION, "step 4 is in the right place but it is too fast", True),
    (POUR, "step 1 is fine but it is too slow", False),
    (STUDY, "step 3 is where it should be but it's way too quick", True),
])
def test_a_step_judged_fine_then_changed_on_another_aspect_is_no_contradiction(plan: str, text: str,
                                                                              slower: bool) -> None:
    step = int(text.split()[1])
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1] == labels(start)[step - 1]
    assert (durations(out)[step - 1] > durations(start)[step - 1]) is slower


def test_a_step_judged_fine_then_moved_is_still_asked() -> None:
    asked(STUDY, "step 2 is fine but move it to the center")


# ----------------------------------------------------------------------------- the wrong step, after a change


@pytest.mark.parametrize(("plan", "first", "fix", "meant", "was"), [
    (POUR, "make step 2 take 3 seconds", "wrong step, it should have been step 4", 4, 2),
    (STUDY, "turn step 2 to 0 degrees", "that was the wrong one, i meant step 3", 3, 2),
    (POUR, "make step 1 take 4 seconds", "no, not that one, the step after it", 2, 1),
    (VISION, "make step 3 take 3 seconds", "not that one, the one before it", 2, 3),
])
def test_a_wrong_step_named_moves_the_last_change_to_the_step_meant(plan: str, first: str, fix: str, meant: int,
                                                                    was: int) -> None:
    start, once = session(plan, first)
    _, out = session(plan, first, fix)
    assert changed(start, out) == {meant}
    assert labels(out)[was - 1] == labels(start)[was - 1] and durations(out)[was - 1] == durations(start)[was - 1]
    moved = changed(start, once).pop()
    assert (labels(out)[meant - 1], durations(out)[meant - 1]) != (labels(start)[meant - 1],
                                                                     durations(start)[meant - 1])
    assert moved == was


# ----------------------------------------------------------------------------- a wish taken back with a keep-clause


@pytest.mark.parametrize(("plan", "text", "step", "level"), [
    (POUR, "set the stiffness to high, actually no, leave it at medium, and make step 4 slower", 4, "medium"),
    (STUDY, "make step 2 slower, actually no, keep it as it is, and turn step 3 to 0", 3, "medium"),
    (VISION, "set the stiffness to low oh wait no keep it at medium, just make step 5 touch the tray", 5, "medium"),
])
def test_a_wish_taken_back_with_a_keep_clause_leaves_only_what_follows(plan: str, text: str, step: int,
                                                                      level: str) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and trajectory(out).stiffness == level


def test_a_wish_taken_back_with_nothing_after_it_changes_nothing() -> None:
    _, r = interpret(POUR, "make step 3 slower actually no leave it")
    assert not r.edits


# ----------------------------------------------------------------------------- a comparative said with "more"


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "step 2 has to be more quick", 2),
    (VISION, "the last step must be more fast", 5),
    (STUDY, "only step 3 more quick please, other steps stay the same", 3),
])
def test_more_quick_is_quicker(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] < durations(start)[step - 1]


def test_more_stiff_is_stiffer() -> None:
    _, out = applied(STUDY, "make the arm more stiff")
    assert trajectory(out).stiffness == "high"


# ----------------------------------------------------------------------------- a negated value, "but", a value


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (POUR, "step 4 not 2 seconds but 3", 4, 3.0),
    (STUDY, "for step 5 not 2 seconds but rather 1 second", 5, 1.0),
    (VISION, "step 2, not 2.2 seconds but 3 seconds", 2, 3.0),
])
def test_a_negated_value_said_of_a_step_then_but_and_a_value(plan: str, text: str, step: int, seconds: float) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] == seconds


# ----------------------------------------------------------------------------- a negated rotation at a step


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "step 3 should not turn", 3),
    (STUDY, "the sponge does not need to rotate at step 5", 5),
    (POUR, "the jug must not tilt at step 2", 2),
])
def test_a_step_that_should_not_turn_turns_0(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].angle_deg == 0


def test_a_step_that_should_not_turn_so_much_is_no_zero_rotation() -> None:
    _, r = interpret(STUDY, "step 3 should not turn so much")
    assert labels(r.tree)[2].angle_deg != 0


# ----------------------------------------------------------------------------- not so much tilt on a step


@pytest.mark.parametrize(("text", "step"), [
    ("not so much tilt on step 3", 3),
    ("less tipping at step 2", 2),
    ("not that much tilting on step 3 please", 3),
])
def test_not_so_much_tilt_on_a_step_tilts_that_step_less(text: str, step: int) -> None:
    start, out = applied(POUR, text)
    before, after = abs(labels(start)[step - 1].angle_deg), abs(labels(out)[step - 1].angle_deg)
    assert changed(start, out) == {step} and 0 < after < before


# ----------------------------------------------------------------------------- not one place but another


@pytest.mark.parametrize(("plan", "text", "step", "ip"), [
    (STUDY, "not the top left corner but the center for step 2", 2, "center"),
    (VISION, "for step 4, not the left edge but the right edge", 4, "right-edge mid point"),
    (POUR, "step 1 should be not the left rim but rather the right rim", 1, "right rim"),
])
def test_not_one_place_but_another_is_the_second_place_instead(plan: str, text: str, step: int, ip: str) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].ip == ip


# ----------------------------------------------------------------------------- a cleft naming the step


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "it is step 4, not step 1, that needs to be faster", 4),
    (VISION, "it's step 2 and not step 5 that should touch", 2),
    (STUDY, "it is step 1 not step 3 which has to be slower", 1),
])
def test_a_cleft_with_a_negated_step_changes_only_the_step_it_names(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


# ----------------------------------------------------------------------------- a part dismissed


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "never mind the stiffness, just make step 2 faster", 2),
    (VISION, "don't worry about step 2, make step 3 touch", 3),
    (POUR, "oh never mind that, tilt step 3 to -80", 3),
    (STUDY, "forget about the stiffness, just make step 4 slower", 4),
])
def test_what_is_dismissed_with_never_mind_asks_for_nothing(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    assert trajectory(out).stiffness == (trajectory(start).stiffness if plan != VISION else "low")  # contact: compliant


# ----------------------------------------------------------------------------- not one comparative, the other


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "not faster, slower on step 2"),
    (STUDY, "not slower, quicker on step 4"),
])
def test_not_one_comparative_then_the_other_is_never_the_negated_one(plan: str, text: str) -> None:
    start, r = interpret(plan, text)
    if r.question is None:  # applied: only in the direction said last
        faster = "quicker" in text
        assert all((a < b) if faster else (a > b) for a, b in zip(durations(r.tree), durations(start), strict=True)
                   if a != b)
    else:
        assert not r.edits


def test_not_one_comparative_then_the_other_after_a_change_revises_it() -> None:
    start, out = session(POUR, "make step 2 faster", "not faster, slower")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


# ----------------------------------------------------------------------------- a dash around a repair marker


@pytest.mark.parametrize(("plan", "text", "step", "check"), [
    (STUDY, "make step 4 quicker - no, slower", 4, "slower"),
    (POUR, "give step 2 3 seconds - no - 1 second", 2, 1.0),
    (VISION, "step 5 should take 1 second - sorry - 2 seconds", 5, 2.0),
])
def test_a_dash_around_a_repair_marker_is_its_comma(plan: str, text: str, step: int, check: object) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    if check == "slower":
        assert durations(out)[step - 1] > durations(start)[step - 1]
    else:
        assert durations(out)[step - 1] == check


# ----------------------------------------------------------------------------- no turning at all


@pytest.mark.parametrize("text", [
    "stop turning the sponge",
    "none of the poses should rotate",
    "please quit twisting it around",
])
def test_stop_turning_or_no_step_turning_is_no_rotation_anywhere(text: str) -> None:
    start, out = applied(STUDY, text)
    assert [lab.angle_deg for lab in labels(out)] == [0] * 5
    assert [lab.ip for lab in labels(out)] == [lab.ip for lab in labels(start)]


# ----------------------------------------------------------------------------- a time not needed


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (POUR, "step 3 doesn't have to take that long", 3, None),
    (VISION, "the second step does not need to take so long", 2, None),
    (STUDY, "step 1 doesn't need 2 seconds, 1 is enough", 1, 1.0),
    (POUR, "step 4 does not need 2.5 seconds, 2 would be fine", 4, 2.0),
])
def test_a_time_a_step_does_not_need_makes_it_quicker(plan: str, text: str, step: int, seconds: float | None) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] < durations(start)[step - 1]
    if seconds is not None:
        assert durations(out)[step - 1] == seconds


# ----------------------------------------------------------------------------- not leaving the surface over a span


@pytest.mark.parametrize(("text", "steps"), [
    ("the sponge should not leave the tray between step 2 and step 5", {2, 3, 4, 5}),
    ("it must never come off the tray from step 3 to step 4", {3, 4}),
    ("the sponge should never lift off the tray between step 1 and step 2", {1, 2}),
])
def test_not_leaving_the_tray_over_a_span_keeps_those_steps_touching(text: str, steps: set[int]) -> None:
    start, out = applied(VISION, text)
    assert {k for k, lab in enumerate(labels(out), start=1) if lab.vertical == "touching"} == steps
    assert [lab.ip for lab in labels(out)] == [lab.ip for lab in labels(start)]


# ----------------------------------------------------------------------------- a negated comparative, then the wish


@pytest.mark.parametrize(("plan", "text", "step", "slower"), [
    (STUDY, "step 2 should not be slower, it should be faster", 2, False),
    (POUR, "step 4 must not be faster, it has to be slower", 4, True),
    (VISION, "step 1 should not be quicker, step 1 should be slower", 1, True),
])
def test_a_negated_comparative_then_the_comparative_wished(plan: str, text: str, step: int, slower: bool) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    assert (durations(out)[step - 1] > durations(start)[step - 1]) is slower


# ----------------------------------------------------------------------------- a negated wish, then the same verb


@pytest.mark.parametrize(("plan", "text", "step"), [
    (VISION, "don't make step 3 touch, make step 4 touch", 4),
    (STUDY, "do not turn step 2 to 0, turn step 3 to 0", 3),
    (POUR, "never set step 1 to 3 seconds, just set step 4 to 3 seconds", 4),
])
def test_a_negated_wish_before_the_same_verb_for_another_step_says_nothing(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


# ----------------------------------------------------------------------------- a step excluded aside or after


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "step 3, not step 2, should tilt to -80", 3),
    (VISION, "step 1 should touch, not step 2", 1),
    (STUDY, "make step 5 slower, not step 4", 5),
])
def test_a_step_excluded_with_not_changes_nothing(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


# ----------------------------------------------------------------------------- a negated verb and value, then a value


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    (POUR, "step 3 should not go to -90 but to -80", 3, -80),
    (STUDY, "step 5 shouldn't turn 90 degrees, only 45", 5, 45),
    (POUR, "step 2 must not tilt to -45 but rather to -30", 2, -30),
])
def test_a_negated_verb_with_a_value_then_but_a_value(plan: str, text: str, step: int, angle: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].angle_deg == angle
    assert len(labels(out)) == len(labels(start))


# ----------------------------------------------------------------------------- a clause repaired by a clause


@pytest.mark.parametrize(("plan", "text", "step", "check"), [
    (POUR, "slow down step 2, actually no, speed it up", 2, "faster"),
    (STUDY, "make step 3 faster no wait make it slower", 3, "slower"),
    (VISION, "move step 2 to the center, no sorry, move it to the left edge", 2, "left-edge mid point"),
    (STUDY, "step 4 take 2 seconds, uh, actually 3", 4, 3.0),
])
def test_a_clause_repaired_by_a_clause_with_its_own_verb(plan: str, text: str, step: int, check: object) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    d0, d1 = durations(start)[step - 1], durations(out)[step - 1]
    if check == "faster":
        assert d1 < d0
    elif check == "slower":
        assert d1 > d0
    elif isinstance(check, float):
        assert d1 == check
    else:
        assert labels(out)[step - 1].ip == check


# ----------------------------------------------------------------------------- not enough


@pytest.mark.parametrize(("text", "step"), [
    ("step 2 is not tilted enough", 2),
    ("the jug does not tilt enough at step 3", 3),
    ("step 3 isn't tipped enough", 3),
])
def test_a_step_not_tilted_enough_tilts_more_never_less(text: str, step: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {step}
    assert abs(labels(out)[step - 1].angle_deg) > abs(labels(start)[step - 1].angle_deg)


def test_a_step_not_turned_enough_never_loses_its_rotation() -> None:
    # "not turned enough" is "turn step 4 more": the quantities reader turns it further (never back to 0)
    start, r = interpret(STUDY, "step 4 is not turned enough")
    before, after = labels(start)[3].angle_deg, labels(r.tree)[3].angle_deg
    assert abs(after) >= abs(before) and after * before > 0


@pytest.mark.parametrize(("plan", "text", "step", "faster"), [
    (POUR, "step 2 is not fast enough", 2, True),
    (VISION, "step 5 is not slow enough", 5, False),
    (STUDY, "step 1 was not quick enough", 1, True),
])
def test_not_fast_enough_is_faster(plan: str, text: str, step: int, faster: bool) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    assert (durations(out)[step - 1] < durations(start)[step - 1]) is faster


def test_not_stiff_enough_is_stiffer() -> None:
    _, out = applied(VISION, "the arm is not stiff enough")
    assert trajectory(out).stiffness == "high"


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "step 2 not step 3 should be slower", 2),
    (VISION, "step 2 and not step 4 should touch", 2),
    (STUDY, "step 5 but not step 1 has to be faster", 5),
])
def test_a_step_and_not_another_changes_only_the_first(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


def test_not_going_back_at_the_end_is_asked_not_a_new_visit() -> None:
    asked(POUR, "do not go back to the left rim at the end")
