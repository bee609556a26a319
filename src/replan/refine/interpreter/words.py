"""Word classes of the grammar (regular expressions over the normal form of ``text.py``).

These are general English words for actions, positions, vertical relations, rotations,
stiffness and timing. Names of interaction points and objects are never listed here: they
come from the catalog through the :class:`~replan.refine.interpreter.lexicon.Lexicon`.
"""

from __future__ import annotations

import re

from replan.bt import STIFFNESS_WORDS
from replan.bt.payload import Axis, Vertical
from replan.semantic.labels import AXIS_WORDS

from .stepnames import UNIT_AFTER

_STEP_NOUN = r"(?:steps?|poses?|points?|target poses?|moves?|movements?|positions?|ones?|motions?)"

AT_END = (
    r"\b(?:at|in|to|towards) the (?:very )?end\b(?: of (?:the |this |my )?(?:plan|sequence|trajectory|list|path"
    r"|motion|movement|task|tree))?|\bas (?:the |a |an |my )?(?:very |new )?(?:last|final|ending|closing)"
    rf"(?: {_STEP_NOUN}| target| stop| action| thing)?\b|\b(?:a|an|one|1) (?:new |additional |extra |more )?"
    rf"(?:final|last|closing) {_STEP_NOUN}(?= to| reaching| that| which| where| at| in| going| for| ip\d|\s*$)"
    r"|\bfinally\b|\blastly\b|\bat last\b|\bin the end\b|\bafterwards?\b|\bat the finish\b"
    r"|\bonce (?:everything|all|it) is (?:done|finished|complete)\b|\bwhen (?:it is |you are )?(?:done|finished)\b"
    r"|\b(?:finish|finishes|finishing|end|ends|ending)(?: up| off)? (?:with|by)\b"
)
AFTER_LAST = (
    r"\b(?:right |just |directly |immediately )?after (?:this|that|these|those|the|all the|all|everything|the whole)"
    r"(?: (?:last|final|current|previous|existing|other|actual))?(?: (?:movement|motion|moves?|movements|steps|"
    r"poses|wiping|cleaning|pouring|trajectory|plan|else|sequence|path|step|pose|one|1))\b"
    r"|\bafter (?:everything|all of (?:them|it|that))\b|\bafter (?:it|that|this)(?= is (?:done|over|finished))"
)
AT_BEGIN = (
    r"\b(?:at|in|to) the (?:very )?(?:beginning|start)\b(?: of (?:the |this )?(?:plan|sequence|trajectory|path|"
    r"motion|movement|task))?|\bas (?:the |a |my )?(?:very )?(?:step 1|1nd step|starting (?:step|point|pose))\b"
    r"|\bbefore (?:everything|anything else|all the (?:other )?steps)\b|\bfirst thing\b"
)
_NO_LIST = rf"(?! \d+(?!\w)(?!{UNIT_AFTER}))"
"""Not before a list of step numbers: "each of steps 1 and 2" names those steps, not all."""
ALL_STEPS = (
    rf"\b(?:all|every|each|any)(?: of)?(?: the)?(?: (?:other|remaining|target))? {_STEP_NOUN}\b{_NO_LIST}"
    r"|\b(?:all|every|each)(?: of)?(?: the)? (?=(?:angles?|rotations?|orientations?|headings?)\b)"
    r"|\ball of them\b|\bthe (?:whole|entire|full) (?:plan|trajectory|path|motion|movement|sequence|task)\b"
    r"|\bthe (?:whole|entire) thing\b"
)
ALWAYS = (r"\b(?:always|throughout|all the time|the (?:whole|entire) (?:time|way)|every time|at all times|constantly|"
          r"anywhere)\b|\bkeep(?:ing)? (?:it|them|the \w+) (?=(?:at|to) -?\d+(?:\.\d+)? deg\b)")
"""A modifier for every step: "always", "throughout"; "keep the sponge at 0 deg" (a verb of keeping
a state, with no step named, keeps it the whole motion)."""
_SURFACE = r"(?:surface|area|top|face|top face|object|thing|{ref})"
WHOLE = (
    rf"\b(?:the )?(?:whole|entire|full|complete|total)(?: top)? {_SURFACE}\b|\bthe (?:whole|entire) of (?:it|the \w+)\b"
    rf"|\ball (?:of )?(?:the |its |this )?(?:{_SURFACE}|parts?|sides|corners|regions)\b"
    r"|\beverything\b|\beverywhere\b|\bthe rest\b|\bremaining\b|\bevery (?:part|corner|spot|area|inch|bit)\b"
    r"|\ball over\b|\bfully\b|\btotally\b|\bthoroughly\b|\bcompletely\b"
    r"|\bcomplete (?:the |my |this )?(?:clean|wip|job|task)"
    r"|\bfinish (?:the |my |this )?(?:clean|wip|job|task)|\bentirely\b|\bcompletion\b"
)

