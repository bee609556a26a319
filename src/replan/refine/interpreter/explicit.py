"""Explicit edits of a clause: swap, reverse, move, delete, repeat, relabel ("step 5 should be X",
"instead of X go to Y", "steps 2-5 touching"), insert (positions, sequences of points, narration
of the plan's own steps) and rotations or vertical words that hold for the whole plan."""

from __future__ import annotations

import re

from replan.bt import SemanticLabel
from replan.geometry import wrap_deg

from ..edits import Delete, Insert, Move, ReplaceRange, SetLabel, Swap
from . import pouring, repetition
from .families import TaskFamily
from .grammar import Angle, Clause, IPRef
from .state import PlanState, UnresolvedError
from .stepnames import STEP_LIST

_APPEND = re.compile(r"\b(?:append|appends|appended|appending|tack\w* on)\b")
_ONLY_KEEP = re.compile(rf"\b(?:keep|leave|retain|use|do|run) only (?:the )?{STEP_LIST}"
                        rf"|\bonly (?:keep|leave|retain|use|do|run) (?:the )?{STEP_LIST}"
                        rf"|\b(?:keep|leave) (?:just|nothing but) (?:the )?{STEP_LIST}")
ADD_VERB = r"\b(?:add|adding|insert|inserting|include|append)\b"
_ENDS_THERE = re.compile(r"(?:(?:please|now|then|and|so|just) )*(?:end|finish|end up|wind up)\b(?: (?:the|your) "
                         r"(?:path|plan|motion|movement|pour|pouring|trajectory|sequence|run|task))?"
                         r"(?! (?:with|after|before|at step|on step)\b)")
"""'End the path beside the glass', 'finish over the centre': the new point is where the plan ends, placed."""
_MORE_STEPS = re.compile(r"\b(?:another|more|extra|additional|new|fifth|sixth|seventh|eighth)\b")
"""Words that say a step is added ("one more step", "another pose"), as a verb of adding does."""
_POSE_AGAIN = re.compile(r"\b(?:deep|deeper|deepest|upright|straight|level|flat|vertical|tilted|steep|steeper)"
                         r" again\b")
"""'Again' after a word for a pose ("then deep again", "upright again"): that pose once more, like
"go to X again" after a point; no repetition of the task."""
_DUPLICATE = re.compile(r"\b(?:duplicate|duplicated|duplicating|copy|copied|clone|cloned|a copy of|double up)\b")

_SINGLE = re.compile(r"\b(?:with|by|into) (?:a single|just 1|only 1|1 single|1|a|1 new|a new|a single new) "
                     r"(?:pose|step|point|position|move|stop|target)\b|\b(?:merge|combine|collapse)\b")


