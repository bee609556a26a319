"""Session 9, second wave: silent errors the first wave reported outside its topics, each traced to
the construction that caused it (docs/interpreter.md, "Session 9, second wave: silent errors
reported by the first wave").

Expectations come from the example plans' steps (tests/interp_cases.py: VISION 1 right-edge 2 s,
2 bottom-left corner 2.2 s, 3 centre below 1.6 s, 4 left-edge 1.6 s, 5 top-edge below 1.8 s; POUR
1 left rim 0° 2.5 s, 2 right rim -45° 2 s, 3 right rim -90° 2 s, 4 left rim 0° 2.5 s) and what each
sentence plainly asks, never from the interpreter.

Own probe set (16 new requests in four voices, written before any fix; 5 of them set aside and not
tuned on), right / asked / refused / silently wrong (a correct question counts as right):
  BEFORE  (a) learner 2/0/0/1   (b) typist 2/0/0/1   (c) chatty 0/0/0/2   (d) transcript 2/0/0/1
          set aside 1/0/0/4
  AFTER   (a) learner 3/0/0/0   (b) typist 2/0/0/1   (c) chatty 2/0/0/0   (d) transcript 3/0/0/0
          set aside 5/0/0/0   (the one left: "s2 tilt +10", the signed '+' kept, see the docs)
A second set of 15 new requests of the same kinds, written after the fixes and run once:
  (a) 3/1/0/0   (b) 4/0/0/0   (c) 2/1/0/1   (d) 3/0/0/0
"""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, durations, interpret, labels, refused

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
    _, out = applied(POUR, "the second to last tilt should be slower")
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


# ---------------------------------------------------------------- "it is not too full"


@pytest.mark.parametrize("text", [
    "it is not too full",
    "glass is not too full, is okay",
    "the pour is fine, its really not too much water at all",
])
def test_a_denied_complaint_of_too_much_is_no_wish_for_less(text: str) -> None:
    """'It is not too full' says the amount is fine: asked, not poured less (before: less, silently)."""
    asked(POUR, text)


@pytest.mark.parametrize("text", [
    "make sure it is not too full", "it should not be too full",
    "there is too much water in the glass", "there's way too much water", "way too much water in the glass",
])
def test_too_much_as_a_wish_or_in_the_glass_is_less(text: str) -> None:
    """A negated complaint with a wish is a bound, and too much water *in the glass* (the receiving
    vessel, not the jug) is a complaint: less water (before: 'in the glass' asked, as if water left in
    the jug)."""
    start, out = applied(POUR, text)
    deepest = min(l.angle_deg for l in labels(start))
    assert min(l.angle_deg for l in labels(out)) > deepest


def test_too_much_water_left_in_the_jug_is_not_less() -> None:
    _, r = interpret(POUR, "there is still too much water left in the jug")
    assert not r.edits or r.question is not None or min(l.angle_deg for l in labels(r.tree)) <= -90


# ---------------------------------------------------------------- "it hovers over the tray, make it touch"


@pytest.mark.parametrize("text, step", [
    ("at step 4 it just hovers over the tray, make it touch", 4),
    ("it sort of floats over the tray at step 2, i would love it to actually touch", 2),
    ("step 2 is floating above the surface, it should touch", 2),
])
def test_hovering_seen_then_a_wish_to_touch(text: str, step: int) -> None:
    """A present-tense verb of hovering over the surface is the state seen, not a wish for 'above':
    the wish after it reads (before: the step was set to above, which it was: applied as unchanged)."""
    start, out = applied(VISION, text)
    assert labels(out)[step - 1].vertical == "touching"
    assert [l for k, l in enumerate(labels(out), 1) if k != step] == \
        [l for k, l in enumerate(labels(start), 1) if k != step]


def test_a_wish_to_hover_keeps_its_reading() -> None:
    _, out = applied(VISION, "step 3 should hover over the tray")
    assert labels(out)[2].vertical == "above"


# ---------------------------------------------------------------- "it does not press hard enough"


@pytest.mark.parametrize("plan, text", [
    (VISION, "it does not press hard enough"),
    (VISION, "i feel like it is not pressing hard enough, the tray stays dirty"),
    (STUDY, "the sponge does not push hard enough on the tray"),
])
def test_not_pressing_hard_enough_is_stiffer(plan: str, text: str) -> None:
    """'does not press hard enough' is 'press harder' (before: 'press hard' negated, the arm made
    softer: silently wrong)."""
    _, r = interpret(plan, text)
    assert r.question is None and r.edits
    assert any(getattr(e, "stiffness", None) == "high" for e in r.edits)
    assert not any(getattr(e, "stiffness", None) == "low" for e in r.edits)


@pytest.mark.parametrize("text, want", [
    ("it does not move fast enough", [1.334, 1.467, 1.067, 1.067, 1.201]),
    ("step 2 does not go slowly enough", [2.0, 3.3, 1.6, 1.6, 1.8]),
])
def test_not_moving_fast_enough_is_faster(text: str, want: list[float]) -> None:
    _, out = applied(VISION, text)
    assert durations(out) == want


