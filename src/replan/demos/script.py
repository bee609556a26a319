"""The demonstration scripts: what the hand does in the cleaning and pouring demos, and in the
multi-unit demos (:class:`TaskSequence`: several grasp-move-release units one after the other).

A script moves the manipulated object o_m through scripted key poses ``T_bkg_m`` (the pose of
o_m's reference point frame in o_bkg's frame) with minimum-jerk moves and pauses; the hand
reaches, grasps, carries o_m (rigidly, plus tremor) and releases it or keeps holding it.
Each key pose carries the vertical error [m] that the perception-error model gives its
perceived height (the paper's wrong labels), and the label a person reads it as, written by hand
from the script's geometry (the IP it is placed on, its height, its main rotation): the ground
truth of the demo never comes from replan's own segmentation or Plan Explainer.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from replan.bt import SemanticLabel
from replan.bt.model import PLACE_START
from replan.bt.payload import Vertical
from replan.catalog import Catalog
from replan.geometry import Array, make_pose, pose_from_euler

from .tasks import MULTI_STEP_TASKS, MULTI_UNIT_TASKS, TASK_SUMMARIES, TASKS


@dataclass(frozen=True)
class KeyPose:
    """A scripted key pose of o_m's reference point in o_bkg's frame and how it is reached."""

    T_bkg_m: Array
    move_s: float
    pause_s: float
    label: SemanticLabel
    """What the pose means: the IP it is placed on, above/touching/below, the main rotation."""
    scrub: bool = False
    dz_error_m: float = 0.0
    perceived_vertical: Vertical | None = None
    """The vertical relation the default error model makes it look like (None: unchanged)."""


@dataclass(frozen=True)
class TaskScript:
    """Everything that defines one task's demonstration (world = the table's body frame)."""

    task: str
    o_m: str
    o_bkg: str
    T_world_bkg: Array
    T_world_m_start: Array
    T_m_hand: Array
    T_world_hand_rest: Array
    carry: tuple[tuple[Array, float], ...]
    """Via poses ``T_bkg_m`` and move durations [s] after the grasp, before the descent."""
    descent_s: float
    approach_pause_s: float
    approach_T_bkg_m: Array
    approach_label: SemanticLabel
    keys: tuple[KeyPose, ...]
    leave_T_world_body: Array
    """Where o_m's body is carried after the last key pose (put down, or held away)."""
    leave_s: float
    release: bool
    end_hold_s: float
    eye_world: Array
    target_world: Array
    set_down_hold_s: float = 0.3
    """How long the hand keeps holding o_m still at its leave pose before letting go [s]."""
    place: tuple[str, str | None] | None = None
    """The scripted place step (``reference``, ``ip``): ``("start", None)`` = back where it was
    taken from, or an interaction point of an object; None: the unit ends without a place step."""
    reach_s: float = 1.0
    """How long the hand takes to reach o_m from where it rests [s]."""

    @property
    def units(self) -> tuple[TaskScript, ...]:
        """A single-unit script is a sequence of one unit."""
        return (self,)


@dataclass(frozen=True)
class TaskSequence:
    """A demonstration of several Interaction Units, one after the other, in one scene.

    Each unit is a :class:`TaskScript` (its o_m, o_bkg and the scene poses it uses); the hand
    goes back to the unit's rest pose, stays there ``end_hold_s``, then reaches for the next
    unit's o_m. An object used again starts where the previous unit left it, so a later unit's
    ``T_world_m_start`` must be that pose; only the last unit may keep holding its object.
    The camera is the sequence's own (``eye_world``, ``target_world``), not the units'."""

    task: str
    units: tuple[TaskScript, ...]
    eye_world: Array
    target_world: Array


Script = TaskScript | TaskSequence


def _hand_grip(offset_m: tuple[float, float, float]) -> Array:
    """A hand whose back (its marker, +z) faces the camera in front (-y), slightly upward."""
    return pose_from_euler(np.radians([80.0, 0.0, 0.0]), offset_m)


