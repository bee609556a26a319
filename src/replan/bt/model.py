"""The in-memory behavior tree, one type for exeBT and SemBT (DESIGN.md section 4).

Nodes are frozen dataclasses. Each node type declares its BT.CPP ``kind`` (Action, Control,
Condition, Decorator), its XML ``tag`` and its ports; the XML layer is generic over that
protocol, so Fallback, Parallel, Repeat or condition nodes are added as new classes without
touching the reader, the writer or the validators.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from typing import ClassVar, Literal

from replan.errors import PlanError

from .payload import NumericPose, SemanticLabel, TargetPose, Waypoint

NodeKind = Literal["Action", "Condition", "Control", "Decorator"]
Stiffness = Literal["low", "medium", "high"]
STIFFNESS_LEVELS: tuple[Stiffness, ...] = ("low", "medium", "high")
STIFFNESS_N_PER_M: Mapping[str, float] = {"low": 1000.0, "medium": 1500.0, "high": 2000.0}
"""Translational stiffness [N/m] of each level (the paper's values)."""
STIFFNESS_WORDS: Mapping[str, str] = {
    "low": "low", "soft": "low", "compliant": "low", "medium": "medium", "normal": "medium",
    "default": "medium", "high": "high", "stiff": "high", "hard": "high", "rigid": "high",
    "standard": "medium", "average": "medium", "intermediate": "medium", "moderate": "medium",
    "middle": "medium", "mid": "medium", "minimum": "low", "minimal": "low", "maximum": "high",
    "maximal": "high", "lowest": "low", "softest": "low", "highest": "high", "stiffest": "high",
}
"""Words read as a stiffness level when plans or edits come from people or models."""
GRASP_ACTIONS = ("close", "open")
MAX_TARGET_POSES = 64
"""The most target poses one ExecTrajectory may hold: the node library declares
``target-pose_1..64`` and ``duration_1..64`` once (see :mod:`replan.bt.library`)."""
MAX_REPEAT_CYCLES = 100
"""The most cycles a ``Repeat`` may run (BT.CPP's -1, forever, is refused: a plan must end)."""

Path = tuple[int, ...]
"""The position of a node: child indices from the root."""


class Node(ABC):
    """A node of the tree. Subclasses are frozen dataclasses."""

    tag: ClassVar[str]
    kind: ClassVar[NodeKind]
    children: tuple[Node, ...] = ()

    @abstractmethod
    def ports(self) -> dict[str, str]:
        """The node's ports as BT.CPP XML attributes (names and text values)."""

    @classmethod
    @abstractmethod
    def port_names(cls, max_index: int = 0) -> tuple[str, ...]:
        """The ports to declare in TreeNodesModel (indexed ports up to ``max_index``)."""


@dataclass(frozen=True)
class ControlNode(Node):
    """A node with children; ``name`` is BT.CPP's optional instance name."""

    kind: ClassVar[NodeKind] = "Control"
    children: tuple[Node, ...] = ()
    name: str | None = None

    def ports(self) -> dict[str, str]:
        return {}

    @classmethod
    def port_names(cls, max_index: int = 0) -> tuple[str, ...]:
        return ()

    def with_children(self, children: tuple[Node, ...]) -> ControlNode:
        return replace(self, children=tuple(children))


@dataclass(frozen=True)
class Sequence(ControlNode):
    """Ticks children in order; fails at the first failure."""

    tag: ClassVar[str] = "Sequence"


@dataclass(frozen=True)
class Grasp(Node):
    """Close or open the gripper on ``object``."""

    tag: ClassVar[str] = "Grasp"
    kind: ClassVar[NodeKind] = "Action"
    object: str
    action: Literal["close", "open"]

    def __post_init__(self) -> None:
        if self.action not in GRASP_ACTIONS:
            raise PlanError(f"Grasp action must be one of close, open; got '{self.action}'")
        if not self.object:
            raise PlanError("Grasp needs an object")

    def ports(self) -> dict[str, str]:
        return {"object": self.object, "action": self.action}

    @classmethod
    def port_names(cls, max_index: int = 0) -> tuple[str, ...]:
        return ("object", "action")


@dataclass(frozen=True)
class ExecTrajectory(Node):
    """Move ``object`` (o_m) through target poses relative to ``reference`` (o_bkg)."""

    tag: ClassVar[str] = "ExecTrajectory"
    kind: ClassVar[NodeKind] = "Action"
    object: str
    reference: str
    stiffness: Stiffness = "medium"
    waypoints: tuple[Waypoint, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if self.stiffness not in STIFFNESS_LEVELS:
            raise PlanError(
                f"stiffness must be one of {', '.join(STIFFNESS_LEVELS)}; got '{self.stiffness}'"
            )
        if not self.object or not self.reference:
            raise PlanError("ExecTrajectory needs an object and a reference")
        kinds = {type(w.target) for w in self.waypoints}
        if len(kinds) > 1:
            raise PlanError("an ExecTrajectory mixes numeric and semantic target poses")
        if len(self.waypoints) > MAX_TARGET_POSES:
            raise PlanError(
                f"the ExecTrajectory of {self.object} has {len(self.waypoints)} target poses; the node "
                f"library declares at most {MAX_TARGET_POSES} per node: split the motion into "
                "consecutive ExecTrajectory nodes"
            )

    @property
    def is_semantic(self) -> bool:
        return any(isinstance(w.target, SemanticLabel) for w in self.waypoints)

    def ports(self) -> dict[str, str]:
        out = {"object": self.object, "reference": self.reference, "stiffness": self.stiffness}
        for i, w in enumerate(self.waypoints, start=1):
            out[f"target-pose_{i}"] = w.target.to_text()
            out[f"duration_{i}"] = repr(float(w.duration_s))
        return out

    @classmethod
    def port_names(cls, max_index: int = 0) -> tuple[str, ...]:
        indexed = [n for i in range(1, max_index + 1) for n in (f"target-pose_{i}", f"duration_{i}")]
        return ("object", "reference", "stiffness", *indexed)

    @property
    def targets(self) -> tuple[TargetPose, ...]:
        return tuple(w.target for w in self.waypoints)

    def with_waypoints(self, waypoints: tuple[Waypoint, ...]) -> ExecTrajectory:
        return replace(self, waypoints=tuple(waypoints))


PLACE_START = "start"
"""``Place reference="start"``: put the object back where it was grasped."""


@dataclass(frozen=True)
class Place(Node):
    """Put the held ``object`` down and let go: at interaction point ``ip`` of ``reference`` (on
    the surface there, upright as when it was grasped), or back where it was grasped
    (``reference="start"``, no ip)."""

    tag: ClassVar[str] = "Place"
    kind: ClassVar[NodeKind] = "Action"
    object: str
    reference: str = PLACE_START
    ip: str | None = None

    def __post_init__(self) -> None:
        if not self.object or not self.reference:
            raise PlanError("Place needs an object and a reference (an object, or 'start')")
        if self.reference == PLACE_START and self.ip:
            raise PlanError("Place reference='start' (back where it was) takes no ip")
        if self.reference != PLACE_START and not self.ip:
            raise PlanError(f"Place on the {self.reference} needs ip: one of its interaction points")
        if self.reference == self.object:
            raise PlanError(f"cannot place the {self.object} on itself")

    @property
    def back_to_start(self) -> bool:
        return self.reference == PLACE_START

    def ports(self) -> dict[str, str]:
        out = {"object": self.object, "reference": self.reference}
        if self.ip:
            out["ip"] = self.ip
        return out

    @classmethod
    def port_names(cls, max_index: int = 0) -> tuple[str, ...]:
        return ("object", "reference", "ip")


@dataclass(frozen=True)
class Fallback(ControlNode):
    """Ticks children in order until one succeeds (recovery: the next child is the plan B).

    Like BT.CPP's ``Fallback``, a RUNNING child is resumed, not restarted, on the next tick."""

    tag: ClassVar[str] = "Fallback"


@dataclass(frozen=True)
class ReactiveFallback(ControlNode):
    """A Fallback that re-ticks its earlier children (conditions) on every tick, so a condition
    that becomes true while a later child runs ends that child (BT.CPP's ``ReactiveFallback``)."""

    tag: ClassVar[str] = "ReactiveFallback"


@dataclass(frozen=True)
class Repeat(ControlNode):
    """BT.CPP's ``Repeat`` decorator: ticks its one child until it has succeeded ``num_cycles``
    times; a failure of the child fails the Repeat at once."""

    tag: ClassVar[str] = "Repeat"
    kind: ClassVar[NodeKind] = "Decorator"
    num_cycles: int = 2

    def __post_init__(self) -> None:
        if len(self.children) != 1:
            raise PlanError(f"Repeat needs exactly one child node, has {len(self.children)}")
        if isinstance(self.num_cycles, bool) or not isinstance(self.num_cycles, int):
            raise PlanError(f"Repeat num_cycles must be a whole number, got {self.num_cycles!r}")
        if not 1 <= self.num_cycles <= MAX_REPEAT_CYCLES:
            raise PlanError(f"Repeat num_cycles must be 1..{MAX_REPEAT_CYCLES}, got {self.num_cycles}")

    def ports(self) -> dict[str, str]:
        return {"num_cycles": str(self.num_cycles)}

    @property
    def child(self) -> Node:
        return self.children[0]


@dataclass(frozen=True)
class _ObjectCondition(Node):
    kind: ClassVar[NodeKind] = "Condition"
    object: str

    def __post_init__(self) -> None:
        if not self.object:
            raise PlanError(f"{self.tag} needs an object")

    def ports(self) -> dict[str, str]:
        return {"object": self.object}

    @classmethod
    def port_names(cls, max_index: int = 0) -> tuple[str, ...]:
        return ("object",)


@dataclass(frozen=True)
class ObjectPresent(_ObjectCondition):
    """SUCCESS when ``object`` is in the scene (the twin's scene; perception on a robot)."""

    tag: ClassVar[str] = "ObjectPresent"


@dataclass(frozen=True)
class Holding(_ObjectCondition):
    """SUCCESS when the gripper holds ``object`` (the grasp succeeded and it has not slipped)."""

    tag: ClassVar[str] = "Holding"


NODE_TYPES: Mapping[str, type[Node]] = {
    cls.tag: cls
    for cls in (Sequence, Fallback, ReactiveFallback, Repeat, Grasp, ExecTrajectory, Place, ObjectPresent, Holding)
}
"""The node types replan knows, by XML tag."""


@dataclass(frozen=True)
class BehaviorTree:
    """A plan: one main tree. ``tree_id`` is the BT.CPP ``BehaviorTree ID``."""

    root: Node
    tree_id: str = "MainTree"

    def walk(self) -> Iterator[tuple[Path, Node]]:
        """Every node with its path, depth first, parents before children."""
        stack: list[tuple[Path, Node]] = [((), self.root)]
        while stack:
            path, node = stack.pop()
            yield path, node
            for i in reversed(range(len(node.children))):
                stack.append(((*path, i), node.children[i]))

    def trajectories(self) -> list[tuple[Path, ExecTrajectory]]:
        return [(p, n) for p, n in self.walk() if isinstance(n, ExecTrajectory)]

    def node_at(self, path: Path) -> Node:
        node = self.root
        for i in path:
            try:
                node = node.children[i]
            except IndexError:
                raise PlanError(f"no node at path {path}") from None
        return node

    def replace_at(self, path: Path, new: Node) -> BehaviorTree:
        """A copy of the tree with the node at ``path`` replaced by ``new``."""
        return replace(self, root=_replace(self.root, path, new))

    @property
    def is_semantic(self) -> bool:
        return any(t.is_semantic for _, t in self.trajectories())

    @property
    def is_numeric(self) -> bool:
        return all(
            isinstance(w.target, NumericPose) for _, t in self.trajectories() for w in t.waypoints
        )


def _replace(node: Node, path: Path, new: Node) -> Node:
    if not path:
        return new
    if not isinstance(node, ControlNode):
        raise PlanError(f"cannot descend into leaf node {node.tag}")
    children = list(node.children)
    children[path[0]] = _replace(children[path[0]], path[1:], new)
    return node.with_children(tuple(children))
