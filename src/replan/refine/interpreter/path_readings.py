"""Readings of a clause that come from how its words combine, for path edits, the scope of
negation and quantifiers, and complaints (run first by ``readings.adjust``).

Each rule is stated for a construction of English, never for a sentence (docs/interpreter.md,
"Cleaning, path edits, structure and references"):

- reordering and copies: "move step 2 to the end", "step 3 should come last", "move step 4 one
  step earlier"; "after the last one go to X", "add a sixth step over X"; the approach verb;
- negation: a negated action verb is never applied; negated universals ("not a single step
  should be in the air", "nothing may be under the tray"); imperative negated verticals; a
  rotation said too large with the value that would do ("45 is enough"); no rotation anywhere;
- scope: "until step 4", "except step 1" after all steps, a contact wish after a step, the
  point of a named step, a described state, a wrong order, a retreat, one of two steps, a whole
  step copied from another;
- complaints about regions of a wiped surface ("the bottom edge is still dirty", "it only
  cleans the upper half", "do the bottom edge too").
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Literal

from replan.bt.payload import Vertical

from . import cleaning, words
from .explicit import ADD_VERB
from .grammar import Angle, Clause, IPRef, Position, StepRef
from .state import PlanState, UnresolvedError


def adjust(c: Clause, s: PlanState) -> Clause:
    """``c`` with the rules of this module applied, in order (for the plan being edited in ``s``)."""
    c = _negated_actions(c)
    c = _not_that_step(c)
    c = _reorder(c, s)
    c = _approach_point(c, s)
    c = _after_the_last(c, s)
    c = _ordinal_new_step(c, s)
    c = _negated_universal(c, s)
    c = _until(c)
    c = _whole_copy(c, s)
    c = _described_state(c)
    c = _except_after_all(c, s)
    c = _wrong_order(c, s)
    c = _retreat(c, s)
    c = _one_of_them(c, s)
    c = _enough(c, s)
    c = _point_of_step(c)
    c = _points_as_steps(c, s)
    c = _negated_vertical(c, s)
    c = _contact_after(c)
    c = _region_complaint(c, s)
    c = _no_rotation_anywhere(c)
    return c


_NOT_STEP = re.compile(r"^(?:no |but |and )?not (?:the )?step (\d+)\s*(?:,|and|but|rather|instead)\b")


def _not_that_step(c: Clause) -> Clause:
    """'not step 3, step 4 should touch': the step said under 'not' is the one rejected, the wish
    is for the other step only."""
    m = _NOT_STEP.search(c.text)
    if m is None:
        return c
    k = int(m.group(1))
    steps = tuple(r for r in c.steps if not (r.kind == "index" and r.start == k))
    if not steps:
        return c
    return replace(c, steps=steps)


_MOVE_VERB = r"(?:move|put|shift|bring|place|send|push|take|make|do|run|execute|perform|copy|duplicate|clone)"
_ALONE = r"(?=\s*(?:$|,|\b(?:and|then|please|instead|now|one|1|step|in (?:the|line|order))\b))"
"""A bare 'last' / 'first' ends the phrase ('make step 4 last half a second longer' is a duration)."""
_END_WORD = rf"(?:the (?:very )?(?:end|back|bottom of the list|last (?:step|1|pose|place|position))|last{_ALONE}" \
            r"|at the end)"
_BEGIN_WORD = rf"(?:the (?:very )?(?:start|beginning|front|first (?:step|1|pose|place|position))|first{_ALONE}" \
              r"|at the start|at the beginning)"
_MOVE_TO = re.compile(rf"\b{_MOVE_VERB} (?:the )?step (\d+) (?:to |at |towards |into |as )?(?:the )?"
                      rf"(?:very )?(?:({_END_WORD})|({_BEGIN_WORD}))\b")
_COME = re.compile(rf"\bstep (\d+) (?:should|must|has to|needs to|will|can|could|to|is to)? ?(?:\w+ )?"
                   rf"(?:come|go|be|happen|run|move|become|get done|be done)(?: done| executed| performed)? "
                   rf"(?:the )?(?:very )?(?:({_END_WORD})|({_BEGIN_WORD}))\b")


_SHIFT = re.compile(rf"\b(?:{_MOVE_VERB} (?:the )?step (\d+)|step (\d+) (?:should|must|has to|needs to|can) "
                    r"(?:come|go|be|move)) (?:(\d+) )?(?:steps? |places? |positions? |spots? )?"
                    r"(earlier|sooner|later)\b")


def _defill(text: str) -> str:
    """The clause without speech fillers ("move the um second step", "should like go first")."""
    return re.sub(r"\s+", " ", re.sub(r"\b(?:um|uh|er|erm|hmm|like|kind of|sort of|you know)\b", " ", text)).strip()


def _reorder(c: Clause, s: PlanState) -> Clause:
    """'move step 2 to the end', 'step 3 should come last', 'make step 5 the first one': one
    existing step moved to the end or the start of the trajectory (a reordering, no new step);
    "to the end" here is the goal of the move, not the end of a range "step 2 to the end"."""
    said = _defill(c.text)
    shift = _SHIFT.search(said)
    if shift is not None and not c.targets:  # "move step 4 one step earlier"
        step, k = int(shift.group(1) or shift.group(2)), int(shift.group(3) or 1)
        to = step - k if shift.group(4) in ("earlier", "sooner") else step + k
        if not 1 <= to <= s.n:
            raise UnresolvedError(f"step {step} cannot move {k} {'earlier' if to < step else 'later'}: the plan has "
                                  f"steps 1..{s.n}")
        where = Position("before", to) if to < step else Position("after", to)  # to the place of step ``to``
        return replace(c, text=said, steps=(StepRef("index", step),), position=where,
                       actions=(c.actions - {"insert", "replace"}) | {"move"})
    m = _MOVE_TO.search(said) or _COME.search(said)
    if m is None or c.targets:
        return c
    step = int(m.group(1))
    kind: Literal["end", "begin"] = "end" if m.group(2) else "begin"
    return replace(c, text=said, steps=(StepRef("index", step),), position=Position(kind, 0),
                   actions=(c.actions - {"insert", "replace"}) | {"move"})


_NEG = r"(?:do not|does not|did not|never|no need to|not|without|you do not have to|there is no need to)"
_NEGATED_ACTION = {
    "delete": re.compile(rf"\b{_NEG} (?:\w+ )?{words.ACTIONS['delete'][2:]}"),
    "insert": re.compile(rf"\b{_NEG} (?:\w+ )?(?:add|adding|insert|inserting|include|append)\b"),
    "swap": re.compile(rf"\b{_NEG} (?:\w+ )?{words.ACTIONS['swap'][2:]}"),
    "repeat": re.compile(rf"\b{_NEG} (?:\w+ )?(?:repeat|redo)\w*\b"),
    "reverse": re.compile(rf"\b{_NEG} (?:\w+ )?(?:reverse|invert)\w*\b"),
    "move": re.compile(rf"\b{_NEG} (?:\w+ )?(?:move|reorder|shift|relocate)\w*(?! (?:to|over|onto|into|towards|"
                       rf"down|up|above|below)\b)"),
}


def _negated_actions(c: Clause) -> Clause:
    """A negated action verb ('do not remove anything', 'no need to add a step') is never applied:
    its action is dropped from the clause; a step it names as its object ('do not delete step 3')
    is kept out of the clause's steps (the other verbs of the clause still apply to theirs)."""
    negated = {name for name, pattern in _NEGATED_ACTION.items() if pattern.search(c.text)}
    if not negated:
        return c
    dropped = negated & c.actions  # (the grammar may have dropped a negated edit verb already)
    kept: set[int] = set()
    every = False
    for name in negated:
        for m in _NEGATED_ACTION[name].finditer(c.text):
            obj = re.match(r" (?:the )?step (\d+)\b", c.text[m.end():])
            every = every or re.match(r" (?:any|all|every|each)(?: of the| single| 1 of the)? (?:steps?|poses?|points?|"
                                      r"1s?|moves?)\b", c.text[m.end():]) is not None
            if obj is not None:
                kept.add(int(obj.group(1)))
            else:
                mentioned = re.match(r"(?: \w+){0,3} step (\d+)\b", c.text[m.end():])
                if mentioned is not None and not re.search(r",|\bbut\b|\bjust\b|\bonly\b", mentioned.group(0)):
                    kept.add(int(mentioned.group(1)))
    still = {name for name in dropped if any(
        re.search(words.ACTIONS[name], part) and not _NEGATED_ACTION[name].search(part)
        for part in re.split(r",|\bbut\b|\bjust\b|\binstead\b", c.text))}  # "do not delete 3, delete 4"
    steps = tuple(r for r in c.steps if not (r.kind == "index" and r.start in kept) and not (every and r.kind == "all"))
    return replace(c, actions=c.actions - (dropped - still), steps=steps)


