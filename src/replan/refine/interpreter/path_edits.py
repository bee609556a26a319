"""Path edits and repetition said the way integrators and users shorten them (session 7).

Each function takes the normalised request (after the references and phases of the plan were
resolved) and rewrites one construction into the phrasing the clause grammar reads, recording what
it read (``Resolved``), so the reading stays visible in the result's descriptions:

- integrator notation for step lists: "step 2..step 4" (a range), "step 2/step 3" (a list);
- a stretch of the path named by its end points, with a count: "the left edge to right edge stroke
  3 times", "the part from the center to the left edge twice", "the left edge point 2 times in a
  row": the plan's steps from the visit of the first point to the visit of the last;
- starting the task over: "start over from the beginning 1 time", "give it a second round of
  wiping": the whole task once (or N - 1 times) more;
- a step named by its place in the plan inside "between ... and ...": "between step 3 and the last
  step" is between steps 3 and n (the grammar reads only numbered steps there);
- the order of two steps said as a state: "reorder so step 3 comes before step 2";
- a change of point said with "switch ... over to": "step 2/step 3 switch the ip over to the left
  rim" is a change of point, never a swap;
- the copy of a duplicate placed by a second clause: "duplicate step 2 and append the copy after
  step 4" is one copy, placed there;
- one new step said as a count: "after step 3 1 more: ...", "add 1 more step between ...".

Nothing here edits the plan; every rewrite leaves the words it does not recognise as they were.
"""

from __future__ import annotations

import re
from typing import NamedTuple

from replan.bt import SemanticLabel

from ..backend import Question
from ..edits import EditOp, RepeatNodes, RepeatRange
from . import pouring
from .cleaning import STEP_AT_PLACE
from .lexicon import IPMention, Lexicon
from .references import Resolved, steps_text
from .text import normalize
from .units import SECOND_WORDS

_RANGE_DOTS = re.compile(r"\bsteps? (\d+) ?(?:\. ?){2,3}(?:steps? )?(\d+)\b")
_SLASH_LIST = re.compile(r"\bsteps? (\d+)(?: ?/ ?(?:steps? )?(\d+))+\b")

_REPEAT_CUE = re.compile(r"\b(?:\d+ (?:more )?times?|again|repeat\w*|redo|once more|in a row|over again|"
                         r"back to back)\b")
_STRETCH_NOUN = (r"(?:part|parts|stroke|strokes|segment|section|bit|leg|stretch|pass|sweep|portion|piece|run|"
                 r"move|movement|motion|sequence|path)")
_POINT_NOUN = r"(?:point|spot|stop|pose|step|position|visit)"


def _mentions(lex: Lexicon, text: str) -> list[IPMention]:
    """The IP mentions of ``text``; a region said with a stretch noun ("the left edge part") is the
    IP its other words name, ending before the noun."""
    out: list[IPMention] = []
    for m in lex.find(text):
        if isinstance(m, IPMention):
            out.append(m)
            continue
        noun = re.search(rf" {_STRETCH_NOUN}$", m.text)
        if noun is not None:
            ip = lex.match(m.text[:noun.start()])
            if ip.ip is not None:
                out.append(IPMention(m.start, m.start + noun.start(), ip.ip, m.text[:noun.start()]))
    return out


def _visits(labels: list[SemanticLabel], ip: str) -> list[int]:
    return [i for i, lab in enumerate(labels, start=1) if lab.ip == ip]


def _stretch(labels: list[SemanticLabel], ips: list[str]) -> list[int] | None:
    """The steps of the one stretch of the plan that visits ``ips`` in this order, consecutively
    (two points: from a visit of the first to the next visit of the last), or None when the plan
    has no such stretch or more than one."""
    found: list[list[int]] = []
    for a in _visits(labels, ips[0]):
        if len(ips) == 2:
            later = [b for b in _visits(labels, ips[1]) if b > a]
            if later:
                found.append(list(range(a, later[0] + 1)))
            continue
        if [lab.ip for lab in labels[a - 1:a - 1 + len(ips)]] == ips:
            found.append(list(range(a, a + len(ips))))
    return found[0] if len(found) == 1 else None


def step_lists(normal: str) -> str:
    """'step 2..step 4' -> 'steps 2 to 4'; 'step 2/step 3' -> 'steps 2 and 3'."""
    out = _RANGE_DOTS.sub(lambda m: f"steps {m.group(1)} to {m.group(2)}"
                          if int(m.group(2)) > int(m.group(1)) else m.group(0), normal)

    def listed(m: re.Match[str]) -> str:
        nums = re.findall(r"\d+", m.group(0))
        return "steps " + " , ".join(nums[:-1]) + " and " + nums[-1]
    return _SLASH_LIST.sub(listed, out)


def stretches(normal: str, labels: list[SemanticLabel], lex: Lexicon) -> tuple[str, tuple[Resolved, ...]]:
    """With a count or a word of repetition in the request, a stretch named by its end points is
    the plan's steps between them: 'the left edge to right edge stroke 3 times', 'the part from the
    center to the left edge twice', 'repeat from A to B', 'the left edge point 2 times in a row'."""
    if not _REPEAT_CUE.search(normal):
        return normal, ()
    found: list[Resolved] = []
    mentions = _mentions(lex, normal)
    out = normal
    # chains "A to B (to C)" of IP mentions, read right to left so the offsets stay valid
    chains: list[list[IPMention]] = []
    for m in mentions:
        if chains and re.fullmatch(r" (?:to|-|through|via) (?:the )?", normal[chains[-1][-1].end:m.start]):
            chains[-1].append(m)
        else:
            chains.append([m])
    for chain in reversed(chains):
        if any(m.ip is None for m in chain):
            continue
        ips = [m.ip for m in chain if m.ip is not None]
        head, tail = normal[:chain[0].start], normal[chain[-1].end:]
        lead = re.search(rf"(?:\bthe )?(?:(?:{_STRETCH_NOUN}|1) )?(?:(?:that goes|going|that runs|running|"
                         rf"which goes) )?\bfrom (?:the )?$", head)
        noun = re.match(rf"(?: mid ?points?| points?| corners?| edges?| rims?)? {_STRETCH_NOUN}\b", tail)
        single = None
        if len(chain) >= 2 and (noun or lead):
            steps = _stretch(labels, ips)
        elif len(chain) == 1 and re.match(rf"(?: {_POINT_NOUN})?(?: ,)? (?:\d+ times|again|once more) in a row\b"
                                          rf"|(?: {_POINT_NOUN})?(?: ,)? (?:\d+ times|again|once more) (?:back to back|"
                                          rf"one after the other|right after each other)\b", tail):
            single = re.match(rf" {_POINT_NOUN}\b", tail)
            hits = _visits(labels, ips[0])
            steps = hits if len(hits) == 1 else None
        else:
            continue
        if steps is None:
            continue
        start = chain[0].start
        if lead is not None:
            start = lead.start()
        else:
            det = re.search(r"\bthe $", head)
            start = det.start() if det else start
        end = chain[-1].end + (noun.end() if noun else single.end() if single else 0)
        found.append(Resolved(out[start:end].strip(), tuple(steps)))
        out = out[:start] + steps_text(steps) + out[end:]
    return out, tuple(reversed(found))


