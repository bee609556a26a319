"""Definite descriptions of steps, resolved against the plan ("the first tilt", "the return").

People name a step by what it does rather than by its number: "the first tilt", "the deepest
tilt", "the tilting steps", "the return", "the way back". A definite description refers to the
steps of the plan (the discourse model) that have the property it names, so it is resolved here,
before the clause grammar reads the request, into the step numbers it denotes ("step 2",
"steps 2 to 3", "the last step"). A description is resolved only when exactly the plan's steps
make it true; one the plan does not satisfy (no tilted step, a last step that does not return) is
left as said, and the coverage of the clause then asks about it.

- An ordinal or superlative with a tilt noun ("the first tilt", "the second pour", "the deepest
  tilt") picks among the pouring poses (tilted by at least ``pouring.MIN_POUR_DEG``) in order.
- A bare ordinal with "one" after such a description ("the first tilt is fine but the second one
  ...") takes its head noun from it (nominal ellipsis), so it names the second tilt, not step 2.
- A plural with a tilt adjective ("the tilting steps") names all the pouring poses.
- "The return" names the last step when it goes back to the start (the first pose's point,
  untilted): the tilt back of a pouring plan.

A reference to what the previous request did ("make it slower", "that one should touch too",
"the new step", "the step you just added", "that corner", "those steps") is resolved by
:func:`resolve_focus` against the :class:`~replan.refine.backend.Focus` the refiner passes: the
steps the last applied request touched or added, numbered as they are now. Without a focus the
words stay as said (and the request asks, as before); a singular reference to a focus of several
steps asks which one. "It" is read as the focus only when the focus is one step and the request
names no step itself; otherwise "it" keeps its old reading (the whole motion).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from itertools import pairwise

from replan.bt import SemanticLabel

from ..backend import Focus, Question
from . import pouring, words
from .lexicon import IPMention, Lexicon
from .stepnames import STEP_LIST, step_mentions
from .text import normalize
from .units import SECOND_WORDS

_ORDINAL = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4,
            "last": -1, "final": -1, "penultimate": -2}
_POSITIVE = ("big", "deep", "steep", "large", "main", "max", "maximum")
_POSITIVE_LEAST = ("small", "shallow", "slight", "little", "gentle", "min", "minimum")
_SUPERLATIVE = ("deepest", "steepest", "biggest", "largest", "strongest", "greatest", "furthest", "farthest",
                "highest", "sharpest", "fullest", "maximal", "maximum", "max",
                *_POSITIVE)
"""A definite description with the positive degree and the tilt noun picks the extreme among the
tilts as the superlative does ("the big tilt" of -45 and -90 is the -90 one); without the noun
("go straight to the big one") it is not read as a tilt (see ``_ELLIPSIS``)."""
_LEAST = ("smallest", "shallowest", "slightest", "gentlest", *_POSITIVE_LEAST)
_RANK = "|".join([*_ORDINAL, *_SUPERLATIVE, *_LEAST])
_ELLIPTIC_RANK = "|".join(r for r in [*_ORDINAL, *_SUPERLATIVE, *_LEAST]
                          if r not in (*_POSITIVE, *_POSITIVE_LEAST, "penultimate"))
_DET = r"(?:the|that|this|your|its)"
_TILT_NOUN = r"(?:tilts?|tilting|tilted|pours?|pouring|inclinations?)"
_DESCRIPTION = re.compile(rf"(?:\b{_DET} |^|(?<=\bof )|(?<=\bbefore )|(?<=\bafter ))"
                          rf"({_RANK}) {_TILT_NOUN}(?: (?:steps?|poses?|moves?|movements?|ones?|"
                          rf"positions?))?\b(?! back)")
_ELLIPSIS = re.compile(rf"(?:\b{_DET} |(?<=, )|(?<=\band ))({_ELLIPTIC_RANK})(?: (?:one|1))?\b"
                       r"(?! (?:step|pose|time)s?\b)")
_PLURAL = re.compile(r"\b(?:the|all the|all|those|these) (?:tilting|tilted|pouring|inclined) (?:steps|poses|moves|"
                     r"movements|ones|positions)\b")
_RETURN = re.compile(rf"\b{_DET} (?:(?:last|final) )?(?:return|way back|tilt back|tilting back|move back|movement "
                     r"back|trip back|going back|coming back|step back|motion back)(?: (?:step|move|movement|motion|"
                     r"pose|part))?(?: (?:to (?:the )?(?:start|beginning|starting (?:point|pose)|rest)|home))?\b")


@dataclass(frozen=True)
class Resolved:
    """A description and the steps it was read as."""

    said: str
    steps: tuple[int, ...]

    def describe(self) -> str:
        which = f"step {self.steps[0]}" if len(self.steps) == 1 else \
            f"steps {', '.join(str(s) for s in self.steps)}"
        return f"read '{self.said}' as {which}"


def return_step(labels: list[SemanticLabel]) -> int | None:
    """The last step when it goes back to the start (the first pose's point and height, untilted
    in a pouring plan), else None."""
    if len(labels) < 3:
        return None
    first, last = labels[0], labels[-1]
    if (last.ip, last.vertical) != (first.ip, first.vertical):
        return None
    if pouring.is_pouring(labels) and abs(last.angle_deg) >= pouring.MIN_POUR_DEG:
        return None
    return len(labels)


def _tilts(labels: list[SemanticLabel]) -> list[int]:
    return [i for phase in pouring.phases(labels) for i in phase]


def _pick(rank: str, tilts: list[int], labels: list[SemanticLabel]) -> int | None:
    if rank in _SUPERLATIVE:
        return max(tilts, key=lambda i: (abs(labels[i - 1].angle_deg), -i)) if tilts else None
    if rank in _LEAST:
        return min(tilts, key=lambda i: (abs(labels[i - 1].angle_deg), i)) if len(tilts) > 1 else None
    k = _ORDINAL[rank]
    if k < 0:  # "the last tilt", "the second to last tilt" (said "the penultimate tilt")
        return tilts[k] if len(tilts) >= -k else None
    return tilts[k - 1] if 1 <= k <= len(tilts) else None


_UNPICKED = re.compile(rf"\b(?:{_DET} )?(?:first|1st|second|2nd|third|3rd|fourth|4th|fifth|5th|last|final|penultimate|"
                       rf"(?:second|2nd|next)[ -]to[ -]last|{'|'.join(_SUPERLATIVE)}) {_TILT_NOUN}\b(?! back)")


def unpicked_tilt(text: str, labels: list[SemanticLabel]) -> Question | None:
    """A question when ``text`` (after :func:`resolve`) still counts tilts the plan does not have:
    "the second to last tilt" of a cleaning plan (no tilts) or "the fourth tilt" of two. Left as said,
    the rest of the clause would read as a wish for every step."""
    m = _UNPICKED.search(text)
    if m is None:
        return None
    tilts = _tilts(labels)
    has = (f"this plan's tilts are {steps_text(tilts)}" if tilts else "this plan has no tilting steps")
    return Question(f"'{m.group(0).strip()}': {has}. Which step do you mean?", (), (m.group(0).strip(),),
                    tuple(f"step {k}" for k in (tilts or range(1, len(labels) + 1))))


def steps_text(steps: list[int]) -> str:
    if len(steps) == 1:
        return f"step {steps[0]}"
    if steps == list(range(steps[0], steps[-1] + 1)):
        return f"steps {steps[0]} to {steps[-1]}"
    return "steps " + " and ".join(str(s) for s in steps)


_COUNT = {"2": 2, "two": 2, "3": 3, "three": 3, "4": 4, "four": 4}
_MIDDLE = re.compile(r"\bthe (?:middle|central|centre|center|inner) (?:(2|two|3|three|4|four) )?"
                     r"(steps?|ones?|poses?|moves?|movements?)\b(?! (?:more|extra|additional|again)\b| time\b)")


def _middle(text: str, n: int, found: list[Resolved]) -> str:
    """'the middle two steps', 'the middle step': the central steps of the trajectory (k of n with
    as many before as after them); a middle that does not exist (one middle step of an even
    number) is left as said, and the coverage asks."""
    def sub(m: re.Match[str]) -> str:
        plural = m.group(2).endswith("s")
        k = _COUNT[m.group(1)] if m.group(1) else (1 if not plural else 0)
        if k == 0 or k >= n or (n - k) % 2:
            return m.group(0)
        first = (n - k) // 2 + 1
        steps = list(range(first, first + k))
        found.append(Resolved(m.group(0), tuple(steps)))
        return steps_text(steps)

    return _MIDDLE.sub(sub, text)


def resolve(text: str, labels: list[SemanticLabel]) -> tuple[str, tuple[Resolved, ...]]:
    """``text`` (lower case) with the step descriptions the plan satisfies replaced by step numbers."""
    found: list[Resolved] = []
    tilts = _tilts(labels)
    out = text
    head_seen = False
    if tilts:
        def one(m: re.Match[str]) -> str:
            nonlocal head_seen
            step = _pick(m.group(1), tilts, labels)
            if step is None:
                return m.group(0)
            head_seen = True
            found.append(Resolved(m.group(0).strip(), (step,)))
            lead = m.group(0)[:len(m.group(0)) - len(m.group(0).lstrip())]
            return f"{lead}the tilt of step {step}"  # the head noun still says what changes: the tilt

        # "the big tilt, the second one": an apposition counts tilts, like "the second tilt"
        out = re.sub(rf"\b{_DET} (?:[a-z]+ )?{_TILT_NOUN}(?:,? (?:uh|um|er|i mean|like))*,? (?:the|that) ({_RANK}) "
                     r"(?:one|1)\b", r"the \1 tilt", out)
        out = re.sub(rf"\b(?:second|2nd|next)[ -]to[ -]last(?= {_TILT_NOUN}\b)", "penultimate", out)
        out = _DESCRIPTION.sub(one, out)
        if head_seen:  # "the second one" after "the first tilt": the same head noun
            out = _ELLIPSIS.sub(one, out)

        def plural(m: re.Match[str]) -> str:
            found.append(Resolved(m.group(0), tuple(tilts)))
            return steps_text(tilts)

        out = _PLURAL.sub(plural, out)
        counted = re.compile(rf"\b(?:the|both|both the|both of the|those|these) (?:({'|'.join(_COUNT)}) )?"
                             rf"(?:tilts|pours|tiltings|(?:tilting|tilted|pouring|inclined) (?:steps|poses|moves|"
                             rf"movements|ones|1s|positions))\b")

        def counted_plural(m: re.Match[str]) -> str:  # "the two tilts", "both tilts": when there are that many
            k = _COUNT[m.group(1)] if m.group(1) else (2 if m.group(0).startswith("both") else len(tilts))
            if k != len(tilts):
                return m.group(0)
            return plural(m)

        out = counted.sub(counted_plural, out)
    out = _middle(out, len(labels), found)
    back = return_step(labels)
    if back is not None:
        def ret(m: re.Match[str]) -> str:
            found.append(Resolved(m.group(0), (back,)))
            return "the last step"

        out = _RETURN.sub(ret, out)
    return out, tuple(found)


_NEIGHBOUR = (r"(?:\bthe |^|(?<=[,;:.] ))(?:step|1|pose|move|movement|tilt) "
              r"(?:right |just |immediately |directly )?(after|before) "
              r"(?:of )?(?:the )?")
_APPROACHING = (r"\b(?:(?:when|while|as)(?: it is| you are)? approaching|during the approach)"
                r"(?: (?:to |of )?{obj})?\b")
_GETTING_THERE = (r"\b(?P<lead>takes|take|took|taking|forever|ages|long|slow|slowly|time) (?:to get|getting|to reach|"
                  r"reaching|to go|going|to move|moving|to come|coming) (?:over )?(?:to )?{obj}\b")
"""The time it takes to get to the background object ("it takes forever to get to the glass"): the approach."""


def resolve_normal(normal: str, labels: list[SemanticLabel], points: list[str],
                   objects: frozenset[str], lexicon: Lexicon | None = None) -> tuple[str, tuple[Resolved, ...]]:
    """The relative descriptions of a normalised request: "the step after the top right corner"
    (the step after the one that visits it, when exactly one does), "the step right before step 4"
    / "before the last step", "when approaching the glass" (the approach, step 1)."""
    found: list[Resolved] = []
    n = len(labels)

    def shifted(m: re.Match[str], at: int, said: str | None = None) -> str:
        k = at + (1 if m.group(1) == "after" else -1)
        if k == 0:  # "the step before step 1": no step of the plan, never step 1 itself
            return "step 0"
        if not 1 <= k <= n:
            return m.group(0)
        found.append(Resolved(said or m.group(0), (k,)))
        return f"step {k}"

    out = _ordinal_pair(_exceptive(_step_list(normal), n), n)
    out = _bare_step_numbers(out, n)
    out = re.sub(r"(?:\bthe |^|(?<=[,;:.] )|(?<=\band ))(first|last|final) ([2-9])\b"
                 r"(?! (?:steps|ones|1s|poses|moves|movements|points|positions|s|sec|"
                 r"secs|seconds?|deg|degrees|times|of)\b)", lambda m: f"the {m.group(1)} {m.group(2)} steps", out)
    def and_next(m: re.Match[str]) -> str:  # "step 2 and the next one": its neighbour in the same request
        k = int(m.group(1))
        j = k + 1 if m.group(2) else k - 1
        return f"steps {min(k, j)} and {max(k, j)}" if 1 <= j <= n else m.group(0)

    out = re.sub(r"\bstep (\d+) and (?:also )?(?:(the next (?:1|step|pose)|the (?:1|step|pose) (?:right |just )?"
                 r"after (?:it|that))|the previous (?:1|step|pose)|the (?:1|step|pose) (?:right |just )?before "
                 r"(?:it|that))\b", and_next, out)
    if n >= 2:  # "the last but one step": the one before the last
        out = re.sub(r"\bthe (?:last|final) but (?:1|one)(?: (?:step|1|pose|move))?\b", f"step {n - 1}", out)
    # "the next one after step 2", "the previous step of the biggest tilt", "the step previous to the centre":
    # a neighbour said with its direction twice is the neighbour, never a range ("everything after step 2")
    out = re.sub(r"\b(?:the )?(?:next|following|subsequent) (1|step|pose|move|movement) ((?:right |just |immediately |"
                 r"directly )?)after\b", r"the \1 \2after", out)
    out = re.sub(r"\b(?:the )?(?:previous|preceding|prior) (1|step|pose|move|movement) ((?:right |just |immediately |"
                 r"directly )?)(?:before|of|to)\b|\bthe (1|step|pose|move|movement) (?:previous|prior) to\b",
                 lambda m: f"the {m.group(1) or m.group(3)} {m.group(2) or ''}before", out)
    out = _ellipsis_point(out, lexicon)
    out = _described_step(out, labels, lexicon, found)
    out = _located_complaint(out, labels, lexicon, found)
    # "the step where it goes under the top edge, yeah that one, bring it up": a step said as a topic and
    # taken up again by "that one" is that step
    out = re.sub(r"\b(step \d+)\s*[.,;]?\s*(?:(?:yes|yeah|yep|right|exactly|ok|okay) )?(?:that|this) (?:1|step|pose)\b"
                 r"\s*,?\s*", r"\1 , ", out)
    out = _step_between(out, labels, lexicon, found)
    out = _timed_move(out, labels, lexicon, found)
    out = _on_the_way(out, labels, lexicon, found)
    out = re.sub(_NEIGHBOUR + r"(?:tilt of )?step (\d+)\b", lambda m: shifted(m, int(m.group(2))), out)
    out = re.sub(_NEIGHBOUR + r"(?:last|final) (?:step|1|pose)\b", lambda m: shifted(m, n), out)
    out = re.sub(_NEIGHBOUR + r"(?:last|final)\b(?! (?:\d|step|1|pose|steps|poses|tilt|turn|time)\b)",
                 lambda m: shifted(m, n), out)  # "the one before the last": its noun left out
    # "before the last step, clean the corner": a place in the path said by the step's position (the
    # neighbours, "the step before the last step", are read above)
    # ("after the last step" is the end of the path, read as such by the readers)
    out = re.sub(r"\b(?:(before|after|following) the (?:very )?first|(before) the (?:very )?(?:last|final)) "
                 r"(?:step|1|pose|move)\b",
                 lambda m: f"{m.group(1)} step 1" if m.group(1) else f"{m.group(2)} step {n}", out)
    for ip in sorted(points, key=len, reverse=True):
        visits = [i for i, l in enumerate(labels, start=1) if normalize(l.ip) == ip]
        if len(visits) == 1:
            at = visits[0]
            out = re.sub(_NEIGHBOUR + re.escape(ip) + r"\b", lambda m: shifted(m, at), out)  # noqa: B023
    out = _neighbour_of_named_point(out, labels, lexicon, shifted)
    if n >= 2 and labels[0].vertical == "above":
        obj = "(?:the )?(?:" + "|".join(re.escape(o) for o in sorted(objects)) + ")" if objects else "(?!)"
        def approach(m: re.Match[str]) -> str:
            found.append(Resolved(m.group(0), (1,)))
            return "at step 1"

        out = re.sub(_APPROACHING.format(obj=obj), approach, out)
        def getting(m: re.Match[str]) -> str:
            found.append(Resolved(m.group(0)[len(m.group("lead")) + 1:], (1,)))
            return f"{m.group('lead')} at step 1"

        out = re.sub(_GETTING_THERE.format(obj=obj), getting, out)

        def first(m: re.Match[str]) -> str:
            found.append(Resolved(m.group(0), (1,)))
            return "step 1"

        out = re.sub(r"\bthe approach(?: (?:step|pose|move|movement|motion))?\b", first, out)
        # "the step after the approach": the approach's neighbour
        out = re.sub(_NEIGHBOUR + r"step (1)\b(?! (?:and|to|-)\b)", lambda m: shifted(m, 1), out)
    return out, tuple(found)


def _neighbour_of_named_point(normal: str, labels: list[SemanticLabel], lexicon: Lexicon | None,
                              shifted: Callable[[re.Match[str], int, str], str]) -> str:
    """'The step after the centre', 'the pose before the upper left corner': the point said in any
    of its names (the lexicon's synonyms), not only in the plan's own spelling; the neighbour of the
    one step that visits it. A point visited by no step or by several is left as said."""
    if lexicon is None:
        return normal
    out = normal
    for m in reversed(list(re.finditer(_NEIGHBOUR, out))):
        said = [p for p in _mentions(out[m.end():], lexicon) if p.start == 0]
        if not said:
            continue
        visits = _visits(labels, said[0].ip or "")
        if len(visits) != 1:
            continue
        new = shifted(m, visits[0], m.group(0) + said[0].text)
        if new != m.group(0):
            out = out[:m.start()] + new + out[m.end() + said[0].end:]
    return out


_BARE_SUBJECT = re.compile(r"(?:^|(?<=, )|(?<=; ))([1-9])(?= (?:is the 1 (?:that|which)|"
                           r"should (?:be|go|move|turn|touch)|belongs|needs to (?:be|go|move)|must (?:be|go|move))\b)"
                           r"|\bleave ([1-9]) (?=alone\b|as it is\b)"
                           r"|(?:^|(?<=, )|(?<=; )|(?<=(?<![\d] )\band ))([1-9])"
                           r"(?= (?:to|at|on|onto|over|goes to|go to|"
                           r"moves? to|"
                           r"-> ?|=> ?)(?: the)? (?:(?:top|bottom|left|right|upper|lower|far|near|middle) |"
                           r"(?:center|centre|middle)\b))")


def _bare_step_numbers(normal: str, n: int) -> str:
    """'leave 4 alone, 5 is the one that belongs at the center': a bare number as the subject of a
    clause about a step, or as what to leave alone, is a step number (when the plan has that step);
    so is one that starts a clause and is sent to a place: '4 to the bottom left corner, 5 to the
    bottom right' (never a range, '2 to 5': a place word must follow)."""
    def sub(m: re.Match[str]) -> str:
        k = int(m.group(1) or m.group(2) or m.group(3))
        if k > n:
            return m.group(0)
        return f"leave step {k} " if m.group(2) else f"step {k}"

    def span(m: re.Match[str]) -> str:  # "2 to 4 should touch": a bare range as the subject
        a, b = int(m.group(1)), int(m.group(2))
        return f"steps {a} to {b}" if a < b <= n else m.group(0)
    normal = _BARE_RANGE.sub(span, normal)

    def objects(m: re.Match[str]) -> str:  # "swap 3 and 4", "delete 2": the objects of a verb of steps
        a, b = int(m.group(2)), int(m.group(4)) if m.group(4) else None
        if a > n or (b is not None and b > n):
            return m.group(0)
        if b is None:
            return f"{m.group(1)} step {a}"
        joint = m.group(3).strip()
        return f"{m.group(1)} step {a} with step {b}" if joint == "with" else f"{m.group(1)} steps {a} {joint} {b}"
    normal = _BARE_OBJECTS.sub(objects, normal)
    return _BARE_SUBJECT.sub(sub, normal)


_BARE_OBJECTS = re.compile(r"\b(swap|switch|exchange|interchange|trade|delete|remove|skip|drop|omit|lose|duplicate)"
                           r" ([1-9])(?:( and | & | with | , | or )([1-9]))?\b"
                           rf"(?! ?(?:{SECOND_WORDS}|deg|degrees|times|more|x|steps|poses|points|ones|%|percent)\b)"
                           r"(?! ?(?:-|to|through)\b)")
"""Bare numbers as the objects of a verb whose objects are steps ("swap 3 and 4", "delete 2")."""


_BARE_RANGE = re.compile(r"(?:^|(?<=, )|(?<=; ))([1-9]) (?:to|-|through|thru) ([1-9])(?= (?:should|must|need|needs|"
                         r"have to|has to|are|can|could|will|would)\b)")


_BARE_LIST = re.compile(r"\bsteps (\d+)((?: \d+)+)\b"
                        rf"(?! (?:{SECOND_WORDS}|deg|degrees|times|mm|cm|m)\b)")


def _step_list(normal: str) -> str:
    """'steps 2 3 4 5' (numbers said one after another, as speech transcribes them): a list of
    steps, written as one ("steps 2 , 3 , 4 and 5", the normal form of commas); a number followed
    by a unit is no step."""
    def listed(m: re.Match[str]) -> str:
        nums = [m.group(1), *m.group(2).split()]
        return "steps " + " , ".join(nums[:-1]) + " and " + nums[-1]

    return _BARE_LIST.sub(listed, normal)


_UNIVERSAL_BUT = re.compile(
    r"\b((?:all(?: of)?(?: the)? (?:steps|poses|points|moves|1s|other steps)"
    r"|every (?:single )?(?:step|pose|point|move|1)|each (?:step|pose|1)|everything|all of them|all)) "
    r"(?:but not|but|except for|apart from|other than|besides|save for|except) (?:for )?"
    rf"(?:(?:the )?({STEP_LIST})|(\d+)\b|the (first|last|final)(?: (?:step|1|pose|move))?)")


_LATE_EXCEPTION = re.compile(
    r"^(?P<lead>(?:(?:please )?(?:make|set|let|have|turn|get|move|put|give|do) )?)"
    r"(?P<uni>all(?: of)?(?: the)? (?:steps|poses|moves)|every (?:single )?(?:step|pose|move)|each (?:step|pose|move)"
    r"|all of them|all(?= (?:\w+ )?(?:faster|slower|quicker|longer|shorter)\b)) "
    r"(?P<pred>(?!except\b|but\b|apart\b|other\b)[^,;.]*?) (?:, )?"
    rf"(?P<ex>(?:but not|but|except(?: for)?|apart from|other than|save for) (?:for |on )?(?:the )?{STEP_LIST})"
    r"(?= *(?:please *)?$)")


def _exceptive(normal: str, n: int) -> str:
    """'every step but step 2', 'all steps but the last one', 'everything apart from step 3': after a
    universal quantifier over the steps, 'but' is exceptive (the step it names is left out), not a
    contrast between two clauses; written as 'all steps except step N', which the clause grammar
    reads."""
    def sub(m: re.Match[str]) -> str:
        mentions = step_mentions(m.group(2)) if m.group(2) else []
        said = mentions[0] if mentions else None
        if said is not None and len(said.steps) > 1:  # "all steps but steps 2 and 3": the steps as said
            return f"all steps except {said.span}"
        if len(mentions) > 1:  # "every step except step 2 or step 3": each step said (not only the first)
            return "all steps except " + steps_text(sorted({k for s in mentions for k in s.steps}))
        k = (said.steps[0] if said else int(m.group(3) or 0)) or (1 if m.group(4) == "first" else n)
        return f"all steps except step {k}"

    # "make every step faster except steps 2 and 3", "... but not step 2 or step 3": the exception said
    # after the predicate belongs to the universal; said next to it
    out = _LATE_EXCEPTION.sub(lambda m: f"{m.group('lead')}{m.group('uni')} {m.group('ex')} {m.group('pred')}", normal)
    out = _UNIVERSAL_BUT.sub(sub, out)
    # "keep everything on the tray except the first step": "everything" is the steps, not the surface
    return re.sub(r"\beverything\b(?=(?: (?!except|but|apart)\w+){1,6} (?:except(?: for)?|apart from|other than|"
                  r"besides|save for) (?:the )?steps? \d)", "all steps", out)


_ORD = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "last": -1, "final": -1}
_ORDINAL_PAIR = re.compile(rf"\bthe ({'|'.join(_ORD)}) (?:and|or) (?:the )?({'|'.join(_ORD)}) "
                           r"(?:steps|ones|1s|poses|moves|points|positions|1|step|pose|move)\b")


