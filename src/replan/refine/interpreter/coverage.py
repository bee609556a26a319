"""Coverage of a reading: which words of a clause the reading explained, and which it did not.

Every word left over by the clause reader (``Clause.rest``) gets a :class:`WordClass`. Function
words, politeness, the setting ("task", "video", "robot") and the plan's own objects need no
explanation. A word of the reader's vocabulary (a number, a step noun, a point, a vertical,
rotation, speed, stiffness or amount word) is explained only when the slot it feeds was filled by
the reading of its clause; otherwise the reading missed something the person said and must ask.
Words outside every vocabulary ("tall", "application") are reported with the result: they
carry no instruction the plan could follow.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import StrEnum
from types import MappingProxyType

from replan.bt.payload import NumericPose, SemanticLabel

from . import negation, words
from .grammar import Clause
from .lexicon import DIRECTIONS, Lexicon
from .stepnames import STEP_HEADS, named_numbers, step_mentions
from .units import SECOND_WORDS

Target = SemanticLabel | NumericPose
"""A step's target, as a trajectory holds it."""


class WordClass(StrEnum):
    FUNCTION = "function"
    CONTEXT = "context"
    OBJECT = "object"
    NUMBER = "number"
    STEP = "step"
    POINT = "point"
    VERTICAL = "vertical"
    ROTATION = "rotation"
    SPEED = "speed"
    STIFFNESS = "stiffness"
    AMOUNT = "amount"
    ACTION = "action"
    OPERATOR = "operator"
    """A scope operator (:data:`OPERATORS`): explained only by a rule that read it."""
    UNKNOWN = "unknown"


FUNCTION_WORDS = frozenset("""
a an the this that these those it its it is they them their there here i me my we us our you your he she
his her him and or but so then than also too as of to in on at by for from with into onto over about
up down out off is are was were be been being am do does did done have has had will would shall should
can could may might must need needs needed want wants wanted like likes would please kindly thanks thank
ok okay yes well now just really actually maybe perhaps think thought mind appreciate hello hi hey sorry
if when while which what who whose how where all some any each every both either neither one ones
very quite rather bit little lot lots way much more less not no never only even still again already
let lets make makes made get gets got keep keeps kept go goes went going come comes came give gives
um uh er erm hmm like you know mean basically so yeah right alright first second wrong correct fine
good great perfect same other another something anything everything nothing thing things time
after before behind between past next beyond through until till once onwards forward forwards back
whatever whichever whoever somewhere anywhere others via toward towards
ugh meh argh sigh welp geez jeez gosh oh honestly frankly seriously literally
""".split())  # noqa: SIM905 (a word list reads best as text)
"""Words that carry no instruction by themselves (articles, pronouns, auxiliaries, fillers)."""

CONTEXT_WORDS = frozenset("""
robot arm plan task video demonstration demo application program movement movements motion motions
trajectory path sequence order job work action actions gripper hand people person user experiment
water liquid
""".split())  # noqa: SIM905
"""Words about the setting: they name the plan, the situation or the task's material ("pour the
water"), not a change to it. How much water is said by other words (more, less, full, empty)."""

_NUMBER = re.compile(r"^-?\d+(?:\.\d+)?$")
_STEP = re.compile(r"^(?:steps?|poses?|points?|waypoints?|positions?|stages?)$")
_SPEED = re.compile(rf"^(?:{words.SLOWER}|{words.FASTER}|{SECOND_WORDS}|minutes?|mins?|speed|duration|"
                    r"quick|quickly|slow|slowly|fast|faster|slower)$".replace(r"\b", ""))
_ROTATION = re.compile(rf"^(?:{words.ROTATION_WORD}|deg|degrees?|rotations?|angles?)$")
_STIFF = re.compile(r"^(?:stiff\w*|soft\w*|complian\w*|rigid\w*|firm\w*|gentl\w*|impedance|force|pressure|"
                    r"press\w*|hard(?!ly\b)\w*)$")  # "hardly" is a degree, not a hardness
_AMOUNT = re.compile(r"^(?:fill\w*|full\w*|empty\w*|overflow\w*|spill\w*|brim|amount|volume|"
                     r"quantity|glassful|drink\w*)$")


