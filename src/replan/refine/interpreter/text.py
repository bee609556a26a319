"""Normalising a request and splitting it into clauses.

Normal form: lower case, contractions expanded ("don't" -> "do not"), hyphens between words
removed ("top-left" -> "top left"), number words turned into digits by ``text2num`` ("minus forty
five" -> "-45", "steps two and three" -> "steps 2 and 3", "the second step" -> "step 2"), quantities
said with fractions into decimals ("one and a half seconds" -> "1.5 seconds", "half a second" ->
"0.5 second"), every way of naming a target pose
("TP3", "target-pose_3", "pose 3", "waypoint 3") turned into "step 3", the degree sign into
" deg", and punctuation into separate tokens. Clauses are split at sentence ends, ";", and at
"then", "and then", "after that", and at "and" when a new verb follows.
"""

from __future__ import annotations

import re
from functools import lru_cache

from text_to_num import alpha2digit

from . import negation
from .stepnames import STEP_LIST, step_mentions
from .units import SECOND_WORDS, SECONDS
from .words import MANNER_TOO_FAST, MANNER_TOO_SLOW

ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6,
            "seventh": 7, "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12}
STEP_NOUNS = r"(?:steps?|poses?|target poses?|tps?|waypoints?|points?|positions?|moves?|movements?|ones?)"
"""Words that name a target pose after an ordinal ("the third point")."""

_CONTRACTIONS = [
    (r"\bcan't\b", "can not"), (r"\bwon't\b", "will not"), (r"\bshan't\b", "shall not"),
    (r"n't\b", " not"), (r"'re\b", " are"), (r"'ll\b", " will"), (r"'ve\b", " have"),
    (r"'d\b", " would"), (r"\b(it|that|there|what|here|he|she)'s\b", r"\1 is"), (r"\blet's\b", "let us"),
    (r"\bi'm\b", "i am"), (r"'s\b", ""),
]
_UNIT = r"(?:seconds?|secs?|s|minutes?|mins?|deg|litres?|liters?|ml|glass(?:es)?)"


def _fractions(text: str) -> str:
    """Quantities said with fractions: "1 and a half seconds" -> "1.5 seconds", "half a second" ->
    "0.5 second", "a second and a half" -> "1.5 second"."""
    text = re.sub(rf"\b(\d+) and a half {_UNIT}\b", lambda m: f"{int(m.group(1)) + 0.5:g} {m.group(0).split()[-1]}",
                  text)
    text = re.sub(rf"\b(\d+) {_UNIT} and a half\b", lambda m: f"{int(m.group(1)) + 0.5:g} {m.group(0).split()[1]}",
                  text)
    text = re.sub(r"\ba (second|minute) and a half\b", r"1.5 \1", text)
    text = re.sub(r"\b(?:a )?half an? (second|minute|sec)\b", r"0.5 \1", text)
    text = re.sub(r"\b(?:a )?quarter of an? (second|minute)\b", r"0.25 \1", text)
    return text


_ROTATION = r"(?:rotat|turn|tilt|twist|angle|tip|incline)"
"""The stems of the rotation words (``words.ROTATION_WORD``), for a bare value said about a rotation."""
_NO_UNIT = rf"(?!\s*(?:deg|degrees?|{SECOND_WORDS}|min|mins|minutes?|%|percent|ml|cl|l|times)\b)"
_ORDINAL_WORD = re.compile(rf"\b({'|'.join(ORDINALS)})\b")


_PART_OF = {"third": 0.33, "fifth": 0.2, "tenth": 0.1}
"""The parts of a second said as fractions beyond half and quarter ("a fifth of a second")."""


def _cardinals(text: str) -> str:
    """Cardinal number words to digits (``text2num``); ordinal words stay words: an ordinal is a
    step index only before a step noun, which ``_numbers`` has already read ("first of all",
    "wait a second")."""
    parts = _ORDINAL_WORD.split(text)
    return "".join(p if k % 2 else alpha2digit(p, "en", threshold=0) for k, p in enumerate(parts))


_CARDINAL_WORDS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_COMPARATIVES = (r"(?:faster|slower|quicker|longer|shorter|higher|lower|deeper|shallower|stiffer|softer|gentler|"
                 r"harder|further|more|less|a bit|a little|slightly|much)")
_STEP_VERB = (r"\b(?:swap|switch|exchange|interchange|remove|delete|drop|skip|omit|cut out|get rid of|duplicate|"
              r"copy|clone|repeat|move|reverse|flip|reorder)\b")
"""Verbs whose object is a step (the context of an ordinal said without its noun)."""


_ORD_ITEM = rf"(?:the )?(?:{'|'.join(ORDINALS)}|\d+(?:st|nd|rd|th))"
_LIST_SEP = r"\s*(?:,\s*(?:(?:and|or|&)\s+)?|(?:and|or|&)\s+)"
_LIST_END = (r"(?:\s+(?P<noun>" + STEP_NOUNS + r")\b|(?=\s*(?:[,.;:!?]|$|(?:should|must|need|needs|have|has|ought|"
             r"are|is|can|could|will|would|too|as well|also|please)\b)))")
_ORDINAL_LIST = re.compile(rf"(?<!\ba )(?<!\ban )(?<![\d.] )\b(?P<list>{_ORD_ITEM}(?:{_LIST_SEP}{_ORD_ITEM})+)"
                           + _LIST_END)
"""An enumeration of ordinals ("the first, the second and the third", "the 2nd, 3rd and 5th steps"):
a plan counts nothing but its steps, so the list names steps, when a step noun follows it or when
nothing follows that could be its noun (a verb, a punctuation mark, the end)."""
_CARDINAL_ITEM = r"(?:one|two|three|four|five|six|seven|eight|nine|ten|\d+)"
_CARDINAL_LIST = re.compile(rf"^(?P<lead>(?:(?:and|now|ok|okay|so|then|also) )*)(?P<list>{_CARDINAL_ITEM}"
                            rf"(?:{_LIST_SEP}{_CARDINAL_ITEM})+)(?=\s+(?:should|must|need to|needs to|have to|has to|"
                            r"ought to|are to|can|could|will|would)\b)")
"""An enumeration of bare numbers said as the subject of a wish ("one, two and four should touch
the tray"): only steps are numbered that way; said elsewhere a list of numbers may be values."""


def _said_as_steps(items: str) -> str:
    """The items of an enumeration ("the first , the 3rd and five") as a step list ("steps 1 , 3 and 5")."""
    numbers = [str(ORDINALS.get(w) or (int(w.rstrip("stndrh")) if w[0].isdigit() else _CARDINAL_WORDS.index(w) + 1))
               for w in re.findall(rf"{'|'.join(ORDINALS)}|\d+(?:st|nd|rd|th)?|"
                                   rf"\b(?:{'|'.join(_CARDINAL_WORDS)})\b", items)]
    return "steps " + " , ".join(numbers[:-1]) + " and " + numbers[-1]


_FIRST_AND_LAST = re.compile(rf"\bthe ({'|'.join(ORDINALS)}) (?:and|&) (?:the )?(?:last|final)"
                             + r"(?!\s+(?:" + STEP_NOUNS + r")\b)" + _LIST_END)
"""'the first and the last should take 3 s': an ordinal and the last, the noun left out (with the
noun, "the first and last steps" is the reference reader's)."""


def _ordinal_lists(text: str) -> str:
    """Enumerations of steps said by ordinals or, as a wish's subject, by bare numbers, as a step list."""
    text = _FIRST_AND_LAST.sub(lambda m: f"step {ORDINALS[m.group(1)]} and the last step", text)
    text = _CARDINAL_LIST.sub(lambda m: m.group("lead") + _said_as_steps(m.group("list")), text)
    return _ORDINAL_LIST.sub(lambda m: _said_as_steps(m.group("list")), text)


