"""Rigid-body geometry: 4x4 homogeneous poses and the Euler convention of the labels.

Naming: ``T_a_b`` is the pose of frame b expressed in frame a, so ``T_a_c = T_a_b @ T_b_c``.
Euler angles are ``Rotation.as_euler("xyz")`` (extrinsic x, y, z), in radians unless a name
says ``_deg``. Axis x is "side bending", y "tilting", z "turning" (DESIGN.md section 2).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from scipy.spatial.transform import Rotation

__all__ = [
    "AXIS_NAMES", "EULER_SEQ", "Array", "compose", "euler_of", "invert", "is_rigid", "make_pose",
    "pose_from_euler", "rotation_angle_deg", "wrap_deg", "wrap_rad",
]

Array = NDArray[np.float64]

EULER_SEQ = "xyz"
AXIS_NAMES: tuple[str, str, str] = ("side bending", "tilting", "turning")


def make_pose(R: Array | None = None, t: Sequence[float] | Array | None = None) -> Array:
    """A 4x4 pose from a 3x3 rotation ``R`` and a translation ``t`` [m]."""
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = np.asarray(R, dtype=float)
    if t is not None:
        T[:3, 3] = np.asarray(t, dtype=float)
    return T


def pose_from_euler(euler_rad: Sequence[float] | Array, t: Sequence[float] | Array) -> Array:
    """A 4x4 pose from extrinsic xyz Euler angles [rad] and a translation [m]."""
    R = Rotation.from_euler(EULER_SEQ, np.asarray(euler_rad, dtype=float)).as_matrix()
    return make_pose(R, t)


def euler_of(T: Array) -> Array:
    """Extrinsic xyz Euler angles [rad] of the rotation part of a pose."""
    return np.asarray(Rotation.from_matrix(np.asarray(T)[:3, :3]).as_euler(EULER_SEQ), dtype=float)


def invert(T: Array) -> Array:
    """The inverse of a rigid pose, computed exactly as (R^T, -R^T t)."""
    T = np.asarray(T, dtype=float)
    R = T[:3, :3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ T[:3, 3]
    return out


def compose(*poses: Array) -> Array:
    """The product of poses, left to right: ``compose(T_a_b, T_b_c) = T_a_c``."""
    out = np.eye(4)
    for T in poses:
        out = out @ np.asarray(T, dtype=float)
    return out


def wrap_deg(angle_deg: float) -> float:
    """An angle in degrees wrapped to (-180, 180]."""
    a = math.fmod(float(angle_deg), 360.0)
    if a <= -180.0:
        a += 360.0
    elif a > 180.0:
        a -= 360.0
    return a


def wrap_rad(angle_rad: float) -> float:
    """An angle in radians wrapped to (-pi, pi]."""
    return math.radians(wrap_deg(math.degrees(angle_rad)))


def is_rigid(T: Array, atol: float = 1e-6) -> bool:
    """Whether ``T`` is a proper rigid transform (orthonormal rotation, det +1, last row 0 0 0 1)."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        return False
    R = T[:3, :3]
    return bool(
        np.allclose(R @ R.T, np.eye(3), atol=atol)
        and abs(np.linalg.det(R) - 1.0) < atol
        and np.allclose(T[3], [0.0, 0.0, 0.0, 1.0], atol=atol)
    )


def rotation_angle_deg(T_a: Array, T_b: Array) -> float:
    """The angle [deg] of the relative rotation between two poses."""
    R = np.asarray(T_a)[:3, :3].T @ np.asarray(T_b)[:3, :3]
    return float(np.degrees(Rotation.from_matrix(R).magnitude()))