def word_class(word: str, lex: Lexicon, plan_objects: frozenset[str], everything: bool = True) -> WordClass:
    """The class of one normalised word of a clause. ``everything``: a word written anywhere in the
    reader's patterns counts as known (an action); without it only the word classes above count (the
    scope check asks whether a noun names something the plan has, not whether a pattern mentions it)."""
    if word in OPERATORS:
        return WordClass.OPERATOR
    if word in FUNCTION_WORDS or len(word) <= 1 or not re.search(r"[a-z0-9]", word) or re.fullmatch(r"\d+nd", word):
        return WordClass.FUNCTION
    if word in plan_objects:
        return WordClass.OBJECT
    if word in CONTEXT_WORDS:
        return WordClass.CONTEXT
    if _NUMBER.match(word):
        return WordClass.NUMBER
    if _STEP.match(word):
        return WordClass.STEP
    if word in lex.vocab or word in DIRECTIONS:
        return WordClass.POINT
    if re.fullmatch(words.VERTICAL_ANY, word) or word in ("height", "heights"):
        return WordClass.VERTICAL
    if _ROTATION.match(word):
        return WordClass.ROTATION
    if _SPEED.match(word):
        return WordClass.SPEED
    if _STIFF.match(word):
        return WordClass.STIFFNESS
    if _AMOUNT.match(word):
        return WordClass.AMOUNT
    if any(re.fullmatch(p.replace(r"\b", ""), word) for p in words.ACTIONS.values()):
        return WordClass.ACTION
    if not everything:
        from .spelling import class_words

        return WordClass.ACTION if word in class_words() else WordClass.UNKNOWN
    from .spelling import grammar_words  # the reader's whole vocabulary (spelling imports this module)

    if word in grammar_words():
        return WordClass.ACTION
    return WordClass.UNKNOWN


@dataclass(frozen=True)
class Coverage:
    """What one clause's reading left unexplained."""

    clause: str
    missed: tuple[str, ...]
    """Words of the reader's vocabulary that no filled slot explains: the reading missed them."""
    unknown: tuple[str, ...]
    """Words outside every vocabulary: reported, never acted upon."""
    operators: tuple[OperatorWord, ...] = ()
    """The scope operators no rule read (:func:`unread_operators`); their words are in ``missed``."""


def filled(c: Clause, amount: bool) -> set[WordClass]:
    """The word classes a clause's reading explains (the slots it filled)."""
    out = {WordClass.FUNCTION, WordClass.CONTEXT, WordClass.OBJECT, WordClass.ACTION}
    if c.steps or c.position is not None:
        out |= {WordClass.STEP, WordClass.NUMBER}
    if c.ips or c.regions or c.whole:
        out.add(WordClass.POINT)
    if c.vertical is not None or c.old_vertical is not None or c.avoid_contact:
        out.add(WordClass.VERTICAL)
    if c.angle is not None or c.axis is not None:
        out |= {WordClass.ROTATION, WordClass.NUMBER}
    if c.duration_s is not None or c.scale is not None or c.total_s is not None or c.delta_s is not None:
        out |= {WordClass.SPEED, WordClass.NUMBER}
    if c.same_as is not None:
        out |= {WordClass.ROTATION, WordClass.VERTICAL, WordClass.POINT, WordClass.SPEED, WordClass.NUMBER}
    if c.stiffness is not None or c.stiffness_delta:
        out.add(WordClass.STIFFNESS)
    if c.times is not None or c.extra_times is not None:
        out.add(WordClass.NUMBER)
    if amount:
        out |= {WordClass.AMOUNT, WordClass.SPEED, WordClass.NUMBER}
    return out


_KEPT = re.compile(r"\b(?:do not|never|without|no need to) (?:change|changing|touch|touching|alter|altering|"
                   r"modify|modifying|move|moving|rotate|rotating|tilt|tilting|turn|turning)\w* (?:the |any |its )?"
                   r"(\w+)")
_ROTATION_DEGREE = re.compile(rf"\b{words.ROTATION_WORD}\w* (?:it |the \w+ |step \d+ )?"
                              r"(?:so |too |that |very |as |quite )?(hard|far|much)\b")
"""'hard' / 'far' after a rotation verb ("do not tilt so hard") is how far it turns, not a stiffness."""
_COUNT = re.compile(r"\b(?:\d+|a|an|another|new|more|extra|additional) (?:new |more |extra )?(?:steps?|poses?|"
                    r"points?|waypoints?)\b")


_PLACE_HEADS = (*STEP_HEADS, "between", "after", "before")
"""Words before numbers that name steps, not values: "step 2", and "between 2 and 3", "after 2"."""


def _without_step_numbers(text: str) -> str:
    """``text`` with the step numbers it says blanked out: the numbers left are values."""
    for m in reversed(step_mentions(text, _PLACE_HEADS)):
        text = text[:m.start] + " " + text[m.end:]
    return re.sub(r"\bposition \d+\b", " ", text)  # "a new step at position 5": a place in the order


_OLD_VALUE = re.compile(r"(?:\bnot|\binstead of|\brather than|\bfrom|\bno longer|\bnot at|\bnot to)\s*$")
"""Before a value: the value said is the old one ("90 deg on step 2, not 45"), which the new one
replaces; it competes with nothing."""
_NOT_ANGLE = re.compile(rf"^ ?(?:{SECOND_WORDS}|min|mins|minutes?|times|ml|cl|l|%|percent)\b")


