"""A request that names what to change only as a kind of setting, with no direction and no amount.

"Adjust the speed a little", "mess around with the angles", "could you rework the timing": the
person names the quantity (time, tilt, stiffness, position) but says neither which way nor how much
it should go. Every reading of such a request is a guess (faster or slower? pour more or less?), so
the reader asks, with the directions the quantity has as alternatives. The class is recognised by
its structure: a verb of unspecified change, the quantity as its object, and nothing in the request
that gives a direction, an amount, a target or a reason (a word of comparison, a number, "to", "so
that", a complaint word)."""

from __future__ import annotations

import re
from enum import Enum

from ..backend import Question


class Quantity(Enum):
    """The kinds of setting a request can name without saying how it should change."""

    TIME = "timing"
    TILT = "tilt"
    STIFFNESS = "stiffness"
    PLACE = "positions"


_CHANGE_VERB = (r"(?:change|changes|changing|adjust|adjusting|alter|altering|modify|modifying|tweak|tweaking|vary|"
                r"varying|rework|reworking|redo|revisit|rethink|touch up|fiddle(?: around)? with|"
                r"mess(?: around)? with|play(?: around)? with|experiment with|tinker with|do something (?:about|with)|"
                r"work on|have a go at|sort out|fix up)")
"""Verbs that ask for a change without a direction of their own."""
_QUANTITY_NOUNS = {
    Quantity.TIME: r"timings?|times?|durations?|speeds?|pace|tempo|timing of (?:it|things|the \w+)",
    Quantity.TILT: r"tilts?|tilting|angles?|rotations?|orientations?|turning|twist",
    Quantity.STIFFNESS: r"stiffness|compliance|force|pressure|grip",
    Quantity.PLACE: r"positions?|places?|points?|path|route|heights?",
}
_DEGREE = r"(?:a (?:little )?bit|a little|slightly|somewhat|a touch|a tad|some|a few things|around|up)"
_DIRECTION = re.compile(
    r"\d|\b(?:more|less|fewer|faster|slower|quicker|sooner|later|longer|shorter|higher|lower|further|farther|"
    r"deeper|shallower|steeper|flatter|stiffer|softer|firmer|looser|gentler|harder|up|down|back|forward|"
    r"increase|decrease|raise|reduce|double|halve|half|twice|to|into|onto|towards?|by|from|until|so that|"
    r"so it|instead|than|same|like|match|zero|none|no|not|never|too|spill\w*|overflow\w*|drip\w*|miss\w*|"
    r"left|right|top|bottom|center|centre|middle|edge|corner|rim|above|below|touch\w*|contact)\b")
"""Words that give a change its direction, amount or target: with any of them the request is not of
this class and the ordinary reading takes it."""
_FILLER = (r"(?:(?:please|pls|could you|can you|would you|will you|maybe|perhaps|just|try to|try and|go ahead and|"
           r"i (?:would like|want|need) you to|i would like to|let us|let's|you|um|uh|hmm|so|ok|okay|now|"
           r"the robot|it) )*")
_OBJECT = r"(?:(?:the|its|all the|all of the|those|these|that|this|a few of the|some of the) )?"


def _pattern(quantity: Quantity) -> re.Pattern[str]:
    nouns = _QUANTITY_NOUNS[quantity]
    return re.compile(rf"^{_FILLER}{_CHANGE_VERB} {_OBJECT}(?:\w+ )?(?:{nouns})"
                      rf"(?: (?:of|on|in|for) (?:the |each |every |all the )?(?:\w+ )?(?:steps?|moves?|poses?|"
                      rf"motion|movement|pour|wipe|wiping|things?|it|them))?"
                      rf"(?: {_DEGREE})*(?: (?:please|for me|if you can|if possible|maybe))*[ ?.!]*$")


_PATTERNS = tuple((q, _pattern(q)) for q in Quantity)
_ALTERNATIVES = {
    Quantity.TIME: ("make every step faster", "make every step slower"),
    Quantity.TILT: ("tilt further (pour more)", "tilt less (pour less)"),
    Quantity.STIFFNESS: ("make the arm stiffer", "make the arm softer"),
    Quantity.PLACE: (),  # where to: only the person knows
}
_POURING_TILT = ("pour more", "pour less")
_WIPING_TILT = ("rotate every step by 45 degrees", "no rotation on any step")