def _ordinal_pair(normal: str, n: int) -> str:
    """'the first and last steps', 'the first and the last one': two ordinals sharing one head noun
    (coordination inside the noun phrase) name two steps."""
    def sub(m: re.Match[str]) -> str:
        a, b = (_ORD[g] if _ORD[g] > 0 else n for g in (m.group(1), m.group(2)))
        if not (1 <= a <= n and 1 <= b <= n) or a == b:
            return m.group(0)
        return f"step {a} and step {b}"

    return _ORDINAL_PAIR.sub(sub, normal)


_SIDE = ("left", "right", "top", "bottom", "upper", "lower")


def _mentions(normal: str, lexicon: Lexicon | None) -> list[IPMention]:
    if lexicon is None:
        return []
    return [m for m in lexicon.find(normal) if isinstance(m, IPMention) and m.ip is not None]


def _ellipsis_point(normal: str, lexicon: Lexicon | None) -> str:
    """Nominal ellipsis of a point's head noun: 'from the left midpoint to the right 1' is the right
    midpoint; the head is taken from the nearest point said before, and only a point name the
    reference has is made (else the words stay as said, and the coverage asks)."""
    if lexicon is None:
        return normal
    out = normal
    for m in reversed(list(re.finditer(rf"\bthe ({'|'.join(_SIDE)}) (?:1|one)\b", normal))):
        said = [r for r in _mentions(normal[:m.start()], lexicon)]
        if not said:
            continue
        prev = said[-1].ip or ""
        parts = re.split(r"([ -])", prev)
        sides = [k for k, w in enumerate(parts) if w in _SIDE]
        if len(sides) != 1:
            continue
        parts[sides[0]] = m.group(1)
        made = "".join(parts)
        if made in lexicon.ips and made != prev:
            out = out[:m.start()] + f"the {normalize(made)}" + out[m.end():]
    return out