def competing(c: Clause) -> tuple[str, ...]:
    """Values of one kind said twice, differently, in one clause that has one slot for that kind
    ("tilt steps 2 and 3 to -30 and -80": two angles; "make it slower and faster"). One slot cannot
    explain both: the second value is returned as missed, so the reading asks instead of giving
    both steps the first value."""
    out: list[str] = []
    text = f" {c.text} "
    if c.scale is not None:
        complaint = r"\b(?:super|extremely|incredibly|painfully|terribly|awfully|pretty|quite|way|so|really|very|too) "
        text = re.sub(complaint + r"slow(?:ly)?\b(?! down)", "faster", text)  # complaints ask for the other way
        text = re.sub(complaint + r"(?:fast|quick)(?:ly)?\b(?! up)", "slower", text)
        slower = list(re.finditer(words.SLOWER, text))
        rest = text
        for m in reversed(slower):
            rest = rest[:m.start()] + " " * (m.end() - m.start()) + rest[m.end():]
        faster = list(re.finditer(words.FASTER, rest))
        if slower and faster and not re.search(r"\b(?:not|no|never|instead|rather|than)\b", text):
            out.append(faster[0].group(0).strip())
    # "first tilt shallower, second one deeper": two tilt directions, one slot for a direction
    deeper = re.search(r"\b(?:deeper|steeper|further|farther)\b", text)
    shallower = re.search(r"\b(?:shallower|flatter|less (?:deep|steep|far))\b", text)
    if deeper and shallower and not re.search(r"\b(?:not|no|never|instead|rather|than)\b", text):
        out.append(max(deeper, shallower, key=lambda m: m.start()).group(0))
    if c.angle is not None and not c.angle.none:
        bare = _without_step_numbers(text)
        values = [m.group(1) for m in re.finditer(r"(?<![\w.])(-?\d+(?:\.\d+)?)(?![\w.])", bare)
                  if not _NOT_ANGLE.match(bare[m.end():]) and not _OLD_VALUE.search(bare[:m.start()])]
        if len(set(values)) > 1 and not re.search(r"\bfrom -?\d", bare):
            out.extend(v for v in dict.fromkeys(values) if abs(int(float(v))) != abs(c.angle.value_deg))
    return tuple(out)


def coverage(c: Clause, lex: Lexicon, plan_objects: frozenset[str], amount: bool,
             inserted: bool = False, amount_read: bool | None = None) -> Coverage:
    """The words of ``c`` its reading did not explain. ``inserted``: the clause added target poses
    (which explains a count of new steps: "add 2 steps reaching ..."). ``amount``: the clause says
    a poured amount; ``amount_read``: the planner read it (default: ``amount``), and with it the
    clause's negations, contrasts and complaints."""
    ok = filled(c, amount)
    kept = {m.group(1) for m in _KEPT.finditer(c.text)}  # "do not change the angles": kept, explained
    if c.angle is not None:  # "do not tilt so hard": the degree of the rotation, not a stiffness
        kept |= {m.group(1) for m in _ROTATION_DEGREE.finditer(c.text)}
    if inserted and _COUNT.search(c.text):
        ok |= {WordClass.STEP, WordClass.NUMBER}
    missed: list[str] = []
    unknown: list[str] = []
    for w in re.findall(r"[a-z0-9.\-]+", c.rest):
        w = w.strip(".")
        if not w:
            continue
        kind = word_class(w, lex, plan_objects)
        if kind in ok or w in kept or kind is WordClass.OPERATOR:  # operators: read as phrases, below
            continue
        (unknown if kind is WordClass.UNKNOWN else missed).append(w)
    missed.extend(competing(c))
    operators = unread_operators(c, lex, plan_objects, amount if amount_read is None else amount_read, inserted)
    missed.extend(op.text for op in operators)
    return Coverage(c.text, tuple(dict.fromkeys(missed)), tuple(dict.fromkeys(unknown)), operators)


# --------------------------------------------------------------------------- scope operators

class Operator(StrEnum):
    """Words that change the meaning of the words around them (their scope). Left unread by the
    clause reader, they make a reading unsure: the rest of the clause may say the opposite of
    what it seems to ("not that stiff", "stiffer no wait softer", "an extra 750 ms")."""

    NEGATION = "negation"
    CONTRAST = "contrast"
    REPAIR = "self-repair"
    INCREMENT = "increment"
    COMPARISON = "comparison"

    @property
    def means(self) -> str:
        """What the word does, in words a person understands (for the question)."""
        return _OPERATOR_MEANS[self]


