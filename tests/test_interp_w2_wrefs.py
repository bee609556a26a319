"""Session 7, second wave: references, negation and scope asks. Each cause is tested on sentences of
our own (never the paraphrase suite's sentences nor light rewordings of them). Expectations come from
the start plans' labels, durations and stiffness (replan examples) and from what the sentence plainly
asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import (
    POUR,
    STUDY,
    VISION,
    applied_in_session,
    changed,
    durations,
    labels,
    not_applied_in_session,
    session_outcome,
    trajectory,
)
from replan.refine.backend import OutcomeKind

# ----------------------------------------------------------------- a negated stiffness level and the level meant


@pytest.mark.parametrize(("plan", "text", "level"), [
    (POUR, "not medium stiffness, high", "high"),
    (VISION, "the stiffness should not be medium but low", "low"),
    (STUDY, "not low, high stiffness please", "high"),
    (POUR, "the arm stiffness is not high, rather low", "low"),
])
def test_a_negated_stiffness_level_sets_the_level_said_after_it(plan: str, text: str, level: str) -> None:
    start, out = applied_in_session(plan, text)
    assert trajectory(out).stiffness == level and changed(start, out) == set()


@pytest.mark.parametrize("text", ["not medium stiffness", "not medium, high"])
def test_a_negated_level_without_a_replacement_or_without_the_stiffness_is_not_applied(text: str) -> None:
    not_applied_in_session(POUR, text)


# ------------------------------------------------- a step beside an ordinal said without its noun


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "the step what comes after the first should be slower", 2),
    (POUR, "the move that comes after the first, slower please", 2),
    (VISION, "the pose just before the third, make it slower", 2),
    (STUDY, "the one following the fourth needs to be slower", 5),
])
def test_a_step_beside_a_bare_ordinal_is_its_neighbour(plan: str, text: str, step: int) -> None:
    start, out = applied_in_session(plan, text)
    assert changed(start, out) == {step}
    assert durations(out)[step - 1] > durations(start)[step - 1]


@pytest.mark.parametrize("text", ["the step before the first should be slower",
                                  "the step before step 1 should be slower"])
def test_the_step_before_the_first_is_no_step_and_changes_nothing(text: str) -> None:
    not_applied_in_session(VISION, text)


# ------------------------------------------------- the steps at a point, said as a subject


@pytest.mark.parametrize(("plan", "text", "steps"), [
    (STUDY, "both poses on the top left corner should be slower", {1, 2}),
    (POUR, "the two steps at the right rim need more time", {2, 3}),
    (POUR, "make all the moves over the right rim slower", {2, 3}),
    (STUDY, "the two stops at the top-left corner, give them more time", {1, 2}),
])
def test_the_steps_at_a_point_are_the_steps_the_plan_has_there(plan: str, text: str, steps: set[int]) -> None:
    start, out = applied_in_session(plan, text)
    assert changed(start, out) == steps
    assert all(durations(out)[k - 1] > durations(start)[k - 1] for k in steps)


def test_the_steps_at_a_point_with_a_count_the_plan_contradicts_are_asked() -> None:
    out = not_applied_in_session(POUR, "the three poses at the right rim should be slower")
    assert out.question is not None and "2 steps at the right rim" in out.question.text


# ------------------------------------------------- a point that is not wanted


@pytest.mark.parametrize(("plan", "text", "gone"), [
    (VISION, "we no longer need the center in the plan", "center"),
    (STUDY, "I do not want the top right corner at all", "top-right corner"),
    (STUDY, "I really don't want the left edge in there", "left-edge mid point"),
    (POUR, "we don't need the left rim anymore", "left rim"),
])
def test_a_point_not_wanted_deletes_the_steps_there(plan: str, text: str, gone: str) -> None:
    start, out = applied_in_session(plan, text)
    kept = [label for label in labels(start) if label.ip != gone]
    assert labels(out) == kept and len(kept) < len(labels(start))


@pytest.mark.parametrize("text", ["I don't want the top right corner anymore",  # no step there
                                  "I don't want the corner anymore",  # which corner?
                                  "I don't want the bottom-left corner to be so slow"])
def test_a_point_not_wanted_that_the_plan_does_not_settle_is_asked(text: str) -> None:
    not_applied_in_session(VISION, text)


# ------------------------------------------------- things the plan lacks: an unlisted modifier, "do the X"


@pytest.mark.parametrize(("plan", "text", "thing"), [
    (STUDY, "replace the sponge with a flexiscrub pad", "pad"),
    (POUR, "use a thermolux flask", "flask"),
    (VISION, "swap the sponge for a microfibre towel", "towel"),
    (STUDY, "and then do the kitchen counter too", "counter"),
    (POUR, "now do the teapot as well", "teapot"),
    (VISION, "do the windowsill next", "windowsill"),
])
def test_a_thing_the_plan_lacks_is_refused_naming_it(plan: str, text: str, thing: str) -> None:
    _, before, out = session_outcome(plan, text)
    assert out.kind is OutcomeKind.REFUSED and out.tree == before and thing in (out.error or ""), out.error


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "do the tray again"),
    (STUDY, "do the approach faster"),
    (VISION, "do the wiping twice"),
])
def test_do_with_a_thing_of_the_plan_is_no_refusal(plan: str, text: str) -> None:
    applied_in_session(plan, text)


def test_do_the_same_after_a_change_is_no_refusal() -> None:
    start, out = applied_in_session(VISION, "make step 2 slower", "do the same for the last one")
    assert changed(start, out) == {2, 5}


# ------------------------------------------------- a step put down onto the surface


@pytest.mark.parametrize(("plan", "requests", "step"), [
    (VISION, ("lower step 4 onto the surface",), 4),
    (VISION, ("bring step 1 down to the tray",), 1),
    (STUDY, ("set the second pose down on the surface please",), 2),
    (STUDY, ("make step 3 slower", "now put that one down onto the surface"), 3),
])
def test_a_step_put_down_onto_the_surface_touches(plan: str, requests: tuple[str, ...], step: int) -> None:
    start, out = applied_in_session(plan, *requests)
    assert labels(out)[step - 1].vertical == "touching" and labels(start)[step - 1].vertical != "touching"
    assert {k for k, (a, b) in enumerate(zip(labels(start), labels(out), strict=True), 1) if a != b} == {step}


def test_a_step_put_onto_the_surface_of_something_else_is_not_applied() -> None:
    not_applied_in_session(VISION, "put step 2 onto the surface of the table")


def test_the_sponge_put_down_onto_the_surface_is_no_step_edit() -> None:
    not_applied_in_session(VISION, "put the sponge down onto the surface")


# ------------------------------------------------- the last change as what other steps receive


@pytest.mark.parametrize(("plan", "requests", "steps"), [
    (POUR, ("make step 1 take 3 seconds", "step 4 should have the same"), {1, 4}),
    (VISION, ("make step 2 slower", "steps 3 and 4 need that change as well"), {2, 3, 4}),
    (STUDY, ("set step 2 to 3 seconds", "step 5 gets it too"), {2, 5}),
])
def test_steps_that_get_that_too_repeat_the_last_change(plan: str, requests: tuple[str, ...],
                                                        steps: set[int]) -> None:
    start, out = applied_in_session(plan, *requests)
    assert changed(start, out) == steps
    first = min(steps)
    assert all(durations(out)[k - 1] / durations(start)[k - 1] == pytest.approx(
        durations(out)[first - 1] / durations(start)[first - 1], rel=0.02) or durations(out)[k - 1] ==
        durations(out)[first - 1] for k in steps)


def test_steps_that_get_that_with_no_change_before_are_not_applied() -> None:
    not_applied_in_session(STUDY, "steps 4 and 5 get that too")


# ------------------------------------------------- the in-between tilt; a value after a verb of lowering


@pytest.mark.parametrize(("plan", "text", "angle"), [
    (POUR, "the intermediate pose should tilt to -60", -60),
    ("pouring-vision", "the in-between tilt, make it -20", -20),
    (POUR, "that small halfway tilt, lower it to -25 degrees", -25),
])
def test_the_in_between_tilt_is_the_one_step_between_upright_and_the_deepest(plan: str, text: str,
                                                                             angle: int) -> None:
    start, out = applied_in_session(plan, text)
    assert changed(start, out) == {2} and labels(out)[1].angle_deg == angle


def test_the_in_between_tilt_with_no_such_step_is_asked() -> None:
    out = not_applied_in_session(POUR, "tilt step 3 to -45", "the intermediate tilt should be -30")
    assert out.question is not None and "between upright" in out.question.text


@pytest.mark.parametrize(("plan", "text", "step", "angle", "seconds"), [
    (POUR, "drop step 3 to -80 degrees", 3, -80, None),
    (POUR, "lower step 1 to 2 seconds", 1, None, 2.0),
    (STUDY, "reduce step 2 to 1 second", 2, None, 1.0),
])
def test_a_value_after_a_verb_of_lowering_is_set_not_deleted(plan: str, text: str, step: int, angle: int | None,
                                                               seconds: float | None) -> None:
    start, out = applied_in_session(plan, text)
    assert changed(start, out) == {step}
    if angle is not None:
        assert labels(out)[step - 1].angle_deg == angle
    if seconds is not None:
        assert durations(out)[step - 1] == seconds


def test_drop_a_step_without_a_value_still_deletes_it() -> None:
    start, out = applied_in_session(VISION, "drop step 2")
    assert len(labels(out)) == len(labels(start)) - 1


# ------------------------------------------------- no stop at an angle on the way


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "don't pause at -45 halfway, just tilt all the way to the full tilt"),
    ("pouring-vision", "no stop at the -45 tilt please"),
    (POUR, "please no halting at -45, move straight to step 3"),
])
def test_no_stop_at_an_angle_deletes_the_step_at_that_angle(plan: str, text: str) -> None:
    start, out = applied_in_session(plan, text)
    assert labels(out) == [label for k, label in enumerate(labels(start), 1) if k != 2]


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "no stopping at -60 on the way"),  # no step at -60
    (STUDY, "never pause at 45 in between"),  # two steps turn to 45
])
def test_no_stop_at_an_angle_the_plan_does_not_settle_is_asked(plan: str, text: str) -> None:
    not_applied_in_session(plan, text)


@pytest.mark.parametrize("text", ["step 3 is too low, put it on the surface",
                                  "step 3 is too low, put it onto the surface"])
def test_a_step_too_low_put_on_the_surface_touches(text: str) -> None:
    start, out = applied_in_session(VISION, text)
    assert changed(start, out) == {3} and labels(out)[2].vertical == "touching"


# ------------------------------------------------- no more pushing through the tray at a point


@pytest.mark.parametrize(("text", "step"), [
    ("stop digging into the tray at the top edge, sitting on the surface is fine", 5),
    ("quit stabbing below the surface at the center", 3),
    ("please no more pressing under the tray at the centre", 3),
])
def test_no_more_pushing_through_the_tray_at_a_point_makes_the_step_below_there_touch(text: str, step: int) -> None:
    start, out = applied_in_session(VISION, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].vertical == "touching"


@pytest.mark.parametrize(("plan", "text"), [
    (STUDY, "no more pushing into the tray at the top left corner"),  # no step is below there
    (VISION, "no more pushing through the tray at the left edge"),  # the left edge step is above
])
def test_no_more_pushing_where_no_step_is_below_is_asked(plan: str, text: str) -> None:
    not_applied_in_session(plan, text)
