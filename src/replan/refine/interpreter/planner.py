"""From the slots of a clause to edit operations: task knowledge first (pouring amount, tilting
back, contact and coverage), then explicit edits (``explicit.py``), then modifiers (stiffness,
durations). Each handler returns True when it understood its part."""

from __future__ import annotations

import dataclasses
import re
from dataclasses import replace

from pydantic import ValidationError

from replan.bt import STIFFNESS_LEVELS, SemanticLabel
from replan.numbers import ANGLE_LIMIT_DEG

from ..edits import (
    Delete,
    EditOp,
    Insert,
    RepeatRange,
    SetDuration,
    SetLabel,
    SetStiffness,
)
from . import cleaning, pouring, readings, references, repetition, words
from .explicit import ADD_VERB, ExplicitEdits
from .grammar import Clause, Position, StepRef
from .lexicon import RegionMention
from .state import PlanState, UnresolvedError

_DISCOURSE = frozenset(
    """
    a an the and or so that this it it's that's is are was were be will would should can could i we you me my
    our your please thanks thank ok okay yes no well now hello hi hey sorry think order sequence finished done
    fine good great perfect first of all wrong correct again then also too just like want to robot path plan
    have has do does did in on at for with as there here which what right
""".split())  # noqa: SIM905 (a word list reads best as text)
_NEGATED = r"\b(?:not|never|no|without|nor)\b(?: \w+){0,2}\s*$"
"""A negation in scope of what follows it (at most two words between: "do not ever tilt back")."""
_PRONOUN = r"\b(?:it|that 1|this 1|the same (?:step|1|pose|point)|this step|that step|there)\b"


_TOO = re.compile(r"\b(?:also|too|as well|in addition|additionally|besides)\b")
"""'wipe the top edge too': one more place beside what the plan does (the other steps keep their height)."""

_RETURN = re.compile(r"\b(?:(?:go|goes|going|come|comes|coming|head|heads|get|gets|move|moves|travel|travels|"
                     r"swing|swings) back|return|returns|returning)\b")
"""Verbs of going back ("return to the left rim slower"): with the place the plan returns to, its way back."""