_OPERATOR_MEANS = {
    Operator.NEGATION: "a negation, which can turn the wish around",
    Operator.CONTRAST: "a contrast or an exception, which can take something back",
    Operator.REPAIR: "a correction of what was said before it",
    Operator.INCREMENT: "an addition to what is there, not a new value",
    Operator.COMPARISON: "a comparison, which can ask for less of what it names",
}

OPERATORS: Mapping[str, Operator] = MappingProxyType({
    # negation ("n't" is "not" once normalised: "isn't" -> "is not")
    "not": Operator.NEGATION, "never": Operator.NEGATION, "no": Operator.NEGATION, "nor": Operator.NEGATION,
    "no longer": Operator.NEGATION,
    # contrast and exception
    "but": Operator.CONTRAST, "instead": Operator.CONTRAST, "instead of": Operator.CONTRAST,
    "rather": Operator.CONTRAST, "rather than": Operator.CONTRAST, "except": Operator.CONTRAST,
    "only": Operator.CONTRAST,
    # self-repair
    "no wait": Operator.REPAIR, "wait no": Operator.REPAIR, "i mean": Operator.REPAIR, "i meant": Operator.REPAIR,
    "or rather": Operator.REPAIR, "sorry": Operator.REPAIR, "actually": Operator.REPAIR,
    "scratch that": Operator.REPAIR,
    # increments and operators
    "extra": Operator.INCREMENT, "another": Operator.INCREMENT, "additional": Operator.INCREMENT,
    "-=": Operator.INCREMENT, "+=": Operator.INCREMENT,
    # comparison
    "too": Operator.COMPARISON, "than": Operator.COMPARISON,
})
"""The closed vocabulary of scope operators (the one list: the word class, the coverage check and
its tests read it; docs/interpreter.md lists it), in the normal form of ``text.normalize``. A phrase beats the words
in it ("no wait" is a repair, not a negation)."""

_OPERATOR = re.compile(r"(?<![\w=+-])(?:" + "|".join(
    re.escape(p) for p in sorted(OPERATORS, key=len, reverse=True)) + r")(?![\w=])")
_ALSO_TOO = re.compile(r"^\s*(?:$|[,;.!?]|(?:and|as well|also|please|thanks|then|but|so|if|when|while|i|it|we)\b)")
"""After "too": nothing, or a new part: the "too" of "also" ("clean the bottom too"), no comparison."""


@dataclass(frozen=True)
class OperatorWord:
    """One scope operator said in a clause."""

    text: str
    operator: Operator

    def describe(self) -> str:
        return f"'{self.text}' ({self.operator.means})"


def operator_class(word: str) -> Operator | None:
    """The operator family of one normalised word or phrase, None for any other word."""
    return OPERATORS.get(word)


def operators_in(text: str) -> tuple[OperatorWord, ...]:
    """The scope operators of a normalised text, in order ("too" only as a degree: "too stiff",
    not "the bottom too")."""
    out: list[OperatorWord] = []
    for m in _OPERATOR.finditer(text):
        if m.group(0) == "too" and _ALSO_TOO.match(text[m.end():]):
            continue
        out.append(OperatorWord(m.group(0), OPERATORS[m.group(0)]))
    return tuple(out)


_SLOTS = frozenset({WordClass.STEP, WordClass.POINT, WordClass.VERTICAL, WordClass.ROTATION, WordClass.SPEED,
                    WordClass.STIFFNESS, WordClass.AMOUNT})
"""The word classes that feed a slot of the reading (numbers feed the slot of the word they count)."""
_SCOPE_END = re.compile(r"[,;.!?]|\b(?:but|just|only|instead|and|then|so|because|since|as long as)\b")
"""Where the scope of a negation ends: a new part of the request ("do not slow it down, just ...")."""
_POLITE_IF = re.compile(r"\bif (?:it is|that is|this is) (?:not|no) (?:too much |a |any )?(?:trouble|bother|problem|"
                        r"hassle)\b|\bif you do not mind\b|\bif that is not (?:too much|asking too much)\b")
"""A conditional formula of politeness ("if it is not too much trouble", "if you do not mind"): its
negation and comparison have no scope over the request."""


def _spans(c: Clause) -> list[tuple[int, int]]:
    """The parts of a clause's text that a reader read with the operators in them: the action
    patterns of the actions the clause was read to have ("no need to go", "do not need", "rather
    than", "instead" are how a deletion or a replacement is said), the settings it keeps ("do not
    change the angles") and politeness formulas."""
    text = f" {c.text} "
    out = [m.span() for name in c.actions if name in words.ACTIONS for m in re.finditer(words.ACTIONS[name], text)]
    out += [m.span() for m in _KEPT.finditer(text)]
    out += [m.span() for m in _POLITE_IF.finditer(text)]
    return out


