"""Differences between two plan versions, per node, per target pose and per attribute.

Nodes (the leaves: Grasp, ExecTrajectory, ...) are aligned in document order by their kind and
objects, target poses inside a trajectory by their interaction point (``difflib``, the decoder's
alignment), so an inserted pose shows as one addition, not as every later pose changed. Each
change is data (for the web UI and JSON) and text (for the terminal).
"""

from __future__ import annotations

import difflib
from dataclasses import asdict, dataclass
from typing import Any, Literal

from replan.bt import BehaviorTree, ExecTrajectory, Node, NumericPose, SemanticLabel, Waypoint

Kind = Literal["changed", "added", "removed"]


@dataclass(frozen=True)
class AttributeChange:
    attribute: str
    old: str | None
    new: str | None

    def text(self) -> str:
        return f"{self.attribute} {self.old} -> {self.new}"


@dataclass(frozen=True)
class PoseChange:
    """A target pose changed, added or removed; indices are 1-based (None where absent)."""

    kind: Kind
    old_index: int | None
    new_index: int | None
    old: str | None
    new: str | None
    changes: tuple[AttributeChange, ...] = ()

    def text(self) -> str:
        if self.kind == "added":
            return f"+ TP{self.new_index}: {self.new}"
        if self.kind == "removed":
            return f"- TP{self.old_index} (removed): {self.old}"
        moved = f" (was TP{self.old_index})" if self.old_index != self.new_index else ""
        return f"~ TP{self.new_index}{moved}: " + "; ".join(c.text() for c in self.changes)


@dataclass(frozen=True)
class NodeDiff:
    """One leaf node's differences; ``title`` names it ("ExecTrajectory sponge -> tray")."""

    kind: Kind
    title: str
    old_index: int | None
    new_index: int | None
    attributes: tuple[AttributeChange, ...] = ()
    poses: tuple[PoseChange, ...] = ()

    def text(self) -> str:
        if self.kind != "changed":
            where = self.new_index if self.kind == "added" else self.old_index
            head = f"{'+' if self.kind == 'added' else '-'} node {where}: {self.title}"
            return "\n".join([head, *(f"    {p.text()}" for p in self.poses)])
        lines = [f"node {self.new_index}: {self.title}"]
        lines += [f"    {a.text()}" for a in self.attributes]
        lines += [f"    {p.text()}" for p in self.poses]
        return "\n".join(lines)


@dataclass(frozen=True)
class PlanDiff:
    nodes: tuple[NodeDiff, ...]
    structure_changed: bool = False
    """The trees differ in their control structure only (e.g. a Sequence added around nodes)."""

    @property
    def empty(self) -> bool:
        return not self.nodes and not self.structure_changed

    def text(self) -> str:
        if self.empty:
            return "no changes"
        lines = [n.text() for n in self.nodes]
        if self.structure_changed:
            lines.append("the control structure changed (nodes regrouped)")
        return "\n".join(lines)

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


def _leaves(tree: BehaviorTree) -> list[Node]:
    return [n for _, n in tree.walk() if n.kind != "Control"]


def _signature(node: Node) -> tuple[str, ...]:
    ports = node.ports()
    return (node.tag, ports.get("object", ""), ports.get("reference", ports.get("action", "")))


def _title(node: Node) -> str:
    ports = node.ports()
    if isinstance(node, ExecTrajectory):
        return f"{node.tag} {node.object} -> {node.reference}"
    rest = " ".join(v for k, v in ports.items() if not k.startswith(("target", "duration")))
    return f"{node.tag} {rest}".strip()


def _pose_text(w: Waypoint) -> str:
    return f"{_target_text(w)} ({w.duration_s:g} s)"


def _target_text(w: Waypoint) -> str:
    t = w.target
    if isinstance(t, NumericPose):
        x, y, z = (t.values[3], t.values[7], t.values[11])
        return f"xyz=({x:.3f}, {y:.3f}, {z:.3f}) m"
    return t.to_text()


def _align_key(w: Waypoint) -> str:
    """Poses align by interaction point, as the decoder aligns them (DESIGN.md section 6)."""
    return w.target.ip if isinstance(w.target, SemanticLabel) else _target_text(w)


