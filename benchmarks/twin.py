"""The digital twin against bare MuJoCo stepping of the same scene (target: at most 2x, every plan).

Two baselines, both measured in the same run, both bare MuJoCo with no Python per physics step:

- **replayed** (the one the target is judged on): the twin's own model stepped through the same
  motion, with nothing of the twin's machinery. A first, untimed run of the twin records what it
  sets before every physics step (the impedance target along the motion, the gravity
  compensation, the visual gripper) and the model parameters it changes (the held mass, the
  gains per stiffness); the baseline replays exactly that with ``mujoco.rollout``, one call per
  stretch of equal parameters, from the same initial state, and checks that it ends in the
  twin's final state (the same physics, contacts included: pouring-vision's jug hitting the
  glass, the sponge sliding on the tray). What the twin costs on top of it is its own work:
  the behaviour tree, the motions, the trace and the pouring model.
- **at rest** (the earlier baseline, kept for comparison): bare ``mj_step`` of the scene as
  built (``build_scene(...).compile()``: no actuators, no sensors of the twin), at rest, for the
  same simulated time. It makes different contacts than the plan's motion (the objects lie on
  the table instead of being carried, swept and knocked), so its ratio mixes the twin's overhead
  with a difference in MuJoCo's own work, in either direction; it is printed, not judged.

Times are the best of ``--repeat`` runs of the process's CPU time, on one core.

    python -m benchmarks.twin [--repeat 5]
"""

from __future__ import annotations

import argparse
import copy
import time
from typing import NamedTuple

import mujoco
import numpy as np
from mujoco import rollout

from benchmarks import Figure, on_one_core
from replan.catalog import Catalog
from replan.examples import EXAMPLE_NAMES, example
from replan.geometry import Array
from replan.sim import SimParams, build_scene, evaluate, simulate
from replan.sim.executor import execute
from replan.sim.twin import _CONTROLS, TwinRobot

LIMIT_RATIO = 2.0
"""The twin may take at most this times the bare stepping of the same scene (the replayed motion)."""


class Stretch(NamedTuple):
    """Physics steps with the same model parameters, and the inputs set before each of them."""

    body_mass: Array
    body_inertia: Array
    actuator_biasprm: Array
    inputs: Array
    """(n, size of the twin's inputs): rows of ``mj_setState(..., _CONTROLS)``."""


class Recording(NamedTuple):
    model: mujoco.MjModel
    """The twin's model as it was before the run."""
    data: mujoco.MjData
    """The state before the run."""
    stretches: list[Stretch]
    final_qpos: Array
    """Where the twin ended."""
    duration_s: float
    """The simulated time of the run."""


class _RecordingTwin(TwinRobot):
    """The twin, noting what its physics steps are given (benchmark only, untimed)."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.model0, self.data0 = copy.deepcopy(self.model), copy.deepcopy(self.data)
        self.stretches: list[Stretch] = []

    def _next_inputs(self, n: int) -> Array:
        inputs = super()._next_inputs(n).copy()
        m, last = self.model, self.stretches[-1] if self.stretches else None
        if (last is not None and np.array_equal(last.body_mass, m.body_mass)
                and np.array_equal(last.body_inertia, m.body_inertia)
                and np.array_equal(last.actuator_biasprm, m.actuator_biasprm)):
            self.stretches[-1] = last._replace(inputs=np.concatenate([last.inputs, inputs]))
        else:
            self.stretches.append(Stretch(m.body_mass.copy(), m.body_inertia.copy(), m.actuator_biasprm.copy(),
                                          inputs))
        return inputs


def record(name: str, catalog: Catalog, params: SimParams) -> Recording:
    """Run the twin on the example ``name`` once, recording its physics steps' inputs."""
    plan = example(name, catalog).exe
    robot = _RecordingTwin(build_scene(plan, catalog, timestep_s=params.timestep_s), params)
    execute(plan, robot, catalog, params)
    return Recording(robot.model0, robot.data0, robot.stretches, robot.data.qpos.copy(), robot.time_s)


