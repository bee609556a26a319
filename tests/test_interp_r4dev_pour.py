"""Pouring, round-4 development half: the general causes of its silently wrong answers, tested on
sentences of our own (not the eval's).

Ground truth: what the sentence asks (faster or slower, the step it names, a change of the amount
by a volume, a refusal or a question where the plan cannot do it or the reading is unsure), judged
on the applied plan, and for amounts by the twin's own measurement (``replan.sim.verify``).
"""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, Holding, ObjectPresent
from replan.catalog import Catalog
from replan.examples import example
from replan.pipeline.plan_check import plan_check_for
from replan.refine.backend import InterpreterAdapter
from replan.refine.refiner import Refiner
from replan.semantic import decode
from replan.sim import verify

CATALOG = Catalog.builtin()
START = example("pouring-correct", CATALOG)
# the start plan: 2.5 s, 2 s, 2 s, 2.5 s; tilts 0, -45, -90, 0; stiffness medium
START_DURATIONS = [2.5, 2.0, 2.0, 2.5]
START_TILTS = [0.0, -45.0, -90.0, 0.0]


def _refine(text: str):
    refiner = Refiner(InterpreterAdapter(), CATALOG, vision_exe=START.exe, vision_sem=START.sem,
                      check=plan_check_for(START.exe, CATALOG))
    return refiner.refine(START.sem, text)


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def _tilts(tree: BehaviorTree) -> list[float]:
    return [w.target.angle_deg for w in tree.trajectories()[0][1].waypoints]  # type: ignore[union-attr]


def _measure(tree: BehaviorTree):
    return verify(decode(tree, START.exe, CATALOG, vision_sem=START.sem), CATALOG).metrics


START_ML = _measure(START.sem).poured_ml


# ----------------------------------------------------------------------------- speed complaints


@pytest.mark.parametrize("text", [
    "putting the jug back upright takes ages",
    "putting the jug back upright is way too slow",
    "it takes ages to return the jug upright",
    "it takes forever to tilt the jug back",
    "putting the jug back upright takes forever",
])
def test_putting_the_jug_back_upright_is_the_way_back_not_a_place(text):
    out = _refine(text)
    assert out.success, out.error or out.question
    durations = _durations(out.tree)
    assert len(durations) == 4  # no Place, no new step
    assert durations[3] < START_DURATIONS[3]
    assert durations[:3] == START_DURATIONS[:3]


def test_putting_the_jug_back_where_it_was_is_still_a_place():
    out = _refine("put the jug back where it was")
    assert out.success
    assert any("Place" in m for m in out.messages)


@pytest.mark.parametrize("text", [
    # a bare "slow" after a copula is a complaint
    pytest.param("honestly the pour feels really slow", id="feels-really-slow"),
    pytest.param("the entire motion is slow as a snail", id="slow-as-a-snail"),
    pytest.param("everything was painfully slow", id="painfully-slow"),
    # "speed <object> up" is faster
    pytest.param("speed the whole thing up", id="speed-the-whole-thing-up"),
    pytest.param("just speed everything up", id="speed-everything-up"),
    pytest.param("speed things up please", id="speed-things-up"),
])
def test_a_complaint_of_slowness_or_speed_up_is_faster(text):
    out = _refine(text)
    assert out.success, out.error or out.question
    assert sum(_durations(out.tree)) < sum(START_DURATIONS)
    assert _tilts(out.tree) == START_TILTS


def test_make_it_slow_still_slows_down():
    out = _refine("make the return slow")
    assert out.success
    assert _durations(out.tree)[3] > START_DURATIONS[3]


# ----------------------------------------------------------------------------- amounts


@pytest.mark.parametrize("text, change_ml", [
    ("shave 40 ml off please", -40.0),
    ("reduce the water by 60 ml", -60.0),
    ("cut it by 50 ml", -50.0),
])
def test_a_volume_with_a_change_verb_changes_the_amount_by_it(text, change_ml):
    out = _refine(text)
    assert out.success, out.error or out.question
    poured = _measure(out.tree).poured_ml
    target = START_ML + change_ml
    assert abs(poured - target) < 20.0, (poured, target)


# ----------------------------------------------------------------------------- unsure readings ask


@pytest.mark.parametrize("text", [
    # "a bit" grading the last word of a clause is no amount
    pytest.param("the pacing is a little off, tweak it", id="pacing-a-little-off"),
    pytest.param("the speed feels a bit weird", id="speed-a-bit-weird"),
    pytest.param("the timing is a bit strange, change it", id="timing-a-bit-strange"),
])
def test_an_unsure_reading_asks(text):
    out = _refine(text)
    assert not out.success and out.question is not None
    assert _tilts(out.tree) == START_TILTS