def _slot_words(text: str, c: Clause, lex: Lexicon, plan_objects: frozenset[str], amount: bool) -> list[str]:
    """The words of ``text`` that feed a slot the reading of ``c`` filled."""
    ok = filled(c, amount)
    return [w for w in re.findall(r"[a-z]+", text)
            if (k := word_class(w, lex, plan_objects)) in _SLOTS and k in ok]


def _classes(text: str, c: Clause, lex: Lexicon, plan_objects: frozenset[str], amount: bool) -> set[WordClass]:
    """The slot classes of the words of ``text`` whose slots the reading of ``c`` filled."""
    return {word_class(w, lex, plan_objects) for w in _slot_words(text, c, lex, plan_objects, amount)}


_SOFT_WORD = re.compile(r"\b(?:soft\w*|complian\w*|gentl\w*|loose\w*)\b")
_STIFF_WORD = re.compile(r"\b(?:stiff\w*|rigid\w*|firm\w*|hard\w*)\b")


def _against(scope: str, c: Clause) -> bool:
    """Whether the reading of ``c`` goes against a value named in a negation's scope: the negation
    was applied ("at no point should it be under the rim": above; "not so soft": stiffer; "not the
    medium stiffness, something higher": high)."""
    levels = set(re.findall(r"\b(?:low|medium|high)\b", scope))
    if levels and re.search(r"\bstiff", scope) and (
            (c.stiffness is not None and c.stiffness not in levels) or (c.stiffness is None and c.stiffness_delta)):
        return True
    verticals = {words.vertical_of(m.group(0)) for m in re.finditer(words.VERTICAL_ANY_RE, scope)}
    if verticals and c.vertical is not None and c.vertical not in verticals:
        return True
    stiffer = c.stiffness_delta > 0 or c.stiffness == "high"
    softer = c.stiffness_delta < 0 or c.stiffness == "low"
    if (_SOFT_WORD.search(scope) and stiffer and not _STIFF_WORD.search(scope)) or (
            _STIFF_WORD.search(scope) and softer and not _SOFT_WORD.search(scope)):
        return True
    if c.scale is not None:
        slow, fast = re.search(words.SLOWER, f" {scope} "), re.search(words.FASTER, f" {scope} ")
        return bool((slow and not fast and c.scale < 1) or (fast and not slow and c.scale > 1))
    return False


