"""Negation, contrast and self-repair said around a change (session 7).

Rewrites of the normal form (``text.normalize`` calls them) for constructions whose words say what
must NOT happen, or take back what was just said, next to what should happen instead:

- a number repaired in speech ("2 seconds no sorry 1 second", "60 instead of 45 no sorry 70"): the
  value after the marker replaces the value asserted before it, never a step number nor the old value
  of "instead of" (:func:`repair_numbers`, before the word-level repairs of ``text._self_repairs``);
- a negated value with its replacement ("not -90 on step 3, -95", "it is not 2 s i want, it is 3"):
  the replacement, said where the negated value stood;
- a negated step with the step meant ("not step 3 - step 2 should be slower"): a spaced dash after
  the negated step is the comma of the contrast;
- a step that is not wanted ("no need for step 2", "step 2, i do not want it"): a deletion; the reason
  given after it ("it does not pour anything anyway", "is not useful") says nothing more;
- a wish denied ("i never asked for the sponge to twist at step 5"): do not do it;
- a negated universal with an exception ("apart from the first one, no step should stay in the air"):
  every other step touches;
- a denied way of moving to a place ("never let the sponge go under the tray"): it should never be
  there;
- a denied finish with the finish meant ("do not finish at the left rim; finish over the right rim"):
  the last step goes there;
- a change said with "nothing except" ("do not change anything except the stiffness, make it low"):
  that setting, said as the object of the change;
- a wrong step named after a change ("wrong step, that should be step 3"): the last change moved to
  that step (``changes.read_change`` reads "not that 1 , step 3").

:func:`keeps` recognises keep-clauses the structure reader did not ("step 2 can stay as it is", "do not
touch steps 1 and 4"), and :func:`aspect_kept` the steps judged fine on one aspect and changed on
another in the next clause ("step 2 is in the right place but it is too slow").
"""

from __future__ import annotations

import re

_NUM = r"-?\d+(?:\.\d+)?"
_UNIT = r"(?:seconds?|secs?|s|deg|ml|percent|%)"
_MARKER = (r"(?:no,? sorry|no,? wait|wait,? no|sorry|i mean|i meant|or rather|oops|no,? actually|actually no|"
           r"no,? make (?:it|that)|no,? scratch that|scratch that|wait)")
_STEP_NOUN = r"(?:step|steps|pose|poses|point|points|tp|tps)"

_NUMBER_REPAIR = re.compile(
    rf"(?<![\w.-])(?P<old>{_NUM})(?P<unit> {_UNIT})?"
    rf"(?P<rejected> (?:instead of|rather than|not) {_NUM}(?: {_UNIT})?)?"
    rf"\s*,?\s*\b{_MARKER}\s*,?\s+(?:(?:like|uh|um|maybe|say|just|make it|it is|more like) )*"
    rf"(?P<new>{_NUM})(?P<unit2> {_UNIT})?(?![\w.])")
"""A number repaired by the number said after a repair marker ("2 seconds no sorry 1 second"); the
value rejected with "instead of" goes with the one repaired ("60 instead of 45 no sorry 70")."""


def before_repairs(t: str) -> str:
    """'step 1 take 2 seconds no sorry 1 second' -> 'step 1 take 1 second'; '60 instead of 45 no sorry
    70' -> '70'. A step number before the marker is never the number repaired (``text`` repairs
    "step 4 no wait step 3" itself), and units must agree where both are said."""
    def repl(m: re.Match[str]) -> str:
        if re.search(rf"\b{_STEP_NOUN} $", t[:m.start()]):
            return m.group(0)
        unit, unit2 = (m.group("unit") or "").strip(), (m.group("unit2") or "").strip()
        if unit and unit2 and unit.rstrip("s") != unit2.rstrip("s"):
            return m.group(0)
        return m.group("new") + (" " + (unit2 or unit) if unit or unit2 else "")
    return _NUMBER_REPAIR.sub(repl, t)


def negated_all(t: str) -> str:
    """'apart from the first one, no step should stay up in the air' -> 'every step except step 1
    should touch'; called before the repairs of speech, which would read "step 1, no step" as a step
    said again."""
    for pattern, rep in _NEGATED_ALL:
        t = pattern.sub(rep, t)
    return t