def _visits(labels: list[SemanticLabel], ip: str) -> list[int]:
    return [i for i, l in enumerate(labels, start=1) if l.ip == ip]


def _one_visit(labels: list[SemanticLabel], ip: str) -> int | None:
    """The step that visits ``ip`` when one does (after the approach when the approach is there too)."""
    hits = _visits(labels, ip)
    if len(hits) > 1 and labels[0].vertical == "above" and hits[0] == 1:
        hits = hits[1:]
    return hits[0] if len(hits) == 1 else None


_WHERE_IT_GOES = re.compile(
    r"\bthe (?:step|1|pose|move|movement|part|bit|point) (?:where|in which|when|that|which) (?:(?:it|the \w+|you|we) )?"
    r"(?:(?:only|just|first|then) )?(?:goes|go|is|moves|visits|touches|wipes|sits|hovers|dips|stops|reaches|heads|"
    r"passes|gets|comes)(?: (?:down|up|over|back|across))?(?: (?:to|under|over|above|below|beneath|at|on|into|by|"
    r"near|past|through|onto|towards?|in))?(?: the)? $")
"""A step described by a relative clause, "the step where it goes under the top edge", "the one
that visits the center": the step at the point it names (as "the step at the center")."""


_GOING_ON = re.compile(
    r"\b(before|after) (?:(?:it|you|we|the \w+) )?(?:heading|heads|head|going|goes|go|moving|moves|move|getting|gets|"
    r"continuing|continues|carrying on|travel\w*|returning|returns|coming|comes|reaching|reaches|visiting|visits)"
    r"(?: (?:on|back|over|down|up|across))?(?: (?:to|towards?|onto|into))?(?: the)? $")
