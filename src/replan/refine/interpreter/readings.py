"""Readings of a clause's slots that depend on the plan or on how the slots combine.

The clause grammar fills slots one by one; what they mean together is decided here, before the
planner turns them into edits, by rules a grammar of English states:

- Scope of a position. A position with no insertion verb and no point to go to is the scope of
  a modifier, not a place for a new step: "too fast between step 4 and step 5" is the move into
  step 5, "slower after step 3" the moves after it, "at step 2" and "to get to step 4" that step,
  "at the end" the last move, "at the beginning" the first.
- Measure phrases before a comparative are differences: "45 degrees steeper" adds 45 degrees of
  inclination to what the step has, it does not set 45 degrees.
- Inclination is said as a magnitude: in a pouring plan "tilt to 120 degrees" means 120 degrees of
  pouring, in the plan's pouring direction (a negative tilt when the spout is on -x); a sign the
  person says ("minus 80") is kept.
- A verb of unspecified change with the task as its object ("tweak the wiping") names the task,
  it does not ask for it: without a modifier it asks what to change.
- Gentleness qualifies its verb: "press gently" asks for less force (stiffness), "tilt back
  gently" for a slower motion (no contact, so no force to lower).
- Negation scopes over a phrasal verb as a whole: "do not tilt back" does not want the tilt back,
  it is no rule against tilting.
- The complement of "instead of" is the rejected alternative, whatever it says ("on the tray
  instead of floating above it": touching), and a point in the scope of a negation is the point
  to leave ("should not be over the right rim, keep it over the center": the center replaces it).
- A step pronoun ("that one", "the next one", "the step after that") needs an antecedent in the
  request: without one it refers to a step of an earlier request, which the reader does not see,
  so it is reported instead of being applied to every step.
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Literal

from replan.bt import STIFFNESS_LEVELS, STIFFNESS_WORDS
from replan.bt.payload import Vertical

from . import cleaning, pouring, words
from .explicit import ADD_VERB
from .grammar import Angle, Clause, IPRef, Position, StepRef
from .state import PlanState, UnresolvedError

_DIFFERENCE = re.compile(r"(?<![\w.-])(\d+(?:\.\d+)?) deg (?:(more|further|farther|steeper|deeper|extra|lower)|"
                         r"(less|flatter|shallower|higher))\b")
_GENTLE = re.compile(r"\b(?:gentle|gently|gentler|softly|smoothly|carefully)\b")
_CONTACT = re.compile(r"\b(?:press\w*|touch\w*|contact|wip\w*|clean\w*|scrub\w*|force|pressure|stiff\w*|"
                      r"hard\w*|compliant|push\w*)\b")
_MOTION = re.compile(r"\b(?:tilt\w*|tip\w*|mov\w*|go|goes|going|come|comes|coming|return\w*|bring|turn\w*|"
                     r"rotat\w*|back|approach\w*|jerk\w*|swing\w*|pour\w*)\b")
_PHRASAL_BACK = re.compile(r"\b(?:do not|does not|never|no|without) (?:\w+ )?(?:tilt|tip|turn|rotat)\w* back\b")
_STEP_PRONOUN = re.compile(r"\b(?:that 1|this 1|the same (?:step|1)|that step|this step|the next (?:1|step)|"
                           r"the (?:step|1) after (?:that|it|this)|the previous (?:1|step)|the (?:step|1) before "
                           r"(?:that|it|this))\b")


_UNSPECIFIED = re.compile(r"\b(?:tweak|improve|enhance|tune|refine|optimi[sz]e|fix|adjust|better)\w* (?:the |my |this |"
                          r"your )?(?:wiping|cleaning|scrubbing|pouring|pour|motion|movement|task|plan|path|thing)\b")


def adjust(c: Clause, s: PlanState) -> Clause:
    """``c`` with the readings above applied (for the plan being edited in ``s``)."""
    m = _UNSPECIFIED.search(c.text)
    if m is not None and not (c.steps or c.targets or c.scale or c.vertical or c.angle or c.stiffness
                              or c.stiffness_delta or c.duration_s or c.delta_s):
        raise UnresolvedError(f"'{m.group(0)}' says what to change but not how")  # the task named, not wished
    c = _negated_actions(c)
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
    c = _negated_vertical(c, s)
    c = _contact_after(c)
    c = _region_complaint(c, s)
    c = _no_rotation_anywhere(c)
    c = _increment(c)
    c = _equative(c)
    c = _manner_negation(c)
    c = _intensified_complaint(c)
    c = _position_scope(c, s)
    c = _multiplier(c)
    c = _goal_vertical(c)
    c = _difference(c, s)
    c = _deeper(c, s)
    c = _pour_direction(c, s)
    c = _gentle_motion(c)
    c = _rejected_alternative(c, s)
    c = _universal_places(c)
    c = _collision(c)
    c = _untouched_steps(c)
    c = _negated_level(c)
    c = _fault(c, s)
    c = _negated_places(c)
    if c.angle is not None and c.angle.none and _PHRASAL_BACK.search(c.text):
        c = replace(c, angle=None)  # "do not tilt back": the negation is of "tilt back", not of tilting
    if not c.steps and not c.targets and s.cursor is None:
        m = _STEP_PRONOUN.search(c.text)
        if m is not None:
            raise UnresolvedError(f"'{m.group(0)}' refers to a step this request does not name; say its number")
    return c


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
    dropped = {name for name, pattern in _NEGATED_ACTION.items() if name in c.actions and pattern.search(c.text)}
    if not dropped:
        return c
    kept: set[int] = set()
    every = False
    for name in dropped:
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


def _modified(c: Clause) -> bool:
    return c.scale is not None or c.duration_s is not None or c.delta_s is not None


def _position_scope(c: Clause, s: PlanState) -> Clause:
    pos = c.position
    if pos is None or c.targets or c.steps or (re.search(ADD_VERB, c.text) and c.delta_s is None):
        return c  # "add 1 second to step 3": an increment, nothing to insert
    if pos.kind == "at":
        return replace(c, steps=(StepRef("index", pos.step),), position=None)
    if not _modified(c) or c.has("tilt_back"):
        return c
    if pos.kind == "after" and re.search(r"\bbetween\b", c.text):
        return replace(c, steps=(StepRef("index", pos.step + 1),), position=None)
    if pos.kind == "after":
        return replace(c, steps=(StepRef("range", pos.step + 1, None),), position=None)
    if pos.kind == "before":
        return replace(c, steps=(StepRef("range", 1, pos.step),), position=None)
    if pos.kind == "end":
        return replace(c, steps=(StepRef("last", 1),), position=None)
    if pos.kind == "begin":
        return replace(c, steps=(StepRef("index", 1),), position=None)
    return c


def _tilting(c: Clause, s: PlanState) -> bool:
    return pouring.is_pouring(s.labels) and c.angle is not None and c.angle.axis in (None, "tilting") and (
        c.angle.axis == "tilting" or c.axis in (None, "tilting"))


def _difference(c: Clause, s: PlanState) -> Clause:
    """'45 degrees steeper', 'another 45 degrees', 'take 30 degrees off': a change of the
    magnitude of the rotation, away from or towards 0, in the direction the steps already have."""
    text = f" {c.text} "
    m = _DIFFERENCE.search(text)
    more = m is not None and m.group(2) is not None
    if m is None:
        m = re.search(r"\b(?:another|an extra|an additional|a further) (\d+(?:\.\d+)?) deg\b", text)
        more = m is not None
    if m is None:
        m = re.search(r"\b(?:take|takes|taking|remove|subtract) (?:away )?(\d+(?:\.\d+)?) deg (?:off|away|from)\b",
                      text)
        more = False
        if m is not None:  # "remove 15 degrees from step 5": the degrees go, not the step
            c = replace(c, actions=c.actions - {"delete"})
    if m is None or c.angle is None:
        return c
    value = round(float(m.group(1)))
    if _tilting(c, s):
        sign = pouring.pour_sign(s.labels)
    else:
        steps = s.steps(c.steps) if c.steps else []
        signs = {(s.labels[i - 1].angle_deg > 0) - (s.labels[i - 1].angle_deg < 0) for i in steps}
        if len(signs) != 1 or 0 in signs:
            raise UnresolvedError(f"'{m.group(0).strip()}': which way? the steps have no common direction "
                                  "of rotation; say the angle (e.g. 'rotate step 3 to -90 degrees')")
        sign = signs.pop()
    return replace(c, angle=Angle(value * sign * (1 if more else -1), True, c.angle.axis))


_TIMES_AS = re.compile(r"\b(\d+(?:\.\d+)?|half) (?:times )?as (long|slow|slowly|much time|fast|quick|quickly)\b"
                       r"|\b(\d+(?:\.\d+)?) times (longer|slower|faster|quicker)\b")
_PERCENT = re.compile(r"\b(\d+(?:\.\d+)?) ?(?:%|percent|per cent) (longer|slower|more time|more slowly|shorter|"
                      r"faster|quicker|less time|more quickly)\b")


def _multiplier(c: Clause) -> Clause:
    """'twice as long', '3 times slower', 'half as fast', '20 % longer': a factor on the durations
    (an equative or a ratio), never a count of repetitions."""
    if re.search(r"\b(?:halve|halves|in half the time|half the (?:time|duration))\b", c.text):
        return replace(c, scale=0.5, duration_s=None)
    if re.search(r"\b(?:double|2 times) the (?:time|duration)\b|\bin double the time\b", c.text):
        return replace(c, scale=2.0, duration_s=None, times=None, actions=c.actions - {"repeat"})
    m = _TIMES_AS.search(c.text)
    if m is not None:
        said = m.group(1) or m.group(3)
        k = 0.5 if said == "half" else float(said)
        word = m.group(2) or m.group(4)
        longer = word in ("long", "slow", "slowly", "much time", "longer", "slower")
        factor = k if longer else 1 / k
        return replace(c, scale=round(factor, 3), times=None, extra_times=None, duration_s=None,
                       actions=c.actions - {"repeat"})
    m = _PERCENT.search(c.text)
    if m is not None:
        p = float(m.group(1)) / 100
        longer = m.group(2) in ("longer", "slower", "more time", "more slowly")
        return replace(c, scale=round(1 + p if longer else 1 - p, 3), duration_s=None)
    return c


_ADD_TIME = re.compile(r"\b(?:add|adding|put|give|giving)\b(?: \w+){0,3}? (\d+(?:\.\d+)?) ?(?:s|sec|secs|seconds?)\b"
                       r"(?: more| extra)? (?:to|onto|on|for)\b")
_TAKE_TIME = re.compile(r"\b(?:take|taking|remove|cut|shave)\b (\d+(?:\.\d+)?) ?(?:s|sec|secs|seconds?)\b "
                        r"(?:off|away|from)\b")


def _increment(c: Clause) -> Clause:
    """'add half a second to each step': an increment of each duration, not a new duration."""
    m = _ADD_TIME.search(c.text)
    if m is not None and c.duration_s is not None:
        return replace(c, delta_s=c.duration_s, duration_s=None)
    m = _TAKE_TIME.search(c.text)
    if m is not None and c.duration_s is not None:
        return replace(c, delta_s=-c.duration_s, duration_s=None, actions=c.actions - {"delete"})
    return c


_GOAL = re.compile(rf"\b(?:so that|so|until|till|such that) (?:it|the \w+|they) (?:is |are |just |barely |really |"
                   rf"gets |get )*({words.VERTICAL_ANY})\b")


def _goal_vertical(c: Clause) -> Clause:
    """'raise step 3 so it touches', 'lower it until it touches': the purpose clause says the
    vertical relation wanted; the verb only says the way there."""
    m = _GOAL.search(c.text)
    if m is None:
        return c
    return replace(c, vertical=words.vertical_of(m.group(1)))


_EQUATIVE = re.compile(r"\bas (long|slow|slowly|fast|quick|quickly|much|far) as (?:the )?step (\d+)\b")


def _equative(c: Clause) -> Clause:
    """'take as long as step 2', 'tilt as much as step 3': the component of that step, copied."""
    m = _EQUATIVE.search(c.text)
    if m is None or c.same_as is not None:
        return c
    said = int(m.group(2))
    what: Literal["rotation", "duration"] = "rotation" if m.group(1) in ("much", "far") else "duration"
    if what == "rotation" and not re.search(words.ROTATION_WORD, c.text):
        return c
    steps = tuple(r for r in c.steps if not (r.kind == "index" and r.start == said))
    return replace(c, same_as=(what, said), steps=steps, angle=None, scale=None, duration_s=None)


_FORCE_ADVERB = re.compile(r"\b(?:do not|does not|never|not|no need to) (?:\w+ )?(?:press|push|scrub|rub|wipe)\w* "
                           r"(?:so |too |that |very )?(hard|firmly|strongly|heavily|much)\b")


def _manner_negation(c: Clause) -> Clause:
    """'do not press hard': the negation is of the manner adverb (focus), so the contact stays and
    the force goes down; it is no wish to leave the surface."""
    if _FORCE_ADVERB.search(c.text) is None:
        return c
    return replace(c, vertical=None, avoid_contact=False, stiffness=None, stiffness_delta=-1)


_INTENSIFIED = re.compile(r"\b(?:super|extremely|incredibly|painfully|terribly|awfully|pretty|quite|way|so|too|"
                          r"really|very) (slow|fast|quick)(?:ly)?\b(?! down| up)")


def _intensified_complaint(c: Clause) -> Clause:
    """'the approach is super slow': an intensified speed said as a state of the plan is a complaint
    and asks for the other way (faster), like 'too slow'."""
    m = _INTENSIFIED.search(c.text)
    if m is None or re.search(r"\b(?:make|go|move|do|should|be|more|less)\b[^,]*$", c.text[:m.start()]):
        return c
    return replace(c, scale=round(1 / 1.5, 3) if m.group(1) == "slow" else 1.5, speed_complaint=True)


_DEEPER = re.compile(r"\b(?:tilt\w*|tip\w*|lean\w*|incline\w*|go|goes|pour\w*)(?: \w+){0,3}? (?:further|farther|more|"
                     r"deeper|steeper)\b|\b(?:further|farther|deeper|steeper|more) (?:tilt\w*|inclin\w*)\b")


def _deeper(c: Clause, s: PlanState) -> Clause:
    """'tilt step 3 further', 'the second tilt should go further': a named pouring pose tilted by
    the pouring module's default step more, in the plan's pouring direction."""
    if not c.steps or c.angle is not None or not pouring.is_pouring(s.labels):
        return c
    m = _DEEPER.search(c.text)
    if m is None:
        return c
    strength = words.strength(f" {c.text} ", m.start() + len(m.group(0)) - len(m.group(0).split()[-1]) + 1)
    step = pouring.STEP_DEG[strength] if strength != "normal" else pouring.STEP_DEG["slight"]
    return replace(c, angle=Angle(step * pouring.pour_sign(s.labels), True, "tilting"))


def _pour_direction(c: Clause, s: PlanState) -> Clause:
    if c.angle is None or c.angle.relative or c.angle.none or c.angle.value_deg <= 0 or not _tilting(c, s):
        return c
    sign = pouring.pour_sign(s.labels)
    return replace(c, angle=Angle(sign * c.angle.value_deg, False, c.angle.axis or "tilting"))


def _gentle_motion(c: Clause) -> Clause:
    softer = c.stiffness == "low" or c.stiffness_delta < 0
    if not softer or not _GENTLE.search(c.text) or _CONTACT.search(c.text) or not _MOTION.search(c.text):
        return c
    return replace(c, stiffness=None, stiffness_delta=0, scale=c.scale if c.scale is not None else 1.5)


_INSTEAD = re.compile(rf"\b(?:instead of|rather than)(?: \w+ing)?(?: \w+)?? ({words.VERTICAL_ANY})\b[^,]*")


def _rejected_alternative(c: Clause, s: PlanState) -> Clause:
    """'keep the sponge on the tray instead of floating above it': everything in the complement of
    "instead of" is the rejected alternative, so its vertical word is not the wish; the wish is
    the vertical said outside it ('on the tray': touching, the contact of the task)."""
    m = _INSTEAD.search(c.text)
    if m is None or c.steps or c.targets:
        return c
    outside = c.text[:m.start()] + " " + c.text[m.end():]
    on_ref = re.search(rf"\b(?:on|onto|against) (?:the )?{re.escape(s.traj.reference)}\b", outside)
    said = [words.vertical_of(v.group(0)) for v in re.finditer(words.VERTICAL_ANY_RE, outside)]
    wish = said[0] if said else ("touching" if on_ref else None)
    if wish is None:
        return replace(c, vertical=None)  # only the rejected one was said: the coverage asks
    actions = c.actions | ({"touch_task"} if wish == "touching" else set())
    return replace(c, vertical=wish, old_vertical=None, actions=frozenset(actions))


_HIT = re.compile(rf"{words.COLLISION}(?: \w+){{0,2}}? (?:into|against|on|onto|with) (?:the )?")
_CLEAR = re.compile(r"\b(?:stays?|keeps?|remains?) (?:\w+ ){0,2}?(?:clear of|away from|off)\b")


def _collision(c: Clause) -> Clause:
    """'it smashed into the rim on the first tilt': what was hit is no point to go to, so an IP
    after a collision verb is dropped from the targets (and from any ambiguity); the complaint asks
    to stay above ('stays clear of the glass' too)."""
    hit = _HIT.search(c.text)
    clear = _CLEAR.search(c.text)
    if hit is None and clear is None:
        return c
    ips = tuple(r for r in c.ips if not (hit and re.search(rf"{re.escape(hit.group(0))}{re.escape(r.text)}\b",
                                                            c.text)))
    return replace(c, ips=ips, avoid_contact=True, vertical=c.vertical if c.vertical != "touching" else "above")


_UNTOUCHED = re.compile(r"\b(?:do not|never|no need to) (?:touch|change|modify|alter) (?:the )?step (\d+)\b")


def _untouched_steps(c: Clause) -> Clause:
    """'do not touch step 2': with a step as its object, 'touch' is the sense 'alter' (a step is
    no surface), so the step is kept as it is and no vertical relation is read from it."""
    m = _UNTOUCHED.search(c.text)
    if m is None:
        return c
    kept = int(m.group(1))
    steps = tuple(r for r in c.steps if not (r.kind == "index" and r.start == kept))
    return replace(c, steps=steps, vertical=None if c.vertical in ("above", "touching") else c.vertical,
                   avoid_contact=False)


_LEVEL_WORDS = "|".join(sorted(STIFFNESS_WORDS, key=len, reverse=True))
_NOT_LEVEL = re.compile(rf"\b(?:not|no|never|do not want|do not like|without)(?: \w+){{0,2}}? ({_LEVEL_WORDS})"
                        rf"(?: level)? (?:stiffness|compliance|impedance)\b")


def _negated_level(c: Clause) -> Clause:
    """'I do not want medium stiffness, go lower': the level said is the one rejected; a comparative
    beside it says which way (lower than medium: low); without one it asks."""
    m = _NOT_LEVEL.search(c.text)
    if m is None or c.stiffness is None:
        return c
    k = STIFFNESS_LEVELS.index(STIFFNESS_WORDS[m.group(1)])
    tail = c.text[m.end():]
    if re.search(r"\b(?:lower|softer|less|down|more compliant|more gently)\b", tail):
        k -= 1
    elif re.search(r"\b(?:higher|stiffer|more|up|firmer|harder)\b", tail):
        k += 1
    else:
        raise UnresolvedError(f"'{m.group(0)}': which stiffness instead? say low, medium or high")
    if not 0 <= k < len(STIFFNESS_LEVELS):
        raise UnresolvedError(f"there is no stiffness beyond {m.group(1)}")
    return replace(c, stiffness=STIFFNESS_LEVELS[k], stiffness_delta=0, vertical=None, old_vertical=None)


_FAULT = re.compile(r"^(?:it|the \w+) (?:goes|go|went|is|gets|dips|ends up|moves) (?:\w+ )?(?:under|below|beneath|"
                    r"into|through)\b")


def _fault(c: Clause, s: PlanState) -> Clause:
    """'it goes under the tray at the end': a description of the plan going below the surface is a
    complaint about a collision; the steps concerned (where it says, else the ones below) get the
    task's relation instead (touching on a surface that is wiped, else above)."""
    m = _FAULT.search(c.text)
    through = m is not None and re.search(r"\b(?:into|through)\b", m.group(0)) is not None
    locative = any(re.search(rf"\b(?:over|above|at|on) (?:the )?{re.escape(r.text)}\b", c.text) for r in c.targets)
    if m is None or not (c.vertical == "below" or (through and (c.vertical is None or locative))):
        return c  # "over the center" after "dips into the tray": where, not a wish to hover
    wish: Vertical = "touching" if cleaning.FAMILY.applies(s.labels, s.lex) else "above"
    steps = c.steps
    ips = c.ips
    if not steps and c.position is not None and c.position.kind == "end":
        steps = (StepRef("last", 1),)
    at = [r for r in c.targets if re.search(rf"\b(?:at|over|above|on|by|near) (?:the )?{re.escape(r.text)}\b",
                                            c.text)]
    if not steps and at:  # "it goes through the tray at the center": the step there, not a new one
        hits = [i for r in at for i in s.ip_steps(r.ip or "")]
        low = [i for i in hits if s.labels[i - 1].vertical == "below"] or hits
        if low:
            steps, ips = tuple(StepRef("current", i) for i in low), tuple(r for r in c.ips if r not in at)
    if not steps:
        steps = (StepRef("where", vertical="below"),)
    return replace(c, vertical=wish, steps=steps, ips=ips, position=None, actions=c.actions - {"insert"})


