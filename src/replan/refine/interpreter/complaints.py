"""Complaints that name a symptom of the motion, not the setting to change.

"It keeps stabbing into the tray", "the jug clatters against the glass", "when it goes to the left
edge it does not even reach the tray", "it snaps back upright at the end", "it keeps twisting the
sponge back and forth, that is useless", "2 seconds for the first move is silly": a person says
what goes wrong, and a careful reader who knows the plan makes the edit that removes it. The
symptom lexicon below is typed: each ``Symptom`` has the words that say it, and one rule that turns
it into an edit from the plan's facts (which steps go below the surface, which steps are at the
place named, which steps turn, which step takes the time said). Where no fact of the plan fits the
symptom (nothing goes below, nothing turns), the complaint is not rewritten and the ordinary
reading takes it (which asks when it understands nothing).

The edit is said as an explicit request ("make steps 3 and 5 touch the tray", "make step 4
slower") that the ordinary reader then applies, and the rewrite is reported ("read ... as ...").
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum

from replan.bt import SemanticLabel
from replan.bt.payload import Vertical

from ..backend import Question
from .lexicon import IPMention, Lexicon, RegionMention
from .pouring import FLOW_TOO_FAST, pour_sign
from .units import SECONDS


class Symptom(Enum):
    """What a complaint says goes wrong with the motion."""

    PRESSING = "pressing into the surface"
    """Too deep or too hard into a surface: the steps below it should touch it (else a softer arm). A
    collision with the surface ("it bumps into the tray") is not this: it keeps its reading (above)."""
    COLLIDING = "hitting the other object"
    """The held object hits the reference object: the steps below it should stay above."""
    SHORT = "not reaching the surface"
    """Where it goes it stays above the surface: the steps at the place named should touch it."""
    ABRUPT = "too abrupt"
    """A move is too sudden: the move of the phase named (the first, the last) takes longer."""
    TWISTING = "needless turning"
    """The turning is pointless: no rotation (on the steps at the place named, else on every step)."""
    OVERLONG = "too long a move"
    """A step's own duration said with a judgement that it is too much: that step takes less."""
    SHORT_POUR = "too little poured"
    """The amount poured now, judged not enough: pour more (the amount said is the present one)."""
    HOVERING = "never down on the surface"
    """"It just floats in the air", "the sponge never even gets to the tray", with no place said, in a
    plan where no step touches or goes below the surface: the steps after the approach touch it."""
    UNWIPED = "a place left unwiped"
    """"The left edge never gets wiped" in a plan that wipes elsewhere: the steps at that place that
    stay above the surface touch it (the rest of the plan keeps its contact as it is)."""
    UNVISITED = "a place never visited"
    """A place of the surface that no step visits: where to add the visit is the person's choice (asked)."""
    FORCE = "too much force on the surface"
    """Wiping, pressing or pushing too hard: the steps below the surface touch it; with none below but
    some touching, a softer arm; with no step in contact the complaint contradicts the plan (asked)."""
    PACE_AT = "too fast or too slow at a place"
    """A speed judged at a place ("it rushes through the corners", "it crawls along the top edge"):
    the steps at that place, slower or faster; a place no step visits is asked about."""
    PACE_PHASE = "too fast or too slow at the start or the end"
    """A speed judged of the first or the last move ("the last bit is rushed", "end retract too fast",
    "it dawdles at the start"): that step slower or faster."""
    CARE = "care asked for at a place"
    """"Be careful at the corners": slower there or a softer arm (asked)."""
    DEGREE = "a degree said as too much"
    """"Too much fast", "too much strong": "too fast", "too strong" (then read as any complaint)."""
    CAUTIOUS = "too careful"
    """"It is way too careful", "overly cautious": too slow (where, or when, as said)."""
    ASKED_NEGATIVELY = "a wish asked as a negative question"
    """"Wouldn't it be better if it went slower", "couldn't it go slower": the wish, not its negation."""
    POUR_START = "abrupt when the pour starts"
    """"It jerks when it starts pouring": the moves that tilt the jug up to its deepest tilt; which of
    them starts the flow the plan does not say, so with more than one the reader asks."""
    TOO_LONG = "the whole motion takes too long"
    """"It takes so long", "it takes forever": every step faster (the poses stay)."""
    SPILLING = "liquid beside the container"
    """Water on the table or splashing about, with no amount said: too much, too fast, or not over
    the container; the plan does not say which, so the reader asks with the fixes that fit."""
    TILT_SMALL = "too little tilt"
    """"It barely tilts the jug": tilting just past the pour onset where the deepest tilt is short of
    it; where the jug already pours, the pouring reader's "pour more" stays."""


_PRESSING = re.compile(
    r"\b(?:stab|stabs|stabbing|stabbed|shove|shoves|shoving|shoved|gouge|gouges|gouging|plunge|plunges|plunging"
    r"|(?:jam|jams|jamming|ram|rams|ramming|dig|digs|digging|grind|grinds|grinding|drive|drives|driving)"
    r" (?:\w+ ){0,4}?(?:into|down)"
    r"|(?:so|too|way too|much too|really|very) deep(?:ly)?"
    r"|(?:crack|cracks|break|breaks|dent|dents|scratch|scratches|damage|damages|crush|crushes|crushing) "
    r"(?:it|the \w+))\b")
_STIFF_CAUSE = re.compile(r"\b(?:so|too|way too|much too|very|really|far too|overly) "
                          r"(?:stiff|rigid|tense|unyielding)\b")
"""Stiffness named as the cause of the damage ("the arm is so stiff it will crack the tray"): the
remedy is a softer arm, not a change of where the steps go (the damage words alone say pressing)."""
_DAMAGE = re.compile(r"(?:crack|break|dent|scratch|damage|crush)")
"""The damage words of ``_PRESSING``: said with a stiffness cause they say no depth (a word of depth,
"digging into it", keeps the pressing reading)."""
_COLLIDING = re.compile(
    r"\b(?:clatter\w*|clang\w*|clink\w*|rattl\w*|bump\w*|bang\w*|knock\w*|hit|hits|hitting|collid\w*|crash\w*"
    r"|smack\w*|scrap(?:e|es|ing)) (?:\w+ ){0,2}?(?:against|into|on|with|the)\b")