GO_AWAY = (r"\b(?:can|could|should|must|may|might|has to|have to|needs? to|got to|gotta) (?:all |both |just )?go"
           r"(?: away)?\s*(?:[,.;!?]|$|\b(?:too|as well|please|now)\b)")
"""'go' with no place to go to, after a modal: 'steps 2 and 3 can go', 'step 4 has to go' (deleted)."""
_NEVER_GO = (r"(?:(?:do|does|did|should|must|would|will|can|could) not (?:ever )?|(?:should |must |will |can )?never "
             r"|stop |quit |(?:would )?rather (?:it |you |the robot )?(?:did not |never ))"
             r"(?:go|goes|going|went|visit|visits|visiting|visited|pass|passes|passing|stop by|stops by|head|heads|"
             r"heading)(?! (?:below|under|beneath|underneath|above|over|lower|higher|deeper|down|up|into|too|so|as|"
             r"faster|slower|quickly|slowly|fast|slow)\b)"
             r"(?![^.;]*\b(?:use|instead|rather|but|replace|swap)\b)")
"""A negated verb of going to a place: "never visits the top right corner", "it should not go to
the left edge", "stop going to step 3" (the step at it is deleted); not "do not go below the tray"
(a height), "do not go so fast" (a speed) nor "should not go to X, use Y" (a replacement, read
as one)."""
ACTIONS: dict[str, str] = {
    "delete": r"\b(?:(?:remove|removing|delete|deleting|skip|skipping|drop|dropping|omit|eliminate|get rid of|"
              r"take out|take away|take (?:(?!of\b)\w+ ){1,3}?out(?! of\b)|leave out|erase|discard|cancel|"
              r"scrap|scrapping|ditch|ditching|lose|nix|axe|"
              r"no need to go|do not (?:include|stop|need)|"
              rf"{_NEVER_GO}|not needed|unnecessary|useless|without (?:the )?step)\b|{GO_AWAY[2:]})",
    "swap": r"\b(?:swap|swapped|swapping|switch|switched|switching|exchange|exchanged|interchange\w*|invert|"
            r"inverted|inverting|trade)\b",
    "reverse": r"\b(?:reverse|reversed|backwards order|opposite order|inverse order)\b",
    "move": r"\b(?:move|put|place|shift|bring|relocate|reorder)\b",
    "repeat": r"\b(?:repeat|repeated|repeating|redo|(?<!out )again|duplicate|duplicated|duplicating|1 more time|"
              r"another time|a 2nd time|a second time|"
              r"\d+ (?:more )?times|"
              r"loop|1 times more|once more|\d+ times more)\b",
    "insert": r"\b(?:add|adding|added|insert|inserting|include|including|append|go|goes|going|went|move|moves|"
              r"moving|pass|passes|passing|continue|continues|continuing|reach|reaches|reaching|visit|visits|"
              r"visiting|travel|head|come|comes|proceed|extend|extending|also|arrive|stop by|stop at|end at|"
              r"end on|end in|finish at|finish on|finish in|next|cover|covering|followed by|plus|then)\b",
    "replace": r"\b(?:instead|should (?:be|become|go|have been)|must be|has to be|have to be|needs to be|need to be|"
               r"ought to be|replace|replacing|substitut\w*|change|changing|modify|modifying|correct|set|make|"
               r"turn into|rather than|is wrong|are wrong|fix|adjust|update|not (?:the )?ip\d|put|use|want)\b",
    "clean": r"\b(?:clean|cleans|cleaning|cleaned|cleaner|wipe|wipes|wiping|wiped|scrub|scrubs|scrubbing|wash|"
             r"washing|dust|dusting|polish|polishing|mop|mopping|rub|rubbing|sweep|sweeping|scour|tidy|cover|covers|"
             r"covering|zig zag|zigzag|zig-zag)\b",
    "start": r"\b(?:start|starts|starting|begin|begins|beginning) (?:from|at|with|in|on|by)\b|\b(?:in this order|"
             r"that is the order|this order|the order|in that order|following order|this sequence|in sequence)\b",
    "tilt_back": r"\b(?:tilt|tilts|tilting|turn|turns|turning|bring|put|rotate|rotating|return|returning|go|goes|"
                 r"going|move|moving|come|coming|set|get|getting|place|straighten)(?: \w+){0,3}? back\b"
                 r"|\b(?:return|go back|come back|get back|back|move back) to (?:the |its |his |her )?(?:start|"
                 r"starting|initial|original|approach|beginning|upright|home|rest|vertical|neutral|step 1)\b"
                 r"|\bstraighten\w*|\bupright again\b|\bback (?:up ?right|upright|to vertical)\b"
                 r"|\bput (?:it|the \w+) (?:back )?upright\b|\breturn(?:s|ing)? (?:it |the \w+ )?upright\b"
                 r"|\b(?:un ?tilt|level it)\b",
    "pour": r"\b(?:pour\w*|water|fill\w*|full\w*|empty\w*|drink\w*|thirsty|liquid|spill\w*|overflow\w*|"
            r"room|space|brim|sip|dispense|serve|splash|drop|level|amount|quantity|volume|top it up|top up|"
            r"mouthfuls?|gulps?|swallows?|dribble|trickle|dash|drizzle)\b",
    "touch_task": r"\b(?:touch|touches|touching|contact|press|pressing)\b",
}

