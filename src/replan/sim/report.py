"""The verification report: PASS or FAIL, reasons in plain words with times, and the metrics.

Frozen and JSON-serialisable (:meth:`Report.to_json`, :meth:`Report.from_dict`), free of MuJoCo.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

from .metrics import Collision

ReasonKind = Literal["collision", "contact_loss", "no_contact", "force", "overflow", "spill", "workspace",
                     "execution"]
REASON_KINDS: tuple[str, ...] = ("collision", "contact_loss", "no_contact", "force", "overflow", "spill",
                                 "workspace", "execution")


@dataclass(frozen=True)
class Limits:
    """What a plan must respect to pass (docs/twin.md). Positions in the world frame: origin at
    the centre of the table top, z up."""

    force_limit_n: float = 40.0
    contact_tol_m: float = 0.001
    """o_m counts as touching o_bkg up to this distance."""
    contact_height_m: float = 0.01
    """A TP at most this high above o_bkg's surface is meant to touch it."""
    contact_loss_tolerance_s: float = 0.2
    """Contact losses shorter than this inside a contact window are tolerated."""
    require_contact: bool | None = None
    """None: infer contact from the TP heights; True: every TP after the approach must touch
    (a wiping task); False: no contact is intended."""
    spill_tolerance_ml: float = 5.0
    overflow_tolerance_ml: float = 0.0
    workspace_min_m: tuple[float, float, float] = (-0.7, -0.5, -0.1)
    workspace_max_m: tuple[float, float, float] = (0.7, 0.5, 0.8)


@dataclass(frozen=True)
class Reason:
    """Why a plan fails: a kind, a message for people, when (s) and at which TP (if known)."""

    kind: str
    message: str
    t_s: float | None = None
    tp_index: int | None = None


@dataclass(frozen=True)
class Metrics:
    """What the twin measured (forces [N], times [s], volumes [ml])."""

    duration_s: float
    completed: bool
    peak_force_n: float
    peak_force_t_s: float | None
    time_in_contact_s: float
    contact_loss_intervals: tuple[tuple[float, float], ...]
    cells_wiped: tuple[tuple[int, int], ...]
    wiped_fraction: float
    poured_ml: float
    spilled_ml: float
    overflow_ml: float
    glass_ml: float
    jug_ml: float
    collisions: tuple[Collision, ...]


@dataclass(frozen=True)
class Report:
    """The verdict of the twin on one plan."""

    passed: bool
    reasons: tuple[Reason, ...]
    metrics: Metrics
    limits: Limits = field(default_factory=Limits)

    @property
    def verdict(self) -> str:
        return "PASS" if self.passed else "FAIL"

    def to_dict(self) -> dict[str, Any]:
        return {"verdict": self.verdict, **asdict(self)}

    def to_json(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Report:
        m = dict(data["metrics"])
        m["contact_loss_intervals"] = tuple(tuple(x) for x in m["contact_loss_intervals"])
        m["cells_wiped"] = tuple(tuple(x) for x in m["cells_wiped"])
        m["collisions"] = tuple(Collision(**c) for c in m["collisions"])
        lim = dict(data.get("limits", {}))
        for key in ("workspace_min_m", "workspace_max_m"):
            if key in lim:
                lim[key] = tuple(lim[key])
        return cls(bool(data["passed"]), tuple(Reason(**r) for r in data["reasons"]), Metrics(**m), Limits(**lim))

    @classmethod
    def from_json(cls, text: str) -> Report:
        return cls.from_dict(json.loads(text))

    def metrics_dict(self) -> dict[str, float | int | bool]:
        """A flat dict of numbers for judges and tables."""
        m = self.metrics
        return {
            "passed": self.passed,
            "duration_s": m.duration_s,
            "peak_force_n": m.peak_force_n,
            "time_in_contact_s": m.time_in_contact_s,
            "contact_loss_s": sum(b - a for a, b in m.contact_loss_intervals),
            "contact_losses": len(m.contact_loss_intervals),
            "cells_wiped": len(m.cells_wiped),
            "wiped_fraction": m.wiped_fraction,
            "poured_ml": m.poured_ml,
            "spilled_ml": m.spilled_ml,
            "overflow_ml": m.overflow_ml,
            "glass_ml": m.glass_ml,
            "jug_ml": m.jug_ml,
            "collisions": len(m.collisions),
        }

    def summary(self) -> str:
        """The verdict and its reasons, one per line."""
        lines = [self.verdict]
        lines += [f"- {r.message}" for r in self.reasons]
        return "\n".join(lines)


__all__ = ["REASON_KINDS", "Limits", "Metrics", "Reason", "ReasonKind", "Report"]
