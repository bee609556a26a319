"""Multi-step demonstrations (pick, act, set down) against the generator's own script.

``sponge-wipe-return`` (wipe the tray, set the sponge back where it was) and ``jug-pour-place``
(pour, set the jug down upright with its spout over the table's centre mark) are rendered once
for this module at 960 x 540 (``replan demos generate --width 960``: the camera scaled, the
error model on) to keep the module short, then extracted from the video. The ground truth is the
generator's ``truth.json``: the scripted pauses, the scripted unit (grasp, release) and the
scripted place target, never replan's segmentation or encoder.

Tolerances: the approach key instant lies on its scripted descent or pause (less half an MI
window), every other key instant within half an MI window (15 frames, 0.5 s) of its scripted
pause centre, the place step within :data:`PLACE_TOL_S` of the scripted arrival on the place.
"""

from dataclasses import replace

import numpy as np
import pytest

from replan.bt import Grasp, Place
from replan.catalog import Catalog
from replan.demos import MULTI_STEP_TASKS, generate_demo
from replan.demos.script import SCRIPTS
from replan.demos.trajectory import build_motion
from replan.geometry import make_pose
from replan.perception import load_camera
from replan.perception.camera import DEFAULT_CAMERA
from replan.planning import extract, plan_from_keyposes
from replan.refine.backend import default_registry
from replan.refine.refiner import Refiner
from replan.segmentation import KeyPoses, SegmentationParams, segment
from replan.semantic import encode
from replan.sim import Layout, verify
from replan.tracks import TrackSet

