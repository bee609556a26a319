"""The request as the interpreter's speller reads it, for the checks that read a request's words.

The effect check (``replan.refine.effects``) reads the request's own words, not any backend's
reading of them. It read them as typed, so a typo in a step list hid a step from it: "exchnage
steps 4 nd 5" asked about "a change of step 4" that "also changes step 5", and "swithc step 1
and stpe 3" the same about step 3, although both swaps were read right. Spelling is no reading:
:func:`spelled` is the request with the speller's corrections (``spelling``: numbers where
numbers stand, then words one or two edits from the reader's vocabulary and the plan's names),
the same corrections the interpreter makes first.
"""

from __future__ import annotations

import itertools
import re

from rapidfuzz.distance import OSA

from . import negation, spelling
from . import text as _text
from .units import SECOND_WORDS


def spelled(request: str, names: tuple[str, ...] = ()) -> str:
    """``request`` with the speller's corrections; ``names``: the plan's objects and points."""
    text, _ = transcript(request)
    text, _ = join_split(text)
    text, _ = too_for_to(text)
    text, _ = spelling.correct_step_numbers(text)
    names = tuple(sorted(set(names)))
    text, _ = spelling.correct(text, spelling.vocabulary(names), spelling.name_words(names))
    return text




# ---------------------------------------------------------------- words a transcript or a typist split

