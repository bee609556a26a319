"""The digital twin: simulate an exeBT before execution and say what would go wrong (DESIGN.md 9).

``verify(exe, catalog)`` builds a MuJoCo scene from the catalog and the plan, ticks the plan with
py_trees on a floating gripper under Cartesian impedance control, measures contact, force, wiping
and pouring, and returns a frozen, JSON-serialisable :class:`Report`. ``simulate`` returns the
:class:`ExecutionTrace` (numpy arrays) and ``evaluate`` judges one; ``write_plots`` draws it.
"""

from .controller import (
    ROT_STIFFNESS_NM_PER_RAD,
    CartesianState,
    ImpedanceGains,
    impedance_wrench,
    rotation_error,
    wrench_at_com,
)
from .errors import SimError
from .executor import BEHAVIOURS, BehaviourFactory, ExecContext, build_tree, execute
from .metrics import Collision
from .motion import Motion, Segment, min_jerk
from .plots import write_plots
from .pouring import Jug, JugGeometry, PouringParams
from .report import REASON_KINDS, Limits, Metrics, Reason, Report
from .robot import Robot
from .scene import Layout, Scene, build_scene
from .trace import ExecutionTrace, PlanStep, TargetRecord
from .twin import SimParams, TwinRobot
from .verify import evaluate, simulate, verify

__all__ = [
    "BEHAVIOURS",
    "REASON_KINDS",
    "ROT_STIFFNESS_NM_PER_RAD",
    "BehaviourFactory",
    "CartesianState",
    "Collision",
    "ExecContext",
    "ExecutionTrace",
    "ImpedanceGains",
    "Jug",
    "JugGeometry",
    "Layout",
    "Limits",
    "Metrics",
    "Motion",
    "PlanStep",
    "PouringParams",
    "Reason",
    "Report",
    "Robot",
    "Scene",
    "Segment",
    "SimError",
    "SimParams",
    "TargetRecord",
    "TwinRobot",
    "build_scene",
    "build_tree",
    "evaluate",
    "execute",
    "impedance_wrench",
    "min_jerk",
    "rotation_error",
    "simulate",
    "verify",
    "wrench_at_com",
    "write_plots",
]