_TIME_NOUN = (r"(?:(?:every|each) (?:step s |move s )?(?:duration|timing|time|length)|"
              r"(?:all(?: of)? the|all|the|its|their|all its|the step s|the steps) (?:durations|timings|times|lengths)|"
              r"(?:the )?(?:durations?|times?|timings?|lengths?) (?:of|for) (?:all|each|every) (?:of )?(?:the )?"
              r"(?:\w+ )?(?:steps?|moves?|poses?|motions?))")
"""The time of every step (a time noun over all of them: "every duration", "the timings", "the time
of each move"); a time of one thing ("the time of step 3") is not one."""
TIME_HALVED = (rf"(?:halve|halving|halved) {_TIME_NOUN}|(?:cut|cuts|cutting|reduce|reducing|chop|divide|split) "
               rf"{_TIME_NOUN} (?:in|by) (?:half|2)|{_TIME_NOUN} (?:should be |must be |are |is )?(?:cut|reduced|"
               rf"chopped|divided|halved) (?:in|by) (?:half|2)|half (?:the|its|their) (?:durations|times|timings)")
TIME_DOUBLED = (rf"(?:double|doubling|doubled) {_TIME_NOUN}|{_TIME_NOUN} (?:should be |must be |are |is )?doubled")
"""A proportion of the durations ("cut every duration in half", "double the timings"): a speed, read
as exactly x0.5 / x2, never an amount of water."""
SLOWER = (rf"\b(?:{TIME_DOUBLED}|"
          r"(?:2 times|twice) (?:as slow(?:ly)?|more slow(?:ly)?|slower|as long|longer)|"
          r"(?:turn|dial|bring|tone) down (?:the )?(?:speed|pace)|"
          r"(?:turn|dial|bring|tone) (?:the )?(?:speed|pace) down|half (?:the )?speed|slower|slowly|more slowly|"
          r"slow(?: it)? down|"
          r"less fast|less quickly|take (?:your|more|its) time|(?<!\d )more time(?!s)|longer|leisurely|less speed|"
          r"reduce (?:the )?speed|lower (?:the )?speed|too fast|too quick(?:ly)?|slow|rushed|hurried|"
          r"too hasty|no (?:hurry|rush)|(?:do not|never) (?:hurry|rush)|"
          r"not (?:so |too |that |as )?(?:much )?(?:hurry|rush))\b")
FASTER = (rf"\b(?:{TIME_HALVED}|"
          r"(?:2 times|twice) (?:as fast|more fast|faster|quicker|as quick(?:ly)?|more quick(?:ly)?|"
          r"more rapid(?:ly)?|as rapid(?:ly)?)|(?:crank|turn|bump|ramp|pick) up (?:the )?(?:speed|pace)|"
          r"(?:crank|turn|bump|ramp|pick) (?:the )?(?:speed|pace) up|drags?(?: on)?|dragging(?: on)?|"
          r"double (?:the )?speed|faster|quicker|quickly|more quickly|speed(?: it)? up|"
          r"speed (?:this|that|things|everything|them|it all|"
          r"the (?:whole|entire) (?:thing|motion|movement|plan|task|pour|sequence|run)) up|"
          r"(?<!no )(?<!not )(?<!never )(?<!not so )(?<!not too )(?<!not that )(?<!not as )(?<!so much )"
          r"(?<!too much )hurry(?: up)?|less time|more speed|rapidly|fast|increase (?:the )?speed|"
          r"too slow(?:ly)?|shorter|sooner|"
          r"takes? ages|takes? forever|takes? too long|drag(?:s|ging)?(?: on)?(?: forever)?|"
          r"(?:lasts|goes on) forever)\b")
