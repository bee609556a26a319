"""Tick an exeBT with py_trees on any :class:`~replan.sim.robot.Robot`.

Each node type of :mod:`replan.bt` maps to a py_trees behaviour through :data:`BEHAVIOURS`
(tag -> factory); pass an extended mapping to :func:`execute` to run new node types. Behaviours:

- ``Sequence``: ``py_trees.composites.Sequence(memory=True)``.
- ``Grasp close``: the gripper takes the object, then lifts it to TP0 (``lift_height_m`` above
  the centre of the next trajectory's o_bkg, upright in o_bkg's frame) over ``lift_s``.
- ``Grasp open``: the gripper lets go and waits ``release_s`` for the object to settle.
- ``ExecTrajectory``: from the pose commanded now through every target pose T_bkg_m (the TCP =
  o_m's reference point, in o_bkg's frame), each reached over its duration_i (minimum-jerk
  position, slerp rotation), at the node's stiffness, holding the last one for ``hold_s``.
  It fails (the plan stops) if o_bkg is not in the scene.
- ``Repeat num_cycles=N``: :class:`RepeatBehaviour` (py_trees' ``Repeat``, but the next cycle
  starts in the same tick the previous one ended, so no time passes between cycles): its child
  runs N times, each from where the previous cycle ended (a repeated ExecTrajectory goes from its
  last target pose back to its first); a failing cycle fails the Repeat.
- ``Fallback``: ``py_trees.composites.Selector(memory=True)``; ``ReactiveFallback``: the same with
  ``memory=False`` (earlier children re-ticked every tick, as BT.CPP does).
- ``ObjectPresent object=X``: SUCCESS if X is in the robot's world (:class:`Presence`, else
  whether ``world_pose(X)`` is known); FAILURE says "the X is not in the scene".
- ``Holding object=X``: SUCCESS if the gripper holds X.
- ``Place``: carries the held object (at the grasp stiffness, ``lift_s`` per segment) straight
  up, over to ``lift_height_m`` above its place, down to :data:`PLACE_CLEARANCE_M` above it, releases it,
  waits ``release_s`` and checks that it rests there (within :data:`PLACE_TOLERANCE_XY_M`
  horizontally and :data:`PLACE_TOLERANCE_Z_M` vertically) when the robot reports object poses
  (:class:`ObjectPoses`; the twin does). The place is where the object was grasped
  (``reference="start"``), or the interaction point ``ip`` of ``reference`` with the object as
  high above it as it stood above the table (z = 0) when grasped, upright as it was grasped.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Protocol, runtime_checkable

import numpy as np
import py_trees
from py_trees.common import Status

from replan.bt import (
    STIFFNESS_N_PER_M,
    BehaviorTree,
    ExecTrajectory,
    Fallback,
    Grasp,
    Holding,
    Node,
    NumericPose,
    ObjectPresent,
    Place,
    ReactiveFallback,
    Repeat,
    Sequence,
)
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.geometry import Array, invert, make_pose

from .errors import SimError
from .motion import Motion, matrix_from_quat, quat_from_matrix
from .robot import Robot
from .trace import PlanStep, TargetRecord
from .twin import SimParams, TwinHaltedError


@dataclass
class ExecContext:
    """What behaviours share: the robot, the catalog, the parameters and the log of steps."""

    robot: Robot
    catalog: Catalog
    params: SimParams
    lift_reference: dict[int, str] = field(default_factory=dict)
    grasped_at: dict[str, tuple[Array, Array]] = field(default_factory=dict)
    """Where each object's TCP was (world position, quaternion) when it was grasped."""
    log: list[PlanStep] = field(default_factory=list)


@runtime_checkable
class Presence(Protocol):
    """A robot that can tell whether an object is in its world (the twin's scene; perception)."""

    def object_present(self, obj: str) -> bool:
        """Whether ``obj`` is in the world now."""


def object_present(robot: Robot, obj: str) -> bool:
    """Whether ``obj`` is there: held, reported by :class:`Presence`, or with a known world pose."""
    if robot.holding() == obj:
        return True
    if isinstance(robot, Presence):
        return bool(robot.object_present(obj))
    try:
        robot.world_pose(obj)
    except (ReplanError, LookupError):  # a robot that does not know the object
        return False
    return True


@runtime_checkable
class IdleTicksAtOnce(Protocol):
    """A robot whose time is simulated and that no one watches tick by tick (the twin): while
    the plan only waits, the executor lets the ticks until the next one that can change anything
    pass in one :meth:`~replan.sim.robot.Robot.step` when ``idle_ticks_at_once`` is True."""

    idle_ticks_at_once: bool


