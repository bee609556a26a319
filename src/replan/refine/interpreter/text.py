"""Normalising a request and splitting it into clauses.

Normal form: lower case, contractions expanded ("don't" -> "do not"), hyphens between words
removed ("top-left" -> "top left"), number words turned into digits ("minus forty five" -> "-45",
"step two" -> "step 2", "the second step" -> "step 2nd"), every way of naming a target pose
("TP3", "target-pose_3", "pose 3", "waypoint 3") turned into "step 3", the degree sign into
" deg", and punctuation into separate tokens. Clauses are split at sentence ends, ";", and at
"then", "and then", "after that", and at "and" when a new verb follows.
"""

from __future__ import annotations

import re

UNITS = {"zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
         "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13,
         "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18,
         "nineteen": 19}
TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fourty": 40, "fifty": 50, "sixty": 60,
        "seventy": 70, "eighty": 80, "ninety": 90}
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
_NUMBER_WORD = "|".join([*UNITS, *TENS, "hundred", "a hundred"])
_NUMBER_RUN = re.compile(rf"\b(?:{_NUMBER_WORD})(?:(?:\s+|-)(?:and\s+)?(?:{_NUMBER_WORD}))*\b")


def _number_value(words: str) -> int | None:
    total, current = 0, 0
    for w in re.split(r"[\s-]+", words):
        if w in ("and", "a"):
            continue
        if w in UNITS:
            current += UNITS[w]
        elif w in TENS:
            current += TENS[w]
        elif w == "hundred":
            current = max(current, 1) * 100
        else:
            return None
    return total + current


def _numbers(text: str) -> str:
    def repl(m: re.Match[str]) -> str:
        value = _number_value(m.group(0))
        return m.group(0) if value is None else str(value)
    ords = "|".join(ORDINALS)
    # "the second and the third step": the noun belongs to both ordinals
    text = re.sub(rf"\b({ords})\s+(and|or|&)\s+(?:the\s+)?({ords})\s+({STEP_NOUNS})\b",
                  r"\1 \4 \2 \3 \4", text)
    # an ordinal is a step index only before a step noun ("the second step", "the third one")
    text = re.sub(rf"\b({ords})(?=(?:\s+(?:to\s+last|last))?\s+{STEP_NOUNS}\b)",
                  lambda m: f"{ORDINALS[m.group(1)]}nd", text)
    text = re.sub(r"\b(\d+)(?:st|nd|rd|th)\b", r"\1nd", text)
    text = re.sub(rf"\b(\d+)nd\s+{STEP_NOUNS}\b", r"step \1", text)
    text = _NUMBER_RUN.sub(repl, text)
    text = re.sub(r"\b(?:minus|negative)\s+(\d)", r"-\1", text)
    text = re.sub(r"\bplus\s+(\d)", r"\1", text)
    text = re.sub(r"(?<![\w.])\+(\d)", r"\1", text)
    text = re.sub(r"\b(\d+)(?:st|nd|rd|th)\b", r"\1nd", text)
    text = re.sub(r"\btwice\b", "2 times", text)
    text = re.sub(r"\bthrice\b", "3 times", text)
    text = re.sub(r"\bonce (?:more|again)\b", "1 more time", text)
    return text


def normalize(text: str) -> str:
    """The normal form of a request (see the module docstring)."""
    t = text.lower()
    t = (t.replace("’", "'").replace("‘", "'").replace("“", '"').replace("”", '"')
         .replace("−", "-").replace("–", "-").replace("—", " , ").replace("…", " . "))
    t = re.sub(r"\s*(?:°|º|˚)\s*", " deg ", t)
    t = re.sub(r"\b(\d+(?:\.\d+)?)\s*(?:degrees?|degs?)\b", r"\1 deg", t)
    t = re.sub(r"\bdegrees?\b", "deg", t)
    for pattern, repl in _CONTRACTIONS:
        t = re.sub(pattern, repl, t)
    t = t.replace("mid-point", "midpoint").replace("mid point", "midpoint")
    t = re.sub(r"(?<=[a-z])-(?=[a-z])", " ", t)
    t = re.sub(r"(?<=[a-z])_(?=\d)", " ", t)
    t = _numbers(t)
    t = re.sub(r"\b(?:target\s*pose|tp|waypoint|way\s+point|pose|keypose|key\s+pose)\s*"
               r"(?:number\s*|#\s*|no\.?\s*)?(\d+)\b", r"step \1", t)
    t = re.sub(r"\b(?:target\s*poses|tps|waypoints|poses)\s+(\d+)", r"steps \1", t)
    t = re.sub(r"\bstep\s*(?:number\s*|#\s*|no\.?\s*)(\d+)", r"step \1", t)
    t = re.sub(r"\bsteps?(\d+)\b", r"step \1", t)
    t = re.sub(r"(\d)\s*-\s*(\d)", r"\1 - \2", t)
    t = re.sub(r"(?<!\d)\.(?!\d)|[,;:!?()\"]", lambda m: f" {m.group(0)} ", t)
    t = re.sub(r"(?<=\d)\.(?=\s|$)", " . ", t)
    return re.sub(r"\s+", " ", t).strip()


_VERB_AFTER_AND = (
    r"(?:add|insert|include|append|go|goes|move|moves|pass|continue|reach|visit|travel|head|come|"
    r"return|remove|delete|skip|drop|omit|swap|switch|exchange|repeat|do|make|change|modify|set|put|"
    r"substitute|replace|rotate|turn|tilt|clean|wipe|scrub|wash|touch|keep|start|finish|end|stop|"
    r"lift|raise|lower|pour|fill|use|take|slow|speed|it|then|after|afterwards|finally|also)"
)
_SUBJECT = r"(?:(?:you|it|the robot|robot|we|i|he|she|then|also|please|please also)\s+)*"
_MODAL = r"(?:(?:should|will|must|can|could|would|shall|have to|has to|need to|needs to|want to|"\
         r"wants to|are going to|is going to|also|then|please)\s+)*"
_SPLIT = re.compile(
    r"\s*(?:(?<!\S)[.;!?](?!\S)|\bthen\b|,\s*and\s+after\s+that\b|\band\s+after\s+that\b|\bafter\s+that\b|"
    r"\bafterwards\s*,|\bnext\s*,|\band\s+finally\b|\bfinally\s*,"
    rf"|\band\s+(?=after\s+{_SUBJECT}{_MODAL}(?:go|move|add|continue|reach|pass|visit)\b)"
    rf"|\band\s+(?={_SUBJECT}{_MODAL}{_VERB_AFTER_AND}\b))\s*"
)


def split_clauses(normal: str) -> list[str]:
    """The clauses of a normalised request, in order, without empty ones."""
    out = []
    for part in _SPLIT.split(normal):
        part = re.sub(r"^(?:\s*(?:,|and|then|so|but|also|please|ok|okay)\b\s*)+", "", part)
        part = re.sub(r"(?:\s*(?:,|and|then|please)\s*)+$", "", part).strip()
        part = re.sub(rf"^after\s+(?={_SUBJECT}{_MODAL}(?:go|move|add|continue|reach|pass|visit)\b)", "", part)
        if part:
            out.append(part)
    return out


__all__ = ["normalize", "split_clauses"]
