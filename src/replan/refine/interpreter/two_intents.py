"""Two intents in one request: coordinated comparatives with steps of their own.

"Tilt less on step 2 but more on step 3", "the tilt of step 2 shallower, the tilt of step 3
deeper", "slower on step 1, quicker on step 4", "rotate step 2 a bit more but step 4 less": each
conjunct says its own direction for its own step, so each is a clause of its own (joined by ";",
which the structure reads as two sentences), and a conjunct with a bare degree word ("more on step
3", "step 4 less") takes the verb of the conjunct before it. The same wish for each ("step 2 slower
and step 3 slower") stays a list; a negation or a comparison ("than") anywhere leaves the sentence
as said. "Take some away from step 3" (time, or "some" after a wish about time) is less time for
step 3.

Session 8 (``elliptic``, ``shared_subject``): the second wish said with less than a clause: bare
step numbers ("make 2 slower and 4 too"), a step with "too" / "also" / "do the same for", and a
second predicate that shares the first one's step as its subject ("step 4 has to go to the centre
and take 3 seconds").
"""

from __future__ import annotations

import re

from . import words
from .stepnames import STEP_LIST
from .units import SECOND_WORDS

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


_MANNER_VERB = (r"(?:make|speed up|slow down|speed|slow|quicken|hurry up|hurry|raise|lift|lower|soften|stiffen|"
                r"shorten|lengthen)")
"""Verbs whose object is a step when a bare number follows them ("make 2 slower", "speed up 1 and 3")."""
_NO_UNIT = r"(?! ?(?:s|ms|sec|secs|seconds?|min|mins|minutes?|deg|degrees?|times|x|%|percent|mm|cm|more|less|" \
           r"passes|steps|poses|points|ones|of)\b)(?! ?(?:-|to|through|thru|\.\d)\b)"
_BARE_NUM = rf"(?<![\w.-])([1-9]){_NO_UNIT}"
_BARE_STEPS = re.compile(rf"\b(?P<verb>{_MANNER_VERB}) (?P<nums>{_BARE_NUM}(?:(?: ,)? (?:and|&|or)(?: also)? "
                         rf"{_BARE_NUM}| , (?:also )?{_BARE_NUM})*)(?P<down> (?:down|up))?"
                         rf"(?= (?:{words.SLOWER}|{words.FASTER}|stiffer|softer|harder|gentler|higher|lower|touch|"
                         rf"touching|go|and|too|as well|also|down|up|please|a bit|a little|slightly|much)\b| ?[,;.]|$)")
"""'make 2 slower', 'speed up 1 and 3', 'slow 2 down': bare numbers as the steps a verb of manner
changes (a unit, a range, "by" or a noun after the number makes it a value or a count)."""
_BARE_MORE = rf"(?:(?: ,)? (?:and|&)(?: also)? {_BARE_NUM}| , {_BARE_NUM})"
"""One more bare number of a list ("... and 4", "..., 4")."""
_CHANGE_WORD = rf"(?:{words.SLOWER}|{words.FASTER}|stiffer|softer|gentler|higher|lower|touch|touching)"
_LEADING_BARE = re.compile(rf"(?P<lead>^|[,;.] |\b(?:could|can|please|pls|and) )(?P<nums>{_BARE_NUM}{_BARE_MORE}+)"
                           rf"(?= (?:(?:maybe|please|pls|should|must|could|can|would|will|go|be|a bit|a little|"
                           rf"slightly|much|really|both|each) )*{_CHANGE_WORD}\b)")
"""'2 and 4 slower', 'could 2 and 4 maybe go a bit slower': a list of bare numbers as the subject of a
change (two or more, so a lone number stays whatever it was)."""
_TRAILING_BARE = re.compile(rf"(?P<change>\b{_CHANGE_WORD}) (?P<prep>on|for|at|in) (?P<nums>{_BARE_NUM}{_BARE_MORE}*)"
                            r"(?= *(?:[,;.]|please\b|pls\b|$))")
"""'slower on 2 and 4', 'faster for 3': bare numbers after a change and its preposition, at the end of a
clause, as the steps it is for."""
_TOO = re.compile(rf"(?P<lead>(?: ,)? (?:and|&)(?: also)? | , (?:also )?| also )(?P<num>{_BARE_NUM})"
                  r"(?P<tail> (?:too|as well|also)\b)")
