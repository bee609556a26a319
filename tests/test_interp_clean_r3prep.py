"""Cleaning, generic path edits, structure and references to earlier states (round-3 preparation).

Each test uses sentences of its own (not the eval suites') for one construction. Expected plans
are computed from the start plan's labels by list operations written here (the start plan is the
independent source), never read back from the interpreter.
"""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.backend import InterpreterAdapter, OutcomeKind
from replan.refine.interpreter import InterpreterBackend
from replan.refine.refiner import Refiner

CAT = Catalog.builtin()
STUDY = example("cleaning-user-study", CAT)
VISION = example("cleaning-vision", CAT)
POUR = example("pouring-correct", CAT)


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in tree.trajectories()[0][1].waypoints]  # type: ignore[misc]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def _apply(tree: BehaviorTree, request: str) -> BehaviorTree:
    r = InterpreterBackend().refine(tree, request, CAT)
    assert r.question is None and r.refusal is None, (r.question, r.refusal)
    assert r.edits, r.not_understood
    return r.tree


def _session(start: BehaviorTree, *requests: str) -> tuple[BehaviorTree, BehaviorTree]:
    """Apply ``requests`` in one refiner session; returns (plan before the last one, plan after)."""
    r = Refiner(InterpreterAdapter(), CAT)
    sem = before = start
    for text in requests:
        out = r.refine(sem, text)
        assert out.kind is OutcomeKind.APPLIED, out.error
        before, sem = sem, out.tree
    return before, sem


# ----------------------------------------------------------------------------- reordering and copies


@pytest.mark.parametrize(("request_", "step", "to_end"), [
    ("shift step 3 to the very end", 3, True),
    ("please put step 4 at the back", 4, True),
    ("step 2 has to be done last", 2, True),
    ("bring step 5 to the front", 5, False),
    ("step 4 should go first", 4, False),
    ("uh could you um move the third step to the end", 3, True),
    ("so like step five should uh go first", 5, False),
])
def test_a_step_moved_to_the_end_or_the_start(request_: str, step: int, to_end: bool) -> None:
    a = _labels(STUDY.sem)
    moved = a[step - 1]
    rest = [x for k, x in enumerate(a) if k != step - 1]
    expected = [*rest, moved] if to_end else [moved, *rest]
    assert _labels(_apply(STUDY.sem, request_)) == expected


def test_a_duration_said_after_last_is_no_reordering() -> None:
    out = _apply(STUDY.sem, "make step three last two seconds")
    assert _labels(out) == _labels(STUDY.sem)
    assert _durations(out)[2] == 2.0


@pytest.mark.parametrize("request_", ["duplicate step 3", "make a copy of step 3", "clone step 3"])
def test_a_duplicated_step_is_copied_right_after_it(request_: str) -> None:
    a, d = _labels(STUDY.sem), _durations(STUDY.sem)
    out = _apply(STUDY.sem, request_)
    assert _labels(out) == [*a[:3], a[2], *a[3:]]
    assert _durations(out) == [*d[:3], d[2], *d[3:]]


def test_a_duplicated_range_keeps_its_order() -> None:
    a = _labels(STUDY.sem)
    assert _labels(_apply(STUDY.sem, "duplicate steps 2 to 3")) == [*a[:3], a[1], a[2], *a[3:]]


# ----------------------------------------------------------------------------- places named by points


def test_a_point_to_pass_between_two_named_points_goes_between_their_steps() -> None:
    a = _labels(STUDY.sem)  # TP3 top-right corner, TP4 left-edge mid point
    out = _labels(_apply(STUDY.sem, "on the way from the top right corner to the left mid point pass over the center"))
    assert [l.ip for l in out] == [*(l.ip for l in a[:3]), "center", *(l.ip for l in a[3:])]


def test_the_other_side_said_by_ellipsis() -> None:
    a = _labels(STUDY.sem)  # TP4 left-edge mid point -> TP5 right-edge mid point
    said = "between the left edge mid point and the right one, visit the bottom edge mid point"
    out = _labels(_apply(STUDY.sem, said))
    assert [l.ip for l in out] == [*(l.ip for l in a[:4]), "bottom-edge mid point", a[4].ip]


