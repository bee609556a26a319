"""Pouring, session 5: general causes of round 3's silently wrong answers, each tested on sentences
of our own (not the eval's).

Ground truth: what the sentence asks, judged on the applied plan (the step, the component, the
time it names), arithmetic for the fractions ("a fifth" of the catalog's glass), and the twin's
own measurement (``replan.sim.verify``) for the volume a plan pours.
"""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, Holding, ObjectPresent
from replan.catalog import Catalog
from replan.examples import example
from replan.pipeline.plan_check import plan_check_for
from replan.refine.backend import InterpreterAdapter
from replan.refine.interpreter.amounts import fraction, read_measured
from replan.refine.interpreter.pouring import read_amount
from replan.refine.interpreter.text import normalize
from replan.refine.refiner import Refiner
from replan.semantic import decode
from replan.sim import verify

CATALOG = Catalog.builtin()
START = example("pouring-correct", CATALOG)
GLASS_ML = 1000 * CATALOG.get("glass").capacity_l
# the start plan (independent of the reader): tilts 0, -45, -90, 0 over the left, right, right, left rim;
# durations 2.5, 2, 2, 2.5 s
START_LABELS = ["left rim, above, tilting 0°", "right rim, above, tilting -45°", "right rim, above, tilting -90°",
                "left rim, above, tilting 0°"]
START_DURATIONS = [2.5, 2.0, 2.0, 2.5]


def _refiner() -> Refiner:
    return Refiner(InterpreterAdapter(), CATALOG, vision_exe=START.exe, vision_sem=START.sem,
                   check=plan_check_for(START.exe, CATALOG))


def _refine(*texts: str):
    """Each request in turn on one refiner (the last one's outcome)."""
    refiner, sem, out = _refiner(), START.sem, None
    for text in texts:
        out = refiner.refine(sem, text)
        if out.success:
            sem = out.tree
    return out


def _labels(tree: BehaviorTree) -> list[str]:
    return [w.target.to_text() for w in tree.trajectories()[0][1].waypoints]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def _poured(tree: BehaviorTree) -> float:
    return verify(decode(tree, START.exe, CATALOG, vision_sem=START.sem), CATALOG).metrics.poured_ml


START_ML = _poured(START.sem)


def _applied(out) -> None:
    assert out.success and out.question is None and out.refusal is None, (out.error, out.question)


# ----------------------------------------------------------------------------- fractions and percentages


@pytest.mark.parametrize(("said", "value"), [
    ("a quarter", 0.25), ("1 quarter", 0.25), ("3 4ths", 0.75), ("2 thirds", 2 / 3), ("1 fifth", 0.2),
    ("3 eighths", 0.375), ("1/3", 1 / 3), ("10 percent", 0.1), ("15%", 0.15), ("12.5 per cent", 0.125),
    ("half", 0.5)])
def test_one_fraction_reader_for_every_numerator(said, value):
    assert fraction(said) == pytest.approx(value)


@pytest.mark.parametrize(("text", "basis", "value", "delta"), [
    ("fill the glass one fifth full", "capacity", 0.2, False),
    ("make it three quarters full please", "capacity", 0.75, False),
    ("I want the glass 40 percent full", "capacity", 0.4, False),
    ("pour 30% less", "current", -0.3, True),
    ("a little more, maybe 20 percent", "current", 0.2, True),
    ("reduce the water by a fifth", "current", -0.2, True),
])
def test_a_fraction_of_the_glass_or_of_the_pour_as_said(text, basis, value, delta):
    m = read_measured(normalize(text))
    assert m is not None and m.basis == basis and m.value == pytest.approx(value) and m.delta == delta


@pytest.mark.parametrize("text", ["make step 2 20 percent faster", "tilt step 3 10 percent less",
                                  "cut the duration by a quarter"])
def test_a_percentage_of_a_time_or_a_tilt_is_no_amount_of_water(text):
    assert read_measured(normalize(text)) is None


@pytest.mark.parametrize(("text", "target_ml"), [
    ("fill the glass one third full", GLASS_ML / 3),
    ("pour 20 percent less", 0.8 * START_ML),
    ("cut the water by a tenth", 0.9 * START_ML),
])
def test_a_measured_fraction_is_reached_in_the_twin(text, target_ml):
    out = _refine(text)
    _applied(out)
    assert _poured(out.tree) == pytest.approx(target_ml, abs=max(10.0, 0.1 * target_ml))