"""'make step 2 slower and 4 too': a bare number with "too" after a clause that named a step."""
_ALSO_STEP = re.compile(rf"(?P<lead> and also | , and also | also ,? )(?P<ref>{STEP_LIST}|the (?:last|first|final) "
                        r"(?:step|pose|move|one))(?= ?[,;.]|$)")
"""'speed up step 2 and also step 4': the step of an elliptic clause (nothing said after it)."""
_SAME_FOR = re.compile(rf"(?P<lead>(?: ,)? (?:and )?|, | [;.] )(?:then )?(?:(?:please )?(?:do|does|doing) )?"
                       rf"(?:exactly )?(?:the same|same|likewise|the same thing|that too|that as well) (?:goes )?"
                       rf"(?:for|with|to|on) (?P<ref>{STEP_LIST}|the (?:last|first|final) (?:step|pose|move|one)|"
                       rf"{_BARE_NUM})(?= ?[,;.]|$)")
"""'make step 2 touch and do the same with step 4': the same predicate for another step."""


_BESIDE_TOO = re.compile(r"(?P<lead>(?: ,)? (?:and|&)(?: also)? | , (?:also )?| also )the (?:1|step|pose|move) "
                         r"(?:right |just |immediately |directly )?(?P<side>before|after) (?:it|that|that 1|this 1)"
                         r"(?P<tail> (?:too|as well|also)\b)")
"""'make step 5 touch and the one before it too': the step beside the one the first conjunct named."""


_PARTICLE = re.compile(rf"\b(speed|slow) ((?:the )?{STEP_LIST}|the (?:last|first|final) (?:step|pose|move|one)) "
                       r"(up|down)\b")
"""'speed step 5 up', 'slow the last step down': a verb with its particle after the object."""


_PHASE_NOUN = {"approach": "approach", "return": "return", "come back": "return", "go back": "return",
               "head back": "return", "move back": "return", "tilt back": "return"}
_PHASE_VERB = re.compile(r"(?:^|(?<=, )|(?<=; )|(?<=\band )|(?<=\bbut )|(?<=\bthen ))"
                         r"(?:please )?(?P<verb>approach|return|come back|go back|head back|move back|tilt back) "
                         rf"(?P<how>(?:(?:a bit|a little|slightly|much|a lot|way) )?(?:{words.SLOWER}|{words.FASTER}))")
"""'approach faster and return slower': a motion's verb with a manner and nothing else (no place)."""


_PHASE_ADJECTIVE = re.compile(r"(?:^|(?<=, )|(?<=; )|(?<=\band )|(?<=\bplus )|(?<=& ))(?:an? )?"
                              r"(?P<how>(?:(?:a bit|a little|slightly|much|a lot|way) )?(?:slower|faster|quicker|"
                              r"gentler|smoother|calmer)) (?P<noun>return|approach|way back|way in)\b"
                              r"(?= *(?:[,;.&]|$|\band\b|\bplease\b|\btoo\b|\bas well\b))")
"""'pour more and a slower return': a part of the pour said as a noun with only a manner before it."""
_PHASE_OF_NOUN = {"return": "return", "way back": "return", "approach": "approach", "way in": "approach"}


def phase_verbs(normal: str) -> tuple[str, tuple[str, ...]]:
    """'Approach faster and return slower', 'come back a bit slower': a verb of a part of the motion
    said with only a manner is that part ("make the approach faster", "make the return slower"),
    which ``phases`` / ``references`` resolve to its steps (a plan without such a part asks); before,
    the manner went to every step. Run on the request before those readers (lower case)."""
    read = tuple(f"read '{m.group('verb')}' as the {_PHASE_NOUN[m.group('verb')]}"
                 for m in _PHASE_VERB.finditer(normal))
    out = _PHASE_VERB.sub(lambda m: f"make the {_PHASE_NOUN[m.group('verb')]} {m.group('how')}", normal)
    nouns = tuple(f"read '{m.group(0)}' as making the {_PHASE_OF_NOUN[m.group('noun')]} {m.group('how')}"
                  for m in _PHASE_ADJECTIVE.finditer(out))
    out = _PHASE_ADJECTIVE.sub(lambda m: f"make the {_PHASE_OF_NOUN[m.group('noun')]} {m.group('how')}", out)
    return out, (*read, *nouns)


