"""The clause grammar: a normalised clause -> a :class:`Clause` of slots.

The reading has three layers, and no layer depends on the order in which patterns are tried.

1. tokens (:func:`tokenize`): the lexicon's interaction points and regions become placeholders,
   then every word class of the table is matched over the whole clause at once and overlapping
   spans are chosen by one rule: the longest span wins, then the more specific class (the one
   listed first), then the leftmost. A number right after the noun "step" is that step's ("give
   step 1 more time", "step 2's height": not "1 more time", "2 s"), so no longer span starts at
   it, unless a quantifier makes the noun a class ("each step 1 second"); after the plural it is
   not ("the tilting steps 1 more time" is a count). A word no span covers is a keyword of its
   own kind or a word.
2. referring expressions (the ``ref`` start symbol of the grammar over token kinds, read by lark's LALR parser):
   step references and ranges ("steps 2 to 5", "from step 3 onwards", "the last 2 steps", "the 1
   before the last 1", "all steps except step 2", "the step that goes below"), positions
   ("between step 3 and step 4", "after step 2", "at the end", "at position 3"), "the same angle
   as step 4", and the roles of interaction points ("instead of X", "replace X with", "between X
   and Y", "after X", "when you reach X").
3. modifiers over the tokens the referring expressions left (start symbols ``angle``,
   ``timing``, ``stiffness``, ``vertical``): angles with their preposition and axis ("by -45
   deg" is relative, "rotate it to 90" absolute, "no rotation"), durations, totals, deltas and
   speed comparatives with their degree ("a bit slower", "0.5 s longer", "so slow" as a
   complaint), counts, stiffness with the scope of a negation ("not that stiff"), vertical
   relations with the scope of a negation or a wish ("you should not be touching", "keep
   touching", "the sponge is not touching", "replace above with touching"), collisions, "on the
   tray", "the whole tray".

In layers 2 and 3 the tokens are read left to right; at each token the longest construction any
start symbol derives wins (of equal ones, the earlier start symbol), and one whose values make
no sense (a range "3 to 90" in a clause about a rotation) gives way to the next shorter one.
The tokens no construction used are ``Clause.rest``, which the coverage layer reports. The words
of actions are read from the words outside referring expressions and stay in ``rest`` (coverage
explains them against the edits). The planner decides what the slots mean together.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from functools import lru_cache
from itertools import pairwise
from typing import Literal, NamedTuple

from lark import Lark, Token, Tree
from lark.exceptions import LarkError
from lark.lexer import Lexer

from replan.bt import STIFFNESS_WORDS
from replan.bt.payload import Axis, Vertical

from . import words
from .lexicon import IPMention, Lexicon, RegionMention
from .units import SECOND_WORDS, SECONDS

IPRole = Literal["target", "old", "after", "before", "when", "between", "relation"]


@dataclass(frozen=True)
class StepRef:
    """A step reference as said: an index (1-based, of the plan before the request), a range
    (``end`` None: to the last step), ``last``: the k-th from the end, ``tail``: the last k,
    ``except``: all but ``start`` (and ``excluded``), ``current``: a current index (a pronoun for the step just named),
    ``middle``: the middle ``start`` steps ("the middle two steps"), or all."""

    kind: Literal["index", "range", "last", "tail", "all", "except", "current", "where", "middle"]
    start: int = 0
    end: int | None = None
    vertical: Vertical | None = None
    """For ``where``: the steps whose vertical relation is this one ("the step that goes below")."""
    excluded: tuple[int, ...] = field(default=(), metadata={"after_reference": True})
    """For ``except``: the steps excepted besides ``start`` ("all steps except steps 2 and 3")."""


@dataclass(frozen=True)
class Position:
    kind: Literal["after", "before", "at", "end", "begin", "after_ip", "before_ip", "last"]
    step: int = 0
    ip: str | None = None


@dataclass(frozen=True)
class IPRef:
    ip: str | None
    role: IPRole
    text: str
    candidates: tuple[str, ...] = ()
    exact: bool = True


@dataclass(frozen=True)
class Angle:
    value_deg: int
    relative: bool
    axis: Axis | None
    none: bool = False
    """Said as "no rotation", "keep it straight": a rule for the whole motion."""


@dataclass(frozen=True)
class Clause:
    text: str
    ips: tuple[IPRef, ...] = ()
    regions: tuple[RegionMention, ...] = ()
    whole: bool = False
    steps: tuple[StepRef, ...] = ()
    position: Position | None = None
    vertical: Vertical | None = None
    old_vertical: Vertical | None = None
    avoid_contact: bool = False
    angle: Angle | None = None
    axis: Axis | None = None
    stiffness: str | None = None
    stiffness_delta: int = 0
    duration_s: float | None = None
    total_s: float | None = None
    scale: float | None = None
    delta_s: float | None = None
    """"half a second longer", "2 s shorter": added to each step's duration."""
    total_change: bool = False
    """``delta_s`` is a change of the whole motion's time ("cut the total time by 2 s"), spread over its
    steps in proportion, not added to each step."""
    same_as: tuple[Literal["rotation", "vertical", "point", "duration"], int] | None = None
    """"the same angle as step 4": copy that component from that step (of the plan before the request)."""
    speed_complaint: bool = False
    """"it is so slow": a complaint about the whole motion (its speed change holds for every step)."""
    times: int | None = None
    extra_times: int | None = None
    always: bool = False
    """"always", "throughout", "all the time": a modifier that holds for every step."""
    actions: frozenset[str] = field(default_factory=frozenset)
    rest: str = ""
    """The words no rule consumed, for reporting what was not understood."""

    @property
    def targets(self) -> tuple[IPRef, ...]:
        return tuple(r for r in self.ips if r.role == "target")

    def has(self, *actions: str) -> bool:
        return any(a in self.actions for a in actions)


