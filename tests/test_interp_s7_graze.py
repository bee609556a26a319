"""Session 7: collision questions that should not be asked, and typos. Each cause is tested on plans
and sentences of our own (never the paraphrase suites' sentences nor light rewordings).

Ground truth: the catalog's bodies (the jug is 18 cm tall and held at its spout, on top of it; the
sponge is held on its bottom face), the start plans' labels (replan examples) and the twin's own
collision rule; never the interpreter or the decoder under test."""

from __future__ import annotations

import numpy as np
import pytest

from interp_cases import CAT
from replan.bt import BehaviorTree, SemanticLabel, Waypoint
from replan.examples import example
from replan.geometry import pose_from_euler
from replan.pipeline.plan_check import TwinCheck
from replan.semantic import decode
from replan.semantic.clearance import depth_over

POUR = example("pouring-correct", CAT)  # left rim 0° 2.5 s; right rim -45° 2 s; right rim -90° 2 s; left rim 0° 2.5 s
JUG_HEIGHT = CAT.get("jug").body.size_m[2]  # type: ignore[union-attr]
CLEARANCE = 0.03  # DecoderParams.clearance_m, as documented in docs/interpreter.md (Session 7); the source
# poses carry 0.5° of rotation noise (replan examples), hence the 2 mm tolerance on heights


def _with(sem: BehaviorTree, labels: list[tuple[str, str, int]], durations: list[float] | None = None) -> BehaviorTree:
    path, node = sem.trajectories()[0]
    ds = durations or [2.0] * len(labels)
    wps = tuple(Waypoint(SemanticLabel(ip, v, "tilting", a), d) for (ip, v, a), d in zip(labels, ds, strict=True))
    return sem.replace_at(path, node.with_waypoints(wps))


START = [("left rim", "above", 0), ("right rim", "above", -45), ("right rim", "above", -90), ("left rim", "above", 0)]


def _z(exe: BehaviorTree, k: int) -> float:
    return float(exe.trajectories()[0][1].waypoints[k].target.matrix[2, 3])  # type: ignore[union-attr]


# --- cause 1: a computed "above" pose of an upright jug put its bottom on the glass's rim --------------

@pytest.mark.parametrize("ip", ["left rim", "center", "right rim"])
def test_an_upright_jug_reaches_its_height_below_the_spout_over_the_glass(ip):
    p = CAT.ip_position("glass", ip)
    T = pose_from_euler(np.zeros(3), (p[0], p[1], p[2] + 0.15))
    assert depth_over(CAT, "jug", "glass", T) == pytest.approx(JUG_HEIGHT)


def test_a_tilted_jug_and_a_sponge_reach_nothing_below_that_matters():
    p = CAT.ip_position("glass", "right rim")
    pouring = pose_from_euler(np.radians([0.0, -90.0, 0.0]), (p[0], p[1], p[2] + 0.06))
    assert depth_over(CAT, "jug", "glass", pouring) == pytest.approx(0.0, abs=1e-3)  # the body is up and away
    flat = pose_from_euler(np.radians([0.0, 0.0, 45.0]), (0.1, 0.0, 0.15))  # turning: the face stays down
    assert depth_over(CAT, "sponge", "tray", flat) == pytest.approx(0.0, abs=1e-9)
    far = pose_from_euler(np.zeros(3), (0.5, 0.0, 0.15))  # not over the glass at all
    assert depth_over(CAT, "jug", "glass", far) == 0.0


