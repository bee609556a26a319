"""Verification from the page: the current version, decoded against the session's vision plan,
run in the digital twin (:mod:`replan.sim`) as a background job.

Written to ``<session>/verify/v<N>/``: ``report.json`` (the page's summary and the twin's full
report), ``trajectory.json`` (desired and actual path of o_m in o_bkg's frame, for the 3D view)
and the twin's PNG plots. A version's verification is shown again after a reload or a restart.

The twin runs in a child process working in that folder (so MuJoCo's ``MUJOCO_LOG.TXT`` lands
there, never in the server's working directory) with a wall-clock bound
(``WebConfig.verify_timeout_s``): a plan that makes the twin hang is stopped, reported as failed,
and its worker is free again.

Two twins hold the object (:class:`Robot`): the floating gripper (fast, the default) and the
Franka FR3 arm (``replan simulate --robot fr3``'s twin, through the same function, in the default
cell of :data:`replan.sim.arm.DEFAULT_T_BASE_WORLD`), which adds out of reach, joint limits and
collisions of the arm; it needs franky-sim (its FR3 model) and is offered disabled, with the
reason, where that is not installed.
"""

from __future__ import annotations

import importlib.util
import json
import math
import multiprocessing
import os
import queue
import time
from enum import StrEnum
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from replan.bt import BehaviorTree, dumps
from replan.geometry import invert

from .context import AppContext
from .errors import WebError, stale
from .jobs import Job, Report
from .sessions import exe_of

MAX_TRAJECTORY_POINTS = 600


class Robot(StrEnum):
    """Who holds the object in the twin."""

    GRIPPER = "gripper"
    FR3 = "fr3"

    @property
    def label(self) -> str:
        return ROBOT_LABELS[self]


ROBOT_LABELS = {Robot.GRIPPER: "floating gripper (fast)", Robot.FR3: "FR3 arm"}


@cache
def unavailable(robot: Robot) -> str | None:
    """Why ``robot``'s twin cannot run here, or None. The arm needs franky-sim's FR3 model; this
    looks for the package without importing it (that takes a third of a second)."""
    if robot is not Robot.FR3 or importlib.util.find_spec("franky_sim") is not None:
        return None
    from replan.sim.arm import fr3_assets
    from replan.sim.errors import SimError

    try:
        fr3_assets()
    except SimError as exc:
        return str(exc)
    return None


def robot_choices() -> list[dict[str, Any]]:
    """The page's choice next to Verify: ``{name, label, available, reason}``."""
    return [{"name": r.value, "label": r.label, "available": unavailable(r) is None, "reason": unavailable(r)}
            for r in Robot]

METRICS: dict[str, tuple[str, str]] = {
    "duration_s": ("duration", "s"),
    "peak_force_n": ("peak contact force", "N"),
    "time_in_contact_s": ("time in contact", "s"),
    "contact_loss_s": ("contact lost for", "s"),
    "contact_losses": ("contact losses", ""),
    "cells_wiped": ("surface cells wiped", ""),
    "wiped_fraction": ("surface wiped", "%"),
    "poured_ml": ("poured", "mL"),
    "spilled_ml": ("spilled", "mL"),
    "overflow_ml": ("overflowed", "mL"),
    "glass_ml": ("in the glass at the end", "mL"),
    "jug_ml": ("left in the jug", "mL"),
    "collisions": ("collisions", ""),
}
"""The twin's metrics as the page names them: readable name and unit (``%`` shows a fraction x 100)."""
TASK_METRICS: dict[str, tuple[str, ...]] = {
    "pouring": ("duration_s", "poured_ml", "spilled_ml", "overflow_ml", "glass_ml", "jug_ml", "peak_force_n",
                "collisions"),
    "contact": ("duration_s", "peak_force_n", "time_in_contact_s", "contact_loss_s", "contact_losses",
                "cells_wiped", "wiped_fraction", "collisions"),
}
"""Which metrics mean something for which kind of task (a pouring plan wipes nothing)."""


def task_of(trace: Any) -> str:
    """``pouring`` when an object of the plan holds liquid, else ``contact`` (wiping, placing)."""
    return "pouring" if any(math.isfinite(float(c)) for c in trace.capacity_ml) else "contact"


def metric_rows(metrics: dict[str, Any], task: str) -> list[dict[str, Any]]:
    """The task's metrics as ``{key, name, value, unit}`` rows, values rounded for reading."""
    rows = []
    for key in TASK_METRICS.get(task, tuple(METRICS)):
        if key not in metrics:
            continue
        name, unit = METRICS[key]
        value = metrics[key]
        if unit == "%":
            value = round(100.0 * float(value), 1)
        elif isinstance(value, float):
            value = round(value, 3 if abs(value) < 10 else 1)
        rows.append({"key": key, "name": name, "value": value, "unit": unit})
    return rows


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


def demo_of(source: str | None) -> str | None:
    """The bundled demo a session was extracted from (its source ``demo:NAME``), None otherwise."""
    kind, _, name = (source or "").partition(":")
    return name if kind == "demo" and name else None


