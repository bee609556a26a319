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
from replan.sim import ExecutionTrace, Layout, Report, evaluate, simulate

from .plan_check import plan_check_for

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
MULTI_STEP_REQUESTS: dict[str, tuple[str, ...]] = {
    # The multi-step demos (pick, act, set down; ``replan demo --task NAME``): the wiping plan
    # passes as extracted and is made a contact wipe; the pouring one overflows, as the paper's.
    "sponge-wipe-return": ("The task is to clean the tray with the sponge.",),
    "jug-pour-place": ("Tilt the jug back when you have finished pouring.", "Please pour less water."),
    # The multi-unit demos: the vision plan fails where the error model lies (the jug's pour
    # pose looks below the rim; the sponge looks lifted off the tray once), one request fixes it.
    "wipe-then-pour": ("Pour the water without touching the glass.",),
    "wipe-twice": ("The task is to clean the tray with the sponge.",),
}
STORY_TASKS = TASKS + tuple(MULTI_STEP_REQUESTS)
"""Every task ``run_task`` can tell; ``replan demo`` runs :data:`TASKS` unless told otherwise."""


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

    @property
    def as_expected(self) -> bool:
        """The paper's tasks: as in the paper; a multi-step task: every request applied and the
        refined plan passes."""
        if self.task in PILOT_REQUESTS:
            return self.as_in_the_paper
        return self.after[0].passed and all(s.outcome.success for s in self.steps)


def _verify(plan: BehaviorTree, catalog: Catalog, layout: Layout) -> tuple[Report, ExecutionTrace]:
    trace = simulate(plan, catalog, layout=layout)
    return evaluate(trace), trace


def demo_layout(demo: DemoFiles) -> Layout:
    """The twin's layout with the demo's background objects where the demo had them (a multi-step
    demo sets the jug down on the table's centre, where the twin's default stands the glass); a
    demo of several Interaction Units also starts each manipulated object where the demo did
    (several objects share its table, so the twin's default spots would put one in another's way)."""
    truth = demo.truth()
    names = [u.o_bkg for u in truth.units]
    if len(truth.units) > 1:
        names += [u.o_m for u in truth.units]
    tracks = demo.true_tracks()
    return Layout(poses={name: tracks.pose(name)[0] for name in dict.fromkeys(names)})


def task_layout(task: str) -> Layout:
    """The twin's layout for the plan of the bundled demo ``task`` (one source for the story, the
    web page's Verify and the tests): the paper's tasks in the twin's default layout, every other
    demo in :func:`demo_layout`."""
    return Layout() if task in PILOT_REQUESTS else demo_layout(default_demo(task))


def run_task(
    task: str,
    catalog: Catalog,
    requests: Sequence[str] | None = None,
    backend: str = "interpreter",
    progress: ProgressFactory | None = None,
    on_step: Callable[[str, object], None] | None = None,
) -> TaskRun:
    """Run the story of ``task`` (one of :data:`STORY_TASKS`) on its bundled demonstration.

    The paper's tasks run in the twin's default layout; a multi-step task in
    :func:`demo_layout`."""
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
    layout = task_layout(task)
    before = _verify(exe0, catalog, layout)
    say("before", before[0])
    refiner = Refiner(default_registry().create(backend), catalog, vision_exe=exe0, vision_sem=sem0,
                      check=plan_check_for(exe0, catalog, layout))  # the check users get
    sem = sem0
    exe_n = exe0
    steps: list[Step] = []
    default = PILOT_REQUESTS[task] if task in PILOT_REQUESTS else MULTI_STEP_REQUESTS[task]
    for request in requests if requests is not None else default:
        outcome = refiner.refine(sem, request, [s.request for s in steps])
        step = Step(request, outcome, diff_plans(sem, outcome.tree).text() if outcome.success else "")
        steps.append(step)
        say("step", step)
        if outcome.success:
            sem = outcome.tree
            exe_n = outcome.exe if outcome.exe is not None else refiner.decode(sem) or exe_n
    after = _verify(exe_n, catalog, layout)
    say("after", after[0])
    return TaskRun(task, demo, extraction, sem0, before, tuple(steps), sem, exe_n, after)


__all__ = ["MULTI_STEP_REQUESTS", "PILOT_REQUESTS", "STORY_TASKS", "TASKS", "Step", "TaskRun", "demo_layout",
           "run_task", "task_layout"]