_APPROACH = re.compile(r"^(?:please |so |and |then |also |now )*(?:approach|come in|come down|arrive)(?:es|ing)? "
                       r"(?:from |via |through |over |at )")


def _approach_point(c: Clause, s: PlanState) -> Clause:
    """'approach from above the center (instead of the corner)': the approach is the first pose, so a
    clause led by the verb 'approach' with no step of its own is about step 1 (of a plan that has
    an approach), never about a later step at the old point."""
    if c.steps or not s.has_approach or not _APPROACH.search(c.text) or not c.targets:
        return c
    return replace(c, steps=(StepRef("index", 1),), position=None, actions=c.actions - {"insert"})


_AFTER_LAST = re.compile(r"\b(?:right |just )?after the (?:last|final) (?:1|step|pose|move|point|position)\b")


def _after_the_last(c: Clause, s: PlanState) -> Clause:
    """'after the last one go to X': the place after the last step (a new step there), not the last
    step itself: the step reference is the anchor of a position."""
    m = _AFTER_LAST.search(c.text)
    if m is None or not c.targets or c.position is not None:
        return c
    steps = tuple(r for r in c.steps if r.kind != "last")
    return replace(c, steps=steps, position=Position("end", 0), actions=c.actions | {"insert"})


_ORDINAL_NEW = re.compile(rf"{ADD_VERB} (?:a |an |one )?(?:new |more |extra |additional )?step (\d+)\b")


