"""The whole pipeline on the bundled demonstrations: the paper's story, offline (``replan demo``),
and the twin as the refiner's plan check (``plan_check``).

The names below are loaded on first use (PEP 562), so that ``replan.pipeline.plan_check`` can be
imported by ``replan refine`` without the demonstrations, perception and plots of the story.
"""

from importlib import import_module
from typing import Any

_FROM = {
    **dict.fromkeys(("Block", "numeric_changes", "to_html", "to_markdown", "write_task"), ".report"),
    **dict.fromkeys(("MULTI_STEP_REQUESTS", "PILOT_REQUESTS", "STORY_TASKS", "TASKS", "Step", "TaskRun",
                     "demo_layout", "run_task", "task_layout"), ".story"),
    **dict.fromkeys(("TwinCheck", "plan_check_for"), ".plan_check"),
}

__all__ = [
    "MULTI_STEP_REQUESTS", "PILOT_REQUESTS", "STORY_TASKS", "TASKS", "Block", "Step", "TaskRun", "TwinCheck",
    "demo_layout", "numeric_changes", "plan_check_for", "run_task", "task_layout", "to_html", "to_markdown",
    "write_task",
]


def __getattr__(name: str) -> Any:
    if name not in _FROM:
        raise AttributeError(f"module 'replan.pipeline' has no attribute '{name}'")
    value = getattr(import_module(_FROM[name], __name__), name)
    globals()[name] = value
    return value