def test_back_and_forth_between_two_points_is_no_place() -> None:
    r = InterpreterBackend().refine(STUDY.sem, "go back and forth between the left mid point and the right one", CAT)
    added = [l.ip for l in _labels(r.tree)[len(_labels(STUDY.sem)):]]
    assert "center" not in added  # no third point was said: nothing is inserted "between" them


def test_the_step_at_a_point_names_that_step() -> None:
    a = _labels(VISION.sem)  # the center is visited once, at step 3
    out = _apply(VISION.sem, "the step over the center has to come last")
    assert _labels(out) == [*a[:2], *a[3:], a[2]]


def test_the_point_step_names_that_step() -> None:
    out = _labels(_apply(VISION.sem, "lower the bottom left corner step onto the tray"))
    a = _labels(VISION.sem)
    assert out[1].vertical == "touching" and out[1].ip == a[1].ip
    assert [x for k, x in enumerate(out) if k != 1] == [x for k, x in enumerate(a) if k != 1]


def test_the_approach_point_is_step_1() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "approach via the top edge mid point rather than the top left corner"))
    assert out[0].ip == "top-edge mid point" and out[1:] == a[1:]


def test_after_the_last_one_is_a_new_step_at_the_end() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "after the last one head to the center and press it onto the tray"))
    assert out[:-1] == a and (out[-1].ip, out[-1].vertical) == ("center", "touching")


def test_a_new_step_said_by_its_ordinal() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "add a sixth step above the bottom edge mid point"))
    assert out[:-1] == a and out[-1].ip == "bottom-edge mid point"
    out = _labels(_apply(STUDY.sem, "add a third step above the center"))
    assert out[:2] == a[:2] and out[2].ip == "center" and out[3:] == a[2:]


# ----------------------------------------------------------------------------- negation


@pytest.mark.parametrize("request_", [
    "don't delete any steps, only put step 4 on the tray",
    "no need to remove anything, just have step 4 touch",
])
def test_a_negated_verb_is_never_applied(request_: str) -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, request_))
    assert len(out) == len(a) and out[3].vertical == "touching"
    assert [x for k, x in enumerate(out) if k != 3] == [x for k, x in enumerate(a) if k != 3]


def test_a_negated_verb_with_a_step_object_keeps_that_step() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "never remove step 3, make it touch the tray"))
    assert len(out) == len(a) and out[2].ip == a[2].ip


@pytest.mark.parametrize("request_", [
    "after step 1 no pose should hover",
    "none of the steps after step 1 may stay in the air",
])
def test_a_negated_universal_is_the_opposite_for_every_step_in_scope(request_: str) -> None:
    out = _labels(_apply(STUDY.sem, request_))
    assert out[0] == _labels(STUDY.sem)[0]
    assert [l.vertical for l in out[1:]] == ["touching"] * (len(out) - 1)


def test_a_negated_universal_without_scope_asks_about_the_approach() -> None:
    r = InterpreterBackend().refine(STUDY.sem, "not a single step should float", CAT)
    assert r.question is not None and r.tree == STUDY.sem


def test_no_rotation_anywhere_is_a_rule_for_every_step() -> None:
    out = _labels(_apply(STUDY.sem, "no spinning at all"))
    assert [l.angle_deg for l in out] == [0] * len(out)
    assert [l.ip for l in out] == [l.ip for l in _labels(STUDY.sem)]


def test_a_kept_conjunct_asks_for_no_change() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "leave the mid points as they are and move step 2 over the center"))
    assert out[1].ip == "center" and [x for k, x in enumerate(out) if k != 1] == [x for k, x in enumerate(a) if k != 1]


# ----------------------------------------------------------------------------- the last change, again or undone


def test_the_same_change_on_the_step_after_the_focus() -> None:
    before, out = _session(STUDY.sem, "lower step 2 onto the tray", "same thing for the one after that")
    a, b = _labels(before), _labels(out)
    assert b[2].vertical == "touching" and b[2].ip == a[2].ip
    assert [x for k, x in enumerate(b) if k != 2] == [x for k, x in enumerate(a) if k != 2]


def test_the_same_change_on_a_named_step() -> None:
    before, out = _session(STUDY.sem, "rotate step 4 to minus 90 degrees", "ok and step 2 the same way")
    assert _labels(out)[1].angle_deg == -90 and _labels(out)[3].angle_deg == -90
    assert [x for k, x in enumerate(_labels(out)) if k != 1] == [x for k, x in enumerate(_labels(before)) if k != 1]


