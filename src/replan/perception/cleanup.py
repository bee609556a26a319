"""From raw per-frame marker poses to clean tracks: the IPPE choice over time, spike
rejection and gap filling."""

from __future__ import annotations

from dataclasses import dataclass
from itertools import pairwise

import numpy as np
from scipy.ndimage import median_filter
from scipy.spatial.transform import Rotation, Slerp

from replan.geometry import Array


def rotation_angles_deg(Ra: Array, Rb: Array) -> Array:
    """(N,) angles [deg] between two stacks of rotation matrices (N, 3, 3)."""
    tr = np.einsum("nij,nij->n", Ra, Rb)
    return np.asarray(np.degrees(np.arccos(np.clip((tr - 1.0) / 2.0, -1.0, 1.0))), dtype=float)


def choose_consistent(candidates: Array, errors_px: Array, deg_per_px: float = 10.0) -> Array:
    """Pick one of two pose candidates per detection (M, 2, 4, 4) so that the rotation
    changes least over time, trading one pixel of reprojection error for ``deg_per_px``
    degrees of jump (a two-state Viterbi path). Returns (M,) indices 0 or 1."""
    m = len(candidates)
    if m == 0:
        return np.zeros(0, dtype=int)
    R = candidates[:, :, :3, :3]
    emit = deg_per_px * (errors_px - errors_px.min(axis=1, keepdims=True))
    trans = np.zeros((max(m - 1, 0), 2, 2))
    for a in range(2):
        for b in range(2):
            trans[:, a, b] = rotation_angles_deg(R[:-1, a], R[1:, b])
    # two states: the recursion in Python floats (the same float64 sums as arrays, ties to the
    # first state as np.argmin; a tenth of the time of numpy calls per step)
    e = emit.tolist()
    t = trans.tolist()
    c0, c1 = e[0]
    back: list[tuple[int, int]] = [(0, 0)] * m
    for j in range(1, m):
        (t00, t01), (t10, t11) = t[j - 1]
        a0, b0 = c0 + t00, c1 + t10  # into state 0 from state 0, from state 1
        a1, b1 = c0 + t01, c1 + t11
        p0, p1 = _first_min(a0, b0), _first_min(a1, b1)
        e0, e1 = e[j]
        c0 = (b0 if p0 else a0) + e0
        c1 = (b1 if p1 else a1) + e1
        back[j] = (p0, p1)
    path = np.zeros(m, dtype=int)
    state = _first_min(c0, c1)
    path[-1] = state
    for j in range(m - 1, 0, -1):
        state = back[j][state]
        path[j - 1] = state
    return path


def _first_min(a: float, b: float) -> int:
    """np.argmin of (a, b): the first of equal ones, the first NaN if any."""
    if a != a:  # NaN
        return 0
    if b != b:
        return 1
    return 0 if a <= b else 1


def reject_outliers(poses: Array, valid: np.ndarray, window: int = 9, max_dev_m: float = 0.02,
                    max_dev_deg: float = 15.0) -> np.ndarray:
    """``valid`` without outliers: poses farther than ``max_dev_m`` / ``max_dev_deg`` from the
    running median of the ``window`` neighbouring observations (a Hampel filter; a partly
    occluded marker gives a few such frames)."""
    idx = np.flatnonzero(valid)
    out = valid.copy()
    if len(idx) < 3:
        return out
    P = poses[idx, :3, 3]
    med = median_filter(P, size=(window, 1), mode="nearest")
    q = Rotation.from_matrix(poses[idx, :3, :3]).as_quat()
    flip = np.cumprod(np.where(np.sum(q[1:] * q[:-1], axis=1) < 0, -1.0, 1.0))
    q[1:] *= flip[:, None]
    q_med = median_filter(q, size=(window, 1), mode="nearest")
    norm = np.linalg.norm(q_med, axis=1, keepdims=True)
    ok_q = norm[:, 0] > 1e-6
    dot = np.abs(np.sum(q[ok_q] * (q_med[ok_q] / norm[ok_q]), axis=1))
    dev_deg = np.zeros(len(idx))
    dev_deg[ok_q] = np.degrees(2 * np.arccos(np.clip(dot, -1.0, 1.0)))
    bad = (np.linalg.norm(P - med, axis=1) > max_dev_m) | (dev_deg > max_dev_deg)
    out[idx[bad]] = False
    return out


