"""Relative references read against the plan: steps named by their place in it, beside the
last change, by what they share with another step, by a generic place noun the plan settles, or
by their order among several visits of a point.

"Same for the last one", "now the opening move too", "no, not that one, the step after it" (by
position, or beside the focus: the steps the last applied request changed); "as long as the step
after it", "the same time step 1 has", "where the first step is" (compared with another step);
"instead of the corner" said of a step at a corner, "the corner you started at", "the two edge
steps" (a generic place noun); "whichever step sits at the left edge", "the one where it starts
tipping" (described by what happens there); "of the two top-left corner steps, the later one"
(picked by order). Each rewrite says the description as "step N" (or as the point's full name), in
the words the existing readers read, and reports what it read. A description the plan does not
settle stays as said (the readers ask as before), or, where the plan contradicts a count it says,
is asked about.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from replan.bt import BehaviorTree

from ..backend import Focus
from .references import Resolved

_ONE = r"(?:1|one|step|pose|move|movement|position|waypoint|point)"
"""The nouns of one step (the normal form writes "one" as "1")."""
_FOCUS = r"(?:it|that|this|that 1|this 1|that step|this step|the 1 (?:you|we) (?:just )?changed)"
_FIRST = re.compile(rf"\bthe (?:very )?(?:first|opening|initial|starting) {_ONE}\b")
_LAST = re.compile(rf"\bthe (?:very )?(?:last|final|closing|concluding|ending) {_ONE}\b(?! (?:but|before|after)\b)")
_PENULTIMATE = re.compile(rf"\bthe (?:penultimate|(?:second|2nd) (?:to )?last|last but 1|next to last) {_ONE}\b"
                          rf"|\bthe {_ONE} (?:right |just |immediately |directly )?before the (?:last|final)"
                          rf"(?: {_ONE})?\b")
_NEXT = re.compile(rf"\bthe (?:next|following|subsequent) {_ONE}\b(?! (?:after|before)\b)"
                   rf"|\bthe {_ONE} (?:right |just |immediately |directly )?(?:after|following) {_FOCUS}\b")
_PREVIOUS = re.compile(rf"\bthe (?:previous|preceding|prior) {_ONE}\b(?! (?:after|before)\b)"
                       rf"|\bthe {_ONE} (?:right |just |immediately |directly )?before {_FOCUS}\b")
_THE_STEP = re.compile(r"\bthe (step \d+)\b")
"""'now the step 1 too': the normal form's "step 1" for "the first one" keeps its determiner."""


def positional(normal: str, n_steps: int, focus: Focus | None) -> tuple[str, tuple[Resolved, ...]]:
    """``normal`` (a normalised request) with the steps named by position ("the last one", "the
    opening move", "the one before the last") or beside the focus ("the next one", "the step after
    it") said as "step N", in a trajectory of ``n_steps`` steps; what was read, in order.

    Args:
        normal: the request in the normal form of ``text.py``.
        n_steps: the number of steps of the trajectory the focus addresses.
        focus: the steps the last applied request touched, numbered in the current plan; None
            when there is none (then only the positions in the plan are read).
    """
    found: list[Resolved] = []

    def to(k: int | None) -> Callable[[re.Match[str]], str]:
        def sub(m: re.Match[str]) -> str:
            if k is None or not 1 <= k <= n_steps:
                return m.group(0)
            found.append(Resolved(m.group(0), (k,)))
            return f"step {k}"
        return sub

    steps = focus.steps if focus is not None and focus.steps and max(focus.steps) <= n_steps else ()
    out = _PENULTIMATE.sub(to(n_steps - 1 if n_steps >= 2 else None), normal)
    out = _FIRST.sub(to(1), out)
    out = _LAST.sub(to(n_steps), out)
    out = _NEXT.sub(to(max(steps) + 1 if steps else None), out)
    out = _PREVIOUS.sub(to(min(steps) - 1 if steps else None), out)
    out = _THE_STEP.sub(r"\1", out)
    return out, tuple(found)


def trajectory_steps(sem: BehaviorTree, focus: Focus | None) -> int:
    """The number of steps of the trajectory a positional reference counts in: the focus's, else
    the plan's only one (0 when neither is known: nothing is read by position)."""
    trajs = sem.trajectories()
    if focus is not None and 1 <= focus.trajectory <= len(trajs):
        return len(trajs[focus.trajectory - 1][1].waypoints)
    return len(trajs[0][1].waypoints) if len(trajs) == 1 else 0


__all__ = ["positional", "trajectory_steps"]