def operator_applied(op: OperatorWord, at: int, c: Clause, lex: Lexicon, plan_objects: frozenset[str],
                     amount: bool = False, inserted: bool = False) -> bool:
    """Whether the reading of ``c`` applied the operator ``op`` that it left unread at character
    ``at`` of ``c.text`` (the clause reader did not consume it, yet a reader that works on the
    clause's text may have, or the filled slots show it):

    - inside a part a reader read as a whole (:func:`_spans`), or in a clause whose poured amount was
      read (the amount reader reads negation, contrast and complaints itself: "not that much",
      "too full", "a little less than now");
    - a negation: an old value or a value to avoid (a vertical, a point, "no rotation"), a
      complaint about the speed ("not so fast": the complaint is read as the opposite wish, which
      is what the negation says), a scope (up to the next part of the request) in which no word
      feeds a filled slot ("do not slow it down, just turn step 1 to 30": nothing slowed), a
      reading that goes against the value the scope names ("at no point under the rim": above), or a
      contrastive negation, whose scope feeds only slots that words outside it feed too ("it does
      not need to turn that much, 45 is enough", "not step 1, step 2 should be slower": the
      negated value is the one replaced);
    - a contrast: a replaced point or vertical, all steps but one, an exception to what is kept
      ("do not change anything except the last step, which ..."); "instead of" / "rather than"
      before the old value (a number, a vertical word: "one second instead of two"); a bare
      "instead" of a replacement ("go to the center instead"); "only" in a clause that fills a
      slot (the reading changes only what it names);
    - a self-repair with nothing of the clause before it: it revises an earlier request as a whole
      (an "actually" before a verb is emphasis: "actually touch the tray");
    - an increment: a change of time, of a count, of stiffness or of an angle ("by"), or a step
      inserted ("add another step");
    - a comparison: "too" with no word that feeds a filled slot in the three words after it ("too
      long", "too far": the wish is said by other words, "speed it up", "do -80"); "in too much of a
      hurry" read as a wish to hurry is the complaint read the wrong way round, and asks.
    """
    text = c.text
    end = at + len(op.text)
    if any(a <= at + 1 and end + 1 <= b for a, b in _spans(c)):  # (the spans are of " text ")
        return True
    if amount and op.operator in (Operator.NEGATION, Operator.CONTRAST, Operator.COMPARISON):
        return True
    after = text[end:]
    match op.operator:
        case Operator.NEGATION:
            if c.old_vertical is not None or c.avoid_contact or (c.angle is not None and c.angle.none) or \
                    any(r.role == "old" for r in c.ips) or c.speed_complaint:
                return True
            stop = _SCOPE_END.search(after)
            scope_text = after[:stop.start()] if stop else after
            scope = _classes(scope_text, c, lex, plan_objects, amount)
            if not scope or _against(scope_text, c):
                return True
            outside = _classes(text[:at] + " " + (after[stop.start():] if stop else ""), c, lex, plan_objects, amount)
            return scope <= outside  # "not X, Y" / "Y, not X": what the negation names is replaced by what is said
        case Operator.CONTRAST:
            if c.old_vertical is not None or any(r.role == "old" for r in c.ips) or \
                    any(r.kind == "except" for r in c.steps):
                return True
            if op.text in ("except", "but") and any(m.end() <= at + 1 for m in _KEPT.finditer(f" {text} ")):
                return bool(_slot_words(after, c, lex, plan_objects, amount))  # "change nothing except step 5, ..."
            if op.text in ("instead of", "rather than"):
                old = re.match(r"\s*(?:(?:being|going|staying|the|its|it|that|a)\s+)*([a-z]+|-?\d[\d.]*)", after)
                if old is None:
                    return False
                value = _NUMBER.match(old.group(1)) is not None and (
                    c.angle is not None or c.duration_s is not None or c.total_s is not None)
                vertical = (re.fullmatch(words.VERTICAL_ANY, old.group(1)) is not None or
                            old.group(1) == "floating") and c.vertical is not None
                place = bool(c.ips) and word_class(old.group(1), lex, plan_objects) is WordClass.POINT
                same = re.match(r"\s*step (\d+)\b", after)  # "the middle one" read as the step being moved
                own = bool(c.ips) and same is not None and \
                    re.search(rf"\bstep {same.group(1)}\b", text[:at]) is not None
                return value or vertical or place or own  # "step 3 on the bottom edge instead of the middle one"
            if op.text in ("instead", "only"):  # the reading fills a slot: it changes only what it names
                return bool(filled(c, amount) & (_SLOTS | {WordClass.NUMBER})) or inserted
            return False
        case Operator.REPAIR:
            before = re.findall(r"[a-z0-9]+", text[:at])
            if all(word_class(w, lex, plan_objects) in (WordClass.FUNCTION, WordClass.CONTEXT) for w in before):
                return True
            nxt = re.match(r"\s*([a-z]+)", after)
            return op.text == "actually" and nxt is not None and "VERB" in _pos(nxt.group(1))
        case Operator.INCREMENT:
            return c.delta_s is not None or c.extra_times is not None or c.stiffness_delta != 0 or inserted or \
                (c.angle is not None and c.angle.relative)
        case Operator.COMPARISON:
            if op.text != "too":
                return False
            stop = _SCOPE_END.search(after)
            near = re.findall(r"[a-z]+", after[:stop.start()] if stop else after)[:3]  # "too big a hurry"
            return not _slot_words(" ".join(near), c, lex, plan_objects, amount)
    raise AssertionError(op)


def _pos(word: str) -> frozenset[str]:
    from .spelling import parts_of_speech  # (spelling imports this module)

    return parts_of_speech(word)


def unread_operators(c: Clause, lex: Lexicon, plan_objects: frozenset[str], amount: bool = False,
                     inserted: bool = False) -> tuple[OperatorWord, ...]:
    """The scope operators of a clause that no rule read and that its reading does not show
    applied (:func:`operator_applied`): the reading may say the opposite of the request. An
    operator the clause reader consumed is not in ``c.rest``; one it left there is looked up in
    the clause's text, where its scope is."""
    unread = [m.group(0) for m in _OPERATOR.finditer(c.rest)]  # ("too" is told apart in the text)
    out: list[OperatorWord] = []
    for m in _OPERATOR.finditer(c.text):
        op = OperatorWord(m.group(0), OPERATORS[m.group(0)])
        if op.text not in unread or (op.text == "too" and _ALSO_TOO.match(c.text[m.end():])):
            continue
        unread.remove(op.text)
        if not operator_applied(op, m.start(), c, lex, plan_objects, amount, inserted):
            out.append(op)
    return tuple(out)


def dropped_operators(normal: str, clauses: Sequence[str]) -> tuple[OperatorWord, ...]:
    """The scope operators of a normalised request that no clause kept: the split into clauses
    used them (or left them out) ("speed up step 1 but slow down the last": the "but")."""
    said = [op.text for op in operators_in(normal)]
    kept = [op.text for cl in clauses for op in operators_in(cl)]
    for t in kept:
        if t in said:
            said.remove(t)
    return tuple(OperatorWord(t, OPERATORS[t]) for t in said)