@runtime_checkable
class ObjectPoses(Protocol):
    """A robot that can measure where an object is (the twin; perception on a robot)."""

    def object_pose(self, obj: str) -> Array:
        """The 4x4 world pose of ``obj``'s reference point (its TCP when held)."""


PLACE_CLEARANCE_M = 0.003
"""Height above its place at which Place lets the object go (it drops the rest) [m]."""
PLACE_TOLERANCE_XY_M = 0.02
"""How far (horizontally) a placed object may come to rest from its place [m]."""
PLACE_TOLERANCE_Z_M = 0.01
"""How far (vertically) a placed object may come to rest from its place [m]."""


BehaviourFactory = Callable[[Node, int, list[py_trees.behaviour.Behaviour], ExecContext],
                            py_trees.behaviour.Behaviour]


def surface_height(catalog: Catalog, reference: str, T_bkg_m: Array) -> float:
    """Height [m] of a TCP pose above o_bkg's surface: above the nearest IP (in x, y), or above
    z = 0 of o_bkg's frame when it has no IPs."""
    ips = [np.asarray(v, float) for v in catalog.get(reference).interaction_points.values()]
    p = np.asarray(T_bkg_m)[:3, 3]
    if not ips:
        return float(p[2])
    nearest = min(ips, key=lambda ip: float(np.hypot(*(p[:2] - ip[:2]))))
    return float(p[2] - nearest[2])


class _Timed(py_trees.behaviour.Behaviour):
    """A behaviour that starts something on the robot and succeeds once its end time passes."""

    def __init__(self, name: str, node: Node, index: int, ctx: ExecContext) -> None:
        super().__init__(name)
        self.node, self.index, self.ctx = node, index, ctx
        self.t_start = self.t_end = 0.0
        self.targets: tuple[TargetRecord, ...] = ()
        self.error: str | None = None

    def update(self) -> Status:
        if self.error is not None:
            self.feedback_message = self.error
            return Status.FAILURE
        return Status.SUCCESS if self.ctx.robot.time_s >= self.t_end - 1e-9 else Status.RUNNING

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            return
        node = self.node
        self.ctx.log.append(PlanStep(
            self.index, node.tag, getattr(node, "object", ""), getattr(node, "reference", None),
            getattr(node, "stiffness", None), self.t_start, self.ctx.robot.time_s, new_status.value,
            self.targets))

    def _record(self, tp: int, t: float, T_world: Array, reference: str) -> TargetRecord:
        T_bkg = invert(self.ctx.robot.world_pose(reference)) @ T_world
        return TargetRecord(tp, t, tuple(T_world.reshape(-1).tolist()), tuple(T_bkg.reshape(-1).tolist()),
                            surface_height(self.ctx.catalog, reference, T_bkg))


class GraspBehaviour(_Timed):
    def initialise(self) -> None:
        robot, params, node = self.ctx.robot, self.ctx.params, self.node
        assert isinstance(node, Grasp)
        self.t_start = robot.time_s
        self.error = None
        if node.action == "open":
            if robot.holding() != node.object:
                self.error = f"Grasp open on {node.object}, but the gripper holds {robot.holding() or 'nothing'}"
            robot.release()
            self.t_end = self.t_start + params.release_s
            return
        robot.grasp(node.object)
        if robot.holding() == node.object:
            self.ctx.grasped_at[node.object] = robot.commanded_pose()
        reference = self.ctx.lift_reference.get(self.index)
        if reference is None or not object_present(robot, reference):
            self.t_end = self.t_start
            return
        T_world_bkg = robot.world_pose(reference)
        spec = self.ctx.catalog.get(reference)
        centre = np.asarray(spec.interaction_points.get("center", (0.0, 0.0, 0.0)), float)
        T_world_tp0 = T_world_bkg @ make_pose(t=centre + (0.0, 0.0, params.lift_height_m))
        p0, q0 = robot.commanded_pose()
        target = (T_world_tp0[:3, 3], quat_from_matrix(T_world_tp0), params.lift_s)
        motion = Motion.through(self.t_start, p0, q0, [target], [0], self.index)
        robot.command(motion, params.grasp_stiffness_n_per_m)
        self.t_end = motion.t_end_s
        self.targets = (self._record(0, self.t_end, T_world_tp0, reference),)


