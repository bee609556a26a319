"""The clause grammar: a normalised clause -> a :class:`Clause` of slots.

Three steps, none of which depends on the order in which patterns are tried:

1. **Tokens** (``tags.py``): the lexicon's interaction points and regions become placeholders,
   then every word class is matched over the whole clause at once and overlapping spans are
   resolved by one rule (longest span, then the more specific class, then leftmost).
2. **Referring expressions** (the ``ref`` start symbol of :data:`GRAMMAR`, a Lark LALR grammar
   over the token kinds): step references and ranges ("steps 2 to 5", "from step 3 onwards",
   "the last 2 steps", "the 1 before the last 1", "all steps except step 2", "the step that goes
   below"), positions ("between step 3 and step 4", "after step 2", "at the end", "at position
   3"), "the same angle as step 4", and the roles of interaction points ("instead of X",
   "replace X with", "between X and Y", "after X", "when you reach X").
3. **Modifiers** over the tokens left by step 2 (the ``angle``, ``vertical``, ``stiffness`` and
   ``timing`` start symbols): angles with their preposition and axis ("by -45 deg" relative,
   "rotate it to 90" absolute, "no rotation"), durations, totals, deltas and speed comparatives
   with their degree ("a bit slower", "0.5 s longer", "so slow" as a complaint), counts,
   stiffness with negation scope ("not that stiff"), vertical relations with negation and
   desire scope ("you should not be touching", "keep touching", "the sponge is not touching",
   "replace above with touching"), collisions, "on the tray", "the whole tray".

Steps 2 and 3 read the token sequence left to right; at each token the **longest** construction
any start symbol derives wins (equal lengths: the earlier start symbol of :data:`STARTS`), and a
construction whose values do not make sense (a "range" 3 to 90 in a rotation) gives way to the
next shorter one. Tokens no construction used are :attr:`Clause.rest` (the coverage layer
reports them); action words are read from the words outside referring expressions and stay in
``rest`` (coverage explains them against the edits). The planner decides what the slots mean
together.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Literal

from lark import Lark, Token, Tree
from lark.exceptions import LarkError
from lark.lexer import Lexer

from replan.bt.payload import Axis, Vertical

from . import words
from .lexicon import IPMention, Lexicon, RegionMention
from .tags import Kind, Rot, Speed, Tok, tokenize

IPRole = Literal["target", "old", "after", "before", "when", "between", "relation"]


@dataclass(frozen=True)
class StepRef:
    """A step reference as said: an index (1-based, of the plan before the request), a range
    (``end`` None: to the last step), ``last``: the k-th from the end, ``tail``: the last k,
    ``except``: all but one, ``current``: a current index (a pronoun for the step just named), or all."""

    kind: Literal["index", "range", "last", "tail", "all", "except", "current", "where"]
    start: int = 0
    end: int | None = None
    vertical: Vertical | None = None
    """For ``where``: the steps whose vertical relation is this one ("the step that goes below")."""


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


# ----------------------------------------------------------------------------- the grammar

GRAMMAR = r"""
// ---- referring expressions (step 2): read first, each as one unit, then taken out of the clause
ref: SAMEAS STEP NUM                                        -> same_as
   | BETWEEN IP AND IP                                      -> ip_between
   | INSTEAD IP                                             -> ip_old
   | REPLV IP                                               -> ip_replace
   | WHEN _wgap? _arrive IP                                 -> ip_when
   | AFTER_IP IP                                            -> ip_after
   | BETWEEN STEP NUM AND STEP? NUM                         -> between_steps
   | BETWEEN NUM AND NUM                                    -> between_numbers
   | ALLSTEPS (AFTER | FROM) STEP NUM                       -> all_after
   | ALLSTEPS EXCEPT STEP NUM                               -> all_except
   | ALLSTEPS AFTER FIRST _noun?                            -> all_after_first
   | ALLSTEPS EXCEPT FIRST _noun?                           -> all_except_first
   | (FROM | BETWEEN)? STEP NUM (TO | RTO) STEP? NUM        -> range
   | FROM STEP NUM ONWARD?                                  -> from_on
   | STEP NUM ONWARD                                        -> onward
   | LAST NUM (NOUN | STEP)                                 -> tail
   | FIRST NUM (NOUN | STEP)                                -> head
   | SECOND (TO | FROM) LAST _noun                          -> second_last
   | PENULT _noun                                           -> second_last
   | (THE NUM | NUM | STEP | NOUN) BEFORE LAST _noun?       -> before_last
   | LAST _noun                                             -> last
   | ENDSTEP                                                -> last
   | (STEP | NOUN | ALLSTEPS | REL _noun | THE NUM) REL (COPV | DESIRE) VERT -> where
   | APPROACH                                               -> approach
   | ALLSTEPS                                               -> all
   | STEP NUM (_sep STEP? NUM)*                             -> steps
   | POSEND                                                 -> at_end
   | POSBEGIN                                               -> at_begin
   | AFTER STEP NUM                                         -> after_step
   | BEFORE STEP NUM                                        -> before_step
   | (AT | TO | IN | INTO | AS) (POSNOUN | STEP) NUM        -> at_step
