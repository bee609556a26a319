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
from typing import NamedTuple

from ..backend import Question
from .stepnames import named_numbers
from .units import SECOND_WORDS

_NUM = r"-?\d+(?:\.\d+)?"
_UNIT = r"(?:seconds?|secs?|s|deg|ml|percent|%)"
_MARKER = (r"(?:actually|no,? sorry|no,? wait|wait,? no|sorry|i mean|i meant|or rather|oops|no,? actually|actually no|"
           r"no,? make (?:it|that)|no,? scratch that|scratch that|wait)")
_STEP_NOUN = r"(?:step|steps|pose|poses|point|points|tp|tps)"

_NUMBER_REPAIR = re.compile(
    rf"(?<![\w.-])(?P<old>{_NUM})(?P<unit> {_UNIT})?"
    rf"(?P<rejected> (?:instead of|rather than|not) {_NUM}(?: {_UNIT})?)?"
    rf"\s*,?\s*\b{_MARKER}\s*,?\s+(?:(?:like|uh|um|maybe|say|just|make it|it is|more like) )*"
    rf"(?P<new>{_NUM})(?P<unit2> {_UNIT})?(?![\w.])")
"""A number repaired by the number said after a repair marker ("2 seconds no sorry 1 second"); the
value rejected with "instead of" goes with the one repaired ("60 instead of 45 no sorry 70")."""


_WITHDRAWN = re.compile(
    r"^(?P<wish>[^,;.]*?)\s*,?\s*\b(?:actually|wait|no|sorry|oh|hmm)(?:[ ,]+(?:actually|wait|no|sorry|oh))*[ ,]+"
    r"(?:just |better |let us )?(?:leave|keep) (?:it|that|them|the \w+)"
    r"(?: (?:at|on) (?:the )?(?P<value>\w+)| as (?:it is|is|they are)| alone| the same| unchanged| where it is|"
    r" how it is)?"
    r"(?:(?:\s*,\s*|\s+)(?:and |then |but )?(?:(?:just|then|instead|only) )*(?P<rest>\S.*))?$")
"""'set the stiffness to high actually wait no leave it at medium and just make step 1 quicker': a
wish taken back with a keep-clause; what follows it is the request."""


def _withdrawn(t: str) -> str:
    m = _WITHDRAWN.match(t)
    if m is None or not re.search(r"\b(?:make|set|do|put|turn|change|go|use|give|tilt|move|add)\b", m.group("wish")):
        return t
    value, rest = m.group("value"), m.group("rest")
    if value is not None:  # "leave it at medium": the value kept is said, so no rule may change it
        noun = re.search(r"\b(stiffness|speed|timing|duration|tilt|angle|rotation)\b", m.group("wish"))
        if noun is None and value not in ("low", "medium", "high"):
            return t
        kept = f"keep the {noun.group(1) if noun else 'stiffness'} at {value}"
        return f"{rest} , {kept}" if rest else kept
    return rest or "leave it as it is"


_DASHED_MARKER = re.compile(r"\s+-+\s+(?=(?:no|sorry|wait|i mean|i meant|or rather|actually|scratch that)\b)"
                            r"|\b(no|wait|sorry|mean|meant|rather|actually)\s+-+\s+")
"""'make step 2 faster - no, slower', 'to -70 - no wait - -75': a dash around a repair marker is its comma."""


_CLAUSE_REPAIR = re.compile(
    r"^(?P<wish>[^,;.]*?)\s*,?\s*\b(?:actually no|no,? actually|no,? wait|wait,? no|no,? sorry|scratch that|"
    r"no,? scratch that)"
    r"\s*,?\s+(?P<new>(?:make|set|put|turn|tilt|speed|slow|move|give|have|let|send|delete|remove|add)\b.*)$")
"""'slow down step 2, actually no, speed it up': a whole clause repaired by a clause with its own verb;
"it" in the repair is the step the repaired clause named."""


def _clause_repair(t: str) -> str:
    m = _CLAUSE_REPAIR.match(t)
    if m is None or not re.search(r"\b(?:make|set|put|turn|tilt|speed|slow|move|give|have|let|send|delete|remove|add|"
                                  r"go|use)\b", m.group("wish")):
        return t
    steps = re.findall(r"\bstep \d+\b", m.group("wish"))
    new = m.group("new")
    if len(set(steps)) == 1 and not re.search(r"\bsteps? \d", new):
        new = re.sub(r"\b(speed|slow|turn|tilt|bring) it (up|down)\b", r"\1 \2 it", new)  # "speed step 2 up" is unread
        new = re.sub(r"\bit\b", steps[0], new, count=1)
    return new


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
    t = _DASHED_MARKER.sub(lambda m: f"{m.group(1) or ''} , ", t).replace(" , , ", " , ")
    return _clause_repair(_withdrawn(_NUMBER_REPAIR.sub(repl, t)))


def negated_all(t: str) -> str:
    """'apart from the first one, no step should stay up in the air' -> 'every step except step 1
    should touch'; called before the repairs of speech, which would read "step 1, no step" as a step
    said again."""
    for pattern, rep in _NEGATED_ALL:
        t = pattern.sub(rep, t)
    # "leave step 1 alone and make the other ones slower": the steps not kept (said before the number
    # words, which write "ones" as "1" and so lose the plural that makes it "the rest")
    return re.sub(r"\b(the (?:other|remaining)) ones\b", r"\1 steps", t)


_NEGATED_VALUE = re.compile(
    rf"(?:^|(?<=[,;.] ))(?P<pre>(?:(?:so|and|ok|okay|well) )?(?:for |on |at )?(?:the )?(?:step \d+|"
    r"(?:tilt|turn|rotation|angle) of (?:the )?step \d+|(?:first|second|third|last|final|deepest|big|biggest|full) "
    r"(?:tilt|turn|rotation)) (?:, )?)?(?:it is |that is |it should not be |)not "
    rf"(?P<old>{_NUM})(?P<unit> {_UNIT})?"
    rf"(?P<mid>(?: (?!not\b)[a-z0-9-]+){{0,6}}?)"
    r"(?: [,;-](?: but| rather)?| but| rather|(?= more (?:like )?-?\d| closer to )) "
    rf"(?:(?:but|rather|it is|it should be|make it|i want|just|instead|more like|more|closer to|something like) )*"
    rf"(?P<new>{_NUM})(?P<unit2> {_UNIT})?(?P<end> (?:instead|please))?"
    r"(?= *(?:[,;.]|$))")
"""'not -90 on step 3 , -95', 'it is not -90 i want on step 3 , it is -80': the negated value and
its replacement of the same kind, in one request."""
_WANT = re.compile(r"^ (?:i|we) (?:want|need|meant|mean|asked for|said)\b")


def _negated_value(m: re.Match[str]) -> str:
    unit, unit2 = (m.group("unit") or "").strip(), (m.group("unit2") or "").strip()
    if unit and unit2 and unit.rstrip("s") != unit2.rstrip("s"):
        return m.group(0)
    mid = _WANT.sub("", m.group("mid"))
    u = unit2 or unit
    pre = (m.group("pre") or "").strip(" ,")
    return f"{pre} {mid.strip()} , {m.group('new')}{' ' + u if u else ''}".strip(" ,")


_STEP_REF = r"(?:the )?step \d+"
_LESS_OF = re.compile(r"\b(?:not (?:so|that|as|too) much|less) (?:of (?:a |the )?)?"
                      r"(tilt|tilting|tip|tipping|rotation|turn|"
                      r"turning|twist|twisting)(?: (?:on|at|for|in|of) (?:the (?:tilt|turn|rotation) of )?"
                      r"((?:the )?step \d+))"
                      r"(?= *(?:please *)?(?:[,;.]|$))")
"""'not so much tilt on step 3', 'less rotation at step 4': that step tilts / turns less."""
_PLACE_NP = r"the (?:[a-z]+ ){0,3}?(?:corner|edge|rim|center|centre|middle|midpoint)"
_NOT_BUT_PLACE = re.compile(rf"\bnot ({_PLACE_NP}) (?:,? )?but (?:rather )?({_PLACE_NP})\b")
"""'not the top left corner but the top right corner for step 1': the second place instead of the first."""
_VERTICAL_WORD = r"(?:on|onto|touching|against|above|over|under|below|beneath|underneath|into|in contact with)"
_SAID_THEN_DENIED = re.compile(
    rf"\b(?P<pos>(?:on|onto|touch|touches|touching|against|above|over|under|below|beneath|underneath|in contact with)"
    rf" (?:it|the \w+)) ?, (?:and )?(?:but )?not (?P<neg>{_VERTICAL_WORD} (?:it|the \w+))"
    r"(?= *(?:[,;.]|$|for\b|at\b|on\b))")
