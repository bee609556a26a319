"""Pinhole camera intrinsics: YAML I/O and the default camera of the synthetic demos.

Two YAML layouts are read:

* replan's own::

    image_width: 1280
    image_height: 720
    fx: 1100.0
    fy: 1100.0
    cx: 640.0
    cy: 360.0
    dist_coeffs: [0, 0, 0, 0, 0]   # k1 k2 p1 p2 k3 (OpenCV order), optional

* OpenCV ``FileStorage`` files (``%YAML:1.0``) with ``camera_matrix`` and
  ``distortion_coefficients`` (and optionally ``image_width`` / ``image_height``), as written
  by OpenCV's calibration sample.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import cv2
import numpy as np
import yaml

from replan.geometry import Array

from .errors import PerceptionError


@dataclass(frozen=True)
class CameraModel:
    """Intrinsics [px] of a pinhole camera with OpenCV distortion coefficients."""

    image_width: int
    image_height: int
    fx: float
    fy: float
    cx: float
    cy: float
    dist_coeffs: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        if self.image_width <= 0 or self.image_height <= 0:
            raise PerceptionError("camera image size must be positive")
        if self.fx <= 0 or self.fy <= 0:
            raise PerceptionError(f"camera focal lengths must be positive, got {self.fx}, {self.fy}")

    @property
    def K(self) -> Array:
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def dist(self) -> Array:
        return np.asarray(self.dist_coeffs, dtype=float)

    def scaled_to(self, width: int, height: int) -> CameraModel:
        """The same camera for frames resized to ``width`` x ``height``."""
        sx, sy = width / self.image_width, height / self.image_height
        return replace(self, image_width=width, image_height=height, fx=self.fx * sx,
                       fy=self.fy * sy, cx=self.cx * sx, cy=self.cy * sy)

    def to_yaml(self) -> str:
        return yaml.safe_dump({
            "image_width": self.image_width, "image_height": self.image_height,
            "fx": self.fx, "fy": self.fy, "cx": self.cx, "cy": self.cy,
            "dist_coeffs": [float(v) for v in self.dist_coeffs],
        }, sort_keys=False)

    def save(self, path: str | Path) -> Path:
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(self.to_yaml(), encoding="utf-8")
        return p


DEFAULT_CAMERA = CameraModel(1280, 720, 1100.0, 1100.0, 640.0, 360.0)
"""The camera of the synthetic demos (no distortion)."""


def load_camera(path: str | Path) -> CameraModel:
    """Intrinsics from a YAML file in either layout (see the module docstring)."""
    p = Path(path)
    try:
        text = p.read_text("utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise PerceptionError(f"cannot read camera file {p}: {exc}") from exc
    if text.lstrip().startswith("%YAML"):
        return _from_opencv(p)
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise PerceptionError(f"{p}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise PerceptionError(f"{p}: expected a mapping with image_width, image_height, fx, fy, cx, cy")
    known = {"image_width", "image_height", "fx", "fy", "cx", "cy", "dist_coeffs"}
    unknown = sorted(set(data) - known)
    missing = sorted(known - {"dist_coeffs"} - set(data))
    if unknown or missing:
        raise PerceptionError(
            f"{p}: " + "; ".join(
                ([f"unknown key(s) {', '.join(unknown)}"] if unknown else [])
                + ([f"missing key(s) {', '.join(missing)}"] if missing else [])
            ) + f"; expected {', '.join(sorted(known))}"
        )
    try:
        return CameraModel(
            int(data["image_width"]), int(data["image_height"]), float(data["fx"]),
            float(data["fy"]), float(data["cx"]), float(data["cy"]),
            tuple(float(v) for v in data.get("dist_coeffs") or (0.0,) * 5),
        )
    except (TypeError, ValueError) as exc:
        raise PerceptionError(f"{p}: a camera value is not a number: {exc}") from exc


def _from_opencv(p: Path) -> CameraModel:
    fs = cv2.FileStorage(str(p), cv2.FILE_STORAGE_READ)
    try:
        K = fs.getNode("camera_matrix").mat()
        D = fs.getNode("distortion_coefficients").mat()
        w = fs.getNode("image_width").real()
        h = fs.getNode("image_height").real()
    finally:
        fs.release()
    if K is None or K.shape != (3, 3):
        raise PerceptionError(f"{p}: OpenCV file without a 3x3 camera_matrix")
    if not w or not h:
        w, h = 2.0 * K[0, 2], 2.0 * K[1, 2]
    dist = tuple(float(v) for v in (D.reshape(-1) if D is not None else np.zeros(5)))
    return CameraModel(round(w), round(h), float(K[0, 0]), float(K[1, 1]),
                       float(K[0, 2]), float(K[1, 2]), dist)
