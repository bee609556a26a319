"""The Plan Refiner (DESIGN.md section 8): shared edit operations and the offline interpreter."""

from .edits import (
    AddNode,
    AppliedEdits,
    Delete,
    EditError,
    EditList,
    EditOp,
    Insert,
    Move,
    RemoveNode,
    RepeatRange,
    ReplaceRange,
    SetDuration,
    SetLabel,
    SetStiffness,
    Swap,
    apply_edits,
    parse_edits,
)
from .interpreter import Interpretation, InterpreterBackend

__all__ = [
    "AddNode",
    "AppliedEdits",
    "Delete",
    "EditError",
    "EditList",
    "EditOp",
    "Insert",
    "Interpretation",
    "InterpreterBackend",
    "Move",
    "RemoveNode",
    "RepeatRange",
    "ReplaceRange",
    "SetDuration",
    "SetLabel",
    "SetStiffness",
    "Swap",
    "apply_edits",
    "parse_edits",
]
