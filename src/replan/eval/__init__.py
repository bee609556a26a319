"""Evaluation runner: the paper's experiments (shared/eval/*.yaml) with any backend, judged by
their objective criteria, reported next to the paper's figures (DESIGN.md section 11)."""

from .judges import Check, CleaningJudge, PouringJudge, Verdict, grid_cells, pour_index
from .physics import PHYSICS_CHOICES, NoPhysics, PhysicsJudge, PhysicsResult, TwinPhysics, physics_judge
from .report import PAPER, summarize, to_json, to_markdown
from .runner import RequestResult, SubjectResult, SuiteResult, rating_of, run_suite
from .spec import START_PLANS, Case, EvalError, Subject, Suite, load_suite

__all__ = [
    "PAPER", "PHYSICS_CHOICES", "START_PLANS", "Case", "Check", "CleaningJudge", "EvalError", "NoPhysics",
    "PhysicsJudge", "PhysicsResult", "PouringJudge", "RequestResult", "Subject", "SubjectResult", "Suite",
    "SuiteResult", "TwinPhysics", "Verdict", "grid_cells", "load_suite", "physics_judge", "pour_index",
    "rating_of", "run_suite", "summarize", "to_json", "to_markdown",
]
