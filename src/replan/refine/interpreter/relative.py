"""Relative references read against the plan: steps named by their place in it, beside the
last change, by what they share with another step, by a generic place noun the plan settles, or
by their order among several visits of a point.

"Same for the last one", "now the opening move too", "no, not that one, the step after it" (by
position, or beside the focus: the steps the last applied request changed); "as long as the step
after it", "the same time step 1 has", "where the first step is" (compared with another step);
"instead of the corner" said of a step at a corner, "the corner you started at", "the two edge
steps" (a generic place noun); "whichever step sits at the left edge", "the one where it starts
tipping" (described by what happens there); "of the two top-left corner steps, the later one"
(picked by order). Each rewrite says the description as "step N" (or as the point's full name), in
the words the existing readers read, and reports what it read. A description the plan does not
settle stays as said (the readers ask as before), or, where the plan contradicts a count it says,
is asked about.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from replan.bt import BehaviorTree, SemanticLabel

from ..backend import Focus
from .references import Resolved


@dataclass(frozen=True)
class Rewrite:
    """A request with steps said by number where the plan settles a description (``text``), what
    was read (``resolved``), and the descriptions the plan contradicts (``unsettled``: "the two
    center steps" where one step is at the center), which are asked about, never guessed."""

    text: str
    resolved: tuple[Resolved, ...] = ()
    unsettled: tuple[str, ...] = ()


_ONE = r"(?:1|one|step|pose|move|movement|position|waypoint|point)"
"""The nouns of one step (the normal form writes "one" as "1")."""
_FOCUS = r"(?:it|that|this|that 1|this 1|that step|this step|the 1 (?:you|we) (?:just )?changed)"
_FIRST = re.compile(rf"\bthe (?:very )?(?:first|opening|initial|starting) {_ONE}\b")
_LAST = re.compile(rf"\bthe (?:very )?(?:last|final|closing|concluding|ending) {_ONE}\b(?! (?:but|before|after)\b)")
_PENULTIMATE = re.compile(rf"\bthe (?:penultimate|(?:second|2nd) (?:to )?last|last but 1|next to last) {_ONE}\b"
                          rf"|\bthe {_ONE} (?:right |just |immediately |directly )?before the (?:last|final)"
                          rf"(?: {_ONE})?\b")
_NEXT = re.compile(rf"\bthe (?:next|following|subsequent) {_ONE}\b(?! (?:after|before)\b)"
                   rf"|\bthe {_ONE} (?:right |just |immediately |directly )?(?:after|following) {_FOCUS}\b")
_PREVIOUS = re.compile(rf"\bthe (?:previous|preceding|prior) {_ONE}\b(?! (?:after|before)\b)"
                       rf"|\bthe {_ONE} (?:right |just |immediately |directly )?before {_FOCUS}\b")
_THE_STEP = re.compile(r"\bthe (step \d+)\b")
"""'now the step 1 too': the normal form's "step 1" for "the first one" keeps its determiner."""


def positional(normal: str, n_steps: int, focus: Focus | None) -> tuple[str, tuple[Resolved, ...]]:
    """``normal`` (a normalised request) with the steps named by position ("the last one", "the
    opening move", "the one before the last") or beside the focus ("the next one", "the step after
    it") said as "step N", in a trajectory of ``n_steps`` steps; what was read, in order.

    Args:
        normal: the request in the normal form of ``text.py``.
        n_steps: the number of steps of the trajectory the focus addresses.
        focus: the steps the last applied request touched, numbered in the current plan; None
            when there is none (then only the positions in the plan are read).
    """
    found: list[Resolved] = []

    def to(k: int | None) -> Callable[[re.Match[str]], str]:
        def sub(m: re.Match[str]) -> str:
            if k is None or not 1 <= k <= n_steps:
                return m.group(0)
            found.append(Resolved(m.group(0), (k,)))
            return f"step {k}"
        return sub

    steps = focus.steps if focus is not None and focus.steps and max(focus.steps) <= n_steps else ()
    out = _PENULTIMATE.sub(to(n_steps - 1 if n_steps >= 2 else None), normal)
    out = _FIRST.sub(to(1), out)
    out = _LAST.sub(to(n_steps), out)
    out = _NEXT.sub(to(max(steps) + 1 if steps else None), out)
    out = _PREVIOUS.sub(to(min(steps) - 1 if steps else None), out)
    out = _THE_STEP.sub(r"\1", out)
    return out, tuple(found)


_WORD_OF = {"duration": "duration", "time": "time", "timing": "time", "speed": "speed", "pace": "speed",
            "angle": "angle", "tilt": "angle", "rotation": "rotation", "turn": "angle", "orientation": "orientation",
            "heading": "heading", "height": "height", "position": "position", "place": "place", "spot": "place",
            "location": "place", "point": "point"}
"""What a step has that another can copy, said as the word the equative grammar reads
(``grammar._SAME``: "the same angle as step 4")."""
_REF = (rf"(?:the )?step (?P<k>\d+)|the (?:very )?(?P<first>first|opening|initial|starting) {_ONE}"
        rf"|the (?:very )?(?P<last>last|final|closing|concluding|ending) {_ONE}"
        rf"|the (?P<pen>penultimate|(?:second|2nd) (?:to )?last|next to last) {_ONE}"
        rf"|the {_ONE} (?:right |just |immediately |directly )?(?P<side>after|before|following) {_FOCUS}"
        rf"|the (?P<near>next|following|subsequent|previous|preceding) {_ONE}")
_PROVERB = (r"(?: (?:has|have|had|uses|used|does|did|takes|took|gets|got|lasts|lasted|runs|ran|is at|was at|"
            r"is|was|goes to|goes|went to|sits at|sits|stands at|is given|currently has|has now|has right now|"
            r"is set to|uses now))?(?: (?:now|right now|currently|already|at the moment))?")
_COPIED = re.compile(rf"\b(?:the )?same (?P<what>{'|'.join(_WORD_OF)}) (?:(?:as|like) (?:in |at |for )?|"
                     rf"(?:that |which )?)(?P<ref>{_REF}){_PROVERB}\b")
_AS_AS = re.compile(rf"\bas (?P<what>long|slow|slowly|fast|quick|quickly|much|far) as (?P<ref>{_REF}){_PROVERB}\b")
_WHERE = re.compile(rf"\b(?:to |at |over |on )?(?:exactly |just )?where (?P<ref>{_REF})"
                    rf" (?:is|was|sits|stands|goes|went|ends up|starts|is now|is right now|currently is)\b")
_OF = re.compile(rf"\b(?P<lead>give|giving|gives|set|use) (?P<to>step \d+) the (?P<what>{'|'.join(_WORD_OF)}) "
                 rf"(?:of|from) (?P<ref>{_REF})\b")
_SUBJECT = re.compile(r"\bstep (\d+)\b")


def _step_of(m: re.Match[str], n_steps: int, subject: int | None) -> int | None:
    """The step a complement's reference names: by number, by position, or beside ``subject``
    (the step the clause is about, said before it)."""
    if m.group("k"):
        k = int(m.group("k"))
    elif m.group("first"):
        k = 1
    elif m.group("last"):
        k = n_steps
    elif m.group("pen"):
        k = n_steps - 1
    elif subject is None:
        return None
    elif (m.group("side") or m.group("near")) in ("after", "following", "next", "subsequent"):
        k = subject + 1
    else:
        k = subject - 1
    return k if 1 <= k <= n_steps and k != subject else None


def equatives(normal: str, n_steps: int) -> tuple[str, tuple[Resolved, ...]]:
    """A step compared with another, said the way the equative grammar reads it: "the same
    duration step 2 has" -> "the same duration as step 2"; "as long as the step after it" (it: the
    step the clause names) -> "as long as step 3"; "as long as the first move does" -> "as long as
    step 1" (a pro-verb, not a condition); "put step 5 where the first step is" -> "put step 5 at
    the same place as step 1"; "give step 4 the angle of step 2" -> "give step 4 the same angle as
    step 2". A reference that names no other step of the plan stays as said."""
    found: list[Resolved] = []

    def subject_before(at: int, text: str) -> int | None:
        said = [int(k) for k in _SUBJECT.findall(text[:at])]
        return said[-1] if len(set(said)) == 1 else None

    def ref(m: re.Match[str], text: str) -> int | None:
        k = _step_of(m, n_steps, subject_before(m.start(), text))
        if k is not None and not m.group("k"):
            found.append(Resolved(m.group("ref"), (k,)))
        return k

    def copied(m: re.Match[str], text: str) -> str:
        k = ref(m, text)
        return m.group(0) if k is None else f"the same {_WORD_OF[m.group('what')]} as step {k}"

    def as_as(m: re.Match[str], text: str) -> str:
        k = ref(m, text)
        return m.group(0) if k is None else f"as {m.group('what')} as step {k}"

    def where(m: re.Match[str], text: str) -> str:
        if not m.group(0).startswith("to ") and re.search(r"\b(?:move|moves|moving|shift|shifts|reorder)\b",
                                                          text[:m.start()]):
            return m.group(0)  # "move step 4 where step 2 is": its place, or its position in the order
        k = ref(m, text)
        return m.group(0) if k is None else f" at the same place as step {k}"

    def of(m: re.Match[str], text: str) -> str:
        k = ref(m, text)
        return m.group(0) if k is None else \
            f"{m.group('lead')} {m.group('to')} the same {_WORD_OF[m.group('what')]} as step {k}"

    out = normal
    for pattern, sub in ((_COPIED, copied), (_AS_AS, as_as), (_WHERE, where), (_OF, of)):
        out = pattern.sub(lambda m, text=out, f=sub: f(m, text), out)  # type: ignore[misc]
    return re.sub(r"\s+", " ", out).strip(), tuple(found)


_QUALIFIERS = frozenset(("left", "right", "top", "bottom", "upper", "lower", "mid", "middle", "midpoint", "point",
                         "front", "back", "near", "far"))
"""Words of an interaction point's name that say which one, not what kind of place it is."""
_COUNTS = {"2": 2, "two": 2, "both": 2, "3": 3, "three": 3, "4": 4, "four": 4}


def _heads(ips: tuple[str, ...]) -> dict[str, tuple[str, ...]]:
    """Generic place nouns -> the (normalised) points they could be: a noun shared by several
    points' names ("corner": the four corners, "rim": both rims)."""
    by: dict[str, list[str]] = {}
    for ip in ips:
        for w in dict.fromkeys(ip.split()):
            if w not in _QUALIFIERS:
                by.setdefault(w, []).append(ip)
    return {w: tuple(names) for w, names in by.items() if len(names) > 1}


def generic_places(normal: str, at: list[str], ips: tuple[str, ...]) -> Rewrite:
    """Generic place nouns that the plan settles, said as the point they are (``at``: each
    step's point, normalised; ``ips``: the reference object's points, normalised):

    - a place rejected or described for the one step the request names by number ("step 1 should
      go to the center instead of the corner", "step 2 is below the rim, raise it"): the point of
      that kind that step is at now;
    - where the motion starts or ends ("back to the corner you started at"): the first (last)
      step's point, when it is of that kind;
    - steps named by the kind of their place ("the two edge steps", "both rim poses"): the steps
      at points of that kind, when as many as said.

    A noun the plan does not settle (the step is at no point of that kind, two steps named, a
    count that does not match) stays as said, and the lexicon asks which point is meant."""
    heads = _heads(ips)
    if not heads or not at:
        return Rewrite(normal)
    unsettled: list[str] = []
    nouns = "|".join(sorted(heads, key=len, reverse=True))
    found: list[Resolved] = []
    out = normal
    named = list(dict.fromkeys(int(k) for k in _SUBJECT.findall(out)))

    def kind_of(step: int, noun: str) -> str | None:
        ip = at[step - 1] if 1 <= step <= len(at) else None
        return ip if ip in heads[noun] else None

    if len(named) == 1:
        step = named[0]
        rejected = re.compile(rf"\b(?P<lead>(?:instead of|rather than|away from|not (?:at|on|over|in|to)|and not) )"
                              rf"the (?P<noun>{nouns})\b(?! (?:steps?|poses?|1s?|ones?|midpoint|point)\b)")
        described = re.compile(rf"\bstep {step} (?P<lead>(?:is|sits|stays|hangs|ends up|was|remains|dips|sinks)"
                               rf"(?: (?!to\b|towards?\b|into\b|onto\b)\w+){{1,2}} )"
                               rf"the (?P<noun>{nouns})\b(?! (?:steps?|poses?|1s?|ones?|midpoint|point)\b)")

        def own(m: re.Match[str]) -> str:
            ip = kind_of(step, m.group("noun"))
            if ip is None:
                return m.group(0)
            found.append(Resolved(f"the {m.group('noun')}", (step,)))
            return m.group(0)[:m.end("lead") - m.start()] + f"the {ip}"

        out = rejected.sub(own, out)
        out = described.sub(own, out)
    # "the step in the corner" (one step at a corner), "the last corner" (the last step at a corner): a
    # step described by the kind of its place, when the plan settles which step
    kind_step = re.compile(rf"\b(?:the (?:step|1|pose|move|movement|bit|part) (?:at|in|on|over|by) (?:the )?|"
                           rf"the (?:very )?(?P<rank>first|last|final) )(?P<noun>{nouns})\b"
                           rf"(?! (?:steps?|poses?|1s?|ones?|midpoint|point|mid|edge|of)\b)")

    def one_of_kind(m: re.Match[str]) -> str:
        steps = [k for k in range(1, len(at) + 1) if kind_of(k, m.group("noun"))]
        if not steps or (m.group("rank") is None and len(steps) != 1):
            return m.group(0)
        if m.group("rank") and all(at.count(at[k - 1]) > 1 for k in steps):
            return m.group(0)  # "the last rim" where each rim is visited twice: a point, or a visit of it?
        k = steps[0] if m.group("rank") == "first" else steps[-1]
        found.append(Resolved(m.group(0), (k,)))
        return f"step {k}"

    out = kind_step.sub(one_of_kind, out)
    ends = re.compile(rf"\bthe (?P<noun>{nouns}) (?:that |where |which )?(?:you|it|we|i|the robot|the arm) "
                      rf"(?:(?P<start>started|start|starts|began|begin|begins|set off|came from)|"
                      rf"(?:ended|end|ends|finished|finish|finishes|stopped|stop))(?: (?:at|from|in|on|with))?\b")

    def end(m: re.Match[str]) -> str:
        step = 1 if m.group("start") else len(at)
        ip = kind_of(step, m.group("noun"))
        if ip is None:
            return m.group(0)
        found.append(Resolved(m.group(0), (step,)))
        return f"the {ip}"

    out = ends.sub(end, out)
    names = "|".join(re.escape(ip) for ip in sorted(ips, key=len, reverse=True))
    kinds = re.compile(rf"\b(?:(?:all|each of|both of|all of) )?(?:the |those |these )?(?:(?P<n>{'|'.join(_COUNTS)}) )?"
                       rf"(?P<noun>{names}|{nouns}) (?:steps|poses|ones|1s|positions|stops|visits)\b")

    def steps_of_kind(m: re.Match[str]) -> str:
        noun = m.group("noun")
        steps = [k for k in range(1, len(at) + 1) if (at[k - 1] == noun if noun in ips else kind_of(k, noun))]
        said = _COUNTS.get(m.group("n") or "")
        if said is not None and said != len(steps):
            unsettled.append(f"'{m.group(0)}': the plan has {len(steps)} step{'' if len(steps) == 1 else 's'} at "
                             f"{'the ' + noun if noun in ips else ('an ' if noun[0] in 'aeiou' else 'a ') + noun}")
        if len(steps) < 2 or (said is not None and said != len(steps)):
            return m.group(0)
        found.append(Resolved(m.group(0), tuple(steps)))
        return "steps " + " , ".join(map(str, steps[:-1])) + f" and {steps[-1]}"

    out = kinds.sub(steps_of_kind, out)
    # "both steps at the top left corner should touch", "make all the poses on the right rim slower": the
    # steps at that point, said as the subject (never a destination: "move both steps to the corner")
    located = re.compile(rf"(?:^|(?<=[,;] )|(?<=\band )|(?<=\bmake )|(?<=\blet )|(?<=\bhave ))"
                         rf"(?:(?:all|each of|both of|all of) )?(?:the |those |these )?(?:(?P<n>{'|'.join(_COUNTS)}) )?"
                         rf"(?:steps|poses|ones|1s|positions|stops|visits|moves) (?:that (?:are|sit|go|stop) |"
                         rf"which (?:are|sit|go|stop) |located |sitting |placed )?(?:at|on|over|in) "
                         rf"the (?P<noun>{names}|{nouns})\b(?! (?:steps?|poses?|1s?|ones?|midpoint|point)\b)")
    out = located.sub(steps_of_kind, out)
    return Rewrite(re.sub(r"\s+", " ", out).strip(), tuple(found), tuple(unsettled))


_FREE_RELATIVE = re.compile(r"\b(?:whichever|whatever|which ever|what ever) (?:step|pose|1|move|position)\b")
"""'whichever step sits at the left edge': the step there, said as the definite description the
reader of described steps reads ("the step that sits at the left edge")."""
_HALFWAY_ALONG = re.compile(r"\b(?:halfway|half way|midway|mid way) (?:along|down|up|on|across) (?=the \w+ edge\b)")
"""'halfway along the left edge': the edge's mid point, which is where that edge's name points."""
_ONSET = re.compile(rf"\bthe {_ONE} (?:where|when|in which|that) (?:it|the jug|you|we) (?:first )?"
                    r"(?:starts|start|begins|begin|started|began) (?:to )?(?:tip|tipping|tilt|tilting|lean|leaning)"
                    r"(?: (?:it|the jug|over|forward))?\b")


def described_steps(normal: str, tilts: list[int]) -> tuple[str, tuple[Resolved, ...]]:
    """Steps described by what happens there, said the way the plan's descriptions are read:
    "whichever step sits halfway along the left edge" -> "the step that sits at the left edge";
    "the one where it starts tipping" -> the first step whose tilt differs from the step before it
    (``tilts``: each step's tilt in degrees, 0 for a plan that does not tilt; none: as said)."""
    found: list[Resolved] = []
    out = _FREE_RELATIVE.sub("the step that", normal)
    out = _HALFWAY_ALONG.sub("at ", out)
    starts = [k for k in range(2, len(tilts) + 1) if tilts[k - 1] != tilts[k - 2] and tilts[k - 2] == tilts[0]]

    def onset(m: re.Match[str]) -> str:
        if not starts or tilts[0] != 0:
            return m.group(0)
        found.append(Resolved(m.group(0), (starts[0],)))
        return f"step {starts[0]}"

    out = _ONSET.sub(onset, out)
    deepest = max((abs(t) for t in tilts), default=0)
    between = [k for k, t in enumerate(tilts, start=1) if 0 < abs(t) < deepest]

    def partial(m: re.Match[str]) -> str:
        if tilts[0] != 0 or len(between) != 1:
            return m.group(0)
        found.append(Resolved(m.group(0), (between[0],)))
        return f"step {between[0]}"

    return _PARTIAL_TILT.sub(partial, out), tuple(found)


def unsettled_partial_tilt(normal: str, tilts: list[int]) -> str | None:
    """What to ask when "the in-between tilt" is still said after ``described_steps``: the plan has
    no single step between upright and its deepest tilt (``tilts`` as there); None when not said."""
    m = _PARTIAL_TILT.search(normal)
    if m is None:
        return None
    deepest = max((abs(t) for t in tilts), default=0)
    if deepest == 0:  # a plan that does not tilt: the readers ask as before
        return None
    between = [k for k, t in enumerate(tilts, start=1) if 0 < abs(t) < deepest]
    has = f"steps {', '.join(map(str, between))} tilt" if between else "no step tilts"
    return f"'{m.group(0)}': {has} between upright and the deepest tilt ({deepest}°)"


_PARTIAL_TILT = re.compile(r"\b(?:the|that|this) (?:(?:little|small|short|quick|brief) )?(?:in between|in-between|"
                           r"intermediate|halfway|half-way|partial|midway) (?:tilt|tip|pose|step|1|stop|position)\b")
"""'that little in-between tilt', 'the intermediate pose': the one step whose tilt lies strictly between
upright and the deepest tilt, in a plan that starts upright; with none or several, as said."""


_PICKED_TILT = re.compile(r"\b(?:the|that|this) (?P<mod>[a-z]+est|(?:most|least) [a-z]+) (?:(?:tilt|tilts|tilting|tip|"
                          r"pour|pouring|inclination)(?: (?:step|pose|move|1))?|1|step|pose|move)\b")
"""'the lowest tilt', 'the most extreme tilt', 'the highest one': one tilt picked by a superlative; the ones with a
reading (deepest, steepest, biggest, highest, smallest ...) are said as "the tilt of step N" before
this is looked at (``references.resolve``)."""


def unread_tilt_superlative(normal: str, tilts: list[int]) -> str | None:
    """What to ask when a tilt is still picked by a superlative no reader knows ("the lowest tilt":
    the smallest angle, or the jug's lowest spout?), in a plan that tilts (``tilts``: each step's
    tilt); None when none is said. Before, the reading applied its change to every step."""
    m = _PICKED_TILT.search(normal)
    if m is None or not any(tilts):
        return None
    has = ", ".join(f"step {k} ({t}°)" for k, t in enumerate(tilts, start=1) if t)
    return f"'{m.group(0)}': I do not know which tilt '{m.group('mod')}' picks; the tilting steps are {has}"


_UNREAD_NEIGHBOUR = re.compile(
    rf"\bthe {_ONE} (?:right |just |immediately |directly )?(?:after|before|following|preceding) (?:the |that |this )?"
    r"(?:[a-z-]+ ){0,4}?(?:corner|edge|rim|center|centre|middle|midpoint|mid point|tray|glass|tilt|pour|turn)\b"
    r"(?: of the (?:tray|glass|surface))?")


_NEIGHBOUR_OF_SEVERAL = re.compile(
    rf"\b(?P<steps>steps \d+(?:(?: ,| and| or| to| -|-) ?(?:step )?\d+)+)\b.*?"
    rf"(?P<ref>\bthe {_ONE} (?:right |just |immediately |directly )?(?:after|before|following|preceding) "
    r"(?P<it>it|that|this|that 1|this 1|them)\b)")


def unread_neighbour(normal: str) -> str | None:
    """What to ask when 'the step after / before' a place or a tilt is still said once the readers of
    neighbours have looked at it ("the move just before the middle of the tray", "the step after the
    top left corner" where two steps are there): the plan does not settle which step it is. Before,
    the description was dropped and the change made on every step, silently."""
    m = _UNREAD_NEIGHBOUR.search(normal)
    if m is None:  # "steps 2 and 4 touch and the one before it too": "it" is one of several steps
        m = _NEIGHBOUR_OF_SEVERAL.search(normal)
        return None if m is None else f"'{m.group('ref')}': '{m.group('it')}' could be any of {m.group('steps')}"
    return f"'{m.group(0)}': I cannot tell which step that is in the plan"


_FOCUS_PLACE = re.compile(r"\b(?:that|this|the same) "
                          r"(?P<noun>corner|edge|rim|point|place|spot|position|midpoint|mid point)"
                          r"(?: (?:as before|again|as (?:the )?(?:last|previous) (?:1|step|time)|you just used|"
                          r"(?:you|we) just (?:used|picked|chose|went to)))?\b(?! (?:step|pose|1)\b)")


def focus_place(normal: str, focus: Focus | None, labels: list[SemanticLabel]) -> tuple[str, tuple[str, ...]]:
    """'Put step 5 at that corner too', 'the same corner as before' (after a request that moved a step
    to a corner): the point of the steps the last request changed (``focus``, numbered in ``labels``,
    the plan now), said by name, when they are all at one point whose name has that noun ("place",
    "spot", "point" and "position" fit any point) and the last request spoke of that point. With no
    earlier change, changed steps at several points, or a change that did not name the point ("make
    step 2 slower"), the words stay as said (the readers ask which one, as before)."""
    m = _FOCUS_PLACE.search(normal)
    if m is None or focus is None or not focus.steps or max(focus.steps) > len(labels):
        return normal, ()
    ips = {labels[k - 1].ip for k in focus.steps}
    if len(ips) != 1:
        return normal, ()
    ip = next(iter(ips))
    noun = m.group("noun")
    if noun not in ("place", "spot", "point", "position") and noun.replace(" ", "-") not in ip.replace(" ", "-"):
        return normal, ()
    said_before = (focus.request or "").lower().replace("centre", "center")
    if not any(w in said_before for w in re.split(r"[ -]", ip) if w not in ("mid", "point")):
        return normal, ()  # the last request did not speak of that point ("make step 2 slower"): as said
    return normal[:m.start()] + f"the {ip.replace('-', ' ')}" + normal[m.end():], (f"read '{m.group(0)}' as the {ip}",)


_PICK = {"first": 0, "1st": 0, "earlier": 0, "former": 0, "earliest": 0, "second": 1, "2nd": 1, "third": 2, "3rd": 2,
         "later": -1, "latter": -1, "last": -1, "final": -1, "latest": -1}
"""Which of a set of steps an ordinal or a comparative of time picks ("the later one": the last)."""
_TIMES = {"twice": 2, "2 times": 2, "two times": 2, "3 times": 3, "three times": 3, "thrice": 3}
_PICKED = rf"the (?P<pick>{'|'.join(_PICK)}) (?:1|one|step|pose|time|visit|of them)\b"
_OF_SET = re.compile(r"\b(?:of|among|out of) (?:the |those |these )?steps (?P<set>\d+(?: , \d+)*(?: and \d+))"
                     r"\s*[,;:]?\s*")
_RECURS = re.compile(rf"\b(?:the )?(?P<ip>{{ips}}) (?:comes up|appears|shows up|occurs|is visited|turns up|is there|"
                     rf"is in (?:the plan|there)) (?P<times>{'|'.join(_TIMES)})(?: in the plan)?\s*[,;:.]?\s*"
                     rf"(?:and |but )?(?:on |at |for |in |during )?{_PICKED}\s*,?\s*")
_NTH_VISIT = re.compile(rf"\b{_PICKED} (?:it |you |we )?(?:goes to|visits|reaches|is at|gets to|comes to|stops at|"
                        rf"(?:to|of|at) )the (?P<ip>{{ips}})\b")


def _pick(steps: list[int], word: str) -> int | None:
    i = _PICK[word]
    return steps[i] if -len(steps) <= i < len(steps) else None


def occurrences(normal: str, at: list[str], ips: tuple[str, ...]) -> Rewrite:
    """One of several steps picked by its order ("of steps 1 and 2, make the later one touch";
    "the top left corner comes up twice; the second time, ..."; "the second visit to the top left
    corner"), said as that step (``at``: each step's point, normalised; ``ips``: the points'
    names, normalised). A count that does not match the plan's visits stays as said."""
    found: list[Resolved] = []
    unsettled: list[str] = []
    out = normal
    m = _OF_SET.search(out)
    if m is not None:
        steps = [int(k) for k in re.findall(r"\d+", m.group("set"))]
        picked = re.compile(_PICKED).search(out, m.end())
        if picked is not None and len(steps) >= 2 and (k := _pick(steps, picked.group("pick"))) is not None:
            found.append(Resolved(f"{m.group(0).strip()} {picked.group(0)}", (k,)))
            out = out[:m.start()] + out[m.end():picked.start()] + f"step {k}" + out[picked.end():]
    if not ips:
        return Rewrite(out, tuple(found))
    names = "|".join(re.escape(ip) for ip in sorted(ips, key=len, reverse=True))

    def visits(ip: str) -> list[int]:
        return [k for k, here in enumerate(at, start=1) if here == ip]

    def recurs(m: re.Match[str]) -> str:
        steps = visits(m.group("ip"))
        k = _pick(steps, m.group("pick")) if len(steps) == _TIMES[m.group("times")] else None
        if k is None:
            unsettled.append(f"'{m.group(0).strip(' ,;')}': the plan visits the {m.group('ip')} {len(steps)} "
                             f"time{'' if len(steps) == 1 else 's'}")
            return m.group(0)
        found.append(Resolved(m.group(0).strip(" ,;"), (k,)))
        return f"step {k} , "

    def nth(m: re.Match[str]) -> str:
        steps = visits(m.group("ip"))
        k = _pick(steps, m.group("pick")) if len(steps) >= 2 else None
        if k is None:
            return m.group(0)
        found.append(Resolved(m.group(0), (k,)))
        return f"step {k}"

    out = re.compile(_RECURS.pattern.replace("{ips}", names)).sub(recurs, out)
    out = re.compile(_NTH_VISIT.pattern.replace("{ips}", names)).sub(nth, out)
    return Rewrite(re.sub(r"\s+", " ", out).strip(), tuple(found), tuple(unsettled))


_MORE_OF_IT = re.compile(r"^(?:(?:hmm|um|uh|ok|okay|so|now|and|then|please|maybe|just|yes|yeah|good|nice) ,? )*"
                         r"(?:(?:go|tilt|tip|turn|rotate|make it|take it|push it) )?"
                         r"(?P<degree>(?:a (?:little|bit|tad|touch)(?: bit)?|slightly|even|a little bit|still) )?"
                         r"(?P<way>further|farther|slower|faster|quicker|"
                         r"longer|shorter)(?: (?:than that|than this|than before|than now|still))?(?: please)?$")
_COMPONENT = {"further": "angle", "farther": "angle", "slower": "duration", "faster": "duration",
              "quicker": "duration", "longer": "duration", "shorter": "duration"}


def more_of_the_change(normal: str, focus: Focus | None, tree: BehaviorTree) -> str:
    """'Go a little further than that', 'even slower' right after a change of one step: more of
    that change, on that step ("tilt step 3 a little further"), when the change was of that kind
    (a tilt or turn for "further", a duration for "slower") and the words refer to the value just
    set ("than that", "than before", "still", "even"). Anything else stays as said: "slower" alone
    could be that step or the whole motion."""
    m = _MORE_OF_IT.match(normal)
    if m is None or focus is None or focus.previous is None or len(focus.steps) != 1:
        return normal
    if not re.search(r"\b(?:than (?:that|this|before|now)|still|even)\b", normal):
        return normal  # "slower" alone after a change of one step: that step, or the whole motion?
    trajs, olds = tree.trajectories(), focus.previous.trajectories()
    if len(trajs) != len(olds) or not 1 <= focus.trajectory <= len(trajs):
        return normal
    now, was = trajs[focus.trajectory - 1][1].waypoints, olds[focus.trajectory - 1][1].waypoints
    k = focus.steps[0]
    if len(now) != len(was) or not 1 <= k <= len(now):
        return normal
    a, b = was[k - 1], now[k - 1]
    degree = (m.group("degree") or "").strip()
    way = m.group("way")
    if _COMPONENT[way] == "angle":
        la, lb = a.target, b.target
        if not (isinstance(la, SemanticLabel) and isinstance(lb, SemanticLabel)) or la.axis != lb.axis or \
                la.angle_deg == lb.angle_deg or a.duration_s != b.duration_s:
            return normal
        verb = "tilt" if lb.axis == "tilting" else "turn"
        return " ".join(w for w in (verb, f"step {k}", degree, way) if w)
    if a.duration_s == b.duration_s or a.target != b.target:
        return normal
    return " ".join(w for w in ("make", f"step {k}", degree, way) if w)


_IN_THE_MIDDLE = re.compile(rf"\bthe {_ONE} (?:that is |which is )?in the middle\b(?! (?:of|between)\b)")
_CENTER = "center"


def middle_one(normal: str, at: list[str], ips: tuple[str, ...]) -> Rewrite:
    """'The one in the middle', 'the step in the middle': the plan's middle step (as many steps
    before it as after it; ``at``: each step's point, normalised). "In the middle" also names the
    centre of the surface, so where a step at the centre is another step than the plan's middle one,
    or the plan has no middle step (an even number of steps), it is asked, never guessed; a plan
    whose middle step is at the centre (or that has no centre) settles it."""
    m = _IN_THE_MIDDLE.search(normal)
    if m is None:
        return Rewrite(normal)
    n = len(at)
    at_center = [k for k, ip in enumerate(at, start=1) if ip == _CENTER]
    if n < 3 or n % 2 == 0:
        return Rewrite(normal, unsettled=(f"'{m.group(0)}': the plan has {n} steps, so no one step is in the "
                                          "middle of it",))
    k = (n + 1) // 2
    if at_center and at_center != [k]:
        centre = " and ".join(f"step {j}" for j in at_center)
        return Rewrite(normal, unsettled=(f"'{m.group(0)}' could be step {k} (the middle of the plan) or {centre} "
                                          "(at the center)",))
    return Rewrite(normal[:m.start()] + f"step {k}" + normal[m.end():], (Resolved(m.group(0), (k,)),))


_BOUND = r"(?:(?:the )?step (\d+)|(?:the )?(first|last|final|opening|closing)(?: {_ONE})?)".replace("{_ONE}", _ONE)
_STEPS_BETWEEN = re.compile(rf"\bthe (?:(?P<plural>steps|ones|1s|poses|moves|movements|positions|points)|{_ONE}) "
                            rf"(?:that (?:are|is|come|comes|lie|lies) )?"
                            rf"(?:in )?between {_BOUND} and {_BOUND}")


def steps_between(normal: str, at: list[str], ips: tuple[str, ...]) -> Rewrite:
    """'The steps in between the first and the last', 'the ones between step 2 and step 5': the
    steps strictly between the two (said as "steps 3 to 4"); bounds in either order; "the one
    between step 2 and step 4" when one step lies there. Two bounds with no step between them, or
    a singular with several, are asked about. ("Insert a step between 2 and 3" has no plural
    definite subject and is left to the insertion reader.)"""
    m = _STEPS_BETWEEN.search(normal)
    if m is None:
        return Rewrite(normal)
    n = len(at)

    def bound(number: str | None, word: str | None) -> int:
        return int(number) if number else (1 if word in ("first", "opening") else n)

    a, b = sorted((bound(m.group(2), m.group(3)), bound(m.group(4), m.group(5))))
    if not 1 <= a < b <= n or b - a < 2:
        return Rewrite(normal, unsettled=(f"'{m.group(0)}': no step of the plan lies between step {a} and step {b}",))
    steps = tuple(range(a + 1, b))
    if not m.group("plural") and len(steps) > 1:  # "the one between step 1 and step 5": one of three
        return Rewrite(normal, unsettled=(f"'{m.group(0)}': steps {steps[0]} to {steps[-1]} lie between them",))
    said = f"step {steps[0]}" if len(steps) == 1 else f"steps {steps[0]} to {steps[-1]}"
    return Rewrite(normal[:m.start()] + said + normal[m.end():], (Resolved(m.group(0), steps),))


def trajectory_steps(sem: BehaviorTree, focus: Focus | None) -> int:
    """The number of steps of the trajectory a positional reference counts in: the focus's, else
    the plan's only one (0 when neither is known: nothing is read by position)."""
    trajs = sem.trajectories()
    if focus is not None and 1 <= focus.trajectory <= len(trajs):
        return len(trajs[focus.trajectory - 1][1].waypoints)
    return len(trajs[0][1].waypoints) if len(trajs) == 1 else 0


__all__ = ["Rewrite", "described_steps", "equatives", "focus_place", "generic_places", "middle_one",
           "more_of_the_change",
           "occurrences", "positional", "steps_between", "trajectory_steps", "unread_neighbour",
           "unread_tilt_superlative"]