def test_new_upright_above_poses_clear_the_rim_and_the_others_keep_their_numbers():
    labels = [START[0], ("center", "above", 0), *START[1:], ("right rim", "above", 0), ("left rim", "above", -90)]
    exe = decode(_with(POUR.sem, labels), POUR.exe, CAT, vision_sem=POUR.sem)
    rim = CAT.ip_position("glass", "center")[2]
    assert _z(exe, 1) == pytest.approx(rim + JUG_HEIGHT + CLEARANCE, abs=2e-3)  # inserted centre, upright
    assert _z(exe, 5) == pytest.approx(rim + JUG_HEIGHT + CLEARANCE, abs=2e-3)  # appended right rim, upright
    assert _z(exe, 6) == pytest.approx(rim + 0.15)  # a computed pour pose: the paper's 15 cm
    vision = POUR.exe.trajectories()[0][1].waypoints
    for k, j in ((0, 0), (2, 1), (3, 2), (4, 3)):  # demonstrated poses: exactly the vision numbers
        assert exe.trajectories()[0][1].waypoints[k].target == vision[j].target


def test_a_cleaning_plan_decodes_as_before():
    ex = example("cleaning-vision", CAT)
    path, node = ex.sem.trajectories()[0]
    wps = (*node.waypoints, Waypoint(SemanticLabel("top-right corner", "above", "turning", 30), 1.0))
    exe = decode(ex.sem.replace_at(path, node.with_waypoints(wps)), ex.exe, CAT, vision_sem=ex.sem)
    assert _z(exe, len(wps) - 1) == pytest.approx(CAT.ip_position("tray", "top-right corner")[2] + 0.15)


def _hits(labels: list[tuple[str, str, int]], durations: list[float] | None = None) -> list[str]:
    exe = decode(_with(POUR.sem, labels, durations), POUR.exe, CAT, vision_sem=POUR.sem)
    found = TwinCheck(CAT).predict(exe)
    assert found is not None
    return [c.text() for c in found.collisions]


@pytest.mark.parametrize("labels", [
    [*START, ("center", "above", 0)],  # one more upright pose over the middle at the end
    [START[0], START[1], ("left rim", "above", 0), START[2], START[3]],  # straighten up over the left rim mid-pour
    [START[0], ("right rim", "above", 0), START[2], START[3]],  # no tilt at step 2: upright over the right rim
], ids=["centre-at-end", "upright-between-tilts", "untilted-step-2"])
def test_reasonable_upright_poses_over_the_glass_do_not_hit_it(labels):
    assert _hits(labels) == []


@pytest.mark.parametrize("labels", [
    [START[0], ("right rim", "below", -45), START[2], START[3]],  # down into the glass at step 2
    [("center", "touching", 0), *START[1:]],  # an upright jug set on the glass's middle
    [START[0], START[1], ("left rim", "below", -90), START[3]],  # the deep tilt below the far rim
], ids=["below-right-rim", "touching-centre", "below-left-rim"])
def test_real_hits_still_hit(labels):
    assert any("the jug hits the glass" in h for h in _hits(labels))


# --- cause 1b: the jug's base edge clipping the rim as it straightens up was called a collision ------

def test_a_graze_of_the_rim_while_straightening_up_is_no_collision():
    from replan.sim import Layout, Limits, evaluate, simulate
    from replan.sim.metrics import GRAZE_FORCE_N, GRAZE_S

    # the deep tilt first, then the shallow one, then straight back over the far rim (2 s each)
    labels = [START[0], START[2], START[1], START[3]]
    exe = decode(_with(POUR.sem, labels), POUR.exe, CAT, vision_sem=POUR.sem)
    trace = simulate(exe, CAT, layout=Layout())
    k = trace.index_of("glass")
    touch = (trace.gap_m[:, k] <= 0.0) & trace.grasped
    assert touch.any()  # the twin does see the touch ...
    assert float(trace.force_n[touch, k].max()) < GRAZE_FORCE_N  # ... light ...
    assert float(np.ptp(trace.t_s[touch])) < GRAZE_S  # ... and brief
    assert evaluate(trace, Limits()).metrics.collisions == ()  # so it is no collision
    assert TwinCheck(CAT).predict(exe).collisions == ()  # type: ignore[union-attr]


# --- cause 2: a point the plan does not visit, said with no verb of adding and no place -------------

