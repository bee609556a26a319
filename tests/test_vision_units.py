"""Small parts of the vision stages: motion, camera files, pose cleanup, distances, planning."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from replan import bt
from replan.catalog import Catalog
from replan.demos.motion import PoseTimeline, min_jerk, tremor
from replan.geometry import make_pose, pose_from_euler
from replan.perception import DEFAULT_CAMERA, PerceptionError, load_camera
from replan.perception.cleanup import choose_consistent, fill_gaps, reject_outliers
from replan.planning import plan_from_keyposes
from replan.segmentation import KeyInstant, KeyPoses, Segment, SegmentationParams, Unit, oo_distance, window_mean

CATALOG = Catalog.builtin()


def test_min_jerk_profile():
    s = min_jerk(np.linspace(0, 1, 101))
    assert s[0] == 0.0 and s[-1] == 1.0 and np.all(np.diff(s) >= 0)
    v = np.gradient(s)
    assert v[0] < 1e-3 and v[-1] < 1e-3 and abs(s[50] - 0.5) < 1e-12


def test_timeline_and_tremor():
    tl = PoseTimeline(make_pose())
    tl.move(pose_from_euler([0, 0, np.pi / 2], [1, 0, 0]), 1.0)
    tl.hold(0.5)
    T = tl.sample(np.array([0.0, 0.5, 1.0, 1.4, 9.0]))
    np.testing.assert_allclose(T[1, :3, 3], [0.5, 0, 0], atol=1e-12)
    np.testing.assert_allclose(T[2], T[4], atol=1e-12)
    shake = tremor(np.arange(300) / 30.0, np.random.default_rng(0))
    assert np.abs(shake).max() < 0.001


def test_camera_yaml_round_trip_and_opencv_format(tmp_path):
    cam = load_camera(DEFAULT_CAMERA.save(tmp_path / "c.yaml"))
    assert cam == DEFAULT_CAMERA
    K = "[ 900., 0., 320., 0., 910., 240., 0., 0., 1. ]"
    (tmp_path / "cv.yaml").write_text(
        "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n"
        f"   rows: 3\n   cols: 3\n   dt: d\n   data: {K}\ndistortion_coefficients: !!opencv-matrix\n"
        "   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0.1, -0.2, 0., 0., 0.05 ]\n")
    cv = load_camera(tmp_path / "cv.yaml")
    assert (cv.image_width, cv.fx, cv.fy, cv.cy, cv.dist_coeffs[4]) == (640, 900.0, 910.0, 240.0, 0.05)
    (tmp_path / "bad.yaml").write_text("fx: 1\nfocal: 3\n")
    with pytest.raises(PerceptionError, match="unknown key.*focal.*missing key"):
        load_camera(tmp_path / "bad.yaml")
    assert DEFAULT_CAMERA.scaled_to(640, 360).fx == 550.0


def test_ippe_choice_follows_the_smooth_rotation():
    rng = np.random.default_rng(1)
    truth = [pose_from_euler([0.0, 0.0, 0.01 * k], [0, 0, 1]) for k in range(30)]
    flipped = [pose_from_euler(rng.uniform(-1.5, 1.5, 3), [0, 0, 1]) for _ in range(30)]  # the mirror pose jumps
    swap = rng.random(30) < 0.5
    cands = np.array([[f, t] if s else [t, f] for t, f, s in zip(truth, flipped, swap, strict=True)])
    errs = np.where(swap[:, None], [[0.10, 0.12]], [[0.12, 0.10]])
    path = choose_consistent(cands, errs)
    assert np.array_equal(path, swap.astype(int))


def test_outliers_and_gaps():
    n = 60
    T = np.repeat(make_pose(t=[0.1, 0.2, 0.0])[None], n, axis=0)
    T[:, 0, 3] += np.linspace(0, 0.3, n)
    T[20, :3, 3] += [0.0, 0.1, 0.0]
    valid = np.ones(n, bool)
    valid = reject_outliers(T, valid)
    assert not valid[20] and valid.sum() == n - 1
    valid[30:50] = False
    out, v, gaps = fill_gaps("tray", T, valid, 30.0, max_gap_s=0.5)
    assert v[20] and not v[35] and [(g.first, g.last, g.filled) for g in gaps] == [(30, 49, False)]
    np.testing.assert_allclose(out[20, :3, 3], (T[19, :3, 3] + T[21, :3, 3]) / 2, atol=1e-12)
    still = np.repeat(make_pose()[None], n, axis=0)
    _, v2, gaps2 = fill_gaps("tray", still, valid, 30.0, max_gap_s=0.5)
    assert v2.all() and gaps2[0].filled and "did not move" in gaps2[0].reason


@settings(max_examples=30, deadline=None)
@given(x=st.floats(-0.5, 0.5), y=st.floats(-0.5, 0.5), z=st.floats(0.0, 0.5))
def test_oo_distance_is_a_box_distance(x, y, z):
    sponge, tray = CATALOG.get("sponge"), CATALOG.get("tray")
    T_m = make_pose(t=[x, y, z])[None]
    d = oo_distance(T_m, make_pose()[None], sponge, tray)[0]
    corners = np.array([[cx, cy, cz] for cx in (x - 0.045, x + 0.045) for cy in (y - 0.03, y + 0.03)
                        for cz in (z, z + 0.03)] + [[x + 0.045, y, z]])
    gap = np.maximum(np.maximum([-0.2, -0.15, -0.04] - corners, 0), corners - [0.2, 0.15, 0.0])
    assert abs(d - np.linalg.norm(gap, axis=1).min()) < 1e-12


def test_window_mean_ignores_nan():
    x = np.array([1.0, np.nan, 3.0, 5.0, np.nan])
    np.testing.assert_allclose(window_mean(x, 3), [1.0, 2.0, 4.0, 4.0, 5.0])


def _keyposes(released):
    keys = tuple(KeyInstant(f, f / 30.0, "approach" if i == 0 else "mi-minimum",
                            pose_from_euler([0, 0, 0.1 * i], [0.2, 0.0, 0.05]), 1.0, 0.02)
                 for i, f in enumerate((90, 150, 210)))
    unit = Unit("sponge", 30, 240, 1.0, 8.0, released, (Segment("sponge", "tray", 90, 230, keys),))
    return KeyPoses((unit,), SegmentationParams(), 30.0, 300, "unit")


def test_plan_from_keyposes_and_json_round_trip(tmp_path):
    kp = KeyPoses.load(_keyposes(True).save(tmp_path / "kp.json"))
    exe = plan_from_keyposes(kp)
    kids = exe.root.children
    assert [type(k).__name__ for k in kids] == ["Grasp", "ExecTrajectory", "Grasp"]
    assert [w.duration_s for w in kids[1].waypoints] == [2.0, 2.0, 2.0]
    np.testing.assert_array_equal(kids[1].waypoints[1].target.matrix, kp.key_instants[1].T_bkg_m)
    assert len(plan_from_keyposes(_keyposes(False)).root.children) == 2
    assert bt.check_btcpp_rules(bt.dumps(exe)) == []



def _path_cost(path, cands, emit):
    """A path's cost computed on its own: emissions plus the rotation angles [deg] between the
    chosen candidates of consecutive detections (scipy's rotation magnitude)."""
    from scipy.spatial.transform import Rotation

    c = sum(emit[j, s] for j, s in enumerate(path))
    for j in range(1, len(path)):
        R = cands[j - 1, path[j - 1], :3, :3].T @ cands[j, path[j], :3, :3]
        c += np.degrees(Rotation.from_matrix(R).magnitude())
    return c


def test_consistent_choice_is_the_cheapest_path_of_all():
    """The two-state Viterbi path against every path of short random sequences (exhaustive)."""
    from itertools import product

    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(7)
    for m in (1, 2, 5, 9):
        for _ in range(20):
            cands = np.tile(np.eye(4), (m, 2, 1, 1))
            rot = Rotation.random(2 * m, random_state=int(rng.integers(1 << 31)))
            cands[:, :, :3, :3] = rot.as_matrix().reshape(m, 2, 3, 3)
            errs = rng.random((m, 2))
            emit = 10.0 * (errs - errs.min(axis=1, keepdims=True))
            best = min(product((0, 1), repeat=m), key=lambda p, c=cands, e=emit: _path_cost(p, c, e))
            assert list(choose_consistent(cands, errs, 10.0)) == list(best)