@pytest.mark.parametrize("text", ["about two hundred mils please", "220 mils in the glass"])
def test_mils_are_millilitres(text):
    m = read_measured(normalize(text))
    assert m is not None and m.basis == "ml" and m.value in (200, 220)


# ----------------------------------------------------------------------------- full, no room, open-ended


@pytest.mark.parametrize("text", ["keep pouring until there is no space left in the glass, but do not spill",
                                  "tip it until the glass can't take any more",
                                  "pour until there's no more room, without overflowing"])
def test_pouring_until_there_is_no_room_fills_the_glass_without_overflow(text):
    req = read_amount(normalize(text), "jug")
    assert req is not None and req.amount == "more"
    out = _refine(text)
    _applied(out)
    m = verify(decode(out.tree, START.exe, CATALOG, vision_sem=START.sem), CATALOG).metrics
    assert m.poured_ml >= 0.85 * GLASS_ML and m.spilled_ml <= 5.0


@pytest.mark.parametrize("text", ["there is no room left in the glass", "no space for the milk any more"])
def test_no_room_alone_is_still_less_water(text):
    req = read_amount(normalize(text), "jug")
    assert req is not None and req.amount == "less"


@pytest.mark.parametrize("text", ["just keep pouring till I say so", "pour forever",
                                  "keep tilting the jug until I shout stop", "pour again and again, non stop"])
def test_an_open_ended_pour_asks_for_an_amount(text):
    out = _refine(text)
    assert out.question is not None and not out.success
    assert "cannot listen" in out.question.text


@pytest.mark.parametrize("text", ["there is hardly anything in the glass", "next to nothing came out",
                                  "hardly any water in my glass"])
def test_hardly_anything_is_too_little_water(text):
    out = _refine(text)
    _applied(out)
    assert _poured(out.tree) > START_ML


@pytest.mark.parametrize(("text", "total"), [("I need the full cycle done in 7.5 s", 7.5),
                                             ("the entire sequence should take 12 seconds", 12.0),
                                             ("make the complete run last 6 seconds", 6.0)])
def test_the_full_cycle_is_the_whole_motion_not_a_full_glass(text, total):
    assert read_amount(normalize(text), "jug") is None
    out = _refine(text)
    _applied(out)
    assert sum(_durations(out.tree)) == pytest.approx(total, abs=0.05)
    assert [l.split(", ")[2] for l in _labels(out.tree)] == [l.split(", ")[2] for l in START_LABELS]


# ----------------------------------------------------------------------------- tilts


@pytest.mark.parametrize(("text", "step", "angle"), [
    ("could the first tilt be a little deeper, say minus sixty", 2, -60),
    ("the deepest tilt should go deeper, to -95 degrees", 3, -95),
    ("make step 2 deeper, -55", 2, -55),
])
def test_deeper_said_of_a_tilt_is_its_angle_not_the_height(text, step, angle):
    out = _refine(text)
    assert out.tree is not None
    labels = _labels(out.tree)
    assert labels[step - 1] == f"right rim, above, tilting {angle}°"
    assert [l for i, l in enumerate(labels) if i != step - 1] == [l for i, l in enumerate(START_LABELS)
                                                                    if i != step - 1]


def test_deeper_below_the_rim_is_still_the_height():
    out = _refine("move step 2 deeper below the rim")
    assert out.tree is not None
    assert "below" in (out.question.understood[0] if out.question else _labels(out.tree)[1])


@pytest.mark.parametrize(("text", "angle"), [("tilt 20 degrees less on the deepest pose", -70),
                                             ("the steepest step 10 deg more", -100),
                                             ("the most tilted pose should tilt 30 degrees less", -60)])
def test_the_deepest_pose_and_a_tilt_difference(text, angle):
    out = _refine(text)
    assert out.tree is not None and out.refusal is None
    tree = out.tree if out.success else None
    if tree is None:  # a deeper tilt may spill: the reader says so and asks
        assert out.question is not None and f"tilting {angle}°" in " ".join(out.question.understood)
        return
    assert _labels(tree)[2] == f"right rim, above, tilting {angle}°" and len(_labels(tree)) == 4


# ----------------------------------------------------------------------------- time, the end, take-backs