_START_OVER = re.compile(r"\b(?:start|begin) (?:it |the (?:whole )?(?:thing|task|motion) )?(?:all )?"
                         r"(?:over|again)(?: (?:from|at) (?:the )?(?:beginning|start|top|scratch|step 1))?"
                         r"(?: (\d+) (?:more )?times?| once(?: more)?)?\b"
                         r"|\b(?:start|begin) from (?:the )?(?:beginning|top|scratch) (?:again|once more)\b")
_ROUND = re.compile(r"\b(?:give it|do|run|add|make|want|need|have) (?:it )?(?:a|one) (second|third|fourth) "
                    r"(?:round|pass|go|cycle|run|time) (?:of|at|through) (?:the )?(?:whole )?(\w+)\b")
_ORDINAL = {"second": 1, "third": 2, "fourth": 3}
_TASK_NOUN = re.compile(r"^(?:wiping|cleaning|scrubbing|pouring|wipe|pour|it|task|motion|thing|plan|path)$")


def start_over(normal: str) -> tuple[str, tuple[str, ...]]:
    """'when it is done, start over from the beginning 1 time' -> the whole task once more;
    'give it a second round of pouring' -> the task once more (a third round: twice more)."""
    said: list[str] = []

    def over(m: re.Match[str]) -> str:
        if not re.search(r"\b(?:over|again|once more)\b", m.group(0)):
            return m.group(0)
        times = int(m.group(1)) if m.group(1) else 1
        said.append(m.group(0))
        return f"repeat the whole motion {times} more time{'s' if times > 1 else ''}"

    def round_of(m: re.Match[str]) -> str:
        if not _TASK_NOUN.match(m.group(2)):
            return m.group(0)
        said.append(m.group(0))
        times = _ORDINAL[m.group(1)]
        return f"repeat the whole {m.group(2)} {times} more time{'s' if times > 1 else ''}"
    out = _START_OVER.sub(over, normal)
    out = _ROUND.sub(round_of, out)
    if said:
        out = re.sub(r"^(?:when|once|after) (?:it is|it has|that is|that has|you are|you have|this is) "
                     r"(?:done|finished|through|over|complete)(?: (?:with it|once))? , ", "", out)
    return out, tuple(f"read '{s}' as the whole task once more" if "second" in s or "over" in s or "again" in s
                      else f"read '{s}' as a repetition of the whole task" for s in said)


_BETWEEN_NAMED = re.compile(r"\bbetween (?:the )?(step \d+|(?:very )?(?:first|last|final) step) and (?:the )?"
                            r"(step \d+|(?:very )?(?:first|last|final) step)\b")


_BARE_RANGE = re.compile(r"\b(repeat|redo|loop|rerun|re run|run again|do again|go over|go through) (?:the )?"
                         r"(\d+) (?:to|-|through|thru|until) (\d+)\b(?! ?(?:more |extra )?(?:times?|x)\b)")
_EXTRA_TIMES = re.compile(r"\b(\d+) (?:extra|additional) (times?|rounds?|passes)\b")


def bare_ranges(normal: str, n: int) -> tuple[str, tuple[str, ...]]:
    """A repetition said over bare numbers ('redo 3 to 5', 'loop 2 through 4 twice'): the numbers
    are steps when the first is a step of the plan and comes first (a count range, 'repeat 2 to 3
    times', is left as said; a last step past the plan's end is then asked about); 'N extra times'
    after it is 'N more times'."""
    said: list[str] = []

    def steps(m: re.Match[str]) -> str:
        lo, hi = int(m.group(2)), int(m.group(3))
        if not 1 <= lo < hi or lo > n:  # past the plan's end: said as steps, so it is asked ("no step 7")
            return m.group(0)
        said.append(f"read '{m.group(0)}' as steps {lo} to {hi}")
        return f"{m.group(1)} steps {lo} to {hi}"
    out = _BARE_RANGE.sub(steps, normal)
    if _REPEAT_CUE.search(out):
        out = _EXTRA_TIMES.sub(lambda m: f"{m.group(1)} more {'time' if m.group(1) == '1' else 'times'}", out)
    return out, tuple(said)


def between_named(normal: str, n: int) -> str:
    """'between step 3 and the last step' -> 'between step 3 and step n' (the grammar reads numbered
    steps only there; an unread end made the new step go before the first)."""
    def number(said: str) -> str:
        if said.startswith("step "):
            return said
        return "step 1" if "first" in said else f"step {n}"

    def sub(m: re.Match[str]) -> str:
        if m.group(1).startswith("step ") and m.group(2).startswith("step "):
            return m.group(0)
        return f"between {number(m.group(1))} and {number(m.group(2))}"
    return _BETWEEN_NAMED.sub(sub, normal)


_ORDER_STATE = re.compile(r"\b(?:reorder|re order|rearrange|change the order|swap the order|fix the order)"
                          r"(?: (?:of )?(?:the )?(?:steps|poses|them))?(?: ,)? (?:so|so that|such that) (?:that )?"
                          r"(step \d+) (?:comes|goes|happens|runs|is) ((?:right |just )?(?:before|after) step \d+)\b")


def order_state(normal: str) -> str:
    """'reorder so step 3 comes before step 2' -> 'move step 3 before step 2'."""
    return _ORDER_STATE.sub(lambda m: f"move {m.group(1)} {m.group(2)}", normal)


_SWITCH_TO = re.compile(r"\b(?:switch|switches|switched|swap|swaps|swapped|flip|flips) "
                        r"((?:(?:the|its|their) (?:ip|point|place|location|position|target) |it |them |this |that )?)"
                        r"(?:over |across )?(?=to (?:the )?\w)")


def switch_to(normal: str, lex: Lexicon) -> str:
    """'step 2/step 3 switch the ip over to the left rim': a change of point to a named point (one
    interaction point said after "to"), never a swap of the steps; read as 'change the ip to ...'."""
    out = normal
    for m in reversed(list(_SWITCH_TO.finditer(normal))):
        after = normal[m.end():]
        target = [x for x in _mentions(lex, after[:40]) if x.start <= 8 and x.ip is not None]
        if not target or not re.match(r"to (?:the )?$", after[:target[0].start]):
            continue
        out = out[:m.start()] + "change " + m.group(1) + out[m.end():]
    return out


