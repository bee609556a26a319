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

from . import cleaning, path_readings, pouring, words
from .explicit import ADD_VERB
from .grammar import Angle, Clause, StepRef
from .state import PlanState, UnresolvedError
from .units import SECONDS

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


_UNSPECIFIED = re.compile(r"\b(?:(?:tweak|improve|enhance|tune|refine|optimi[sz]e|fix|adjust|better)\w*|"
                          r"(?:sort|sorts|work|works|fix|fixes) (?:out|on|up)|deal with|do something about|"
                          r"take care of) (?:the |my |this |"
                          r"your )?(?:wiping|cleaning|scrubbing|pouring|pour|motion|movement|task|plan|path|thing)\b")

_TASK = r"(?:wip\w*|clean\w*|scrub\w*|pour\w*|task|job|motion|movement)"
_JUDGED_TASK = re.compile(rf"\b(?:do|does|make|makes|get)\b(?: a)? (?:better|properly|right|well|correctly|nicer)"
                          rf"(?: please)?(?: (?:the|my|this|your|with the))? {_TASK}"
                          rf"|(?<!\bto )(?<!\benough )\b{_TASK}(?: (?:it|this|that|the \w+))?"
                          rf"(?: (?:a lot|much|a bit|way|far))? (?:better|properly|correctly|right|well|nicer)\b"
                          rf"|\b{_TASK} (?:should|must|could|has to|needs to) be (?:\w+ )?"
                          r"(?:better|nicer|done right)\b")
"""A judgement of the task as a whole with no change said ("clean it better", "do the cleaning properly", "do
better please the wiping", "the pour should be better"): the wish to wipe or pour is the plan's own, so the
words ask for no edit, and the reader asks what should change (before: the contact wish was applied)."""


_HOLD_CHECK = re.compile(r"\b(?:make sure|ensure|check|verify|confirm)(?: that| whether| if)? (?:you are|you have|"
                         r"the robot (?:is|has)|it (?:is|has)|the (?:gripper|hand|arm) (?:is|has))(?: still| really)? "
                         r"(?:holding|gripping|grasping|carrying|got|grabbed)\b")


def adjust(c: Clause, s: PlanState) -> Clause:
    """``c`` with the readings above applied (for the plan being edited in ``s``)."""
    held = _HOLD_CHECK.search(c.text)
    if held is not None:  # a condition on the held object the condition frames did not read: never an edit
        raise UnresolvedError(f"'{held.group(0)}' is a condition on the held object: say it as 'if the "
                              "grasp fails, stop' or 'if the grasp fails, try once more'")
    m = _UNSPECIFIED.search(c.text)
    if m is not None and not (c.steps or c.targets or c.scale or c.vertical or c.angle or c.stiffness
                              or c.stiffness_delta or c.duration_s or c.delta_s):
        raise UnresolvedError(f"'{m.group(0)}' says what to change but not how")  # the task named, not wished
    m = _JUDGED_TASK.search(c.text)
    if m is not None and not (c.steps or c.targets or c.scale or c.angle or c.stiffness or c.stiffness_delta
                              or c.duration_s or c.delta_s or c.regions or c.ips):
        raise UnresolvedError(f"'{m.group(0)}' says that the task should go better, but not what should change")
    c = path_readings.adjust(c, s)  # path edits, negation scope, complaints (path_readings.py)
    c = _increment(c)
    c = _equative(c)
    c = _manner_negation(c)
    c = _intensified_complaint(c)
    c = _position_scope(c, s)
    c = _multiplier(c)
    c = _negated_speed(c)
    c = _goal_vertical(c)
    c = pouring.deeper_tilt(c, s.labels)  # "the first tilt a bit deeper": the tilt's depth (pouring.py)
    c = _difference(c, s)
    if not c.steps and not c.targets and c.angle is None and pouring.is_pouring(s.labels) \
            and pouring.FURTHER_ALONE.search(c.text) and pouring.deepest(s.labels):
        c = replace(c, steps=tuple(StepRef("index", i) for i in pouring.deepest(s.labels)))  # "tilt it further"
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
    c = _singular_where(c, s)
    if c.angle is not None and c.angle.none and _PHRASAL_BACK.search(c.text):
        c = replace(c, angle=None)  # "do not tilt back": the negation is of "tilt back", not of tilting
    if not c.steps and not c.targets and s.cursor is None:
        m = _STEP_PRONOUN.search(c.text)
        if m is not None:
            raise UnresolvedError(f"'{m.group(0)}' refers to a step this request does not name; say its number")
    return c


