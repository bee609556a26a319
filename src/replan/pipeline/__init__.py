"""The whole pipeline on the bundled demonstrations: the paper's story, offline (``replan demo``)."""

from .report import Block, numeric_changes, to_html, to_markdown, write_task
from .story import (
    MULTI_STEP_REQUESTS,
    PILOT_REQUESTS,
    STORY_TASKS,
    TASKS,
    Step,
    TaskRun,
    demo_layout,
    run_task,
    task_layout,
)

__all__ = [
    "MULTI_STEP_REQUESTS", "PILOT_REQUESTS", "STORY_TASKS", "TASKS", "Block", "Step", "TaskRun", "demo_layout",
    "numeric_changes", "run_task", "task_layout", "to_html", "to_markdown", "write_task",
]
