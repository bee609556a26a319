"""Time of encode + validate + decode for 50-pose and 500-pose plans (target: < 10 ms for 50).

Run: ``python -m benchmarks.plan_core``. The baseline of the ratio column is the XML round trip
alone (dumps + loads) of the same plan, measured in the same run.
"""

from __future__ import annotations

import time

import numpy as np

from replan import bt
from replan.bt import BehaviorTree, ExecTrajectory, Grasp, NumericPose, Sequence, Waypoint
from replan.catalog import Catalog
from replan.geometry import pose_from_euler
from replan.semantic import decode, encode, validate_plan


def make_plan(n: int, seed: int = 0) -> BehaviorTree:
    rng = np.random.default_rng(seed)
    wps = tuple(
        Waypoint(NumericPose.from_matrix(pose_from_euler(
            np.radians(rng.uniform([-10, -10, -180], [10, 10, 180])),
            rng.uniform([-0.2, -0.15, -0.03], [0.2, 0.15, 0.1]))), 1.0)
        for _ in range(n)
    )
    node = ExecTrajectory("sponge", "tray", "medium", wps)
    return BehaviorTree(Sequence(children=(Grasp("sponge", "close"), node, Grasp("sponge", "open"))))


def best_of(fn, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main() -> None:
    catalog = Catalog.builtin()
    print(f"{'poses':>6} {'encode+validate+decode':>24} {'xml round trip':>16} {'ratio':>7}")
    for n in (50, 500):
        exe = make_plan(n)

        def pipeline(exe: BehaviorTree = exe) -> None:
            sem = encode(exe, catalog)
            checked = validate_plan(bt.dumps(sem), catalog, previous=sem).tree
            decode(checked, exe, catalog, vision_sem=sem)

        def baseline(exe: BehaviorTree = exe) -> None:
            bt.loads(bt.dumps(exe))

        pipeline()
        t = best_of(pipeline, 20 if n == 50 else 5)
        b = best_of(baseline, 20 if n == 50 else 5)
        print(f"{n:>6} {t * 1e3:>21.2f} ms {b * 1e3:>13.2f} ms {t / b:>7.1f}")
    print("target: encode+validate+decode of 50 poses under 10 ms on one core")


if __name__ == "__main__":
    main()