def cleaning_script(catalog: Catalog) -> TaskScript:
    """Approach above the right-edge mid point, then a zig-zag over the left part of the tray."""
    del catalog
    T_world_tray = make_pose(t=[-0.02, 0.22, 0.04])
    deg = np.radians

    def on_tray(x: float, y: float, z: float, turn_deg: float) -> Array:
        return pose_from_euler(deg([0.0, 0.0, turn_deg]), [x, y, z])

    def touching(ip: str) -> SemanticLabel:
        return SemanticLabel(ip, "touching", "turning", 0)  # turns of 2-4 deg read as 0

    keys = (
        KeyPose(on_tray(-0.20, -0.15, 0.0, 3.0), 1.8, 0.8, touching("bottom-left corner"), scrub=True,
                dz_error_m=0.024, perceived_vertical="above"),
        KeyPose(on_tray(0.0, 0.0, 0.0, -4.0), 1.3, 0.7, touching("center"), scrub=True,
                dz_error_m=-0.026, perceived_vertical="below"),
        KeyPose(on_tray(-0.20, 0.0, 0.0, 2.0), 1.3, 0.7, touching("left-edge mid point"), scrub=True,
                dz_error_m=0.026, perceived_vertical="above"),
        KeyPose(on_tray(0.0, 0.15, 0.0, -2.0), 1.4, 0.7, touching("top-edge mid point"), scrub=True,
                dz_error_m=-0.048, perceived_vertical="below"),
    )
    return TaskScript(
        task="cleaning", o_m="sponge", o_bkg="tray", T_world_bkg=T_world_tray,
        T_world_m_start=make_pose(t=[0.37, 0.03, 0.0]),
        T_m_hand=_hand_grip((0.0, 0.055, 0.06)),
        T_world_hand_rest=_hand_grip((0.42, -0.10, 0.12)),
        carry=((on_tray(0.24, 0.0, 0.19, 0.0), 1.4),), descent_s=1.0,
        approach_pause_s=0.5, approach_T_bkg_m=on_tray(0.20, 0.0, 0.06, 0.0),
        approach_label=SemanticLabel("right-edge mid point", "above", "turning", 0),
        keys=keys, leave_T_world_body=make_pose(t=[0.37, 0.03, 0.0]), leave_s=1.8, release=True,
        end_hold_s=0.6, eye_world=np.array([0.06, -0.40, 0.74]),
        target_world=np.array([0.06, 0.17, 0.03]),
    )


def pouring_script(catalog: Catalog) -> TaskScript:
    """Approach with the spout above the left rim, upright; pour in two tilting steps."""
    ips = catalog.get("glass").interaction_points
    left, right = np.array(ips["left rim"]), np.array(ips["right rim"])
    deg = np.radians

    def spout(p: Array, dz: float, tilt_deg: float) -> Array:
        return pose_from_euler(deg([0.0, tilt_deg, 0.0]), p + [0.0, 0.0, dz])

    keys = (  # 2.5 cm above the rim is above the 1 cm touching band; -84 deg reads as -90
        KeyPose(spout(right, 0.025, -45.0), 1.6, 0.6, SemanticLabel("right rim", "above", "tilting", -45),
                dz_error_m=-0.055, perceived_vertical="below"),
        KeyPose(spout(right, 0.06, -84.0), 1.4, 0.7, SemanticLabel("right rim", "above", "tilting", -90),
                dz_error_m=0.0),
    )
    return TaskScript(
        task="pouring", o_m="jug", o_bkg="glass", T_world_bkg=make_pose(t=[0.0, 0.20, 0.0]),
        T_world_m_start=make_pose(t=[-0.32, 0.12, 0.0]),
        T_m_hand=_hand_grip((0.095, 0.0, 0.10)),
        T_world_hand_rest=_hand_grip((0.16, -0.06, 0.16)),
        carry=((spout(np.array([-0.38, -0.08, 0.12]), 0.34, 0.0), 0.8), (spout(left, 0.34, 0.0), 1.2)),
        descent_s=1.0,
        approach_pause_s=0.5, approach_T_bkg_m=spout(left, 0.22, 0.0),
        approach_label=SemanticLabel("left rim", "above", "tilting", 0),
        keys=keys, leave_T_world_body=make_pose(t=[-0.22, 0.06, 0.22]), leave_s=1.8,
        release=False, end_hold_s=1.0, eye_world=np.array([-0.02, -0.44, 0.78]),
        target_world=np.array([-0.02, 0.13, 0.13]),
    )


