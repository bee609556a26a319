"""Measurements derived from an :class:`ExecutionTrace`: contact, force, wiping, pouring, collisions.

Rules (docs/twin.md):

- o_m is *in contact* with o_bkg when their distance is at most ``contact_tol_m``.
- A trajectory is *meant to touch* o_bkg at its TPs whose height above o_bkg's surface is at most
  ``contact_height_m`` (touching or below). Its *contact window* runs from reaching the first such
  TP to reaching the last one (to the end of the hold when that is the last TP). With
  ``require_contact`` every TP after the approach (TP2 on) is meant to touch.
- A pouring o_m (a jug) must touch nothing; another o_m must touch nothing but the o_bkg of a
  trajectory that is meant to touch it. Contacts with the table while grasping and releasing are
  part of picking up and putting down.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replan.catalog.surface import SurfaceGrid
from replan.geometry import invert

from .motion import matrix_from_quat
from .trace import BoolArray, ExecutionTrace, PlanStep

GRID_M = 0.005
GRAZE_S = 0.05
"""A touch shorter than this..."""
GRAZE_FORCE_N = 20.0
"""...whose force stays below this is a graze, not a collision: the edge of a jug's base clipping
the glass's outer rim edge as the jug straightens up from a tilt over the rim (measured: 12.8-15.6
N in one or two 10 ms samples, a few tenths of a millimetre deep). Every real hit measured (a
pose below or touching the rim, an upright jug set on the glass) pushes harder or lasts longer:
25-264 N, 10 ms to 2.4 s (docs/interpreter.md, "Session 7"). 20 N is what the arm's default
stiffness (1500 N/m) presses with for a commanded pose 13 mm inside an object."""


@dataclass(frozen=True)
class ContactRule:
    contact_tol_m: float = 0.001
    contact_height_m: float = 0.01
    require_contact: bool | None = None


@dataclass(frozen=True)
class Collision:
    """o_m touched ``object`` from ``t_start_s`` to ``t_end_s`` (on the way to ``tp_index``)."""

    object: str
    t_start_s: float
    t_end_s: float
    peak_force_n: float
    tp_index: int | None


@dataclass(frozen=True)
class ContactWindow:
    """When a trajectory is meant to touch ``reference``: between TP ``tp_first`` and ``tp_last``."""

    node_index: int
    reference: str
    tp_first: int
    tp_last: int
    t_start_s: float
    t_end_s: float


def sample_dt(trace: ExecutionTrace) -> float:
    return float(np.median(np.diff(trace.t_s))) if len(trace.t_s) > 1 else 0.0


def runs(mask: BoolArray) -> list[tuple[int, int]]:
    """Index ranges [start, stop) where ``mask`` is true."""
    m = np.concatenate([[False], np.asarray(mask, bool), [False]])
    d = np.diff(m.astype(int))
    return list(zip(np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist(), strict=True))


def in_step(trace: ExecutionTrace, step: PlanStep) -> BoolArray:
    return np.asarray((trace.t_s >= step.t_start_s) & (trace.t_s <= step.t_end_s))


def trajectory_steps(trace: ExecutionTrace) -> list[PlanStep]:
    return [s for s in trace.steps if s.tag == "ExecTrajectory" and s.reference in trace.objects]


def contact_windows(trace: ExecutionTrace, rule: ContactRule) -> list[ContactWindow]:
    """The contact windows of the trace's trajectories (none for a pouring o_m)."""
    out = []
    for step in trajectory_steps(trace):
        if trace.object_pours(step.object):
            continue
        targets = step.targets
        if rule.require_contact:
            touching = [t for t in targets if t.tp_index >= 2] or list(targets[-1:])
        elif rule.require_contact is None:
            touching = [t for t in targets if t.height_m <= rule.contact_height_m]
        else:
            touching = []
        if not touching:
            continue
        first, last = touching[0], touching[-1]
        end = step.t_end_s if last is targets[-1] else last.t_reach_s
        assert step.reference is not None
        out.append(ContactWindow(step.node_index, step.reference, first.tp_index, last.tp_index,
                                 first.t_reach_s, end))
    return out


def contact_mask(trace: ExecutionTrace, reference: str, rule: ContactRule) -> BoolArray:
    return np.asarray(trace.gap_m[:, trace.index_of(reference)] <= rule.contact_tol_m)


def tp_reach_times(trace: ExecutionTrace, node_index: int) -> list[tuple[int, float]]:
    for s in trace.steps:
        if s.node_index == node_index:
            return [(t.tp_index, t.t_reach_s) for t in s.targets]
    return []


