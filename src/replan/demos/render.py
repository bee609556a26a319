"""A small, fast renderer for the synthetic demonstrations (OpenCV only).

Bodies are flat-shaded convex polyhedra (boxes and n-gon prisms for cups), drawn far to near;
ArUco markers (DICT_4X4_50, on a white paper margin) are warped onto the image with the
homography of their projected corners, so their corners are rendered with sub-pixel accuracy.
Camera frame: OpenCV's (x right, y down, z forward).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from replan.geometry import Array, invert
from replan.perception.camera import CameraModel

ARUCO_DICT = cv2.aruco.DICT_4X4_50
PAPER_MARGIN = 0.25
"""White paper around a marker, as a fraction of its side, on each side."""
_LIGHT = np.array([0.3, -0.4, 0.85]) / np.linalg.norm([0.3, -0.4, 0.85])


def look_at(eye: Array, target: Array) -> Array:
    """``T_world_cam`` of a camera at ``eye`` looking at ``target`` (world z up)."""
    eye, target = np.asarray(eye, float), np.asarray(target, float)
    z = target - eye
    z /= np.linalg.norm(z)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    T = np.eye(4)
    T[:3, :3] = np.column_stack([x, y, z])
    T[:3, 3] = eye
    return T


@dataclass(frozen=True)
class Shape:
    """A convex polyhedron in its body frame: vertices (V, 3), faces (index tuples), colour."""

    vertices: Array
    faces: tuple[tuple[int, ...], ...]
    color_bgr: tuple[int, int, int]


def box_shape(size_m: tuple[float, float, float], z0_m: float, color_bgr: tuple[int, int, int]) -> Shape:
    """A box of ``size_m`` whose bottom face is at ``z0_m``."""
    hx, hy, sz = size_m[0] / 2, size_m[1] / 2, size_m[2]
    v = np.array([[x, y, z] for z in (z0_m, z0_m + sz) for y in (-hy, hy) for x in (-hx, hx)])
    faces = ((0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5))
    return Shape(v, faces, color_bgr)


def prism_shape(diameter_m: float, height_m: float, color_bgr: tuple[int, int, int], n: int = 16) -> Shape:
    """An n-gon prism standing on z = 0 (a cup or a jug)."""
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = diameter_m / 2
    ring = np.column_stack([r * np.cos(a), r * np.sin(a)])
    v = np.vstack([np.column_stack([ring, np.zeros(n)]), np.column_stack([ring, np.full(n, height_m)])])
    sides = tuple((i, (i + 1) % n, n + (i + 1) % n, n + i) for i in range(n))
    bottom = tuple(range(n - 1, -1, -1))
    top = tuple(range(n, 2 * n))
    return Shape(v, (*sides, bottom, top), color_bgr)


def marker_texture(marker_id: int, cell_px: int = 6) -> np.ndarray:
    """The marker on white paper (grayscale), ``PAPER_MARGIN`` of its side around it."""
    dictionary = cv2.aruco.getPredefinedDictionary(ARUCO_DICT)
    side = 6 * cell_px
    img = cv2.aruco.generateImageMarker(dictionary, marker_id, side)
    m = round(PAPER_MARGIN * side)
    return np.asarray(cv2.copyMakeBorder(img, m, m, m, m, cv2.BORDER_CONSTANT, value=255))


class Renderer:
    """Draws bodies and markers seen by a fixed camera; one instance per video."""

    def __init__(self, camera: CameraModel, T_world_cam: Array, background_bgr: np.ndarray) -> None:
        self.camera = camera
        self.T_cam_world = invert(T_world_cam)
        self.background = background_bgr
        self._textures: dict[int, np.ndarray] = {}

    def project(self, p_cam: Array) -> Array:
        """(M, 2) pixel coordinates of camera-frame points (no distortion in the renders)."""
        c = self.camera
        z = np.maximum(p_cam[:, 2], 1e-6)
        return np.column_stack([c.fx * p_cam[:, 0] / z + c.cx, c.fy * p_cam[:, 1] / z + c.cy])

    def draw_shape(self, img: np.ndarray, shape: Shape, T_cam_body: Array) -> None:
        V = shape.vertices @ T_cam_body[:3, :3].T + T_cam_body[:3, 3]
        uv = self.project(V)
        R_world_cam = self.T_cam_world[:3, :3].T
        base = np.array(shape.color_bgr, dtype=float)
        for face in shape.faces:
            P = V[list(face)]
            n = np.cross(P[1] - P[0], P[2] - P[0])
            if np.dot(n, P.mean(axis=0)) >= 0.0:  # facing away from the camera
                continue
            n_world = R_world_cam @ (n / (np.linalg.norm(n) + 1e-12))
            shade = 0.55 + 0.45 * max(0.0, float(np.dot(n_world, _LIGHT)))
            pts = np.round(uv[list(face)] * 16).astype(np.int32)
            cv2.fillConvexPoly(img, pts, tuple(float(c) for c in base * shade), cv2.LINE_AA, 4)

    def draw_marker(self, img: np.ndarray, marker_id: int, size_m: float, T_cam_marker: Array) -> bool:
        """Warp the marker onto ``img``; returns False if it faces away or leaves the image."""
        if float(T_cam_marker[:3, 2] @ T_cam_marker[:3, 3]) >= 0.0:
            return False
        tex = self._textures.get(marker_id)
        if tex is None:
            tex = self._textures[marker_id] = marker_texture(marker_id)
        a = size_m * (0.5 + PAPER_MARGIN)
        corners = np.array([[-a, a, 0.0], [a, a, 0.0], [a, -a, 0.0], [-a, -a, 0.0]])
        uv = self.project(corners @ T_cam_marker[:3, :3].T + T_cam_marker[:3, 3])
        h_img, w_img = img.shape[:2]
        x0, y0 = np.floor(uv.min(axis=0)).astype(int)
        x1, y1 = np.ceil(uv.max(axis=0)).astype(int) + 1
        x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, w_img), min(y1, h_img)
        if x1 - x0 < 4 or y1 - y0 < 4:
            return False
        s = tex.shape[0]
        src = np.array([[0, 0], [s, 0], [s, s], [0, s]], dtype=np.float32) - 0.5
        H = cv2.getPerspectiveTransform(src, (uv - [x0, y0]).astype(np.float32))
        roi = img[y0:y1, x0:x1]
        tex_bgr = cv2.cvtColor(tex, cv2.COLOR_GRAY2BGR)
        cv2.warpPerspective(tex_bgr, H, (x1 - x0, y1 - y0), dst=roi, flags=cv2.INTER_LINEAR,
                            borderMode=cv2.BORDER_TRANSPARENT)
        return True
