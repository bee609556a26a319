"""Session 9, second wave: silent errors the first wave reported outside its topics, each traced to
the construction that caused it (docs/interpreter.md, "Session 9, second wave: silent errors
reported by the first wave").

Expectations come from the example plans' steps (tests/interp_cases.py: VISION 1 right-edge 2 s,
2 bottom-left corner 2.2 s, 3 centre below 1.6 s, 4 left-edge 1.6 s, 5 top-edge below 1.8 s; POUR
1 left rim 0° 2.5 s, 2 right rim -45° 2 s, 3 right rim -90° 2 s, 4 left rim 0° 2.5 s) and what each
sentence plainly asks, never from the interpreter.

Own probe set (16 new requests in four voices, written before any fix; 5 of them set aside and not
tuned on), right / asked / refused / silently wrong:
  BEFORE  (a) learner 2/0/0/1   (b) typist 2/0/0/1   (c) chatty 0/0/0/2   (d) transcript 2/0/0/1
          set aside 1/0/0/4
  AFTER   see the end of this docstring's section in docs/interpreter.md (filled in at the end).
"""

from __future__ import annotations

import pytest
from interp_cases import POUR, STUDY, VISION, applied, asked, durations, labels

# ---------------------------------------------------------------- "the second last step"


@pytest.mark.parametrize("text, want", [
    ("the second last step should be slower", 2.4),
    ("make the 2nd-last step slower", 2.4),
    ("honestly the one just before the end feels kind of rushed, could it take a bit longer there?", 2.4),
    ("the step right before the end should be faster", 1.067),
])
def test_second_last_is_the_step_before_the_last(text: str, want: float) -> None:
    """'second last' without 'to', and 'the one before the end', are the step before the last (step 4
    of 5; before: step 5)."""
    start, out = applied(VISION, text)
    assert durations(out) == [*durations(start)[:3], want, durations(start)[4]]


def test_the_last_step_keeps_its_reading() -> None:
    start, out = applied(VISION, "the last step should be slower")
    assert durations(out) == [*durations(start)[:4], 2.7]