@dataclass(frozen=True)
class Gap:
    """Frames ``first..last`` (inclusive) where a body was not observed."""

    body: str
    first: int
    last: int
    duration_s: float
    filled: bool
    reason: str

    def to_dict(self) -> dict[str, object]:
        return {"body": self.body, "first_frame": self.first, "last_frame": self.last,
                "duration_s": round(self.duration_s, 3), "filled": self.filled, "reason": self.reason}


def fill_gaps(body: str, poses: Array, observed: np.ndarray, fps: float, max_gap_s: float,
              static_m: float = 0.01, static_deg: float = 3.0) -> tuple[Array, np.ndarray, list[Gap]]:
    """Interpolate gaps up to ``max_gap_s``, and gaps of any length across which the body did
    not move (a static object hidden by the hand); longer gaps stay invalid (NaN) and flagged.
    Before the first and after the last observation, only gaps up to ``max_gap_s`` are filled
    (held constant)."""
    out = poses.copy()
    valid = observed.copy()
    gaps: list[Gap] = []
    n = len(observed)
    idx = np.flatnonzero(observed)
    if len(idx) == 0:
        return out, valid, [Gap(body, 0, n - 1, n / fps, False, "never seen")]
    first, last = int(idx[0]), int(idx[-1])
    if first > 0:
        if first / fps <= max_gap_s:  # short: held at the first observation
            out[:first], valid[:first] = poses[first], True
        else:
            gaps.append(Gap(body, 0, first - 1, first / fps, False, "not yet seen"))
    if last < n - 1:
        if (n - 1 - last) / fps <= max_gap_s:
            out[last + 1:], valid[last + 1:] = poses[last], True
        else:
            gaps.append(Gap(body, last + 1, n - 1, (n - 1 - last) / fps, False, "no longer seen"))
    for a, b in pairwise(idx):
        if b - a <= 1:
            continue
        Ta, Tb = poses[a], poses[b]
        duration = (b - a - 1) / fps
        # did it move? compare the median of a few observations on either side
        before, after = idx[max(0, np.searchsorted(idx, a) - 4):np.searchsorted(idx, a) + 1], \
            idx[np.searchsorted(idx, b):np.searchsorted(idx, b) + 5]
        pa, pb = np.median(poses[before, :3, 3], axis=0), np.median(poses[after, :3, 3], axis=0)
        moved_m = float(np.linalg.norm(pb - pa))
        moved_deg = float(rotation_angles_deg(Ta[None, :3, :3], Tb[None, :3, :3])[0])
        static = moved_m < static_m and moved_deg < static_deg
        fill = duration <= max_gap_s or static
        if fill:
            s = (np.arange(a + 1, b) - a) / (b - a)
            out[a + 1:b] = np.eye(4)
            out[a + 1:b, :3, 3] = Ta[:3, 3] + s[:, None] * (Tb[:3, 3] - Ta[:3, 3])
            slerp = Slerp([0.0, 1.0], Rotation.from_matrix(np.stack([Ta[:3, :3], Tb[:3, :3]])))
            out[a + 1:b, :3, :3] = slerp(s).as_matrix()
            valid[a + 1:b] = True
        if duration > max_gap_s:
            reason = (f"filled: did not move ({moved_m * 100:.1f} cm, {moved_deg:.1f} deg)"
                      if fill else f"moved {moved_m * 100:.1f} cm while unseen")
            gaps.append(Gap(body, int(a) + 1, int(b) - 1, duration, bool(fill), reason))
    gaps.sort(key=lambda g: g.first)
    out[~valid] = np.nan
    return out, valid, gaps