"""'step 3 should be on the tray, not under it': a relation said, then its opposite denied; the one said
is the wish (the denial only confirms it), as "on the tray instead of under it" says it."""
_DENIED_THEN_SAID = re.compile(
    rf"\bnot (?P<neg>(?:{_VERTICAL_WORD}|pressing|pressed|hovering|floating)(?: (?:it|the (?P<obj>\w+)))?)(?: ,)? but "
    rf"(?:rather |just |instead |simply )?(?P<pos>{_VERTICAL_WORD}|touch|pressing|hovering)"
    r"(?: (?P<it>it)| the (?P<obj2>\w+))?\b")
"""'not under the tray but on it', 'not below but just touching': the relation after "but" is the wish."""
_REPLACED_MANNER = re.compile(
    r"\b(rather than|instead of) (?:floating|float|hovering|hover|going|go|being|be|staying|stay|sitting|sit|"
    r"pressing|press|digging|dig|pushing|push|sinking|sink) (above|over|under|below|beneath|underneath|into)\b")
"""'on the tray rather than floating above it': the old relation said with a verb of manner; the
relation is what is replaced ("rather than above it"; "into" the surface is below it)."""
_COMPARATIVE = (r"(?:faster|slower|quicker|longer|shorter|stiffer|softer|firmer|looser|higher|lower|deeper|shallower|"
                r"further|farther|steeper|gentler|more|less)")
_NOT_THIS_BUT_THAT = re.compile(rf"^((?:the )?step \d+ (?:, )?)?not ({_COMPARATIVE}) , (?=({_COMPARATIVE})\b)")
"""'not faster, slower on step 2': the comparative said after the negated one is the wish. Said with
a marker ("not faster, I meant / but slower") it revises the last change (``changes._REVISED``)."""
_CLEFT = re.compile(r"\bit is (step \d+) (?:, )?(?:and )?not (?:step \d+) (?:, )?(?:that|which) "
                    r"(?=should|must|needs?|has to|"
                    r"ought to|is to)")
"""'it is step 3 not step 2 that should be slower': the cleft names the step the change is for."""
_FOCUS_CLEFT = re.compile(r"(?:^|(?<=[,;.] ))it is (?P<y>(?:the )?step \d+|the (?:last|first|final|next|previous) "
                          r"(?:1|step|pose|move)) (?:that|which) (?=\w)")
"""'it is the last one that feels too slow': a cleft with no step denied; the focus is the subject."""
_DISMISSED = re.compile(r"^(?:(?:oh|ok|okay|well|and) (?:, )?)*(?:(?:never mind|nevermind|do not worry about) "
                        r"(?:the \w+(?: thing| part| bit)?|step \d+|that|it)|(?:forget about|forget what i said about) "
                        r"(?:the (?!step\b)\w+(?: thing| part| bit)?|that|it)) , (?:(?:just|but|and) )*")
"""'never mind the stiffness, just make step 2 faster': the part dismissed asks for nothing. "Forget
(about) step 2" and "ignore step 2" may mean "drop it": they are left to the other readers."""
_NEGATED_ROTATION = re.compile(
    r"\b(?:(?:the (?:sponge|jug|arm|robot)|it) )?(?:should|must|does|do|need|needs|will) not (?:need to |have to |be )?"
    r"(turn|rotate|twist|tilt|turned|rotated|twisted|tilted|turning|rotating|twisting|tilting)"
    r"(?: (?:at all|anymore))? (?:at|on|in|for|during) ((?:the )?step \d+)(?= *(?:[,;.]|$))")
_ROTATION_SUBJECT = (r"(?:the )?step \d+|(?:the )?steps \d+(?: to \d+|(?: (?:,|and|, and) \d+)+)"
                     r"|the (?:very )?(?:first|last|final|opening|closing|penultimate|(?:second|2nd) to last)"
                     r"(?: (?:step|pose|move|1)| [2-9](?: (?:steps|poses|moves|1s))?)")
"""The subject of a denied rotation: a step or steps by number, or by position ("the final step",
"the last 2"), which the relative readers say as numbers later."""
_STEP_NOT_ROTATE = re.compile(
    rf"^({_ROTATION_SUBJECT}) (?:should|must|does|do|need|needs|will) not (?:need to |have to |be )?"
    r"(?:turn|rotate|twist|tilt|turned|rotated|twisted|tilted|turning|rotating|twisting|tilting)"
    r"(?: (?:at all|anymore))?"
    r"(?= *(?:[,;.]|$))")
"""'the sponge does not need to turn at step 4', 'step 3 should not rotate': no rotation at that step."""
_STEP_DESC = rf"(?:{_STEP_REF}|(?:the|that|this) (?:[a-z0-9-]+ ){{1,3}}?(?:step|pose|move|tilt|turn|1))"
"""A step named by its number or described ("the -45 step", "that extra tilt")."""
_NEGATED_STEP_DASH = re.compile(rf"\bnot ({_STEP_REF}) - (?=(?:the )?step \d+\b)")
"""'not step 3 - step 2 should be slower': the dash of the contrast."""

_REJECTED_STEP_FIRST = re.compile(
    r"^(?:(?:no|nope|oh|oops|sorry|wait|hmm|ah|ok|okay) (?:, )?)*not (?:the )?(?:steps? \d+(?: (?:and|,|or) \d+)*) "
    r"(?:, )?(?:(?:but|rather|instead|i mean|i meant) (?:, )?)*(?=[^,;.]*(?:\bsteps? \d+\b|"
    r"\bthe (?:very )?(?:last|first|final) (?:1|step|pose|move)\b))")
"""'not step 4, make step 3 touch', 'no, not step 2 - step 3 should touch': a step rejected before the
wish for another step changes nothing (before: the wish was read over both steps, or negated)."""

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
    # "i do not want the bottom left corner in there anymore", "we no longer need the center in the plan": the
    # steps at that point, as "delete the bottom left corner" says (a point no step visits is asked there)
    (re.compile(rf"^(?:i|we) (?:do not|no longer|really do not) (?:want|need) ({_PLACE_NP})"
                r"(?: (?:in there|in it|in the plan|in the path|in the motion|there|at all))?"
                r"(?: (?:anymore|any more|at all))?(?= *(?:[,;.]|$))"), r"delete \1"),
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
_UNTOUCHED_OR = re.compile(r"\b(?:do not|never|please do not) (?:touch|change|modify|alter) (?:the )?"
                           r"steps? (\d+(?: (?:,|and|, and|or|nor|, or) (?:step )?\d+)+)(?: ,)?"
                           r"(?= *(?:[,;.]|and\b|but\b|just\b|only\b|$))")
"""'don't change step 1 or 2', 'do not touch steps 1, 2 or 4': a negation over a disjunction keeps each
step ("not 1 and not 2"), said as the list kept: "leave steps 1 and 2 alone"."""
_NO_MORE_TURNING = re.compile(
    r"\b(?:(?P<s>(?:the )?step \d+) (?:, )?(?:no more|no|without) (?:turning|rotating|twisting|rotation|turn)"
    r"|(?:no more|no) (?:turning|rotating|twisting|rotation) (?:at|on|in|for) (?P<s2>(?:the )?step \d+))"
    r"(?: (?:anymore|at all))?(?= *(?:please *)?(?:[,;.]|$))")
"""'the step five no more turning please', 'no more twisting on step 2': no rotation at that step."""
_EXCEPTION_THEN_ITS_CHANGE = re.compile(
    r"^(?P<head>(?:please )?(?:make|set|turn|tilt|have|get|move|put|speed up|slow down) (?:all|every|each|everything)\b"
    r"[^,;.]*? (?:except(?: for)?|apart from|but not|other than) (?P<x>(?:the )?steps? \d+(?: (?:and|,) \d+)*)) "
    r"(?:, )?(?:which|that 1|this 1|that step|it) (?P<how>(?:should|must|needs? to|has to|ought to|can|could) \S.*)$")
"""'make all the steps slower except step 1, which should be faster': the exception with a change of
its own, said as a clause of its own ("...; step 1 should be faster")."""
_LATE_NOT = re.compile(
    r"(?P<head>\b(?:all|every|each|everything)\b[^,;.]*?) (?:, )?(?:only|just|but|except|apart from) "
    r"(?P<x>(?:the )?(?:first|last|final|second|third|fourth|fifth)(?: 1| step| one| pose)?|(?:the )?steps? \d+"
    r"(?: (?:and|or|,) \d+)*) not(?= *(?:please *)?(?:[,;.]|$))")