_COPY_PLACED = re.compile(r"\b((?:duplicate|copy|clone) (?:steps? \d+(?: (?:to|and) \d+)?)) (?:,? )?and "
                          r"(?:then )?(?:append|put|place|insert|add|move|paste|stick) (?:the |that |this )?"
                          r"(?:copy|duplicate|clone|new 1|new step|new pose|result)(?: of it)? "
                          r"((?:right |just |directly |straight |immediately )?(?:after|before) step \d+|at the end|"
                          r"at the start|at the beginning|at position \d+|"
                          r"(?P<adv>(?:right |just |directly |straight |immediately )?)(?P<side>after|before) "
                          r"(?:it|itself|them|themselves|the original|the originals|that|that 1|this 1|those))\b")


def copy_placed(normal: str) -> str:
    """'duplicate step 2 and append the copy after step 4' -> 'duplicate step 2 after step 4'; a
    place said by a pronoun of the copied steps ('put the copy straight after it', 'before the
    original') is beside those steps: after the last of them, before the first."""
    def placed(m: re.Match[str]) -> str:
        if m.group("side") is None:
            return f"{m.group(1)} {m.group(2)}"
        numbers = [int(x) for x in re.findall(r"\d+", m.group(1))]
        beside = max(numbers) if m.group("side") == "after" else min(numbers)
        return f"{m.group(1)} {m.group('adv')}{m.group('side')} step {beside}"
    return _COPY_PLACED.sub(placed, normal)


_ONE_MORE = re.compile(r"^((?:right |just )?(?:after|before) step \d+(?: ,)?) (?:1|one) more(?: (?:step|pose))?"
                       r"(?= :| ,)|\badd (?:1|one) more (step|pose|point|waypoint)\b")


def one_more(normal: str) -> str:
    """'after step 3 1 more: ...' and 'add 1 more step between ...': one new step ('add a new
    step ...'), the count no step number."""
    def sub(m: re.Match[str]) -> str:
        if m.group(1):
            return f"{m.group(1)} add a new step"
        return f"add a new {m.group(2)}"
    return _ONE_MORE.sub(sub, normal)


_NEW_STEP = re.compile(r"\badd (?:a|1) new (?:step|pose|point|waypoint|position)\b")
_NEW_AT = re.compile(r"\bbetween steps? (\d+) and (?:step )?(\d+)\b|\b(?:right |just )?after step (\d+)\b"
                     r"|\b(?:right |just )?before step (\d+)\b|\bat position (\d+)\b")
_FIELD = re.compile(r"-?\d+(?:\.\d+)? deg\b|\b(?:above|touching|below|upright|level)\b|\b\d+(?:\.\d+)? s\b")


def unplaced_new_step(normal: str, labels: list[SemanticLabel], lex: Lexicon) -> tuple[str, tuple[str, ...]]:
    """'add a new step between steps 1 and 2, with the jug tilted -15 deg': a new step whose
    position and own fields are said but no point stays at the point of the step before it (where
    the arm is then); without a field of its own it is left as said (and asked about)."""
    new = _NEW_STEP.search(normal)
    if new is None:
        return normal, ()
    clause = re.split(r" ; | \. ", normal[new.start():])[0]
    at = _NEW_AT.search(clause)
    if at is None or _mentions(lex, clause) or not _FIELD.search(clause):
        return normal, ()
    a, _b, after, before, pos = at.groups()
    prev = int(a or after or 0) or (int(before) - 1 if before else int(pos) - 1)
    if not 1 <= prev <= len(labels):
        return normal, ()
    ip = labels[prev - 1].ip
    out = normal[:new.end()] + f" at the {ip}" + normal[new.end():]
    return out, (f"a new step with no point said: at the point of step {prev} ({ip})",)


_BACK = (r"(?:tilt|tip|bring|swing|turn|rotate|level|straighten)\w* (?:the jug |it |the \w+ )?back"
         r"(?: up| upright| level| straight)?")
_POUR_EACH = re.compile(rf"\bpour (\d+) times(?: ,)? (?:and )?(?:with |while )?(?:(?:\w+ ){{0,3}}?)?{_BACK}"
                        r"(?: \w+){0,3}? (?:in between|between (?:them|the pours|pours|each|steps \d+ (?:to|and) \d+)|"
                        r"each time|"
                        r"after each(?: 1| pour| of them)?|in the middle)\b")
_POUR_AGAIN = re.compile(rf"\bpour(?: ,)? (?:then |and )*{_BACK}(?: ,)? (?:and |then )*pour (?:it )?(?:again|once more|"
                         r"a second time|1 more time)\b")
_DOWN_BEFORE_BACK = re.compile(r"\b(?:go|going|tilt|tilting|tip|tipping|lower|dip|dipping|swing)\w* (?:down |forward "
                               r"|over )?(?:(?:in)?to (?:the )?(?:full|deepest|max\w*|whole|big|steep\w*) "
                               r"(?:tilt|angle|pour) |the jug |it )?(\d+) times before (?:tipping|tilting|coming|going|"
                               r"swinging|bringing|turning|rotating)(?: it| the jug)? back(?: up| upright| level)?\b")


def pour_cycles(normal: str, labels: list[SemanticLabel]) -> tuple[str, tuple[str, ...]]:
    """Repetitions of the pour said with the tilt back (a plan with one pour, then a way back):
    'pour 2 times, tilting the jug back upright in between' and 'pour, tip back, and pour again'
    are the pour and the tilt back done again (the way back ends each pour); 'go down to the full
    tilt 2 times before tipping back' is the tilt into the glass done again, the way back once."""
    ph = pouring.phases(labels)
    if len(ph) != 1 or ph[0][-1] >= len(labels) or abs(labels[-1].angle_deg) >= pouring.MIN_POUR_DEG:
        return normal, ()
    down = list(range(ph[0][0], ph[0][-1] + 1))
    first = max(1, down[0] - 1) if down[0] > 1 and labels[down[0] - 2].axis == "tilting" and \
        labels[down[0] - 2].angle_deg != 0 else down[0]
    down = list(range(first, down[-1] + 1))  # a tilt before the onset is part of the way down
    cycle = list(range(down[0], len(labels) + 1))
    said: list[str] = []

    def again(steps: list[int], times: int) -> str:
        return f"repeat {steps_text(steps)} {times} more time{'s' if times > 1 else ''}"

    def each(m: re.Match[str]) -> str:
        said.append(f"read '{m.group(0)}' as the pour and the tilt back ({steps_text(cycle)}) {m.group(1)} times")
        return again(cycle, int(m.group(1)) - 1) if int(m.group(1)) > 1 else m.group(0)

    def second(m: re.Match[str]) -> str:
        said.append(f"read '{m.group(0)}' as the pour and the tilt back ({steps_text(cycle)}) 2 times")
        return again(cycle, 1)

    def deeper(m: re.Match[str]) -> str:
        said.append(f"read '{m.group(0)}' as the way down ({steps_text(down)}) {m.group(1)} times, "
                    "then the tilt back once")
        return again(down, int(m.group(1)) - 1) if int(m.group(1)) > 1 else m.group(0)
    out = _POUR_EACH.sub(each, normal)
    out = _POUR_AGAIN.sub(second, out)
    out = _DOWN_BEFORE_BACK.sub(deeper, out)
    return out, tuple(said)