class ExecTrajectoryBehaviour(_Timed):
    def initialise(self) -> None:
        robot, params, node = self.ctx.robot, self.ctx.params, self.node
        assert isinstance(node, ExecTrajectory)
        self.t_start = self.t_end = robot.time_s
        self.error = None
        if robot.holding() != node.object:
            self.error = f"ExecTrajectory moves {node.object}, but the gripper holds {robot.holding() or 'nothing'}"
            return
        if not object_present(robot, node.reference):
            self.error = f"the {node.reference} is not in the scene: cannot move the {node.object} relative to it"
            return
        T_world_bkg = robot.world_pose(node.reference)
        targets, records, t = [], [], self.t_start
        for i, w in enumerate(node.waypoints, start=1):
            assert isinstance(w.target, NumericPose)
            T_world = T_world_bkg @ w.target.matrix
            targets.append((T_world[:3, 3], quat_from_matrix(T_world), w.duration_s))
            t += w.duration_s
            records.append(self._record(i, t, T_world, node.reference))
            t += params.dwell_s
        p0, q0 = robot.commanded_pose()
        motion = Motion.through(self.t_start, p0, q0, targets, list(range(1, len(targets) + 1)), self.index,
                                params.dwell_s, params.hold_s)
        robot.command(motion, STIFFNESS_N_PER_M[node.stiffness])
        self.t_end = motion.t_end_s
        self.targets = tuple(records)


class PlaceBehaviour(_Timed):
    def initialise(self) -> None:
        robot, params, node = self.ctx.robot, self.ctx.params, self.node
        assert isinstance(node, Place)
        self.t_start = self.t_end = robot.time_s
        self.error, self.released = None, False
        self.p_place = np.zeros(3)
        if robot.holding() != node.object:
            self.error = f"Place {node.object}, but the gripper holds {robot.holding() or 'nothing'}"
            return
        start = self.ctx.grasped_at.get(node.object)
        if start is None:
            self.error = f"Place {node.object}: the plan never grasped it, so it has no place to go back to"
            return
        p_start, q = start
        where = "table" if node.back_to_start else node.reference
        if node.back_to_start:
            self.p_place = np.asarray(p_start, float)
        else:
            if not object_present(robot, node.reference):
                self.error = f"the {node.reference} is not in the scene: cannot put the {node.object} on it"
                return
            assert node.ip is not None
            ip = self.ctx.catalog.ip_position(node.reference, node.ip)
            p_ip = (robot.world_pose(node.reference) @ np.append(ip, 1.0))[:3]
            self.p_place = p_ip + (0.0, 0.0, float(p_start[2]))
        up = np.array([0.0, 0.0, params.lift_height_m])
        p0, q0 = robot.commanded_pose()
        lift_to = max(float(p0[2]), float(self.p_place[2] + up[2]))  # straight up first, off any surface
        targets = [(np.array([p0[0], p0[1], lift_to]), q0, params.lift_s),
                   (self.p_place + up, q, params.lift_s),
                   (self.p_place + (0.0, 0.0, PLACE_CLEARANCE_M), q, params.lift_s)]
        motion = Motion.through(self.t_start, p0, q0, targets, [1, 2, 3], self.index)
        robot.command(motion, params.grasp_stiffness_n_per_m)
        self.t_end = motion.t_end_s
        if object_present(robot, where):
            records = []
            for k, (p, qk, _) in enumerate(targets, start=1):
                T = make_pose(t=p)
                T[:3, :3] = matrix_from_quat(qk)
                records.append(self._record(k, self.t_start + k * params.lift_s, T, where))
            self.targets = tuple(records)

    def update(self) -> Status:
        robot, node = self.ctx.robot, self.node
        assert isinstance(node, Place)
        if self.error is not None:
            self.feedback_message = self.error
            return Status.FAILURE
        if robot.time_s < self.t_end - 1e-9:
            return Status.RUNNING
        if not self.released:
            robot.release()
            self.released = True
            self.t_end = robot.time_s + self.ctx.params.release_s
            return Status.RUNNING
        if isinstance(robot, ObjectPoses):
            p = np.asarray(robot.object_pose(node.object))[:3, 3]
            off_xy = float(np.hypot(*(p[:2] - self.p_place[:2])))
            off_z = float(p[2] - self.p_place[2])
            if off_xy > PLACE_TOLERANCE_XY_M or abs(off_z) > PLACE_TOLERANCE_Z_M:
                where = "where it was taken from" if node.back_to_start else f"at the {node.ip} of the {node.reference}"
                self.feedback_message = (f"the {node.object} does not rest {where}: {100 * off_xy:.1f} cm beside "
                                         f"and {100 * off_z:+.1f} cm above its place")
                return Status.FAILURE
        return Status.SUCCESS