def _numbers(text: str) -> str:
    ords = "|".join(ORDINALS)
    # "add a sixth step": an indefinite ordinal is a new step at that position, not the step there now
    # ("a second step" is also "another step": left to the ordinal reading)
    text = re.sub(rf"\b(?:a|an|1) (?:new |additional |extra )?((?!second\b){ords}|\d+(?:st|rd|th)|[4-9]nd) (?:new )?"
                  rf"{STEP_NOUNS}\b",
                  lambda m: f"a new step at position {ORDINALS.get(m.group(1)) or int(m.group(1)[:-2])}", text)
    # "the opening move", "the starting step": the first step (not "the starting position": the approach
    # pose, read by the words of the start place)
    text = re.sub(r"\b(?:opening|initial|starting)(?= (?:steps?|moves?|movements?|motions?)\b)", "first", text)
    # "the fifth: 1.2 seconds": an ordinal said as the topic of the request, its noun left out, is a step
    text = re.sub(rf"^(?:the |and the |now the )?({ords})(?=\s*(?::|-))",  # not ",": a list
                  lambda m: f"step {ORDINALS[m.group(1)]}", text)
    text = re.sub(rf"(?:(?<=\band )|(?<=, )|(?<=; ))(?:the )?({ords})(?=\s*:)",  # "..., and the third: 1 s"
                  lambda m: f"step {ORDINALS[m.group(1)]}", text)
    text = _ordinal_lists(text)
    # "the second and the third step": the noun belongs to both ordinals
    text = re.sub(rf"\b({ords})\s+(and|or|&)\s+(?:the\s+)?({ords})\s+({STEP_NOUNS})\b",
                  r"\1 \4 \2 \3 \4", text)
    # "the step after the first", "the one that comes just before the third": an ordinal with its noun left
    # out next to a step said beside it is that step
    text = re.sub(rf"\b(the (?:step|pose|move|movement|position|waypoint|one|1) "
                  rf"(?:(?:that|which|what) (?:comes|is|goes) )?"
                  rf"(?:right |just |immediately |directly )?(?:after|before|following)) the ({ords})\b"
                  rf"(?!\s+(?:{STEP_NOUNS}|to last|last)\b)",
                  lambda m: f"{re.sub(r'following$', 'after', m.group(1))} step {ORDINALS[m.group(2)]}", text)
    # an ordinal with its noun left out is a step after a verb of editing steps ("swap the second and
    # the fourth", "delete the third"): nothing else in a plan is counted that way
    if re.search(_STEP_VERB, text):
        text = re.sub(rf"\bthe ({ords})(?=\s*(?:,|\.|;|$|(?:and|or|&|with|to|after|before|too|as well|please|now|"
                      rf"for me)\b))",
                      lambda m: f"step {ORDINALS[m.group(1)]}", text)
    # nominal ellipsis of the step noun where the request counts steps: "speed up the first step but
    # slow down the last", "make step 2 faster and the third slower" (the ordinal is a step, as its
    # parallel is)
    if re.search(rf"\b(?:{ords}|last|final) {STEP_NOUNS}\b|\bsteps? (?:\d|{'|'.join(_CARDINAL_WORDS)})\b", text):
        text = re.sub(rf"(?:(?<=\band )|(?<=\bbut )|(?<=\bor )|(?<=, )|(?<=\bas ))((?:not |then |also )?"
                      rf"(?:slow down |speed up |do |make |change )?the) ({ords}|last|final)"
                      rf"(?=\s*(?:[,.;!?]|$)|\s+(?:and|or|but|too|as well|please|instead|"
                      rf"{_COMPARATIVES})\b)",
                      lambda m: f"{m.group(1)} {m.group(2)} step", text)
    # an ordinal is a step index only before a step noun ("the second step", "the third one")
    text = re.sub(rf"\b({ords})(?=(?:\s+(?:to\s+last|last))?\s+{STEP_NOUNS}\b)",
                  lambda m: f"{ORDINALS[m.group(1)]}nd", text)
    text = re.sub(r"\b(\d+)(?:st|nd|rd|th)\b", r"\1nd", text)
    text = re.sub(rf"\b(\d+)nd\s+{STEP_NOUNS}\b", r"step \1", text)
    text = re.sub(r"\b(?:a )?half an? (second|minute|sec)\b", r"0.5 \1", text)  # before "second" can be an ordinal
    text = re.sub(r"\ban? (second|minute) and a half\b", r"1.5 \1", text)
    text = re.sub(r"\b(?:a )?quarter of an? (second|minute)\b", r"0.25 \1", text)
    text = re.sub(r"\b(?:a|1|one) (third|fifth|tenth) of an? (second|minute)\b",
                  lambda m: f"{_PART_OF[m.group(1)]:g} {m.group(2)}", text)  # "a tenth of a second": 0.1 second
    text = _cardinals(text)
    text = re.sub(r"\b(\d+(?:\.\d+)?) 2nd\b", r"\1 second", text)  # "one second": a duration, not an ordinal
    text = _fractions(text)
    # a value said with "minus" and no unit is an angle: durations, counts and steps are never negative
    text = re.sub(rf"\b(?:minus|negative)\s+(\d+(?:\.\d+)?)(?![\d.]){_NO_UNIT}", r"-\1 deg", text)
    text = re.sub(r"\b(?:minus|negative)\s+(\d)", r"-\1", text)
    # "45 not minus 45", "minus 45 instead of 45": the contrasted value shares the said one's unit (spoken.py)
    text = re.sub(r"(?<!step )(?<!steps )(?<![\d.-])(\d+(?:\.\d+)?)"
                  r"(?= (?:not|instead of|rather than) -\d+(?:\.\d+)? deg\b)", r"\1 deg", text)
    text = re.sub(r"(-\d+(?:\.\d+)? deg (?:not|instead of|rather than) )(\d+(?:\.\d+)?)(?![\d.])(?! ?(?:deg|s|sec|secs|"
                  r"seconds?|ml|%|percent|times)\b)", r"\1\2 deg", text)
    text = re.sub(rf"\b(be|to|at|is|are|becomes?|=|(?:make|set|put) (?:step \d+|it|that|this))\s+-(\d+(?:\.\d+)?)"
                  rf"(?![\d.]){_NO_UNIT}", r"\1 -\2 deg", text)  # typed: "step 3 should be -80"
    text = re.sub(rf"(?:(?<![\w.])\+ ?|\bplus\s+)(\d+(?:\.\d+)?) ?({SECOND_WORDS})\b(?! more| longer| extra)",
                  r"\1 \2 more", text)  # a signed duration ("+0.5 s apiece") is an increment
    text = re.sub(rf"(?<![\w.-])-(\d+(?:\.\d+)?) ?({SECOND_WORDS})\b(?! (?:less|shorter|fewer)\b)",
                  r"\1 \2 less", text)  # so is a negative one a decrement ("s3 -0.5s"): no duration is below 0
    # a factor typed as a product: "x1.5 slower", "*2 faster" as "1.5 times", "time x2" / "speed x2" as a ratio; a
    # bare "x2" (twice as long, or twice over?) is left unread
    text = re.sub(r"(?<![\w.])[x×*] ?(\d+(?:\.\d+)?)(?![\d.])(?= (?:slower|faster|quicker|longer|shorter|as)\b)",
                  r"\1 times", text)
    if re.search(r"\b(?:slower|faster|quicker|longer|shorter)\b", text):  # "slower pls, all steps x2": not dropped
        text = re.sub(rf"(?<![\w.])[x×*] ?(\d+(?:\.\d+)?)(?![\d.])(?! ?(?:{SECOND_WORDS}|deg|%|percent|times|"
                      r"slower|faster|quicker|longer|shorter|as)\b)", r"\1 times", text)
    text = re.sub(r"\b(?:(time|times|duration|durations|dur)|(speed|pace)) ?[x×*] ?(\d+(?:\.\d+)?)(?![\d.])(?! ?\w)",
                  lambda m: f"{m.group(3)} times as {'long' if m.group(1) else 'fast'}", text)
    text = re.sub(r"\b(\d+(?:\.\d+)?) ?(?:ms|msec|millisec(?:ond)?s?)\b", lambda m: f"{float(m.group(1)) / 1000:g} s",
                  text)  # "750 ms": a duration in seconds
    text = re.sub(r"\b(take|takes|taking|last|lasts|lasting) (?:a|1) (second|minute)\b(?! time)", r"\1 1 \2", text)
    text = re.sub(r"\bplus\s+(\d)", r"\1", text)
    text = re.sub(r"\b(\d+) ?x\b(?! ?\d)", r"\1 times", text)  # "do it 2x", "2x faster": a count or a ratio
    text = re.sub(r"(?<![\w.])\+(\d)", r"\1", text)
    text = re.sub(r"\b(\d+)(?:st|nd|rd|th)\b", r"\1nd", text)
    text = re.sub(r"\ba couple (?:of )?(?=(?:more |extra |other )?[a-z])", "2 ", text)  # "a couple more times"
    text = re.sub(r"\bhalf (?:a )?dozen\b", "6", text)  # "half a dozen times"
    text = re.sub(r"\b(?:a|one) dozen\b", "12", text)  # "a dozen times"
    text = re.sub(r"\b(\d+(?:\.\d+)?) (?:whole|full|entire|complete|long|solid|good) "
                  rf"(?=(?:{SECOND_WORDS}|minutes?|mins?)\b)", r"\1 ", text)  # "4 whole seconds": an intensifier
    text = re.sub(r"\b(?:to |in )?half (?:its|the|their|his|her|of (?:its|the|their)) "
                  r"(?:time|duration|durations|times)\b", "2 times as fast", text)  # "cut every step to half its time"
    text = re.sub(r"\b(?:to |in )?(?:double|twice) (?:its|the|their) (?:time|duration|durations)\b",
                  "2 times as slow", text)
    # a count said with a noun of runs: "4 cycles", "2 more rounds", "three passes" -> "4 times"
    text = re.sub(r"\b(\d+) ((?:more |extra |additional )?)(?:cycles?|rounds?|passes|pass|loops?|repetitions?|reps?|"
                  r"iterations?|laps?|runs?)\b(?! (?:of|per|each|apiece)\b)(?! (?:for )?\d)", r"\1 \2times", text)
    text = re.sub(r"\btwice\b", "2 times", text)
    text = re.sub(r"\bthrice\b", "3 times", text)
    text = re.sub(r"\bonce (?:more|again)\b", "1 more time", text)
    return text


