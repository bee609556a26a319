"""Amounts said of one aspect of a step, and comparatives distributed over coordinated clauses.

People say how much to change a step's time or rotation relative to what it is now, not as the
value they want: "give step 2 triple its current time", "step 5 should only turn a third as much",
"reduce the turn on step 5 by a third", "add 50 % to the first move's duration", "make the pour
50 percent longer", "reduce the pouring tilt by 15 deg". Each is an *amount* (a factor of the
current value, a part or a percentage of it added or taken away, or an absolute change in degrees
or seconds) bound to an *aspect* (the time of the step or its rotation) and to the *steps* it
modifies. This module computes the value from the plan and says it as the clause grammar reads it
("step 2 should take 6 s", "turn step 5 to 30 deg"), like the definite descriptions of
``references.py`` (each rewrite is reported).

It rewrites only a stretch (between commas and conjunctions) in which every other word is a
function word, a politeness word or a word of the construction itself; anything else is left to
the clause reader (which asks about what it cannot read), so no word is dropped silently. An
amount with no direction ("change step 2 by a third"), with two aspects ("turn step 2 for a third
of its time") or a negation is left as said.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import StrEnum
from typing import NamedTuple

from replan.bt import SemanticLabel

from ..backend import Question
from . import pouring
from .state import UnresolvedError
from .stepnames import STEP_LIST, step_mentions
from .units import SECOND_WORDS, SECONDS


class Aspect(StrEnum):
    TIME = "time"
    ROTATION = "rotation"


class Change(StrEnum):
    FACTOR = "factor"
    """The new value is a multiple of the current one ("triple its time", "a third as much")."""
    PART = "part"
    """A part of the current value added or taken away ("by a third", "50 % longer")."""
    ABSOLUTE = "absolute"
    """An amount in the aspect's unit added or taken away ("reduce the tilt by 15 deg")."""


@dataclass(frozen=True)
class Amount:
    """An amount phrase bound to an aspect and steps."""

    change: Change
    value: float
    aspect: Aspect
    sign: int
    """+1 more, -1 less (a factor is its own direction: +1)."""
    steps: tuple[int, ...]
    base: int | None = None
    """The step whose value the factor is of, when another step ("half as much as step 5")."""


_PARTS = {"half": 0.5, "halves": 0.5, "third": 1 / 3, "thirds": 1 / 3, "quarter": 0.25, "quarters": 0.25,
          "fifth": 0.2, "fifths": 0.2, "tenth": 0.1, "tenths": 0.1, "3rds": 1 / 3, "4ths": 0.25,
          "5ths": 0.2, "10ths": 0.1}
MULTIPLES = {"double": 2.0, "twice": 2.0, "triple": 3.0, "thrice": 3.0, "treble": 3.0, "quadruple": 4.0,
              "halve": 0.5}
_NUMBER = r"\d+(?:\.\d+)?"
_PERCENT = rf"(?P<pct>{_NUMBER}) ?(?:%|percent\b|per cent\b)"
_FRACTION = (r"(?:(?<!step )(?<!steps )(?P<fn>\d+) (?=(?:halves|thirds|quarters|fifths|tenths|3rds|4ths|5ths|10ths)\b)"
             r"|an? |one )?"
             r"(?P<part>half|halves|thirds?|quarters?|fifths?|tenths?|3rds|4ths|5ths|10ths)\b")
_MULTIPLE = (rf"(?P<mult>double|twice|triple|thrice|treble|quadruple|halve)\b"
             rf"|(?P<times>{_NUMBER})(?P<andhalf> and a half)? times\b")
_UNIT = rf"(?P<abs>{_NUMBER}) ?(?P<unit>deg|{SECOND_WORDS})\b"

_TIME_WORD = (r"\b(?:time|duration|durations|length|timing|long|longer|shorter|lengthen\w*|shorten\w*|stretch\w*|"
              r"slower|faster|quicker|take|takes|taking|last|lasts|seconds?|speed|speeds|speeding|pace|slow|slows|"
              r"slowing|quicken\w*|hurry)\b")
_ROT_WORD = (r"\b(?:turn|turns|turning|tilt|tilts|tilting|tilted|angle|angles|rotat\w*|twist\w*|inclin\w*|"
             r"bend|bends|bending|deeper|shallower|steeper|further|farther)\b")
_LESS = (r"\b(?:reduce[sd]?|reducing|cut|cuts|cutting|decrease[sd]?|decreasing|lower|lowers|lowered|lessen\w*|"
         r"shrink\w*|trim\w*|shorten\w*|take|taking|remove|subtract\w*|less|shorter|smaller|fewer|shallower|"
         r"faster|quicker|drop|off|quicken\w*|hurry)\b|\bspeed\w*(?: \w+){0,4}? up\b")
_MORE = (r"\b(?:add|adds|added|adding|increase[sd]?|increasing|raise[sd]?|raising|extend\w*|lengthen\w*|stretch\w*|"
         r"more|longer|bigger|larger|further|farther|deeper|steeper|slower|grow\w*|boost\w*|extra|slow|slows|"
         r"slowing)\b")
_FILLER = frozenset((
    "i", "would", "like", "want", "please", "could", "can", "you", "should", "make", "give", "let", "have", "the",
    "its", "their", "his", "her", "current", "currently", "present", "existing", "original", "old", "now", "it",
    "does", "do", "is", "are", "be", "to", "of", "on", "for", "at", "in", "only", "just", "so", "that", "we", "need",
    "needs", "must", "as", "much", "far", "long", "by", "a", "an", "about", "roughly", "around", "right", "also",
    "kindly", "maybe", "perhaps", "then", "okay", "ok", "step", "steps", "pose", "poses", "move", "moves", "'s",
    "it's", "what", "this", "ought", "will", "may", "might", "up", "down"))
_NEGATION = re.compile(r"\b(?:not|never|no|nor|without|instead|rather|except|than)\b")
_OTHER = re.compile(r"\bas (?:the \w+ (?:of|on|for|in) )?(?:(?:the )?steps? \d|"
                    r"the (?:first|last|second|other|previous|next)\b|(?:the )?(?:approach|return))"
                    r"|\b(?:compared|relative) to\b")
"""A comparison with another step ("twice as long as step 3"): not an amount of the step's own value
(a factor of one other step said by its number is read with that step's value, ``_BASE``)."""
_BASE = re.compile(r"\bas (?:the \w+ (?:of|on|for|in) )?(?:(?:the )?step (?P<k>\d+)|"
                   r"the (?P<end>first|last|final) (?:step|one|1|pose|move))(?: (?:please|now|thanks|thank you))?$")