def _refine(start: str, text: str, check: bool = False):  # type: ignore[no-untyped-def]
    from replan.pipeline.plan_check import plan_check_for
    from replan.refine.backend import default_registry
    from replan.refine.refiner import Refiner

    ex = example(start, CAT)
    refiner = Refiner(default_registry().create("interpreter"), CAT, vision_exe=ex.exe, vision_sem=ex.sem,
                      check=plan_check_for(ex.exe, CAT) if check else None)
    return ex, refiner.refine(ex.sem, text)


@pytest.mark.parametrize("text", [
    "hover upright above the centre for a moment",
    "wait over the centre of the glass for a bit",
    "pour over the centre",
])
def test_a_point_said_without_where_or_adding_is_asked_with_the_end_as_the_reading(text):
    _, out = _refine("pouring-correct", text)
    assert out.question is not None and "where in the plan" in out.question.text
    assert out.question.alternatives  # the reading (the pose at the end), to say yes to


@pytest.mark.parametrize(("text", "at"), [
    ("add a pose over the centre at the end", 5),  # a verb of adding and a place
    ("go over the centre after step 1", 2),  # a place in the plan
    ("one more pose over the centre, please", 5),  # "one more": a step is added
])
def test_a_point_said_with_where_or_adding_is_inserted(text, at):
    _ex, out = _refine("pouring-correct", text)
    assert out.success, out.error
    labels = [w.target for w in out.tree.trajectories()[0][1].waypoints]
    assert len(labels) == 5 and labels[at - 1].ip == "center"  # type: ignore[union-attr]


def test_a_contact_point_joins_the_wiping_path_without_a_question():
    _ex, out = _refine("cleaning-vision", "the top right corner is never wiped")
    assert out.success, out.error
    labels = [w.target for w in out.tree.trajectories()[0][1].waypoints]
    assert any(l.ip == "top-right corner" and l.vertical == "touching" for l in labels)  # type: ignore[union-attr]


# --- cause 3: the effect check read the request as typed, so a typo hid a step from it ---------------

@pytest.mark.parametrize(("text", "pair"), [
    ("swap stpes 2 annd 5", (2, 5)),
    ("exchange step 3 with stpe 4", (3, 4)),
    ("trade stpes 1 n 4 around", (1, 4)),
])
def test_a_swap_said_with_typos_is_applied(text, pair):
    ex, out = _refine("cleaning-vision", text)
    assert out.success, out.error
    before = [w.target for w in ex.sem.trajectories()[0][1].waypoints]
    after = [w.target for w in out.tree.trajectories()[0][1].waypoints]
    i, j = pair
    expected = list(before)
    expected[i - 1], expected[j - 1] = before[j - 1], before[i - 1]
    assert after == expected


def test_the_effect_check_reads_the_spelled_words():
    from replan.refine.effects import Way, asked
    from replan.refine.interpreter.spoken import spelled

    assert asked("make stpe 2 and stpe 4 slowr").steps == ()  # as typed: no step said
    a = asked(spelled("make stpe 2 and stpe 4 slowr"))
    assert a.steps == (2, 4) and a.time is Way.UP  # more time
    assert spelled("move the sponge to the tray") == "move the sponge to the tray"  # real words stay


# --- cause 4: a word a transcript split in two ("the stiff ness") -----------------------------------

def _labels_of(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in tree.trajectories()[0][1].waypoints]  # type: ignore[misc]


@pytest.mark.parametrize(("start", "text", "level"), [
    ("cleaning-vision", "make the stiff ness high", "high"),
    ("cleaning-vision", "um the stiff ness should be low i think", "low"),
    ("pouring-correct", "set stiff ness to low please", "low"),
])
def test_a_split_word_is_joined_where_together_it_is_a_word_of_the_reader(start, text, level):
    _, out = _refine(start, text)
    assert out.success, out.error
    assert out.tree.trajectories()[0][1].stiffness == level


