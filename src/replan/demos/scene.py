"""Rendering a demonstration's motion to an mp4 video through the perception-error model."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np
from tqdm import tqdm

from replan.catalog import Catalog
from replan.catalog.catalog import T_body_marker
from replan.catalog.schema import ObjectSpec
from replan.errors import ReplanError
from replan.geometry import Array
from replan.perception.camera import CameraModel

from .errormodel import ErrorModel
from .render import Renderer, Shape, box_shape, look_at, prism_shape
from .trajectory import DemoMotion

COLORS_BGR: dict[str, tuple[int, int, int]] = {
    "tray": (150, 115, 80), "sponge": (70, 205, 235), "glass": (215, 200, 175),
    "jug": (70, 80, 190), "hand": (135, 165, 215), "table": (95, 125, 150),
}
HAND_SIZE_M = (0.08, 0.09, 0.03)


def shape_of(spec: ObjectSpec) -> Shape | None:
    """The flat-shaded shape of a catalog object (a box for the hand)."""
    color = COLORS_BGR.get(spec.name, (128, 128, 128))
    if spec.kind == "hand":
        return box_shape(HAND_SIZE_M, -HAND_SIZE_M[2], color)
    if spec.body is None:
        return None
    sx, sy, sz = spec.body.size_m
    if spec.body.shape == "box":
        return box_shape((sx, sy, sz), -sz if spec.body.origin == "top" else 0.0, color)
    return prism_shape(sx, sz, color)


def _background(renderer: Renderer, camera: CameraModel, catalog: Catalog, T_world_table: Array) -> np.ndarray:
    img = np.full((camera.image_height, camera.image_width, 3), (58, 62, 66), np.uint8)
    table = catalog.get("table")
    T_cam_table = renderer.T_cam_world @ T_world_table
    shape = shape_of(table)
    if shape is not None:
        renderer.draw_shape(img, shape, T_cam_table)
    for m in table.markers:
        renderer.draw_marker(img, m.id, m.size_m, T_cam_table @ T_body_marker(m))
    return img


def render_video(motion: DemoMotion, catalog: Catalog, camera: CameraModel, errors: ErrorModel,
                 path: Path, seed: int, progress: Callable[[float], None] | None = None) -> dict[str, np.ndarray]:
    """Write the video; returns, per body, the frames where its marker was not drawn."""
    script = motion.script
    T_world_cam = look_at(script.eye_world, script.target_world)
    renderer = Renderer(camera, T_world_cam, np.zeros(0, np.uint8))
    renderer.background = _background(renderer, camera, catalog, motion.poses["table"][0])
    moving = tuple(name for name in motion.poses if name != "table")
    rng = np.random.default_rng(seed + 1)
    dropped = errors.dropouts(len(motion.timestamps_s), moving, rng)
    fps = 1.0 / float(motion.timestamps_s[1] - motion.timestamps_s[0])
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"mp4v"), fps,
                             (camera.image_width, camera.image_height))
    if not writer.isOpened():
        raise ReplanError(f"cannot write video {path} (OpenCV mp4v writer)")
    R_world_cam = T_world_cam[:3, :3]
    specs = {name: catalog.get(name) for name in moving}
    shapes = {name: shape_of(spec) for name, spec in specs.items()}
    try:
        for k, t in enumerate(tqdm(motion.timestamps_s, desc="render", unit="frame", leave=False,
                                   disable=None)):
            img = renderer.background.copy()
            T_cam = {n: renderer.T_cam_world @ motion.poses[n][k] for n in moving}
            late: list[tuple[int, float, Array]] = []
            for name in sorted(moving, key=lambda n: _draw_key(shapes[n], motion.poses[n][k], T_cam[n])):
                shape = shapes[name]
                if shape is not None:
                    renderer.draw_shape(img, shape, T_cam[name])
                hidden = dropped[name][k] or any(o.body == name and o.hides(float(t))
                                                 for o in errors.occlusions)
                if hidden:
                    continue
                for m in specs[name].markers:
                    T_cam_marker = T_cam[name] @ T_body_marker(m)
                    dz = float(motion.dz_error_m[name][k]) if name in motion.dz_error_m else 0.0
                    if errors.enabled:
                        T_cam_marker = _biased(T_cam_marker, R_world_cam, rng, errors, dz)
                    if errors.enabled and dz != 0.0:
                        late.append((m.id, m.size_m, T_cam_marker))  # a lying marker is drawn on top
                    else:
                        renderer.draw_marker(img, m.id, m.size_m, T_cam_marker)
            for marker_id, size_m, T_cam_marker in late:
                renderer.draw_marker(img, marker_id, size_m, T_cam_marker)
            if errors.enabled and errors.blur_sigma_px > 0:
                img = cv2.GaussianBlur(img, (0, 0), errors.blur_sigma_px)
            writer.write(img)
            if progress is not None and k % 30 == 0:
                progress(k / len(motion.timestamps_s))
    finally:
        writer.release()
    return dropped


def _draw_key(shape: Shape | None, T_world_body: Array, T_cam_body: Array) -> tuple[float, float]:
    """Painter's order for a camera looking down: lower bodies first, then farther ones."""
    if shape is None:
        return (float(T_world_body[2, 3]), -float(np.linalg.norm(T_cam_body[:3, 3])))
    z = shape.vertices @ T_world_body[2, :3] + T_world_body[2, 3]
    return (round(float(z.min()), 2), -float(np.linalg.norm(T_cam_body[:3, 3])))


def _biased(T_cam_marker: Array, R_world_cam: Array, rng: np.random.Generator, errors: ErrorModel,
            dz_m: float) -> Array:
    """The marker moved so that its world height changes by ``dz_m``, plus depth jitter along its ray.

    The height bias is applied straight up or down: a depth error along the oblique camera ray
    would also move the pose sideways (by 0.8 x dz with this camera), which would push the
    perceived key poses off the tray, whereas the paper's plans had right positions and wrong
    heights. The moved marker is drawn after every body, so that the hand cannot hide it."""
    p = T_cam_marker[:3, 3]
    ray = p / np.linalg.norm(p)
    shift = R_world_cam.T @ np.array([0.0, 0.0, errors.vertical_error_scale * dz_m])
    jitter = rng.normal(0.0, errors.jitter_m) if errors.jitter_m > 0 else 0.0
    out = T_cam_marker.copy()
    out[:3, 3] = p + shift + jitter * ray
    return out


def camera_pose(motion: DemoMotion) -> Array:
    """``T_world_cam`` of the demo's camera."""
    return look_at(motion.script.eye_world, motion.script.target_world)


