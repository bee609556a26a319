"""The direction check: a second guard after the edits, next to ``coverage.unmet`` and of the same
kind, independent of the reading (session 9).

From the request's own words (the normal form, before any rewriting by the readers), the
direction it asks for in each :class:`Aspect` (time, tilt, contact, height, stiffness, amount
poured); then what the edits did to each aspect. Where the edits went only against every direction
said (or against one the words refuse, "not faster", and ask none), or both ways where the words
said one and named no step, the reading is asked about (:func:`contradiction_question`) instead of
applied. Where the words are unclear (a direction both asked and refused, two directions that
cannot each be given to the steps they name, "as fast as", "fast enough", "faster than step 2", a
description of what the plan does), it says nothing.

It lives in its own module, not in ``coverage.py``, because every string literal of
``coverage.py`` is part of the reader's vocabulary (``spelling.grammar_words``/``class_words``):
the check's words there would change what the reader knows and corrects.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum
from types import MappingProxyType

from replan.bt.model import STIFFNESS_LEVELS
from replan.bt.payload import SemanticLabel

from ..backend import Question
from .coverage import Target
from .stepnames import named_numbers


class Aspect(StrEnum):
    """What a direction word of a request is about (:func:`contradicted`)."""

    TIME = "time"
    TILT = "tilt"
    CONTACT = "contact"
    HEIGHT = "height"
    STIFFNESS = "stiffness"
    AMOUNT = "amount"


_DIRECTION_NAMES: Mapping[Aspect, tuple[str, str]] = MappingProxyType({
    Aspect.TIME: ("slower", "faster"), Aspect.TILT: ("more tilt", "less tilt"),
    Aspect.CONTACT: ("touching", "above, not touching"), Aspect.HEIGHT: ("lower", "higher"),
    Aspect.STIFFNESS: ("stiffer", "softer"),
    Aspect.AMOUNT: ("more water", "less water")})
"""How each aspect's two directions (+1, -1) are said in a question."""

_CUE_WORDS: tuple[tuple[str, Aspect, int], ...] = (
    # compounds first: "less quick" is slower, "less steep" tilts less
    (r"less (?:fast|quick\w*|rapid\w*|hurried)|more (?:time|slowly)|take (?:its|their|your|more|a bit more) time|"
     r"slow\w*|longer", Aspect.TIME, 1),
    (r"less (?:slow\w*|time)|speed (?:\w+ ){0,3}?up|hurry|fast\w*|quick\w*|rapid\w*|shorter|hurried", Aspect.TIME, -1),
    (r"less (?:steep\w*|deep\w*|far)|(?:tilt|tip|lean)\w* (?:(?:it|the jug|step \d+|on step \d+|a bit|a little|"
     r"slightly|much|there) ){0,2}less|less (?:of a )?(?:tilt|tip|angle)|flatter|shallower", Aspect.TILT, -1),
    (r"(?:tilt|tip|lean)\w* (?:(?:it|the jug|step \d+|on step \d+|a bit|a little|slightly|much|there) ){0,2}"
     r"(?:more|further|farther|deeper)|more (?:of a )?(?:tilt|tip|angle)|further|farther|steeper|deeper|"
     r"(?<=too |.so |hat |.as )far", Aspect.TILT, 1),
    (r"(?:touch|touches|touching)(?! (?:it|them|this|that|steps?|anything|any|the (?:first|last|other|others|rest|"
     r"remaining|\w+ (?:step|one|move)))\b)|(?:press|presses|pressing)(?! (?:too |so |very |that |a bit |more )?"
     r"(?:hard\w*|soft\w*|gentl\w*|firm\w*|light\w*))|in contact|contact|below", Aspect.CONTACT, 1),
    (r"above|hover|hovering|float|floating|off (?:the|of)", Aspect.CONTACT, -1),
    (r"lower(?!(?: the| its)? (?:stiffness|speed|tilt|angle|amount|time)| (?:left|right|corner|edge|side|half|part|"
     r"rim|end|one|step)\b)|lowered|lowering|(?:go|move|come|push|press) "
     r"down", Aspect.HEIGHT, 1),
    (r"lift\w*|raise\w*", Aspect.HEIGHT, -1),
    (r"stiff|stiffer|stiffly|stiffen|firm|firmer|firmly|rigid|rigidly|harder", Aspect.STIFFNESS, 1),
    (r"soft|softer|softly|soften|gentle|gentler|gently|compliant|looser|loose|floppy|limp", Aspect.STIFFNESS, -1),
    (r"pour (?:a (?:bit|little|lot) |a little bit |much |some )?more(?! \w+ly\b)|more (?:water|liquid|in (?:the|it))|"
     r"fuller|(?<=until |.till )(?:it is |the glass is )?(?:nearly |almost )?(?:overflow\w*|full|"
     r"at the brim)|"
     r"(?<=to )the brim|(?<=too |.so )much|(?<=too |.so )little", Aspect.AMOUNT, 1),
    (r"pour (?:a (?:bit|little|lot) |a little bit |much |some )?less(?! \w+ly\b)|less (?:water|liquid|in (?:the|it))|"
     r"emptier", Aspect.AMOUNT, -1),
)
"""The guard's own direction words, each with its aspect and direction (+1 slower / tilted further /
touching / stiffer / more water). Deliberately not the reader's vocabulary (``words.SLOWER`` ...):
the check is independent of the reading it checks, so it reads only the plain words. A word here
names a direction; what is around it (:func:`_cues`) says whether that direction is wished, the
current state complained about, refused or unclear."""
_CUE = re.compile("|".join(rf"(?P<c{i}>\b(?:{p})\b)" for i, (p, _, _) in enumerate(_CUE_WORDS)))
_DIRECTION_PARTS = re.compile(r"[,;:!?]|\.(?!\d)|->|\b(?:but|and then|then|whereas|while|though)\b"
                              r"| and (?=(?:make |have |let |the |also )?(?:steps?|s) ?\d)")