_SHORT = re.compile(
    r"\b(?:(?:does|did|is|are) not (?:even |quite |really |actually |ever )?(?:reach|reaching|get down to|"
    r"make contact with|come down to|touch|touching)|never (?:reaches|gets down to|makes contact with|touches)|"
    r"(?:stops|falls|comes up|stays) short of|misses) (?:the \w+|it)\b")
_NEVER_THERE = re.compile(r"\b(?:never|not once|does not|did not|is not) (?:even |ever )?(?:goes|go|gets|get|comes|"
                          r"come|visits|visit|reaches|reach|passes|pass)(?: (?:anywhere|even|"
                          r"over|near|close to|to|into|by|through|at|in))*\b(?!(?: \w+)? \w+ed\b)")
"""A place no step visits, said as a complaint ("it never goes anywhere near the center"). Not a
passive ("never gets touched", "never gets cleaned": a wish to wipe there, which the task reads) nor
a verb of the task ("it never wipes the center")."""
_FLOATING = re.compile(r"\b(?:float\w*|hover\w*|too high|in the air|above it)\b")
"""Staying above the surface: said with a word of pressing ("either floating over it or digging into
it") the complaint names both symptoms, and no one edit removes both."""
_WISH = re.compile(r"\b(?:make|makes|should|must|has to|have to|need to|needs to|set|add|delete|remove|move|put|"
                   r"slow (?:it |them )?down|speed (?:it |them )?up|raise|lift|lower|instead|please|can you|could you|"
                   r"would you|try|i want|i would like|i would prefer|i would rather|i prefer|i wish|let it|"
                   r"let them)\b")
"""A remedy said in the request itself: the complaint is its reason, and the ordinary reading reads the remedy."""
_ABRUPT = re.compile(r"\b(?:snap|snaps|snapping|snapped|slam|slams|slamming|slammed|whips?|whipping|jerk\w*|"
                     r"abrupt\w*|jolt\w*|yank\w*|lurch\w*|sudden\w*)\b")
_TWISTING = re.compile(r"\b(?:twist\w*|wiggl\w*|swivel\w*|rotat\w*|turn|turns|turning|spin|spins|spinning)\b")
_TWIST_COMPLAINT = re.compile(
    r"\b(?:it|the \w+|that) keeps\b|\b(?:does|did) (?:it|the \w+) keep\b"
    r"|\b(?:useless|pointless|unnecessary|senseless|annoying|no point|no need|not needed|"
    r"a waste|does nothing|achieves nothing|for nothing|for no reason|why does it)\b")
_KEEPS = re.compile(r"\b(?:keeps|(?:does|did) (?:it|the \w+) keep|useless|pointless|unnecessary|no need|"
                   r"for no reason|for nothing)\b")
_BACK_AND_FORTH = re.compile(r"\b(?:back and forth|to and fro|from side to side|around|all over the place)\b")
_SECONDS_FOR = re.compile(rf"\b(?P<s>\d+(?:\.\d+)?) (?:full |whole |entire |long )?{SECONDS} "
                          r"(?:for|on|to do|just for) (?P<what>(?:the |that |this )?[a-z0-9 ]+?)"
                          r"(?= \?| ,| \.| is\b| seems\b| feels\b| that\b| are\b|$)")
_ELLIPTIC_SECOND = re.compile(
    r"(?: ,| ;)?(?: and| but)?(?: also| the same (?:with|for)| same (?:with|for))? (?:(?P<s2>\d+(?:\.\d+)?)"
    rf"(?: {SECONDS})? (?:for|on) )?(?P<what2>(?:the )?step \d+|the (?:first|second|third|fourth|"
    r"fifth|last|next) (?:step|move|pose)) (?:as well|too|also)\b")
"""A second step with the same complaint, elliptic ("..., and 3 for step 3 as well", "step 4 too")."""
_TOO_LITTLE = re.compile(r"\b(?:too short|too quick|too fast|too brief|too little|not enough|rushed|hasty)\b")
"""A time said to be too short ("1.5 seconds for step 2 is too short"): the step slower."""
_TOO_MUCH = re.compile(r"\b(?:silly|too long|too slow|sluggish|ages|forever|waste\w*|excessive|overkill|ridiculous|"
                       r"absurd|crazy|pointless|unnecessary|way too much|too much|a lot|a drag|painful)\b")
_POURED_NOW = re.compile(r"\b(?:only|just|barely|hardly|merely) (?:\w+ ){0,3}?"
                         r"(?:half|quarter|third|\d+ ?(?:ml|percent)|full|filled|a bit|a little|some)\b")
_FILLS_ONLY = re.compile(r"\b(?:only|just|barely|hardly|merely|not even) (?:ever |really |actually )?(?:fills?|filled|"
                         r"gets?|gives?|pours?|poured|puts?|brings?) (?:\w+ ){0,4}?(?:half|halfway|a third|a quarter|"
                         r"partly|partially|part way|a bit|a little|some)\b")
"""A restrictive focus on the filling said with a partial amount ("it only fills the glass like half
way", "it just gives me a third of a glass"): the amount now, judged too little; said with a
subject (an imperative, "just fill it half way", asks for that amount)."""
_NEVER_FULL = re.compile(r"\b(?:never|not|hardly ever|rarely|seldom|is not|isn t) (?:(?!too |so |over)\w+ ){0,2}?"
                         r"(?:enough (?:full|filled)|"
                         r"(?:full|filled)(?: enough)?)\b(?! (?:to|with)\b)")
"""The glass said never to be full ("glass is never enough full for me", "the cup is not ever filled
enough"): too little poured, whatever the word order of "full enough"."""
_CARE_WISH = re.compile(r"\b(?:be|go|move|wipe|work|take it)(?: (?:more|extra|a bit more|a little more|very|really|"
                        r"super|especially))? (?:careful|carefully|cautious|cautiously)\b")
"""Care asked for at a place ("be careful at the corners", "go carefully around the corners"): slower
there, or a softer arm; the request does not say which, so the reader asks (it does not add a pose)."""
_CAUTIOUS = re.compile(r"\b(?P<degree>too|way too|far too|much too|overly|so|too much|super) "
                       r"(?:careful|cautious|timid|hesitant|tentative|hesitating|overcautious)\b")
