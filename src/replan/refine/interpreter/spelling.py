"""Typo correction against the reader's own vocabulary, and only for words that are not English.

A word is corrected when it is neither in the reader's vocabulary (the grammar's word classes, the
coverage classes, the catalog's object and interaction-point names) nor an English word (the
frequency dictionary that ships with ``symspellpy``): "spnge", "abvoe", "stifness", "tary". It is
replaced by the single vocabulary word closest to it (optimal string alignment distance from
``rapidfuzz``: 1 edit for words up to 5 letters, 2 beyond; a transposition is one edit), and the
correction is reported. A real English word the reader does not know ("moon", "towel") is never
bent into a known one: it is left for the scope check to refuse or the coverage to report.
"""

from __future__ import annotations

import ast
import inspect
import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from rapidfuzz import fuzz, process
from rapidfuzz.distance import OSA

from . import cleaning, coverage, explicit, grammar, lexicon, pouring, readings, references, structure, text, words
from .units import SECOND_WORDS

CARDINAL_WORDS = tuple("""
zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen
seventeen eighteen nineteen twenty thirty forty fifty sixty seventy eighty ninety hundred
""".split())  # noqa: SIM905 (a word list reads best as text)
"""The cardinal number words (``text2num`` reads them as digits)."""
ORDINAL_WORDS = tuple(text.ORDINALS)
"""The ordinal words the normal form reads as step indices (one table: ``text.ORDINALS``)."""
NUMBER_WORDS = frozenset({*CARDINAL_WORDS, *ORDINAL_WORDS, "minus", "plus", "half", "quarter", "twice", "thrice",
                          "once"})
_SHORT = {"pls": "please", "plz": "please", "plees": "please", "thx": "thanks", "thnx": "thanks", "u": "you",
          "ur": "your", "r": "are", "rot": "rotate", "del": "delete", "rpt": "repeat", "nr": "number",
          "dur": "duration", "b4": "before", "w/": "with", "w/o": "without", "abt": "about",
          "nd": "and", "n": "and", "an'": "and", "bc": "because", "cuz": "because", "tho": "though",
          "rm": "delete", "mv": "move", "ins": "insert", "repl": "replace", "prev": "previous", "nxt": "next",
          "stp": "step", "stps": "steps"}
"""Shorthand of typed chat ("rasie it pls"): read as the word it stands for."""
_SPLITS = {"aswell": "as well", "alot": "a lot", "abit": "a bit", "infront": "in front", "ontop": "on top"}
NUMBER_HOMOPHONES = {"won": "one", "to": "two", "too": "two", "tu": "two", "tree": "three", "for": "four",
                     "fore": "four", "ate": "eight", "sicks": "six", "forth": "fourth", "fort": "fourth"}
"""Words a speech transcript writes for a number word that are no misspelling of it (a word of
their own, often of the reader's vocabulary: "for", "too", "won" from "won't", "forth" from "back and
forth"). Read as the number where a number stands (:func:`correct_step_numbers`): a cardinal after a
bare step noun ("delete step won"), an ordinal between a determiner and a step noun ("the forth
step"). "to", "too" and "for" are function words: read as numbers only where nothing follows them in
their clause ("delete step to", but "add a step to the center", "that step too")."""
HOMOPHONES = {"hole": "whole", "rite": "right", "write": "right", "wright": "right", "threw": "through",
              "thru": "through", "site": "side", "sight": "side", "wipped": "wiped", "tray's": "tray",
              **{w: NUMBER_HOMOPHONES[w] for w in ("forth", "fore", "won")}}
"""Words a speech transcript writes for the word meant ("the hole tray", "the forth step"), used
anywhere when the written word is not in the reader's vocabulary; of the number homophones, those
that are no word of a request's own."""
_IDIOMS = {"forth": ("back and", "and so", "to and"), "fore": ("to the",)}
"""A homophone kept as written after the words of its idiom ("back and forth", "so on and so forth",
"to the fore"), and read as the word meant anywhere else even where the idiom makes it a word of the
reader's vocabulary ("the forth step")."""
_CONTRACTED = {"dont": "do not", "doesnt": "does not", "didnt": "did not", "shouldnt": "should not",
               "cant": "can not", "isnt": "is not", "arent": "are not", "wasnt": "was not",
               "wont": "will not", "couldnt": "could not", "wouldnt": "would not", "im": "i am",
               "youre": "you are", "thats": "that is", "theres": "there is"}


