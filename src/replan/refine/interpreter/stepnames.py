"""Steps named by number in a request: the one reader of "step 3", "steps 2, 4 and 6",
"steps 2 to 5" (over the normal form of ``text.py``).

Every part of the interpreter and the effect check that needs the steps a request names by
number reads them here, so a list, a range and the numbers that are not steps ("step 3 2 s" is
step 3 and a duration, "steps 2 to 30 deg" is step 2 and an angle) are decided in one place.

The grammar of a mention::

    mention := HEAD item (SEPARATOR [NOUN] item)*
    item    := N | N CONNECTOR [NOUN] M        (a range: N <= M <= N + MAX_RANGE_SPAN)
    HEAD    := "step" | "steps" | "pose" | "poses"       (``heads`` widens it)
    SEPARATOR := "," | "and" | "or" | "&" | ", and" | ", or"
    CONNECTOR := "to" | "through" | "until" | "till" | "-"

A number followed by a unit (``UNIT_AFTER``: seconds, degrees, millilitres, "times", percent,
"x") or by a decimal part is not a step, and the mention ends before it. A range whose end is
before its start or too far from it ("move step 5 to 2") is its first step alone.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass

STEP_HEADS: tuple[str, ...] = ("steps", "step", "poses", "pose")
"""The nouns that introduce a mention (the normal form writes "tp3", "waypoint 3" as "step 3")."""
MAX_RANGE_SPAN = 20
"""The longest range read as one: "steps 2 to 30" is step 2 (and a value), not 29 steps."""

UNIT_AFTER = (r"(?:\.\d| ?(?:(?:s|ms|sec|secs|seconds?|min|mins|minutes?|deg|degrees?|ml|cl|l|mm|cm|times|x|"
              r"percent)\b|%))")
"""What after a number makes it a value, not a step: a unit ("2 s", "30 deg", "3 times", "10 %")
or a decimal part ("2.5")."""
_NUMBER = rf"\d+(?!\w)(?!{UNIT_AFTER})"
_NOUN = r"(?:(?:steps?|poses?) )?"
_SEPARATOR = r"(?: ?, ?(?:(?:and|or|&) )?| (?:and|or|&) )"
_CONNECTOR = r" ?(?:to|through|until|till|-) ?"
_ITEM = rf"(?P<a>{_NUMBER})(?:{_CONNECTOR}{_NOUN}(?P<b>{_NUMBER}))?"
STEP_LIST = rf"\b(?:steps?|poses?) {_NUMBER}(?:(?:{_SEPARATOR}|{_CONNECTOR}){_NOUN}{_NUMBER})*"
"""The shape of a mention as a pattern without groups, for a rule that embeds it ("do the same for
steps 2 and 3"); :func:`step_mentions` reads the steps."""


@dataclass(frozen=True)
class StepItem:
    """One item of a mention: a step (``first == last``) or a range of steps."""

    first: int
    last: int

    @property
    def is_range(self) -> bool:
        return self.last != self.first


@dataclass(frozen=True)
class StepMention:
    """Steps named by number in one stretch of a request ("steps 2 to 4 and 6")."""

    start: int
    """Where the mention starts in the text (its head word)."""
    end: int
    """Where it ends (after its last number)."""
    items: tuple[StepItem, ...]
    """The items in the order said."""
    span: str
    """The text of the mention (``text[start:end]``)."""

    @property
    def steps(self) -> tuple[int, ...]:
        """The steps named, ranges written out, in the order said, each once."""
        return tuple(dict.fromkeys(k for i in self.items for k in range(i.first, i.last + 1)))

    @property
    def has_range(self) -> bool:
        """Whether an item is a range ("steps 2 to 5"), not only single steps."""
        return any(i.is_range for i in self.items)


def _heads_pattern(heads: tuple[str, ...]) -> re.Pattern[str]:
    words = "|".join(re.escape(h) for h in sorted(heads, key=len, reverse=True))
    return re.compile(rf"\b(?:{words}) (?=\d)")


_DEFAULT_HEADS = _heads_pattern(STEP_HEADS)
_FIRST = re.compile(_ITEM)
_NEXT = re.compile(rf"{_SEPARATOR}{_NOUN}{_ITEM}")


def _item(m: re.Match[str]) -> StepItem | None:
    """The item a match of ``_ITEM`` says; a range out of order or too long is None."""
    a = int(m.group("a"))
    if m.group("b") is None:
        return StepItem(a, a)
    b = int(m.group("b"))
    return StepItem(a, b) if a <= b <= a + MAX_RANGE_SPAN else None


def step_mentions(text: str, heads: tuple[str, ...] = STEP_HEADS) -> tuple[StepMention, ...]:
    """The steps ``text`` (a normalised request) names by number, one :class:`StepMention` per
    stretch, in text order.

    Args:
        text: the request in the normal form of ``text.py``.
        heads: the words that introduce a mention; a caller that also wants the numbers after
            "between", "after", "before" (steps said without the noun) widens it.

    Returns:
        The mentions; a number with a unit after it is never in one.
    """
    pattern = _DEFAULT_HEADS if heads == STEP_HEADS else _heads_pattern(heads)
    return tuple(_scan(text, pattern))


def _scan(text: str, pattern: re.Pattern[str]) -> Iterator[StepMention]:
    at = 0
    while (h := pattern.search(text, at)) is not None:
        first = _FIRST.match(text, h.end())
        if first is None:
            at = h.end()
            continue
        item = _item(first)
        end = first.end() if item is not None else first.end("a")
        items = [item if item is not None else StepItem(int(first.group("a")), int(first.group("a")))]
        while item is not None and (n := _NEXT.match(text, end)) is not None:
            item = _item(n)
            if item is None:  # "steps 2 and 5 to 3": the list ends at the reversed range's first number
                items.append(StepItem(int(n.group("a")), int(n.group("a"))))
                end = n.end("a")
                break
            items.append(item)
            end = n.end()
        yield StepMention(h.start(), end, tuple(items), text[h.start():end])
        at = end


def named_numbers(text: str, heads: tuple[str, ...] = STEP_HEADS) -> tuple[int, ...]:
    """Every step ``text`` names by number (:func:`step_mentions`), in text order, each once."""
    return tuple(dict.fromkeys(k for m in step_mentions(text, heads) for k in m.steps))


__all__ = ["MAX_RANGE_SPAN", "STEP_HEADS", "STEP_LIST", "UNIT_AFTER", "StepItem", "StepMention", "named_numbers",
           "step_mentions"]
