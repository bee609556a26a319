"""Task families: what kind of task a trajectory is, what it can be asked, what to suggest.

Each task module declares its family as a :class:`TaskFamily` (``pouring.FAMILY``,
``cleaning.FAMILY``, ``placing.FAMILY``, ``explicit.FAMILY`` for a plain path); the reader picks
the first family whose ``applies`` holds for the trajectory being edited, and uses its words in
refusals ("the plan can: ...") and in the questions it asks about vague requests. A new task is a
module with its family and its catalog entries; the parser does not change.

Routing (:func:`route`), for a plan with several trajectories: the words of a request choose the
trajectory it edits. A request that names the moved or the reference object of some
trajectories edits those; otherwise one that uses the words of a task family (``words``:
"pour", "water", "tilt" for pouring; "wipe", "clean", "press" for wiping) edits the
trajectories of that family. Exactly one candidate is the trajectory; several (two wipings of the
same tray) that name no step are read on each and applied to all; several with a step named, or
none (a request such as "make step 2 slower" that names no family), is not guessed:
the interpreter asks which trajectory, never silently the first.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from replan.bt import SemanticLabel

from .lexicon import Lexicon


@dataclass(frozen=True)
class TaskFamily:
    name: str
    can_do: tuple[str, ...]
    """What a plan of this family can be asked, in words (shown with refusals)."""
    suggestions: tuple[str, ...]
    """Requests offered when a request is too vague to apply; each applies without asking."""
    applies: Callable[[Sequence[SemanticLabel], Lexicon], bool]
    """Whether a trajectory (its labels, the lexicon of its reference object) is of this family."""
    words: frozenset[str] = field(default=frozenset())
    """Words that name this family's task ("pour", "wipe"): a request using them edits a
    trajectory of this family (:func:`route`)."""


@dataclass(frozen=True)
class Route:
    """One trajectory as the router sees it: its number (1-based), objects and family."""

    node: int
    object: str
    reference: str
    family: TaskFamily


def family_of(labels: Sequence[SemanticLabel], lex: Lexicon, families: Sequence[TaskFamily]) -> TaskFamily:
    """The first of ``families`` that applies (the last one should always apply)."""
    for family in families:
        if family.applies(labels, lex):
            return family
    return families[-1]


def route(text: str, routes: Sequence[Route]) -> tuple[int, ...]:
    """The trajectories (numbers) that the words of ``text`` point to: those whose moved or
    reference object is named, else those whose family's words are used; empty when the words
    name neither (the caller then asks which, when there are several)."""
    said = set(re.findall(r"[a-z]+", text.lower()))
    named = tuple(r.node for r in routes if {*_words(r.object), *_words(r.reference)} & said)
    if named:
        return named
    return tuple(r.node for r in routes if r.family.words & said)


def _words(name: str) -> set[str]:
    return set(re.findall(r"[a-z]+", name.lower()))


__all__ = ["Route", "TaskFamily", "family_of", "route"]
