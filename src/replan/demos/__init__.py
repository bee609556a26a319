"""Synthetic demonstrations with ground truth (DESIGN.md section 10): scripted human-like
motion, rendered with ArUco markers through a pinhole camera and a perception-error model.

The names below are loaded on first use, so that reading the list of tasks (the CLI's
``--task`` choices) does not import the renderer (OpenCV)."""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .errormodel import ErrorModel, Occlusion
    from .generate import DEFAULT_SEED, DemoFiles, cache_dir, default_demo, generate_demo
    from .tasks import MULTI_STEP_TASKS, MULTI_UNIT_TASKS, TASK_SUMMARIES, TASKS
    from .truth import GroundTruth, TrueKeyInstant, TruePlace, TrueUnit

_WHERE = {
    "ErrorModel": "errormodel", "Occlusion": "errormodel",
    "DEFAULT_SEED": "generate", "DemoFiles": "generate", "cache_dir": "generate", "default_demo": "generate",
    "generate_demo": "generate", "MULTI_STEP_TASKS": "tasks", "MULTI_UNIT_TASKS": "tasks",
    "TASK_SUMMARIES": "tasks", "TASKS": "tasks",
    "GroundTruth": "truth", "TrueKeyInstant": "truth", "TruePlace": "truth", "TrueUnit": "truth",
}

__all__ = [
    "DEFAULT_SEED", "MULTI_STEP_TASKS", "MULTI_UNIT_TASKS", "TASKS", "TASK_SUMMARIES",
    "DemoFiles", "ErrorModel", "GroundTruth", "Occlusion",
    "TrueKeyInstant", "TruePlace", "TrueUnit", "cache_dir", "default_demo", "generate_demo",
]


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