@pytest.mark.parametrize("text", ["could you take a bit more time over the whole pour",
                                  "spend more time on the whole thing, no rush",
                                  "take more time with the whole motion please"])
def test_taking_more_time_is_slower_not_more_water(text):
    assert read_amount(normalize(text), "jug") is None
    out = _refine(text)
    _applied(out)
    assert _labels(out.tree) == START_LABELS
    assert sum(_durations(out.tree)) > sum(START_DURATIONS)


@pytest.mark.parametrize("text", ["no hurry", "there is no rush, do it all again calmly"])
def test_no_hurry_is_not_hurry(text):
    out = _refine(text)
    assert out.tree is not None
    assert not out.success or sum(_durations(out.tree)) >= sum(START_DURATIONS)


@pytest.mark.parametrize(("text", "step", "ip"), [
    # where the motion finishes is its last step
    pytest.param("finish over the center", 4, "center", id="finish-center"),
    pytest.param("never go back to the left rim, but end up at the right rim", 4, "right rim", id="end-up-right"),
    pytest.param("do not return to the left rim at the end; end over the centre of the glass", 4, "center",
                 id="end-over-centre"),
    # where it starts is its first step
    pytest.param("begin over the center instead", 1, "center", id="begin-center"),
    pytest.param("it should start over the middle of the glass", 1, "center", id="start-middle"),
    pytest.param("why does it start at the left rim? it should start on the right rim", 1, "right rim",
                 id="start-right"),
])
def test_where_the_motion_starts_or_finishes_is_its_first_or_last_step(text, step, ip):
    out = _refine(text)
    _applied(out)
    assert _labels(out.tree) == [*START_LABELS[:step - 1], f"{ip}, above, tilting 0°", *START_LABELS[step:]]


def test_a_description_of_the_start_alone_changes_nothing():
    out = _refine("it starts over the left rim")
    assert out.tree is None or _labels(out.tree) == START_LABELS


def test_a_new_pose_at_the_end_is_still_added():
    # read as said; since session 7 the decoder keeps the upright jug's body clear of the glass
    # (replan.semantic.clearance: it used to come down on the rim and the plan check asked)
    out = _refine("add another pose at the end above the center, upright")
    _applied(out)
    assert len(_labels(out.tree)) == 5


@pytest.mark.parametrize(("first", "text", "step"), [
    ("make step 3 faster", "no i did not want step three faster, put it back", 3),
    ("make step 4 take 4 seconds", "i didn't ask for that, set it back please", 4),
    ("slow down step 2", "I never wanted that, change it back to how it was", 2),
])
def test_a_rejected_change_is_taken_back(first, text, step):
    out = _refine(first, text)
    _applied(out)
    assert _durations(out.tree) == START_DURATIONS and _labels(out.tree) == START_LABELS


SLOWER_AT_ONE_STEP = [
    # "before of" is before
    pytest.param("the step before of the last one should go slower", 3, id="before-of-the-last"),
    pytest.param("the pose after of the first one, make it slower", 2, id="after-of-the-first"),
    pytest.param("make the step before of the last 1 slower", 3, id="before-of-the-last-1"),
    # a tilt named, then counted, is that tilt
    pytest.param("the big tilt, the second one, should be slower", 3, id="tilt-counted-second"),
    pytest.param("that tilt the first one, make it slower", 2, id="tilt-counted-first"),
    pytest.param("the deep tilt, uh, the last one, slower please", 3, id="tilt-counted-last"),
    # the pose before the tilt back
    pytest.param("the pose just before the jug comes back upright: make it slower", 3, id="before-upright"),
    pytest.param("slow down the step right before it tilts back", 3, id="before-tilt-back"),
    pytest.param("the move immediately before you bring it back, slower please", 3, id="before-bring-back"),
]


@pytest.mark.parametrize(("text", "step"), SLOWER_AT_ONE_STEP)
def test_a_step_named_by_a_neighbour_or_a_count_is_the_one_slowed(text, step):
    out = _refine(text)
    _applied(out)
    durations = _durations(out.tree)
    assert durations[step - 1] > START_DURATIONS[step - 1]
    assert [d for i, d in enumerate(durations) if i != step - 1] == \
        [d for i, d in enumerate(START_DURATIONS) if i != step - 1]


# ----------------------------------------------------------------------------- conditions