"""Where a negation's or a complaint's scope ends, and where a direction said for one step ends."""
_REPAIR_WORDS = re.compile(r"\b(?:no wait|wait no|wait|i mean|i meant|or rather|sorry|oops|scratch that|no no)\b|"
                           r"(?:^|, )no\s*,")
"""A self-repair: what follows replaces what was said before it, in the aspects it says again."""
_NEGATION = re.compile(r"\b(?:not|never|no|no longer|without|instead of|rather than|stop|stops|avoid|avoiding|"
                       r"quit|no more|do not want|nor)\b")
_DEGREE = re.compile(r"\b(?:too|so|(?:not|quite|be|is|are|was|were) that|overly|half as|not as|less)"
                     r"(?: (?:much|very|really|quite|a bit|a little|way|far))? $")
"""A degree right before a direction word ("too fast", "so stiff", "not that far", "half as fast",
"less gentle"): the wish is the other way."""
_COPULA = re.compile(r"\b(?:is|are|was|were|seems?|looks?|feels?|goes|moves|runs|gets|comes|sounds?)"
                     r"(?: \w+){0,2} $")
"""A direction word said of the plan as it is ("it is slow", "step 2 feels rushed"): a complaint."""
_MODAL = re.compile(r"\b(?:it|they|you|this|that|step \d+) (?:\w+ )?"
                    r"(?:should|must|has to|have to|needs? to|ought to)\b")
"""A new subject and modal ("... it should just touch"): a wish of its own, out of an earlier negation's scope."""
_COMPARED = re.compile(r"^(?:more|less) |(?:er|ier)$|^(?:further|farther)$")
"""A comparative said after a copula ("step 1 is more quick", "it goes faster"): a learner's wish as often
as a description of the plan, so no clear direction (a plain adjective, "it is slow", is a complaint)."""
_WISHED = re.compile(r"\b(?:should|must|could|can|would|will|want|wish|like|need\w*|make|has to|have to|"
                     r"had better|please|pls|until|till|so that|to be|be|if|when|let|try|prefer)\b")
_UNCLEAR_AFTER = re.compile(r"^ ?(?:(?:enough|as)\b|than (?!(?:now|before|currently|it is|it was|that|this|"
                            r"usual|at the moment|right now)\b))")
_UNCLEAR_BEFORE = re.compile(r"\b(?:as|keeps?|kept|keeping|same|equally)(?: \w+)? $")
_DOES = re.compile(r"\b(?:it|this|that|he|she|the (?:\w+ )?(?:sponge|jug|robot|arm|gripper|motion|movement|move|"
                   r"pour|tilt|step)|step \d+)(?: (?:just|only|always|still|never|even|really|barely|hardly|"
                   r"sort of|kind of))* (?!(?:is|was|has|does|goes|moves|runs|seems|feels|looks|gets|comes|sounds)\b)"
                   r"[a-z]+[^s\W]s\b")