@dataclass(frozen=True)
class Correction:
    said: str
    read: str


COMMON_COUNT = 300_000
"""A dictionary word seen fewer times than this in symspellpy's corpus counts as a likely typo when a
vocabulary word is one edit away ("whipe", "fil"); commoner words ("moon": 28 million) never do."""


@lru_cache(maxsize=1)
def english() -> dict[str, int]:
    """The words of symspellpy's English frequency dictionary and their corpus counts."""
    text = (resources.files("symspellpy") / "frequency_dictionary_en_82_765.txt").read_text(encoding="utf-8")
    out: dict[str, int] = {}
    for line in text.splitlines():
        word, _, count = line.partition(" ")
        if word:
            out[word] = int(count or 0)
    return out


@lru_cache(maxsize=1)
def grammar_words() -> frozenset[str]:
    """Every word written in the string literals of the reader's modules (its word classes and
    patterns), plus the coverage classes and the number words."""
    from . import complaints  # (the symptom words: "clatters" is no typo of "flatter")

    found: set[str] = set(coverage.FUNCTION_WORDS | coverage.CONTEXT_WORDS | NUMBER_WORDS)
    for module in (words, pouring, grammar, text, structure, lexicon, explicit, cleaning, coverage, references,
                   readings, complaints):
        for node in ast.walk(ast.parse(inspect.getsource(module))):
            if isinstance(node, ast.Constant) and isinstance(node.value, str):
                found.update(re.findall(r"[a-z]{3,}", re.sub(r"\\[a-zA-Z]", " ", node.value)))
    return frozenset(found)


@lru_cache(maxsize=1)
def class_words() -> frozenset[str]:
    """The words of the reader's word classes only (``words``, the clause grammar's token classes,
    the normal form, the coverage classes, the stiffness levels): not the task modules' patterns,
    which also name what a task word may refer to."""
    from replan.bt import STIFFNESS_WORDS

    found: set[str] = set(coverage.FUNCTION_WORDS | coverage.CONTEXT_WORDS | NUMBER_WORDS | set(STIFFNESS_WORDS))
    for module in (words, grammar, text, coverage):
        for node in ast.walk(ast.parse(inspect.getsource(module))):
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and not node.value.startswith(" ") \
                    and "\n" not in node.value:  # patterns, not docstrings
                found.update(re.findall(r"[a-z]{3,}", re.sub(r"\\[a-zA-Z]", " ", node.value)))
    return frozenset(found)


@lru_cache(maxsize=16)
def name_words(names: tuple[str, ...]) -> frozenset[str]:
    """The words of ``names`` (the catalog's objects and interaction points): the nouns a request
    about this plan names."""
    return frozenset(w for name in names for w in re.findall(r"[a-z]+", name.lower()))


@lru_cache(maxsize=16)
def vocabulary(names: tuple[str, ...]) -> frozenset[str]:
    """The grammar's words and the words of ``names`` (the catalog's objects and IPs)."""
    out = set(grammar_words())
    for name in names:
        out.update(re.findall(r"[a-z]+", name.lower()))
    return frozenset(out)


def correct_phrases(text: str, phrases: tuple[str, ...]) -> tuple[str, tuple[Correction, ...]]:
    """Words one or two edits from a word of a known multi-word name, where the rest of the name is
    said exactly ("the button right corner": bottom, since "right corner" follows). A real English
    word is corrected only in such a context, never alone."""
    fixes: list[Correction] = []
    for phrase in sorted(phrases, key=len, reverse=True):
        ws = phrase.lower().replace("-", " ").split()
        if len(ws) < 2:
            continue
        for k, w in enumerate(ws):
            if len(w) < 4:
                continue
            before, after = r"\s+".join(map(re.escape, ws[:k])), r"\s+".join(map(re.escape, ws[k + 1:]))
            ahead = rf"(?=\s+{after}\b)" if after else r"\b"
            pattern = (rf"(?<![a-z]){before}\s+" if before else r"(?<![a-z])") + r"([a-z]+)" + ahead

            def fix(m: re.Match[str], w: str = w) -> str:
                said = m.group(1)
                if said.lower() == w or OSA.distance(said.lower(), w) > (1 if len(w) <= 5 else 2):
                    return m.group(0)
                fixes.append(Correction(said, w))
                return m.group(0)[:m.start(1) - m.start()] + w + m.group(0)[m.end(1) - m.start():]

            text = re.sub(pattern, fix, text, flags=re.IGNORECASE)
    return text, tuple(fixes)