_NEGATED_VALUE = re.compile(
    rf"(?:^|(?<=[,;.] ))(?:it is |that is |it should not be |)not (?P<old>{_NUM})(?P<unit> {_UNIT})?"
    rf"(?P<mid>(?: (?!not\b)[a-z0-9-]+){{0,6}}?) (?:,|;|-) (?:(?:but|rather|it is|it should be|make it|i want|"
    rf"just|instead) )*(?P<new>{_NUM})(?P<unit2> {_UNIT})?(?P<end> (?:instead|please))?(?= *(?:[,;.]|$))")
"""'not -90 on step 3 , -95', 'it is not -90 i want on step 3 , it is -80': the negated value and
its replacement of the same kind, in one request."""
_WANT = re.compile(r"^ (?:i|we) (?:want|need|meant|mean|asked for|said)\b")


def _negated_value(m: re.Match[str]) -> str:
    unit, unit2 = (m.group("unit") or "").strip(), (m.group("unit2") or "").strip()
    if unit and unit2 and unit.rstrip("s") != unit2.rstrip("s"):
        return m.group(0)
    mid = _WANT.sub("", m.group("mid"))
    u = unit2 or unit
    return f"{mid.strip()} , {m.group('new')}{' ' + u if u else ''}".strip(" ,")


_STEP_REF = r"(?:the )?step \d+"
_STEP_DESC = rf"(?:{_STEP_REF}|(?:the|that|this) (?:[a-z0-9-]+ ){{1,3}}?(?:step|pose|move|tilt|turn|1))"
"""A step named by its number or described ("the -45 step", "that extra tilt")."""
_NEGATED_STEP_DASH = re.compile(rf"\bnot ({_STEP_REF}) - (?=(?:the )?step \d+\b)")
"""'not step 3 - step 2 should be slower': the dash of the contrast."""

_UNWANTED_STEP = (
    # "no need for step 2", "there is no need for step 2 anymore"
    (re.compile(rf"\b(?:there is |we have |i have )?no (?:need|use) for ({_STEP_DESC})(?: (?:anymore|any more|at all))?"
                r"(?= *(?:[,;.]|$))"), r"delete \1"),
    # "step 2 , i do not want it", "step 2 , we do not need it"
    (re.compile(rf"^({_STEP_DESC}) , (?:i|we) (?:do not|never|no longer) (?:want|need|like) (?:it|that 1|this 1)"
                r"(?: (?:anymore|any more|at all))?(?= *(?:[,;.]|$))"), r"delete \1"),
    # "i do not want step 2 anymore", "we do not need step 2"
    (re.compile(rf"^(?:i|we) (?:do not|no longer) (?:want|need) ({_STEP_DESC})(?: (?:anymore|any more|at all))?"
                r"(?= *(?:[,;.]|$))"), r"delete \1"),
)
_REASON_AFTER_DELETE = re.compile(
    rf"^(delete {_STEP_DESC}) , (?:(?:since|because|as) )?(?:it|that 1|this 1|that|this)?\s*"
    r"(?:(?:does|did|is|was) not (?:pour|clean|wipe|do|add|help|need|matter)\w*(?: (?:anything|any water|much|"
    r"a thing|at all))?|(?:is|was) (?:not (?:useful|needed|necessary|doing anything)|useless|pointless|"
    r"unnecessary|redundant))(?: (?:anyway|anyhow|at all))?(?= *(?:[.]|$))")
"""A reason given for a deletion ("it does not pour anything anyway", "is not useful"): said about the
step deleted, it asks for nothing more."""
_SECOND_CLAUSE_REASON = re.compile(rf"^(delete {_STEP_DESC}) , (?:is|was) (?:not useful|useless|pointless|"
                                   r"unnecessary|redundant|not needed)(?= *(?:[.]|$))")

_DENIED_WISH = re.compile(r"\b(?:i|we) (?:never|did not|have not|have never|do not remember having) "
                          r"(?:asked|ask|wanted|want|said|told you)(?: you| for)?"
                          r"(?: (?:the sponge|the jug|it|the arm))? "
                          r"to (?=(?:twist|turn|rotate|tilt|touch|press|go|stop|pause|wait|move)\b)")
