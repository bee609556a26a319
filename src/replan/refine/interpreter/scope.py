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
from .spelling import english, parts_of_speech

_PLACE_PREP = r"(?:in|into|inside|onto|on|on top of|to|at|under|next to|beside|near|from|over|through|via)"
_DET = r"(?:the|a|an|my|your|this|that|its|his|her|our|their|some)"
_POLITE_IF = (r"if (?:you (?:could|can|would|will|do not mind|may|might|please|like|want|have time)|possible|"
              r"(?:that|it) is (?:ok|okay|fine|alright|all right) (?:with|by|for) (?:you|me)|"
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
_CONDITION = re.compile(rf"\b(?:only if(?! {_POLITE_IF[3:]})|if and only if|unless|in case|{_AS_LONG_AS}|provided that|"
                        rf"only (?:\w+ ){{0,3}}?(?:when|once)|whenever|"
                        rf"{_TRIGGER}|if(?! {_POLITE_IF[3:]}))\b")
_PLACING = (r"\b(?:let go of|release|(?:put|set|place|lay) (?:it |the \w+ )?(?:down|away)|(?:leave|drop) "
            r"(?:it|the (?!steps?\b|poses?\b|points?\b|last\b|first\b|rest\b|others?\b|remaining\b)"
            r"(?!(?:\w+ ){1,3}(?:steps?|poses?|points?|ones?|1)\b)\w+)"
            r"(?! step)(?! \w+ing\b)(?! (?:alone|as (?:it|they) (?:is|are)|untouched|unchanged|be)\b)"
            r"(?! (?:this|so|that|too|half|almost|nearly|completely|empty|full|emptier|fuller)\b))\b")
_MOVING = (r"\b(?:pour|put|place|move|bring|take|carry|drop|throw|wipe|clean|sweep|brush|push|scrape|go|leave|fly|"
           r"flies|flew|travel|drive|"
           r"walk|run|jump|climb|swim|ride|send|head|empty|empties|emptied)\w*\b")
"""Verbs of putting and of motion: with them a place phrase ("to the moon", "in the dishwasher") is a
goal or a place the plan would have to know."""
_FILLING = r"\b(?:top (?:it|them|the \w+) up|top up|refill\w*|fill (?:it|them|the \w+) (?:up|back up))\b"
"""Filling the held object from somewhere ("top the jug up at the tap"): a place phrase after it is a
place the plan would have to know, as after a verb of motion."""
_POSITION_NOUNS = frozenset({"end", "beginning", "start", "finish", "middle", "brim", "top", "bottom",
                             "max", "maximum", "air", "surface", "way", "place", "room", "space", "time",
                             "first", "last", "same", "right", "left", "front", "back", "position",
                             "rest", "edge", "corner", "rim", "side", "level"})

_TEMPERATURE = (r"\b(?:warm|heat|chill|cool|boil)(?:s|ed|ing)? (?:(?:it|them|the \w+) )?(?:up|down)\b"
                r"|\b(?:warm|heat|chill|cool|boil)(?:s|ed|ing)? (?:the |my |your |this |that )?"
                r"(?:water|liquid|drink|contents?)\b"
                r"|\b(?:warmer|hotter|colder|cooler|hot|cold|warm|iced|boiling|lukewarm|chilled) "
                r"(?:water|liquid|drink)\b"
                r"|\b(?:water|liquid|drink) (?:\w+ ){0,2}?(?:warmer|hotter|colder|cooler|hot|cold|warm)\b"
                r"|\btemperature\b")
"""The temperature of what is poured ("warm the water up a little", "I want colder water"): a motion
plan cannot change it."""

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
    moves: tuple[str, str] | None = None
    """The first trajectory's (object moved, object it moves over): the jug and the glass of a pour."""


def scope_of(tree: BehaviorTree, catalog: Catalog, family: str, can_do: tuple[str, ...]) -> Scope:
    names: set[str] = set()
    for _, t in tree.trajectories():
        names |= {t.object, t.reference}
    first = tree.trajectories()[0][1] if tree.trajectories() else None
    return Scope(frozenset(names), family, can_do, (first.object, first.reference) if first is not None else None)


def _words(name: str) -> set[str]:
    return set(re.findall(r"[a-z]+", name.lower()))


def _unknown(word: str, lex: Lexicon, plan_words: set[str]) -> bool:
    """An English word outside every vocabulary of the reader (a thing or an action it cannot do)."""
    if word in plan_words or word in FUNCTION_WORDS or word in CONTEXT_WORDS or word in REGION_NOUNS \
            or word in _POSITION_NOUNS or word in lex.vocab or len(word) < 3:
        return False
    return word_class(word, lex, frozenset(plan_words)) is WordClass.UNKNOWN and not word.endswith("ly")


_WISH_IF = re.compile(r"\b(?:appreciate it|love it|like it|prefer it|be (?:lovely|great|nice|good|better|ideal|"
                      r"helpful|wonderful|perfect|best)|happy|glad|grateful) if\b"
                      r"|\bwonder(?:ing)? (?:if|whether) (?:it|you|the \w+|we) (?:could|can|might|would)\b")
"""'I would appreciate it if ...', 'it would be lovely if ...', 'I wonder if it could ...': a wish, not a condition."""


def unknown_action(normal: str, lex: Lexicon, plan: frozenset[str]) -> Refusal | None:
    """A request that starts with an English verb the reader does not know ("fly to the moon",
    "dance a little"), for a request in which nothing was understood. Gibberish is not refused
    (it is asked about)."""
    head = normal.split(" ", 1)[0] if normal else ""
    plan_words = set().union(*(_words(n) for n in plan)) if plan else set()
    if head.isalpha() and head in english() and _unknown(head, lex, plan_words) and head not in _POLITE_START:
        return Refusal(f"'{head}' is not something this plan can do; nothing was changed", (head,))
    for m in _CLAUSE_START.finditer(normal):  # "once it is clean, towel the tray dry": the verb of a later clause
        verb = re.match(r"([a-z]+) (?:it|them|the|a|an|this|that|my|your|some)\b", normal[m.end():])
        if m.start() > 0 and verb is not None and verb.group(1) in english() and "VERB" in parts_of_speech(
                verb.group(1)) and verb.group(1) not in _POLITE_START and _unknown(verb.group(1), lex, plan_words):
            return Refusal(f"'{verb.group(1)}' is not something this plan can do; nothing was changed",
                           (verb.group(1),))
    return None


_POLITE_START = frozenset({"careful", "hey", "hello", "sorry", "wait", "listen", "look", "actually", "oops", "try",
                           "attempt", "nah", "nope", "naw", "nay", "meh", "hmm", "hm", "well", "okay", "yeah", "yes",
                           "alright", "right"})
"""Request openers that are no action of their own ("try a steeper angle": the action follows)."""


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


_HANDLE = (r"(?:make (?:me|us)|turn (?:on|off)|switch (?:on|off)|add|adding|"
           r"put|puts|putting|place|places|placing|lay|bring|brings|bringing|carry|carrying|fetch|grab|"
           r"hold|holding|pick up|pick|use|uses|using|pour|pours|pouring|serve|fill (?:it |the \w+ )?with|"
           r"wipe|wipes|wiping|clean|cleans|cleaning|polish|polishing|wash|washing|scrub|scrubbing|dust|mop|rub|"
           r"touch|touching|push|pushing|lift|lifting|drop|throw|move|moving|swap (?:it |the \w+ )?for|"
           r"replace (?:it |the \w+ )?with|with|using)")
"""Where a noun phrase names a physical thing: the object of a verb of handling ("put a drop of
detergent", "bring the bottle", "wipe the window"), of "use", or an instrument ("with a brush"). The
light verbs (take, make, have, give, do, get) are not here: their objects are events or amounts
("take a break", "make a pause", "do it a couple more times")."""
_RESULT = r"\b(?:make|makes|turn|turns) (?:it|this|that|them|the \w+) (?:into )?"
"""What the held thing or the poured drink is to become ("make it chocolate milk", "turn it into
juice"): a noun there names a thing the plan would have to have; an adjective ("make it better") or
a verb ("make it touch") is a wish about the motion."""
_NP_DET = frozenset({"the", "a", "an", "this", "that", "these", "those", "some", "any", "another", "more",
                     "my", "our", "their", "his", "her", "its", "me", "us", "it", "up", "out", "over", "down",
                     "in", "back", "of"})
"""Words between the verb and the head of its object: determiners, an indirect object ("pour me
some"), a particle ("pick up the"). Second-person possessives ("in your grip", "your hand") are not
here: they name the robot's own parts and abilities, never an object to handle."""
_NOUN_CLASSES = frozenset({WordClass.OBJECT, WordClass.CONTEXT, WordClass.POINT, WordClass.STEP,
                           WordClass.ROTATION, WordClass.STIFFNESS, WordClass.AMOUNT, WordClass.SPEED,
                           WordClass.VERTICAL})
"""The reader's word classes that are nouns of the plan (a point, an angle, the stiffness...): such a
word heads a noun phrase ("use a different angle": the head is 'angle', 'different' modifies it)."""


_CLAUSE_START = re.compile(r"(?:^|[.,;!?] |\b(?:and|then|also|but|so) )"
                           r"(?:(?:please|can you|could you|would you|will you|you should|you can|i want you to|"
                           r"i would like you to|now|just|also|okay|ok|yeah|um|uh) )*(?=[a-z])")
"""Where a clause's first word, its verb when it is an imperative, can stand."""
_WISHED = re.compile(r"\b(?:i|we) (?:want|would like|would prefer|prefer|need|wanted)(?= (?!to\b|you\b|it\b)[a-z])")
"""A wish with its subject ("i want coffee"): its object is a thing wanted, which a plan may lack."""
_PURPOSE = re.compile(r"\b(?:use|uses|using|take|takes|taking)\b[^.,;!?]*?\bto (?P<verb>[a-z]+)\b")
"""A purpose infinitive after "use" ("use the jug to water the roses"): its verb's object is a thing handled."""
_NOT_HANDLING = frozenset({"be", "is", "are", "was", "were", "been", "am", "do", "does", "did", "have", "has", "had",
                           "can", "could", "will", "would", "should", "shall", "may", "might", "must", "let", "need",
                           "want", "like", "think", "mean", "meant", "said", "say", "see", "look", "wait", "try",
                           "sorry", "thanks", "thank", "okay", "ok", "yes", "no", "not", "right", "well", "just",
                           "still", "only", "even", "also", "then", "now", "so", "that", "this", "it", "there",
                           "take", "takes", "make", "give", "get", "go"})
"""Clause-initial words that are no verb of handling (auxiliaries, verbs of saying and thinking, the
light verbs, whose objects are events or amounts: "take longer", "take a break")."""
_PRONOUN = frozenset({"it", "them"})
_FUNCTION_NOUNS = frozenset({"time", "times", "thing", "things", "way", "lot", "lots", "bit", "one", "ones"})
"""The function words that are nouns: they head a phrase ("the whole time") and name nothing."""
_DEFINITE = re.compile(r"\b(?:the|this|that|these|those) ((?:[a-z]+ ){0,2}[a-z]+)\b")


_LIGHT = r"(?:take|takes|taking|took|make|makes|making|made|do|does|doing|have|has|get|gets|give|gives)"
_EVENT_NOUNS = frozenset({"break", "pause", "rest", "breather", "breath", "moment", "beat", "look", "try", "go",
                          "shot", "turn", "stop", "wait", "halt", "second", "minute", "while", "stab", "attempt",
                          "pass", "round", "run", "lap", "loop", "change", "move", "copy", "repeat", "detour"})
"""The objects of a light verb that are events of the motion itself ("take a break", "make a pause",
"give it a go"): the reader asks about them or reads them; any other noun a light verb takes and
the reader does not know is an activity the plan cannot do ("take a picture", "make a beep")."""


def _light_objects(normal: str, lex: Lexicon, plan: frozenset[str]) -> list[str]:
    """The nouns of activities said with a light verb and an indefinite object at a clause start:
    "take a picture of the glass", "make a sound", "do a little dance" (the head is the first
    phrase's: a picture *of the glass* is still a picture)."""
    out: list[str] = []
    for m in _CLAUSE_START.finditer(normal):
        light = re.match(rf"{_LIGHT} (?:me |us |it |them |the \w+ )?(?:a|an|some) ", normal[m.end():]) or \
            re.match(r"(?:do|does|doing) (?:the|my|our|your|that|this|these|those) (?!same\b|other\b|rest\b)",
                     normal[m.end():])  # "do the cutting board too": a thing to clean, when the plan lacks it
        if light is None:
            continue
        toks = normal[m.end() + light.end():].split()
        head = _phrase_head(toks, 0, through_of=False)[0]
        measured = _phrase_head(toks, 0)[0]  # "a squirt of dish soap": the thing measured, when the plan lacks it
        if measured is not None and measured != head and _stranger(measured, lex, plan):
            out.append(measured)
        elif head is not None and head not in _EVENT_NOUNS and _stranger(head, lex, plan):
            out.append(head)
    return out


def _phrase_head(toks: list[str], k: int, through_of: bool = True) -> tuple[str | None, int]:
    """The head of the noun phrase starting at ``toks[k]`` (past its determiners) and where it ends
    (past "of" to the thing measured, "a drop of detergent", unless ``through_of`` is False)."""
    nouns, k = _phrase_nouns(toks, k, through_of)
    return (nouns[-1] if nouns else None), k


def _phrase_nouns(toks: list[str], k: int, through_of: bool = True) -> tuple[list[str], int]:
    """The words that can be nouns of the noun phrase starting at ``toks[k]``, its head last ("kitchen
    roll": a noun modifying another names the thing too), and where the phrase ends."""
    while True:
        while k < len(toks) and toks[k] in _NP_DET:
            k += 1
        phrase: list[str] = []
        while k < len(toks) and len(phrase) < 3 and re.fullmatch(r"[a-z]+", toks[k]):
            pos = parts_of_speech(toks[k])
            if toks[k] in FUNCTION_WORDS:
                if toks[k] in _FUNCTION_NOUNS and phrase:  # "the whole time": the function noun heads it
                    phrase.append(toks[k])
                    k += 1
                break
            if not pos and len(toks[k]) > 3 and k + 1 < len(toks) and toks[k + 1] not in FUNCTION_WORDS \
                    and "NOUN" in parts_of_speech(toks[k + 1]):
                k += 1  # "a microfibre cloth": a word the dictionary lacks, modifying the noun after it
                continue
            if not pos & {"NOUN", "ADJ"} and not (toks[k].endswith("ing") and "VERB" in pos):
                break
            phrase.append(toks[k])
            k += 1
        if phrase and k < len(toks) and toks[k] == "of" and through_of:
            k += 1
            continue  # "a drop of detergent", "a piece of cloth": the thing is after "of"
        nouns = [w for w in phrase if "NOUN" in parts_of_speech(w)
                 and not (w.endswith("ing") and "VERB" in parts_of_speech(w))]  # "scrubbing" modifies
        return nouns, k


def _antecedent(normal: str, before: int) -> str | None:
    """The head of the nearest definite noun phrase before offset ``before`` ("the floor is sticky,
    mop it": 'floor'), the referent of a pronoun object."""
    heads = [_phrase_head(m.group(0).split(), 1)[0] for m in _DEFINITE.finditer(normal[:before])]
    heads = [h for h in heads if h is not None]
    return heads[-1] if heads else None


def object_nouns(normal: str, lex: Lexicon, plan_words: set[str]) -> list[str]:
    """The heads of the noun phrases of ``normal`` that name a physical thing by their role in the
    clause and that the plan does not have. The roles: the object of a verb of handling or of "use",
    an instrument (``_HANDLE``), the object of a clause-initial verb ("sing a song", "water the
    plant"), and, with a verb of handling, putting or motion (``_MOVING``), the noun after a
    preposition of place ("into the mug", "under the tap"). A noun phrase is the words after the
    verb, past its determiners, while they can be nouns or adjectives ("a scrubbing brush", "a
    different angle"); its head is its last word that can be a noun, and for "a drop of X" (a
    measure of a thing) the head of the phrase after "of". A pronoun object ("mop it") stands for
    the nearest definite noun phrase before it. A head that is a noun of the reader (a point, an
    angle, the stiffness) or of the plan is no stranger."""
    toks = normal.split()
    plan = frozenset(plan_words)
    starts: list[int] = [m.end() for m in re.finditer(rf"(?<![\w-]){_HANDLE}\b", normal)]
    counted = {m.end() for m in re.finditer(r"(?<![\w-])(?:put|puts|add|adds|place|drop|throw|bring|use|fetch|grab)"
                                             r" \d+(?= [a-z])", normal)}
    starts += sorted(counted)  # "put 2 ice cubes in the glass": the count of the things handled
    for m in _CLAUSE_START.finditer(normal):
        verb = re.match(r"[a-z]+", normal[m.end():])
        if verb is not None and verb.group(0) not in _NOT_HANDLING and verb.group(0) not in FUNCTION_WORDS \
                and "VERB" in parts_of_speech(verb.group(0)):
            starts.append(m.end() + verb.end())
    starts += [m.end() for m in _WISHED.finditer(normal)]  # "i want coffee, not water": the thing wished
    for m in _PURPOSE.finditer(normal):  # "use the rest of the jug to water my cactus": the purpose's object
        if m.group("verb") not in _NOT_HANDLING and m.group("verb") not in FUNCTION_WORDS \
                and "VERB" in parts_of_speech(m.group("verb")):
            starts.append(m.end())
    if re.search(_MOVING, normal) or re.search(rf"(?<![\w-]){_HANDLE}\b", normal) or re.search(_FILLING, normal):
        starts += [m.end() for m in re.finditer(rf"\b{_PLACE_PREP}\b(?! your\b)", normal)]
    out: list[str] = []
    for m in re.finditer(_RESULT, normal):
        k = len(normal[:m.end()].split())
        if "into" not in m.group(0) and k < len(toks) and "VERB" in parts_of_speech(toks[k]):
            continue  # "make it look nicer", "make it touch": a causative, the verb is the wish
        head = _phrase_head(toks, k)[0]
        if head is not None and not parts_of_speech(head) & {"ADJ", "ADV"}:  # a noun, or an activity ("dance")
            out.append(head)
    for at in sorted(set(starts)):
        k = len(normal[:at].split())
        pronoun = k < len(toks) and toks[k] in _PRONOUN
        head = _antecedent(normal, at) if pronoun else _phrase_head(toks, k)[0]
        if head is not None:
            out.append(head)
        if not pronoun and head is not None and not _stranger(head, lex, plan) and head not in plan:
            nouns = _phrase_nouns(toks, k)[0]  # "a sheet of kitchen roll": 'roll' is the reader's, 'kitchen' not
            out += [w for w in nouns[:-1] if "ADJ" not in parts_of_speech(w) and _stranger(w, lex, plan)]
    return [w for w in out if _stranger(w, lex, plan)] + _light_objects(normal, lex, plan)


def _stranger(word: str, lex: Lexicon, plan_words: frozenset[str]) -> bool:
    """A noun that names nothing the plan or the reader has, in the plural too ("the midpoints")."""
    from lemminflect import getAllLemmas  # (loads its dictionary on first use)

    singular = {w for w in getAllLemmas(word).get("NOUN", ()) if w != word}
    if any(not _named_nothing(w, lex, plan_words) for w in singular):
        return False
    return _named_nothing(word, lex, plan_words)


_JUDGEMENTS = frozenset({"better", "worse", "nicer", "best", "properly", "correctly", "well", "right", "good"})
"""Words of a judgement of the result ("make the cleaning better", "clean better"): a vague wish the reader
asks about, never a thing the plan lacks (``lemminflect`` also lists them as nouns)."""
_REFLEXIVES = frozenset({"itself", "themselves", "yourself", "yourselves", "myself", "ourselves", "himself", "herself"})


def _named_nothing(word: str, lex: Lexicon, plan_words: frozenset[str]) -> bool:
    if word in _JUDGEMENTS:
        return False
    if word in plan_words or word in FUNCTION_WORDS or word in CONTEXT_WORDS or word in REGION_NOUNS \
            or word in _POSITION_NOUNS or word in lex.vocab or word in lex.object_words or len(word) < 3 \
            or word in _REFLEXIVES:  # "the pour itself is lovely": a pronoun, no thing
        return False
    return word_class(word, lex, plan_words, everything=False) is WordClass.UNKNOWN


def refusal(normal: str, scope: Scope, catalog: Catalog, lex: Lexicon) -> Refusal | None:
    """A refusal for a normalised request that asks for something out of scope, else None."""
    plan_words = set().union(*(_words(n) for n in scope.objects)) if scope.objects else set()
    said = set(re.findall(r"[a-z]+", normal))
    foreign = sorted(n for n in catalog.names if _words(n) <= said and not _words(n) & plan_words
                     and catalog.get(n).kind != "hand" and n != "table")
    what = ", ".join(f"the {n}" for n in sorted(scope.objects) if n != "hand")
    can = scope.can_do
    other = re.search(r"\b(?:a second|a 2nd|another|a new|a different|an other|1 more|the other|the second|the 2nd|"
                      r"the third|the 3rd) (\w+)\b", normal)
    if other is not None and other.group(1) in plan_words and other.group(1) in catalog.names:
        thing = other.group(1)  # "for a second glass": another object than the plan's one
        return Refusal(f"{other.group(0)} is not part of this plan: it uses one {thing} ({what}); nothing was "
                       "changed", (other.group(0),), can)
    if foreign:
        names = " and ".join(f"the {n}" for n in foreign)
        return Refusal(f"{names} {'is' if len(foreign) == 1 else 'are'} not part of this plan (it uses {what}); "
                       "nothing was changed", tuple(foreign), can)
    if scope.family == "pouring" and re.search(words.ACTIONS["clean"], normal) and not re.search(
            words.ACTIONS["pour"], normal.replace("pour", "")):
        poured = " into the ".join(scope.moves) if scope.moves is not None else " into the ".join(sorted(scope.objects))
        return Refusal(f"wiping or washing is not part of this pouring plan (it pours from the {poured}); nothing "
                       "was changed", ("wiping",), can)
    temperature = re.search(_TEMPERATURE, normal)
    if temperature:
        return Refusal(f"'{temperature.group(0)}': the temperature of what is poured is not something this plan "
                       f"can change (it uses {what}); nothing was changed", (temperature.group(0),), can)
    strange = object_nouns(normal, lex, plan_words)
    if strange:  # "pour orange juice", "use a scrubbing brush", "bring the bottle": a thing the plan lacks
        names = " and ".join(f"'{n}'" for n in dict.fromkeys(strange))
        return Refusal(f"{names}: not something this plan has (it uses {what}); nothing was changed",
                       tuple(dict.fromkeys(strange)), can)
    placing = re.search(_PLACING, normal)
    if placing and re.fullmatch(r"(?:drop|leave) it", placing.group(0)) and re.search(
            r"\b(?:steps?|poses?|points?|positions?|moves?)\b", normal[:placing.start()]):
        placing = None  # "that right edge step at the beginning, drop it": the step is dropped, not the object
    if placing:
        return Refusal("placing an object somewhere is not supported yet: this plan moves "
                       f"{what} only; nothing was changed", PLACING, can)
    return None


__all__ = ["PLACING", "Scope", "condition", "object_nouns", "refusal", "scope_of", "unknown_action"]
