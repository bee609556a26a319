"""Plan Explainer and Plan Synthesizer: the label rules and the exact round trip."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from replan.bt import BehaviorTree, ExecTrajectory, Grasp, NumericPose, SemanticLabel, Sequence, Waypoint
from replan.catalog import Catalog
from replan.examples import example
from replan.geometry import euler_of, pose_from_euler
from replan.semantic import DecoderParams, EncoderParams, decode, encode, encode_pose, snap_angle

CAT = Catalog.builtin()
TRAY = CAT.get("tray").interaction_points
SETTINGS = settings(max_examples=300, derandomize=True, deadline=None)


def T(xyz, euler_deg=(0, 0, 0)):
    return pose_from_euler(np.radians(euler_deg), xyz)


def test_nearest_ip_is_horizontal_and_vertical_uses_z_th():
    lab = encode_pose(T((-0.19, 0.14, 0.30)), TRAY)
    assert lab.ip == "top-left corner" and lab.vertical == "above"
    assert encode_pose(T((0.01, 0.0, 0.0099)), TRAY).vertical == "touching"
    assert encode_pose(T((0.01, 0.0, -0.0099)), TRAY).vertical == "touching"
    assert encode_pose(T((0.01, 0.0, 0.0101)), TRAY).vertical == "above"
    assert encode_pose(T((0.01, 0.0, -0.0101)), TRAY).vertical == "below"
    assert encode_pose(T((0, 0, 0.02)), TRAY, params=EncoderParams(z_th_m=0.03)).vertical == "touching"


def test_axis_is_the_largest_change_since_the_previous_pose():
    prev = T((0, 0, 0), (0, 0, 30))
    lab = encode_pose(T((0, 0, 0), (5, -50, 35)), TRAY, prev, "turning")
    assert (lab.axis, lab.angle_deg) == ("tilting", -45)
    small = encode_pose(T((0, 0, 0), (5, -10, 40)), TRAY, prev, "side bending")
    assert (small.axis, small.angle_deg) == ("side bending", 0)  # no change >= 22.5 deg: keep the axis
    first = encode_pose(T((0, 0, 0), (0, 0, 93)), TRAY)
    assert (first.axis, first.angle_deg) == ("turning", 90)
    assert encode_pose(T((0, 0, 0), (3, 2, 1)), TRAY).axis == "turning"


def test_snap_angle_uses_the_45_degree_grid_on_the_circle():
    assert snap_angle(-179.0, EncoderParams().angle_grid_deg) == 180
    assert snap_angle(-160.0, EncoderParams().angle_grid_deg) == 180
    assert snap_angle(-158.0, EncoderParams().angle_grid_deg) == 180
    assert snap_angle(-157.0, EncoderParams().angle_grid_deg) == -135
    assert snap_angle(67.0, EncoderParams().angle_grid_deg) == 45
    assert snap_angle(68.0, EncoderParams().angle_grid_deg) == 90
    assert snap_angle(50.0, (0, 30, 60, 90)) == 60


def test_examples_show_the_papers_labels():
    pv = [w.target.to_text() for w in example("pouring-vision").sem.trajectories()[0][1].waypoints]
    assert pv == ["left rim, above, tilting 0°", "right rim, below, tilting -45°", "right rim, above, tilting -90°"]
    cv = [w.target for w in example("cleaning-vision").sem.trajectories()[0][1].waypoints]
    assert [l.ip for l in cv] == ["right-edge mid point", "bottom-left corner", "center",
                                  "left-edge mid point", "top-edge mid point"]
    assert [l.vertical for l in cv] == ["above", "above", "below", "above", "below"]


# --------------------------------------------------------------------------- decoder

tray_points = st.tuples(st.floats(-0.25, 0.25), st.floats(-0.2, 0.2), st.floats(-0.1, 0.3))
rotations = st.tuples(st.floats(-30, 30), st.floats(-80, 80), st.floats(-179, 179))


@st.composite
def vision_plans(draw):
    n = draw(st.integers(1, 8))
    wps = tuple(
        Waypoint(NumericPose.from_matrix(T(draw(tray_points), draw(rotations))), draw(st.floats(0.1, 5.0)))
        for _ in range(n)
    )
    node = ExecTrajectory("sponge", "tray", draw(st.sampled_from(["low", "medium", "high"])), wps)
    return BehaviorTree(Sequence(children=(Grasp("sponge", "close"), node, Grasp("sponge", "open"))))


@SETTINGS
@given(vision_plans())
def test_decode_of_encode_is_exact(exe):
    assert decode(encode(exe, CAT), exe, CAT) == exe


@SETTINGS
@given(vision_plans(), st.data())
def test_changing_only_the_vertical_changes_only_z(exe, data):
    sem = encode(exe, CAT)
    path, node = sem.trajectories()[0]
    i = data.draw(st.integers(0, len(node.waypoints) - 1))
    old = node.waypoints[i].target
    new_v = data.draw(st.sampled_from([v for v in ("above", "touching", "below") if v != old.vertical]))
    wps = list(node.waypoints)
    wps[i] = Waypoint(SemanticLabel(old.ip, new_v, old.axis, old.angle_deg), wps[i].duration_s)
    out = decode(sem.replace_at(path, node.with_waypoints(tuple(wps))), exe, CAT)
    before = exe.trajectories()[0][1].waypoints[i].target.matrix
    after = out.trajectories()[0][1].waypoints[i].target.matrix
    z_ip = CAT.ip_position("tray", old.ip)[2]
    expected = z_ip + DecoderParams().offset(new_v)
    assert after[2, 3] == pytest.approx(expected)
    mask = np.ones((4, 4), bool)
    mask[2, 3] = False
    assert np.array_equal(after[mask], before[mask])


def test_cleaning_correction_changes_only_z_like_the_paper():
    ex = example("cleaning-vision")
    path, node = ex.sem.trajectories()[0]
    wps = [node.waypoints[0]] + [
        Waypoint(SemanticLabel(w.target.ip, "touching", w.target.axis, w.target.angle_deg), w.duration_s)
        for w in node.waypoints[1:]
    ]
    sem = ex.sem.replace_at(path, ExecTrajectory("sponge", "tray", "low", tuple(wps)))
    out = decode(sem, ex.exe, CAT)
    for a, b in zip(ex.exe.trajectories()[0][1].waypoints[1:], out.trajectories()[0][1].waypoints[1:], strict=True):
        d = np.argwhere(a.target.matrix != b.target.matrix)
        assert [tuple(x) for x in d] == [(2, 3)]
        assert b.target.matrix[2, 3] == 0.0


def test_new_and_rotated_poses_are_computed_from_the_label():
    ex = example("pouring-vision")
    path, node = ex.sem.trajectories()[0]
    wps = list(node.waypoints)
    tp3 = wps[2].target
    wps[2] = Waypoint(SemanticLabel(tp3.ip, tp3.vertical, "tilting", -60), 2.0)
    wps.append(Waypoint(SemanticLabel("center", "above", "tilting", 0), 2.0))
    out = decode(ex.sem.replace_at(path, node.with_waypoints(tuple(wps))), ex.exe, CAT)
    got = out.trajectories()[0][1].waypoints
    vision = ex.exe.trajectories()[0][1].waypoints
    assert np.degrees(euler_of(got[2].target.matrix))[1] == pytest.approx(-60.0)
    np.testing.assert_array_equal(got[2].target.matrix[:3, 3], vision[2].target.matrix[:3, 3])
    new = got[3].target.matrix
    # an upright jug held at its spout reaches its height (18 cm, the catalog) below it: the computed
    # "above" pose keeps its bottom DecoderParams.clearance_m over the rim (replan.semantic.clearance;
    # the source pose's 0.5° of rotation noise tilts it a little: 2 mm)
    jug_height = CAT.get("jug").body.size_m[2]
    np.testing.assert_allclose(new[:3, 3], CAT.ip_position("glass", "center") + [0, 0, jug_height + 0.03], atol=2e-3)
    assert np.degrees(euler_of(new))[1] == pytest.approx(0.0, abs=1e-9)


def test_repeating_a_vision_label_reuses_its_numbers():
    ex = example("pouring-vision")
    path, node = ex.sem.trajectories()[0]
    wps = (*node.waypoints, node.waypoints[0])  # tilt back to the approach pose
    out = decode(ex.sem.replace_at(path, node.with_waypoints(wps)), ex.exe, CAT)
    got = out.trajectories()[0][1].waypoints
    assert got[3].target == got[0].target


def test_any_integer_angle_and_a_plan_without_vision():
    sem = example("cleaning-vision").sem
    path, node = sem.trajectories()[0]
    wps = [Waypoint(SemanticLabel("center", "touching", "turning", -60), 1.0)]
    out = decode(sem.replace_at(path, node.with_waypoints(tuple(wps))), None, CAT)
    m = out.trajectories()[0][1].waypoints[0].target.matrix
    assert np.degrees(euler_of(m))[2] == pytest.approx(-60.0)
    np.testing.assert_allclose(m[:3, 3], [0.0, 0.0, 0.0], atol=1e-12)