def test_pressing_too_hard_keeps_its_reading() -> None:
    _, r = interpret(STUDY, "it presses too hard")
    assert not any(getattr(e, "stiffness", None) == "high" for e in r.edits)


# ---------------------------------------------------------------- "make the corners slower"


@pytest.mark.parametrize("plan, text, want", [
    (VISION, "make the corners slower", [2.0, 3.3, 1.6, 1.6, 1.8]),
    (VISION, "the corners should take longer", [2.0, 3.3, 1.6, 1.6, 1.8]),
    (VISION, "could it maybe not rush so much around the corner", [2.0, 3.3, 1.6, 1.6, 1.8]),
    (STUDY, "go slower at the corners", [3.0, 2.25, 3.0, 2.0, 2.0]),
    (STUDY, "slow down at the corner steps", [3.0, 2.25, 3.0, 2.0, 2.0]),
    (VISION, "make the centre slower", [2.0, 2.2, 2.4, 1.6, 1.8]),
    (VISION, "speed up at the left edge", [2.0, 2.2, 1.6, 1.067, 1.8]),
])
def test_a_pace_wished_at_a_place_changes_the_steps_there(plan: str, text: str, want: list[float]) -> None:
    """A pace wished at a place with no step said is the pace of the steps at that place (before: the
    corners the plan lacked were inserted and slowed, or every step was slowed, or only step 1)."""
    start, out = applied(plan, text)
    assert labels(out) == labels(start)
    assert durations(out) == want


@pytest.mark.parametrize("plan, text", [
    (STUDY, "speed up at the bottom corners"),  # no step goes there
    (STUDY, "could it maybe not rush so much around the corner"),  # two corners visited: which?
])
def test_a_pace_at_a_place_no_step_or_several_visit_is_asked(plan: str, text: str) -> None:
    asked(plan, text)


def test_going_to_a_place_slower_keeps_its_reading() -> None:
    """'go to the centre slower' names a pose to go to: not read as the pace of the steps there."""
    _, r = interpret(VISION, "go to the centre slower")
    assert r.edits and any(getattr(e, "op", "") == "insert" for e in r.edits)


def test_a_pace_at_one_place_two_steps_visit_is_asked() -> None:
    """'faster at the right rim', where steps 2 and 3 both are: which one (or both) is asked."""
    asked(POUR, "go faster at the right rim")


# ---------------------------------------------------------------- "1.5 times as slow" after a tilt noun


@pytest.mark.parametrize("text, want", [
    ("make the first tilt 1.5 times as slow", [2.5, 3.0, 2.0, 2.5]),
    ("make the tilt of step 2 1.5 times slower", [2.5, 3.0, 2.0, 2.5]),
    ("the last tilt should be 2.5 times as slow", [2.5, 2.0, 5.0, 2.5]),
])
def test_a_factor_after_a_tilt_noun_is_no_angle(text: str, want: list[float]) -> None:
    """The factor's number after a tilt noun is the factor, not an angle (before: step 2 was also
    tilted to -2°, silently)."""
    start, out = applied(POUR, text)
    assert labels(out) == labels(start)
    assert durations(out) == want


def test_an_angle_in_degrees_with_a_factor_stays() -> None:
    _, out = applied(POUR, "tilt step 2 to -50 deg and make it 2 times as slow")
    assert labels(out)[1].angle_deg == -50


# ---------------------------------------------------------------- "give the last step an extra second"


@pytest.mark.parametrize("text, want", [
    ("give the last step an extra second", [2.0, 2.2, 1.6, 1.6, 2.8]),
    ("give the final step 2 more seconds", [2.0, 2.2, 1.6, 1.6, 3.8]),
    ("give the penultimate step an additional 0.5 s", [2.0, 2.2, 1.6, 2.1, 1.8]),
])
def test_extra_time_given_to_a_step_said_by_its_place(text: str, want: list[float]) -> None:
    """Time given to a step named by its place in the plan is an increment, as for 'step 5' (before:
    asked)."""
    _, out = applied(VISION, text)
    assert durations(out) == want


def test_extra_time_given_to_a_numbered_step_keeps_its_reading() -> None:
    _, out = applied(VISION, "give step 5 an extra second")
    assert durations(out) == [2.0, 2.2, 1.6, 1.6, 2.8]


# ---------------------------------------------------------------- the refusal's words for a pour


@pytest.mark.parametrize("text", ["tidy up the pour a bit", "wipe the glass", "could you wash the jug"])
def test_the_refusal_of_wiping_says_the_pour_the_right_way_round(text: str) -> None:
    """The refusal names the pour as the plan does it, from the jug into the glass (before: the two
    objects in alphabetical order, 'from the glass into the jug')."""
    r = refused(POUR, text)
    assert "from the jug into the glass" in r.refusal.text  # type: ignore[union-attr]