_POUR = re.compile(r"\bthe (?:pour|pouring(?: (?:tilt|step|pose|move|motion|part|angle))?)\b")
"""'the pour', 'the pouring tilt': the pouring plan's deepest pose, when it is one."""
_WHOLE = re.compile(r"\b(?:every (?:single )?(?:step|pose|move|movement)|each (?:step|pose|move|movement)|"
                    r"all (?:of )?(?:the )?(?:steps|poses|moves|movements)|all of (?:it|them)|everything|"
                    r"the (?:whole|entire) (?:thing|motion|path|plan|trajectory|run|sequence)|it all)\b")
"""The whole plan as the steps an amount modifies ("slow everything down by a third")."""
_SEGMENT = re.compile(r"\s*(?:,|;|\.(?!\d)|\band\b|\bbut\b|\bwhile\b|\bwhereas\b|\bthen\b)\s*")


def _construction(seg: str) -> tuple[Change, float, int | None, str] | None:
    """The amount said in ``seg``: its kind, value, direction said by the construction (or None)
    and the words it used."""
    m = re.search(rf"(?:{_MULTIPLE}|{_FRACTION}|{_PERCENT})(?: of)? (?:its|the|their|his|her) "
                  r"(?:(?:current|present|existing|original|old|usual|normal) )?(?:time|duration|length|timing|turn|"
                  r"tilt|angle|rotation|twist|inclination)\b", seg)
    if m is None:  # "turn a third as much", "take twice as long as it does now"
        m = re.search(rf"(?:{_MULTIPLE}|{_FRACTION}|{_PERCENT}) as "
                      r"(?P<adj>much|long|far|slow|slowly|fast|quick|quickly)"
                      r"(?: as (?:it|they|this|that) (?:does|do|is|are|did|was|were|takes?|turns?|tilts?)"
                      r"(?: (?:now|currently|at the moment|at present|right now|today))?"
                      r"| as (?:now|before|currently))?",
                      seg)
    if m is not None:  # "twice as fast": half the time
        fast = m.groupdict().get("adj") in ("fast", "quick", "quickly")
        factor = _factor(m)
        if factor <= 0:  # "0 times as fast": no time or no motion is no plan
            raise UnresolvedError(f"'{m.group(0)}': a factor must be more than 0 (e.g. 'twice as fast', "
                                  "'half as long')")
        return Change.FACTOR, 1 / factor if fast else factor, None, m.group(0)
    m = re.search(rf"\bby (?:about |around |roughly |another )?(?:{_PERCENT}|{_FRACTION}|{_UNIT})", seg)
    if m is None:  # "add 50 % to ...", "take a third off ...", "50 % longer"
        m = re.search(rf"\b(?:add|adds|adding|take|takes|taking|cut|cuts|shave|remove|subtract)"
                      rf"(?: (?:off|away))? (?:another |an extra |a further )?(?:{_PERCENT}|{_FRACTION})"
                      rf"(?: (?:off|away))?(?: (?:to|from|of|off|onto))?", seg)
    if m is None:
        m = re.search(rf"(?:{_PERCENT}|{_FRACTION}) (?:more|longer|less|shorter|further|farther|deeper|shallower|"
                      r"bigger|smaller|slower|faster|quicker)\b", seg)
    if m is None:
        return None
    said = m.group(0)
    if m.groupdict().get("abs"):
        return Change.ABSOLUTE, float(m.group("abs")), None, said
    value = float(m.group("pct")) / 100 if m.groupdict().get("pct") else _fraction(m)
    return Change.PART, value, None, said


def _fraction(m: re.Match[str]) -> float:
    return _PARTS[m.group("part")] * (int(m.group("fn")) if m.group("fn") else 1)


def _factor(m: re.Match[str]) -> float:
    d = m.groupdict()
    if d.get("mult"):
        return MULTIPLES[d["mult"]]
    if d.get("times"):
        return float(d["times"]) + (0.5 if d.get("andhalf") else 0.0)
    if d.get("pct"):
        return float(d["pct"]) / 100
    return _fraction(m)


def _amount(seg: str, labels: list[SemanticLabel]) -> tuple[Amount, str] | None:
    said_seg = seg
    found = _construction(seg)
    if found is None or _NEGATION.search(seg):
        return None
    change, value, _, said = found
    base = _BASE.search(seg)
    if base is None and change is Change.FACTOR:  # "double the time of step 2", "the turn of the last step"
        base = _BASE.search(seg.replace(f"{said} of ", f"{said} as ", 1)) if f"{said} of " in seg else None
        if base is not None:
            seg = seg.replace(f"{said} of ", f"{said} as ", 1)
    if base is not None and change is Change.FACTOR and f"{said} {base.group(0)}" in seg:
        seg = seg[:base.start()].strip()  # "turn step 4 half as much as step 5": half of step 5's
    elif _OTHER.search(seg):
        return None
    else:
        base = None
    rest = re.sub(rf"\b{_NUMBER} times\b", " ", seg)  # "3 times as long": no time noun
    time, rot = re.search(_TIME_WORD, rest), re.search(_ROT_WORD, rest)
    if re.search(r"\bas (?:slow|slowly|fast|quick|quickly)\b", said):
        time = time or re.search(r"\w+", said)  # a speed is the time of the step
    if change is Change.ABSOLUTE:
        unit = re.search(rf"\b(deg|{SECOND_WORDS})\b", said)
        aspect = Aspect.ROTATION if unit is not None and unit.group(1) == "deg" else Aspect.TIME
        if (aspect is Aspect.ROTATION and not rot) or (aspect is Aspect.TIME):
            return None  # a time said with "by" is the grammar's own ("slow step 3 down by 1 s")
    elif bool(time) == bool(rot):
        return None
    else:
        aspect = Aspect.TIME if time else Aspect.ROTATION
    compared = re.search(r"\b(?P<up>more|longer|further|farther|deeper|bigger|larger|slower)$|"
                         r"\b(?:less|shorter|shallower|smaller|faster|quicker)$", said) or \
        re.search(rf"(?<=\b{re.escape(said)} )(?:(?P<up>more|longer|further|farther|deeper|bigger|larger|slower)|"
                  r"less|shorter|shallower|smaller|faster|quicker)\b", seg)
    if change is Change.FACTOR:
        sign = 1
    elif compared is not None:  # "take a third longer": the comparative says which way ("take" is no cut)
        sign = 1 if compared.group("up") else -1
        if change is Change.PART and sign < 0 and value >= 1:
            return None
    else:
        less, more = re.search(_LESS, seg), re.search(_MORE, seg)
        if bool(less) == bool(more):
            return None
        sign = -1 if less else 1
        if change is Change.PART and sign < 0 and value >= 1:
            return None
    mentions = step_mentions(seg)
    steps = tuple(k for mention in mentions for k in mention.steps)
    left = seg
    for mention in reversed(mentions):
        left = left[:mention.start] + " " + left[mention.end:]
    whole = _WHOLE.search(left) if not steps else None
    if whole is not None:  # "speed up every step by a quarter": each step's own time or rotation
        steps = tuple(range(1, len(labels) + 1))
        left = left[:whole.start()] + " " + left[whole.end():]
    if not steps:
        pour = _POUR.search(left)
        deepest = _deepest(labels)
        if pour is None or deepest is None:
            return None
        steps = (deepest,)
        left = left[:pour.start()] + " " + left[pour.end():]
    if any(not 1 <= k <= len(labels) for k in steps):
        return None
    left = left.replace(said, " ")
    words = re.findall(r"[a-z']+|-?\d+(?:\.\d+)?|%", left)
    pattern = _TIME_WORD if aspect is Aspect.TIME else _ROT_WORD
    if any(w not in _FILLER and not re.fullmatch(rf"{pattern}|{_LESS}|{_MORE}", w)
           and w not in ("went", "goes", "go", "currently", "stretched") for w in words):
        return None  # a word the construction does not explain: the clause reader's (it asks)
    of = None if base is None else int(base.group("k")) if base.group("k") else \
        1 if base.group("end") == "first" else len(labels)
    if of is not None and not 1 <= of <= len(labels):
        return None
    return Amount(change, value, aspect, sign, steps, of), said_seg