"""Care judged too much of a motion ("it's way too careful"): it is too slow ("gentle" is of force)."""
_ASKED_NEGATIVELY = re.compile(
    r"^(?:(?:but|so|and|hmm|honestly) )?(?P<modal>would|could|should)(?: not|n t) "
    r"(?P<subject>it|that|you) (?P<rest>(?:be (?:better|nicer|good|great|smarter|wiser|easier|safer|best) (?:if|to)\b|"
    r"(?:go|be|move|pour|wipe|take|do|make|tilt|just)\b))")
"""A wish asked as a negative question ("wouldn't it be better if it went slower", "couldn't it go a
bit slower"): the negation is the question's form, not a part of the wish."""
_START_POUR = re.compile(r"\b(?:when|as|once|the moment) (?:it|the jug) (?:starts|begins|start|begin) "
                         r"(?:pouring|to pour|tilting|to tilt|tipping|to tip)\b|\b(?:pour|pouring) (?:start|starts)\b")
_NOT_ENOUGH = re.compile(r"\b(?:not enough|too little|not (?:nearly )?(?:full|filled) enough|not much|want more|"
                         r"need more|could be more|should be more)\b")
_LAST = re.compile(r"\b(?:at the end|in the end|back upright|(?:goes|comes|snaps|tilts|tips|swings|moves) back|"
                   r"on the way back|the return|the way back|the last (?:move|step|bit|part)|when it finishes|"
                   r"at the finish)\b")
_FIRST = re.compile(r"\b(?:at the (?:start|beginning)|the (?:first|1st) (?:move|step|bit|part)|step 1|"
                    r"when it starts|to start with)\b")
_MIDDLE = frozenset({"middle", "mid", "midpoint", "centre", "center", "central"})
_CENTER = "center"
_STEP_NUMBER = re.compile(r"\bstep (\d+)\b")
_SUBJECT = re.compile(r"\b(?:it|this|that|he|she|they|the \w+|robot|arm|sponge|jug|glass|cup|step \d+)\b")


_DEGREE = r"(?:so|too|way too|much too|far too|really|very|overly|a bit too|a little too|rather|super)"
_FORCE = re.compile(
    rf"\b(?:{_DEGREE} (?:hard(?! to\b)|strong|strongly|firmly|forcefully|forceful|roughly|rough|heavily|heavy-handed"
    r"|aggressively"
    r"|aggressive)"
    rf"|(?:{_DEGREE} much|a lot of|a ton of|loads of|way more) (?:pressure|force)"
    r"|(?:squash\w*|squish\w*|flatten\w*|crush(?:es|ing)? the sponge))\b")
"""Force judged too much ("it scrubs way too hard", "too much pressure", "the sponge gets squashed")."""
_THERE = re.compile(r"\bthere (?:is|s|was)\b")
"""An existential subject ("there is way too much pressure"): the complaint is said of the motion."""
_NEGATED = re.compile(r"\b(?:not|never|no|without|less|don t|do not|does not)\b(?: \w+){0,3}\s*$")
_PACE = (rf"(?P<fast>{_DEGREE} (?:fast|quick|quickly|hasty|hastily|hurried)|rush(?:es|ing|ed)?|races?|racing|zooms?|"
         r"zooming|speeds?|speeding|whizz\w*|hurry|hurries|hurrying)"
         rf"|(?P<slow>{_DEGREE} (?:slow|slowly|sluggish)|crawl|crawls|crawling|dawdle|dawdles|dawdling|"
         r"drags|dragging|creep|creeps|creeping|(?:wastes?|wasting|wasted|loses?|losing|lost) "
         r"(?:so |too |way too |a lot of |lots of |much |some )?time)")
_PACE_AT = re.compile(rf"\b(?:{_PACE}) (?:\w+ ){{0,2}}?(?:over|at|on|along|across|around|near|through|by|past|in) ")
"""A speed judged with a place after it ("it goes too fast over the top edge", "it rushes through the corners")."""
_FROM_TO = re.compile(r"\b(?:from|between|to)\b")
_ARRIVAL = re.compile(r"\b(?:when|once|as soon as|whenever|as) (?:it|the \w+) "
                      r"(?:gets|comes|goes|moves|arrives|is|reaches)"
                      r"(?: (?:to|at|near|over|onto|by))?(?= the\b)")
"""A place said as the moment it gets there ("it is in a big hurry when it gets to the right edge"):
the speed is judged at that place, as "over the right edge" (``_PACE_AT``)."""
_PLACE_PACE = re.compile(rf"^(?: (?:is|are|was|were|feels?|felt|seems?|looks?|gets?|got|always|just|really|kind of|"
                         rf"sort of|a bit|quite|still|somehow|all|way|too|much))* (?:{_PACE})\b")
_PACE_WORD = re.compile(rf"\b(?:{_PACE})\b")
"""A speed judged of a place said as its subject ("the corners feel rushed", "corners rushed", "the left
edge is way too slow"): the words after the place, up to the speed word, are copulas and adverbs."""
_PHASE_LAST = re.compile(r"\b(?:(?:at|in|towards?|by|near) (?:the )?end(?! of| up)|the (?:very )?end(?! of| up)|"
                         r"^end\b(?! of| up)|the (?:last|final) (?:move|step|bit|part|stretch|section|one|motion)|"
                         r"(?:the )?(?:retract\w*|return|way back)|"
                         r"(?:coming|going|tilting|tipping|moving|swinging) back|"
                         r"back upright|when it finishes|at the finish)\b")
_PHASE_FIRST = re.compile(r"\b(?:(?:at|in) (?:the )?(?:very )?(?:start|beginning)(?! of)|"
                          r"(?<!to )the (?:very )?(?:start|beginning)(?! of)|"
                          r"^(?:start|beginning)\b(?! of)|"
                          r"the (?:first|1st|opening|initial) (?:move|step|bit|part|stretch|"
                          r"section|one|motion)|to start with|when it (?:starts|begins) moving)\b")
"""The first or last move said as a phase of the motion ("the last bit is rushed", "end retract too
fast", "it dawdles at the start"): with a speed judgement and no step or place, that step is meant."""
_TOO_LONG = re.compile(r"(?:(?:^|, |\b(?:and|but|because|so|why does|why is) )"
                       r"(?:it|this|that|everything|the (?:robot|arm|"
                       r"whole \w+|motion|movement|pour|pouring|wiping|cleaning|task|thing|plan)) "
                       r"(?:just |really |always |still |simply )?(?:takes?|is taking|took|take) "
                       r"|^(?:is taking|takes|took) )"
                       r"(?:(?:so|too|way too|far too|much too|too much|such a) long(?: time)?|ages|forever|an age|"
                       r"an eternity)"
                       r"(?! (?:to|for|at|on|over|when|before|after|until|while|in)\b)")
