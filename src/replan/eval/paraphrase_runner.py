"""Running the paraphrase suite: every case from its start plan, through its ``before`` requests,
then its request, classified into one of six classes (docs/evaluation.md).

- ``correct``: the outcome is one the expectation accepts (an applied plan that passes the
  checks, or a question / refusal the expectation names);
- ``asked`` / ``refused``: a question or a refusal the expectation does not name (honest, not right);
- ``silently wrong``: applied, but the expectation fails (or it wanted a question or a refusal);
- ``not applied``: the backend failed with an error, the plan stays;
- ``not applied (precondition)``: a ``before`` request was not applied, so the case was not run
  (one the refiner only asks to confirm, "apply it anyway?", is confirmed, as its author would).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from enum import StrEnum
from typing import Any

from tqdm import tqdm

from replan.bt import BehaviorTree, dumps
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.examples import Example, example
from replan.pipeline.plan_check import plan_check_for
from replan.refine.backend import Backend, OutcomeKind
from replan.refine.check import ANYWAY
from replan.refine.refiner import RefineOutcome, Refiner
from replan.semantic import decode

from .expect import Context, ExpectationChecker
from .judges import Verdict
from .paraphrase import Category, Expectation, ParaphraseCase, ParaphraseSuite
from .physics import PhysicsJudge, PhysicsResult
from .spec import EvalError


class CaseClass(StrEnum):
    CORRECT = "correct"
    ASKED = "asked"
    REFUSED = "refused"
    SILENTLY_WRONG = "silently wrong"
    NOT_APPLIED = "not applied"
    PRECONDITION = "not applied (precondition)"


CLASSES: tuple[CaseClass, ...] = tuple(CaseClass)


@dataclass(frozen=True)
class CaseResult:
    case: str
    category: str
    text: str
    before: tuple[str, ...]
    outcome: str
    """The request's outcome kind (applied, question, refused, failed), or that of the first
    ``before`` request that was not applied."""
    result: CaseClass
    accepts: tuple[str, ...]
    verdict: Verdict | None
    question: str | None = None
    refusal: str | None = None
    error: str | None = None
    messages: tuple[str, ...] = ()
    not_understood: tuple[str, ...] = ()
    elapsed_s: float = 0.0


@dataclass(frozen=True)
class ParaphraseRun:
    name: str
    task: str
    half: str
    backend: str
    physics: str
    cases: tuple[CaseResult, ...]
    elapsed_s: float = 0.0
    summary: dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def classify(expect: Expectation, kind: OutcomeKind, verdict: Verdict | None) -> CaseClass:
    """The class of one outcome; ``verdict`` is the applied plan's (None when not applied)."""
    if kind.value in expect.accepts:
        if kind is OutcomeKind.APPLIED:
            return CaseClass.CORRECT if verdict is not None and verdict.passed else CaseClass.SILENTLY_WRONG
        return CaseClass.CORRECT
    return {OutcomeKind.APPLIED: CaseClass.SILENTLY_WRONG, OutcomeKind.QUESTION: CaseClass.ASKED,
            OutcomeKind.REFUSED: CaseClass.REFUSED, OutcomeKind.FAILED: CaseClass.NOT_APPLIED}[kind]


def summarize_cases(cases: tuple[CaseResult, ...]) -> dict[str, Any]:
    """Counts per category and overall: ``{"categories": {cat: {class: n, "cases": n}}, "overall": ...}``."""
    def tally(rows: list[CaseResult]) -> dict[str, int]:
        out = {c.value: sum(r.result is c for r in rows) for c in CLASSES}
        out["cases"] = len(rows)
        return out

    cats = {c.value: tally([r for r in cases if r.category == c.value]) for c in Category
            if any(r.category == c.value for r in cases)}
    overall = tally(list(cases))
    n = max(overall["cases"], 1)
    return {"categories": cats, "overall": overall,
            "correct_pct": round(100 * overall["correct"] / n, 1),
            "silently_wrong_pct": round(100 * overall["silently wrong"] / n, 1)}


