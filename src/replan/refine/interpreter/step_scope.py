"""The step-scope check: a third guard after the edits, next to ``coverage.unmet`` and
``directions.contradicted`` and of the same kind, independent of the reading (session 9, second wave).

From the request's own words (the normal form, before any rewriting by the readers) it decides
whether the request limits itself to steps it names by number ("step 3", "steps 2 and 4",
"s3" (normalised to "step 3"), "steps 2 to 4", "slower on 2 and 4") and says nothing that could
widen its scope: every/each/all/whole, the rest, the others, "too"/"also" with no step next to
them, a pronoun (it, them, that one), a part of the motion (the way back, the approach), a place
of the plan by name, "the first/last/next/middle ...", an insertion, deletion, move, swap, order or
repetition, "after/before/between step N" (a position, not the step edited), a total. Only then
does it compare with the edits: which steps of the plan before the request had their duration or
label changed, or were deleted (stiffness and other whole-trajectory changes, and inserted steps,
are not looked at). Where a step outside the named ones changed, the reading is asked about
(:func:`scope_question`): what was read, and as alternatives the reading restricted to the named
steps (in the canonical language, which the reader applies exactly) and the reading as it was.
Where the words are not clearly limited, it says nothing.

It lives in its own module, not in ``coverage.py``, because every string literal of
``coverage.py`` is part of the reader's vocabulary (``spelling.grammar_words``/``class_words``).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from replan.bt.payload import SemanticLabel

from ..backend import Question
from ..edits import EditOp, SetDuration, SetLabel, SetStiffness
from . import canonical
from .coverage import Target
from .stepnames import UNIT_AFTER, named_numbers

_WIDENING = re.compile(
    r"\b(?:every\w*|each|all|whole|entire\w*|rest|remaining|others?|also|as well|it|its|itself|them|they|"
    r"their|those|these|this|that|one|ones|way back|back|return\w*|approach\w*|first|last|next|previous|"
    r"prior|middle|final|start\w*|end|ending|beginning|corners?|edges?|centre|center|sides?|rims?|halves|half "
    r"(?:of|the)|add\w*|insert\w*|delet\w*|remov\w*|drop\w*|skip\w*|move|moved|moving|swap\w*|switch\w*|"
    r"order|reorder\w*|revers\w*|repeat\w*|again|twice|thrice|times|copy|copies|duplicat\w*|before|after|"
    r"between|then|total|overall|altogether|same|like (?:steps?|in)|as (?:steps?|in)|except|but|other than|"
    r"instead|only|nothing else|sum|together|combined|trajectory|sequence|plan|program|from|since|onwards?|"
    r"up to|until|till|upto|later|beyond|(?<=\d )on|and so on|etc|just|leave|leaving|keep|keeps|kept|second|third|"
    r"fourth|fifth|sixth|seventh|eighth|ninth|tenth|\d+(?:st|nd|rd|th))\b|\. ?\.")
"""Words that may widen (or move) a request's scope beyond the steps it names by number; "but",
"except", "only", "nothing else" and "instead" too, since they say how the scope is cut, which the
check does not read. A request with any of them is not looked at."""
_TOO_ADDED = re.compile(r"\btoo\b(?= *(?:[,.;!?]|$|\band\b|\bplease\b|\bpls\b))")
"""An additive "too" (at the end of a part): "... and the other one too"; a "too" before a word is a degree."""
_STEP_TOO = re.compile(r"\b(?:steps? \d+(?: \w+)? (?:too|also|as well)|(?:also|too) (?:(?:for|on|in|to) )?"
                       r"(?:the )?steps? \d+)\b")
""""too"/"also" said with a step ("and step 1 too", "also step 4"): an addition the mention names."""
_MARKED = re.compile(r"(?:#|\bnr\.? ?|\bnumber |\bs |\bstep-|\bsteps? #)(\d+)\b|\( (\d+) \)")
"""A number marked as a step some other way than "step N" ("#3", "nr 3", "s 3", "step-3", "(3)")."""
_BARE_LIST = re.compile(r"(?<![\w.])(?=\d+(?: ?, ?| (?:and|&|\+) |, and )\d+\b)")
"""A bare list of numbers ("slower on 2 and 4", "2 and 4 slower", "the 3 and 5", "2 + 4"): steps, when
they are all the numbers said, none has a unit and each is a step of the plan (a "1/2" is a fraction)."""
_NUMBER = re.compile(r"\d+(?:\.\d+)?")


@dataclass(frozen=True)
class StepScope:
    """Steps the edits changed outside the steps the request names as its whole scope."""

    named: tuple[int, ...]
    """The steps the request names by number (of the plan before it)."""
    outside: tuple[int, ...]
    """The steps outside them that the edits changed or deleted."""

    def describe(self) -> str:
        said = ", ".join(map(str, self.named))
        other = ", ".join(map(str, self.outside))
        return (f"your words name only step{'s' if len(self.named) > 1 else ''} {said}, and my reading also "
                f"changes step{'s' if len(self.outside) > 1 else ''} {other}")


def limited_steps(text: str, points: Iterable[str] = (), count: int = 0, request: str = "") -> tuple[int, ...]:
    """The steps a normalised request names by number, where they are its whole scope; empty where
    its words are not clearly limited to them (a widening word, a place named by its words in
    ``points``, or no step named). ``count``: the plan's steps (a bare list of numbers is read as steps
    only where each is one of them); ``request``: the words as said, looked at too (the normal form
    writes "the second one" as "step 2", which may count something else: "the second tilt")."""
    said = _STEP_TOO.sub(" ", text)
    if _WIDENING.search(said) or _TOO_ADDED.search(said) or _WIDENING.search(_STEP_TOO.sub(" ", request.lower())):
        return ()
    places = frozenset(points)
    if places and any(w in places for w in re.findall(r"[a-z]+", said)):
        return ()
    steps = named_numbers(text)
    if steps:
        return steps
    bare = _BARE_LIST.sub("steps ", _MARKED.sub(lambda m: f"step {m.group(1) or m.group(2)}", text))
    steps = named_numbers(bare)
    if not steps or re.search(rf"\d+{UNIT_AFTER}", text):
        return ()
    numbers = {int(float(n)) for n in _NUMBER.findall(text)}
    return steps if numbers == set(steps) and max(steps) <= count else ()


def widened(text: str, before: Sequence[tuple[Target, float]], after: Sequence[tuple[Target, float]],
            origin: Sequence[int | None], points: Iterable[str] = (), request: str = "") -> StepScope | None:
    """The third guard, independent of the reading: where the normalised request ``text`` limits
    itself to steps named by number (:func:`limited_steps`), the steps outside them whose label or
    duration the edits changed, or which they deleted (None when there are none, or the words are
    not clearly limited). ``before``/``after``/``origin`` as for ``coverage.unmet``; ``request`` as said."""
    named = limited_steps(text, points, len(before), request)
    if not named:
        return None
    changed = {o for (lab, dur), o in zip(after, origin, strict=True)
               if o is not None and 1 <= o <= len(before) and
               (lab != before[o - 1][0] or abs(dur - before[o - 1][1]) > 1e-6)}
    changed |= {k for k in range(1, len(before) + 1) if k not in origin}
    outside = tuple(sorted(changed - set(named)))
    return StepScope(named, outside) if outside else None


def restricted(scope: StepScope, before: Sequence[tuple[Target, float]], after: Sequence[tuple[Target, float]],
               origin: Sequence[int | None], node: int, stiffness: tuple[str, str]) -> str | None:
    """The reading restricted to the named steps, as a canonical request (None when the named steps
    kept their labels and durations and the stiffness stayed, or a step cannot be said)."""
    ops: list[EditOp] = []
    for k in scope.named:
        if not 1 <= k <= len(before) or origin.count(k) != 1:
            continue
        lab, dur = after[origin.index(k)]
        old, was = before[k - 1]
        if lab != old:
            if not isinstance(lab, SemanticLabel):
                return None
            ops.append(SetLabel(node=node, steps=[k], ip=lab.ip, vertical=lab.vertical, axis=lab.axis,
                                angle_deg=lab.angle_deg))
        if abs(dur - was) > 1e-6:
            ops.append(SetDuration(node=node, steps=[k], duration_s=round(dur, 3)))
    if stiffness[1] != stiffness[0]:
        ops.append(SetStiffness(node=node, stiffness=stiffness[1]))  # type: ignore[arg-type]
    return canonical.render(ops) if ops else None


def scope_question(request: str, scope: StepScope, understood: Sequence[str], applied: str | None,
                   limited: str | None) -> Question:
    """Ask instead of applying a reading that changes steps the request does not name: what was
    read, why it is in doubt, and as alternatives the reading restricted to the named steps and the
    reading as it was."""
    alternatives = tuple(dict.fromkeys(a for a in (limited, applied) if a))
    return Question(f"I read '{request.strip()[:120]}' as: {'; '.join(understood) or 'a change'}. But "
                    f"{scope.describe()}. Which did you mean?", tuple(understood), (), alternatives)


__all__ = ["StepScope", "limited_steps", "restricted", "scope_question", "widened"]
