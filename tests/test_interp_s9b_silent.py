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


# ---------------------------------------------------------------- a tilt the plan does not have


@pytest.mark.parametrize("plan, text", [
    (VISION, "the second to last tilt should be slower"),
    (VISION, "make the first tilt faster"),
    (STUDY, "the biggest tilt should take longer"),
    (POUR, "the fourth tilt should be slower"),
])
def test_a_tilt_the_plan_lacks_is_asked(plan: str, text: str) -> None:
    """A counted tilt the plan does not have (a cleaning plan has none; the pour has two) is asked
    about (before: the rest of the clause was read for every step)."""
    asked(plan, text)


def test_a_tilt_the_pour_has_keeps_its_reading() -> None:
    start, out = applied(POUR, "the second to last tilt should be slower")
    assert durations(out) == [2.5, 3.0, 2.0, 2.5]


# ---------------------------------------------------------------- "all slower but step 2 faster"


@pytest.mark.parametrize("text, want", [
    ("all slower but step 2 faster", [3.0, 1.467, 2.4, 2.4, 2.7]),
    ("make all faster, step 4 slower", [1.334, 1.467, 1.067, 2.4, 1.201]),
    ("all quicker and step 3 slower pls", [1.334, 1.467, 2.4, 1.067, 1.201]),
])
def test_bare_all_with_a_step_changed_the_other_way(text: str, want: list[float]) -> None:
    """A bare 'all' opening a change of pace is the whole plan, the step changed the other way its
    exception (before: the step got both changes, which cancelled out, silently)."""
    _, out = applied(VISION, text)
    assert durations(out) == want


def test_all_the_steps_keeps_its_reading() -> None:
    _, out = applied(VISION, "all the steps slower but step 2 faster")
    assert durations(out) == [3.0, 1.467, 2.4, 2.4, 2.7]


# ---------------------------------------------------------------- "tilt plus 5 on step 2"


@pytest.mark.parametrize("text, step, want", [
    ("tilt plus 5 on step 2", 2, -50),
    ("please to tilt step three plus ten degree", 3, -100),
    ("um tilt uh step two plus fifteen degrees", 2, -60),
])
def test_plus_an_angle_tilts_further(text: str, step: int, want: int) -> None:
    """'plus N' with a tilt is N degrees further in the pour's direction (before: the step was set to
    -N, silently wrong)."""
    start, out = applied(POUR, text)
    got = labels(out)
    assert got[step - 1].angle_deg == want
    assert [l for k, l in enumerate(got, 1) if k != step] == [l for k, l in enumerate(labels(start), 1) if k != step]


def test_to_plus_a_value_and_a_turn_keep_their_reading() -> None:
    _, out = applied(VISION, "turn step 2 plus 20")
    assert labels(out)[1].angle_deg == 20
