"""Session 8, second wave: places and directions. Every sentence is our own, written before the rules
(never a paraphrase suite's sentence or a light rewording of one). Expectations come from the start
plans' labels, durations and stiffness (``interp_cases``: VISION, STUDY, POUR) and from what each
sentence plainly says.

Probe set (18 requests of our own over both tasks, written and given their results before any
change; a required question counted right): BEFORE 6 right / 1 asked / 0 refused / 11 silently
wrong; AFTER 15 right / 0 asked / 0 refused / 3 silently wrong (docs/interpreter.md, "Session 8,
second wave: places and directions", names the three left)."""

from __future__ import annotations

import pytest

from interp_cases import POUR, POUR_VISION, STUDY, VISION, applied, asked, changed, durations, interpret, labels

# --- "hard to <verb>" is a difficulty, not a stiffness -------------------------------------------------------------


@pytest.mark.parametrize(("plan", "text"), [(STUDY, "the motion is too hard to follow"),
                                            (POUR, "it's so hard to tell what it is doing"),
                                            (VISION, "honestly it is too hard to understand")])
def test_hard_to_follow_is_not_a_stiffness(plan: str, text: str) -> None:
    _, r = interpret(plan, text)
    assert r.tree is None or r.tree.trajectories()[0][1].stiffness == "medium"
    asked(plan, text)


def test_pressing_too_hard_still_softens_the_contact() -> None:
    _, out = applied(VISION, "it presses too hard")  # steps 3 and 5 below -> touching
    assert [label.vertical for label in labels(out)] == ["above", "above", "touching", "above", "touching"]


# --- a step rejected before the wish for another step changes nothing ----------------------------------------------


@pytest.mark.parametrize(("text", "step"), [("not step four, make step three touch", 3),
                                            ("not the first step, make the second one touch", 2),
                                            ("no, not step 2 - step 5 should touch", 5),
                                            ("oops not step 1 but step 4 has to touch the tray", 4)])
def test_a_rejected_step_before_the_wish_is_left_alone(text: str, step: int) -> None:
    start, out = applied(STUDY, text)  # STUDY: every step above
    expected = [label.vertical for label in labels(start)]
    expected[step - 1] = "touching"
    assert [label.vertical for label in labels(out)] == expected


def test_a_rejected_step_before_a_duration_wish() -> None:
    start, out = applied(STUDY, "not steps 1 and 2, step 4 should be slower")
    assert changed(start, out) == {4} and durations(out)[3] > durations(start)[3]


def test_a_plain_negated_wish_is_still_negated() -> None:
    _, out = applied(VISION, "step 3 should not go below the tray")  # step 3 below -> not below
    assert labels(out)[2].vertical != "below"


# --- a step as the subject of a verb of wiping at one point: that step goes there, touching -------------------------


@pytest.mark.parametrize(("text", "step", "ip"), [("step 4 should wipe the centre", 4, "center"),
                                                  ("step 1 needs to scrub the bottom right corner", 1,
                                                   "bottom-right corner"),
                                                  ("ok step 2 has to clean the top left corner", 2, "top-left corner"),
                                                  ("step 3 is supposed to rub the top right corner", 3,
                                                   "top-right corner")])
def test_a_step_that_should_wipe_a_point_moves_there(text: str, step: int, ip: str) -> None:
    start, out = applied(VISION, text)
    assert len(labels(out)) == len(labels(start))  # no step added
    assert changed(start, out) == {step}
    assert labels(out)[step - 1].ip == ip and labels(out)[step - 1].vertical == "touching"


def test_a_step_that_should_also_wipe_a_point_keeps_its_own() -> None:
    start, out = applied(VISION, "step 5 should also wipe the centre")  # step 5: the top edge, kept
    assert labels(out)[4].ip == labels(start)[4].ip
    assert len(labels(out)) == len(labels(start)) + 1 and labels(out)[5].ip == "center"


# --- "wipe X (too)" on a plan that goes to X: the steps at X touch, the others stay; no step at X: one added -------


@pytest.mark.parametrize(("text", "at"), [("I wonder if it could wipe the bottom left corner as well", {2}),
                                          ("could it also scrub the middle of the right edge", {1}),
                                          ("scrub the bottom left corner too please", {2}),
                                          ("clean the bottom left corner", {2})])
def test_wiping_a_point_the_plan_hovers_over_makes_those_steps_touch(text: str, at: set[int]) -> None:
    start, out = applied(VISION, text)  # VISION: 1 right edge, 2 bottom-left, 4 left edge above; 3, 5 below
    expected = [label.vertical for label in labels(start)]
    for step in at:
        expected[step - 1] = "touching"
    assert [label.vertical for label in labels(out)] == expected
    assert [label.ip for label in labels(out)] == [label.ip for label in labels(start)]


def test_wiping_a_point_no_step_visits_adds_one_there_only() -> None:
    start, out = applied(STUDY, "please also clean the bottom right corner")  # STUDY: every step above
    assert labels(out)[:5] == labels(start)
    assert len(labels(out)) == 6 and labels(out)[5].ip == "bottom-right corner"
    assert labels(out)[5].vertical == "touching"


