"""Physical consequences of a candidate plan, checked before it is applied.

The refiner reads language; it cannot foresee that "a bit more again" overflows the glass. The
digital twin can. This module defines the narrow surface between the two, so that ``refine``
never imports the simulator (imports follow the data flow: the implementation lives in
``replan.pipeline.plan_check`` and is injected by the CLI, the web page and the evaluation):

- a :class:`PlanCheck` predicts what an executable plan (exeBT) does: a :class:`Prediction`
  with the water poured and spilled and the receiving container's capacity, or None when it
  cannot tell for this plan (no pouring in it, no twin);
- :func:`new_problems` compares the prediction of a candidate with that of the current plan and
  names what the edit would make worse (a spill), as :class:`Problem` values;
- the :class:`~replan.refine.refiner.Refiner` turns a problem into a question to the person
  ("This would spill about 70 ml (the glass holds 300 ml). Apply anyway, or pour less?"), never a
  silent apply; the answer "apply anyway" is the request followed by :data:`ANYWAY`.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from typing import Protocol

from replan.bt import BehaviorTree

SPILL_TOLERANCE_ML = 5.0
"""A candidate that spills up to this much more than the current plan is not questioned (the twin's
stream loses a few droplets at the glass's rim; the evaluation's own tolerance)."""
FILL_FRACTION = 0.9
"""What the interpreter offers to pour instead of a spill: this fraction of the container's capacity."""
ANYWAY = "(apply anyway)"
"""Said after a request, the refiner applies it without asking about its predicted problems."""
_ANYWAY = re.compile(r"\s*[,;]?\s*\(?\s*(?:apply (?:it )?)?anyway\s*\)?\s*[.!]*\s*$", re.I)


class ProblemKind(StrEnum):
    SPILL = "spill"
    """Water lands outside the container or overflows it, where the current plan does not spill."""
    MORE_SPILL = "more spill"
    """A plan that already spills (the person applied it knowing) spills more: reported, not asked."""


@dataclass(frozen=True)
class Problem:
    """A predicted physical problem of a candidate plan, in words and in numbers."""

    kind: ProblemKind
    text: str
    """What the person is told ("this would spill about 70 ml (the glass holds 300 ml)")."""
    amount: float
    """The size of the problem in its unit (ml for a spill)."""


@dataclass(frozen=True)
class Prediction:
    """What the twin predicts of a plan that pours."""

    poured_ml: float
    """Water that lands in the receiving container (capped at its capacity)."""
    spilled_ml: float
    """Water that misses the container or overflows it."""
    capacity_ml: float
    """What the receiving container holds (from the catalog)."""
    container: str
    """The receiving container's name ("glass")."""


class PlanCheck(Protocol):
    """Predicts the physical outcome of an executable plan."""

    def predict(self, exe: BehaviorTree) -> Prediction | None:
        """The prediction for ``exe``; None when this check cannot tell for it."""
        ...


Predictor = Callable[[BehaviorTree], Prediction | None]
"""A prediction for a *semantic* plan (the refiner decodes it against the vision plan first):
what a backend that reads amounts ("pour 90 ml") is given."""


def new_problems(before: Prediction | None, after: Prediction | None,
                 tolerance_ml: float = SPILL_TOLERANCE_ML) -> tuple[Problem, ...]:
    """The problems ``after`` (the candidate) has that ``before`` (the current plan) has not: a spill
    (:attr:`ProblemKind.SPILL`), or more of the spill the current plan already has
    (:attr:`ProblemKind.MORE_SPILL`)."""
    if after is None:
        return ()
    was = before.spilled_ml if before is not None else 0.0
    if after.spilled_ml <= was + tolerance_ml:
        return ()
    if was > tolerance_ml:
        return (Problem(ProblemKind.MORE_SPILL, f"the spill grows from about {was:.0f} ml to about "
                        f"{after.spilled_ml:.0f} ml (the {after.container} holds {after.capacity_ml:.0f} ml)",
                        after.spilled_ml),)
    return (Problem(ProblemKind.SPILL, f"this would spill about {after.spilled_ml:.0f} ml (the "
                    f"{after.container} holds {after.capacity_ml:.0f} ml)", after.spilled_ml),)


def fitting_ml(capacity_ml: float) -> float:
    """An amount that fills a container of ``capacity_ml`` without spilling: ``FILL_FRACTION`` of it,
    rounded down to 10 ml."""
    return max(10.0, 10.0 * int(FILL_FRACTION * capacity_ml / 10.0))


def split_anyway(request: str) -> tuple[str, bool]:
    """The request without a trailing "(apply anyway)" / "anyway", and whether it was there."""
    m = _ANYWAY.search(request)
    if m is None or m.start() == 0:
        return request, False
    return request[:m.start()].rstrip(" ,;"), True


__all__ = ["ANYWAY", "FILL_FRACTION", "SPILL_TOLERANCE_ML", "PlanCheck", "Prediction", "Predictor", "Problem",
           "ProblemKind", "fitting_ml", "new_problems", "split_anyway"]