_UNIT_SAID = re.compile(rf"(?<![\w.])-?\d+(?:\.\d+)? ?(?P<unit>{SECOND_WORDS}|deg|degrees?)\b")
_UNIT_KIND = {"s": "s", "sec": "s", "secs": "s", "second": "s", "seconds": "s", "deg": "deg", "degree": "deg",
              "degrees": "deg"}
_VALUE_END = r"(?= ?(?:[,;]|\.(?!\d)|$|\band\b|\bplease\b))"
_NUM = r"-?\d+(?:\.\d+)?(?![\d.])"
_UNIT_GAPS = (
    re.compile(rf"(?P<pre>\band |, )(?P<num>{_NUM})(?P<post> (?:for|on|at|to|off|from) (?:the )?(?:step|pose) \d)"),
    re.compile(rf"(?P<pre>\b(?:step|pose) \d+ )(?P<num>{_NUM})(?P<post>){_VALUE_END}"),
    re.compile(rf"(?P<pre>\b(?:take|takes|last|lasts|get|gets|given|give it) )(?P<num>{_NUM})(?P<post>)"
               rf"{_VALUE_END}"),
)
_VALUE_FIRST = re.compile(rf"(?:^|(?<=, )|(?<=\band ))({_NUM} (?:s|seconds?|deg|degrees?)) for (?:the )?"
                          rf"((?:step|pose) \d+)\b(?! ?(?:to|through|-) ?\d){_VALUE_END}")
"""'2 s for step 1 and 3 s for step 4': a value said before its step, as "step 1 2 s" says it."""
"""Where a second value is said without its unit: "2 s for step 1 and 3 for step 4", "make step 1 3
seconds and step 2 4", "step 1 should take 3 s and step 2 should take 4"."""


def elided_units(normal: str) -> tuple[str, tuple[str, ...]]:
    """A unit said once for coordinated values ("2 seconds for step 1 and 3 for step 4"): a number in
    the place of the value of a later conjunct, with no unit, has the one unit the request uses
    (seconds or degrees, never both); before, "and 3 for step 4" read "3" as a step (steps 1 and 3)
    and "step 2 4" as a list of steps, so every one got the first value (silently)."""
    units = {_UNIT_KIND[m.group("unit")] for m in _UNIT_SAID.finditer(normal)}
    if len(units) != 1 or (" and " not in normal and " , " not in normal):
        return normal, ()
    unit = units.pop()
    first = _UNIT_SAID.search(normal)
    assert first is not None
    head, tail = normal[:first.end()], normal[first.end():]
    read: list[str] = []

    def add(m: re.Match[str]) -> str:
        read.append(f"read '{m.group('num')}' as {m.group('num')} {unit}")
        return f"{m.group('pre')}{m.group('num')} {unit}{m.group('post')}"

    for gap in _UNIT_GAPS:
        tail = gap.sub(add, tail)
    out = _VALUE_FIRST.sub(r"\2 \1", head + tail)  # "2 s for step 1": step 1 2 s
    return out, tuple(read)


IT_SUBJECT = re.compile(r"^((?:and |also |then |but |so )*)(?:it|that 1|this 1|that step|this step)"
                        r"(?= (?:should|must|needs to|has to|is to|will|can|could|ought to|is supposed to)\b)"
                        r"(?!.*\b(?:whole|always|everywhere|throughout|all the time|every|each|all)\b)")
"""'it' as the subject of a modal in a clause after one that named a step ("make step 2 slower and it
should also touch"): that step (the clause reader substitutes the steps named before); "it should
touch the whole time" speaks of the whole motion and is left as said."""


