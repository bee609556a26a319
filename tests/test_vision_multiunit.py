"""Multi-unit demonstrations (several grasp-move-release units in one video) against the
generator's own script.

``wipe-then-pour`` (sponge: wipe the tray, set it back; then jug: pour, tilt back, set it down
beside the glass) is rendered at the bundled 1280 x 720 (its wider scene puts the camera
farther away, and at 960 px the sponge's marker is too small for the place step's 1 cm
stillness test); ``wipe-twice`` (the same sponge grasped twice) at 960 x 540 (``replan demos
generate --width 960``), both with the error model on, once for this module. The ground truth
is the generator's ``truth.json``: the scripted units (object, background object, grasp,
release), the scripted pauses and poses, the scripted place targets, never replan's
segmentation or encoder.

Tolerances: the approach key instant lies on its scripted descent or pause (less half an MI
window); every other key instant within half an MI window (15 frames, 0.5 s) of its scripted
pause centre; key poses within :data:`XY_TOL_M` horizontally and :data:`Z_TOL_M` vertically of
the scripted pose moved by the error model's scripted height error, rotations within
:data:`ROT_TOL_DEG` (the approach is found on the descent, up to :data:`APPROACH_ABOVE_M` above
its pose); place steps within :data:`PLACE_TOL_S` of the scripted arrival on the place.
"""

import json
from dataclasses import replace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from replan import bt
from replan.bt import ExecTrajectory, Grasp, Place
from replan.catalog import Catalog
from replan.demos import MULTI_UNIT_TASKS, GroundTruth, generate_demo
from replan.demos.script import SCRIPTS
from replan.demos.trajectory import build_motion
from replan.errors import ReplanError
from replan.geometry import make_pose
from replan.perception import load_camera
from replan.perception.camera import DEFAULT_CAMERA
from replan.pipeline import MULTI_STEP_REQUESTS, demo_layout
from replan.planning import extract, plan_from_keyposes
from replan.refine.backend import default_registry
from replan.refine.refiner import Refiner
from replan.segmentation import SegmentationParams, segment
from replan.segmentation.units import released_between
from replan.semantic import encode
from replan.sim import simulate, verify
from replan.tracks import TrackSet