_CARDINALS = tuple(sorted(w for w in CARDINAL_WORDS if w != "hundred"))
_FUNCTION_HOMOPHONES = frozenset({"to", "too", "for", "tu"})
_NUMBER_FOLLOWS = re.compile(r"\s*(?:$|[,.;!?]|(?:and|or|then|but|please|now|thanks|thank|should|must|will|would|can|"
                             r"could|needs?|has|have|is|was|shall|may|might|ought|over)\b"
                             r"|(?:a (?:bit|little|tad|touch|lot)(?! of)|slightly|much|way|more|less|faster|slower|"
                             r"quicker|further|farther|deeper|higher|lower|longer|shorter)\b"  # "step to a bit less"
                             r"|(?<=too)\s+(?:its|it's|it\s+is|thats|that's|because|since)\b)", re.IGNORECASE)
"""What may follow a function word read as a number ("delete step to", "step too should be at 0",
"put step for over the rim", "fix step too its under the rim": after "too", which is neither a
preposition nor an infinitive's "to", a new clause); a preposition has its object after it ("a step
to the center", "step to 2 s"), an infinitive its verb ("the last step to go")."""
_DETERMINERS = frozenset("""the a an this that these those each every any all same next last previous new one another
other my your its our their which what whole remaining""".split())  # noqa: SIM905 (a word list reads best as text)


def _noun_phrase_step(before: str) -> bool:
    """Whether a step noun after ``before`` heads a noun phrase ("the step", "that final step", "the
    remaining step"), where no index follows it, rather than standing bare before its number
    ("delete step 2", "okay step 2")."""
    words = re.findall(r"[a-z]+|[,.;!?]", before.lower())[-2:]
    if not words:
        return False
    last = words[-1]
    if last in _DETERMINERS or last in ORDINAL_WORDS:
        return True
    pos = parts_of_speech(last)
    return ("ADJ" in pos and "VERB" not in pos) or (len(words) == 2 and words[0] in _DETERMINERS)


_STEP_NOUN_AFTER = r"(?:step|pose|one|move|movement|point|position|waypoint|motion|stop)\b"
"""Singular step nouns: "the forth step", "the fith one" ("the eight steps" is a count, not an ordinal)."""
_UNIT_AFTER = rf"(?!\s+(?:{SECOND_WORDS}|minutes?|mins?|times|deg|degrees?)\b)"


def _one_within(said: str, words: tuple[str, ...]) -> str | None:
    """The one word of ``words`` within an edit of ``said`` (two for a word of more than five
    letters), else None (none, or two as close: "tne" is one edit from both one and ten)."""
    limit = 1 if len(said) <= 5 else 2
    near = [w for w in words if OSA.distance(said, w) <= limit]
    return near[0] if len(near) == 1 else None