_FILLERS = r"(?:um+|uh+|uhm+|erm*|hmm+|mm+|ah+)"
"""Hesitation sounds of a speech transcript: they say nothing and are dropped."""
_DISCOURSE = r"(?:yeah|yep|yup|yes|okay|ok|alright|right|so|and|well|oh|now)"
_APOLOGY = (r"(?:sorry|excuse me|pardon(?: me)?|apologies|forgive me)(?: (?:to|for) (?:be|being|bother|bothering|"
            r"trouble|troubling|interrupt|interrupting|ask|asking|nag|nagging|the|a|this|that|you|again|such|so)"
            r"(?: [a-z']+){0,4}?)?\s*(?:,|\.|!)\s*(?:but\s+)?")
"""An apology that prefaces a request ("sorry to be a pain, but ...", "sorry to bother you, ...",
"excuse me, ..."): politeness up to its comma, no instruction."""


_DIRT = (r"(?:mess|dirt|dirty (?:bit|part|spot|area)|stain|stains|spill|spills|crumbs|grime|gunk|muck|grease|"
         r"sticky (?:bit|part|spot|stuff)|smudge|smudges|residue|spot that needs (?:it|cleaning))")
"""What a person wants wiped, said as the thing on the surface."""
_NO_HURRY = (r"(?:there is |there's )?(?:no (?:rush|hurry|pressure|stress)|not urgent|whenever you can|"
             r"when(?:ever)? you get a chance|in your own time)(?: at all)?\s*,\s*(?:but|just)\s+")
"""A hedge that prefaces a request ("no rush, but I would love it if ...", "no pressure, just ..."):
said of the asking, not of the motion's speed; without "but" / "just" after it ("no rush", "there
is no hurry, take your time") it is a wish about the speed and stays."""
_INTERJECTIONS = r"(?:ugh+|meh+|argh+|sigh|welp|geez|jeez|gosh|oh|oh yeah|honestly|frankly|seriously|literally)"
"""Interjections and hedges that carry no request ("ugh, it keeps stabbing", "honestly i could have
poured it myself"): dropped where they stand alone (at the start or set off by commas)."""
_RECALL = r"(?:what was it|what(?:'s| is) it called|how do i put (?:it|this)|let me think|let me see)\s*,?\s*" \
          r"(?:oh\s*,?\s*)?(?:yeah|yes|right|ok|okay)?\s*,?"
"""A speaker searching for the words ("what was it oh yeah the first tilt"): says nothing."""
_THANKS = r"(?:(?:many |big )?thanks|thank you|thx|ty|cheers)(?: (?:so|very|a lot|so very) much| a lot| again)?" \
          r"(?: for (?:the|your|all the|all your) (?:help|patience|work|time|effort)(?: so far| until now)?)?"
"""Thanks: politeness, not a request ("thank you so much for the help so far.")."""


_TIME_ATTR = r"(?:duration|durations|time|times|timing|length|seconds|secs)"
_ANGLE_ATTR = r"(?:angle|angles|tilt|tilting|tilted|turn|turning|rotation|rotating|roll|pitch|yaw|orientation)"


def _operators(t: str) -> str:
    """Compound assignment said as a programmer types it: "tilting of TP3 -= 5 deg" is a change of
    the signed angle by -5 ("by -5 deg": -90 becomes -95), "the duration of step 1 += 0.5" a time
    0.5 s longer. The attribute before the operator says what changes; without one (or with both)
    the words stay as typed and the request is asked about."""
    def said(m: re.Match[str]) -> str:
        head, sign, value, unit = m.group(1), m.group(2), m.group(3), m.group(4) or ""
        time = re.search(rf"\b{_TIME_ATTR}\b", head) is not None or unit.startswith("s")
        angle = re.search(rf"\b{_ANGLE_ATTR}\b", head) is not None or unit.startswith("deg")
        if time == angle:
            return m.group(0)
        if time:
            return f"{head} {value} s {'more' if sign == '+' else 'less'}"
        return f"{head} by {'-' if sign == '-' else ''}{value} deg"
    return re.sub(rf"((?:^|(?<=[,;.]))[^,;=]*?)\s*([+-])=\s*(\d+(?:\.\d+)?)\s*(deg|{SECOND_WORDS})?\b",
                  said, t)


def _manner(t: str) -> str:
    """Adjectives of manner of the documented word classes (``words.MANNER_TOO_FAST`` /
    ``MANNER_TOO_SLOW``) as the speed complaints they are: "jerky" -> "too fast", "way too
    abrupt" -> "way too fast", "that's sluggish" -> "that's too slow"."""
    # "it goes there in too much of a hurry", "in such a rush": a manner of haste complained of
    t = re.sub(r"\bin (?:(?:way |far |much )?too much|such|so much|too big|too great|a big|a real)(?: of)? (?:a )?"
               r"(?:hurry|rush)\b", "too fast", t)
    # "snappier", "zippier": comparatives of a quick manner are "faster"; "floppy", "limp": an arm
    # that gives too much is too soft
    t = re.sub(r"\b(?:snappier|zippier|brisker|speedier|nippier|swifter|livelier)\b", "faster", t)
    t = re.sub(r"\b(?:(?:too|so|very|really|way too|far too|much too|a bit|a little|kind of|kinda|pretty) )?"
               r"(?:floppy|limp|saggy|mushy|wishy washy|flimsy|jelly like|noodly)\b", "too soft", t)
    for adjectives, said in ((MANNER_TOO_FAST, "fast"), (MANNER_TOO_SLOW, "slow")):
        words_ = "|".join(adjectives)
        t = re.sub(rf"\btoo (?:{words_})\b", f"too {said}", t)
        t = re.sub(rf"\b(?:so |very |really |quite |pretty |rather |kind of |kinda |a bit |a little )?(?:{words_})\b",
                   f"too {said}", t)
    # "the whole thing is slow (as molasses)": a bare "slow" after a copula describes, so complains
    t = re.sub(r"\b(is|are|was|were|feels?|felt|seems?|seemed|looks?|looked) (?:so |very |really |quite |pretty |"
               r"rather |kind of |kinda |a bit |a little |way |super |painfully |incredibly )?slow(?! enough)\b"
               r"(?: as (?:molasses|a snail|a turtle|treacle|hell|anything))?", r"\1 too slow", t)
    return t


