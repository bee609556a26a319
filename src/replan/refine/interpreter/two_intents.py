"""Two intents in one request: coordinated comparatives with steps of their own.

"Tilt less on step 2 but more on step 3", "the tilt of step 2 shallower, the tilt of step 3
deeper", "slower on step 1, quicker on step 4", "rotate step 2 a bit more but step 4 less": each
conjunct says its own direction for its own step, so each is a clause of its own (joined by ";",
which the structure reads as two sentences), and a conjunct with a bare degree word ("more on step
3", "step 4 less") takes the verb of the conjunct before it. The same wish for each ("step 2 slower
and step 3 slower") stays a list; a negation or a comparison ("than") anywhere leaves the sentence
as said. "Take some away from step 3" (time, or "some" after a wish about time) is less time for
step 3.
"""

from __future__ import annotations

import re

from .stepnames import STEP_LIST

_NEGATION = re.compile(r"\b(?:not|never|no|nor|without|instead|rather|except|than)\b")


_COMPARATIVE = (r"\b(?:slower|faster|quicker|longer|shorter|more|less|further|farther|deeper|shallower|steeper|"
                r"flatter|stiffer|softer|gentler|harder)\b")
_BARE = re.compile(r"^(?:(?:a bit|a little|slightly|much|a lot|way|far|even) )?(?:more|less|further|farther|deeper|"
                   r"shallower)\b")
_BARE_AFTER_STEP = re.compile(r"^(?:the )?step \d+ (?:(?:a bit|a little|slightly|much|a lot|way|far|even) )?"
                              r"(?:more|less|further|farther|deeper|shallower)$")
"""'step 4 less' after 'rotate step 2 a bit more': the verb of the conjunct before is understood."""
_VERB_LEAD = re.compile(r"^(?:(?:please|also|and|but) )*(tilt|turn|rotate|twist|bend|incline|tip|lean)\b")
_STEP_REF = re.compile(rf"{STEP_LIST}|\bthe (?:last|final|first) (?:step|pose|move|one)\b")
_COORD = re.compile(r"\s+(?:,\s*(?:and |but |while |whereas )?|and |but |while |whereas )(?=\S)")
_TAKE_AWAY = re.compile(rf"\btake (?:some|a bit|a little|a little bit|some time|a bit of time)(?: time)? "
                        rf"(?:away )?(?:from|off) ({STEP_LIST}|the (?:last|first|final) (?:step|pose|move|one|1))\b")


def distribute(normal: str) -> tuple[str, tuple[str, ...]]:
    """``normal`` with coordinated comparatives on different steps said as clauses of their own."""
    out = normal
    read: list[str] = []
    if re.search(r"\b(?:time|longer|slower|faster|quicker|shorter|duration)\b", out):
        taken = _TAKE_AWAY.sub(lambda m: f"give {m.group(1)} less time", out)
        if taken != out:
            read.append(f"read '{out}' as '{taken}'")
            out = taken
    pieces: list[str] = []
    for sentence in re.split(r"\s*(?<!\S)[.;!?](?!\S)\s*", out):
        pieces.append(_split(sentence, read))
    new = " ; ".join(p for p in pieces if p)
    return (new if read else normal), tuple(read)


def _split(sentence: str, read: list[str]) -> str:
    conjuncts = _COORD.split(sentence)
    if len(conjuncts) < 2 or _NEGATION.search(sentence):
        return sentence
    shaped = [bool(re.search(_COMPARATIVE, c)) and bool(_STEP_REF.search(c)) and len(_STEP_REF.findall(c)) == 1
              for c in conjuncts]
    if not all(shaped):
        return sentence
    verb = _VERB_LEAD.match(conjuncts[0])
    bare = [bool(_BARE.match(c) or _BARE_AFTER_STEP.match(c)) for c in conjuncts[1:]]
    if re.match(r"^(?:the )?steps? \d", conjuncts[1]) and re.search(_COMPARATIVE, conjuncts[0]) and \
            not (bare[0] and verb is not None):
        return sentence  # "make step 3 slower and step 4 faster": the structure's gapping reads it
    comparatives = [re.findall(_COMPARATIVE, c) for c in conjuncts]
    if len({tuple(c) for c in comparatives}) < 2:
        return sentence  # the same wish for each: a list ("step 2 slower and step 3 slower")
    clauses = [conjuncts[0]]
    for conj, elliptic in zip(conjuncts[1:], bare, strict=True):
        if elliptic and verb is not None:
            conj = f"{verb.group(1)} {conj}"  # "tilt less on step 2 but more on step 3": tilt more on step 3
        clauses.append(conj)
    said = " ; ".join(clauses)
    read.append(f"read '{sentence}' as '{said}'")
    return said


_THERE_TOO = re.compile(r"(?P<sep>\s*,?\s*(?:and |then |but )?(?:also )?)"
                        r"(?P<verb>end|ends|finish|finishes|end up|ends up|"
                        r"wind up) (?P<there>there)\b")
_AT_PLACE = r"\b(?P<prep>over|at|above|on|by|beside|near|next to|to|from) (?:the )?(?P<place>{places})\b"


def there_too(normal: str, places: list[str]) -> tuple[str, tuple[str, ...]]:
    """'Start over the right rim, and finish there too': in a request that starts the plan at a place,
    "there" of a second clause that ends it is that one place ("end over the right rim too"); with no
    place, more than one, or an "or" before it, the sentence stays as said (and its "there" is asked
    about). Other verbs ("stop there", "go back there") are left alone: "stop there" may end early."""
    m = _THERE_TOO.search(normal)
    if m is None or not places or not re.match(r"(?:please )?(?:start|begin)\b", normal) \
            or " or " in normal[:m.start()]:
        return normal, ()
    named = list(re.finditer(_AT_PLACE.format(places="|".join(map(re.escape, sorted(places, key=len, reverse=True)))),
                             normal[:m.start()]))
    if len({x.group("place") for x in named}) != 1:
        return normal, ()
    at = named[-1]
    prep = "at" if at.group("prep") in ("to", "from") else at.group("prep")
    said = f"{normal[:m.start('verb')]}end {prep} the {at.group('place')}{normal[m.end('there'):]}"
    return said, (f"read 'there' as {prep} the {at.group('place')}",)


__all__ = ["distribute", "there_too"]
