"""The optional interactive viewer: the only module that imports ``mujoco.viewer``."""

from __future__ import annotations

import time

from replan.bt import BehaviorTree
from replan.catalog import Catalog

from .errors import SimError
from .executor import execute
from .scene import Layout, build_scene
from .trace import ExecutionTrace
from .twin import SimParams, TwinRobot


def simulate_with_viewer(plan: BehaviorTree, catalog: Catalog, params: SimParams = SimParams(),
                         layout: Layout = Layout(), real_time: bool = True) -> ExecutionTrace:
    """Like :func:`replan.sim.simulate`, showing the scene in MuJoCo's passive viewer."""
    try:
        import mujoco.viewer
    except ImportError as exc:  # pragma: no cover - depends on the display stack
        raise SimError(f"the MuJoCo viewer is not available: {exc}") from exc
    scene = build_scene(plan, catalog, layout, params.timestep_s)
    robot = TwinRobot(scene, params)
    robot.idle_ticks_at_once = False  # the viewer shows every tick
    try:
        handle = mujoco.viewer.launch_passive(robot.model, robot.data)
    except Exception as exc:  # pragma: no cover - needs a display
        raise SimError(f"cannot open the MuJoCo viewer (is there a display?): {exc}") from exc
    step = robot.step
    start = time.perf_counter()

    def step_and_show(duration_s: float) -> None:
        step(duration_s)
        handle.sync()
        if real_time:
            lag = robot.time_s - (time.perf_counter() - start)
            if lag > 0:
                time.sleep(lag)

    robot.step = step_and_show  # type: ignore[method-assign]
    try:
        steps, completed, failure = execute(plan, robot, catalog, params)
    finally:
        handle.close()
    return robot.trace(steps, completed, failure)


__all__ = ["simulate_with_viewer"]
