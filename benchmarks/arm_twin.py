"""Real-time factor of the twin with the FR3 arm next to the floating gripper's, on the bundled
examples (measured in the same run, one core). The arm adds a 7-joint body with mesh collisions,
the weld of the held object, a Jacobian and a null-space projection per physics step; the limit
it is held against is real time (1x: fast enough to check a plan before it is run on the arm).

    python -m benchmarks.arm_twin [--repeat 1]
"""

from __future__ import annotations

import argparse
import time

from benchmarks import Figure, on_one_core
from replan.catalog import Catalog
from replan.examples import EXAMPLE_NAMES, example
from replan.sim import SimParams, evaluate, simulate
from replan.sim.arm import simulate_arm, with_arm_reasons


def main(argv: list[str] | None = None) -> list[Figure]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="runs per example; the best is reported")
    args = parser.parse_args(argv)
    on_one_core()
    catalog = Catalog.builtin()
    params = SimParams()
    print(f"{'example':22s} {'sim [s]':>8s} {'gripper RTF':>12s} {'arm RTF':>8s} {'arm/gripper':>12s}  "
          "verdicts (gripper / arm)")
    worst = float("inf")
    for name in EXAMPLE_NAMES:
        plan = example(name, catalog).exe
        t_grip = t_arm = float("inf")
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            trace = simulate(plan, catalog, params)
            t_grip = min(t_grip, time.perf_counter() - t0)
            t0 = time.perf_counter()
            arm_trace, reasons = simulate_arm(plan, catalog, params)
            t_arm = min(t_arm, time.perf_counter() - t0)
        sim_s = trace.duration_s
        rtf_grip, rtf_arm = sim_s / t_grip, arm_trace.duration_s / t_arm
        worst = min(worst, rtf_arm)
        arm_verdict = with_arm_reasons(evaluate(arm_trace), reasons).verdict
        print(f"{name:22s} {sim_s:8.1f} {rtf_grip:12.1f} {rtf_arm:8.1f} {rtf_arm / rtf_grip:12.2f}  "
              f"{evaluate(trace).verdict} / {arm_verdict}")
    print(f"slowest arm real-time factor {worst:.1f}x ({'meets' if worst >= 1 else 'misses'} the 1x limit)")
    return [Figure("arm_twin: slowest real-time factor, FR3 arm", worst, 1.0, "at least")]


if __name__ == "__main__":
    main()