"""'all the steps make them touch, only the first not', 'every step slower, just step 2 not': the step
named before a final "not" is the exception to the universal ("... except the first")."""
_WOULD_NOT_TOUCH = re.compile(r"\b(?:i )?(?:would not|would never|would not even) "
                              r"(?:touch|change|modify|alter|mess with) (?:the )?(steps? \d+(?: (?:,|and|, and) \d+)*)"
                              r"(?: at all)?(?= *(?:[,;.]|and|but|$))")
"""'I wouldn't touch the first step at all': advice to leave it alone (a step is never touched by the
sponge; the tray is)."""

_KEPT_AND_KEPT = re.compile(r"\b(alone|as it is|as they are|unchanged|untouched|the same) and "
                            r"(?=(?:leave|keep|do not touch|do not change|never touch)\b)")
"""'leave the timing alone and leave steps 1 and 4 alone': two keep-clauses, each of its own."""

_NEVER_LET = re.compile(r"\b(?:never|do not|please do not) (?:let|allow) (the \w+|it) (?:to )?"
                        r"(?:go|dip|get|move|sink|drop) (under|below|beneath|underneath)"
                        r"(?: the surface of)?(?= the \w+)")
"""'never let the sponge go under the tray': it should never be under it."""
_NEVER_LET_PAST = re.compile(r"\b(never|do not|please do not) (?:let|allow) (?:it|the jug|the sponge|the arm) (?:to )?"
                             r"(go|tilt|tip|turn|rotate) (?=(?:any )?(?:past|beyond|further than|farther than|over) )")
"""'never let it go past 50 deg': the bound said of the motion, as 'never go past 50 deg'."""
_EMPHASIS_BEFORE_DENIAL = re.compile(
    r"(?:^|(?<=[,;.] ))(?:(?:and|but|oh|so) )*(?:whatever (?:you do|happens)|no matter what|at all costs|in any case)"
    r" (?:, )?(?=(?:please )?(?:never|do not|not)\b)")
"""'whatever you do, never ...', 'no matter what, do not ...': emphasis on the prohibition after it,
no instruction of its own."""
_NOT_NEEDED_SO_MUCH = re.compile(
    r"\b(?:(?:there|it) )?(?:is not need(?:ed)?|is no need|no need)(?: (?:for|of))? (?=(?:so|that|as|too) much\b)")
"""'is not need so much tilt for step 3', 'no need for that much tilt on step 2': not so much of it."""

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
    r"^(?:(?:no|oops|sorry|hmm|ah) (?:, )?)*(?:(?:that|this) (?:is|was) |you (?:changed|edited|did|picked|used) )?"
    r"(?:the )?wrong (?:step|1|one|pose) (?:, )?(?:(?:that|it|this) should (?:be|have been)|i meant|i mean|"
    r"(?:that|it) was|should be|it is|it was) (?=step \d+ *$)")
"""'wrong step, that should be step 3' after a change: the change moved to step 3."""

NEIGHBOUR_OF_CHANGE = re.compile(r"(?:the )?(?:(?:1|one|step|pose|move) (?:after|before) "
                                 r"(?:it|that|this|that 1|this 1)|(?:next|previous) (?:1|one|step|pose|move))")
"""'the step after it', 'the next one' said as the step a change was meant for: counted from the steps
the last change touched, which only the refiner's focus knows."""

ANALYTIC_COMPARATIVES = {"quick": "quicker", "fast": "faster", "rapid": "faster", "swift": "faster",
                         "speedy": "faster", "stiff": "stiffer", "firm": "firmer", "deep": "deeper", "steep": "steeper",
                         "gentle": "gentler", "slow": "slower", "long": "longer", "short": "shorter", "soft": "softer",
                         "high": "higher", "low": "lower", "hard": "harder", "far": "further"}
"""'more quick', 'more stiff': the comparative a learner builds with "more" is the word's own (one table, also
``spoken.learner_comparatives``)."""
_ANALYTIC_COMPARATIVE = re.compile(rf"\bmore ({'|'.join(ANALYTIC_COMPARATIVES)})\b(?! (?:than|as)\b)")
_OPPOSITE_OF = {"long": "shorter", "lengthy": "shorter", "short": "longer", "slow": "faster", "slowly": "faster",
            "sluggish": "faster", "fast": "slower", "quick": "slower", "quickly": "slower", "rapid": "slower",
            "stiff": "softer", "rigid": "softer", "firm": "softer", "soft": "stiffer", "compliant": "stiffer"}
_LESS_ADJECTIVE = re.compile(rf"(?<!\bno )(?<!\bnot )(?<!\bany )\bless ({'|'.join(_OPPOSITE_OF)})\b"
                             r"(?! (?:than|as)\b)")
"""'less long', 'less slow': "less" with an adjective of time or stiffness is the comparative of its
opposite ('shorter', 'faster'), not the adjective's own ("less slow" is never slower)."""

_NO_TURNING = re.compile(r"^(?:please )?(?:stop|quit) (?:turning|rotating|twisting)(?: (?:the sponge|it))?"
                         r"(?: (?:around|all the time|so much))?(?= *(?:[,;.]|$))"
                         r"|\b(?:none of the (?:steps|poses|moves)|no (?:step|pose|move)) "
                         r"(?:should|must|may|can|needs? to) (?:turn|rotate|twist|be turned|be rotated)"
                         r"(?= *(?:[,;.]|$))")
"""'stop turning the sponge', 'none of the steps should turn': no rotation anywhere."""
_NEEDLESSLY_LONG = re.compile(r"\b(?:does|do|did) not (?:have to|need to) take (?:that|so|this) long\b"
                              r"|\b(?:should|need) not take (?:that|so|this) long\b")
"""'step 3 does not have to take that long': quicker."""
_NOT_NEEDED_VALUE = re.compile(
    rf"\b(?:does|do) not need (?P<old>{_NUM}) (?P<unit>seconds?|s|secs?) , (?:just )?(?P<new>{_NUM})"
    r"(?: (?:seconds?|s|secs?))? "
    r"(?:is|would be|will be|should be) (?:enough|plenty|fine|sufficient|ok|okay)\b")
"""'step 1 does not need 2 seconds, 1 is enough': it should take the value said to be enough."""
_STAY_ON = re.compile(r"\b(?:the sponge|it) (?:should|must) (?:not|never) (?:leave|lift off|come off|come up from) the "
                      r"(tray|surface|table)(?= (?:from step \d+ to step \d+|between step \d+ and step \d+)\b)")
"""'the sponge should not leave the tray between step 2 and step 5': it stays on it there."""

_NOT_THIS_THEN_THAT = re.compile(
    rf"^(?P<subj>(?:the )?step \d+|it) (?:should|must) not be (?P<x>{_COMPARATIVE}) , (?:but )?(?:it|(?P=subj)|that 1) "
    rf"(?:should|must|needs? to|has to) be (?P<y>{_COMPARATIVE})\b")
"""'step 2 should not be slower, it should be faster': the wish is the one said after the negated one."""
_NEGATED_IMPERATIVE = re.compile(r"^(?:please )?(?:do not|never) (?P<verb>make|set|move|put|turn|tilt|send|give) "
                                 r"[^,;.]+? , (?:(?:just|but|instead|rather) )*(?=(?P=verb) (?!(?:it|them)\b))")
"""'do not make step 3 touch, make step 4 touch': the negated wish before the same wish for another
step says nothing."""
_NEGATED_THEN_INSTEAD = re.compile(
    r"^(?:please )?(?:do not|never|not) "
    r"(?:make|set|move|put|turn|tilt|send|give|speed up|slow down|change|raise|lower) "
    r"[^,;.]+? (?:, (?:(?:(?:just|but|instead|rather) )+(?=\w)|(?=[^,;.]+ instead *(?:please *)?$))"
    r"|(?:just|instead|rather) (?=(?:make|set|move|put|turn|tilt|send|give|speed|slow|raise|lower|let|have) )"
    r"|, (?=make (?:it |them )?(?:a (?:bit|little|lot) |much |more |less )?" + _COMPARATIVE + r"\b))")
