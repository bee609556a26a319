"""The typed tokens of one clause: every word class found at once, overlaps resolved by one rule.

A clause (in the normal form of ``text.py``, with the lexicon's interaction points and regions
already replaced by ``ipK`` / ``rgK`` placeholders) is read into a sequence of :class:`Tok`, each
of one :class:`Kind`. Every class of :data:`CLASSES` is matched over the whole clause and every
candidate span of every class is kept; the spans are then chosen by ONE rule: **the longest span
(in words) wins; between spans of equal length, the class listed first in** :data:`CLASSES`
**(the more specific one) wins; then the leftmost**. Words covered by no chosen span become
tokens of their own: a keyword (``to``, ``by``, ``and``, ...: its own kind) or a plain ``WORD``.
The clause grammar (``grammar.py``) reads this sequence; no class is ever tried "before" another.

The word classes are general English (actions, vertical relations, rotations, speed, stiffness,
timing) from ``words.py`` and the small tables below; names of points and objects come from the
catalog through the lexicon, never from here.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import StrEnum
from functools import lru_cache
from typing import NamedTuple

from replan.bt import STIFFNESS_WORDS
from replan.bt.payload import Axis, Vertical

from . import words


class Kind(StrEnum):
    """Token kinds: the terminals of the clause grammar."""

    IP = "IP"
    RG = "RG"
    SAMEAS = "SAMEAS"
    POSEND = "POSEND"
    POSBEGIN = "POSBEGIN"
    ALWAYS = "ALWAYS"
    WHOLE = "WHOLE"
    ONREF = "ONREF"
    ALLSTEPS = "ALLSTEPS"
    TOTAL = "TOTAL"
    NOROT = "NOROT"
    SPEEDC = "SPEEDC"
    SPEED = "SPEED"
    DEGREE = "DEGREE"
    STIFFLEVEL = "STIFFLEVEL"
    SOFTER = "SOFTER"
    STIFFER = "STIFFER"
    SOFT = "SOFT"
    PRECISE = "PRECISE"
    COLLISION = "COLLISION"
    DELTA = "DELTA"
    DUR = "DUR"
    DEG = "DEG"
    EXTRA = "EXTRA"
    TIMES = "TIMES"
    AFTER_IP = "AFTER_IP"
    INSTEAD = "INSTEAD"
    REPLV = "REPLV"
    WHEN = "WHEN"
    ARRIVE = "ARRIVE"
    NEAR = "NEAR"
    ONWARD = "ONWARD"
    FROM = "FROM"
    EXCEPT = "EXCEPT"
    RTO = "RTO"
    AFTER = "AFTER"
    BEFORE = "BEFORE"
    BETWEEN = "BETWEEN"
    POSNOUN = "POSNOUN"
    APPROACH = "APPROACH"
    ENDSTEP = "ENDSTEP"
    PENULT = "PENULT"
    SECOND = "SECOND"
    LAST = "LAST"
    FIRST = "FIRST"
    STEP = "STEP"
    NOUN = "NOUN"
    REL = "REL"
    COPV = "COPV"
    SUBJ = "SUBJ"
    COP = "COP"
    NEGC = "NEGC"
    NEG = "NEG"
    DESIRE = "DESIRE"
    SWAPP = "SWAPP"
    PREPB = "PREPB"
    VERT = "VERT"
    ROT = "ROT"
    NUM = "NUM"
    SEP = "SEP"
    # keywords: a word of their own kind when no longer span covers them
    THE = "THE"
    TO = "TO"
    BY = "BY"
    OF = "OF"
    AT = "AT"
    IN = "IN"
    INTO = "INTO"
    AS = "AS"
    ON = "ON"
    WITH = "WITH"
    EQ = "EQ"
    AND = "AND"
    NOT = "NOT"
    LESS = "LESS"
    WORD = "WORD"


class Tok(NamedTuple):
    kind: Kind
    text: str
    start: int
    """Index of the first word of the clause this token covers."""
    end: int
    """One past its last word."""
    value: object = None
    """What the class reads from the words: a number, a vertical relation, an axis, a level..."""


@dataclass(frozen=True)
class Speed:
    factor: float
    """1.5 for slower (durations grow), 1/1.5 for faster."""
    double: bool
    """Said as "twice as slow", "half the speed", "double the speed": exactly x2 / x0.5."""


@dataclass(frozen=True)
class Rot:
    rotation: bool
    """A rotation word ("rotate", "angle", "tilt") rather than only an axis word ("tip")."""
    axis: Axis | None


_NUM = r"-?\d+(?:\.\d+)?"
_SEC = r"(?:s|sec|secs|seconds?|min|mins|minutes?)"
_VERB_REPLACE = r"(?:replace|substitute|change|swap|switch|exchange|convert|modify|correct)\w*"
_IP_AHEAD = r"(?= (?:the )?ip\d)"
_STEP_NOUNS = r"(?:the )?(?:target poses?|poses?|points?|ones?|positions?|moves?|movements?|motions?)"


def _duration(m: re.Match[str]) -> float:
    num, rest = re.match(r"(\d+(?:\.\d+)?) ?(.*)", m.group(0)).groups()  # type: ignore[union-attr]
    unit = re.search(r"(?:^|\s)(s|sec|secs|seconds?|min|mins|minutes?)\b", rest)
    return float(num) * (60.0 if unit is not None and unit.group(1).startswith("m") else 1.0)


def _delta(m: re.Match[str]) -> float:
    value = _duration(m)
    word = m.group(0).split()[-1] if not re.search(r"(?:fewer|less) (?:s|sec|secs|seconds?)$", m.group(0)) \
        else "less"
    if re.search(r"\d ?(?:more|extra|additional) (?:s|sec|secs|seconds?)$", m.group(0)):
        word = "more"
    return -value if word in ("shorter", "less", "faster", "quicker", "fewer") else value


def _speed(factor: float):  # type: ignore[no-untyped-def]
    def read(m: re.Match[str]) -> Speed:
        s = m.group(0)
        return Speed(factor, "2 times" in s or "twice" in s or "half" in s or "double" in s)
    return read


def _level(m: re.Match[str]) -> str:
    level = next(g for g in m.groups() if g)
    value = STIFFNESS_WORDS[level]
    if "complian" in m.group(0):  # "high compliance" is a low stiffness
        value = {"low": "high", "high": "low"}.get(value, value)
    return value


def _rot(m: re.Match[str]) -> Rot:
    w = m.group(0)
    return Rot(re.fullmatch(words.ROTATION_WORD, w) is not None,
               words.axis_of(w) if re.fullmatch(words.AXIS[2:-2], w) else None)


_SAME: dict[str, str] = {
    "angle": "rotation", "rotation": "rotation", "orientation": "rotation", "heading": "rotation",
    "height": "vertical", "vertical": "vertical", "point": "point", "position": "point", "place": "point",
    "speed": "duration", "duration": "duration", "time": "duration"}

_KEYWORDS: dict[str, Kind] = {
    "the": Kind.THE, "to": Kind.TO, "by": Kind.BY, "of": Kind.OF, "at": Kind.AT, "in": Kind.IN,
    "into": Kind.INTO, "as": Kind.AS, "on": Kind.ON, "with": Kind.WITH, "=": Kind.EQ, "and": Kind.AND,
    "not": Kind.NOT, "less": Kind.LESS,
}


def _classes(reference: str) -> tuple[tuple[Kind, re.Pattern[str], object], ...]:
    """(kind, pattern, reader) in order of specificity (the tie-break of the overlap rule)."""
    ref = re.escape(reference)
    table: list[tuple[Kind, str, object]] = [
        (Kind.IP, r"\b(?:the )?ip(\d+)\b", lambda m: int(m.group(1))),
        (Kind.RG, r"\b(?:the )?rg(\d+)\b", lambda m: int(m.group(1))),
        (Kind.SAMEAS, rf"\b(?:the )?same ({'|'.join(_SAME)}) (?:as|like) (?:in |at )?(?=(?:the )?step \d)",
         lambda m: _SAME[m.group(1)]),
        (Kind.ONREF, rf"\b(?:on|onto|against) (?:the )?(?:surface of the |top of the )?{ref}\b", None),
        (Kind.ONWARD, r"(?<=\d )(?:on|onwards?|forwards?|to the end|till the end|until the end|"
                      r"to the last(?: step| 1)?|and (?:all )?(?:the )?(?:following|next) (?:ones|steps))\b", None),
        (Kind.POSEND, rf"(?:{words.AFTER_LAST})(?! \d)", None),
        (Kind.POSEND, words.AT_END, None),
        (Kind.POSBEGIN, words.AT_BEGIN, None),
        (Kind.ALWAYS, words.ALWAYS, None),
        (Kind.ALLSTEPS, words.ALL_STEPS, None),
        (Kind.WHOLE, rf"(?:{words.whole(reference)})\w*", None),
        (Kind.TOTAL, words.TOTAL, None),
        (Kind.NOROT, words.NO_ROTATION, None),
        (Kind.SPEEDC, r"\b(?:too|so|very|really|way too) (slow|fast)(?:ly)?\b", lambda m: m.group(1)),
        (Kind.SPEED, words.SLOWER, _speed(1.5)),
        (Kind.SPEED, words.FASTER, _speed(1 / 1.5)),
        (Kind.STIFFLEVEL, words.STIFFNESS_LEVEL, _level),
        (Kind.SOFTER, words.SOFTER, None),
        (Kind.STIFFER, words.STIFFER, None),
        (Kind.SOFT, words.SOFT, None),
        (Kind.PRECISE, words.PRECISE, None),
        (Kind.COLLISION, words.COLLISION, None),
        (Kind.DELTA, rf"\b\d+(?:\.\d+)? ?(?:more |extra |additional )?{_SEC} (?:longer|more|extra|slower|shorter|"
                     r"less|faster|quicker)\b|\b\d+(?:\.\d+)? ?(?:more|extra|additional|fewer|less) "
                     r"(?:s|sec|secs|seconds?)\b", _delta),
        (Kind.DUR, rf"(?<![\w.-])\d+(?:\.\d+)? ?(?:more |extra |additional )?{_SEC}\b", _duration),
        (Kind.DEG, rf"(?<![\w.]){_NUM} deg\b", lambda m: float(m.group(0).split()[0])),
        (Kind.EXTRA, r"\b(\d+) (?:more|extra|additional) times\b|\b(\d+) times more\b",
         lambda m: int(m.group(1) or m.group(2))),
        (Kind.EXTRA, r"\b(?:again|1 more time|another time|a 2nd time|a second time|1 times more|1 more round)\b",
         lambda m: 1),
        (Kind.TIMES, r"\b(\d+) times\b", lambda m: int(m.group(1))),
        (Kind.AFTER_IP, rf"\b(?:right |just |directly |immediately )?(after|before|following|past)"
                        rf"(?: (?:reaching|visiting|passing|touching|you reach|going to))*{_IP_AHEAD}",
         lambda m: "before" if m.group(1) == "before" else "after"),
        (Kind.INSTEAD, rf"\b(?:instead of|rather than|in place of|not at|not to|not)(?: going to| at)?{_IP_AHEAD}",
         lambda m: m.group(0).split()[0]),
        (Kind.INSTEAD, r"\b(?:instead of|rather than|in place of|not at|not to)\b", lambda m: m.group(0).split()[0]),
        (Kind.REPLV, rf"\b{_VERB_REPLACE}", lambda m: m.group(0)),
        (Kind.WHEN, r"\b(?:when|once|while|as soon as|whenever)\b", None),
        (Kind.ARRIVE, r"\b(?:reach|reaches|reached|arrive at|get to|go to|goes to|come to|pass|is at|are at)\b", None),
        (Kind.NEAR, r"\b(?:near|close to|next to|away from|far from)\b", None),
        (Kind.FROM, r"\b(?:(?:starting|beginning|start|begin) )?(?:from|since|starting (?:at|with|from)|"
                    r"beginning (?:at|with))\b", lambda m: m.group(0)),
        (Kind.EXCEPT, r"\b(?:except|but|apart from|other than|besides)(?: for)?\b", None),
        (Kind.RTO, r"\b(?:through|thru|till|until|up to)\b|(?<= )-(?= )", None),
        (Kind.AFTER, r"\b(?:right |just |directly |immediately )?(?:after|following)\b", None),
        (Kind.BEFORE, r"\b(?:right |just |directly |immediately )?before\b", None),
        (Kind.BETWEEN, r"\bbetween\b", None),
        (Kind.POSNOUN, r"\b(?:the )?(?:new )?(?:position|place|slot|index)(?= \d)", None),
        (Kind.APPROACH, r"\bthe approach(?: (?:step|pose|move|movement|motion))?\b", None),
        (Kind.ENDSTEP, r"\bthe end step\b", None),
        (Kind.PENULT, r"\bthe penultimate\b", None),
        (Kind.SECOND, r"\b(?:the )?(?:2nd|second)(?= (?:to|from) last)", None),
        (Kind.LAST, r"\b(?:the )?(?:last|final|ending)\b", None),
        (Kind.FIRST, r"\b(?:the )?(?:first|1st)\b", None),
        (Kind.STEP, r"\b(?:the )?steps?\b", None),
        (Kind.NOUN, rf"\b{_STEP_NOUNS}\b", None),
        (Kind.DESIRE, r"\b(?:should|must|has to|have to|needs? to|ought to|want (?:it |you )?to|"
                      r"would like (?:it |you )?to|keep|stay|remain|please)\b", None),
        (Kind.REL, r"\b(?:that|which|where it)\b", None),
        (Kind.COPV, r"\b(?:goes|go|is|are|was|were|gets?|stays?)\b", None),
        (Kind.SUBJ, r"\b(?:you|it|he|she|they)\b", None),
        (Kind.COP, r"\b(?:does|do|did)\b", None),
        (Kind.NEGC, r"\b(?:never|no longer)\b", None),
        (Kind.NEG, r"\b(?:without|avoid|avoiding|no|stop|prevent|nothing|none)\b", None),
        (Kind.SWAPP, r"\b(?:for)\b", None),
        (Kind.PREPB, r"\b(?:be|past|beyond|more than|further than)\b", None),
        (Kind.VERT, words.VERTICAL_ANY_RE, lambda m: words.vertical_of(m.group(0))),
        (Kind.ROT, rf"\b(?:{words.ROTATION_WORD}|{words.AXIS[2:-2]})\b", _rot),
        (Kind.DEGREE, rf"\b(?:{words._STRONG}|{words._SLIGHT})\b", None),
        (Kind.NUM, rf"(?<![\w.-]){_NUM}(?![\w.])", lambda m: float(m.group(0))),
        (Kind.SEP, r"(?<= )(?:,|&|or|\+)(?= )", None),
    ]
    return tuple((kind, re.compile(p), reader) for kind, p, reader in table)


@lru_cache(maxsize=64)
def classes(reference: str) -> tuple[tuple[Kind, re.Pattern[str], object], ...]:
    return _classes(reference)


def tokenize(skel: str, reference: str) -> list[Tok]:
    """The typed tokens of a clause (see the module docstring for the overlap rule)."""
    text = f" {skel.strip()} "
    words_ = list(re.finditer(r"\S+", text))
    starts = {m.start(): k for k, m in enumerate(words_)}
    ends = {m.end(): k + 1 for k, m in enumerate(words_)}
    found: list[tuple[int, int, int, int, Kind, object]] = []
    for rank, (kind, pattern, reader) in enumerate(classes(reference)):
        for m in pattern.finditer(text):
            a, b = m.start(), m.end()
            while b > a and text[b - 1] == " ":
                b -= 1
            while a < b and text[a] == " ":
                a += 1
            if a not in starts or b not in ends or b <= a:
                continue  # a class matches whole words only
            i, j = starts[a], ends[b]
            value = reader(m) if callable(reader) else None
            found.append((-(j - i), rank, i, j, kind, value))
    found.sort(key=lambda f: (f[0], f[1], f[2]))
    taken = [False] * len(words_)
    chosen: list[Tok] = []
    for _, _, i, j, kind, value in found:
        if any(taken[i:j]):
            continue
        for k in range(i, j):
            taken[k] = True
        chosen.append(Tok(kind, " ".join(w.group(0) for w in words_[i:j]), i, j, value))
    for k, w in enumerate(words_):
        if not taken[k]:
            word = w.group(0)
            m = re.fullmatch(r"(ip|rg)(\d+)", word)
            if m:
                chosen.append(Tok(Kind.IP if m.group(1) == "ip" else Kind.RG, word, k, k + 1, int(m.group(2))))
            else:
                chosen.append(Tok(_KEYWORDS.get(word, Kind.WORD), word, k, k + 1))
    chosen.sort(key=lambda t: t.start)
    return chosen


def vertical(tok: Tok) -> Vertical:
    assert tok.kind is Kind.VERT
    return tok.value  # type: ignore[return-value]


__all__ = ["Kind", "Rot", "Speed", "Tok", "classes", "tokenize"]
