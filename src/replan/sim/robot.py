"""The robot interface the executor drives: the twin is one implementation, a real arm another.

The executor only ever calls these methods. A real robot implements them on top of its own
Cartesian impedance controller (see docs/twin.md: a ROS 2 ``ros2_control`` Cartesian controller
taking a pose and a stiffness, or a vendor SDK such as libfranka's impedance example):
``command`` streams the motion's pose at the controller's rate, ``step`` waits for wall-clock time.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from replan.geometry import Array

from .controller import CartesianState
from .motion import Motion


@runtime_checkable
class Robot(Protocol):
    """A robot under Cartesian impedance control that can hold one object at a time."""

    @property
    def time_s(self) -> float:
        """Time since the start of the execution [s]."""

    def state(self) -> CartesianState:
        """The measured pose and velocity of the tool centre point (the held object's reference
        point) in the world frame."""

    def command(self, motion: Motion, stiffness_n_per_m: float) -> None:
        """Follow ``motion`` (a time-parameterised TCP pose in the world) with this stiffness."""

    def commanded_pose(self) -> tuple[Array, Array]:
        """The TCP pose commanded now: position [m] and quaternion (w, x, y, z)."""

    def grasp(self, obj: str) -> None:
        """Close the gripper on ``obj``; from now on the TCP is ``obj``'s reference point."""

    def release(self) -> None:
        """Open the gripper."""

    def holding(self) -> str | None:
        """The object in the gripper, if any."""

    def world_pose(self, obj: str) -> Array:
        """The 4x4 pose of a background object in the world (perception on a real robot)."""

    def step(self, duration_s: float) -> None:
        """Let ``duration_s`` of time pass (simulate it, or wait for it on hardware)."""


__all__ = ["Robot"]
