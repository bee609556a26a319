"""Descriptions of a motion's phases and positions, resolved to the steps they name.

People complain about a part of the motion by what it does, not by its number: "it takes forever
to get to the glass", "the last move back to the start should take four seconds", "the tilting
part is too fast", "the middle two steps should be faster". A duration or speed said about such a
phase applies to its steps only, so the description is replaced by those steps before the clause
grammar reads the request (like the definite descriptions of ``references.py``):

- the *approach* ("getting to the glass", "going over to the glass", "the way to the glass",
  "reaching the glass"): the steps before the first pouring pose of a pouring plan, when the plan
  starts untilted above its reference object; the object named must be the plan's reference;
- the *way back* ("the last move back to the start", "the trip back", "the swing back"): the steps
  after the last pouring pose, when the plan ends untilted (the tilt back);
- the *tilting* ("the tilting part", "the tipping"): the pouring poses ("the pouring part" is left to
  the pouring module: repeated, it is the whole pour with its tilt back); so are "both pouring tilts",
  "the two tilts", "all the pouring poses", when the count said (if any) is theirs;
- the *touching part* ("the touching part", "the part in contact", "the contact steps"): the steps
  that touch, when they are one run of the plan;
- the *middle* ("the middle step", "the middle two steps", "the 2 middle steps"): the centred run
  of that many steps, when it is unique (4 steps have middle two, no middle one; that asks).

- a *new last step* ("add a fifth step" to a plan of four): a step added at the end.

A phase the plan does not have is left as said (the coverage of the clause then asks about it).
"""

from __future__ import annotations

import re
from collections.abc import Callable

from replan.bt import SemanticLabel

from . import pouring
from .references import Resolved, steps_text
from .stepnames import STEP_LIST, step_mentions

_TO_VERB = (r"(?:get|gets|getting|go|goes|going|reach|reaches|reaching|come|comes|coming|travel\w*|head|heads|"
            r"heading|make it|makes it|making it)")
_MOTION_NOUN = r"(?:way|trip|move|movement|motion|path|journey|ride|travel|swing|transfer)"
_BACK_NOUN = r"(?:move|movement|motion|trip|way|swing|ride|journey|return|tilt|travel)"
_START = r"(?: to (?:the )?(?:start|beginning|starting (?:point|position|pose)|start (?:position|pose)|rest|upright))?"
_MIDDLE_COUNT = {"2": 2, "two": 2, "3": 3, "three": 3, "1": 1, "one": 1}
_MIDDLE = re.compile(r"\bthe (?:(?P<n1>2|two|3|three|1|one) )?middle (?:(?P<n2>2|two|3|three|1|one) )?"
                     r"(?P<noun>steps|step|poses|pose|ones|one|moves|move|points|point)\b")


def _approach(labels: list[SemanticLabel]) -> list[int]:
    """The steps before the first pouring pose, when the plan starts untilted above."""
    ph = pouring.phases(labels)
    if not ph or ph[0][0] < 2 or labels[0].vertical != "above" or abs(labels[0].angle_deg) >= pouring.MIN_POUR_DEG:
        return []
    return list(range(1, ph[0][0]))


def _way_back(labels: list[SemanticLabel]) -> list[int]:
    """The steps after the last pouring pose, when the last step is untilted."""
    ph = pouring.phases(labels)
    if not ph or ph[-1][-1] >= len(labels) or abs(labels[-1].angle_deg) >= pouring.MIN_POUR_DEG:
        return []
    return list(range(ph[-1][-1] + 1, len(labels) + 1))


def _middle(n: int, count: int) -> list[int]:
    if count >= n or (n - count) % 2:
        return []
    first = (n - count) // 2 + 1
    return list(range(first, first + count))


_PLACE = (r"(?:the |that |this )?(?:[a-z]+ ){0,2}?(?:rim|edge|side|center|centre|middle|spout|lip)\b"
          r"(?: of (?:the |your |my )?[a-z]+)?")