def _deepest(labels: list[SemanticLabel]) -> int | None:
    tilted = [abs(l.angle_deg) if l.axis == "tilting" else 0 for l in labels]
    if not tilted or max(tilted) == 0:
        return None
    deepest = [i for i, a in enumerate(tilted, start=1) if a == max(tilted)]
    return deepest[0] if len(deepest) == 1 else None


_VERB = {"turning": "turn", "tilting": "tilt", "side bending": "bend"}


def _said(amount: Amount, labels: list[SemanticLabel], durations: list[float]) -> str | None:
    parts = []
    for k in amount.steps:
        if amount.aspect is Aspect.TIME:
            now = durations[(amount.base or k) - 1]
            new = now * (amount.value if amount.change is Change.FACTOR else 1 + amount.sign * amount.value)
            if new <= 0:
                return None
            parts.append(f"step {k} should take {round(new, 2):g} s")
        else:
            label = labels[k - 1]
            of = labels[(amount.base or k) - 1]
            if label.axis is None or of.angle_deg == 0 or (label.angle_deg == 0 and amount.base is None) or \
                    of.axis != label.axis:
                return None  # no rotation to take a part of
            size = abs(of.angle_deg)
            if amount.change is Change.FACTOR:
                new_size = size * amount.value
            elif amount.change is Change.PART:
                new_size = size * (1 + amount.sign * amount.value)
            else:
                new_size = size + amount.sign * amount.value
            if not 0 <= new_size <= 180:
                return None
            sign = 1 if (label.angle_deg or of.angle_deg) > 0 else -1
            parts.append(f"{_VERB[label.axis]} step {k} to {sign * round(new_size)} deg")
    return " ; ".join(parts)


def _segments(normal: str) -> list[str]:
    """The stretches between commas and conjunctions, never cutting a list of steps ("step 2 and
    step 4 twice as long" is one stretch)."""
    lists = [(m.start(), m.end()) for m in re.finditer(STEP_LIST, normal)]
    out, start = [], 0
    for m in _SEGMENT.finditer(normal):
        if any(a < m.start() < b for a, b in lists):
            continue
        out.append(normal[start:m.start()])
        start = m.end()
    out.append(normal[start:])
    return out


_REVOLUTION = r"(?:turn|rotation|revolution|twist)"
_TURN_PARTS = ((re.compile(rf"\b(?:(?:a|one) )?quarter (?:of a |of 1 )?{_REVOLUTION}\b"), 90),
               (re.compile(rf"\b(?:(?:a|one) )?half (?:a |of a |of 1 |1 )?{_REVOLUTION}\b"), 180),
               (re.compile(rf"\b(?:3|three) quarters? (?:of a |of 1 )?{_REVOLUTION}\b"), 270))


def turn_parts(normal: str) -> tuple[str, tuple[str, ...]]:
    """A part of a full turn said as the angle: 'a quarter turn' is 90 deg, 'half a rotation' 180 deg,
    'three quarters of a turn' 270 deg (the reader's range check then asks about it). The angle
    takes the place of the words, so 'by a quarter turn' is still relative and 'a quarter turn
    more' still a comparative."""
    read: list[str] = []
    for pattern, deg in _TURN_PARTS:
        m = pattern.search(normal)
        if m is not None:
            read.append(f"read '{m.group(0)}' as {deg} deg")
            normal = pattern.sub(f"{deg} deg", normal)
    return normal, tuple(read)


_UNIT_PART = re.compile(r"(?<![\w.])(?:(?P<n>\d+) |an? |one )?(?P<part>halves|half|thirds?|quarters?|fifths?|tenths?)"
                        r" of (?:a|an|1|one) (?P<unit>second|sec|degree|deg)\b")


def unit_parts(normal: str) -> tuple[str, tuple[str, ...]]:
    """A part of a unit said as a fraction: "3 quarters of a second" is 0.75 s, "a tenth of a
    second" 0.1 s, "half of a degree" 0.5 deg, said as the value (the clause reader reads values);
    a part of a step's own time ("a third of its time") is not this (``_construction``'s)."""
    read: list[str] = []

    def value(m: re.Match[str]) -> str:
        v = _PARTS[m.group("part")] * (int(m.group("n")) if m.group("n") else 1)
        unit = "s" if m.group("unit").startswith("sec") else "deg"
        read.append(f"read '{m.group(0)}' as {round(v, 3):g} {unit}")
        return f"{round(v, 3):g} {unit}"

    def mixed(m: re.Match[str]) -> str:  # "1 and a quarter seconds": 1.25 s
        v = int(m.group("whole")) + _PARTS[m.group("part")]
        unit = "s" if m.group("unit").startswith("s") else "deg"
        read.append(f"read '{m.group(0)}' as {round(v, 3):g} {unit}")
        return f"{round(v, 3):g} {unit}"

    normal = _MIXED.sub(mixed, normal)
    return _UNIT_PART.sub(value, normal), tuple(read)


