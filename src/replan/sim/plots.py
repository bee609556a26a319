"""PNG plots of an execution: the paper's Fig. 4c (o_m's path coloured by time with frames at the
TPs), Fig. 5d (desired and measured height with |F|) and the poured volume over time.

Matplotlib's object API with the Agg canvas only (no pyplot, no global backend change).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from replan.geometry import Array, invert

from .report import Report
from .trace import ExecutionTrace

DPI = 100


def _main_reference(trace: ExecutionTrace) -> str:
    for s in trace.steps:
        if s.tag == "ExecTrajectory" and s.reference in trace.objects:
            return s.reference
    return trace.objects[0]


def _in_frame(trace: ExecutionTrace, reference: str, p_world: Array) -> Array:
    T = invert(trace.T_world(reference))
    return np.asarray(p_world @ T[:3, :3].T + T[:3, 3])


def _save(fig: Figure, path: Path) -> Path:
    FigureCanvasAgg(fig)
    fig.savefig(path, dpi=DPI)
    return path


def plot_trajectory(trace: ExecutionTrace, report: Report, path: Path) -> Path:
    ref = _main_reference(trace)
    starts = [s.t_start_s for s in trace.steps if s.tag == "ExecTrajectory"]
    held = trace.grasped & (trace.t_s >= (starts[0] if starts else 0.0))  # from TP0 on
    p = _in_frame(trace, ref, trace.p_act[held])
    t = trace.t_s[held]
    fig = Figure(figsize=(4.6, 4.0))
    ax = fig.add_subplot(projection="3d")
    if len(p) > 1:
        ax.scatter(p[:, 0], p[:, 1], p[:, 2], c=t, cmap="cool", s=2, depthshade=False)
    k = trace.index_of(ref)
    sx, sy, sz = trace.static_sizes_m[k]
    if np.isfinite(trace.capacity_ml[k]):  # a glass: its rim circle and base
        a = np.linspace(0, 2 * np.pi, 60)
        for z in (0.0, sz):
            ax.plot(sx / 2 * np.cos(a), sx / 2 * np.sin(a), np.full_like(a, z), color="0.5", lw=0.8)
    else:  # a tray: its top face
        xs = np.array([-sx, sx, sx, -sx, -sx]) / 2
        ys = np.array([-sy, -sy, sy, sy, -sy]) / 2
        ax.plot(xs, ys, np.zeros(5), color="0.5", lw=0.8)
    scale = 0.03
    for step in trace.steps:
        for target in step.targets:
            T = np.asarray(target.T_bkg_tcp).reshape(4, 4) if step.reference == ref else None
            if T is None:
                continue
            o = T[:3, 3]
            for axis, colour in enumerate(("r", "g", "b")):
                e = o + scale * T[:3, axis]
                ax.plot([o[0], e[0]], [o[1], e[1]], [o[2], e[2]], color=colour, lw=1.2)
            ax.text(o[0], o[1], o[2] + 0.01, f"TP{target.tp_index}", fontsize=7)
    pts = np.concatenate([p, [[-sx / 2, -sy / 2, 0.0], [sx / 2, sy / 2, 0.0]]])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = np.maximum(hi - lo, 0.4 * float((hi - lo).max()))  # equal scales, no axis squeezed flat
    mid = (hi + lo) / 2
    ax.set_xlim(mid[0] - span[0] / 2, mid[0] + span[0] / 2)
    ax.set_ylim(mid[1] - span[1] / 2, mid[1] + span[1] / 2)
    ax.set_zlim(mid[2] - span[2] / 2, mid[2] + span[2] / 2)
    ax.set_box_aspect(tuple(span))
    ax.set_xlabel("x [m]", fontsize=8)
    ax.set_ylabel("y [m]", fontsize=8)
    ax.set_zlabel("z [m]", fontsize=8)
    ax.tick_params(labelsize=6)
    ax.set_title(f"{trace.om} in the {ref} frame: {report.verdict}", fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def plot_height_force(trace: ExecutionTrace, report: Report, path: Path) -> Path:
    ref = _main_reference(trace)
    k = trace.index_of(ref)
    z_des = _in_frame(trace, ref, trace.p_des)[:, 2]
    z_act = _in_frame(trace, ref, trace.p_act)[:, 2]
    fig = Figure(figsize=(5.2, 3.0))
    ax = fig.add_subplot()
    ax.plot(trace.t_s, z_des, "b--", lw=1.0, label="desired z")
    ax.plot(trace.t_s, z_act, "b-", lw=1.2, label="measured z")
    ax.set_xlabel("t [s]", fontsize=8)
    ax.set_ylabel(f"z of {trace.om} above the {ref} frame [m]", fontsize=8, color="b")
    ax.tick_params(labelsize=7)
    ax2 = ax.twinx()
    ax2.plot(trace.t_s, np.abs(trace.force_n[:, k]), "r-", lw=1.0, label="|F|")
    ax2.axhline(report.limits.force_limit_n, color="r", ls=":", lw=0.8)
    ax2.set_ylabel("|F| [N]", fontsize=8, color="r")
    ax2.tick_params(labelsize=7)
    for step in trace.steps:
        for target in step.targets:
            ax.axvline(target.t_reach_s, color="0.8", lw=0.6, zorder=0)
    for a, b in report.metrics.contact_loss_intervals:
        ax.axvspan(a, b, color="orange", alpha=0.2, lw=0)
    ax.legend(fontsize=7, loc="upper right")
    ax.set_title(f"height and contact force: {report.verdict}", fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def plot_pouring(trace: ExecutionTrace, report: Report, path: Path) -> Path:
    fig = Figure(figsize=(5.2, 3.0))
    ax = fig.add_subplot()
    glass = np.nansum(trace.received_ml, axis=1)
    ax.plot(trace.t_s, trace.jug_ml, color="tab:blue", label="in the jug")
    ax.plot(trace.t_s, glass, color="tab:green", label="in the glass")
    ax.plot(trace.t_s, trace.spilled_ml + trace.overflow_ml, color="tab:red", label="spilled")
    caps = trace.capacity_ml[np.isfinite(trace.capacity_ml)]
    if len(caps):
        ax.axhline(float(caps[0]), color="tab:green", ls=":", lw=0.8, label="glass capacity")
    ax.set_xlabel("t [s]", fontsize=8)
    ax.set_ylabel("volume [ml]", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=7)
    ax.set_title(f"pouring: {report.metrics.glass_ml:.0f} ml in the glass, {report.verdict}", fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def write_plots(trace: ExecutionTrace, report: Report, folder: str | Path) -> list[Path]:
    """Write trajectory.png, height_force.png and (when pouring) pouring.png into ``folder``."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    paths = [plot_trajectory(trace, report, out / "trajectory.png"),
             plot_height_force(trace, report, out / "height_force.png")]
    if trace.pours:
        paths.append(plot_pouring(trace, report, out / "pouring.png"))
    return paths


__all__ = ["plot_height_force", "plot_pouring", "plot_trajectory", "write_plots"]