""""Before heading to the left edge", "after it goes to the center": the move to a point the plan
already visits, as a position ("before step 4"), not a new visit of it."""


def _described_step(normal: str, labels: list[SemanticLabel], lexicon: Lexicon | None,
                    found: list[Resolved]) -> str:
    """'the step at the center', 'the center step': the step that visits that point, when exactly
    one does; otherwise left as said (the coverage asks which)."""
    out = normal
    for r in reversed(_mentions(normal, lexicon)):
        at = _one_visit(labels, r.ip or "")
        if at is None:
            continue
        before, after = out[:r.start], out[r.end:]
        if re.search(r"\bstep \d+\b", before) and re.search(
                r"\b(?:instead of|rather than|in place of|not|but not|and not|no longer|away from) (?:the )?$", before):
            continue  # "put step 2 on X instead of the left one": the place rejected, not another step
        going = _GOING_ON.search(before)
        if going is not None:  # "visit X before heading to the left edge": before the step at the left edge
            found.append(Resolved(out[going.start():r.end], (at,)))
            out = before[:going.start()] + f"{going.group(1)} step {at}" + after
            continue
        lead = re.search(r"\bthe (?:step|1|pose|move) (?:at|over|on|above|by|near|with) (?:the )?$", before) or \
            re.search(_WHERE_IT_GOES, before)
        if lead is not None:
            found.append(Resolved(out[lead.start():r.end], (at,)))
            out = before[:lead.start()] + f"step {at}" + after
            continue
        # "the centre one", never "the centre once more" ("the centre 1 more time")
        tail = re.match(r" (?:step|1|pose)\b(?! (?:more|extra|additional|other|again)\b| time\b)", after)
        head = re.search(r"\b(?:the|that|this) $", before)
        bare = re.search(r"(?:^|[:;,] )$", before)  # telegraphic, no article: "reorder: center pose after ..."
        inside = re.search(r"(?:^|\s)the \S", out[r.start:r.end])  # a mention may start with a vocabulary
        start = head.start() if head is not None else (r.start + inside.start() + (inside.group(0)[0] == " ")
                                                       if inside is not None else
                                                       r.start if bare is not None else None)  # word ("lower the ...")
        if tail is not None and start is not None:
            found.append(Resolved(out[start:r.end + tail.end()], (at,)))
            out = out[:start] + f"step {at}" + after[tail.end():]
    return out


