"""A new pose said by its place in the sequence and its rotation or height, but with no point.

"Add one more step between steps 1 and 2, tilted -15", "insert a pose after step 3, touching":
the pose is new (an insertion verb and a new step), its position is said (between two steps,
after or before one), its rotation or vertical relation is said, but no interaction point is.
Read as clauses, the angle had no new pose to go to and reached the existing steps around it (a
silent edit of steps the person did not name). Which point the new pose visits is not said, so
it is asked, with one alternative per neighbour's point (the step before and the step after the
new one), each an exact canonical insertion.
"""

from __future__ import annotations

import re

from replan.bt import SemanticLabel

from ..backend import Question
from ..edits import Insert
from . import pouring, words
from .canonical import render_one

_NEW = re.compile(r"\b(?:add|adds|adding|insert|inserting|include|put in|append)\w* (?:a|an|1|another|1 more|1 extra|"
                  r"1 new|1 additional|a new|an extra|an additional|a further)(?: new| extra| additional)? "
                  r"(?:step|pose|point|position|waypoint|stop)\b")
_WHERE = re.compile(r"\bbetween steps? (?P<a>\d+) and (?:step )?(?P<b>\d+)\b|\bafter step (?P<after>\d+)\b"
                    r"|\bbefore step (?P<before>\d+)\b")
_ANGLE = re.compile(r"(?<![\w.])(?P<v>-?\d+(?:\.\d+)?) deg\b"
                    r"|\b(?:tilted|turned|rotated|tilting|turning) (?P<w>-?\d+)\b")
_PLACE_WORDS = re.compile(r"\b(?:there|it|same place|same point|that point|where)\b")


def ask(normal: str, labels: list[SemanticLabel], point_words: frozenset[str]) -> Question | None:
    """A question for a new pose whose point is not said, or None when the request is not one.
    ``point_words``: the words of the reference object's interaction point names."""
    if not _NEW.search(normal) or re.search(r"[;.]", normal):
        return None
    where = _WHERE.search(normal)
    if where is None:
        return None
    said = set(re.findall(r"[a-z]+", normal))
    if said & point_words or _PLACE_WORDS.search(normal):
        return None  # a point is said (or referred to): the clause reader's
    n = len(labels)
    if where.group("a"):
        a, b = int(where.group("a")), int(where.group("b"))
        if b != a + 1:
            return None
        position = b
    elif where.group("after"):
        position = int(where.group("after")) + 1
    else:
        position = int(where.group("before"))
    if not 2 <= position <= n:
        return None
    angle = _ANGLE.search(normal)
    vertical = re.search(words.VERTICAL_ANY_RE, normal)
    if angle is None and vertical is None:
        return None
    before, after = labels[position - 2], labels[position - 1]
    if angle is not None:
        value = round(float(angle.group("v") or angle.group("w")))
        axis = before.axis if before.angle_deg else after.axis
        if pouring.is_pouring(labels):
            axis = "tilting"
            value = value if value <= 0 else pouring.pour_sign(labels) * value
    else:
        value, axis = before.angle_deg, before.axis
    vert = words.vertical_of(vertical.group(0)) if vertical is not None else before.vertical
    options = []
    for ip in dict.fromkeys((before.ip, after.ip)):
        label = SemanticLabel(ip, vert, axis, value) if -180 < value <= 180 else None
        if label is None:
            return None
        text = render_one(Insert(position=position, labels=[label.to_text()]))
        if text is not None:
            options.append(text)
    if not options:
        return None
    said_where = where.group(0)
    return Question(
        f"The new pose {said_where} says no point to go to: at the point of step {position - 1} ({before.ip}) "
        f"or of step {position} ({after.ip})?", (), (said_where,), tuple(options))


__all__ = ["ask"]