_WISHED = (r"(?:^|(?<=should )|(?<=must )|(?<=to )|(?<=please )|(?<=and )|(?<=, )|(?<=instead )|(?<=rather )|"
           r"(?<=just )|(?<=then )|(?<=could )|(?<=can )|(?<=better )|(?<=; ))")
"""Before a verb of starting or finishing: a wish or an order, not a description of the plan ("why
does it start over the left edge" names where it starts now)."""
_END_AT = re.compile(_WISHED + rf"\b(?:finish|finishes|finishing|end|ends|ending|stop|stops|"
                     rf"come to rest|end up|ends up)"
                     rf"(?: up)?(?: it| the motion| the pour)? (?:on|over|at|above|by) (?P<to>{_PLACE})"
                     rf"(?: at the end| instead)?")
_DESCRIBED = re.compile(r"(?:\bwhy )?(?:\b(?:does|do|did) it|^it|(?<=, )it) (?:start|begin|end|finish|stop)s? "
                        r"(?:on|over|at|from|above) " + _PLACE + r"(?: now| currently)?(?: ,| ;| and| but)* ")
"""A description of where the motion starts or ends now, said beside the wished place."""
_START_AT = re.compile(_WISHED + r"\b(?:start|starts|starting|begin|begins|beginning)(?: it| the motion| the pour"
                       r"| off| out)?(?= (?:on|over|at|above|from) " + _PLACE + ")")
"""'start over the center': where the motion starts is the place of its first step (not a new step)."""
_NOT_BACK = re.compile(rf"\b(?:do not|never|no need to|you do not have to|there is no need to) (?:bring|go|come|"
                       rf"move|return|take|swing|head)\w*(?: it| the \w+)?(?: back)? (?:to|over|onto|towards?) "
                       rf"(?P<from>{_PLACE})(?: at the end| in the end| afterwards| after)?(?: ,| but| and| ;)* "
                       rf"(?:(?:instead|rather) )?(?=(?:finish|end|stop|come to rest|bring it back|go back|return)\b)")


def _place(said: str) -> str:
    """A place said for the start or the end: "the middle (of the glass)" is its center."""
    return re.sub(r"^(?:the )?(?:very )?(?:middle|centre)(?: of (?:the |your |my )?[a-z]+)?$", "the center", said)


def _end_point(out: str, labels: list[SemanticLabel], found: list[Resolved]) -> str:
    """'finish on the right rim', 'do not bring it back to the left rim at the end, end over the
    center': where the motion ends is the place of its last step (the tilt back, already there),
    not a step added after it; a rejected end place said before the wished one is dropped."""
    last = len(labels)
    out = _NOT_BACK.sub("", out)

    def sub(m: re.Match[str]) -> str:
        found.append(Resolved(m.group(0).strip(), (last,)))
        return f"move step {last} over {_place(m.group('to'))}"

    return _END_AT.sub(sub, out)