_COMPLAINT = re.compile(rf"(?:{words.COLLISION})|\b(?:dig|digs|digging|dug|scrape[sd]?|scraping|scratch(?:es|ed|ing)?|"
                        r"gouge[sd]?|gouging|grind(?:s|ing)?|drag(?:s|ged|ging)?|skid(?:s|ding)?)\b"
                        r"|\btoo (?:fast|slow|hard|deep|low|high|stiff|soft|jerky|rough|much)\b")
_NO_LOCATIVE = re.compile(r"\b(?:go|goes|going|went|move|moves|moving|put|place|send|bring|visit\w*|add|insert|"
                          r"include|wipe|clean|scrub|start|starts|end|ends|finish|stop|instead|rather|not|never|"
                          r"step \d+|steps|then|before|after|between|from|keeps?|always|mess|dirt|dirty)\b")
_LOCATIVE = re.compile(r"\b(?:in|at|on|around|near|over|by) (?:the )?$")


def _located_complaint(normal: str, labels: list[SemanticLabel], lexicon: Lexicon | None,
                       found: list[Resolved]) -> str:
    """A complaint said with where it happens, "the sponge is digging into the tray in the middle",
    "it bangs into the tray at the left edge": the place is a locative (where the fault is), not a
    goal, so it names the step that visits it, when exactly one does and the request names no step
    and no verb of going (else the words stay as said)."""
    out = normal
    if not _COMPLAINT.search(out) or _NO_LOCATIVE.search(out):
        return out
    # "in the middle" as where something happens is the center (as a name, "middle" is the mid points)
    middle = [IPMention(m.start(1), m.end(1), "center", m.group(1))
              for m in re.finditer(r"\bin the (middle(?: of (?:the )?[a-z]+)?)\s*(?:[,;.]|$)", out)]
    for r in sorted([*_mentions(normal, lexicon), *middle], key=lambda r: r.start, reverse=True):
        lead = _LOCATIVE.search(out[:r.start])
        at = _one_visit(labels, r.ip or "")
        if lead is None or at is None:
            continue
        found.append(Resolved(out[lead.start():r.end], (at,)))
        out = out[:lead.start()] + f"at step {at}" + out[r.end:]
    return out