def elliptic(normal: str) -> tuple[str, tuple[str, ...]]:
    """Steps said without their noun or predicate, as people say a second wish that repeats the
    first: bare numbers as the objects of a verb of manner ("make 2 slower and 4 too", "speed up 1
    and 3": steps 2 and 4, steps 1 and 3, not the whole plan), a bare number or a step with "too" /
    "also" / "do the same for" after a clause that named a step ("and 4 too", "and also step 4",
    "do the same with step 4": that step gets the same change, written "and step 4 too", which the
    structure reads as a list). A number of a step the plan lacks is read as that step too, so that the
    reader says there is no such step instead of changing the whole plan. "Speed step 5 up" is "speed
    up step 5"; "same for 4" in the next sentence is the same change for step 4."""
    read: list[str] = []
    out = _PARTICLE.sub(r"\1 \3 \2", normal)  # "speed step 5 up": speed up step 5

    def steps(m: re.Match[str]) -> str:
        nums = [int(x) for x in re.findall(r"\d+", m.group("nums"))]  # a step the plan lacks is asked about
        said = f"step {nums[0]}" if len(nums) == 1 else \
            "steps " + " , ".join(map(str, nums[:-1])) + f" and {nums[-1]}"
        read.append(f"read '{m.group('nums')}' as {said}")
        return f"{m.group('verb')}{m.group('down') or ''} {said}" if m.group("verb") in ("slow", "speed") \
            else f"{m.group('verb')} {said}"

    out = _BARE_STEPS.sub(steps, out)

    def listed(m: re.Match[str]) -> str:
        nums = [int(x) for x in re.findall(r"\d+", m.group("nums"))]
        said = f"step {nums[0]}" if len(nums) == 1 else \
            "steps " + " , ".join(map(str, nums[:-1])) + f" and {nums[-1]}"
        read.append(f"read '{m.group('nums')}' as {said}")
        return m.group(0).replace(m.group("nums"), said)

    out = _LEADING_BARE.sub(listed, out)
    out = _TRAILING_BARE.sub(listed, out)
    if not re.search(r"\b(?:steps?|poses?) \d|\bthe (?:last|first|final) (?:step|pose|move|one)\b", out):
        return out, tuple(read)

    def too(m: re.Match[str]) -> str:
        k = int(m.group("num"))
        if not re.search(r"\b(?:steps?|poses?) \d", out[:m.start()]):
            return m.group(0)
        read.append(f"read '{m.group('num')}' as step {k}")
        return f" and step {k}{m.group('tail')}"

    out = _TOO.sub(too, out)

    def beside(m: re.Match[str]) -> str:
        named = [re.findall(r"\d+", x) for x in re.findall(STEP_LIST, out[:m.start()])]
        if len(named) != 1 or len(named[0]) != 1:  # "steps 2 and 4 touch and the one before it too": which?
            return m.group(0)
        k = int(named[0][0]) + (1 if m.group("side") == "after" else -1)
        read.append(f"read '{m.group(0).strip()}' as step {k}")
        return f"{m.group('lead')}step {k}{m.group('tail')}"

    out = _BESIDE_TOO.sub(beside, out)

    def also(m: re.Match[str]) -> str:
        if not re.search(r"\b(?:steps?|poses?) \d|\bthe (?:last|first|final)\b", out[:m.start()]):
            return m.group(0)
        ref = f"step {m.group('ref')}" if m.group("ref").isdigit() else m.group("ref")  # "same for 4"
        read.append(f"read '{m.group(0).strip(' ;.')}' as the same change for {ref}")
        return f" and {ref} too"

    out = _SAME_FOR.sub(also, _ALSO_STEP.sub(also, out))
    return out, tuple(read)


_STEP_SUBJECT = rf"(?:the )?(?:{STEP_LIST}|the (?:last|first|final|second|third|fourth) (?:step|pose|move|one))"
_MODAL = (r"(?:should|must|needs to|need to|has to|have to|is to|will|can|could|ought to|is going to|"
          r"is supposed to|would need to)(?: also| really| just| now)?")
_SECOND_VERB = (r"(?:take|takes|touch|go|move|be|get|turn|rotate|tilt|tip|end|stay|press|last|finish|come|"
                r"hold|wait|pause|rise|lift|lower|sit|hover|slow down|speed up|slow|speed)")
_SHARED_SUBJECT = re.compile(rf"(?:^|(?<=, )|(?<=; )|(?<=^so )|(?<=^and )|(?<=^also ))"
                             rf"(?P<subj>{_STEP_SUBJECT} {_MODAL}) (?P<vp>(?:(?!\b(?:steps?|poses?) \d|\bthen\b)"
                             rf"[^,;.])+?)(?P<conj>(?: ,)? and (?:also )?)(?P<verb>{_SECOND_VERB})\b(?P<rest>[^;.]*)")
