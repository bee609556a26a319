"""The edit operations' schema: one pydantic model per op, a union on ``op``."""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Annotated, Any, Literal, NamedTuple

from pydantic import BaseModel, ConfigDict, Field, field_validator

from replan.bt import MAX_TARGET_POSES, STIFFNESS_WORDS, BehaviorTree  # noqa: F401 (re-exported)
from replan.errors import ReplanError
from replan.numbers import ANGLE_LIMIT_DEG
from replan.semantic.labels import AXIS_WORDS, VERTICAL_WORDS

from ..backend import Revision

DEFAULT_DURATION_S = 2.0
# MAX_TARGET_POSES: no edit may grow one trajectory beyond the node library's maximum.
MAX_EDIT_TEXT_CHARS = 200_000



class EditError(ReplanError):
    """An edit that cannot be parsed or applied; ``index`` is its 1-based rank (None: the list)."""

    def __init__(self, message: str, index: int | None = None, op: str | None = None) -> None:
        self.index = index
        self.op = op
        self.reason = message
        where = f"edit {index} ({op}): " if index is not None else ""
        super().__init__(where + message)


def _normalise(value: Any, table: Mapping[str, str]) -> Any:
    """A synonym ("in contact", "soft", "Tilt") read as its canonical word; others unchanged."""
    if isinstance(value, str):
        key = re.sub(r"\s+", " ", value.strip().lower().replace("_", " "))
        return table.get(key, key)
    return value