def _ordinal_new_step(c: Clause, s: PlanState) -> Clause:
    """'add a sixth step over X' on a plan of five: the new step's ordinal says where it goes
    (step 6: at the end; step 3: it becomes step 3, the old one after it)."""
    m = _ORDINAL_NEW.search(c.text)
    if m is None or not c.targets or c.position is not None:
        return c
    k = int(m.group(1))
    if not 1 <= k <= s.n + 1:
        raise UnresolvedError(f"a new step {k} cannot be placed: the plan has steps 1..{s.n}")
    steps = tuple(r for r in c.steps if not (r.kind == "index" and r.start == k))
    return replace(c, steps=steps, position=Position("end", 0) if k == s.n + 1 else Position("at", k))


_NO_STEP = re.compile(rf"(?:\b(?:not a single|not 1|not any|no|none of the|none of its|not 1 of the) (?:single )?"
                      rf"(?:step|pose|point|1|move|waypoint)s?\b|\b(?:nothing|none of them|at no point)\b)"
                      rf"(?: \w+){{0,5}}? ({words.VERTICAL_ANY})\b")
_OPPOSITE: dict[str, Vertical] = {"above": "touching", "touching": "above"}


def _negated_universal(c: Clause, s: PlanState) -> Clause:
    """'not a single step should be in the air', 'none of the steps may touch': a negated universal
    over the steps is the opposite relation for every step in its scope ("after step 1": the steps
    after it); without a scope it would include the approach, so it asks."""
    m = _NO_STEP.search(c.text)
    if m is None or c.vertical is None:
        return c
    said = words.vertical_of(m.group(1))
    if said == "below":  # "nothing should go below the tray": the steps below get the task's relation
        wish_below: Vertical = "touching" if cleaning.FAMILY.applies(s.labels, s.lex) else "above"
        if not any(l.vertical == "below" for l in s.labels):
            s.descriptions.append(f"no step goes below the {s.traj.reference} now; nothing to change")
            return replace(c, vertical=None, old_vertical=None, steps=(), position=None, ips=(),
                           actions=frozenset(), rest="")
        return replace(c, vertical=wish_below, old_vertical=None, steps=(StepRef("where", vertical="below"),),
                       position=None, actions=frozenset(c.actions - {"insert", "replace"}))
    wish = _OPPOSITE.get(said)
    if wish is None:
        return c
    after = re.search(r"\bafter step (\d+)\b", c.text)
    before = re.search(r"\bbefore step (\d+)\b", c.text)
    if after is not None:
        steps: tuple[StepRef, ...] = (StepRef("range", int(after.group(1)) + 1, None),)
    elif before is not None:
        steps = (StepRef("range", 1, int(before.group(1)) - 1),)
    elif c.steps and c.position is None:
        steps = c.steps
    elif wish == "above" or not s.has_approach:
        steps = (StepRef("all"),)
    else:
        raise UnresolvedError(f"'{m.group(0)}': the approach (step 1) too? say 'every step after the approach "
                              "should touch' or 'every step should touch'")
    actions = c.actions | ({"touch_task"} if wish == "touching" else set())
    return replace(c, vertical=wish, old_vertical=None, steps=steps, position=None,
                   actions=frozenset(actions - {"insert", "replace"}))