"""A subject and a verb in the present ("it just waves above the tray", "the sponge never makes
contact"): what the plan does now, said about it; a direction word after it is no clear wish."""
_DESCRIBED = re.compile(r"^(?:touches|touched|presses|pressed|lifts|lifted|hovers|hovered|floats|floated|"
                        r"tilts|tilted|tips|tipped|raised|overflowed|overflows)$")
"""A direction verb in a tense that describes what the plan does ("it touches the tray"): no wish."""
_PURPOSE = re.compile(r"\b(?:so|so that|until|till|such that)(?: it| the \w+| step \d+| they)?(?: is| are| be| gets)?"
                      r"(?: just| only| barely| lightly| nearly| almost)? $")
"""A state said as the aim of a move ("lift it so it only touches", "lower it until it touches"): a wish."""
_TARGETED = re.compile(r"^(?: \w+){0,4}? (?:onto|on to|into|until|till|so|down to|to touch|to the)\b")
"""A move said with where it ends ("lower all that is left onto the tray", "raise it so it touches"): the
state it ends in decides, not the way it moves."""
_NEGATIVE_QUESTION = re.compile(r"\b(would|could|should|can|will|does|do|is|are) not (it|you|we|the \w+)\b")
"""A wish asked as a negative question ("would not it be better if it went slower", "could not it go
slower"): the 'not' asks, it refuses nothing."""
_VERY = re.compile(r"\b(?:very|really|super|quite|extremely|pretty|rather|kind of|sort of|terribly|awfully) $")
"""A plain adjective after an intensifier with no wish ("..., very slow everywhere"): a complaint said
without its verb, whose remedy the words leave open to this check."""
_STATE_DENIED = re.compile(r"\b(?:it|you|this|that|he|she|they|(?:the (?:\w+ )?)?(?:sponge|jug|robot|arm|gripper|tool)|"
                           r"step \d+)(?: (?:just|only|still|really|even))? (?:does not|do not|did not|is not|are not|"
                           r"was not|never|is never|will not|can not)\b")
"""A subject and a negated verb ("it does not touch", "the sponge is not touching", "you never touch"):
a complaint of what the plan does, not a refusal."""
_ENOUGH_NOT = re.compile(r"\b(?:not|never|isn't|is not)\b")


@dataclass(frozen=True)
class DirectionCue:
    """One direction the request's words ask for (or refuse) in an aspect, with the steps its part names."""

    aspect: Aspect
    direction: int
    """+1 or -1 (:data:`_DIRECTION_NAMES`)."""
    refused: bool
    """Said under a negation ("not faster", "rather than touching"): the request does not want it."""
    steps: tuple[int, ...]
    said: str


def _kind(m: re.Match[str]) -> tuple[Aspect, int]:
    """The aspect and direction of a match of ``_CUE``."""
    _, aspect, direction = _CUE_WORDS[int(next(k for k, v in m.groupdict().items() if v is not None)[1:])]
    return aspect, direction


def _cues(text: str, tilted: bool, pouring: bool) -> list[DirectionCue]:
    """The direction cues of a normalised request, after its self-repairs; cues whose scope is unclear
    ("as fast as", "fast enough", "faster than step 2", "keeps touching") are left out."""
    segments = _REPAIR_WORDS.split(text)
    out: list[DirectionCue] = []
    for segment in segments:
        found: list[DirectionCue] = []
        for part in _DIRECTION_PARTS.split(segment):
            steps = named_numbers(part)
            for m in _CUE.finditer(part):
                aspect, direction = _kind(m)
                head, tail = part[:m.start()], part[m.end():]
                if (aspect is Aspect.TILT and not tilted) or (aspect is Aspect.AMOUNT and not pouring) or \
                        (_DESCRIBED.match(m.group(0)) and not _PURPOSE.search(head)):
                    continue
                enough = tail.lstrip().startswith("enough")
                if _UNCLEAR_AFTER.match(tail) and not (enough and _ENOUGH_NOT.search(head)):
                    continue  # "as fast as step 2", "fast enough", "faster than step 4": no direction said
                if _UNCLEAR_BEFORE.search(head) or (_DOES.search(head) and not _WISHED.search(head) and
                                                    not _DEGREE.search(head)):
                    continue  # "keep touching", "it keeps touching", "it just waves above": a wish or a complaint
                if (aspect is Aspect.HEIGHT and _TARGETED.match(tail)) or (
                        _STATE_DENIED.search(head) and not _WISHED.search(head)):
                    continue  # "lower it onto the tray"; "it does not touch the tray"
                if _VERY.search(head) and not _WISHED.search(head) and not _COPULA.search(head) and \
                        not _COMPARED.search(m.group(0)):
                    continue  # "..., very slow everywhere": a complaint without its verb
                earlier = [c.end() for c in _CUE.finditer(head) if _kind(c)[1] != direction]  # "never lift it off"
                scope = head[earlier[-1]:] if earlier else head  # a negation before another cue is that cue's
                denial = list(_NEGATION.finditer(scope))
                negated = bool(denial) and not _MODAL.search(scope[denial[-1].end():])  # "... not go under it, it
                # should just touch": a new modal after the negation starts a wish of its own (a transcript's comma)
                if enough:
                    found.append(DirectionCue(aspect, direction, False, steps, m.group(0)))
                elif _DEGREE.search(head) and not m.group(0).startswith(("more", "less")):  # "too fast": the other way
                    found.append(DirectionCue(aspect, -direction, False, steps, m.group(0)))
                elif negated and m.group(0) == "below":
                    continue  # "on the tray rather than below it": a depth refused, not the contact
                elif negated:
                    found.append(DirectionCue(aspect, direction, True, steps, m.group(0)))
                elif _COPULA.search(head) and not _WISHED.search(head) and not _PURPOSE.search(head):  # "it is slow"
                    if _COMPARED.search(m.group(0)) or aspect in (Aspect.CONTACT, Aspect.HEIGHT):
                        continue  # "step 1 is more quick", "step 4 is touching the tray": a wish as often as not
                    found.append(DirectionCue(aspect, -direction, False, steps, m.group(0)))
                else:
                    found.append(DirectionCue(aspect, direction, False, steps, m.group(0)))
        again = {c.aspect for c in found}
        out = [c for c in out if c.aspect not in again] + found  # "faster no wait slower": slower
    return out