class ExplicitEdits:
    """The explicit-edit handlers, shared state in ``self.s``."""

    def __init__(self, state: PlanState) -> None:
        self.s = state
        self.pending_angle: Angle | None = None
        self.contact = False

    def _ip_step(self, ref: IPRef) -> int:
        if ref.ip is None:
            raise UnresolvedError(f"'{ref.text}' is not an interaction point of the {self.s.traj.reference}")
        hits = self.s.ip_steps(ref.ip)
        if not hits:
            raise UnresolvedError(f"the plan does not visit the {ref.ip}")
        after = [h for h in hits if self.s.cursor is None or h > self.s.cursor]
        return after[0] if after else hits[-1]

    def _structural(self, c: Clause) -> bool:
        s = self.s
        steps = s.steps(c.steps) if c.steps else []
        refs = [r for r in c.ips if r.ip is not None]
        if c.has("swap") and (len(steps) == 2 or (not steps and len(refs) == 2)):
            a, b = steps if len(steps) == 2 else [self._ip_step(r) for r in refs]
            return s.apply(Swap(node=s.node, a=a, b=b))
        if c.has("reverse") and len(steps) >= 2:
            lo, hi = min(steps), max(steps)
            block = [l.to_text() for l in s.labels[lo - 1:hi]][::-1]
            # each step keeps its own time, as a swap does ("run the steps in reverse order")
            times = [w.duration_s for w in s.traj.waypoints[lo - 1:hi]][::-1]
            return s.apply(ReplaceRange(node=s.node, start=lo, end=hi, labels=block, durations_s=times))
        if steps and _DUPLICATE.search(c.text) and not c.targets:
            at = s.position(c.position) if c.position else s.n + 1 if _APPEND.search(c.text) else None
            return self._duplicate(steps, at)  # "append a copy of step 3": appending is adding at the end
        moved = self._move(c, steps)
        if moved is not None:
            return moved
        if steps and _ONLY_KEEP.search(c.text) and not c.targets and not c.has("delete"):
            gone = [i for i in range(1, s.n + 1) if i not in steps]  # "keep only steps 2 to 4": the rest go
            return s.apply(Delete(node=s.node, steps=gone)) if gone else False
        if c.has("delete") and not c.has("tilt_back"):
            gone = steps or [i for r in refs for i in s.ip_steps(r.ip or "")]
            if not gone and refs:
                raise UnresolvedError(f"the plan does not visit the {refs[0].ip}")
            if gone:
                return s.apply(Delete(node=s.node, steps=sorted(set(gone))))
        if re.search(r"\bredo (?:it|this|that|everything)\b", c.text) and not (steps or c.times or c.extra_times):
            raise UnresolvedError("'redo it' can mean doing it once more or doing it differently; say 'repeat "
                                  "the task once more' or what should change")
        explicit = re.search(r"\b(?:repeat\w*|redo)\b", c.text) is not None
        again = _POSE_AGAIN.search(c.text) is not None and c.times is None  # "deep again": a pose, not a repeat
        if explicit or (not c.targets and not again and not repetition.changes_too(c) and (
                c.has("repeat") or c.extra_times or c.times)):
            return self._repeat(c, steps)  # "again" next to a point ("go to X again") is no repetition
        return False

    def _duplicate(self, steps: list[int], at: int | None = None) -> bool:
        """'duplicate step 4', 'copy steps 2 to 3': a copy of the steps (labels and durations), in
        their order, right after the last of them, or at the position said ("copy step 3 to the
        end": index ``at``)."""
        s = self.s
        chosen = sorted(steps)
        at = chosen[-1] + 1 if at is None else at
        labels = [s.labels[i - 1].to_text() for i in chosen]
        durations = [s.traj.waypoints[i - 1].duration_s for i in chosen]
        if s.apply(Insert(node=s.node, position=at, labels=labels, durations_s=durations)):
            s.cursor = at + len(labels) - 1
            return True
        return False

    def _move(self, c: Clause, steps: list[int]) -> bool | None:
        s = self.s
        m = re.search(r"\b(?:move|put|place|shift|bring|do|execute|perform|make|reorder|relocate)(?: :)? (?:the )?"
                      r"step (\d+)\b", c.text)  # "reorder: step 3 after step 4" (a heading verb)
        m2 = re.search(r"\bstep (\d+) (?:should |must |has to |will |needs to |to )?(?:come|go|happen|be done|be "
                       r"executed|be performed|be|move) (?:right |just )?(?:after|before|first|last|at the end|at "
                       r"the beginning|(?:\d+ )?(?:steps? |places? |positions? )?(?:earlier|later|sooner))", c.text)
        m3 = re.search(r"(?<!the )(?<!last )(?<!final )(?<!first )(?<!that )(?<!this )\b(?:move|shift|bring|put)\b",
                       c.text) if c.steps and c.steps[0].kind == "last" else None  # "the last move": a noun
        if not (m or m2 or m3) or c.targets or c.position is None or len(steps) != 1:
            return None
        if c.has("repeat") or c.extra_times or c.times:
            return None  # "do step 2 again at the end": a copy there, the step stays where it is
        step = steps[0]
        pos = c.position
        if pos.kind in ("after", "before"):
            k = s.step(pos.step)
            to = (k + (1 if step > k else 0)) if pos.kind == "after" else (k if step > k else k - 1)
        elif pos.kind == "end":
            to = s.n
        elif pos.kind == "begin":
            to = 1
        elif pos.kind == "at":
            to = pos.step
        else:
            return None
        to = max(1, min(to, s.n))
        if s.apply(Move(node=s.node, step=step, to=to)):
            s.cursor = to  # "move step 3 to the end and make it touch": "it" is the moved step
            return True
        return False

    def _repeat(self, c: Clause, steps: list[int]) -> bool:
        s = self.s
        copies = c.extra_times or (c.times - 1 if c.times and c.times > 1 else 1)
        if steps:
            lo, hi = min(steps), max(steps)
            fix = [i for i in steps if c.vertical == "touching" and s.labels[i - 1].vertical != "touching"]
            if fix and c.angle is None:  # "steps 4 and 5 should touch, and loop them 3 times": the contact, then
                s.apply(SetLabel(node=s.node, steps=fix, vertical="touching"))  # the copies (it was dropped); never
                # "above" ("loop over steps 2 to 4 a second time": "over" is no height there)
        else:
            lo, hi = s.after_approach()[0], s.n
        pos = s.position(c.position) if c.position else None
        return s.apply(repetition.repeat(s.node, lo, hi, copies, pos, tree=s.tree, whole=not steps))

    def _components(self, c: Clause, old: SemanticLabel | None) -> dict[str, object]:
        out: dict[str, object] = {}
        if c.vertical is not None:
            out["vertical"] = c.vertical
        if c.angle is not None:
            value = c.angle.value_deg + (old.angle_deg if c.angle.relative and old else 0)
            out["angle_deg"] = value
            if c.angle.axis:
                out["axis"] = c.angle.axis
        return out

    def _relabel(self, c: Clause) -> bool:
        """Change existing steps: 'step 5 should be X', 'instead of X go to Y', 'steps 2-5 touching'."""
        s = self.s
        olds = [r for r in c.ips if r.role == "old" and r.ip]
        targets = [r for r in c.targets if r.ip]
        steps = s.steps(c.steps) if c.steps else []
        adding = re.search(ADD_VERB, c.text) is not None
        if olds and targets:
            at_old = [i for r in olds for i in s.ip_steps(r.ip or "")]
            chosen = [i for i in steps if i in at_old] or steps or \
                [i for i in at_old if i in s.after_approach()] or at_old
            if not chosen:
                raise UnresolvedError(f"the plan does not visit the {olds[0].ip}")
            for i in chosen:
                s.apply(SetLabel(node=s.node, steps=[i], ip=targets[0].ip,
                                 **self._components(c, s.labels[i - 1])))  # type: ignore[arg-type]
            s.cursor = max(chosen)
            if len(targets) > 1:
                self._insert_ips(c, targets[1:], s.cursor + 1)
            return True
        if not steps or (c.position is not None and adding):
            if c.old_vertical and c.vertical and not targets:
                chosen = [i for i, l in enumerate(s.labels, start=1) if l.vertical == c.old_vertical]
                if chosen:
                    return s.apply(SetLabel(node=s.node, steps=chosen, vertical=c.vertical))
            return False
        if adding and targets and c.position is None:
            return False
        if c.old_vertical:
            steps = [i for i in steps if s.labels[i - 1].vertical == c.old_vertical] or steps
        comps = self._components(c, None)
        if not targets and not comps:
            return False
        if targets and len(targets) > len(steps) and steps == list(range(min(steps), max(steps) + 1)):
            labels = [self._new_label(r.ip or "", min(steps) + k, c) for k, r in enumerate(targets)]
            s.apply(ReplaceRange(node=s.node, start=min(steps), end=max(steps), labels=labels))
            s.cursor = min(steps) + len(targets) - 1
            return True
        if len(targets) == 1 and len(steps) > 1 and _SINGLE.search(c.text):  # "replace steps 4 and 5 with a
            if steps != list(range(min(steps), max(steps) + 1)):             # single pose at ...": one step for all
                raise UnresolvedError(f"steps {', '.join(map(str, steps))} are not one after another: which "
                                      "of them should the single step replace?")
            label = self._new_label(targets[0].ip or "", min(steps), c)
            s.apply(ReplaceRange(node=s.node, start=min(steps), end=max(steps), labels=[label]))
            s.cursor = min(steps)
            return True
        pairs = list(zip(steps, targets, strict=False)) if len(targets) == len(steps) else \
            [(i, targets[0] if targets else None) for i in steps]
        relative = c.angle is not None and c.angle.relative
        if relative or len(targets) > 1:
            for i, r in pairs:
                s.apply(SetLabel(node=s.node, steps=[i], ip=r.ip if r else None,
                                 **self._components(c, s.labels[i - 1])))  # type: ignore[arg-type]
        else:
            s.apply(SetLabel(node=s.node, steps=steps, ip=targets[0].ip if targets else None,
                             **comps))  # type: ignore[arg-type]
        s.cursor = max(steps)
        if c.angle is not None and self.pending_angle is not None:
            self.pending_angle = None
        return True

    def _insert(self, c: Clause) -> bool:
        s = self.s
        targets = [r for r in c.targets if r.ip]
        anchor_refs = [r for r in c.ips if r.role in ("after", "before") and r.ip]
        position = c.position
        if not targets and anchor_refs and c.position is not None and c.position.kind == "after_ip":
            targets, position = anchor_refs, None  # "and after the bottom-right corner": then go there
        if not targets:
            return False
        if not (c.actions - {"replace"}) and not c.steps and position is None and re.search(
                r"\b(?:is|are|belongs?|should be|must be|needs to be|has to be)\b(?: \w+){0,4}? (?:at|on|over|in)\b",
                c.text):  # "9 is the one that belongs at the center": a step said, not one of this plan
            raise UnresolvedError(f"which step should be at the {targets[0].ip}? say its number "
                                  f"(the plan has steps 1..{s.n})")
        if c.has("start") and not c.steps and position is None and re.search(
                r"\b(?:start|starts|starting|begin|begins|beginning) (?:from|at|with|in|on|by)\b", c.text):
            first = 2 if s.has_approach else 1
            labels = [self._new_label(r.ip or "", first + k, c) for k, r in enumerate(targets)]
            if s.apply(ReplaceRange(node=s.node, start=first, end=s.n, labels=labels)):
                s.descriptions.append("the listed points replace the path after the approach")
                s.cursor = first + len(labels) - 1
            return True
        for r in c.ips:
            if r.role == "when" and r.ip:
                s.cursor = self._ip_step(r)
        if position is None and s.cursor is None and not c.has("insert") and targets[0].ip in s.labels_ips():
            hits = s.ip_steps(targets[0].ip or "")
            later = [h for h in hits if h in s.after_approach()] or hits
            s.cursor = later[0] - 1  # "touch the top-left corner": the person names a step of the plan
        pos = s.position(position) if position else None
        if pos is None and position is not None and position.kind in ("after_ip", "before_ip"):
            raise UnresolvedError(f"the plan does not visit the {position.ip}")
        if pos is None and c.steps and re.search(ADD_VERB, c.text):
            pos = s.steps(c.steps)[0]
        # a point the plan does not visit, said with neither a verb of adding nor a place in the plan
        # ("pour over the centre", "pause over the middle before it tips"): added at the end, asked
        # (a contact point joins the wiping path, whose order the task does not depend on)
        guessed = pos is None and position is None and s.cursor is None and not c.has("insert") and \
            not re.search(ADD_VERB, c.text) and not _MORE_STEPS.search(c.text) and \
            targets[0].ip not in s.labels_ips() and not _ENDS_THERE.match(c.text)
        self._insert_ips(c, targets, pos)
        if guessed and s.cursor is not None and s.labels[s.cursor - 1].vertical != "touching":
            s.unplaced.append(targets[0].ip or "")
        return True

    def _insert_ips(self, c: Clause, targets: list[IPRef], pos: int | None) -> None:
        s = self.s
        explicit = pos is not None
        batch: list[str] = []
        at = pos if pos is not None else (s.cursor + 1 if s.cursor is not None else s.n + 1)

        def flush() -> None:
            nonlocal batch
            if batch:
                durations = [c.duration_s] * len(batch) if c.duration_s else None
                start = at - len(batch)
                if s.apply(Insert(node=s.node, position=start, labels=batch, durations_s=durations)):
                    s.cursor = start + len(batch) - 1
                batch = []

        for r in targets:
            nxt = at if not batch else None
            if not explicit and nxt is not None and s.cursor is not None and nxt <= s.n and \
                    s.labels[nxt - 1].ip == r.ip:
                s.cursor = nxt  # the person narrates the plan: this is the next step already
                comps = self._components(c, s.labels[nxt - 1])
                if comps and any(getattr(s.labels[nxt - 1], k) != v for k, v in comps.items()):
                    s.apply(SetLabel(node=s.node, steps=[nxt], **comps))  # type: ignore[arg-type]
                else:
                    s.descriptions.append(f"step {nxt} already goes to the {r.ip}")
                at = nxt + 1
                continue
            batch.append(self._new_label(r.ip or "", at, c, offset=len(batch)))
            at += 1
        flush()
        self.pending_angle = None

    def _new_label(self, ip: str, at: int, c: Clause, offset: int = 0, contact: bool = False) -> str:
        s = self.s
        prev = s.labels[at - 2 - offset] if at - 1 - offset >= 1 and at - 2 - offset < s.n else None
        if c.vertical is not None:
            vertical = c.vertical
        elif self.contact or contact or (prev is not None and prev.vertical == "touching"):
            vertical = "touching"
        else:
            vertical = prev.vertical if prev is not None else "above"
        angle = c.angle or self.pending_angle
        axis = (angle.axis if angle and angle.axis else None) or c.axis or \
            (prev.axis if prev else s.catalog.get(s.traj.object).label_axis)
        value = 0
        if angle is not None:
            value = angle.value_deg + (prev.angle_deg if angle.relative and prev else 0)
        return SemanticLabel(ip, vertical, axis, int(wrap_deg(value))).to_text()

    def _global_label(self, c: Clause) -> bool:
        s = self.s
        if c.steps or c.targets:
            return False
        if c.vertical == "above" or c.avoid_contact:
            fix = [i for i, l in enumerate(s.labels, start=1) if l.vertical != "above"]
            if not fix:
                s.descriptions.append("every step is already above")
                return True
            return s.apply(SetLabel(node=s.node, steps=fix, vertical="above"))
        if c.angle is not None:
            if c.always or c.angle.none:
                return True  # applied to every step by the modifiers
            if self._pouring_tilt(c.angle):
                return True
            self.pending_angle = c.angle
            s.descriptions.append(f"rotation {c.angle.value_deg}° kept for the next new step")
            return True
        return False

    def _pouring_tilt(self, angle: Angle) -> bool:
        """"Tilt the jug only to 60 degrees" in a pouring plan: the deepest tilt becomes that angle
        and no tilt goes beyond it (the sign follows the plan's pouring direction)."""
        s = self.s
        if angle.relative or (angle.axis not in (None, "tilting")) or not pouring.is_pouring(s.labels):
            return False
        tilts = [(i, lab) for i, lab in enumerate(s.labels, start=1) if lab.axis == "tilting" and lab.angle_deg]
        if not tilts:
            return False
        sign = -1 if any(lab.angle_deg < 0 for _, lab in tilts) else 1
        target = sign * abs(angle.value_deg)
        deepest = max(abs(lab.angle_deg) for _, lab in tilts)
        steps = [i for i, lab in tilts if abs(lab.angle_deg) > abs(target)]
        if not steps:
            steps = [i for i, lab in tilts if abs(lab.angle_deg) == deepest]
        return s.apply(SetLabel(node=s.node, steps=steps, axis="tilting", angle_deg=target))


__all__ = ["ADD_VERB", "CAN_DO", "FAMILY", "SUGGESTIONS", "ExplicitEdits"]

CAN_DO = ("add, remove, move, swap or repeat steps", "change a step's point, height (above, touching) or "
          "rotation", "go slower or faster", "make the arm stiffer or softer")
SUGGESTIONS = ("make every step slower", "delete the last step", "repeat the last step")
"""Requests offered when a request on a plain path is too vague to apply."""
FAMILY = TaskFamily("path", CAN_DO, SUGGESTIONS, lambda labels, lex: True)
"""Any trajectory: generic path editing (the last family, it always applies)."""