_SINGULAR_WHERE = re.compile(r"\bthe (?:step|pose|move|movement|point|position|1) (?:that|which)\b")
_MIDDLE = frozenset({"middle", "center", "centre"})


def _singular_where(c: Clause, s: PlanState) -> Clause:
    """'drop the step that goes under the tray': a singular description names ONE step. When
    several steps fit its relation, a place said with it narrows them ("... in the middle": the
    one at the center); when it does not narrow them to one, the request asks which."""
    wheres = [r for r in c.steps if r.kind == "where"]
    if len(wheres) != 1 or _SINGULAR_WHERE.search(c.text) is None:
        return c
    hits = [i for i, l in enumerate(s.labels, start=1) if l.vertical == wheres[0].vertical]
    if len(hits) <= 1:
        return c
    for t in c.targets:  # "the step that is below the tray at the center"
        narrowed = [i for i in hits if s.labels[i - 1].ip == t.ip]
        located = re.search(rf"\b(?:in|at|on|by|near) (?:the )?{re.escape(t.text.removeprefix('the '))}", c.text)
        if len(narrowed) == 1 and located is not None:  # a place of the step, not one to go to
            steps = tuple(StepRef("current", narrowed[0]) if x is wheres[0] else x for x in c.steps)
            return replace(c, steps=steps, ips=tuple(x for x in c.ips if x is not t))
    regions = list(c.regions)
    for r in regions:
        ips = {"center"} if r.words & _MIDDLE else set(r.candidates or ())
        narrowed = [i for i in hits if s.labels[i - 1].ip in ips]
        if len(narrowed) == 1:
            steps = tuple(StepRef("current", narrowed[0]) if x is wheres[0] else x for x in c.steps)
            return replace(c, steps=steps, regions=tuple(x for x in regions if x is not r))
    raise UnresolvedError(f"'{_SINGULAR_WHERE.search(c.text).group(0)} goes {wheres[0].vertical}' could be "  # type: ignore[union-attr]
                          f"{' or '.join(f'step {i}' for i in hits)}: which one?")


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


_SIGNED = re.compile(r"\b(?:back|backwards?|less|more|further|farther|steeper|deeper|flatter|shallower|lower|higher|"
                     r"up|down|upright|clockwise|counterclockwise|counter|anti|anticlockwise|leftwards?|rightwards?|"
                     r"to the (?:left|right)|towards?|away|negative|minus|positive|plus|reduce\w*|decrease\w*|"
                     r"increase\w*|straighten\w*|level|other way|opposite|raise\w*|lift\w*)\b|(?<![\w.])-\d|\+")
"""Words that give a turn by an amount its direction (or a sign before the number)."""
_TILT_STEP_BY = re.compile(r"\b(?:tilt|tilts|tip|tips|lean|leans|incline)(?: the jug| it)?(?: at| on)? "
                           r"(?:the )?steps? \d+(?: (?:and|,|, and|to) \d+)* by \d")
"""'tilt step 3 by 15': the verb of tilting with the step and the amount (not 'step 2 tilt by 15 deg',
the attribute said as a programmer's '+=', a signed change)."""


def _by_further(c: Clause, s: PlanState) -> Clause:
    """'tilt step 2 by 10 degrees' on a pour, no direction said: further in the pouring direction (the
    sense a person means by tilting a jug; before: +10, which is 10 degrees less tilt on a pour that
    tilts to negative angles). A turn by an amount on other plans stays signed ("rotate step 3 by
    20": +20), as the sponge's turn has no "further"."""
    assert c.angle is not None
    return replace(c, angle=Angle(c.angle.value_deg * pouring.pour_sign(s.labels), True, c.angle.axis))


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
    if m is None and c.angle is not None and c.angle.relative and c.angle.value_deg > 0 and c.steps \
            and _tilting(c, s) and _TILT_STEP_BY.search(text) and not _SIGNED.search(text):
        return _by_further(c, s)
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
_TIMES_NOW = re.compile(r"\b(?:last|lasts|take|takes|run|runs)\b(?: \w+){0,2}? (\d+(?:\.\d+)?|half) (?:times )?"
                        r"(?:what (?:it|they|that|this) (?:does|do|takes?|lasts?|did|runs?)|how long (?:it|they) "
                        r"(?:takes?|lasts?|does|do)|(?:its|their|the) (?:current |present |old )?"
                        r"(?:duration|time|length))"
                        r"(?: now| currently| at the moment| today)?\b")