_NO_TURN = re.compile(r"\b(?:no|without|not any|never|do not|no more) (?:\w+ )?(?:twist|spin|swivel|rotat|turn|roll)\w*"
                      r"(?: (?:anywhere|at all|ever|whatsoever|throughout|on any step|on any of the steps))?\b")
_ANYWHERE = re.compile(r"\b(?:anywhere|at all|whatsoever|throughout|on any step|on any of the steps|everywhere)\b")


def _no_rotation_anywhere(c: Clause) -> Clause:
    """'no twisting anywhere, keep the sponge at 0 degrees': a negated rotation verb with a
    universal of place ('anywhere', 'at all') is a rule for every step: the angle said, or 0."""
    m = _NO_TURN.search(c.text)
    if m is None or c.steps or c.targets or not _ANYWHERE.search(c.text):
        return c
    if c.angle is not None and (c.angle.relative or c.angle.value_deg != 0):
        return c
    return replace(c, angle=Angle(0, False, c.angle.axis if c.angle else None), always=True)


_DIRTY = re.compile(r"\b(?:is|are|was|were|stays?|remains?|looks?|left|gets?|still|got)(?: still| left| all)? "
                    r"(?:dirty|filthy|grimy|messy|unwiped|uncleaned|untouched|missed|skipped|"
                    r"not (?:clean|cleaned|wiped|touched|done|covered)|not getting (?:cleaned|wiped))\b"
                    r"|\b(?:there is|there are|there s|still|some|left|lots of|a lot of) (?:\w+ )?"
                    r"(?:dirt|grime|stains?|crumbs|mess|smudges?|residue|gunk|spots?|muck)\b"
                    r"|\b(?:missed|misses|skipped|skips|forgot|forgets|never (?:cleans|wipes|touches|reaches|gets)|"
                    r"(?:does|did) not (?:clean|wipe|touch|reach|get|cover))\b")
_ONLY = re.compile(r"\b(?:it|the sponge|this|that|the robot|the wiping|the cleaning|the plan|you) (?:only|just) "
                   r"(?:cleans?|wipes?|covers?|reach(?:es)?|does|gets?|touch(?:es)?|goes? over|scrubs?)\b")


