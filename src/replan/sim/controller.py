"""Cartesian impedance control of the held object's reference point (the tool centre point).

A pure function of the measured state, the desired pose and the gains::

    F   = K_t (p_d - p) - D_t v            + m g e_z
    tau = K_r log(R_d R^T) - D_r omega      + (p_com - p) x (m g e_z)

with D = 2 sqrt(K M) (critical damping for the apparent mass M), the rotation error as a
world-frame rotation vector, and gravity compensation of the whole held mass (gripper and
object). The wrench acts at the TCP; :func:`wrench_at_com` moves it to the centre of mass where
the twin applies it. Quaternions are MuJoCo's (w, x, y, z).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from replan.bt import STIFFNESS_N_PER_M
from replan.geometry import Array

from .errors import SimError

ROT_STIFFNESS_NM_PER_RAD = 20.0
"""Rotational stiffness [N m/rad] used at every translational level (documented in docs/twin.md)."""
G_M_PER_S2 = 9.81


@dataclass(frozen=True)
class CartesianState:
    """The measured TCP state in the world: position [m], quaternion (w, x, y, z), linear [m/s]
    and angular [rad/s] velocity, and the centre of mass [m] of the held body."""

    p: Array
    q: Array
    v: Array
    w: Array
    com: Array


@dataclass(frozen=True)
class ImpedanceGains:
    """Stiffness and damping of the impedance, and the held mass for gravity compensation."""

    stiffness_n_per_m: float
    damping_n_s_per_m: float
    rot_stiffness_nm_per_rad: float
    rot_damping_nm_s_per_rad: float
    mass_kg: float

    @classmethod
    def critically_damped(cls, stiffness_n_per_m: float, mass_kg: float, inertia_kg_m2: float,
                          rot_stiffness_nm_per_rad: float = ROT_STIFFNESS_NM_PER_RAD) -> ImpedanceGains:
        """Gains with damping 2 sqrt(K M) for the apparent mass and inertia at the TCP."""
        if stiffness_n_per_m <= 0 or rot_stiffness_nm_per_rad <= 0 or mass_kg <= 0 or inertia_kg_m2 <= 0:
            raise SimError("impedance stiffness, mass and inertia must be positive")
        return cls(
            stiffness_n_per_m, 2.0 * math.sqrt(stiffness_n_per_m * mass_kg),
            rot_stiffness_nm_per_rad, 2.0 * math.sqrt(rot_stiffness_nm_per_rad * inertia_kg_m2), mass_kg,
        )

    @classmethod
    def from_level(cls, level: str, mass_kg: float, inertia_kg_m2: float) -> ImpedanceGains:
        """Gains for a plan's stiffness level (low, medium, high)."""
        try:
            k = STIFFNESS_N_PER_M[level]
        except KeyError:
            raise SimError(
                f"unknown stiffness level '{level}'; known: {', '.join(STIFFNESS_N_PER_M)}"
            ) from None
        return cls.critically_damped(k, mass_kg, inertia_kg_m2)


def quat_mul(a: Array, b: Array) -> Array:
    """The Hamilton product a b of (w, x, y, z) quaternions."""
    aw, ax, ay, az = a.tolist()
    bw, bx, by, bz = b.tolist()
    return np.array([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ])


def quat_conj(q: Array) -> Array:
    return np.array([q[0], -q[1], -q[2], -q[3]])


def rotation_error(q_desired: Array, q: Array) -> Array:
    """The world-frame rotation vector [rad] that turns ``q`` into ``q_desired`` (shortest way)."""
    aw, ax, ay, az = q_desired.tolist()
    bw, bx, by, bz = q.tolist()  # e = q_desired * conj(q)
    ew = aw * bw + ax * bx + ay * by + az * bz
    ex = -aw * bx + ax * bw - ay * bz + az * by
    ey = -aw * by + ax * bz + ay * bw - az * bx
    ez = -aw * bz - ax * by + ay * bx + az * bw
    if ew < 0.0:
        ew, ex, ey, ez = -ew, -ex, -ey, -ez
    s = math.sqrt(ex * ex + ey * ey + ez * ez)
    scale = 2.0 if s < 1e-12 else 2.0 * math.atan2(s, ew) / s
    return np.array([scale * ex, scale * ey, scale * ez])


def impedance_wrench(state: CartesianState, p_desired: Array, q_desired: Array,
                     gains: ImpedanceGains) -> tuple[Array, Array]:
    """Force [N] and torque [N m] at the TCP (world frame), gravity compensation included."""
    weight = np.array([0.0, 0.0, gains.mass_kg * G_M_PER_S2])
    force = gains.stiffness_n_per_m * (p_desired - state.p) - gains.damping_n_s_per_m * state.v + weight
    torque = (
        gains.rot_stiffness_nm_per_rad * rotation_error(q_desired, state.q)
        - gains.rot_damping_nm_s_per_rad * state.w
        + _cross(state.com - state.p, weight)
    )
    return force, torque


def wrench_at_com(force: Array, torque_at_tcp: Array, tcp: Array, com: Array) -> Array:
    """The same wrench as a 6-vector (force, torque) about the centre of mass."""
    return np.concatenate([force, torque_at_tcp + _cross(tcp - com, force)])


def _cross(a: Array, b: Array) -> Array:
    ax, ay, az = a.tolist()
    bx, by, bz = b.tolist()
    return np.array([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx])


__all__ = [
    "ROT_STIFFNESS_NM_PER_RAD", "CartesianState", "ImpedanceGains", "impedance_wrench", "quat_conj",
    "quat_mul", "rotation_error", "wrench_at_com",
]