@pytest.mark.parametrize(("text", "kind"), [
    # existence and sight are presence conditions
    pytest.param("when there is no glass, stop", ObjectPresent, id="no-glass-stop"),
    pytest.param("if you cannot see the glass, do nothing", ObjectPresent, id="cannot-see"),
    pytest.param("only start the pour once you can see the glass", ObjectPresent, id="once-you-can-see"),
    pytest.param("pour only once the glass is there", ObjectPresent, id="once-it-is-there"),
    pytest.param("if you have lost the jug, stop, do not keep moving around", Holding, id="lost-the-jug"),
    # a check of the held object is a holding condition
    pytest.param("make sure you are still holding the jug, otherwise stop", Holding, id="still-holding"),
    pytest.param("first check that the gripper is holding it", Holding, id="gripper-holding"),
    pytest.param("verify that you have got the jug before you pour, and if not, do nothing", Holding,
                 id="got-the-jug"),
])
def test_presence_sight_and_holding_are_conditions(text, kind):
    out = _refine(text)
    _applied(out)
    assert any(isinstance(n, kind) for n in out.tree.root.children)
    assert _labels(out.tree) == START_LABELS




@pytest.mark.parametrize(("first", "text", "step", "angle", "seconds"), [
    ("tilt step 2 to -65", "that was too much, meet me halfway", 2, -55, 2.0),
    ("make step 3 take 5 seconds", "hmm, split the difference", 3, -90, 3.5),
    ("tilt step 3 to -110", "ok go halfway back please", 3, -100, 2.0),
])
def test_meet_me_halfway_takes_each_number_of_the_last_change_halfway_back(first, text, step, angle, seconds):
    out = _refine(first, text)
    _applied(out)
    assert _labels(out.tree)[step - 1] == f"right rim, above, tilting {angle}°"
    assert _durations(out.tree)[step - 1] == pytest.approx(seconds)
    assert [l for i, l in enumerate(_labels(out.tree)) if i != step - 1] == \
        [l for i, l in enumerate(START_LABELS) if i != step - 1]


def test_a_place_has_no_halfway():
    out = _refine("move step 4 over the center", "meet me halfway")
    assert out.question is not None and not out.success


@pytest.mark.parametrize("text", ["no water flows at step 2", "nothing at all comes out during step 2, it hardly tilts",
                                  "not a drop pours out at step 2"])
def test_a_pose_that_pours_nothing_tilts_past_the_onset(text):
    from replan.catalog import pour_onset_deg
    out = _refine(text)
    _applied(out)
    labels = _labels(out.tree)
    angle = -int(labels[1].split("tilting ")[1].rstrip("°"))
    assert pour_onset_deg(CATALOG.get("jug")) < angle < 90
    assert labels[:1] + labels[2:] == START_LABELS[:1] + START_LABELS[2:]


def test_a_pose_that_already_pours_is_asked_about():
    out = _refine("nothing pours out at step 3")
    assert out.question is not None and not out.success


@pytest.mark.parametrize("text", ["don't leave the glass this empty", "why is my glass so empty",
                                  "never leave it that empty again"])
def test_this_empty_is_too_little_water_not_a_placement(text):
    out = _refine(text)
    _applied(out)
    assert _poured(out.tree) > START_ML
    assert len(out.tree.trajectories()) == 1 and "Repeat" not in [type(n).__name__ for n in out.tree.root.children]


@pytest.mark.parametrize(("text", "gone"), [("take step 2 out", 2), ("could you take the third step out", 3),
                                            ("take step 3 out again please", 3)])
def test_take_a_step_out_deletes_it(text, gone):
    out = _refine(text)
    _applied(out)
    assert _labels(out.tree) == [l for i, l in enumerate(START_LABELS, start=1) if i != gone]


@pytest.mark.parametrize("text", ["add a new last step above the center",
                                  "insert a final pose over the right rim, upright",
                                  "append an extra last point over the center"])
def test_a_new_last_step_comes_after_the_last_one(text):
    # since session 7 the decoder keeps an upright jug over the centre or the right rim clear of the
    # glass (replan.semantic.clearance; it used to come down on the rim and the plan check asked)
    out = _refine(text)
    _applied(out)
    labels = _labels(out.tree)
    assert labels[:4] == START_LABELS and len(labels) == 5