def _shorthand(t: str) -> str:
    """Shorthand of typed requests: milliseconds ("750 ms" -> "0.75 s"), "sped it up" as the
    imperative "speed it up", and "to" for "too" before an adjective of a complaint ("take to
    long"): "to" cannot stand there as a preposition or an infinitive (after a copula or a degree
    word, "is way to slow", see :func:`normalize`)."""
    t = re.sub(r"(?<![\w.])(\d+(?:\.\d+)?) ?(?:ms|msec|msecs|millisecs?|milliseconds?)\b",
               lambda m: f"{float(m.group(1)) / 1000:g} s", t)
    t = re.sub(r"\bsped(?= (?:it |this |that |things |everything |them |the \w+ )?up\b)", "speed", t)
    t = re.sub(r"\bto (?=(?:long|much|many|far|steep|abrupt|jerky|sluggish|quickly|slowly)\b)", "too ", t)
    t = re.sub(r"\b(stiffness|compliance|impedance) ?= ?", r"\1: ", t)  # "stiffness=high" as "stiffness: high"
    return t


def _typed(t: str) -> str:
    """Step notation of a researcher typing fast ("s2" / "st2" is step 2 already: ``spoken.typed_shorthand``):
    "s2..s4" and "steps 2...4" are steps 2 to 4;
    "3<->4" (with or without "swap") steps 3 and 4 swapped (its abbreviated words: ``spelling._SHORT``)."""
    t = re.sub(r"\b(?:s|st|stp|steps? ?)(\d+) ?\.{2,3} ?(?:s|st|stp|steps? ?)?(\d+)\b", r"steps \1 to \2", t)
    def swap(m: re.Match[str]) -> str:
        said = f"steps {m.group(1)} and {m.group(2)}"
        return said if re.search(r"\b(?:swap|switch|exchange|trade|flip)\b", t) else f"swap {said}"
    return re.sub(r"(?:\bsteps? )?(?<![\w.])(\d+) ?(?:<->|<>|↔) ?(?:steps? )?(\d+)\b", swap, t)


def _speech(t: str) -> str:
    """What a speech transcript adds and says nothing: hesitations ("um", "uh"), the filler "like"
    after a discourse marker or a hesitation ("so like that last one", "um like steps 2 3") or
    before a comparative or a degree ("tilt it like further"), an
    apology before the request; and "yeah" / "yep" inside a request, which ends one sentence and
    starts the next ("put it on low yeah low is good": an instruction, then a confirmation)."""
    t = re.sub(rf"(?:^|(?<=[\s,]))(?:{_FILLERS})(?=[\s,.!?]|$)", " ", t)
    t = re.sub(rf"(?:^|(?<=[,.!?;]))\s*{_INTERJECTIONS}\s*(?:[,.!?]+|$|(?=\s))", " ", t)
    t = re.sub(rf"(?:^|(?<=\s)){_RECALL}(?=\s)", " ", t)
    t = re.sub(rf"(?:^|(?<=[,.!?;]))\s*{_THANKS}\s*(?:[,.!?]+|$)", " . ", t)
    t = re.sub(rf"(?:^|(?<=\s)|(?<=,))((?:{_DISCOURSE} )*)like(?= )", lambda m: m.group(1) if m.group(1) or
               m.start() == 0 else m.group(0), t)
    t = re.sub(r"\blike (?=(?:[a-z]+er|more|less|further|much|way|a bit|a little|really|super|so)\b)", "", t)
    t = re.sub(rf"^\s*{_APOLOGY}", "", t)
    t = re.sub(rf"(?:^|(?<=[,.!?;]))\s*{_NO_HURRY}", " ", t)
    t = re.sub(rf"(?<=[,.!?;])\s*{_APOLOGY}", " ", t)
    t = re.sub(r"(?<=[a-z0-9]) (?:yeah|yep|yup)(?: ,)? (?=[a-z0-9])", " . ", t)
    t = re.sub(r"(?:\s*,)+", ",", re.sub(r",(?:\s*,)+", ",", t))  # "the stiffness, um, set it": one comma left
    return re.sub(r"\s+", " ", t).strip()


_REPAIR_STRONG = (r"(?:no wait|wait no|no no|no sorry|no,? sorry|sorry|i mean|i meant|or rather|oops|actually no|wait|"
                  r"no,? actually|no,? make (?:it|that)|no,? scratch that|scratch that)")
_REPAIR_NO = r"no"
_ONSET_FUNCTION = {"the", "a", "an", "at", "to", "on", "in", "into", "over", "above", "by", "for", "from", "after",
                   "before", "with", "step", "steps", "and", "of", "it", "make", "be"}
_REPAIR = re.compile(rf"(?:\s*,\s*|\s+)(?P<marker>{_REPAIR_STRONG}|{_REPAIR_NO})\s*,?\s+(?P<repair>\S.*)$")


_SWAPPABLE = tuple(frozenset(group.split()) for group in (
    "stiffer softer firmer looser tighter gentler harder faster slower quicker longer shorter higher lower deeper "
    "shallower further closer farther nearer steeper flatter more less",  # comparatives
    "left right top bottom upper middle centre center",  # sides of a place
    "above below under over touching",  # heights
    "high medium low stiff soft firm",  # levels
))
"""Word classes of a word-level self-repair ("make it stiffer no wait softer"): a single word said
after a repair marker replaces the last word of the same class before it, where no stretch before
the marker begins the way the repair does."""


def _swap_word(words_: list[str], word: str) -> int | None:
    """Where the word ``word`` repairs one of the same class among the last three before the marker."""
    for group in _SWAPPABLE:
        if word in group:
            hits = [k for k in range(max(0, len(words_) - 3), len(words_)) if words_[k] in group]
            # "not quicker, i meant slower": a contrast said with the repair, which the reader of
            # revisions reads whole
            negated = bool(hits) and hits[-1] > 0 and words_[hits[-1] - 1] in ("not", "no", "never")
            return hits[-1] if hits and not negated else None
    return None


def _self_repairs(t: str) -> str:
    """A self-repair of speech: "add a step at the end no wait at the beginning" is "add a step at
    the beginning". The repair replaces the stretch before the marker that begins the way the repair
    begins (its onset: the first word, with the next one where the first is a function word), at
    most eight words back; a bare "no" needs an onset of two words. Without such a stretch the words
    stay as said (and a marker left unread is reported, so the request is asked about)."""
    for _ in range(3):
        changed = False
        for m in _REPAIR.finditer(t):
            head, repair = t[:m.start()], m.group("repair").split()
            bare = m.group("marker") == "no" and not re.match(r"\s*,", m.group(0))
            words_ = head.split()
            onsets = [repair[:2]] if repair[0] in _ONSET_FUNCTION and len(repair) > 1 else []
            if not bare or (repair[0] in ("the", "a", "an") and len(repair) > 1):
                onsets.append(repair[:1])  # "put the right rim no the center": a noun phrase for a noun phrase
            number = re.fullmatch(r"-?\d+(?:\.\d+)?", repair[0])
            at = None
            for onset in onsets:
                n = len(onset)
                hits = [k for k in range(max(0, len(words_) - 8), len(words_) - n + 1) if words_[k:k + n] == onset]
                if hits:
                    at = hits[-1]
                    break
            if at is None and number and not bare:  # "3 seconds sorry 4 seconds": a number repairs a number
                hits = [k for k in range(max(0, len(words_) - 4), len(words_))
                        if re.fullmatch(r"-?\d+(?:\.\d+)?", words_[k])]
                at = hits[-1] if hits else None
            if at is None and not bare:  # "stiffer no wait softer": one word repairs one word of its class
                swap = _swap_word(words_, repair[0])
                if swap is not None:
                    t = " ".join(words_[:swap] + repair[:1] + words_[swap + 1:] + repair[1:])
                    changed = True
                    break
            if at is None:
                continue
            t = " ".join(words_[:at] + repair)
            changed = True
            break
        if not changed:
            break
    return t


