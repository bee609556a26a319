"""Round-3 development half, cleaning: the general causes behind its silently wrong answers, each
tested on sentences of our own (not in the paraphrase suite). Expectations come from the start
plans' labels and durations (replan examples), never from the interpreter."""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.edits import Move, RepeatNodes, ReplaceRange
from replan.refine.interpreter import InterpreterBackend

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()
VISION = "cleaning-vision"  # right-edge above 2 s; bottom-left above 2.2; center below 1.6; left-edge above 1.6;
#                             top-edge below 1.8; all turning 0
STUDY = "cleaning-user-study"  # top-left 0° 2 s; top-left 45° 1.5 s; top-right -45°; left-edge 45°; right-edge 90°


def _traj(tree: BehaviorTree):  # type: ignore[no-untyped-def]
    return tree.trajectories()[0][1]


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in _traj(tree).waypoints]  # type: ignore[misc]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in _traj(tree).waypoints]


def _refine(plan: str, text: str):  # type: ignore[no-untyped-def]
    start = example(plan, CAT).sem
    return start, BACKEND.refine(start, text, CAT)


def _applied(plan: str, text: str) -> tuple[BehaviorTree, BehaviorTree]:
    start, r = _refine(plan, text)
    assert r.question is None and r.refusal is None and r.edits, (r.question, r.refusal, r.not_understood)
    return start, r.tree


def _asked(plan: str, text: str) -> None:
    start, r = _refine(plan, text)
    assert r.question is not None and r.edits == () and r.tree == start


# ----------------------------------------------------------------------------- negated speed


@pytest.mark.parametrize("text", ["please do not slow things down, only turn step 3 to 10 degrees",
                                  "never slow it down, just rotate step 3 to 10 degrees"])
def test_a_negated_change_of_speed_keeps_the_timing(text: str) -> None:
    start, out = _applied(STUDY, text)
    assert _durations(out) == _durations(start)
    assert _labels(out)[2].angle_deg == 10


@pytest.mark.parametrize("text", ["don't speed anything up, only turn step 3 to 10 degrees",
                                  "never slow it down; just rotate step 3 to 10 degrees"])
def test_a_negated_speed_the_reader_does_not_cover_asks_rather_than_changing_the_timing(text: str) -> None:
    start, r = _refine(STUDY, text)
    assert r.edits == () and r.question is not None and _durations(r.tree) == _durations(start)


# ----------------------------------------------------------------------------- ratio to the current duration


@pytest.mark.parametrize(("text", "factor"), [("step 2 should take twice what it takes now", 2.0),
                                              ("let step 2 last half its current duration", 0.5)])
def test_n_times_what_it_does_now_scales_the_duration(text: str, factor: float) -> None:
    start, out = _applied(VISION, text)
    assert len(_labels(out)) == len(_labels(start))  # no repetition
    assert _durations(out)[1] == pytest.approx(_durations(start)[1] * factor)


# ----------------------------------------------------------------------------- signed durations


def test_a_signed_duration_is_an_increment_of_each_step() -> None:
    start, out = _applied(VISION, "steps 2 and 3: +1 s each")
    a, b = _durations(start), _durations(out)
    assert (b[1], b[2]) == pytest.approx((a[1] + 1, a[2] + 1))
    assert (b[0], b[3], b[4]) == (a[0], a[3], a[4])


# ----------------------------------------------------------------------------- singular descriptions


def test_a_singular_description_narrowed_by_its_place() -> None:
    _, out = _applied(VISION, "lift the step that goes below the tray at the top edge so it touches")
    assert [str(l.vertical) for l in _labels(out)] == ["above", "above", "below", "above", "touching"]


def test_a_singular_description_that_fits_two_steps_asks() -> None:
    _asked(VISION, "remove the step that is under the tray")


def test_a_plural_description_still_takes_every_step_that_fits() -> None:
    _, out = _applied(VISION, "remove the steps that are under the tray")
    assert [l.ip for l in _labels(out)] == ["right-edge mid point", "bottom-left corner", "left-edge mid point"]


# ----------------------------------------------------------------------------- clauses and bare numbers


def test_comma_and_step_n_should_starts_a_new_clause() -> None:
    _, out = _applied(VISION, "step 2 should go to the center, and step 4 should touch the tray")
    b = _labels(out)
    assert (b[1].ip, str(b[1].vertical)) == ("center", "above")
    assert (b[3].ip, str(b[3].vertical)) == ("left-edge mid point", "touching")


def test_a_bare_number_as_subject_is_a_step() -> None:
    _, out = _applied(STUDY, "leave 2 alone, 3 should be at the center")
    assert [l.ip for l in _labels(out)] == ["top-left corner", "top-left corner", "center", "left-edge mid point",
                                            "right-edge mid point"]


def test_a_place_of_a_step_the_plan_lacks_asks() -> None:
    _asked(STUDY, "8 needs to be at the center")


# ----------------------------------------------------------------------------- path edits


def test_replace_a_range_with_a_single_pose() -> None:
    _, r = _refine(STUDY, "replace steps 3 to 5 with one pose over the center")
    assert r.question is None and len(r.edits) == 1 and isinstance(r.edits[0], ReplaceRange)
    assert [l.ip for l in _labels(r.tree)] == ["top-left corner", "top-left corner", "center"]


def test_replace_steps_not_in_a_row_with_a_single_pose_asks() -> None:
    _asked(STUDY, "replace steps 2 and 5 with a single pose at the center")


def test_a_telegraphic_reorder_moves_the_step() -> None:
    _, r = _refine(VISION, "reorder: bottom-left pose after the center one")
    assert r.question is None and r.edits and isinstance(r.edits[0], Move)
    assert [l.ip for l in _labels(r.tree)] == ["right-edge mid point", "center", "bottom-left corner",
                                               "left-edge mid point", "top-edge mid point"]


# ----------------------------------------------------------------------------- repetition and conditions


def test_the_zigzag_n_x_repeats_the_task() -> None:
    _, r = _refine(STUDY, "run the zig zag 3x please")
    assert r.question is None and len(r.edits) == 1
    assert isinstance(r.edits[0], RepeatNodes) and r.edits[0].times == 3


def test_a_holding_condition_is_never_read_as_an_edit() -> None:
    _asked(VISION, "ensure the robot is holding the sponge first, or else stay still")


# ----------------------------------------------------------------------------- spelling


def test_a_swap_of_two_letters_beats_an_extra_letter() -> None:
    start, out = _applied(VISION, "make steps 1 adn 2 take 3 s")
    assert _durations(out)[:2] == [3.0, 3.0]
    assert _durations(out)[2:] == _durations(start)[2:]


# ----------------------------------------------------------------------------- durations said other ways


def test_milliseconds_are_a_duration() -> None:
    start, out = _applied(VISION, "step 3: 1200 ms")
    assert _durations(out)[2] == pytest.approx(1.2)
    assert _durations(out)[:2] == _durations(start)[:2]


def test_take_a_second_is_one_second_and_a_second_time_still_repeats() -> None:
    _, out = _applied(VISION, "the first two steps should take a second each")
    assert _durations(out)[:2] == [1.0, 1.0]
    _, r = _refine(VISION, "do step 4 a second time")
    assert len(_labels(r.tree)) == 6


def test_give_a_step_an_extra_second_adds_to_its_duration() -> None:
    start, out = _applied(VISION, "give step 2 an extra second")
    assert _durations(out)[1] == pytest.approx(_durations(start)[1] + 1)