# ----------------------------------------------------------------------------- the tokens

class Kind(StrEnum):
    # Token kinds: the terminals of the clause grammar.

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
    MIDDLE = "MIDDLE"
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
    # Index of the first word of the clause this token covers.
    end: int
    # One past its last word.
    value: object = None
    # What the class reads from the words: a number, a vertical relation, an axis, a level...


@dataclass(frozen=True)
class Speed:
    factor: float
    # 1.5 for slower (durations grow), 1/1.5 for faster.
    double: bool
    # Said as "twice as slow", "half the speed", "double the speed": exactly x2 / x0.5.


@dataclass(frozen=True)
class Rot:
    rotation: bool
    # A rotation word ("rotate", "angle", "tilt") rather than only an axis word ("tip").
    axis: Axis | None


_NUM = r"-?\d+(?:\.\d+)?"
_SEC = rf"(?:{SECOND_WORDS}|min|mins|minutes?)"
_VERB_REPLACE = r"(?:replace|substitute|change|swap|switch|exchange|convert|modify|correct)\w*"
_IP_AHEAD = r"(?= (?:the )?ip\d)"
_STEP_NOUNS = r"(?:the )?(?:target poses?|poses?|points?|ones?|positions?|moves?|movements?|motions?)"


def _duration(m: re.Match[str]) -> float:
    num, rest = re.match(r"(\d+(?:\.\d+)?) ?(.*)", m.group(0)).groups()  # type: ignore[union-attr]
    unit = re.search(rf"(?:^|\s)({SECOND_WORDS}|min|mins|minutes?)\b", rest)
    return float(num) * (60.0 if unit is not None and unit.group(1).startswith("m") else 1.0)