def collisions(trace: ExecutionTrace, rule: ContactRule, merge_s: float = 0.1) -> list[Collision]:
    """Every unintended contact of o_m with a static object while it is held."""
    windows = contact_windows(trace, rule)
    allowed_by_step = {w.node_index: w.reference for w in windows}
    out: list[Collision] = []
    for k, name in enumerate(trace.objects):
        resting = trace.gap_m[:, k] <= 0.0
        touching = trace.grasped & resting
        for step in trace.steps:
            mask = in_step(trace, step)
            grasp_table = step.tag == "Grasp" and name == "table"
            if grasp_table or allowed_by_step.get(step.node_index) == name:
                touching = touching & ~mask
        merged: list[list[int]] = []
        for a, b in runs(touching):
            before = resting[(trace.t_s >= trace.t_s[a] - merge_s) & (trace.t_s < trace.t_s[a])]
            if before.any():  # a contact going on from before (allowed, or resting before the grasp) until it breaks
                continue
            if merged and trace.t_s[a] - trace.t_s[merged[-1][1] - 1] <= merge_s:
                merged[-1][1] = b
            else:
                merged.append([a, b])
        for a, b in merged:
            peak = float(trace.force_n[a:b, k].max())
            if trace.t_s[b - 1] - trace.t_s[a] < GRAZE_S and peak < GRAZE_FORCE_N:
                continue  # a graze (GRAZE_S, GRAZE_FORCE_N)
            tp = int(trace.tp[a])
            out.append(Collision(name, float(trace.t_s[a]), float(trace.t_s[b - 1]),
                                 float(trace.force_n[a:b, k].max()), tp if tp >= 0 else None))
    return sorted(out, key=lambda c: c.t_start_s)


def wiped(trace: ExecutionTrace, reference: str, rule: ContactRule) -> tuple[float, tuple[tuple[int, int], ...]]:
    """The fraction of ``reference``'s top face swept by o_m's footprint while in contact, and the
    cells (row, col) of its 3x3 grid (``replan.catalog.SurfaceGrid``: row 0 = the bottom edge, -y;
    col 0 = the left edge, -x) that
    the footprint's centre crossed while in contact. Zero for a non-box reference."""
    covered, cells = wiped_grid(trace, reference, rule)
    return (float(covered.mean()) if covered.size else 0.0), tuple(sorted(cells))


def wiped_grid(trace: ExecutionTrace, reference: str, rule: ContactRule,
               during: BoolArray | None = None, obj: str | None = None) -> tuple[BoolArray, set[tuple[int, int]]]:
    """What :func:`wiped` measures, as the covered points of ``reference``'s top-face grid (one
    per GRID_M square) and the set of 3x3 cells, over the samples in ``during`` (all: None), so
    that several trajectories' coverage can be joined; ``obj`` is the manipulated object that
    wipes then (None: the trace's ``om``)."""
    k = trace.index_of(reference)
    sx, sy, _ = trace.static_sizes_m[k]
    mask = contact_mask(trace, reference, rule) & trace.grasped
    if during is not None:
        mask = mask & during
    gx, gy = np.meshgrid(np.arange(-sx / 2 + GRID_M / 2, sx / 2, GRID_M),
                         np.arange(-sy / 2 + GRID_M / 2, sy / 2, GRID_M), indexing="ij")
    if not mask.any() or trace.object_pours(obj):
        return np.zeros(gx.size, bool), set()
    T_bkg_world = invert(trace.T_world(reference))
    grid = np.stack([gx.ravel(), gy.ravel()], axis=1)
    covered = np.zeros(len(grid), bool)
    x0, x1, y0, y1 = trace.footprint_of(obj)
    centre_local = np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0])
    cells: set[tuple[int, int]] = set()
    surface = SurfaceGrid(float(sx), float(sy))
    for i in np.flatnonzero(mask):
        R_bkg_m = T_bkg_world[:3, :3] @ matrix_from_quat(trace.q_act[i])
        p = T_bkg_world[:3, :3] @ trace.p_act[i] + T_bkg_world[:3, 3]
        rel = grid - p[:2]
        u = rel @ R_bkg_m[:2, 0]
        v = rel @ R_bkg_m[:2, 1]
        covered |= (u >= x0) & (u <= x1) & (v >= y0) & (v <= y1)
        c = p + R_bkg_m @ centre_local
        if surface.contains(float(c[0]), float(c[1])):
            row, col = surface.cell_of(float(c[0]), float(c[1]))
            cells.add((row, col))
    return covered, cells


__all__ = [
    "GRAZE_FORCE_N", "GRAZE_S", "Collision", "ContactRule", "ContactWindow", "collisions", "contact_mask",
    "contact_windows", "runs",
    "sample_dt", "tp_reach_times", "trajectory_steps", "wiped", "wiped_grid",
]