def _region_complaint(c: Clause, s: PlanState) -> Clause:
    """Complaints about a region of the surface: 'the bottom edge is still dirty', 'it misses the
    left side' ask to wipe that region; 'it only cleans the upper half' says what is covered, so
    what is asked is the rest of the surface (the whole surface is covered, the cells already
    wiped count). Only for a wiping plan on a surface."""
    if not cleaning.FAMILY.applies(s.labels, s.lex) or c.steps:
        return c
    if re.search(r"\b(?:dirt|grime|stains?|crumbs|mess|smudges?|residue|gunk|spots?|muck|something|anything) left "
                 r"(?:in|on|at|over|near|by|around|behind)\b", c.text):  # "crumbs left in the middle": no side
        c = replace(c, regions=tuple(r for r in c.regions if r.text != "left"),
                    ips=tuple(r for r in c.ips if r.text != "left"))
    if _ONLY.search(c.text) and (c.regions or c.ips):
        return replace(c, regions=(), ips=(), whole=True, actions=c.actions | {"clean"})
    if _DIRTY.search(c.text) and (c.regions or c.ips or c.whole) and not c.has("clean"):
        return replace(c, actions=c.actions | {"clean"})
    if _DO_REGION.search(c.text) and (c.regions or c.ips) and not c.has("clean") and c.vertical is None:
        return replace(c, actions=c.actions | {"clean"})  # "do the bottom edge too": in a wiping plan, wipe it
    return c


_DO_REGION = re.compile(r"^(?:\w+ )?(?:please )?(?:do|get|hit|handle)(?: the| that)? (?:\w+ ){0,2}"
                        r"(?:edges?|sides?|half|halves|corners?|row|column|part|area|middle|centre|center)\b")


_NEG_VERTICAL = re.compile(rf"(?:^|, |\b(?:please|and|but|just|so|then) )(?:do not|never|stop|quit)\b(?: \w+){{0,4}}? "
                           rf"({words.VERTICAL_ANY})\b")
"""An imperative negation ('do not leave it hanging over ...'); 'it does not touch the tray' is a
complaint (the wish is touching), not a rejection."""
_PRESS = re.compile(r"\b(?:press|push|put|place|lower|bring)\w*\b(?: \w+){0,2}? (?:onto|on|down on|against)\b")


def _negated_vertical(c: Clause, s: PlanState) -> Clause:
    """'do not leave the sponge hanging over the edge at step 4, press it onto the tray there': the
    vertical word in the scope of a negation is the rejected one; the wish is the one said outside
    it (a vertical word, or pressing onto the reference: touching). Without a wish outside it the
    clause is left as the grammar read it."""
    m = _NEG_VERTICAL.search(c.text)
    if m is None or c.vertical is None or words.vertical_of(m.group(1)) != c.vertical:
        return c
    outside = c.text[:m.start()] + " " + c.text[m.end():]
    said = [words.vertical_of(v.group(0)) for v in re.finditer(words.VERTICAL_ANY_RE, outside)]
    said = [v for v in said if v != c.vertical]
    onto = _PRESS.search(outside) and re.search(rf"\b{re.escape(s.traj.reference)}\b", outside)
    wish: Vertical | None = said[0] if said else ("touching" if onto else None)
    if wish is None:
        return c
    actions = c.actions | ({"touch_task"} if wish == "touching" else set())
    return replace(c, vertical=wish, old_vertical=None, actions=frozenset(actions))


def _contact_after(c: Clause) -> Clause:
    """'have the sponge touch the tray after the first step': a vertical wish with a position and no
    point to go to is the scope of the wish (the steps after / before that step), not a new step."""
    pos = c.position
    if c.vertical is None or c.targets or c.steps or pos is None or re.search(ADD_VERB, c.text):
        return c
    if pos.kind == "after":
        return replace(c, steps=(StepRef("range", pos.step + 1, None),), position=None, actions=c.actions - {"insert"})
    if pos.kind == "before" and pos.step > 1:
        return replace(c, steps=(StepRef("range", 1, pos.step - 1),), position=None, actions=c.actions - {"insert"})
    return c


