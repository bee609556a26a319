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

import re

from . import spelling


def spelled(request: str, names: tuple[str, ...] = ()) -> str:
    """``request`` with the speller's corrections; ``names``: the plan's objects and points."""
    text, _ = join_split(request)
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


__all__ = ["join_split", "spelled", "till_for_tilt", "too_for_to"]