_NUM = r"-?\d+(?:\.\d+)?"
_UNIT = rf"(?:{SECOND_WORDS}|deg|degrees?)"
_VALUES = re.compile(rf"(?<![\w.])({_NUM})(?: {_UNIT})?((?: ?(?:,|and|, and|then|/) ?{_NUM}(?: {_UNIT})?)+)(?![\w.])")
_STEP_SPEC = re.compile(r"\bsteps (\d+) (?:to|-|through|thru) (\d+)\b|\bsteps (\d+(?: , \d+)*(?: ,)? and \d+)\b")
_ATTR = re.compile(r"\b(?:(durations?|times?|timings?|seconds|take|takes|last|lasts)|(tilts?|tilting|tilted|angles?|"
                   r"rotations?|rotated|turns?|turning|turned))\b")
_FILLER = re.compile(r"\b(?:set|make|change|the|of|to|for|be|should|are|is|become|respectively|in order|please|"
                     r"resp|with|new|values?|each|give|them|steps?|at|by)\b|->|=>|=|:|\(|\)|,|\.|;|-")


def _spec_steps(m: re.Match[str]) -> list[int]:
    if m.group(1):
        return list(range(int(m.group(1)), int(m.group(2)) + 1))
    return [int(x) for x in re.findall(r"\d+", m.group(3))]


class ValueList(NamedTuple):
    """Values said as a list over a list of steps, the whole request being just that."""

    steps: tuple[int, ...]
    values: tuple[str, ...]
    unit: str
    """"s" or "deg"."""


def value_list(normal: str, n: int) -> ValueList | None:
    """The list of values and the list of steps of a request made only of them and the attribute
    ('durations -> 2, 1.5, 2.5, 3 s (steps 1 to 4)'), or None."""
    specs = list(_STEP_SPEC.finditer(normal))
    values = [v for v in _VALUES.finditer(normal) if not any(m.start() <= v.start() < m.end() for m in specs)]
    if not specs or len(values) != 1:
        return None
    steps = _spec_steps(specs[0])
    if any(_spec_steps(m) != steps for m in specs) or len(steps) < 2 or max(steps) > n:
        return None
    value = values[0]
    nums = re.findall(rf"(?<![\w.]){_NUM}(?![\w.])", value.group(0))
    units = {"s" if u.startswith("s") else "deg" for u in re.findall(rf"\b{_UNIT}\b", value.group(0))}
    attrs = [m for m in _ATTR.finditer(normal) if not any(v.start() <= m.start() < v.end() for v in values)]
    kinds = {"s" if m.group(1) else "deg" for m in attrs} | units
    if len(kinds) != 1:
        return None
    left = normal
    for m in sorted((*specs, value, *attrs), key=lambda x: -x.start()):
        left = left[:m.start()] + " " + left[m.end():]
    if _FILLER.sub(" ", left).strip():
        return None  # more is said than the values: read as before
    return ValueList(tuple(steps), tuple(nums), kinds.pop())


def _setting(step: int, value: str, unit: str) -> str:
    return f"set the duration of step {step} to {value} s" if unit == "s" else f'set step {step} to "{value}°"'


def distributed(normal: str, labels: list[SemanticLabel], durations: list[float]) -> tuple[str, tuple[str, ...]]:
    """A list of values distributed over a list of steps, one each in order: 'durations -> 2, 1.5,
    2.5, 3 s (steps 1 to 4)', 'set the tilts of steps 2 and 3 to -30 and -60 deg', 'make steps 2
    and 3 take 1 and 4 seconds respectively'. Only a whole request made of the attribute, the
    values and the steps (as many values as steps, the unit or the attribute saying which value)
    is read so; each step gets its value ('step 1 2 s ; step 2 1.5 s ; ...')."""
    said = value_list(normal, len(labels))
    if said is None or len(said.values) != len(said.steps):
        return normal, ()
    word = "" if said.unit == "s" else "angle "
    pairs = list(zip(said.steps, said.values, strict=True))
    now = [(k, v) for k, v in pairs if float(v) == (durations[k - 1] if said.unit == "s" else labels[k - 1].angle_deg)]
    out = " ; ".join(f"step {k} {word}{v} {said.unit}" for k, v in pairs if (k, v) not in now)
    return out or normal, (f"read '{normal}' as one value for each of {steps_text(list(said.steps))}, in order",
                           *(f"step {k} already has {v} {said.unit}" for k, v in now))


def mismatched_values(normal: str, n: int) -> Question | None:
    """A list of two or more values over a list of a different number of steps ('durations 2, 3 s
    for steps 1 to 3'): which value goes to which step is not said, so it is asked, offering the
    values on the first and on the last steps of the list."""
    said = value_list(step_lists(normal), n)
    if said is None or len(said.values) < 2 or len(said.values) == len(said.steps):
        return None
    k = min(len(said.values), len(said.steps))
    heads = "; ".join(_setting(s, v, said.unit) for s, v in zip(said.steps[:k], said.values[:k], strict=True))
    tails = "; ".join(_setting(s, v, said.unit) for s, v in zip(said.steps[-k:], said.values[-k:], strict=True))
    unit = "s" if said.unit == "s" else "°"
    return Question(f"You gave {len(said.values)} values ({', '.join(v + unit for v in said.values)}) for "
                    f"{len(said.steps)} steps ({steps_text(list(said.steps))}): which value goes to which step?",
                    (), (normal,), tuple(dict.fromkeys((heads, tails))))


_APPROACH_ONCE = re.compile(r"(?: ,| ;| and| but)? (?:with |while |keeping )?(?:the approach|step 1|the first step|"
                            r"the first move|the way in)(?: (?:should|must|can|is to))?(?: run| be done| happen)?"
                            r"(?: (?:only|just))? (?:once|1 time)(?: only)?\b")
_TOTAL = re.compile(r"(?<![\w.])(\d+) (more )?times\b")