"""The whole motion said to take too long ("it takes forever"); a part of it named ("reaching the glass
takes ages", "it takes ages to reach the glass") is not the whole and keeps its reading."""
_NEGATED_WISH = re.compile(
    r"\b(?:i would rather|i would prefer (?:it )?if|i would prefer|i wish|i would like it if|i would love it if|"
    r"(?:it )?would be (?:nice|better|great|good|lovely|ideal|preferable) if|i would be happier if|if only|i hope)"
    r" (?P<subject>it|the \w+|the robot|the arm|you) (?:did not|would not|does not|could not|wouldn t|didn t) "
    r"(?P<adverbs>(?:just |really |always |even |ever |actually |constantly |so )*)(?P<verb>[a-z]+)\b")
"""A wish that something did not happen ("I would rather it did not press so hard", "I wish it did
not take so long"): it says the same as the complaint that it happens ("it presses so hard")."""
_SPILL = re.compile(r"\b(?:spill(?:s|ed|ing|t)?(?! over)|splash(?:es|ed|ing)|dribbles|dribbled|dribbling"
                    r"|drips? (?:down|everywhere|on)"
                    r"|(?:on|onto|all over|over) the table"
                    r"|(?:goes|went|go|going|ends up|ended up|end up|lands?|landed) (?:all )?(?:everywhere|all over)"
                    r"|misses the (?:glass|cup))\b")
"""Water beside the container ("beside the glass" alone is a place a pose can go, not spilling).
Only words the reader knew before are written here: the module's words count as the reader's
vocabulary (``spelling.grammar_words``), and a thing the plan lacks must stay unknown, so that a
request about it is refused."""
_AMOUNT_SAID = re.compile(r"\b(?:too much|so much|too full|overflow\w*|over the (?:top|brim|rim)|spills? over|"
                          r"too little|not enough|more|less|fewer|half full)\b")
_SPILL_DEGREE = re.compile(r"^ (?:so|too|way too|far too|that|very) much\b(?! (?:water|liquid|of)\b)")
"""How much it spills, right after the spilling ("it splashes so much"): the degree of the spilling,
not an amount poured (the cause stays open, so the reader asks)."""
_TILT_SMALL = re.compile(r"\b(?:barely|hardly|scarcely|only just|only slightly|does not|do not|never) "
                         r"(?:tips?|tilts?|leans?|inclines?)(?: (?:the \w+|it))?"
                         r"(?: (?:at all|enough|far enough|much))?\b"
                         r"|\b(?:tilts?|tips?) (?:the \w+ |it )?(?:so|too|way too|far too) little\b"
                         r"|\b(?:not tilted|not tipped|not tilting|not tipping) (?:enough|far enough)\b")


_UNWIPED = re.compile(r"\b(?:(?:does|do|did) not|never|not|hardly ever|barely) (?:even |ever |really )?"
                      r"(?:gets?|getting|get|being|been) (?:wiped|cleaned|scrubbed|touched|done)\b"
                      r"|\b(?:is|are|stays?|remains?|staying|remaining) (?:still |always )?"
                      r"(?:dirty|filthy|grimy|unwiped|untouched|"
                      r"not (?:wiped|cleaned))\b|\bstill (?:dirty|filthy|grimy)\b"
                      r"|\b(?:dirty|unwiped|untouched) (?:streak|strip|spot|band|line)\b"
                      r"|\bnothing (?:really |much |at all )?(?:happens|is happening|happening|gets done|is done|"
                      r"gets cleaned|gets wiped)\b")
"""A place of the surface said to stay unwiped ("the left edge never gets wiped", "there is a dirty
streak along the left edge"; a word the reader did not know is not added, see ``_SPILL``)."""


_HOVER = re.compile(r"\b(?:float|floats|floating|hover|hovers|hovering|in the air|in mid air|waves? around"
                    r"|waving around|never (?:even |actually |really )?(?:gets|comes|goes) (?:down )?(?:to|onto|on) "
                    r"the \w+)\b")
"""Staying above the surface, said of the motion without a place ("it just hovers the whole time")."""
_FLYING = re.compile(r"\b(?:flying|flies|fly) (?:over|above)\b")
_NO_CONTACT = re.compile(r"\b(?:not|never) (?:\w+ ){0,2}?(?:touch|touches|touching|contact|contacts)\b")
"""Flying over it said with no contact ("sponge is not touching tray never, only flying over it") is
hovering; alone ("it is flying over the tray") it may be speed, and keeps its reading."""
_REJECTED = re.compile(r"\b(?:rather than|instead of|than|not|never|no|without|stop|quit)\b(?: \w+){0,2}\s*$")
"""The hovering said as the alternative rejected ("keep it on the tray rather than hovering")."""
_IMPERATIVE = re.compile(r"^(?:please |just |now )?(?:keep|have|get|bring|put|go|stay|let|hold)\b")
"""A request that opens with a verb says what to do; its hovering word is not a complaint."""
_ONLY_ELSEWHERE = re.compile(r"(?: ,| ;| but)? (?:it |the sponge )?(?:only|just) (?:\w+ )?"
                             r"(?:on|at|in|along|near|around|over|the)\b.*$")
"""The places said as the contrast of an unwiped one ("in the middle nothing happens, only on edges"):
not the place complained of."""
_ZIGZAG = re.compile(r"\b(?:zig ?zag|scrub|sweep|back and forth)\b")


def _wished_away(normal: str) -> str | None:
    """The complaint a wish that something did not happen says ("i would rather it did not press so
    hard" -> "it presses so hard"), else None."""
    m = _NEGATED_WISH.search(normal)
    if m is None:
        return None
    verb = m.group("verb")
    from lemminflect import getInflection  # (loads its dictionary on first use)
    said = (getInflection(verb, "VBZ") or (verb,))[0] if verb not in {"be", "have"} else \
        {"be": "is", "have": "has"}[verb]
    return f"{normal[:m.start()]}{m.group('subject')} {m.group('adverbs')}{said}{normal[m.end():]}"


