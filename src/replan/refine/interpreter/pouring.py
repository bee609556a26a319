"""Task knowledge for pouring: how much the person wants, and how the plan gives it.

Amount. Each cue of a clause has a sign (+1 more water, -1 less): comparatives ("more", "less",
"smaller", "extra") take the sign of what they qualify, and the words for the empty part of the
glass ("room", "space", "gap") count backwards, so "less space" is more water and "leave some
room" is less. A negation ("not", "without", "do not") flips the cues after it up to a contrast
("but", "rather"); complaints ("too much", "too full", "overflow", "not enough") carry their own
sign and do not flip, so "not too full" is still less. "Empty the jug" / "all the water" is a
mode of its own.

Plan. The pouring poses are the target poses tilted by at least ``MIN_POUR_DEG``; the deepest one
has the greatest inclination. The water only leaves the jug beyond its *onset* tilt, computed from
the catalog (the jug's inner cylinder, its fill and its spout lip). The demonstrated deepest tilt is
the one known to land the stream in the glass: tilting further makes the stream faster and longer,
so more water is poured by pouring *longer* there, not by tilting further.

- Less: if the pouring was repeated, drop the last repetition; with time words ("shorter", "stop
  sooner"), shorten the moves into and out of the deepest pose; else cap every inclination between
  the onset and the deepest tilt (halfway; 60% of the way for "a bit less", 30% for "much less").
- More: with "again" / "twice" / "repeat", repeat the pouring poses and the tilt back; when the
  person asks to tilt further ("tilt more"), add a pose 30° deeper (at most 135°) after the deepest;
  else hold the deepest pose (0.5 s a bit more, 0.8 s more, 1.25 s much more or a full glass).
- Empty: if the jug holds more than the glass can take (catalog volumes), pour until the glass is
  full (hold 1.25 s) and say so; else tilt to 135° and hold it 3 s.

The hold times were chosen by running the plans in the digital twin (docs/interpreter.md).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Literal

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import ObjectSpec, pour_onset_deg

from ..edits import Delete, EditOp, Insert, RepeatNodes, SetDuration, SetLabel
from . import repetition, words
from .families import TaskFamily
from .stepnames import STEP_LIST
from .units import SECONDS

if TYPE_CHECKING:
    from .grammar import Clause

MIN_POUR_DEG = 30
MAX_TILT_DEG = 135
STEP_DEG = {"slight": 15, "normal": 30, "strong": 45}
LESS_FRACTION = {"slight": 0.6, "normal": 0.5, "strong": 0.3}
"""Less: the new greatest tilt, as a fraction of the way from the onset tilt to the old one."""
HOLD_S = {"slight": 0.5, "normal": 0.8, "strong": 1.25}
FILL_HOLD_S = 1.25

Amount = Literal["less", "more", "empty"]
VOLUME_UNITS_ML = {"ml": 1.0, "mls": 1.0, "mil": 1.0, "mils": 1.0, "mills": 1.0, "millilitre": 1.0, "millilitres": 1.0,
                   "milliliter": 1.0, "milliliters": 1.0,
                   "cl": 10.0, "centilitre": 10.0, "centilitres": 10.0, "centiliter": 10.0, "centiliters": 10.0,
                   "dl": 100.0, "decilitre": 100.0, "decilitres": 100.0, "deciliter": 100.0, "deciliters": 100.0,
                   "l": 1000.0, "litre": 1000.0, "litres": 1000.0, "liter": 1000.0, "liters": 1000.0,
                   "oz": 29.5735, "ounce": 29.5735, "ounces": 29.5735, "fl oz": 29.5735}
"""Volume units a measured amount may be said in, with their size in millilitres (the reader's
vocabulary: a request that names one is not refused as naming an unknown thing)."""

_INVERSE = r"(?:room|space|gap|air|margin|headroom|empty space)"
_NOT_AMOUNT = (r"(?:slowly|quickly|gently|carefully|softly|smoothly|precisely|compliant|stiff|rigid|firmly|"
               r"steadily|accurately|to the (?:left|right)|left|right|often|frequently)")
_PARTIAL = r"(?:half|a third|a quarter|2 thirds|3 quarters|partly|partially|part|a bit|a little)"
_STATE = (rf"\b(?:is|are|was|were|looks|seems|ends up|gets|comes out|remains|stays)(?: \w+)? {_PARTIAL} "
          r"(?:full|filled)\b")
"""A copular description of the poured result with a partial amount ("the glass is half full")."""
_DENIED_COMPLAINT = (r"\b(?:is|are|was|were|'s|s|its|looks|seems|gets)(?: really| just| actually)? (?:not|never) "
                     r"(?:\w+ ){0,2}?(?:too (?:full|much)|overflowing|spilling)\b|\b(?:isn't|aren't|wasn't) "
                     r"(?:\w+ ){0,2}?too (?:full|much)\b")
"""A complaint of too much said as denied ("it is not too full", "it's really not too much water at all"):
a description that the amount is fine, not a wish for less; with a wish ("make sure it is not too
full", "it should not be too full") the negated complaint is a bound, read as less."""
_WISH = (r"\b(?:should|must|make sure|ensure|want|wanted|need|needs|has to|have to|careful|let|keep|do not|"
         r"never|please|could|would|can)\b")
_FOCUS = rf"\b(?:only|just|barely|merely|hardly|not even) {_PARTIAL} (?:full|filled)\b"
"""A restrictive focus particle on a partial amount makes a description a complaint that it is too
little ("the glass is only half full": pour more)."""
_DEGREE_OF = (r"(?!(?:water|liquid|drink|please|of|into|in|than|for|to|now|and|but|then|so|this|that|it|"
              r"time|times|full|fuller|filled|pour|pouring|poured|comes|come|flows?|out|room|space|gap|air|margin|"
              r"headroom|empty|sips?|splash|drops?|amount|quantity|volume|portion|serving|helping|glassful|bit|lot|"
              r"seconds?|secs?|minutes?|mins?)\b)"
              r"[a-z]{3,}\b")
"""'More' before an adjective or adverb is its degree ("more natural", "more elegant"), not more water."""
_NOT_DEG = r"(?<!deg )(?<!degrees )(?<!°)(?<!° )"
"""'25 deg less', '10 degrees more': a tilt difference, not an amount of water."""
_POSE_NOUN = r"(?:tilt|tilts|pose|poses|point|points|step|steps|position|positions|waypoint|waypoints|stop|stage|one)\b"
"""'The halfway tilt', 'the halfway point': "halfway" before a pose names that pose (a step), not half a glass."""
_FLIPPABLE: list[tuple[str, int]] = [
    (rf"{_NOT_DEG}\b(?:more(?! {_DEGREE_OF})|extra|additional|bigger|larger|greater|increased?|a lot of|lots of|"
     rf"plenty of|"
     rf"a larger|a bigger|double)\b(?! {_NOT_AMOUNT})(?P<inv>(?: \w+){{0,2}} {_INVERSE})?", +1),
    (rf"{_NOT_DEG}\b(?:less|fewer|smaller|reduced?|decreased?|limit(?:ed)?|cut down|minimal|minimum)\b"
     rf"(?! {_NOT_AMOUNT})(?P<inv>(?: \w+){{0,2}} {_INVERSE})?", -1),
    (r"\b(?:thirsty|parched|dying of thirst|need(?:s)? (?:a )?(?:drink|water)|keep pouring|continue pouring|"
     r"pour(?:ing)? (?:for )?longer|longer|(?<!\d )more time(?!s)|"
     r"pour (?:\w+ )?(?:again|a second time|a 2nd time|twice))\b", +1),
    (rf"\b(?:leave|keep|save|need|want|with)(?: \w+){{0,3}} {_INVERSE}\b|"
     rf"\bhalf(?:way(?! {_POSE_NOUN})| full| a glass)?\b|"
     r"\bpartially\b|\bpartly\b|\bstop (?:\w+ ){0,2}?(?:before|earlier|sooner|early)\b|\bshorter\b|\bless time\b"
     r"|\bstop (?:\w+ ){0,3}?(?:when|once|as soon as)\b", -1),
    (r"\b(?:short|brief|quick|small|little|tiny|light|modest)(?: \w+)? (?:pour|pouring|amount|serving|portion|"
     r"helping|splash)\b", -1),
    (r"\b(?:long|big|large|generous|huge|hearty|proper)(?: \w+)? (?:pour|pouring|amount|serving|portion|"
     r"helping)\b", +1),
]
_GRADED_MOTION = (r"\b(?:move|moves|moving|shift|shifts|nudge|slide|push|pull|change|changes|adjust|tweak|alter|"
                  r"modify|raise|lift|lower|turn|rotate|twist|correct|fix)(?: \w+){0,3} $")
"""'Move it a bit', 'change step 2 a little': "a bit" right after a verb of change and its object grades
that change (which the sentence leaves open), not an amount of water."""
_WHOLE_NOT = (r"(?! (?:cycle|motion|movement|pour|pouring|sequence|thing|trajectory|run|process|routine|program|"
              r"plan|task|time|duration|length|speed|tilt|turn|rotation|circle|round)\b)")
"""'The full cycle', 'the full motion': "full" of a motion is its whole, not a full glass."""
_WEAK: list[tuple[str, int]] = [
    (rf"\b(?:fill|fills|filled|filling|fuller|full{_WHOLE_NOT}|top (?:it |the glass )?up|to the brim|to the top|brim|"
     r"all the way(?: up)?|up to the top|to the max|completely|generous(?:ly)?)\b", +1),
]
"""Fill words name the action ("fill the glass with less water"): they decide only when no
comparative or complaint does."""
_FIXED: list[tuple[str, int]] = [
    (r"\b(?:too much(?! (?:trouble|bother|hassle|to ask))|too full|so much|that much|overflow\w*|"
     r"overfill\w*|spill\w*|flood\w*|over the top|(?:run|runs|running|ran) over|(?:brims|brimming) over|"
     r"all over (?:the |my |your )?(?:table|place))\b", -1),
    (_FOCUS, +1),
    (r"\b(?:too little|too empty|not enough|barely|(?:hardly|scarcely|barely) (?:a|any|anything)|almost nothing|"
     r"next to nothing|(?:only|just) a (?:drop|splash|sip|dribble|trickle) in (?:the|my|your) \w+|almost empty|"
     r"half empty|"
     r"still empty|is empty|(?:this|so|that) empty|(?:this|so|that) little|"
     r"nearly empty|insufficient)\b", +1),
    (r"\b(?:tilt\w*|tip\w*|lean\w*|incline\w*) (?:\w+ ){0,2}?(?:too|so|that) (?:far|much|deep|steep)\b", -1),
    (r"\b(?:fill\w*|full|water|level) (?:\w+ ){0,2}?too high\b|\b(?:no|not (?:any|enough)) (?:more )?"
     r"(?:room|space|headroom|gap|margin)\b", -1),
    (r"\b(?:never|not|does not|do not|did not) (?:\w+ ){0,3}?(?:far|deep|long|much|full|high) enough\b"
     r"|\b(?:still|some|lots of|a lot of|too much) water (?:is )?(?:left|remaining|"
     r"in the (?!glass|cup|mug|tumbler)\w+)\b", +1),
]
_SMALL = (r"(?<!down )(?<!up )(?<!back )(?<!off )"
          r"\b(?:a little|a bit|a splash|a drop|a sip|a small amount|just a little|only a little|a dash|a mouthful|"
          r"a gulp|a swallow|a dribble|a trickle)\b"
          r"(?! (?:more|less|slower|faster|quicker|gentler|softer|harder|further|farther|longer|shorter|higher|"
          r"lower|deeper|steeper|\w+ly|slow|fast|quick|too|"
          r"(?!(?:water|liquid|please|pls|only|now|then|extra|of|earlier|sooner)\b)[a-z]+(?= *(?:[,.;!?]|$))|"
          r"(?!(?:water|liter|pitcher|container|beer|cider|other|paper|never|over|under|after|earlier)\b)[a-z]{3,}er)\b)")
"""A small amount of water; "a bit" before a comparative or an adverb is its degree ("a bit slower",
"a bit more gently"), not an amount, and so before a last word of its clause ("the timing is a bit
meh, ...") and after the particle of a phrasal verb ("slow it down a bit"), which it grades."""
_EMPTY = (r"\bempty (?:the |your |this |that |my )?(?:{obj}|whole|entire|it|container|pitcher|bottle)\b|"
          r"(?<!run )(?<!do )(?<!redo )(?<!repeat )(?<!perform )(?<!execute )(?<!play )"
          r"\b(?:all|every drop|everything|the whole|the entire|the rest|whatever is left) (?:of )?(?:the |your )?"
          r"(?:water|liquid|content|contents|{obj}|it)\b|\bpour (?:it |out )?(?:all|everything|every drop)\b|"
          r"\buntil (?:the {obj}|it) is empty\b|\bfinish (?:the |all the )?(?:water|{obj})\b|\bempty it\b")
_NEGATOR = r"\b(?:not|no|never|without|nor|hardly)\b"
_CONTRAST = r"\b(?:but|rather|instead|however|although|though|yet|while)\b|,"
_TIME = (r"\b(?:longer|shorter|keep pouring|continue pouring|(?<!\d )more time(?!s)|less time|stop|sooner|"
         r"earlier|hold|"
         r"holding|wait|seconds?|secs?)\b")
_REPEAT = (r"\b(?:again|1 more time|another|a 2nd|a second|twice|2 times|repeat\w*|1 more pour|second pour|"
           r"1 more round|\d+ more (?:times|pours|rounds)|[3-9] times|thrice)\b")
_TILT_MORE = (r"\b(?:tilt\w*|incline\w*|inclination|tip\w*|angle)(?: \w+){0,3} (?:more|further|deeper|lower|"
              r"steeper|higher)\b|\b(?:more|further|deeper|steeper|bigger|larger) (?:tilt\w*|inclin\w*|angle)\b")
_HOLD = (r"\b(?:hold|holding|keep (?:it |the \w+ )?(?:tilted|there|pouring there)|stay (?:tilted|there)|"
         rf"pause|linger)\b(?: \w+){{0,4}}? \d+(?:\.\d+)? ?{SECONDS}\b")
"""A hold said with its time: the deepest tilt is held that long."""
_GOAL_FULL = (r"\buntil (?:\w+ ){0,4}?(?:(?:nearly|almost|just about|close to|about to|just before) )?"
              r"(?:full|fuller|overflow\w*|brim\w*|the top|the brim|spill\w*|flood\w*)\b"
              r"|\buntil (?:\w+ ){0,3}?(?:no (?:more )?(?:room|space)|(?:can not|cannot|will not) (?:hold|take|fit) "
              r"(?:any )?more)\b")
"""Pouring *until* the glass is (nearly) full or overflowing, or until there is no more room in it:
the goal of more water, not a complaint ("no room" alone is one: less)."""
_FULL = (rf"\b(?:full{_WHOLE_NOT}|fill it up|fill up|filled up|to the brim|to the top|brim|top it up|top up|"
         r"completely)\b")


@dataclass(frozen=True)
class AmountRequest:
    amount: Amount
    strength: str
    mode: Literal["angle", "time", "repeat", "tilt"]
    hold_s: float | None = None
    """A hold time the person said ("hold it 2 more seconds")."""
    limit: bool = False
    """Only a negated full/overflow word ("but do not overflow it"): a bound on an amount asked
    elsewhere in the request, not an amount of its own."""
    again: int = 1
    """For ``repeat``: how many more times the pour runs ("2 more times": 2, "3 times": 2)."""
    open_ended: bool = False
    """Pouring on until a signal the plan cannot sense ("until I tell you to stop", "forever"):
    nothing is changed and the person is asked for an amount."""
    until: bool = False
    """Emptying said as an event to pour until ("keep tilting until the jug is empty"): the plan
    cannot sense it, so it is asked about when the jug holds more than the glass."""


_VOLUME = (r"\b\d+(?:\.\d+)? ?(?:ml|millilit\w*|cl|centilit\w*|dl|l|lit(?:er|re)s?|oz|ounces?|cups?)\b"
           r"|\b(?:half|a third|a quarter|a 3nd|a 4nd|2 thirds|two thirds|3 quarters|1/2|1/3|1/4)(?: of)? "
           r"(?:a |the |my |your )?(?:glass|cup|glassful|jug)\b"
           r"|\b(?:a |about a |around a |roughly a |some )?(?:third|quarter|3nd|4nd|1/3|1/4) (?:less|more)\b"
           r"|\b\d+(?:\.\d+)? ?(?:%|percent|per cent)(?= (?:less|more|fewer|full|of (?:a |the )?(?:glass|cup|jug))\b)")


def measured_amount(text: str) -> str | None:
    """A measured amount ("100 ml", "half a glass", "a third less"), which the plan cannot give yet:
    it knows how far and how long the jug tilts, not the volume that flows."""
    m = re.search(_VOLUME, f" {text} ")
    return m.group(0).strip() if m else None


_KEEP_ANGLES = re.compile(r"(?:^|,? ?(?:and |but )?)\b(?:(?:leave|keep) (?:the |all the |its |your )?(?:angles?|tilts?|"
                         r"tilting|inclinations?)(?: \w+){0,2}? (?:alone|as (?:they are|it is|is)|unchanged|the same)|"
                         r"(?:do not|never|without) (?:change|changing|touch|touching) (?:the |any )?(?:angles?|tilts?|"
                         r"tilting|inclinations?))\b,?")


_KEEP_STEPS = re.compile(_KEEP_ANGLES.pattern.replace("(?:angles?|tilts?|", f"(?:{STEP_LIST}|"))
"""The same wish after the tilts were resolved to their steps ("keep the tilts as they are" read as
"keep steps 2, 3 as they are")."""


def angles_kept(normal: str, said: str | None = None) -> tuple[str, bool]:
    """``normal`` without a wish to keep the angles as they are ("leave the angles alone", "do not
    change the tilt"), and whether it was there: the amount is then changed by time only. ``said``:
    the request before its step descriptions were resolved, where the wish names the tilts."""
    out, n = _KEEP_ANGLES.subn(" ", normal)
    if not n and said is not None and _KEEP_ANGLES.search(said):
        out, n = _KEEP_STEPS.subn(" ", normal)
    return (re.sub(r"\s+", " ", out).strip(" ,"), True) if n else (normal, False)


_BARE_ANGLE = re.compile(r"(?:(?<=\d )|(?<![\w.-]))- ?(\d+)\b(?!\.\d| ?(?:deg|degrees?|°|s|secs?|seconds?|ml|"
                         r"millilit\w*|cl|dl|l|%|percent|times?|steps?|mm|cm|m)\b)")
_ONSET_GOAL = re.compile(r"\b(?:keep |continue |go on )?(?:tilt|tip|lean|inclin)\w*(?P<obj> (?:the|your|my) \w+| it|"
                         r" step \d+)?"
                         r"(?: (?:bit by bit|little by little|slowly|gradually|gently|carefully))? until (?:the )?"
                         r"(?:water|liquid|it|stream)(?: just)? (?:starts?|begins?)(?: to)? (?:run|flow|pour|come|"
                         r"drip|trickle)\w*(?: out)?\b")


FLOW_TOO_FAST = re.compile(
    r"\b(?:it is|it|the (?:jug|robot|arm) is) pouring (?:way |much |far |a bit |a little )?too (?:fast|quickly|quick|"
    r"hard|much at once)\b"
    r"|\bthe (?:water|stream|flow|liquid|pour) (?:comes out |flows |pours |runs |is coming out |is )?"
    r"(?:way |much |far |a bit |a little )?too (?:fast|quickly|quick|strong|hard|much at once)\b"
    r"|\bthe (?:water|stream|liquid) (?:gushes|splashes|spurts|shoots|blasts|sloshes|bursts)(?: out)?\b"
    r"|\b(?:it|the (?:jug|robot|arm)) (?:pours|dumps|tips|empties|throws|chucks|tosses|sloshes|spills|lets)"
    r"(?: (?:the (?:water|liquid|drink|contents?)|it|everything|all of it|the lot))?(?: out| go)? (?:way |much |far |"
    r"a bit |a little )?too (?:fast|quickly|quick|hard|much at once|suddenly|abruptly)\b")
"""A complaint about the stream ("it is pouring too fast", "the water gushes out"): the flow, which
runs while the jug tilts into its deepest pose; it names that step, not the whole motion (a speed
said of the approach or the way back does not change the stream)."""
_NO_FLOW = re.compile(r"\b(?:nothing|no water|no liquid|hardly anything|barely anything|not a drop|not much)"
                      r"(?: at all)? (?:comes?|flows?|pours?|runs?|gets|is coming|is pouring|drips?)(?: out)?"
                      r"(?: at all)? (?:at|in|during|on|with|from) step (?P<step>\d+)\b")
"""A pose that pours nothing ("nothing comes out at step 2"): it is tilted less than the pour onset."""
_BARELY = re.compile(r",? ?\b(?:it|the (?:robot|arm)|you) (?:barely|hardly|only just|only slightly|does not|do not) "
                     r"(?:tips?|tilts?|leans?|inclines?)(?: (?:the \w+|it))?(?: (?:at all|enough|there))?\b")


def angle_words(normal: str, labels: list[SemanticLabel], jug: ObjectSpec) -> tuple[str, tuple[str, ...]]:
    """``normal`` with the tilts a pouring request names without degrees said in degrees, and what
    was read: a negative number alone is a tilt ("make step 3 minus 80": the pouring direction is a
    negative tilt, and no duration or count is negative); tilting "until the water starts to run"
    is tilting just past the jug's pour onset (the catalog's, ``pour_onset_deg`` + 2.5°)."""
    read: list[str] = []
    out = normal
    if is_pouring(labels) and not re.search(r"\b(?:deg|degrees?)\b|°", out):
        def bare(m: re.Match[str]) -> str:
            if out[:m.start()].rstrip()[-1:].isdigit() and int(m.group(1)) <= len(labels):
                return m.group(0)  # "steps 2 - 4": a range
            read.append(f"read '{m.group(0).strip()}' as -{m.group(1)}°")
            return f"-{m.group(1)} deg"

        out = _BARE_ANGLE.sub(bare, out)
    dry = _NO_FLOW.search(out)
    if dry and is_pouring(labels) and 1 <= int(dry.group("step")) <= len(labels) and \
            abs(labels[int(dry.group("step")) - 1].angle_deg) < pour_onset_deg(jug):
        # "nothing comes out at step 2 (, it barely tips the jug)": step 2 should tilt until the water flows
        read.append(f"read '{dry.group(0)}' as: step {dry.group('step')} tilts less than the water's onset")
        out = _BARELY.sub(" ", out[:dry.start()] + f"tilt step {dry.group('step')} until the water starts to flow"
                          + out[dry.end():])
        out = re.sub(r"\s+", " ", out).strip(" ,")
    goal = _ONSET_GOAL.search(out)
    named = {int(k) for k in re.findall(r"\bstep (\d+)\b", out)}
    if goal and len(named) == 1 and 1 <= min(named) <= len(labels) and \
            abs(labels[min(named) - 1].angle_deg) >= pour_onset_deg(jug):
        goal = None  # the step already pours: "until the water starts" does not say what to change
    if goal and is_pouring(labels):
        angle = pour_sign(labels) * math.ceil(pour_onset_deg(jug) + 2.5)
        read.append(f"read '{goal.group(0)}' as tilting to {angle}° (the water starts to flow at about "
                    f"{pour_onset_deg(jug):.0f}°)")
        step = goal.group("obj") if (goal.group("obj") or "").startswith(" step") else ""
        out = out[:goal.start()] + f"tilt{step} to {angle} deg" + out[goal.end():]
    return out, tuple(read)


_OPEN_ENDED = (r"\b(?:until|till|til) (?:i|we|you|someone|somebody|the user) (?:\w+ )?(?:tell|tells|say|says|signal|"
               r"shout|ask|call|"
               r"give|press|stop|interrupt)\w*\b|\buntil (?:told|further notice|i say so)\b|\b(?:"
               r"(?<!take )(?<!takes )(?<!took )(?<!taking )(?<!lasts )(?<!last )(?<!on )forever|"
               r"indefinitely|endlessly|non ?stop|without (?:ever )?stopping|without end|over and over)\b")
"""An open-ended repetition: until a signal nobody gives the plan (it cannot listen while it runs),
or without an end ("it takes forever", "goes on forever" complain of the time instead)."""
_TAKE_TIME = (r"\b(?:take|takes|taking|took|spend|spends|spending|spent)\b(?: (?:a little|a bit|a lot|much|some|"
              r"your|its|slightly|way|even))? (?:more|less) time\b")
"""Taking (or spending) more or less time over a motion says its speed, not the amount poured."""


def read_amount(text: str, manipulated: str) -> AmountRequest | None:
    """What a clause asks of the poured amount, or None when it says nothing about it."""
    s = re.sub(_TAKE_TIME, " ", f" {text} ")  # "take more time over the pour": the manner (slower), not water
    s = re.sub(rf"\b(?:{words.TIME_HALVED}|{words.TIME_DOUBLED})\b", " ", s)  # "cut every duration in half": speed
    obj = re.escape(manipulated)
    if re.search(_OPEN_ENDED, s):
        return AmountRequest("more", "normal", "repeat", open_ended=True)
    empty = re.search(_EMPTY.format(obj=obj), s)
    if empty:
        return AmountRequest("empty", "normal", "angle", until=empty.group(0).startswith("until"))
    goal = re.search(_GOAL_FULL, s)
    if goal and not re.search(r"\b(?:half|quarter|third)\b", s) and \
            not re.search(r"\b(?:not|never)\b", s[:goal.start()]):  # a negator after the goal is its bound
        return AmountRequest("more", "strong", "angle")  # "until it is nearly overflowing": a goal, not a limit
    if re.search(_STATE, s) and not re.search(_FOCUS, s):
        return None  # "the glass is half full": a description of the result, neither wish nor complaint
    if re.search(_DENIED_COMPLAINT, s) and not re.search(_WISH, s):
        return None  # "it is not too full": a complaint denied, no wish for less (nor for more)
    s = re.sub(r"\bany ?more(?= *(?:[,.;!?]|$))", " ", s)  # "no room any more": a time adverb, not more water
    negations = [m.start() for m in re.finditer(_NEGATOR, s)]
    contrasts = [m.start() for m in re.finditer(_CONTRAST, s)]

    def negated(at: int) -> bool:
        last = max((n for n in negations if n < at), default=None)
        return last is not None and not any(last < c < at for c in contrasts)

    total, strong_at = 0, None
    consumed: list[tuple[int, int]] = []
    if re.search(_HOLD, s) and not negations:  # "hold the pour for 3 seconds": longer at the deepest tilt
        return AmountRequest("more", "normal", "time")
    for pattern, sign in _FIXED:
        for m in re.finditer(pattern, s):
            total += sign
            consumed.append(m.span())
    # a negator inside a fixed construction ("not full enough", "no room") is used up by it: it does
    # not reach on to a later cue ("not full enough, add a bit more water": more)
    fixed = list(consumed)
    negations = [n for n in negations if not any(a <= n < b for a, b in fixed)]
    fixed_total = total
    for cues in (_FLIPPABLE, _WEAK):
        if cues is _WEAK and total != 0:
            break
        for pattern, sign in cues:
            for m in re.finditer(pattern, s):
                if any(a < m.end() and m.start() < b for a, b in consumed):
                    continue
                consumed.append(m.span())
                value = sign * (-1 if "inv" in m.groupdict() and m.group("inv") else 1)
                total += -value if negated(m.start()) else value
                strong_at = m.start() if strong_at is None else strong_at
    if total == 0 and not negations and any(not re.search(_GRADED_MOTION, s[:m.start()])
                                            for m in re.finditer(_SMALL, s)):
        total = -1
    if total == 0:
        return None
    strength = words.strength(s, strong_at) if strong_at is not None else "normal"
    mode: Literal["angle", "time", "repeat", "tilt"] = "angle"
    again = 1
    repeat = re.search(_REPEAT, s)
    if repeat and repeat.group(0) == "again" and re.search(r"\b(?:never|not|no)\b[^,]*\bagain\b", s):
        repeat = None  # "never leave it that empty again": not again in the future, no second pour
    if total > 0 and repeat:
        mode = "repeat"
        more = re.search(r"\b(\d+) more (?:times|pours|rounds)\b", s)
        total_runs = re.search(r"\b([3-9]) times\b", s)
        again = int(more.group(1)) if more else int(total_runs.group(1)) - 1 if total_runs else \
            2 if "thrice" in s else 1
    elif re.search(_TIME, s):
        mode = "time"
    elif total > 0 and re.search(_TILT_MORE, s):
        mode = "tilt"
    if total > 0 and not negations and any(not any(a <= m.start() < b for a, b in fixed)
                                           for m in re.finditer(_FULL, s)):
        strength = "strong"
    limit = bool(negations) and total < 0 and re.search(
        r"\b(?:overflow\w*|overfill\w*|spill\w*|brim|the top|full|flood\w*|all over|(?:run|runs|running|ran) over)\b",
        s) is not None and \
        not re.search(
        r"\b(?:less|fewer|smaller|more|lower)\b", s)
    if limit and total == fixed_total and any(
            not negated(m.start()) and not any(a < m.end() and m.start() < b for a, b in fixed)
            for pattern, _ in _WEAK for m in re.finditer(pattern, s)):
        # "brim-full please, just not overflowing": the fill word is the amount, the negated
        # overflow its bound (the twin keeps the pour within the glass)
        return AmountRequest("more", "strong", mode if mode != "repeat" else "angle")
    return AmountRequest("more" if total > 0 else "less", strength, mode, limit=limit, again=again)


_TILT_SUBJECT = re.compile(r"\b(?:tilt\w*|tip\w*|lean\w*|inclin\w*|angle\w*|pour\w*)\b|-?\d+(?:\.\d+)? deg\b")
_OTHER_BELOW = re.compile(r"\b(?:below|under|beneath|underneath|lower than|down into|inside)\b")


def deeper_tilt(c: Clause, labels: list[SemanticLabel]) -> Clause:
    """'the first tilt a bit deeper, say -50 deg': in a pouring plan, "deeper" said of a tilt (a tilt
    word or an angle in the clause, no other word for below) is the tilt's depth, not the height:
    the vertical it was read as is dropped, and the tilt reading (an angle said, or a step further)
    decides."""
    if c.vertical != "below" or not is_pouring(labels) or not re.search(r"\bdeeper\b", c.text) or \
            _OTHER_BELOW.search(c.text) or not _TILT_SUBJECT.search(c.text):
        return c
    return replace(c, vertical=None)


# ----------------------------------------------------------------------------- plan


FURTHER_ALONE = re.compile(
    r"^(?:(?:please|can you|could you|could it|can it|just|maybe|and|so|then|ok|okay) )*(?:tilt|tip|lean|incline)\w* "
    r"(?:(?:the jug|the pitcher|the jar|it|the thing) )?(?:(?:a little bit|a little|a bit|a tad|slightly|somewhat|"
    r"just a bit|a lot|much|way|a fair bit|quite a bit|a good bit) )?(?:further|farther|deeper|steeper|more)"
    r"(?: (?:please|now|than that|than before))*$")
"""'tilt the jug a little further', 'tip it further', 'tip the jug a bit more' with no step and nothing else said:
the pour's deepest tilt, further (before: not understood, asked; "a bit more" held the tilt longer, "more"
inserted a deeper pose after it). "Tilt more" inside a wish about water ("the glass is not full, tilt more") is
the amount reader's (more water)."""


def deepest(labels: list[SemanticLabel]) -> list[int]:
    """The pouring poses (1-based) with the largest tilt: the pour itself."""
    tilts = [i for phase in phases(labels) for i in phase]
    if not tilts:
        return []
    most = max(abs(labels[i - 1].angle_deg) for i in tilts)
    return [i for i in tilts if abs(labels[i - 1].angle_deg) == most]


def pour_sign(labels: list[SemanticLabel]) -> int:
    tilts = [l.angle_deg for l in labels if l.axis == "tilting" and abs(l.angle_deg) >= MIN_POUR_DEG]
    return -1 if sum(tilts) < 0 else 1


def phases(labels: list[SemanticLabel]) -> list[list[int]]:
    """Runs of consecutive pouring poses (1-based indices)."""
    out: list[list[int]] = []
    for i, l in enumerate(labels, start=1):
        if l.axis == "tilting" and abs(l.angle_deg) >= MIN_POUR_DEG:
            if out and out[-1][-1] == i - 1:
                out[-1].append(i)
            else:
                out.append([i])
    return out


def is_pouring(labels: list[SemanticLabel]) -> bool:
    return bool(phases(labels))


def plan_amount(req: AmountRequest, labels: list[SemanticLabel], node: int, jug: ObjectSpec,
                glass: ObjectSpec, tree: BehaviorTree | None = None) -> tuple[list[EditOp], str]:
    """The edits for an amount request and the strategy in words (empty edits: say why).
    ``tree`` (the plan) tells whether the pouring already runs in a ``Repeat``."""
    ph = phases(labels)
    if not ph:
        return [], "the plan has no pouring (tilted) target pose"
    sign = pour_sign(labels)
    last = ph[-1]
    deepest = max(last, key=lambda i: (abs(labels[i - 1].angle_deg), i))
    top = abs(labels[deepest - 1].angle_deg)
    d = labels[deepest - 1]
    n = len(labels)

    def hold(seconds: float, why: str) -> tuple[list[EditOp], str]:
        return [Insert(node=node, position=deepest + 1, labels=[d.to_text()], durations_s=[seconds])], why

    if req.open_ended:
        return [], (f"the plan cannot listen for a signal while it runs, and pouring on and on would overflow the "
                    f"{glass.name}: say how much to pour (e.g. 'fill the {glass.name}', 'pour twice' or 'pour about "
                    "250 ml')")
    if req.amount == "empty":
        if req.until and jug.fill_l is not None and glass.capacity_l is not None and jug.fill_l > glass.capacity_l:
            return [], (f"the {jug.name} holds {jug.fill_l:g} l but the {glass.name} only {glass.capacity_l:g} l, and "
                        f"the plan cannot sense when the {jug.name} is empty: say how much to pour (e.g. 'fill the "
                        f"{glass.name}' or 'pour about 250 ml')")
        if jug.fill_l is not None and glass.capacity_l is not None and jug.fill_l > glass.capacity_l:
            return hold(FILL_HOLD_S, f"the {jug.name} holds {jug.fill_l:g} l but the {glass.name} only "
                                     f"{glass.capacity_l:g} l: pour until the {glass.name} is full (hold the "
                                     f"{top}° tilt {FILL_HOLD_S:g} s) instead of emptying the {jug.name}")
        ops: list[EditOp] = []
        if top < MAX_TILT_DEG:
            ops.append(SetLabel(node=node, steps=[deepest], angle_deg=sign * MAX_TILT_DEG))
        label = replace(d, axis="tilting", angle_deg=sign * MAX_TILT_DEG).to_text()
        ops.append(Insert(node=node, position=deepest + 1, labels=[label], durations_s=[3.0]))
        return ops, f"pour everything: tilt step {deepest} to {sign * MAX_TILT_DEG}° and hold it 3 s"
    if req.amount == "less":
        runs = repetition.cycles(tree, node) if tree is not None else 1
        if runs > 1:
            return [RepeatNodes(node=node, times=runs - 1)], "pour less: run the pouring one time fewer"
        if len(ph) >= 2:
            returns = last[-1] < n and last[0] >= 2 and labels[last[0] - 2] == labels[last[-1]]
            steps = last + ([last[-1] + 1] if returns else [])
            return [Delete(node=node, steps=steps)], "pour less: drop the last repetition of the pouring"
        onset = pour_onset_deg(jug)
        if req.mode == "time" or top <= onset + 2:
            steps = [deepest] + ([deepest + 1] if deepest < n else [])
            return [SetDuration(node=node, steps=steps, scale=0.6)], \
                "pour less: move into and out of the deepest tilt faster (durations x0.6)"
        cap = round(onset + (top - onset) * LESS_FRACTION[req.strength])
        steps = sorted(i for p in ph for i in p if abs(labels[i - 1].angle_deg) > cap)
        return [SetLabel(node=node, steps=steps, angle_deg=sign * cap)], \
            f"pour less: tilt at most {cap}° instead of {top}° (the water starts to flow at about {onset:.0f}°)"
    if req.mode == "repeat":
        end = last[-1] + 1 if last[-1] < n and labels[last[-1]].axis == "tilting" and \
            abs(labels[last[-1]].angle_deg) < MIN_POUR_DEG else last[-1]
        whole = last[0] <= 2 and end == n  # the pour is the whole trajectory: a Repeat around it
        return [repetition.repeat(node, last[0], end, req.again, tree=tree, whole=whole)], \
            f"pour more: repeat the pouring sequence{f' {req.again} more times' if req.again > 1 else ''}"
    if req.mode == "tilt" and top < MAX_TILT_DEG:
        deeper = min(top + STEP_DEG[req.strength], MAX_TILT_DEG)
        label = replace(d, axis="tilting", angle_deg=sign * deeper).to_text()
        return [Insert(node=node, position=deepest + 1, labels=[label], durations_s=[2.0])], \
            f"pour more: tilt further, to {deeper}°, before tilting back"
    seconds = req.hold_s or HOLD_S[req.strength]
    return hold(seconds, f"pour more: hold the deepest tilt ({top}°) {seconds:g} s longer")


__all__ = ["CAN_DO", "FAMILY", "SUGGESTIONS", "VOLUME_UNITS_ML", "AmountRequest", "angle_words", "angles_kept",
           "deeper_tilt",
           "is_pouring", "measured_amount", "phases", "plan_amount", "read_amount"]

CAN_DO = ("pour more or less water", "empty the jug (as far as the glass holds)", "tilt further or less",
          "tilt back to the start", "pour slower or faster", "add, remove, move or repeat steps")
SUGGESTIONS = ("pour more water", "pour less water", "pour more slowly")
"""Requests offered when a pouring request is too vague to apply ("make it better")."""
FAMILY = TaskFamily("pouring", CAN_DO, SUGGESTIONS, lambda labels, lex: is_pouring(list(labels)), frozenset(
    "pour pours poured pouring water fill fills filled filling overflow overflows overflowing spill spills "  # noqa: SIM905
    "spilled spilling tilt tilts tilted tilting flow flows".split()))
"""A trajectory with target poses tilted by at least ``MIN_POUR_DEG``."""