def test_a_relative_change_is_repeated_as_a_change() -> None:
    start = _labels(STUDY.sem)
    _, out = _session(STUDY.sem, "rotate step 2 by 30 degrees", "do the same to step 3")
    assert _labels(out)[2].angle_deg == start[2].angle_deg + 30


def test_a_said_duration_is_repeated_as_that_duration() -> None:
    _, out = _session(POUR.sem, "step 2 should take 4 seconds", "the next one too")
    assert _durations(out)[1:3] == [4.0, 4.0]


def test_a_speed_change_is_repeated_as_a_ratio() -> None:
    start = _durations(STUDY.sem)
    _, out = _session(STUDY.sem, "make step 2 slower", "and step 4 too")
    assert _durations(out)[3] == pytest.approx(start[3] * _durations(out)[1] / start[1])


def test_a_correction_moves_the_change_to_the_step_meant() -> None:
    start = _labels(STUDY.sem)
    _, out = _session(STUDY.sem, "make step 4 touch the tray", "no not that one, I meant step 5")
    b = _labels(out)
    assert b[3] == start[3] and b[4].vertical == "touching" and b[:3] == start[:3]


def test_put_back_how_it_was_restores_the_value_before_the_last_change() -> None:
    start = _labels(POUR.sem)
    _, out = _session(POUR.sem, "tilt step 3 to minus 70 degrees", "hmm put it back the way it was")
    assert _labels(out) == start


def test_without_an_earlier_change_same_asks() -> None:
    r = Refiner(InterpreterAdapter(), CAT)
    out = r.refine(STUDY.sem, "do the same for the next step")
    assert out.kind is OutcomeKind.QUESTION


# ----------------------------------------------------------------------------- complaints about regions


def test_a_dirty_edge_is_wiped() -> None:
    start = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "the left edge still looks dirty"))
    assert out[:len(start)] != start  # the path now touches
    new = {l.ip for l in out[len(start):]}
    assert "bottom-left corner" in new  # the one cell of the left column the start path does not cross
    assert not new & {"top-right corner", "bottom-right corner", "right-edge mid point"}
    assert all(l.vertical == "touching" for l in out[1:])


def test_only_cleans_part_asks_for_the_rest() -> None:
    _, touching = _session(STUDY.sem, "every step after the first should touch the tray")
    out = _labels(_apply(touching, "it just wipes the top half"))
    new = {l.ip for l in out[len(_labels(touching)):]}
    assert new & {"bottom-left corner", "bottom-right corner", "bottom-edge mid point"}
    assert all(l.vertical == "touching" for l in out[1:])


# ----------------------------------------------------------------------------- lists of steps said in speech


def test_a_bare_list_of_step_numbers_is_a_list() -> None:
    out = _labels(_apply(STUDY.sem, "um steps three four five need to touch"))
    assert [l.vertical for l in out] == ["above", "above", "touching", "touching", "touching"]


def test_a_revision_undoes_the_last_change_and_reads_the_one_meant() -> None:
    start = _durations(POUR.sem)
    _, out = _session(POUR.sem, "speed up every step", "no, not quicker, I meant slower")
    assert all(b > a for a, b in zip(start, _durations(out), strict=True))
    assert _labels(out) == _labels(POUR.sem)


def test_undoing_a_contact_change_restores_the_stiffness_it_set() -> None:
    start = STUDY.sem.trajectories()[0][1].stiffness
    _, out = _session(STUDY.sem, "press step 3 onto the tray", "undo that")
    assert _labels(out) == _labels(STUDY.sem)
    assert out.trajectories()[0][1].stiffness == start


def test_an_imperative_negated_vertical_is_the_rejected_one() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "at step 3 stop keeping it floating above, push it down onto the tray"))
    assert out[2].vertical == "touching" and out[2].ip == a[2].ip
    assert [x for k, x in enumerate(out) if k != 2] == [x for k, x in enumerate(a) if k != 2]


def test_a_complaint_that_it_does_not_touch_asks_for_contact() -> None:
    out = _labels(_apply(STUDY.sem, "it does not touch the tray at all, it just floats over it"))
    assert all(l.vertical == "touching" for l in out[1:])