_A_SECOND = re.compile(r"\b(?P<pre>by|down|up|take|takes|taking|shave|cut|knock|trim|add|adds|adding|"
                       r"(?:down|up) steps? \d+)"
                       r" (?:a|one|1) (?:second|sec)(?= *(?:$|[,;.]|to\b|off\b|from\b|onto\b|on\b|"
                       r"for\b|more\b|less\b|longer\b|shorter\b|slower\b|faster\b|quicker\b|please\b|and\b|but\b))")
"""'A second' as one second where a change says it ("quicker by a second", "slow it down a second",
"take a second off step 2"); 'a second' before a noun ("add a second pose") is an ordinal."""
_ANOTHER_SECOND = re.compile(r"\b(?:another|one more|an extra|an additional|1 more|1 extra) (?:second|sec)\b"
                             r"(?= *(?:$|[,;.]|to\b|on\b|for\b|please\b|and\b|but\b|or so\b))")
"""'Another second', 'an extra second': one second more ("step 5 needs another second")."""
_NO_BY = re.compile(r"\b(?P<head>(?:slow\w*|speed\w*)(?: (?!by\b|to\b|for\b|at\b|in\b)[a-z0-9']+){1,5}?) "
                    rf"(?P<v>\d+(?:\.\d+)?) ?{SECONDS}\b")
"""A change of time by an amount said without "by" ("slow it down 2 seconds", "speed step 3 up 0.5 s"):
the amount is the change, not the value (the clause reader set the time to it)."""
_ADD_WHOLE = re.compile(r"\b(?P<verb>add|adds|adding|put|take|takes|taking|cut|shave|knock|trim|remove)"
                        rf" (?:an? extra |another |an additional )?(?P<v>\d+(?:\.\d+)?) ?{SECONDS}"
                        r"(?: (?:more|extra|off|away))? (?:(?:to|onto|on|off|from|of) "
                        r"(?:the (?:whole|entire|total) "
                        r"(?:thing|motion|path|plan|trajectory|run|sequence|time|duration)"
                        r"|the total(?: time)?)|in total|overall|altogether)\b")
"""Seconds added to or taken from the whole motion ("add 2 seconds to the whole thing"): its total
time changes by them, said as the clause reader reads a total ("make the whole thing 2 s longer")."""


def change_by(normal: str) -> tuple[str, tuple[str, ...]]:
    """A change of a time by an amount said without "by", and 'a second' as one second in a change;
    each rewrite reported."""
    read: list[str] = []

    def one(m: re.Match[str]) -> str:
        read.append(f"read '{m.group(0)}' as '{m.group('pre')} 1 s'")
        return f"{m.group('pre')} 1 s"

    def by(m: re.Match[str]) -> str:
        if not re.search(r" (?:down|up)\b", m.group("head")):
            return m.group(0)
        out = f"{m.group('head')} by {m.group('v')} s"
        read.append(f"read '{m.group(0)}' as '{out}'")
        return out

    def whole(m: re.Match[str]) -> str:
        less = m.group("verb") in ("take", "takes", "taking", "cut", "shave", "knock", "trim", "remove")
        if m.group("verb").startswith("tak") and not re.search(r"\b(?:off|from|away)\b", m.group(0)):
            return m.group(0)  # "take 20 s in total": the time it should take
        out = f"make the whole thing {m.group('v')} s {'shorter' if less else 'longer'}"
        read.append(f"read '{m.group(0)}' as '{out}'")
        return out

    def more(m: re.Match[str]) -> str:
        read.append(f"read '{m.group(0)}' as '1 s more'")
        return "1 s more"

    normal = _ANOTHER_SECOND.sub(more, normal)  # "step 5 needs another second": 1 s more
    normal = _A_SECOND.sub(one, normal)
    normal = _NO_BY.sub(by, normal)
    return _ADD_WHOLE.sub(whole, normal), tuple(read)


_FASTER = r"\b(?:faster|quicker|speed(?:s|ing)?(?: \w+){0,2}? up|shorter|hurry|quicken\w*)\b"
_SLOWER = r"\b(?:slower|slow(?:s|ing)?(?: \w+){0,2}? down|longer|lengthen\w*)\b"
_PACE_WORDS = frozenset(("make", "please", "go", "move", "should", "be", "can", "you", "could", "i", "want", "it",
                         "all", "speed", "up", "slow", "down", "faster", "quicker", "slower", "the", "run", "do"))
_BARE_ALL = re.compile(r"^(?:(?:please|just|make|go|can you|could you) )*all\b(?! (?:the|of|those|these)\b)")
"""A bare "all" opening a wish of pace ("all slower", "make all faster"): the whole plan."""
_WHOLE_THEN_STEP = re.compile(r"^(?P<first>.*?)(?P<sep> , (?:and |but |while )?| and | but | while | ; )"
                              r"(?P<second>(?!only |just ).*)$")


def opposite_exception(normal: str) -> tuple[str, tuple[str, ...]]:
    """A change of the whole plan's pace with named steps changed the other way ("make every step
    faster and step 2 slower", "speed everything up but slow down step 3"): the named steps are the
    exception to the first change, said with "except" (before: both changes were applied to them
    and cancelled out, silently). Unchanged where the clauses do not have that shape."""
    m = _WHOLE_THEN_STEP.match(normal)
    if m is None or "except" in normal:
        return normal, ()
    first, second = m.group("first"), m.group("second")
    whole = _WHOLE.search(first) or _BARE_ALL.search(first)  # "all slower but step 2 faster"
    mentions = step_mentions(second)
    if whole is None or step_mentions(first) or not mentions:
        return normal, ()
    fast1, slow1 = re.search(_FASTER, first), re.search(_SLOWER, first)
    fast2, slow2 = re.search(_FASTER, second), re.search(_SLOWER, second)
    if not ((fast1 and not slow1 and slow2 and not fast2) or (slow1 and not fast1 and fast2 and not slow2)):
        return normal, ()
    rest = _WHOLE.sub(" ", first)
    if any(w not in _PACE_WORDS for w in re.findall(r"[a-z']+|\d+", rest)):
        return normal, ()  # another word in the first wish ("a bit", a place): left as said
    said = " and ".join(second[mention.start:mention.end].strip() for mention in mentions)
    out = f"make every step except {said} {'faster' if fast1 else 'slower'} ; {second}"
    return out, (f"read '{normal}' as '{out}'",)


