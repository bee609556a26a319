"""The whole pipeline on the bundled demonstrations: the paper's story, offline (``replan demo``)."""

from .report import Block, numeric_changes, to_html, to_markdown, write_task
from .story import PILOT_REQUESTS, TASKS, Step, TaskRun, run_task

__all__ = [
    "PILOT_REQUESTS", "TASKS", "Block", "Step", "TaskRun", "numeric_changes", "run_task", "to_html", "to_markdown",
    "write_task",
]
