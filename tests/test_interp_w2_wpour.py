"""Session 7, second wave: pouring requests that were applied the wrong way (a graded verb read as an
amount, a pose named by "halfway" read as half a glass, a purpose's foreign object missed, "not so
hurry" read as hurrying, "all of it" read as one step or as the jug's water, a copy placed "after it"
copied twice). Every sentence is our own (never a paraphrase suite's sentence nor a light rewording
of one). Expectations come from the start plan's labels and durations (replan examples, listed
below) and from what the sentence plainly asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import (
    POUR,
    applied_in_session,
    durations,
    labels,
    not_applied_in_session,
    session_outcome,
)
from replan.bt import BehaviorTree, Repeat
from replan.refine.backend import OutcomeKind

START_TILTS = [0.0, -45.0, -90.0, 0.0]


def _tilts(tree: BehaviorTree) -> list[float]:
    return [label.angle_deg for label in labels(tree)]


def _cycles(tree: BehaviorTree) -> int:
    path = tree.trajectories()[0][0]
    parent = tree.node_at(path[:-1]) if path else None
    return parent.num_cycles if isinstance(parent, Repeat) else 1


# --- "a bit" after a verb of change and its object grades that change: not an amount of water ------------------


@pytest.mark.parametrize("text", ["shift step 2 a little", "nudge it a bit", "tweak the last step a bit",
                                  "change it a bit please"])
def test_a_bit_of_an_open_change_asks(text: str) -> None:
    out = not_applied_in_session(POUR, text)
    assert out.kind is OutcomeKind.QUESTION


@pytest.mark.parametrize("text", ["just a little please", "only pour a bit"])
def test_a_bit_alone_is_still_a_small_amount(text: str) -> None:
    start, tree = applied_in_session(POUR, text)
    assert abs(_tilts(tree)[2]) < abs(_tilts(start)[2])  # the deepest tilt is shallower: less water


# --- "halfway" before a pose noun names that pose, not half a glass ------------------------------------------------


@pytest.mark.parametrize("text", ["remove the halfway tilt", "delete the halfway point please",
                                  "drop the halfway step"])
def test_a_halfway_pose_is_no_amount(text: str) -> None:
    # "the halfway tilt" names a pose (relative.described_steps reads it as the one tilt between upright and
    # the deepest), never half a glass: either that pose is removed and the deepest tilt kept, or it asks
    start, _, out = session_outcome(POUR, text)
    if out.kind is OutcomeKind.APPLIED:
        assert len(_tilts(out.tree)) == len(_tilts(start)) - 1
        assert min(_tilts(out.tree)) == min(_tilts(start))  # the pour itself is unchanged: no amount read
        assert _tilts(start)[1] not in _tilts(out.tree)  # the in-between tilt (step 2) is the one removed
    else:
        assert out.tree == start


@pytest.mark.parametrize("text", ["only fill the glass halfway", "fill it halfway please"])
def test_halfway_alone_is_still_less_water(text: str) -> None:
    start, tree = applied_in_session(POUR, text)
    assert abs(_tilts(tree)[2]) < abs(_tilts(start)[2])


# --- the object of a purpose after "use" is a thing handled: a foreign one is refused ------------------------------


@pytest.mark.parametrize(("text", "thing"), [
    ("use the leftover in the jug to water my orchid", "orchid"),
    ("using what is left in the jug to fill my kettle", "kettle"),
    ("take the jug to top up the vase over there", "vase"),
    ("use it all to fill my thermos", "thermos"),
])
def test_a_purpose_with_a_foreign_object_is_refused(text: str, thing: str) -> None:
    out = not_applied_in_session(POUR, text)
    assert out.kind is OutcomeKind.REFUSED and out.refusal is not None, out.messages
    assert thing in out.refusal.out_of_scope, out.refusal


@pytest.mark.parametrize("text", ["use the rest of the jug to fill the glass", "use the jug to pour slower"])
def test_a_purpose_within_the_plan_still_applies(text: str) -> None:
    start, tree = applied_in_session(POUR, text)
    assert tree != start


# --- "not so hurry" / "not too much hurry": slower, not a wish to hurry --------------------------------------------


@pytest.mark.parametrize(("text", "step"), [("not so hurry on step 4", 4), ("not too much hurry at step 2, please", 2),
                                            ("please not so rush the first step", 1),
                                            ("the last step not so much hurry", 4)])
def test_not_so_hurry_is_slower(text: str, step: int) -> None:
    start, tree = applied_in_session(POUR, text)
    before, after = durations(start), durations(tree)
    assert after[step - 1] > before[step - 1]
    assert [d for k, d in enumerate(after) if k != step - 1] == [d for k, d in enumerate(before) if k != step - 1]


@pytest.mark.parametrize(("text", "step"), [("hurry on step 4", 4), ("hurry up step 2", 2)])
def test_hurry_is_still_faster(text: str, step: int) -> None:
    start, tree = applied_in_session(POUR, text)
    assert durations(tree)[step - 1] < durations(start)[step - 1]


# --- "all of it" with a verb of running is the whole plan (not the step just changed, not the jug's water) --------


@pytest.mark.parametrize(("first", "text", "runs"), [
    ("put step 2 over the center of the glass", "do all of it again", 2),
    ("make step 3 tilt to 80 degrees", "repeat all of it three times", 3),
    ("slow down step 4", "redo all of it twice", 2),
])
def test_all_of_it_run_again_is_the_whole_plan(first: str, text: str, runs: int) -> None:
    _, before, out = session_outcome(POUR, first, text)
    assert out.kind is OutcomeKind.APPLIED, out.messages
    assert _cycles(out.tree) == runs
    assert labels(out.tree) == labels(before)  # every pose as it is now, none copied or dropped


def test_pour_all_of_it_is_still_the_jugs_water() -> None:
    start, tree = applied_in_session(POUR, "make step 1 take 3 s", "pour all of it")
    assert _cycles(tree) == 1
    assert len(labels(tree)) > len(labels(start))  # the pour goes on (a longer hold), not a repeated plan


# --- a copy placed by a pronoun of the copied steps: beside them, copied once --------------------------------------


def test_copy_placed_right_before_the_original() -> None:
    start, tree = applied_in_session(POUR, "clone step 2 and insert the duplicate right before the original")
    assert labels(tree) == [labels(start)[k] for k in (0, 1, 1, 2, 3)]


def test_copies_placed_after_them() -> None:
    start, tree = applied_in_session(POUR, "duplicate steps 2 to 3 and paste the copy after them")
    assert labels(tree) == [labels(start)[k] for k in (0, 1, 2, 1, 2, 3)]


def test_copy_placed_straight_after_itself() -> None:
    start, tree = applied_in_session(POUR, "copy step 1 and put the copy straight after it")
    assert labels(tree) == [labels(start)[k] for k in (0, 0, 1, 2, 3)]
    assert durations(tree) == [durations(start)[k] for k in (0, 0, 1, 2, 3)]


def test_copy_placed_after_another_step_keeps_its_place() -> None:
    start, tree = applied_in_session(POUR, "copy step 2 and put the copy straight after step 3")
    assert labels(tree) == [labels(start)[k] for k in (0, 1, 2, 1, 3)]


# --- the object of a wish with its subject ("i want X") is a thing wanted: a foreign one is refused --------------


@pytest.mark.parametrize(("text", "thing"), [("we would like tea instead of water", "tea"),
                                             ("i need lemonade in the glass", "lemonade"),
                                             ("honestly i would prefer juice, the water is boring", "juice")])
def test_a_wished_foreign_drink_is_refused(text: str, thing: str) -> None:
    out = not_applied_in_session(POUR, text)
    assert out.kind is OutcomeKind.REFUSED and out.refusal is not None, out.messages
    assert thing in out.refusal.out_of_scope, out.refusal


@pytest.mark.parametrize(("text", "step"), [("i want step 3 slower", 3), ("i would prefer step 1 to be slower", 1)])
def test_a_wish_within_the_plan_still_applies(text: str, step: int) -> None:
    start, tree = applied_in_session(POUR, text)
    assert durations(tree)[step - 1] > durations(start)[step - 1]


def test_a_wish_for_more_water_still_pours_more() -> None:
    start, tree = applied_in_session(POUR, "i want more water in the glass")
    assert len(labels(tree)) > len(labels(start)) or abs(_tilts(tree)[2]) > abs(_tilts(start)[2])


# --- a value said in a sentence of its own with a warm evaluation ("low would be lovely") grades the wish before --


@pytest.mark.parametrize(("text", "level"), [("go softer on the stiffness. low would be wonderful", "low"),
                                             ("stiffer please. high would be fantastic", "high")])
def test_a_lovely_value_after_a_stiffness_wish(text: str, level: str) -> None:
    _, tree = applied_in_session(POUR, text)
    assert str(tree.trajectories()[0][1].stiffness) == level


@pytest.mark.parametrize(("text", "step", "seconds"), [("step 2 slower please. 3 s would be lovely", 2, 3.0),
                                                       ("make step 4 faster? 1.5 s would be brilliant", 4, 1.5),
                                                       ("can the first step take longer? 4 s would be fantastic",
                                                        1, 4.0)])
def test_a_lovely_amount_after_a_step_wish_is_that_steps(text: str, step: int, seconds: float) -> None:
    start, tree = applied_in_session(POUR, text)
    before, after = durations(start), durations(tree)
    assert after[step - 1] == seconds
    assert [d for k, d in enumerate(after) if k != step - 1] == [d for k, d in enumerate(before) if k != step - 1]


def test_a_step_judged_wonderful_is_kept() -> None:
    _, before, out = session_outcome(POUR, "step 3 is wonderful")
    assert out.tree == before


# --- "start at X ... and finish there": the end of the plan goes to the place the start names ---------------------


@pytest.mark.parametrize(("text", "place"), [("begin at the right rim and end there as well", "right rim"),
                                             ("please start above the center and finish there as well", "center"),
                                             ("start over the right rim, then end up there too", "right rim")])
def test_finish_there_is_the_place_of_the_start(text: str, place: str) -> None:
    start, tree = applied_in_session(POUR, text)
    before, after = labels(start), labels(tree)
    assert len(after) == len(before)
    assert after[0].ip == place and after[-1].ip == place
    assert after[0].angle_deg == before[0].angle_deg and after[-1].angle_deg == before[-1].angle_deg
    assert after[1:-1] == before[1:-1]


@pytest.mark.parametrize("text", ["put step 2 over the center and stop there too",
                                  "start over the right rim or the center and finish there"])
def test_there_without_one_start_place_is_not_guessed(text: str) -> None:
    not_applied_in_session(POUR, text)


# --- "end / finish (the path) at a new point": the point is placed, at the end --------------------------------------


@pytest.mark.parametrize("text", ["finish beside the glass", "end up beside the glass, upright",
                                  "so end the pour beside the glass"])
def test_ending_at_a_new_point_adds_it_last(text: str) -> None:
    start, tree = applied_in_session(POUR, text)
    before, after = labels(start), labels(tree)
    assert after[:len(before)] == before  # the pour as it was
    assert len(after) == len(before) + 1 and after[-1].ip == "beside" and after[-1].angle_deg == 0


@pytest.mark.parametrize("text", ["stop beside the glass", "pour over the center"])
def test_a_new_point_without_its_place_still_asks(text: str) -> None:
    out = not_applied_in_session(POUR, text)
    assert out.kind is OutcomeKind.QUESTION


# --- "running over" is overflowing: negated after a fill word it is the fill's bound -------------------------------


@pytest.mark.parametrize("text", ["fill it up completely, but do not let it run over",
                                  "top it up to the brim but without it running over",
                                  "make it full to the top, just without the glass running over"])
def test_a_fill_without_running_over_is_a_bounded_fill(text: str) -> None:
    start, tree = applied_in_session(POUR, text)
    assert len(labels(tree)) > len(labels(start))  # the deepest tilt is held longer: more water


def test_running_over_alone_is_too_much() -> None:
    start, tree = applied_in_session(POUR, "the glass keeps running over")
    assert abs(_tilts(tree)[2]) < abs(_tilts(start)[2])


# --- "till" after a determiner is a misheard "tilt" ------------------------------------------------------------------


@pytest.mark.parametrize(("text", "step", "angle"), [("the till of step 3 should be 80", 3, -80.0),
                                                     ("set the till on step 2 to 30", 2, -30.0),
                                                     ("that till at step 2, make it minus 40", 2, -40.0)])
def test_the_till_is_the_tilt(text: str, step: int, angle: float) -> None:
    _, tree = applied_in_session(POUR, text)
    assert _tilts(tree)[step - 1] == angle
    assert [t for k, t in enumerate(_tilts(tree)) if k != step - 1] == \
        [t for k, t in enumerate(START_TILTS) if k != step - 1]


def test_till_as_until_is_kept() -> None:
    start, tree = applied_in_session(POUR, "pour more till the glass is full")
    assert len(labels(tree)) > len(labels(start)) or abs(_tilts(tree)[2]) > 90  # more water, no step's tilt set