def _step_between(normal: str, labels: list[SemanticLabel], lexicon: Lexicon | None, found: list[Resolved]) -> str:
    """'the step between the bottom left corner and the left edge': the steps the plan makes between
    its visits of the two points, when it visits each once (one step between: that step)."""
    said = _mentions(normal, lexicon)
    for a, b in reversed(list(pairwise(said))):
        if not re.fullmatch(r" (?:and|to) (?:the )?", normal[a.end:b.start]):
            continue
        lead = re.search(r"\bthe (?:step|1|pose|point|move|position)s? (?:in )?between (?:the )?$", normal[:a.start])
        i, j = _one_visit(labels, a.ip or ""), _one_visit(labels, b.ip or "")
        if lead is None or i is None or j is None or abs(i - j) < 2:
            continue
        steps = tuple(range(min(i, j) + 1, max(i, j)))
        found.append(Resolved(normal[lead.start():b.end], steps))
        normal = normal[:lead.start()] + steps_text(list(steps)) + normal[b.end:]
    return normal


_TIMED = re.compile(r"\b(?:slow\w*|fast\w*|quick\w*|speed\w*|hurr\w*|ages|forever|long\w*|short\w*|drag\w*|"
                    r"rush\w*|time|times|seconds?|secs?|s|takes?|taking|took|sluggish|snappy|zippy|leisurely)\b")