TOTAL = (r"\b(?:in total|total|overall|altogether|all together|the whole (?:motion|movement|thing|trajectory|plan)|"
         r"the (?:full|whole|entire|complete) (?:cycle|sequence|run|routine|pour|motion|movement|trajectory))\b")

_LEVEL = "|".join(STIFFNESS_WORDS)
_STIFF_NOUN = r"(?:stiffness|compliance|impedance|rigidity)"
_GAP = r"(?:(?!and |but |then |not |or )(?:[a-z]+|,) ){0,4}?"
"""Up to three words (and a comma) between a noun and its value ("the stiffness, put it on low"),
never across a coordination or a negation."""
STIFFNESS_LEVEL = (rf"\b({_LEVEL})(?: level(?: of)?)? (?:arm |robot )?{_STIFF_NOUN}\b"
                   rf"|\b{_STIFF_NOUN}(?: level)? (?:to |of |at |on |=|: |as |is |(?:should|must|needs? to|has to|"
                   rf"ought to|will|would|could|can|shall) )?(?:be )?(?:a |the )?({_LEVEL})\b"
                   rf"|\b{_STIFF_NOUN}(?: level)? {_GAP}(?:up |down |back )?(?:to|at|on|into) (?:a |the |its |it is )?"
                   rf"({_LEVEL})\b")
"""A stiffness level said with its noun: "high stiffness", "stiffness to low", "could the stiffness
go up to high", "the stiffness, put it on low" (the value of a verb of setting after the noun)."""
_RAISE = r"(?:crank|cranks|turn|turns|bump|bumps|ramp|ramps|dial|dials|jack|pump|push|pushes|kick|kicks)"
"""Verbs that raise or lower a setting with a particle ("crank it up", "dial the speed down")."""
SOFTER = (rf"\b(?:(?:decrease|decreasing|reduce|reducing|lower|lowering|lessen|drop|cut) (?:the )?(?:arm |robot )?"
          rf"{_STIFF_NOUN}|{_RAISE} down (?:the )?{_STIFF_NOUN}|{_RAISE} (?:the )?{_STIFF_NOUN} down|"
          r"softer|more compliant|less stiff|less rigid|gentler|more gently|more softly|more gentle|lighter|"
          r"less force|less pressure|not so hard(?! to\b)|too hard(?! to\b)|too stiff|too rigid|"
          r"too much (?:force|pressure)|"
          r"press(?:ing)? (?:less|more lightly|more softly)|"
          r"(?:so|that|this|too|overly) (?:rigid|rigidly|stiff|stiffly|firm|firmly|tight|tightly|forcefully|rough|"
          r"roughly))\b")
STIFFER = (rf"\b(?:(?:increase|increasing|raise|raising|boost|boosting) (?:the )?(?:arm |robot )?{_STIFF_NOUN}|"
           rf"{_RAISE} up (?:the )?{_STIFF_NOUN}|{_RAISE} (?:the )?{_STIFF_NOUN} up|"
           r"stiffer|more rigid|less compliant|firmer|more firmly|harder|more force|more pressure|too soft|"
           r"too compliant|too loose|press(?:ing)? (?:more|harder)|"
           r"(?:so|that|this|too|overly) (?:loose|loosely|limp|limply|floppy|wobbly|slack|softly|weakly))\b")
SOFT = r"\b(?:soft|softly|compliant|compliance|gentle|gently|delicate|delicately|lightly)\b"
PRECISE = (r"\b(?:precise|precisely|precision|accurate|accurately|accuracy|rigid|rigidly|stiff|firm|firmly|"
           r"exact|exactly)\b")

AXIS = (r"\b(?:side bending|side bend|bending|bend|roll|rolling|tilt|tilts|tilting|tilted|tip|tipping|pitch|"
        r"incline|inclined|inclination|turn|turns|turning|turned|twist|twists|twisting|twisted|yaw|heading)\b")
ROTATION_WORD = (r"(?:rotate|rotated|rotating|rotation|angle|angles|orientation|orient|tilt|tilted|tilting|turn|"
                 r"turned|turning|twist|twisted|twisting|bend|bending|roll|yaw|pitch|incline|inclination|heading)")
