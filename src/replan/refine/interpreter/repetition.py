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


_OBJECT = r"(?: (?:it|this|that|things|everything|the whole thing|" \
          r"(?:the )?(?:steps?|poses?) \d+(?: (?:and|to|-) \d+)?|" \
          r"the (?:\w+ )?(?:steps?|moves?|motion|movement|wiping|pouring|pour|wipe|approach|return)))?"
_SPEED_COUNT = re.compile(rf"\b(?P<verb>speed|slow)(?P<obj>{_OBJECT}) (?P<part>up|down)(?P<obj2>{_OBJECT})"
                          r" (?:by )?(?:a factor of )?(?P<n>\d+(?:\.\d+)?) ?(?:times|x)\b"
                          r"(?! (?:more|over|in a row|again)\b)")
"""'speed it up 1.5 times', 'slow step 2 down 2 times': a factor of the speed, never a count of runs."""


def speed_factor(normal: str) -> tuple[str, tuple[str, ...]]:
    """A count said after a verb of speed ("speed it up 1.5 times", "slow the pour down 2 times",
    "speed up step 3 by 2 times") is the factor of the speed, said in the shape the time reader
    reads ("make it 1.5 times faster"); before, it was read as a count of runs of the task as
    well. "Speed it up, and do it 2 more times" keeps its count (a count of runs is said apart)."""
    said: list[str] = []

    def sub(m: re.Match[str]) -> str:
        said.append(m.group(0))
        obj = (m.group("obj") or m.group("obj2") or " it").strip()
        how = "faster" if m.group("verb") == "speed" else "slower"
        return f"make {obj} {m.group('n')} times {how}"
    out = _SPEED_COUNT.sub(sub, normal)
    return out, tuple(f"read '{x}' as a factor of the speed, not a count of runs" for x in said)


_RUN_NOUN = r"(?:pass|round|go|run|cycle|sweep|lap|try|iteration|repetition|rep|run through|run-through)"
_OF_TASK = (r"(?: (?:of|through|over|at|on) (?:it|that|this|them|it all|(?:the |my |your )?(?:whole |entire )?"
            r"(?:wiping|pouring|cleaning|scrubbing|task|job|thing|tray|plan|motion|movement|sequence|routine|pattern|path)))?")
_ANOTHER_RUN = re.compile(rf"\b(?:another|1 more|an extra|an additional|a further|1 extra|1 additional) {_RUN_NOUN}"
                          rf"{_OF_TASK}(?= ?(?:$|[,;.!]|please\b|at the end\b|after\b|afterwards\b|then\b|and\b|"
                          r"too\b|as well\b|when\b|once\b))")
_MORE_RUNS = re.compile(rf"\b(?P<n>[2-9]|another [2-9]) (?:more|extra|additional|further) {_RUN_NOUN}(?:s|es)?"
                        rf"{_OF_TASK}(?= ?(?:$|[,;.!]|please\b|at the end\b|after\b|afterwards\b|then\b|and\b))")
"""'give it another pass', 'one more go', 'another round of pouring', '2 more passes': runs of
the task said with a noun of a run; a noun with a place after it ("another pass over the left
edge") is a new stretch of path, not read here."""


def more_runs(normal: str) -> tuple[str, tuple[str, ...]]:
    """A further run said with a noun ("give it another pass", "one more go at it", "2 more rounds
    of pouring") is "1 more time" / "N more times", the count the clause grammar reads as a
    repetition of the task (or of the steps the clause names: "give steps 2 to 4 another pass").
    Before, "another" was an unknown word (asked) and "one more go" added a step."""
    said: list[str] = []

    def one(m: re.Match[str]) -> str:
        said.append(m.group(0))
        return "1 more time"

    def more(m: re.Match[str]) -> str:
        said.append(m.group(0))
        return f"{m.group('n').split()[-1]} more times"
    out = _MORE_RUNS.sub(more, _ANOTHER_RUN.sub(one, normal))
    return out, tuple(f"read '{x}' as a further run" for x in said)


_TASK_VERB = re.compile(r"\b(?:wipe|wipes|wiping|wiped|clean|cleans|cleaning|scrub|scrubs|scrubbing|mop|mops|"
                        r"polish|polishes|go over|goes over|run over)\b(?: (?:it|that|this|the tray|everything|"
                        r"it all|the whole tray|the entire tray|the surface|the whole surface|over))*"
                        r" (?:\d+ times|\d+ more times|1 more time)\b")


def counted_task(c: Clause) -> bool:
    """True when a clause says a verb of the cleaning task with its object and a count of runs,
    nothing else ("wipe it 3 times", "have it wipe the tray 2 times", "clean the tray 2 more
    times"): the task runs that often (and its steps touch the tray, where they do not yet, as
    the verb says). Before, the count was read only as a contact wish's leftover and asked."""
    counted = (c.times is not None and c.times >= 2) or c.extra_times is not None
    return counted and not c.steps and not c.targets and not c.regions and c.position is None \
        and c.vertical in (None, "touching") and c.angle is None and c.duration_s is None and c.scale is None \
        and _TASK_VERB.search(c.text) is not None


REPEATED_THEM = re.compile(r"\b(repeat|redo|loop|do|run) (?:them|those|these|those steps|these steps|those 2|these 2)\b"
                           r"(?= (?:again|\d+ times|\d+ more times|1 more time|once more)\b| ?$| ?[,;.])")
"""'make steps 2 and 3 slower and repeat them twice': "them" is the steps the clause before named
(``backend`` puts them there, as it does for "make it quicker"); before, the whole task was repeated."""


def changes_too(c: Clause) -> bool:
    """True when a clause with a bare count (no "repeat" / "again" / "redo") also changes how its
    steps are made ("touch the tray at every step 2 times": touching twice, or the touching plan
    run twice?): the count is then not read as a repetition of those steps alone, which dropped
    the change; the change is read and the count is left over, so the request is asked about."""
    return (c.vertical is not None or c.angle is not None or c.duration_s is not None or c.scale is not None) \
        and re.search(r"\b(?:repeat\w*|redo|again|more times?|once more|loop\w*)\b", c.text) is None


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


__all__ = ["changes_too", "counted_task", "cycles", "more_runs", "repeat", "repeats_the_task", "speed_factor"]