def _delta(m: re.Match[str]) -> float:
    value = _duration(m)
    word = m.group(0).split()[-1] if not re.search(rf"(?:fewer|less) {SECONDS}$", m.group(0)) \
        else "less"
    if re.search(rf"\d ?(?:more|extra|additional) {SECONDS}$", m.group(0)):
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
    # (kind, pattern, reader) in order of specificity (the tie-break of the overlap rule).
    ref = re.escape(reference)
    table: list[tuple[Kind, str, object]] = [
        (Kind.IP, r"\b(?:the )?ip(\d+)\b", lambda m: int(m.group(1))),
        (Kind.RG, r"\b(?:the )?rg(\d+)\b", lambda m: int(m.group(1))),
        (Kind.SAMEAS, rf"\b(?:the )?same ({'|'.join(_SAME)}) (?:as|like) (?:in |at )?(?=(?:the )?step \d)",
         lambda m: _SAME[m.group(1)]),
        (Kind.ONREF, rf"\b(?:on|onto|against) (?:the )?(?:surface of the |top of the )?{ref}\b", None),
        # "put step 2 down onto the surface", "lower it down to the tray": the reference's surface
        (Kind.ONREF, rf"\b(?:(?:onto|down on|down to) the surface\b(?! of\b)|down to (?:the )?{ref}\b"
                     rf"(?! (?:from|of)\b))", None),
        # "from step 3 on", not "put step 2 on the bottom right corner" (a place)
        (Kind.ONWARD, r"(?<=\d )(?:on(?! (?:the|a|an|top|its|it|that|this|each|both|one|1|either|[a-z]+ "
                      r"(?:corner|edge|rim|center|centre|middle|side)s?)\b)|onwards?|forwards?|to the end|till the end|"
                      r"until the end|"
                      r"to the last(?: step| 1)?|and (?:all )?(?:the )?(?:following|next) (?:ones|steps))\b", None),
        (Kind.POSEND, rf"(?:{words.AFTER_LAST})(?! \d)", None),
        (Kind.POSEND, words.AT_END, None),
        (Kind.POSBEGIN, words.AT_BEGIN, None),
        (Kind.ALWAYS, words.ALWAYS, None),
        (Kind.ALLSTEPS, words.ALL_STEPS, None),
        (Kind.WHOLE, rf"(?:{words.whole(reference)})\w*", None),
        (Kind.TOTAL, words.TOTAL, None),
        (Kind.NOROT, words.NO_ROTATION, None),
        (Kind.SPEEDC, r"\b(?:too|so|very|really|way too|this|that) (slow|fast|quick)(?:ly)?\b"
                     r"(?! (?:steps?|ones?|parts?|moves?|bits?|motions?|sections?)\b)",
         lambda m: "slow" if m.group(1) == "slow" else "fast"),
        (Kind.SPEED, _SLOWER_SPAN, _speed(1.5)),
        (Kind.SPEED, words.FASTER, _speed(1 / 1.5)),
        (Kind.STIFFLEVEL, words.STIFFNESS_LEVEL, _level),
        (Kind.SOFTER, words.SOFTER, None),
        (Kind.STIFFER, words.STIFFER, None),
        (Kind.SOFT, words.SOFT, None),
        (Kind.PRECISE, words.PRECISE, None),
        (Kind.COLLISION, words.COLLISION, None),
        (Kind.DELTA, rf"\b\d+(?:\.\d+)? ?(?:more |extra |additional )?{_SEC} (?:longer|more|extra|slower|shorter|"
                     r"less|faster|quicker)\b|\b\d+(?:\.\d+)? ?(?:more|extra|additional|fewer|less) "
                     rf"{SECONDS}\b", _delta),
        (Kind.DUR, rf"(?<![\w.-])\d+(?:\.\d+)? ?(?:more |extra |additional )?{_SEC}\b", _duration),
        (Kind.DEG, rf"(?<![\w.]){_NUM} deg\b", lambda m: float(m.group(0).split()[0])),
        (Kind.EXTRA, r"\b(\d+) (?:more|extra|additional) times\b|\b(\d+) times more\b",
         lambda m: int(m.group(1) or m.group(2))),
        (Kind.EXTRA, r"\b(?:again|duplicate|duplicated|duplicating|1 more time|another time|a 2nd time|"
                     r"a second time|1 times more|1 more round)\b",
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
        (Kind.MIDDLE, r"\bthe middle\b(?= (?:\d+ )?(?:steps?|ones?|1|moves?|poses?|motions?)\b)", None),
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


_NEGATED_VERB = re.compile(r"\b(?:do not|does not|did not|never|no need to|not|without|nor)(?: (?:need to|have to|"
                           r"want to|try to|ever|even|just))?(?: [a-z]+ (?:or|nor|and))*\s*$")
"""A negation right before an action word, or before a coordination of them: "do not remove anything",
"do not swap or drop steps" ask for no such edit."""
_NEGATABLE = frozenset({"delete", "swap", "reverse", "move", "repeat"})
"""The edits a negation before their verb cancels (the task words read negation themselves)."""
_SLOWER_SPAN = words.SLOWER.replace(r"(?<!\d )", "")
"""The slower words as a token class: the overlap rule, not a look-behind, keeps "1 more time"
(a count, the longer span) from being "more time" (slower); "step 1 more time" is step 1, slower."""


def tokenize(skel: str, reference: str) -> list[Tok]:
    # The typed tokens of a clause (see the module docstring for the overlap rule).
    text = f" {skel.strip()} "
    words_ = list(re.finditer(r"\S+", text))
    starts = {m.start(): k for k, m in enumerate(words_)}
    ends = {m.end(): k + 1 for k, m in enumerate(words_)}
    step_noun = re.compile(r"step")  # singular: "the tilting steps 1 more time" is a count
    number = re.compile(r"-?\d+(?:\.\d+)?")
    quantifier = re.compile(r"each|every|per|all|both")
    bound = {k for k in range(1, len(words_))  # the number of "step N" belongs to the step
             if step_noun.fullmatch(words_[k - 1].group(0)) and number.fullmatch(words_[k].group(0))
             and not (k >= 2 and quantifier.fullmatch(words_[k - 2].group(0)))}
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
            if i in bound and j - i > 1:
                continue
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
            mention = re.fullmatch(r"(ip|rg)(\d+)", word)
            if mention:
                chosen.append(Tok(Kind.IP if mention.group(1) == "ip" else Kind.RG, word, k, k + 1,
                                  int(mention.group(2))))
            else:
                chosen.append(Tok(_KEYWORDS.get(word, Kind.WORD), word, k, k + 1))
    chosen.sort(key=lambda t: t.start)
    return chosen



# ----------------------------------------------------------------------------- the grammar

GRAMMAR = r"""
// ---- referring expressions (step 2): read first, each as one unit, then taken out of the clause
ref: SAMEAS STEP NUM                                        -> same_as
   | BETWEEN IP AND IP                                      -> ip_between
   | INSTEAD IP                                             -> ip_old
   | REPLV IP                                               -> ip_replace
   | WHEN _gap_when? _arrive IP                                 -> ip_when
   | AFTER_IP IP                                            -> ip_after
   | BETWEEN STEP NUM AND STEP? NUM                         -> between_steps
   | BETWEEN NUM AND NUM                                    -> between_numbers
   | ALLSTEPS (AFTER | FROM) STEP NUM                       -> all_after
   | ALLSTEPS EXCEPT STEP NUM (_sep STEP? NUM)*             -> all_except
   | ALLSTEPS AFTER FIRST _noun?                            -> all_after_first
   | ALLSTEPS EXCEPT FIRST _noun?                           -> all_except_first
   | (FROM | BETWEEN) STEP NUM (TO | RTO) STEP? NUM         -> range
   | FROM STEP NUM ONWARD?                                  -> from_on
   | STEP NUM ONWARD                                        -> onward
   | LAST NUM (NOUN | STEP)                                 -> tail
   | FIRST NUM (NOUN | STEP)                                -> head
   | SECOND (TO | FROM) LAST _noun                          -> second_last
   | PENULT _noun                                           -> second_last
   | (THE NUM | NUM | STEP | NOUN) BEFORE LAST _noun?       -> before_last
   | MIDDLE NUM (NOUN | STEP)                               -> middle
   | MIDDLE (NOUN | STEP)                                   -> middle
   | LAST _noun                                             -> last
   | ENDSTEP                                                -> last
   | (STEP | NOUN | ALLSTEPS | REL _noun | THE NUM) REL (COPV | DESIRE) VERT -> where
   | APPROACH                                               -> approach
   | ALLSTEPS                                               -> all
   | STEP _item (_sep STEP? _item)*                         -> steps
   | POSEND                                                 -> at_end
   | POSBEGIN                                               -> at_begin
   | AFTER STEP NUM                                         -> after_step
   | BEFORE STEP NUM                                        -> before_step
   | (AT | TO | IN | INTO | AS) (POSNOUN | STEP) NUM        -> at_step
_item: NUM | NUM (TO | RTO) STEP? NUM
_noun: STEP | NOUN | NUM
_sep: AND | SEP
_arrive: ON | AT | IN | ARRIVE | VERT
_gap_when: _wf | _wf _wf | _wf _wf _wf | _wf _wf _wf _wf
_wf: WORD | THE | SUBJ | COPV | COP | TO | BY | OF | WITH | AND | DESIRE | REL | PREPB | DEGREE | SEP

// ---- modifiers (step 3), over the tokens the referring expressions left
angle: _prep_deg? DEG                                          -> angle_deg
     | ROT _gap_angle? _prep_num NUM                                -> angle_rot
     | ROT NUM                                              -> angle_rot
     | NOROT                                                -> no_rotation
     | ROT                                                  -> axis
_prep_deg: BY | OF | TO | AT | WITH | EQ
_prep_num: BY | TO | OF | AT | WITH | EQ | PREPB | COPV
_gap_angle: _af | _af _af | _af _af _af | _af _af _af _af
_af: WORD | THE | IP | RG | REL | SUBJ | AND | IN | ON | INTO | AS | DEGREE | DESIRE | SEP | COP | OF

timing: DEGREE? SPEED                                       -> speed
      | SPEEDC                                              -> speed_complaint
      | DELTA                                               -> delta
      | DUR                                                 -> duration
      | TOTAL                                               -> total
      | EXTRA                                               -> extra
      | TIMES                                               -> times
      | ALWAYS                                              -> always

stiffness: STIFFLEVEL                                       -> level
         | SOFTER                                           -> softer
         | STIFFER                                          -> stiffer
         | (NOT | NEGC | NEG | LESS) _gap? (SOFT | PRECISE) -> negated_adjective
         | SOFT                                             -> adjective
         | PRECISE                                          -> adjective

vertical: (REPLV | ROT) _gap? VERT (WITH | BY | TO | INTO | SWAPP) VERT -> swap_vertical
        | FROM VERT (TO | INTO) VERT                               -> swap_vertical
        | (SUBJ | THE WORD) (COPV | COP)? (NOT | NEGC) _gap_two? VERT  -> complaint
        | (INSTEAD | NOT | NEG | NEGC) _gap? VERT                 -> negated
        | DESIRE _gap? VERT                                        -> desired
        | VERT                                                      -> plain
        | COLLISION                                                 -> collision
        | ONREF                                                     -> on_reference
        | WHOLE                                                     -> whole
_gap: _vf | _vf _vf | _vf _vf _vf
_gap_two: _vf | _vf _vf
_vf: WORD | THE | TO | BY | OF | AT | IN | INTO | AS | ON | WITH | AND | REL | COPV | COP | SUBJ | PREPB | IP | RG
   | SEP | DEGREE | NUM | STEP | NOUN

%declare """ + " ".join(k.value for k in Kind)

REFERENCES = ("ref",)
MODIFIERS = ("angle", "timing", "stiffness", "vertical")
STARTS = REFERENCES + MODIFIERS
# Start symbols; between constructions of equal length, the earlier one wins.


class _Tokens(Lexer):
    # The clause is lexed by ``tokenize``; Lark only sees the tokens fed to it.

    def __init__(self, conf: object) -> None:
        pass

    def lex(self, data: object):  # type: ignore[no-untyped-def, override]
        yield from ()


@lru_cache(maxsize=1)
def _lark() -> Lark:
    return Lark(GRAMMAR, parser="lalr", lexer=_Tokens, start=list(STARTS))


@lru_cache(maxsize=len(STARTS))
def _first(start: str) -> frozenset[str]:
    return frozenset(_lark().parse_interactive(start=start).choices())


@lru_cache(maxsize=len(STARTS))
def _base(start: str):  # type: ignore[no-untyped-def]
    return _lark().parse_interactive(start=start)


@dataclass(frozen=True)
class _Construction:
    start: str
    name: str
    toks: tuple[Tok, ...]


def _prefixes(start: str, seq: Sequence[Tok], i: int) -> list[tuple[int, Tree]]:
    # Every complete construction of ``start`` that begins at ``seq[i]``: (length, tree).
    if seq[i].kind.value not in _first(start):
        return []
    parser = _base(start).copy()
    out: list[tuple[int, Tree]] = []
    for j in range(i, len(seq)):
        kind = seq[j].kind.value
        if kind not in parser.choices():
            break
        try:
            parser.feed_token(Token(kind, seq[j].text, start_pos=j))
        except LarkError:
            break
        if "$END" in parser.choices():
            try:
                tree = parser.copy().feed_eof()
            except LarkError:
                continue
            out.append((j + 1 - i, tree))
    return out


def _leaves(tree: Tree, seq: Sequence[Tok]) -> tuple[Tok, ...]:
    return tuple(seq[t.start_pos] for t in tree.scan_values(lambda v: isinstance(v, Token)))  # type: ignore[index]


def _read(seq: Sequence[Tok], starts: tuple[str, ...],
          valid: Callable[[str, tuple[Tok, ...], Sequence[Tok]], bool]) -> tuple[list[_Construction], list[Tok]]:
    # Constructions read left to right, the longest valid one at each token; and the tokens left.
    found: list[_Construction] = []
    left: list[Tok] = []
    i = 0
    while i < len(seq):
        best: tuple[int, int, _Construction] | None = None
        for rank, start in enumerate(starts):
            for n, tree in _prefixes(start, seq, i):
                toks = _leaves(tree, seq)
                if (best is None or (n, -rank) > (best[0], -best[1])) and valid(str(tree.data), toks, seq[i + n:]):
                    best = (n, rank, _Construction(start, str(tree.data), toks))
        if best is None:
            left.append(seq[i])
            i += 1
        else:
            found.append(best[2])
            i += best[0]
    return found, left


# ----------------------------------------------------------------------------- the slots


def _int(tok: Tok) -> int | None:
    v = tok.value
    return int(v) if isinstance(v, float) and v.is_integer() and v >= 0 else None


def _nums(toks: tuple[Tok, ...]) -> list[int | None]:
    return [_int(t) for t in toks if t.kind is Kind.NUM]


_SAME_COMPONENT: dict[str, Literal["rotation", "vertical", "point", "duration"]] = {
    "rotation": "rotation", "vertical": "vertical", "point": "point", "duration": "duration"}
_BEING = {"being", "be", "going", "staying"}
_STIFF_NEG = {"not", "never", "no", "less"}
_SWAP_VERBS = re.compile(r"(?:replace|substitute|change|switch|swap|turn|convert)\w*")


@dataclass
class _Context:
    rotation: bool
    # A rotation word is said ("turn step 3 to 90": 90 is an angle, not the end of a range).
    degrees: bool
    step_word: bool


def _items(toks: tuple[Tok, ...]) -> list[tuple[int, int | None, bool]]:
    """The items of a list of step numbers: (start, end or None for one step, the end said with "step")."""
    out: list[tuple[int, int | None, bool]] = []
    k = 0
    while k < len(toks):
        if toks[k].kind is Kind.NUM:
            a = _int(toks[k])
            if k + 1 < len(toks) and toks[k + 1].kind in (Kind.TO, Kind.RTO):
                said = toks[k + 2].kind is Kind.STEP
                end = toks[k + 3] if said else toks[k + 2]
                out.append((a, _int(end), said))  # type: ignore[arg-type]
                k += 4 if said else 3
                continue
            out.append((a, None, False))  # type: ignore[arg-type]
        k += 1
    return out


def _angle_follows(following: Sequence[Tok]) -> bool:
    """An angle value is said after the construction ("steps 2 to 4 by 10": 4 is no angle)."""
    return any(a.kind in (Kind.BY, Kind.TO, Kind.OF, Kind.AT, Kind.WITH, Kind.EQ) and b.kind is Kind.NUM
               for a, b in pairwise(following))


def _valid_ref(ctx: _Context) -> Callable[[str, tuple[Tok, ...], Sequence[Tok]], bool]:
    def valid(name: str, toks: tuple[Tok, ...], following: Sequence[Tok]) -> bool:
        nums = _nums(toks)
        if any(n is None for n in nums):
            return False  # a step index is a whole number
        if name in ("range", "steps"):
            plural = next(t for t in toks if t.kind is Kind.STEP).text.endswith("steps")
            for a, b, said_step in _items(toks[1:] if name == "range" else toks):
                if b is None or said_step:
                    continue  # "step 2 to step 5": a range
                if b <= a or b > 40:
                    return False  # "step 3 to 90": not a range
                if not plural and ctx.rotation and not ctx.degrees and not _angle_follows(following):
                    return False  # "turn step 3 to 60": an angle ("rotate steps 2 to 4 by 10": a range)
            return True
        if name == "between_numbers":
            return ctx.step_word
        if name == "ip_replace":
            return bool(following) and following[0].text in ("with", "by", "to", "for", "into", "and")
        if name == "ip_when":
            arrive = toks[-2]
            return arrive.kind is not Kind.VERT or arrive.text == "over"
        if name in ("last", "before_last", "second_last") and toks[-1].kind is Kind.NUM:
            return nums[-1] == 1  # "the last 1": the last one
        if name == "before_last":
            head = [t for t in toks if t.kind is Kind.NUM]
            return all(_int(t) == 1 for t in head)
        if name == "where":
            return toks[0].kind is not Kind.NUM or nums[0] == 1
        if name in ("all_after_first", "all_except_first") and toks[-1].kind is Kind.NUM:
            return nums[-1] == 1
        return True
    return valid


def _valid_mod(name: str, toks: tuple[Tok, ...], following: Sequence[Tok]) -> bool:
    if name == "axis":
        return isinstance(toks[0].value, Rot) and toks[0].value.axis is not None
    if name == "swap_vertical":
        return toks[0].kind in (Kind.REPLV, Kind.FROM) or _SWAP_VERBS.fullmatch(toks[0].text) is not None
    if name == "negated_adjective":
        return toks[0].text in _STIFF_NEG
    if name == "negated" and toks[0].kind is Kind.INSTEAD:
        return toks[0].value in ("instead", "rather") and all(t.text in _BEING for t in toks[1:-1])
    return True


class _Role(NamedTuple):
    role: IPRole
    keys: tuple[int, ...]
    # the interaction points (placeholder numbers) that have this role


class _Same(NamedTuple):
    component: Literal["rotation", "vertical", "point", "duration"]
    step: int


def _ref(c: _Construction) -> StepRef | Position | _Role | _Same | None:
    # What a referring expression says.
    toks = c.toks
    nums = [n for n in _nums(toks) if n is not None]
    ips = tuple(int(t.value) for t in toks if t.kind is Kind.IP)  # type: ignore[call-overload]
    match c.name:
        case "same_as":
            return _Same(_SAME_COMPONENT[str(toks[0].value)], nums[0])
        case "ip_between":
            return _Role("between", ips)
        case "ip_old" | "ip_replace":
            return _Role("old", ips)
        case "ip_when":
            return _Role("when", ips)
        case "ip_after":
            return _Role("before" if toks[0].value == "before" else "after", ips)
        case "between_steps" | "between_numbers":
            return Position("after", min(nums))
        case "all_after":
            after = next(t for t in toks if t.kind in (Kind.AFTER, Kind.FROM))
            return StepRef("range", nums[0] + 1 if after.kind is Kind.AFTER else nums[0], None)
        case "all_except":  # "all steps except steps 2 and 3": every excepted step, not the first only
            return StepRef("except", nums[0], excluded=tuple(nums[1:]))
        case "all_after_first":
            return StepRef("range", 2, None)
        case "all_except_first":
            return StepRef("except", 1)
        case "range":
            return StepRef("range", nums[0], nums[1])
        case "from_on" | "onward":
            return StepRef("range", nums[0], None)
        case "tail":
            return StepRef("tail", nums[0])
        case "middle":
            return StepRef("middle", int(nums[0]) if nums else 1)
        case "head":
            return StepRef("range", 1, nums[0])
        case "second_last" | "before_last":
            return StepRef("last", 2)
        case "last":
            return StepRef("last", 1)
        case "where":
            return StepRef("where", vertical=words.vertical_of(toks[-1].text))
        case "approach":
            return StepRef("index", 1)
        case "all":
            return StepRef("all")
        case "steps":
            return None  # several: see _step_refs
        case "at_end":
            return Position("end")
        case "at_begin":
            return Position("begin")
        case "after_step":
            return Position("after", nums[0])
        case "before_step":
            return Position("before", nums[0])
        case "at_step":
            return Position("at", nums[0])
    raise AssertionError(c.name)


# ----------------------------------------------------------------------------- the clause


def parse_clause(text: str, lexicon: Lexicon) -> Clause:
    """The slots of one normalised clause."""
    mentions = [m for m in lexicon.find(text) if not (  # "lower the stiffness": a verb of a setting, no region
        isinstance(m, RegionMention) and " " not in m.text and re.match(
            rf"\s+(?:the |its |it |that )?(?:arm |robot )?{words._SETTING}\b", text[m.end:]))]
    ips: list[tuple[int, IPMention]] = []
    regions: list[RegionMention] = []
    skel = text
    for k, m in reversed(list(enumerate(mentions))):
        token = f"ip{k}" if isinstance(m, IPMention) else f"rg{k}"
        skel = skel[:m.start] + token + skel[m.end:]
    for k, m in enumerate(mentions):
        if isinstance(m, IPMention):
            ips.append((k, m))
        else:
            regions.append(m)
    seq = tokenize(skel, lexicon.reference)
    ctx = _Context(
        rotation=any(isinstance(t.value, Rot) and t.value.rotation for t in seq),
        degrees=any(t.kind is Kind.DEG for t in seq),
        step_word=re.search(r"\b(?:step|pose|point)\b", skel) is not None)
    refs, left = _read(seq, REFERENCES, _valid_ref(ctx))

    # referring expressions
    roles: dict[int, IPRole] = {}
    for k, t in enumerate(seq):  # "below the rim": where, not (if vague) a point to visit
        if t.kind is Kind.IP and k and seq[k - 1].kind in (Kind.VERT, Kind.NEAR):
            roles[int(t.value)] = "relation"  # type: ignore[call-overload]
    for said in re.finditer(r"\bip(\d+) (?:should|must|has to|needs to|ought to) (?:be|become)"
                            r"(?: (?:at|on|in|to))? (?:the )?ip\d+", skel):
        roles[int(said.group(1))] = "old"  # "the corner should be the center": the corner is replaced
    steps: list[StepRef] = []
    position: Position | None = None
    same_as: tuple[Literal["rotation", "vertical", "point", "duration"], int] | None = None
    for c in refs:
        if c.name == "steps":
            steps.extend(StepRef("index", a) if b is None else StepRef("range", a, b) for a, b, _ in _items(c.toks))
            continue
        r = _ref(c)
        if isinstance(r, StepRef):
            steps.append(r)
        elif isinstance(r, Position):
            position = position or r
        elif isinstance(r, _Same):
            same_as = same_as or (r.component, r.step)
        elif isinstance(r, _Role):
            for key in r.keys:
                roles[key] = r.role
    if position is None:
        between = sorted(k for k, role in roles.items() if role == "between")
        names = {k: m.ip for k, m in ips}
        if between:
            position = Position("after_ip", 0, names.get(between[0]))
        for k, role in sorted(roles.items()):
            if role in ("after", "before") and position is None:
                position = Position("after_ip" if role == "after" else "before_ip", 0, names.get(k))

    # actions: read from the words outside referring expressions
    residual = " ".join(t.text for t in left)
    found = {name for name, pattern in words.ACTIONS.items()
             if any(name not in _NEGATABLE or not _NEGATED_VERB.search(f" {residual} "[:m.start()])
                    or m.group(0).startswith(("do not", "no ")) for m in re.finditer(pattern, f" {residual} "))}
    # "do not remove anything, just ...": a negated verb of an edit is no wish for that edit (a negated
    # task verb keeps its own reading: "it does not clean anything" is a complaint, a wish to clean)
    if "clean" in found and re.search(r"\b(?:for|during) the (?:wiping|cleaning|scrubbing|washing)\b", residual) \
            and len(re.findall(words.ACTIONS["clean"], residual)) == 1:
        found.discard("clean")  # "use low stiffness for the wiping": the task named, not a wish to wipe
    if "clean" in found and all(_TASK_AS_TIME.search(residual[:m.start()]) for m in re.finditer(
            words.ACTIONS["clean"], residual)) and not re.search(
            rf"(?:{words.ACTIONS['clean']}) (?:the )?(?:whole|entire|full|all|every)\b", text):
        found.discard("clean")  # "it is too stiff when it wipes": a clause of time names the task, no wish

    if "delete" in found and re.search(words.GO_AWAY, f" {residual} ") and not re.search(
            r"\b(?:add|insert|include|append|new|extra|another)\b", residual):
        found.discard("insert")  # "step 4 has to go": no place to go to, a deletion
    mods, rest = _read(left, MODIFIERS, _valid_mod)
    by_name: dict[str, list[_Construction]] = {}
    for c in mods:
        by_name.setdefault(c.name, []).append(c)
    in_speed = {id(t) for c in mods if c.start in ("angle", "timing") and c.name not in ("extra", "times", "always")
                for t in c.toks}
    if not re.search(words.ACTIONS["repeat"], " ".join(t.text for t in left if id(t) not in in_speed)):
        found.discard("repeat")  # "twice as slow" is a speed, not a repetition

    # angle and axis
    said_axis = re.search(words.AXIS, residual)  # the first axis word outside references
    axis: Axis | None = words.axis_of(said_axis.group(0)) if said_axis else None
    angle: Angle | None = None
    for name in ("angle_deg", "angle_rot"):
        if angle is None and name in by_name:
            toks = by_name[name][0].toks
            value = next(t for t in reversed(toks) if t.kind in (Kind.DEG, Kind.NUM)).value
            prep = toks[-2].text if name == "angle_rot" and len(toks) > 2 else (
                toks[0].text if len(toks) == 2 else "")
            angle = Angle(round(float(value)), prep == "by", axis)  # type: ignore[arg-type]
    if angle is None and "no_rotation" in by_name:
        angle = Angle(0, False, axis, none=True)

    # timing
    overall = re.search(words.TOTAL, skel) is not None
    duration_s = total_s = scale = delta_s = None
    for c in by_name.get("delta", []):
        delta_s = float(c.toks[0].value)  # type: ignore[arg-type]
    for c in by_name.get("speed_complaint", []):
        scale = 1 / 1.5 if c.toks[0].value == "slow" else 1.5
    for c in by_name.get("duration", []):
        value = float(c.toks[0].value)  # type: ignore[arg-type]
        if overall:
            total_s = value
        else:
            duration_s = value
    if scale is None and "speed" in by_name:
        c = by_name["speed"][0]
        speed = c.toks[-1].value
        assert isinstance(speed, Speed)
        degree = c.toks[0].text if len(c.toks) == 2 else ""
        strength = "strong" if re.fullmatch(words._STRONG, degree) else (
            "slight" if re.fullmatch(words._SLIGHT, degree) else "normal")
        scale = 2.0 if speed.double and speed.factor > 1 else 0.5 if speed.double else \
            speed.factor ** {"strong": 1.71, "slight": 0.55, "normal": 1.0}[strength]
    speed_complaint = "speed_complaint" in by_name
    if duration_s is not None and scale is not None and (not speed_complaint or steps) and not re.search(
            rf"\bby (?:about |around |roughly )?\d+(?:\.\d+)? ?{SECONDS}\b", text):
        # "slow the final tilt to 3 seconds", "they take too long, make them 1 s each": the duration said
        # is the target, not a further factor (a time said with "by" is a change, below)
        scale = None
    speed_verb = re.search(r"\b(?:(?P<slow>slow\w*)|speed\w*|quicken\w*|hurry)\b", text)
    said_s = duration_s if duration_s is not None else total_s
    total_change = False
    if said_s is not None and delta_s is None and not speed_complaint and re.search(
            rf"\bby (?:about |around |roughly |another |an extra |a further )?\d+(?:\.\d+)? ?{SECONDS}\b",
            text):
        # "cut the total time by 2 s", "slow step 3 down by 1 second": a time said after "by" is the
        # change, its sign the verb's (a change whose sign nothing gives is left unread: asked)
        sign = _change_sign(text, scale, speed_verb)
        total_change = total_s is not None
        delta_s = None if sign is None else sign * said_s
        duration_s, total_s, scale = None, None, None
        if delta_s is None:
            total_change = False
    elif said_s is None and delta_s is None and (scale is None or ("speed" in by_name and not speed_complaint)) and (
            part := _PART_CHANGE.search(text)) and re.search(
            r"\b(?:time|times|duration|durations|total|long|longer|shorter|quicker|slower|faster|lengthen\w*|"
            r"shorten\w*|extend\w*)\b", text):
        # "cut step 2's time by a third", "longer by 10 %": a part of the time, signed by the verb
        sign = _change_sign(text, scale, speed_verb)
        scale = None
        fraction = float(part.group(1)) / 100 if part.group(1) else _PARTS[part.group(2)]
        if sign is not None and (0 < fraction < 1 or (sign == 1 and fraction > 0)):
            scale = 1 + sign * fraction  # type: ignore[operator]
    elif delta_s is not None and overall and all(r.kind == "all" for r in steps) and (re.search(
            r"\b(?:in total|total|overall|altogether|all together)\b", text) or not re.search(
            r"\b(?:each|every|per|apiece|all (?:the |of the )?(?:steps|moves|poses|points))\b", text)):
        # "make the whole thing 3 s shorter": the time of the whole motion ("each step of the whole
        # thing 1 s shorter" is each step's)
        total_change = True

    # counts
    extra = int(by_name["extra"][0].toks[0].value) if "extra" in by_name else None  # type: ignore[call-overload]
    times = int(by_name["times"][0].toks[0].value) if "times" in by_name else None  # type: ignore[call-overload]

    # stiffness: a level said beats a comparative, which beats an adjective
    stiffness: str | None = None
    delta = 0
    def _negated_comparative(name: str) -> bool:  # "i do not want it softer, i want it stiffer"
        at = by_name[name][0].toks[0].start
        near = [t for t in seq if at - 4 <= t.start < at]
        k = max((i for i, t in enumerate(near) if t.kind is Kind.SEP), default=-1)
        return any(t.kind in (Kind.NOT, Kind.NEG, Kind.NEGC) for t in near[k + 1:])

    if "level" in by_name:
        stiffness = str(by_name["level"][0].toks[0].value)
    elif "softer" in by_name and "stiffer" in by_name and _negated_comparative("softer") != \
            _negated_comparative("stiffer"):
        delta = +1 if _negated_comparative("softer") else -1
    elif "softer" in by_name:
        delta = -1
    elif "stiffer" in by_name:
        delta = +1
    else:
        adjectives = sorted(by_name.get("adjective", []) + by_name.get("negated_adjective", []),
                            key=lambda c: (c.toks[-1].kind is not Kind.SOFT, c.toks[0].start))
        if adjectives:
            c = adjectives[0]
            soft = c.toks[-1].kind is Kind.SOFT
            if c.name == "negated_adjective":  # "it should not be that stiff": the other way
                delta = +1 if soft else -1
            else:
                stiffness = "low" if soft else "high"
    if "clean" in found and re.search(r"\bthe (?:wiping|cleaning|scrubbing|washing) (?:is|was|goes|feels|looks|"
                                      r"seems|takes|should be)\b", residual) and (
            scale or duration_s or delta_s or total_s or stiffness or delta):
        found.discard("clean")  # "the wiping is too fast": the task named, the wish is its speed

    # vertical relation
    vertical, old_vertical, avoid = _vertical(by_name)
    if "on_reference" in by_name and vertical is None:
        vertical = "touching"

    ip_refs = tuple(  # a known point after a vertical word is still a target ("go above the center")
        IPRef(m.ip, "target" if roles.get(k) == "relation" and m.ip else roles.get(k, "target"), m.text,
              m.candidates, m.exact) for k, m in ips
    )
    return Clause(
        text=text, ips=ip_refs, regions=tuple(regions), whole="whole" in by_name, steps=tuple(steps),
        position=position, vertical=vertical, old_vertical=old_vertical, avoid_contact=avoid,
        angle=angle, axis=axis, stiffness=stiffness, stiffness_delta=delta, duration_s=duration_s,
        total_s=total_s, scale=None if scale is None else round(scale, 3), delta_s=delta_s, total_change=total_change,
        speed_complaint=speed_complaint, same_as=same_as, always="always" in by_name,
        times=times, extra_times=extra, actions=frozenset(found),
        rest=" ".join(_unread(t) for t in rest if _unread(t)),
    )


_SHORTER = (r"\b(?:cut|cuts|cutting|reduce[sd]?|reducing|shorten\w*|trim\w*|shave[sd]?|shaving|decrease[sd]?|"
            r"decreasing|lower\w*|drop\w*|less|fewer|faster|quicker|sooner|speed\w*|quicken\w*|hurry|take off|"
            r"taking off|knock\w* off|off)\b")
_LONGER = (r"\b(?:add|adds|added|adding|extend\w*|lengthen\w*|increase[sd]?|increasing|raise[sd]?|raising|"
           r"longer|more|extra|slower|slow\w*|stretch\w*|prolong\w*|delay\w*|later)\b")


_PARTS = {"half": 0.5, "third": 1 / 3, "quarter": 0.25, "fifth": 0.2, "tenth": 0.1}
_PART_CHANGE = re.compile(r"\bby (?:about |around |roughly |another )?(?:(\d+(?:\.\d+)?) ?(?:%|percent\b)|"
                          r"(?:a |one |1 )?(half|third|quarter|fifth|tenth)\b)")
"""A change said as a part of the time: "by a third", "by half", "by 20 %"."""


def _change_sign(text: str, scale: float | None, speed_verb: re.Match[str] | None) -> int | None:
    # The sign of a change of time said with "by": +1 longer, -1 shorter, None when nothing (or both) says.
    if scale is not None:
        return 1 if scale > 1 else -1
    if speed_verb:
        return 1 if speed_verb.group("slow") else -1
    shorter, longer = re.search(_SHORTER, text), re.search(_LONGER, text)
    if bool(shorter) == bool(longer):
        return None
    return -1 if shorter else 1


_TASK_AS_TIME = re.compile(r"\b(?:when|while|whenever|whilst|as|during|each time|every time|once|before|after)\s+"
                           r"(?:it |the robot |"
                           r"the arm |the sponge |you |we |the |its )?(?:is |are |starts |begins |does (?:the )?|"
                           r"gets to )?$")
"""The words before a task verb that make it a clause of time ("when it wipes", "while wiping",
"during the cleaning"): the task named as the time of a complaint, not a wish to do it (unless it
says what to cover: "never lift the sponge while you wipe the whole tray")."""


def _unread(tok: Tok) -> str:
    # The words of a token no construction used; a point or region is read by the lexicon.
    if tok.kind in (Kind.IP, Kind.RG):
        return "the" if tok.text.startswith("the ") else ""
    return tok.text


def _vertical(by_name: dict[str, list[_Construction]]) -> tuple[Vertical | None, Vertical | None, bool]:
    # The vertical relation said, the one it replaces, and whether contact must be avoided.
    def v(tok: Tok) -> Vertical:
        return words.vertical_of(tok.text)

    if "swap_vertical" in by_name:  # "replace above with touching"
        verts = [t for t in by_name["swap_vertical"][0].toks if t.kind is Kind.VERT]
        return v(verts[-1]), v(verts[0]), False
    old: Vertical | None = None
    negated: list[Vertical] = []
    for c in by_name.get("negated", []):
        if c.toks[0].kind is Kind.INSTEAD:
            old = v(c.toks[-1])  # "touching instead of above"
        else:
            negated.append(v(c.toks[-1]))
    complaint = [v(c.toks[-1]) for c in by_name.get("complaint", [])]  # "the sponge is not touching": make it
    desired = [v(c.toks[-1]) for c in by_name.get("desired", [])]
    plain = [v(c.toks[-1]) for c in by_name.get("plain", [])]
    avoid = "collision" in by_name or "touching" in negated or "below" in negated
    positive = complaint + desired + plain
    vertical: Vertical | None = positive[0] if positive else None
    if vertical is None and negated:
        vertical = "touching" if negated == ["above"] else "above"
    if vertical is None and avoid:
        vertical = "above"
    return vertical, old, avoid


__all__ = ["GRAMMAR", "Angle", "Clause", "IPRef", "Position", "StepRef", "parse_clause"]