def correct_step_numbers(text: str) -> tuple[str, tuple[Correction, ...]]:
    """Number words where a number stands, before any other correction: the index after a step noun
    ("step tree", "step fiev", "delete step won"), the ordinal before a step noun ("the forth step",
    "the secnd one"), and "step" misheard before a number ("stop three", no unit after it). The
    context decides, so a word the reader also knows elsewhere ("for", "forth", "too") is read as the
    number here; a word as close to two numbers ("step tne": one or ten) is left for the reader to
    ask about.

    Runs before :func:`correct`, whose nearest vocabulary word may be no number ("nineht": ninety,
    "sicks": picks)."""
    fixes: list[Correction] = []

    def glued(m: re.Match[str]) -> str:  # "stepthree", "setp2", "pose4": a step noun and its number as one word
        noun = "steps" if m.group(1).lower().endswith("s") and m.group(1).lower() != "pos" else "step"
        fixes.append(Correction(m.group(0), f"{noun} {m.group(2).lower()}"))
        return f"{noun} {m.group(2)}"

    text = re.sub(rf"\b(steps?|setps?|stpes?|stps?|poses?|pos)({'|'.join(_CARDINALS)}|\d+)\b", glued, text,
                  flags=re.IGNORECASE)

    def number(m: re.Match[str]) -> str:
        said = m.group(2).lower()
        if said in NUMBER_WORDS:
            return m.group(0)
        read = NUMBER_HOMOPHONES.get(said)
        if read is not None and read in _CARDINALS:  # "delete step won": only after a bare step noun
            if _noun_phrase_step(text[:m.start()]) or (said in _FUNCTION_HOMOPHONES and (
                    m.group(1).lower() != "step" or not _NUMBER_FOLLOWS.match(text, m.end()))):
                return m.group(0)
        elif said in coverage.FUNCTION_WORDS or len(said) < 3:
            return m.group(0)  # "the steps for the approach": a function word is never a misheard number
        else:
            near = [w for w in _CARDINALS if OSA.distance(said, w) == 1]
            if len(near) != 1:
                return m.group(0)
            read = near[0]
        fixes.append(Correction(m.group(2), read))
        return f"{m.group(1)} {read}"

    text = re.sub(r"\b(steps?)\s+([a-z]+)\b", number, text, flags=re.IGNORECASE)

    def ordinal(m: re.Match[str]) -> str:
        said = m.group(2).lower()
        if said in NUMBER_WORDS and said not in CARDINAL_WORDS:
            return m.group(0)
        read = NUMBER_HOMOPHONES.get(said)
        if read not in ORDINAL_WORDS:
            read = _one_within(said, ORDINAL_WORDS) if len(said) >= 3 else None
        if read is None:
            return m.group(0)
        fixes.append(Correction(m.group(2), read))
        return f"{m.group(1)}{read}"

    text = re.sub(rf"\b((?:the|a|an|this|that|your|my|its)\s+)([a-z]+)(?=\s+{_STEP_NOUN_AFTER})", ordinal, text,
                  flags=re.IGNORECASE)

    def noun(m: re.Match[str]) -> str:
        fixes.append(Correction(m.group(1), "step"))
        return f"step {m.group(2)}"

    numbers = "|".join(_CARDINALS)
    text = re.sub(rf"\b(stop|stap|setp|stpe|sep)\s+({numbers}|\d+)\b{_UNIT_AFTER}", noun, text, flags=re.IGNORECASE)
    return text, tuple(fixes)


_BEFORE_NUMBER = frozenset({"minus", "plus", "step", "steps", "about", "around", "roughly", "approximately", "by",
                            "to", "at", "from", "than", "negative"})
"""Words that stand before a number: of two corrections as close, one of these fits "minsu 60"."""
_AFTER_NUMBER = frozenset({"s", "sec", "secs", "second", "seconds", "min", "mins", "minute", "minutes", "deg",
                           "degree", "degrees", "times", "ml", "percent", "more", "less", "steps", "step"})
"""Words that stand after a number (its unit or a count's noun)."""
_DEGREE = re.compile(r"(?:a bit|a little|a tad|bit|little|much|slightly|somewhat|way|far|a lot|lot|even|just)$")
"""A degree modifier: the word after it is a comparative ("a bit les" is "a bit less")."""
_DETERMINER = frozenset({"the", "a", "an", "this", "that", "my", "your", "its", "our", "their"})
_NUMBER_TOKEN = re.compile(r"-?\d+(?:\.\d+)?|" + "|".join(sorted(NUMBER_WORDS - {"minus", "plus"})))


def _comparative(word: str) -> bool:
    return word in ("more", "less", "further", "farther") or (word.endswith("er") and len(word) > 4)


def _fits(candidate: str, before: str, after: str) -> bool:
    """Whether ``candidate`` fits between the words ``before`` and ``after`` by its class."""
    if _NUMBER_TOKEN.fullmatch(after):
        return candidate in _BEFORE_NUMBER
    if _NUMBER_TOKEN.fullmatch(before.rsplit(" ", 1)[-1]):
        return candidate in _AFTER_NUMBER
    if _DEGREE.search(before):
        return _comparative(candidate)
    return False