def _said(symptom: re.Pattern[str], normal: str) -> bool:
    """The symptom said of the motion, with a subject before it ("it shoves the sponge into the tray"),
    not an imperative ("shove the sponge into the tray" asks for it)."""
    m = symptom.search(normal)
    return m is not None and _SUBJECT.search(normal[:m.start()]) is not None


@dataclass(frozen=True)
class Complaint:
    """A symptom heard in a request, and the explicit request that removes it (or, where the plan's
    facts leave the edit open, the question with the edits that fit)."""

    symptom: Symptom
    request: str
    question: Question | None = None


def _steps(numbers: Sequence[int], comma: str = " , ") -> str:
    """The steps as a request says them, in the normal form ("steps 1 , 2 and 3"); ``comma=", "`` for
    a question's text."""
    if len(numbers) == 1:
        return f"step {numbers[0]}"
    return "steps " + comma.join(str(k) for k in numbers[:-1]) + f" and {numbers[-1]}"


_PACE_WISH = re.compile(
    r"\b(?:(?P<slow>slower|more slowly|slow (?:it |things |everything )?down|take (?:a bit |a little |much |way )?"
    r"longer|take (?:a bit |a little |much )?more time|(?:do )?not rush(?: so much| as much)?|rush less|less rushed|"
    r"less hurried|take (?:its|your) time)|(?P<fast>faster|quicker|more quickly|speed (?:it |things )?up|"
    r"take (?:a bit |a little |much )?less time|hurry up))\b")
"""A wish for another pace ("make the corners slower", "slow down at the corners", "could it not rush so
much around the corner")."""
_PATH_VERB = re.compile(r"\b(?:add|insert|include|visit|go to|goes to|move to|then|first|before|after|also|touch\w*|"
                        r"clean\w*|wipe\w*|press\w*|skip|delete|remove|drop|instead|replace|swap|repeat|again|"
                        r"start|end|finish|stop|not|never|no|do not|don t|than|between|from|only|return\w*|back|way|"
                        r"approach\w*|arriv\w*|reach\w*|leav\w*|head\w*|get to|gets to|come to|comes to|when|while|"
                        r"once|until|both|all|each|every|everything|those|these)\b")
"""Words that make a place the object of a change of the path or contact, or turn the pace around:
the pace-at-a-place reading is left to the ordinary reader."""


def _pace_wish_at(normal: str, labels: Sequence[SemanticLabel], lex: Lexicon) -> Complaint | None:
    """A pace wished at a place with no step said ("make the corners slower", "the corners should take
    longer", "slow down at the corners"): the steps at those places (before: the corners the plan
    lacked were inserted and slowed, or every step was slowed); asked when no step goes there, or when
    one place of several ("the corner") is visited by steps at different places."""
    wish = _PACE_WISH.search(normal)
    if wish is None or _STEP_NUMBER.search(normal) or re.search(r"\bsteps? \d", normal):
        return None
    rest = normal[:wish.start()] + " " + normal[wish.end():]
    if _PATH_VERB.search(rest) or re.search(r"\d|\b(?:two|three|four|five)\b", rest):
        return None  # a count or a value ("the 3 poses at the right rim"): the ordinary reader
    mentions = [m for m in lex.find(normal) if isinstance(m, (IPMention, RegionMention))]
    named = _named_ips(normal, lex)
    if named is None or not mentions:
        return None
    way = "slower" if wish.group("slow") is not None else "faster"
    n = len(labels)
    where = [k for k in range(1, n + 1) if labels[k - 1].ip in named]
    place = "/".join(sorted(named))
    if not where:
        return _asked(Symptom.PACE_AT, normal, f"no step goes to the {place}. Which steps should be {way}?",
                      (f"make every step {way}",))
    visited = sorted({labels[k - 1].ip for k in where})
    ambiguous = any(isinstance(m, IPMention) and m.ip is None and not re.match(r" (?:steps|ones|poses|moves)\b",
                                                                                 normal[m.end:]) for m in mentions)
    if ambiguous and len(visited) > 1:  # "the corner" where steps go to two corners: which one?
        return _asked(Symptom.PACE_AT, normal, f"the steps go to the {' and the '.join(visited)}: "
                      f"which should be {way}?",
                      tuple(f"make {_steps([k for k in where if labels[k - 1].ip == ip])} {way}" for ip in visited))
    plural = any(m.text.endswith("s") or re.match(r" (?:steps|ones|poses|moves)\b", normal[m.end:]) for m in mentions)
    if len(where) > len(visited) and not plural:  # "at the right rim", where steps 2 and 3 both are: which?
        return _asked(Symptom.PACE_AT, normal, f"{_steps(where, ', ')} go to the {place}: which should be {way}?",
                      (f"make {_steps(where)} {way}", *(f"make step {k} {way}" for k in where)))
    return Complaint(Symptom.PACE_AT, f"make {_steps(where)} {way}")


def _named_ips(normal: str, lex: Lexicon) -> set[str] | None:
    """The IPs of the places the request names, or None when it names none."""
    found: set[str] = set()
    for m in lex.find(normal):
        if isinstance(m, IPMention):
            found |= {m.ip} if m.ip is not None else set(m.candidates)
        elif isinstance(m, RegionMention) and m.words <= _MIDDLE and _CENTER in lex.ips:
            found.add(_CENTER)  # "in the middle of the tray": its center, not the middles of its edges
        elif isinstance(m, RegionMention) and m.candidates:
            found |= set(m.candidates)
    return found or None


def _unvisited(normal: str, ip: str, labels: Sequence[SemanticLabel]) -> Complaint:
    """The question for a place no step visits: a visit added at the end, or after the approach, in
    the vertical relation most of the plan's steps after the approach have."""
    verticals = [label.vertical for label in labels[1:]] or [labels[0].vertical]
    order: tuple[Vertical, ...] = ("touching", "above", "below")
    vertical = max(order, key=verticals.count)
    label = SemanticLabel(ip, vertical, labels[0].axis, 0)
    where = (len(labels) + 1, 2) if len(labels) > 1 else (len(labels) + 1,)
    alternatives = tuple(f'insert "{label}" at step {k}' for k in where)
    return Complaint(Symptom.UNVISITED, normal, Question(
        f"'{normal.strip()}': no step visits the {ip}. Add a visit there: at the end (step {where[0]}) or "
        f"after the approach? Or say where.", (), (normal.strip(),), alternatives))