def unspecified_change(normal: str, pouring: bool) -> Question | None:
    """The question to ask where the normalised request ``normal`` names a quantity to change with no
    direction, amount or target; None where it is not such a request."""
    text = normal.strip()
    # "the tilt of step 2": a step's number says where, not how much
    text = re.sub(r"\b(?:steps?|poses?|tp) ?\d+(?: (?:and|to|or) \d+)?\b", "step", text)
    if _DIRECTION.search(text):
        return None
    for quantity, pattern in _PATTERNS:
        if pattern.match(text):
            alternatives = _ALTERNATIVES[quantity]
            if quantity is Quantity.TILT:
                alternatives = _POURING_TILT if pouring else _WIPING_TILT
            options = (f"{' or '.join(repr(a) for a in alternatives)}?" if alternatives else
                       "which step should go where (e.g. 'move step 2 to the left edge')?")
            return Question(f"You asked to change the {quantity.value} but not which way or by how much: {options}",
                            (), (normal.strip(),), alternatives)
    return None


_JUDGED = re.compile(r"\b(?:not (?:quite |exactly |really |at all )?(?:right|it|good|great|there|"
                     r"what i (?:wanted|meant))|wrong|off|bad|meh|nope|no good|not good enough|not happy|not it|"
                     r"nah|rubbish|terrible|awful)\b")
"""A judgement that the plan is not right, which says nothing of what is wrong with it."""
_RETRY = re.compile(r"^(?:(?:\w+|,) ){0,8}?(?:try (?:it |that )?(?:again|once more|one more time|1 more time)|"
                    r"give it another (?:go|try|shot)|have another (?:go|try|shot)|another (?:go|try|shot)|"
                    r"one more try|take another (?:go|shot|stab)(?: at it)?|redo (?:it|that|this))"
                    r"(?: please)?[ ,.!?]*$")
"""A wish to try again: after a judgement it asks for a different plan, not the same motion once more."""


_PLACES = (r"(?:(?:those|these|the|that|this|all the|all those) )?(?:\w+ )?"
           r"(?:corners?|edges?|sides?|steps?|poses?|points?|spots?)")
_SEE_TO = (r"(?:sort|sorts|sorting) (?:{o} )?out(?: {o})?|(?:fix|fixes|fixing|redo|sort out|fix up|deal with|"
           r"take care of|do something (?:about|with)|look at|have a look at|work on)(?: {o})?(?: up)?")
_FILL = (r"(?:(?:please|pls|could you|can you|would you|will you|maybe|perhaps|just|um|uh|so|ok|okay|now|and|"
         r"i (?:would like|want|need) you to) )*")
_PLACE_REQUEST = re.compile(
    rf"^(?:{_PLACES}\s*,?\s*{_FILL}(?:{_SEE_TO.format(o='(?:them|those|these|it|that|this)')})"
    rf"|{_FILL}(?:{_SEE_TO.format(o=_PLACES)})"
    # "the corners need work", "make the edges nicer", "the corners could be better": judged, not changed
    rf"|{_FILL}{_PLACES} (?:still )?(?:need|needs|want|wants|could use|require|requires) "
    r"(?:some |more |a bit of |a little )?"
    r"(?:work|fixing|attention|improvement|improving|love|a look|help)"
    rf"|{_FILL}(?:make|get) {_PLACES} (?:look )?(?:better|nicer|right|good)"
    rf"|{_FILL}{_PLACES} (?:could|should|must|need to|needs to) (?:be|look) (?:a bit |a lot |much )?(?:better|nicer))"
    r"(?: (?:please|for me|a bit|a little))*[ ?.!]*$")
"""Places named with a verb of seeing to them and nothing else ("those corners, could you sort them
out?", "could you fix the edges"): what should change there is not said."""


def unspecified_place(normal: str) -> Question | None:
    """The question to ask where ``normal`` names steps or places to see to and says nothing of
    how they should change; None otherwise."""
    text = normal.strip()
    if _DIRECTION.search(re.sub(r"\b(?:corners?|edges?|sides?)\b", "", text)) or not _PLACE_REQUEST.match(text):
        return None
    return Question(f"'{text}': what should change there? Say how (e.g. 'make those steps slower' or 'move step 2 "
                    "to another point').", (), (text,), ())


def retry_after_judgement(normal: str) -> Question | None:
    """The question to ask where ``normal`` judges the plan wrong and asks to try again, naming
    nothing to change ("hmm not quite right, try again"); None otherwise."""
    text = normal.strip()
    if not _RETRY.match(text) or not _JUDGED.search(text) or re.search(r"\d(?! more time)|\bsteps?\b", text):
        return None
    return Question(f"'{text}': what is not right? Say what should change (e.g. 'make it slower' or "
                    "'step 2 takes 3 seconds'), or 'repeat the whole motion once more' to run it again.",
                    (), (text,), ("repeat the whole motion once more",))


__all__ = ["Quantity", "retry_after_judgement", "unspecified_change", "unspecified_place"]
