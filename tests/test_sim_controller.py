"""The impedance control law and the reference motions, tested by properties over seeded samples."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from replan.bt import STIFFNESS_N_PER_M
from replan.sim import CartesianState, ImpedanceGains, SimError, impedance_wrench, rotation_error, wrench_at_com
from replan.sim.controller import quat_conj, quat_mul
from replan.sim.motion import Motion, Segment, min_jerk, quat_exp, quat_from_matrix

RNG = np.random.default_rng(5)


def _random_quats(n: int) -> np.ndarray:
    q = Rotation.random(n, random_state=7).as_quat()  # x y z w
    return np.concatenate([q[:, 3:], q[:, :3]], axis=1)


def _state(p, q, v=(0, 0, 0), w=(0, 0, 0), com=None) -> CartesianState:
    p = np.asarray(p, float)
    return CartesianState(p, np.asarray(q, float), np.asarray(v, float), np.asarray(w, float),
                          p if com is None else np.asarray(com, float))


def test_rotation_error_turns_q_into_the_target() -> None:
    for qa, qb in zip(_random_quats(200), _random_quats(200)[::-1], strict=True):
        e = rotation_error(qa, qb)
        assert np.linalg.norm(e) <= math.pi + 1e-9
        q = quat_mul(quat_exp(e), qb)
        assert abs(abs(q @ qa) - 1.0) < 1e-9


def test_rotation_error_matches_scipy() -> None:
    for qa, qb in zip(_random_quats(100), _random_quats(100)[::-1], strict=True):
        Ra = Rotation.from_quat([*qa[1:], qa[0]])
        Rb = Rotation.from_quat([*qb[1:], qb[0]])
        expected = (Ra * Rb.inv()).as_rotvec()
        got = rotation_error(qa, qb)
        if np.linalg.norm(expected) < math.pi - 1e-6:
            assert np.allclose(got, expected, atol=1e-9)


@pytest.mark.parametrize("level", ["low", "medium", "high"])
def test_force_is_stiffness_times_error_plus_weight(level: str) -> None:
    gains = ImpedanceGains.from_level(level, mass_kg=1.5, inertia_kg_m2=0.01)
    assert gains.stiffness_n_per_m == STIFFNESS_N_PER_M[level]
    assert gains.damping_n_s_per_m == pytest.approx(2 * math.sqrt(STIFFNESS_N_PER_M[level] * 1.5))
    for _ in range(50):
        p, dp = RNG.normal(size=3), RNG.normal(scale=0.05, size=3)
        q = _random_quats(1)[0]
        f, tau = impedance_wrench(_state(p, q), p + dp, q, gains)
        assert np.allclose(f, gains.stiffness_n_per_m * dp + [0, 0, 1.5 * 9.81])
        assert np.allclose(tau, 0.0, atol=1e-9)


def test_damping_opposes_velocity_and_torque_follows_rotation_error() -> None:
    gains = ImpedanceGains.critically_damped(1000.0, 1.0, 0.01, rot_stiffness_nm_per_rad=20.0)
    v, w = np.array([0.1, -0.2, 0.3]), np.array([0.5, 0.0, -0.5])
    f, tau = impedance_wrench(_state([0, 0, 0], [1, 0, 0, 0], v, w), np.zeros(3), np.array([1.0, 0, 0, 0]), gains)
    assert np.allclose(f - [0, 0, 9.81], -gains.damping_n_s_per_m * v)
    assert np.allclose(tau, -gains.rot_damping_nm_s_per_rad * w)
    q_d = quat_exp(np.array([0.0, 0.0, 0.2]))
    _, tau = impedance_wrench(_state([0, 0, 0], [1, 0, 0, 0]), np.zeros(3), q_d, gains)
    assert np.allclose(tau, [0, 0, 20.0 * 0.2])


def test_gravity_compensation_holds_an_offset_mass_without_torque_at_the_com() -> None:
    gains = ImpedanceGains.critically_damped(1500.0, 2.0, 0.01)
    tcp, com = np.array([0.1, 0.0, 0.2]), np.array([0.0, 0.0, 0.1])
    f, tau = impedance_wrench(_state(tcp, [1, 0, 0, 0], com=com), tcp, np.array([1.0, 0, 0, 0]), gains)
    w = wrench_at_com(f, tau, tcp, com)
    assert np.allclose(w, [0, 0, 2.0 * 9.81, 0, 0, 0])


def test_invalid_gains_are_refused() -> None:
    with pytest.raises(SimError, match="unknown stiffness level 'soft'; known: low, medium, high"):
        ImpedanceGains.from_level("soft", 1.0, 0.01)
    with pytest.raises(SimError):
        ImpedanceGains.critically_damped(-1.0, 1.0, 0.01)


def test_min_jerk_profile() -> None:
    assert min_jerk(-1.0) == 0.0 and min_jerk(0.0) == 0.0 and min_jerk(1.0) == 1.0 and min_jerk(2.0) == 1.0
    assert min_jerk(0.5) == pytest.approx(0.5)
    taus = np.linspace(0, 1, 101)
    values = [min_jerk(t) for t in taus]
    assert all(b >= a for a, b in itertools.pairwise(values))
    h = 1e-6  # zero velocity at both ends
    assert (min_jerk(h) - min_jerk(0.0)) / h < 1e-6
    assert (min_jerk(1.0) - min_jerk(1.0 - h)) / h < 1e-6


def test_segment_interpolates_position_and_slerps_rotation() -> None:
    for q0, q1 in zip(_random_quats(30), _random_quats(30)[::-1], strict=True):
        if q0 @ q1 < 0:
            q1 = -q1
        seg = Segment(1.0, 2.0, np.zeros(3), q0, np.ones(3), q1, 1, 0)
        p, q = seg.pose_at(1.0)
        assert np.allclose(p, 0) and abs(q @ q0) == pytest.approx(1.0)
        p, q = seg.pose_at(3.0)
        assert np.allclose(p, 1) and abs(q @ q1) == pytest.approx(1.0)
        p, q = seg.pose_at(2.0)  # half way in time is half way in the minimum-jerk profile
        assert np.allclose(p, 0.5)
        total = np.linalg.norm(rotation_error(q1, q0))
        assert np.linalg.norm(rotation_error(q, q0)) == pytest.approx(total / 2, abs=1e-9)


def test_motion_goes_through_every_target_in_order() -> None:
    targets = [(np.array([i, 0.0, 0.0]), np.array([1.0, 0, 0, 0]), 1.0 + i) for i in range(1, 4)]
    m = Motion.through(0.0, np.zeros(3), np.array([1.0, 0, 0, 0]), targets, [1, 2, 3], 7, hold_s=0.5)
    assert m.t_end_s == pytest.approx(2 + 3 + 4 + 0.5)
    assert np.allclose(m.pose_at(2.0)[0], [1, 0, 0])
    assert np.allclose(m.pose_at(5.0)[0], [2, 0, 0])
    assert np.allclose(m.pose_at(100.0)[0], [3, 0, 0])
    assert [s.tp_index for s in m.segments] == [1, 2, 3, 3]
    assert m.segment_at(3.0).tp_index == 2 and m.segment_at(0.5).tp_index == 1  # going back in time works


def test_quat_helpers_agree() -> None:
    for q in _random_quats(20):
        R = Rotation.from_quat([*q[1:], q[0]]).as_matrix()
        assert abs(quat_from_matrix(R) @ q) == pytest.approx(1.0)
        assert np.allclose(quat_mul(q, quat_conj(q)), [1, 0, 0, 0])