def sponge_wipe_return_script(catalog: Catalog) -> TaskScript:
    """Pick the sponge from the table, wipe the tray in contact (its center, bottom-edge mid
    point, bottom-right corner), carry it back and set it down where it was taken from, hold it
    there still for 1.5 s, let go."""
    del catalog
    keys = (
        # the sponge's reference point is its front edge: at these IPs its body stays on the tray,
        # and off the tray's marker (which the top edge would cover)
        KeyPose(_on(0.0, 0.0, 0.0, -3.0), 1.5, 0.8, _touching("center"), scrub=True),
        KeyPose(_on(0.0, -0.15, 0.0, 2.0), 1.2, 0.7, _touching("bottom-edge mid point"), scrub=True),
        KeyPose(_on(0.20, -0.15, 0.0, -2.0), 1.3, 0.7, _touching("bottom-right corner"), scrub=True),
    )
    return _sponge_unit("sponge-wipe-return", make_pose(t=[-0.02, 0.22, 0.04]), make_pose(t=[0.37, 0.03, 0.0]),
                        keys, (0.42, -0.10, 0.12))


def jug_pour_place_script(catalog: Catalog) -> TaskScript:
    """Pick the jug, pour into the glass in two tilting steps, then set it down upright on the
    table in front of the glass, its spout over the table's ``center`` mark (covering the table's
    marker), hold it there still for 1.5 s, let go."""
    glass = catalog.get("glass")
    ips = glass.interaction_points
    left, right = np.array(ips["left rim"]), np.array(ips["right rim"])
    table_center = np.array(catalog.get("table").interaction_points["center"])
    spout_m = np.array(catalog.get("jug").reference_point_m)
    deg = np.radians

    def spout(p: Array, dz: float, tilt_deg: float) -> Array:
        return pose_from_euler(deg([0.0, tilt_deg, 0.0]), p + [0.0, 0.0, dz])

    keys = (
        KeyPose(spout(right, 0.025, -45.0), 1.5, 0.6, SemanticLabel("right rim", "above", "tilting", -45)),
        KeyPose(spout(right, 0.06, -84.0), 1.3, 0.7, SemanticLabel("right rim", "above", "tilting", -90)),
    )
    # set down upright with the spout (o_m's reference point) over the table's centre mark
    put_down = make_pose(t=table_center - [spout_m[0], spout_m[1], 0.0])
    return TaskScript(
        task="jug-pour-place", o_m="jug", o_bkg="glass", T_world_bkg=make_pose(t=[0.0, 0.24, 0.0]),
        T_world_m_start=make_pose(t=[-0.32, 0.12, 0.0]),
        T_m_hand=_hand_grip((0.095, 0.0, 0.10)),
        T_world_hand_rest=_hand_grip((0.16, -0.06, 0.16)),
        carry=((spout(np.array([-0.38, -0.08, 0.12]), 0.34, 0.0), 0.8), (spout(left, 0.34, 0.0), 1.1)),
        descent_s=1.0, approach_pause_s=0.5, approach_T_bkg_m=spout(left, 0.22, 0.0),
        approach_label=SemanticLabel("left rim", "above", "tilting", 0),
        keys=keys, leave_T_world_body=put_down, leave_s=2.0, release=True, set_down_hold_s=1.5, end_hold_s=0.4,
        place=("table", "center"), eye_world=np.array([-0.02, -0.44, 0.78]),
        target_world=np.array([-0.02, 0.13, 0.13]),
    )