@lru_cache(maxsize=4096)
def normalize(text: str) -> str:
    """The normal form of a request (see the module docstring)."""
    t = text.lower()
    t = re.sub(r"\bexc\.?(?= )", "except", t)  # "all faster exc. s1": a researcher's "except"
    t = (t.replace("’", "'").replace("‘", "'").replace("“", '"').replace("”", '"')
         .replace("−", "-").replace("–", "-").replace("—", " , ").replace("…", " . "))
    t = re.sub(r"\s*(?:°|º|˚)\s*", " deg ", t)
    t = re.sub(r"\b(\d+(?:\.\d+)?)\s*(?:degrees?|degs?)\b", r"\1 deg", t)
    t = re.sub(r"\bdegrees?\b", "deg", t)
    t = _typed(t)
    t = _operators(t)
    for pattern, repl in _CONTRACTIONS:
        t = re.sub(pattern, repl, t)
    t = t.replace("mid-point", "midpoint").replace("mid point", "midpoint")
    t = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", t)
    t = re.sub(r"(?<=[a-z])_(?=\d)", " ", t)
    t = negation.negated_all(t)  # "apart from step 1, no step should ...": no repair of "step 1"
    # a step reference repaired in speech: "step four no wait step three" is step three
    t = re.sub(r"\b(?:steps?|poses?|tps?|waypoints?) [\w.-]+(?:\s*,?\s*(?:no wait|wait no|no no|no,? sorry|sorry|"
               r"i mean|i meant|or rather|wait|oops)\b|\s*,\s*no\b|\s+no\s*,)\s*,?\s*"
               r"(?=(?:steps?|poses?|tps?|waypoints?) \w)", "", t)
    # "it is not supposed to be that stiff", "step 2 was meant to touch": the deontic "be supposed /
    # meant / intended to" is the modal "should" (its negation included), so the negation scopes over
    # what follows as in "it should not be that stiff"
    t = re.sub(r"\b(?:is|are|was|were|am|be) (not |never )?(?:really |actually |even )?(?:supposed|meant|intended|"
               r"expected|designed) to\b", lambda m: "should " + (m.group(1) or ""), t)
    t = re.sub(r"\b(?:every single|each and every|every last|each single)\b", "every", t)
    # "it is a touch rushed": "a touch" after a verb of being or seeming is a degree, no contact
    t = re.sub(r"\b((?:is|are|was|were|feels?|felt|seems?|looks?|gets?|got|goes|went|sounds?) )a touch "
               r"(?!of\b)(?=[a-z])", r"\1a bit ", t)
    # "at step 4 it just hovers over the tray, make it touch": the surface after a present-tense verb of
    # hovering is the state seen, not a wish for "above" (the wish that follows reads; before: step 4 kept above)
    t = re.sub(r"\b((?:hovers|floats|is hovering|is floating|keeps hovering|keeps floating|stays hovering)(?: \w+)?) "
               r"(?:over|above) (?:the |its )?(?:tray|surface|it)\b", r"\1", t)
    t = _shorthand(_manner(t))
    t = _speech(t)
    t = re.sub(r"\b((?:[a-z]+ ){1,3})\1", r"\1", t)  # speech repetitions: "to to low", "can we can we"
    t = re.sub(r"\bthe (two|three|four|five|\d+) middle(?: ones\b)?", r"the middle \1 steps", t)  # "the 2 middle ones"
    # "the second last step", "2nd-last step", "the one just before the end": the step before the last
    t = re.sub(r"\b(second|2nd)[ -]last\b", r"\1 to last", t)
    t = re.sub(r"\bthe (?:1|one|step) (?:right |just |immediately |directly )?before the end\b", "the penultimate step",
               t)
    # "the second to last should touch", "2nd-to-last: touch": the step before the last, its noun left out
    t = re.sub(r"(?:\bthe |^|(?<=[,;:.] ))(?:second|2nd|next) to last\b(?! (?:\w+ )?(?:tilts?|turns?|corners?|edges?|"
               r"rims?|steps?|ones?|1s?|poses?|moves?|points?|times?|of|but|before|after|seconds?|s|deg)\b)",
               "the penultimate step", t)
    # "it is way to slow": the typed "to" of a degree before an adjective is "too" (not "to slow it down")
    t = re.sub(r"\b((?:is|are|was|were|it's|its|wa+y|far|much|a bit|a little|just|all|seems?|looks?|feels?|so) )"
               r"to (?=(?:slow|fast|quick|jerky|long|short|steep|deep|shallow|far|high|low|much|little|stiff|soft|"
               r"hard)\b(?! (?:down|up|it|the|them|this|that)\b))",
               r"\1too ", t)
    # "add a stop at the top edge": a stop said as a noun, with an article and a place, is a new step
    # (the verb "stop" is a halt)
    t = re.sub(r"\b(a|an|another|1 more|one more|extra|new|additional|the) (?:stop|stopover|halt)\b"
               r"(?= (?:at|on|by|over|above|right at|just at|between|after|before|in the|,)\b)", r"\1 step", t)
    # "a touch less": a degree, no contact; "a second faster": 1 second
    t = re.sub(r"\ba (?:touch|tad|hair) (?=(?:less|more|[a-z]{2,}er|[a-z]{2,}ly)\b)", "a bit ", t)
    # "please to tilt little bit less" (a learner drops the article): the degree "a little (bit)"
    t = re.sub(r"(?<!\ba )(?<!\bvery )(?<!\bso )(?<!\btoo )(?<!\bthis )(?<!\bthat )(?<!\bthe )(?<!\bhow )"
               r"\blittle (bit )?(?=(?:less|more|slower|faster|quicker|longer|shorter|further|farther|deeper|higher|"
               r"lower|harder|softer|stiffer|gentler|slowly|quickly|gently)\b)",
               lambda m: "a bit " if m.group(1) else "a little ", t)
    t = re.sub(r"(?<!half )(?<!quarter )(?<! of )\ba second (?=(?:faster|slower|quicker|longer|shorter|sooner|later|"
               r"less|more|off)\b)", "1 second ", t)
    t = _self_repairs(negation.before_repairs(_numbers(t)))
    # "repeat the last 2 steps 2 more times": a count of more runs right after a step noun is no step
    # number ("steps 2"); a comma keeps them apart
    t = re.sub(r"\b((?:first|last|final|middle|next|previous|other) (?:\d+ )?(?:steps|poses|points|ones)|both steps|"
               r"the steps|these steps|those steps|them all) (\d+ (?:more|extra|additional|other) times?)\b",
               r"\1 , \2", t)
    # "make step 3 the first one" (read "the step 1"): the step moved to the start
    t = re.sub(r"\b(?:make|let) (step \d+) (?:be )?the (?:very )?(?:step 1|first)\b(?! (?:and|,) step\b)",
               r"move \1 to the start", t)
    # "cut step 2's time in half": by half; "twice as long as it does now": the ratio, "now" its base
    t = re.sub(r"\b((?:cut|cuts|cutting|split|chop|slice)\b(?: \w+){0,6}?) in half\b", r"\1 by half", t)
    t = re.sub(r"\b(as (?:long|slow|fast|quick|quickly|slowly)) as (?:it (?:does|is|takes|did|was)|"
               r"they (?:do|are|take)|before|now|currently|at the moment)"
               r"(?: (?:now|currently|at the moment|right now|today))?\b", r"\1", t)
    # "put step 4 wherever step 2 is": the same place as step 2 (not with "move", which also reorders)
    t = re.sub(r"\b(?:put|place|send|bring|take) (step \d+) (?:to |over to )?(?:wherever|where) (step \d+) "
               r"(?:is|was|goes|sits|is now|currently is)\b", r"put \1 at the same place as \2", t)
    # "step 1 is 0.6 s too long": the time said is the error, a change against it ("0.6 s shorter")
    t = re.sub(rf"\b(\d+(?:\.\d+)?) ?{SECONDS} too (long|slow|short|quick|fast)\b",
               lambda m: f"{m.group(1)} s {'shorter' if m.group(2) in ('long', 'slow') else 'longer'}", t)
    t = re.sub(r"\blike (?=-?\d)", "", t)  # the hedge "like" before a number ("to like -85") says nothing
    if re.search(rf"\b{_ROTATION}", t):  # "turn it less, 45 is enough": the bare value of a rotation is its angle
        t = re.sub(r"(?<![\w.-])(?<!step )(?<!steps )(-?\d+(?:\.\d+)?)(?= (?:is|would be|will be|should be|"
                   r"would do|will do|should do) (?:enough|plenty|fine|sufficient|ok|okay)\b)", r"\1 deg", t)
    # a researcher's shorthand: "s3 -> 2s" ("s3" is step 3: spoken.typed_shorthand), "->" sets it,
    # "s2 slower + s4 touch" ("+" joins wishes)
    t = re.sub(r"\s*(?:->|=>|→)\s*", " -> ", t)
    t = re.sub(r"(?<=[a-z\d]) \+ (?=[a-z])", " and ", t)
    t = re.sub(r"\b(?:target\s*pose|tp|waypoint|way\s+point|pose|keypose|key\s+pose)\s*"
               r"(?:number\s*|#\s*|no\.?\s*)?(\d+)\b", r"step \1", t)
    t = re.sub(r"\b(?:target\s*poses|tps|waypoints|poses)\s+(\d+)", r"steps \1", t)
    # "raise point 2": a point by its number is a step (never a point's name and a number after it: "the
    # mid point 2 s", "the center point 90 deg")
    t = re.sub(rf"(?<!mid )(?<!middle )(?<!center )(?<!centre )(?<!end )\bpoint (\d+)\b(?! ?(?:{SECOND_WORDS}|"
               r"min|minutes?|deg|degrees?|%|percent|times?|mm|cm|m)\b)(?!\.\d)", r"step \1", t)
    t = re.sub(r"\bstep\s*(?:number\s*|#\s*|no\.?\s*)(\d+)", r"step \1", t)
    # "everything after step 1": a quantifier restricted by a step position ranges over steps, not the surface
    t = re.sub(r"\b(?:everything|anything|all)( (?:after|following|from|since|except|but|apart from|other than|"
               r"besides) (?:the )?(?:step \d+|approach(?= (?:step|pose|move|movement|motion)\b| |$)))",
               r"all the steps\1", t)
    t = re.sub(r"\ball the steps (?:but|apart from|other than|besides) (?=(?:the )?(?:step \d+|approach)\b)",
               "all the steps except ", t)  # "everything but the approach": an exception, no contrast
    t = re.sub(r"\bsteps?(\d+)\b", r"step \1", t)
    # "the 2nd and 3rd steps": the first ordinal of the list is a step too
    t = re.sub(r"\b(?:the )?(\d+)(?:st|nd|rd|th)( ?,? (?:and|or|&) )step (\d+)", r"step \1\2step \3", t)
    # time given to a step: "give step 4 an extra second", "add 2 s to step 3" -> "make step 4 1 s longer"
    # ("give step 1 3 seconds", without extra / more, sets the time)
    t = re.sub(r"\b(?:give|add) (step \d+) (?:(?:an? |another )?(?:extra |more |additional )(?:(\d+(?:\.\d+)?) ?)?|"
               rf"(\d+(?:\.\d+)?) (?:extra |more |additional )){SECONDS}\b",
               lambda m: f"make {m.group(1)} {m.group(2) or m.group(3) or 1} s longer", t)
    # (a step said by its place in the plan, "give the last step an extra second": the same, said as "add")
    t = re.sub(r"\bgive (the (?:very )?(?:last|final|penultimate|first|second|third|next|previous) "
               r"(?:step|pose|move|1)) "
               r"(?:(?:an? |another )?(?:extra |more |additional )(?:(\d+(?:\.\d+)?) ?)?|"
               rf"(\d+(?:\.\d+)?) (?:extra |more |additional )){SECONDS}\b",
               lambda m: f"add {m.group(2) or m.group(3) or 1} s to {m.group(1)}", t)
    t = re.sub(rf"\badd (?:an? |(\d+(?:\.\d+)?) ?)?(?:extra |more )?{SECONDS} (?:to|onto|on) (step \d+)\b",
               lambda m: f"make {m.group(2)} {m.group(1) or 1} s longer", t)
    # "step 3 needs an extra 0.75 s", "another 2 seconds on step 1", "2 extra seconds": an increment
    # of a time, said as an amount added ("N s more"), not the time it becomes
    t = re.sub(rf"\b(?:an? |another )(?:extra |additional |more )?(\d+(?:\.\d+)?) ?{SECONDS}\b"
               r"(?! (?:more|longer|less|shorter|extra)\b)"
               rf"|\b(?:an? |another )(?:extra |additional ){SECONDS}\b"
               rf"|\b(\d+(?:\.\d+)?) ?(?:extra|additional) {SECONDS}\b",
               lambda m: f"{m.group(1) or m.group(2) or 1} s more", t)
    # "it keeps going to the top right corner but the mess is at the bottom right": a place visited,
    # contrasted with where the dirt is, is that place replaced ("go to Y instead of X")
    t = re.sub(rf"\b(?:(?:it|you|the (?:robot|arm|sponge)) )?(?:keeps?|kept|always|only) (?:going|goes|moving|moves|"
               rf"heading|heads|wiping|wipes|cleaning|cleans|visiting|visits|going over|scrubbing|scrubs) "
               rf"(?:to |over |at |on |in )?(?:the )?(?P<x>(?:[a-z]+ ){{0,3}}?[a-z]+)\s*,? (?:but|while|when|whereas) "
               rf"(?:all )?(?:the |my )?{_DIRT} (?:is|are|was|were|sits|sit|lies|is all|is mostly|is actually|"
               rf"is really) (?:at|in|on|over|near|around|by) (?:the )?(?P<y>(?:[a-z]+ ){{0,3}}[a-z]+)"
               rf"(?=\s*(?:[,.;!?]|$))",
               lambda m: f"go to the {m.group('y')} instead of the {m.group('x')}", t)
    # "I want the whole wipe done in 8 seconds", "make the entire pour quicker": the task said as a
    # noun with a time or a speed is the whole motion (its total), not a wish to wipe or to pour
    if re.search(rf"\b\d+(?:\.\d+)? ?(?:{SECOND_WORDS}|minutes?|mins?)\b|\b(?:faster|slower|quicker|longer|"
                 r"shorter|quickly|slowly|speed|time)\b", t):
        t = re.sub(r"\bthe (?:whole|entire|full|complete) (?:wipe|wiping|clean|cleaning|scrub|scrubbing|pour|pouring|"
                   r"run|cycle|routine|sequence|job|task|operation)\b(?! (?:of|the|a|it)\b)", "the whole motion", t)
    # "do it in 8 s", "finish in 8 seconds", "the whole motion done in 8 s": a time within which the
    # whole task is done is its total, not each step's (a step named keeps its own: "make step 2 in 3 s")
    if not re.search(r"\bsteps? \d|\b(?:first|second|third|fourth|fifth|last|final) (?:step|pose|one|move)\b", t):
        t = re.sub(r"\b((?:do|does|done|doing|finish|finishes|finished|complete|completes|completed|run|runs|get|"
                   r"gets|got) (?:(?:it|this|that|everything|all|it all|the whole motion|the whole thing) )?"
                   r"|the whole motion (?:done |finished |completed )?)((?:with)?in|under) (\d+(?:\.\d+)?) ?"
                   rf"({SECOND_WORDS}|minutes?|mins?)\b(?! (?:in total|total|overall|altogether)\b)"
                   r"(?: flat| tops| max| or less)?", r"\1\2 \3 \4 in total", t)
    # "TP3: angle -80, duration 2.5": a bare number after a word of time is seconds (after an
    # attribute of time nothing else can be meant); "let the last one run 3 s": a time a step runs
    # is its duration, not a count of runs
    t = re.sub(r"\b(duration|time|timing|length)(\s*(?::|=|of|to|at|is|should be|->)?\s*)(\d+(?:\.\d+)?)\b"
               rf"(?!\s*(?:{SECOND_WORDS}|ms|minutes?|mins?|deg|degrees?|%|percent|times|x)\b)(?!\.\d)",
               r"\1\2\3 s", t)
    t = re.sub(rf"\b(run|runs|running|last|lasts|go|goes|going) (?:for )?(\d+(?:\.\d+)?) ?({SECOND_WORDS})\b",
               r"take \2 \3", t)
    # "i only want the first 3 steps", "keep just the first 2": a wish to keep a head of the plan is the
    # rest of it deleted
    t = re.sub(r"\b(?:i )?(?:only want|only need|just want|just need|want only|need only|keep only|only keep|"
               r"keep just|just keep)(?: to keep)? the first (\d+)(?: steps| poses| points| ones)?(?=\s*(?:[,.;!]|$))",
               r"delete all the steps after step \1", t)
    # "make step 5 turn the same as step 1 does": the same angle as that step (a verb of the attribute
    # said with "the same as")
    t = re.sub(r"\b(?:turn|turns|turned|rotate|rotates|rotated|tilt|tilts|tilted|twist|twists|be turned|be rotated|"
               r"be tilted) (?:exactly )?(?:the same|the same way|just like|like|as) (?:as )?(?:the )?(step \d+)"
               r"(?: (?:does|did|is|was|do))?\b", r"have the same angle as \1", t)
    t = re.sub(r"\b(the same (?:angle|rotation|orientation|time|duration|speed|height|position|place) as (?:the )?"
               r"step \d+) "
               r"(?:does|did|is|was|has|had)\b", r"\1", t)
    # "i do not want the sponge to rotate (on any step)": a negated wish of a rotation is no rotation
    t = re.sub(r"\b(?:i |we )?(?:(?:do not|never|would not|would rather not) (?:want|need|like)(?: (?:the \w+|it|you|"
               r"them))? to|(?:would )?rather not (?:have|let|see) (?:the \w+|it|them))"
               r" (?:rotate|turn|twist|spin|rotating|turning)(?: at all)?\b", "no rotation", t)
    # "don't speed it up, i want step 3 slower": a negated speed wish before the speed wished says nothing
    t = re.sub(r"(?:^|(?<=[,.;] ))(?:please )?(?:do not|never|no need to|you do not need to) (?:speed|hurry|rush)"
               r"(?: it| things| anything| them| this| that| everything)? up\s*,\s*(?:but |just |instead )?"
               r"(?=.*\b(?:slower|slowly|faster|quicker|more time|less time|longer|shorter|\d+(?:\.\d+)? ?s)\b)", "", t)
    # "a pathetic amount of water", "a measly trickle": too little poured
    # (not "a tiny bit more": a degree)
    t = re.sub(r"\b(?:a |such a |the )?(?:pathetic|measly|meagre|meager|paltry|pitiful|stingy|miserable|"
               r"laughable) (?:amount|drop|dribble|trickle|splash|quantity)(?: of)?\b", "too little", t)
    # "tilt 2 should be -60 not -45": a tilt counted by its step's number is that step's tilt
    t = re.sub(r"\btilt ([1-9])(?= (?:should|must|needs|has|is|was|->|:|=)\b)", r"step \1 tilt", t)
    # "run the steps in reverse order", "do them backwards": the order reversed
    t = re.sub(r"\b(?:run|do|execute|play|perform|go through|visit) (the steps|all the steps|the poses|them|it|"
               r"everything|the whole thing|the points) (?:in reverse(?: order)?|backwards?|in the opposite order|"
               r"in reversed order|the other way round|the other way around|from last to first)\b",
               "reverse all the steps", t)
    t = re.sub(r"\b(?:reverse|invert|flip) the (?:order|sequence)(?: of (?:the |all the )?(?:steps|poses|points|"
               r"motion|path))?\b", "reverse all the steps", t)
    # "the move to the bottom left corner is too jerky": the motion that arrives at a point is the step
    # at it (its time is that motion's), not a new visit of the point
    t = re.sub(r"\bthe (?:move|movement|motion|trip|path|way|transition|travel|ride|run|stretch|segment|bit|part) "
               r"(?:over |down |up |across |back )?(?:to|towards|toward|into|onto) the (?=(?:[a-z-]+ ){0,3}?"
               r"(?:corner|edge|center|centre|middle|mid point|midpoint)\b)", "the step at the ", t)
    # "go back and forth between steps 3 and 4 four times": the two steps done again in turn, not a
    # place between them (the count says the runs in total, as "repeat steps 3 and 4 four times")
    t = re.sub(r"\b(?:(?:go|goes|going|move|moving|wipe|wiping|run|do|travel|shuttle)\s+)?back and forth\s+"
               rf"(?:between|over|across|on)\s+(?:the\s+)?({STEP_LIST})",
               lambda m: f"repeat {m.group(1)}" if len(step_mentions(m.group(1))[0].steps) > 1 else m.group(0), t)
    # "keep wiping between steps 4 and 5, say five times": with a count, the task's stroke between two
    # steps is those two steps done again (as "back and forth between"), not a place between them
    t = re.sub(r"\b(?:(?:keep|keeps|kept|continue|continues) (?:on )?)?(?:wip(?:e|es|ing|ed)|scrub(?:s|bing|bed)?|"
               r"rub(?:s|bing|bed)?|clean(?:s|ing|ed)?|polish(?:es|ing|ed)?|sweep(?:s|ing)?|scour(?:s|ing|ed)?|mop(?:s|ping|ped)?|"
               r"wash(?:es|ing|ed)?) (?:\w+ ){0,2}?(?:between|across|over)\s+(?:the\s+)?"
               r"(steps? \d+\s+(?:and|to|-|&)\s+(?:step\s+)?\d+)\b"
               r"(?=[^.;?!]*?\b(?:\d+ times|twice|thrice|over and over|again and again|repeatedly)\b)",
               r"repeat \1", t)
    # "a full 3 seconds", "a good 2 s", "a whole second": the intensifier of a quantity says no more than it
    t = re.sub(rf"\b(?:a |an )?(?:full|whole|good|solid|entire) (?=\d+(?:\.\d+)? ?(?:{SECOND_WORDS}|min|mins|"
               r"minutes?)\b)", "", t)
    t = re.sub(r"\ba (?:full|whole|good|solid|entire) (second|minute)\b", r"1 \1", t)
    # "whatever comes right after the center", "what follows step 2", "the one that precedes the last step":
    # the step next to it, as "the step after the center" (never a new visit of the point)
    t = re.sub(r"\b(?:whatever|what|the (?:step|pose|move|1|thing)(?: that| which| what)?) "
               r"(?:comes?|goes|is|happens|is done)"
               r" ((?:right |just |immediately |directly )?(?:after|before)) ", r"the step \1 ", t)
    t = re.sub(r"\b(?:whatever|what|the (?:step|pose|move|1|thing)(?: that| which)?) (?:follows|comes next after) ",
               "the step after ", t)
    t = re.sub(r"\b(?:whatever|what|the (?:step|pose|move|1|thing)(?: that| which)?) precedes ", "the step before ", t)
    # "drop it to -30", "lower step 2 to 2 seconds": a value said after a verb of lowering is the value to set,
    # never a deletion ("drop step 2") nor the held object put down ("drop it")
    t = re.sub(r"\b(?:drop|lower|reduce|decrease|bring down|take down|dial back|cut)( (?:it|that|this|that 1|this 1|"
               r"step \d+|the (?:tilt|angle|rotation|duration|time) (?:of|on|at|for) step \d+))(?: down| back)? to "
               rf"(?=-?\d+(?:\.\d+)?(?: ?(?:deg|degrees?|°|{SECOND_WORDS}))?(?: *(?:[,;.]|$|and\b|please\b)))",
               r"set\1 to ", t)
    # "everything that is left", "whatever remains", "the ones that are left": the steps that remain (after
    # a deletion said before), never the left side nor the whole surface
    t = re.sub(r"\b(?:everything|all|whatever|what|anything|the (?:ones|1s|1|steps|poses|points|moves)|those)"
               r"(?: of them)? "
               r"(?:that |which |who )?(?:is |are |remains? |is still |are still )?(?:left|remaining|remains?)"
               r"(?: over)?(?! (?:side|edge|corner|half|part|rim|mid ?point|of)\b)", "all the remaining steps", t)
    # after a verb of placing, "to the end" is where the step goes, not the end of a range ("step 2 to the end")
    t = re.sub(r"\b((?:move|moving|shift|put|bring|place|relocate) (?:the )?step \d+) to the (very )?end\b",
               r"\1 at the \2end", t)
    # a list said without commas, as a transcript writes it: "steps 2 3 4 5" -> "steps 2 , 3 , 4 , 5"
    t = re.sub(rf"\b(steps (?:\d+ ){{1,10}}\d+)\b(?! ?(?:{SECOND_WORDS}|deg|times)\b)",
               lambda m: re.sub(r"(?<=\d) (?=\d)", " , ", m.group(1)), t)
    t = re.sub(r"(\d)(?:-\s*|\s+-\s+)(\d)", r"\1 - \2", t)  # a range; "step 3 -80" is a sign, said "minus 80"
    t = re.sub(r"\b(step \d+)\s*-\s*(?=step \d)", r"\1 - ", t)  # "tp2-tp5": a range
    t = re.sub(r"(?<!\d)\.(?!\d)|[,;:!?()\"]", lambda m: f" {m.group(0)} ", t)
    t = re.sub(r"(?<=\d)\.(?=\s|$)", " . ", t)
    t = re.sub(r"\s+", " ", t).strip()
    # "not the left edge, the right edge, step 4 belongs at the right edge": a contrast said first and
    # then said again as a whole clause is one request (the clause), not a second edit of its own
    t = re.sub(r"^(?:no , )?not (?:the )?((?:[a-z]+ ){0,3}[a-z]+) (?:, )?(?:but |rather |but rather )?(?:the )?"
               r"((?:[a-z]+ ){0,3}[a-z]+) [,:.;] (?=.*\bstep \d+\b.*\bthe \2\b)", "", t)
    return negation.rewrite(t)  # negation, contrast and self-repair around a change (negation.py)