def _point_of_step(c: Clause) -> Clause:
    """'that corner in step two should be touched': a vague point said as the point of a named
    step describes that step (its own point), so it is no ambiguity and no point to go to."""
    described = [r for r in c.ips if r.ip is None and re.search(
        rf"\b{re.escape(r.text)} (?:in|of|at|on|from) step \d+\b", c.text)]
    if not described:
        return c
    return replace(c, ips=tuple(r for r in c.ips if r not in described))


_PATH_VERB = re.compile(r"\b(?:add|adding|insert|inserting|include|append|visit|visiting|travel|head|pass|continue|"
                        r"reach|then|start|begin|finish|end|instead|replace|swap|switch|exchange|new|extra|another|"
                        r"more|after|before|between|from|via|through|order|first|last|next)\b"
                        r"|\b(?:go|goes|going|move|moves|moving)\b(?! (?:down|up|lower|higher)\b)")


def _points_as_steps(c: Clause, s: PlanState) -> Clause:
    """'make it touch at the bottom left corner and on the left edge too': points the plan visits
    once each, coordinated ("and") with each other or with named steps, said with a change of their
    steps (a vertical relation or an angle) and no verb of the path (add, go, visit, then, instead,
    ...), name those steps; none is a new step and none replaces another."""
    targets = c.targets
    if not targets or len(targets) + len(c.steps) < 2 or c.position is not None or (
            c.vertical is None and c.angle is None):
        return c
    if any(r.ip is None for r in targets) or _PATH_VERB.search(c.text) or _RELABEL.search(c.text):
        return c
    if c.steps and not any(re.search(rf"\b{re.escape(r.text)}\b.*\band\b.*\bstep \d+|\bstep \d+\b.*\band\b.*"
                                     rf"\b{re.escape(r.text)}\b", c.text) for r in targets):
        return c
    hits = [s.ip_steps(r.ip or "") for r in targets]
    if any(len(h) != 1 for h in hits):
        return c
    steps = c.steps + tuple(StepRef("index", h[0]) for h in hits)
    ips = tuple(replace(r, role="relation") if r in targets else r for r in c.ips)
    return replace(c, steps=steps, ips=ips)


_RELABEL = re.compile(r"\b(?:should|must|has to|have to|needs? to|ought to|will|would|can|could) (?:be|become|go)\b"
                      r"(?! (?:down|lower)\b)"
                      r"|\b(?:to|into|as|with|for) (?:the )?(?:ip\d|[a-z]+ "
                      r"(?:corner|edge|center|centre|point|middle))\b"
                      r"|\bto the\b")


_ENOUGH = re.compile(r"(?:^|, |\b(?:just|only|so|and|but) )(-?\d+)(?: deg)? (?:is|would be|will be|should be|would do|"
                     r"will do|does it)(?: (?:enough|plenty|fine|sufficient|ok|okay|good|right))?\s*$")
_TOO_MUCH = re.compile(r"\b(?:that|so|too|as) (?:much|far|hard|steep|steeply|deep|deeply|strongly|a lot)\b")


def _enough(c: Clause, s: PlanState) -> Clause:
    """'the last step does not need to turn that much, 45 is enough': a complaint about the size of
    a rotation with the value that would do is that value (in the direction the step already
    turns), not a negated rotation."""
    m = _ENOUGH.search(c.text)
    if m is None or not _TOO_MUCH.search(c.text[:m.start()]) or not c.steps:
        return c
    value = int(m.group(1))
    steps = s.steps(c.steps)
    signs = {(s.labels[i - 1].angle_deg > 0) - (s.labels[i - 1].angle_deg < 0) for i in steps}
    if value > 0 and signs == {-1}:
        value = -value  # "45 is enough" of a step at -90: -45
    axis = c.angle.axis if c.angle is not None else c.axis
    said = set(_TOO_MUCH.search(c.text[:m.start()]).group(0).split())  # type: ignore[union-attr]
    rest = " ".join(w for w in c.rest.split() if w not in said)  # the manner words are read: the size
    return replace(c, angle=Angle(value, False, axis), always=False, rest=rest)


