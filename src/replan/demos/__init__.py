"""Synthetic demonstrations with ground truth (DESIGN.md section 10): scripted human-like
motion, rendered with ArUco markers through a pinhole camera and a perception-error model."""

from .errormodel import ErrorModel, Occlusion
from .generate import DEFAULT_SEED, DemoFiles, cache_dir, default_demo, generate_demo
from .script import TASKS
from .truth import GroundTruth, TrueKeyInstant

__all__ = [
    "DEFAULT_SEED", "TASKS", "DemoFiles", "ErrorModel", "GroundTruth", "Occlusion", "TrueKeyInstant",
    "cache_dir", "default_demo", "generate_demo",
]