_VERB_AFTER_AND = (
    r"(?:add|insert|include|append|go|goes|move|moves|pass|continue|reach|visit|travel|head|come|"
    r"return|remove|delete|skip|drop|omit|swap|switch|exchange|repeat|do|make|change|modify|set|put|"
    r"substitute|replace|rotate|turn|tilt|clean|wipe|scrub|wash|touch|keep|start|finish|end|stop|"
    r"lift|raise|lower|pour|fill|use|take|slow|speed|it|then|after|afterwards|finally|also|"
    r"bump|increase|decrease|reduce|crank|dial|shorten|lengthen|extend|loosen|tighten|soften|give|hold)"
)
_IMPERATIVE = (r"(?:add|insert|include|append|go|move|remove|delete|skip|drop|swap|switch|repeat|make|change|set|put|"
               r"replace|rotate|turn|tilt|touch|lift|raise|lower|slow|speed|bump|increase|decrease|reduce|give|let)")
_SUBJECT = r"(?:(?:you|it|the robot|robot|we|i|he|she|then|also|please|please also)\s+)*"
_MODAL = r"(?:(?:should|will|must|can|could|would|shall|have to|has to|need to|needs to|want to|"\
         r"wants to|are going to|is going to|also|then|please)\s+)*"
_SPLIT = re.compile(
    r"\s*(?:(?<!\S)[.;!?](?!\S)|\bthen\b|,\s*and\s+after\s+that\b|\band\s+after\s+that\b|\bafter\s+that\b|"
    r"\bafterwards\s*,|\bnext\s*,|\band\s+finally\b|\bfinally\s*,"
    rf"|\band\s+(?=after\s+{_SUBJECT}{_MODAL}(?:go|move|add|continue|reach|pass|visit)\b)"
    rf"|\band\s+(?={_SUBJECT}{_MODAL}{_VERB_AFTER_AND}\b)"
    r"|\band\s+(?=(?:have|let|get)\s+(?:step\s+\d|the\s+(?:last|first|final)\b))"  # "and have step 5 turn"
    r"|,\s*and\s+(?=step\s+\d+\s+(?:should|must|needs?\s+to|has\s+to|is\s+to|will|can|could)\b)"
    # ", and i would rather it tilted less", ", and could you ...": a new wish said with its speaker
    r"|,\s*and\s+(?=(?:(?:i|we)\s+(?:would\s+)?(?:rather|like|love|prefer|want)|(?:could|can|would)\s+you)\b))\s*"
)
_COMPLETE_COMMA = re.compile(r"(?<=\S) , (?=(?:please |just |only |now )?(?:" + _IMPERATIVE[3:] + r"\b"
                             r"|step \d+ (?:should|must|needs? to|has to|is to|will|can|could)\b)")
