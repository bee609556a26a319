"""Reference answers built by hand for a paraphrase round (``eval/paraphrase/round*/answers_*.py``).

A suite's author writes, for every case whose expectation accepts an applied edit, the plan a
careful person would write, as a list of target poses edited with the small helpers here (``T``,
``s``, ``rm``, ``ins``, ...) and built node by node with :func:`build_plan`, never by a backend.
:func:`problems` then judges every answer with the suite's own checker: the answer must pass the
case's checks and the plan the request is applied to (the start after its ``before`` requests,
applied by hand too) must fail them. A check that a right answer fails, or that no change at all
passes, is a defect of the suite. Each round's script keeps only its data (the answers and the
``before`` edits), builds with :func:`cleaning_plan` or :func:`pouring_plan`, judges with
:func:`problems` (or :func:`all_problems`, with alternative answers) and calls :func:`main`.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any, Literal

import yaml

from replan.bt import BehaviorTree, SemanticLabel
from replan.bt.model import ExecTrajectory, Grasp, Holding, Node, ObjectPresent, Repeat, Sequence
from replan.bt.payload import Waypoint
from replan.catalog import Catalog
from replan.examples import example

from .expect import Context, ExpectationChecker
from .paraphrase import parse_paraphrase

TP = dict[str, Any]
"""One target pose: ip, v (vertical), a (angle, deg, about the task's axis), d (duration, s)."""

Answer = list[TP] | tuple[list[TP], dict[str, Any]]
"""A case's answer from the TPs it starts from: new TPs, or TPs and keyword arguments of the
script's ``build`` (a stiffness, a Repeat, a condition)."""

TL, TR, BL, BR = "top-left corner", "top-right corner", "bottom-left corner", "bottom-right corner"
BE, C = "bottom-edge mid point", "center"
TE, LE, RE = "top-edge mid point", "left-edge mid point", "right-edge mid point"
"""Short names of the tray's interaction points (the catalog's names) for the cleaning answers."""
L, R = "left rim", "right rim"
"""Short names of the glass's rims for the pouring answers (its centre is ``C`` too)."""

Guard = Literal["holding", "present"]
"""A condition before the TPs: ``holding`` the held object, or the reference object ``present``."""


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


def copies(tp: list[TP], a: int, b: int, n: int = 2) -> list[TP]:
    """TPs ``a``..``b`` (1-based) copied in place so that they run ``n`` times in a row."""
    return tp[:a - 1] + [dict(t) for _ in range(n) for t in tp[a - 1:b]] + tp[b:]


def build_plan(tp: list[TP], *, held: str, reference: str, axis: str, stiff: str = "medium",
               rep: tuple[int, int, int] | None = None, conditions: tuple[Node, ...] = (),
               release: bool = False) -> BehaviorTree:
    """The plan: grasp ``held``, the ``conditions``, the TPs relative to ``reference`` (``rep`` =
    (from, to, n): that block under Repeat n), and the release when ``release``."""
    def traj(part: list[TP]) -> ExecTrajectory:
        return ExecTrajectory(held, reference, stiff, tuple(  # type: ignore[arg-type]
            Waypoint(SemanticLabel(t["ip"], t["v"], axis, t["a"]), t["d"]) for t in part))  # type: ignore[arg-type]
    kids: list[Node] = [Grasp(held, "close"), *conditions]
    if rep:
        a, b, n = rep
        if tp[:a - 1]:
            kids.append(traj(tp[:a - 1]))
        kids.append(Repeat(children=(traj(tp[a - 1:b]),), num_cycles=n))
        if tp[b:]:
            kids.append(traj(tp[b:]))
    else:
        kids.append(traj(tp))
    if release:
        kids.append(Grasp(held, "open"))
    return BehaviorTree(Sequence(children=tuple(kids)))


def _conditions(guard: bool | Guard | None, held: str, reference: str) -> tuple[Node, ...]:
    """The condition nodes of ``guard`` (``True`` is ``holding``; ``None`` or ``False``: none)."""
    if guard is None or guard is False:
        return ()
    return {"holding": (Holding(held),), "present": (ObjectPresent(reference),)}["holding" if guard is True else guard]


def cleaning_plan(tp: list[TP], stiff: str = "medium", rep: tuple[int, int, int] | None = None,
                  guard: bool | Guard | None = None) -> BehaviorTree:
    """The cleaning plan: grasp the sponge, [a condition: ``guard`` holding the sponge or the tray
    present], the TPs relative to the tray (``rep`` = (from, to, n): that block under Repeat n),
    release the sponge."""
    return build_plan(tp, held="sponge", reference="tray", axis="turning", stiff=stiff, rep=rep,
                      conditions=_conditions(guard, "sponge", "tray"), release=True)


def pouring_plan(tp: list[TP], stiff: str = "medium", rep: tuple[int, int, int] | None = None,
                 guard: Guard | None = None) -> BehaviorTree:
    """The pouring plan: grasp the jug, [a condition: ``guard`` the glass present or holding the
    jug], the TPs relative to the glass (``rep`` = (from, to, n): that block under Repeat n)."""
    return build_plan(tp, held="jug", reference="glass", axis="tilting", stiff=stiff, rep=rep,
                      conditions=_conditions(guard, "jug", "glass"))


def problems(source: Path, prefix: str, answers: Mapping[str, Callable[[list[TP]], Answer]],
             before: Mapping[str, Callable[[list[TP]], list[TP]]],
             build: Callable[..., BehaviorTree], twin: bool = False) -> list[str]:
    """Every case of ``source`` whose reference answer fails its checks or whose start passes them
    (ids without ``prefix`` key ``answers`` and ``before``). ``twin``: judge the twin's checks
    (poured / spilled ml, collisions) in the digital twin, and count a check it could not judge as
    a failure; without it they are not judged."""
    suite = parse_paraphrase({"half": "dev", **yaml.safe_load(source.read_text(encoding="utf-8"))}, source)
    catalog = Catalog.builtin()
    twins: dict[str, Any] = {}
    physics: Any = None
    if twin:
        from .paraphrase_runner import TwinCache
        from .physics import TwinPhysics

        physics = TwinPhysics()
    out = []
    for case in suite.cases:
        key = case.id.removeprefix(prefix)
        if case.expect.must is not None:
            continue
        if key not in answers:
            out.append(f"{case.id}: no reference answer")
            continue
        ex = example(case.start, catalog)
        node = ex.sem.trajectories()[0][1]
        tp0 = [T(w.target.ip, w.target.vertical, w.target.angle_deg, w.duration_s)  # type: ignore[union-attr]
               for w in node.waypoints]
        start_tp = before.get(key, lambda t: t)(tp0)
        start = build(start_tp, node.stiffness)
        got = answers[key](start_tp)
        tp, kw = got if isinstance(got, tuple) else (got, {})
        plan = build(tp, **{"stiff": node.stiffness, **kw})
        judge: Any = (twins.setdefault(case.start, TwinCache(physics, ex, catalog, suite.task)) if twin
                      else (lambda sem: None))
        checker = ExpectationChecker(Context(catalog, ex.exe, ex.sem, start, suite.task, judge))
        verdict = checker.judge(case.expect, plan)
        unjudged = twin and any(c.passed is None for c in verdict.checks)
        if not verdict.passed or unjudged:
            out.append(f"{case.id}: the reference answer fails: {'; '.join(verdict.failed()) or 'not judged'}")
        if checker.judge(case.expect, start).passed:
            out.append(f"{case.id}: the unchanged start passes")
    return out


def all_problems(source: Path, prefix: str, answers: Mapping[str, Callable[[list[TP]], Answer]],
                 alternatives: Mapping[str, Callable[[list[TP]], Answer]],
                 before: Mapping[str, Callable[[list[TP]], list[TP]]],
                 build: Callable[..., BehaviorTree], twin: bool = False) -> list[str]:
    """:func:`problems` of the reference ``answers``, then each of the ``alternatives`` (a second
    right answer of a case) that fails its case's checks, marked ``alternative answer:``."""
    found = problems(source, prefix, answers, before, build, twin)
    others = problems(source, prefix, alternatives, before, build, twin)
    return found + [f"alternative answer: {p}" for p in others if "the reference answer fails" in p]


def main(found: list[str], answers: Mapping[str, Callable[[list[TP]], Answer]]) -> None:
    """Print the problems (or that every answer passes) and exit 1 when there are any."""
    print("\n".join(found) or f"{len(answers)} reference answers pass their checks; no start plan does")
    sys.exit(1 if found else 0)


__all__ = ["BE", "BL", "BR", "LE", "RE", "TE", "TL", "TP", "TR", "Answer", "C", "Guard", "L", "R", "T", "all_problems",
           "build_plan", "cleaning_plan", "copies", "durations", "ins", "main", "perm", "pouring_plan", "problems",
           "rm", "s", "touch"]
