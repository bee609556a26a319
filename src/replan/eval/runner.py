"""Running an evaluation file: every case from its start plan, through its requests, then judged.

A user study runs each subject's requests in order from the start plan, each request on the plan
the previous one left (a failed request leaves the plan as it was, as undo did for the paper's
subjects). Independent cases (Table I) each start from the start plan. The users' own ratings
cannot be replayed, so each request gets an automatic rating with the paper's three levels:
``satisfied`` (applied, every part understood), ``partly`` (applied, some part not understood),
``not`` (not applied: an error, or nothing changed).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from typing import Any

from tqdm import tqdm

from replan.bt import BehaviorTree, dumps
from replan.catalog import Catalog
from replan.examples import example
from replan.pipeline.plan_check import plan_check_for
from replan.refine.backend import Backend
from replan.refine.refiner import RefineOutcome, Refiner

from .judges import CleaningJudge, PouringJudge, Verdict
from .physics import PhysicsJudge
from .report import summarize
from .spec import Suite


@dataclass(frozen=True)
class RequestResult:
    case: str
    index: int
    text: str
    applied: bool
    rating: str
    error: str | None
    messages: tuple[str, ...]
    repairs: tuple[str, ...]
    not_understood: tuple[str, ...]
    elapsed_s: float
    verdict: Verdict | None = None
    """Pouring cases: the judged result; user study: the plan after this request, without physics."""
    paper_ok: bool | None = None
    intent: str | None = None


@dataclass(frozen=True)
class SubjectResult:
    id: str
    naive: bool
    requests: tuple[RequestResult, ...]
    final: Verdict
    final_plan: str


@dataclass(frozen=True)
class SuiteResult:
    name: str
    task: str
    backend: str
    physics: str
    start_plan: str
    subjects: tuple[SubjectResult, ...] = ()
    cases: tuple[RequestResult, ...] = ()
    elapsed_s: float = 0.0
    summary: dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def rating_of(outcome: RefineOutcome) -> str:
    if not outcome.success:
        return "not"
    return "partly" if outcome.not_understood else "satisfied"


def _result(case: str, index: int, outcome: RefineOutcome, elapsed_s: float, **extra: Any) -> RequestResult:
    return RequestResult(case, index, outcome.request, outcome.success, rating_of(outcome), outcome.error,
                         outcome.messages, outcome.repairs, outcome.not_understood, elapsed_s, **extra)


def _timed(refiner: Refiner, sem: BehaviorTree, text: str, history: list[str]) -> tuple[RefineOutcome, float]:
    t0 = time.perf_counter()
    outcome = refiner.refine(sem, text, history)
    return outcome, time.perf_counter() - t0


def run_suite(
    suite: Suite,
    backend: Backend,
    catalog: Catalog,
    physics: PhysicsJudge,
    *,
    send_history: bool = False,
    progress: bool | None = None,
    on_result: Callable[[RequestResult], None] | None = None,
) -> SuiteResult:
    """Run every case of ``suite`` with ``backend`` and judge the final plans.

    ``progress``: a tqdm bar on stderr (None: only on a terminal)."""
    start = example(suite.example_name, catalog)
    refiner = Refiner(backend, catalog, vision_exe=start.exe, vision_sem=start.sem, send_history=send_history,
                      check=plan_check_for(start.exe, catalog))  # the check users get (replan refine, chat, web)
    total = sum(len(s.requests) for s in suite.subjects) + len(suite.requests)
    bar = tqdm(total=total, desc=suite.name, unit="request", disable=None if progress is None else not progress,
               leave=False)
    t0 = time.perf_counter()
    subjects: list[SubjectResult] = []
    cases: list[RequestResult] = []
    try:
        if suite.subjects:
            judge = CleaningJudge(catalog, start.exe, physics)
            for subject in suite.subjects:
                sem = start.sem
                done: list[str] = []
                results: list[RequestResult] = []
                for k, text in enumerate(subject.requests, start=1):
                    outcome, dt = _timed(refiner, sem, text, done)
                    sem = outcome.tree
                    if outcome.success:
                        done.append(text)
                    results.append(_result(f"S{subject.id}", k, outcome, dt,
                                           verdict=judge.judge(sem, with_physics=False)))
                    if on_result:
                        on_result(results[-1])
                    bar.update(1)
                subjects.append(SubjectResult(str(subject.id), subject.naive, tuple(results), judge.judge(sem),
                                              dumps(sem)))
        else:
            pjudge = PouringJudge(catalog, start.exe, physics)
            for case in suite.requests:
                outcome, dt = _timed(refiner, start.sem, case.text, [])
                result = _result(case.id, 1, outcome, dt, verdict=pjudge.judge(outcome.tree, case.intent),
                                 paper_ok=case.paper_ok, intent=case.intent)
                cases.append(result)
                if on_result:
                    on_result(result)
                bar.update(1)
    finally:
        bar.close()
    run = SuiteResult(suite.name, suite.task, backend.name, physics.name, suite.start_plan, tuple(subjects),
                      tuple(cases), time.perf_counter() - t0)
    return replace(run, summary=summarize(run))


__all__ = ["RequestResult", "SubjectResult", "SuiteResult", "rating_of", "run_suite"]