def resolve(normal: str, labels: list[SemanticLabel], reference: str) -> tuple[str, tuple[Resolved, ...]]:
    """``normal`` (a normalised request) with the phase descriptions that the plan ``labels`` (a
    trajectory over ``reference``) has replaced by their steps."""
    found: list[Resolved] = []
    out = normal

    def named(steps: list[int], lead: str = "") -> Callable[[re.Match[str]], str]:
        def sub(m: re.Match[str]) -> str:
            found.append(Resolved(m.group(0).strip(), tuple(steps)))
            return f"{lead}{steps_text(steps)}"
        return sub

    if pouring.is_pouring(labels):
        obj = rf"(?:the |your |that |this )?{re.escape(reference)}\b"
        approach = _approach(labels)
        if approach:
            out = re.sub(rf"\b(?:the )?{_MOTION_NOUN} (?:over |up )?(?:to|towards?) {obj}", named(approach), out)
            out = re.sub(rf"\b(?:to |when |while |on the way to )?{_TO_VERB}(?: it| the \w+)?(?: over| up| there)?"
                         rf" (?:to|towards?) {obj}|\b(?:to |when |while )?(?:reach|reaches|reaching) {obj}",
                         named(approach, " at "), out)
            out = re.sub(r"\bthe (?:way|trip|move|movement|path|journey|ride) (?:in|there)\b", named(approach), out)
        back = _way_back(labels)
        if back:
            out = re.sub(rf"\bthe (?:last |final )?{_BACK_NOUN} back{_START}\b", named(back), out)
            # "the pose just before the jug comes back upright": the last pose before the way back
            out = re.sub(r"\bthe (?:pose|step|1|position|move|point|tilt) "
                         r"(?:just |right |immediately |directly )?before "
                         r"(?:the \w+|it|you) "
                         r"(?:comes?|go(?:es)?|tilts?|swings?|is brought|gets?|turns?|bring it|tilt it)"
                         r" back(?: (?:upright|up|to upright|level|straight|to the start))?\b",
                         named([back[0] - 1]), out)
        if back:
            out = _end_point(out, labels, found)
        if approach:
            out = _START_AT.sub(named([1], "move "), out)
        if re.search(rf"\bmove step (?:1|{len(labels)}) ", out):  # the place wished: a description of the
            out = _DESCRIBED.sub("", out)  # current one ("why does it start over the left edge") is no edit
            out = re.sub(r"\bmove (step 1) (?:over |on |at |from |above )?(?P<to>" + _PLACE + ")",
                         lambda m: f"move {m.group(1)} over {_place(m.group('to'))}", out)
        tilted = [abs(l.angle_deg) if l.axis == "tilting" else 0 for l in labels]
        deepest = [i for i, a in enumerate(tilted, start=1) if a == max(tilted)]
        if len(deepest) == 1 and max(tilted) >= pouring.MIN_POUR_DEG and re.search(pouring.FLOW_TOO_FAST, out):
            # "it is pouring way too fast, the water gushes out": the stream, which runs during the move into
            # the deepest tilt; said as that step's speed
            out = pouring.FLOW_TOO_FAST.sub(lambda m: named(deepest)(m) + " is too fast", out, count=1)
            out = pouring.FLOW_TOO_FAST.sub("", out)
        if len(deepest) == 1:  # "the deepest pose": the one pose tilted most (a tie is left as said)
            out = re.sub(r"\bthe (?:deepest|steepest|most tilted|most inclined|lowest tilted) (?:pose|step|position|"
                         r"point|1|move)\b", named(deepest), out)
        tilts = [i for p in pouring.phases(labels) for i in p]
        out = re.sub(r"\bthe (?:tilting|tipping) (?:part|phase|bit|motion|movement|section)\b|"
                     r"\bthe (?:tilting|tipping)\b(?! (?:steps?|poses?|back|of|\d))"
                     r"(?! (?:in|on|at|for|during|of) (?:the )?(?:steps?|poses?|moves?) \d)",  # "the tilting in step 3"
                     named(tilts), out)
        # "both pouring tilts", "the two tilts", "all the pouring tilts": every pouring pose, when the count
        # said is theirs ("both" of three pouring poses is left as said)
        def all_tilts(m: re.Match[str]) -> str:
            n = _MIDDLE_COUNT.get(m.group("n") or "", 2 if m.group("q") == "both" else len(tilts))
            return named(tilts)(m) if n == len(tilts) and tilts else m.group(0)

        out = re.sub(r"\b(?:(?P<q>both|all)(?: of)? (?:the )?|the (?:(?P<n>2|two|3|three) )?)(?:pouring |poured )?"
                     r"(?:tilts|tilt steps|tilted poses|pouring poses|pouring steps)\b", all_tilts, out)

    # "the touching part", "the part in contact", "the contact steps": the steps that touch, when they are one
    # run of the plan (touching steps apart from each other, or none, are left as said)
    touching = [i for i, l in enumerate(labels, start=1) if l.vertical == "touching"]
    if touching and touching == list(range(touching[0], touching[-1] + 1)):
        out = re.sub(r"\bthe (?:touching|contact|in contact|on the surface|surface contact) (?:part|phase|bit|"
                     r"section|stretch|portion|stage|steps|poses|moves)\b|"
                     r"\bthe (?:part|bit|section|stretch|portion|stage|steps|poses) (?:in contact|"
                     r"that (?:touch|touches)|where it (?:touches|is touching|is in contact)|touching the \w+|"
                     r"on the \w+ surface)\b", named(touching), out)

    def by_angle(m: re.Match[str]) -> str:
        said = float(m.group("a1") or m.group("a2") or m.group("a3"))
        exact = [i for i, l in enumerate(labels, start=1) if l.axis is not None and l.angle_deg == said]
        either = [i for i, l in enumerate(labels, start=1) if l.axis is not None and abs(l.angle_deg) == abs(said)]
        steps = exact if len(exact) == 1 else either if len(either) == 1 and said > 0 else []
        if not steps or said == 0:
            return m.group(0)
        found.append(Resolved(m.group(0), tuple(steps)))
        return steps_text(steps)

    # "the -45 step", "the pose at -45 deg", "the step where it only goes to 45": the one step at that angle
    out = re.sub(r"\bthe (?P<a1>-?\d+(?:\.\d+)?)(?![\d.])(?: deg)? (?:step|pose|tilt|1)\b"
                 r"|\bthe (?:step|pose|tilt|1) (?:at|with|of) (?P<a2>-?\d+(?:\.\d+)?)(?![\d.])"
                 r"(?!(?: deg)? (?:to|instead)\b)(?: deg)?"
                 r"|\bthe (?:step|pose|1) where it (?:only )?(?:goes|tilts|gets|is|turns) (?:only )?(?:to )?"
                 r"(?P<a3>-?\d+(?:\.\d+)?)(?![\d.])(?: deg)?", by_angle, out)

    def middle(m: re.Match[str]) -> str:
        said = m.group("n1") or m.group("n2")
        plural = m.group("noun").endswith("s")
        count = _MIDDLE_COUNT[said] if said else (1 if not plural else 0)
        steps = _middle(len(labels), count) if count else []
        if not steps:
            return m.group(0)
        found.append(Resolved(m.group(0), tuple(steps)))
        return steps_text(steps)

    out = _MIDDLE.sub(middle, out)

    def new_last(m: re.Match[str]) -> str:
        if int(m.group(2)) != len(labels) + 1:
            return m.group(0)
        return f"{m.group(1)} a step" + ("" if re.search(r"\bat the end\b", out) else " at the end")

    out = re.sub(r"\b((?:add|insert|append)\w*) an? (?:new |extra )?(?:step|pose|point) (\d+)\b", new_last, out)
    # "TP2: ...; new TP4: left rim, above, ...": a new step said by the number it will have, as the
    # plan's next one, is a step added at the end (another number is left to the reader, which asks)
    out = re.sub(rf"(^|[;.] )(?:a |an )?(?:new|extra|additional) (?:step|pose|point) {len(labels) + 1} ?:",
                 r"\1add a step at the end :", out)
    # "the step after the approach": the phase's single step, then its neighbour
    def beside(m: re.Match[str]) -> str:
        said = step_mentions(m.group(2))[0]
        if len(said.steps) != 1:  # "the step after steps 3 and 4": not one step's neighbour
            return m.group(0)
        k = said.steps[0] + (1 if m.group(1) == "after" else -1)
        return f"step {k}" if 1 <= k <= len(labels) else m.group(0)

    if found:
        out = re.sub(r"\bthe (?:step|pose|1|move|movement) (?:right |just |immediately |directly )?(after|before) "
                     rf"({STEP_LIST})", beside, out)
    # "add a new last step above the center": a step added after the last one, not one put in its place
    out = re.sub(r"\b((?:add|insert|append)\w*) an? (?:new |extra |additional )?(?:final|last) (?:step|pose|point|1)\b"
                 r"(?!.*\bat the end\b)", r"\1 a step at the end", out)
    return re.sub(r"\s+", " ", out).strip(), tuple(found)


__all__ = ["resolve"]