def test_a_contact_wish_after_a_step_is_the_steps_after_it() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "would you make the sponge touch the tray after the second step"))
    assert len(out) == len(a) and out[:2] == a[:2]
    assert [l.vertical for l in out[2:]] == ["touching"] * (len(a) - 2)


def test_a_vague_point_of_a_named_step_is_that_step() -> None:
    out = _labels(_apply(STUDY.sem, "the corner of step 3 should be touched"))
    assert out[2].vertical == "touching" and out[2].ip == _labels(STUDY.sem)[2].ip


def test_the_middle_steps_are_the_central_ones() -> None:
    start = _durations(POUR.sem)  # four steps: the middle two are 2 and 3
    out = _durations(_apply(POUR.sem, "make the middle two steps slower"))
    assert out[0] == start[0] and out[3] == start[3] and out[1] > start[1] and out[2] > start[2]
    r = InterpreterBackend().refine(POUR.sem, "make the middle step slower", CAT)  # no middle of four
    assert r.question is not None


def test_the_step_beside_the_focus() -> None:
    start = _labels(STUDY.sem)
    _, out = _session(STUDY.sem, "rotate step 3 to 0 degrees", "the step just before it should touch the tray")
    assert _labels(out)[1].vertical == "touching" and _labels(out)[1].ip == start[1].ip
    assert _labels(out)[3] == start[3]


def test_that_new_one_is_the_step_just_added() -> None:
    _, out = _session(STUDY.sem, "add a step at the end above the center", "make that new one touch")
    assert (_labels(out)[-1].ip, _labels(out)[-1].vertical) == ("center", "touching")


def test_a_rotation_said_too_large_with_the_value_that_would_do() -> None:
    a = _labels(STUDY.sem)  # step 3 turns -45
    out = _labels(_apply(STUDY.sem, "step 3 should not rotate so far, 20 would be fine"))
    assert out[2].angle_deg == -20
    assert [x for k, x in enumerate(out) if k != 2] == [x for k, x in enumerate(a) if k != 2]


@pytest.mark.parametrize(("request_", "kept"), [
    ("every step but step 3 should touch", 3),
    ("all the steps apart from the last one should touch", 5),
    ("everything other than the first step should touch the tray", 1),
])
def test_but_after_a_universal_is_exceptive(request_: str, kept: int) -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, request_))
    assert out[kept - 1] == a[kept - 1]
    assert [l.vertical for k, l in enumerate(out, start=1) if k != kept] == ["touching"] * (len(a) - 1)


def test_two_ordinals_sharing_a_noun_name_two_steps() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "exchange the second and the last steps"))
    assert out == [a[0], a[4], a[2], a[3], a[1]]


def test_the_same_change_on_a_list_of_steps() -> None:
    _, out = _session(STUDY.sem, "make step 2 touch", "same for steps 4 and 5")
    assert [l.vertical for l in _labels(out)] == ["above", "touching", "above", "touching", "touching"]


def test_dirt_left_at_a_point_is_wiped_there() -> None:
    out = _labels(_apply(STUDY.sem, "there is still some dirt on the bottom right corner"))
    assert ("bottom-right corner", "touching") in [(l.ip, l.vertical) for l in out]


@pytest.mark.parametrize(("request_", "a", "b"), [
    ("step 2 and step 3 are in the wrong order", 2, 3),
    ("the last two steps should be the other way round", 4, 5),
])
def test_a_wrong_order_of_two_steps_is_a_swap(request_: str, a: int, b: int) -> None:
    start = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, request_))
    expected = list(start)
    expected[a - 1], expected[b - 1] = start[b - 1], start[a - 1]
    assert out == expected


def test_a_wrong_order_of_a_range_is_reversed() -> None:
    start = _labels(STUDY.sem)
    assert _labels(_apply(STUDY.sem, "steps 3 to 5 are in reverse order")) == [*start[:2], *start[2:][::-1]]


def test_lifting_after_the_last_step_is_a_retreat() -> None:
    _, touching = _session(STUDY.sem, "every step after the first should touch the tray")
    a = _labels(touching)
    out = _labels(_apply(touching, "lift the sponge up after the last step"))
    assert out[:-1] == a
    assert (out[-1].ip, out[-1].vertical, out[-1].angle_deg) == (a[-1].ip, "above", a[-1].angle_deg)