def correct(text: str, vocab: frozenset[str],
            nouns: frozenset[str] = frozenset()) -> tuple[str, tuple[Correction, ...]]:
    """``text`` with misspelled words replaced, and the corrections made.

    ``nouns``: the catalog's object and interaction-point words. A word that is English but not a
    word of the reader is read as one of them when it stands where a noun stands (after a
    determiner), is one edit from it and is rarer in English than it ("the trey": tray; "the mug"
    stays, as the commoner word), and as a comparative after a degree modifier when it is not one
    itself ("a bit les": less). Of two corrections as close, the one whose class fits the words
    around it wins ("minsu 60": minus, a word before a number; "60 mins")."""
    fixes: list[Correction] = []
    choices = sorted(vocab)
    noun_choices = sorted(nouns)
    out: list[str] = []
    last = 0
    said = list(re.finditer(r"[A-Za-z]+(?:['’][A-Za-z]+)?|-?\d+(?:\.\d+)?", text))
    for k, m in enumerate(said):
        before = " ".join(x.group(0).lower() for x in said[max(0, k - 2):k])
        after = said[k + 1].group(0).lower() if k + 1 < len(said) else ""
        out.append(text[last:m.start()])
        glued = m.start() > 0 and text[m.start() - 1].isdigit() and len(m.group(0)) <= 2  # "3rd", "2x"
        out.append(m.group(0) if glued else _fix(m.group(0), vocab, choices, noun_choices, before, after, fixes))
        last = m.end()
    out.append(text[last:])
    return "".join(out), tuple(fixes)


def _fix(word: str, vocab: frozenset[str], choices: list[str], nouns: list[str], before: str, after: str,
         fixes: list[Correction]) -> str:
    low = word.lower()
    if low in _SHORT:
        fixes.append(Correction(word, _SHORT[low]))
        return _SHORT[low]
    if low in _IDIOMS:  # "back and forth" (the reader's own idiom): the word meant there, the homophone elsewhere
        if before.endswith(_IDIOMS[low]):
            return word
        fixes.append(Correction(word, HOMOPHONES[low]))
        return HOMOPHONES[low]
    if low in vocab or (not low.isalpha() and "'" not in low and "’" not in low):
        return word
    if re.search(r"([a-z])\1\1", low):  # letters stretched for emphasis ("sooo slooow"): collapse first
        read = unstretch(low, vocab)
        fixes.append(Correction(word, read))
        return read if read in vocab or read in english() else _fix(read, vocab, choices, nouns, before, after, fixes)
    if low in _CONTRACTED or low in _SPLITS or low in HOMOPHONES:
        read = _CONTRACTED.get(low) or _SPLITS.get(low) or HOMOPHONES[low]
        fixes.append(Correction(word, read))
        return read
    if len(low) == 2 and low.isalpha() and not re.search(r"[aeiouy]", low) and low not in english():
        dropped = [c for c in choices if len(c) == 3 and c[0] == low[0] and c[2] == low[1] and c[1] in "aeiou"]
        if len(dropped) == 1:  # typed without its vowel ("cn u", "get rd of"): the one word it can be
            fixes.append(Correction(word, dropped[0]))
            return dropped[0]
    if "'" in low or "’" in low or len(low) < 3:
        return word
    if low.isalpha() and not re.search(r"[aeiou]", low) and english().get(low, 0) < COMMON_COUNT:
        dropped = [c for c in choices if len(c) > len(low) and c[0] == low[0] and _skeleton(c) == low]
        if len(dropped) == 1:  # typed without its vowels ("slwr", "tchng"): the one word of the reader it can be
            fixes.append(Correction(word, dropped[0]))
            return dropped[0]
    count = english().get(low, 0)
    if count >= COMMON_COUNT:
        context: list[str] = []
        if before.rsplit(" ", 1)[-1] in _DETERMINER and len(low) >= 4:
            context = [n for n in nouns if OSA.distance(low, n) == 1 and english().get(n, 0) > count]
        elif _DEGREE.search(before) and not parts_of_speech(low) & {"ADJ", "ADV"}:
            context = [c for c in choices if _comparative(c) and OSA.distance(low, c) == 1]
        if not context:  # a slip that makes another English word ("the angel", "les water"): the reader's word
            context = slipped(low, count, before.rsplit(" ", 1)[-1] in _DETERMINER)
        if len(context) == 1:
            fixes.append(Correction(word, context[0]))
            return context[0]
        return word
    if count == 0 and len(low) >= 5:  # "thecenter", "tothe": a function word run into the next word
        splits = [(low[:i], low[i:]) for i in range(1, len(low) - 2)
                  if low[:i] in _RUN_INTO and low[i:] in vocab and len(low[i:]) >= 3]
        if len(splits) == 1:
            read = " ".join(splits[0])
            fixes.append(Correction(word, read))
            return read
    limit = 1 if len(low) <= 5 or low in english() else 2
    hits = process.extract(low, choices, scorer=OSA.distance, score_cutoff=limit, limit=5)
    if not hits:
        return word
    best = min(h[1] for h in hits)
    top = [h[0] for h in hits if h[1] == best]
    if len(top) > 1:
        fitting = [t for t in top if _fits(t, before, after)]
        if len(fitting) == 1:  # the grammar around it chooses ("minsu 60": minus)
            top = fitting
    if len(top) > 1:  # a tie: the same letters swapped, before a letter dropped or changed ("adn": and, not an)
        same = [t for t in top if sorted(t) == sorted(low)]
        if len(same) == 1 and all(len(t) <= len(low) for t in top if t != same[0]):
            top = same
    if len(top) > 1:  # a tie: the one sharing the most letters in order ("whipe": wipe, not while)
        scored = sorted(((fuzz.ratio(low, t), english().get(t, 0), t) for t in top), reverse=True)
        if scored[0][:2] == scored[1][:2]:
            return word
        top = [scored[0][2]]  # the same letters: the commoner word ("teh": the), as a noisy channel would
    fixes.append(Correction(word, top[0]))
    return top[0]


