"""The bundled example plans, generated from the catalog (issue: plan core, item 9).

Each example is an exeBT whose numbers look like vision output (millimetre noise in position,
a degree or two in rotation, the wrong heights the paper reports) together with its SemBT,
which is always ``encode(exeBT)``. A fixed seed makes them identical on every machine.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from replan.bt import BehaviorTree, ExecTrajectory, Grasp, NumericPose, Sequence, Waypoint
from replan.bt.model import Stiffness
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.geometry import pose_from_euler
from replan.semantic import encode


@dataclass(frozen=True)
class PoseSpec:
    """A vision-like target pose: IP, height above it [m], Euler angles [deg], duration [s]."""

    ip: str
    dz_m: float
    euler_deg: tuple[float, float, float]
    duration_s: float


@dataclass(frozen=True)
class Example:
    """A bundled plan: its name, what it shows, and both versions."""

    name: str
    description: str
    exe: BehaviorTree
    sem: BehaviorTree


def _trajectory_plan(
    obj: str, reference: str, stiffness: Stiffness, poses: list[PoseSpec], catalog: Catalog, seed: int,
    pos_noise_m: float = 0.003, rot_noise_deg: float = 1.0, release: bool = True,
) -> BehaviorTree:
    rng = np.random.default_rng(seed)
    waypoints = []
    for p in poses:
        ip = catalog.ip_position(reference, p.ip)
        xyz = ip + np.array([*rng.normal(0.0, pos_noise_m, 2), p.dz_m + rng.normal(0.0, 0.001)])
        euler = np.radians(np.asarray(p.euler_deg) + rng.normal(0.0, rot_noise_deg, 3))
        T = pose_from_euler(euler, xyz)
        waypoints.append(Waypoint(NumericPose.from_matrix(T), p.duration_s))
    nodes: list[Grasp | ExecTrajectory] = [
        Grasp(obj, "close"), ExecTrajectory(obj, reference, stiffness, tuple(waypoints))
    ]
    if release:
        nodes.append(Grasp(obj, "open"))
    return BehaviorTree(Sequence(children=tuple(nodes)))


def cleaning_vision(catalog: Catalog) -> BehaviorTree:
    """The paper's pilot cleaning SemBT_0: approach, then a zig-zag over the left part with wrong heights."""
    poses = [
        PoseSpec("right-edge mid point", 0.060, (0.0, 0.0, 0.0), 2.0),
        PoseSpec("bottom-left corner", 0.018, (0.0, 0.0, 3.0), 2.2),
        PoseSpec("center", -0.022, (0.0, 0.0, -4.0), 1.6),
        PoseSpec("left-edge mid point", 0.024, (0.0, 0.0, 2.0), 1.6),
        PoseSpec("top-edge mid point", -0.048, (0.0, 0.0, -2.0), 1.8),
    ]
    return _trajectory_plan("sponge", "tray", "medium", poses, catalog, seed=11)


def cleaning_user_study(catalog: Catalog) -> BehaviorTree:
    """The user study's start plan: a Z over the top half, wrongly above, with turning angles."""
    poses = [
        PoseSpec("top-left corner", 0.070, (0.0, 0.0, 0.0), 2.0),
        PoseSpec("top-left corner", 0.021, (0.0, 0.0, 44.0), 1.5),
        PoseSpec("top-right corner", 0.019, (0.0, 0.0, -46.0), 2.0),
        PoseSpec("left-edge mid point", 0.023, (0.0, 0.0, 43.0), 2.0),
        PoseSpec("right-edge mid point", 0.020, (0.0, 0.0, 88.0), 2.0),
    ]
    return _trajectory_plan("sponge", "tray", "medium", poses, catalog, seed=12)


# The person keeps holding the jug after pouring, so the pouring plans end without "open".
# The upright jug must clear the glass: its base is 0.18 m below the spout, so the approach
# keeps the spout 0.22 m above the left rim. The tilted poses keep the jug beside the glass.
def pouring_vision(catalog: Catalog) -> BehaviorTree:
    """The paper's pilot pouring SemBT_0: TP2 wrongly below the right rim (the jug hits the glass)."""
    poses = [
        PoseSpec("left rim", 0.220, (0.0, 0.0, 0.0), 2.5),
        PoseSpec("right rim", -0.030, (0.0, -47.0, 0.0), 2.0),
        PoseSpec("right rim", 0.060, (0.0, -84.0, 0.0), 2.0),
    ]
    return _trajectory_plan("jug", "glass", "medium", poses, catalog, seed=21, rot_noise_deg=0.5,
                            release=False)


def pouring_correct(catalog: Catalog) -> BehaviorTree:
    """The corrected pouring plan of the paper's third experiment: approach, two tilts, tilt back."""
    poses = [
        PoseSpec("left rim", 0.220, (0.0, 0.0, 0.0), 2.5),
        PoseSpec("right rim", 0.150, (0.0, -45.0, 0.0), 2.0),
        PoseSpec("right rim", 0.060, (0.0, -84.0, 0.0), 2.0),
        PoseSpec("left rim", 0.220, (0.0, 0.0, 0.0), 2.5),
    ]
    return _trajectory_plan("jug", "glass", "medium", poses, catalog, seed=22, rot_noise_deg=0.5,
                            release=False)


BUILDERS: dict[str, tuple[str, Callable[[Catalog], BehaviorTree]]] = {
    "cleaning-vision": ("the paper's pilot cleaning plan from vision (wrong heights)", cleaning_vision),
    "cleaning-user-study": ("the user study's start plan: a Z over the top half", cleaning_user_study),
    "pouring-vision": ("the paper's pilot pouring plan from vision (TP2 below the rim)", pouring_vision),
    "pouring-correct": ("the corrected pouring plan (start of the paper's Table I)", pouring_correct),
}
EXAMPLE_NAMES = tuple(BUILDERS)


def example(name: str, catalog: Catalog | None = None) -> Example:
    """One bundled example by name; an unknown name lists the known ones."""
    if name not in BUILDERS:
        raise ReplanError(f"unknown example '{name}'; known: {', '.join(EXAMPLE_NAMES)}")
    catalog = catalog or Catalog.builtin()
    description, build = BUILDERS[name]
    exe = build(catalog)
    return Example(name, description, exe, encode(exe, catalog))
