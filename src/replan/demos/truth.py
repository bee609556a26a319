"""The ground truth of a synthetic demonstration: key instants, target poses, labels.

Everything here comes from the demo's own script (:mod:`replan.demos.script`) and the motion
built from it: the key instants are the scripted pauses (the approach: the scripted descent onto
the approach pose and its pause), the target poses are the scripted key poses, the labels are
the ones written by hand in the script. Nothing is computed with replan's segmentation or Plan
Explainer, so tests that compare the pipeline with this truth check the code against an
independent source.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from replan.bt import (
    BehaviorTree,
    ExecTrajectory,
    Grasp,
    Node,
    NumericPose,
    Place,
    SemanticLabel,
    Sequence,
    Waypoint,
)
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.geometry import Array

from .trajectory import DemoMotion


@dataclass(frozen=True)
class TrueKeyInstant:
    """A scripted key instant: ``frame`` is where it happens, ``span`` the (first, last) frame of
    the scripted event (a pause; for the approach, the descent and its pause), ``T_bkg_m`` the
    scripted pose of o_m's reference point in o_bkg's frame."""

    frame: int
    time_s: float
    kind: str
    T_bkg_m: Array
    dz_error_m: float
    """The vertical error the perception-error model puts on o_m here [m]."""
    span: tuple[int, int]
    label: SemanticLabel
    """The scripted label of the pose."""
    label_perceived: SemanticLabel | None
    """The label the error model makes it look like; None when the model's scale is not the
    script's (the script states the perceived labels of the default error model only)."""


@dataclass(frozen=True)
class TruePlace:
    """The scripted place step of a unit: where the hand sets o_m down before letting go.

    ``reference`` is ``"start"`` (back where it was taken from) or the object whose interaction
    point ``ip`` o_m's reference point is set down over; ``frame`` is where o_m arrives there."""

    reference: str
    ip: str | None
    frame: int
    time_s: float


@dataclass(frozen=True)
class TrueUnit:
    """One scripted Interaction Unit: the hand grasps ``o_m`` at ``grasp_frame``, moves it
    relative to ``o_bkg`` through the key instants, and lets go at ``release_frame`` (None: it
    keeps holding it), after setting it down at ``place`` (None: no place step)."""

    o_m: str
    o_bkg: str
    grasp_frame: int
    release_frame: int | None
    key_instants: tuple[TrueKeyInstant, ...]
    place: TruePlace | None


@dataclass(frozen=True)
class GroundTruth:
    """What a perfect pipeline should find in a demo (poses are in ``truth.npz``).

    ``units``: the scripted Interaction Units in order. ``o_m``, ``o_bkg``, ``grasp_frame``,
    ``release_frame`` and ``place`` are the first unit's (a single-unit demo's own);
    ``key_instants``, ``plan`` and ``labels`` cover every unit in order."""

    task: str
    seed: int
    fps: float
    n_frames: int
    units: tuple[TrueUnit, ...]
    errors: dict[str, Any]

    def __post_init__(self) -> None:
        if not self.units:
            raise ReplanError("a demo's ground truth needs at least one unit")

    @property
    def o_m(self) -> str:
        return self.units[0].o_m

    @property
    def o_bkg(self) -> str:
        return self.units[0].o_bkg

    @property
    def grasp_frame(self) -> int:
        return self.units[0].grasp_frame

    @property
    def release_frame(self) -> int | None:
        return self.units[0].release_frame

    @property
    def place(self) -> TruePlace | None:
        """The first unit's scripted place step, None for a plain release or no release."""
        return self.units[0].place

    @property
    def key_instants(self) -> tuple[TrueKeyInstant, ...]:
        return tuple(k for u in self.units for k in u.key_instants)

    def plan(self, perceived: bool = False) -> BehaviorTree:
        """The true exeBT (or, with ``perceived``, the one the error model should produce): per
        unit, Grasp close, one ExecTrajectory, then Place or Grasp open."""
        nodes: list[Node] = []
        for u in self.units:
            t_prev = u.grasp_frame / self.fps
            wps = []
            for k in u.key_instants:
                T = k.T_bkg_m.copy()
                if perceived:
                    T[2, 3] += k.dz_error_m
                wps.append(Waypoint(NumericPose.from_matrix(T), max(round(k.time_s - t_prev, 2), 0.1)))
                t_prev = k.time_s
            nodes += [Grasp(u.o_m, "close"), ExecTrajectory(u.o_m, u.o_bkg, "medium", tuple(wps))]
            if u.place is not None:
                nodes.append(Place(u.o_m, u.place.reference, u.place.ip))
            elif u.release_frame is not None:
                nodes.append(Grasp(u.o_m, "open"))
        return BehaviorTree(Sequence(children=tuple(nodes)))

    def labels(self, catalog: Catalog | None = None, perceived: bool = False) -> list[str]:
        """The scripted labels of the target poses (``perceived``: as the error model shows them).

        ``catalog`` is accepted for compatibility and not used: the labels are the script's."""
        del catalog
        out = []
        for k in self.key_instants:
            lab = k.label_perceived if perceived else k.label
            if lab is None:
                raise ReplanError("the perceived labels of this demo are unknown: its error model "
                                  "scales the script's vertical errors")
            out.append(str(lab))
        return out

    def to_dict(self, catalog: Catalog) -> dict[str, Any]:
        """The truth.json document: the first unit's fields at the top level (as a single-unit
        demo's), and every unit under ``units``."""
        del catalog
        first = _unit_dict(self.units[0])
        return {
            "format": "replan-demo-truth", "version": 1, "task": self.task, "seed": self.seed,
            "fps": self.fps, "n_frames": self.n_frames, **{k: v for k, v in first.items() if k != "place"},
            "labels_true": [str(k.label) for k in self.key_instants],
            "labels_perceived": [None if k.label_perceived is None else str(k.label_perceived)
                                 for k in self.key_instants],
            "error_model": self.errors,
            **({"place": first["place"]} if first.get("place") is not None else {}),
            "units": [_unit_dict(u) for u in self.units],
        }

    def save(self, path: str | Path, catalog: Catalog) -> Path:
        p = Path(path)
        p.write_text(json.dumps(self.to_dict(catalog), indent=2), encoding="utf-8")
        return p

    @classmethod
    def load(cls, path: str | Path) -> GroundTruth:
        try:
            d = json.loads(Path(path).read_text("utf-8"))
            units = tuple(_unit_from(u) for u in d["units"]) if "units" in d else (_unit_from(d),)
            return cls(str(d["task"]), int(d["seed"]), float(d["fps"]), int(d["n_frames"]), units,
                       dict(d["error_model"]))
        except (OSError, KeyError, TypeError, ValueError) as exc:
            raise ReplanError(f"cannot read demo ground truth {path}: {exc!r}") from exc