_noun: STEP | NOUN | NUM
_sep: AND | SEP
_arrive: ON | AT | IN | ARRIVE | VERT
_wgap: _wf | _wf _wf | _wf _wf _wf | _wf _wf _wf _wf
_wf: WORD | THE | SUBJ | COPV | COP | TO | BY | OF | WITH | AND | DESIRE | REL | PREPB | DEGREE | SEP

// ---- modifiers (step 3), over the tokens the referring expressions left
angle: _prepa? DEG                                          -> angle_deg
     | ROT _agap? _prepb NUM                                -> angle_rot
     | ROT NUM                                              -> angle_rot
     | NOROT                                                -> no_rotation
     | ROT                                                  -> axis
_prepa: BY | OF | TO | AT | WITH | EQ
_prepb: BY | TO | OF | AT | WITH | EQ | PREPB | COPV
_agap: _af | _af _af | _af _af _af | _af _af _af _af
_af: WORD | THE | IP | RG | REL | SUBJ | AND | IN | ON | INTO | AS | DEGREE | DESIRE | SEP | COP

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
         | (NOT | NEGC | NEG | LESS) _vgap? (SOFT | PRECISE) -> negated_adjective
         | SOFT                                             -> adjective
         | PRECISE                                          -> adjective

vertical: (REPLV | ROT) _vgap? VERT (WITH | BY | TO | INTO | SWAPP) VERT -> vswap
        | (SUBJ | THE WORD) (COPV | COP)? (NOT | NEGC) _vgap2? VERT  -> complaint
        | (INSTEAD | NOT | NEG | NEGC) _vgap? VERT                 -> negated
        | DESIRE _vgap? VERT                                        -> desired
        | VERT                                                      -> plain
        | COLLISION                                                 -> collision
        | ONREF                                                     -> on_reference
        | WHOLE                                                     -> whole
_vgap: _vf | _vf _vf | _vf _vf _vf
_vgap2: _vf | _vf _vf
_vf: WORD | THE | TO | BY | OF | AT | IN | INTO | AS | ON | WITH | AND | REL | COPV | COP | SUBJ | PREPB | IP | RG
   | SEP | DEGREE | NUM | STEP | NOUN

