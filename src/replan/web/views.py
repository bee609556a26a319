"""JSON views of plans for the page: the tree as a graph with ports, the target poses as a table.

``marks`` says which ports changed in this version: ``{(path, port_name): "changed" | "added"}``;
the graph colours those ports and the pose table colours the rows of the changed target poses.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from replan.bt import BehaviorTree, ExecTrajectory, Node, Path, SemanticLabel

Marks = Mapping[tuple[Path, str], str]


def path_text(path: Path) -> str:
    """A node path as the page writes it: child indices joined by dots, ``""`` for the root."""
    return ".".join(str(i) for i in path)


def parse_path(text: str) -> Path:
    if text == "":
        return ()
    parts = text.split(".")
    if len(parts) > 32 or not all(p.isdigit() and len(p) < 5 for p in parts):
        raise ValueError(f"not a node path: '{text[:40]}'")
    return tuple(int(p) for p in parts)


def _node_json(node: Node, path: Path, marks: Marks) -> dict[str, Any]:
    ports = [[k, v, marks.get((path, k), "")] for k, v in node.ports().items()]
    if isinstance(node, ExecTrajectory):
        for row in ports:
            if row[0].startswith("duration_"):
                row[1] = f"{float(row[1]):g}"
    return {
        "tag": node.tag,
        "kind": node.kind,
        "name": getattr(node, "name", None),
        "path": path_text(path),
        "ports": ports,
        "children": [_node_json(c, (*path, i), marks) for i, c in enumerate(node.children)],
    }


def tree_json(tree: BehaviorTree, marks: Marks = {}) -> dict[str, Any]:  # noqa: B006 (read only)
    return {"tree_id": tree.tree_id, "root": _node_json(tree.root, (), marks)}


def pose_status(marks: Marks, path: Path, index: int) -> str:
    """``added`` if the target pose is new, ``changed`` if its label or duration changed, else ``""``."""
    got = {marks.get((path, f"target-pose_{index}"), ""), marks.get((path, f"duration_{index}"), "")}
    return "added" if "added" in got else "changed" if "changed" in got else ""


def poses_json(tree: BehaviorTree, marks: Marks = {}) -> list[dict[str, Any]]:  # noqa: B006
    """One entry per ExecTrajectory: its objects, stiffness and the label of each target pose."""
    out = []
    for path, node in tree.trajectories():
        rows = []
        for i, w in enumerate(node.waypoints, start=1):
            row: dict[str, Any] = {"index": i, "duration_s": w.duration_s, "status": pose_status(marks, path, i)}
            if isinstance(w.target, SemanticLabel):
                row.update(ip=w.target.ip, vertical=w.target.vertical, axis=w.target.axis,
                           angle_deg=w.target.angle_deg, label=w.target.to_text())
            rows.append(row)
        out.append({"path": path_text(path), "object": node.object, "reference": node.reference,
                    "stiffness": node.stiffness, "waypoints": rows})
    return out