class ConditionBehaviour(py_trees.behaviour.Behaviour):
    """ObjectPresent / Holding: checked against the robot's state at each tick, logged when it fails."""

    def __init__(self, name: str, node: ObjectPresent | Holding, index: int, ctx: ExecContext) -> None:
        super().__init__(name)
        self.node, self.index, self.ctx = node, index, ctx

    def update(self) -> Status:
        robot, obj = self.ctx.robot, self.node.object
        if isinstance(self.node, ObjectPresent):
            ok = object_present(robot, obj)
            why = f"ObjectPresent {obj} failed: the {obj} is not in the scene"
        else:
            ok = robot.holding() == obj
            why = f"Holding {obj} failed: the gripper holds {robot.holding() or 'nothing'}"
        self.feedback_message = "" if ok else why
        return Status.SUCCESS if ok else Status.FAILURE

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID:
            return
        t = self.ctx.robot.time_s
        self.ctx.log.append(PlanStep(self.index, self.node.tag, self.node.object, None, None, t, t,
                                     new_status.value, ()))


def _place(node: Node, index: int, children: list[py_trees.behaviour.Behaviour],
           ctx: ExecContext) -> py_trees.behaviour.Behaviour:
    assert isinstance(node, Place)
    return PlaceBehaviour(f"{index}:Place {node.object} -> {node.reference} {node.ip or ''}".rstrip(), node, index, ctx)


def _condition(node: Node, index: int, children: list[py_trees.behaviour.Behaviour],
               ctx: ExecContext) -> py_trees.behaviour.Behaviour:
    assert isinstance(node, (ObjectPresent, Holding))
    return ConditionBehaviour(f"{index}:{node.tag} {node.object}", node, index, ctx)


def _fallback(node: Node, index: int, children: list[py_trees.behaviour.Behaviour],
              ctx: ExecContext) -> py_trees.behaviour.Behaviour:
    assert isinstance(node, Fallback | ReactiveFallback)
    reactive = isinstance(node, ReactiveFallback)
    return py_trees.composites.Selector(node.name or f"{index}:{node.tag}", memory=not reactive, children=children)


class RepeatBehaviour(py_trees.decorators.Repeat):
    """BT.CPP's Repeat: the child is re-entered in the tick its previous cycle succeeded in."""

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        if self.status != Status.RUNNING:
            self.initialise()
        while True:
            yield from self.decorated.tick()
            if self.decorated.status != Status.SUCCESS or self.success + 1 >= self.num_success:
                break
            self.success += 1  # this cycle is done: start the next one now
        new_status = self.update()
        if new_status != Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self


def _repeat(node: Node, index: int, children: list[py_trees.behaviour.Behaviour],
            ctx: ExecContext) -> py_trees.behaviour.Behaviour:
    assert isinstance(node, Repeat) and len(children) == 1
    return RepeatBehaviour(node.name or f"{index}:Repeat x{node.num_cycles}", children[0], node.num_cycles)


def _sequence(node: Node, index: int, children: list[py_trees.behaviour.Behaviour],
              ctx: ExecContext) -> py_trees.behaviour.Behaviour:
    assert isinstance(node, Sequence)
    return py_trees.composites.Sequence(node.name or f"{index}:Sequence", memory=True, children=children)


def _grasp(node: Node, index: int, children: list[py_trees.behaviour.Behaviour],
           ctx: ExecContext) -> py_trees.behaviour.Behaviour:
    assert isinstance(node, Grasp)
    return GraspBehaviour(f"{index}:Grasp {node.action} {node.object}", node, index, ctx)


def _trajectory(node: Node, index: int, children: list[py_trees.behaviour.Behaviour],
                ctx: ExecContext) -> py_trees.behaviour.Behaviour:
    assert isinstance(node, ExecTrajectory)
    if node.is_semantic:
        raise SimError(f"ExecTrajectory of {node.object} has semantic target poses; decode the plan first")
    return ExecTrajectoryBehaviour(f"{index}:ExecTrajectory {node.object} -> {node.reference}", node, index, ctx)


BEHAVIOURS: Mapping[str, BehaviourFactory] = MappingProxyType(
    {"Sequence": _sequence, "Fallback": _fallback, "ReactiveFallback": _fallback, "Repeat": _repeat,
     "Grasp": _grasp, "ExecTrajectory": _trajectory, "Place": _place, "ObjectPresent": _condition,
     "Holding": _condition})