def approach_once(normal: str, n: int, first: int) -> tuple[str, tuple[str, ...]]:
    """'twice through the wiping part please, the approach only once': a count of runs with the
    approach said to run once is the steps after the approach (``first`` .. ``n``) run that often
    in all (or that many more times), the approach once before them."""
    once = _APPROACH_ONCE.search(normal)
    if once is None or first < 2:
        return normal, ()
    rest = (normal[:once.start()] + normal[once.end():]).strip(" ,;")
    counts = list(_TOTAL.finditer(rest))
    if len(counts) != 1 or _STEP_SPEC.search(rest) or re.search(r"\bsteps? \d", rest):
        return normal, ()
    times = int(counts[0].group(1))
    more = times if counts[0].group(2) else times - 1
    if more < 1:
        return normal, ()
    out = f"repeat steps {first} to {n} {more} more time{'s' if more > 1 else ''}"
    return out, (f"read '{normal}' as steps {first} to {n} {more + 1} times in all, the approach once",)


_EXACT_COPY = re.compile(r"\b(?:duplicat\w*|cop(?:y|ies|ied|ying)|clon\w*)\b(?: \w+){0,3}? steps? \d")


def exact_copy(normal: str) -> bool:
    """A copy of numbered steps ('duplicate step 3 right after itself'): the person asks for the
    same poses and times, so no magnitude is the reader's to scale back (the twin's check asks
    about a spill instead of the copy being shortened)."""
    return _EXACT_COPY.search(normal) is not None


_STEPS_SAID = r"(?:steps? \d+(?: (?:to|and) \d+)?)"
_NARRATED = re.compile(rf"^(?:(?:do|run|go through) )?({_STEPS_SAID})(?: ,)? (?:and )?then (?:do |run )?"
                       rf"(?:those |them |\1 )(?:again|1 more time|once more)(?:(?: ,)? (?:and )?then (?:carry on|"
                       r"continue|go on|keep going|the rest|do the rest|finish)(?: as (?:before|usual|normal))?"
                       r"(?: with (?:the rest|steps \d+ to \d+))?)?$")


def narrated_again(normal: str) -> tuple[str, tuple[str, ...]]:
    """The run order narrated with a stretch said again: 'steps 1 to 3, then steps 1 to 3 again,
    then carry on' is that stretch once more right after it, then the rest as it is."""
    m = _NARRATED.match(normal)
    if m is None:
        return normal, ()
    return f"repeat {m.group(1)} 1 more time", (f"read '{normal}' as {m.group(1)} once more right after them",)


_STEPS_NAMED = r"(steps? \d+(?: (?:to|and) \d+)?|the (?:first|last|final) (?:step|pose|move))"
_TIME_NOUN = r"(?:time|times|duration|durations|length|timing|timings)"
_GIVE_FACTOR = re.compile(rf"\b(?:give|make|set)(?: it)? {_STEPS_NAMED} (double|twice|triple|treble|thrice|quadruple) "
                          rf"(?:its|their|the) (?:current |present |old |original |usual )?{_TIME_NOUN}\b")
_FACTOR_OF = re.compile(rf"\b(double|triple|treble|quadruple) (?:the )?(?:current )?{_TIME_NOUN} (?:of|for|on) "
                        rf"{_STEPS_NAMED}")


def multiplied(normal: str) -> tuple[str, tuple[str, ...]]:
    """A multiplicative number word over a step's time ('give step 2 triple its current time',
    'double the duration of step 3', 'set steps 1 to 2 treble their time'), said in the one shape
    the reader of amounts reads (``quantities.resolve``, the source of the factor and of the steps
    it applies to): 'give step 3 double its time'. Read before the refusal of unknown verbs
    ('triple' is no action); the value is computed there, from the plan's durations."""
    said: list[str] = []

    def give(m: re.Match[str]) -> str:
        said.append(m.group(0))
        return f"give {m.group(1)} {m.group(2)} its time"

    def of(m: re.Match[str]) -> str:
        said.append(m.group(0))
        return f"give {m.group(2)} {m.group(1)} its time"
    out = _FACTOR_OF.sub(of, _GIVE_FACTOR.sub(give, normal))
    return out, tuple(f"read '{x}' as a factor of the time" for x in said)


def nothing_changes(request: str, descriptions: tuple[str, ...], suggestions: tuple[str, ...]) -> Question:
    """A reading that found nothing to edit ('every step is already above', 'the plan already
    ends at the start pose'): the person wanted a change the reading missed, so it is asked (what
    was read, and the task's suggestions), never reported as a failed request. (A value set to
    what the step already has, "make step 3 last 2 s", is an edit and stays one.)"""
    read = "; ".join(d for d in descriptions if not d.startswith("read '")) or "; ".join(descriptions)
    return Question(f"I read '{request.strip()[:120]}' as: {read}. That leaves the plan as it is, so I have "
                    "probably missed what you want changed: what should change?", tuple(descriptions),
                    (request.strip(),), suggestions)


_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
             "ninth": 9, "tenth": 10, "1st": 1, "2nd": 2, "3rd": 3}
_ORD = r"(?P<ord>first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|1st|2nd|3rd|\d+th|last)"
_DONE = (r"(?:be )?(?:done|run|made|visited|performed|carried out|executed)|comes?|go|goes|happens?|runs?|"
         r"takes? place")
_IN_ORDER = r"(?: in (?:the )?(?:order|line|sequence|row|run))?(?: instead)?(?: \.)?$"
_ORDINAL_PLACE = (
    re.compile(rf"^(?:please )?(?:bring|move|shift|pull|push|put|reorder|take) (?P<step>step \d+) (?:forward |back |"
               rf"backwards? |earlier |later |up |down |ahead )?(?:so (?:that )?(?:it|this) (?:is |gets |will be )?"
               rf"(?:(?:{_DONE}) )?|to be (?:done |run )?|to come |to go |as (?:the )?)(?:the )?"
               rf"(?:{_ORD}(?: (?:step|one|pose|move))?|step (?P<k>\d+)){_IN_ORDER}"),
    re.compile(rf"^(?:i want |i would like |i d like )?(?P<step>step \d+) (?:should |must |has to |needs to |can |"
               rf"will |to )?(?:{_DONE}) (?:the )?{_ORD}{_IN_ORDER}"),
    re.compile(rf"^(?:please )?(?:do|run|visit|perform|have) (?P<step>step \d+) (?:done |run )?(?:the )?{_ORD}"
               rf"{_IN_ORDER}"),
    re.compile(rf"^(?:please )?make (?P<step>step \d+) (?:the )?(?:{_ORD} (?:step|one|pose|move)|step (?P<k>\d+))"
               rf"{_IN_ORDER}"),
)