def _asked(symptom: Symptom, normal: str, text: str, alternatives: tuple[str, ...] = ()) -> Complaint:
    """A complaint whose fix the plan's facts leave open (or that contradicts them): a question."""
    return Complaint(symptom, normal, Question(f"'{normal.strip()}': {text}", (), (normal.strip(),), alternatives))


def _in_contact(labels: Sequence[SemanticLabel]) -> bool:
    return any(label.vertical != "above" for label in labels)


def read(normal: str, labels: Sequence[SemanticLabel], durations: Sequence[float], lex: Lexicon, reference: str,
         pouring: bool, onset_deg: float | None = None) -> Complaint | None:
    """The complaint in the normalised request ``normal`` with the request that removes it, from the
    plan's ``labels`` and ``durations`` (and, for a pouring plan, the jug's pour onset
    ``onset_deg``); None where ``normal`` says no symptom of the lexicon or no fact of the plan fits it."""
    negative = _ASKED_NEGATIVELY.match(normal)
    if negative is not None:  # "would not it be better if it went slower": "it would be better if it went slower"
        asked_as = f"{negative.group('subject')} {negative.group('modal')} {normal[negative.start('rest'):]}"
        heard = read(asked_as, labels, durations, lex, reference, pouring, onset_deg)
        return heard if heard is not None else Complaint(Symptom.ASKED_NEGATIVELY, asked_as)
    care = _CARE_WISH.search(normal)
    named = _named_ips(normal, lex) if care is not None and not _STEP_NUMBER.search(normal) else None
    if named is not None:  # "be careful at the corners": slower there, or softer?
        where = [k for k in range(1, len(labels) + 1) if labels[k - 1].ip in named]
        place = "/".join(sorted({labels[k - 1].ip for k in where} or named))
        if not where:
            return _asked(Symptom.CARE, normal, f"no step goes to the {place}. Which steps should be slower?",
                          ("make every step slower",))
        softer = () if pouring else ("make the arm softer",)
        return _asked(Symptom.CARE, normal, f"{_steps(where, ', ')} {'go' if len(where) > 1 else 'goes'} to the "
                      f"{place}: should {'they' if len(where) > 1 else 'it'} be slower"
                      f"{'' if pouring else ', or the arm softer'}?", (f"make {_steps(where)} slower", *softer))
    paced = _pace_wish_at(normal, labels, lex)
    if paced is not None:  # "make the corners slower": the steps at the corners, not new corner poses
        return paced
    careful = _CAUTIOUS.sub(lambda m: f"{m.group('degree') if m.group('degree').endswith(' too') else 'too'} slow",
                            normal)
    if careful != normal:  # "it is way too careful": "it is way too slow"
        heard = read(careful, labels, durations, lex, reference, pouring, onset_deg)
        return heard if heard is not None else Complaint(Symptom.CAUTIOUS, careful)
    wished = _wished_away(normal)
    if wished is not None:  # "i would rather it did not press so hard": the complaint "it presses so hard"
        heard = read(wished, labels, durations, lex, reference, pouring, onset_deg)
        return heard if heard is not None and heard.symptom in _WISHED_AWAY else None
    seconds = _SECONDS_FOR.search(normal)
    around = "" if seconds is None else normal[seconds.end():] + " " + normal[:seconds.start()]
    short = seconds is not None and _TOO_LITTLE.search(around) is not None and not _TOO_MUCH.search(around)
    if seconds is not None and (short or _TOO_MUCH.search(around)):
        said = float(seconds.group("s"))  # "2 seconds for the first move is silly": its own duration, too long
        if any(abs(d - said) < 0.05 for d in durations):
            what = seconds.group("what").strip()
            also = _ELLIPTIC_SECOND.search(normal, seconds.end())  # ", and 3 for step 3 as well": that one too
            if also is not None:
                value = also.group("s2")
                if value is not None and not any(abs(d - float(value)) < 0.05 for d in durations):
                    return None  # a second value no step has: the ordinary reading (it asks)
                what = f"{what} and {also.group('what2')}"
            return Complaint(Symptom.OVERLONG, f"make {what} {'slower' if short else 'faster'}")
        # "3 seconds for step 2 is too short" where no step takes 3 s: the time the step has now, or the time
        # said as too short (or long) for it? Asked, with both (before: the step was set to the time complained of)
        what = seconds.group("what").strip()
        return _asked(Symptom.OVERLONG, normal, f"no step takes {said:g} s now; should {what} be "
                      f"{'slower' if short else 'faster'} than it is, or take {said:g} s?",
                      (f"make {what} {'slower' if short else 'faster'}", f"{what} should take {said:g} s"))
    if _WISH.search(normal):
        return None  # "they go too deep, just make them touch": the remedy is said; the ordinary reading takes it
    heard = _more(normal, labels, lex, reference, pouring, onset_deg)
    if heard is not None:
        return heard
    n = len(labels)
    numbers = [int(k) for k in _STEP_NUMBER.findall(normal) if 1 <= int(k) <= n]
    if (_STEP_NUMBER.search(normal) and not numbers) or re.search(r"\bsteps \d", normal):
        return None  # steps said as a list or a range: the ordinary reading takes it
    named = _named_ips(normal, lex)
    where = [k for k in range(1, n + 1) if named is None or labels[k - 1].ip in named]
    if numbers:  # "step 3 and the one at the top edge": the steps said and the steps at the places said
        where = sorted(set(numbers) | (set(where) if named is not None else set()))
        named = {labels[k - 1].ip for k in where}
    surface = lex.is_surface and not pouring
    if surface and _said(_PRESSING, normal) and not _SHORT.search(normal) and not _FLOATING.search(normal):
        # "it is too rigid, it will break the tray": the stiffness, not the depth
        if _STIFF_CAUSE.search(normal) and all(_DAMAGE.match(m.group(0)) for m in _PRESSING.finditer(normal)):
            return Complaint(Symptom.PRESSING, "make the arm softer")
        below = [k for k in where if labels[k - 1].vertical == "below"]
        if below:
            return Complaint(Symptom.PRESSING, f"make {_steps(below)} touch the {reference}")
        if any(labels[k - 1].vertical == "touching" for k in where):
            return Complaint(Symptom.PRESSING, "make the arm softer")
        return None
    if pouring and _said(_COLLIDING, normal):
        below = [k for k in where if labels[k - 1].vertical == "below"]
        return Complaint(Symptom.COLLIDING, f"{_steps(below)} should be above") if below else None
    if surface and named is not None and _SHORT.search(normal):
        above = [k for k in where if labels[k - 1].vertical == "above"]
        if above:
            return Complaint(Symptom.SHORT, f"make {_steps(above)} touch the {reference}")
        missing = sorted(ip for ip in named if all(label.ip != ip for label in labels))
        if len(named) == 1 and missing and _said(_SHORT, normal):  # "it misses the bottom right corner": no step there
            return _unvisited(normal, missing[0], labels)
        if where and not numbers and _said(_SHORT, normal):  # the steps there already touch or go below it
            return _asked(Symptom.SHORT, normal, f"{_steps(where, ', ')} at the {'/'.join(sorted(named))} already "
                          f"{'touch' if len(where) > 1 else 'touches'} or goes below the {reference}. What should "
                          f"change there?")
        return None
    if surface and named is not None and not numbers and _said(_NEVER_THERE, normal):
        missing = sorted(ip for ip in named if all(label.ip != ip for label in labels))
        if len(missing) == 1 and len(named) == 1:
            return _unvisited(normal, missing[0], labels)
        if not missing and len(named) == 1:  # "it never goes to the top left corner" where steps 1 and 2 do
            (ip,) = named
            at = [k for k in range(1, n + 1) if labels[k - 1].ip == ip]
            return Complaint(Symptom.UNVISITED, normal, Question(
                f"'{normal.strip()}': the plan does go to the {ip} ({_steps(at, ', ')}). What should change there? "
                f"(say e.g. 'make {_steps(at, ', ')} touch the {reference}', or 'delete {_steps(at, ', ')}')",
                (), (normal.strip(),), ()))
    if _ABRUPT.search(normal) and pouring and _START_POUR.search(normal) and not numbers:
        deepest = max(range(1, n + 1), key=lambda k: abs(labels[k - 1].angle_deg))
        tilting = [k for k in range(1, deepest + 1) if labels[k - 1].angle_deg != 0]
        if len(tilting) == 1:
            return Complaint(Symptom.POUR_START, f"make step {tilting[0]} slower")
        if tilting:  # "it jerks when it starts pouring": the tilting moves; which one starts the flow is open
            return _asked(Symptom.POUR_START, normal, f"{_steps(tilting, ', ')} tilt the jug; the water starts to "
                          f"flow during one of them. Which should be slower?",
                          tuple(f"make step {k} slower" for k in tilting) + (f"make {_steps(tilting)} slower",))
    if _ABRUPT.search(normal):
        last = bool(_LAST.search(normal) or _PHASE_LAST.search(normal))
        first = bool(_FIRST.search(normal) or _PHASE_FIRST.search(normal))
        if numbers:
            return Complaint(Symptom.ABRUPT, f"make {_steps(numbers)} slower")
        if last != first:
            return Complaint(Symptom.ABRUPT, f"make step {n if last else 1} slower")
        return None
    if not pouring and _TWISTING.search(normal) and _TWIST_COMPLAINT.search(normal) and (
            _BACK_AND_FORTH.search(normal) or _KEEPS.search(normal)):
        turning = [k for k in where if labels[k - 1].angle_deg != 0]
        if turning:
            on = "any step" if named is None else _steps(turning)
            return Complaint(Symptom.TWISTING, f"no rotation on {on}")
        return None
    if pouring and ((_POURED_NOW.search(normal) and _NOT_ENOUGH.search(normal)) or _said(_FILLS_ONLY, normal)
                    or _said(_NEVER_FULL, normal)):
        return Complaint(Symptom.SHORT_POUR, "pour more")
    return None


