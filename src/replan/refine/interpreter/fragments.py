"""An amount said as a sentence of its own after the wish it grades: "could step 2 go slower? Say 4
seconds.", "the last move should be slower. Maybe 3.5 s".

Read as a clause of its own the bare amount names no step, so it would be applied to every step (or
asked about) while the sentence before it is applied with a default amount. It is the amount of the
sentence before it, so it is read as that sentence's complement, as if said after a comma ("could
step 2 go slower, say 4 seconds"). Only a fragment made of hedges and one quantity is joined; a
sentence with a verb or a step of its own is left as it is."""

from __future__ import annotations

import re

from .units import SECOND_WORDS

_HEDGE = (r"(?:say|maybe|perhaps|like|about|around|roughly|approximately|approx|ideally|something like|"
          r"i would say|i guess|i think|probably|so|um|uh|er|hmm|just|only|exactly|more like|closer to|"
          r"let us say|lets say|let's say|how about|what about)")
_QUANTITY = (rf"(?:-?\d+(?:\.\d+)? ?(?:{SECOND_WORDS}|min|mins|minutes?|deg|percent|%)|"
             r"half a (?:second|minute)|a (?:second|minute))")
_TAIL = (r"(?:or so|each|apiece|tops|at most|max|maximum|at least|please|then|total|in total|"
         r"would be (?:good|nice|great|fine|ideal|perfect|lovely|wonderful|brilliant|fantastic|awesome|excellent)|"
         r"is (?:fine|enough|plenty)|should do(?: it)?|"
         r"or something|or thereabouts)")
_PATTERN = re.compile(rf"^(?P<head>.*\S)\s*(?<!\d)[.?!;]+\s+(?P<frag>(?:{_HEDGE} ,? ?)*{_QUANTITY}(?: ,? ?{_TAIL})*)"
                      rf"\s*[.?!]*\s*$")


def join_amount(normal: str) -> str:
    """``normal`` (a normalised request) with a last sentence that is only an amount joined to the
    sentence before it by a comma; unchanged otherwise."""
    m = _PATTERN.match(normal)
    if m is None or re.search(r"[.?!;]\s*$", m.group("head")):
        return normal
    return f"{m.group('head')} , {m.group('frag')}"


__all__ = ["join_amount"]
