"""The Plan Synthesizer: SemBT_N -> exeBT_N (paper section II-B.3, DESIGN.md section 6).

A target pose of SemBT_N that corresponds to one of SemBT_0 (same node, aligned in order by
IP name) is decoded component by component against the vision pose: unchanged components keep
the vision numbers exactly; a changed or new component is computed from the label (IP -> x, y;
vertical -> z_IP + z_above / z_below / eps_z; rotation -> the source Euler angles with the
label's axis set to its angle). Beyond the paper: a new TP whose label is exactly that of a
vision TP of the same node takes that TP's numbers (the paper's tilt-back TP4 "coinciding with
TP1"), so repeating a demonstrated step repeats what was demonstrated. A node that is an exact
copy of an earlier one (a retry branch of a Fallback) decodes to the same numbers and does not
take the next vision node's place; nodes inside Repeat or Fallback decode like any other.
"""

from __future__ import annotations

import difflib
from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from replan.bt import AXES, BehaviorTree, ExecTrajectory, NumericPose, SemanticLabel, Waypoint
from replan.catalog import Catalog
from replan.errors import PlanError
from replan.geometry import Array, euler_of, pose_from_euler

from .clearance import depth_over
from .encoder import EncoderParams, encode


@dataclass(frozen=True)
class DecoderParams:
    """Offsets of computed target poses above the IP (the paper's values by default)."""

    z_above_m: float = 0.15
    z_below_m: float = -0.15
    eps_z_m: float = 0.0
    clearance_m: float = 0.03
    """A computed or changed "above" pose keeps the held body's lowest point this far over the IP
    (``replan.semantic.clearance``: a jug held at its spout reaches 18 cm below it)."""

    def offset(self, vertical: str) -> float:
        return {"above": self.z_above_m, "below": self.z_below_m, "touching": self.eps_z_m}[vertical]


def align(labels_n: list[SemanticLabel], labels_0: list[SemanticLabel]) -> list[int | None]:
    """For each TP of SemBT_N, the index of its corresponding vision TP, or None.

    Alignment is in order by IP name (``difflib``); inside a replaced block the TPs are paired
    by position, so "step 4 should be the bottom-left corner" still keeps step 4's other numbers.
    A TP left unpaired whose label equals a vision TP's label reuses that TP (see ``decode``).
    """
    ips_n, ips_0 = [l.ip for l in labels_n], [l.ip for l in labels_0]
    if ips_n == ips_0:  # what SequenceMatcher finds, in linear rather than quadratic time
        return list(range(len(ips_n)))
    out: list[int | None] = [None] * len(labels_n)
    sm = difflib.SequenceMatcher(None, ips_n, ips_0, autojunk=False)
    for tag, i1, i2, j1, j2 in sm.get_opcodes():
        if tag in ("equal", "replace"):
            for k in range(min(i2 - i1, j2 - j1)):
                out[i1 + k] = j1 + k
    return out


def decode_pose(
    label: SemanticLabel,
    ip_xyz: Array,
    vision: tuple[SemanticLabel, Array, Array] | None,
    source_T: Array | None,
    params: DecoderParams = DecoderParams(),
) -> Array:
    """One numeric pose. ``vision`` = (vision label, its T, its IP position) when it corresponds."""
    if vision is not None:
        v_label, T_v, v_ip = vision
        T = T_v.copy()
        if label.ip != v_label.ip:
            T[0, 3], T[1, 3] = ip_xyz[0], ip_xyz[1]
            if label.vertical == v_label.vertical:
                T[2, 3] = ip_xyz[2] + (T_v[2, 3] - v_ip[2])
        if label.vertical != v_label.vertical:
            T[2, 3] = ip_xyz[2] + params.offset(label.vertical)
        if (label.axis, label.angle_deg) != (v_label.axis, v_label.angle_deg):
            e = euler_of(T_v)
            e[AXES.index(label.axis)] = np.radians(label.angle_deg)
            T[:3, :3] = pose_from_euler(e, (0.0, 0.0, 0.0))[:3, :3]
        return T
    e = np.zeros(3) if source_T is None else euler_of(source_T)
    e[AXES.index(label.axis)] = np.radians(label.angle_deg)
    t = (ip_xyz[0], ip_xyz[1], ip_xyz[2] + params.offset(label.vertical))
    return pose_from_euler(e, t)