def _on(x: float, y: float, z: float, turn_deg: float) -> Array:
    """A pose on a surface: at (x, y, z), turned about z by ``turn_deg``."""
    return pose_from_euler(np.radians([0.0, 0.0, turn_deg]), [x, y, z])


def _touching(ip: str) -> SemanticLabel:
    return SemanticLabel(ip, "touching", "turning", 0)


def _sponge_unit(task: str, T_world_tray: Array, start: Array, keys: tuple[KeyPose, ...],
                 rest_xyz: tuple[float, float, float]) -> TaskScript:
    """Pick the sponge at ``start``, go above the tray's right-edge mid point, wipe through
    ``keys`` in contact, carry it back to ``start``, hold it there still for 1.5 s, let go."""
    return TaskScript(
        task=task, o_m="sponge", o_bkg="tray", T_world_bkg=T_world_tray,
        T_world_m_start=start, T_m_hand=_hand_grip((0.0, 0.055, 0.06)), T_world_hand_rest=_hand_grip(rest_xyz),
        carry=((_on(0.24, 0.0, 0.19, 0.0), 1.3),), descent_s=1.0,
        approach_pause_s=0.5, approach_T_bkg_m=_on(0.20, 0.0, 0.06, 0.0),
        approach_label=SemanticLabel("right-edge mid point", "above", "turning", 0),
        keys=keys, leave_T_world_body=start, leave_s=2.0, release=True, set_down_hold_s=1.5, end_hold_s=0.4,
        place=(PLACE_START, None), eye_world=np.array([0.06, -0.40, 0.74]),
        target_world=np.array([0.06, 0.17, 0.03]),
    )


def wipe_then_pour_script(catalog: Catalog) -> TaskSequence:
    """Two units on one table. 1: pick the sponge, wipe the tray in contact (its center,
    bottom-edge mid point, bottom-right corner), set it back where it was. 2: pick the jug, pour
    into the glass (tilting -45 deg 5 cm above the right rim, which the error model shows below
    it, then -84 deg), tilt it back upright high above the rim, set it down on the table beside
    the glass (its spout over the glass's ``beside`` point), let go. The tray stands to the
    right, the glass to the left."""
    glass = catalog.get("glass").interaction_points
    left, right, beside = (np.array(glass[ip]) for ip in ("left rim", "right rim", "beside"))
    spout_m = np.array(catalog.get("jug").reference_point_m)
    T_world_tray = make_pose(t=[0.17, 0.22, 0.04])
    T_world_glass = make_pose(t=[-0.30, 0.22, 0.0])
    sponge_start, jug_start = make_pose(t=[0.30, -0.12, 0.0]), make_pose(t=[-0.12, -0.07, 0.0])
    wipe = (
        KeyPose(_on(0.0, 0.0, 0.0, -3.0), 1.5, 0.8, _touching("center"), scrub=True),
        KeyPose(_on(0.0, -0.15, 0.0, 2.0), 1.2, 0.7, _touching("bottom-edge mid point"), scrub=True),
        KeyPose(_on(0.20, -0.15, 0.0, -2.0), 1.3, 0.7, _touching("bottom-right corner"), scrub=True),
    )
    sponge = _sponge_unit("wipe-then-pour", T_world_tray, sponge_start, wipe, (0.30, -0.20, 0.16))

    def spout(p: Array, dz: float, tilt_deg: float) -> Array:
        return pose_from_euler(np.radians([0.0, tilt_deg, 0.0]), p + [0.0, 0.0, dz])

    pour = (  # the first pour pose looks 2.5 cm below the rim (the paper's wrong label)
        KeyPose(spout(right, 0.05, -45.0), 1.5, 0.6, SemanticLabel("right rim", "above", "tilting", -45),
                dz_error_m=-0.075, perceived_vertical="below"),
        KeyPose(spout(right, 0.06, -84.0), 1.3, 0.7, SemanticLabel("right rim", "above", "tilting", -90)),
        # upright again with the jug's base above the glass's rim
        KeyPose(spout(right, 0.22, 0.0), 1.5, 0.6, SemanticLabel("right rim", "above", "tilting", 0)),
    )
    spout_at_start = np.linalg.solve(T_world_glass, jug_start @ np.append(spout_m, 1.0))[:3]
    jug = TaskScript(
        task="wipe-then-pour", o_m="jug", o_bkg="glass", T_world_bkg=T_world_glass,
        T_world_m_start=jug_start, T_m_hand=_hand_grip((0.095, 0.0, 0.10)),
        T_world_hand_rest=_hand_grip((-0.12, -0.12, 0.18)),
        carry=((spout(spout_at_start, 0.28, 0.0), 0.8), (spout(left, 0.38, 0.0), 1.1)),
        descent_s=1.0, approach_pause_s=0.5, approach_T_bkg_m=spout(left, 0.26, 0.0),
        approach_label=SemanticLabel("left rim", "above", "tilting", 0),
        keys=pour, leave_T_world_body=T_world_glass @ make_pose(t=beside - [spout_m[0], spout_m[1], 0.0]),
        leave_s=2.0, release=True, set_down_hold_s=1.5, end_hold_s=0.4, place=("glass", "beside"),
        eye_world=np.array([-0.02, -0.44, 0.78]), target_world=np.array([-0.02, 0.13, 0.13]), reach_s=1.6,
    )
    return TaskSequence("wipe-then-pour", (sponge, jug), eye_world=np.array([0.04, -0.62, 0.80]),
                        target_world=np.array([0.04, 0.10, 0.10]))