_MIXED = re.compile(r"(?<![\w.])(?P<whole>\d+) and (?:a|an|one) (?P<part>half|third|quarter|fifth|tenth) "
                    r"(?P<unit>seconds?|secs?|s|degrees?|deg)\b")


_ADDED_ANGLE = re.compile(r"\b(?:please |just )?add (?:an? )?(?:extra |additional |further |another |more )?"
                          r"(?P<deg>\d+(?:\.\d+)?) deg(?: (?:more|extra))?(?: (?:of|more|extra) (?P<noun>turn|turning|"
                          r"rotation|twist|twisting|tilt|tilting|tipping|lean))? (?:to|on|onto) (?:the (?P<noun2>turn|"
                          r"rotation|twist|tilt|angle) (?:of|on) )?(?P<steps>steps? \d+(?: (?:to|and) \d+)?)"
                          r"(?:(?: 's| s)? (?P<noun3>turn|rotation|twist|tilt|angle))?\b")
_TILT_NOUN = frozenset({"tilt", "tilting", "tipping", "lean"})


def added_angle(normal: str) -> tuple[str, tuple[str, ...]]:
    """Degrees added to a step's rotation ('add 45 deg of turn to step 4', 'add 10 deg to step
    2's tilt') are that many more in the step's own direction: said as the comparative the reader
    already reads ('rotate step 4 45 deg more'), so the angle is neither kept for a new step nor set
    on the steps around it. A tilt noun says the tilt; any other noun, or none, is the step's own
    rotation, in its own direction."""
    m = _ADDED_ANGLE.search(normal)
    if m is None:
        return normal, ()
    nouns = {m.group("noun"), m.group("noun2"), m.group("noun3")} - {None}
    verb = "tilt" if nouns & _TILT_NOUN else "rotate"  # a turn of the step's own axis (a jug's is its tilt)
    value = f"{verb} {m.group('steps')} {m.group('deg')} deg more"
    return normal[:m.start()] + value + normal[m.end():], (f"read '{m.group(0)}' as '{value}'",)
_BY_INSTEAD = re.compile(r"\bby (?P<new>\d+(?:\.\d+)?)(?P<unit> ?(?:deg|degrees?)\b)? "
                         r"(?P<not>(?:instead of|rather than|not) (?:by )?(?P<old>\d+(?:\.\d+)?)"
                         r"(?P<unit2> ?(?:deg|degrees?)\b)?)")
_ONE_STEP = re.compile(r"\bstep (\d+)\b")


def _replaced_amount(seg: str, labels: list[SemanticLabel]) -> str | None:
    """'turn step 2 by 90 degrees instead of 45', where step 2 turns 45 now: the old value is the
    step's angle, so 'by 90' names the angle it should have ('to 90'), not 90 more. The sign of the
    present angle is kept ('rotate step 3 by 30 instead of 45' where it turns -45: to -30). Where the
    old value is not the step's angle (or no one step is named) it is left as said."""
    m = _BY_INSTEAD.search(seg)
    steps = {int(k) for k in _ONE_STEP.findall(seg)}
    if m is None or len(steps) != 1 or not 1 <= (k := steps.pop()) <= len(labels):
        return None
    label = labels[k - 1]
    old, new = float(m.group("old")), float(m.group("new"))
    if label.axis is None or abs(abs(label.angle_deg) - old) > 0.5:
        return None
    value = -new if label.angle_deg < 0 else new
    return seg[:m.start()] + f"to {value:g}{m.group('unit') or m.group('unit2') or ''} " + m.group("not").replace(
        m.group("old"), f"{-old if label.angle_deg < 0 else old:g}", 1) + seg[m.end():]


_WHAT_IT_IS = re.compile(r"(?P<head>^|.*?\b)(?P<many>double|twice|triple|thrice|\d+(?:\.\d+)? times|half) what "
                         r"(?:it|that|this|the step) (?:is|takes|lasts|has)"
                         r"(?: (?:now|currently|at the moment|at present|right now))?\b")
_TIME_VERB = re.compile(r"\b(?:stretch\w*|lengthen\w*|extend\w*|shorten\w*|cut|take|takes|last|lasts|slow\w*)\b")


def _its_time(m: re.Match[str]) -> str:
    """'stretch step 1 to twice what it is now' -> '... to twice its length': the multiple of the
    present value, said of time by a verb of time before it (not a count of runs: "twice" alone
    after "run" stays a repetition). Without such a verb it is left as said."""
    if not _TIME_VERB.search(m.group("head")):
        return m.group(0)
    return f"{m.group('head')}{m.group('many')} its length"


def resolve(normal: str, labels: list[SemanticLabel], durations: list[float]) -> tuple[str, tuple[str, ...]]:
    """``normal`` with each amount of a step's time or rotation said as the value it gives, and
    what was read (``"read 'X' as 'Y'"``)."""
    normal, parts = turn_parts(normal)  # "a quarter turn": 90 deg
    normal, units = unit_parts(normal)  # "3 quarters of a second": 0.75 s
    normal, unsaid = change_by(normal)  # "slow it down 2 seconds": by 2 s
    normal, excepted = opposite_exception(normal)  # "every step faster and step 2 slower": not step 2 faster
    unsaid = (*unsaid, *excepted)
    parts = (*parts, *units, *unsaid)
    normal, added = added_angle(normal)  # "add 45 deg of turn to step 4": 45 deg more
    read: list[str] = [*parts, *added]
    normal = _WHAT_IT_IS.sub(_its_time, normal)  # "stretch step 1 to twice what it is now": its time
    for seg in [s for s in _segments(normal) if _BY_INSTEAD.search(s)]:
        replaced = _replaced_amount(seg.strip(), labels)  # "by 90 instead of 45": the old value is its angle
        if replaced is not None:
            normal = normal.replace(seg.strip(), replaced, 1)
            read.append(f"read '{seg.strip()}' as '{replaced}'")
    out = re.sub(r"\b(\d+) and a half times\b", lambda m: f"{m.group(1)}.5 times", normal)  # not two clauses
    normal = out
    for seg in [s for s in _segments(normal) if s.strip()]:
        found = _amount(seg.strip(), labels)
        value = None if found is None else _said(found[0], labels, durations)
        said = seg.strip() if found is None else found[1]
        if value is None:
            value = _degree(said, labels)  # "turn step 2 a bit less"
        if value is None:
            continue
        out = out.replace(said, value, 1)
        # a clause of its own: "step 2 twice as long and step 4 at the center" is two wishes, not a list
        out = re.sub(rf"(?<={re.escape(value)}) (?:, )?(?:and|but) (?=(?:the )?steps? \d)", " ; ", out, count=1)
        read.append(f"read '{said}' as '{value}'")
    out = _NOW.sub("", out)
    # "add one more pose after step 2": one new pose (the number counts the poses added, no value)
    out = re.sub(r"\b((?:add|insert|append|include)\w*) 1 (?:more|extra|additional|new|further) "
                 r"(step|pose|point|position|waypoint)\b", r"\1 a new \2", out)
    # "give step 1 extra time": more time ("1 extra time" after a count is a repetition, left as said)
    out = re.sub(r"(?:(?<!\d )|(?<=step \d )|(?<=step \d\d ))\b(?:an? )?(?:extra|additional|further) "
                 r"(?:bit of )?time\b", "more time", out)
    return re.sub(r"\s+", " ", out).strip(), tuple(read)