def test_removing_one_of_two_different_steps_asks() -> None:
    r = InterpreterBackend().refine(STUDY.sem, "steps 1 and 2 look the same, delete one of them", CAT)
    assert r.question is not None and r.tree == STUDY.sem


def test_a_copy_said_with_a_position_goes_there() -> None:
    a = _labels(STUDY.sem)
    assert _labels(_apply(STUDY.sem, "copy step 2 to the end")) == [*a, a[1]]


def test_a_bare_step_after_a_change_repeats_nothing() -> None:
    r = Refiner(InterpreterAdapter(), CAT)
    first = r.refine(STUDY.sem, "make step 3 touch")
    assert first.success
    assert r.refine(first.tree, "step 4").kind is not OutcomeKind.APPLIED


def test_copy_that_change_to_a_step() -> None:
    _, out = _session(STUDY.sem, "turn step 2 to minus 90", "now copy that change to step 4")
    assert _labels(out)[3].angle_deg == -90 and _labels(out)[1].angle_deg == -90


def test_a_fault_at_a_point_fixes_the_step_there() -> None:
    a = _labels(VISION.sem)  # step 3: center, below
    out = _labels(_apply(VISION.sem, "it dips into the tray over the center"))
    assert len(out) == len(a) and out[2].ip == "center" and out[2].vertical == "touching"
    assert [x for k, x in enumerate(out) if k != 2] == [x for k, x in enumerate(a) if k != 2]


def test_a_described_state_is_not_the_wish() -> None:
    a = _labels(VISION.sem)  # step 5: top-edge mid point, below
    out = _labels(_apply(VISION.sem, "step 5 sits below the surface, raise it so it is just touching"))
    assert out[4].vertical == "touching" and out[:4] == a[:4]


def test_nothing_below_the_surface_fixes_every_step_below() -> None:
    a = _labels(VISION.sem)
    out = _labels(_apply(VISION.sem, "nothing may be under the tray"))
    assert [l.vertical for l in out] == ["touching" if l.vertical == "below" else l.vertical for l in a]


def test_an_exceptive_phrase_after_all_steps() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "keep everything on the tray apart from step 1"))
    assert out[0] == a[0] and all(l.vertical == "touching" for l in out[1:]) and len(out) == len(a)


def test_doing_a_region_in_a_wiping_plan_wipes_it() -> None:
    out = _labels(_apply(STUDY.sem, "please do the bottom half too"))
    new = {l.ip for l in out[len(_labels(STUDY.sem)):]}
    assert new & {"bottom-left corner", "bottom-right corner", "bottom-edge mid point"}
    assert all(l.vertical == "touching" for l in out[1:])


def test_two_step_lists_with_their_own_values() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "steps 2 and 3 touching, steps 4 and 5 above"))
    assert [l.vertical for l in out] == ["above", "touching", "touching", "above", "above"]
    assert [l.ip for l in out] == [l.ip for l in a]


@pytest.mark.parametrize("request_", ["step 3 should be exactly like step 5", "make step 3 identical to step 5"])
def test_a_whole_step_copied_from_another(request_: str) -> None:
    a = _labels(STUDY.sem)
    out = _apply(STUDY.sem, request_)
    assert _labels(out) == [a[0], a[1], a[4], a[3], a[4]]
    assert out.trajectories()[0][1].stiffness == STUDY.sem.trajectories()[0][1].stiffness


def test_the_tilts_counted() -> None:
    a = _labels(POUR.sem)  # two pouring poses: steps 2 and 3
    out = _labels(_apply(POUR.sem, "swap the two tilts"))
    assert out == [a[0], a[2], a[1], a[3]]


def test_it_after_a_move_is_the_moved_step() -> None:
    a, d = _labels(STUDY.sem), _durations(STUDY.sem)
    out = _apply(STUDY.sem, "shift step 2 to the very end, then make it slower")
    assert _labels(out) == [a[0], *a[2:], a[1]]
    assert _durations(out)[:4] == [d[0], *d[2:]] and _durations(out)[4] > d[1]


