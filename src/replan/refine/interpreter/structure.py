"""The structure of a request: sentences, sequences, contrast and coordination, from typed tokens.

``text.split_clauses`` cuts a normalised request at sentence ends and sequence markers ("then",
"after that", "and" before a new verb). Each piece is then tagged token by token (:class:`Tag`)
and parsed by a small formal grammar (Lark, LALR) into contrasted parts ("X is fine, but Y") made
of coordinated conjuncts ("A and B"). What the structure means is decided on the tree, by the
tags of each part, never by phrase lists:

- contrast: each side of "but" / "however" is a clause of its own; a side that only judges the
  plan ("step 2 is fine", "that is ok") asks for no change and is dropped;
- coordination: a conjunct that starts with a step reference and says its own modifier
  ("make step 3 slower and step 4 faster") is a clause of its own that shares the first
  conjunct's verb (ellipsis); any other conjunct belongs to a list ("steps 2 and 3", "the top
  left and the top right corner") and stays in its clause;
- sequences on one point: a pronoun for a place ("it", "there") in a clause that goes to or
  touches something, after a clause that named a point, is that point ("go above the center and
  then touch it": the second pose touches the center).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from enum import StrEnum
from functools import lru_cache

from lark import Lark, Tree
from lark.exceptions import LarkError

from . import negation, words
from .stepnames import named_numbers, step_mentions
from .text import split_clauses


class Tag(StrEnum):
    BUT = "BUT"
    AND = "AND"
    STEP = "STEP"
    MOD = "MOD"
    EVAL = "EVAL"
    VALUE = "VALUE"
    WORD = "WORD"


GRAMMAR = r"""
start: part (_BUT part)*
part: conjunct (_AND conjunct)*
conjunct: tok+
?tok: STEP | MOD | EVAL | VALUE | WORD
_BUT: "<BUT>"
_AND: "<AND>"
STEP: "<STEP>"
MOD: "<MOD>"
EVAL: "<EVAL>"
VALUE: "<VALUE>"
WORD: "<WORD>"
%ignore " "
"""

_CONTRAST = {"but", "however", "although", "though", "yet", "whereas"}
_COPULA = {"is", "are", "was", "were", "be", "looks", "look", "seems", "seem", "stays", "remains"}
_DEGREE = {"quite", "really", "very", "totally", "perfectly", "absolutely", "all", "just", "already", "still"}
_EVAL = {"fine", "good", "ok", "okay", "perfect", "correct", "right", "great", "alright", "nice",
         "lovely", "wonderful", "brilliant", "fantastic", "awesome", "excellent", "splendid", "ideal"}
_MOD = re.compile(rf"^(?:{words.SLOWER}|{words.FASTER}|{words.VERTICAL_ANY}|{words.ROTATION_WORD}|deg|"
                  r"stiffer|softer|higher|lower|touching|above|below)$".replace(r"\b", ""))
_VALUE = re.compile(r"^-?\d+(?:\.\d+)?$")
_VERB_MOD = re.compile(rf"^{words.ROTATION_WORD}$")
"""A rotation verb ("tilt", "rotate") is tagged MOD but names the kind of change, not its value."""
_CHANGE = re.compile(r"\b(?:change|move|make|set|should|must|needs?|has to|have to|want|instead|not|no|delete|"
                     r"remove|add|if you could|could you|can you|get (?:it|the \w+))\b")
"""Words that ask for a change: a side with one of them is no judgement ("if you could fill it up,
that would be great" asks to fill it)."""
_KEPT_END = {"alone", "unchanged", "untouched"}
"""The last word of a keep-clause: a comma after it coordinates ("leave step 5 alone, have step 4 touch")."""
_PLACE_VERB = re.compile(r"^(?:touch|touches|touching|press|go|goes|come|reach|visit|stay|wipe|clean|lower|"
                         r"rise|lift|hover)\b")


@lru_cache(maxsize=1)
def _parser() -> Lark:
    return Lark(GRAMMAR, parser="lalr")


@dataclass(frozen=True)
class _Tok:
    word: str
    tag: Tag


def _noun_of_step(ws: list[str]) -> bool:
    """'the tilt of step 3': a step reference said with its noun."""
    return len(ws) == 4 and ws[0] == "the" and ws[2] == "of" and ws[3] == "step"


def _step_next(words_: list[str], k: int) -> bool:
    """The word after position ``k`` starts a step reference ("step 4", "the last step")."""
    nxt = words_[k + 1:k + 3]
    return bool(nxt) and (nxt[0] in ("step", "steps") or (nxt[0] == "the" and len(nxt) > 1 and
                                                            nxt[1] in ("step", "steps", "last", "first", "final"))
                          or _noun_of_step(words_[k + 1:k + 5]))


_RELATIONS = frozenset({"above", "below", "over", "under", "beneath", "higher", "lower", "on", "onto"})
"""Modifiers that may relate a step to another ("above step 3"): no end of a conjunct."""


def _stepped(toks: list[_Tok]) -> bool:
    """The conjunct being tagged (the tokens since the last AND) names a step before its end."""
    for t in reversed(toks):
        if t.tag is Tag.AND:
            return False
        if t.tag is Tag.STEP:
            return True
    return False


def _kept_then_other(words_: list[str], k: int) -> bool:
    """The comma at ``k`` ends a keep-clause and a clause about other steps follows it ("leave step 5
    alone, have step 4 touch the tray"); not one that says more of the kept step ("leave the first
    step alone, do not touch it") nor one that "and" or "but" opens."""
    after = words_[k + 1:]
    upto = after.index(",") if "," in after else len(after)
    return bool(k) and words_[k - 1] in _KEPT_END and bool(after) and after[0] != "and" and \
        after[0] not in _CONTRAST and any(w in ("step", "steps") for w in after[:upto])


def _tag(words_: list[str]) -> list[_Tok]:
    out: list[_Tok] = []
    for k, w in enumerate(words_):
        prev = words_[k - 1] if k else ""
        if w in _CONTRAST and 0 < k < len(words_) - 1:  # "..., step 5 should be quicker though": no side after
            out.append(_Tok(w, Tag.BUT))
        elif out and (out[-1].tag is Tag.EVAL or (out[-1].tag is Tag.MOD and not _VERB_MOD.match(out[-1].word)
                                                  and out[-1].word not in _RELATIONS and _stepped(out))) \
                and w in ("step", "steps"):
            # "step 2 slower step 4 faster": a step after its own modifier starts the next conjunct
            out += [_Tok(",", Tag.AND), _Tok(w, Tag.STEP)]  # "step 2 fine step 4 slower" (said without a comma)
        elif w == "and" or (w == "," and (_step_next(words_, k) or _kept_then_other(words_, k))) or (
                w == "plus" and 0 < k < len(words_) - 1 and not _VALUE.match(words_[k + 1])):  # "A plus B"
            out.append(_Tok(w, Tag.AND))  # "step 1 faster, step 4 slower": a comma coordinates too
        elif w in ("step", "steps") or (w in ("last", "final", "first") and prev == "the"):
            out.append(_Tok(w, Tag.STEP))
        elif w in _EVAL and (prev in _COPULA or (prev in _DEGREE and k > 1 and words_[k - 2] in _COPULA)
                             or (w == "right" and prev == "all")
                             or (w != "right" and _VALUE.match(prev) and k > 1 and words_[k - 2] in ("step", "steps"))):
            # "step 2 fine, step 4 slower": a judgement said of a step without a copula
            out.append(_Tok(w, Tag.EVAL))
        elif _MOD.match(w):
            out.append(_Tok(w, Tag.MOD))
        elif _VALUE.match(w):
            out.append(_Tok(w, Tag.VALUE))
        else:
            out.append(_Tok(w, Tag.WORD))
    return out


def _parse(toks: list[_Tok]) -> list[list[list[_Tok]]]:
    """Contrasted parts, each a list of conjuncts, each a list of tokens (one conjunct of all the
    tokens when the tags do not parse, e.g. a dangling "and")."""
    try:
        tree = _parser().parse(" ".join(f"<{t.tag.value}>" for t in toks))
    except LarkError:
        return [[toks]]
    content = iter([t for t in toks if t.tag not in (Tag.BUT, Tag.AND)])
    parts: list[list[list[_Tok]]] = []
    for part in tree.children:
        assert isinstance(part, Tree)
        parts.append([[next(content) for _ in conj.children] for conj in part.children
                      if isinstance(conj, Tree)])
    return parts


def _text(toks: list[_Tok]) -> str:
    return " ".join(t.word for t in toks)


def _has(toks: list[_Tok], tag: Tag) -> bool:
    return any(t.tag is tag for t in toks)


_KEEP = re.compile(r"^(?:please |just |but )*(?:(?:do not|never) (?:touch|change|modify|alter) (?:the )?step \d+$|"
                   r"(?:leave|keep|let)\b(?! (?:it|the \w+) (?:on|touching|above|in contact|"
                   r"straight|level|upright|tilted|low|high))(?: \w+){1,4} (?:as it is|as is|as they are|where it is|"
                   r"where they are|alone|unchanged|untouched|the same|like it is|like that|like this)$"
                   r"|(?:the )?(?:steps? \d+(?: (?:and|,) \d+)*|the (?:first|last) (?:step|one|1))"
                   r" (?:can|may|could|should|will) (?:stay|remain|stay put|be left)(?: (?:as it is|as is|as they are|"
                   r"where it is|where they are|alone|"
                   r"unchanged|untouched|the same|like it is|like that|like this))?$)")
"""A clause that asks for no change ("leave step 2 as it is", "keep the stiffness where it is")."""


def _spare(text: str, spared: set[int]) -> str:
    """A range said next to "leave step 4 alone" ("make steps 3 to 5 touch") without the step kept:
    its steps listed one by one ("steps 3 and 5")."""
    if not spared:
        return text

    def listed(m: re.Match[str]) -> str:
        a, b = int(m.group(1)), int(m.group(2))
        left = [k for k in range(min(a, b), max(a, b) + 1) if k not in spared]
        if len(left) == max(a, b) - min(a, b) + 1 or not left:
            return m.group(0)
        return f"step {left[0]}" if len(left) == 1 else "steps " + " , ".join(map(str, left[:-1])) + f" and {left[-1]}"

    return re.sub(r"\bsteps (\d+) (?:to|through|-) (\d+)\b", listed, text)


def _judges_only(toks: list[_Tok]) -> bool:
    """A side of a contrast that only judges the plan ("step 2 is fine", "the rest is ok") or asks
    to keep part of it as it is ("leave step 2 as it is")."""
    text = _text(toks).strip(" ,")
    if _KEEP.search(text) or negation.keeps(text):
        return True
    if re.search(rf"\b(?:{'|'.join(_EVAL)}) (?:to|if)\b", text):
        return False  # "would it be okay to tilt ...": a polite request, not a judgement of the plan
    verb = any(t.tag is Tag.MOD and _VERB_MOD.match(t.word) and (k == 0 or toks[k - 1].word != "the")
               for k, t in enumerate(toks))  # "tilt" is a change, "the tilt of step 2" a noun
    return _has(toks, Tag.EVAL) and not _valued(toks) and not verb and not _CHANGE.search(text)


_UNITS = frozenset({"s", "ms", "sec", "secs", "second", "seconds", "deg", "degree", "degrees", "%", "percent"})


def _valued(toks: list[_Tok]) -> bool:
    """A conjunct that says a value of its own: a number, or a modifier other than a rotation verb."""
    in_ref, plural, prev = False, False, ""  # the numbers of a step reference ("step 2", "steps 2 to 5")
    seen = False  # a step reference was said
    for k, t in enumerate(toks):
        if t.tag is Tag.STEP:
            in_ref, plural, seen = True, t.word == "steps", True
        elif t.tag is Tag.VALUE:
            ranged = prev in ("to", "through", "-")
            united = _VALUE.match(prev) and k + 1 < len(toks) and toks[k + 1].word in _UNITS
            if not in_ref or t.word.startswith("-") or (ranged and not plural) or united:
                # "give step 1 3 s and step 5 1 s": a number with a unit right after the step's number
                return True  # "step 2 to -30": a value; "steps 2 to 5": a range
        elif t.tag is Tag.MOD and not _VERB_MOD.match(t.word):
            return True
        elif t.word in ("to", "at", "over") and seen and k + 1 < len(toks) and toks[k + 1].word == "the":
            return True  # "and step 3 to the centre": a place of its own
        elif t.word not in ("to", "through", "-", ",", "or", "and"):
            in_ref = False
        prev = t.word
    return False


_GAPPED = frozenset({"rotate", "turn", "tilt", "twist", "take", "last", "go", "move", "be", "set", "get"})
"""Verbs a subject-first conjunct says between its step and its value ("step 2 rotate to 0")."""


def _after_reference(toks: list[_Tok]) -> int | None:
    """Where the words after a conjunct's leading step reference ("step 2", "steps 2") start."""
    return next((i for i, t in enumerate(toks) if t.tag is not Tag.STEP and not (
        t.tag is Tag.VALUE and i > 0 and toks[i - 1].tag is Tag.STEP)), None)


def _gapped_verb(first: list[_Tok], conj: list[_Tok]) -> list[_Tok]:
    """'step 2 rotate to 0 and step 3 to 90': a conjunct that says only a step and a value after a
    conjunct that said its step, a verb and a value takes that verb ("step 3 rotate to 90"); any
    other conjunct is as said."""
    k, m = _after_reference(conj), _after_reference(first)
    if k is None or m is None or not (conj[k].word == "to" or conj[k].tag is Tag.VALUE):
        return conj
    end = next((i for i in range(m, len(first)) if first[i].word == "to" or first[i].tag is Tag.VALUE), None)
    verb = first[m:end] if end is not None else []
    if not verb or verb[-1].word not in _GAPPED or any(t.tag in (Tag.STEP, Tag.EVAL) for t in verb):
        return conj
    return conj[:k] + verb + conj[k:]


def _numbered_value(conj: list[_Tok]) -> bool:
    """'step 3 3 s' (after "make step 2 take 1 s and"): a number right after the one step's number
    is its value, not more of a list."""
    words_ = [t.word for t in conj if t.word not in ("the", ",")]
    return len(words_) >= 3 and words_[0] == "step" and all(_VALUE.match(w) for w in words_[1:3])


_SAME_TAIL = re.compile(r"^(?:(?:should|must|can|could|will|needs? to|has to|have to) )?(?:(?:do|does) )?"
                        r"(?:(?:too|also|as well|please|the same|same|likewise|that too|that as well|both|"
                        r"as well please|too please)\b ?)*$")
"""What may follow the step of a list's member ("and step 4 too", "and step 4 should do the same")."""


def _said_before_step(head: list[_Tok]) -> bool:
    """The words before a conjunct's first step say a value ("make more slow the step 2"), not only a
    verb ("slow down step 2", "lower step 3": a modifier said first is the verb)."""
    head = [t for t in head if t.word not in (",", "and", "also", "then", "please", "so")]
    if head and head[0].tag is Tag.MOD:
        head = head[1:]
    return any(t.tag in (Tag.VALUE, Tag.EVAL) or (t.tag is Tag.MOD and not _VERB_MOD.match(t.word))
               for t in head if t.word not in ("down", "up"))


def _both(conj: list[_Tok]) -> list[_Tok]:
    """The tokens of a final ", both touching" (a modifier of both conjuncts), else none."""
    k = len(conj) - 2
    if k >= 1 and conj[k].word == "both" and conj[-1].tag is Tag.MOD and not _VERB_MOD.match(conj[-1].word):
        return conj[k - 1:] if conj[k - 1].word == "," else conj[k:]
    return []


def _verb_of(first: list[_Tok], conj: list[_Tok]) -> list[_Tok] | None:
    """The second conjunct as a clause of its own: as said, or, where it says its value first and no
    verb ("take 0.5 s off step 1 and 1 s off step 4"), with the verb the first conjunct said before its
    own value ("take 1 s off step 4"); None where the first conjunct does not say its value first too
    (it was said another way: "make step 2 1 s longer and 0.5 s to step 4" is no parallel)."""
    lead = next((t for t in conj if t.word not in ("the", ",", "and", "also")), None)
    if lead is None or lead.tag is not Tag.VALUE:
        return conj
    k = next((i for i, t in enumerate(first) if t.tag is not Tag.WORD), len(first))
    if k == len(first) or first[k].tag is not Tag.VALUE:
        return None
    verb = [t for t in first[:k] if t.word not in (",", "and", "also", "then", "so")]
    return verb + conj


_REF_WORDS = frozenset({",", "except", "but", "apart", "from", "other", "than", "besides", "and", "or", "the", "to",
                        "through", "-", "all", "every"})
"""Words of a step reference's list or exception ("all steps except step 1 and step 4")."""


def _predicated(conj: list[_Tok]) -> bool:
    """A conjunct that names one step reference and says something of it after the reference, or a value
    before it ("step 5 is more slow", "i would love it if step 4 touched the tray", "make more slow the
    step 2"): a wish of its own. One that ends with its step ("make step 2", "and step 4 too") is a
    member of a list ("make step 2 and step 4 slower")."""
    at = [i for i, t in enumerate(conj) if t.tag is Tag.STEP]
    if not at:
        return False
    end = at[0] + 1
    while end < len(conj) and (conj[end].tag in (Tag.VALUE, Tag.STEP) or (
            conj[end].word in ("to", "through", "-", "and", "or") and end + 1 < len(conj)
            and conj[end + 1].tag is Tag.VALUE)):
        end += 1  # the rest of the reference ("step 2", "steps 2 to 4", "the last step")
    tail = " ".join(t.word for t in conj[end:] if t.tag not in (Tag.STEP, Tag.VALUE) and t.word not in _REF_WORDS)
    return (bool(tail) and _SAME_TAIL.match(tail) is None) or _said_before_step(conj[:at[0]])


_LIST_HEAD = frozenset({"the", "also", "and", "then", "please", "maybe", "perhaps", "just", "plus", "even", "so",
                        "or", "too", ",", "for", "on", "with", "of", "at", "to", "in"})


_DETERMINERS = frozenset({"the", "a", "this", "that", "these", "those", "all", "both", "every", "each", "other",
                          "remaining", "rest", "following", "next", "previous", "last", "first", "final", "my"})


def _own_verb(conj: list[_Tok]) -> bool:
    """A conjunct whose first word (past "also", "then", ...) is a word of its own before its step ("and
    frobnicate step 3", "and delete step 3"): a verb, so a wish of its own, not one more member of the
    first conjunct's list ("and the remaining steps too" starts with a determiner)."""
    at = next((i for i, t in enumerate(conj) if t.tag is Tag.STEP), None)
    lead = next((t for t in conj[:at] if t.word not in _LIST_HEAD), None) if at is not None else None
    return lead is not None and lead.tag is Tag.WORD and lead.word not in _DETERMINERS


_MANNER_FILL = frozenset({"and", "a", "bit", "little", "lot", "slightly", "much", "even", "please", "too", "as",
                          "well", "also", "then", ",", "way", "far", "maybe", "overall", "so", "just", "all"})
_PLACE_PREPS = frozenset({"to", "at", "over", "above", "on", "onto", "near", "by", "from", "into", "towards"})
_POLITE_TAIL = re.compile(r"\s*\b(?:if (?:that is|it is|this is) (?:ok|okay|alright|fine|possible)|if possible|"
                          r"if you can|if you could|if you do not mind|if you would)\b.*$")
_SPEED = re.compile(rf"^(?:{words.SLOWER}|{words.FASTER})$".replace(r"\b", ""))


def _bare_manner(conj: list[_Tok]) -> bool:
    """A conjunct that says only a speed ("and faster", ", and a bit slower please"): after a wish that
    names no step nor place ("do it twice", "pour more") it is a wish of its own about the whole motion,
    not a word of the first wish (which then lost its own: "do it twice and faster" asked about '2 times')."""
    text = _POLITE_TAIL.sub("", _text(conj))
    said = [t for t in conj[:len(text.split())] if t.word not in _MANNER_FILL]
    return bool(said) and all(t.tag is Tag.MOD and _SPEED.match(t.word) for t in said)


def _resolve(conjuncts: list[list[_Tok]]) -> list[str]:
    """Conjuncts -> clauses: elliptical predicates become clauses sharing the first verb.

    A conjunct that starts with a step reference and says its own value, after a conjunct that
    said one ("tilt step 2 to -30 and step 3 to -80", "make step 3 slower and step 4 faster"), is
    a predicate of its own (gapping): each step gets its own value, never the first one's."""
    grouped: list[list[_Tok]] = [conjuncts[0]]
    for conj in conjuncts[1:]:  # "steps 2 and 4 touching": a number after a step list continues the list
        lead = next((t for t in conj if t.word not in ("the", ",")), None)
        prev = grouped[-1]
        if lead is not None and lead.tag is Tag.VALUE and _has(prev, Tag.STEP) and not _valued(prev) \
                and prev[-1].tag is Tag.VALUE:
            grouped[-1] = prev + [_Tok("and", Tag.AND)] + conj
        else:
            grouped.append(conj)
    clauses: list[list[_Tok]] = [grouped[0]]
    for conj in grouped[1:]:
        lead = next((t for t in conj if t.word not in ("the", ",")), None)
        if _noun_of_step([t.word for t in conj[:4]]):
            lead = conj[3]  # "the tilt of step 3 to -95": a step reference with its noun
        first = clauses[-1]
        if lead is not None and lead.tag is Tag.STEP and (_valued(conj) or _numbered_value(conj)) and \
                (_valued(first) or _numbered_value([t for k, t in enumerate(first) if _has(first[:k + 1], Tag.STEP)])):
            k = next(i for i, t in enumerate(first) if t.tag is Tag.STEP) if _has(first, Tag.STEP) else 0
            head = first[:k]
            if head and head[-1].word == "the" and conj[0].word == "the":
                head = head[:-1]
            if _said_before_step(head):  # "make more slow the step 2 and step 4 must touch": no verb to share
                head = []
            clauses.append(head + _gapped_verb(first[k:], conj))  # "make step 3 slower and step 4 faster"
        elif _predicated(first) and (_predicated(conj) or _own_verb(conj)) and _verb_of(first, conj) is not None:
            both = _both(conj)  # "..., both touching": a modifier of each of the two
            if both:
                conj = conj[:-len(both)]
                clauses[-1] = first + both[-1:]
            clauses.append((_verb_of(first, conj) or conj) + both[-1:])  # "step 1 must go to center and step 5
            # is more slow": two wishes, two clauses
        elif _bare_manner(conj) and not _has(first, Tag.STEP) and not _said_before_step(
                [t for t in first if t.tag is not Tag.VALUE]) and \
                not any(t.word in _PLACE_PREPS for t in first):
            clauses.append(conj)  # "do it twice and faster", "pour more and a bit slower": a wish of its own
        else:
            clauses[-1] = first + [_Tok("and", Tag.AND)] + conj  # a list ("steps 2, 3 and 4" reads alike)
    return [_text(c).strip(" ,") for c in clauses]


def _arrival(clause: str, previous: str) -> str | None:
    """'come back to the top left corner and touch there': a motion to a point that says no
    vertical relation of its own, then only a touch (or hover) of the same point by a pronoun, is
    one pose, the motion's arrival in that manner; None when the two are two poses ("go above the
    center and then touch it")."""
    m = re.fullmatch(r"(?:and |then |also )*(touch|touches|touching|press|hover|hovers|hovering)"
                     r"(?: it there| it| there| that point| the same point)?(?: too| as well)?", clause.strip())
    if m is None or re.search(words.VERTICAL_ANY_RE, previous):
        return None
    return f"{previous} {words.vertical_of(m.group(1))}"


def _pronoun_point(clause: str, previous: str, points: list[str]) -> str:
    """'touch it' after 'go above the center': 'touch the center'."""
    if not points or not _PLACE_VERB.match(clause) or re.search(r"\bstep\b", clause):
        return clause
    if not any(p in previous for p in points):
        return clause
    named = max((p for p in points if p in previous), key=lambda p: previous.rfind(p))
    return re.sub(r"\b(?:it|there|that point|the same point)\b", f"the {named}", clause, count=1)


def only_judges(normal: str) -> bool:
    """True when every part of the request only judges the plan ("thanks, that is perfect")."""
    parts = [p for piece in split_clauses(normal) for p in _parse(_tag(piece.split()))]
    return bool(parts) and all(_judges_only([t for c in p for t in c]) for p in parts if p and p[0])


_DISTRIBUTIVE = re.compile(r"\s*,?\s*\b(both|all|each)(?: of them)? (\w+(?: \w+)?)$")


def _distribute(pieces: list[str]) -> list[str]:
    """A distributive quantifier with a modifier after a sequence ("A, then B, both touching") says
    the modifier of each member: "both" of the last two pieces, "all" / "each" of every piece."""
    if len(pieces) < 2:
        return pieces
    m = _DISTRIBUTIVE.search(pieces[-1])
    if m is None or not _MOD.match(m.group(2).split()[0]):
        return pieces
    members = 2 if m.group(1) == "both" else len(pieces)
    last = pieces[-1][:m.start()].strip(" ,")
    head = pieces[:-members]
    body = [*pieces[len(head):-1], last]
    return head + [f"{p} {m.group(2)}" for p in body]


_REST = re.compile(r"\b(?:the rest|the others|the other (?:steps|ones|poses)|the remaining (?:steps|ones|poses)|"
                   r"everything else|all the others|all the other (?:steps|ones|poses))\b")


def clauses_of(normal: str, points: list[str] | None = None,
               complement: Callable[[list[str]], str | None] | None = None) -> list[str]:
    """The clauses of a normalised request in order (``points``: the reference's IP names, in the
    normal form of ``text.normalize``, to resolve place pronouns; ``complement``: the steps not
    named by any of some clauses, said as text ("steps 3 to 5"), or None). "The rest" / "the
    others" are the complement of the steps named before them, by a side that only judges ("the
    first two steps are fine but the rest should touch the tray") or by an edit ("get rid of step
    3; the others all at 45 degrees")."""
    out: list[str] = []
    said: list[str] = []  # the clauses so far, judged ones included: what "the rest" is the rest of
    for piece in _distribute(split_clauses(normal)):
        toks = _tag(piece.split())
        if not toks:
            continue
        parts = [p for p in _parse(toks) if p and p[0]]
        judged = [_text([t for c in p for t in c]) for p in parts if _judges_only([t for c in p for t in c])]
        if len(parts) == 1 and judged and negation.keeps(piece):
            judged = [piece]  # "leave steps 1 and 2 alone": the list as said (the conjuncts drop the "and")
        said += judged
        named = {m for j in judged for m in re.findall(r"\bstep \d+\b", j)}
        for part in parts:
            flat = [t for c in part for t in c]
            if _judges_only(flat):
                continue
            kept = [c for c in part if _KEEP.search(_text(c).strip(" ,")) or negation.keeps(_text(c))
                    or (_judges_only(c) and _has(c, Tag.STEP))] if len(part) > 1 else []
            if len(part) > 1 and len(parts) == 1 and negation.keeps(piece):  # "leave steps 1 and 2 alone": a list
                said.append(piece)  # kept as a whole
                continue
            # "step 2 needs to touch, step 3 is good as is": a conjunct that only judges a step changes none
            if kept:  # "leave the corners alone and send step 4 to X": the kept conjunct asks for no change
                said += [_text(c) for c in kept]
                part = [c for c in part if c not in kept]
            if not part:  # "leave step 4 alone, leave step 5 alone": every conjunct keeps, nothing to read
                continue
            for clause in _resolve(part):
                clause = re.sub(r"^(?:,|so|then|also|please)\s+", "", clause).strip()
                if len(named) == 1 and not re.search(r"\bsteps?\b", clause):  # "keep step 4 where it is, but turn
                    clause = re.sub(r"\bit\b", next(iter(named)), clause, count=1)  # it to 0": it is step 4
                found = _REST.search(clause)
                rest = None
                if complement and found:  # the rest of what was named before: earlier clauses, else
                    rest = complement(said) if said else None  # this clause's own words before it
                    if rest is None and step_mentions(clause[:found.start()]) and re.search(
                            r"^\s*(?:too|as well|also)\b", clause[found.end():]):
                        rest = complement([clause[:found.start()]])  # "step 3 faster and the other steps too"
                head = clause[:found.start()].strip(" ,") if complement and found and rest is None else ""
                if complement and found and head and (_KEEP.search(head) or negation.keeps(head)):
                    rest = complement([head])  # "leave step 1 alone , the rest should touch": the steps not
                    if rest is not None:  # kept (before: the clause was read whole, and the kept step
                        said.append(head)  # touched, silently)
                        clause = clause[found.start():]
                if rest is not None:
                    clause = _REST.sub(rest, clause)
                spared = {n for j in said if _KEEP.search(j.strip(" ,")) or negation.keeps(j) for n in named_numbers(j)}
                clause = _spare(clause, spared)
                said.append(clause)
                merged = _arrival(clause, out[-1]) if out and points and any(p in out[-1] for p in points) else None
                if merged is not None:
                    out[-1] = merged
                elif clause:
                    out.append(_pronoun_point(clause, out[-1], points or []) if out else clause)
    return out


OTHERS = re.compile(r"\b(?:the other|the remaining) (?:1|one|step|pose)\b")
"""A reference to the one step not named ("the other one"): no complement resolves a singular
(in a plan of more than two steps it names no step), so the reader must ask what it names."""


__all__ = ["GRAMMAR", "OTHERS", "Tag", "clauses_of", "only_judges"]
