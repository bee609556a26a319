"""A point added where the request did not say: asked, with the end of the plan as the reading.

"Pour over the centre", "pause upright over the middle before it tips": a point the plan does
not visit, said with neither a verb of adding ("add", "insert") nor a place in the plan ("at the
end", "after step 1", "between 1 and 2"). The planner adds it at the end (the one place it can
choose without reading more) and records it in ``PlanState.unplaced``; the backend then asks
rather than applying: the person may have meant the pour itself to move there, or a pause before
the tilt. The reading (the point at the end) is the question's alternative, so "yes" applies it.
Measured on the used rounds (docs/interpreter.md, "Session 7"): both such requests were read as
a pose at the end, and both meant something else.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..backend import Question
from . import canonical

if TYPE_CHECKING:
    from .backend import Interpretation


def unplaced_question(unplaced: list[str], result: Interpretation) -> Question | None:
    """The question for points added at the end without being placed (``unplaced``: their IPs),
    None when there are none or nothing was changed."""
    if not unplaced or not result.edits:
        return None
    points = " and ".join(f"the {ip}" for ip in dict.fromkeys(unplaced))
    applied = canonical.render(list(result.edits))
    understood = result.descriptions
    return Question(
        f"I understood {'; '.join(understood)}, but not where in the plan the pose at {points} should go: "
        f"I would add it at the end. Apply that, or say where (e.g. 'add it after step 1')?",
        understood, tuple(dict.fromkeys(unplaced)), (applied,) if applied else ())


__all__ = ["unplaced_question"]
