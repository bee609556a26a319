"""The effect check: does a candidate plan do what the request plainly asks?

Every backend (the offline interpreter, an LLM) reads a request and proposes a plan. A reading
can be confidently wrong ("a tiny bit less" pouring half as much, "take a little more time"
making the motion shorter, "loop steps 2 to 4, 4 cycles" running them twice). This module checks
the *effect* of a candidate against the request's words alone, independently of how any backend
read them:

- :func:`asked` derives a small typed :class:`Asked` signature from the request's word classes
  (directions of amount, time, tilt and stiffness, whether the structure may change at all, a
  said angle, a said count of repetitions, a step to copy), never from sentence patterns. A
  direction in the scope of a negation ("not faster", "no hurry", "don't add anything") is not a
  direction; two opposite directions of one dimension ("step 3 slower and step 4 faster") say
  nothing about it. Where the words cannot tell, the signature says nothing.
- :func:`contradictions` compares the signature with the effect of the candidate (the plans
  before and after: durations, steps, labels, stiffness, repetitions; the twin's
  :class:`~replan.refine.check.Prediction` of the water poured when there is one) and names every
  clear contradiction as a :class:`Contradiction`.

The :class:`~replan.refine.refiner.Refiner` turns contradictions into a question (what was
understood, what contradicts it, "apply anyway" among the alternatives) and keeps the previous
plan. The vocabularies of speed and stiffness are the interpreter's word classes
(:mod:`replan.refine.interpreter.words`, one source for them) over its normal form
(:func:`~replan.refine.interpreter.text.normalize`); nothing here reads the interpreter's
*reading* of the request.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from difflib import SequenceMatcher
from enum import StrEnum

from replan.bt import STIFFNESS_LEVELS, STIFFNESS_WORDS, BehaviorTree, Repeat, SemanticLabel

from .check import Prediction
from .interpreter import words
from .interpreter.path_edits import step_lists
from .interpreter.spoken import spelled
from .interpreter.stepnames import named_numbers, step_mentions
from .interpreter.text import normalize

AMOUNT_TOLERANCE_ML = 10.0
"""A poured amount within this much of the current one is not a change of direction (the twin's
stream is not exactly repeatable to the millilitre)."""
SLIGHT_LIMIT = 0.65
"""A change said to be slight ("a tiny bit", "slightly") may change the poured amount by at most
this fraction of the current amount (or :data:`AMOUNT_TOLERANCE_ML` x 2, whichever is larger)."""
PERCENT_FACTOR = 2.5
"""A change said in percent ("10 percent less") may be at most this many times the said percentage."""
FILL_TOLERANCE = 0.2
"""A fill level said as a fraction of the container ("a quarter full") is met within this fraction of
its capacity."""
TIME_TOLERANCE_S = 0.051
"""Durations closer than this are the same (plans store them to 0.1 s or finer)."""
NEGATION_REACH = 3
"""A negation reaches a word at most this many words after it ("do not make it faster")."""
ANGLE_TOLERANCE_DEG = 1.0
"""A said angle is in the plan when a step's angle (or its change) lies within this much of it."""


class Way(StrEnum):
    """A direction the person asked for along one dimension."""

    UP = "up"
    """More water, more time, a deeper tilt, stiffer."""
    DOWN = "down"
    """Less water, less time, a shallower tilt, softer."""


class EffectKind(StrEnum):
    """What a contradiction is about."""

    AMOUNT = "amount"
    FILL = "fill level"
    TIME = "time"
    ANGLE = "angle"
    TILT = "tilt"
    STIFFNESS = "stiffness"
    STRUCTURE = "steps"
    STEPS = "steps named"
    VERTICAL = "vertical relation"
    COUNT = "repetitions"
    COPY = "copy"


@dataclass(frozen=True)
class Asked:
    """What the words of a request plainly ask for; None / empty where they cannot tell."""

    amount: Way | None = None
    slight: bool = False
    """The change of amount is said to be small ("a tiny bit less", "slightly more")."""
    percent: float | None = None
    """A relative change said in percent ("10 percent less"), as a fraction (0.1)."""
    fill: float | None = None
    """A fill level said as a fraction of the container ("a quarter full": 0.25; "to the brim": 1.0)."""
    time: Way | None = None
    total_by_s: float | None = None
    """The total time is to change by this many seconds ("cut the total time by 2 seconds")."""
    angles: tuple[float, ...] = ()
    """Angles said as values a step should have ("-95 deg"), not as changes ("by 45 deg")."""
    tilt: Way | None = None
    stiffness: Way | None = None
    stiffness_level: str | None = None
    keeps_steps: bool = False
    """The words plainly keep the steps as they are: an adding or removing verb under a negation and
    no other ("don't add anything"), or a request only about time or stiffness (no step, place,
    amount, coverage or structure word in it: "take your time", "softer please")."""
    removes_only: bool = False
    """The words ask to remove steps and to add or repeat none ("take that last one out again")."""
    steps: tuple[int, ...] = ()
    """The only steps the request names (1-based), when it names steps by number and refers to no
    other step in any other way (no "all", "the rest", "the next one", "it", no step noun without a
    number): a candidate with the same steps changes no other step."""
    rotation_only: bool = False
    """The request is about rotation (an angle, a tilt) and says nothing of contact, height, cleaning
    or pouring: a candidate changes no step's vertical relation ("above", "touching", "below")."""
    at_end: bool = False
    """New steps are to go at the end ("append ...", "add a last step ..."), and no other place is said."""
    endless: bool = False
    """A repetition without end is asked ("over and over", "until I tell you to stop"): no plan can
    do it (a plan must end)."""
    cycles: tuple[int, ...] = ()
    """The runs in total a said count of repetitions allows ("3 times": 3 or 4; "2 more times": 3)."""
    copies_of: tuple[int, ...] = ()
    """Steps (1-based, all trajectories in order) the request asks to duplicate ("a copy of step 3")."""


