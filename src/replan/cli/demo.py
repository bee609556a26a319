"""``replan demo``: the paper's story on bundled data with the offline defaults."""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np

from replan import bt
from replan.bt import ExecTrajectory, SemanticLabel, Waypoint
from replan.examples import example
from replan.semantic import decode

from .common import catalog_from


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("demo", help="run the paper's story on the bundled examples, offline")
    p.set_defaults(func=cmd_demo)


def cmd_demo(args: argparse.Namespace) -> int:
    catalog = catalog_from(args)
    ex = example("cleaning-vision", catalog)
    print("== exeBT_0: the cleaning plan extracted from vision ==")
    print(bt.render(ex.exe))
    print("\n== SemBT_0: the same plan explained ==")
    print(bt.render(ex.sem))
    path, node = ex.sem.trajectories()[0]
    corrected = [node.waypoints[0]] + [
        Waypoint(SemanticLabel(w.target.ip, "touching", w.target.axis, w.target.angle_deg), w.duration_s)
        for w in node.waypoints[1:]
        if isinstance(w.target, SemanticLabel)
    ]
    sem_n = ex.sem.replace_at(path, replace(node, stiffness="low", waypoints=tuple(corrected)))
    print("\n== SemBT_1: every pose after the approach touching, stiffness low ==")
    print(bt.render(sem_n))
    exe_n = decode(sem_n, ex.exe, catalog)
    print("\n== exeBT_1 synthesized against the vision plan: the numbers that changed ==")
    before = ex.exe.trajectories()[0][1]
    after = exe_n.trajectories()[0][1]
    assert isinstance(after, ExecTrajectory)
    for i, (a, b) in enumerate(zip(before.waypoints, after.waypoints, strict=True), start=1):
        Ta, Tb = a.target.matrix, b.target.matrix  # type: ignore[union-attr]
        changed = [(r, c) for r, c in np.argwhere(Ta != Tb)]
        if not changed:
            print(f"  TP{i}: unchanged")
        for r, c in changed:
            name = "xyz"[r] if c == 3 else f"R[{r},{c}]"
            print(f"  TP{i}: {name} {Ta[r, c]:+.4f} -> {Tb[r, c]:+.4f} m")
    print(f"  stiffness: {before.stiffness} -> {after.stiffness}")
    return 0
