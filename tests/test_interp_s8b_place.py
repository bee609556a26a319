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

from interp_cases import POUR, STUDY, VISION, applied, asked, interpret, labels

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