@dataclass(frozen=True)
class Contradiction:
    """An aspect the edits changed against the direction the request's own words ask for."""

    aspect: Aspect
    asked: int
    """The direction said (+1/-1, :data:`_DIRECTION_NAMES`)."""
    steps: tuple[int, ...]
    """The steps (of the plan before the request) changed the other way; empty for the whole trajectory."""
    both: bool = False
    """The edits changed the aspect both ways where the request said one."""

    def describe(self) -> str:
        said, other = _DIRECTION_NAMES[self.aspect][::self.asked]
        where = f" ({', '.join(f'step {k}' for k in self.steps)})" if self.steps else ""
        how = f"both {said} and {other}" if self.both else other
        return f"your words ask for {said}, and my reading gives {how}{where}"


_HEIGHTS = ("below", "touching", "above")


def _changes(before: Sequence[tuple[Target, float]], after: Sequence[tuple[Target, float]],
             origin: Sequence[int | None], stiffness: tuple[str, str]) -> dict[Aspect, dict[int, int]]:
    """Per aspect, the direction each step (of the plan before) was changed in; step 0 stands for the
    trajectory as a whole (stiffness, a new deeper tilt)."""
    out: dict[Aspect, dict[int, int]] = {a: {} for a in Aspect}
    deepest = max((abs(t.angle_deg) for t, _ in before if isinstance(t, SemanticLabel) and t.axis == "tilting"),
                  default=0)
    for (lab, dur), o in zip(after, origin, strict=True):
        if o is None:
            if isinstance(lab, SemanticLabel) and lab.axis == "tilting" and abs(lab.angle_deg) > deepest:
                out[Aspect.TILT][0] = out[Aspect.AMOUNT][0] = 1  # a new step tilted beyond every one before
            continue
        old, was = before[o - 1]
        if abs(dur - was) > 1e-6:
            out[Aspect.TIME][o] = 1 if dur > was else -1
        if not isinstance(lab, SemanticLabel) or not isinstance(old, SemanticLabel):
            continue
        if lab.vertical != old.vertical:  # the state it ends in, and which way it moves
            out[Aspect.CONTACT][o] = -1 if lab.vertical == "above" else 1
            out[Aspect.HEIGHT][o] = 1 if _HEIGHTS.index(lab.vertical) < _HEIGHTS.index(old.vertical) else -1
        if lab.axis == old.axis == "tilting" and lab.ip == old.ip and abs(lab.angle_deg) != abs(old.angle_deg):
            out[Aspect.TILT][o] = out[Aspect.AMOUNT][o] = 1 if abs(lab.angle_deg) > abs(old.angle_deg) else -1
    was, now = (STIFFNESS_LEVELS.index(level) for level in stiffness)
    if now != was:
        out[Aspect.STIFFNESS][0] = 1 if now > was else -1
    return out


