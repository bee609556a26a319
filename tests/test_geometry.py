"""Property tests of the pose maths (seeded, a few hundred cases each)."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from replan.geometry import compose, euler_of, invert, is_rigid, pose_from_euler, wrap_deg

angles = st.floats(min_value=-math.pi, max_value=math.pi, allow_nan=False)
coords = st.floats(min_value=-2.0, max_value=2.0, allow_nan=False)
euler3 = st.tuples(angles, st.floats(min_value=-1.5, max_value=1.5), angles)
xyz = st.tuples(coords, coords, coords)
SETTINGS = settings(max_examples=300, derandomize=True, deadline=None)


@SETTINGS
@given(euler3, xyz)
def test_euler_round_trip_away_from_gimbal_lock(e, t):
    T = pose_from_euler(e, t)
    assert is_rigid(T)
    back = pose_from_euler(euler_of(T), t)
    np.testing.assert_allclose(back, T, atol=1e-9)


@SETTINGS
@given(euler3, xyz)
def test_inverse_composes_to_identity(e, t):
    T = pose_from_euler(e, t)
    np.testing.assert_allclose(compose(T, invert(T)), np.eye(4), atol=1e-12)
    np.testing.assert_allclose(compose(invert(T), T), np.eye(4), atol=1e-12)


@SETTINGS
@given(euler3, xyz, euler3, xyz, euler3, xyz)
def test_composition_is_associative_and_inverts_in_reverse(e1, t1, e2, t2, e3, t3):
    A, B, C = (pose_from_euler(e, t) for e, t in ((e1, t1), (e2, t2), (e3, t3)))
    np.testing.assert_allclose(compose(compose(A, B), C), compose(A, compose(B, C)), atol=1e-9)
    np.testing.assert_allclose(invert(compose(A, B)), compose(invert(B), invert(A)), atol=1e-9)


@SETTINGS
@given(euler3)
def test_euler_convention_is_extrinsic_xyz(e):
    R = pose_from_euler(e, (0, 0, 0))[:3, :3]
    Rx, Ry, Rz = (Rotation.from_rotvec(np.eye(3)[i] * e[i]).as_matrix() for i in range(3))
    np.testing.assert_allclose(R, Rz @ Ry @ Rx, atol=1e-12)


@SETTINGS
@given(st.floats(min_value=-1e4, max_value=1e4, allow_nan=False))
def test_wrap_deg_range_and_equivalence(a):
    w = wrap_deg(a)
    assert -180.0 < w <= 180.0
    assert math.isclose(math.cos(math.radians(w)), math.cos(math.radians(a)), abs_tol=1e-9)
    assert math.isclose(math.sin(math.radians(w)), math.sin(math.radians(a)), abs_tol=1e-9)


def test_wrap_deg_boundaries():
    assert wrap_deg(180.0) == 180.0
    assert wrap_deg(-180.0) == 180.0
    assert wrap_deg(540.0) == 180.0
    assert wrap_deg(-90.0) == -90.0
    assert wrap_deg(360.0) == 0.0


def test_is_rigid_rejects_scaled_and_reflected():
    T = np.eye(4)
    T[0, 0] = 2.0
    assert not is_rigid(T)
    T = np.eye(4)
    T[2, 2] = -1.0
    assert not is_rigid(T)
    assert not is_rigid(np.full((4, 4), np.nan))