"""'don't make the tilts faster, slow down the return instead', 'never move step 2, just make it touch':
the negated wish says what not to do; the wish after it (said with "instead", "just", "but", "rather")
is the request (before: the negated wish was applied, silently)."""
def _negated_then_instead(t: str) -> str:
    """The wish after a negated one, read alone (:data:`_NEGATED_THEN_INSTEAD`); its "it" / "them" is
    the step the negated wish named ("do not move step 2, make it touch instead": step 2 touches)."""
    m = _NEGATED_THEN_INSTEAD.search(t)
    if m is None:
        return t
    rest = t[m.end():]
    named = re.search(r"\b(?:the )?(steps? \d+(?: (?:to|and|,|, and) \d+)*)", m.group(0))
    if named is not None and re.search(r"\b(?:it|them)\b", rest):
        rest = re.sub(r"\b(?:it|them)\b", named.group(1), rest, count=1)
    elif named is not None and not re.search(r"\b(?:steps?|the|all|every|each)\b", rest):
        # "please not make step 2 faster , make more slow": the wish said with no object is about that step
        rest = re.sub(rf"^((?:please )?(?:make|let|have|get) )(?=(?:a (?:bit|little|lot) |much |more |less |"
                      rf"{_COMPARATIVE}\b))", rf"\1{named.group(1)} ", rest)
    return rest


_NOT_STEP_ASIDE = re.compile(r"\b(step \d+) , not (?:the )?step \d+ , ")
_NOT_STEP_AFTER = re.compile(r"^(?P<clause>[^,;.]*\bstep \d+\b[^,;.]*?) (?:, )?(?:but |and )?not (?:the )?step \d+"
                             r"(?= *(?:[.;]|$))")
"""'step 3, not step 2, should tilt to -80', 'step 1 should touch, not step 2': the step excluded
changes nothing."""
_NEGATED_VERB_VALUE = re.compile(
    rf"^(?P<subj>(?:the )?step \d+ )(?:should|must|does|do|will|can|is to)? ?not (?P<verb>go to|tilt to|turn to|"
    rf"rotate to|be at|be|take|turn|tilt|rotate) (?P<old>{_NUM})(?P<unit> {_UNIT})? (?:, )?"
    r"(?:but |rather |only |just )+"
    rf"(?:(?:to|at|it should be|make it) )?(?P<new>{_NUM})(?P<unit2> {_UNIT})?(?= *(?:[,;.]|$))")
"""'step 3 should not go to -90 but to -80', 'step 5 should not turn 90 deg, only 45': the value after
the contrast, said with the verb."""


def _negated_verb_value(m: re.Match[str]) -> str:
    unit, unit2 = (m.group("unit") or "").strip(), (m.group("unit2") or "").strip()
    if unit and unit2 and unit.rstrip("s") != unit2.rstrip("s"):
        return m.group(0)
    u = unit2 or unit
    return f"{m.group('subj')}should {m.group('verb')} {m.group('new')}{' ' + u if u else ''}"


_NOT_ENOUGH_TURN = re.compile(
    r"^(?:(?:the (?:jug|sponge|arm)|it) )?(?:(?P<s1>(?:the )?step \d+) )?(?:is|was|does|did) not (?:get )?"
    r"(?P<verb>tilt|tilted|tip|tipped|turn|turned|rotate|rotated|twist|twisted) enough"
    r"(?: (?:at|on|in|for) (?P<s2>(?:the )?step \d+))?(?= *(?:[,;.]|$))")
"""'step 2 is not tilted enough', 'the jug does not tilt enough at step 3': that step tilts / turns more
(before, the negation flipped the tilt to 0)."""
_NOT_ENOUGH = {"fast": "faster", "quick": "quicker", "slow": "slower", "stiff": "stiffer", "soft": "softer",
               "firm": "firmer"}
"""(A tilt "not steep / deep enough" is the complaint reader's, ``pouring.py``.)"""
_NOT_ADJ_ENOUGH = re.compile(rf"\b(?:is|are|was|were|be) not ({'|'.join(_NOT_ENOUGH)}) enough\b")
"""'step 2 is not fast enough': it should be faster."""
_ADV_MORE = {"hard": "harder", "firmly": "harder", "firm": "harder", "strongly": "harder", "strong": "harder",
             "fast": "faster", "quickly": "faster", "quick": "faster", "slow": "slower", "slowly": "slower",
             "gently": "more gently", "softly": "more gently", "lightly": "more gently"}
_VERB_BASE = {"presses": "press", "pressing": "press", "pushes": "push", "pushing": "push", "wipes": "wipe",
              "wiping": "wipe", "scrubs": "scrub", "scrubbing": "scrub", "rubs": "rub", "rubbing": "rub",
              "moves": "move", "moving": "move", "goes": "go", "going": "go"}
_NOT_VERB_ENOUGH = re.compile(
    r"(?:\b(?P<subj>(?:the )?step \d+ ))?\b(?:(?:it|the sponge|the arm|the robot|step \d+) )?"
    r"(?:does|do|did|is|are|was|were) not (?:really |quite |even |actually )?"
    r"(?P<verb>press|presses|pressing|push|pushes|pushing|wipe|wipes|wiping|scrub|scrubs|scrubbing|rub|rubs|"
    r"rubbing|move|moves|moving|go|goes|going)(?: (?:down|on it|on the \w+|into the \w+))? "
    r"(?P<adv>hard|firmly|firm|strongly|strong|fast|quickly|quick|slow|slowly|gently|softly|lightly) enough\b")
"""'it does not press hard enough', 'step 2 is not moving fast enough': the verb with its adverb one
degree up ("press harder", before: "press hard" negated, read as softer: silently wrong)."""
_NO_RETURN_AT_END = re.compile(r"\b(?:do not|never) (?:go back|return|come back) to (the [a-z ]+?) at the end"
                               r"(?= *(?:[.!]|$))")
"""'do not go back to the left rim at the end', said alone: a denied finish with no finish said, asked
(with the finish said after it, "...; end over the centre", the finish reader reads it)."""
_NOT_STEP_BARE = re.compile(r"\b(step \d+) (?:and |but )?not (?:the )?step \d+ (?=(?:should|must|needs?|has to|is to|"
                            r"will|can)\b)")
"""'step 2 not step 3 should be slower', 'step 2 and not step 4 should touch'."""

_TRAILING_CLARIFIER = re.compile(r"^(.*\b(?:stiffer|softer|firmer|looser)) (the arm|the robot) i mean *$")
"""'make it softer the arm i mean': "the arm" says what "it" was; nothing is repaired."""


_LEVEL = r"(?:low|medium|high)"
_NEGATED_LEVEL = re.compile(
    rf"(?:^|(?<=[,;.] ))(?:(?:the )?(?:arm )?(?:stiffness|compliance) (?::|, )?(?:should |must |is to )?(?:not be |"
    rf"is not |not )|(?:it should |it is )?not (?:be )?)(?P<old>{_LEVEL})(?P<s1> stiffness)?"
    rf"(?: ,| , but| but| , rather| rather| ;) (?:i want |make it |set it to |it should be |just )?"
    rf"(?P<new>{_LEVEL})(?P<s2> stiffness)?(?: (?:please|instead))*(?= *(?:[,;.]|$))")
"""'not medium stiffness , high', 'the stiffness should not be low but high': the level said after
the negated one (the three levels of ``Stiffness``), when the stiffness is named."""


def _negated_level(m: re.Match[str]) -> str:
    said = m.group(0)
    if ("stiffness" not in said and "compliance" not in said) or m.group("old") == m.group("new"):
        return said
    return f"set the stiffness to {m.group('new')}"


_NO_STOP_AT = re.compile(
    r"^(?:please )?(?:no|do not|never|without|stop) (?:stopping|stop|pausing|pause|halting|halt|stops|pauses|waiting)"
    r"(?: (?:at|on|by))? (?:the )?(?P<v>-?\d+)(?: deg)?(?: (?:tilt|step|pose|1))?(?: (?:on the way|in between|halfway|"
    r"midway|along the way|first))?"
    r"(?: *[,;]? *(?:just |and |but |instead )*(?:go|tilt|tip|pour|move) (?:it )?(?:straight|directly|right|"
    r"all the way)(?: (?:on|down))? to (?:the (?:full|deepest|final|last|whole|complete|maximum|max) "
    r"(?:tilt|pose|angle|pour|step)|step \d+))?"
    r"(?= *(?:please *)?(?:[.]|$))")
"""'no stopping at -45 on the way , go straight to the full tilt': the step at that angle is deleted (the
rest of the motion, the full tilt, is already in the plan); an angle no step has is asked there."""


_NO_PUSHING = re.compile(
    r"^(?:please )?(?:no more|stop|quit|do not keep|never) (?:pushing|pressing|digging|sinking|going|poking|stabbing)"
    r" (?:down )?(?:through|into|below|under|beneath) the (?:tray|surface)(?: surface)? (?:at|on|in) "
    r"(?P<place>the (?:[a-z]+ ){0,3}?(?:corner|edge|rim|center|centre|middle|midpoint|mid point))"
    r"(?: *[,;]? *(?:just |only |but )*(?:resting|sitting|lying|staying|being) "
    r"(?:on top|on the surface|on it|on the tray)(?: of it| of the tray)? (?:is|will be|would be) "
    r"(?:enough|fine|plenty|sufficient))?(?= *(?:please *)?(?:[.]|$))")
