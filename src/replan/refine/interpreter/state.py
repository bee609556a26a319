"""The plan being edited while a request is read: the tree, where each step came from, a cursor.

Step numbers in a request mean the plan as the person saw it, before this request. Every edit
is applied at once (so later clauses see its effect) and ``origin`` remembers, for each current
target pose, its index in the plan before the request (None for new ones), so "step 5" still
finds the step the person meant after something was inserted before it. The cursor is the step
the request is "at" ("after step 5, go to A, then B": B goes right after A).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from replan.bt import BehaviorTree, ExecTrajectory, SemanticLabel
from replan.catalog import Catalog
from replan.errors import ReplanError

from ..edits import (
    Delete,
    EditError,
    EditOp,
    Insert,
    Move,
    RepeatRange,
    ReplaceRange,
    Swap,
    apply_edits,
)
from .families import Route, route
from .grammar import Position, StepRef
from .lexicon import Lexicon


class UnresolvedError(ReplanError):
    """A reference that names nothing in the plan; the message says what and why."""


@dataclass
class PlanState:
    tree: BehaviorTree
    catalog: Catalog
    node: int = 1
    origin: dict[int, list[int | None]] = field(default_factory=dict)
    cursor: int | None = None
    edits: list[EditOp] = field(default_factory=list)
    descriptions: list[str] = field(default_factory=list)
    not_understood: list[str] = field(default_factory=list)
    routes: tuple[Route, ...] = ()
    """The trajectories as the router sees them (set by the backend on a plan with several)."""
    keep_angles: bool = False
    """The request keeps the angles as they are ("leave the angles alone"): an amount is changed
    by time only."""
    stated_angles: bool = False
    """The request states its tilts in degrees, said without the unit ("make step 3 minus 120")."""
    checked: bool = False
    """A plan check (the twin) will see the result: a magnitude the reader chooses is then kept
    within the glass (``amounts.fit``), so a deeper tilt asked as the way to pour more is safe."""
    unplaced: list[str] = field(default_factory=list)
    """Points added at the end because the request said neither where nor that it adds one
    ("pour over the centre"): the backend asks before applying (``interpreter.unplaced_end``)."""
    _lexicons: dict[int, Lexicon] = field(default_factory=dict)
    _labels: list[SemanticLabel] = field(default_factory=list)
    _labels_of: BehaviorTree | None = None
    _labels_node: int = 0

    def __post_init__(self) -> None:
        for k, (_, traj) in enumerate(self.tree.trajectories(), start=1):
            self.origin[k] = list(range(1, len(traj.waypoints) + 1))

    # ------------------------------------------------------------------ views

    @property
    def traj(self) -> ExecTrajectory:
        return self.tree.trajectories()[self.node - 1][1]

    @property
    def labels(self) -> list[SemanticLabel]:
        """The labels of the current trajectory (cached per tree: trees are immutable)."""
        if self._labels_of is not self.tree or self._labels_node != self.node:
            self._labels = [w.target for w in self.traj.waypoints if isinstance(w.target, SemanticLabel)]
            self._labels_of, self._labels_node = self.tree, self.node
        return list(self._labels)

    @property
    def n(self) -> int:
        return len(self.traj.waypoints)

    @property
    def lex(self) -> Lexicon:
        if self.node not in self._lexicons:
            t = self.traj
            self._lexicons[self.node] = Lexicon(self.catalog, t.reference, t.object)
        return self._lexicons[self.node]

    @property
    def has_approach(self) -> bool:
        """TP1 is an approach pose: above, followed by other poses."""
        labels = self.labels
        return len(labels) >= 2 and labels[0].vertical == "above"

    def after_approach(self) -> list[int]:
        return list(range(2 if self.has_approach else 1, self.n + 1))

    def follow(self, text: str) -> None:
        """Move to the trajectory that the words of ``text`` (one clause) point to, when they
        point to exactly one (``families.route``); otherwise stay where the request is."""
        hits = route(text, self.routes) if len(self.routes) > 1 else ()
        if len(hits) == 1 and hits[0] != self.node:
            self.node, self.cursor = hits[0], None

    # ------------------------------------------------------------------ references

    def step(self, said: int) -> int:
        """The current index of step ``said`` of the plan before the request."""
        origin = self.origin[self.node]
        n0 = max((o for o in origin if o is not None), default=0)
        if said in origin:
            return origin.index(said) + 1
        if 1 <= said <= n0:
            raise UnresolvedError(f"step {said} was removed earlier in this request")
        if 1 <= said <= self.n:
            return said
        raise UnresolvedError(f"there is no step {said}; the plan has steps 1..{self.n}")

    def steps(self, refs: tuple[StepRef, ...]) -> list[int]:
        out: list[int] = []
        for r in refs:
            if r.kind == "all":
                out.extend(range(1, self.n + 1))
            elif r.kind == "where":
                hits = [i for i, l in enumerate(self.labels, start=1) if l.vertical == r.vertical]
                if not hits:
                    raise UnresolvedError(f"no step is {r.vertical}")
                out.extend(hits)
            elif r.kind == "current":
                out.append(r.start)
            elif r.kind == "except":
                kept = {self.step(k) for k in (r.start, *r.excluded)}
                out.extend(i for i in range(1, self.n + 1) if i not in kept)
            elif r.kind == "last":
                if r.start > self.n:
                    raise UnresolvedError(f"the plan has only {self.n} steps")
                out.append(self.n - r.start + 1)
            elif r.kind == "tail":
                out.extend(range(max(1, self.n - r.start + 1), self.n + 1))
            elif r.kind == "middle":  # "the middle 2 steps" of 4: steps 2-3; of 5 there are no middle 2
                if r.start >= self.n or (self.n - r.start) % 2:
                    raise UnresolvedError(f"the plan has {self.n} steps: which are the middle {r.start}?")
                first = (self.n - r.start) // 2 + 1
                out.extend(range(first, first + r.start))
            elif r.kind == "range":
                a = self.step(r.start)
                b = self.n if r.end is None else self.step(r.end)
                out.extend(range(min(a, b), max(a, b) + 1))
            else:
                out.append(self.step(r.start))
        return list(dict.fromkeys(out))

    def labels_ips(self) -> set[str]:
        return {l.ip for l in self.labels}

    def ip_steps(self, ip: str) -> list[int]:
        return [i for i, l in enumerate(self.labels, start=1) if l.ip == ip]

    def position(self, pos: Position, moving: int | None = None) -> int | None:
        """The insertion index (1..n+1) of a position; None for an IP the plan does not visit."""
        if pos.kind == "end":
            return self.n + 1
        if pos.kind == "begin":
            return 1
        if pos.kind == "at":
            if not 1 <= pos.step <= self.n + 1:
                raise UnresolvedError(f"position {pos.step} is outside 1..{self.n + 1}")
            return pos.step
        if pos.kind in ("after", "before"):
            k = self.step(pos.step)
            return k + 1 if pos.kind == "after" else k
        hits = self.ip_steps(pos.ip or "")
        if not hits:
            return None
        return hits[-1] + 1 if pos.kind == "after_ip" else hits[0]

    # ------------------------------------------------------------------ edits

    def apply(self, *ops: EditOp) -> bool:
        """Apply edits in order; an invalid one is reported and stops the rest."""
        for op in ops:
            try:
                result = apply_edits(self.tree, [op], self.catalog)
            except EditError as exc:
                self.not_understood.append(f"could not apply {op.op}: {exc.reason}")
                return False
            self._track(op)
            self.tree = result.tree
            self.edits.append(op)
            self.descriptions.extend(result.descriptions)
        return True

    def _track(self, op: EditOp) -> None:
        node = getattr(op, "node", None)
        if node is None:  # add_node / remove_node: renumber trajectories
            self.origin = {k: self.origin.get(k, []) for k in self.origin}
            return
        o = self.origin[node]
        c = self.cursor if node == self.node else None
        if isinstance(op, Insert):
            o[op.position - 1:op.position - 1] = [None] * len(op.labels)
            if c is not None and op.position <= c:
                c += len(op.labels)
        elif isinstance(op, Delete):
            gone = set(op.steps)
            if c is not None:
                c -= sum(1 for s in gone if s <= c)
            o[:] = [x for i, x in enumerate(o, start=1) if i not in gone]
        elif isinstance(op, Move):
            o.insert(op.to - 1, o.pop(op.step - 1))
        elif isinstance(op, Swap):
            o[op.a - 1], o[op.b - 1] = o[op.b - 1], o[op.a - 1]
        elif isinstance(op, ReplaceRange):
            kept = o[op.start - 1:op.end]
            o[op.start - 1:op.end] = [kept[k] if k < len(kept) else None for k in range(len(op.labels))]
            if c is not None and c >= op.end:
                c += len(op.labels) - (op.end - op.start + 1)
        elif isinstance(op, RepeatRange):
            pos = op.end + 1 if op.position is None else op.position
            count = (op.end - op.start + 1) * op.times
            o[pos - 1:pos - 1] = [None] * count
            if c is not None and pos <= c:
                c += count
        if node == self.node:
            self.cursor = None if c is None else max(0, min(c, len(o)))


__all__ = ["PlanState", "UnresolvedError"]