"""Words of the time a move takes: with one, 'from A to B' is the move that arrives at B."""


def _timed_move(normal: str, labels: list[SemanticLabel], lexicon: Lexicon | None, found: list[Resolved]) -> str:
    """'it takes ages to get from A to B', 'the move from A over to B drags': where the plan goes from
    A straight to B once, the time said is that of the step that arrives at B (a step's duration is
    the time to reach its pose), never of every step, and no new pose is added."""
    if _TIMED.search(normal) is None:
        return normal
    said = _mentions(normal, lexicon)
    for a, b in reversed(list(pairwise(said))):
        if not re.fullmatch(r" (?:(?:over|across|back|all the way|right) )?(?:to|towards|into) (?:the )?",
                            normal[a.end:b.start]):
            continue
        lead = re.search(r"(?:\b(?:the (?:move|motion|movement|way|trip|transition|stroke|travel|path|bit|part|"
                         r"journey)|(?:to )?(?:get|go|move|travel|come|slide|wipe|getting|going|moving|travelling|"
                         r"traveling|coming|sliding|wiping|gets|goes|moves)) )?"
                         r"\bfrom (?:the )?$", normal[:a.start])
        if lead is None:
            continue
        pairs = [i for i in _visits(labels, a.ip or "") if i < len(labels) and labels[i].ip == b.ip]
        if len(pairs) != 1:
            continue
        step = pairs[0] + 1
        found.append(Resolved(normal[lead.start():b.end], (step,)))
        normal = normal[:lead.start()] + f"on step {step}" + normal[b.end:]
    return normal