"""The behaviour factory of each node tag."""


def build_tree(plan: BehaviorTree, ctx: ExecContext,
               behaviours: Mapping[str, BehaviourFactory] = BEHAVIOURS) -> py_trees.behaviour.Behaviour:
    """The py_trees tree of ``plan``; node indices are depth-first positions (``plan.walk()``)."""
    order = [path for path, _ in plan.walk()]
    index = {path: i for i, path in enumerate(order)}
    nodes = [n for _, n in plan.walk()]
    for i, n in enumerate(nodes):  # TP0 of a grasp: above the next trajectory's o_bkg
        if isinstance(n, Grasp) and n.action == "close":
            nxt = next((m for m in nodes[i + 1:] if isinstance(m, ExecTrajectory) and m.object == n.object), None)
            if nxt is not None:
                ctx.lift_reference[i] = nxt.reference

    def build(path: tuple[int, ...], node: Node) -> py_trees.behaviour.Behaviour:
        children = [build((*path, k), c) for k, c in enumerate(node.children)]
        factory = behaviours.get(node.tag)
        if factory is None:
            raise SimError(f"the twin cannot execute node type '{node.tag}'; known: {', '.join(behaviours)}")
        return factory(node, index[path], children, ctx)

    return build((), plan.root)


def execute(plan: BehaviorTree, robot: Robot, catalog: Catalog, params: SimParams = SimParams(),
            behaviours: Mapping[str, BehaviourFactory] = BEHAVIOURS) -> tuple[tuple[PlanStep, ...], bool, str | None]:
    """Tick ``plan`` every ``params.tick_s`` until it succeeds or fails; returns the executed steps,
    success, and why not. Ticks that cannot change anything (every running leaf only waits for its
    end time) are skipped; a robot that is :class:`IdleTicksAtOnce` is stepped through them in
    one call, any other robot tick by tick."""
    ctx = ExecContext(robot, catalog, params)
    root = build_tree(plan, ctx, behaviours)
    root.setup_with_descendants()
    failure: str | None = None
    # in a tree of memory Sequences and timed actions only, while every running action just waits
    # for its end time, a tick changes nothing: those ticks are skipped
    timed_only = all(type(b) in _TIMED or (type(b) is py_trees.composites.Sequence and b.memory)
                     for b in root.iterate())
    wait_until = -np.inf
    at_once = isinstance(robot, IdleTicksAtOnce) and robot.idle_ticks_at_once
    while True:
        if robot.time_s >= wait_until:
            root.tick_once()
            if root.status == Status.SUCCESS:
                break
            if root.status == Status.FAILURE:
                failed = [b for b in root.iterate() if b.status == Status.FAILURE and not b.children]
                failure = failed[0].feedback_message if failed else "the plan failed"
                break
            wait_until = _idle_until(root) if timed_only else -np.inf
        if robot.time_s > params.max_duration_s:
            failure = f"the plan did not finish within {params.max_duration_s:g} s"
            root.stop(Status.INVALID)
            break
        ticks = 1
        if at_once and wait_until > robot.time_s:  # the ticks before wait_until change nothing
            until = min(wait_until, params.max_duration_s)
            ticks = max(1, math.floor((until - robot.time_s) / params.tick_s))
        try:
            robot.step(ticks * params.tick_s)
        except TwinHaltedError as exc:  # a budget spent or diverged physics: the run ends, with why
            failure = str(exc)
            root.stop(Status.INVALID)
            break
    return tuple(sorted(ctx.log, key=lambda s: s.t_start_s)), failure is None, failure


_TIMED = (GraspBehaviour, ExecTrajectoryBehaviour)


def _idle_until(root: py_trees.behaviour.Behaviour) -> float:
    """The time [s] before which ticking ``root`` changes nothing: every running leaf is a timed
    behaviour that succeeds at its end time (-inf when some leaf may do anything else)."""
    running = [b for b in root.iterate() if b.status == Status.RUNNING and not b.children]
    if not running or not all(isinstance(b, _TIMED) and b.error is None for b in running):
        return -np.inf
    return min(b.t_end for b in running) - 1e-9  # type: ignore[attr-defined]


__all__ = ["BEHAVIOURS", "PLACE_CLEARANCE_M", "PLACE_TOLERANCE_XY_M", "PLACE_TOLERANCE_Z_M", "BehaviourFactory",
           "ExecContext", "IdleTicksAtOnce", "ObjectPoses", "Presence", "RepeatBehaviour", "build_tree", "execute",
           "object_present", "surface_height"]
