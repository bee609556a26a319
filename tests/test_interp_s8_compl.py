"""Session 8: complaints and indirect wishes (``complaints.py``, the polite "I wonder if" in
``scope.py``). Every sentence is our own, written before the rules (never a paraphrase suite's
sentence or a light rewording of one). Expectations come from the start plans' labels, durations
and stiffness (``interp_cases``: VISION, STUDY, POUR) and from what each sentence plainly says.

Probe set (``tests/probe_s8_compl.py``: 40 requests of our own over both tasks, written and given
their results before any change; run it with ``PYTHONPATH=src python tests/probe_s8_compl.py``):
BEFORE 22 right + 8 right by asking (a question where one was acceptable) / 3 asked / 0 refused / 7
silently wrong; after 33 + 6 / 0 / 0 / 1 (the one left: "I wonder if it could wipe the bottom left
corner as well" on the vision plan puts every step in contact, the cleaning reader's reading of
"wipe X"). Its 12 later requests: before 3 + 5 / 0 / 0 / 4, after 10 + 2 / 0 / 0 / 0.
"""

from __future__ import annotations

import pytest

from interp_cases import CAT, POUR, STUDY, VISION, applied, asked, changed, durations, interpret, labels, session
from replan.catalog import pour_onset_deg
from replan.refine.interpreter import InterpreterBackend

BACKEND = InterpreterBackend()


def _verticals(plan: str, text: str) -> tuple[list[str], list[str]]:
    start, out = applied(plan, text)
    return [label.vertical for label in labels(start)], [label.vertical for label in labels(out)]


def _stiffness(tree) -> str:  # type: ignore[no-untyped-def]
    return tree.trajectories()[0][1].stiffness


# --- too much force: below -> touching; only touching -> softer; no contact -> asked -----------------------------


@pytest.mark.parametrize("text", ["it scrubs way too hard", "the sponge is pushed down with too much pressure, it",
                                  "honestly it wipes so aggressively", "it squashes the sponge flat"])
def test_force_on_a_plan_that_goes_below_makes_those_steps_touch(text: str) -> None:
    before, after = _verticals(VISION, text)  # VISION: steps 3 and 5 below, the others above
    assert after == ["above", "above", "touching", "above", "touching"], (before, after)


def test_force_at_a_place_names_the_steps_there() -> None:
    before, after = _verticals(VISION, "it rubs the top edge far too hard")  # top edge: step 5, below
    assert after == before[:4] + ["touching"]


def test_force_on_a_plan_that_only_touches_makes_the_arm_softer() -> None:
    _, touching = session(STUDY, "make steps 2, 3, 4 and 5 touch the tray", "set the stiffness to high")
    r = BACKEND.refine(touching, "it wipes way too forcefully", CAT)
    assert r.question is None and r.edits
    assert _stiffness(r.tree) in ("low", "medium") and labels(r.tree) == labels(touching)


@pytest.mark.parametrize("text", ["it presses much too hard on the tray", "there is way too much force on the tray"])
def test_force_where_no_step_touches_is_asked(text: str) -> None:
    r = asked(STUDY, text)  # STUDY: every step above the tray
    assert "no step touches" in r.question.text and "make the arm softer" in r.question.alternatives


def test_force_said_as_not_enough_is_not_this_complaint() -> None:
    _, r = interpret(VISION, "it does not press hard enough")
    assert not any("touch the tray'" in d for d in r.descriptions)
    assert [label.vertical for label in labels(r.tree)][2] != "touching" or r.question is not None


# --- a pace at a place: the steps at that place -----------------------------------------------------------------


@pytest.mark.parametrize(("plan", "text", "steps", "slower"), [
    (STUDY, "it rushes through the corners", {1, 2, 3}, True),       # corners: top-left (1, 2), top-right (3)
    (VISION, "it goes too fast over the top edge", {5}, True),
    (VISION, "it kind of crawls along the left edge", {4}, False),
    (POUR, "the jug races past the right rim", {2, 3}, True),
    (STUDY, "it is way too slow at the right edge", {5}, False),
])
def test_pace_at_a_place_changes_the_steps_there(plan: str, text: str, steps: set[int], slower: bool) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == steps
    assert labels(out) == labels(start)
    for k in steps:
        assert (durations(out)[k - 1] > durations(start)[k - 1]) == slower


def test_pace_at_a_place_no_step_visits_is_asked() -> None:
    r = asked(STUDY, "it goes too fast over the bottom right corner")  # no step at the bottom-right corner
    assert "bottom-right corner" in r.question.text


def test_pace_between_two_places_is_not_read_as_the_steps_at_both() -> None:
    _, r = interpret(STUDY, "it goes too fast from the top left corner to the top right corner")
    assert not any(d.startswith("read 'it goes too fast from") for d in r.descriptions)


