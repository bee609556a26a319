"""ArUco detection and the two IPPE pose candidates of each marker in a frame.

A square marker seen small has two nearly equally good poses (the IPPE ambiguity); both are
kept and the choice is made later over time (:mod:`replan.perception.cleanup`).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from replan.geometry import Array

from .camera import CameraModel
from .errors import PerceptionError

DICTIONARIES = {n: getattr(cv2.aruco, n) for n in dir(cv2.aruco) if n.startswith("DICT_")}
CORNER_REFINEMENTS = {
    "apriltag": cv2.aruco.CORNER_REFINE_APRILTAG,
    "subpix": cv2.aruco.CORNER_REFINE_SUBPIX,
    "contour": cv2.aruco.CORNER_REFINE_CONTOUR,
    "none": cv2.aruco.CORNER_REFINE_NONE,
}
"""Corner refinement methods. ``subpix`` (the default) places the corners of 30-40 px markers
about 0.1 px inwards (a depth bias of about 0.4 %, 4 mm at 1 m); ``apriltag`` has no such
bias on average but is noisier per marker and about three times slower."""


@dataclass(frozen=True)
class Detection:
    """One marker in one frame: two candidate poses ``T_cam_marker`` with their RMS
    reprojection errors [px] (best first), and the marker's image area [px^2]."""

    marker_id: int
    poses: tuple[Array, Array]
    errors_px: tuple[float, float]
    area_px: float


def marker_object_points(size_m: float) -> np.ndarray:
    """Corners in the marker frame in ArUco order (top-left, top-right, bottom-right, bottom-left)."""
    h = size_m / 2
    return np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]], dtype=np.float32)


class MarkerDetector:
    """Detects markers of one dictionary and solves their poses for known sizes."""

    def __init__(self, camera: CameraModel, dictionary: str = "DICT_4X4_50",
                 corner_refinement: str = "subpix") -> None:
        if dictionary not in DICTIONARIES:
            raise PerceptionError(
                f"unknown ArUco dictionary '{dictionary}'; e.g. DICT_4X4_50, DICT_5X5_100, DICT_6X6_250"
            )
        if corner_refinement not in CORNER_REFINEMENTS:
            raise PerceptionError(f"unknown corner refinement '{corner_refinement}'; "
                                  f"known: {', '.join(CORNER_REFINEMENTS)}")
        params = cv2.aruco.DetectorParameters()
        params.cornerRefinementMethod = CORNER_REFINEMENTS[corner_refinement]
        if hasattr(params, "relativeCornerRefinmentWinSize"):  # OpenCV >= 4.7 (sic)
            params.relativeCornerRefinmentWinSize = 0.5
        self._detector = cv2.aruco.ArucoDetector(
            cv2.aruco.getPredefinedDictionary(DICTIONARIES[dictionary]), params)
        self.camera = camera
        self._K = camera.K
        self._dist = camera.dist

    def detect(self, gray: np.ndarray, sizes_m: dict[int, float]) -> tuple[list[Detection], list[int]]:
        """Detections of the markers whose size is known, and the ids of the unknown ones."""
        corners, ids, _ = self._detector.detectMarkers(gray)
        if ids is None:
            return [], []
        out: list[Detection] = []
        unknown: list[int] = []
        for c, i in zip(corners, np.asarray(ids).reshape(-1), strict=True):
            mid = int(i)
            size = sizes_m.get(mid)
            if size is None:
                unknown.append(mid)
                continue
            img_pts = np.asarray(c, dtype=np.float64).reshape(4, 2)
            n, rvecs, tvecs, errs = cv2.solvePnPGeneric(
                marker_object_points(size), img_pts, self._K, self._dist,
                flags=cv2.SOLVEPNP_IPPE_SQUARE)
            if n < 1:
                continue
            poses = [_pose(rvecs[j], tvecs[j]) for j in range(n)]
            e = [float(v) for v in np.asarray(errs).reshape(-1)[:n]]
            if n == 1:
                poses.append(poses[0])
                e.append(e[0])
            out.append(Detection(mid, (poses[0], poses[1]), (e[0], e[1]),
                                 float(abs(cv2.contourArea(img_pts.astype(np.float32))))))
        return out, unknown


def _pose(rvec: np.ndarray, tvec: np.ndarray) -> Array:
    T = np.eye(4)
    T[:3, :3] = cv2.Rodrigues(np.asarray(rvec, dtype=np.float64))[0]
    T[:3, 3] = np.asarray(tvec, dtype=np.float64).reshape(3)
    return T