def decode(
    semantic: BehaviorTree,
    vision_exe: BehaviorTree | None,
    catalog: Catalog,
    *,
    vision_sem: BehaviorTree | None = None,
    encoder_params: EncoderParams = EncoderParams(),
    params: DecoderParams = DecoderParams(),
) -> BehaviorTree:
    """exeBT_N from SemBT_N and the vision plan exeBT_0 (None: compute every pose)."""
    vision_nodes: dict[tuple[str, str], list[tuple[ExecTrajectory, ExecTrajectory]]] = defaultdict(list)
    if vision_exe is not None:
        if not vision_exe.is_numeric:
            raise PlanError("the vision plan must be an exeBT (numeric target poses)")
        vsem = vision_sem if vision_sem is not None else encode(vision_exe, catalog, encoder_params)
        for (_, exe_node), (_, sem_node) in zip(vision_exe.trajectories(), vsem.trajectories(), strict=True):
            vision_nodes[(exe_node.object, exe_node.reference)].append((exe_node, sem_node))
    seen: dict[tuple[str, str], int] = defaultdict(int)
    done: dict[ExecTrajectory, ExecTrajectory] = {}
    out = semantic
    for path, node in semantic.trajectories():
        if node in done:  # a copy (the retry branch of a Fallback): the same numbers, no vision rank used
            out = out.replace_at(path, done[node])
            continue
        key = (node.object, node.reference)
        k = seen[key]
        seen[key] += 1
        match = vision_nodes[key][k] if k < len(vision_nodes[key]) else None
        done[node] = _decode_node(node, match, catalog, params)
        out = out.replace_at(path, done[node])
    return out


def _decode_node(
    node: ExecTrajectory,
    match: tuple[ExecTrajectory, ExecTrajectory] | None,
    catalog: Catalog,
    params: DecoderParams,
) -> ExecTrajectory:
    labels: list[SemanticLabel] = []
    for i, w in enumerate(node.waypoints, start=1):
        if not isinstance(w.target, SemanticLabel):
            raise PlanError(f"target-pose_{i} of {node.object} is numeric; expected a semantic label")
        labels.append(w.target)
    if match is not None:
        v_exe, v_sem = match
        v_labels = [w.target for w in v_sem.waypoints]
        v_T = [w.target.matrix for w in v_exe.waypoints if isinstance(w.target, NumericPose)]
        pairs = align(labels, v_labels)  # type: ignore[arg-type]
    else:
        v_labels, v_T, pairs = [], [], [None] * len(labels)
    first: dict[SemanticLabel, int] = {}
    for j0, v_label in enumerate(v_labels):
        first.setdefault(v_label, j0)  # type: ignore[arg-type]
    decoded: list[Waypoint] = []
    prev_T: Array | None = None
    for label, w, j in zip(labels, node.waypoints, pairs, strict=True):
        ip_xyz = catalog.ip_position(node.reference, label.ip)
        vision = None
        if j is None and label in first:
            j = first[label]  # the same semantic pose as a vision TP: reuse its numbers
        if j is not None:
            v_label = v_labels[j]
            assert isinstance(v_label, SemanticLabel)
            vision = (v_label, v_T[j], catalog.ip_position(node.reference, v_label.ip))
        T = decode_pose(label, ip_xyz, vision, prev_T, params)
        if label.vertical == "above" and (vision is None or label != vision[0]):
            T[2, 3] = max(T[2, 3], ip_xyz[2] + depth_over(catalog, node.object, node.reference, T) + params.clearance_m)
        decoded.append(Waypoint(NumericPose.from_matrix(T), w.duration_s))
        prev_T = T
    return node.with_waypoints(tuple(decoded))


__all__ = ["DecoderParams", "align", "decode", "decode_pose"]
