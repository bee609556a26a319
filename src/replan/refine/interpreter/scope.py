"""What a plan can be asked to do, and the requests that ask for something else (refusals).

A request is out of scope when it names an object the plan does not use (a catalog object that
is in no node of the plan, or a thing the catalog does not know, said as the place of an action:
"in the dishwasher", "into the bowl"), or asks for a kind of behaviour the node set cannot express
yet: a condition ("only pour if the glass is there") or placing an object somewhere. Such a
request is refused with what it named and what the plan can do instead, never bent into an edit of
the plan's own objects.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from replan.bt import BehaviorTree
from replan.catalog import Catalog

from ..backend import Refusal
from . import words
from .coverage import CONTEXT_WORDS, FUNCTION_WORDS, WordClass, word_class
from .lexicon import REGION_NOUNS, Lexicon

_PLACE_PREP = r"(?:in|into|inside|onto|on|on top of|to|at|under|next to|beside|near|from|over)"
_DET = r"(?:the|a|an|my|your|this|that|its|his|her|our|their|some)"
_POLITE_IF = (r"if (?:you (?:could|can|would|will|do not mind|may|might|please|like|want|have time)|possible|"
              r"it is not too much (?:trouble|effort|work)|that is (?:ok|okay|fine|possible|alright)|"
              r"it is (?:ok|okay|fine|possible|alright)|you do not mind|not too much trouble|"
              r"(?:it|that) is no (?:trouble|bother|problem))\b")
_TRIGGER = (r"stop (?:\w+ ){0,3}?(?:as soon as|when|once|the moment|whenever)"
            r"|until (?:it|the \w+|everything|all) (?:is|are|looks|gets|becomes|seems) "
            r"(?!(?:\w+ )?(?:full|fuller|overflow\w*|brim\w*|empty|spill\w*|done|finished|over|complete)\b)")
"""Events the motion would have to react to: "stop pouring as soon as the glass is full" (a trigger
during the motion), "wipe until it is clean" (a state only a sensor could tell). "Until" with the
poured amount ("until the glass is full") is the extent of the pour, which the plan can give."""
_AS_LONG_AS = r"as long as(?= (?:\w+ ){1,3}(?:is|are|was|were|has|have|does|do|can|stays?|remains?)\b)"
"""The conditional "as long as" takes a clause ("as long as the glass is there"); before a noun phrase
("take as long as step 2") it is an equative of duration."""
_CONDITION = re.compile(rf"\b(?:only if|if and only if|unless|in case|{_AS_LONG_AS}|provided that|"
                        rf"only (?:\w+ ){{0,3}}?(?:when|once)|whenever|"
                        rf"{_TRIGGER}|if(?! {_POLITE_IF[3:]}))\b")
_PLACING = (r"\b(?:let go of|release|(?:put|set|place|lay) (?:it |the \w+ )?(?:down|away)|(?:leave|drop) "
            r"(?:it|the (?!steps?\b|poses?\b|points?\b|last\b|first\b|rest\b|others?\b|remaining\b)\w+)"
            r"(?! step)(?! \w+ing\b)(?! (?:alone|as (?:it|they) (?:is|are)|untouched|unchanged|be)\b))\b")
_MOVING = r"\b(?:pour|put|place|move|bring|take|carry|drop|throw|wipe|clean|go|leave)\w*\b"
_POSITION_NOUNS = frozenset({"end", "beginning", "start", "finish", "middle", "brim", "top", "bottom",
                             "max", "maximum", "air", "surface", "way", "place", "room", "space", "time",
                             "first", "last", "same", "right", "left", "front", "back", "position",
                             "rest", "edge", "corner", "rim", "side", "level"})


PLACING = ("placing an object",)
"""What a refusal of a placing request names when no placing frame read it."""


@dataclass(frozen=True)
class Scope:
    """The objects of a plan and what it can be asked to do, in words."""

    objects: frozenset[str]
    """The plan's objects (every ``object`` and ``reference`` of its nodes)."""
    family: str
    """The task family of the plan: wiping, pouring or path."""
    can_do: tuple[str, ...]


def scope_of(tree: BehaviorTree, catalog: Catalog, family: str, can_do: tuple[str, ...]) -> Scope:
    names: set[str] = set()
    for _, t in tree.trajectories():
        names |= {t.object, t.reference}
    return Scope(frozenset(names), family, can_do)


def _words(name: str) -> set[str]:
    return set(re.findall(r"[a-z]+", name.lower()))


def _unknown(word: str, lex: Lexicon, plan_words: set[str]) -> bool:
    """An English word outside every vocabulary of the reader (a thing or an action it cannot do)."""
    if word in plan_words or word in FUNCTION_WORDS or word in CONTEXT_WORDS or word in REGION_NOUNS \
            or word in _POSITION_NOUNS or word in lex.vocab or len(word) < 3:
        return False
    return word_class(word, lex, frozenset(plan_words)) is WordClass.UNKNOWN and not word.endswith("ly")


_WISH_IF = re.compile(r"\b(?:appreciate it|love it|like it|prefer it|be (?:lovely|great|nice|good|better|ideal|"
                      r"helpful|wonderful|perfect|best)|happy|glad|grateful) if\b")
"""'I would appreciate it if ...', 'it would be lovely if ...': a wish, not a condition."""