def ordinal_place(normal: str, n: int) -> tuple[str, tuple[str, ...]]:
    """A step given its place in the run order ('bring step 5 forward so it is done second',
    'step 4 should come first', 'do step 2 last', 'make step 5 the second step'): that step moves
    to that position and the others keep their order. A place past the plan's end, or the place
    the step already has, is left as said (asked)."""
    for pattern in _ORDINAL_PLACE:
        m = pattern.match(normal)
        if m is None:
            continue
        said = m.groupdict().get("ord")
        if said is None:
            k = int(m.group("k"))
        elif said == "last":
            k = n
        else:
            k = _ORDINALS.get(said) or int(said[:-2])
        step = int(m.group("step").split()[1])
        if not (1 <= k <= n and 1 <= step <= n) or k == step:
            return normal, ()
        where = f"before step {k}" if k < step else f"after step {k}"  # the reader of moves reads these
        return f"move step {step} {where}", (f"read '{normal.rstrip(' .')}' as step {step} moved to position {k}",)
    return normal, ()


_CARRY_ON = re.compile(r"(?: ,| ;| -)? (?:and )?(?:then |after that |afterwards )(?:just )?(?:carry on|continue|go on|"
                       r"keep going|resume|proceed|do the rest|finish the rest|the rest)"
                       r"(?: (?:as|like) (?:before|usual|normal|planned|it was|now))?"
                       r"(?: with the rest(?: of (?:it|the plan|the path|the steps))?)?(?: \.)?$")


def carry_on(normal: str) -> tuple[str, tuple[str, ...]]:
    """A closing 'then carry on (as before)' after a change ('add a step after step 2 at the
    center, then carry on'): the rest of the plan goes on as it is, so the tail asks for no edit of
    its own. Only a tail that names nothing (no point, step or verb of its own: 'then continue to the
    rim' is left as said) and only after words that say something."""
    m = _CARRY_ON.search(normal)
    if m is None or len(normal[:m.start()].split()) < 3:
        return normal, ()
    tail = m.group(0).strip(" ,;-.")
    return normal[:m.start()], (f"read '{tail}' as the rest of the plan as it is",)


_START_PLACE = (r"(?:the )?(?:start(?:ing)?(?: (?:point|pose|position|spot|place))?|beginning|first (?:pose|point|"
                r"position|step)|where (?:it|you|we|the robot|the arm|the \w+) (?:started|began|start|begin|starts|"
                r"begins|set off)(?: (?:from|at|off))?|its start(?:ing)? (?:point|pose|position)|step 1)")
_AT_END = (r"(?:at the (?:very )?end|in the end|finally|afterwards|after that|"
           r"when (?:it is |it s |its |you are |you re |"
           r"everything is )?(?:done|finished)|once (?:it is )?(?:done|finished)|when it finishes|to finish|"
           r"to end|as the last (?:step|move))")
_BACK_TO_START = re.compile(
    rf"^(?:(?:please|then|and|also|just|could you|can you|i want it to|i want you to|it should|make it|have it) )*"
    rf"(?:(?P<end>{_AT_END}) (?:,)?(?: ?then)? ?)?"
    rf"(?:(?P<verb>go|come|get|head|move|return|travel)(?: back)?(?: to)?|(?P<stop>end|finish|stop|end up|wrap up|"
    rf"finish up)(?: (?:back )?(?:at|in|on|over))?(?: back)?) {_START_PLACE}"
    rf"(?: (?:,)? ?(?P<end2>{_AT_END}))?(?: please)?(?: \.)?$")


def back_to_start(normal: str, labels: list[SemanticLabel]) -> tuple[str, tuple[str, ...]]:
    """'End where you started', 'go back to the start at the end', 'return to the starting point
    when done': one more step at the end, a copy of the first (its point, height, angle and time),
    read as 'copy step 1 to the end'. A verb of going needs a word of ending ('at the end', 'when
    done'; 'return' says it itself); a plan that already ends as it starts, or a request with more
    words than this, is left as said (the reader asks)."""
    m = _BACK_TO_START.match(normal.strip())
    if m is None or not labels or labels[-1] == labels[0]:
        return normal, ()
    if m.group("verb") not in (None, "return") and not (m.group("end") or m.group("end2")):
        return normal, ()  # "go back to the start": now, or at the end? the reader asks
    return "copy step 1 to the end", (f"read '{normal.strip()}' as a copy of step 1 (the start) at the end",)


_START_AT = re.compile(r"^(?:(?:please|just|could you|can you|i want it to|i want you to|it should|make it|have it|"
                       r"let it) )*(?:start|begin)(?:s)?(?: (?:off|out|the (?:wiping|cleaning|pouring|path|motion)))?"
                       r" (?:at|from|on|over|in|by) (?P<place>.+?)(?P<instead> instead| rather)?"
                       r"(?: of (?:the |where it (?:does )?(?:now|is now|starts now))\w*(?: \w+)?)?(?: please)?"
                       r"(?: \.)?$")


def start_at(normal: str, labels: list[SemanticLabel], lex: Lexicon) -> tuple[str, tuple[str, ...],
                                                                                Question | None]:
    """'Start at the top right instead': the first step's point becomes that point (read as 'change
    step 1 to the top-right corner'), when the request says only that, with one point named and a
    word of replacing ('instead', 'rather'). Without one, 'start at the top right' could also be a
    new first step there, so it is asked with both readings. Returns the text, what was read, and
    the question (or None)."""
    m = _START_AT.match(normal.strip())
    if m is None or not labels:
        return normal, (), None
    place = m.group("place")
    found = [x for x in _mentions(lex, place) if x.ip is not None]
    if len(found) != 1 or re.sub(r"^the ", "", place[:found[0].start].strip() + " ").strip() or \
            place[found[0].end:].strip(" .") not in ("", "corner", "point", "mid point", "midpoint", "rim"):
        return normal, (), None
    ip = found[0].ip
    if labels[0].ip == ip:  # "start at the top left instead" where it starts: nothing to change
        return normal, (), Question(f"'{normal.strip()}': the plan already starts at the {ip} (step 1). What "
                                    "should change?", (), (normal.strip(),))
    moved = f"change step 1 to the {normalize(ip)}"
    if m.group("instead"):
        return moved, (f"read '{normal.strip()}' as '{moved}'",), None
    added = f"add a new step at the {normalize(ip)} at the beginning"
    return normal, (), Question(
        f"'{normal.strip()}': should step 1 go to the {ip} instead of the {labels[0].ip}, or should a new first "
        f"step at the {ip} come before it? (say 'instead' to move step 1)", (), (normal.strip(),), (moved, added))


_LEAD = (r"^(?:(?:please|just|could you|can you|could it|can it|i want it to|i want you to|it should|make it|have it|"
         r"let it|maybe|so|and|ok|okay|then|i would like it to|i'd like it to|(?:the )?(?:sponge|jug|robot|arm|it) "
         r"(?:must|should|has to|needs to|ought to|could|can|will)(?: (?:rather|really|always))?) )*")
_VISIT = (r"(?:go|goes|head|move|travel|get|do|does|visit|visits|wipe|clean|scrub|rub|mop|hit|touch|pass)"
          r"(?: (?:over|through))?"
          r"(?: to| over to| by)?")