def join_split(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """Two words a transcript split ("the stiff ness"), joined where together they are a word of
    the reader's classes (``spelling.class_words``) and one of them is no word of the reader: both
    parts of three letters or more, so "a bit" or "to low" are never joined."""
    vocab = spelling.vocabulary(())
    classes = spelling.class_words()
    fixes: list[spelling.Correction] = []
    out, last = [], 0
    words = list(_WORD.finditer(text))
    k = 0
    while k < len(words):
        m = words[k]
        n = words[k + 1] if k + 1 < len(words) else None
        if n is not None and text[m.end():n.start()] == " ":
            a, b = m.group(0), n.group(0)
            whole = (a + b).lower()
            if whole in classes and (a.lower() not in vocab or b.lower() not in vocab):
                fixes.append(spelling.Correction(f"{a} {b}", whole))
                out.append(text[last:m.start()] + whole)
                last = n.end()
                k += 2
                continue
        k += 1
    out.append(text[last:])
    return "".join(out), tuple(fixes)


_WORD = re.compile(r"(?<![A-Za-z'])[A-Za-z]{3,}(?![A-Za-z'])")


# ---------------------------------------------------------------- "to" for "too" before a degree word

_TOO_AFTER = re.compile(
    r"\b(?P<verb>is|are|was|were|be|being|goes|go|going|went|moves|move|moving|runs|run|running|tilts|tilt|"
    r"tilting|turns|turning|pours|pour|pouring|comes|coming|gets|getting|feels|feel|seems|looks|it's|its|"
    r"way|far|much|bit|little|all|just)\s+(?P<to>to)\s+(?P<adj>[a-z]+)\b(?P<rest>\s*(?:$|[,.;!?]|and\b|but\b|"
    r"so\b|please\b|pls\b|now\b|at\b|on\b|in\b|for\b|there\b|here\b|make\b|can\b|could\b|slow|fast|quick))")
"""'to' where 'too' stands: after a verb of being or of the motion, or a degree ("goes to fast", "is
to slow", "way to much"), before a word that is only an adjective or adverb here, ending the
phrase. "Set the stiffness to low", "move it to high" keep their 'to': a noun or pronoun before it."""


def too_for_to(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with 'to' read as 'too' where it stands before a degree adjective (``_TOO_AFTER``)."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        adj = m.group("adj")
        pos = spelling.parts_of_speech(adj)
        if not pos & {"ADJ", "ADV"} or adj in _NOT_DEGREE:
            return m.group(0)
        fixes.append(spelling.Correction(f"to {adj}", f"too {adj}"))
        return m.group(0)[:m.start("to") - m.start()] + "too" + m.group(0)[m.end("to") - m.start():]

    return _TOO_AFTER.sub(fix, text), tuple(fixes)


_NOT_DEGREE = frozenset({"the", "a", "an", "it", "that", "this", "there", "here", "one", "two", "three", "four",
                         "five", "six", "seven", "eight", "nine", "ten", "left", "right", "top", "bottom", "center",
                         "centre", "middle", "start", "end", "back", "front", "side", "low", "medium", "high",
                         "minus", "plus", "zero"})
"""Words after 'to' that make it a 'to' of place or value ("goes to the left", "tilts to minus 45",
"go to low"): never read as 'too'."""


# ---------------------------------------------------------------- "till" for "tilt" after a determiner

_TILL = re.compile(r"\b(?P<det>the|that|this|its|their|each|every|step \d+ 's|step \d+s) "
                   r"(?P<till>till)\b", re.IGNORECASE)
"""'Till' as a conjunction or preposition ("wait till step 3", "till the end") never follows a
determiner; after one it is a noun, and the one noun of this reader it sounds like is 'tilt' ("the
till on step three", "its till"): a transcript's mishearing. Not after a quantifier: "pour more
till the glass is full" is until."""


def till_for_tilt(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with 'till' read as 'tilt' where it follows a determiner (``_TILL``)."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(f"{m.group('det')} till", f"{m.group('det')} tilt"))
        return f"{m.group('det')} tilt"

    return _TILL.sub(fix, text), tuple(fixes)




# ---------------------------------------------------------------- what a recogniser makes of speech

def transcript(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with what a speech recogniser wrote for the words meant, where the sentence's grammar
    decides (each step below says how), and the corrections made; the raw request goes in, before
    the speller and the normal form (whose hesitations, ``text._speech``, are dropped later).

    - :func:`discourse_yeah`: "so yeah", "and yeah" are one discourse marker, not a confirmation that
      ends a sentence ("it is too fast so yeah slow down the tilts": the complaint and its remedy
      stay one sentence, so they are read as one wish, not applied twice);
    - :func:`stutters`: a function word said twice ("the uh the rotation", "to to the center") once;
    - :func:`hesitant_repairs`: "uh no" / "um no" before words that repeat the start of what came
      just before ("make step two uh no step three slower") is a self-repair marker ("no wait");
    - :func:`step_number_repairs`: "step three no four" is step four;
    - :func:`step_homophones`: "to", "too", "for" after a bare step noun where no preposition or
      adverb can stand ("tilt step too more", "rotate step for to 45", "okay so step for should");
    - :func:`misheard_step`: a word that sounds like "step" before a bare number ("stab three");
    - :func:`unit_homophones`: "to", "too", "won", "tree" before a unit ("take too seconds");
    - :func:`number_one`: "the forty five one" is the step at 45 degrees, not the number 46;
    - :func:`so_slow`: "too fast so slow it down" is the conjunction and the verb, not "so slow";
    - :func:`right_opener`: "right so ..." opens the request, it names no side;
    - :func:`then_too`: "... and then step four too" is the same wish for step four;
    - :func:`component_topic`: "the tilt on step three make it ninety five": that tilt is 95;
    - :func:`spoken_numbers`: "point five seconds", "three quarters of a second", "a hundred and ten",
      "a sec and a half", "a quarter second", "thirty odd degrees";
    - :func:`typed_shorthand`: a typist's "s3" for step 3 and "2&3";
    - :func:`learner_comparatives`: "more long" is longer, "too much fast" too fast;
    - :func:`run_on_steps`: "step 2 three seconds step 3 four seconds" is two wishes;
    - :func:`sec_and_second`: "the sec and one" is the second one.
    """
    fixes: list[spelling.Correction] = []
    for fix in (discourse_yeah, stutters, hesitant_repairs, step_number_repairs, step_homophones, misheard_step,
                unit_homophones,
                number_one, so_slow, right_opener, then_too, component_topic,
                spoken_numbers, typed_shorthand, learner_comparatives, run_on_steps, sec_and_second):
        text, made = fix(text)
        fixes.extend(made)
    return text, tuple(fixes)


_HESITATION = _text._FILLERS
"""Hesitation sounds (``text._FILLERS``, the one list; here on the raw request)."""

_YEAH_AFTER = re.compile(r"\b(?P<marker>so|and|but|okay|ok|alright|then)(?P<comma>\s*,)?\s+(?:yeah|yep|yup)\b(?:\s*,)?",
                         re.IGNORECASE)
""""yeah" after a conjunction or an opening marker: the two are one discourse marker ("so yeah",
"okay yeah"); alone, between two words, "yeah" confirms and ends a sentence (``text._speech``)."""


_YEAH = re.compile(r"\by(?:eah|ep|up)\b", re.IGNORECASE)
_YEAH_END = re.compile(r"\s*,?\s*\b(?:so|and|okay|ok)\s*,?\s+(?:yeah|yep|yup)\s*[.!]*\s*$", re.IGNORECASE)


_YEAH_TOPIC = re.compile(r"(?<=[a-z0-9])\s*,?\s+(?:yeah|yep|yup)\s*,?\s+"
                         r"(?=[a-z]+\s+(?:it|that|them|this|those|these)\b)", re.IGNORECASE)
""""yeah" before a verb whose object is a pronoun ("the last one yeah make it slower", "the tilting
back yeah make that slower"): the pronoun stands for what was said before "yeah", so the two are
one sentence (a topic and the wish about it), joined by a comma; split, the wish lost its step."""


def discourse_yeah(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with "yeah" dropped where it follows a conjunction or an opening marker (``_YEAH_AFTER``),
    read as a comma before a verb with a pronoun object (``_YEAH_TOPIC``); at the very end, "so yeah"
    says nothing at all."""
    fixes: list[spelling.Correction] = []
    if not _YEAH.search(text):
        return text, ()

    def fix(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group(0).strip(" ,"), m.group("marker")))
        return m.group("marker")

    end = _YEAH_END.search(text)
    if end is not None:  # "... make it faster so yeah": nothing more is said
        text = text[:end.start()]
    out = _YEAH_AFTER.sub(fix, text)

    def topic(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group(0).strip(" ,"), ","))
        return ", "

    out = _YEAH_TOPIC.sub(topic, out)
    return out, tuple(fixes)


_STUTTERED = ("the", "a", "an", "to", "on", "at", "in", "of", "for", "it", "its", "this", "step", "steps", "make",
              "is", "i", "and", "so", "with", "from", "by", "be", "can", "you")
_STUTTER = re.compile(rf"\b(?P<word>{'|'.join(_STUTTERED)})(?P<between>(?:\s*,?\s+{_HESITATION}\b)*\s*,?)\s+"
                      rf"(?P=word)\b", re.IGNORECASE)
"""A function word (or "make", "step") said twice in a row, with or
without a hesitation between: a speaker's restart, never two words ("that that" is grammatical and
is not in the list; numbers are never collapsed, "steps 2 2" is no restart)."""


_RESTART = re.compile(rf"(?P<lead>(?:^|[,.;!?]|\b(?:like|so|okay|ok|and|then|well|now|{_HESITATION})\b)\s*)"
                      rf"(?P<word>[a-z]+)(?:\s*,?\s+{_HESITATION}\b)*\s*,?\s+(?P=word)\b", re.IGNORECASE)
"""Any word said twice where a clause starts (at the start, after punctuation, an opener or a
hesitation: "like pour pour less", "so tilt tilt it more"): the speaker starting again. Inside a
clause only the words of ``_STUTTER`` are: "the last tilt tilt it more" is a noun and a verb."""
_WORDS = re.compile(r"[a-z']+")
_HESITATION_WORD = re.compile(_HESITATION)
_NEVER_RESTART = frozenset({"no", "very", "really", "much", "so", "way", "bit", "more", "less", "again"})
"""Words whose repetition says something ("no no": a repair; "much much more": a degree)."""


def stutters(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with a restarted word said once (``_STUTTER``, ``_RESTART``); numbers never collapse."""
    fixes: list[spelling.Correction] = []
    said = [w for w in _WORDS.findall(text.lower()) if not _HESITATION_WORD.fullmatch(w)]
    if all(a != b for a, b in itertools.pairwise(said)):
        return text, ()  # no word said twice in a row: nothing to read (the regexes below are the costly part)

    def fix(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group(0).strip(), m.group("word")))
        return m.group("word")

    def restart(m: re.Match[str]) -> str:
        word = m.group("word").lower()
        if word in _NEVER_RESTART or word in spelling.NUMBER_WORDS:
            return m.group(0)
        fixes.append(spelling.Correction(m.group(0)[len(m.group("lead")):], m.group("word")))
        return m.group("lead") + m.group("word")

    for _ in range(2):  # "the the the"
        text = _STUTTER.sub(fix, text)
    text = _RESTART.sub(restart, text)
    return text, tuple(fixes)


_TENS = ("twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety")
_TEENS = ("ten", "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen")
_ONES = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine")
_NUMBER_ONE = re.compile(
    rf"\b(?P<det>the|that|this)\s+(?P<num>(?:minus\s+|negative\s+)?(?:(?:{'|'.join(_TENS)})(?:[\s-](?:{'|'.join(_ONES)}))?"
    rf"|{'|'.join(_TEENS)}|\d{{2,3}}))\s+(?P<one>one)\b"
    r"(?!\s+(?:degrees?|deg|seconds?|secs?|s|and|point|hundred)\b)", re.IGNORECASE)
"""A determiner, a number of ten or more and the pronoun "one" ("the forty five one", "that minus
ninety one", "the 45 one"): the step with that angle, not the number 46 or 91; the number words
would otherwise run into one number (``text._numbers``). A unit after "one" makes it part of the
number ("the ninety one degrees"); a one-digit number before "one" is left alone (a step's number
and an angle are as likely there)."""


def number_one(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with "degree" put between a number and the pronoun "one" after a determiner
    (``_NUMBER_ONE``): "the forty five one" is "the forty five degree one", a reference the reader
    resolves (and asks about where several steps have that angle)."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        read = f"{m.group('det')} {m.group('num')} degree {m.group('one')}"
        fixes.append(spelling.Correction(m.group(0), read))
        return read

    return _NUMBER_ONE.sub(fix, text), tuple(fixes)


_HESITANT_NO = re.compile(rf"(?<=[a-z0-9])(?P<marker>\s*,?\s+{_HESITATION}\s*,?\s+no)\s*,?\s+(?P<repair>[a-z0-9].*)$",
                          re.IGNORECASE)
_REPAIR_ONSET_FUNCTION = frozenset({"the", "a", "an", "at", "to", "on", "in", "into", "over", "above", "by", "for",
                                    "from", "after", "before", "with", "and", "of", "it", "make", "be"})
_NUMBER = re.compile(rf"-?\d+(?:\.\d+)?|{'|'.join(spelling.CARDINAL_WORDS)}")
_CARDINAL_WORDS = "|".join(w for w in spelling.CARDINAL_WORDS if w not in ("zero", "hundred"))
_CLASSES = _text._SWAPPABLE
"""Word classes whose words repair one another ("faster uh no slower", "the top uh no bottom"), the
classes ``text._self_repairs`` reads the repair with once the marker is a repair marker."""


_STEP_NUMBER_NO = re.compile(
    rf"\b(?P<noun>steps?|poses?)\s+(?P<old>\d+|{_CARDINAL_WORDS})\s*,?\s+no\s*,?\s+(?P<new>\d+|{_CARDINAL_WORDS})\b"
    r"(?!\s*(?:s|secs?|seconds?|mins?|minutes?|deg|degrees?|times|%|percent|more|less|point|and a half)\b|\.\d|°)",
    re.IGNORECASE)


_NUMBER_WORDS_SAID = rf"(?:-?\d+(?:\.\d+)?|(?:minus\s+)?(?:{_CARDINAL_WORDS})(?:\s+(?:{_CARDINAL_WORDS}))?)"
_VALUE_NO = re.compile(
    rf"\b(?P<lead>to|by|at|take|takes|be|of|for)\s+(?P<old>{_NUMBER_WORDS_SAID})(?P<unit>\s+(?:s|secs?|seconds?|deg|degrees?))?"
    rf"\s*,?\s+no\s*,?\s+(?P<new>{_NUMBER_WORDS_SAID})\b(?!\s+(?:more|less|further|longer|shorter)\b)", re.IGNORECASE)


def step_number_repairs(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with a step number repaired by a bare "no" and another number ("set step three no four
    to sixty", "make step 2 no 3 slower") read as the number said last: after a step's number, "no"
    cannot be the determiner of what follows (no noun follows), so it is the repair marker. A number
    with a unit after it ("step three no four seconds") may be the value said instead, and stays.
    The same for a value after its preposition or verb ("rotate it to forty five no fifty degrees",
    "take 2 no 3 seconds": it asked about the first), unless a comparative follows ("by 2 no more")."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group(0), f"{m.group('noun')} {m.group('new')}"))
        return f"{m.group('noun')} {m.group('new')}"

    def value(m: re.Match[str]) -> str:  # "to forty five no fifty degrees": the value said last
        fixes.append(spelling.Correction(m.group(0), f"{m.group('lead')} {m.group('new')}"))
        return f"{m.group('lead')} {m.group('new')}"

    text = _STEP_NUMBER_NO.sub(fix, text)
    return _VALUE_NO.sub(value, text), tuple(fixes)


def hesitant_repairs(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with a hesitation and "no" read as the repair marker "no wait" where the words after
    it start again what the last words before it said: the same first word (two where it is a
    function word) among the eight words before, a number after a number among the last four, or a
    word of the class of one among the last three ("faster uh no slower"). A hesitant "no" before
    anything else is a plain "no" ("there is uh no need to hurry") and stays."""
    fixes: list[spelling.Correction] = []
    for _ in range(2):
        m = _HESITANT_NO.search(text)
        if m is None:
            break
        before = re.findall(r"[a-z0-9.-]+", text[:m.start()].lower())
        repair = re.findall(r"[a-z0-9.-]+", m.group("repair").lower())
        first = repair[0]
        onset = repair[:2] if first in _REPAIR_ONSET_FUNCTION and len(repair) > 1 else repair[:1]
        n = len(onset)
        restarts = any(before[k:k + n] == onset for k in range(max(0, len(before) - 8), len(before) - n + 1))
        restarts = restarts or (_NUMBER.fullmatch(first) is not None and any(
            _NUMBER.fullmatch(w) for w in before[-4:]))
        restarts = restarts or any(first in group and group & set(before[-3:]) for group in _CLASSES)
        if not restarts:
            break
        fixes.append(spelling.Correction(m.group("marker").strip(" ,"), "no wait"))
        text = text[:m.start("marker")] + " no wait" + text[m.end("marker"):]
    return text, tuple(fixes)


_COMPARATIVES = ("more", "less", "further", "farther", "faster", "slower", "quicker", "deeper", "shallower", "steeper",
                 "stiffer", "softer", "longer", "shorter", "closer", "gentler", "harder", "flatter")
_PREPOSITIONS = ("to", "at", "by", "from", "into", "onto", "with", "under", "above", "below", "up", "down", "off", "on",
                 "in")
_STEP_HOMOPHONE = re.compile(r"\b(?P<noun>steps?)\s+(?P<said>to|too|tu|for|fore|won|tree|ate|sicks)\b"
                             rf"(?=(?:\s*,?\s+(?:{_HESITATION}|like)\b)*\s*,?"  # "step to uh slower"
                             r"\s+(?:(?:a bit|a little|a tad|a touch|slightly|much|way|even|a lot)\s+)?"
                             r"(?P<next>[a-z]+)\b|\s*$)", re.IGNORECASE)
_NOT_FUNCTION = frozenset({"won", "tree", "ate", "sicks"})
"""Homophones that are no function word of a step phrase: after a bare step noun they are the number
wherever they stand (``spelling.correct_step_numbers``), here also after an opener of speech."""
_OPENERS = frozenset({"so", "okay", "ok", "alright", "well", "now", "then", "and", "yeah", "right", "oh"})
"""Words that open a request or a clause in speech ("okay so step for ..."): before a step noun they
modify nothing, so the step noun stands bare before its number."""


def step_homophones(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with "to", "too", "for" after a bare step noun read as the number they sound like where
    the next word rules out the function word: a comparative, with or without a degree before it ("tilt
    step too more", "tilt step to a bit further": no "too more", no "to more" after a bare noun) or a
    preposition ("rotate step for to 45": a preposition has a noun phrase after it, never another
    preposition). A step noun after an opener of speech ("okay so step for should be ...", "so step
    won should be slower") is bare like one at the start, in the contexts of
    ``spelling._NUMBER_FOLLOWS`` too, and "won", "tree" there are the number anywhere. A step noun in
    a noun phrase ("a step to the center", "that step too") keeps its words."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        before = text[:m.start()]
        words_before = re.findall(r"[a-z]+|[,.;!?]", before.lower())
        opened = bool(words_before) and words_before[-1] in _OPENERS
        if not opened and spelling._noun_phrase_step(before):
            return m.group(0)
        nxt = (m.group("next") or "").lower()
        follows = nxt in _COMPARATIVES or nxt in _PREPOSITIONS or (opened and m.group("said").lower() in _NOT_FUNCTION)
        if not follows and not (opened and spelling._NUMBER_FOLLOWS.match(text, m.end())):
            return m.group(0)
        read = spelling.NUMBER_HOMOPHONES[m.group("said").lower()]
        fixes.append(spelling.Correction(m.group("said"), read))
        return f"{m.group('noun')} {read}"

    return _STEP_HOMOPHONE.sub(fix, text), tuple(fixes)


_CARDINAL_OR_DIGITS = rf"(?:\d+|{'|'.join(w for w in spelling.CARDINAL_WORDS if w != 'hundred')})"
_LIKE_STEP = re.compile(rf"\b(?P<said>[a-z]{{3,5}})\s+(?={_CARDINAL_OR_DIGITS}\b"
                        rf"(?!\s+(?:{SECOND_WORDS}|minutes?|mins?|times|deg|degrees?|ml|percent|%)\b))",
                        re.IGNORECASE)


def misheard_step(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with "step" for a word that sounds like it before a bare number (no unit after it):
    one edit from "step" or "steps", or a four-letter "st" word two edits away ("stab three", "stem
    4", "stub two"), that is no word of the reader's classes (``spelling.class_words``: "stay",
    "steep" keep their meaning) and no number word. ``spelling.correct_step_numbers`` knows the
    commonest of them ("stop three") already; this reads the rest of the class the same way."""
    classes = spelling.class_words()
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        said = m.group("said").lower()
        if said in ("step", "steps") or said in classes or said in spelling.NUMBER_WORDS:
            return m.group(0)
        near = min(OSA.distance(said, "step"), OSA.distance(said, "steps"))
        if not (near == 1 or (near == 2 and len(said) == 4 and said.startswith("st"))):
            return m.group(0)
        fixes.append(spelling.Correction(m.group("said"), "step"))
        return m.group(0).replace(m.group("said"), "step", 1)

    return _LIKE_STEP.sub(fix, text), tuple(fixes)


_UNIT_HOMOPHONE = re.compile(r"\b(?P<said>to|too|tu|won|tree|ate)\s+(?=(?:more\s+|extra\s+|whole\s+|full\s+)?"
                             r"(?P<unit>seconds|secs|degrees|degrease|times)\b)", re.IGNORECASE)
"""A homophone of a number before a plural unit ("take too seconds", "tilt it to more degrees",
"repeat it tree times"): a unit in the plural needs a count before it, and no preposition or adverb
of this reader stands there."""
_FOR_TIMES = re.compile(r"\b(?P<said>for|fore)\s+(?=(?:more\s+|extra\s+|whole\s+|full\s+)?times\b)",
                        re.IGNORECASE)
""""for times": four ("do the whole wipe for times" was a contact edit with no repetition: silently
wrong); "for" has a determiner after it before a plural noun ("for the times"), never a bare "times"."""
_COUNTED_STEPS = re.compile(r"\b(?P<det>the|those|these|your)\s+"
                            r"(?P<which>first|last|next|final|other|previous|middle)\s+"
                            r"(?P<said>to|too|tu|for|fore|tree|won)\s+(?=(?:steps|poses|ones|points|moves|tilts|"
                            r"positions|waypoints)\b)", re.IGNORECASE)
"""A count's homophone between "the last" / "the first" and a plural step noun ("the last to steps",
"the first for ones" asked): a preposition cannot stand between an adjective and its noun."""


def unit_homophones(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with the number a homophone stands for before a plural unit (``_UNIT_HOMOPHONE``,
    ``_FOR_TIMES``) and between "the last" and a plural step noun (``_COUNTED_STEPS``)."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        read = spelling.NUMBER_HOMOPHONES[m.group("said").lower()]
        fixes.append(spelling.Correction(m.group("said"), read))
        return read + " "

    def counted(m: re.Match[str]) -> str:
        read = spelling.NUMBER_HOMOPHONES[m.group("said").lower()]
        fixes.append(spelling.Correction(m.group("said"), read))
        return f"{m.group('det')} {m.group('which')} {read} "

    text = _UNIT_HOMOPHONE.sub(fix, text)
    text = _FOR_TIMES.sub(fix, text)
    return _COUNTED_STEPS.sub(counted, text), tuple(fixes)


# ---------------------------------------------------------------- "right so": an opener, not a side

_RIGHT_OPENER = re.compile(r"(?:^|(?<=[.!?;])\s*)(?P<right>right|alright)\s*,?\s+(?=(?:so|okay|ok|then|and|now|well|"
                           rf"{_HESITATION})\b)", re.IGNORECASE)
"""'Right' opening a request before another opener ("right so the last step ...", "right okay um
..."): a discourse marker of speech. Read as a side it made the step's point the right rim."""


def right_opener(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` without an opening "right" before another opener (``_RIGHT_OPENER``)."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group(0).strip(), ""))
        return ""

    return _RIGHT_OPENER.sub(fix, text), tuple(fixes)


_THEN_TOO = re.compile(rf"\band then(?:\s+{_HESITATION}\b)*\s*,?\s+(?P<steps>steps? [a-z0-9]+(?: and [a-z0-9]+)?) "
                       r"(?P<too>too|as well|also)\b", re.IGNORECASE)
"""'And then step four too' after a wish: the same wish for that step, not a next action ("make
step two touch and then um step four too"); "then" only joins the run-on. Only where the words
before name a step whose wish it repeats: "go to the center and then step four too" stays (asked)."""


def then_too(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with "and then" read as "and" before a step and "too" (``_THEN_TOO``)."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        if not re.search(r"\b(?:steps?|poses?)\b", text[:m.start()], re.IGNORECASE):
            return m.group(0)
        fixes.append(spelling.Correction(m.group(0), f"and {m.group('steps')} {m.group('too')}"))
        return f"and {m.group('steps')} {m.group('too')}"

    return _THEN_TOO.sub(fix, text), tuple(fixes)


# ---------------------------------------------------------------- "the tilt on step 3 make it 95"

_COMPONENT = r"(?:tilt|tilting|till|rotation|turning|turn|angle|twist)"
_VALUE_AHEAD = (rf"(?=(?:minus\s+|negative\s+)?(?:\d|{'|'.join(spelling.CARDINAL_WORDS)})\b"
                rf"(?![^,.;]{{0,30}}\b(?:{SECOND_WORDS}|minutes?|ml|percent|times)\b))")
_TOPIC_VALUE = re.compile(
    rf"\b(?P<np>(?:the|its|that) {_COMPONENT} (?:on|of|in|for|at) (?:step|pose) [a-z0-9]+)\s*,?\s+"
    rf"(?:(?:can you|could you|please|just) )?(?:make|set|put|change) (?:it|that|this)(?: to)?\s+(?:like\s+)?"
    rf"{_VALUE_AHEAD}"
    rf"|\b(?:make|set) (?P<np2>the {_COMPONENT} (?:on|of|in|for|at) (?:step|pose) [a-z0-9]+)\s+(?:like\s+)?"
    rf"{_VALUE_AHEAD}",
    re.IGNORECASE)
"""A rotation said as a topic and a bare value said of it ("the tilt on step three make it ninety five",
"the turning on step four, set it to fifteen", "make the rotation on step four like zero"): the value
is that component's, as in "the tilt on step three should be 95", which the reader reads. A value
with a unit of time or amount after it is no angle and is left alone."""


def component_topic(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with a rotation's topic and its bare value said as "the <component> on step N should be
    <value>" (``_TOPIC_VALUE``)."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        np = m.group("np") or m.group("np2")
        fixes.append(spelling.Correction(m.group(0).strip(), f"{np} should be"))
        return f"{np} should be "

    return _TOPIC_VALUE.sub(fix, text), tuple(fixes)


# ---------------------------------------------------------------- numbers said the way people say them

_DIGIT_WORDS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine")
_POINT = re.compile(rf"\b(?P<before>[a-z]+)\s+point\s+(?P<digits>(?:{'|'.join(_DIGIT_WORDS)})"
                    rf"(?:\s+(?:{'|'.join(_DIGIT_WORDS)}))*)\b"
                    r"(?=\s+(?:more\s+|extra\s+)?(?:s|secs?|seconds?|minutes?|mins?|deg|degrees?)\b)", re.IGNORECASE)
_POINT_NOUN_BEFORE = frozenset({"the", "a", "an", "that", "this", "mid", "middle", "each", "every", "any", "which",
                                "end", "start", "same", "other", "another", "interaction", "center", "centre", "one",
                                "that's", "its", "zero", "oh"} | set(_DIGIT_WORDS[1:]))
"""Words after which "point" is the noun ("the mid point five", "that point two") or already has its
whole number ("one point two"): there it is no decimal point said without a zero. Without a unit
after the digits "point" is a step's noun as well ("raise point two so it clears the rim"), so a
unit must follow ("take point five seconds")."""
_QUARTERS = re.compile(r"\b(?P<n>two|three) quarters? of an? (?P<unit>second|minute)\b", re.IGNORECASE)
_NUMBER_SAID = rf"(?:\d+|{'|'.join(w for w in spelling.CARDINAL_WORDS if w != 'hundred')})"
_HALF_UNIT = r"(?:sec|secs|second|seconds|min|mins|minute|minutes)"
_HALVES = re.compile(rf"\b(?:(?P<whole>an?|another|one more|1 more)\s+(?P<more>(?:extra|more|additional)\s+)?"
                     rf"(?P<unit>{_HALF_UNIT})\s+and\s+(?:a\s+half|half(?!\s+(?:the|a|an|of|its|their|that|this|as)\b))"
                     rf"|(?P<whole2>{_NUMBER_SAID})\s+and\s+half(?=\s+{_HALF_UNIT}\b)"
                     rf"|(?P<whole3>{_NUMBER_SAID})\s+(?P<unit3>{_HALF_UNIT})\s+and\s+half"
                     r"(?!\s+(?:the|a|an|of|its|their|that|this|as)\b))\b", re.IGNORECASE)
"""A whole and a half of a time said the short way: "a sec and a half" (it read "a sec" as 1 s and
dropped the half: silently 1 s), "a min and a half", "an extra second and a half" (read as one second
more: silently 1 s), "two second and half" (silently 2 s), "two and
half seconds" (the article dropped, as a learner or a recogniser writes it: it asked). Read as "1.5
seconds", "an extra 1.5 seconds", "two and a half"."""


_ROUGHLY = re.compile(rf"\b(?P<n>\d+|{_NUMBER_SAID})(?:\s+odd(?=\s+(?:{_HALF_UNIT}|deg|degrees?|°)\b)|\s*-?\s*ish\b)",
                      re.IGNORECASE)
"""A number said as a round figure: "thirty odd degrees" (before a unit: "odd" between the number and
its unit hid the value, and it asked), "forty-ish", "fortyish" (it read "ish" as "wish"): about
that number, which the reader reads as the number ("the odd steps", "one odd thing" keep "odd")."""


_PART_UNIT = re.compile(rf"(?<!\band )(?<!\band a )\b(?:(?:a|one)\s+)?(?P<part>half|quarter)(?:\s+|\s*-\s*)"
                        rf"(?P<unit>{_HALF_UNIT})\b(?!\s+of\b)",
                        re.IGNORECASE)
"""A fraction said as the adjective of its unit: "a half second faster", "a quarter second" (read as
a change of speed: x0.667, or as a quarter less of the step's time: 1.35 s; both silently wrong),
"a half-second": 0.5 and 0.25 of the unit. "half a second", "a quarter of a second" and "one and a
half seconds" the normal form reads already."""


_HALF_AGAIN = re.compile(r"\bhalf\s+again\s+as\s+(?P<adj>long|slow)\b|\bhalf\s+as\s+(?P<adj2>long|slow)\s+again\b",
                         re.IGNORECASE)
""""Half again as long" (or "half as long again"): 1.5 times as long; it was read as a repetition of
the step ("again") and a slower step (silently wrong). "half as long" (0.5 times) keeps its words."""
_DECIMAL_COMMA = re.compile(r"(?<!step )(?<!steps )(?<!pose )(?<!poses )(?<![\d,])(?P<whole>\d+),(?P<part>\d{1,2})"
                            r"(?=\s*(?:s|secs?|seconds?|deg|degrees?|°)(?![a-z]))", re.IGNORECASE)
"""A decimal written with a comma, as much of the world writes it, before a unit ("step 2 2,5 seconds"
set 5 s: silently wrong): the decimal point. After a step noun ("steps 2,5 ...") the comma lists
steps and stays."""


def spoken_numbers(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with numbers said as people say them written the way the number reader reads them:
    a decimal said without its zero ("take point five seconds": 0.5, it read 5), "three quarters of
    a second" (0.75; it read 0.5), "a hundred and ten" (one hundred and ten; it asked)."""
    fixes: list[spelling.Correction] = []

    def point(m: re.Match[str]) -> str:
        if m.group("before").lower() in _POINT_NOUN_BEFORE:
            return m.group(0)
        fixes.append(spelling.Correction(f"point {m.group('digits')}", f"zero point {m.group('digits')}"))
        return f"{m.group('before')} zero point {m.group('digits')}"

    def quarters(m: re.Match[str]) -> str:
        value = {"two": 0.5, "three": 0.75}[m.group("n").lower()]
        fixes.append(spelling.Correction(m.group(0), f"{value:g} {m.group('unit')}s"))
        return f"{value:g} {m.group('unit')}s"

    def halves(m: re.Match[str]) -> str:
        if m.group("whole2"):
            read = f"{m.group('whole2')} and a half"
        elif m.group("whole3"):  # "two second and half": the article dropped after the unit
            read = f"{m.group('whole3')} {m.group('unit3')} and a half"
        else:  # "an extra second and a half": 1.5 seconds more ("an extra second" was read, the half dropped)
            unit = "minutes" if m.group("unit").lower().startswith("m") else "seconds"
            if m.group("whole").lower() in ("another", "one more", "1 more"):
                read = f"1.5 more {unit}"
            else:
                read = f"an {m.group('more')}1.5 {unit}" if m.group("more") else f"1.5 {unit}"
        fixes.append(spelling.Correction(m.group(0), read))
        return read

    text = _POINT.sub(point, text)
    text = _QUARTERS.sub(quarters, text)
    text = _HALVES.sub(halves, text)

    def about(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group(0), f"about {m.group('n')}"))
        return f"about {m.group('n')}"

    text = _ROUGHLY.sub(about, text)

    def part(m: re.Match[str]) -> str:
        value = {"half": 0.5, "quarter": 0.25}[m.group("part").lower()]
        read = f"{value:g} {m.group('unit')}"
        fixes.append(spelling.Correction(m.group(0), read))
        return read

    text = _PART_UNIT.sub(part, text)

    def again(m: re.Match[str]) -> str:
        read = f"1.5 times as {m.group('adj') or m.group('adj2')}"
        fixes.append(spelling.Correction(m.group(0), read))
        return read

    text = _HALF_AGAIN.sub(again, text)

    def comma(m: re.Match[str]) -> str:
        read = f"{m.group('whole')}.{m.group('part')}"
        fixes.append(spelling.Correction(m.group(0), read))
        return read

    text = _DECIMAL_COMMA.sub(comma, text)
    if re.search(r"\ba hundred\b", text, re.IGNORECASE):
        fixes.append(spelling.Correction("a hundred", "one hundred"))
        text = re.sub(r"\ba hundred\b", "one hundred", text, flags=re.IGNORECASE)
    return text, tuple(fixes)


# ---------------------------------------------------------------- comparatives a learner of English says

_TOO_MUCH_OF = ("careful", "cautious", "strong", "strongly", "quickly", "slowly", "sudden", "rough", "early", "late")
"""Adjectives with no comparative of the reader's that a learner grades with "too much" ("too much careful"),
besides the ones of :data:`negation.ANALYTIC_COMPARATIVES`."""
_MORE_ADJECTIVE = re.compile(
    rf"\b(?P<said>(?:more\s+(?P<adj>{'|'.join(negation.ANALYTIC_COMPARATIVES)})|(?:too much|much too)\s+"
    rf"(?P<graded>{'|'.join((*negation.ANALYTIC_COMPARATIVES, *_TOO_MUCH_OF))})))\b(?!\s+(?:than|as)\b)", re.IGNORECASE)


_COMPARATIVE_AMOUNT = re.compile(
    rf"\b(?P<comparative>longer|shorter|slower|faster|quicker)\s+(?P<amount>(?:a|an|one|{_NUMBER_SAID}|\d+\.\d+)"
    rf"(?:\s+and\s+a\s+half)?\s+(?:{_HALF_UNIT}|s)\b)(?!\s+(?:than|in total|total|overall)\b)", re.IGNORECASE)
"""A comparative with its amount after it, in a learner's word order ("make step 1 longer one second",
"step 1 slower 2 seconds" set the step to that time: silently wrong): the change is by the amount, as
"one second longer" is read."""


def learner_comparatives(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with the comparatives a learner of English builds word by word: "more long" is
    "longer" (it asked: "more" before an adjective of one syllable was read only for "slow" and
    "fast"), and "too much fast" is "too fast" (the degree "too" said with "much": it asked).
    "more" before a noun ("more force") and "too much" before one ("too much pressure") keep
    their words."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        adj = m.group("adj")
        read = negation.ANALYTIC_COMPARATIVES[adj.lower()] if adj else f"too {m.group('graded').lower()}"
        fixes.append(spelling.Correction(m.group("said"), read))
        return read

    def amount(m: re.Match[str]) -> str:
        read = f"{m.group('comparative')} by {m.group('amount')}"
        fixes.append(spelling.Correction(m.group(0), read))
        return read

    text = _MORE_ADJECTIVE.sub(fix, text)
    return _COMPARATIVE_AMOUNT.sub(amount, text), tuple(fixes)


# ---------------------------------------------------------------- "the sec and step": the second step

_SEC_AND = re.compile(r"\b(?P<det>the|that|this|your)\s+(?P<said>sec\s+and|seck\s+and|sec\s+end)"
                      r"(?=\s+(?:step|one|tilt|pose|move|movement|motion|position|point|stop|waypoint)\b)",
                      re.IGNORECASE)


def sec_and_second(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with "sec and" between a determiner and a step noun read as "second", the word a
    recogniser split ("make the sec and one faster" made every step faster: silently wrong; "the sec
    and step" asked). "Sec" is no noun a determiner takes before "and" and a step noun; "take a sec
    and step 3 ..." keeps its words."""
    fixes: list[spelling.Correction] = []

    def fix(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group("said"), "second"))
        return f"{m.group('det')} second"

    return _SEC_AND.sub(fix, text), tuple(fixes)


# ---------------------------------------------------------------- a run-on of wishes about steps

_RUN_ON_TOKEN = re.compile(r"[a-z0-9.'-]+|[,.;:!?+&]", re.IGNORECASE)
_STEP_NUMBER = re.compile(rf"\d+|{_CARDINAL_WORDS}", re.IGNORECASE)
_VALUE_END = frozenset({"s", "sec", "secs", "second", "seconds", "deg", "degree", "degrees", "touching", "touch",
                        "above", "below", *(c for c in _COMPARATIVES if c not in ("more", "less"))})
"""Words that end what a wish says of its step: a unit after its number, a comparative, a height."""


def run_on_steps(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with "and" put between two wishes about steps said in one breath without a
    conjunction ("step 2 three seconds step 3 four seconds" asked; "step two to sixty step three to
    thirty" read "step three to thirty" as a range): where a step reference follows right after the
    value or the comparative that ends a wish about an earlier step ("... three seconds", "... to
    sixty", "... slower"), and its own words hold a value too. A step after a preposition ("move step
    2 after step 3", "slower than step 3"), after a value with no step before it ("slow down by 2
    seconds steps 3 and 4") or with nothing said of it ("... step 3 too") keeps the words as said."""
    tokens = list(_RUN_ON_TOKEN.finditer(text))
    words = [t.group(0).lower() for t in tokens]
    refs = [k for k in range(len(words) - 1) if words[k] in ("step", "steps") and _STEP_NUMBER.fullmatch(words[k + 1])]
    fixes: list[spelling.Correction] = []
    cut: list[int] = []
    for i, j in itertools.pairwise(refs):
        between = [w for w in words[i + 2:j] if w != "like" and not _HESITATION_WORD.fullmatch(w)]
        before = between[-1] if between else ""
        if not between or any(w in ",.;:!?+&" or w in ("and", "then", "or", "but") for w in between):
            continue
        said_value = before in _VALUE_END or (_NUMBER.fullmatch(before) is not None and before not in ("one",))
        end = next((r for r in refs if r > j), len(words))
        after = words[j + 2:end]
        if said_value and any(w in _VALUE_END or _NUMBER.fullmatch(w) for w in after):
            cut.append(tokens[j].start())
            ref = f"{words[j]} {words[j + 1]}"
            fixes.append(spelling.Correction(f"{before} {ref}", f"{before} and {ref}"))
    for at in reversed(cut):
        text = text[:at] + "and " + text[at:]
    return text, tuple(fixes)


# ---------------------------------------------------------------- a fast typist's shorthand

_STEP_S = re.compile(r"(?<![\w'])(?<!\d\.)(?<![a-z]-)(?P<said>(?:s|st|stp)(?P<n>\d{1,2}))"
                     r"(?![\w%°])(?!\.\d)(?!-(?!>|st?p?\d))", re.IGNORECASE)
"""'s3', 'st2', 'stp4': a typist's step noun cut short before its number ("stone" is no step); an arrow
("s1->3s") or a range ("s2-s4") may follow it."""
_AMPERSAND = re.compile(r"(?<=[\w)])\s*&\s*(?=[\w(])")
_PLUS = re.compile(r"(?<![\w.+])(?<!\bby)(?<!\bby )(?P<space>\s*)(?<!\bby )\+(?=\d)", re.IGNORECASE)
"""A signed value with its plus sign ("rot s3 +15", "step 3 +2s"): a change by that much, as "by
+15" is read (the value was set: step 3 turned to 15°, silently wrong); "by +15" keeps its words."""
_PLUS_WORD = re.compile(r"(?<![\w.])(?<!\bby )(?<!\bto )(?<!\bat )(?<!\d )plus (?P<n>\d+(?:\.\d+)?|one|two|three|four|"
                        r"five|six|seven|eight|nine|ten|eleven|twelve|fifteen|twenty|thirty|forty|fifty)\b"
                        r"(?P<unit> (?:degrees?|degs?|°))?", re.IGNORECASE)
"""The word "plus" before an angle, not adding two numbers, in a request about tilting ("tilt plus 5
on step 2", "step three plus ten degree"): that many degrees more, further in the pour's direction
(it set the value: step 2 tilted to -5°, silently wrong); "to plus 5" (a value), "2 plus 3" and a
turn ("turn step 2 plus 20", a signed value) keep their words."""
_TILT_WORD = re.compile(r"\b(?:tilt\w*|tip|tips|tipping|tipped|lean|leans|incline\w*)\b", re.IGNORECASE)
_EQUALS = re.compile(r"(?<=[a-z])\s*=\s*(?=-?\d)", re.IGNORECASE)
_ATTRIBUTE = r"(?:rot|rotate|rotation|angle|tilt|tilting|turn|turning|dur|duration|time|timing|secs?|seconds?|deg|°)"
_ARROW = re.compile(r"(?P<old>-?\d+(?:\.\d+)?)\s*(?:deg|°|s|secs?)?\s*(?:->|=>|→)\s*(?=(?P<new>-?\d+(?:\.\d+)?)\b)",
                    re.IGNORECASE)


def typed_shorthand(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with a researcher's shorthand written out: "s3" (a letter s glued before a step
    number, as "TP3" or "step3" are) is step 3 ("s3 -> 2.5s" set every step to 2.5 s: silently
    wrong; "rot s5 to 0" asked), "&" glued between two words or numbers is "and" ("swap 2&3"
    asked), a value signed with "+" is a change by it ("rot s3 +15" set 15°: silently wrong), "="
    glued after a word is its value ("dur=2.5" asked), and an old value "->" the new one after an
    attribute ("rot 45->90") is the new value (it asked about 90). "3s" (seconds), "s" alone and an
    arrow after no attribute ("move 2 -> 4") keep their reading."""
    fixes: list[spelling.Correction] = []

    def step(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group("said"), f"step {m.group('n')}"))
        return f"step {m.group('n')}"

    def ampersand(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction("&", "and"))
        return " and "

    def arrow(m: re.Match[str]) -> str:
        if not re.search(rf"\b{_ATTRIBUTE}\W*$", text[:m.start()], re.IGNORECASE):
            return m.group(0)  # "move 2 -> 4": no value of an attribute, the arrow may be a move
        fixes.append(spelling.Correction(f"{m.group(0).strip()} {m.group('new')}", m.group("new")))
        return ""

    def plus_word(m: re.Match[str]) -> str:
        if not _TILT_WORD.search(text):
            return m.group(0)
        more = f"{m.group('n')}{m.group('unit') or ' deg'} more"
        fixes.append(spelling.Correction(m.group(0).strip(), more))
        return more

    def plus(m: re.Match[str]) -> str:
        fixes.append(spelling.Correction(m.group(0).strip(), f"by {m.group(0).strip()}"))
        return f"{m.group('space')}by +"

    text = _STEP_S.sub(step, text)
    text = _PLUS.sub(plus, text)
    text = _PLUS_WORD.sub(plus_word, text)
    text = _EQUALS.sub(" ", text)  # "dur=2.5": the value of what it names, as "stiffness=high" is
    text = _ARROW.sub(arrow, text)
    return _AMPERSAND.sub(ampersand, text), tuple(fixes)


# ---------------------------------------------------------------- "so" joining a run-on to an imperative

_SO_SLOW = re.compile(r"(?P<before>\b[a-z']+\s+)?\bso\s+(?=slow\s+(?:down\b|(?:[a-z0-9]+\s+){0,4}down\b))",
                      re.IGNORECASE)
_DESCRIBING = frozenset({"is", "are", "was", "were", "be", "been", "being", "feels", "feel", "felt", "seems", "seem",
                         "looks", "look", "it's", "its", "that's", "thats", "goes", "go", "moves", "move", "runs",
                         "just", "not", "way", "really", "and", "but", "or"})
"""Words after which "so slow" is a degree and an adjective ("it is so slow", "it goes so slow"):
there it complains of slowness; after a complete clause it is the conjunction "so" and the verb."""


def so_slow(text: str) -> tuple[str, tuple[spelling.Correction, ...]]:
    """``text`` with a comma after the conjunction "so" where the verb "slow ... down" follows it in a
    run-on ("step three is way too fast so slow it down", "the tilts rush so slow them down"): read
    as "so slow" (a degree and an adjective: a complaint of slowness) it asked for the opposite, a
    faster move. "It is so slow", "it goes so slow down there" (a degree after a verb of being or of
    the motion) keep their reading."""
    fixes: list[spelling.Correction] = []
    if not re.search(r"\bso\s+slow\b", text, re.IGNORECASE):
        return text, ()

    def fix(m: re.Match[str]) -> str:
        before = (m.group("before") or "").strip().lower()
        if before in _DESCRIBING:
            return m.group(0)
        fixes.append(spelling.Correction("so slow", "so, slow"))
        return f"{m.group('before')}so, "

    return _SO_SLOW.sub(fix, text), tuple(fixes)


__all__ = ["component_topic", "discourse_yeah", "hesitant_repairs", "join_split", "learner_comparatives",
           "misheard_step", "number_one", "right_opener", "run_on_steps", "sec_and_second", "so_slow", "spelled",
           "spoken_numbers", "step_homophones", "step_number_repairs", "stutters", "then_too", "till_for_tilt",
           "too_for_to", "transcript", "typed_shorthand", "unit_homophones"]
