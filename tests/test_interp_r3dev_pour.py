"""Pouring, round-3 development half: the general causes of its silently wrong answers, tested on
sentences of our own (not the eval's).

Ground truth: what the sentence asks (more or less water, the step it names, the time it says),
judged on the applied plan, and for amounts by the twin's own measurement (``replan.sim.verify``).
"""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.examples import example
from replan.pipeline.plan_check import plan_check_for
from replan.refine.backend import InterpreterAdapter
from replan.refine.interpreter.pouring import read_amount
from replan.refine.interpreter.text import normalize
from replan.refine.refiner import Refiner
from replan.semantic import decode
from replan.sim import verify

CATALOG = Catalog.builtin()
START = example("pouring-correct", CATALOG)
GLASS_ML = 1000 * CATALOG.get("glass").capacity_l
# the start plan: 2.5 s, 2 s, 2 s, 2.5 s; tilts 0, -45, -90, 0; stiffness medium
START_DURATIONS = [2.5, 2.0, 2.0, 2.5]


def _refine(text: str):
    refiner = Refiner(InterpreterAdapter(), CATALOG, vision_exe=START.exe, vision_sem=START.sem,
                      check=plan_check_for(START.exe, CATALOG))
    return refiner.refine(START.sem, text)


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def _measure(tree: BehaviorTree):
    return verify(decode(tree, START.exe, CATALOG, vision_sem=START.sem), CATALOG).metrics


START_ML = _measure(START.sem).poured_ml


def _amount(text: str):
    return read_amount(normalize(text), "jug")


# ----------------------------------------------------------------------------- amounts


@pytest.mark.parametrize("text", [
    "hmm the cup is not full enough, could you add a little more water",
    "it's still not high enough, pour a bit more please",
])
def test_a_negator_used_up_by_not_enough_does_not_flip_a_later_more(text):
    req = _amount(text)
    assert req is not None and req.amount == "more"


@pytest.mark.parametrize("text", [
    "the water level is much too high, there's no space for milk",
    "you filled it too high",
    "there's no room left in the glass",
])
def test_filled_too_high_or_no_room_is_less_water(text):
    req = _amount(text)
    assert req is not None and req.amount == "less"


@pytest.mark.parametrize("text", ["fill it right to the brim, but without any spilling",
                                  "up to the top please, just don't let it overflow"])
def test_a_fill_word_with_a_negated_overflow_is_more_water_within_the_glass(text):
    req = _amount(text)
    assert req is not None and req.amount == "more" and not req.limit
    out = _refine(text)
    assert out.success, out.error
    m = _measure(out.tree)
    assert m.poured_ml > START_ML + 30
    assert m.spilled_ml + m.overflow_ml <= 5


@pytest.mark.parametrize("text", ["I'd rather the glass were not filled to the top",
                                  "don't fill it up completely"])
def test_a_negated_fill_word_is_still_less_water(text):
    req = _amount(text)
    assert req is not None and req.amount == "less"


@pytest.mark.parametrize("text", ["if it's not too much trouble, make it a bit fancier",
                                  "can the whole thing look a little smoother"])
def test_no_amount_in_politeness_or_a_degree_of_an_adjective(text):
    assert _amount(text) is None


# ----------------------------------------------------------------------------- stiffness


@pytest.mark.parametrize(("text", "level"), [
    ("i do not want it stiffer, i want it softer", "low"),
    ("not softer please, stiffer", "high"),
    ("make the arm stiffer, not softer", "high"),
])
def test_the_negated_comparative_of_stiffness_gives_way_to_the_other(text, level):
    out = _refine(text)
    assert out.success, out.error
    assert out.tree.trajectories()[0][1].stiffness == level


# ----------------------------------------------------------------------------- durations and their steps


@pytest.mark.parametrize(("text", "step", "seconds"), [
    ("step one, no wait, step two should take 4 seconds", 2, 4.0),
    ("pose 3 sorry pose 4 should last 1 second", 4, 1.0),
    ("make step 2 i mean step 1 take 3 seconds", 1, 3.0),
])
def test_a_step_repaired_in_speech_is_the_only_one_changed(text, step, seconds):
    out = _refine(text)
    assert out.success, out.error
    expected = list(START_DURATIONS)
    expected[step - 1] = seconds
    assert _durations(out.tree) == pytest.approx(expected)


def test_a_repair_marker_is_not_read_into_a_negated_quantifier():
    assert normalize("after step 1 no pose should hover") == "after step 1 no pose should hover"
    assert "step 2 rather than step 3" in normalize("do step 2 rather than step 3")


@pytest.mark.parametrize(("text", "expected"), [
    ("slow step 2 to 3.5 seconds", [2.5, 3.5, 2.0, 2.5]),
    ("slow down the last step by 1 second", [2.5, 2.0, 2.0, 3.5]),
    ("speed step 1 up by half a second", [2.0, 2.0, 2.0, 2.5]),
    ("make step 4 a second quicker", [2.5, 2.0, 2.0, 1.5]),
    ("make step four last half a second longer", [2.5, 2.0, 2.0, 3.0]),
])
def test_a_time_said_with_a_speed_verb_is_the_target_or_the_change(text, expected):
    out = _refine(text)
    assert out.success, out.error
    assert _durations(out.tree) == pytest.approx(expected)


@pytest.mark.parametrize("text", ["take a second off both pouring tilts", "make the two tilts 1 second each",
                                  "the 2 middle ones should take 1 second each"])
def test_both_tilts_and_the_two_middle_ones_are_steps_2_and_3(text):
    out = _refine(text)
    assert out.success, out.error
    assert _durations(out.tree) == pytest.approx([2.5, 1.0, 1.0, 2.5])


def test_a_touch_less_is_a_degree_not_contact():
    out = _refine("tilt step 3 a touch less, to minus 70")
    assert out.success, out.error
    target = out.tree.trajectories()[0][1].waypoints[2].target
    assert target.vertical == "above" and target.angle_deg == -70
    assert out.tree.trajectories()[0][1].stiffness == "medium"


def test_way_to_slow_is_too_slow():
    out = _refine("the whole thing is waaay to slow")
    assert out.success, out.error
    assert sum(_durations(out.tree)) < sum(START_DURATIONS)


def test_a_stated_goal_of_slowing_is_not_a_complaint():
    assert "to slow it down" in normalize("the idea is to slow it down")