@pytest.mark.parametrize("text", [
    # two tilt directions on two steps, each conjunct its own clause (session 7, two_intents.py)
    pytest.param("the first tilt deeper, the second one shallower", id="deeper-then-shallower"),
    pytest.param("tilt step 2 steeper and step 3 shallower", id="steps-steeper-and-shallower"),
])
def test_two_tilt_directions_on_two_steps_apply_each(text):
    out = _refine(text)
    assert out.success and out.question is None
    tilts = _tilts(out.tree)
    assert abs(tilts[1]) > abs(START_TILTS[1]) and abs(tilts[2]) < abs(START_TILTS[2])
    assert (tilts[0], tilts[3]) == (START_TILTS[0], START_TILTS[3])


def test_two_tilt_directions_on_two_named_tilts_apply_each():
    """It asked while the two conjuncts were one clause; session 9 reads each conjunct that names its own
    step as a wish of its own ("the first tilt" is step 2, "the last tilt" step 3)."""
    out = _refine("make the first tilt flatter and the last tilt steeper")
    assert out.success and out.question is None
    tilts = _tilts(out.tree)
    assert abs(tilts[1]) < abs(START_TILTS[1]) and abs(tilts[2]) > abs(START_TILTS[2])
    assert (tilts[0], tilts[3]) == (START_TILTS[0], START_TILTS[3])


def test_one_tilt_direction_still_applies():
    out = _refine("tilt the second pose deeper")
    assert out.success
    assert abs(_tilts(out.tree)[1]) > 45


@pytest.mark.parametrize("text", ["pour a little", "a little, please", "just a little water please"])
def test_a_small_amount_alone_is_still_less_water(text):
    out = _refine(text)
    assert out.success, out.error or out.question
    assert _measure(out.tree).poured_ml < START_ML


# ----------------------------------------------------------------------------- out of scope


@pytest.mark.parametrize(("text", "said"), [
    # the temperature of the water
    pytest.param("could you heat the water first", "temperature", id="heat"),
    pytest.param("I'd like the water a bit colder", "temperature", id="colder"),
    pytest.param("chill the drink before pouring it", "temperature", id="chill"),
    # an ordinal glass of a one-glass plan
    pytest.param("pour it in the second glass", "not part of this plan", id="second-glass"),
    pytest.param("now fill the 2nd glass as well", "not part of this plan", id="2nd-glass"),
    pytest.param("and then the third glass", "not part of this plan", id="third-glass"),
])
def test_what_the_plan_cannot_do_is_refused(text, said):
    out = _refine(text)
    assert not out.success and out.question is None
    assert said in (out.error or "")
    assert _tilts(out.tree) == START_TILTS


# ----------------------------------------------------------------------------- steps named by a neighbour


@pytest.mark.parametrize("text, durations", [
    # the step beside a phase is one step
    pytest.param("give the pose after the approach 1 s", [2.5, 1.0, 2.0, 2.5], id="after-the-approach"),
    pytest.param("the move right after the approach should take 1 s", [2.5, 1.0, 2.0, 2.5], id="right-after"),
    pytest.param("the pose right before the deepest pose, 1 s", [2.5, 1.0, 2.0, 2.5], id="before-the-deepest"),
    # every step after the approach is still a range
    pytest.param("every step after the approach 3 s", [2.5, 3.0, 3.0, 3.0], id="every-step-after"),
])
def test_a_step_beside_a_phase(text, durations):
    out = _refine(text)
    assert out.success, out.error or out.question
    assert _durations(out.tree) == durations


VISION = example("pouring-vision", CATALOG)  # three target poses


@pytest.mark.parametrize("text, seconds", [
    ("new step 4: left rim, above, tilting 0 deg, 1.5 s", 1.5),
    ("TP2: vertical above; new pose 4: left rim, above, tilting 0°, 3 s", 3.0),
    ("extra TP4: left rim, above, tilting 0°, 2 s", 2.0),
])
def test_a_new_step_numbered_as_the_next_one_is_added_at_the_end(text, seconds):
    refiner = Refiner(InterpreterAdapter(), CATALOG, vision_exe=VISION.exe, vision_sem=VISION.sem,
                      check=plan_check_for(VISION.exe, CATALOG))
    out = refiner.refine(VISION.sem, text)
    assert out.success, out.error or out.question
    assert not out.not_understood
    wps = out.tree.trajectories()[0][1].waypoints
    assert len(wps) == 4
    last = wps[3].target
    assert (last.ip, last.vertical, last.angle_deg) == ("left rim", "above", 0)  # type: ignore[union-attr]
    assert wps[3].duration_s == seconds


# ----------------------------------------------------------------------------- conditions


def _guards(tree: BehaviorTree) -> list[tuple[str, str]]:
    return [(c.tag, c.object) for _, c in tree.walk() if isinstance(c, (ObjectPresent, Holding))]