# --------------------------------------------------------------------------- the request-level guard

_SPARED = re.compile(r"\b(?:not|never|leave|leaving|left|keep|keeping|kept|alone|fine|ok|okay|good|right|"
                     r"correct|perfect|except|but not|unchanged|untouched|as (?:it is|they are)|stay|stays|"
                     r"instead of|rather than|same as|like|copy|copies|duplicate|duplicates|as|from|"
                     r"between|after|before|until|till|no wait|i mean|sorry|wait)\b")
"""A part of a request that spares the steps it names ("leave 4 alone", "step 2 is fine", "not
step 3"), uses them as a source or a place ("the same as step 2", "after step 3") or takes them
back ("step 4 no wait step 3"): its steps need no edit of their own."""
_KEEP = re.compile(r"\b(?:alone|(?:is|are|seems?|looks?) (?:fine|good|ok|okay|perfect)|unchanged|untouched|"
                   r"as (?:it is|they are)|do not (?:change|touch|alter|modify)|no wait)\b")
"""A part that keeps the steps it names ("leave 4 alone", "step 2 is fine", "do not touch step 3",
"step 4 no wait step 3"): an edit that changes one of them is a reading to ask about. ("Keep step
4 where it is" keeps a place, not the step, and "not so fast on step 2" asks for a change: neither
counts.)"""
_PARTS = re.compile(r"[,;!?]|\.(?!\d)| \b(?:but|and then|then|while|whereas)\b ")
_UNIT_VALUE = re.compile(rf"(?<![\w.])(-?\d+(?:\.\d+)?) ?({SECOND_WORDS}|deg|ml)\b")
_EACH = re.compile(r"\b(?:each|apiece|a piece|per step|every one)\b")
_COUNTED = re.compile(r"\b(?:(?:last|first|final|middle|next) )?(\d+|two|three|four|both) (?:(?:last|first|final|"
                      r"middle|other|remaining) )?(?:steps|poses|moves|ones|tilts|turns|points)\b")
_COUNT_WORDS = {"two": 2, "three": 3, "four": 4, "both": 2}


_JUDGED_AND = re.compile(r"(?:(?<=\bfine)|(?<=\bgood)|(?<=\bokay)|(?<=\bok)|(?<=\bperfect)|(?<=\balone))"
                         r" and (?=(?:the )?steps? \d)")
"""'and' after a judgement of steps, before another step ("step 2 is fine and step 4 slower")."""


@dataclass(frozen=True)
class Unmet:
    """What a request said explicitly that its edits leave out (:func:`unmet`)."""

    steps: tuple[int, ...]
    """Steps named outside every sparing part that no edit touched."""
    values: tuple[str, ...]
    """Numbers with a unit ("3 s", "30 deg") that no edit uses."""
    each: str | None = None
    """An amount said "each" that reached fewer steps than the part names."""
    kept: tuple[int, ...] = ()
    """Steps the request keeps ("step 2 is fine", "leave 4 alone") that an edit changed."""

    @property
    def missed(self) -> tuple[str, ...]:
        out = [f"step {k}" for k in self.steps] + list(self.values)
        if self.each is not None:
            out.append(self.each)
        out += [f"step {k} (kept, yet changed)" for k in self.kept]
        return tuple(out)


def named_steps(text: str) -> tuple[int, ...]:
    """The step numbers a normalised request names explicitly outside its sparing parts."""
    out: list[int] = []
    for part in _PARTS.split(text):
        if _SPARED.search(part):
            continue
        out.extend(named_numbers(part))
    return tuple(dict.fromkeys(out))


def kept_steps(text: str) -> tuple[int, ...]:
    """The step numbers a normalised request names in a part that keeps them (``_KEEP``); in "step 4
    no wait step 3" only the steps before the take-back."""
    out: list[int] = []
    for part in (q for big in _PARTS.split(text) for p in re.split(r" \band (?!(?:steps? )?\d)", big)
                 for q in re.split(_JUDGED_AND, p)):  # "step 2 is fine and step 4 slower": two parts
        if not (_KEEP.search(part) or negation.keeps(part)) or re.search(r"\b(?:except|but|only|just|instead)\b", part):
            continue
        back = re.search(r"\bno wait\b", part)
        if back is not None:
            part = part[:back.start()]  # "step 4 no wait step 3": step 4 is taken back
        out.extend(named_numbers(part))
    aspect = negation.aspect_kept(text)  # "step 2 is in the right place but it is too slow": not the step kept
    return tuple(k for k in dict.fromkeys(out) if k not in aspect)