def _on_the_way(normal: str, labels: list[SemanticLabel], lexicon: Lexicon | None, found: list[Resolved]) -> str:
    """'on the way from A to B', 'between A and B' where the plan goes from A straight to B: the
    place after the step at A (a point to go through is inserted there), when the clause names a
    third point (the one to go through)."""
    said = _mentions(normal, lexicon)
    for a, b in reversed(list(pairwise(said))):
        if not re.fullmatch(r" (?:to|and|towards) (?:the )?", normal[a.end:b.start]):
            continue
        lead = re.search(r"(?:\b(?:on the way|on its way|when going|while going|while moving|when moving|"
                         r"going|moving) )?\b(?:from|between) (?:the )?$", normal[:a.start])
        if lead is None:
            continue
        pairs = [i for i in _visits(labels, a.ip or "") if i < len(labels) and labels[i].ip == b.ip]
        if len(pairs) != 1 or not any(m.ip not in (a.ip, b.ip) for m in said):
            continue  # no third point to go through ("back and forth between A and B": a wiping)
        found.append(Resolved(normal[lead.start():b.end], (pairs[0], pairs[0] + 1)))
        normal = normal[:lead.start()] + f"after step {pairs[0]}" + normal[b.end:]
    return normal


_NOUN = r"(?:1|step|pose|point|corner|position|waypoint|spot|edge)"
"""What a reference to one step says (not "this movement": the whole motion, "after this movement")."""
_NOUNS = r"(?:1s|ones|steps|poses|points|corners|positions|waypoints|spots|edges)"
_DID = (r"(?:you|we|i) (?:just |have just |just now )?(?:added|changed|moved|made|inserted|rotated|turned|edited|"
        r"slowed(?: down)?|sped up|modified|put in|touched|lowered|raised|tilted)")
_SINGULAR = re.compile(rf"\b(?:(?<!\bat )(?:that|this) (?:new )?{_NOUN}|the new {_NOUN}|"
                       rf"the (?:new )?{_NOUN} (?:that )?{_DID}|the same {_NOUN}|the {_NOUN} from before)\b")
_PLURAL_REF = re.compile(rf"\b(?:(?:those|these) (?:{_NOUNS}|2|two|3|three)|the new {_NOUNS}|the (?:new )?"
                         rf"{_NOUNS} (?:that )?{_DID}|the same {_NOUNS}|both of them)\b")
_IT = re.compile(r"(?<!\ball of )\bit\b(?!'s| is| was| does| did| all\b|"
                 r" (?:right )?(?:from|through) the (?:start|beginning|top)\b)")
"""'it' of one step, not 'it all', 'all of it' nor 'it from the start' (the whole motion)."""
_NAMES_STEP = re.compile(r"\b(?:step|steps|pose|poses) \d|\b(?:all|every|each) (?:step|pose)")


_BESIDE_FOCUS = re.compile(r"\bthe (?:step|1|pose|move) (?:right |just |immediately |directly )?(before|after) "
                           r"(?:it|that|that 1|this 1|this|that step|this step|them|those)\b")


@dataclass(frozen=True)
class FocusReading:
    """A request with its references to the previous request's steps resolved (``text``), what
    was read (``resolved``), or the question to ask when a reference is ambiguous."""

    text: str
    resolved: tuple[Resolved, ...] = ()
    question: Question | None = None


def resolve_focus(normal: str, focus: Focus | None, n_steps: int) -> FocusReading:
    """``normal`` (a normalised request) with "it", "that one", "the new step", "those steps"
    replaced by the steps of ``focus`` (of a plan with ``n_steps`` steps in the trajectory the
    step numbers address); unchanged without a focus."""
    if focus is None or not focus.steps or max(focus.steps) > n_steps:
        return FocusReading(normal)
    steps = list(focus.steps)
    said = [m.group(0) for m in _SINGULAR.finditer(normal)]
    if said and len(steps) > 1:
        word = said[0]
        alternatives = tuple(_SINGULAR.sub(f"step {s}", normal, count=1) for s in steps)
        return FocusReading(normal, question=Question(
            f"'{word}' could be {' or '.join(f'step {s}' for s in steps)} (the last change touched "
            f"{steps_text(steps)}): which one?", (), (word,), alternatives))
    found: list[Resolved] = []

    def neighbour(m: re.Match[str]) -> str:
        k = (max(steps) + 1) if m.group(1) == "after" else (min(steps) - 1)
        if not 1 <= k <= n_steps:
            return m.group(0)
        found.append(Resolved(m.group(0), (k,)))
        return f"step {k}"

    normal = _BESIDE_FOCUS.sub(neighbour, normal)  # "the step before it": beside the focus

    def sub(m: re.Match[str]) -> str:
        found.append(Resolved(m.group(0), tuple(steps)))
        return steps_text(steps)

    out = _SINGULAR.sub(sub, normal)
    out = _PLURAL_REF.sub(sub, out)
    if len(steps) == 1 and not found and not _NAMES_STEP.search(out):
        out = _IT.sub(sub, out)
    return FocusReading(out, tuple(found))


__all__ = ["FocusReading", "Resolved", "resolve", "resolve_focus", "resolve_normal", "return_step", "steps_text"]
