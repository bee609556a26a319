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
- :func:`new_collisions` names the twin's collisions (:class:`PredictedCollision`: what the robot
  held, what it hit, at which step) that a candidate has and the current plan has not;
- the :class:`~replan.refine.refiner.Refiner` turns a problem into a question to the person
  ("This would spill about 70 ml (the glass holds 300 ml). Apply anyway, or pour less?"; "Not
  applied: in the twin the jug hits the glass at step 5. Apply it anyway, or say it in other
  words?"), never a silent apply; the answer "apply anyway" is the request followed by
  :data:`ANYWAY`.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from typing import Protocol

from replan.bt import BehaviorTree, SemanticLabel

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
    COLLISION = "collision"
    """The held object hits something in the twin where the current plan does not (or more often)."""


@dataclass(frozen=True)
class Problem:
    """A predicted physical problem of a candidate plan, in words and in numbers."""

    kind: ProblemKind
    text: str
    """What the person is told ("this would spill about 70 ml (the glass holds 300 ml)")."""
    amount: float
    """The size of the problem in its unit (ml for a spill, the peak contact force in N for a collision)."""


class CollisionPhase(StrEnum):
    """What the robot was doing when the held object hit something (the twin's plan step)."""

    STEP = "step"
    """Moving to (or holding) a target pose of an ExecTrajectory: ``step`` is that pose's number."""
    LIFT = "lift"
    """Lifting the object just grasped to the pose above the next trajectory's reference (TP0)."""
    PLACE = "place"
    """Carrying the object to where a Place node puts it down."""


def _ordinal(n: int) -> str:
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


@dataclass(frozen=True)
class PredictedCollision:
    """A collision the twin reports (``replan.sim``'s own contact rules, docs/twin.md): the held
    object touched something it must not, during one run of one plan step.

    Contacts of one held object with one object during one run of a step count as one collision
    (``contacts`` of them: the twin merges touches less than 0.1 s apart, and a jug that grazes a
    rim bounces), so slowing a step that already hits does not count as hitting more."""

    held: str
    """What the robot held ("jug")."""
    hit: str
    """What it touched ("glass", "table")."""
    phase: CollisionPhase
    trajectory: int | None
    """The ExecTrajectory (1-based, in the plan's order) for :attr:`CollisionPhase.STEP`, else None."""
    step: int | None
    """The target pose (1-based) it was moving to or holding, for :attr:`CollisionPhase.STEP`."""
    t_s: float
    """When the first contact began in the twin [s]."""
    peak_force_n: float
    contacts: int = 1
    run: int = 1
    """Which run of that plan step (a step under a Repeat runs several times; 1: the first)."""
    target: tuple[float, ...] | None = None
    """The target pose of that step as the twin ran it (T_bkg_m, rounded): recognises the same
    collision in another version of the plan, whose step numbers may have moved."""

    @property
    def key(self) -> tuple[str, str, CollisionPhase, tuple[float, ...] | None]:
        """What makes two collisions the same one in two versions of a plan: the objects, the
        phase and the pose moved to (not the step number, which an inserted step shifts)."""
        return self.held, self.hit, self.phase, self.target

    def where(self, several_trajectories: bool = False) -> str:
        """When, in the plan's words: "at step 5", "at step 2 of trajectory 2", "while lifting it"."""
        if self.phase is CollisionPhase.LIFT:
            return "while lifting it after the grasp"
        if self.phase is CollisionPhase.PLACE:
            return "while putting it down"
        if self.step is None:
            return "during the plan"
        at = f"at step {self.step}" + (f" of trajectory {self.trajectory}" if several_trajectories else "")
        return at + (f" on its {_ordinal(self.run)} run" if self.run > 1 else "")

    def text(self, several_trajectories: bool = False) -> str:
        """The collision in plain words: "the jug hits the glass at step 5"."""
        return f"the {self.held} hits the {self.hit} {self.where(several_trajectories)}"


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
    collisions: tuple[PredictedCollision, ...] = ()
    """Every collision the twin reports for the plan, in time order (none: it hits nothing)."""

    @property
    def collision_count(self) -> int:
        return len(self.collisions)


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


def new_collisions(before: Prediction | None, after: Prediction | None) -> tuple[PredictedCollision, ...]:
    """The collisions of ``after`` (the candidate) that ``before`` (the current plan) does not have:
    for each :attr:`PredictedCollision.key` (what hit what, moving to which pose), the ones beyond
    the number the current plan has (so a plan that already hit the glass at that pose and still
    does is no new collision, and one that now hits it twice, say in a repetition, is one). With
    no prediction of the current plan, every collision of the candidate is new."""
    if after is None:
        return ()
    had: dict[tuple[object, ...], int] = {}
    for c in before.collisions if before is not None else ():
        had[c.key] = had.get(c.key, 0) + 1
    new: list[PredictedCollision] = []
    for c in after.collisions:
        if had.get(c.key, 0) > 0:
            had[c.key] -= 1
        else:
            new.append(c)
    return tuple(new)


def collision_problems(before: Prediction | None, after: Prediction | None,
                       plan: BehaviorTree | None = None) -> tuple[Problem, ...]:
    """The candidate's new collisions (:func:`new_collisions`) as :class:`ProblemKind.COLLISION`
    problems in plain words: "in the twin the jug hits the glass at step 5 (right rim, above,
    tilting 0°)", the step's target pose named from ``plan`` (the candidate as the person reads
    it) when it has a semantic label there."""
    found = new_collisions(before, after)
    if not found:
        return ()
    trajectories = [t for _, t in plan.trajectories()] if plan is not None else []
    out = []
    for c in found:
        text = f"in the twin {c.text(len(trajectories) > 1)}"
        if c.trajectory is not None and c.step is not None and c.trajectory <= len(trajectories):
            waypoints = trajectories[c.trajectory - 1].waypoints
            if c.step <= len(waypoints) and isinstance(waypoints[c.step - 1].target, SemanticLabel):
                text += f" ({waypoints[c.step - 1].target})"
        out.append(Problem(ProblemKind.COLLISION, text, c.peak_force_n))
    return tuple(out)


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


__all__ = ["ANYWAY", "FILL_FRACTION", "SPILL_TOLERANCE_ML", "CollisionPhase", "PlanCheck", "PredictedCollision",
           "Prediction", "Predictor", "Problem", "ProblemKind", "collision_problems", "fitting_ml", "new_collisions",
           "new_problems", "split_anyway"]