_FIRST_VISIT = re.compile(
    rf"{_LEAD}(?:{_VISIT} first(?: to)? (?P<a>.+?)|{_VISIT} (?P<b>.+?) first|(?:start|begin)(?:s)? (?:with|by doing) "
    rf"(?P<c>.+?))(?: please)?(?: ,)?(?: (?:and )?(?:then|after|afterwards|after that)"
    rf"(?: (?:do|go through|go to|visit))?"
    rf" (?:the rest|everything else|the others|the other (?:ones|1s|points|steps)))?(?: please)?(?: \.)?$")
_LAST_VISIT = re.compile(rf"{_LEAD}(?:{_VISIT} (?P<a>.+?) (?:last|at the very end)|(?:end|finish)(?:s)? "
                         rf"(?:with|by doing) (?P<b>.+?))(?: please)?(?: \.)?$")
_BEFORE_VISIT = re.compile(rf"{_LEAD}{_VISIT} (?P<a>.+?) (?P<side>before|after) (?:it (?:goes|go|gets|get) to |"
                           rf"(?:going|getting) to |doing |visiting |wiping )?(?P<b>.+?)(?: please)?(?: \.)?$")


def _one_point(lex: Lexicon, place: str, labels: list[SemanticLabel]) -> str | None:
    """The IP ``place`` names, when it is one point said alone ("the left edge", "the top right"),
    or a generic place noun ("the corner") where the plan visits one point of that kind."""
    generic = re.fullmatch(r"(?:the )?(corner|edge|rim)", place.strip())
    if generic is not None:
        kinds = {x.ip for x in labels if re.search(rf"\b{generic.group(1)}\b", x.ip)}
        return kinds.pop() if len(kinds) == 1 else None
    found = [x for x in _mentions(lex, place) if x.ip is not None]
    if len(found) != 1 or re.sub(r"^the ", "", place[:found[0].start].strip() + " ").strip() or \
            place[found[0].end:].strip(" .") not in ("", "corner", "point", "mid point", "midpoint", "rim", "one"):
        return None
    return found[0].ip


def visit_order(normal: str, labels: list[SemanticLabel], lex: Lexicon) -> tuple[str, tuple[str, ...],
                                                                                   Question | None]:
    """'Go to the left edge first', 'start with the left edge', 'do the centre last', 'do the left
    edge before the corner': the order of the visits, not a new visit. The step that visits the
    point (the one step there) moves to the start, to the end, or before / after the step at the
    other point (read as 'move step 4 to the start'). A point no step visits, or several do, is
    asked (a new step there, or which visit?), never added at the end. Returns the text, what was
    read, and the question (or None)."""
    said = normal.strip()
    first, last, rel = _FIRST_VISIT.match(said), _LAST_VISIT.match(said), _BEFORE_VISIT.match(said)
    m = first or last or rel
    if m is None or not labels:
        return normal, (), None
    place = next(g for g in (m.groupdict().get(k) for k in ("a", "b", "c")) if g)
    ip = _one_point(lex, place, labels)
    if ip is None:
        return normal, (), None
    other = _one_point(lex, m.group("b"), labels) if m is rel else None
    if m is rel and other is None:
        return normal, (), None
    visits = [i for i, x in enumerate(labels, start=1) if x.ip == ip]
    where = "at the start" if m is first else "at the end" if m is last else f"{m.group('side')} the {other}"
    if len(visits) != 1:
        alternatives = tuple(f"move step {k} {where}" for k in visits) or (f"add a step at the {normalize(ip)} "
                                                                           f"{where}",)
        return normal, (), Question(
            f"'{said}': " + (f"no step goes to the {ip} now: add one {where}?" if not visits else
                             f"steps {', '.join(map(str, visits))} go to the {ip}: which one goes {where}?"),
            (), (said,), alternatives)
    k = visits[0]
    if m is rel:
        others = [i for i, x in enumerate(labels, start=1) if x.ip == other]
        if len(others) != 1 or others[0] == k:
            return normal, (), None
        moved = f"move step {k} {m.group('side')} step {others[0]}"
        if (m.group("side") == "before" and k == others[0] - 1) or (m.group("side") == "after" and k == others[0] + 1):
            return normal, (), Question(f"'{said}': step {k} at the {ip} already comes {m.group('side')} step "
                                        f"{others[0]} at the {other}. What should change?", (), (said,))
    else:
        end = 1 if m is first else len(labels)
        if k == end:
            return normal, (), Question(f"'{said}': step {k} at the {ip} already comes {where}. What should "
                                        "change?", (), (said,))
        moved = f"move step {k} to the {'start' if m is first else 'end'}"
    if re.search(r"\b(?:touch|touches|hit|wipe|wipes|clean|cleans|scrub|scrubs|rub|mop)\b", said) and \
            labels[k - 1].vertical != "touching":  # "wipe the left edge first" where step 4 hovers: contact too?
        return normal, (), Question(f"'{said}': step {k} at the {ip} is {labels[k - 1].vertical} the surface now; "
                                    f"should it only {moved[:4]} there ('{moved}'), or also touch?", (), (said,),
                                    (moved,))
    return moved, (f"read '{said}' as '{moved}'",), None


_COUNT_SAID = re.compile(r"(?<![\w.])(?P<n>[2-9]|\d\d+) (?:more |extra |additional )?times\b"
                         r"(?! (?:as|the|faster|slower|longer|shorter|quicker|more|less|further|deeper|bigger|"
                         r"smaller|higher|lower|harder|softer|what)\b)")
"""A count of runs ("3 times", "twice" is "2 times" in the normal form), not a factor ("2 times
as long", "3 times faster")."""


def unread_count(normal: str, edits: tuple[EditOp, ...]) -> str | None:
    """The count of repetition said in ``normal`` when the reading's ``edits`` repeat nothing
    ("wipe the tray 3 times" read as the contact wish alone): the count was dropped, so the
    words are reported and the request asked, never applied without them. None where no count is
    said or the edits repeat (a copy, a range repeated, a Repeat node)."""
    m = _COUNT_SAID.search(normal)
    if m is None or not edits or any(isinstance(e, RepeatRange | RepeatNodes) for e in edits):
        return None
    return m.group(0)


_ADDING = re.compile(r"\b(?:add|adds|adding|insert\w*|put|place|include|append|stick)\b(?: \w+){0,3}? "
                     r"(?:steps?|stops?|poses?|points?|waypoints?|positions?|visits?)\b")
_AGAIN_OVER = re.compile(r"\b(?:go|goes|went|going|visit|visits|visited|pass|passes|passed|come|comes|came)"
                         r"(?: \w+){0,2}? (?:over|through|by|to|past|across) the (?:very )?middle\b(?: \w+){0,3}? "
                         r"(?:1 more time|again|another time)\b")