def unmet(text: str, before: Sequence[tuple[Target, float]], after: Sequence[tuple[Target, float]],
          origin: list[int | None], whole: bool, addressed: frozenset[int] = frozenset()) -> Unmet:
    """The guard against a silent partial reading: what the normalised request ``text`` says
    explicitly that the edits leave out. ``before``/``after``: the edited trajectory's (label,
    duration) per step before and after the edits; ``origin``: the step of the plan before the
    request that each step after it comes from (None: inserted). ``whole``: an edit changed the
    trajectory as a whole (stiffness, a condition, a node): every step counts as touched.
    ``addressed``: steps (after the edits) an edit names though it may leave them as they were
    ("steps 1 to 3 should all be above the glass" where steps 1 and 3 already are)."""
    if whole:
        return Unmet((), ())
    new_labels = {str(lab) for lab, _ in after}
    touched: set[int] = {o for i, o in enumerate(origin, start=1) if i in addressed and o is not None}
    for k, (lab, dur) in enumerate(before, start=1):
        if k not in origin:
            touched.add(k)  # deleted
            continue
        i = origin.index(k)
        nxt, prev = origin[i + 1] if i + 1 < len(origin) else k + 1, origin[i - 1] if i > 0 else k - 1
        if i + 1 != k or nxt is None or prev is None or after[i] != (lab, dur) or (
                any(o is None for o in origin) and str(lab) in new_labels and origin.count(k) == 1
                and sum(str(a) == str(lab) for a, _ in after) > 1):
            touched.add(k)  # moved, next to an inserted step, changed, or copied
        elif any(str(a) == str(lab) for a, o in zip((a for a, _ in after), origin, strict=True) if o != k and
                 (o is None or before[o - 1][0] != a)):
            touched.add(k)  # the source of another step's new label ("the same as step 2")
    steps = tuple(k for k in named_steps(text) if 1 <= k <= len(before) and k not in touched)
    changed_kept = tuple(k for k in kept_steps(text) if 1 <= k <= len(before) and k in touched and
                         (k not in origin or after[origin.index(k)] != before[k - 1]))
    # values with a unit
    changed = [(before[o - 1] if o is not None else None, a) for o, a in zip(origin, after, strict=True)
               if o is None or before[o - 1] != a]
    angles: set[float] = set()
    seconds: set[float] = set()
    for old, (lab, dur) in changed:
        seconds.add(round(dur, 3))
        if old is not None:
            seconds.add(round(abs(dur - old[1]), 3))
        if not isinstance(lab, SemanticLabel):
            continue
        angles.add(float(abs(lab.angle_deg)))
        if old is not None and isinstance(old[0], SemanticLabel):
            angles.add(float(abs(lab.angle_deg - old[0].angle_deg)))
    total_b, total_a = sum(d for _, d in before), sum(d for _, d in after)
    seconds |= {round(total_a, 3), round(abs(total_a - total_b), 3)}
    values: list[str] = []
    for m in _UNIT_VALUE.finditer(text):
        v, unit = abs(float(m.group(1))), m.group(2)
        head = text[:m.start()]
        if _SPARED.search(_PARTS.split(head)[-1] if head else "") and re.search(
                r"\b(?:not|instead of|rather than|from|leave|keep)\b[^,;.]*$", head):
            continue  # "not 45 deg", "from 2 s": the old value
        used = any(abs(v - a) < 0.51 for a in angles) if unit == "deg" else \
            any(abs(v - s) < 0.051 for s in seconds) if unit.startswith("s") else False  # ml: no edit says ml
        if changed and not used:
            values.append(m.group(0))
    each = None
    for part in _PARTS.split(text):
        e = _EACH.search(part)
        if e is None:
            continue
        said = named_numbers(part)
        counted = _COUNTED.search(part)
        want = len(said) if len(said) > 1 else (
            int(counted.group(1)) if counted and counted.group(1).isdigit() else
            _COUNT_WORDS.get(counted.group(1), 0) if counted else 0)
        got = len({i for i, (o, a) in enumerate(zip(origin, after, strict=True), start=1)
                   if i in addressed or (o is not None and before[o - 1][1] != a[1])})
        if want > 1 and 0 < got < want:
            each = f"{e.group(0)} ({want} steps)"
    return Unmet(steps, tuple(dict.fromkeys(values)), each, changed_kept)


__all__ = ["CONTEXT_WORDS", "FUNCTION_WORDS", "OPERATORS", "Coverage", "Operator", "OperatorWord", "Unmet",
           "WordClass", "competing", "coverage", "dropped_operators", "filled", "kept_steps", "named_steps",
           "operator_applied", "operator_class", "operators_in", "unmet", "unread_operators", "word_class"]
