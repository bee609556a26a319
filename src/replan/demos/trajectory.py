"""From a task script to the true per-frame poses of every body (the ground-truth motion)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.geometry import Array, invert, make_pose

from .motion import PoseTimeline, min_jerk, scrub, tremor
from .script import Script, TaskScript

SAME_POSE_M = 0.001
"""A unit that grasps an object again must start where the previous unit left it (within this) [m]."""


@dataclass(frozen=True, eq=False)
class UnitMotion:
    """The frames of one scripted Interaction Unit.

    ``key_frames``: the centre frame of each scripted key pause after the approach (the true MI
    key instants); ``approach_pause``: (first, last) frame of the approach pause;
    ``descent_frame``: where the descent onto the approach pose starts; ``set_down_frame``: where
    o_m arrives at its leave pose when the hand then lets go of it (else None)."""

    script: TaskScript
    grasp_frame: int
    release_frame: int | None
    approach_pause: tuple[int, int]
    key_pauses: tuple[tuple[int, int], ...]
    descent_frame: int
    set_down_frame: int | None

    @property
    def key_frames(self) -> tuple[int, ...]:
        return tuple((a + b) // 2 for a, b in self.key_pauses)


@dataclass(frozen=True, eq=False)
class DemoMotion:
    """The true motion of a demonstration, sampled at ``fps``.

    ``poses``: name -> (N, 4, 4) ``T_world_body``. ``units``: the frames of each scripted unit,
    in order. ``dz_error_m``: per manipulated object, (N,) vertical error the perception-error
    model gives its perceived position.
    """

    script: Script
    timestamps_s: Array
    poses: dict[str, Array]
    units: tuple[UnitMotion, ...]
    dz_error_m: dict[str, Array]

    @property
    def key_frames(self) -> tuple[int, ...]:
        """Every unit's key frames, in order."""
        return tuple(f for u in self.units for f in u.key_frames)

    @property
    def grasp_frame(self) -> int:
        """The first unit's grasp (a single-unit demo's own)."""
        return self.units[0].grasp_frame

    @property
    def release_frame(self) -> int | None:
        """The first unit's release (a single-unit demo's own)."""
        return self.units[0].release_frame


@dataclass(frozen=True)
class _UnitTimes:
    """The scripted times [s] of one unit, before sampling."""

    grasp: float
    release: float | None
    approach: tuple[float, float]
    pauses: tuple[tuple[float, float], ...]
    descent: float
    leave: float