_PERCENT = re.compile(r"\b(\d+(?:\.\d+)?) ?(?:%|percent|per cent) (longer|slower|more time|more slowly|shorter|"
                      r"faster|quicker|less time|more quickly)\b")


def _multiplier(c: Clause) -> Clause:
    """'twice as long', '3 times slower', 'half as fast', '20 % longer': a factor on the durations
    (an equative or a ratio), never a count of repetitions."""
    if re.search(r"\b(?:halve|halves|in half the time|half the (?:time|duration))\b", c.text):
        return replace(c, scale=0.5, duration_s=None)
    if re.search(r"\b(?:double|2 times) the (?:time|duration)\b|\bin double the time\b", c.text):
        return replace(c, scale=2.0, duration_s=None, times=None, actions=c.actions - {"repeat"})
    m = _TIMES_NOW.search(c.text)
    if m is not None:  # "last 3 times what it does now": a ratio to the step's own duration
        k = _positive(0.5 if m.group(1) == "half" else float(m.group(1)), m.group(0))
        return replace(c, scale=round(k, 3), times=None, extra_times=None, duration_s=None,
                       actions=c.actions - {"repeat"})
    m = _TIMES_AS.search(c.text)
    if m is not None:
        said = m.group(1) or m.group(3)
        k = _positive(0.5 if said == "half" else float(said), m.group(0))
        word = m.group(2) or m.group(4)
        longer = word in ("long", "slow", "slowly", "much time", "longer", "slower")
        factor = k if longer else 1 / k
        return replace(c, scale=round(factor, 3), times=None, extra_times=None, duration_s=None,
                       actions=c.actions - {"repeat"}, angle=_factor_not_angle(c, k))
    m = _PERCENT.search(c.text)
    if m is not None:
        p = float(m.group(1)) / 100
        longer = m.group(2) in ("longer", "slower", "more time", "more slowly")
        return replace(c, scale=round(_positive(1 + p if longer else 1 - p, m.group(0)), 3), duration_s=None)
    return c


def _factor_not_angle(c: Clause, factor: float) -> Angle | None:
    """The clause's angle, unless it is the factor's own number read as a tilt ("make the first tilt
    1.5 times as slow": the tilt noun before "1.5" made it an angle, step 2 tilted to -2°: silently
    wrong); an angle said in degrees stays."""
    if c.angle is None or c.angle.relative or c.angle.none or abs(c.angle.value_deg) != round(factor) or \
            re.search(r"\d deg\b", c.text):
        return c.angle
    return None


def _positive(factor: float, said: str) -> float:
    """``factor`` where it is more than 0; a time scaled to nothing or less ("0 times as long",
    "100 % faster" read as no time left) is refused with what was said."""
    if factor <= 0:
        raise UnresolvedError(f"'{said}' leaves no time for the motion: the time must stay above 0 "
                              "(e.g. 'twice as fast', '50 % faster')")
    return factor


_NEGATED_SPEED = re.compile(r"\b(?:do not|does not|never|no need to|not)(?: need to| have to| want to)?(?: \w+)? "
                            r"(?:(?:slow|speed)(?: \w+){0,2}? (?:down|up)|(?:any )?(?:slower|faster|quicker))\b")


def _negated_speed(c: Clause) -> Clause:
    """'do not slow anything down, just turn step 1': a negated change of speed is a constraint
    (keep the timing), not a wish for the change its verb names; a speed said elsewhere in the
    clause ("do not slow it down, make it faster") keeps its reading."""
    m = _NEGATED_SPEED.search(c.text)
    if m is None or c.scale is None:
        return c
    rest = c.text[:m.start()] + " " + c.text[m.end():]
    if re.search(words.SLOWER, rest) or re.search(words.FASTER, rest):
        return c
    return replace(c, scale=None, speed_complaint=False)


_ADD_TIME = re.compile(rf"\b(?:add|adding|put|give|giving)\b(?: \w+){{0,3}}? (\d+(?:\.\d+)?) ?{SECONDS}\b"
                       r"(?: more| extra)? (?:to|onto|on|for)\b")