def test_wiping_a_point_that_is_pressed_already_changes_nothing() -> None:
    asked(VISION, "wipe the centre")  # step 3, the centre, goes below already


def test_wiping_the_whole_tray_still_wipes_everything() -> None:
    _, out = applied(VISION, "clean the whole tray")
    assert all(label.vertical == "touching" for label in labels(out)[1:])


# --- a tilt of a pour by an amount with no direction word: further, in the pouring direction ------------------------


def _angles(tree) -> list[int]:  # type: ignore[no-untyped-def]
    return [label.angle_deg for label in labels(tree)]


@pytest.mark.parametrize(("plan", "text", "step", "expected"), [
    (POUR, "tilt step 3 by 15 degrees", 3, -105),  # POUR: step 3 at -90, pouring towards negative angles
    (POUR, "could you tip step 2 by 10 deg", 2, -55),
    (POUR, "tilt step 1 by 20 degrees", 1, -20),  # upright: the pouring direction
    (STUDY, "rotate step 3 by 20", 3, -25),  # the sponge's turn has no "further": signed, as before
    (STUDY, "rotate step 1 by 30", 1, 30),
])
def test_a_tilt_by_an_amount_goes_further(plan: str, text: str, step: int, expected: int) -> None:
    start, out = applied(plan, text)
    want = _angles(start)
    want[step - 1] = expected
    assert _angles(out) == want


@pytest.mark.parametrize(("text", "expected"), [("tilt step 2 back by 10 degrees", -35),
                                                ("raise step 2 by 10 degrees", -35),
                                                ("tp2 tilt += 15", -30)])
def test_a_tilt_by_an_amount_with_a_direction_keeps_it(text: str, expected: int) -> None:
    _, out = applied(POUR, text)
    assert _angles(out)[1] == expected


# --- the way back said with its place and a timing: the plan's return step, else asked -----------------------------


@pytest.mark.parametrize(("text", "expected"), [("return to the left rim slower", 3.75),  # POUR step 4: 2.5 s
                                                ("go back to the left rim more slowly", 3.75),
                                                ("returning to the left rim should take 3 seconds", 3.0),
                                                ("could it head back to the left rim a bit faster", 2.0)])
def test_the_way_back_to_a_place_times_the_return_step(text: str, expected: float) -> None:
    start, out = applied(POUR, text)
    assert durations(out) == durations(start)[:3] + [expected]
    assert labels(out) == labels(start)


@pytest.mark.parametrize(("plan", "text"), [(POUR, "go back to the right rim more slowly"),  # the return: left rim
                                            (STUDY, "return to the top left corner slower"),  # no return at all
                                            (STUDY, "come back to the top left corner faster")])
def test_the_way_back_to_a_place_the_plan_does_not_return_to_is_asked(plan: str, text: str) -> None:
    asked(plan, text)


def test_the_way_back_moved_to_another_place_without_a_timing_still_moves() -> None:
    _, out = applied(POUR, "bring it back over the centre")
    assert labels(out)[3].ip == "center"


# --- "tilt (the jug) further" with no step: the pour's deepest tilt, further --------------------------------------


@pytest.mark.parametrize("text", ["tilt the jug a little further", "tip it further", "could you tilt it a bit farther",
                                  "tilt further please"])
def test_tilting_further_with_no_step_deepens_the_pour(text: str) -> None:
    start, out = applied(POUR, text)  # POUR: step 3 is the deepest tilt, -90
    want = [label.angle_deg for label in labels(start)]
    assert [label.angle_deg for label in labels(out)][:2] + [label.angle_deg for label in labels(out)][3:] == \
        want[:2] + want[3:]
    assert labels(out)[2].angle_deg < -90 and len(labels(out)) == len(labels(start))


def test_tilting_further_back_is_not_the_pour() -> None:
    _, r = interpret(POUR, "tilt it further back")
    assert not r.edits or all(getattr(e, "angle_deg", None) is None or e.angle_deg > -90 for e in r.edits)


def test_tilting_further_on_the_vision_pour_deepens_its_deepest_step() -> None:
    start, out = applied(POUR_VISION, "tip the jug a little further")  # step 3 at -90, step 2 at -45
    assert labels(out)[1] == labels(start)[1] and labels(out)[2].angle_deg < -90


@pytest.mark.parametrize(("text", "kept"), [("wipe the top edge too", [1, 2, 3, 4]),  # VISION: 5 is the top edge
                                            ("could it also scrub the right edge", [1, 2, 3, 4, 5]),  # 1: approach
                                            ("wipe the left side as well", [1, 3])])  # 2, 4: the left column
def test_wiping_an_edge_too_covers_it_and_leaves_the_other_steps(text: str, kept: list[int]) -> None:
    start, out = applied(VISION, text)
    assert len(labels(out)) > len(labels(start))  # a stroke along the edge
    assert all(labels(out)[i - 1] == labels(start)[i - 1] for i in kept)
