"""Behavior trees: the in-memory model, BT.CPP v4 XML, structural repair (DESIGN.md section 4)."""

from .btcpp_rules import check_btcpp_rules
from .model import (
    NODE_TYPES,
    STIFFNESS_LEVELS,
    STIFFNESS_N_PER_M,
    STIFFNESS_WORDS,
    BehaviorTree,
    ControlNode,
    ExecTrajectory,
    Grasp,
    Node,
    Path,
    Sequence,
    Stiffness,
)
from .payload import AXES, VERTICALS, NumericPose, SemanticLabel, TargetPose, Waypoint
from .render import render
from .xmlio import dump, dumps, load, loads

__all__ = [
    "AXES", "NODE_TYPES", "STIFFNESS_LEVELS", "STIFFNESS_N_PER_M", "STIFFNESS_WORDS", "VERTICALS", "BehaviorTree",
    "ControlNode", "ExecTrajectory", "Grasp", "Node", "NumericPose", "Path", "SemanticLabel",
    "Sequence", "Stiffness", "TargetPose", "Waypoint", "check_btcpp_rules", "dump", "dumps",
    "load", "loads", "render",
]