"""'no more pushing through the tray at the center , just resting on top is enough': the step at that point
touches, said as "the step that is below the tray at the center" (no step below there, or several: asked)."""

_PRESSING = r"(?:press|push|bear|scrub|rub|squeeze|grind|force|pressing|pushing|bearing|scrubbing|rubbing|squeezing)"
_NOT_SO_HARD = re.compile(
    rf"\b(?:(?:please )?(?:do not|never|stop|quit)|(?:there is )?no need to|(?:you|it|we|the (?:arm|robot)) "
    rf"(?:do|does) not (?:need|have) to) {_PRESSING}(?: (?:it|the sponge))?(?: (?:down|in|into it))?"
    r"(?: (?:on|into|onto|against) (?:the )?(?:tray|surface|it))? (?:so|that|this|too|as) "
    r"(?:hard|firmly|strongly|forcefully|much|heavily)(?: (?:on|into|onto|against) (?:the )?(?:tray|surface|it))?\b")
"""'don't push down so hard on the tray', 'no need to scrub that hard', 'stop pressing so firmly': a
softer arm (the force of contact is the stiffness's), never a step moved down or up."""
_NOT_SO_LIGHT = re.compile(_NOT_SO_HARD.pattern.replace("(?:hard|firmly|strongly|forcefully|much|heavily)",
                                                         "(?:lightly|softly|gently|weakly|little|delicately)"))
"""'don't press so lightly', 'stop rubbing that gently': a stiffer arm (before: a softer one, silently)."""

_NOT_SO_LONG_AT = re.compile(
    r"\b(?:(?:please )?(?:do not|never|stop|quit)|(?:there is )?no need to|(?:you|it|we|the (?:arm|robot|sponge|jug)) "
    r"(?:do|does|should|must) not(?: (?:need|have) to)?) (?:stay|stop|wait|linger|hang around|hang|pause|sit|dwell|"
    r"hover|spend|take|staying|stopping|waiting|lingering|hanging|pausing|sitting|dwelling|hovering|spending|taking)"
    r"(?: (?:around|there))? (?:so|that|this|too) long (?:at|over|on|by|near|above) "
    r"(?P<where>(?:the )?step \d+|the (?:[a-z-]+ ){0,3}?(?:corner|edge|rim|center|centre|middle|midpoint|mid point))"
    r"(?= *(?:please *)?(?:[,;.]|$))")
"""'no need to stay so long at the centre', 'don't linger that long over step 3': that step quicker
(the step at the point, which the reader of described steps settles from the plan), never a new
visit of the point."""


def _not_so_long_at(m: re.Match[str]) -> str:
    where = m.group("where")
    return f"{where} should be quicker" if re.match(r"(?:the )?step \d", where) else \
        f"the step at {where} should be quicker"

_DENIED_DIGGING = re.compile(
    r"\b(?:(?:the sponge|it|the robot|the arm) (?:should|must|may|shall) (?:not|never)(?: ever)?"
    r"|(?:please )?(?:do not|never)"
    r"|no more|no) (?:dig|digging|push|pushing|poke|poking|stab|stabbing|sink|sinking|gouge|gouging|cut|cutting|"
    r"plunge|plunging)(?: itself)? (?:into|through|in) (?P<what>the tray|the surface)"
    r"(?: (?:anywhere|at all|ever|anymore|any more|at any point|at any step))?(?: please)?(?= *(?:[,;.]|$))")
"""'the sponge shouldn't dig into the tray anywhere', 'don't stab into the surface': the complaint said
as a wish denied, read as the complaint ("the sponge digs into the tray": the steps below it touch)."""

_NOT_SO_MUCH_VERB = re.compile(
    r"\b(?:(?:please )?(?:do not|never)|no need to) (?P<verb>tilt|tip|turn|rotate|twist) "
    r"(?:(?P<what>(?:the (?:tilt|turn|rotation) of )?(?:the )?step \d+|it|the jug|the sponge)"
    r"(?: (?:at|on|in) (?P<at>(?:the )?step \d+))? )?"
    r"(?:so|that|as|too) (?:much|far)\b"
    r"(?: (?:at|on|in|for|during) (?P<at2>(?:the )?step \d+))?")
"""'don't tilt the first tilt so much', 'never turn step 3 that far': that step tilts / turns less (before:
"do not tilt step 2" was read, and step 2 set upright, silently)."""
_NOT_FURTHER_THAN = re.compile(r"\b(never|not|do not) (tilt|tip|go|turn|rotate)((?: \w+){0,2}) (?:any )?"
                               r"(?:further|farther|more|"
                               r"beyond) than (?=-?\d+(?: deg\b|\s*(?:[,;.]|$)))")
"""'never go further than 70 degrees': the bound said with "past", which the grammar reads."""
_NOT_WANTED_PAST = re.compile(r"\b(?:i|we) (?:do not|never) want (?:it|the jug|the arm|the robot) to "
                              r"(tilt|tip|go|turn) "
                              r"(?:any )?(?:past|beyond|further than|farther than|more than|over) (?=-?\d+\b)")
"""'I don't want it to tilt past 45': the bound, said as "never tilt past 45" (before: asked)."""
_PAST_BARE_NUMBER = re.compile(r"\b((?:never|not) (?:tilt|tip|go|turn)(?: \w+){0,2}? past -?\d+)"
                               r"(?! ?(?:deg|degrees|°|s|sec|secs|seconds|ml|%)\b)"
                               r"(?=\s*(?:[,;.]|$| please| at| on| for))")
"""'never tilt past 45': a bare number after "past" with a verb of rotation is an angle (before: "never
tilt" was read and the tilts set upright, silently)."""
_NOT_UNDER_AT = re.compile(r"\b(the sponge|it) (?:must|should|may) (?:not|never)(?: ever)? "
                           r"(?:go|dip|get|sink|drop|move) "
                           r"(?:under|below|beneath|underneath) (?:the surface of )?(the tray|the surface)"
                           r"(?= (?:at|on|over|near) the )")
"""'the sponge must not go below the tray at the centre': it should never be under it there (before: a new
visit of the centre was added, silently)."""


def _not_so_much_verb(m: re.Match[str]) -> str:
    what = m.group("at2") or m.group("at") or m.group("what")
    if what is None:  # "do not tilt so much": no step said, left to the other readers
        return m.group(0)
    what = re.sub(r"^the (?:tilt|turn|rotation) of ", "", what)
    verb = "tilt" if m.group("verb") in ("tilt", "tip") else "turn"
    return f"{verb} {what} less"

_BASE_FORM = {"touching": "touch", "turning": "turn", "tilting": "tilt", "rotating": "rotate", "moving": "move",
              "pressing": "press", "stopping": "stop", "pausing": "pause", "pouring": "pour", "wiping": "wipe"}
_DOUBLE_NEGATIVE = re.compile(
    r"\b(?:i|we) do not (?:want|like) (?P<s>(?:the )?step \d+|the sponge|the jug|it) (?:to )?not (?:to )?(?:be )?"
    rf"(?P<v>{'|'.join(_BASE_FORM)}|{'|'.join(_BASE_FORM.values())})\b")
"""'I don't want step 3 not touching the tray': two negations, the wish itself ("step 3 should touch")."""
_NO_HOVER_THEN_TOUCH = re.compile(
    r"^(?:(?:there is )?no need to|(?:please )?(?:do not|never)"
    r"|(?:the sponge|it) (?:should|must|does) not(?: need to)?) "
    r"(?:hover|float|stay|hang|be|wait)(?: up)? (?:over|above) (?P<where>the (?:[a-z-]+ ){0,3}?(?:corner|edge|center|"
    r"centre|middle|midpoint|mid point)) , (?:(?:just|but|instead|rather) )*(?:the sponge|it) (?:should|must|has to|"
    r"needs to|can|may) (?:just )?(?:touch|be on|rest on|sit on|be touching)"
    r"(?: (?:it|the tray|the surface)(?: there)?)?"
    r"(?: there)?(?= *(?:please *)?(?:[.]|$))")
"""'there's no need to hover over the left edge, the sponge should touch it there': the step at that point
touches (before: asked, the negated place read as the place it already goes to)."""


def _denied_then_said(m: re.Match[str]) -> str:
    """'not under the tray but on it' -> 'on the tray instead of under the tray'."""
    obj = m.group("obj") or m.group("obj2")
    if m.group("obj") and m.group("obj2") and m.group("obj") != m.group("obj2"):
        return m.group(0)  # two objects: not one relation replaced by another
    return f"{m.group('pos')}{f' the {obj}' if obj else ' it' if m.group('it') else ''} instead of {m.group('neg')}"