def _pace_phase(normal: str, n: int) -> Complaint | None:
    """A speed judged of the first or the last move ("the last bit is rushed", "it dawdles at the
    start"): that step slower (faster); None unless exactly one of the two phases is said."""
    pace = _PACE_WORD.search(normal)
    if pace is None or n < 2 or _NEGATED.search(normal[:pace.start()]) or re.search(r"\b(?:from|between)\b", normal):
        return None
    before = normal[:pace.start()]
    if not (_SUBJECT.search(before) or _PHASE_LAST.search(before) or _PHASE_FIRST.search(before)):
        return None  # "speed the last step up", "hurry up at the end": a request, not a judgement
    last, first = bool(_PHASE_LAST.search(normal)), bool(_PHASE_FIRST.search(normal))
    if last == first:
        return None
    way = "slower" if pace.group("fast") is not None else "faster"
    return Complaint(Symptom.PACE_PHASE, f"make step {n if last else 1} {way}")


_WISHED_AWAY = frozenset({Symptom.FORCE, Symptom.PRESSING, Symptom.PACE_AT, Symptom.PACE_PHASE, Symptom.TOO_LONG,
                          Symptom.ABRUPT, Symptom.TWISTING, Symptom.COLLIDING, Symptom.SPILLING, Symptom.HOVERING})
"""The symptoms a wish that it did not happen can name ("i wish it did not take so long")."""