def test_words_that_stand_apart_are_not_joined():
    from replan.refine.interpreter.spoken import join_split

    for text in ("set the stiffness to low", "move step two to the top left", "go a bit up", "tilt it back up"):
        assert join_split(text) == (text, ())


# --- cause 5: 'to' for 'too' before a degree word ("it goes to fast") --------------------------------

@pytest.mark.parametrize(("start", "text", "step", "slower"), [
    ("pouring-correct", "step 2 goes to fast", 2, True),
    ("pouring-correct", "the tilt back is to slow", 4, False),
    ("cleaning-vision", "step 3 moves to quickly, calm it down", 3, True),
])
def test_to_before_a_degree_word_is_too(start, text, step, slower):
    ex, out = _refine(start, text)
    assert out.success, out.error
    before = ex.sem.trajectories()[0][1].waypoints[step - 1].duration_s
    after = out.tree.trajectories()[0][1].waypoints[step - 1].duration_s
    assert (after > before) if slower else (after < before)


def test_to_of_a_place_or_a_value_stays():
    from replan.refine.interpreter.spoken import too_for_to

    for text in ("set the stiffness to low", "it goes to the left rim", "it tilts to minus 45", "move it to high"):
        assert too_for_to(text) == (text, ())


# --- cause 6: a slip that makes another English word ("the angel", "les") ----------------------------

@pytest.mark.parametrize(("start", "text", "step", "angle"), [
    ("pouring-correct", "set the angel on step 2 to minus 30", 2, -30),
    ("cleaning-vision", "change the angel at step 5 to 30", 5, 30),
])
def test_two_swapped_letters_of_a_noun_are_read_as_the_noun(start, text, step, angle):
    _, out = _refine(start, text)
    assert out.success, out.error
    assert _labels_of(out.tree)[step - 1].angle_deg == angle


def test_a_dropped_double_letter_is_read_as_the_commoner_word():
    ex, out = _refine("pouring-correct", "use les time on step 1")
    assert out.success, out.error
    assert out.tree.trajectories()[0][1].waypoints[0].duration_s < ex.sem.trajectories()[0][1].waypoints[0].duration_s


def test_a_real_word_that_is_no_slip_is_not_corrected():
    _, out = _refine("cleaning-vision", "put the mug on step 2")  # mug: not a swap of any word of the reader
    assert out.refusal is not None and "mug" in out.refusal.text


# --- cause 7: 'again' after a pose word ("then deep again") is no repetition of the task -------------

@pytest.mark.parametrize("text", ["then deep again", "now tilt it steep again please"])
def test_again_after_a_pose_word_is_not_a_repeat_of_the_task(text):
    _, out = _refine("pouring-correct", text)
    assert not out.success and out.question is not None


def test_again_alone_still_repeats():
    _, out = _refine("pouring-correct", "do it again")
    assert out.success, out.error
    from replan.bt import Repeat

    assert any(isinstance(n, Repeat) for _, n in out.tree.walk())


# --- cause 8: a homophone number after a bare step noun, before a new clause ("step too its ...") ----

@pytest.mark.parametrize(("text", "read"), [
    ("fix step too its under the rim", "fix step two its under the rim"),
    ("raise step too, it's below the rim", "raise step two, it's below the rim"),
    ("lower step too because it hovers", "lower step two because it hovers"),
])
def test_too_after_a_bare_step_noun_before_a_clause_is_two(text, read):
    from replan.refine.interpreter.spelling import correct_step_numbers

    assert correct_step_numbers(text)[0] == read


@pytest.mark.parametrize("text", ["fix that step too, its under the rim", "move step to its place"])
def test_too_and_to_that_are_no_numbers_stay(text):
    from replan.refine.interpreter.spelling import correct_step_numbers

    assert correct_step_numbers(text)[0] == text


def test_a_homophone_step_number_is_edited():
    _, out = _refine("pouring-vision", "raise step too, it's below the rim")
    assert out.success, out.error
    assert _labels_of(out.tree)[1].vertical == "above"
