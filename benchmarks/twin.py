"""Real-time factor of the digital twin on the bundled examples (target: >= 20x on one core).

Baseline, measured in the same run: bare ``mj_step`` of the same scene for the same simulated
time (no controller, no sensors read, no behavior tree), i.e. the ceiling that the Python layer
(impedance control, py_trees ticks, measurements, pouring model) costs against.

    python -m benchmarks.twin [--repeat 3]
"""

from __future__ import annotations

import argparse
import os
import time

import mujoco

from replan.catalog import Catalog
from replan.examples import EXAMPLE_NAMES, example
from replan.sim import SimParams, build_scene, evaluate, simulate


def _bare_physics_s(name: str, catalog: Catalog, sim_s: float, params: SimParams) -> float:
    model = build_scene(example(name, catalog).exe, catalog, timestep_s=params.timestep_s).compile()
    data = mujoco.MjData(model)
    n = round(sim_s / params.timestep_s)
    t0 = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(model, data)
    return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per example; the best is reported")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # one core
    catalog = Catalog.builtin()
    params = SimParams()
    print(f"timestep {params.timestep_s * 1e3:g} ms, sampling every {params.sample_every} steps, one core")
    print(f"{'example':22s} {'sim [s]':>8s} {'wall [s]':>9s} {'RTF':>6s} {'bare RTF':>9s} {'twin/bare':>9s}  verdict")
    worst = float("inf")
    for name in EXAMPLE_NAMES:
        plan = example(name, catalog).exe
        best = float("inf")
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            trace = simulate(plan, catalog, params)
            best = min(best, time.perf_counter() - t0)
        sim_s = trace.duration_s
        bare = min(_bare_physics_s(name, catalog, sim_s, params) for _ in range(args.repeat))
        rtf = sim_s / best
        worst = min(worst, rtf)
        print(f"{name:22s} {sim_s:8.1f} {best:9.3f} {rtf:6.1f} {sim_s / bare:9.0f} {best / bare:9.1f}  "
              f"{evaluate(trace).verdict}")
    print(f"slowest real-time factor {worst:.1f}x ({'meets' if worst >= 20 else 'misses'} the 20x target)")


if __name__ == "__main__":
    main()
