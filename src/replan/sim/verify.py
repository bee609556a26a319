"""Verification before execution: simulate an exeBT in the twin and judge what it measured."""

from __future__ import annotations

import numpy as np

from replan.bt import BehaviorTree
from replan.catalog import Catalog

from .errors import SimError
from .executor import execute
from .metrics import (
    ContactRule,
    ContactWindow,
    collisions,
    contact_mask,
    contact_windows,
    in_step,
    runs,
    sample_dt,
    tp_reach_times,
    wiped_grid,
)
from .report import Limits, Metrics, Reason, Report
from .scene import Layout, build_scene
from .trace import ExecutionTrace
from .twin import SimParams, TwinRobot


def simulate(plan: BehaviorTree, catalog: Catalog, params: SimParams = SimParams(),
             layout: Layout = Layout()) -> ExecutionTrace:
    """Run ``plan`` (an exeBT) in the twin and return what it measured."""
    if not plan.is_numeric:
        raise SimError("the plan has semantic target poses; decode it to an exeBT before simulating")
    scene = build_scene(plan, catalog, layout, params.timestep_s)
    robot = TwinRobot(scene, params)
    steps, completed, failure = execute(plan, robot, catalog, params)
    return robot.trace(steps, completed, failure)


def verify(plan: BehaviorTree, catalog: Catalog, limits: Limits = Limits(), params: SimParams = SimParams(),
           layout: Layout = Layout()) -> Report:
    """Simulate ``plan`` and judge it against ``limits``."""
    return evaluate(simulate(plan, catalog, params, layout), limits)


def _tp_text(tp: int | None) -> str:
    return "the lift to TP0" if tp == 0 else f"TP{tp}" if tp is not None else "the plan"


def _between(reach: list[tuple[int, float]], t0: float, t1: float) -> tuple[int, int]:
    before = [tp for tp, t in reach if t <= t0 + 1e-9]
    after = [tp for tp, t in reach if t >= t1 - 1e-9]
    return (before[-1] if before else reach[0][0]), (after[0] if after else reach[-1][0])


def _wiped(trace: ExecutionTrace, windows: list[ContactWindow],
           rule: ContactRule) -> tuple[float, tuple[tuple[int, int], ...]]:
    """The area wiped by ALL contact trajectories: per surface, the union of what each trajectory
    covered while it ran; over several surfaces, the covered share of their total area and the
    union of their 3x3 cells."""
    covered: dict[str, np.ndarray] = {}
    cells: set[tuple[int, int]] = set()
    steps = {s.node_index: s for s in trace.steps}
    for w in windows:
        step = steps[w.node_index]
        grid, crossed = wiped_grid(trace, w.reference, rule, in_step(trace, step), step.object)
        covered[w.reference] = covered[w.reference] | grid if w.reference in covered else grid
        cells |= crossed
    area = sum(g.size for g in covered.values())
    fraction = sum(int(g.sum()) for g in covered.values()) / area if area else 0.0
    return float(fraction), tuple(sorted(cells))


def _held_at(trace: ExecutionTrace, t_s: float) -> str:
    """The manipulated object of the plan step running at ``t_s`` (a plan with several units
    moves several), else the trace's ``om``."""
    for step in trace.steps:
        if step.object and step.t_start_s - 1e-9 <= t_s <= step.t_end_s + 1e-9 and step.tag in _MOVING:
            return step.object
    return trace.om or "the object"


_MOVING = ("Grasp", "ExecTrajectory", "Place")