@pytest.mark.parametrize(("text", "guard"), [
    # presence said as existence or as set out
    pytest.param("check whether there is a glass at all", ("ObjectPresent", "glass"), id="a-glass-at-all"),
    pytest.param("make sure there's a glass first", ("ObjectPresent", "glass"), id="there-is-a-glass"),
    pytest.param("do not pour unless the glass has been placed", ("ObjectPresent", "glass"), id="placed"),
    pytest.param("hold off on the pour unless the glass has been put down", ("ObjectPresent", "glass"),
                 id="put-down"),
    # the object said to be in the gripper
    pytest.param("make sure the jug is held before you move", ("Holding", "jug"), id="held"),
    pytest.param("check that the jug is in the gripper first", ("Holding", "jug"), id="in-the-gripper"),
    pytest.param("verify the jug is securely in the hand before you pour", ("Holding", "jug"), id="in-the-hand"),
])
def test_presence_and_holding_said_in_other_words_are_guards(text, guard):
    out = _refine(text)
    assert out.success, out.error or out.question
    assert _guards(out.tree) == [guard]
    assert _durations(out.tree) == START_DURATIONS


def test_an_ordinal_tilt_is_still_a_step():
    out = _refine("make the second tilt deeper")
    assert out.success
    assert abs(_tilts(out.tree)[2]) > 90


@pytest.mark.parametrize("text, level", [("stiffness = low", "low"), ("stiffness=high", "high"),
                                         ("step 3 -95, stiffness=low", "low")])
def test_a_stiffness_said_with_an_equals_sign(text, level):
    out = _refine(text)
    assert out.success, out.error or out.question
    assert [t.stiffness for _, t in out.tree.trajectories()] == [level]


# ----------------------------------------------------------------------------- a wish said with "that would be ..."


@pytest.mark.parametrize("text", [
    "get it almost to the brim, that would be perfect",
    "if you could fill it up, that would be great",
    "could you pour a little more, that would be nice",
])
def test_a_request_followed_by_that_would_be_great_is_applied(text):
    out = _refine(text)
    assert out.success, out.error or out.question
    m = _measure(out.tree)
    assert m.poured_ml > START_ML + 20
    assert m.spilled_ml + m.overflow_ml <= 5


@pytest.mark.parametrize("text", ["thanks, that is perfect", "step 2 is fine", "the pour is good now"])
def test_a_judgement_alone_still_changes_nothing(text):
    out = _refine(text)
    assert not out.success
    assert _durations(out.tree) == START_DURATIONS


@pytest.mark.parametrize("text", ["ugh it keeps slamming into the glass", "it bashes the glass every time",
                                  "stop ramming the glass"])
def test_more_collision_verbs_raise_the_pose_below_the_rim(text):
    refiner = Refiner(InterpreterAdapter(), CATALOG, vision_exe=VISION.exe, vision_sem=VISION.sem,
                      check=plan_check_for(VISION.exe, CATALOG))
    out = refiner.refine(VISION.sem, text)
    assert out.success, out.error or out.question
    assert [w.target.vertical for w in out.tree.trajectories()[0][1].waypoints] == ["above"] * 3  # type: ignore


@pytest.mark.parametrize("text", ["keep pouring forever", "pour forever"])
def test_pouring_forever_is_still_open_ended(text):
    out = _refine(text)
    assert not out.success and out.question is not None
    assert "cannot listen" in out.question.text


@pytest.mark.parametrize("text", ["slow it down a bit", "speed it up a little", "slow the whole thing down a little"])
def test_a_bit_after_a_particle_grades_the_verb_not_the_water(text):
    out = _refine(text)
    assert out.success, out.error or out.question
    assert _tilts(out.tree) == START_TILTS  # no "pour less" cap on the tilt
    assert len(_durations(out.tree)) == 4 and _durations(out.tree) != START_DURATIONS  # only the speed changed


# ----------------------------------------------------------------------------- a step named by its angle


@pytest.mark.parametrize("text", ["remove the step at -45 deg", "delete the -45° step",
                                  "get rid of the step where it only goes to 45"])
def test_a_step_named_by_its_tilt_is_that_step(text):
    out = _refine(text)
    assert out.success, out.error or out.question
    assert _tilts(out.tree) == [0.0, -90.0, 0.0]


@pytest.mark.parametrize("text", ["make the -90 pose slower", "the step with -90 should take 3 s"])
def test_a_pose_named_by_its_tilt_gets_the_change(text):
    out = _refine(text)
    assert out.success, out.error or out.question
    d = _durations(out.tree)
    assert d[2] > START_DURATIONS[2] and d[:2] == START_DURATIONS[:2] and d[3] == START_DURATIONS[3]


def test_an_angle_no_step_has_names_nothing():
    out = _refine("delete the -60 step")
    assert not out.success
    assert _tilts(out.tree) == START_TILTS
