"""How the twin steps its physics: through mujoco.rollout, and through the idle ticks at once.

Both are speed work (issue 14) that must not change the physics: the references here are the
plain ways of doing the same, ``mj_step`` one step at a time with the target set before each,
and the executor stepping the twin tick by tick."""

from __future__ import annotations

import copy
import re

import mujoco
import numpy as np
import pytest

from replan.catalog import Catalog
from replan.examples import EXAMPLE_NAMES, example
from replan.sim import SimParams
from replan.sim.executor import execute
from replan.sim.motion import Motion, hold
from replan.sim.scene import build_scene
from replan.sim.twin import TwinHaltedError, TwinRobot

CATALOG = Catalog.builtin()


def test_the_rollout_takes_the_steps_mj_step_takes_one_by_one() -> None:
    """A held jug moved along a motion: the twin's steps (one rollout call) and a plain loop of
    mj_step on a copy, the mocap target set to the motion's pose before each step, the held
    mass, gains and gravity compensation as the twin set them, end in the same state."""
    robot = TwinRobot(build_scene(example("pouring-correct", CATALOG).exe, CATALOG))
    robot.grasp("jug")
    p, q = robot.commanded_pose()
    motion = Motion.through(robot.time_s, p, q, [(p + np.array([0.05, -0.03, 0.08]), q, 0.6)], [1], 1, hold_s=0.2)
    robot.command(motion, 1000.0)
    m, d = copy.deepcopy(robot.model), copy.deepcopy(robot.data)
    t0, dt = robot.time_s, robot.params.timestep_s
    robot.step(1.0)
    target = m.body("twin__target").mocapid[0]
    readings = []
    for j in range(500):
        d.mocap_pos[target], d.mocap_quat[target] = motion.pose_at(t0 + j * dt)
        mujoco.mj_step(m, d)
        readings.append(d.sensordata.copy())
    np.testing.assert_allclose(robot.data.qpos, d.qpos, rtol=0.0, atol=1e-12)
    np.testing.assert_allclose(robot.data.qvel, d.qvel, rtol=0.0, atol=1e-9)
    assert robot.time_s == pytest.approx(t0 + 1.0)
    tcp = robot.object_pose("jug")[:3, 3]
    assert np.linalg.norm(tcp - motion.pose_at(t0 + 1.0)[0]) < 0.01  # it did follow the motion


@pytest.mark.parametrize("name", EXAMPLE_NAMES)
def test_stepping_the_idle_ticks_at_once_changes_nothing(name: str) -> None:
    plan = example(name, CATALOG).exe
    traces = []
    for at_once in (True, False):
        robot = TwinRobot(build_scene(plan, CATALOG))
        robot.idle_ticks_at_once = at_once
        calls = []
        step = robot.step

        def counted(duration_s: float, step=step, calls=calls) -> None:
            calls.append(duration_s)
            step(duration_s)

        robot.step = counted  # type: ignore[method-assign]
        traces.append((robot.trace(*execute(plan, robot, CATALOG)), len(calls)))
    (fast, n_fast), (slow, n_slow) = traces
    assert n_fast < n_slow / 10  # the bundled plans only wait between their nodes' starts
    assert fast.steps == slow.steps and fast.completed == slow.completed
    for field in ("t_s", "p_des", "q_des", "p_act", "q_act", "force_n", "gap_m", "jug_ml", "received_ml",
                  "spilled_ml", "node", "tp", "grasped"):
        np.testing.assert_array_equal(getattr(fast, field), getattr(slow, field), err_msg=field)


def test_a_divergence_is_placed_where_it_happened_not_at_the_end_of_a_long_step() -> None:
    times = []
    for duration_s, calls in ((2.0, 1), (0.02, 100)):
        robot = TwinRobot(build_scene(example("cleaning-vision", CATALOG).exe, CATALOG), SimParams())
        robot.grasp("sponge")
        p, q = robot.commanded_pose()
        t_cmd = robot.time_s
        robot.command(hold(t_cmd, np.array([1e308, p[1], p[2]]), q, 2, 1), 1000.0)
        with pytest.raises(TwinHaltedError, match=r"diverged at t = ([0-9.]+) s while moving sponge to TP2") as err:
            for _ in range(calls):
                robot.step(duration_s)
        found = re.search(r"t = ([0-9.]+) s", str(err.value))
        assert found is not None
        times.append(float(found.group(1)))
    assert times[0] < t_cmd + 0.1  # within the first steps, not 2 s later
    assert abs(times[0] - times[1]) <= 0.02 + 1e-9