def run_twin(catalog: Any, exe: BehaviorTree, folder: Path, session_id: int, number: int,
             report: Report, robot: Robot = Robot.GRIPPER, demo: str | None = None) -> dict[str, Any]:
    """Simulate, judge and draw ``exe`` into ``folder`` (in the calling process). The plan of a
    bundled demo runs in that demo's layout (``replan demo``'s, :func:`replan.pipeline.task_layout`),
    any other plan in the twin's default layout."""
    from replan.sim import Layout, Limits, evaluate, simulate, write_plots

    if robot is Robot.FR3:
        from replan.cli.robot import arm_report  # the twin of `replan simulate --robot fr3`

        report(0.05, "simulating the plan with the FR3 arm")
        trace, result = arm_report(exe, catalog, Limits(), None)
    else:
        layout = Layout()
        if demo is not None:
            from replan.pipeline import task_layout  # the demo's own layout (its objects where it had them)

            layout = task_layout(demo)
        report(0.05, "simulating the plan in the twin")
        trace = simulate(exe, catalog, layout=layout)
        report(0.75, "judging what the twin measured")
        result = evaluate(trace, Limits())
    report(0.85, "drawing the plots")
    folder.mkdir(parents=True, exist_ok=True)
    plots = write_plots(trace, result, folder)
    task = task_of(trace)
    metrics = result.metrics_dict()
    summary = {
        "version": number, "passed": result.passed, "verdict": result.verdict, "task": task,
        "robot": robot.value, "robot_label": robot.label,
        "reasons": [r.message for r in result.reasons], "metrics": metrics,
        "metric_rows": metric_rows(metrics, task),
        "plot_files": [p.name for p in plots], "report": result.to_dict(),
    }
    (folder / "trajectory.json").write_text(json.dumps(trajectory_json(trace)), encoding="utf-8")
    (folder / "report.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
    return {"session": session_id, "passed": result.passed, "version": number, "robot": robot.value}


def _child(exe_xml: str, catalog_paths: tuple[str, ...], folder: str, session_id: int, number: int,
           messages: Any, robot: str = Robot.GRIPPER.value, demo: str | None = None) -> None:
    """The child process: work in the version's folder, report progress and the result by queue."""
    from replan.bt import loads
    from replan.catalog import Catalog

    os.chdir(folder)
    try:
        result = run_twin(Catalog.load(tuple(Path(p) for p in catalog_paths)), loads(exe_xml), Path(folder),
                          session_id, number, lambda f, m: messages.put(("progress", f, m)), Robot(robot),
                          demo)
    except Exception as exc:  # sent to the server, which reports it as the job's failure
        messages.put(("error", type(exc).__name__, str(exc)))
    else:
        messages.put(("done", result, ""))


def run_twin_bounded(ctx: AppContext, exe: BehaviorTree, folder: Path, session_id: int, number: int,
                     report: Report, robot: Robot = Robot.GRIPPER, demo: str | None = None) -> dict[str, Any]:
    """:func:`run_twin` in a child process, stopped after ``ctx.config.verify_timeout_s``."""
    limit_s = ctx.config.verify_timeout_s
    folder.mkdir(parents=True, exist_ok=True)
    mp = multiprocessing.get_context("spawn")
    messages = mp.Queue()
    report(0.01, "starting the twin")
    child = mp.Process(target=_child, args=(dumps(exe), tuple(str(p) for p in ctx.config.catalog_paths),
                                            str(folder), session_id, number, messages, robot.value, demo),
                        daemon=True)
    child.start()
    deadline = time.monotonic() + limit_s
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise WebError(f"the twin did not finish within {limit_s:g} s; stopped (the plan may make "
                               "the simulation diverge)")
            try:
                kind, a, b = messages.get(timeout=min(left, 0.5))
            except queue.Empty:
                if not child.is_alive() and messages.empty():
                    raise WebError(f"the twin stopped unexpectedly (exit code {child.exitcode})") from None
                continue
            if kind == "progress":
                report(a, b)
            elif kind == "error":
                raise WebError(f"the twin could not run this plan: {b or a}")
            else:
                return a  # type: ignore[no-any-return]
    finally:
        if child.is_alive():
            child.kill()
        child.join(5)
        messages.close()


def start_verify(ctx: AppContext, session_id: int, base: int | None = None, robot: Robot = Robot.GRIPPER) -> Job:
    reason = unavailable(robot)
    if reason is not None:
        raise WebError(f"the {robot.label} twin is not available here: {reason}", status=422,
                       fields={"robot": reason})
    with ctx.store() as store:
        head = store.head(session_id)
        if base is not None and head.number != base:
            raise stale(head.number, base)
        exe = exe_of(ctx, store, session_id, head)
        demo = demo_of(next(s for s in store.sessions() if s.id == session_id).source)
    folder = ctx.session_folder(session_id, create=True) / "verify" / f"v{head.number}"
    return ctx.jobs.submit("verify", str(session_id),
                           lambda report: run_twin_bounded(ctx, exe, folder, session_id, head.number, report, robot,
                                                                    demo))