@dataclass(frozen=True)
class Contradiction:
    """A candidate's effect that contradicts what the request asks."""

    kind: EffectKind
    asked: str
    """What the words ask, as understood ("less water, a tiny bit")."""
    found: str
    """What the candidate does instead ("it pours about 73 ml instead of 175 ml")."""

    @property
    def text(self) -> str:
        return f"you asked for {self.asked}, but {self.found}"


# ---------------------------------------------------------------------------------------------
# the signature of a request

_PARTS = re.compile(r"[,;.!?]|\b(?:but|and then|then|and|or|while|whereas|however|though|although)\b")
_NEGATION = re.compile(r"\b(?:not|no|never|without|nothing|none|neither|nor|avoid|instead of|rather than|"
                       r"no need to|stop|dont|cannot)\b")
_TIME_DIM = re.compile(rf"{words.SLOWER}|{words.FASTER}|\b(?:time|times|duration|speed|pace|s|sec|secs|seconds?|"
                       r"minutes?|mins?)\b")
_ANGLE_DIM = re.compile(rf"\b{words.ROTATION_WORD}\w*|\bdeg\b|\b(?:tip|tipping|tilt\w*|deeper|steeper|shallower)\b")
_STIFF_DIM = re.compile(rf"{words.STIFFER}|{words.SOFTER}|\b(?:stiff\w*|soft\w*|complian\w*|rigid\w*|firm\w*|"
                        r"impedance|force|pressure)\b")
_STEP_DIM = re.compile(r"\b(?:steps?|poses?|points?|moves?|movements?|positions?|times|cycles?|loops?|rounds?|"
                       r"left|right|higher|lower|up|down|above|below|closer|further|farther|center|centre|edge|"
                       r"corner|rim)\b")
_POUR = re.compile(words.ACTIONS["pour"])
_MORE = re.compile(r"\b(?:more|extra|fuller|bigger|larger|increase|not enough|too little|too empty|top (?:it )?up)\b")
_LESS = re.compile(r"\b(?:less|fewer|smaller|reduce|decrease|too much|too full|(?:cut|scale|dial) (?:it |that )?"
                   r"(?:down|back))\b")
_ROOM = re.compile(r"\s*(?:of )?(?:the )?(?:empty )?(?:space|room|gap|air|headroom|emptiness)\b")
_SLIGHT = re.compile(r"(?:\ba (?:tiny |little |wee )?bit|\ba little(?: bit)?|\bslightly|\ba tad|\bjust a (?:bit|little)"
                     r"|\btiny bit|\bmarginally|\ba smidge(?:n)?|\bbarely)\s*$")
_PERCENT = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?) ?(?:%|percent|per cent)\b")
_FRACTION_WORDS = {"half": 0.5, "third": 1 / 3, "quarter": 0.25, "fourth": 0.25, "fifth": 0.2, "tenth": 0.1,
                   "3 quarters": 0.75, "2 thirds": 2 / 3}
_FILL = re.compile(r"\b(?:(?:a|an|1|one) )?(3 quarters|2 thirds|half|third|quarter|fourth|fifth|tenth"
                   r"|(\d+) ?(?:%|percent)) (?:full|of the (?:glass|cup|way)|of (?:its|the) capacity"
                   r"|of a (?:glass|cup)(?:ful)?)\b")
_FILL_TO = re.compile(r"\bfill\w*(?: \w+){0,3}? (?:up )?to (?:about |around |roughly |approximately )?"
                      r"(?:a |an |1 |one )?(3 quarters|2 thirds|half|third|quarter|fourth|fifth|tenth"
                      r"|(\d+) ?(?:%|percent))"
                      r"(?! (?:s|sec|secs|seconds?|deg|ml)\b)")