CATALOG = Catalog.builtin()
WIDTH = {"wipe-then-pour": 1280, "wipe-twice": 960}
XY_TOL_M, Z_TOL_M, ROT_TOL_DEG = 0.02, 0.015, 5.0
APPROACH_ABOVE_M = 0.04
PLACE_TOL_S = 0.5
LIBRARY = bt.library_xml()
EXPECTED = {  # what the scripts say, written out here: per unit (o_m, o_bkg, place reference, place ip)
    "wipe-then-pour": [("sponge", "tray", "start", None), ("jug", "glass", "glass", "beside")],
    "wipe-twice": [("sponge", "tray", "start", None), ("sponge", "tray", "start", None)],
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for task in MULTI_UNIT_TASKS:
        w = WIDTH[task]
        files = generate_demo(task, tmp_path_factory.mktemp(task), camera=DEFAULT_CAMERA.scaled_to(w, w * 9 // 16))
        out[task] = (files, extract(files.video, CATALOG, load_camera(files.camera_yaml)))
    return out


def true_tracks(task, seed=0):
    m = build_motion(SCRIPTS[task](CATALOG), CATALOG, 30.0, seed)
    return TrackSet.from_poses(m.timestamps_s, m.poses, world_frame="table")


def test_the_multi_unit_tasks_are_listed():
    assert set(MULTI_UNIT_TASKS) == set(EXPECTED) and set(MULTI_UNIT_TASKS) <= set(SCRIPTS)
    assert set(MULTI_UNIT_TASKS) <= set(MULTI_STEP_REQUESTS)


@pytest.mark.parametrize("task", MULTI_UNIT_TASKS)
def test_ground_truth_states_every_unit(runs, task):
    """The generator's truth, against the expectations written above (not against replan)."""
    files, _ = runs[task]
    gt = files.truth()
    assert [(u.o_m, u.o_bkg, u.place.reference, u.place.ip) for u in gt.units] == EXPECTED[task]
    frames = [f for u in gt.units for f in (u.grasp_frame, u.place.frame, u.release_frame)]
    assert frames == sorted(frames) and len(set(frames)) == len(frames)  # one unit after the other
    script = SCRIPTS[task](CATALOG)
    assert gt.labels() == [str(lab) for u in script.units for lab in (u.approach_label, *(k.label for k in u.keys))]


@pytest.mark.parametrize("task", MULTI_UNIT_TASKS)
def test_units_objects_and_order_match_the_script(runs, task):
    files, result = runs[task]
    gt = files.truth()
    units = result.keyposes.units
    assert len(units) == len(gt.units) == 2
    for unit, true in zip(units, gt.units, strict=True):
        assert unit.obj == true.o_m and unit.released == (true.release_frame is not None)
        assert [s.o_bkg for s in unit.segments] == [true.o_bkg]
        assert unit.first <= true.key_instants[0].span[1] and unit.last >= true.key_instants[-1].frame
    assert units[0].last < units[1].first


@pytest.mark.parametrize("task", MULTI_UNIT_TASKS)
def test_key_instants_and_poses_match_the_script(runs, task):
    files, result = runs[task]
    gt = files.truth()
    half = result.keyposes.params.window // 2
    for unit, true in zip(result.keyposes.units, gt.units, strict=True):
        found = unit.segments[0].key_instants
        assert [k.kind for k in found] == [k.kind for k in true.key_instants]
        for k, t in zip(found, true.key_instants, strict=True):
            want = t.T_bkg_m.copy()
            want[2, 3] += t.dz_error_m
            dxy = float(np.hypot(*(k.T_bkg_m[:2, 3] - want[:2, 3])))
            dz = float(k.T_bkg_m[2, 3] - want[2, 3])
            turn = np.degrees((Rotation.from_matrix(k.T_bkg_m[:3, :3]) * Rotation.from_matrix(want[:3, :3]).inv())
                              .magnitude())
            assert dxy <= XY_TOL_M and turn <= ROT_TOL_DEG, (unit.obj, t.kind, dxy, turn)
            if t.kind == "approach":
                assert t.span[0] - half <= k.frame <= t.span[1], (k.frame, t.span)
                assert -Z_TOL_M <= dz <= APPROACH_ABOVE_M, (unit.obj, dz)
            else:
                assert abs(k.time_s - t.time_s) <= half / gt.fps, (k.time_s, t.time_s)
                assert abs(dz) <= Z_TOL_M, (unit.obj, t.time_s, dz)


@pytest.mark.parametrize("task", MULTI_UNIT_TASKS)
def test_each_unit_is_grasp_trajectory_place_in_one_plan(runs, task):
    files, result = runs[task]
    gt = files.truth()
    nodes = result.exe.root.children
    want = ["Grasp", "ExecTrajectory", "Place"] * 2
    assert [n.tag for n in nodes] == [n.tag for n in gt.plan().root.children] == want
    for k, (unit, (o_m, o_bkg, reference, ip)) in enumerate(zip(result.keyposes.units, EXPECTED[task], strict=True)):
        grasp, trajectory, place = nodes[3 * k:3 * k + 3]
        assert grasp == Grasp(o_m, "close")
        assert isinstance(trajectory, ExecTrajectory) and (trajectory.object, trajectory.reference) == (o_m, o_bkg)
        assert len(trajectory.waypoints) == len(gt.units[k].key_instants)
        assert place == Place(o_m, reference, ip)
        true_place = gt.units[k].place
        assert unit.place is not None and abs(unit.place.time_s - true_place.time_s) <= PLACE_TOL_S
        assert unit.place.held_s >= result.keyposes.params.place_hold_s


@pytest.mark.parametrize("task", MULTI_UNIT_TASKS)
def test_labels_are_the_scripted_ones_as_the_error_model_shows_them(runs, task):
    files, result = runs[task]
    got = [str(w.target) for _, n in encode(result.exe, CATALOG).trajectories() for w in n.waypoints]
    assert got == files.truth().labels(perceived=True)
    assert got != files.truth().labels()  # each demo has one scripted height error


@pytest.mark.parametrize("task", MULTI_UNIT_TASKS)
def test_the_refined_plan_passes_in_the_twin(runs, task):
    """In the demo's layout, the vision plan fails where the error model lied (the jug's pour pose
    looks below the rim: it hits the glass; the sponge looks lifted off the tray once: it loses
    contact); one interpreter request later, the plan passes, wiping the tray (and pouring into
    the glass); every plan loads in a BT.CPP application that registered the node library once."""
    files, result = runs[task]
    layout = demo_layout(files)
    exe0 = result.exe
    before = verify(exe0, CATALOG, layout=layout)
    kinds = {r.kind for r in before.reasons}
    assert not before.passed and kinds == ({"collision"} if task == "wipe-then-pour" else {"contact_loss"}), kinds
    sem0 = encode(exe0, CATALOG)
    refiner = Refiner(default_registry().create("interpreter"), CATALOG, vision_exe=exe0, vision_sem=sem0)
    (request,) = MULTI_STEP_REQUESTS[task]
    outcome = refiner.refine(sem0, request, [])
    assert outcome.success, request
    exe = outcome.exe if outcome.exe is not None else refiner.decode(outcome.tree)
    assert [n.tag for n in exe.root.children] == [n.tag for n in exe0.root.children]
    after = verify(exe, CATALOG, layout=layout)
    assert after.passed, [r.message for r in after.reasons]
    assert after.metrics.wiped_fraction > 0.1
    assert (after.metrics.glass_ml > 50.0) == (task == "wipe-then-pour")
    for plan in (exe0, sem0, outcome.tree, exe):
        assert bt.check_btcpp_rules(bt.dumps(plan), registered=LIBRARY) == []


def test_the_story_runs_on_a_multi_unit_demo(runs, monkeypatch):
    """``replan demo --task wipe-twice``'s story, on this module's rendering of the demo."""
    from replan.pipeline import STORY_TASKS, run_task, story

    files, _ = runs["wipe-twice"]
    monkeypatch.setattr(story, "default_demo", lambda task: files)
    assert set(MULTI_UNIT_TASKS) <= set(STORY_TASKS)
    run = run_task("wipe-twice", CATALOG)
    assert not run.before[0].passed and run.after[0].passed and run.as_expected


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("task", MULTI_UNIT_TASKS)
def test_units_and_places_on_the_true_motion(task, seed):
    kp = segment(true_tracks(task, seed), CATALOG)
    assert [(u.obj, u.segments[0].o_bkg, u.place.reference, u.place.ip) for u in kp.units] == EXPECTED[task]
    assert [n.tag for n in plan_from_keyposes(kp).root.children] == ["Grasp", "ExecTrajectory", "Place"] * 2


def test_a_held_object_turned_about_a_point_is_not_let_go():
    """The jug tilted back upright about its spout: its base (its tracked origin) barely moves
    while the hand on its side swings 6 cm; only the base's rotation tells it is still held."""
    n = 40
    angle = np.radians(np.linspace(-84.0, 0.0, n))
    R = Rotation.from_euler("y", angle[:, None]).as_matrix()
    base = np.zeros((n, 3))  # turning about the base
    hand = np.einsum("nij,j->ni", R, [0.095, 0.0, 0.10])
    params = SegmentationParams()
    assert np.max(np.linalg.norm(hand - hand[0], axis=1)) > params.release_distance_m
    assert released_between(hand, base, 0, n - 1, params)  # positions alone: looks let go
    assert not released_between(hand, base, 0, n - 1, params, R)
    still = np.repeat(np.eye(3)[None], n, axis=0)
    assert released_between(hand, base, 0, n - 1, params, still)  # a resting object that does not turn
    unknown = np.full((n, 3, 3), np.nan)
    assert released_between(hand, base, 0, n - 1, params, unknown)  # untracked rotation: positions decide


def test_ground_truth_round_trips_and_reads_a_single_unit_file(runs, tmp_path):
    files, _ = runs["wipe-then-pour"]
    gt = files.truth()
    again = GroundTruth.load(gt.save(tmp_path / "t.json", CATALOG))
    assert again.to_dict(CATALOG) == gt.to_dict(CATALOG)
    assert [u.o_m for u in again.units] == ["sponge", "jug"] and again.o_m == "sponge"
    legacy = json.loads(files.truth_json.read_text())
    del legacy["units"]  # a truth.json of a single-unit demo written before units were listed
    (tmp_path / "old.json").write_text(json.dumps(legacy))
    old = GroundTruth.load(tmp_path / "old.json")
    assert old.to_dict(CATALOG)["units"] == gt.to_dict(CATALOG)["units"][:1]
    assert old.plan().root.children == gt.plan().root.children[:3]


def test_a_unit_must_start_where_its_object_lies():
    script = SCRIPTS["wipe-twice"](CATALOG)
    second = replace(script.units[1], T_world_m_start=make_pose(t=[0.30, 0.03, 0.0]))
    with pytest.raises(ReplanError, match="grasps the sponge away from where it lies"):
        build_motion(replace(script, units=(script.units[0], second)), CATALOG, 30.0, 0)
    held = replace(script.units[0], release=False)
    with pytest.raises(ReplanError, match="keeps holding its object"):
        build_motion(replace(script, units=(held, script.units[1])), CATALOG, 30.0, 0)


def test_demos_generate_help_names_every_task(capsys):
    from replan.cli import main
    from replan.demos import TASK_SUMMARIES

    with pytest.raises(SystemExit) as exc:
        main(["demos", "generate", "--help"])
    assert exc.value.code == 0
    text = " ".join(capsys.readouterr().out.split())
    for task in MULTI_UNIT_TASKS:
        assert f"{task}: {TASK_SUMMARIES[task]}" in text


def test_the_web_page_lists_the_multi_unit_demos():
    from replan.web.extraction import demos

    listed = {d["name"]: d["description"] for d in demos()}
    assert all(task in listed and "two units" in listed[task] for task in MULTI_UNIT_TASKS)


def test_the_jug_is_put_down_beside_the_glass_and_rests_there():
    """The catalog's ``beside`` point of the glass makes "beside the glass" a place: the pouring
    plan, told to put the jug down there, ends with that Place and PASSes in the twin (whose Place
    fails unless the jug rests within 2 cm of its place), the jug's spout 10 cm from the glass's
    axis as the catalog states it."""
    from replan.examples import example

    ex = example("pouring-correct")
    refiner = Refiner(default_registry().create("interpreter"), CATALOG, vision_exe=ex.exe, vision_sem=ex.sem)
    outcome = refiner.refine(ex.sem, "put the jug down on the table beside the glass", [])
    assert outcome.success and outcome.tree.root.children[-1] == Place("jug", "glass", "beside")
    assert np.allclose(CATALOG.ip_position("glass", "beside"), (0.10, 0.0, 0.0))
    exe = outcome.exe if outcome.exe is not None else refiner.decode(outcome.tree)
    report = verify(exe, CATALOG)
    assert report.passed, [r.message for r in report.reasons]
    placed = next(s for s in simulate(exe, CATALOG).steps if s.tag == "Place")
    assert placed.status == "SUCCESS"
