"""Offscreen pictures of the twin (MuJoCo's renderer; set ``MUJOCO_GL=egl`` on a headless machine).

``python -m replan.sim.render DIR`` writes the figures of docs/twin.md for the bundled examples:
the plots of :func:`replan.sim.write_plots` and a strip of rendered frames per example.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

import mujoco
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from replan.bt import BehaviorTree
from replan.catalog import Catalog

from .errors import SimError
from .executor import execute
from .scene import Layout, build_scene
from .trace import ExecutionTrace
from .twin import SimParams, TwinRobot


def snapshots(plan: BehaviorTree, catalog: Catalog, times_s: Sequence[float], params: SimParams = SimParams(),
              layout: Layout = Layout(), size: tuple[int, int] = (320, 400)) -> tuple[list[np.ndarray], ExecutionTrace]:
    """RGB frames (height x width x 3) of the simulation at ``times_s``, and the trace."""
    scene = build_scene(plan, catalog, layout, params.timestep_s)
    robot = TwinRobot(scene, params)
    robot.idle_ticks_at_once = False  # a frame may be asked for at any tick
    try:
        renderer = mujoco.Renderer(robot.model, size[0], size[1])
    except Exception as exc:  # pragma: no cover - depends on the GL stack
        raise SimError(f"cannot render offscreen (set MUJOCO_GL=egl on a headless machine): {exc}") from exc
    camera = mujoco.MjvCamera()
    target = scene.static[-1].T_world_obj[:3, 3]
    camera.lookat[:] = target + np.array([0.0, 0.0, 0.12])
    camera.distance, camera.azimuth, camera.elevation = 0.85, 90.0, -15.0  # from the front: x to the right
    pending = sorted(times_s)
    frames: list[np.ndarray] = []
    step = robot.step

    def step_and_render(duration_s: float) -> None:
        step(duration_s)
        while pending and robot.time_s >= pending[0]:
            pending.pop(0)
            renderer.update_scene(robot.data, camera)
            frames.append(renderer.render().copy())

    robot.step = step_and_render  # type: ignore[method-assign]
    steps, completed, failure = execute(plan, robot, catalog, params)
    renderer.close()
    return frames, robot.trace(steps, completed, failure)


def save_strip(frames: Sequence[np.ndarray], labels: Sequence[str], path: str | Path) -> Path:
    """The frames side by side with a label under each, as one PNG."""
    fig = Figure(figsize=(2.2 * len(frames), 2.1))
    for i, (frame, label) in enumerate(zip(frames, labels, strict=True)):
        ax = fig.add_subplot(1, len(frames), i + 1)
        ax.imshow(frame)
        ax.set_axis_off()
        ax.set_title(label, fontsize=8)
    fig.tight_layout()
    FigureCanvasAgg(fig)
    out = Path(path)
    fig.savefig(out, dpi=90)
    return out


def main(argv: Sequence[str] | None = None) -> int:
    from replan.examples import example

    from .plots import write_plots
    from .verify import evaluate

    args = list(sys.argv[1:] if argv is None else argv)
    out = Path(args[0] if args else "docs/img")
    out.mkdir(parents=True, exist_ok=True)
    catalog = Catalog.builtin()
    shots = {"pouring-vision": (3.0, 5.6, 6.6, 8.8), "pouring-correct": (4.5, 6.5, 8.4, 11.0),
             "cleaning-vision": (4.0, 7.6, 9.5, 11.2)}
    for name, times in shots.items():
        frames, trace = snapshots(example(name, catalog).exe, catalog, times)
        report = evaluate(trace)
        save_strip(frames, [f"t = {t:g} s" for t in times], out / f"twin_{name}_frames.png")
        for p in write_plots(trace, report, out / "tmp"):
            p.rename(out / f"twin_{name}_{p.name}")
        (out / "tmp").rmdir()
        print(name, report.summary().replace("\n", " "))
    return 0


if __name__ == "__main__":
    sys.exit(main())