class ClausePlanner(ExplicitEdits):
    """Turns clauses into edits on a :class:`PlanState`."""

    def __init__(self, state: PlanState) -> None:
        super().__init__(state)
        self.explicit_stiffness = False
        self._start = 0
        self._timing_used = False
        self.coverage: list[tuple[cleaning.Region, Position | None]] = []
        self.amount_done = False
        self.amounts_read: set[str] = set()
        """The clauses (their text) whose poured amount was read: their negations, contrasts and
        complaints were read with it (the coverage check's operators)."""
        """An earlier clause of the request already changed the poured amount."""

    # ------------------------------------------------------------------ entry

    def clause(self, c: Clause) -> Clause:
        """Apply the edits of one clause; returns the clause as read (``readings.adjust``), for its
        coverage."""
        s = self.s
        before = (len(s.edits), len(s.descriptions), len(s.not_understood), len(self.coverage))
        self._start = len(s.edits)
        self._timing_used = False
        s.follow(c.text)
        try:
            c = readings.adjust(c, s)
            c = self._pronoun_step(c)
            self._main(c)
            self._modifiers(c)
        except UnresolvedError as exc:
            s.not_understood.append(f"'{c.text}': {exc}")
        except ValidationError as exc:  # "rotate step 2 to 999 deg": a value the edit schema refuses
            s.not_understood.append(f"'{c.text}': {_out_of_range(exc)}")
        after = (len(s.edits), len(s.descriptions), len(s.not_understood), len(self.coverage))
        if after == before and not self._idle(c):
            s.not_understood.append(f"'{c.text}'")
        return c

    def finish(self, touching_before: int) -> None:
        s = self.s
        for region, position in self.coverage:
            self._cover(region, position)
        if self.pending_angle is not None:
            s.not_understood.append(
                f"a rotation to {self.pending_angle.value_deg}° without a step to apply it to "
                "(say e.g. 'rotate step 3 to 0 degrees')")
        touching = sum(l.vertical == "touching" for l in s.labels)
        if touching > touching_before:
            self.contact = True
        if touching and self.contact and not self.explicit_stiffness and s.traj.stiffness != "low":
            s.apply(SetStiffness(node=s.node, stiffness="low"))
            s.descriptions[-1] += " (contact task: compliant arm)"

    def _idle(self, c: Clause) -> bool:
        """A clause with no instruction in it ("that should be the order")."""
        if c.ips or c.regions or c.steps or c.position or c.vertical or c.angle or c.stiffness or \
                c.stiffness_delta or c.duration_s or c.scale or c.total_s or c.whole or c.delta_s:
            return False
        said = set(re.findall(r"[a-z']+", c.text))
        return said <= _DISCOURSE

    # ------------------------------------------------------------------ main action

    def _main(self, c: Clause) -> None:
        s = self.s
        for r in c.ips:
            if r.ip is None and r.role != "relation":
                choices = f": could be {' or '.join(r.candidates)}" if r.candidates else ""
                s.not_understood.append(f"'{r.text}' names no single interaction point of the "
                                        f"{s.traj.reference}{choices}")
        labels = s.labels
        if pouring.is_pouring(labels) and (c.has("pour") or not (c.targets or c.steps)):
            req = pouring.read_amount(c.text, s.traj.object)
            if req is not None:
                self.amounts_read.add(c.text)
            if req is not None and req.limit and self.amount_done:
                s.descriptions.append(f"'{c.text}': kept as a bound on the amount (the twin checks overflow)")
                return
            if req is not None and req.mode == "tilt" and not s.checked and re.search(
                    r"\bso(?: that)? (?:more|much|a lot|enough|it|the \w+)\b|\bto (?:get|pour) more\b", c.text):
                raise UnresolvedError(  # the means said ("tilt further") and the goal ("so more comes out")
                    "tilting further is said as the way to pour more, but a deeper tilt pours faster and can "
                    "overflow the glass; say 'tilt step 3 further' for the tilt or 'pour more water' for the amount")
            if req is not None:
                self.amount_done = True
                self._timing_used = req.mode == "time" or c.duration_s is not None or c.delta_s is not None
                if s.keep_angles and req.mode in ("angle", "tilt"):
                    req = dataclasses.replace(req, mode="time")
                if (c.duration_s or c.delta_s) and req.mode == "time":
                    req = dataclasses.replace(req, hold_s=c.duration_s or c.delta_s)
                jug, glass = s.catalog.get(s.traj.object), s.catalog.get(s.traj.reference)
                ops, why = pouring.plan_amount(req, labels, s.node, jug, glass, s.tree)
                if ops and s.apply(*ops):
                    s.descriptions.append(why)
                elif not ops:
                    s.not_understood.append(f"'{c.text}': {why}")
                if c.avoid_contact or c.vertical:
                    self._global_label(c)
                return
        if c.has("tilt_back") and not c.targets and not c.steps and pouring.is_pouring(labels):
            self._back_to_start(c)
            return
        back = references.return_step(labels) if c.has("tilt_back") and len(c.targets) == 1 and not c.steps \
            and c.position is None and pouring.is_pouring(labels) else None
        again = references.return_step(labels) if (c.has("tilt_back") or _RETURN.search(c.text)) \
            and len(c.targets) == 1 and not c.steps and c.position is None else None
        if again is not None and c.targets[0].ip == labels[again - 1].ip and (c.scale or c.duration_s) \
                and c.angle is None and c.vertical is None and not re.search(ADD_VERB, c.text):
            self._timing_used = True  # "go back to the left rim more slowly": the way back the plan has
            s.apply(SetDuration(node=s.node, steps=[again], duration_s=c.duration_s, scale=c.scale)
                    if not (c.scale and c.duration_s) else SetDuration(node=s.node, steps=[again], scale=c.scale))
            s.cursor = again
            return
        if (c.has("tilt_back") or _RETURN.search(c.text)) and len(c.targets) == 1 and c.targets[0].ip \
                and not c.steps and c.position is None and (c.scale or c.duration_s) and c.angle is None \
                and not re.search(ADD_VERB, c.text) and c.targets[0].ip in s.labels_ips() \
                and (again is None or labels[again - 1].ip != c.targets[0].ip):
            raise UnresolvedError(f"the plan does not end by going back to the {c.targets[0].ip}: add a return "
                                  f"there at the end, or change the timing of the steps at the {c.targets[0].ip} "
                                  "(say which step)")
        if back is not None and c.targets[0].ip and c.targets[0].ip != labels[back - 1].ip:
            s.apply(SetLabel(node=s.node, steps=[back], ip=c.targets[0].ip))  # "bring it back over the center":
            s.cursor = back  # the return goes there (no second return)
            s.descriptions.append(f"the way back (step {back}) ends over the {c.targets[0].ip}")
            return
        if c.position is not None and c.position.kind == "at" and not re.search(ADD_VERB, c.text):
            c = replace(c, steps=(*c.steps, StepRef("index", c.position.step)), position=None)  # "at step 2"
        if c.same_as is not None and c.steps:
            self._copy_component(c)
            return
        if repetition.repeats_the_task(c) and not c.steps and not c.targets:
            self._repeat(c, [])  # "repeat the whole wiping twice": the task's steps, not a contact edit
            return
        wipes = all(s.labels[i - 1].vertical == "touching" for i in s.after_approach()) if s.n else False
        if repetition.counted_task(c) and not (wipes and c.extra_times):  # "wipe the tray 3 times": the wiping
            # (contact where said), 3 runs; "scrub that 2 more times" on a plan that wipes: its wiping, below
            self._task_contact(replace(c, times=None, extra_times=None))
            self._repeat(c, [])
            return
        if self._task_contact(c):
            return
        if self._structural(c):
            return
        if self._relabel(c):
            return
        if self._insert(c):
            return
        self._global_label(c)

    def _pronoun_step(self, c: Clause) -> Clause:
        """'... and rotate it to 0 degrees', 'tilt step 3 further and make it quicker': a pronoun in a
        clause with a modifier and no step of its own is the step the request is at (the cursor),
        for the clause's main edit and its modifiers alike."""
        s = self.s
        if not c.steps and not c.targets and s.cursor and re.search(_PRONOUN, c.text) and (
                c.angle or c.vertical or c.scale or c.duration_s):
            return replace(c, steps=(StepRef("current", s.cursor),))
        return c

    def _copy_component(self, c: Clause) -> None:
        """'step 5 should have the same angle as step 4': that component, copied."""
        s = self.s
        assert c.same_as is not None
        what, said = c.same_as
        src = s.step(said)
        steps = [i for i in s.steps(c.steps) if i != src]
        label = s.labels[src - 1]
        if what == "duration":
            s.apply(SetDuration(node=s.node, steps=steps, duration_s=s.traj.waypoints[src - 1].duration_s))
        elif what == "rotation":
            s.apply(SetLabel(node=s.node, steps=steps, axis=label.axis, angle_deg=label.angle_deg))
        elif what == "vertical":
            s.apply(SetLabel(node=s.node, steps=steps, vertical=label.vertical))
        else:
            s.apply(SetLabel(node=s.node, steps=steps, ip=label.ip))
        s.cursor = max(steps) if steps else s.cursor

    def _back_to_start(self, c: Clause) -> None:
        s = self.s
        first = s.labels[0]
        m = re.search(words.ACTIONS["tilt_back"], c.text)
        said_before = c.text[:m.start()] if m else c.text
        if c.has("delete") or re.search(_NEGATED, said_before):  # "do not tilt back": the return is not wanted
            back = references.return_step(s.labels)
            if back is None:
                s.descriptions.append("the plan does not tilt back to the start at the end; nothing removed")
            else:
                s.apply(Delete(node=s.node, steps=[back]))
            return
        where = c.position if c.position and c.position.kind != "begin" else None  # "back to the start"
        pos = s.position(where) if where else s.n + 1
        pos = s.n + 1 if pos is None else pos
        if pos == s.n + 1 and s.labels[-1] == first:
            s.descriptions.append(f"the plan already ends at the start pose ({first}); nothing added")
            if c.scale or c.duration_s:  # "tilt back slower": the last move
                self._timing_used = True
                s.apply(SetDuration(node=s.node, steps=[s.n], duration_s=c.duration_s, scale=c.scale)
                        if not (c.scale and c.duration_s) else SetDuration(node=s.node, steps=[s.n], scale=c.scale))
            return
        s.apply(Insert(node=s.node, position=pos, labels=[first.to_text()],
                       durations_s=[c.duration_s or s.traj.waypoints[0].duration_s]))
        s.cursor = pos

    # ------------------------------------------------------------------ task knowledge: contact

    def _task_contact(self, c: Clause) -> bool:
        s = self.s
        lex = s.lex
        if c.has("clean"):  # "the bottom edge has not been cleaned": an edge to wipe, not its mid point
            edges = [r for r in c.targets if not r.exact and re.search(r"\b(?:edge|edges|side)\b", r.text)]
            if edges:
                regions = tuple(RegionMention(0, 0, r.text, frozenset(r.text.split())) for r in edges)
                c = replace(c, ips=tuple(r for r in c.ips if r not in edges), regions=c.regions + regions)
        region = None
        named = [r for r in c.regions if r.candidates is None or c.has("clean")]
        # "the whole tray", "clean everything": the surface; "make everything faster": not a region
        whole = c.whole and (c.has("clean") or re.search(rf"\b(?:{re.escape(s.traj.reference)}|surface|area)\b",
                                                         c.text) is not None)
        if whole or named:
            region_words = set().union(*(r.words for r in named)) if named else set()
            region = cleaning.region_of(region_words, lex, whole=whole and not named,
                                        name=" and ".join(f"the {r.text}" for r in named))
        wants_contact = c.has("clean") or (
            c.vertical == "touching" and not c.steps and not c.targets and not c.old_vertical
            and c.position is None and c.has("touch_task")
            and not (c.stiffness_delta or c.stiffness))  # "pressing too hard": the force, not contact
        if region is not None and lex.is_surface and not c.targets:
            wants_contact = True
        if not wants_contact:
            return False
        self.contact = True
        steps = s.steps(c.steps) if c.steps else s.after_approach()
        if region is not None and not c.steps and re.search(rf"\b(?:only|just|nothing but)\b(?: \w+){{0,2}} "
                                                            rf"{re.escape(named[0].text if named else '')}", c.text):
            inside = [i for i in steps if self._in_region(s.labels[i - 1].ip, region)]
            lift = [i for i in steps if i not in inside and s.labels[i - 1].vertical == "touching"]
            if lift:  # "only the top third needs wiping": no contact outside it
                s.apply(SetLabel(node=s.node, steps=lift, vertical="above"))
            steps = inside
        moved = [r.ip for r in c.targets if r.ip]
        visited = [i for i in range(1, s.n + 1) if s.labels[i - 1].ip in moved]  # a region is covered (zig-zag)
        if not c.steps and visited and len(moved) == len(c.targets) and c.position is None and lex.is_surface \
                and not c.whole and not (moved and c.regions) and not re.search(ADD_VERB, c.text):
            # "wipe the bottom left corner (as well)" on a plan that goes there: those steps touch, the others stay
            fix = [i for i in visited if s.labels[i - 1].vertical == "above"]  # one below presses already
            if fix:
                s.apply(SetLabel(node=s.node, steps=fix, vertical="touching"))
            else:
                s.descriptions.append("the steps there already press on the surface")
            s.cursor = max(visited)
            return True
        if not c.steps and moved and not visited and len(moved) == len(c.targets) and c.position is None \
                and lex.is_surface and not c.whole and not c.regions and not re.search(ADD_VERB, c.text):
            return self._insert(c)  # "also clean the bottom right corner": a new step there, the others as they are
        if not c.steps and moved and len(moved) == len(c.targets) and c.position is not None and lex.is_surface \
                and not c.whole and not c.regions:
            return self._insert(c)  # "after step 2, wipe the centre": a new step there that touches, the others stay
        if c.steps and len(steps) == 1 and len(moved) == 1 and len(c.targets) == 1 and c.position is None \
                and cleaning.STEP_AT_PLACE.search(c.text) and not re.search(ADD_VERB, c.text):
            s.apply(SetLabel(node=s.node, steps=steps, ip=moved[0], vertical="touching"))  # "step 4 should wipe X"
            s.cursor = steps[0]
            return True
        if region is not None and not c.steps and _TOO.search(c.text) and named and all(
                re.fullmatch(r"(?:the )?(?:\w+ )?(?:edge|side)", r.text) for r in named):
            steps = [i for i in steps if self._in_region(s.labels[i - 1].ip, region)]  # "wipe the top edge too":
        fix = [i for i in steps if s.labels[i - 1].vertical != "touching"]  # the steps there, then its cover
        if fix:
            s.apply(SetLabel(node=s.node, steps=fix, vertical="touching"))
        if c.steps:
            s.cursor = max(steps)
        if c.targets or (c.position and not region):
            return self._insert(c) or bool(fix)
        if region is not None:
            self.coverage.append((region, c.position))
        elif not fix and steps and not c.steps and (re.search(
                r"\b(?:again|a (?:second|2nd) time|once more|1 more time|another time)\b", c.text) or c.extra_times):
            # "wipe it all again a second time" on a plan that already wipes: the wiping once more
            # ("wipe that 2 more times": as many more times as said)
            more = c.extra_times or 1
            s.apply(RepeatRange(node=s.node, start=min(steps), end=max(steps), times=more))
            s.descriptions.append(f"the wiping (steps {min(steps)}-{max(steps)}) runs once more" if more == 1 else
                                  f"the wiping (steps {min(steps)}-{max(steps)}) runs {more} more times")
        elif not fix:
            s.descriptions.append("the plan already keeps contact after the approach")
        return True

    def _in_region(self, ip: str, region: cleaning.Region) -> bool:
        pos = self.s.lex.positions.get(ip)
        return pos is not None and bool(self.s.lex.grid.cells_of(pos[None, :2]) & region.cells)

    def _cover(self, region: cleaning.Region, position: Position | None) -> None:
        """Add a zig-zag over the cells of ``region`` the contact path does not cross yet (run after
        every explicit edit of the request, so named points count first)."""
        s = self.s
        labels = s.labels
        covered = cleaning.covered_cells(labels, s.lex)
        touching = [i for i, l in enumerate(labels, start=1) if l.vertical == "touching"]
        pos = s.position(position) if position else None
        if pos is None:
            pos = (touching[-1] + 1) if touching else s.n + 1
        start_ip = labels[pos - 2].ip if pos >= 2 else None
        path = cleaning.zigzag(region, covered, s.lex, start_ip)
        if not path:
            s.descriptions.append(f"the contact path already covers {region.name}")
            return
        prev = labels[pos - 2] if pos >= 2 else None
        axis = prev.axis if prev else s.catalog.get(s.traj.object).label_axis
        new = [SemanticLabel(ip, "touching", axis, 0).to_text() for ip in path]
        if s.apply(Insert(node=s.node, position=pos, labels=new)):
            s.descriptions.append(f"zig-zag over {region.name}: {len(path)} target poses added")
            s.cursor = pos + len(path) - 1

    # ------------------------------------------------------------------ modifiers

    def _modifiers(self, c: Clause) -> None:
        s = self.s
        level = s.traj.stiffness
        if c.stiffness is not None:
            self.explicit_stiffness = True
            if c.stiffness != level:
                s.apply(SetStiffness(node=s.node, stiffness=c.stiffness))  # type: ignore[arg-type]
            else:
                s.descriptions.append(f"stiffness is already {level}")
        elif c.stiffness_delta:
            self.explicit_stiffness = True
            k = STIFFNESS_LEVELS.index(level) + c.stiffness_delta
            if 0 <= k < len(STIFFNESS_LEVELS):
                s.apply(SetStiffness(node=s.node, stiffness=STIFFNESS_LEVELS[k]))
            else:
                s.descriptions.append(f"stiffness is already {level}, the {'lowest' if k < 0 else 'highest'}")
        angled = any(isinstance(e, SetLabel) and e.angle_deg is not None for e in s.edits[self._start:])
        rule = c.angle is not None and (c.always or (c.angle.none and not (c.steps or c.targets)))
        if c.angle is not None and rule and (c.always or not angled):
            differ = [i for i, l in enumerate(s.labels, start=1) if l.angle_deg != c.angle.value_deg]
            if differ:  # "always with 0°", "keep it straight": a rule for every step
                s.apply(SetLabel(node=s.node, steps=differ, angle_deg=c.angle.value_deg))
        new_inserts = [e for e in s.edits[self._start:] if isinstance(e, Insert)]
        inserted = bool(new_inserts)
        if self._timing_used:
            return
        if c.delta_s is not None and c.total_change:  # "cut the total time by 2 s": each step in proportion
            total = sum(w.duration_s for w in s.traj.waypoints)
            if total + c.delta_s <= 0.1 * s.n:
                s.descriptions.append(f"the whole motion takes {total:g} s: it can not be {-c.delta_s:g} s shorter")
                return
            s.apply(SetDuration(node=s.node, steps=[], scale=(total + c.delta_s) / total))
            return
        if c.delta_s is not None:
            scope_steps = s.steps(c.steps) if c.steps else list(range(1, s.n + 1))
            for i in scope_steps:
                old = s.traj.waypoints[i - 1].duration_s
                ops_delta = SetDuration(node=s.node, steps=[i], duration_s=round(max(0.1, old + c.delta_s), 3))
                s.apply(ops_delta)
            return
        wants = c.total_s is not None or c.scale is not None or (c.duration_s is not None and not inserted)
        steps = s.steps(c.steps) if c.steps and wants else []
        ops: list[EditOp] = []
        if c.total_s is not None:
            total = sum(w.duration_s for w in s.traj.waypoints)
            ops.append(SetDuration(node=s.node, steps=[], scale=c.total_s / total))
        elif c.duration_s is not None and not inserted and not c.has("tilt_back"):
            ops.append(SetDuration(node=s.node, steps=steps, duration_s=c.duration_s))
        if c.scale is not None:
            scope = steps
            if inserted and not steps and not c.speed_complaint:
                scope = [new_inserts[-1].position + k for k in range(len(new_inserts[-1].labels))]
            ops.append(SetDuration(node=s.node, steps=scope, scale=c.scale))
        s.apply(*ops)



def _out_of_range(exc: ValidationError) -> str:
    """One line for a value of a clause that the edit schema refuses (an angle beyond its limit)."""
    err = exc.errors()[0]
    field = str(err["loc"][-1]) if err["loc"] else "value"
    if field == "angle_deg":
        return (f"an angle of {err['input']} degrees is beyond the limit: say an angle from "
                f"-{ANGLE_LIMIT_DEG:g} to {ANGLE_LIMIT_DEG:g} degrees")
    return f"{field.replace('_', ' ')} {err['input']} is not possible: {err['msg'].lower()}"

__all__ = ["ClausePlanner"]