_TURN_MORE = re.compile(r"^(?:(?:please|also|and|but|could you|can you|just) )*(?:(?P<v1>turn|rotate|twist|bend)"
                        r"(?P<mid>.*?)|(?P<subj>.*?)(?:should|must|needs? to|has to|ought to|could|can) "
                        r"(?P<v2>turn|rotate|twist|bend)(?P<mid2>.*?))"
                        r"(?P<deg> (?:a bit|a little|slightly|a tad|much|a lot|way|far|even))?"
                        r" (?P<cmp>more|less|further)"
                        r"(?P<tail>(?: on| for| at| in)? .*)?$")


def _degree(seg: str, labels: list[SemanticLabel]) -> str | None:
    """'turn step 2 less', 'rotate a bit more on step 5': a turn of a rotated step by the pouring
    module's step of a comparative (15 deg, 45 deg for 'much'), its size made smaller or larger in
    its own direction. A tilt of a pouring plan is the pouring reader's; an unrotated step has no
    direction to turn further in, and is left as said."""
    m = _TURN_MORE.match(seg)
    if m is None or _NEGATION.search(seg):
        return None
    mentions = step_mentions(seg)
    steps = [k for mention in mentions for k in mention.steps]
    if len(steps) != 1 or not 1 <= steps[0] <= len(labels):
        return None
    left = seg
    for mention in reversed(mentions):
        left = left[:mention.start] + " " + left[mention.end:]
    for word in re.findall(r"[a-z']+|\d+", left):
        if word not in _FILLER and word not in ("turn", "rotate", "twist", "bend", "more", "less", "further", "bit",
                                                 "little", "slightly", "tad", "much", "lot", "way", "far", "even"):
            return None
    k = steps[0]
    label = labels[k - 1]
    if label.axis is None or label.angle_deg == 0 or label.axis == "tilting":
        return None
    strength = "strong" if m.group("deg") and m.group("deg").strip() in ("much", "a lot", "way", "far") else "slight"
    size = abs(label.angle_deg) + (1 if m.group("cmp") != "less" else -1) * pouring.STEP_DEG[strength]
    if not 0 <= size <= 180:
        return None
    return f"{_VERB[label.axis]} step {k} to {(1 if label.angle_deg > 0 else -1) * size} deg"


_NOW = re.compile(r"(?<=\w)\s+than (?:(?:it|they|this|that|the \w+) (?:is|are|does|do|takes?|lasts?|was|were)"
                  r"(?: (?:now|currently|at the moment|at present|right now|today))?|now|currently|at present|"
                  r"at the moment|right now)(?=\s*(?:[,;.!?]|$))")
"""'2 s shorter than it is now': the comparison with the plan as it is, which every comparative
makes; no comparison with something else ("faster than step 3" is left as said)."""


_RANGE = re.compile(r"(?<![\w.-])(?<!step )(?<!steps )(?<!from )(?<!between step )"
                    r"(?:(?P<between>between )|(?P<loose>(?:anywhere|somewhere) (?:from |between )?))?"
                    rf"(?P<lo>-?\d+(?:\.\d+)?)(?: ?(?P<u1>{SECOND_WORDS}|deg|degrees?|%|percent))?"
                    r" ?(?P<sep>and|to|through|or|-) ?(?P<hi>-?\d+(?:\.\d+)?) ?"
                    rf"(?P<unit>{SECOND_WORDS}|deg|degrees?|%|percent|times)(?!\w)")
"""A value said as a range or a choice of two: "between 2 and 3 s", "2-3 s", "2 or 3 seconds",
"30 to 40 degrees", "2 to 3 times". "And" only after "between" ("durations 2 and 3 s" is a list
of values); "from 2 to 3 s" is an old value and a new one, never a range."""
_IN_STEP_LIST = re.compile(r"\bsteps? (?:\d+ ?(?:,|and|or|to|through|-|&) ?)+$")
"""The number is the last of a list of steps ("the tilts of steps 2 and 3 to -30 ...")."""


_VAGUE_COUNT = re.compile(r"\b(?:a few|several|a handful of|a number of|some) (?P<more>(?:more |extra |additional )?)"
                          r"(?P<unit>seconds|secs|degrees|deg|times)(?!\w)")
"""A count said without a number ("a few seconds longer", "several degrees more")."""


_TASK_TIME = re.compile(r"^(?:(?:please|i want|i would like|could you|can you|make|let) )*(?:the )?(?:[a-z]+ )?"
                        r"(?P<task>pour|pouring|wipe|wiping|cleaning|scrubbing|tilt|tilting|tipping)"
                        r"(?: (?:part|motion|task|move|movement))? (?:should |must |"
                        r"needs to |has to |to |will |can )?(?:take|last|be|run for|go for) (?:about |around |roughly |"
                        rf"only |just )?(?P<v>\d+(?:\.\d+)?) ?{SECONDS}(?: (?:long|in total|total|"
                        r"overall|please))?(?: \.)?$")
"""The task's time said of the task ("the pour should take 3 seconds"): the whole motion's time,
or the pouring pose's, never each step's (as the clause reader took it)."""


