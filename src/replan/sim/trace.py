"""What an execution measured: time series (numpy arrays) and the plan steps that produced them.

Free of MuJoCo objects, so the evaluation, the web UI and the plots can use a trace from the twin
or from a real robot alike. Frames: every pose is the TCP (o_m's reference point) in the WORLD
frame; ``T_world_static`` gives the static objects' poses to express it in an o_bkg's frame.
Quaternions are (w, x, y, z). Saved and loaded as ``.npz`` (:meth:`save`, :meth:`load`).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from replan.geometry import Array

from .errors import SimError

BoolArray = NDArray[np.bool_]
IntArray = NDArray[np.int_]


@dataclass(frozen=True)
class TargetRecord:
    """One target pose as executed: TP number (0 = the lift after a grasp), when it was reached,
    the TCP pose in the world and in o_bkg's frame, and its height above o_bkg's surface [m]."""

    tp_index: int
    t_reach_s: float
    T_world_tcp: tuple[float, ...]
    T_bkg_tcp: tuple[float, ...]
    height_m: float

    def world(self) -> Array:
        return np.asarray(self.T_world_tcp, dtype=float).reshape(4, 4)


@dataclass(frozen=True)
class HeldObject:
    """A manipulated object of the run: its bottom face relative to its TCP, in its own axes
    (x_min, x_max, y_min, y_max) [m], and whether it carries liquid (a jug: any contact of it is
    a collision, and it wipes nothing)."""

    name: str
    footprint_m: tuple[float, float, float, float]
    pours: bool


@dataclass(frozen=True)
class PlanStep:
    """One executed node of the plan (depth-first index ``node_index``)."""

    node_index: int
    tag: str
    object: str
    reference: str | None
    stiffness: str | None
    t_start_s: float
    t_end_s: float
    status: str
    targets: tuple[TargetRecord, ...] = ()


_ARRAYS = (
    "t_s", "node", "tp", "grasped", "p_des", "q_des", "p_act", "q_act", "force_n", "gap_m",
    "jug_ml", "received_ml", "spilled_ml", "overflow_ml",
)


@dataclass(frozen=True, eq=False)
class ExecutionTrace:
    """Sampled measurements of one execution.

    Per sample (N of them): ``t_s``; ``node`` and ``tp`` (plan node and TP in progress, -1 none);
    ``grasped`` (whether o_m is held); desired ``p_des``/``q_des`` (NaN when nothing is commanded)
    and actual ``p_act``/``q_act`` TCP pose; per static object k (K of them, ``objects``):
    ``force_n[:, k]`` the normal contact force between o_m and k [N] and ``gap_m[:, k]`` their
    distance (inf beyond 2 mm, negative when penetrating). Liquid, cumulative [ml]: in the jug,
    ``received_ml[:, k]`` in container k, ``spilled_ml`` beside the containers, ``overflow_ml``
    out of full containers.
    """

    t_s: Array
    node: IntArray
    tp: IntArray
    grasped: BoolArray
    p_des: Array
    q_des: Array
    p_act: Array
    q_act: Array
    force_n: Array
    gap_m: Array
    jug_ml: Array
    received_ml: Array
    spilled_ml: Array
    overflow_ml: Array
    objects: tuple[str, ...]
    T_world_static: Array
    static_sizes_m: Array
    capacity_ml: Array
    om: str
    om_footprint_m: tuple[float, float, float, float]
    """o_m's bottom face relative to the TCP, in o_m's axes: (x_min, x_max, y_min, y_max) [m]."""
    pours: bool
    """Whether o_m carries liquid (a jug): then any contact of o_m is a collision."""
    steps: tuple[PlanStep, ...]
    completed: bool
    failure: str | None = None
    held_objects: tuple[HeldObject, ...] = ()
    """Every manipulated object of the run (a plan with several Interaction Units moves several);
    empty in a trace that only knows ``om``, whose footprint and ``pours`` then stand for all."""

    def _held(self, obj: str | None) -> HeldObject | None:
        name = obj or self.om
        return next((h for h in self.held_objects if h.name == name), None)

    def footprint_of(self, obj: str | None = None) -> tuple[float, float, float, float]:
        """The footprint of manipulated object ``obj`` (None: ``om``), see :class:`HeldObject`."""
        h = self._held(obj)
        return self.om_footprint_m if h is None else h.footprint_m

    def object_pours(self, obj: str | None = None) -> bool:
        """Whether manipulated object ``obj`` (None: ``om``) carries liquid."""
        h = self._held(obj)
        return self.pours if h is None else h.pours

    @property
    def duration_s(self) -> float:
        return float(self.t_s[-1]) if len(self.t_s) else 0.0

    def index_of(self, obj: str) -> int:
        try:
            return self.objects.index(obj)
        except ValueError:
            raise SimError(f"'{obj}' is not in this trace; objects: {', '.join(self.objects)}") from None

    def T_world(self, obj: str) -> Array:
        return np.asarray(self.T_world_static[self.index_of(obj)])

    def save(self, path: str | Path) -> Path:
        meta = {
            "objects": list(self.objects), "om": self.om, "om_footprint_m": list(self.om_footprint_m),
            "pours": self.pours, "completed": self.completed, "failure": self.failure,
            "steps": [asdict(s) for s in self.steps],
            "held_objects": [asdict(h) for h in self.held_objects],
        }
        arrays = {name: getattr(self, name) for name in _ARRAYS}
        p = Path(path)
        np.savez_compressed(p, meta=np.array(json.dumps(meta)), T_world_static=self.T_world_static,
                            static_sizes_m=self.static_sizes_m, capacity_ml=self.capacity_ml, **arrays)
        return p

    @classmethod
    def load(cls, path: str | Path) -> ExecutionTrace:
        with np.load(Path(path), allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            arrays = {name: z[name] for name in (*_ARRAYS, "T_world_static", "static_sizes_m", "capacity_ml")}
        steps = tuple(
            PlanStep(**{**s, "targets": tuple(
                TargetRecord(**{**t, "T_world_tcp": tuple(t["T_world_tcp"]), "T_bkg_tcp": tuple(t["T_bkg_tcp"])})
                for t in s["targets"])})
            for s in meta["steps"]
        )
        held = tuple(HeldObject(h["name"], tuple(h["footprint_m"]), bool(h["pours"]))
                     for h in meta.get("held_objects", ()))
        return cls(objects=tuple(meta["objects"]), om=meta["om"], om_footprint_m=tuple(meta["om_footprint_m"]),
                   pours=meta["pours"], steps=steps, completed=meta["completed"], failure=meta["failure"],
                   held_objects=held, **arrays)


TRACE_FIELDS = tuple(f.name for f in fields(ExecutionTrace))

__all__ = ["TRACE_FIELDS", "BoolArray", "ExecutionTrace", "HeldObject", "IntArray", "PlanStep", "TargetRecord"]