"""A fill level said as the goal of filling ("fill it up to about a third", "fill it to 80 percent")."""
_DESCRIBED = re.compile(rf"\b(?:{words.AS_IT_IS}|even){words.HEDGE}\s*$")
"""Before "half full": the glass as it is ("it is only half full"), not a wish."""
_WISH = re.compile(r"\b(?:until|till|so that|so there is|leave|leaving|make|want|would like)\b")
"""Before "no more room": a wish ("until there is no more room"), not a description ("there is no room left")."""
_FULL = re.compile(r"\b(?:fill (?:it |the \w+ |this \w+ )?(?:up(?! to (?!the (?:top|brim)))|to the (?:top|brim))"
                   r"|to the (?:brim|top)"
                   r"|(?:no|not any) (?:more )?(?:room|space)(?: left)?|all the way (?:up|full)"
                   r"|(?:completely|totally|entirely) full|as full as (?:it|possible|you can))\b")
_VALUE_DEG = re.compile(r"(?<![\w.])(-?\d+(?:\.\d+)?) deg\b")
_CHANGE_BEFORE = re.compile(r"\b(?:by|from|not|instead of|rather than|than|no|never|between|up to|at most|at least|"
                            r"each|per|another|extra|additional|more|less)\s+(?:about |around |roughly )?$")
_CHANGE_AFTER = re.compile(r"^\s*(?:more|less|further|extra|additional|each|apiece|per|instead|of rotation|too)\b")
_NAMES_BEFORE = re.compile(r"\bthe (?:step|pose|tilt|1) (?:at|with|of) $|\bthe $"
                           r"|\bwhere it (?:only )?(?:goes|tilts|gets|is|turns) (?:only )?(?:to )?$")
_NAMES_AFTER = re.compile(r"^ (?:step|pose|tilt|1)\b")
"""An angle that names the step it is at ("delete the step at -45 deg", "the -45 deg step"), not one asked for."""
_DEEPER = re.compile(r"\b(?:deeper|steeper|more steeply|further|farther|more tilt|tilt (?:it )?more)\b")
_SHALLOWER = re.compile(r"\b(?:shallower|less steep(?:ly)?|less deep|less far|not as (?:deep|far|steep)|flatter|"
                        r"less tilt|tilt (?:it )?less)\b")
_BARE_SPEED = re.compile(r"\b(?:(?:is|are|was|were|seems?|looks?|feels?)(?: (?:a bit|quite|very|really|so|rather|"
                         r"kind of|pretty))?|so|such|this|that|very|really|extremely|super) (?:slow|slowly|fast|quick|"
                         r"quickly)\b")
""""It is slow": a description that may be a complaint (faster) or praise: no direction."""
_REMOVE = re.compile(rf"{words.ACTIONS['delete']}|\b(?:take|leave|cut|pull) (?:\w+ ){{0,4}}?(?:out|away|off)\b")
_ADD_CLASSES = ("insert", "repeat", "swap", "reverse", "move", "clean", "start", "tilt_back", "touch_task")
_ADD = re.compile("|".join(f"(?:{words.ACTIONS[k]})" for k in _ADD_CLASSES))
_CLEAN = re.compile(words.ACTIONS["clean"])
_WHOLE = re.compile(words.WHOLE.replace("{ref}", r"\w+"))
_MOTION = re.compile(r"go|goes|going|move|moves|moving|travel|head|come|comes|proceed|continue|continues")
"""Verbs of the motion itself: with a speed word ("just go slower") they add no step."""
_KEEP_VERB = re.compile(r"(?:add|adding|insert|inserting|append|appending|include|including|remove|removing|delete|"
                        r"deleting|drop|dropping|skip|skipping|omit|get rid of|take out|take away|leave out|erase)\b")
"""Verbs that change the number of steps: negated ("don't add anything", "do not remove any step"),
they keep it."""
_STEP_COUNT = re.compile(r"\b(?:\d+|a|an|another|new|more|extra|additional) (?:new |more |extra )?"
                         r"(?:steps?|poses?|points?|stops?|moves?)\b")
_CYCLES = re.compile(r"(?<![\w.])(\d+) (more |extra |additional )?(times|cycles?|loops?|rounds?|passes|repetitions"
                     r"|runs)\b(?! (?:as|faster|slower|quicker|longer|shorter|more|less|the|bigger|smaller|higher|lower"
                     r"|deeper)\b)"
                     r"(?! ?(?:faster|slower|quicker|longer|shorter))")
_ENDLESS = re.compile(r"\b(?:over and over(?: again)?|again and again|forever|for ever|indefinitely|endlessly|"
                      r"non ?stop|without (?:end|stopping|a break)|(?:until|till|til) (?:i|we) (?:tell|say|stop)\w*|"
                      r"(?:until|till|til) (?:told|stopped)|in an endless loop)\b")
"""A repetition with no end ("over and over", "until I tell you to stop"); "it takes forever" is a
speed word (FASTER), not one of these."""
_REPEATING = re.compile(r"\b(?:repeat\w*|redo|again|loop\w*|cycles?|rounds?|passes|repetitions|runs?|do (?:it|that|this"
                        r"|the \w+|everything|all)|perform|go through|more times?)\b")
_COPY = re.compile(r"\b(?:duplicate\w*|cop(?:y|ies)|clone\w*|replica\w*)\b")


@dataclass(frozen=True)
class _Hit:
    kind: str
    start: int
    end: int
    negated: bool