"""'step 4 has to go to the centre and take 3 seconds': the second predicate shares the subject."""
_SAFE_VERB = r"(?:take|takes|last|be|touch|press|stay|hover|tilt|turn|rotate|end|finish)"
_CAUSED = re.compile(rf"\b(?P<subj>(?:make|let|have) {_STEP_SUBJECT}) (?P<vp>(?:(?!\b(?:steps?|poses?) \d|\bthen\b)"
                     rf"[^,;.])+?)(?P<conj>(?: ,)? and (?:also )?)(?P<verb>{_SAFE_VERB})\b(?P<rest>[^;.]*)")
"""'make step 3 touch and take 2 seconds': the step made to do the first is made to do the second
(verbs that no motion of the robot as a whole is said with; "and go to the centre" may be a new pose,
so it stays as said)."""
_SOURCE = re.compile(r"\b(?:as|than|like|of|with) (?:the )?(?:steps?|poses?) \d")
"""A step named as the source of a value ("as long as step 2"), not as the one to change."""


def shared_subject(normal: str) -> tuple[str, tuple[str, ...]]:
    """'Step 4 has to go to the centre and take 3 seconds', 'step 5 needs to touch and be slower':
    a step said as the subject of a modal ("should", "has to", "needs to") is the subject of a
    second predicate joined by "and" that has none of its own, so that predicate changes the same
    step ("...; step 4 has to take 3 seconds", two clauses); before, the second predicate was a clause with no
    step and changed every step. A second predicate that names a step of its own ("and take as long
    as step 2"), one said with "then" (a motion after the step: "should touch and then go to the
    centre") and a first predicate over a comma stay as said. A step made to do something ("make
    step 3 touch and take 2 seconds") is made to do the second too, for verbs of a step's own manner
    (take, last, be, touch, tilt, ...), not for "go" / "move" (which may say a new pose)."""
    read: list[str] = []

    def sub(m: re.Match[str]) -> str:
        rest = _SOURCE.sub("", m.group("rest"))
        if re.search(r"\b(?:steps?|poses?) \d|\bthe (?:last|first|final) (?:step|pose|one)\b", rest):
            return m.group(0)
        verb = "" if m.group("verb") == "be" and m.group("subj").startswith(("make", "let", "have")) \
            else f" {m.group('verb')}"  # "make step 2 touch and be slower": make step 2 slower
        said = f"{m.group('subj')} {m.group('vp')} ; {m.group('subj')}{verb}{m.group('rest')}"  # two clauses
        read.append(f"read '{m.group(0)}' as '{said}'")
        return said

    out = _CAUSED.sub(sub, _SHARED_SUBJECT.sub(sub, normal))
    return out, tuple(read)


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


__all__ = ["IT_SUBJECT", "distribute", "elided_units", "elliptic", "phase_verbs", "shared_subject",
           "there_too"]


_WHOLE_TIME_CLAUSE = re.compile(
    r" , (?:and |but |also )*(?P<subj>it|the sponge|the jug|the arm|the robot)"
    r"(?= (?:should|must|needs to|has to|is to|ought to|is supposed to|has got to) (?!.*\bsteps? \d)"
    rf"(?=.*(?:{words.ALWAYS})))")
"""'slow down step 2, it should touch the tray the whole time': the clause after the comma speaks of
the whole motion ("the whole time"), so it is a wish of its own, not one more of step 2's (before: only
step 2 touched)."""

_EVERY_STEP_CLAUSE = re.compile(
    r"(?P<rest>\bsteps? \d+(?: [a-z0-9]+){0,5}?) (?:,|and|but) (?:and |but |also |plus )*(?=(?:every|each|all)\b)"
    r"(?P<subj>(?:every|each) (?:step|pose|move|point)|all (?:the |of the )?(?:steps|poses|moves|points))"
    r"(?= (?:should|must|needs to|has to|have to|need to|ought to|is to|are to)\b)")
"""'slow down step 2, every step should touch the tray': a clause whose subject is every step, after a
clause about one step, is a wish of its own (before: the first clause's change went to every step)."""


def whole_time_clause(normal: str) -> tuple[str, tuple[str, ...]]:
    """A clause with a modifier of the whole motion after a comma, said as a sentence of its own."""
    out = _WHOLE_TIME_CLAUSE.sub(lambda m: f" ; {m.group('subj')}", normal, count=1)
    out = _EVERY_STEP_CLAUSE.sub(lambda m: f"{m.group('rest')} ; {m.group('subj')}", out, count=1)
    return out, (() if out == normal else (f"read '{normal}' as '{out}'",))


