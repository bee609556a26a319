"""Reference answers for round 4 of the cleaning paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/cleaning.yaml``; do not read it while building or tuning a
reader.

For every case whose expectation accepts an applied edit, the plan a careful person would write
(built here node by node from the start plan's labels, not by any backend) must pass the case's
checks, and the plan the request is applied to (the start after its ``before`` requests, also
applied by hand here) must fail them. This checks the expectations themselves: a check that a
right answer fails, or that no change at all passes, is a defect of the suite.

    PYTHONPATH=src python eval/paraphrase/round4/answers_cleaning.py
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from replan.bt import BehaviorTree, SemanticLabel
from replan.bt.model import ExecTrajectory, Grasp, Holding, Node, Repeat, Sequence
from replan.bt.payload import Waypoint
from replan.catalog import Catalog
from replan.eval.expect import Context, ExpectationChecker
from replan.eval.paraphrase import parse_paraphrase
from replan.examples import example

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "all-cleaning.yaml"
TL, TR, BL, BR = "top-left corner", "top-right corner", "bottom-left corner", "bottom-right corner"
BE, C = "bottom-edge mid point", "center"
TE, LE, RE = "top-edge mid point", "left-edge mid point", "right-edge mid point"

TP = dict[str, Any]
"""One target pose: ip, v (vertical), a (turning angle, deg), d (duration, s)."""


def T(ip: str, v: str = "above", a: int = 0, d: float = 2.0) -> TP:
    return {"ip": ip, "v": v, "a": a, "d": d}


def s(tp: list[TP], k: int, **kw: Any) -> list[TP]:
    """Set components of the 1-based TP ``k``."""
    out = [dict(t) for t in tp]
    out[k - 1].update(kw)
    return out


def rm(tp: list[TP], *ks: int) -> list[TP]:
    return [t for i, t in enumerate(tp, 1) if i not in ks]


def ins(tp: list[TP], pos: int, t: TP) -> list[TP]:
    out = list(tp)
    out.insert(pos - 1, t)
    return out


def touch(tp: list[TP], *ks: int) -> list[TP]:
    for k in ks:
        tp = s(tp, k, v="touching")
    return tp


def perm(tp: list[TP], order: list[int]) -> list[TP]:
    return [dict(tp[i - 1]) for i in order]


def durations(tp: list[TP], f: Callable[[float], float]) -> list[TP]:
    return [dict(t, d=f(t["d"])) for t in tp]


def build(tp: list[TP], stiff: str = "medium", rep: tuple[int, int, int] | None = None,
          guard: bool = False) -> BehaviorTree:
    """The plan: grasp, [Holding], the TPs (``rep`` = (from, to, n): that block under Repeat n), release."""
    def traj(part: list[TP]) -> ExecTrajectory:
        return ExecTrajectory("sponge", "tray", stiff, tuple(  # type: ignore[arg-type]
            Waypoint(SemanticLabel(t["ip"], t["v"], "turning", t["a"]), t["d"]) for t in part))
    kids: list[Node] = [Grasp("sponge", "close")]
    if guard:
        kids.append(Holding("sponge"))
    if rep:
        a, b, n = rep
        if tp[:a - 1]:
            kids.append(traj(tp[:a - 1]))
        kids.append(Repeat(children=(traj(tp[a - 1:b]),), num_cycles=n))
        if tp[b:]:
            kids.append(traj(tp[b:]))
    else:
        kids.append(traj(tp))
    kids.append(Grasp("sponge", "open"))
    return BehaviorTree(Sequence(children=tuple(kids)))


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "relative-03": lambda t: s(t, 4, ip=BL),
    "relative-06": lambda t: [*t, T(BR, "touching")],
    "relative-09": lambda t: [*t, T(C)],
    "complaints-05": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-03": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-10": lambda t: touch(t, 2, 3, 4, 5),
}
"""The ``before`` requests, applied by hand: the plan each case starts from."""

Answer = list[TP] | tuple[list[TP], dict[str, Any]]
ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    "typos-01": lambda t: (t, {"stiff": "high"}),
    "typos-02": lambda t: perm(t, [1, 2, 3, 5, 4]),
    "typos-03": lambda t: rm(t, 2),
    "typos-04": lambda t: touch(t, 1, 2, 3, 4, 5),
    "typos-05": lambda t: s(t, 3, a=0),
    "typos-06": lambda t: s(t, 1, d=1.0),
    "typos-07": lambda t: [*t, T(BE, "touching")],
    "typos-08": lambda t: (t, {"stiff": "low"}),
    "typos-09": lambda t: s(t, 5, ip=BR),
    "typos-10": lambda t: durations(t, lambda d: d * 0.75),
    "speech-01": lambda t: touch(t, 5),
    "speech-02": lambda t: rm(t, 3),
    "speech-03": lambda t: (t, {"stiff": "low"}),
    "speech-04": lambda t: s(t, 4, d=3.0),
    "speech-05": lambda t: ins(t, 4, T(C, "touching")),
    "speech-06": lambda t: s(t, 1, d=1.2),
    "speech-07": lambda t: s(t, 2, a=-90),
    "speech-08": lambda t: s(t, 2, ip=BR),
    "speech-09": lambda t: touch(t, 2, 3, 4, 5),
    "speech-10": lambda t: s(t, 5, v="above"),
    "number-words-01": lambda t: s(t, 5, d=2.5),
    "number-words-02": lambda t: s(t, 3, a=30),
    "number-words-03": lambda t: s(t, 2, d=1.5),
    "number-words-04": lambda t: rm(t, 4, 5),
    "number-words-05": lambda t: s(t, 4, ip=BR),
    "number-words-06": lambda t: durations(t, lambda d: 3.0),
    "number-words-07": lambda t: perm(t, [3, 2, 1, 4, 5]),
    "number-words-08": lambda t: s(t, 1, a=-60),
    "number-words-09": lambda t: s(t, 5, d=0.5),
    "number-words-10": lambda t: [*t, T(BL, "touching")],
    "negation-01": lambda t: touch(t, 3),
    "negation-02": lambda t: s(t, 4, a=0),
    "negation-03": lambda t: touch(t, 2),
    "negation-04": lambda t: (t, {"stiff": "low"}),
    "negation-05": lambda t: touch(t, 4),
    "negation-06": lambda t: rm(t, 3),
    "negation-07": lambda t: rm(t, 1),
    "negation-08": lambda t: s(t, 3, d=3.0),
    "negation-09": lambda t: s(t, 4, ip=RE),
    "negation-10": lambda t: [dict(x, a=0) for x in t],
    "relative-01": lambda t: s(t, 2, d=2.5),
    "relative-02": lambda t: touch(t, 4),
    "relative-03": lambda t: touch(t, 4),
    "relative-04": lambda t: s(t, 2, d=2.0),
    "relative-05": lambda t: touch(t, 2),
    "relative-06": lambda t: [*t, T(TR, "touching")],
    "relative-07": lambda t: s(t, 5, a=0),
    "relative-08": lambda t: touch(t, 3),
    "relative-09": lambda t: s(t, 6, d=3.0),
    "relative-10": lambda t: s(t, 4, ip=BL),
    "two-intents-01": lambda t: s(touch(t, 3), 5, a=45),
    "two-intents-02": lambda t: (s(t, 2, d=3.0), {"stiff": "low"}),
    "two-intents-03": lambda t: s(rm(t, 5), 1, d=3.0),
    "two-intents-04": lambda t: s(s(t, 3, d=1.2), 5, d=2.4),
    "two-intents-05": lambda t: s(s(t, 4, ip=BL), 5, ip=BR),
    "two-intents-06": lambda t: (touch(t, 3, 5), {"stiff": "low"}),
    "two-intents-07": lambda t: [*s(t, 2, a=0), T(C)],
    "two-intents-08": lambda t: s(t, 1, ip=TR, d=1.0),
    "two-intents-09": lambda t: touch(perm(t, [2, 1, 3, 4, 5]), 3),
    "two-intents-10": lambda t: ins(touch(t, 4), 5, T(BR)),
    "politeness-01": lambda t: s(t, 2, d=2.0),
    "politeness-02": lambda t: (t, {"stiff": "low"}),
    "politeness-03": lambda t: touch(t, 3),
    "politeness-04": lambda t: s(t, 5, ip=BE),
    "politeness-05": lambda t: [*t, T(C)],
    "politeness-06": lambda t: s(s(t, 2, d=2.0), 4, d=2.0),
    "politeness-07": lambda t: s(t, 5, a=-45),
    "politeness-08": lambda t: touch(t, 4),
    "politeness-09": lambda t: durations(t, lambda d: d * 0.8),
    "politeness-10": lambda t: s(t, 5, d=2.8),
    "complaints-01": lambda t: touch(t, 3),
    "complaints-02": lambda t: touch(t, 2, 3, 4, 5),
    "complaints-03": lambda t: s(t, 2, d=3.0),
    "complaints-04": lambda t: s(t, 1, d=1.0),
    "complaints-05": lambda t: [*t, T(BR, "touching")],
    "complaints-06": lambda t: touch(t, 5),
    "complaints-07": lambda t: s(t, 2, d=2.5),
    "complaints-08": lambda t: s(t, 3, ip=BR),
    "complaints-09": lambda t: s(t, 4, a=15),
    "complaints-10": lambda t: (t, {"stiff": "high"}),
    "quantities-01": lambda t: s(t, 3, d=2.75),
    "quantities-02": lambda t: s(t, 2, d=1.1),
    "quantities-03": lambda t: s(t, 4, a=65),
    "quantities-04": lambda t: durations(t, lambda d: round(d - 0.4, 2)),
    "quantities-05": lambda t: durations(t, lambda d: d * 8.0 / 9.5),
    "quantities-06": lambda t: s(t, 5, d=2.05),
    "quantities-07": lambda t: s(t, 2, d=3.0),
    "quantities-08": lambda t: s(t, 1, d=1.4),
    "quantities-09": lambda t: s(t, 5, a=60),
    "quantities-10": lambda t: s(s(s(t, 3, d=1.5), 4, d=1.5), 5, d=1.5),
    "path-edits-01": lambda t: perm(t, [5, 4, 3, 2, 1]),
    "path-edits-02": lambda t: ins(t, 4, T(BL, "touching")),
    "path-edits-03": lambda t: ins(t, 4, T(BR)),
    "path-edits-04": lambda t: [T(C), *t],
    "path-edits-05": lambda t: perm(t, [2, 1, 3, 4, 5]),
    "path-edits-06": lambda t: [*rm(t, 4, 5), T(BR)],
    "path-edits-07": lambda t: ins(t, 3, T(BE, "touching")),
    "path-edits-08": lambda t: [*t, T(TL)],
    "path-edits-09": lambda t: rm(t, 2, 3, 4),
    "path-edits-10": lambda t: ins(t, 5, dict(t[3])),
    "repetition-01": lambda t: (t, {"rep": (1, 5, 2)}),
    "repetition-02": lambda t: (t, {"rep": (3, 5, 3)}),
    "repetition-03": lambda t: (t, {"rep": (2, 5, 2)}),
    "repetition-04": lambda t: (t, {"guard": True}),
    "repetition-05": lambda t: (t, {"rep": (3, 4, 4)}),
    "repetition-06": lambda t: (t, {"rep": (2, 3, 2)}),
    "repetition-07": lambda t: (t, {"rep": (2, 5, 10)}),
    "repetition-08": lambda t: [*t, *(dict(x) for x in t[3:5])],
    "repetition-09": lambda t: [*t, dict(t[4]), dict(t[4])],
    "repetition-10": lambda t: (t, {"rep": (2, 5, 3)}),
}
"""The reference answer of each case that accepts an applied edit (id without ``clean-r4-``)."""
def problems(source: Path = SOURCE) -> list[str]:
    """Every case whose reference answer fails its checks or whose start passes them."""
    suite = parse_paraphrase(yaml.safe_load(source.read_text(encoding="utf-8")), source)
    catalog = Catalog.builtin()
    out = []
    for case in suite.cases:
        key = case.id.removeprefix("clean-r4-")
        if case.expect.must is not None:
            continue
        if key not in ANSWERS:
            out.append(f"{case.id}: no reference answer")
            continue
        ex = example(case.start, catalog)
        node = ex.sem.trajectories()[0][1]
        tp0 = [T(w.target.ip, w.target.vertical, w.target.angle_deg, w.duration_s) for w in node.waypoints]
        start_tp = BEFORE.get(key, lambda t: t)(tp0)
        start = build(start_tp, node.stiffness)
        got = ANSWERS[key](start_tp)
        tp, kw = got if isinstance(got, tuple) else (got, {})
        plan = build(tp, **{"stiff": node.stiffness, **kw})
        checker = ExpectationChecker(Context(catalog, ex.exe, ex.sem, start, "cleaning", lambda sem: None))
        verdict = checker.judge(case.expect, plan)
        if not verdict.passed:
            out.append(f"{case.id}: the reference answer fails: {'; '.join(verdict.failed())}")
        if checker.judge(case.expect, start).passed:
            out.append(f"{case.id}: the unchanged start passes")
    return out


def main() -> None:
    found = problems()
    print("\n".join(found) or f"{len(ANSWERS)} reference answers pass their checks; no start plan does")
    sys.exit(1 if found else 0)


if __name__ == "__main__":
    main()