_TAKE_TIME = re.compile(rf"\b(?:take|taking|remove|cut|shave)\b (\d+(?:\.\d+)?) ?{SECONDS}\b "
                        r"(?:off|away|from)\b")


_GIVE_EXTRA = re.compile(r"\b(?:give|gives|giving|allow|allowing)\b(?: \w+){1,3}? (?:an?|(\d+(?:\.\d+)?)) "
                         rf"(?:extra|more|additional) {SECONDS}\b")


def _increment(c: Clause) -> Clause:
    """'add half a second to each step': an increment of each duration, not a new duration; 'give
    step 4 an extra second': the same, said with a double object."""
    g = _GIVE_EXTRA.search(c.text)
    if g is not None and c.delta_s is None:
        return replace(c, delta_s=float(g.group(1) or 1), duration_s=None)
    m = _ADD_TIME.search(c.text)
    if m is not None and re.match(r"giv\w* (?!.*\b(?:more|extra|another)\b).*\bfor$", m.group(0)):
        m = None  # "give 3 seconds for step 2": the time it is given (before: 3 s more)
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


_SAID_FACTOR = re.compile(r"\d+(?:\.\d+)? ?(?:%|percent|times)|\b(?:half|third|quarter|twice|double|triple)\b")
_EQUATIVE = re.compile(r"\bas (long|slow|slowly|fast|quick|quickly|much|far) as (?:the )?step (\d+)\b")


def _equative(c: Clause) -> Clause:
    """'take as long as step 2', 'tilt as much as step 3': the component of that step, copied."""
    if c.same_as is not None and c.same_as[0] == "duration" and c.scale is not None and (
            c.speed_complaint or not _SAID_FACTOR.search(c.text)):
        # "step 2 is too quick, it should take as long as step 1": the time is said; the complaint or bare
        # comparative is its reason, not a second change on top of it (before: 2 s, then x1.5)
        return replace(c, scale=None, speed_complaint=False)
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
    and asks for the other way (faster), like 'too slow' (where no duration is said for the steps
    named: "step 5 is quite slow, make it 1.2 s" sets 1.2 s)."""
    m = _INTENSIFIED.search(c.text)
    if m is None or (c.duration_s is not None and c.steps) or (c.same_as is not None and c.same_as[0] == "duration") \
            or re.search(
            r"\b(?:make|go|move|do|should|be|more|less)\b[^,]*$", c.text[:m.start()]):
        return c
    return replace(c, scale=round(1 / 1.5, 3) if m.group(1) == "slow" else 1.5, speed_complaint=True)


_DEEPER = re.compile(r"\b(?:tilt\w*|tip\w*|lean\w*|incline\w*|go|goes|pour\w*)(?: \w+){0,4}? (?:further|farther|more|"
                     r"deeper|steeper|not (?:far|deep|steep) enough|too (?:shallow|little))\b|"
                     r"\b(?:further|farther|deeper|steeper|more) (?:tilt\w*|inclin\w*)\b|"
                     r"\b(?:a (?:bit|little|lot) |much |slightly )?(?:deeper|steeper)\b(?! than)")


_SHALLOWER = re.compile(r"\b(?:tilt\w*|tip\w*|lean\w*|incline\w*)(?: \w+){0,4}? (?:less|not as (?:far|much)|"
                        r"shallower|(?:too|so) (?:steep|steeply|far|hard|much|deep|deeply))\b(?! water| liquid)|"
                        r"\b(?:less (?:steep|deep)|shallower|flatter)\b(?! than)")
"""A tilt said less deep; a named pouring step "less steep", "shallower" or "flatter" said alone is too."""


def _deeper(c: Clause, s: PlanState) -> Clause:
    """'tilt step 3 further', 'the second tilt should go further': a named pouring pose tilted by
    the pouring module's default step more, in the plan's pouring direction; 'tilt step 3 a bit
    less' by that step less (towards upright)."""
    if not c.steps or c.angle is not None or not pouring.is_pouring(s.labels):
        return c
    m = _DEEPER.search(c.text)
    if m is None:
        m = _SHALLOWER.search(c.text)
        if m is None:
            return c
        strength = words.strength(f" {c.text} ", m.start() + len(m.group(0)) - len(m.group(0).split()[-1]) + 1)
        step = pouring.STEP_DEG[strength] if strength != "normal" else pouring.STEP_DEG["slight"]
        return replace(c, angle=Angle(-step * pouring.pour_sign(s.labels), True, "tilting"))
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