def _more(normal: str, labels: Sequence[SemanticLabel], lex: Lexicon, reference: str, pouring: bool,
          onset_deg: float | None) -> Complaint | None:
    """The session-8 symptoms: force, a pace at a place, the whole motion too long, spilling, too
    little tilt (each said of the motion, not wished: ``read`` has dropped requests with a remedy)."""
    n = len(labels)
    if _STEP_NUMBER.search(normal):
        return None  # a step said: the ordinary reading takes it
    named = _named_ips(normal, lex)
    where = [k for k in range(1, n + 1) if named is not None and labels[k - 1].ip in named]
    force = _FORCE.search(normal)
    if not pouring and lex.is_surface and force is not None and (_SUBJECT.search(normal[:force.start()]) or
                                                                  _THERE.search(normal[:force.start()])) \
            and not _NEGATED.search(normal[:force.start()]) and not _FLOATING.search(normal):
        scope = where if named is not None else list(range(1, n + 1))
        below = [k for k in scope if labels[k - 1].vertical == "below"]
        if below:  # "it scrubs way too hard": the steps that go into the surface touch it instead
            return Complaint(Symptom.FORCE, f"make {_steps(below)} touch the {reference}")
        if any(labels[k - 1].vertical == "touching" for k in scope):
            return Complaint(Symptom.FORCE, "make the arm softer")
        if named is None or not _in_contact(labels):
            return _asked(Symptom.FORCE, normal, f"no step touches the {reference}: every step stays above it, "
                          f"so it cannot press on it. What should change?", ("make the arm softer",))
        return None
    unwiped = _UNWIPED.search(normal)
    if unwiped is not None and _ONLY_ELSEWHERE.search(normal[unwiped.end():]):  # "..., only on edges": not there
        named = _named_ips(normal[:unwiped.end()] + _ONLY_ELSEWHERE.sub("", normal[unwiped.end():]), lex)
        where = [k for k in range(1, n + 1) if named is not None and labels[k - 1].ip in named]
    if not pouring and lex.is_surface and unwiped is not None and named is not None and where and \
            _in_contact(labels):
        above = [k for k in where if labels[k - 1].vertical == "above"]
        if above and len(above) == len(where):  # the plan wipes elsewhere; here it stays above: touch here
            return Complaint(Symptom.UNWIPED, f"make {_steps(above)} touch the {reference}")
        if not above and not _ZIGZAG.search(normal):  # the steps there already touch or press: the plan says otherwise
            return _asked(Symptom.UNWIPED, normal, f"{_steps(where, ', ')} at the {'/'.join(sorted(named))} already "
                          f"{'touch' if len(where) > 1 else 'touches'} or goes below the {reference}. What should "
                          f"change there?")
    hover = _HOVER.search(normal) or (_FLYING.search(normal) if _NO_CONTACT.search(normal) else None)
    if not pouring and lex.is_surface and named is None and n > 1 and hover is not None \
            and _SUBJECT.search(normal[:hover.start()]) \
            and not _REJECTED.search(normal[:hover.start()]) and not _IMPERATIVE.match(normal) \
            and not _PRESSING.search(normal) and force is None:
        if not _in_contact(labels):  # nothing touches: the steps after the approach go down onto the surface
            return Complaint(Symptom.HOVERING, f"make {_steps(range(2, n + 1))} touch the {reference}")
        hovering = [k for k in range(2, n + 1) if labels[k - 1].vertical == "above"]
        pressing = [k for k in range(1, n + 1) if labels[k - 1].vertical != "above"]
        if hovering:  # some steps are on the surface already: which ones the person saw float is theirs to say
            return _asked(Symptom.HOVERING, normal, f"{_steps(pressing, ', ')} already "
                          f"{'touch' if len(pressing) > 1 else 'touches'} or {'go' if len(pressing) > 1 else 'goes'} "
                          f"below the {reference}; {_steps(hovering, ', ')} stay above it. Should those touch it?",
                          (f"make {_steps(hovering, ', ')} touch the {reference}",))
    said = _ARRIVAL.sub("at", normal)  # "when it gets to the right edge": at the right edge
    pace = _PACE_AT.search(said)
    subject = pace is not None and _SUBJECT.search(said[:pace.start()]) is not None
    if pace is None and named is not None:  # "the corners feel rushed": the place is the subject of the pace
        for m in lex.find(said):
            if _PLACE_PACE.match(said[m.end:]) is not None:
                pace, subject = _PACE_WORD.search(said, m.end), True
                break
    if named is None and (pace is None or not said[pace.end():].startswith(f"the {reference}")):
        phased = _pace_phase(said, n)
        if phased is not None:
            return phased
    if pace is not None and named is None and said[pace.end():].startswith(f"the {reference}") and \
            _SUBJECT.search(said[:pace.start()]) and not _NEGATED.search(said[:pace.start()]):
        # "it goes too fast over the tray": the place is the whole surface, so the whole motion
        return Complaint(Symptom.PACE_AT, f"make every step {'slower' if pace.group('fast') is not None else 'faster'}")
    if pace is not None and named is not None and subject \
            and not _NEGATED.search(said[:pace.start()]) and not _FROM_TO.search(said):
        way = "slower" if pace.group("fast") is not None else "faster"
        if where:  # "it rushes through the corners": the steps at the corners take longer
            return Complaint(Symptom.PACE_AT, f"make {_steps(where)} {way}")
        return _asked(Symptom.PACE_AT, normal, f"no step goes to the {'/'.join(sorted(named))}. Which steps should "
                      f"be {way}?", (f"make every step {way}",))
    long = _TOO_LONG.search(normal)
    if long is not None and named is None and not _NEGATED.search(normal[:long.start()]):
        return Complaint(Symptom.TOO_LONG, "make every step faster")  # "it takes forever": the time of the whole
    spill = _SPILL.search(normal)
    amount = None if spill is None else _AMOUNT_SAID.search(normal[:spill.end()] +
                                                           _SPILL_DEGREE.sub("", normal[spill.end():], count=1))
    if pouring and spill is not None and amount is None and (_SUBJECT.search(normal[:spill.start()]) or
                                                             _THERE.search(normal[:spill.start()])) \
            and not _NEGATED.search(normal[:spill.start()]) and not _COLLIDING.search(normal) \
            and not FLOW_TOO_FAST.search(normal):  # "the water gushes out": the stream, which the pouring reader reads
        return _asked(Symptom.SPILLING, normal, "water beside the glass can come from pouring too much, pouring too "
                      "fast, or not pouring over the glass. Which should change?",
                      ("pour less water", "pour more slowly"))
    small = _TILT_SMALL.search(normal)
    if pouring and small is not None and onset_deg is not None and _SUBJECT.search(normal[:small.start()]):
        deepest = max(range(1, n + 1), key=lambda k: abs(labels[k - 1].angle_deg))
        tilt = abs(labels[deepest - 1].angle_deg)
        if tilt >= onset_deg:  # "it never tilts far enough" when it already pours: more water (the pouring reader)
            return None
        angle = pour_sign(list(labels)) * math.ceil(onset_deg + 2.5)  # just past the onset, as pouring.angle_words
        return Complaint(Symptom.TILT_SMALL, f"tilt step {deepest} to {angle} deg")
    return None


__all__ = ["Complaint", "Symptom", "read"]