"""'It went over the middle once more at the end': one more visit of the middle, a point as for a new step."""
_MIDDLE_TAIL = (r"the (?:very )?middle"
                         r"(?: of (?:the |it )?(?:tray|glass|table|bowl|plate|board|object))?\b"
                         r"(?! (?:edge|edges|mid|point|points|row|column|part|parts|strip|band|area|region|section|"
                         r"half|third|steps?|poses?|ones?|2|3|of|top|bottom|left|right|side|rim)\b)")
_THE_MIDDLE = re.compile(r"\b(?P<lead>(?:over|at|above|in|to|on|through|via|into) )" + _MIDDLE_TAIL)


def middle_point(normal: str, ips: tuple[str, ...]) -> tuple[str, tuple[str, ...]]:
    """'Add a step over the middle between 1 and 2': the place of a new step is a point, so 'the
    middle' is the reference object's center (when it has one), not the middle region whose steps
    the reader would edit instead (it set the middle steps above and added nothing). Only in a
    request that adds a step; elsewhere 'the middle' keeps its region reading."""
    if "center" in ips and STEP_AT_PLACE.search(normal):  # "step 2 ought to clean the middle": one step, a point
        m = re.search(r"\b(?P<lead>(?:wipe|wipes|clean|cleans|scrub|scrubs|rub|rubs|polish|polishes|mop|mops) )"
                      + _MIDDLE_TAIL, normal)
        if m is not None:
            return normal[:m.start()] + f"{m.group('lead')}the center" + normal[m.end():], (
                f"read '{m.group(0)[len(m.group('lead')):]}' as the center (the step's point)",)
    if "center" not in ips or (_ADDING.search(normal) is None and _AGAIN_OVER.search(normal) is None):
        return normal, ()
    said: list[str] = []

    def point(m: re.Match[str]) -> str:
        said.append(m.group(0))
        return f"{m.group('lead')}the center"

    out = _THE_MIDDLE.sub(point, normal)
    return out, tuple(f"read '{x}' as the center (the new step's point)" for x in said)


_KIND_NOUNS = {"corners": "corner", "corner steps": "corner", "corner points": "corner", "edges": "edge",
               "edge steps": "edge", "edge points": "edge", "mid points": "mid point", "midpoints": "mid point",
               "rims": "rim", "rim steps": "rim", "rim poses": "rim", "corner poses": "corner", "edge poses": "edge"}
_KIND_ORDER = re.compile(
    r"^(?:(?:please|can you|could you|just|now|and|i want you to|i d like you to|i would like you to) )*"
    rf"(?:(?:do|visit|wipe|clean|go to|go through|go over|run|take|touch|hit) )?(?:(?:all )?the (?P<kind>"
    rf"{'|'.join(sorted(_KIND_NOUNS, key=len, reverse=True))})|steps (?P<a>\d+) (?P<sep>and|to|-|through) "
    rf"(?:step )?(?P<b>\d+)) (?:the )?(?:in |the )?(?:the )?"
    r"(?:other|opposite|reverse|reversed|backwards?|inverse) (?:order|way round|way around|direction|sequence)"
    r"(?: please)?(?: \.)?$")


def kind_order(normal: str, labels: list[SemanticLabel]) -> tuple[str, tuple[str, ...], Question | None]:
    """'Do the corners in the other order', 'visit the rims the opposite way round': the steps at
    points of that kind run in reverse order, read as 'reverse the order of steps K to M' when
    they are one run of the plan. Steps of that kind apart from each other, or fewer than two, are
    asked (which order?), never guessed. Returns the text, what was read, and the question."""
    m = _KIND_ORDER.match(normal.strip())
    if m is None:
        return normal, (), None
    if m.group("a"):  # "do steps 4 and 5 in the other order" ("the edge steps", resolved)
        a, b = int(m.group("a")), int(m.group("b"))
        if not (1 <= a < b <= len(labels)) or (m.group("sep") == "and" and b != a + 1):
            return normal, (), None
        read = f"reverse the order of steps {a} to {b}"
        return read, (f"read '{normal.strip()}' as '{read}'",), None
    kind = _KIND_NOUNS[m.group("kind")]
    steps = [k for k, lab in enumerate(labels, start=1) if lab.ip.endswith(kind) or f"{kind} " in lab.ip
             or f"-{kind}" in lab.ip]
    if len(steps) >= 2 and steps == list(range(steps[0], steps[-1] + 1)):
        read = f"reverse the order of steps {steps[0]} to {steps[-1]}"
        return read, (f"read '{normal.strip()}' as '{read}' (the {m.group('kind')})",), None
    where = ", ".join(map(str, steps)) or "none"
    why = "they are not one run of the plan" if len(steps) >= 2 else "there is nothing to reorder"
    return normal, (), Question(f"'{normal.strip()}': the steps at {'an' if kind[0] in 'aeiou' else 'a'} {kind} are "
                                f"{where}; {why}: which steps should come in which order? (e.g. 'move step 3 before "
                                "step 1')", (), (normal.strip(),))


def rewrite(normal: str, labels: list[SemanticLabel], durations: list[float],
            lex: Lexicon) -> tuple[str, tuple[str, ...]]:
    """Every rewrite of this module, in the order each needs (step lists first: the others read
    'steps N to M'); the descriptions say what was read."""
    out, carried = carry_on(normal)
    out, back = back_to_start(out, labels)  # "end where you started": step 1 once more at the end
    out, middle = middle_point(out, tuple(lex.ips))  # "add a stop over the middle ...": the center
    out = step_lists(out)
    out, ordered = ordinal_place(out, len(labels))
    out, bare = bare_ranges(out, len(labels))
    out, spread = distributed(out, labels, durations)
    out = between_named(out, len(labels))
    out = order_state(out)
    out = switch_to(out, lex)
    out = copy_placed(out)
    out = one_more(out)
    out, placed = unplaced_new_step(out, labels, lex)
    out, said = start_over(out)
    out, again = narrated_again(out)
    out, cycles = pour_cycles(out, labels) if pouring.is_pouring(labels) else (out, ())
    out, found = stretches(out, labels, lex)
    return out, (*carried, *back, *middle, *ordered, *bare, *spread, *placed, *said, *again, *cycles,
                 *(r.describe() for r in found))


__all__ = ["ValueList", "approach_once", "back_to_start", "bare_ranges", "between_named", "carry_on", "copy_placed",
           "distributed",
           "exact_copy", "kind_order", "middle_point", "mismatched_values", "multiplied", "narrated_again",
           "nothing_changes", "one_more",
           "order_state", "ordinal_place",
           "pour_cycles", "rewrite", "start_at", "start_over", "step_lists", "stretches", "switch_to",
           "unplaced_new_step", "unread_count",
           "value_list"]