_WRONG_ORDER = re.compile(r"\b(?:(?:is|are) (?:in )?(?:the )?(?:wrong|reverse|reversed|opposite|incorrect|backwards?) "
                          r"(?:order|way round|way around|sequence)|(?:is|are) (?:the )?wrong way (?:round|around)|"
                          r"(?:should|must|need to|needs to) be (?:the other way (?:round|around)|swapped|reversed|"
                          r"switched|inverted)|(?:is|are) backwards?)\b")


def _wrong_order(c: Clause, s: PlanState) -> Clause:
    """'step 3 and step 4 are in the wrong order', 'the last two steps are the wrong way round': a
    complaint about the order of the steps named asks for the other order (two steps swapped, more
    reversed)."""
    if not c.steps or _WRONG_ORDER.search(c.text) is None:
        return c
    steps = s.steps(c.steps)
    if len(steps) < 2:
        return c
    if len(steps) == 2:
        return replace(c, actions=(c.actions - {"reverse"}) | {"swap"})
    if steps != list(range(min(steps), max(steps) + 1)):
        raise UnresolvedError(f"'{c.text}': in which order should {len(steps)} steps that are not one after the "
                              "other go? say e.g. 'swap step 2 and step 4'")
    return replace(c, actions=(c.actions - {"swap"}) | {"reverse"})


_LIFT = re.compile(r"\b(?:lift|lifts|lifting|raise|raises|raising|pick|picks|take|takes|retract\w*|retreat\w*|"
                   r"pull|pulls|move|bring)\b(?: \w+){0,3}? (?:up|off|away|clear)\b"
                   r"|\b(?:lift|raise|retract|retreat)\w*\b")


def _retreat(c: Clause, s: PlanState) -> Clause:
    """'raise the sponge after the last step', 'at the end lift it off the tray': lifting after the
    last step is a new last pose above the last step's point (a retreat), not a change of every
    step's height; when the plan already ends above, nothing is added."""
    pos = c.position
    if pos is None or pos.kind != "end" or c.vertical != "above" or c.targets or c.steps or not s.n:
        return c
    if _LIFT.search(c.text) is None:
        return c
    last = s.labels[-1]
    if last.vertical == "above":
        raise UnresolvedError(f"the plan already ends above the {last.ip} (step {s.n}); nothing to lift")
    ref = IPRef(last.ip, "target", last.ip)
    angle = c.angle or Angle(last.angle_deg, False, last.axis)  # straight up: the last step's rotation kept
    return replace(c, ips=(*c.ips, ref), actions=c.actions | {"insert"}, avoid_contact=False, angle=angle)


_ONE_OF = re.compile(r"\b(?:remove|delete|drop|skip|get rid of|take out|cut)\b (?:just |only )?(?:1|one) "
                     r"(?:of (?:them|those|these|the 2|both)|of the (?:2|two) (?:steps|poses))\b")


def _one_of_them(c: Clause, s: PlanState) -> Clause:
    """'the first two steps are the same, remove one of them': one step of those named goes, not
    all of them; when they are alike (same label) the later one goes, otherwise it asks which."""
    if "delete" not in c.actions or _ONE_OF.search(c.text) is None or len(c.steps) == 0:
        return c
    steps = s.steps(c.steps)
    if len(steps) < 2:
        return c
    labels = {s.labels[i - 1] for i in steps}
    if len(labels) == 1:
        return replace(c, steps=(StepRef("index", s.origin[s.node][steps[-1] - 1] or steps[-1]),))
    raise UnresolvedError(f"'{c.text}': which one of {', '.join(f'step {i}' for i in steps)}?")


_STATE = re.compile(rf"\b(?:is|are|was|were|sits|sit|stays|stay|ends up|hangs|hang|goes|go|dips|dip)(?: still| now| "
                    rf"currently| already| way| too| a bit)? ({words.VERTICAL_ANY})\b")