NO_ROTATION = (r"\b(?:no|without|zero|any) (?:rotation|rotating|turning|twisting|tilting|tilt|angle)\b"
               r"|\b(?:do not|never) (?:rotate|turn|twist|tilt)\b"
               r"|\bkeep(?:ing)? (?:it |the \w+ )?(?:straight|aligned|flat|level|upright|"
               r"unrotated)\b|\b(?:straight|aligned|unrotated|not rotated)\b"
               r"|\bnot (?:be |being )?(?:rotated|turned|tilted)\b")

_TOUCH = (r"touch|touches|touching|touched|in contact|contact|contacting|pressing|press|pressed|"
          r"on the surface|grazing")
_ABOVE = (r"above|(?<!all )over(?! again| and over| to\b| towards\b| there\b| here\b)|higher|hover|hovering|"
          r"lifted|lift|lifting|raised|raise|raising|"
          r"in the air|off the surface")
_BELOW = r"below|under|beneath|underneath|lower than|deeper"
VERTICAL_ANY = f"(?:{_TOUCH}|{_ABOVE}|{_BELOW})"
VERTICAL_ANY_RE = rf"\b(?:{_TOUCH}|{_ABOVE}|{_BELOW})\b"
_SETTING = r"(?:stiffness|compliance|speed|pace|time|duration|force|pressure|level|setting)"
COLLISION = (r"\b(?:hit|hits|hitting|bang|bangs|banging|banged|"
             r"bump|bumps|bumping|bumped|collide|collides|colliding|collision|collisions|"
             r"crash|crashes|crashed|crashing|knock|knocks|knocked|knocking|smash|smashes|smashed|smashing|strike|strikes|"
             r"striking|struck|collided|bash|bashes|bashing|bashed|slam|slams|slamming|slammed|ram|rams|ramming|rammed)\b"
             rf"(?! (?:it|this|that|them|the {_SETTING}) (?:up|down|off)\b)(?! (?:up |down )?(?:the )?{_SETTING}\b)")
"""A collision word; a verb of raising a setting is none ("bump the stiffness up to high", "knock
it down a level", "bump up the speed")."""

_STRONG = r"(?:much|a lot|way|far|very|really|significantly|considerably|substantially|lots)"
_SLIGHT = r"(?:a bit|a little|slightly|somewhat|a tad|just a bit|a little bit|little)"


def whole(reference: str) -> str:
    """The pattern of "the whole surface" for a reference object ("the entire tray")."""
    return WHOLE.replace("{ref}", re.escape(reference))


def strength(text: str, at: int) -> str:
    """How strong a comparative at offset ``at`` is: 'strong', 'slight' or 'normal'."""
    before = text[max(0, at - 24):at]
    if re.search(rf"{_STRONG}\s*$", before):
        return "strong"
    if re.search(rf"{_SLIGHT}\s*$", before):
        return "slight"
    return "normal"


def vertical_of(word: str) -> Vertical:
    w = word.strip()
    if re.fullmatch(_TOUCH, w):
        return "touching"
    if re.fullmatch(_BELOW, w):
        return "below"
    return "above"


def axis_of(word: str) -> Axis | None:
    w = word.strip()
    if w in ("side bend", "bend", "bending", "roll", "rolling"):
        return "side bending"
    if re.fullmatch(r"tilt\w*|tip\w*|pitch|incline\w*|inclination", w):
        return "tilting"
    return AXIS_WORDS.get(w) or ("turning" if w.startswith(("turn", "twist")) else None)


__all__ = ["ACTIONS", "axis_of", "strength", "vertical_of"]


MANNER_TOO_FAST = ("jerky", "abrupt", "rushed", "hasty", "hurried", "snappy", "twitchy", "violent", "frantic")
"""Adjectives of manner that complain of too much speed ("the first move is jerky"): the normal
form reads each as "too fast" (``text.normalize``), so the move becomes slower. Only the words
listed here are read so; another adjective of manner is not guessed at."""
MANNER_TOO_SLOW = ("sluggish", "laggy", "plodding", "lethargic", "glacial", "draggy", "poky", "pokey")
"""Adjectives of manner that complain of too little speed ("that's sluggish"): read as "too slow"."""


AS_IT_IS = r"is|are|was|were|looks?|seems?|gets?|got|ends? up|stays?|remains?|only|just|barely|hardly"
"""Words just before a fill level ("half full") that describe the glass as it is ("it is only half
full", "it looks barely full"), not a wish. ``amounts._COPULA`` and ``effects._DESCRIBED`` each
close the alternation with their own word for "even" (``not even`` in amounts, a bare ``even`` in
effects), then :data:`HEDGE` and the end of the text before the level."""
HEDGE = r"(?: (?:about|around|roughly|nearly|almost|like))?"
"""An optional hedge between such a word and the level ("it is only about half full")."""