def contradicted(text: str, before: Sequence[tuple[Target, float]], after: Sequence[tuple[Target, float]],
                 origin: Sequence[int | None], stiffness: tuple[str, str],
                 pouring: bool = False) -> tuple[Contradiction, ...]:
    """The second guard after the edits, independent of the reading: the aspects in which the edits
    went only against every direction the normalised request ``text`` asks for (or against one it
    refuses, "not faster", and asks none), or both ways where it asked one. ``before``/``after``/
    ``origin`` as for :func:`unmet`; ``stiffness``: the trajectory's stiffness level before and
    after. Says nothing where the words are unclear: a direction both asked and refused, or two
    directions said in one aspect that cannot each be given to the steps they name."""
    tilted = any(isinstance(t, SemanticLabel) and t.axis == "tilting" and t.angle_deg for t, _ in before)
    cues = _cues(_NEGATIVE_QUESTION.sub(r"\1 \2", text), tilted, pouring)
    if not cues:
        return ()
    changes = _changes(before, after, origin, stiffness)
    out: list[Contradiction] = []
    for aspect in Aspect:
        done = changes[aspect]
        said = [c for c in cues if c.aspect is aspect]
        if not done or not said:
            continue
        asked = {c.direction for c in said if not c.refused}
        refused = {c.direction for c in said if c.refused}
        if asked & refused:
            continue  # "not touching, it must touch": unclear
        ways = set(done.values())
        if len(asked) == 1 or (not asked and len(refused) == 1):
            want = next(iter(asked)) if asked else -next(iter(refused))
            if ways == {-want}:
                out.append(Contradiction(aspect, want, tuple(sorted(k for k in done if k))))
            elif ways == {1, -1} and asked and aspect is not Aspect.AMOUNT and not any(c.steps for c in said):
                # "make it slower" with a step made faster (a wish said for steps may have a second one the
                # words here do not know: "give step 2 more time and take some away from step 3")
                out.append(Contradiction(aspect, want, tuple(sorted(k for k, v in done.items() if k and v != want)),
                                         both=True))
            continue
        if aspect in (Aspect.STIFFNESS, Aspect.AMOUNT) or any(not c.steps for c in said if not c.refused):
            continue  # two directions, not each given to steps: unclear
        per: dict[int, set[int]] = {}
        for c in said:
            if not c.refused:
                for k in c.steps:
                    per.setdefault(k, set()).add(c.direction)
        against = tuple(sorted(k for k, ds in per.items() if len(ds) == 1 and done.get(k) == -next(iter(ds))))
        if against:
            out.append(Contradiction(aspect, per[against[0]].pop(), against))
    return tuple(out)


def _said_steps(steps: tuple[int, ...]) -> str:
    return "it" if not steps else f"step {steps[0]}" if len(steps) == 1 else \
        f"steps {', '.join(map(str, steps[:-1]))} and {steps[-1]}"


def direction_alternative(c: Contradiction, reference: str) -> str:
    """The request the contradiction's direction says, in words the reader applies as they stand."""
    who = _said_steps(c.steps)
    if c.aspect is Aspect.TIME:
        return f"make {who} {'slower' if c.asked > 0 else 'faster'}"
    if c.aspect is Aspect.TILT:
        return f"tilt {who} {'further' if c.asked > 0 else 'less'}"
    if c.aspect is Aspect.CONTACT:
        return f"{who} should {'touch' if c.asked > 0 else 'be above'} the {reference}"
    if c.aspect is Aspect.HEIGHT:
        return f"move {who} {'down' if c.asked > 0 else 'up'}"
    if c.aspect is Aspect.STIFFNESS:
        return "make it stiffer" if c.asked > 0 else "make it softer"
    return "pour more" if c.asked > 0 else "pour less"


def contradiction_question(request: str, crossed: Sequence[Contradiction], understood: Sequence[str],
                           applied: str | None, reference: str) -> Question:
    """Ask instead of applying a reading that goes against the request's direction: what was read,
    why it is in doubt, and as alternatives the reading as it was and the direction said."""
    why = "; ".join(c.describe() for c in crossed)
    alternatives = tuple(dict.fromkeys(a for a in (*(direction_alternative(c, reference) for c in crossed), applied)
                                       if a))
    return Question(f"I read '{request.strip()[:120]}' as: {'; '.join(understood) or 'a change'}. But {why}. "
                    "Which did you mean?", tuple(understood), (), alternatives)


__all__ = ["Aspect", "Contradiction", "DirectionCue", "contradicted", "contradiction_question", "direction_alternative"]