def task_time(normal: str, labels: list[SemanticLabel]) -> Question | None:
    """The question to ask where ``normal`` gives a time to the task by its noun ("the pour should
    take 3 seconds", "the wiping should last 8 s"): it is the whole motion's time (each step scaled,
    as "the whole thing should take 6 s" is read), or, for a pour with one deepest pose, that pose's
    time; setting every step to it (the reading before) was neither. None where not such a
    request."""
    m = _TASK_TIME.match(normal.strip())
    if m is None:
        return None
    v = m.group("v")
    tilt = m.group("task").startswith(("tilt", "tip"))
    if tilt and (_deepest(labels) is None or re.search(r"\w+est (?:tilt|tip)", normal)):
        return None  # a tilt of a plan that does not tilt, or "the deepest tilt" (one step, read as said)
    options = [f"the whole thing should take {v} s"]
    deepest = _deepest(labels) if m.group("task").startswith(("pour", "tilt", "tip")) else None
    if deepest is not None:
        options.append(f"step {deepest} should take {v} s")
    if tilt and deepest is not None:  # "the tilt should last 3 s": the tilt's own time, first
        return Question(f"'{normal.strip()}': should the deepest tilt (step {deepest}) take {v} s, or the whole "
                        f"motion?", (), (normal.strip(),), tuple(reversed(options)))
    return Question(f"'{normal.strip()}': should the whole motion take {v} s"
                    f"{'' if deepest is None else f', or the pour itself (step {deepest}, the deepest tilt)'}?",
                    (), (normal.strip(),), tuple(options))


def value_range(normal: str) -> Question | None:
    """The question to ask where ``normal`` gives a value as a range ("step 2 should last between 2
    and 3 seconds"): a range is no value, and taking either end (as the clause reader did: the upper
    one) is a guess. The alternatives are the request with the middle, the lower and the upper value
    (counts of repetition: the two ends only); None where no range is said."""
    vague = _VAGUE_COUNT.search(normal)
    if vague is not None:  # "make step 3 a few seconds longer": how many? (the reader dropped the count)
        unit = {"secs": "seconds", "deg": "degrees"}.get(vague.group("unit"), vague.group("unit"))
        head, tail = normal[:vague.start()], normal[vague.end():]
        options = tuple(re.sub(r"\s+", " ", f"{head}{k} {vague.group('more')}{unit}{tail}").strip()
                        for k in ((5, 10) if unit == "degrees" else (2, 3)))
        return Question(f"'{vague.group(0)}' says no number: how many {unit}? (e.g. "
                        f"{' or '.join(repr(a) for a in options)})", (), (vague.group(0),), options)
    # "turn step 1 to 20 or 30 deg": a "to" after one step starts the value (a choice of two), not a range of steps
    m = next((m for m in _RANGE.finditer(normal) if not _IN_STEP_LIST.search(normal[:m.start()]) or (
        re.search(r"\bsteps? \d+ (?:to|at) $", normal[:m.start()]) and m.group("sep") in ("or", "-"))), None)
    if m is None or (m.group("sep") == "and" and not (m.group("between") or m.group("loose"))):
        return None
    lo, hi = float(m.group("lo")), float(m.group("hi"))
    if lo == hi or (m.group("sep") == "-" and lo >= 0 > hi):  # "2 - -3": a list, not a range
        return None
    unit = m.group("unit")
    values = (lo, hi) if unit == "times" else ((lo + hi) / 2, lo, hi)
    said = m.group(0)
    head = normal[:m.start()]
    head = re.sub(r"\b(?:between|from|somewhere|anywhere|roughly|about|around)\s*$", "", head.rstrip()).rstrip()
    alternatives = tuple(re.sub(r"\s+", " ", f"{head} {v:g} {unit}{normal[m.end():]}").strip() for v in values)
    return Question(f"'{said}' is a range, not one value: which value do you mean? (e.g. "
                    f"{' or '.join(repr(a) for a in alternatives)})", (), (said,), alternatives)


_PAUSE_VERB = r"(?:stop|stops|pause|pauses|wait|waits|stay|stays|linger|lingers|rest|rests|dwell|dwells|halt|halts)"
"""Verbs of a pause ("hold step 2 for 3 s" is the step's time, as the round-4 suite has it: not here)."""
_PAUSE_SECS = rf"(?:for )?(?:about |around |like |roughly |maybe )?(?P<s>\d+(?:\.\d+)?) ?{SECONDS}\b"
_PAUSE_AT = r"(?P<rel>after|at|on|over|once it reaches|when it reaches|when it gets to) step (?P<k>\d+)"
_PAUSE = re.compile(
    rf"\b{_PAUSE_VERB}(?: (?:there|still|it|a bit|for a bit|briefly))? {_PAUSE_SECS.replace('(?P<s>', '(?P<s1>')}"
    rf" {_PAUSE_AT.replace('(?P<rel>', '(?P<rel1>').replace('(?P<k>', '(?P<k1>')}"
    rf"|\b{_PAUSE_VERB}(?: there| still)? {_PAUSE_AT.replace('(?P<rel>', '(?P<rel2>').replace('(?P<k>', '(?P<k2>')}"
    rf"(?: ,)? {_PAUSE_SECS.replace('(?P<s>', '(?P<s2>')}"
    rf"|\b{_PAUSE_AT.replace('(?P<rel>', '(?P<rel3>').replace('(?P<k>', '(?P<k3>')}(?: ,)? (?:then |just |please )?"
    rf"{_PAUSE_VERB}(?: there| still| it)? {_PAUSE_SECS.replace('(?P<s>', '(?P<s3>')}")
"""A pause at a step: "pause for 2 s after step 4", "stop after step 4 for 2 s", "wait at step 4 for 2 seconds",
"after step 4, stop for 2 s"."""