CATALOG = Catalog.builtin()
WIDTH, HEIGHT = 960, 540
PLACE_TOL_S = 0.5
REQUESTS = {  # what a person asks of the vision plan before it passes the twin (none: it passes as extracted)
    "sponge-wipe-return": (),
    "jug-pour-place": ("Tilt the jug back when you have finished pouring.", "Please pour less water."),
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for task in MULTI_STEP_TASKS:
        files = generate_demo(task, tmp_path_factory.mktemp(task), camera=DEFAULT_CAMERA.scaled_to(WIDTH, HEIGHT))
        out[task] = (files, extract(files.video, CATALOG, load_camera(files.camera_yaml)))
    return out


def true_tracks(task, seed=0, **changes):
    """The true motion of a task's script as tracks (no rendering), the script changed by ``changes``."""
    script = replace(SCRIPTS[task](CATALOG), **changes)
    m = build_motion(script, CATALOG, 30.0, seed)
    return TrackSet.from_poses(m.timestamps_s, m.poses, world_frame="table")


@pytest.mark.parametrize("task", MULTI_STEP_TASKS)
def test_units_and_key_instants_match_the_script(runs, task):
    files, result = runs[task]
    gt = files.truth()
    units = result.keyposes.units
    assert len(units) == len(gt.units) == 1
    half = result.keyposes.params.window // 2
    for unit, true in zip(units, gt.units, strict=True):
        assert unit.obj == true.o_m and unit.released == (true.release_frame is not None)
        assert [s.o_bkg for s in unit.segments] == [true.o_bkg]
        found = unit.segments[0].key_instants
        assert len(found) == len(true.key_instants)
        assert [k.kind for k in found] == [k.kind for k in true.key_instants]
        (k, t), *minima = zip(found, true.key_instants, strict=True)
        assert t.span[0] - half <= k.frame <= t.span[1], (k.frame, t.span)
        for k, t in minima:
            assert abs(k.time_s - t.time_s) <= half / gt.fps, (k.time_s, t.time_s)


@pytest.mark.parametrize("task", MULTI_STEP_TASKS)
def test_each_unit_is_grasp_trajectory_place(runs, task):
    files, result = runs[task]
    gt = files.truth()
    assert gt.place is not None
    tags = [n.tag for n in result.exe.root.children]
    assert tags == [n.tag for n in gt.plan().root.children] == ["Grasp", "ExecTrajectory", "Place"]
    place = result.exe.root.children[-1]
    assert isinstance(place, Place)
    assert (place.object, place.reference, place.ip) == (gt.o_m, gt.place.reference, gt.place.ip)
    step = result.keyposes.units[0].place
    assert step is not None and abs(step.time_s - gt.place.time_s) <= PLACE_TOL_S, (step, gt.place)
    assert step.held_s >= result.keyposes.params.place_hold_s


@pytest.mark.parametrize("task", MULTI_STEP_TASKS)
def test_labels_are_the_scripted_ips(runs, task):
    files, result = runs[task]
    got = [str(w.target) for _, n in encode(result.exe, CATALOG).trajectories() for w in n.waypoints]
    script = SCRIPTS[task](CATALOG)
    assert files.truth().labels() == [str(script.approach_label), *(str(k.label) for k in script.keys)]
    assert got == files.truth().labels(perceived=True)  # no scripted height errors in these demos


@pytest.mark.parametrize("task", MULTI_STEP_TASKS)
def test_the_refined_plan_passes_in_the_twin(runs, task):
    """In the demo's layout of the background object (the twin's default stands it on the table's
    centre, where the jug is set down): sponge-wipe-return passes as extracted; the jug's vision
    plan overflows the glass, as the paper's did, and passes after two requests."""
    files, result = runs[task]
    gt = files.truth()
    layout = Layout(poses={gt.o_bkg: files.true_tracks().pose(gt.o_bkg)[0]})
    exe0 = result.exe
    before = verify(exe0, CATALOG, layout=layout)
    assert before.passed == (not REQUESTS[task]), [r.message for r in before.reasons]
    sem0 = encode(exe0, CATALOG)
    refiner = Refiner(default_registry().create("interpreter"), CATALOG, vision_exe=exe0, vision_sem=sem0)
    sem, exe = sem0, exe0
    for request in REQUESTS[task]:
        outcome = refiner.refine(sem, request, [])
        assert outcome.success, request
        sem = outcome.tree
        exe = outcome.exe if outcome.exe is not None else refiner.decode(sem)
    assert isinstance(exe.root.children[-1], Place)
    after = verify(exe, CATALOG, layout=layout)
    assert after.passed, [r.message for r in after.reasons]


def test_keyposes_with_a_place_step_round_trip(runs):
    _, result = runs["jug-pour-place"]
    d = result.keyposes.to_dict()
    kp = KeyPoses.from_dict(d)
    assert kp.to_dict() == d and d["units"][0]["place"]["reference"] == "table"
    assert plan_from_keyposes(kp) == result.exe


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("task", MULTI_STEP_TASKS)
def test_place_step_on_the_true_motion(task, seed):
    kp = segment(true_tracks(task, seed), CATALOG)
    reference, ip = SCRIPTS[task](CATALOG).place
    assert [(u.place.reference, u.place.ip) for u in kp.units if u.place] == [(reference, ip)]


@pytest.mark.parametrize("task", ["cleaning", "pouring"])
def test_single_unit_demos_keep_their_plan(task):
    """The cleaning demo sets the sponge back too, but lets go within half a second: the paper's
    Grasp open stays; the pouring demo keeps holding the jug."""
    plan = plan_from_keyposes(segment(true_tracks(task), CATALOG))
    want = {"cleaning": ["Grasp", "ExecTrajectory", "Grasp"], "pouring": ["Grasp", "ExecTrajectory"]}[task]
    assert [n.tag for n in plan.root.children] == want
    if task == "cleaning":
        assert plan.root.children[-1] == Grasp("sponge", "open")


def test_a_quick_let_go_is_no_place_step():
    script = SCRIPTS["sponge-wipe-return"](CATALOG)
    kp = segment(true_tracks("sponge-wipe-return", set_down_hold_s=0.3), CATALOG)
    assert kp.units[0].released and kp.units[0].place is None
    assert script.set_down_hold_s > SegmentationParams().place_hold_s


def test_set_down_elsewhere_is_grasp_open_with_a_warning():
    """Set down 15 cm beside its start and away from every interaction point: no Place can say
    where, so the plan lets go with Grasp open and says why."""
    kp = segment(true_tracks("sponge-wipe-return", leave_T_world_body=make_pose(t=[0.37, -0.12, 0.0])), CATALOG)
    assert kp.units[0].place is None
    assert any("neither where it was taken from nor at an interaction point" in w for w in kp.warnings)
    assert plan_from_keyposes(kp).root.children[-1] == Grasp("sponge", "open")


def test_set_down_on_the_table_centre_is_found_from_the_script_geometry():
    """Independent of the scripts' own place labels: the jug's spout set down over the table's
    origin (the catalog's table ``center``) as high as it stood when grasped."""
    spout = np.array(CATALOG.get("jug").reference_point_m)
    kp = segment(true_tracks("jug-pour-place", leave_T_world_body=make_pose(t=[-spout[0], 0.0, 0.0])), CATALOG)
    assert (kp.units[0].place.reference, kp.units[0].place.ip) == ("table", "center")


def test_the_story_runs_on_a_multi_step_demo(runs, monkeypatch):
    """``replan demo --task jug-pour-place``'s story, on this module's (smaller) rendering of the demo."""
    from replan.pipeline import MULTI_STEP_REQUESTS, STORY_TASKS, TASKS, run_task, story

    files, _ = runs["jug-pour-place"]
    monkeypatch.setattr(story, "default_demo", lambda task: files)
    run = run_task("jug-pour-place", CATALOG)
    assert TASKS == ("cleaning", "pouring") and set(MULTI_STEP_TASKS) <= set(STORY_TASKS)
    assert [s.request for s in run.steps] == list(MULTI_STEP_REQUESTS["jug-pour-place"])
    assert not run.before[0].passed and run.after[0].passed and run.as_expected
    assert [n.tag for n in run.exe_n.root.children][-1] == "Place"


def test_demos_generate_options_are_checked(tmp_path, capsys):
    from replan.cli import main

    out = str(tmp_path / "d")
    for args, why in ((["--task", "sponge-wipe"], "invalid choice: 'sponge-wipe' (choose from 'cleaning', "
                                                  "'pouring', 'sponge-wipe-return', 'jug-pour-place', "
                                                  "'wipe-then-pour', 'wipe-twice')"),
                      (["--task", "jug-pour-place", "--width", "100"], "must be between 320 and 3840")):
        with pytest.raises(SystemExit) as exc:
            main(["demos", "generate", *args, "-o", out])
        assert exc.value.code == 2 and why in capsys.readouterr().err