def _hits(part: str, classes: Sequence[tuple[str, re.Pattern[str]]]) -> list[_Hit]:
    """Matches of word classes in one part of a request; a match inside a longer match of another
    class is that class's word ("too slow" is FASTER, not the SLOWER "slow"); a match after a
    negation in the part is negated."""
    found = [(k, m.start(), m.end()) for k, rx in classes for m in rx.finditer(part)]
    kept = [h for h in found if not any(o[0] != h[0] and o[1] <= h[1] and h[2] <= o[2] and o[2] - o[1] > h[2] - h[1]
                                        for o in found)]
    return [_Hit(k, s, e, _negated(part[:s]) or _negated_bound(part[:s], part[e:])) for k, s, e in kept]


def _negated_bound(head: str, tail: str) -> bool:
    """A comparative before "than" and a value, in a part with a negation anywhere before it ("none of
    the steps should take longer than 1.5 seconds", "no step should be faster than 1 s"): a bound
    denied, which asks for the other direction where it says anything; read as negated."""
    return re.match(r"\s*than (?:a |an |one |-?\d)", tail) is not None and \
        re.search(r"\b(?:not|never|no|none)\b", head) is not None


def _negated(head: str) -> bool:
    """Whether a word after ``head`` (the words before it in its part) is in the scope of a negation:
    one at most :data:`NEGATION_REACH` words before it ("do not make it faster", "no hurry"; not
    "the glass is not full enough can you add more")."""
    return _NEGATION.search(" ".join(head.split()[-(NEGATION_REACH + 1):])) is not None


def _flip(h: _Hit) -> _Hit:
    """The amount comparative of the empty part of a container ("less space") is the opposite one of
    the water in it."""
    return _Hit({"more": "less", "less": "more"}.get(h.kind, h.kind), h.start, h.end, h.negated)


def _way(hits: list[_Hit], up: str, down: str) -> Way | None:
    """The one direction the positive hits say; None for none, or both (a request with opposite
    directions, or only negated ones, says nothing about the dimension)."""
    ways = {h.kind for h in hits if not h.negated and h.kind in (up, down)}
    if ways == {up}:
        return Way.UP
    if ways == {down}:
        return Way.DOWN
    return None


def _parts(normal: str) -> list[str]:
    return [p.strip() for p in _PARTS.split(normal) if p.strip()]