def pause(normal: str, labels: list[SemanticLabel], durations: list[float]) -> Question | None:
    """The question for a pause of some seconds at or after a step: the plan has no pause, and a time said
    for a step is how long its move takes, so setting a step's duration (what the clause reader did: the step,
    or the next one, moved slower) is no pause. The alternative is the one edit that dwells there: the step's
    pose added again right after it, reached in that time. None where no such pause is said, where it is
    negated, or where the step is not in the plan (the reader says so)."""
    m = _PAUSE.search(normal)
    if m is None:
        return None
    if re.search(r"\b(?:not|never|no|without)\b", normal[:m.start()]):  # "do not stop after step 4 for 2 s"
        return Question(f"'{normal.strip()}' asks for no pause, and the plan has none (a step's time is how long its "
                        "move takes): what should change?", (), (m.group(0),), ())
    k = int(next(g for g in (m.group("k1"), m.group("k2"), m.group("k3")) if g is not None))
    secs = float(next(g for g in (m.group("s1"), m.group("s2"), m.group("s3")) if g is not None))
    if not 1 <= k <= len(labels) or secs <= 0:
        return None
    said = m.group(0)
    stay = (f'insert "{labels[k - 1].to_text()}" at step {k + 1}; set the duration of step {k + 1} to '
            f"{secs:g} s")
    rel = next(g for g in (m.group("rel1"), m.group("rel2"), m.group("rel3")) if g is not None)
    moved = k + 1 if rel == "after" else k  # "wait 2 s after step 4": the move out of it; "at step 4": into it
    alternatives = (stay, f"set the duration of step {moved} to {secs:g} s") if moved <= len(labels) else (stay,)
    return Question(f"'{said}': the plan has no pauses, and a step's time is how long its move takes. Stay at "
                    f"step {k}'s pose {secs:g} s by adding it again as step {k + 1}, or make the move "
                    f"{'out of' if rel == 'after' else 'to'} step {k} take {secs:g} s?", (), (said,), alternatives)



_TOWARDS = r"(?:towards|toward|into|to) (?:the (?P<to>\w+)|it)"
_DIR_MORE = rf"(?:down|downwards|downward|forward|forwards|{_TOWARDS})"
_DIR_LESS = r"(?:up|upwards|upward|back|backwards|backward|away(?: from (?:the (?P<away>\w+)|it))?)"
_DIRECTION = rf"(?P<more>{_DIR_MORE})|(?P<less>{_DIR_LESS})"
_DIRECTED = re.compile(
    rf"\b(?P<verb>tilt|tip|rotate|turn|twist|lean)(?P<who> (?:{STEP_LIST}|it|them|the jug|the sponge))?"
    rf"(?P<pre> (?:{_DIRECTION.replace('?P<', '?P<pre_')}))?(?: by)? (?P<deg>\d+(?:\.\d+)?) deg"
    rf"(?P<post> (?:{_DIRECTION.replace('?P<', '?P<post_')}))?(?!\w)(?! (?:more|less|further)\b)")


_TILTED_TOWARD = re.compile(
    rf"\b(?P<verb>tilt|tip|lean)(?P<who> (?:{STEP_LIST}|it|them|the jug))? "
    r"(?:(?P<more>down|downwards|forward|forwards|(?:towards|toward|into) the (?P<to>\w+))|"
    r"(?P<less>up|upwards|away from the (?P<away>\w+)))(?= *(?:[,;.]|$|and\b|but\b|please\b|a bit\b|a little\b))")
"""A tilt with a direction and no amount ("tip step 2 towards the glass", "tilt it up a bit")."""


class Directed(NamedTuple):
    """A rotation by an amount with a direction word ("tilt step 2 down by 10 deg")."""

    text: str
    read: tuple[str, ...]
    question: Question | None = None


def directed(normal: str, labels: list[SemanticLabel], reference: str) -> Directed:
    """A rotation by an amount said with a direction ("tilt step 2 down by 10 deg", "tip it 15 deg
    back", "10 deg towards the glass"): the direction gives the sign from the plan's frame facts.
    A pouring tilt has one sense, towards the container: down, forward and towards it tilt further
    (the amount more), up, back and away tilt back (the amount less). A turn about the vertical has
    no up, down, forward or towards, only "back" (towards no turn): those are asked, offering both
    senses. Said as the comparative the clause reader reads ("tilt step 2 10 deg more")."""
    m = _DIRECTED.search(normal)
    if m is None:
        return _tilted_toward(normal, labels, reference)
    if (m.group("pre") is None) == (m.group("post") is None):
        return Directed(normal, ())
    side = "pre" if m.group("pre") is not None else "post"
    said = m.group(side).strip()
    target = m.group(f"{side}_to") or m.group(f"{side}_away")
    if target is not None and target not in reference.split():
        return Directed(normal, ())  # "towards the left": a place, not the container's side
    who = m.group("who") or ""
    steps = [k for men in step_mentions(who) for k in men.steps if 1 <= k <= len(labels)] or \
        list(range(1, len(labels) + 1))
    axes = {labels[k - 1].axis for k in steps}
    more = m.group(f"{side}_more") is not None
    deg = m.group("deg")
    if axes == {"tilting"}:
        value = f"{m.group('verb')}{who} {deg} deg {'more' if more else 'less'}"
    elif said in ("back", "backwards", "backward"):
        value = f"{m.group('verb')}{who} {deg} deg less"  # back towards no turn
    else:
        base = f"{m.group('verb')}{who}"
        return Directed(normal, (), Question(
            f"'{m.group(0)}': '{said}' gives no sense to a turn about the vertical (the plan turns, not tilts "
            f"there): turn {deg} deg more, or {deg} deg less?", (), (said,),
            (f"{base} {deg} deg more", f"{base} {deg} deg less")))
    return Directed(normal[:m.start()] + value + normal[m.end():], (f"read '{m.group(0)}' as '{value}'",))


def _tilted_toward(normal: str, labels: list[SemanticLabel], reference: str) -> Directed:
    """A pouring tilt towards or away from the container with no amount: further or less far (the
    comparative the reader reads, by its own step)."""
    m = _TILTED_TOWARD.search(normal)
    target = m.group("to") or m.group("away") if m is not None else None
    if m is None or (target is not None and target not in reference.split()):
        return Directed(normal, ())
    who = m.group("who") or ""
    steps = [k for men in step_mentions(who) for k in men.steps if 1 <= k <= len(labels)] or \
        list(range(1, len(labels) + 1))
    if {labels[k - 1].axis for k in steps} != {"tilting"}:
        return Directed(normal, ())
    value = f"{m.group('verb')}{who} {'more' if m.group('more') else 'less'}"
    return Directed(normal[:m.start()] + value + normal[m.end():], (f"read '{m.group(0)}' as '{value}'",))


__all__ = [
    "MULTIPLES",
    "Amount",
    "Aspect",
    "Change",
    "Directed",
    "added_angle",
    "directed",
    "resolve",
    "task_time",
    "turn_parts",
    "unit_parts",
    "value_range",
]
