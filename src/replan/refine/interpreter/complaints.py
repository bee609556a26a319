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

import re
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum

from replan.bt import SemanticLabel
from replan.bt.payload import Vertical

from ..backend import Question
from .lexicon import IPMention, Lexicon, RegionMention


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
    UNVISITED = "a place never visited"
    """A place of the surface that no step visits: where to add the visit is the person's choice (asked)."""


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
_ABRUPT = re.compile(r"\b(?:snap|snaps|snapping|snapped|jerk\w*|abrupt\w*|jolt\w*|yank\w*|lurch\w*|sudden\w*)\b")
_TWISTING = re.compile(r"\b(?:twist\w*|wiggl\w*|swivel\w*|rotat\w*|turn|turns|turning|spin|spins|spinning)\b")
_TWIST_COMPLAINT = re.compile(
    r"\b(?:it|the \w+|that) keeps\b|\b(?:useless|pointless|unnecessary|senseless|annoying|no point|no need|not needed|"
    r"a waste|does nothing|achieves nothing|for nothing|why does it)\b")
_KEEPS = re.compile(r"\b(?:keeps|useless|pointless|unnecessary|no need)\b")
_BACK_AND_FORTH = re.compile(r"\b(?:back and forth|to and fro|from side to side|around|all over the place)\b")
_SECONDS_FOR = re.compile(r"\b(?P<s>\d+(?:\.\d+)?) (?:full |whole |entire |long )?(?:s|sec|secs|seconds?) "
                          r"(?:for|on|to do|just for) (?P<what>(?:the |that |this )?[a-z0-9 ]+?)"
                          r"(?= \?| ,| \.| is\b| seems\b| feels\b| that\b| are\b|$)")
_TOO_MUCH = re.compile(r"\b(?:silly|too long|too slow|sluggish|ages|forever|waste\w*|excessive|overkill|ridiculous|"
                       r"absurd|crazy|pointless|unnecessary|way too much|too much|a lot|a drag|painful)\b")
_POURED_NOW = re.compile(r"\b(?:only|just|barely|hardly|merely) (?:\w+ ){0,3}?"
                         r"(?:half|quarter|third|\d+ ?(?:ml|percent)|full|filled|a bit|a little|some)\b")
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
_SUBJECT = re.compile(r"\b(?:it|this|that|he|she|they|the \w+|robot|arm|step \d+)\b")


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


def _steps(numbers: Sequence[int]) -> str:
    if len(numbers) == 1:
        return f"step {numbers[0]}"
    return "steps " + ", ".join(str(k) for k in numbers[:-1]) + f" and {numbers[-1]}"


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


def read(normal: str, labels: Sequence[SemanticLabel], durations: Sequence[float], lex: Lexicon, reference: str,
         pouring: bool) -> Complaint | None:
    """The complaint in the normalised request ``normal`` with the request that removes it, from the
    plan's ``labels`` and ``durations``; None where ``normal`` says no symptom of the lexicon or no
    fact of the plan fits it."""
    seconds = _SECONDS_FOR.search(normal)
    if seconds is not None and _TOO_MUCH.search(normal[seconds.end():] + " " + normal[:seconds.start()]):
        said = float(seconds.group("s"))  # "2 seconds for the first move is silly": its own duration, too long
        if any(abs(d - said) < 0.05 for d in durations):
            return Complaint(Symptom.OVERLONG, f"make {seconds.group('what').strip()} faster")
        return None
    if _WISH.search(normal):
        return None  # "they go too deep, just make them touch": the remedy is said; the ordinary reading takes it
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
        return Complaint(Symptom.SHORT, f"make {_steps(above)} touch the {reference}") if above else None
    if surface and named is not None and not numbers and _said(_NEVER_THERE, normal):
        missing = sorted(ip for ip in named if all(label.ip != ip for label in labels))
        if len(missing) == 1 and len(named) == 1:
            return _unvisited(normal, missing[0], labels)
        if not missing and len(named) == 1:  # "it never goes to the top left corner" where steps 1 and 2 do
            (ip,) = named
            at = [k for k in range(1, n + 1) if labels[k - 1].ip == ip]
            return Complaint(Symptom.UNVISITED, normal, Question(
                f"'{normal.strip()}': the plan does go to the {ip} ({_steps(at)}). What should change there? "
                f"(say e.g. 'make {_steps(at)} touch the {reference}', or 'delete {_steps(at)}')",
                (), (normal.strip(),), ()))
    if _ABRUPT.search(normal):
        last, first = bool(_LAST.search(normal)), bool(_FIRST.search(normal))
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
    if pouring and _POURED_NOW.search(normal) and _NOT_ENOUGH.search(normal):
        return Complaint(Symptom.SHORT_POUR, "pour more")
    return None


__all__ = ["Complaint", "Symptom", "read"]