_KEPT_SUBJECT_FIRST = re.compile(
    r"\b(?<!leave )(?<!keep )(?P<s>(?:the )?steps? \d+(?: (?:,|and|, and) (?:step )?\d+)*) (?:, )?(?:please )?"
    r"(?:let|leave|keep) (?:it |them )?(?:please )?(?:like it is|as it is|as is|like they are|as they are|like that|"
    r"alone|like before|as before|unchanged|the same|how it is)\b")
"""'step 4 please let like it is', 'step 2 leave it as it is': the step first, then the keep-clause
(the order of a speaker of another language, or a topic said first): 'leave step 4 alone'."""


_IT_IS = r"(?:it is|its|it s|that is|the problem is|the issue is)"
_NOT_THAT_BUT = re.compile(
    rf"(?:^|(?<=[,;.] ))(?:(?:honestly|well|so|and|but|i mean|look) (?:, )?)*{_IT_IS} not (?:that|like|because|as if) "
    r"(?P<x>[^,;.]+?) (?:[,;.] |- )(?:(?:but|and|no) (?:, )?)?"
    rf"(?:{_IT_IS} (?:(?:just|only|simply|more|rather|really) )*(?:that |because )?|(?:(?:just|only|rather) )+"
    r"(?:that |because )?)(?P<y>\S)")
"""'it's not that the sponge isn't touching, it's just that it presses too hard': the first part is
said only to be set aside (its negations say nothing to do); the wish is the second part."""
_STEP_OR_THING = r"(?:the )?step \d+|the (?:[a-z]+ ){0,3}?(?:corner|edge|rim|center|centre|middle|midpoint|tilt|return)"
_NEGATED_CLEFT = re.compile(
    rf"\b{_IT_IS} not (?P<x>{_STEP_OR_THING}) (?:[,;] |- )?(?:but )?{_IT_IS} (?P<y>{_STEP_OR_THING}) "
    r"(?:that|which|who) (?=should|must|needs?|has to|ought to|is to|wants? to|could|can)")
"""'it's not step 2, it's step 3 that should be slower', 'its not the center its the left edge that
should touch': the cleft names what the change is for; the other is only denied."""


_NOT_BE_THEN_BE = re.compile(
    rf"\b(?P<modal>should|must|shall|may|can|needs? to|has to) not be (?P<neg>{_VERTICAL_WORD})"
    r"(?: (?P<nobj>it|the \w+))? "
    r"(?:, |; |- )(?:(?:but|and) )?(?:(?:rather|just|instead|simply|more) )*(?:be )?"
    r"(?P<prep>on|onto|touching|against|above|over|in contact with)(?: (?P<pobj>it|the \w+|(?!instead\b)\w+))?"
    r"(?: instead)?(?= *(?:[,;.]|$))")
"""'step 3 should not be below, on the surface instead': the relation said after the denied one is
the wish, as 'on the surface instead of below' says it (before: the denial alone was read, and
'not below' lifted the step above the tray, silently)."""


def _not_be_then_be(m: re.Match[str]) -> str:
    """'should not be below the tray, but on it' -> 'should be on the tray instead of below'."""
    obj, nobj = m.group("pobj"), m.group("nobj")
    if obj == "it" and nobj and nobj != "it":
        obj = nobj  # "on it": the thing the denied relation named
    elif obj and obj != "it" and not obj.startswith("the "):
        obj = f"the {obj}"  # "on surface": the article a speaker of another language may leave out
    elif obj is None and m.group("prep") in ("on", "onto", "against"):
        obj = nobj or "it"
    return f"{m.group('modal')} be {m.group('prep')}{f' {obj}' if obj else ''} instead of {m.group('neg')}"


def rewrite(t: str) -> str:
    """The rewrites of the module docstring, on a normalised request (numbers as digits)."""
    t = _EMPHASIS_BEFORE_DENIAL.sub("", t)
    t = _NEVER_LET_PAST.sub(lambda m: f"{m.group(1)} {'tilt' if m.group(2) == 'tip' else m.group(2)} ", t)
    t = _NOT_NEEDED_SO_MUCH.sub("not ", t)
    t = _NOT_BE_THEN_BE.sub(_not_be_then_be, t)
    t = _NOT_THAT_BUT.sub(r"\g<y>", t)
    t = _NEGATED_CLEFT.sub(r"\g<y> ", t)
    t = _KEPT_SUBJECT_FIRST.sub(r"leave \g<s> alone", t)
    t = _NEGATED_VALUE.sub(_negated_value, t)
    t = _NEGATED_LEVEL.sub(_negated_level, t)
    t = _NOT_SO_HARD.sub("press more softly", t)
    t = _DOUBLE_NEGATIVE.sub(lambda m: f"{m.group('s')} should {_BASE_FORM.get(m.group('v'), m.group('v'))}", t)
    t = _NO_HOVER_THEN_TOUCH.sub(lambda m: f"the step at {m.group('where')} should touch", t)
    t = _NOT_SO_MUCH_VERB.sub(_not_so_much_verb, t)
    t = _NOT_WANTED_PAST.sub(lambda m: f"never {'tilt' if m.group(1) == 'tip' else m.group(1)} past ", t)
    t = _NOT_FURTHER_THAN.sub(r"\1 \2\3 past ", t)
    t = _PAST_BARE_NUMBER.sub(r"\1 deg", t)
    t = _NOT_UNDER_AT.sub(r"\1 should never be under \2", t)
    t = _NOT_SO_LIGHT.sub("press harder", t)
    t = _NOT_SO_LONG_AT.sub(_not_so_long_at, t)
    t = _DENIED_DIGGING.sub(lambda m: f"the sponge digs into {m.group('what')}", t)
    t = _NO_STOP_AT.sub(r"delete the \g<v> step", t)
    t = _NO_PUSHING.sub(lambda m: f"the step that is below the tray at {m.group('place').replace('centre', 'center')} "
                                  "should touch", t)
    t = _NEGATED_STEP_DASH.sub(r"not \1 , ", t)
    t = _REJECTED_STEP_FIRST.sub("", t)
    t = _LESS_OF.sub(lambda m: f"{'tilt' if m.group(1).startswith(('tilt', 'tip')) else 'turn'} {m.group(2)} less", t)
    t = _NOT_BUT_PLACE.sub(r"\2 instead of \1", t)
    t = _REPLACED_MANNER.sub(lambda m: f"{m.group(1)} {'below' if m.group(2) == 'into' else m.group(2)}", t)
    t = _SAID_THEN_DENIED.sub(r"\g<pos> instead of \g<neg>", t)
    t = _DENIED_THEN_SAID.sub(_denied_then_said, t)
    t = _CLEFT.sub(r"\1 ", t)
    t = _FOCUS_CLEFT.sub(r"\g<y> ", t)
    # "not faster , slower": said as "not faster , but slower", the revision of a change (changes._REVISED)
    t = _NOT_THIS_BUT_THAT.sub(lambda m: f"{m.group(1) or ''}not {m.group(2)} , but " if m.group(2) != m.group(3)
                               else m.group(0), t)
    t = _DISMISSED.sub("", t)
    t = _NEGATED_ROTATION.sub(r"no rotation on \2", t)
    t = _STEP_NOT_ROTATE.sub(r"no rotation on \1", t)
    for pattern, repl in _UNWANTED_STEP:
        t = pattern.sub(repl, t)
    t = _REASON_AFTER_DELETE.sub(r"\1", t)
    t = _SECOND_CLAUSE_REASON.sub(r"\1", t)
    t = _DENIED_WISH.sub("do not ", t)
    t = _WOULD_NOT_TOUCH.sub(r"leave \1 alone", t)
    t = _UNTOUCHED_OR.sub(lambda m: "leave steps " + " and ".join(re.findall(r"\d+", m.group(1))) + " alone"
                          + ("" if t[m.end():].lstrip().startswith((",", ";", ".")) or m.end() == len(t) else " ,"), t)
    t = _LATE_NOT.sub(r"\g<head> except \g<x>", t)
    t = _EXCEPTION_THEN_ITS_CHANGE.sub(r"\g<head> ; \g<x> \g<how>", t)
    t = _NO_MORE_TURNING.sub(lambda m: f"no rotation on {(m.group('s') or m.group('s2')).removeprefix('the ')}", t)
    t = _UNTOUCHED_STEPS.sub(r"leave \1 alone", t)
    t = _KEPT_AND_KEPT.sub(r"\1 ; ", t)
    t = _NEVER_LET.sub(lambda m: f"{m.group(1)} should never be {m.group(2)}", t)
    t = _DENIED_FINISH.sub(lambda m: f"the last step should be {m.group('how')}{m.group('prep')} {m.group('new')} "
                                     f"instead of {m.group('old')}", t)
    t = _ONLY_SETTING.sub(lambda m: f"{m.group('verb')} {m.group('what')}", t)
    t = _WRONG_STEP.sub("not that 1 , ", t)
    t = _TRAILING_CLARIFIER.sub(r"\1", t)
    t = _NOT_THIS_THEN_THAT.sub(lambda m: f"{m.group('subj')} should be {m.group('y')}" if m.group("x") != m.group("y")
                                else m.group(0), t)
    t = _NEGATED_IMPERATIVE.sub("", t)
    t = _negated_then_instead(t)
    t = _NOT_STEP_ASIDE.sub(r"\1 ", t)
    t = _NOT_STEP_BARE.sub(r"\1 ", t)
    t = _NOT_ENOUGH_TURN.sub(lambda m: f"{'tilt' if m.group('verb').startswith(('tilt', 'tip')) else 'turn'} "
                                       f"{m.group('s1') or m.group('s2') or 'it'} more", t)
    t = _NOT_ADJ_ENOUGH.sub(lambda m: f"should be {_NOT_ENOUGH[m.group(1)]}", t)
    t = _NOT_VERB_ENOUGH.sub(lambda m: f"{m.group('subj') or ''}should "
                                       f"{_VERB_BASE.get(m.group('verb'), m.group('verb'))} "
                                       f"{_ADV_MORE[m.group('adv')]}", t)
    t = _NO_RETURN_AT_END.sub(r"do not finish at \1", t)
    t = _NOT_STEP_AFTER.sub(r"\g<clause>", t)
    t = _NEGATED_VERB_VALUE.sub(_negated_verb_value, t)
    t = _NO_TURNING.sub("do not rotate at all", t)
    t = _NEEDLESSLY_LONG.sub("should be quicker", t)
    t = _NOT_NEEDED_VALUE.sub(lambda m: f"should take {m.group('new')} {m.group('unit')}", t)
    if _STAY_ON.search(t):
        t = _STAY_ON.sub(r"keep the sponge on the \1", t)
        t = re.sub(r"\bbetween (step \d+) and (step \d+)\b", r"from \1 to \2", t)
    t = _ANALYTIC_COMPARATIVE.sub(lambda m: ANALYTIC_COMPARATIVES[m.group(1)], t)
    t = _LESS_ADJECTIVE.sub(lambda m: _OPPOSITE_OF[m.group(1)], t)
    return re.sub(r"\s+", " ", t).strip()