def test_a_wish_until_a_step_holds_before_it() -> None:
    _, touching = _session(STUDY.sem, "every step after the first should touch the tray")
    out = _labels(_apply(touching, "keep the sponge above the tray until step 4"))
    assert [l.vertical for l in out] == ["above", "above", "above", "touching", "touching"]


def test_a_point_not_wanted_is_never_the_target() -> None:
    r = InterpreterBackend().refine(STUDY.sem, "I do not want step 4 at the bottom edge mid point", CAT)
    assert r.question is not None and r.tree == STUDY.sem
    out = _labels(_apply(STUDY.sem, "I don't want step 4 at the left edge, put it over the center instead"))
    assert out[3].ip == "center" and len(out) == len(_labels(STUDY.sem))


def test_a_bare_value_revises_the_last_change_in_its_unit() -> None:
    _, out = _session(STUDY.sem, "turn step 4 to 10 degrees", "no wait, make it 20")
    assert _labels(out)[3].angle_deg == 20
    _, out = _session(POUR.sem, "step 1 should take 3 seconds", "actually make it 5")
    assert _durations(out)[0] == 5.0


def test_a_bare_value_after_a_change_without_a_number_asks() -> None:
    r = Refiner(InterpreterAdapter(), CAT)
    first = r.refine(STUDY.sem, "make step 3 touch the tray")
    assert r.refine(first.tree, "make it 4").kind is OutcomeKind.QUESTION


def test_that_was_wrong_revert_it() -> None:
    _, out = _session(STUDY.sem, "move step 4 over the center", "that was wrong, revert it")
    assert _labels(out) == _labels(STUDY.sem)


@pytest.mark.parametrize("request_", [
    "leave step 4 alone and make steps 3 to 5 touch",
    "make steps 3 to 5 touch, but keep step 4 as it is",
])
def test_a_kept_step_is_spared_from_a_range(request_: str) -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, request_))
    assert out[3] == a[3] and out[2].vertical == "touching" and out[4].vertical == "touching"


def test_an_ordinal_count_without_a_noun_names_steps() -> None:
    start = _durations(STUDY.sem)
    out = _durations(_apply(STUDY.sem, "the final two should go faster"))
    assert out[:3] == start[:3] and out[3] < start[3] and out[4] < start[4]
    out_l = _labels(_apply(STUDY.sem, "the last but one step should touch"))
    assert [l.vertical for l in out_l] == ["above", "above", "above", "touching", "above"]


def test_except_the_last_one_after_every_step() -> None:
    out = _labels(_apply(STUDY.sem, "have every step touch the tray except the last one"))
    assert [l.vertical for l in out] == ["touching"] * 4 + ["above"]


@pytest.mark.parametrize(("request_", "step", "to"), [
    ("move step 4 one step earlier", 4, 3),
    ("shift step 2 two places later", 2, 4),
    ("step 5 should come one earlier", 5, 4),
])
def test_a_step_moved_by_a_count(request_: str, step: int, to: int) -> None:
    a = _labels(STUDY.sem)
    rest = [x for k, x in enumerate(a, start=1) if k != step]
    expected = [*rest[:to - 1], a[step - 1], *rest[to - 1:]]
    assert _labels(_apply(STUDY.sem, request_)) == expected


def test_a_step_moved_past_the_end_asks() -> None:
    r = InterpreterBackend().refine(STUDY.sem, "move step 5 one step later", CAT)
    assert r.question is not None and r.tree == STUDY.sem


def test_bringing_it_back_over_a_point_moves_the_return() -> None:
    a = _labels(POUR.sem)  # step 4 returns to the start pose
    out = _labels(_apply(POUR.sem, "once it has poured, bring it back over the center instead"))
    assert len(out) == len(a) and out[3].ip == "center" and out[:3] == a[:3]


def test_a_step_under_not_is_left_out() -> None:
    a = _labels(STUDY.sem)
    out = _labels(_apply(STUDY.sem, "not step 2, step 3 should touch"))
    assert out[1] == a[1] and out[2].vertical == "touching"


def test_a_step_and_the_next_one() -> None:
    out = _labels(_apply(STUDY.sem, "step 3 and the next one should touch the tray"))
    assert [l.vertical for l in out] == ["above", "above", "touching", "touching", "above"]