def replay_s(rec: Recording) -> float:
    """CPU time [s] of bare MuJoCo stepping the recorded motion (and a check that it is the same)."""
    model, data = copy.deepcopy(rec.model), copy.deepcopy(rec.data)
    runner = rollout.Rollout(nthread=0)
    state0 = np.empty((1, mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_FULLPHYSICS)))
    warmstart0 = np.empty((1, model.nv))
    t0 = time.process_time()
    for st in rec.stretches:
        model.body_mass[:], model.body_inertia[:], model.actuator_biasprm[:] = (
            st.body_mass, st.body_inertia, st.actuator_biasprm)
        mujoco.mj_getState(model, data, state0[0], mujoco.mjtState.mjSTATE_FULLPHYSICS)
        warmstart0[0] = data.qacc_warmstart
        runner.rollout([model], [data], state0, st.inputs[None], control_spec=_CONTROLS, skip_checks=True,
                       nstep=len(st.inputs), initial_warmstart=warmstart0)
    elapsed = time.process_time() - t0
    if not np.allclose(data.qpos, rec.final_qpos, rtol=0.0, atol=1e-9):
        raise RuntimeError("the replayed motion does not end where the twin did: not the same physics")
    return elapsed


def at_rest_s(name: str, catalog: Catalog, sim_s: float, params: SimParams) -> float:
    """CPU time [s] of bare ``mj_step`` of the scene as built, at rest, for ``sim_s``."""
    model = build_scene(example(name, catalog).exe, catalog, timestep_s=params.timestep_s).compile()
    data = mujoco.MjData(model)
    n = round(sim_s / params.timestep_s)
    t0 = time.process_time()
    for _ in range(n):
        mujoco.mj_step(model, data)
    return time.process_time() - t0


def main(argv: list[str] | None = None) -> list[Figure]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per example; the best is reported")
    args = parser.parse_args(argv)
    on_one_core()
    catalog = Catalog.builtin()
    params = SimParams()
    print(f"timestep {params.timestep_s * 1e3:g} ms, sampling every {params.sample_every} steps, one core")
    print(f"{'example':20s} {'sim [s]':>7s} {'twin [s]':>8s} {'RTF':>5s} {'replayed RTF':>12s} "
          f"{'twin/replayed':>13s} {'at rest RTF':>11s} {'twin/at rest':>12s}  verdict")
    worst, worst_ratio, worst_rest = float("inf"), 0.0, 0.0
    figures = []
    for name in EXAMPLE_NAMES:
        plan = example(name, catalog).exe
        rec = record(name, catalog, params)
        sim_s = rec.duration_s
        best = replayed = rest = float("inf")
        for _ in range(args.repeat):  # interleaved, so that a change in the machine's load hits all three
            t0 = time.process_time()
            trace = simulate(plan, catalog, params)
            best = min(best, time.process_time() - t0)
            replayed = min(replayed, replay_s(rec))
            rest = min(rest, at_rest_s(name, catalog, sim_s, params))
        ratio, ratio_rest = best / replayed, best / rest
        worst, worst_ratio, worst_rest = min(worst, sim_s / best), max(worst_ratio, ratio), max(worst_rest, ratio_rest)
        figures.append(Figure(f"twin: {name} / the same motion replayed", ratio, LIMIT_RATIO, "at most"))
        figures.append(Figure(f"twin: {name} / the scene at rest (not judged)", ratio_rest, LIMIT_RATIO, "at most"))
        print(f"{name:20s} {sim_s:7.1f} {best:8.3f} {sim_s / best:5.0f} {sim_s / replayed:12.0f} {ratio:13.2f} "
              f"{sim_s / rest:11.0f} {ratio_rest:12.2f}  {evaluate(trace).verdict}")
    missed = [f.name.split(":")[1].split("/")[0].strip() for f in figures[::2] if not f.meets]
    print(f"twin/replayed at worst {worst_ratio:.2f} = {worst_ratio / LIMIT_RATIO:.2f} of the {LIMIT_RATIO:g}x limit: "
          + (f"MISSES it on {', '.join(missed)}" if missed else "meets it on every plan")
          + f"; twin/at rest at worst {worst_rest:.2f}; slowest real-time factor {worst:.0f}x")
    return figures


if __name__ == "__main__":
    main()