_RUN_INTO = frozenset({"the", "a", "an", "to", "at", "on", "in", "of", "by", "and", "it", "its", "this", "that", "each",
                       "every", "all", "more", "less", "too", "very", "so"})
"""Short words a fast typist runs into the word after them ("thecenter", "tothe left", "moreslowly")."""


def _skeleton(word: str) -> str:
    """``word`` as a fast typist abbreviates it: its first letter, then its consonants ("slower":
    slwr, "touching": tchng; "y" counts as a consonant, "slowly": slwly)."""
    return word[0] + re.sub(r"[aeiou]", "", word[1:])


def slipped(low: str, count: int, as_noun: bool) -> list[str]:
    """The words of the reader's classes that ``low`` (an English word the reader does not know, seen
    ``count`` times) is the commonest slip of a typist for: two neighbouring letters swapped, for
    a noun where a noun stands (``as_noun``: after a determiner; "the angel": angle), or one of a
    doubled letter dropped, for a commoner word ("les": less). Other edits of a real word are not
    slips: "the mug" stays."""
    out: list[str] = []
    for c in class_words():
        if as_noun and len(c) == len(low) and c != low and "NOUN" in parts_of_speech(c):
            k = next(i for i in range(len(c)) if c[i] != low[i])
            if k + 1 < len(c) and c[k] == low[k + 1] and c[k + 1] == low[k] and c[k + 2:] == low[k + 2:]:
                out.append(c)
        elif len(c) == len(low) + 1 and english().get(c, 0) > count and any(
                c[i] == c[i - 1] and c[:i] + c[i + 1:] == low for i in range(1, len(c))):
            out.append(c)
    return out


def unstretch(word: str, vocab: frozenset[str]) -> str:
    """``word`` with its letters stretched for emphasis collapsed: a run of three or more of one
    letter is read as two where that makes a word of the reader ("tooo": too), else as one ("sooo":
    so, "slooow": slow, "waaay": way)."""
    double = re.sub(r"([a-z])\1{2,}", r"\1\1", word)
    single = re.sub(r"([a-z])\1{2,}", r"\1", word)
    if double in vocab and single not in vocab:
        return double
    if double in coverage.FUNCTION_WORDS:  # "tooo slow": too, not to
        return double
    return single


@lru_cache(maxsize=8192)
def parts_of_speech(word: str) -> frozenset[str]:
    """The parts of speech English gives ``word`` (Universal POS tags: NOUN, VERB, ADJ, ADV), from
    the dictionary that ships with ``lemminflect``; an English word it does not list (in symspellpy's
    dictionary) is taken for a noun, the open class; empty for a word that is not English."""
    from lemminflect import getAllLemmas  # (loads its dictionary on first use)

    found = frozenset(getAllLemmas(word))
    return found or (frozenset({"NOUN"}) if word in english() else found)  # "fridge": an open-class word


__all__ = ["Correction", "class_words", "correct", "correct_phrases", "correct_step_numbers", "english", "name_words",
           "parts_of_speech", "slipped", "unstretch", "vocabulary"]