"""'i never asked for the sponge to twist at step 5': the motion was not wished: do not do it."""

_NO_STEP = (r"no (?:step|pose|point|position|1|one)s? (?:should|must|may|can|is allowed to|ought to) "
            r"(?:stay |be |remain |keep |hover )*(?:up )?"
            r"(?:in the air|above(?: the \w+)?|hovering|off the \w+|floating)")
_EXCEPT_FIRST = (r"(?:apart from|except(?: for)?|other than|besides|but) "
                 r"(?:the step 1|step 1|step one|the first(?: 1| one| step| pose| position)?|the approach)")
_NEGATED_ALL = (
    (re.compile(rf"\b{_EXCEPT_FIRST}\s*,?\s*{_NO_STEP}"), "every step except step 1 should touch"),
    (re.compile(rf"\b{_NO_STEP}\s*,?\s*{_EXCEPT_FIRST}\b"), "every step except step 1 should touch"),
    (re.compile(rf"\bno (?:step|pose|point|position)s? {_EXCEPT_FIRST} (?:should|must|may|can) "
                r"(?:stay |be |remain |hover )*(?:up )?"
                r"(?:in the air|above(?: the \w+)?|hovering|off the \w+|floating)"),
     "every step except step 1 should touch"),
)
"""'apart from the first one, no step should stay up in the air': every step but the approach
touches (without the exception the reader asks whether the approach touches too)."""

_UNTOUCHED_STEPS = re.compile(r"\b(?:do not|never|please do not) (?:touch|change|modify|alter) (?:the )?"
                              r"(steps \d+(?: (?:,|and|, and) \d+)+)(?= *(?:[,;.]|and|but|$))")
"""'do not touch steps 1 and 4': the steps left alone, as "leave steps 1 and 4 alone" says it."""

_KEPT_AND_KEPT = re.compile(r"\b(alone|as it is|as they are|unchanged|untouched|the same) and "
                            r"(?=(?:leave|keep|do not touch|do not change|never touch)\b)")
"""'leave the timing alone and leave steps 1 and 4 alone': two keep-clauses, each of its own."""

_NEVER_LET = re.compile(r"\b(?:never|do not|please do not) (?:let|allow) (the \w+|it) (?:to )?"
                        r"(?:go|dip|get|move|sink|drop) (under|below|beneath|underneath)"
                        r"(?: the surface of)?(?= the \w+)")
"""'never let the sponge go under the tray': it should never be under it."""

_DENIED_FINISH = re.compile(
    r"\b(?:do not|never|should not|must not) (?:finish|end|stop) (?:at|on|over|above|by) (?P<old>the [a-z ]+?) ?[;,] "
    r"(?:but |instead |rather )?(?:(?:it should |you should |please |just )?(?:finish|end|stop)) "
    r"(?P<how>(?:(?:upright|level|straight|tilted|touching|above|over|at|on|by) )*?)(?P<prep>over|above|at|on|by) "
    r"(?P<new>the [a-z ]+?)(?: instead)?(?= *(?:[.;,]|$))")
"""'do not finish at the left rim; finish upright over the right rim': the last step goes there."""

_ONLY_SETTING = re.compile(
    r"\b(?:do not|please do not|never) (?:change|touch|alter|modify) anything (?:else )?(?:except|but|apart from|other "
    r"than|besides|save)(?: for)? (?P<what>the (?:stiffness|speed|timing|duration|tilt|angle|rotation|turning))"
    r" ?[,:;]? (?:just |only |and )?(?P<verb>make|set|put|turn|change) (?:it|that)\b")
"""'do not change anything except the stiffness, make it low': the setting named is the object."""

_WRONG_STEP = re.compile(
    r"^(?:(?:no|oops|sorry|hmm|ah) ,? )*(?:(?:that|this) (?:is|was) |you (?:changed|edited|did|picked|used) )?"
    r"(?:the )?wrong (?:step|1|one|pose) ?,? (?:(?:that|it|this) should (?:be|have been)|i meant|i mean|"
    r"(?:that|it) was|should be|it is|it was) (?=step \d+ *$)")
"""'wrong step, that should be step 3' after a change: the change moved to step 3."""