def build_motion(script: Script, catalog: Catalog, fps: float, seed: int) -> DemoMotion:
    """Sample the script at ``fps``; ``seed`` drives the tremor.

    Raises:
        ReplanError: a unit other than the last keeps holding its object, or a unit grasps an
            object again away from where the previous unit left it.
    """
    rng = np.random.default_rng(seed)
    units = script.units
    ref_of = {u.o_m: make_pose(t=catalog.get(u.o_m).reference_point_m) for u in units}
    hand = PoseTimeline(units[0].T_world_hand_rest)
    hand.hold(0.5)
    objects: dict[str, PoseTimeline] = {}
    times: list[_UnitTimes] = []
    t_end = 0.0
    for i, u in enumerate(units):
        T_body_ref = ref_of[u.o_m]
        if u.o_m not in objects:
            objects[u.o_m] = PoseTimeline(u.T_world_m_start @ T_body_ref, t0_s=0.0)
        obj = objects[u.o_m]
        if np.linalg.norm(obj.last[:3, 3] - (u.T_world_m_start @ T_body_ref)[:3, 3]) > SAME_POSE_M:
            raise ReplanError(f"unit {i + 1} of '{script.task}' grasps the {u.o_m} away from where it lies")
        if i and times[-1].release is None:
            raise ReplanError(f"unit {i} of '{script.task}' keeps holding its object: only the last unit may")
        W = u.T_world_bkg
        t_grasp = hand.move(u.T_world_m_start @ u.T_m_hand, u.reach_s)
        obj.move(obj.last, t_grasp + 0.4 - obj.end_s)  # rests until lifted
        for T_via, duration_s in u.carry:
            obj.move(W @ T_via, duration_s)
        descent_start = obj.end_s
        obj.move(W @ u.approach_T_bkg_m, u.descent_s)
        approach_start = obj.end_s
        approach_end = obj.hold(u.approach_pause_s)
        pauses_s: list[tuple[float, float]] = []
        for key in u.keys:
            start = obj.move(W @ key.T_bkg_m, key.move_s)
            pauses_s.append((start, obj.hold(key.pause_s)))
        t_leave = obj.move(u.leave_T_world_body @ T_body_ref, u.leave_s)
        t_release: float | None = None
        if u.release:
            t_release = obj.hold(u.set_down_hold_s)
            hand.move(u.leave_T_world_body @ u.T_m_hand, t_release - hand.end_s)  # lets go there
            hand.move(u.T_world_hand_rest, 1.0)
            t_end = hand.hold(u.end_hold_s)
        else:
            t_end = t_leave + u.end_hold_s
        times.append(_UnitTimes(t_grasp, t_release, (approach_start, approach_end), tuple(pauses_s),
                                descent_start, t_leave))
    n = int(np.floor(t_end * fps)) + 1
    t = np.arange(n) / fps

    T_world_ref = {name: timeline.sample(t) for name, timeline in objects.items()}
    for u, ut in zip(units, times, strict=True):
        prev = u.T_world_bkg @ u.approach_T_bkg_m
        for key, (a, b) in zip(u.keys, ut.pauses, strict=True):
            if key.scrub:
                d = (u.T_world_bkg @ key.T_bkg_m)[:3, 3] - prev[:3, 3]
                d[2] = 0.0
                T_world_ref[u.o_m][:, :3, 3] += scrub(t, a, b, d)
            prev = u.T_world_bkg @ key.T_bkg_m
    T_world_m = {name: T @ invert(ref_of[name]) for name, T in T_world_ref.items()}
    T_world_hand = hand.sample(t)
    held = [(t >= ut.grasp) & (t <= (ut.release if ut.release is not None else np.inf)) for ut in times]
    for u, mask in zip(units, held, strict=True):
        T_world_hand[mask] = T_world_m[u.o_m][mask] @ u.T_m_hand
    shake = tremor(t, rng)
    T_world_hand[:, :3, 3] += shake
    for u, mask in zip(units, held, strict=True):
        T_world_m[u.o_m][mask, :3, 3] += shake[mask]

    def frame(ts: float) -> int:
        return round(ts * fps)

    err = {name: np.zeros_like(t) for name in objects}
    for u, ut in zip(units, times, strict=True):
        err[u.o_m] += _error_profile(t, ut.approach[1], list(ut.pauses), [k.dz_error_m for k in u.keys], ut.leave)
    poses: dict[str, Array] = {"hand": T_world_hand}
    for u in units:
        poses.setdefault(u.o_m, T_world_m[u.o_m])
        poses.setdefault(u.o_bkg, np.repeat(u.T_world_bkg[None], n, axis=0))
    poses["table"] = np.repeat(np.eye(4)[None], n, axis=0)
    unit_frames = tuple(
        UnitMotion(u, frame(ut.grasp), None if ut.release is None else frame(ut.release),
                   (frame(ut.approach[0]), frame(ut.approach[1])),
                   tuple((frame(a), frame(b)) for a, b in ut.pauses), frame(ut.descent),
                   None if ut.release is None else frame(ut.leave))
        for u, ut in zip(units, times, strict=True))
    return DemoMotion(script, t, poses, unit_frames, err)


def _error_profile(t: Array, t_from: float, pauses_s: list[tuple[float, float]],
                   errors_m: list[float], t_back: float) -> Array:
    """Vertical error: 0 until the approach ends, each key's error during its pause, minimum-
    jerk transitions during the moves, back to 0 by the end of the leave move."""
    out = np.zeros_like(t)
    level, t_prev = 0.0, t_from
    for (a, b), e in zip(pauses_s, errors_m, strict=True):
        s = min_jerk((t - t_prev) / max(a - t_prev, 1e-9))
        seg = (t >= t_prev) & (t <= b)
        out[seg] = (level + s * (e - level))[seg]
        level, t_prev = e, b
    s = min_jerk((t - t_prev) / max(t_back - t_prev, 1e-9))
    seg = t >= t_prev
    out[seg] = (level * (1.0 - s))[seg]
    return out
