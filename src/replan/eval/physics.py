"""Pluggable physics for the judges: the digital twin when it is installed, nothing otherwise.

A :class:`PhysicsJudge` runs an exeBT and returns what it measured as plain numbers plus the
reasons it gave; the task judges decide what the numbers mean. ``physics_judge("auto")`` picks the
twin (``replan.sim``) when it can be imported, so the evaluation runs with or without it.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Protocol

from replan.bt import BehaviorTree
from replan.catalog import Catalog

from .spec import EvalError

PHYSICS_CHOICES = ("auto", "twin", "none")
CLEANING_FORCE_LIMIT_N = 30.0
"""The evaluation file's force limit for wiping (the twin's own default is 40 N)."""


@dataclass(frozen=True)
class PhysicsResult:
    """Measured numbers (forces [N], volumes [ml], times [s]) and the simulator's reasons."""

    metrics: Mapping[str, float]
    reasons: tuple[tuple[str, str], ...]
    """(kind, message) pairs: collision, contact_loss, no_contact, force, spill, ..."""

    def has(self, *kinds: str) -> list[str]:
        return [msg for kind, msg in self.reasons if kind in kinds]


class PhysicsJudge(Protocol):
    @property
    def name(self) -> str: ...

    def measure(self, exe: BehaviorTree, catalog: Catalog, task: str) -> PhysicsResult | None:
        """Simulate ``exe``; None when this judge measures nothing."""
        ...


class NoPhysics:
    """Measures nothing: the physical criteria are reported as not judged."""

    name = "none"

    def measure(self, exe: BehaviorTree, catalog: Catalog, task: str) -> PhysicsResult | None:
        return None


class TwinPhysics:
    """``replan.sim.verify`` with the evaluation's limits (wiping must touch, 30 N)."""

    name = "twin"

    def __init__(self) -> None:
        if importlib.util.find_spec("replan.sim") is None:
            raise EvalError("the digital twin (replan.sim) is not installed; use --physics none")

    def measure(self, exe: BehaviorTree, catalog: Catalog, task: str) -> PhysicsResult | None:
        from replan.sim import Limits, verify

        limits = Limits(force_limit_n=CLEANING_FORCE_LIMIT_N, require_contact=True) if task == "cleaning" \
            else Limits()
        report = verify(exe, catalog, limits)
        metrics = {k: float(v) for k, v in report.metrics_dict().items()}
        return PhysicsResult(metrics, tuple((r.kind, r.message) for r in report.reasons))


def physics_judge(choice: str = "auto") -> PhysicsJudge:
    """``auto``: the twin when installed, else none; ``twin``: the twin or an error; ``none``."""
    if choice not in PHYSICS_CHOICES:
        raise EvalError(f"unknown physics '{choice}'; valid: {', '.join(PHYSICS_CHOICES)}")
    if choice == "none":
        return NoPhysics()
    if choice == "auto" and importlib.util.find_spec("replan.sim") is None:
        return NoPhysics()
    return TwinPhysics()


__all__ = ["CLEANING_FORCE_LIMIT_N", "PHYSICS_CHOICES", "NoPhysics", "PhysicsJudge", "PhysicsResult",
           "TwinPhysics", "physics_judge"]