def wipe_twice_script(catalog: Catalog) -> TaskSequence:
    """The same sponge in two units. 1: wipe the tray's bottom (center, bottom-edge mid point,
    bottom-right corner), set the sponge back where it was, let go, rest. 2: grasp it again there,
    wipe the tray's right part (top-right corner, center, right-edge mid point; the error model
    shows the sponge 2.6 cm above the center), set it back, let go."""
    del catalog
    T_world_tray = make_pose(t=[-0.02, 0.22, 0.04])
    start = make_pose(t=[0.37, 0.03, 0.0])
    bottom = (
        KeyPose(_on(0.0, 0.0, 0.0, -3.0), 1.5, 0.8, _touching("center"), scrub=True),
        KeyPose(_on(0.0, -0.15, 0.0, 2.0), 1.2, 0.7, _touching("bottom-edge mid point"), scrub=True),
        KeyPose(_on(0.20, -0.15, 0.0, -2.0), 1.3, 0.7, _touching("bottom-right corner"), scrub=True),
    )
    right = (  # the sponge's body stays off the tray's marker (near the top-edge mid point)
        KeyPose(_on(0.20, 0.15, 0.0, 2.0), 1.5, 0.8, _touching("top-right corner"), scrub=True),
        KeyPose(_on(0.0, 0.0, 0.0, -2.0), 1.3, 0.7, _touching("center"), scrub=True,
                dz_error_m=0.026, perceived_vertical="above"),  # looks lifted off the tray
        KeyPose(_on(0.20, 0.0, 0.0, 3.0), 1.2, 0.7, _touching("right-edge mid point"), scrub=True),
    )
    rest = (0.42, -0.10, 0.12)
    units = (_sponge_unit("wipe-twice", T_world_tray, start, bottom, rest),
             _sponge_unit("wipe-twice", T_world_tray, start, right, rest))
    return TaskSequence("wipe-twice", units, eye_world=np.array([0.06, -0.40, 0.74]),
                        target_world=np.array([0.06, 0.17, 0.03]))


__all__ = ["MULTI_STEP_TASKS", "MULTI_UNIT_TASKS", "SCRIPTS", "TASKS", "TASK_SUMMARIES", "KeyPose", "Script",
           "TaskScript", "TaskSequence"]

SCRIPTS: dict[str, Callable[[Catalog], Script]] = {
    "cleaning": cleaning_script, "pouring": pouring_script,
    "sponge-wipe-return": sponge_wipe_return_script, "jug-pour-place": jug_pour_place_script,
    "wipe-then-pour": wipe_then_pour_script, "wipe-twice": wipe_twice_script}
