"""References to the last applied change: the same change again, moved, revised or undone.

"Do the same for the next step", "now step 3 the same way", "not that one, I meant step 2",
"put that one back how it was", "not faster, I meant slower", "actually make it 60": such a
request refers to what the previous applied request did, which the words alone do not say. The
refiner's :class:`~replan.refine.backend.Focus` carries the plan before that request (the
version undo would restore) and its words, so the change is read step by step from the two plans
(label components, duration, stiffness), never guessed; what cannot be read from them asks.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from difflib import SequenceMatcher
from typing import cast

from replan.bt import BehaviorTree, SemanticLabel
from replan.geometry import wrap_deg

from ..backend import Focus, Question
from ..edits import EditOp, SetDuration, SetLabel, SetStiffness
from .references import steps_text
from .text import normalize
from .units import SECONDS

_FILL = r"(?:(?:ok|okay|now|and|also|then|please|actually|oh|oops|no|wait|yes|yeah|so|um|uh|great|good|nice|" \
        r"thanks|cool|hmm|sorry|,|(?:that|this|it) (?:was|is) (?:wrong|not right|not what i wanted|a mistake|bad))\s+)*"
_TGT = (r"(?:step (?P<n>\d+)|steps (?P<many>\d+(?: (?:,|and|to) \d+)+)|"
        r"(?P<next>the next (?:1|step|pose)|the (?:1|step|pose) after (?:it|that|this))|"
        r"(?P<prev>the previous (?:1|step|pose)|the (?:1|step|pose) before (?:it|that|this)))")
_END = r"(?:\s+(?:too|as well|also|please|instead))*\s*$"
_FOCUS_WORDS = r"(?:it|that|that 1|this 1|that step|this step|the same step|them|those|those steps)"
_SAME = (
    re.compile(rf"^{_FILL}(?:(?:do|make|apply|repeat|copy)(?: exactly)? (?:the same|that|this|it)"
               rf"(?: thing| change| again)?|"
               rf"(?:the )?same(?: thing| change)?) (?:for|to|with|on|at) {_TGT}{_END}"),
    re.compile(rf"^(?=.*\b(?:same|like that|that way|too|as well|also)\b|(?:.*\b)?(?:and|now|then)\b)"
               rf"{_FILL}(?:do |and )?{_TGT}(?: (?:the same(?: way)?|in the same way|like that|that way|the same "
               rf"thing))?{_END}"),
    # "steps 4 and 5 get that too", "step 3 should have the same": the change as what the steps receive
    re.compile(rf"^{_FILL}{_TGT} (?:should |can |could |must |will |also )?(?:get|gets|have|has|receive|receives|"
               rf"need|needs|deserve|deserves) (?:that|this|it|that change|this change|the same(?: thing| change| "
               rf"treatment)?)(?: (?:done|applied))?{_END}"))
"""A bare step reference ("step 4") repeats nothing: a marker of sameness or addition must be said."""
_CORRECTION = (re.compile(rf"^{_FILL}not (?:{_FOCUS_WORDS}|step \d+)\s*,?\s*(?:i meant|i mean|meant|but|rather|"
                          rf"it should be|it was)? ?{_TGT}{_END}"),)
_RESTORE = (
    re.compile(rf"^{_FILL}(?:put|set|make|turn|bring|change|get|return|have)(?: {_FOCUS_WORDS}| {_TGT})? (?:back )?"
               rf"(?:to )?(?:how|the way|what|as|like) (?:it|they) (?:was|were|used to be)(?: before)?{_END}"),
    re.compile(rf"^{_FILL}(?:revert|restore|undo)(?: the change (?:to|of|on))?(?: {_FOCUS_WORDS}| {_TGT})?(?: back)?"
               rf"(?: to (?:how|what) (?:it|they) (?:was|were)(?: before)?)?{_END}"),
    # "no, I did not want step 2 faster, put it back": the change rejected, then taken back
    re.compile(rf"^{_FILL}i (?:did not|do not|never) (?:want|ask for|mean|say)\w*(?: (?:it|that|this|{_TGT}))?"
               rf"(?: \w+){{0,3}}?\s*,?\s*(?:(?:so|just|please|and) )*(?:put|set|change|turn|bring|make) "
               rf"(?:it|that|them|this) back(?: (?:to (?:how|what|the way) (?:it|they) (?:was|were)(?: before)?|"
               rf"as (?:it|they) (?:was|were)|to normal))?{_END}"))


def _first(patterns: tuple[re.Pattern[str], ...], text: str) -> re.Match[str] | None:
    return next((m for p in patterns if (m := p.search(text)) is not None), None)


_REVISED = re.compile(rf"^{_FILL}not (?P<wrong>(?:\w+ ){{0,3}}?\w+)\s*,?\s*(?:i meant|i mean|i wanted|i said|rather|"
                      rf"but|it should be|make it|i want(?: it)?)\s+(?P<right>(?:\w+ ){{0,5}}?\w+)(?: instead)?\s*$")
"""'not faster, I meant slower': the last change was the wrong one; it is undone and the words
after the repair marker are read on the steps it touched."""


_VALUE_REVISION = re.compile(rf"^{_FILL}(?:(?:make|set|change|turn|put) (?:it|that|that 1|this 1) (?:to |at )?|"
                             rf"(?:it|that) should (?:be|have been) |rather |i meant |i mean |instead )+"
                             rf"(-?\d+(?:\.\d+)?)(?: instead| then| please)?\s*$")
"""'actually make it 60' after 'rotate step 2 to 30 degrees': a bare value revises the last change,
in the component that change set (its unit is that component's)."""


@dataclass(frozen=True)
class ChangeReading:
    """A request that refers to the last applied change: ``ops`` redo it on other steps or undo
    it on the steps it touched; ``question`` when that cannot be read from the plans; ``then``:
    a request to read after ``ops`` (a revision: "not faster, I meant slower")."""

    said: str
    ops: tuple[EditOp, ...] = ()
    descriptions: tuple[str, ...] = ()
    question: Question | None = None
    then: str | None = None


def _aligned(before: list[object], after: list[object]) -> dict[int, int]:
    """Steps of ``after`` (1-based) -> the step of ``before`` they were (kept or changed in place)."""
    out: dict[int, int] = {}
    for tag, i1, i2, j1, j2 in SequenceMatcher(None, before, after, autojunk=False).get_opcodes():
        if tag == "equal" or (tag == "replace" and i2 - i1 == j2 - j1):
            out.update({j1 + k + 1: i1 + k + 1 for k in range(j2 - j1)})
    return out


def _targets(m: re.Match[str], focus: Focus, n: int) -> list[int] | None:
    """The steps a reference to the last change is to be applied to; None when one is not a step."""
    if m.group("n"):
        ks = [int(m.group("n"))]
    elif m.group("many"):
        said = m.group("many")
        ends = [int(x) for x in re.findall(r"\d+", said)]
        ks = list(range(ends[0], ends[1] + 1)) if " to " in said and len(ends) == 2 else ends
    elif m.group("next"):
        ks = [max(focus.steps) + 1]
    else:
        ks = [min(focus.steps) - 1]
    return ks if all(1 <= k <= n for k in ks) else None


def read_change(normal: str, focus: Focus | None, tree: BehaviorTree) -> ChangeReading | None:
    """'do the same for the next step', 'now step 3 the same way', 'not that one, I meant step 2',
    'put that one back how it was': the change the last applied request made (``focus.previous``
    against ``tree``, step by step), repeated on the named step, moved to it, or undone on the steps
    it touched. None when the request says none of these (or there is no earlier plan to read)."""
    same, corr, back = _first(_SAME, normal), _first(_CORRECTION, normal), _first(_RESTORE, normal)
    revised = _REVISED.search(normal) if not (same or corr or back) else None
    bare = _VALUE_REVISION.search(normal) if not (same or corr or back or revised) else None
    half = _HALFWAY.search(normal) if not (same or corr or back or revised or bare) else None
    m = corr or same or back or revised or bare or half
    if m is None or focus is None or focus.previous is None or not focus.steps:
        return None
    said = m.group(0).strip()
    trajs, olds = tree.trajectories(), focus.previous.trajectories()
    if len(trajs) != len(olds) or not 1 <= focus.trajectory <= len(trajs):
        return None
    node = focus.trajectory
    cur, old = trajs[node - 1][1].waypoints, olds[node - 1][1].waypoints
    was = _aligned(list(old), list(cur))
    changed = [j for j in focus.steps if j in was]
    if not changed:
        return ChangeReading(said, question=Question(
            f"'{said}': the last change added steps, it did not change one, so there is no earlier value to "
            "copy or restore; say what the step should be", (), (said,)))
    if half is not None:
        return _halfway(said, node, changed, was, old, cur)
    if bare is not None:
        return _revise_value(said, float(bare.group(1)), node, changed, was, old, cur)
    if revised is not None:
        if len(changed) != len(focus.steps):
            return ChangeReading(said, question=Question(
                f"'{said}': the last change added steps, which I cannot take back here; undo it, then say what "
                "you meant", (), (said,)))
        ops_back = [op for j in changed for op in _set_to(node, j, old[was[j] - 1], cur[j - 1])]
        ops_back += _stiffness_back(node, olds[node - 1][1].stiffness, trajs[node - 1][1].stiffness)
        return ChangeReading(said, tuple(ops_back), (f"{steps_text(changed)} back as before the last change",),
                             then=f"make {steps_text(changed)} {revised.group('right')}")
    named = any(m.groupdict().get(k) for k in ("n", "many", "next", "prev"))
    targets = _targets(m, focus, len(cur)) if named else None
    if back is not None and not (same or corr):
        steps = targets if targets is not None else changed
        ops: list[EditOp] = []
        for j in steps:
            if j not in was or cur[j - 1] == old[was[j] - 1]:
                return ChangeReading(said, question=Question(
                    f"'{said}': the last change did not change step {j}; which step should go back, and to what?",
                    (), (said,)))
            ops.extend(_set_to(node, j, old[was[j] - 1], cur[j - 1]))
        if set(steps) == set(changed):  # the whole change undone: the stiffness it set too
            ops += _stiffness_back(node, olds[node - 1][1].stiffness, trajs[node - 1][1].stiffness)
        return ChangeReading(said, tuple(ops), (f"step {', '.join(map(str, steps))} back as it was before the last "
                                                "change",))
    if targets is None:
        return ChangeReading(said, question=Question(
            f"'{said}': which step? the plan has steps 1..{len(cur)}", (), (said,)))
    deltas = {_delta(old[was[j] - 1], cur[j - 1]) for j in changed}
    deltas.discard(())
    if len(deltas) != 1:
        return ChangeReading(said, question=Question(
            f"'{said}': the last change did different things to {steps_text(changed)}; say what "
            f"{steps_text(targets)} should be", (), (said,)))
    delta = deltas.pop()
    valued = focus.request is not None and re.search(rf"\d ?{SECONDS}\b", normalize(focus.request))
    if valued and any(k == "duration" for k, _ in delta):  # "take 3 seconds": the value said, not a ratio
        seconds = cur[changed[0] - 1].duration_s
        delta = tuple(("seconds", seconds) if k == "duration" else (k, v) for k, v in delta)
    relative = focus.request is not None and re.search(r"\bby -?\d|\b(?:more|less|further|farther|another|extra)\b",
                                                        normalize(focus.request))
    if relative and any(k == "rotation" for k, _ in delta):  # "rotate step 2 by 45": the turn, not the angle
        j = changed[0]
        la, lb = old[was[j] - 1].target, cur[j - 1].target
        if isinstance(la, SemanticLabel) and isinstance(lb, SemanticLabel) and la.axis == lb.axis:
            delta = tuple(("turn", (lb.axis, lb.angle_deg - la.angle_deg)) if k == "rotation" else (k, v)
                          for k, v in delta)
    ops = []
    if corr is not None:  # "not that one, I meant step 2": the change goes from the focus to the step named
        for j in changed:
            if j not in targets:
                ops.extend(_set_to(node, j, old[was[j] - 1], cur[j - 1]))
    for k in targets:
        ops.extend(_apply_delta(node, k, cur[k - 1], delta))
    what = "moved" if corr is not None else "repeated"
    return ChangeReading(said, tuple(ops), (f"the last change {what} to {steps_text(targets)}",))


def _revise_value(said: str, value: float, node: int, changed: list[int], was: dict[int, int],
                  old: tuple[object, ...] | list[object], cur: tuple[object, ...] | list[object]) -> ChangeReading:
    """The last change again, with ``value`` in the one component it set (an angle or a duration)."""
    kinds = {k for j in changed for k, _ in _delta(old[was[j] - 1], cur[j - 1])}
    if kinds == {"rotation"}:
        ops: list[EditOp] = [SetLabel(node=node, steps=changed, angle_deg=round(value))]
        return ChangeReading(said, tuple(ops), (f"the last change revised: {round(value)}°",))
    if kinds == {"duration"} and value > 0:
        ops = [SetDuration(node=node, steps=changed, duration_s=value)]
        return ChangeReading(said, tuple(ops), (f"the last change revised: {value:g} s",))
    return ChangeReading(said, question=Question(
        f"'{said}': {value:g} of what? the last change set {', '.join(sorted(kinds)) or 'nothing a number says'}; "
        "say the unit (degrees or seconds)", (), (said,)))


def _delta(a: object, b: object) -> tuple[tuple[str, object], ...]:
    """The components of a waypoint that changed from ``a`` to ``b`` (label parts and duration)."""
    out: list[tuple[str, object]] = []
    la, lb = getattr(a, "target", None), getattr(b, "target", None)
    if isinstance(la, SemanticLabel) and isinstance(lb, SemanticLabel):
        if la.ip != lb.ip:
            out.append(("ip", lb.ip))
        if la.vertical != lb.vertical:
            out.append(("vertical", lb.vertical))
        if (la.axis, la.angle_deg) != (lb.axis, lb.angle_deg):
            out.append(("rotation", (lb.axis, lb.angle_deg)))
    da, db = getattr(a, "duration_s", None), getattr(b, "duration_s", None)
    if da != db and da and db:
        out.append(("duration", round(db / da, 6)))
    return tuple(out)


def _apply_delta(node: int, step: int, wp: object, delta: tuple[tuple[str, object], ...]) -> list[EditOp]:
    comps: dict[str, object] = {}
    ops: list[EditOp] = []
    for key, value in delta:
        if key == "rotation":
            axis, angle = cast(tuple[str, int], value)
            comps.update(axis=axis, angle_deg=angle)
        elif key == "duration":
            ops.append(SetDuration(node=node, steps=[step], scale=float(value)))  # type: ignore[arg-type]
        elif key == "turn":
            axis, by = cast(tuple[str, int], value)
            label = getattr(wp, "target", None)
            if isinstance(label, SemanticLabel):
                comps.update(axis=axis, angle_deg=int(wrap_deg(label.angle_deg + by)))
        elif key == "seconds":
            ops.append(SetDuration(node=node, steps=[step], duration_s=float(value)))  # type: ignore[arg-type]
        else:
            comps[key] = value
    if comps:
        ops.insert(0, SetLabel(node=node, steps=[step], **comps))  # type: ignore[arg-type]
    return ops


def _stiffness_back(node: int, was: str, now: str) -> list[EditOp]:
    return [SetStiffness(node=node, stiffness=was)] if was != now else []  # type: ignore[arg-type]


_HALFWAY = re.compile(rf"^{_FILL}(?:(?:that|it|this) (?:is|was) (?:too much|too far|a bit much|overdone|a lot)"
                      rf"\s*,?\s*)?(?:(?:let us|just|so|ok|maybe) )*(?:meet (?:me )?(?:in the middle|halfway|half way)|"
                      rf"split the difference|(?:go |come |bring it |take it )?(?:back )?(?:halfway|half way)"
                      rf"(?: back)?|"
                      rf"somewhere in between|in between(?: the 2)?)(?: please| then)?{_END}")
"""'That's too much, meet me halfway': the last change was too big; each number it changed goes
halfway back (a tilt angle, a duration). A change of place or height has no halfway: it asks."""


def _halfway(said: str, node: int, changed: list[int], was: dict[int, int], old: tuple[object, ...] | list[object],
             cur: tuple[object, ...] | list[object]) -> ChangeReading:
    ops: list[EditOp] = []
    notes: list[str] = []
    for j in changed:
        a, b = old[was[j] - 1], cur[j - 1]
        la, lb = getattr(a, "target", None), getattr(b, "target", None)
        if isinstance(la, SemanticLabel) and isinstance(lb, SemanticLabel) and la != lb:
            if (la.ip, la.vertical, la.axis) != (lb.ip, lb.vertical, lb.axis):
                return ChangeReading(said, question=Question(
                    f"'{said}': the last change moved step {j} from {la.to_text()} to {lb.to_text()}; a place or a "
                    f"height has no halfway: say what step {j} should be", (), (said,)))
            angle = round((la.angle_deg + lb.angle_deg) / 2)
            ops.append(SetLabel(node=node, steps=[j], angle_deg=angle))
            notes.append(f"step {j}: {lb.axis} {lb.angle_deg}° -> {angle}° (halfway back from {la.angle_deg}°)")
        da, db = getattr(a, "duration_s", None), getattr(b, "duration_s", None)
        if da is not None and db is not None and da != db:
            seconds = round((da + db) / 2, 3)
            ops.append(SetDuration(node=node, steps=[j], duration_s=seconds))
            notes.append(f"step {j}: {db:g} s -> {seconds:g} s (halfway back from {da:g} s)")
    if not ops:
        return ChangeReading(said, question=Question(
            f"'{said}': the last change set no number I can take halfway back; say what it should be", (), (said,)))
    return ChangeReading(said, tuple(ops), tuple(notes))


def _set_to(node: int, step: int, wp: object, now: object) -> list[EditOp]:
    """Edits that give step ``step`` (now waypoint ``now``) the label and duration of waypoint ``wp``."""
    label = getattr(wp, "target", None)
    ops: list[EditOp] = []
    if isinstance(label, SemanticLabel) and label != getattr(now, "target", None):
        ops.append(SetLabel(node=node, steps=[step], ip=label.ip, vertical=label.vertical, axis=label.axis,
                            angle_deg=label.angle_deg))
    duration = getattr(wp, "duration_s", None)
    if duration is not None and duration != getattr(now, "duration_s", None):
        ops.append(SetDuration(node=node, steps=[step], duration_s=duration))
    return ops


__all__ = ["ChangeReading", "read_change"]