class TwinCache:
    """The physics judge on SemBTs of one start plan, each plan simulated once. Returns None when
    the judge measures nothing (no twin); a plan the twin cannot run raises :class:`EvalError`."""

    def __init__(self, physics: PhysicsJudge, start: Example, catalog: Catalog, task: str) -> None:
        self.physics, self.start, self.catalog, self.task = physics, start, catalog, task
        self._cache: dict[str, PhysicsResult | str | None] = {}

    def __call__(self, sem: BehaviorTree) -> PhysicsResult | None:
        key = dumps(sem)
        if key not in self._cache:
            try:
                exe = decode(sem, self.start.exe, self.catalog, vision_sem=self.start.sem)
                self._cache[key] = self.physics.measure(exe, self.catalog, self.task)
            except ReplanError as exc:
                self._cache[key] = f"the twin cannot run this plan: {exc}"
        found = self._cache[key]
        if isinstance(found, str):
            raise EvalError(found)
        return found


def run_case(case: ParaphraseCase, backend: Backend, catalog: Catalog, physics: PhysicsJudge, task: str, *,
             send_history: bool = False, starts: dict[str, tuple[Example, TwinCache]] | None = None) -> CaseResult:
    """Run one case and classify its outcome. ``starts`` caches start plans and twin runs."""
    starts = {} if starts is None else starts
    if case.start not in starts:
        ex = example(case.start, catalog)
        starts[case.start] = (ex, TwinCache(physics, ex, catalog, task))
    start, twin = starts[case.start]
    refiner = Refiner(backend, catalog, vision_exe=start.exe, vision_sem=start.sem, send_history=send_history,
                      check=plan_check_for(start.exe, catalog))  # the check users get (replan refine, chat, web)
    t0 = time.perf_counter()
    sem, done = start.sem, list[str]()
    for text in case.before:
        pre = refiner.refine(sem, text, done)
        confirm = f"{text} {ANYWAY}"
        if pre.kind is OutcomeKind.QUESTION and pre.question is not None and confirm in pre.question.alternatives:
            pre = refiner.refine(sem, confirm, done)  # the case's author said it: "apply it anyway"
        if pre.kind is not OutcomeKind.APPLIED:
            return CaseResult(case.id, case.category.value, case.text, case.before, pre.kind.value,
                              CaseClass.PRECONDITION, tuple(sorted(case.expect.accepts)), None,
                              error=f"precondition '{text}' not applied: {_why(pre)}",
                              elapsed_s=time.perf_counter() - t0)
        sem = pre.tree
        done.append(text)
    outcome = refiner.refine(sem, case.text, done)
    verdict = None
    if outcome.kind is OutcomeKind.APPLIED and case.expect.must is None:
        ctx = Context(catalog, start.exe, start.sem, sem, task, twin)
        verdict = ExpectationChecker(ctx).judge(case.expect, outcome.tree)
    return CaseResult(
        case.id, case.category.value, case.text, case.before, outcome.kind.value,
        classify(case.expect, outcome.kind, verdict), tuple(sorted(case.expect.accepts)), verdict,
        question=outcome.question.text if outcome.question else None,
        refusal=outcome.refusal.text if outcome.refusal else None,
        error=outcome.error, messages=outcome.messages, not_understood=outcome.not_understood,
        elapsed_s=time.perf_counter() - t0)


def _why(outcome: RefineOutcome) -> str:
    if outcome.question is not None:
        return f"asked '{outcome.question.text}'"
    if outcome.refusal is not None:
        return f"refused: {outcome.refusal.text}"
    return outcome.error or outcome.kind.value


def run_paraphrase(
    suite: ParaphraseSuite,
    backend: Backend,
    catalog: Catalog,
    physics: PhysicsJudge,
    *,
    send_history: bool = False,
    progress: bool | None = None,
    on_result: Callable[[CaseResult], None] | None = None,
) -> ParaphraseRun:
    """Run every case of a paraphrase file with ``backend`` and classify the outcomes."""
    starts: dict[str, tuple[Example, TwinCache]] = {}
    bar = tqdm(total=len(suite.cases), desc=suite.name, unit="case",
               disable=None if progress is None else not progress, leave=False)
    t0 = time.perf_counter()
    results = []
    try:
        for case in suite.cases:
            results.append(run_case(case, backend, catalog, physics, suite.task, send_history=send_history,
                                    starts=starts))
            if on_result:
                on_result(results[-1])
            bar.update(1)
    finally:
        bar.close()
    cases = tuple(results)
    return ParaphraseRun(suite.name, suite.task, suite.half, backend.name, physics.name, cases,
                         time.perf_counter() - t0, summarize_cases(cases))


__all__ = ["CLASSES", "CaseClass", "CaseResult", "ParaphraseRun", "TwinCache", "classify", "run_case", "run_paraphrase",
           "summarize_cases"]
