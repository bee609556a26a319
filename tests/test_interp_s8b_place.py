"""Session 8, second wave: places and directions. Every sentence is our own, written before the rules
(never a paraphrase suite's sentence or a light rewording of one). Expectations come from the start
plans' labels, durations and stiffness (``interp_cases``: VISION, STUDY, POUR) and from what each
sentence plainly says.

Probe set (18 requests of our own over both tasks, written and given their results before any
change): BEFORE 6 right / 1 asked / 0 refused / 11 silently wrong; AFTER: see docs/interpreter.md,
"Session 8, second wave: places and directions".
"""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, changed, durations, interpret, labels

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
                                                  ("step 3 is supposed to rub the top right corner", 3, "top-right corner")])
def test_a_step_that_should_wipe_a_point_moves_there(text: str, step: int, ip: str) -> None:
    start, out = applied(VISION, text)
    assert len(labels(out)) == len(labels(start))  # no step added
    assert changed(start, out) == {step}
    assert labels(out)[step - 1].ip == ip and labels(out)[step - 1].vertical == "touching"


def test_a_step_that_should_also_wipe_a_point_keeps_its_own() -> None:
    start, out = applied(VISION, "step 5 should also wipe the centre")  # step 5: the top edge, kept
    assert labels(out)[4].ip == labels(start)[4].ip
    assert len(labels(out)) == len(labels(start)) + 1 and labels(out)[5].ip == "center"