def unknown_action(normal: str, lex: Lexicon, plan: frozenset[str]) -> Refusal | None:
    """A request that starts with an English verb the reader does not know ("fly to the moon",
    "dance a little"), for a request in which nothing was understood. Gibberish is not refused
    (it is asked about)."""
    head = normal.split(" ", 1)[0] if normal else ""
    plan_words = set().union(*(_words(n) for n in plan)) if plan else set()
    from .spelling import english  # (spelling reads this package's word lists)

    if head.isalpha() and head in english() and _unknown(head, lex, plan_words) and head not in _POLITE_START:
        return Refusal(f"'{head}' is not something this plan can do; nothing was changed", (head,))
    return None


_POLITE_START = frozenset({"careful", "hey", "hello", "sorry", "wait", "listen", "look", "actually", "oops"})


def condition(normal: str) -> str | None:
    """The request without its condition when it states one ("only pour if the glass is there" ->
    "pour"), else None. Conditions need condition nodes the plan does not have yet."""
    if _WISH_IF.search(normal):
        return None
    m = _CONDITION.search(normal)
    if m is None:
        return None
    before, after = normal[:m.start()].strip(" ,"), normal[m.end():].strip(" ,")
    if before:
        main = re.sub(r"\bonly\b\s*", "", before).strip()
    else:
        main = after.split(",", 1)[1].strip() if "," in after else ""
    return main


def refusal(normal: str, scope: Scope, catalog: Catalog, lex: Lexicon) -> Refusal | None:
    """A refusal for a normalised request that asks for something out of scope, else None."""
    plan_words = set().union(*(_words(n) for n in scope.objects)) if scope.objects else set()
    said = set(re.findall(r"[a-z]+", normal))
    foreign = sorted(n for n in catalog.names if _words(n) <= said and not _words(n) & plan_words
                     and catalog.get(n).kind != "hand" and n != "table")
    unknown: list[str] = []
    for m in re.finditer(rf"\b{_PLACE_PREP} (?:{_DET} )?(?:\w+ )?(\w+)\b", normal):
        noun = m.group(1)
        if noun in plan_words or noun in FUNCTION_WORDS or noun in CONTEXT_WORDS or noun in REGION_NOUNS \
                or noun in _POSITION_NOUNS or noun in lex.vocab:
            continue
        if word_class(noun, lex, frozenset(plan_words)) is WordClass.UNKNOWN and not noun.endswith(("ly", "ing")):
            unknown.append(noun)
    what = ", ".join(f"the {n}" for n in scope.objects if n != "hand")
    can = scope.can_do
    other = re.search(r"\b(?:a second|a 2nd|another|a new|a different|an other|1 more|the other) (\w+)\b", normal)
    if other is not None and other.group(1) in plan_words and other.group(1) in catalog.names:
        thing = other.group(1)  # "for a second glass": another object than the plan's one
        return Refusal(f"{other.group(0)} is not part of this plan: it uses one {thing} ({what}); nothing was "
                       "changed", (other.group(0),), can)
    if foreign:
        names = " and ".join(f"the {n}" for n in foreign)
        return Refusal(f"{names} {'is' if len(foreign) == 1 else 'are'} not part of this plan (it uses {what}); "
                       "nothing was changed", tuple(foreign), can)
    if unknown and re.search(_MOVING, normal):
        names = " and ".join(f"'{n}'" for n in dict.fromkeys(unknown))
        return Refusal(f"{names} is not an object of this plan or of the catalog (the plan uses {what}); "
                       "nothing was changed", tuple(dict.fromkeys(unknown)), can)
    if scope.family == "pouring" and re.search(words.ACTIONS["clean"], normal) and not re.search(
            words.ACTIONS["pour"], normal.replace("pour", "")):
        return Refusal("wiping or washing is not part of this pouring plan (it pours from the "
                       f"{' into the '.join(sorted(scope.objects))}); nothing was changed", ("wiping",), can)
    for m in re.finditer(r"\b(?:pour|serve|fill (?:it |the \w+ )?with|use) (?:me |us )?(?:some |the |a |an )?"
                         r"([a-z]+)(?: ([a-z]+))?", normal):
        strange_said = [w for w in m.groups() if w and _unknown(w, lex, plan_words)]
        if strange_said:  # "pour orange juice instead": a liquid or tool the plan does not have
            names = " and ".join(f"'{n}'" for n in dict.fromkeys(strange_said))
            return Refusal(f"{names}: not something this plan has (it uses {what}); nothing was changed",
                           tuple(dict.fromkeys(strange_said)), can)
    det_nouns = []
    for m in re.finditer(rf"\b{_DET} (\w+)(?: (\w+))?", normal):
        if re.search(r"\b(?:like|as)\s*$", normal[:m.start()]):
            continue  # "the arm is like a brick": a comparison, no object to act on
        det_nouns.append(m.group(1))
        if m.group(2) and m.group(1) in FUNCTION_WORDS:  # "a little towel"
            det_nouns.append(m.group(2))
    strange = [w for w in det_nouns if _unknown(w, lex, plan_words)]
    if strange:
        names = " and ".join(f"'{n}'" for n in dict.fromkeys(strange))
        return Refusal(f"{names}: not something this plan knows (it uses {what}); nothing was changed",
                       tuple(dict.fromkeys(strange)), can)
    if re.search(_PLACING, normal):
        return Refusal("placing an object somewhere is not supported yet: this plan moves "
                       f"{what} only; nothing was changed", PLACING, can)
    return None


__all__ = ["PLACING", "Scope", "condition", "refusal", "scope_of", "unknown_action"]