def _unit_dict(u: TrueUnit) -> dict[str, Any]:
    return {
        "o_m": u.o_m, "o_bkg": u.o_bkg, "grasp_frame": u.grasp_frame, "release_frame": u.release_frame,
        "key_instants": [
            {"frame": k.frame, "time_s": k.time_s, "kind": k.kind, "dz_error_m": k.dz_error_m,
             "span": list(k.span), "label": str(k.label),
             "label_perceived": None if k.label_perceived is None else str(k.label_perceived),
             "T_bkg_m": [float(v) for v in k.T_bkg_m.reshape(-1)]} for k in u.key_instants
        ],
        "place": None if u.place is None else {"reference": u.place.reference, "ip": u.place.ip,
                                                "frame": u.place.frame, "time_s": u.place.time_s},
    }


def _unit_from(d: dict[str, Any]) -> TrueUnit:
    keys = tuple(TrueKeyInstant(
        int(k["frame"]), float(k["time_s"]), str(k["kind"]),
        np.asarray(k["T_bkg_m"], dtype=float).reshape(4, 4), float(k["dz_error_m"]),
        (int(k["span"][0]), int(k["span"][1])), SemanticLabel.parse(k["label"]),
        None if k["label_perceived"] is None else SemanticLabel.parse(k["label_perceived"]),
    ) for k in d["key_instants"])
    return TrueUnit(str(d["o_m"]), str(d["o_bkg"]), int(d["grasp_frame"]),
                    None if d["release_frame"] is None else int(d["release_frame"]), keys,
                    _place_from(d.get("place")))


def _place_from(d: Any) -> TruePlace | None:
    if d is None:
        return None
    return TruePlace(str(d["reference"]), None if d["ip"] is None else str(d["ip"]), int(d["frame"]),
                     float(d["time_s"]))


def ground_truth(motion: DemoMotion, catalog: Catalog, seed: int, errors: dict[str, Any]) -> GroundTruth:
    """The truth of a demo, from its script, unit by unit: the approach (the scripted arrival on
    the approach pose), then the centre of each scripted key pause; the scripted poses and
    labels there; the scripted grasp, release and place."""
    del catalog
    fps = 1.0 / float(motion.timestamps_s[1] - motion.timestamps_s[0])
    enabled = bool(errors.get("enabled"))
    scale = float(errors.get("vertical_error_scale", 1.0)) if enabled else 0.0

    def perceived(label: SemanticLabel, vertical: str | None) -> SemanticLabel | None:
        if not enabled or vertical is None:
            return label
        return replace(label, vertical=vertical) if scale == 1.0 else None  # type: ignore[arg-type]

    units = []
    for um in motion.units:
        s = um.script
        first, last = um.approach_pause
        keys = [TrueKeyInstant(first, first / fps, "approach", s.approach_T_bkg_m.copy(), 0.0,
                               (um.descent_frame, last), s.approach_label, s.approach_label)]
        for key, (a, b), frame in zip(s.keys, um.key_pauses, um.key_frames, strict=True):
            keys.append(TrueKeyInstant(frame, frame / fps, "mi-minimum", key.T_bkg_m.copy(),
                                       scale * key.dz_error_m, (a, b), key.label,
                                       perceived(key.label, key.perceived_vertical)))
        place = None
        if s.place is not None and um.set_down_frame is not None:
            place = TruePlace(s.place[0], s.place[1], um.set_down_frame, um.set_down_frame / fps)
        units.append(TrueUnit(s.o_m, s.o_bkg, um.grasp_frame, um.release_frame, tuple(keys), place))
    return GroundTruth(motion.script.task, seed, fps, len(motion.timestamps_s), tuple(units), errors)
