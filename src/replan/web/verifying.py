"""Verification from the page: the current version, decoded against the session's vision plan,
run in the digital twin (:mod:`replan.sim`) as a background job.

Written to ``<session>/verify/v<N>/``: ``report.json`` (the page's summary and the twin's full
report), ``trajectory.json`` (desired and actual path of o_m in o_bkg's frame, for the 3D view)
and the twin's PNG plots. A version's verification is shown again after a reload or a restart.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from replan.bt import BehaviorTree
from replan.geometry import invert

from .context import AppContext
from .jobs import Job, Report
from .sessions import exe_of

MAX_TRAJECTORY_POINTS = 600


def _points(p: np.ndarray) -> list[list[float | None]]:
    return [[None if not math.isfinite(v) else round(float(v), 5) for v in row] for row in p]


def outline(trace: Any, ref: str) -> list[list[float | None]]:
    """The reference object drawn as lines (None breaks a line): a tray's top face, a glass's rim and base."""
    k = trace.index_of(ref)
    sx, sy, sz = (float(v) for v in trace.static_sizes_m[k])
    if math.isfinite(float(trace.capacity_ml[k])):
        a = np.linspace(0.0, 2.0 * np.pi, 41)
        rings = [np.column_stack([sx / 2 * np.cos(a), sx / 2 * np.sin(a), np.full_like(a, z)]) for z in (0.0, sz)]
        return [*_points(rings[0]), [None, None, None], *_points(rings[1])]
    xs, ys = np.array([-1, 1, 1, -1, -1]) * sx / 2, np.array([-1, -1, 1, 1, -1]) * sy / 2
    return _points(np.column_stack([xs, ys, np.zeros(5)]))


def trajectory_json(trace: Any) -> dict[str, Any]:
    """Desired and actual TCP path while o_m is held, in the first trajectory's reference frame."""
    ref = next((s.reference for s in trace.steps if s.tag == "ExecTrajectory" and s.reference in trace.objects),
               trace.objects[0])
    T = invert(trace.T_world(ref))
    held = np.flatnonzero(np.asarray(trace.grasped, dtype=bool))
    if len(held) > MAX_TRAJECTORY_POINTS:
        held = held[np.linspace(0, len(held) - 1, MAX_TRAJECTORY_POINTS).round().astype(int)]

    def in_ref(p_world: np.ndarray) -> np.ndarray:
        return np.asarray(p_world[held]) @ T[:3, :3].T + T[:3, 3]

    targets = [np.asarray(t.T_bkg_tcp, dtype=float).reshape(4, 4)[:3, 3]
               for s in trace.steps if s.reference == ref for t in s.targets if t.tp_index > 0]
    return {
        "frame": f"{trace.om} in the {ref} frame",
        "outline": outline(trace, ref),
        "t_s": [round(float(t), 4) for t in np.asarray(trace.t_s)[held]],
        "desired": _points(in_ref(trace.p_des)),
        "actual": _points(in_ref(trace.p_act)),
        "targets": _points(np.array(targets).reshape(-1, 3)),
    }


def run_twin(ctx: AppContext, exe: BehaviorTree, folder: Path, session_id: int, number: int,
             report: Report) -> dict[str, Any]:
    from replan.sim import evaluate, simulate, write_plots

    report(0.05, "simulating the plan in the twin")
    trace = simulate(exe, ctx.catalog)
    report(0.75, "judging what the twin measured")
    result = evaluate(trace)
    report(0.85, "drawing the plots")
    folder.mkdir(parents=True, exist_ok=True)
    plots = write_plots(trace, result, folder)
    summary = {
        "version": number, "passed": result.passed, "verdict": result.verdict,
        "reasons": [r.message for r in result.reasons], "metrics": result.metrics_dict(),
        "plot_files": [p.name for p in plots], "report": result.to_dict(),
    }
    (folder / "trajectory.json").write_text(json.dumps(trajectory_json(trace)), encoding="utf-8")
    (folder / "report.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    return {"session": session_id, "passed": result.passed, "version": number}


def start_verify(ctx: AppContext, session_id: int) -> Job:
    with ctx.store() as store:
        head = store.head(session_id)
        exe = exe_of(ctx, store, session_id, head)
    folder = ctx.session_folder(session_id, create=True) / "verify" / f"v{head.number}"
    return ctx.jobs.submit("verify", str(session_id),
                           lambda report: run_twin(ctx, exe, folder, session_id, head.number, report))
