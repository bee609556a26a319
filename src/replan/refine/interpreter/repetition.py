"""Repetition frames: "repeat the whole wiping twice", "pour again", "repeat steps 2-5".

A repetition becomes an edit in exactly one place, :func:`repeat`. The task as a whole (the
target poses from the first one after the approach to the last one, nothing inserted elsewhere)
is repeated by BehaviorTree.CPP's ``Repeat`` decorator around its ExecTrajectory (the
``RepeatNodes`` edit: ``num_cycles`` = the runs in total, no copies). Part of one trajectory
("repeat steps 2 to 4 three times") cannot be wrapped by a node, so it stays copies of its target
poses (the ``RepeatRange`` edit).
"""

from __future__ import annotations

import re

from replan.bt import BehaviorTree, Repeat

from ..edits import EditOp, RepeatNodes, RepeatRange
from .grammar import Clause

_TASK = (r"\b(?:the )?(?:whole|entire|complete|full)? ?(?:wiping|cleaning|scrubbing|pouring|task|job|thing|"
         r"motion|movement|sequence|plan|trajectory|routine|process|zigzag|zig zag|pattern|path|route)\b"
         r"|\beverything\b|\ball of it\b")


def repeats_the_task(c: Clause) -> bool:
    """True when a clause asks to do the task again as a whole ("repeat the whole wiping twice",
    "do the cleaning 2 more times")."""
    said = c.has("repeat") or c.times is not None or c.extra_times is not None
    return said and re.search(r"\b(?:repeat\w*|redo|again|do|perform|more times?|times)\b", c.text) is not None \
        and re.search(_TASK, c.text) is not None


def cycles(tree: BehaviorTree, node: int) -> int:
    """How many times trajectory ``node`` runs now: its ``Repeat``'s ``num_cycles``, else 1."""
    path = tree.trajectories()[node - 1][0]
    parent = tree.node_at(path[:-1]) if path else None
    return parent.num_cycles if isinstance(parent, Repeat) else 1


def repeat(node: int, start: int, end: int, copies: int, position: int | None = None, *,
           tree: BehaviorTree | None = None, whole: bool = False) -> EditOp:
    """The edit that does target poses ``start..end`` of trajectory ``node`` ``copies`` more
    times (inserted at ``position``, default right after ``end``).

    With ``whole`` (the range is the task itself: every pose after the approach, to the end) and
    no ``position``, the trajectory node is wrapped in a ``Repeat`` (or its Repeat runs ``copies``
    more times); ``tree`` is then the plan, to read the current count."""
    if whole and position is None and tree is not None:
        return RepeatNodes(node=node, times=cycles(tree, node) + copies)
    return RepeatRange(node=node, start=start, end=end, times=copies, position=position)


__all__ = ["cycles", "repeat", "repeats_the_task"]