def asked(request: str) -> Asked:
    """The signature of ``request`` (its own words, normalised; no backend's reading)."""
    t = step_lists(normalize(request))  # "TP2..TP4", "tp2/tp3": the steps of the range or list
    parts = _parts(t)
    speed_classes = [("slower", re.compile(words.SLOWER)), ("faster", re.compile(words.FASTER))]
    time_hits = [h for p in parts if not _BARE_SPEED.search(p) for h in _hits(p, speed_classes)]
    time = _way(time_hits, "slower", "faster")

    stiff_classes = [("stiffer", re.compile(words.STIFFER)), ("softer", re.compile(words.SOFTER)),
                     *speed_classes]
    stiffness = _way([h for p in parts for h in _hits(p, stiff_classes)], "stiffer", "softer")
    levels = {STIFFNESS_WORDS[g] for p in parts for m in re.finditer(words.STIFFNESS_LEVEL, p)
              if not _negated(p[:m.start()]) for g in m.groups() if g}
    stiffness_level = next(iter(levels)) if len(levels) == 1 else None

    # amount: a comparative in a part about pouring or in a bare part ("a tiny bit less"), with no
    # other dimension it could be about
    amount_hits: list[_Hit] = []
    slight = False
    for p in parts:
        other = _TIME_DIM.search(p) or _ANGLE_DIM.search(p) or _STIFF_DIM.search(p) or _STEP_DIM.search(p)
        if other:
            continue
        hits = [_flip(h) if _ROOM.match(p[h.end:]) else h
                for h in _hits(p, [("more", _MORE), ("less", _LESS), *speed_classes])]
        amount_hits += hits
        slight = slight or any(_SLIGHT.search(p[:h.start]) for h in hits if h.kind in ("more", "less"))
    amount = _way(amount_hits, "more", "less")
    percents = [float(m.group(1)) / 100 for p in parts if not _TIME_DIM.search(p) and not _ANGLE_DIM.search(p)
                for m in _PERCENT.finditer(p) if not _FILL.search(p)]
    percent = percents[0] if amount is not None and len(percents) == 1 and 0 < percents[0] < 1 else None

    fills: set[float] = set()
    for p in parts:
        for m in _FILL.finditer(p):
            if _DESCRIBED.search(p[:m.start()]) or _negated(p[:m.start()]):
                continue
            fills.add(float(m.group(2)) / 100 if m.group(2) else _FRACTION_WORDS[m.group(1)])
        for m in _FILL_TO.finditer(p):
            if not _negated(p[:m.start()]):
                fills.add(float(m.group(2)) / 100 if m.group(2) else _FRACTION_WORDS[m.group(1)])
        for m in _FULL.finditer(p):
            head = p[:m.start()]
            if not _negated(head) and not (_DESCRIBED.search(head) and not _WISH.search(head)):
                fills.add(1.0)
    fill = next(iter(fills)) if len(fills) == 1 else None

    total_by = None
    if re.search(words.TOTAL, t) and not re.search(r"\b(?:each|every|per|apiece)\b", t):
        bys = re.findall(r"\bby (\d+(?:\.\d+)?) ?(?:s|sec|secs|seconds?)\b", t)
        total_by = float(bys[0]) if len(bys) == 1 else None

    angles: list[float] = []
    tilt_hits: list[_Hit] = []
    for p in parts:
        for m in _VALUE_DEG.finditer(p):
            if _CHANGE_BEFORE.search(p[:m.start()]) or _CHANGE_AFTER.search(p[m.end():]) \
                    or _negated(p[:m.start()]):
                continue
            ref = _NAMES_BEFORE.search(p[:m.start()])
            if ref and (ref.group(0) != "the " or _NAMES_AFTER.match(p[m.end():])):
                continue  # "the step at -45 deg": which step, not a new angle
            angles.append(float(m.group(1)))
        if _ANGLE_DIM.search(p):
            tilt_hits += _hits(p, [("deeper", _DEEPER), ("shallower", _SHALLOWER)])
    tilt = _way(tilt_hits, "deeper", "shallower")

    struct_classes = [("remove", _REMOVE), ("add", _ADD), ("count", _STEP_COUNT), ("pour", _POUR)]
    struct = [(p, h) for p in parts for h in _hits(p, struct_classes)]
    positive = [(p, h) for p, h in struct if not h.negated and h.kind != "pour"
                and not (_MOTION.fullmatch(p[h.start:h.end]) and re.search(f"{words.SLOWER}|{words.FASTER}", p))]
    pours = any(h.kind == "pour" for _, h in struct)
    # "take that one out again": "again" repeats the removal it follows, it adds nothing
    adding = [h for p, h in positive if h.kind in ("add", "count") and p[h.start:h.end] != "again"]
    removing = [h for p, h in positive if h.kind == "remove" and not _POUR.fullmatch(p[h.start:h.end])]
    removes_only = bool(removing) and not adding and not pours
    refused = [p[h.start:h.end] for p, h in struct if h.negated and h.kind != "pour"
               and not _POUR.fullmatch(p[h.start:h.end])]  # "don't spill a drop": no step
    elsewhere = pours or any(rx.search(t) for rx in (_STEP_DIM, _ANGLE_DIM, _VALUE_DEG, _CLEAN, _WHOLE))
    keeps = not positive and (any(_KEEP_VERB.match(w) for w in refused)
                              or (not refused and not elsewhere and (time is not None or stiffness is not None)))

    cycles: set[int] = set()
    for p in parts:
        for m in _CYCLES.finditer(p):
            if _negated(p[:m.start()]):
                continue
            n, more, unit = int(m.group(1)), m.group(2), m.group(3)
            if unit == "times" and not _REPEATING.search(t):
                continue
            if n < 1 or n > 100:
                continue
            cycles |= {n + 1} if more else {n, n + 1}
    placed = [p for p in parts if re.search(words.AT_END, p) or re.search(r"\bappend\w*\b", p)]
    at_end = bool(placed) and bool(adding) and not any(_negated(p) for p in placed) and not re.search(
        rf"{words.AT_BEGIN}|\b(?:before|after|between|in front of|behind|ahead of|instead|replace|position|place of|"
        r"first|start|beginning|middle)\b", t)
    endless = any(not h.negated for h in _hits(t, [("endless", _ENDLESS), *speed_classes])  # "over and over": whole
                  if h.kind == "endless")
    named = _named_steps(t)
    rotation_only = bool((angles or tilt is not None or re.search(words.ROTATION_WORD, t))
                         and not _vertical_said(parts) and not pours and not re.search(words.ACTIONS["clean"], t)
                         and not re.search(words.ACTIONS["touch_task"], t) and not re.search(words.COLLISION, t))
    copies: list[int] = []
    for p in parts:
        if _COPY.search(p) and not _NEGATION.search(p):
            copies += named_numbers(p)
    return Asked(amount=amount, slight=slight and amount is not None, percent=percent, fill=fill, time=time,
                 total_by_s=total_by, angles=tuple(dict.fromkeys(angles)), tilt=tilt, stiffness=stiffness,
                 stiffness_level=stiffness_level, keeps_steps=keeps, removes_only=removes_only,
                 steps=named, rotation_only=rotation_only, at_end=at_end, endless=endless, cycles=tuple(sorted(cycles)),
                 copies_of=tuple(dict.fromkeys(copies)))


_OTHER_REFERENCE = re.compile(rf"{words.ALL_STEPS}|{words.ALWAYS}|\b(?:next|previous|last|first|final|following|"
                              r"preceding|before|after|rest|other|others|remaining|middle|it|its|them|they|their|that|"
                              r"this|these|those|ones?|everything|everywhere|every|whole|entire|all|between|same|"
                              r"approach|too|also|again|then|tilts?|turns?|moves?|poses?|points?|positions?|from|since|on|onwards?|"
                              r"until|till|up to|beyond|later|end|any|each(?! of)|"
                              r"movements?|motions?)\b")


