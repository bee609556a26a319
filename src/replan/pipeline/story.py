"""One task of the paper's story, end to end: video -> exeBT_0 -> SemBT_0 -> twin (FAIL) ->
requests in plain words (offline interpreter) -> SemBT_N -> exeBT_N -> twin (PASS).

Every intermediate artifact is kept in a :class:`TaskRun` so callers can print, save or show it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.demos.generate import DemoFiles, default_demo
from replan.perception import load_camera
from replan.planning.extract import ExtractionResult, extract
from replan.refine.backend import default_registry
from replan.refine.diff import diff_plans
from replan.refine.refiner import RefineOutcome, Refiner
from replan.semantic import encode
from replan.sim import ExecutionTrace, Report, evaluate, simulate

ProgressFactory = Callable[[str], Callable[[str, float], None]]
"""Given a title, a callback (stage, fraction done) for a progress display."""

PILOT_REQUESTS: dict[str, tuple[str, ...]] = {
    # The paper's pilot study (section IV-A): what the researcher asked, in our own words.
    "cleaning": (
        "The task is to clean the tray with the sponge.",
        "Now clean the right side of the tray as well.",
    ),
    "pouring": (
        "Pour the water without touching the glass.",
        "Tilt the jug back when you have finished pouring.",
        "Please pour less water.",
    ),
}
TASKS = tuple(PILOT_REQUESTS)


@dataclass(frozen=True)
class Step:
    """One refinement: the request, the outcome, and the diff in words."""

    request: str
    outcome: RefineOutcome
    diff_text: str


@dataclass(frozen=True, eq=False)
class TaskRun:
    task: str
    demo: DemoFiles
    extraction: ExtractionResult
    sem0: BehaviorTree
    before: tuple[Report, ExecutionTrace]
    steps: tuple[Step, ...]
    sem_n: BehaviorTree
    exe_n: BehaviorTree
    after: tuple[Report, ExecutionTrace]

    @property
    def as_in_the_paper(self) -> bool:
        """The vision plan fails and the refined plan passes."""
        return (not self.before[0].passed) and self.after[0].passed and all(s.outcome.success for s in self.steps)


def _verify(plan: BehaviorTree, catalog: Catalog) -> tuple[Report, ExecutionTrace]:
    trace = simulate(plan, catalog)
    return evaluate(trace), trace


def run_task(
    task: str,
    catalog: Catalog,
    requests: Sequence[str] | None = None,
    backend: str = "interpreter",
    progress: ProgressFactory | None = None,
    on_step: Callable[[str, object], None] | None = None,
) -> TaskRun:
    """Run the story of ``task`` (``cleaning`` or ``pouring``) on its bundled demonstration."""
    def say(what: str, value: object) -> None:
        if on_step is not None:
            on_step(what, value)

    demo = default_demo(task)
    say("demo", demo)
    callback = progress(f"{task}: extracting the plan from the video") if progress else None
    extraction = extract(demo.video, catalog, camera=load_camera(demo.camera_yaml), progress=callback)
    exe0 = extraction.exe
    say("exe0", extraction)
    sem0 = encode(exe0, catalog)
    say("sem0", sem0)
    before = _verify(exe0, catalog)
    say("before", before[0])
    refiner = Refiner(default_registry().create(backend), catalog, vision_exe=exe0, vision_sem=sem0)
    sem = sem0
    exe_n = exe0
    steps: list[Step] = []
    for request in requests if requests is not None else PILOT_REQUESTS[task]:
        outcome = refiner.refine(sem, request, [s.request for s in steps])
        step = Step(request, outcome, diff_plans(sem, outcome.tree).text() if outcome.success else "")
        steps.append(step)
        say("step", step)
        if outcome.success:
            sem = outcome.tree
            exe_n = outcome.exe if outcome.exe is not None else refiner.decode(sem) or exe_n
    after = _verify(exe_n, catalog)
    say("after", after[0])
    return TaskRun(task, demo, extraction, sem0, before, tuple(steps), sem, exe_n, after)


__all__ = ["PILOT_REQUESTS", "TASKS", "Step", "TaskRun", "run_task"]