def _described_state(c: Clause) -> Clause:
    """'step 5 is under the surface, bring it up to touching': a vertical said as the state of the plan
    (a copula or a verb of position) describes what is wrong; the wish is the vertical said
    outside the description. Without another vertical the reading stays (a complaint is read
    elsewhere)."""
    m = _STATE.search(c.text)
    if m is None or c.vertical is None or words.vertical_of(m.group(1)) != c.vertical:
        return c
    outside = c.text[:m.start()] + " " + c.text[m.end():]
    said = [words.vertical_of(v.group(0)) for v in re.finditer(words.VERTICAL_ANY_RE, outside)]
    said = [v for v in said if v != c.vertical]
    if not said:
        return c
    actions = c.actions | ({"touch_task"} if said[0] == "touching" else set())
    return replace(c, vertical=said[0], old_vertical=c.vertical, actions=frozenset(actions))


_EXCEPT = re.compile(r"\b(?:except(?: for)?|apart from|other than|besides|but not|save for) (?:the )?(?:step (\d+)\b|"
                     r"(first|last|final)(?: (?:step|1|pose|move))?\b)")


def _except_after_all(c: Clause, s: PlanState) -> Clause:
    """'keep all steps on the tray except step 1', 'every step over the glass except the last one':
    an exceptive phrase anywhere in a clause over all steps leaves that step out (it is no second
    step to edit)."""
    m = _EXCEPT.search(c.text)
    if m is None or not any(r.kind == "all" for r in c.steps):
        return c
    k = int(m.group(1)) if m.group(1) else (1 if m.group(2) == "first" else s.n)
    rest = tuple(r for r in c.steps if r.kind not in ("all", "last") and not (r.kind == "index" and r.start == k))
    return replace(c, steps=(StepRef("except", k), *rest))


_LIKE = r"(?:exactly |just |precisely )?(?:like|the same as|identical to|a copy of|same as|equal to)"
_WHOLE_COPY = (re.compile(rf"\bstep (\d+) (?:should|must|has to|needs to|ought to|could|can)? ?(?:be|look|become)? ?"
                          rf"{_LIKE} step (\d+)\s*$"),
               re.compile(rf"\b(?:make|set|turn|change) step (\d+) (?:into )?{_LIKE} step (\d+)\s*$"))


def _whole_copy(c: Clause, s: PlanState) -> Clause:
    """'step 4 should be exactly like step 2', 'make step 5 the same as step 3': the whole label of
    the second step (point, height, rotation) copied to the first; "exactly" there is about the
    copy, not a wish for precise tracking (no stiffness change)."""
    m = next((p.search(c.text) for p in _WHOLE_COPY if p.search(c.text)), None)
    if m is None or c.same_as is not None:
        return c
    dst, src = int(m.group(1)), int(m.group(2))
    label = s.labels[s.step(src) - 1]
    return replace(c, steps=(StepRef("index", dst),), ips=(IPRef(label.ip, "target", label.ip),),
                   vertical=label.vertical, angle=Angle(label.angle_deg, False, label.axis), axis=label.axis,
                   stiffness=None, stiffness_delta=0, position=None, actions=c.actions - {"insert"},
                   rest=" ".join(w for w in c.rest.split() if w not in ("exactly", "precisely", "just", "like",
                                                                       "identical", "copy", "same", "equal")))


_UNTIL = re.compile(r"\b(?:until|till|before you get to|before reaching) step (\d+)\b")


def _until(c: Clause) -> Clause:
    """'do not touch the tray until step 4': the wish holds for the steps before step 4 (the step
    named is where it stops holding), not for step 4 itself."""
    m = _UNTIL.search(c.text)
    if m is None or (c.vertical is None and not c.avoid_contact):
        return c
    k = int(m.group(1))
    if k <= 1:
        return c
    steps = tuple(r for r in c.steps if not (r.kind == "index" and r.start == k))
    return replace(c, steps=(*steps, StepRef("range", 1, k - 1)), position=None)


__all__ = ["adjust"]