def _pose_changes(a: Waypoint, b: Waypoint) -> tuple[AttributeChange, ...]:
    out = []
    ta, tb = a.target, b.target
    if isinstance(ta, SemanticLabel) and isinstance(tb, SemanticLabel):
        if ta.ip != tb.ip:
            out.append(AttributeChange("ip", ta.ip, tb.ip))
        if ta.vertical != tb.vertical:
            out.append(AttributeChange("vertical", ta.vertical, tb.vertical))
        if (ta.axis, ta.angle_deg) != (tb.axis, tb.angle_deg):
            old_rot, new_rot = f"{ta.axis} {ta.angle_deg}°", f"{tb.axis} {tb.angle_deg}°"
            out.append(AttributeChange("rotation", old_rot, new_rot))
    elif ta != tb:
        out.append(AttributeChange("pose", _target_text(a), _target_text(b)))
    if a.duration_s != b.duration_s:
        out.append(AttributeChange("duration_s", f"{a.duration_s:g}", f"{b.duration_s:g}"))
    return tuple(out)


def diff_waypoints(old: tuple[Waypoint, ...], new: tuple[Waypoint, ...]) -> tuple[PoseChange, ...]:
    """Pose-by-pose differences of two trajectories."""
    sm = difflib.SequenceMatcher(None, [_align_key(w) for w in old], [_align_key(w) for w in new],
                                 autojunk=False)
    out: list[PoseChange] = []
    for tag, i1, i2, j1, j2 in sm.get_opcodes():
        pairs = min(i2 - i1, j2 - j1) if tag in ("equal", "replace") else 0
        for k in range(pairs):
            a, b = old[i1 + k], new[j1 + k]
            changes = _pose_changes(a, b)
            if changes or (i1 + k != j1 + k and tag == "replace"):
                out.append(PoseChange("changed", i1 + k + 1, j1 + k + 1, _pose_text(a), _pose_text(b),
                                      changes))
        out += [PoseChange("removed", i + 1, None, _pose_text(old[i]), None) for i in range(i1 + pairs, i2)]
        out += [PoseChange("added", None, j + 1, None, _pose_text(new[j])) for j in range(j1 + pairs, j2)]
    return tuple(out)


def _node_diff(a: Node, b: Node, i: int, j: int) -> NodeDiff | None:
    pa = {k: v for k, v in a.ports().items() if not k.startswith(("target", "duration"))}
    pb = {k: v for k, v in b.ports().items() if not k.startswith(("target", "duration"))}
    attrs = tuple(AttributeChange(k, pa.get(k), pb.get(k)) for k in dict.fromkeys((*pa, *pb))
                  if pa.get(k) != pb.get(k))
    poses: tuple[PoseChange, ...] = ()
    if isinstance(a, ExecTrajectory) and isinstance(b, ExecTrajectory):
        poses = diff_waypoints(a.waypoints, b.waypoints)
    if not attrs and not poses:
        return None
    return NodeDiff("changed", _title(b), i + 1, j + 1, attrs, poses)


def _whole(node: Node, kind: Kind, index: int) -> NodeDiff:
    poses: tuple[PoseChange, ...] = ()
    if isinstance(node, ExecTrajectory):
        if kind == "added":
            poses = tuple(PoseChange("added", None, k, None, _pose_text(w))
                          for k, w in enumerate(node.waypoints, 1))
        else:
            poses = tuple(PoseChange("removed", k, None, _pose_text(w), None)
                          for k, w in enumerate(node.waypoints, 1))
    old_i, new_i = (None, index + 1) if kind == "added" else (index + 1, None)
    return NodeDiff(kind, _title(node), old_i, new_i, poses=poses)


def diff_plans(old: BehaviorTree, new: BehaviorTree) -> PlanDiff:
    """What changed from ``old`` to ``new``."""
    la, lb = _leaves(old), _leaves(new)
    sm = difflib.SequenceMatcher(None, [_signature(n) for n in la], [_signature(n) for n in lb],
                                 autojunk=False)
    out: list[NodeDiff] = []
    for tag, i1, i2, j1, j2 in sm.get_opcodes():
        pairs = min(i2 - i1, j2 - j1) if tag in ("equal", "replace") else 0
        for k in range(pairs):
            a, b = la[i1 + k], lb[j1 + k]
            if a.tag != b.tag:
                out += [_whole(a, "removed", i1 + k), _whole(b, "added", j1 + k)]
            elif (d := _node_diff(a, b, i1 + k, j1 + k)) is not None:
                out.append(d)
        out += [_whole(la[i], "removed", i) for i in range(i1 + pairs, i2)]
        out += [_whole(lb[j], "added", j) for j in range(j1 + pairs, j2)]
    structure = not out and old != new
    return PlanDiff(tuple(out), structure)


__all__ = ["AttributeChange", "NodeDiff", "PlanDiff", "PoseChange", "diff_plans", "diff_waypoints"]
