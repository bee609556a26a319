"""What the offline interpreter's own-sentence tests (tests/test_interp_*.py) share: the example
plans they start from (with what each holds, from ``replan examples``), and small helpers that run
one request, or several in one refiner session, and read steps back.

Expectations in those tests come from the start plans' labels, durations and stiffness and from
what each sentence plainly asks, never from the interpreter."""

from __future__ import annotations

from replan.bt import BehaviorTree, SemanticLabel
from replan.bt.model import ExecTrajectory
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.backend import InterpreterAdapter, OutcomeKind
from replan.refine.interpreter import InterpreterBackend
from replan.refine.interpreter.backend import Interpretation
from replan.refine.refiner import RefineOutcome, Refiner

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()
VISION = "cleaning-vision"
"""1 right-edge above 2 s; 2 bottom-left above 2.2 s; 3 center below 1.6 s; 4 left-edge above 1.6 s;
5 top-edge below 1.8 s; all turning 0; stiffness medium."""
STUDY = "cleaning-user-study"
"""1 top-left 0° 2 s; 2 top-left 45° 1.5 s; 3 top-right -45° 2 s; 4 left-edge 45° 2 s; 5 right-edge
90° 2 s; all above; stiffness medium."""
POUR = "pouring-correct"
"""1 left rim 0° 2.5 s; 2 right rim -45° 2 s; 3 right rim -90° 2 s; 4 left rim 0° 2.5 s; all above."""
POUR_VISION = "pouring-vision"
"""1 left rim above 0° 2.5 s; 2 right rim below -45° 2 s (where the jug hits the glass); 3 right rim
above -90° 2 s; stiffness medium."""


def start_plan(plan: str) -> BehaviorTree:
    return example(plan, CAT).sem


def trajectory(tree: BehaviorTree) -> ExecTrajectory:
    """The plan's first trajectory (the example plans have one)."""
    return tree.trajectories()[0][1]


def labels(tree: BehaviorTree) -> list[SemanticLabel]:
    """The steps' labels; fails on a numeric plan."""
    out = [w.target for w in trajectory(tree).waypoints]
    assert all(isinstance(t, SemanticLabel) for t in out), out
    return out  # type: ignore[return-value]


def durations(tree: BehaviorTree) -> list[float]:
    return [round(w.duration_s, 3) for w in trajectory(tree).waypoints]


def changed(start: BehaviorTree, out: BehaviorTree) -> set[int]:
    """Steps (1-based) whose label or duration differ; both plans must have the same steps."""
    a = list(zip(labels(start), durations(start), strict=True))
    b = list(zip(labels(out), durations(out), strict=True))
    assert len(a) == len(b)
    return {k for k, (x, y) in enumerate(zip(a, b, strict=True), start=1) if x != y}


def only_changed(start: BehaviorTree, out: BehaviorTree, steps: set[int]) -> bool:
    """Nothing outside ``steps`` changed (a step newly touching may lower the stiffness: the contact
    task's compliant arm)."""
    touch = any(a.vertical != "touching" and b.vertical == "touching"
                for a, b in zip(labels(start), labels(out), strict=False))
    stiff_before, stiff_after = trajectory(start).stiffness, trajectory(out).stiffness
    return (len(labels(start)) == len(labels(out)) and changed(start, out) <= set(steps)
            and (stiff_before == stiff_after or (touch and stiff_after == "low")))


def interpret(plan: str, text: str) -> tuple[BehaviorTree, Interpretation]:
    """The start plan and the interpreter's reading of ``text`` on it."""
    start = start_plan(plan)
    return start, BACKEND.refine(start, text, CAT)


def applied(plan: str, text: str) -> tuple[BehaviorTree, BehaviorTree]:
    """(start plan, plan after ``text``); fails unless the request was applied without a question."""
    start, r = interpret(plan, text)
    assert r.question is None and r.refusal is None and r.edits, (r.question, r.refusal, r.not_understood)
    return start, r.tree


def asked(plan: str, text: str) -> Interpretation:
    """The reading of ``text``; fails unless it is a question with no edit."""
    _, r = interpret(plan, text)
    assert r.question is not None and not r.edits, (r.edits, r.refusal)
    return r


def refused(plan: str, text: str) -> Interpretation:
    """The reading of ``text``; fails unless it is a refusal with no edit."""
    _, r = interpret(plan, text)
    assert r.refusal is not None and not r.edits, (r.edits, r.question)
    return r


def session(plan: str, *requests: str) -> tuple[BehaviorTree, BehaviorTree]:
    """``requests`` in one refiner session; returns (start plan, plan after the last one)."""
    start = start_plan(plan)
    r = Refiner(InterpreterAdapter(), CAT)
    sem = start
    for text in requests:
        out = r.refine(sem, text)
        assert out.kind is OutcomeKind.APPLIED, out.error
        sem = out.tree
    return start, sem


def session_outcome(plan: str, *requests: str) -> tuple[BehaviorTree, BehaviorTree, RefineOutcome]:
    """``requests`` in one refiner session, each told the ones before it: the start plan, the plan
    before the last request, and the last request's outcome; every request before the last must apply."""
    start = start_plan(plan)
    refiner, tree, done = Refiner(InterpreterAdapter(), CAT), start, list[str]()
    for text in requests[:-1]:
        out = refiner.refine(tree, text, done)
        assert out.kind is OutcomeKind.APPLIED, (text, out.error)
        tree = out.tree
        done.append(text)
    return start, tree, refiner.refine(tree, requests[-1], done)


def applied_in_session(plan: str, *requests: str) -> tuple[BehaviorTree, BehaviorTree]:
    """(start plan, plan after the last request) of :func:`session_outcome`; fails unless the last
    request was applied."""
    start, _, out = session_outcome(plan, *requests)
    assert out.kind is OutcomeKind.APPLIED, (requests[-1], out.error, out.messages)
    return start, out.tree


def not_applied_in_session(plan: str, *requests: str) -> RefineOutcome:
    """The last request's outcome in :func:`session_outcome`; fails if it was applied or changed the plan."""
    _, before, out = session_outcome(plan, *requests)
    assert out.kind is not OutcomeKind.APPLIED and out.tree == before, (requests[-1], out.messages)
    return out


def steps(tree: BehaviorTree) -> list[tuple[SemanticLabel, float]]:
    """Each step's (label, duration [s], to 1 ms)."""
    return list(zip(labels(tree), durations(tree), strict=True))


def repeated(start: BehaviorTree, lo: int, hi: int, more: int, at: int | None = None) -> list[
        tuple[SemanticLabel, float]]:
    """The :func:`steps` of ``start`` with steps lo..hi (1-based) copied ``more`` times, the copies at
    position ``at`` (default: right after step hi)."""
    out = steps(start)
    at = hi + 1 if at is None else at
    return out[:at - 1] + out[lo - 1:hi] * more + out[at - 1:]