NEIGHBOUR_OF_CHANGE = re.compile(r"(?:the )?(?:(?:1|one|step|pose|move) (?:after|before) "
                                 r"(?:it|that|this|that 1|this 1)|(?:next|previous) (?:1|one|step|pose|move))")
"""'the step after it', 'the next one' said as the step a change was meant for: counted from the steps
the last change touched, which only the refiner's focus knows."""

_TRAILING_CLARIFIER = re.compile(r"^(.*\b(?:stiffer|softer|firmer|looser)) (the arm|the robot) i mean *$")
"""'make it softer the arm i mean': "the arm" says what "it" was; nothing is repaired."""


def rewrite(t: str) -> str:
    """The rewrites of the module docstring, on a normalised request (numbers as digits)."""
    t = _NEGATED_VALUE.sub(_negated_value, t)
    t = _NEGATED_STEP_DASH.sub(r"not \1 , ", t)
    for pattern, repl in _UNWANTED_STEP:
        t = pattern.sub(repl, t)
    t = _REASON_AFTER_DELETE.sub(r"\1", t)
    t = _SECOND_CLAUSE_REASON.sub(r"\1", t)
    t = _DENIED_WISH.sub("do not ", t)
    t = _UNTOUCHED_STEPS.sub(r"leave \1 alone", t)
    t = _KEPT_AND_KEPT.sub(r"\1 ; ", t)
    t = _NEVER_LET.sub(lambda m: f"{m.group(1)} should never be {m.group(2)}", t)
    t = _DENIED_FINISH.sub(lambda m: f"the last step should be {m.group('how')}{m.group('prep')} {m.group('new')} "
                                     f"instead of {m.group('old')}", t)
    t = _ONLY_SETTING.sub(lambda m: f"{m.group('verb')} {m.group('what')}", t)
    t = _WRONG_STEP.sub("not that 1 , ", t)
    t = _TRAILING_CLARIFIER.sub(r"\1", t)
    return re.sub(r"\s+", " ", t).strip()


_KEEP_CLAUSE = re.compile(
    rf"^(?:please |just |but |and )*(?:(?:{_STEP_REF}|steps \d+(?: (?:,|and|, and) \d+)*|it|that 1|this 1) "
    r"(?:can|should|may|will|could|must|is to|has to) (?:just )?(?:stay|remain|be left|be kept)(?: exactly)? "
    r"(?:as it is|as is|as they are|the same|where it is|where they are|unchanged|untouched|alone|like it is|"
    r"like that|like this|how it is)|(?:do not|never) (?:touch|change|modify|alter) (?:the )?steps \d+"
    r"(?: (?:,|and|, and) \d+)+|(?:the )?step \d+ is (?:in|at) (?:the|a) (?:right|correct|good) (?:place|spot|position)"
    r"|(?:the )?step \d+ is (?:exactly )?where it should be)$")
"""Keep-clauses of the structure reader's kind ("leave step 2 as it is") in other shapes."""


def keeps(text: str) -> bool:
    """Whether a clause (normal form, stripped) only keeps the steps it names."""
    return _KEEP_CLAUSE.search(text.strip(" ,")) is not None


_JUDGED_BUT = re.compile(r"\b(?:the )?step (\d+) is (?:fine|ok|okay|good|alright|in (?:the|a) (?:right|correct|good) "
                         r"(?:place|spot|position)|(?:exactly )?where it should be) (?:,\s*)?but (?:it|step \1|that 1) "
                         r"(?P<rest>[^,;.]*)")
_PLACE_CHANGE = re.compile(r"\b(?:move|go|goes|put|send|place|corner|edge|center|centre|rim|middle|left|right|top|"
                           r"bottom|instead|delete|remove)\b")


def aspect_kept(text: str) -> frozenset[int]:
    """Steps judged fine and then changed in the next clause, about themselves ("step 2 is in the right
    place but it is too slow"): the judgement keeps the other aspects, not the step. A change of place
    after it ("step 2 is fine but move it to the center") keeps the guard's question."""
    return frozenset(int(m.group(1)) for m in _JUDGED_BUT.finditer(text) if not _PLACE_CHANGE.search(m.group("rest")))
