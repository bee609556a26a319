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