_COMPLETE_END = re.compile(r"\b(?:as (?:it is|they are)|alone|fine|good|ok|okay|unchanged|untouched|the same|"
                           r"right|perfect|correct)$")
_DELETED_END = re.compile(r"^(?:please |just |and |now )*(?:delete|remove|drop|skip|omit|get rid of) (?:the )?"
                          r"steps? \d+(?: (?:,|and|, and) \d+)*$")
"""A comma after a clause that is complete ("keep steps 2 and 3 as they are, make step 4 touch",
"leave step 2 alone, ...", "step 3 is fine, rotate step 4") before an imperative verb or another
step's wish: two wishes, two scopes. A deletion is complete too (``_DELETED_END``) where what follows
names a step of its own ("delete step 2, make step 3 take 3 s", "remove step 1, step 3 should ...";
not "delete step 4, drop it")."""


def split_clauses(normal: str) -> list[str]:
    """The clauses of a normalised request, in order, without empty ones."""
    out = []
    parts: list[str] = []
    for piece in _SPLIT.split(normal):
        start = 0
        for m in _COMPLETE_COMMA.finditer(piece):
            before = piece[start:m.start()].strip()
            if _COMPLETE_END.search(before) or (
                    _DELETED_END.search(before) and re.match(r"[^,]*\bsteps? \d", piece[m.end():])):
                parts.append(piece[start:m.start()])
                start = m.end()
        parts.append(piece[start:])
    for part in parts:
        part = re.sub(r"^(?:\s*(?:,|and|then|so|but|also|please|ok|okay)\b\s*)+", "", part)
        part = re.sub(r"(?:\s*(?:,|and|then|please)\s*)+$", "", part).strip()
        part = re.sub(rf"^after\s+(?={_SUBJECT}{_MODAL}(?:go|move|add|continue|reach|pass|visit)\b)", "", part)
        if part:
            out.append(part)
    return out


__all__ = ["normalize", "split_clauses"]