def _named_steps(t: str) -> tuple[int, ...]:
    """The steps named by number when they are the only steps the request refers to (else ())."""
    mentions = step_mentions(t)
    found = [k for m in mentions for k in m.steps]
    rest = t
    for m in reversed(mentions):
        rest = rest[:m.start] + " " + rest[m.end:]
    rest = re.sub(r"(?<![\w.])\d+(?:\.\d+)?\b", " ", rest)
    if not found or _OTHER_REFERENCE.search(rest) or re.search(r"\bsteps?\b", rest):
        return ()
    return tuple(sorted(set(found)))


_HEIGHT = re.compile(r"\b(?:lower|lowering|raise|raising|lift|lifting|higher|hover|hovering|down|up|closer|"
                     r"contact|height)\b")
"""Words of height besides the vertical relations' own ("lower the jug")."""


def _vertical_said(parts: list[str]) -> bool:
    """A word of contact or height is said; in a part about rotation, "deeper" and "lower" are the
    tilt's ("the first tilt a bit deeper"), not the height's."""
    for p in parts:
        text = re.sub(r"\b(?:deeper|lower|further|farther)\b", " ", p) if _ANGLE_DIM.search(p) else p
        if re.search(words.VERTICAL_ANY_RE, text) or _HEIGHT.search(text):
            return True
    return False


# ---------------------------------------------------------------------------------------------
# the effect of a candidate