def _universal_places(c: Clause) -> Clause:
    """'every single corner', 'all the edges': a universally quantified kind of point names all of
    them, so it is no ambiguity; with wiping it is the whole surface."""
    every = [r for r in c.ips if r.ip is None and len(r.candidates) > 1 and re.search(
        rf"\b(?:every|each|all)(?: single| of the| the)? {re.escape(r.text)}", c.text)]
    if not every:
        return c
    return replace(c, ips=tuple(r for r in c.ips if r not in every), whole=c.whole or c.has("clean"))


_NEGATION_BEFORE = re.compile(r"\b(?:not|never|no longer)\b(?: \w+){0,4} $")
_NOT_WANTED = re.compile(r"\b(?:do not|does not|did not|never) (?:want|like|need)\b(?: \w+){0,5} $")


def _negated_places(c: Clause) -> Clause:
    """A point in the scope of a negation ('the jug should not be over the right rim') is the one to
    leave: its role is 'old' (replaced by the point said without negation), never a target."""
    changed = False
    refs = []
    for r in c.ips:
        m = re.search(rf"\b{re.escape(r.text)}\b", c.text) if r.role == "target" else None
        before = re.split(r",|\bbut\b|\binstead\b", c.text[:m.start()])[-1] if m else ""
        if m is not None and (_NEGATION_BEFORE.search(before) or _NOT_WANTED.search(before)):
            refs.append(replace(r, role="old"))
            changed = True
        else:
            refs.append(r)
    if not changed:
        return c
    if not any(r.role == "target" for r in refs):
        unwanted = [r for r in c.ips if r.role == "target" and (m := re.search(
            rf"\b{re.escape(r.text)}\b", c.text)) is not None and _NOT_WANTED.search(c.text[:m.start()])]
        if unwanted and "delete" not in c.actions:  # "I do not want step 3 at the center": never the center
            raise UnresolvedError(f"'{c.text}': the {unwanted[0].ip} is not wanted there, but what instead? say "
                                  "the point it should go to, or delete the step")
        return c
    return replace(c, ips=tuple(refs))


__all__ = ["adjust"]