%declare """ + " ".join(k.value for k in Kind)

REFERENCES = ("ref",)
MODIFIERS = ("angle", "timing", "stiffness", "vertical")
STARTS = REFERENCES + MODIFIERS
"""Start symbols; between constructions of equal length, the earlier one wins."""


class _Tokens(Lexer):
    """The clause is lexed by ``tags.tokenize``; Lark only sees the tokens fed to it."""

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
    """Every complete construction of ``start`` that begins at ``seq[i]``: (length, tree)."""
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
          valid: Callable[[str, tuple[Tok, ...], Tok | None], bool]) -> tuple[list[_Construction], list[Tok]]:
    """Constructions read left to right, the longest valid one at each token; and the tokens left."""
    found: list[_Construction] = []
    left: list[Tok] = []
    i = 0
    while i < len(seq):
        best: tuple[int, int, _Construction] | None = None
        for rank, start in enumerate(starts):
            for n, tree in _prefixes(start, seq, i):
                toks = _leaves(tree, seq)
                nxt = seq[i + n] if i + n < len(seq) else None
                if (best is None or (n, -rank) > (best[0], -best[1])) and valid(str(tree.data), toks, nxt):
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
    """A rotation word is said ("turn step 3 to 90": 90 is an angle, not the end of a range)."""
    degrees: bool
    step_word: bool


def _valid_ref(ctx: _Context) -> Callable[[str, tuple[Tok, ...], Tok | None], bool]:
    def valid(name: str, toks: tuple[Tok, ...], nxt: Tok | None) -> bool:
        nums = _nums(toks)
        if any(n is None for n in nums):
            return False  # a step index is a whole number
        if name == "range":
            a, b = nums
            said_step = sum(t.kind is Kind.STEP for t in toks) == 2
            assert a is not None and b is not None
            return said_step or not ((ctx.rotation and not ctx.degrees) or b <= a or b > 40)
        if name == "between_numbers":
            return ctx.step_word
        if name == "ip_replace":
            return nxt is not None and nxt.text in ("with", "by", "to", "for", "into", "and")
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


def _valid_mod(name: str, toks: tuple[Tok, ...], nxt: Tok | None) -> bool:
    if name == "axis":
        return isinstance(toks[0].value, Rot) and toks[0].value.axis is not None
    if name == "vswap":
        return toks[0].kind is Kind.REPLV or _SWAP_VERBS.fullmatch(toks[0].text) is not None
    if name == "negated_adjective":
        return toks[0].text in _STIFF_NEG
    if name == "negated" and toks[0].kind is Kind.INSTEAD:
        return toks[0].value in ("instead", "rather") and all(t.text in _BEING for t in toks[1:-1])
    return True


def _ref(c: _Construction) -> StepRef | Position | tuple[IPRole, tuple[int, ...]] | tuple[str, int] | None:
    """What a referring expression says."""
    toks = c.toks
    nums = [n for n in _nums(toks) if n is not None]
    ips = tuple(int(t.value) for t in toks if t.kind is Kind.IP)  # type: ignore[call-overload]
    match c.name:
        case "same_as":
            return (str(toks[0].value), nums[0])
        case "ip_between":
            return ("between", ips)
        case "ip_old" | "ip_replace":
            return ("old", ips)
        case "ip_when":
            return ("when", ips)
        case "ip_after":
            return (str(toks[0].value), ips)  # type: ignore[return-value]
        case "between_steps" | "between_numbers":
            return Position("after", min(nums))
        case "all_after":
            after = next(t for t in toks if t.kind in (Kind.AFTER, Kind.FROM))
            return StepRef("range", nums[0] + 1 if after.kind is Kind.AFTER else nums[0], None)
        case "all_except":
            return StepRef("except", nums[0])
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
    mentions = lexicon.find(text)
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
    for m in re.finditer(r"\bip(\d+) (?:should|must|has to|needs to|ought to) (?:be|become)"
                         r"(?: (?:at|on|in|to))? (?:the )?ip\d+", skel):
        roles[int(m.group(1))] = "old"  # "the corner should be the center": the corner is replaced
    steps: list[StepRef] = []
    position: Position | None = None
    same_as: tuple[Literal["rotation", "vertical", "point", "duration"], int] | None = None
    for c in refs:
        if c.name == "steps":
            steps.extend(StepRef("index", n) for n in _nums(c.toks) if n is not None)
            continue
        r = _ref(c)
        if isinstance(r, StepRef):
            steps.append(r)
        elif isinstance(r, Position):
            position = position or r
        elif c.name == "same_as" and same_as is None:
            same_as = (_SAME_COMPONENT[str(r[0])], int(r[1]))  # type: ignore[index, arg-type]
        elif r is not None and c.name != "same_as":
            role, keys = r  # type: ignore[misc]
            for key in keys:
                roles[key] = role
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
    found = {name for name, pattern in words.ACTIONS.items() if re.search(pattern, f" {residual} ")}
    if "clean" in found and re.search(r"\b(?:for|during) the (?:wiping|cleaning|scrubbing|washing)\b", residual) \
            and len(re.findall(words.ACTIONS["clean"], residual)) == 1:
        found.discard("clean")  # "use low stiffness for the wiping": the task named, not a wish to wipe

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

    # counts
    extra = int(by_name["extra"][0].toks[0].value) if "extra" in by_name else None  # type: ignore[call-overload]
    times = int(by_name["times"][0].toks[0].value) if "times" in by_name else None  # type: ignore[call-overload]

    # stiffness: a level said beats a comparative, which beats an adjective
    stiffness: str | None = None
    delta = 0
    if "level" in by_name:
        stiffness = str(by_name["level"][0].toks[0].value)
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
        total_s=total_s, scale=None if scale is None else round(scale, 3), delta_s=delta_s,
        speed_complaint=speed_complaint, same_as=same_as, always="always" in by_name,
        times=times, extra_times=extra, actions=frozenset(found),
        rest=" ".join(_unread(t) for t in rest if _unread(t)),
    )


def _unread(tok: Tok) -> str:
    """The words of a token no construction used; a point or region is read by the lexicon."""
    if tok.kind in (Kind.IP, Kind.RG):
        return "the" if tok.text.startswith("the ") else ""
    return tok.text


def _vertical(by_name: dict[str, list[_Construction]]) -> tuple[Vertical | None, Vertical | None, bool]:
    """The vertical relation said, the one it replaces, and whether contact must be avoided."""
    def v(tok: Tok) -> Vertical:
        return words.vertical_of(tok.text)

    if "vswap" in by_name:  # "replace above with touching"
        verts = [t for t in by_name["vswap"][0].toks if t.kind is Kind.VERT]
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