class _Op(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _NodeOp(_Op):
    node: int = 1


class SetLabel(_NodeOp):
    """Set any subset of the label components of some target poses."""

    op: Literal["set_label"] = "set_label"
    steps: list[int]
    ip: str | None = None
    vertical: Literal["above", "touching", "below"] | None = None
    axis: Literal["side bending", "tilting", "turning"] | None = None
    angle_deg: int | None = Field(default=None, ge=-ANGLE_LIMIT_DEG, le=ANGLE_LIMIT_DEG)
    """Degrees; wrapped to (-180, 180] when applied, refused beyond ±ANGLE_LIMIT_DEG."""

    @field_validator("vertical", mode="before")
    @classmethod
    def _vertical_word(cls, v: Any) -> Any:
        return _normalise(v, VERTICAL_WORDS)

    @field_validator("axis", mode="before")
    @classmethod
    def _axis_word(cls, v: Any) -> Any:
        return _normalise(v, AXIS_WORDS)


class Insert(_NodeOp):
    """Insert target poses; the first gets index ``position`` (1..N+1)."""

    op: Literal["insert"] = "insert"
    position: int
    labels: list[str]
    durations_s: list[float] | None = None


class Delete(_NodeOp):
    op: Literal["delete"] = "delete"
    steps: list[int]


class Move(_NodeOp):
    """Move target pose ``step`` so that it ends up with index ``to``."""

    op: Literal["move"] = "move"
    step: int
    to: int


class Swap(_NodeOp):
    op: Literal["swap"] = "swap"
    a: int
    b: int


class ReplaceRange(_NodeOp):
    """Replace target poses start..end (inclusive) by ``labels``."""

    op: Literal["replace_range"] = "replace_range"
    start: int
    end: int
    labels: list[str]
    durations_s: list[float] | None = None


class RepeatRange(_NodeOp):
    """Copy target poses start..end ``times`` times, inserted at ``position`` (default end+1)."""

    op: Literal["repeat_range"] = "repeat_range"
    start: int
    end: int
    times: int = 1
    position: int | None = None


class SetStiffness(_NodeOp):
    op: Literal["set_stiffness"] = "set_stiffness"
    stiffness: Literal["low", "medium", "high"]

    @field_validator("stiffness", mode="before")
    @classmethod
    def _stiffness_word(cls, v: Any) -> Any:
        return _normalise(v, STIFFNESS_WORDS)


class SetDuration(_NodeOp):
    """Set (``duration_s``) or scale (``scale``) the durations of ``steps`` (empty: all)."""

    op: Literal["set_duration"] = "set_duration"
    steps: list[int] = Field(default_factory=list)
    duration_s: float | None = None
    scale: float | None = None


class AddNode(_Op):
    """Add a Grasp or an ExecTrajectory as child ``position`` of the root Sequence."""

    op: Literal["add_node"] = "add_node"
    position: int
    node_type: Literal["Grasp", "ExecTrajectory"]
    object: str
    action: Literal["close", "open"] | None = None
    reference: str | None = None
    stiffness: Literal["low", "medium", "high"] | None = None
    labels: list[str] | None = None
    durations_s: list[float] | None = None

    @field_validator("stiffness", mode="before")
    @classmethod
    def _stiffness_word(cls, v: Any) -> Any:
        return _normalise(v, STIFFNESS_WORDS)


class RemoveNode(_Op):
    op: Literal["remove_node"] = "remove_node"
    position: int


class RepeatNodes(_Op):
    """Wrap nodes in BT.CPP's ``Repeat num_cycles=times`` (the nodes run ``times`` times, not copied).

    Give either ``node`` (the ExecTrajectory of that rank: "do the wiping twice") or ``position``
    and optionally ``end`` (children position..end of the root Sequence, wrapped together in a
    Sequence inside the Repeat: "repeat steps 2-3 three times" when those are nodes). A node already
    inside a Repeat gets the new count; ``times=1`` removes that Repeat."""

    op: Literal["repeat_nodes"] = "repeat_nodes"
    node: int | None = None
    position: int | None = None
    end: int | None = None
    times: int = 2


ConditionName = Literal["ObjectPresent", "Holding"]


class AddCondition(_Op):
    """Insert a condition node as child ``position`` of the root Sequence: the plan stops there
    (FAILURE) unless it holds. ``ObjectPresent object=glass``: "only pour if the glass is there";
    ``Holding object=sponge``: "stop if the sponge slipped". Without ``position``, the condition
    goes just before the first node that uses ``object`` (as reference, or as moved object)."""

    op: Literal["add_condition"] = "add_condition"
    condition: ConditionName
    object: str
    position: int | None = None


class AddFallback(_Op):
    """Recovery: wrap root children position..end (default: just ``position``) in a ``Fallback``
    whose first branch is those nodes followed by the ``check`` condition (if given), and whose
    second branch tries them once more ("if the grasp fails, try once more":
    position = the Grasp close, check = Holding sponge)."""

    op: Literal["add_fallback"] = "add_fallback"
    position: int
    end: int | None = None
    check: ConditionName | None = None
    check_object: str | None = None


class AddPlace(_Op):
    """Put the held ``object`` down: back where it was taken (``reference="start"``, the default)
    or at interaction point ``ip`` of ``reference`` ("put the sponge back where it was", "put the
    sponge on the center of the tray"). Without ``position``, the Place replaces the object's last
    ``Grasp open`` (a Place lets go itself), or goes at the end of the plan if there is none."""

    op: Literal["place"] = "place"
    object: str
    reference: str = "start"
    ip: str | None = None
    position: int | None = None


EditOp = Annotated[
    SetLabel | Insert | Delete | Move | Swap | ReplaceRange | RepeatRange | SetStiffness
    | SetDuration | AddNode | RemoveNode | RepeatNodes | AddCondition | AddFallback | AddPlace,
    Field(discriminator="op"),
]
OP_NAMES = ("set_label", "insert", "delete", "move", "swap", "replace_range", "repeat_range",
            "set_stiffness", "set_duration", "add_node", "remove_node", "repeat_nodes", "add_condition",
            "add_fallback", "place")


class EditList(BaseModel):
    """What a model returns in ``edits`` mode: the edits, and optionally a message to the user.

    ``assumptions``: what the model assumed where the request was not explicit (shown to the
    person with the result). ``question``: set when the model is not sure what the request
    means; the answer is then a question to the person, never applied (``alternatives``: the
    readings to choose from, each phrased as a request). ``out_of_scope``: what the request asks
    that the plan cannot do (an object or action it lacks); with no edits it is a refusal.
    ``revision``: the request corrects the last applied one ("no, I meant slower", "undo that"):
    no edits; the refiner undoes that request and applies ``revision.instead`` (the same
    :class:`~replan.refine.backend.Revision` the interpreter returns).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)
    edits: list[EditOp]
    message: str | None = None
    assumptions: list[str] = Field(default_factory=list, max_length=20)
    question: str | None = None
    alternatives: list[str] = Field(default_factory=list, max_length=10)
    out_of_scope: str | None = None
    revision: Revision | None = None


class AppliedEdits(NamedTuple):
    tree: BehaviorTree
    descriptions: tuple[str, ...]