# --- the whole motion takes too long: every step faster -----------------------------------------------------------


@pytest.mark.parametrize(("plan", "text"), [(POUR, "it takes forever"), (STUDY, "honestly this takes way too long"),
                                            (POUR, "why does the whole thing take so long")])
def test_the_whole_taking_too_long_makes_every_step_faster(plan: str, text: str) -> None:
    start, out = applied(plan, text)
    assert labels(out) == labels(start)
    assert all(a < b for a, b in zip(durations(out), durations(start), strict=True))


def test_a_part_taking_too_long_is_not_the_whole() -> None:
    _, r = interpret(POUR, "it takes ages to get back upright")
    assert not any("make every step faster" in d for d in r.descriptions)


# --- a wish that it did not happen: the complaint that it happens -----------------------------------------------


def test_rather_it_did_not_press_so_hard() -> None:
    _, after = _verticals(VISION, "I'd rather it didn't press so hard")
    assert after == ["above", "above", "touching", "above", "touching"]


def test_wish_it_did_not_take_so_long() -> None:
    start, out = applied(POUR, "I wish it didn't take so long")
    assert all(a < b for a, b in zip(durations(out), durations(start), strict=True))
    assert labels(out) == labels(start)


def test_nicer_if_it_did_not_rush_through_the_corners() -> None:
    start, out = applied(STUDY, "it would be nice if the sponge didn't rush through the corners")
    assert changed(start, out) == {1, 2, 3}
    assert all(durations(out)[k] > durations(start)[k] for k in range(3))


def test_wish_that_it_did_not_go_somewhere_is_not_read_as_a_complaint() -> None:
    _, r = interpret(VISION, "i wish it did not go to the center")
    assert not any(d.startswith("read 'i wish") for d in r.descriptions)


# --- "I wonder if it could ...": a wish, not a condition ----------------------------------------------------------


def test_wonder_if_it_could_go_slower() -> None:
    start, out = applied(STUDY, "I wonder if it could go a bit slower")
    assert all(a > b for a, b in zip(durations(out), durations(start), strict=True))


def test_wondering_whether_you_could_make_the_last_step_faster() -> None:
    start, out = applied(VISION, "i was wondering whether you could make the last step faster")
    assert changed(start, out) == {5} and durations(out)[4] < durations(start)[4]


def test_wonder_if_it_could_tilt_less() -> None:
    _, out = applied(POUR, "I wonder if it could tilt the jug a bit less")
    deepest = max(abs(label.angle_deg) for label in labels(out))
    assert 0 < deepest < 90


def test_wonder_about_a_state_is_not_a_wish() -> None:
    _, r = interpret(POUR, "i wonder if the glass is even there")
    assert not r.edits


# --- it misses a place: no step there -> asked; already in contact there -> said ------------------------------------


@pytest.mark.parametrize("text", ["it completely misses the bottom right corner",
                                  "the sponge always misses the bottom right corner"])
def test_missing_a_place_no_step_visits_asks_where_to_add_it(text: str) -> None:
    r = asked(STUDY, text)
    assert "bottom-right corner" in r.question.text and r.question.alternatives


def test_missing_a_place_the_plan_already_presses_says_so() -> None:
    r = asked(VISION, "it misses the center")  # step 3 goes below the tray at the center
    assert "step 3" in r.question.text and "already" in r.question.text


def test_missing_a_place_where_the_step_hovers_still_touches_it() -> None:
    before, after = _verticals(STUDY, "it misses the top right corner")  # step 3, above
    assert after == [("touching" if k == 3 else v) for k, v in enumerate(before, start=1)]


# --- a place left unwiped in a plan that wipes elsewhere: the steps there touch ---------------------------------


@pytest.mark.parametrize(("text", "step"), [("the left edge doesn't get wiped at all", 4),
                                            ("there's a dirty streak at the bottom left corner", 2),
                                            ("the right edge is still grimy", 1)])
def test_an_unwiped_place_touches_there_only(text: str, step: int) -> None:
    before, after = _verticals(VISION, text)
    assert after == [("touching" if k == step else v) for k, v in enumerate(before, start=1)]


@pytest.mark.parametrize("text", ["the top edge stays grimy even after it's done", "the centre is still filthy"])
def test_an_unwiped_place_the_plan_already_presses_says_so(text: str) -> None:
    r = asked(VISION, text)  # top edge: step 5, center: step 3, both below the tray
    assert "already" in r.question.text


def test_an_unwiped_place_on_a_plan_that_wipes_nowhere_keeps_the_whole_path_reading() -> None:
    _, r = interpret(STUDY, "the left edge never gets wiped")  # every step above: nothing is wiped anywhere
    assert not any(d.startswith("read 'the left edge") for d in r.descriptions)
    assert [label.vertical for label in labels(r.tree)][1:5] == ["touching"] * 4