@dataclass(frozen=True)
class PlanFacts:
    """What the effect check reads of a semantic plan."""

    labels: tuple[tuple[object, ...], ...]
    """Per trajectory: its target poses (in order)."""
    durations: tuple[tuple[float, ...], ...]
    stiffness: tuple[str, ...]
    repeats: tuple[int, ...]
    """The ``num_cycles`` of every Repeat node."""

    @classmethod
    def of(cls, tree: BehaviorTree) -> PlanFacts:
        trajs = [t for _, t in tree.trajectories()]
        return cls(tuple(tuple(w.target for w in t.waypoints) for t in trajs),
                   tuple(tuple(float(w.duration_s) for w in t.waypoints) for t in trajs),
                   tuple(t.stiffness for t in trajs),
                   tuple(n.num_cycles for _, n in tree.walk() if isinstance(n, Repeat)))

    @property
    def steps(self) -> int:
        return sum(len(x) for x in self.labels)

    @property
    def flat(self) -> tuple[object, ...]:
        return tuple(x for t in self.labels for x in t)

    @property
    def total_s(self) -> float:
        return sum(sum(d) for d in self.durations)

    def runs(self) -> set[int]:
        """Every count of runs in the plan: the Repeat nodes' cycles, and for each block of
        consecutive target poses the times it occurs in a row (2 or more)."""
        out = set(self.repeats)
        for seq in self.labels:
            n = len(seq)
            for size in range(1, n // 2 + 1):
                for i in range(n - size + 1):
                    k, j = 1, i + size
                    while j + size <= n and seq[j:j + size] == seq[i:i + size]:
                        k, j = k + 1, j + size
                    if k > 1:
                        out.add(k)
        return out


def _angle(label: object) -> int | None:
    return label.angle_deg if isinstance(label, SemanticLabel) else None


def _ml(x: float) -> str:
    return f"about {x:.0f} ml"


def _amount(a: Asked, before: Prediction | None, after: Prediction | None) -> list[Contradiction]:
    if before is None or after is None:
        return []
    out: list[Contradiction] = []
    was, now = before.poured_ml, after.poured_ml
    pours = f"it pours {_ml(now)} instead of {_ml(was)}"
    if a.amount is Way.UP and now < was - AMOUNT_TOLERANCE_ML:
        out.append(Contradiction(EffectKind.AMOUNT, "more water", pours))
    elif a.amount is Way.DOWN and now > was + AMOUNT_TOLERANCE_ML:
        out.append(Contradiction(EffectKind.AMOUNT, "less water", pours))
    elif a.amount is not None:
        change = abs(now - was)
        word = "more" if a.amount is Way.UP else "less"
        if a.percent is not None and change > max(PERCENT_FACTOR * a.percent * was, 2 * AMOUNT_TOLERANCE_ML):
            out.append(Contradiction(EffectKind.AMOUNT, f"{a.percent * 100:g} % {word} water",
                                     f"{pours} ({change / max(was, 1.0) * 100:.0f} % {word})"))
        elif a.slight and a.percent is None and change > max(SLIGHT_LIMIT * was, 2 * AMOUNT_TOLERANCE_ML):
            out.append(Contradiction(EffectKind.AMOUNT, f"a little {word} water",
                                     f"{pours} ({change / max(was, 1.0) * 100:.0f} % {word})"))
    if a.fill is not None:
        want = a.fill * after.capacity_ml
        if a.fill >= 1.0:
            if now < was - AMOUNT_TOLERANCE_ML:
                out.append(Contradiction(EffectKind.FILL, f"a full {after.container}", pours))
        elif abs(now - want) > FILL_TOLERANCE * after.capacity_ml:
            out.append(Contradiction(EffectKind.FILL, f"the {after.container} {a.fill * 100:.0f} % full "
                                     f"({_ml(want)} of {after.capacity_ml:.0f} ml)", pours))
    return out


def _time(a: Asked, b: PlanFacts, c: PlanFacts) -> list[Contradiction]:
    out: list[Contradiction] = []
    tb, tc = b.total_s, c.total_s
    same_steps = [len(x) for x in b.labels] == [len(x) for x in c.labels]
    if a.time is not None:
        if same_steps:
            pairs = [(x, y) for db, dc in zip(b.durations, c.durations, strict=True)
                     for x, y in zip(db, dc, strict=True)]
            longer = any(y > x + TIME_TOLERANCE_S for x, y in pairs)
            shorter = any(y < x - TIME_TOLERANCE_S for x, y in pairs)
        else:  # steps added only make a plan longer, steps removed shorter: only the total can tell
            longer = tc > tb + TIME_TOLERANCE_S and c.steps <= b.steps
            shorter = tc < tb - TIME_TOLERANCE_S and c.steps >= b.steps
        if a.time is Way.UP and shorter and not longer:
            out.append(Contradiction(EffectKind.TIME, "more time (slower)",
                                     f"the plan gets faster ({tb:.1f} s in total before, {tc:.1f} s after)"))
        if a.time is Way.DOWN and longer and not shorter:
            out.append(Contradiction(EffectKind.TIME, "less time (faster)",
                                     f"the plan gets slower ({tb:.1f} s in total before, {tc:.1f} s after)"))
    if a.total_by_s is not None and not out and same_steps and abs(abs(tc - tb) - a.total_by_s) > TIME_TOLERANCE_S:
        out.append(Contradiction(EffectKind.TIME, f"the total time changed by {a.total_by_s:g} s",
                                 f"it changes by {abs(tc - tb):.2f} s ({tb:.1f} s -> {tc:.1f} s)"))
    return out


def _same_angle(x: float, v: float) -> bool:
    """Whether angle ``x`` of a plan is the said ``v``, either sign (a tilt said "95" is stored as
    -95), on the circle (200 deg is stored as -160)."""
    return any(abs((x - w + 180.0) % 360.0 - 180.0) <= ANGLE_TOLERANCE_DEG for w in (v, -v))


def _angles(a: Asked, b: PlanFacts, c: PlanFacts) -> list[Contradiction]:
    out: list[Contradiction] = []
    now = [x for x in map(_angle, c.flat) if x is not None]
    deltas: list[int] = []
    same_steps = [len(x) for x in b.labels] == [len(x) for x in c.labels]
    if same_steps:
        for x, y in zip(b.flat, c.flat, strict=True):
            ax, ay = _angle(x), _angle(y)
            if ax is not None and ay is not None and ax != ay:
                deltas.append(ay - ax)
    for v in a.angles:
        if now and not any(_same_angle(x, v) for x in (*now, *deltas)):
            out.append(Contradiction(EffectKind.ANGLE, f"an angle of {v:g}°",
                                     f"no step has it after this change (angles: "
                                     f"{', '.join(f'{x}°' for x in dict.fromkeys(now))})"))
    if a.tilt is not None and same_steps:
        grew = shrank = False
        for x, y in zip(b.flat, c.flat, strict=True):
            ax, ay = _angle(x), _angle(y)
            if ax is None or ay is None:
                continue
            grew = grew or abs(ay) > abs(ax)
            shrank = shrank or abs(ay) < abs(ax)
        if a.tilt is Way.UP and shrank and not grew:
            out.append(Contradiction(EffectKind.TILT, "a deeper tilt", "the changed steps tilt less"))
        if a.tilt is Way.DOWN and grew and not shrank:
            out.append(Contradiction(EffectKind.TILT, "a shallower tilt", "the changed steps tilt more"))
    return out


def _steps(a: Asked, b: PlanFacts, c: PlanFacts) -> list[Contradiction]:
    """Steps the request does not name that the candidate changes; vertical relations a request about
    rotation changes."""
    out: list[Contradiction] = []
    if [len(x) for x in b.labels] != [len(x) for x in c.labels]:
        return out
    if a.steps and len(b.labels) == 1:
        changed = [k for k, (x, y, dx, dy) in enumerate(zip(b.flat, c.flat, b.durations[0], c.durations[0],
                                                             strict=True), start=1) if x != y or dx != dy]
        others = [k for k in changed if k not in a.steps]
        if others:
            out.append(Contradiction(EffectKind.STEPS, "a change of step " + ", ".join(map(str, a.steps)),
                                     "it also changes step " + ", ".join(map(str, others))))
    if a.rotation_only:
        moved = [k for k, (x, y) in enumerate(zip(b.flat, c.flat, strict=True), start=1)
                 if isinstance(x, SemanticLabel) and isinstance(y, SemanticLabel) and x.vertical != y.vertical]
        if moved:
            out.append(Contradiction(EffectKind.VERTICAL, "a change of rotation only",
                                     "it also changes whether step " + ", ".join(map(str, moved)) +
                                     " is above, touching or below"))
    return out


def _stiffness(a: Asked, b: PlanFacts, c: PlanFacts) -> list[Contradiction]:
    out: list[Contradiction] = []
    if len(b.stiffness) == len(c.stiffness) and a.stiffness is not None:
        rank = STIFFNESS_LEVELS.index
        pairs = [(rank(x), rank(y)) for x, y in zip(b.stiffness, c.stiffness, strict=True)]  # type: ignore[arg-type]
        up, down = any(y > x for x, y in pairs), any(y < x for x, y in pairs)
        if a.stiffness is Way.UP and down and not up:
            out.append(Contradiction(EffectKind.STIFFNESS, "a stiffer arm",
                                     f"the stiffness goes down ({', '.join(b.stiffness)} -> {', '.join(c.stiffness)})"))
        if a.stiffness is Way.DOWN and up and not down:
            out.append(Contradiction(EffectKind.STIFFNESS, "a softer arm",
                                     f"the stiffness goes up ({', '.join(b.stiffness)} -> {', '.join(c.stiffness)})"))
    if a.stiffness_level is not None and c.stiffness and a.stiffness_level not in c.stiffness:
        out.append(Contradiction(EffectKind.STIFFNESS, f"stiffness {a.stiffness_level}",
                                 f"no part of the plan has it ({', '.join(c.stiffness)})"))
    return out


def _structure(a: Asked, b: PlanFacts, c: PlanFacts) -> list[Contradiction]:
    out: list[Contradiction] = []
    nb, nc = b.steps, c.steps
    if nb != nc and a.keeps_steps:
        out.append(Contradiction(EffectKind.STRUCTURE, "no steps added or removed",
                                 f"the plan goes from {nb} to {nc} steps"))
    elif nc > nb and a.removes_only:
        out.append(Contradiction(EffectKind.STRUCTURE, "a step removed", f"the plan goes from {nb} to {nc} steps"))
    if a.cycles and not (c.runs() & set(a.cycles)):
        runs = sorted(c.runs())
        out.append(Contradiction(EffectKind.COUNT, f"{a.cycles[0]} runs" if len(a.cycles) == 1 else
                                 f"{a.cycles[0]} (or {a.cycles[-1]}) runs",
                                 "nothing in the plan runs that often" + (f" (runs: {', '.join(map(str, runs))})"
                                                                          if runs else "")))
    if a.endless and (nc != nb or c.repeats != b.repeats):
        out.append(Contradiction(EffectKind.COUNT, "a repetition without end",
                                 "a plan must end: this one repeats a fixed number of times; say how many"))
    if a.at_end and nc > nb and len(b.labels) == len(c.labels):
        for old, new in zip(b.labels, c.labels, strict=True):
            ops = SequenceMatcher(None, list(old), list(new), autojunk=False).get_opcodes()
            pure = all(tag in ("equal", "insert") for tag, *_ in ops)  # nothing else changed
            inner = [j1 + 1 for tag, i1, _, j1, _ in ops if tag == "insert" and i1 < len(old)]
            if pure and new[:len(old)] != old and inner:
                out.append(Contradiction(EffectKind.STRUCTURE, "a new step at the end",
                                         f"it inserts one at step {inner[0]} instead"))
                break
    if a.copies_of and nc > nb:
        old = b.flat
        said = {old[k - 1] for k in a.copies_of if 1 <= k <= len(old)}
        added = Counter(c.flat) - Counter(old)
        if said and any(x not in said for x in added):
            out.append(Contradiction(EffectKind.COPY, f"a copy of step {', '.join(map(str, a.copies_of))}",
                                     "the added step is not the same as " + (
                                         "it" if len(a.copies_of) == 1 else "them")))
    return out


def contradictions(request: str, before: BehaviorTree, after: BehaviorTree,
                   poured_before: Prediction | None = None,
                   poured_after: Prediction | None = None) -> tuple[Contradiction, ...]:
    """The clear contradictions between what ``request`` asks and what the candidate ``after`` does
    to ``before`` (with the twin's predictions of both when the plan pours)."""
    names = tuple(n for _, t in before.trajectories() for n in (t.object, t.reference, *(
        w.target.ip for w in t.waypoints if isinstance(w.target, SemanticLabel))))
    a = asked(spelled(request, names))  # its words as the speller reads them ("stpe 3": step 3)
    b, c = PlanFacts.of(before), PlanFacts.of(after)
    found = [*_amount(a, poured_before, poured_after), *_time(a, b, c), *_angles(a, b, c), *_steps(a, b, c),
             *_stiffness(a, b, c), *_structure(a, b, c)]
    return tuple(dict.fromkeys(found))


__all__ = ["AMOUNT_TOLERANCE_ML", "Asked", "Contradiction", "EffectKind", "PlanFacts", "Way", "asked",
           "contradictions"]