class Bound(NamedTuple):
    """A bound on the steps' durations read from a request (:func:`duration_bound`): the request
    said with the steps that break it set to the bound (``text``; None when no step breaks it), what
    was read (``said``), and, when no named step breaks it, what to ask (``question``)."""

    text: str | None
    said: str
    question: str | None = None


_SECONDS = r"(?P<n>\d+(?:\.\d+)?|a|an|one) (?:s|sec|secs|second|seconds)\b"
_AT_MOST = r"(?:more|longer|slower) than|over|above|beyond"
_AT_LEAST = r"(?:less|shorter|faster|quicker) than|under|below"
_DURATION_BOUND = re.compile(
    rf"\b(?:(?P<neg>not|never|no|none)\b(?:(?!\b(?:but|and|then)\b)[^,;.])*?\b(?:(?P<up>{_AT_MOST})|(?P<low>{_AT_LEAST}))"
    rf"|(?P<most>at most|at the most|no more than|no longer than|a maximum of|at max|max)"
    rf"|(?P<least>at least|at the least|no less than|no shorter than|a minimum of|at min|min)) {_SECONDS}")
_BOUND_STEPS = re.compile(r"\bsteps? (\d+)(?: (?:to|-|through) (\d+))?((?: (?:,|and|, and) \d+)*)")
_EVERY_STEP = re.compile(r"\b(?:none of the|no|every|each|all(?: of)? the|all|any(?: of the)?) (?:steps?|poses?|moves?|"
                         r"movements?|points?|positions?|1s?)\b|\b(?:each|every) 1\b|^(?:nothing|none)\b")
_BOUND_OTHER = re.compile(r"[,;]|\b(?:but|then|also|and (?!\d))\b")


def duration_bound(normal: str, durations: list[float]) -> Bound | None:
    """A bound on how long steps take, said with a negated comparative ("never let step 5 take more
    than a second", "not less than 3 seconds for step 2", "none of the steps should take longer than
    1.5 seconds", "no step should be faster than 1 s") or with "at most / at least / no more than":
    only the steps that break it change, to the bound (``durations``: each step's now, [s]).

    The steps are those said by number (the relative readers said "the last one" as a number before)
    or all of them for "none of the steps", "no step", "every step"; a bound with no step ("it should
    never take more than 6 seconds") may be the whole motion's and is left to the other readers, as
    is a bound said beside another wish (a comma, "and", "but"). Where no named step breaks the
    bound nothing would change: asked. Before, the comparison was read as "set every named step to
    the bound" and asked about (or applied to steps that kept the bound already)."""
    t = re.sub(r"^(?:please|ok|okay|so|and|also|now) (?:,\s*)?|\s*(?:,\s*)?(?:please|thanks|thank you)\s*$", "",
               normal.strip())
    m = _DURATION_BOUND.search(t)
    if m is None or _BOUND_OTHER.search(t):
        return None
    n = len(durations)
    steps: list[int] = []
    for s in _BOUND_STEPS.finditer(t):
        a = int(s.group(1))
        b = int(s.group(2)) if s.group(2) else a
        steps.extend(range(a, b + 1))
        steps.extend(int(x) for x in re.findall(r"\d+", s.group(3)))
    if not steps and _EVERY_STEP.search(t):
        steps = list(range(1, n + 1))
    steps = sorted(set(steps))
    if not steps or not all(1 <= k <= n for k in steps):
        return None
    value = 1.0 if m.group("n") in ("a", "an", "one") else float(m.group("n"))
    most = bool(m.group("up") or m.group("most"))
    broken = [k for k in steps if (durations[k - 1] > value + 1e-9 if most else durations[k - 1] < value - 1e-9)]
    how = "at most" if most else "at least"
    said = f"read '{m.group(0)}' as: {how} {value:g} s for " + \
        (f"step {steps[0]}" if len(steps) == 1 else "steps " + ", ".join(map(str, steps)))
    if not broken:
        named = f"step {steps[0]} takes" if len(steps) == 1 else "those steps take"
        return Bound(None, said, f"{named} {how} {value:g} s already, so nothing would change: what should change?")
    which = f"step {broken[0]}" if len(broken) == 1 else "steps " + " and ".join(map(str, broken))
    return Bound(f"{which} should take {value:g} seconds", said)


_KEEP_CLAUSE = re.compile(
    rf"^(?:please |just |but |and )*(?:(?:{_STEP_REF}|steps \d+(?: (?:,|and|, and) \d+)*|it|that 1|this 1) "
    r"(?:can|should|may|will|could|must|is to|has to) (?:just )?(?:stay|remain|be left|be kept)(?: exactly)? "
    r"(?:as it is|as is|as they are|the same|where it is|where they are|unchanged|untouched|alone|like it is|"
    r"like that|like this|how it is)|(?:do not|never) (?:touch|change|modify|alter) (?:the )?steps \d+"
    r"(?: (?:,|and|, and) \d+)+|(?:the )?step \d+ is (?:in|at) (?:the|a) (?:right|correct|good) (?:place|spot|position)"
    r"|(?:the )?step \d+ is (?:exactly )?where it should be"
    # a list of any length kept ("leave step 1 and step 2 alone", "keep steps 1, 2 and 4 as they are")
    r"|(?:please )?(?:leave|keep|let) (?:the )?steps? \d+(?: (?:,|and|, and|&) (?:the )?(?:step )?\d+)+ (?:alone|"
    r"as (?:it is|they are|is)|unchanged|untouched|the same|like (?:it is|they are|that|this)|where they are))$")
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


_SET_ASIDE = re.compile(
    r"^(?P<lead>(?:(?:oh|ok|okay|well|and|so|actually|please) (?:, )?)*)"
    r"(?P<verb>forget(?: about)?|ignore|disregard|do not (?:bother|worry) (?:with|about)|do not care about|"
    r"never mind(?: about)?|nevermind|skip over)"
    r"(?: the)? (?P<what>steps? \d+(?: ?(?:,|and|, and|&) ?(?:step )?\d+)*)(?: for now| for the moment)?"
    r" (?:,|;|and|-) (?P<rest>(?:(?:just|only|but|and|then|instead|now) )*)(?P<wish>\S.*)$")