def evaluate(trace: ExecutionTrace, limits: Limits = Limits()) -> Report:
    """PASS or FAIL with reasons, and the metrics, from a trace."""
    rule = ContactRule(limits.contact_tol_m, limits.contact_height_m, limits.require_contact)
    reasons: list[Reason] = []
    dt = sample_dt(trace)
    if not trace.completed:
        reasons.append(Reason("execution", f"the plan did not run to the end: {trace.failure}", trace.duration_s))

    lo, hi = np.asarray(limits.workspace_min_m), np.asarray(limits.workspace_max_m)
    for step in trace.steps:
        for t in step.targets:
            p = t.world()[:3, 3]
            for axis, name in enumerate("xyz"):
                if not lo[axis] <= p[axis] <= hi[axis]:
                    bound = lo[axis] if p[axis] < lo[axis] else hi[axis]
                    reasons.append(Reason("workspace", f"TP{t.tp_index} is outside the workspace "
                                          f"({name} = {p[axis]:.2f} m, limit {bound:.2f} m)", None, t.tp_index))
                    break

    hits = collisions(trace, rule)
    for obj in dict.fromkeys(c.object for c in hits):
        mine = [c for c in hits if c.object == obj]
        first = mine[0]
        total_s = sum(c.t_end_s - c.t_start_s for c in mine)
        more = f"; {len(mine)} contacts, {total_s:.1f} s in all" if len(mine) > 1 else ""
        reasons.append(Reason("collision", f"the {_held_at(trace, first.t_start_s)} hits the {obj} at t = "
                              f"{first.t_start_s:.1f} s (on the way to "
                              f"{_tp_text(first.tp_index)}), up to {max(c.peak_force_n for c in mine):.0f} N{more}",
                              first.t_start_s, first.tp_index))

    # contact with the o_bkg of each trajectory
    losses: list[tuple[float, float]] = []
    in_contact_s, peak, peak_t = 0.0, 0.0, None
    pressed, pressed_t = 0.0, None  # the peak of the objects that may press (not a jug: its contacts are collisions)
    windows = contact_windows(trace, rule)
    for step in trace.steps:
        if step.tag != "ExecTrajectory" or step.reference not in trace.objects:
            continue
        k = trace.index_of(step.reference)
        mask = (trace.t_s >= step.t_start_s) & (trace.t_s <= step.t_end_s) & trace.grasped
        touch = contact_mask(trace, step.reference, rule) & mask
        in_contact_s += float(touch.sum()) * dt
        if mask.any():
            i = int(np.argmax(np.where(mask, trace.force_n[:, k], -np.inf)))
            if trace.force_n[i, k] > peak:
                peak, peak_t = float(trace.force_n[i, k]), float(trace.t_s[i])
            if trace.force_n[i, k] > pressed and not trace.object_pours(step.object):
                pressed, pressed_t = float(trace.force_n[i, k]), float(trace.t_s[i])
    for w in windows:
        inside = (trace.t_s >= w.t_start_s) & (trace.t_s <= w.t_end_s)
        off = inside & ~contact_mask(trace, w.reference, rule)
        reach = tp_reach_times(trace, w.node_index)
        om = _held_at(trace, w.t_start_s)
        if not (inside & ~off).any():
            reasons.append(Reason("no_contact", f"the {om} never touches the {w.reference} between "
                                  f"TP{w.tp_first} and TP{w.tp_last}", w.t_start_s, w.tp_first))
            losses.append((w.t_start_s, w.t_end_s))
            continue
        for a, b in runs(off):
            t0, t1 = float(trace.t_s[a]), float(trace.t_s[b - 1]) + dt
            losses.append((t0, t1))
            if t1 - t0 >= limits.contact_loss_tolerance_s:
                tp_a, tp_b = _between(reach, t0, t1)
                reasons.append(Reason("contact_loss", f"the {om} loses contact with the {w.reference} for "
                                      f"{t1 - t0:.1f} s between TP{tp_a} and TP{tp_b} (t = {t0:.1f}-{t1:.1f} s)",
                                      t0, tp_a))
    if pressed > limits.force_limit_n:  # a jug's contacts are collisions
        tp = int(trace.tp[int(np.searchsorted(trace.t_s, pressed_t))]) if pressed_t is not None else None
        reasons.append(Reason("force", f"peak force {pressed:.0f} N at t = {pressed_t:.1f} s ({_tp_text(tp)}) is "
                              f"above the {limits.force_limit_n:.0f} N limit", pressed_t, tp))

    wiped_fraction, cells = _wiped(trace, windows, rule)

    poured = glass = spilled = overflow = jug = 0.0
    if trace.pours:
        jug = float(trace.jug_ml[-1])
        poured = float(trace.jug_ml[0] - trace.jug_ml[-1])
        spilled, overflow = float(trace.spilled_ml[-1]), float(trace.overflow_ml[-1])
        glass = float(np.nansum(trace.received_ml[-1]))
        containers = [n for n, c in zip(trace.objects, trace.capacity_ml, strict=True) if np.isfinite(c)]
        where = containers[0] if containers else "container"
        if overflow > limits.overflow_tolerance_ml:
            t_over = float(trace.t_s[int(np.argmax(trace.overflow_ml > 0))])
            reasons.append(Reason("overflow", f"the {where} overflows by {overflow:.0f} ml (from t = {t_over:.1f} s)",
                                  t_over))
        if spilled > limits.spill_tolerance_ml:
            i = int(np.argmax(trace.spilled_ml > 0))
            tp = int(trace.tp[i])
            reasons.append(Reason("spill", f"{spilled:.0f} ml is poured beside the {where} (from t = "
                                  f"{trace.t_s[i]:.1f} s, {_tp_text(tp if tp >= 0 else None)})",
                                  float(trace.t_s[i]), tp if tp >= 0 else None))

    metrics = Metrics(
        duration_s=trace.duration_s, completed=trace.completed, peak_force_n=peak, peak_force_t_s=peak_t,
        time_in_contact_s=in_contact_s, contact_loss_intervals=tuple(losses), cells_wiped=cells,
        wiped_fraction=wiped_fraction, poured_ml=poured, spilled_ml=spilled, overflow_ml=overflow,
        glass_ml=glass, jug_ml=jug, collisions=tuple(hits),
    )
    reasons.sort(key=lambda r: (r.t_s is None, r.t_s or 0.0))
    return Report(not reasons, tuple(reasons), metrics, limits)


__all__ = ["evaluate", "simulate", "verify"]
