"""The ground truth of a synthetic demonstration: key instants, target poses, labels."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from replan.bt import BehaviorTree, ExecTrajectory, Grasp, Node, NumericPose, Sequence, Waypoint
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.geometry import Array, invert, make_pose
from replan.segmentation.distance import oo_distance, window_mean
from replan.segmentation.params import SegmentationParams
from replan.semantic import encode

from .trajectory import DemoMotion


@dataclass(frozen=True)
class TrueKeyInstant:
    frame: int
    time_s: float
    kind: str
    T_bkg_m: Array
    dz_error_m: float
    """The vertical error the perception-error model puts on o_m here [m]."""


@dataclass(frozen=True)
class GroundTruth:
    """What a perfect pipeline should find in a demo (poses are in ``truth.npz``)."""

    task: str
    seed: int
    fps: float
    n_frames: int
    o_m: str
    o_bkg: str
    grasp_frame: int
    release_frame: int | None
    key_instants: tuple[TrueKeyInstant, ...]
    errors: dict[str, Any]

    def plan(self, perceived: bool = False) -> BehaviorTree:
        """The true exeBT (or, with ``perceived``, the one the error model should produce)."""
        t_prev = self.grasp_frame / self.fps
        wps = []
        for k in self.key_instants:
            T = k.T_bkg_m.copy()
            if perceived:
                T[2, 3] += k.dz_error_m
            wps.append(Waypoint(NumericPose.from_matrix(T), max(round(k.time_s - t_prev, 2), 0.1)))
            t_prev = k.time_s
        nodes: list[Node] = [Grasp(self.o_m, "close"), ExecTrajectory(self.o_m, self.o_bkg, "medium", tuple(wps))]
        if self.release_frame is not None:
            nodes.append(Grasp(self.o_m, "open"))
        return BehaviorTree(Sequence(children=tuple(nodes)))

    def labels(self, catalog: Catalog, perceived: bool = False) -> list[str]:
        sem = encode(self.plan(perceived), catalog)
        return [str(w.target) for _, n in sem.trajectories() for w in n.waypoints]

    def to_dict(self, catalog: Catalog) -> dict[str, Any]:
        return {
            "format": "replan-demo-truth", "version": 1, "task": self.task, "seed": self.seed,
            "fps": self.fps, "n_frames": self.n_frames, "o_m": self.o_m, "o_bkg": self.o_bkg,
            "grasp_frame": self.grasp_frame, "release_frame": self.release_frame,
            "key_instants": [
                {"frame": k.frame, "time_s": k.time_s, "kind": k.kind, "dz_error_m": k.dz_error_m,
                 "T_bkg_m": [float(v) for v in k.T_bkg_m.reshape(-1)]} for k in self.key_instants
            ],
            "labels_true": self.labels(catalog),
            "labels_perceived": self.labels(catalog, perceived=True),
            "error_model": self.errors,
        }

    def save(self, path: str | Path, catalog: Catalog) -> Path:
        p = Path(path)
        p.write_text(json.dumps(self.to_dict(catalog), indent=2), encoding="utf-8")
        return p

    @classmethod
    def load(cls, path: str | Path) -> GroundTruth:
        try:
            d = json.loads(Path(path).read_text("utf-8"))
            keys = tuple(TrueKeyInstant(int(k["frame"]), float(k["time_s"]), str(k["kind"]),
                                        np.asarray(k["T_bkg_m"], dtype=float).reshape(4, 4),
                                        float(k["dz_error_m"])) for k in d["key_instants"])
            return cls(str(d["task"]), int(d["seed"]), float(d["fps"]), int(d["n_frames"]), str(d["o_m"]),
                       str(d["o_bkg"]), int(d["grasp_frame"]),
                       None if d["release_frame"] is None else int(d["release_frame"]), keys,
                       dict(d["error_model"]))
        except (OSError, KeyError, TypeError, ValueError) as exc:
            raise ReplanError(f"cannot read demo ground truth {path}: {exc!r}") from exc


def ground_truth(motion: DemoMotion, catalog: Catalog, seed: int, errors: dict[str, Any],
                 params: SegmentationParams = SegmentationParams()) -> GroundTruth:
    """The truth of a demo: the approach instant by the paper's distance rule on the true poses,
    then the centre of each scripted key pause; target poses from the true poses there."""
    s = motion.script
    fps = 1.0 / float(motion.timestamps_s[1] - motion.timestamps_s[0])
    T_m, T_bkg = motion.poses[s.o_m], motion.poses[s.o_bkg]
    d = window_mean(oo_distance(T_m, T_bkg, catalog.get(s.o_m), catalog.get(s.o_bkg)), params.window)
    after = np.flatnonzero(d[motion.grasp_frame:] < params.d_th_oo_m)
    if len(after) == 0:
        raise ReplanError(f"demo script error: {s.o_m} never comes within {params.d_th_oo_m} m of {s.o_bkg}")
    approach = motion.grasp_frame + int(after[0])
    T_body_ref = make_pose(t=catalog.get(s.o_m).reference_point_m)
    scale = float(errors.get("vertical_error_scale", 1.0)) if errors.get("enabled") else 0.0

    def key(frame: int, kind: str) -> TrueKeyInstant:
        return TrueKeyInstant(frame, frame / fps, kind, invert(T_bkg[frame]) @ T_m[frame] @ T_body_ref,
                              scale * float(motion.dz_error_m[frame]))

    keys = (key(approach, "approach"), *(key(k, "mi-minimum") for k in motion.key_frames))
    return GroundTruth(s.task, seed, fps, len(motion.timestamps_s), s.o_m, s.o_bkg, motion.grasp_frame,
                       motion.release_frame, keys, errors)