_SURE_ASIDE = re.compile(r"^(?:forget about|do not|never ?mind)")


class SetAside(NamedTuple):
    """A step dismissed before a wish about other steps ("forget about step 2, make step 3 touch")."""

    text: str
    """The request with the dismissal said as a keep-clause ("leave step 2 alone , make step 3 touch")."""
    sure: bool
    """Whether the dismissing words cannot mean "drop that step" ("forget about", "never mind", "do not
    bother with", or a wish marked "just"/"only"); "ignore step 2 , ..." and "forget step 2 , ..."
    could, and are asked."""
    steps: str
    """The steps set aside, as said ("step 2")."""


def set_aside(t: str) -> SetAside | None:
    """A dismissal of steps followed by a wish about other steps: the steps dismissed stay as they
    are, the wish is the request. Only where the wish names steps of its own and none of the ones
    dismissed ("forget step 2 , make it slower" is left to the other readers)."""
    m = _SET_ASIDE.match(t.strip())
    if m is None:
        return None
    dismissed = set(re.findall(r"\d+", m.group("what")))
    wished = {str(k) for k in named_numbers(m.group("wish"))}
    ends = re.search(r"\bthe (?:last|final|first) (?:step|one|move|pose)\b", m.group("wish"))
    if (not wished and ends is None) or wished & dismissed:
        return None
    steps = sorted(map(int, dismissed))
    kept = " , ".join(f"leave step {k} alone" for k in steps)  # one keep-clause a step: a list splits at "and"
    text = f"{m.group('lead')}{kept} , {m.group('rest')}{m.group('wish')}"
    sure = _SURE_ASIDE.match(m.group("verb")) is not None or bool(re.search(r"\b(?:just|only)\b", m.group("rest")))
    said = f"step {steps[0]}" if len(steps) == 1 else "steps " + " , ".join(map(str, steps[:-1])) + f" and {steps[-1]}"
    return SetAside(" ".join(text.split()), sure, said)


_ONLY_SET_ASIDE = re.compile(
    r"^(?:(?:oh|ok|okay|well|and|so|actually|please) (?:, )?)*(?:forget(?: about)?|ignore|disregard|"
    r"do not (?:bother|worry) (?:with|about)|never mind(?: about)?)(?: the)? "
    r"(?P<what>steps? \d+(?: ?(?:,|and|, and|&) ?(?:step )?\d+)*)(?: for now| for the moment| then| please)?$")


def only_set_aside(t: str) -> str | None:
    """The steps a request only dismisses ("forget about step 2", "ignore step 3"), as said, else None:
    it asks for no change, or for the step to go; either way it is asked, never refused."""
    m = _ONLY_SET_ASIDE.match(t.strip(" ,."))
    return m.group("what") if m is not None else None


_NEVER = r"(?:never|not|do not|does not|should not|must not|should never|must never|no need to)"
_ROTATION_PAST_TIME = re.compile(
    rf"\b{_NEVER} (?:ever )?(?P<verb>tilt|tip|turn|rotate|twist|bend)\w*(?: \w+){{0,3}}? "
    rf"(?:past|beyond|more than|further than|farther than|over) (?P<v>\d+(?:\.\d+)?) ?(?P<unit>{SECOND_WORDS})\b")
"""'never tilt past 3 seconds': a bound on a rotation said in a unit of time."""
_PATH_PAST_STEP = re.compile(
    rf"^(?:(?:please|and|but|just|also) )*(?:(?:it|the arm|the robot|the sponge|the jug|you) )?{_NEVER} (?:ever )?"
    r"(?:go|move|continue|carry on|keep going|get|run)(?: on)? (?:any )?(?:past|beyond|further than|farther than|"
    r"after) (?:the )?step (?P<k>\d+)(?: please)?(?: \.)?$"
    r"|^(?:(?:please|just|and|but) )*(?:(?:it|the arm|the robot|the motion) )?(?:should |must |can )?"
    r"(?:stop|end|finish)(?: the motion| it| everything)? (?:right )?after (?:the )?step (?P<k2>\d+)"
    r"(?: please)?(?: \.)?$")
"""'do not go past step 3': a bound on the path, not step 3 denied."""


def unit_mismatch(normal: str) -> Question | None:
    """The question where a bound on a rotation is said in seconds ("never tilt past 3 seconds"):
    a turn or a tilt is measured in degrees, a time is a step's duration; which was meant is not for
    the reader to guess (before: the tilts set upright and every step to 3 s, silently)."""
    m = _ROTATION_PAST_TIME.search(normal)
    if m is None:
        return None
    verb, v = m.group("verb"), m.group("v")
    noun = {"tilt": "tilt", "tip": "tilt"}.get(verb, "turn")
    return Question(f"'{m.group(0)}': a {noun} is measured in degrees, not seconds. Did you mean no {noun} past "
                    f"{v} degrees, or no step longer than {v} s?", (), (m.group(0),),
                    (f"never {noun} past {v} deg", f"no step should take more than {v} s"))


def path_bound(normal: str, n: int) -> Question | None:
    """The question where the path is bounded at a step ("do not go past step 3"): the steps after
    it are removed (offered as the alternative); the step itself stays (before: it was deleted,
    silently). None where not such a request."""
    m = _PATH_PAST_STEP.match(normal.strip())
    if m is None:
        return None
    k = int(m.group("k") or m.group("k2"))
    if not 1 <= k <= n:
        return None
    said = normal.strip()
    if k == n:
        return Question(f"'{said}': step {k} is already the last step; nothing comes after it.", (), (said,), ())
    rest = f"step {n}" if k + 1 == n else f"steps {k + 1} to {n}"
    return Question(f"'{said}': should the motion end at step {k} ({rest} removed)?", (), (said,),
                    (f"delete {rest}",))


_DENIED_STEP_PRONOUN = re.compile(
    r"^(?:(?:no|oh|well|so|and|but|please) (?:, )?)*not (?:on |for |at )?(?:the )?"
    r"(?P<k>steps? \d+(?: (?:and|or|,) \d+)*)"
    r" (?:, |- |; )?(?:(?:but|just|instead|rather) )*(?P<wish>[^,;.]*\b(?:it|that 1|this 1|them)\b[^,;.]*?)"
    r"(?: please)?(?: \.)?$")


_ONLY_NOT_THAT = re.compile(rf"^(?:(?:honestly|well|so|and|but|i mean|look|ok|okay) (?:, )?)*{_IT_IS} not "
                            r"(?:that|like|as if) (?P<x>[^,;.]+?)(?: please)?(?: \.)?$")
"""'it is not that step 2 is too slow' said alone: what is not the problem, and no wish."""


_NOT_MEANT_ALL = re.compile(
    r"^(?:(?:oh|no|sorry|wait|hmm|ah|actually) (?:, )?)*(?:i|we) did not mean (?:all of them|all the steps|all steps|"
    r"every step|everything|the whole thing|all|them all)(?: of them)? (?:, )?(?:(?:just|only|i meant|i mean|but) )+"
    r"(?P<wish>\S.*)$")
"""'oh no, I didn't mean all of them, just step 2 should go slower': a change taken back from all but
the steps named; which change (the last one, or the one said now) only the speaker knows."""


def denied_step_pronoun(normal: str) -> Question | None:
    """The question where a step is denied and the wish after it names no step but a pronoun ("not
    step 1, make it touch", "no, not step 3 - it should be slower"): the pronoun cannot be the step just
    denied, and nothing else in the request says which step is meant (before: the denied step itself
    was read as "it" and left unchanged, applied). None where not such a request."""
    scope = _NOT_MEANT_ALL.match(normal.strip())
    if scope is not None:  # before: the wish was applied to every step, silently
        return Question(f"'{normal.strip()}': should only '{scope.group('wish')}' be done (the other steps as "
                        "they are now), or should an earlier change to all the steps be taken back first?", (),
                        (normal.strip(),), ())
    only = _ONLY_NOT_THAT.match(normal.strip())
    if only is not None:  # before: the complaint set aside was read as one ("step 2 is too slow": faster)
        return Question(f"'{normal.strip()}' says what is not the problem ('{only.group('x')}'), but not what "
                        "should change: what should?", (), (normal.strip(),), ())
    m = _DENIED_STEP_PRONOUN.match(normal.strip())
    if m is None or re.search(r"\bsteps? \d+|\bthe (?:first|last|final|next|previous)\b", m.group("wish")):
        return None
    said = normal.strip()
    return Question(f"'{said}': not {m.group('k')}, so which step should '{m.group('wish')}' change?", (),
                    (said,), ())