# --- needless turning asked as "why does it keep ...", "for no reason" ------------------------------------------


@pytest.mark.parametrize("text", ["why does it keep spinning the sponge round for no reason",
                                  "it rotates the sponge for no reason", "why does the sponge keep turning"])
def test_turning_for_no_reason_removes_the_rotation(text: str) -> None:
    start, out = applied(STUDY, text)
    assert [label.angle_deg for label in labels(out)] == [0] * 5
    assert [label.ip for label in labels(out)] == [label.ip for label in labels(start)]


def test_a_reason_to_turn_is_not_a_complaint() -> None:
    _, r = interpret(VISION, "why does it keep going to the center")  # VISION turns nowhere
    assert not any("no rotation" in d for d in r.descriptions)


# --- spilling with no amount said: asked, naming the fixes ---------------------------------------------------------


@pytest.mark.parametrize("text", ["half of it ended up on the table", "it splashed all over the table again",
                                  "the robot keeps dribbling water next to the glass"])
def test_spilling_asks_which_fix(text: str) -> None:
    r = asked(POUR, text)
    assert set(r.question.alternatives) == {"pour less water", "pour more slowly"}


def test_spilling_said_with_too_much_pours_less() -> None:
    _, out = applied(POUR, "the water goes everywhere, it's way too much")
    assert max(abs(label.angle_deg) for label in labels(out)) < 90


def test_not_spilling_is_a_wish_not_a_complaint() -> None:
    _, r = interpret(POUR, "fill it up but do not spill")
    assert r.question is None or "water beside the glass" not in r.question.text


# --- too little tilt: where it already pours, said; where it does not, tilt to the onset ---------------------------


def test_too_little_tilt_where_the_jug_already_pours_keeps_the_pour_more_reading() -> None:
    start, out = applied(POUR, "it barely tilts the jug")  # step 3 already tilts to -90°, past the onset
    assert not any(d.startswith("read 'it barely tilts") for d in interpret(POUR, "it barely tilts the jug")[1]
                   .descriptions)
    assert sum(durations(out)) > sum(durations(start))  # more water: the deepest tilt held longer
    assert max(abs(label.angle_deg) for label in labels(out)) == 90


def test_too_little_tilt_below_the_onset_tilts_past_it() -> None:
    _, shallow = session(POUR, "set step 3 to -40 degrees", "set step 2 to -30 degrees")
    onset = pour_onset_deg(CAT.get(shallow.trajectories()[0][1].object))
    r = BACKEND.refine(shallow, "it barely tilts the jug", CAT)
    assert r.question is None and r.edits
    deepest = max(abs(w.target.angle_deg) for w in r.tree.trajectories()[0][1].waypoints)  # type: ignore[union-attr]
    assert onset < deepest < onset + 10


# --- never down on the surface, no place said: the steps after the approach touch (if nothing touches) -----------


@pytest.mark.parametrize("text", ["it is just floating in the air the whole time",
                                  "the sponge never even gets to the tray", "honestly it only waves around in the air"])
def test_hovering_on_a_plan_that_touches_nowhere_puts_the_steps_after_the_approach_down(text: str) -> None:
    before, after = _verticals(STUDY, text)  # STUDY: every step above
    assert after == ["above"] + ["touching"] * 4, (before, after)


def test_hovering_on_a_plan_that_already_presses_somewhere_asks() -> None:
    r = asked(VISION, "it just floats in the air")  # steps 3 and 5 below; 2 and 4 above
    assert r.question.alternatives == ("make steps 2 and 4 touch the tray",)


@pytest.mark.parametrize("text", ["hover over the tray", "keep it in the air, not on the tray"])
def test_hover_as_a_wish_is_not_this_complaint(text: str) -> None:
    _, r = interpret(STUDY, text)
    assert not any("touch the tray'" in d for d in r.descriptions)
    assert all(label.vertical == "above" for label in labels(r.tree))


@pytest.mark.parametrize(("plan", "text", "slower"), [(VISION, "it goes too fast over the tray", True),
                                                      (STUDY, "it crawls across the tray", False),
                                                      (POUR, "it goes way too fast over the glass", True)])
def test_pace_over_the_whole_surface_is_the_whole_motion(plan: str, text: str, slower: bool) -> None:
    start, out = applied(plan, text)  # before, "over the tray" on the vision plan lifted the pressing steps
    assert labels(out) == labels(start)
    assert all((a > b) == slower for a, b in zip(durations(out), durations(start), strict=True))


def test_wish_that_it_did_not_just_hover() -> None:
    _, after = _verticals(STUDY, "I wish it didn't just hover above the tray")
    assert after == ["above"] + ["touching"] * 4
