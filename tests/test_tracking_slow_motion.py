"""A marker that moves slowly (0.2 px per frame) through a compressed video is followed frame by
frame: the reuse of a search window's detections while its pixels stay the same (see
``replan.perception.aruco``) must never freeze it. Ground truth comes from the generator below (the
marker's drawn corners and the pinhole camera), not from the tracker."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from replan.catalog import Catalog
from replan.perception import TrackerParams, track_markers
from replan.perception.camera import CameraModel

CAMERA = CameraModel(640, 480, fx=600.0, fy=600.0, cx=320.0, cy=240.0)
MARKER_ID, MARKER_SIZE_M = 4, 0.03
"""The builtin catalog's glass marker."""
SIDE_PX = 36
STEP_PX = (0.2, 0.1)
"""The marker's motion per frame [px] (x, y)."""
START_PX = (200.0, 180.0)
N_FRAMES = 150
SUPER = 10
"""Supersampling: each image pixel is the mean of 10x10 samples, so a 0.1 px step is exact."""
SIDEWAYS_TOLERANCE_MM = 1.0
DEPTH_TOLERANCE_MM = 5.0
"""Position error allowed [mm] across the camera's ray (x, y) and along it: the tracker with exact
reuse only is within 0.74 mm sideways and 4.2 mm in depth of the truth on this video (measured; the
depth error is subpix refinement's inward bias and the noise of a 36 px marker at 0.5 m). A window
reused while up to 10 % of its pixels differ by 1 grey level froze the marker in 61 of 149 steps
and put it 1.7 mm off sideways (1 px is 0.83 mm here)."""


def _frame(k: int, marker: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Frame ``k`` (BGR, with JPEG noise) and the marker's true outer corners (4, 2) in OpenCV
    pixel coordinates (a pixel's centre at its integer index), in ArUco order."""
    x0 = START_PX[0] + STEP_PX[0] * k
    y0 = START_PX[1] + STEP_PX[1] * k
    pad = 12
    px0, py0 = int(x0) - pad, int(y0) - pad
    patch_px = SIDE_PX + 2 * pad + 2
    big = np.full((patch_px * SUPER, patch_px * SUPER), 225, np.uint8)
    ox, oy = round((x0 - px0) * SUPER), round((y0 - py0) * SUPER)
    big[oy:oy + SIDE_PX * SUPER, ox:ox + SIDE_PX * SUPER] = marker
    patch = cv2.resize(big, (patch_px, patch_px), interpolation=cv2.INTER_AREA)
    gray = np.full((CAMERA.image_height, CAMERA.image_width), 225, np.uint8)
    gray[py0:py0 + patch_px, px0:px0 + patch_px] = patch
    noisy = np.clip(gray + rng.normal(0.0, 1.5, gray.shape), 0, 255).astype(np.uint8)
    ok, jpeg = cv2.imencode(".jpg", cv2.cvtColor(noisy, cv2.COLOR_GRAY2BGR), [cv2.IMWRITE_JPEG_QUALITY, 85])
    assert ok
    x, y = x0 - 0.5, y0 - 0.5  # a continuous coordinate X is OpenCV's X - 0.5
    s = SIDE_PX
    corners = np.array([[x, y], [x + s, y], [x + s, y + s], [x, y + s]])
    return cv2.imdecode(jpeg, cv2.IMREAD_COLOR), corners


def _true_position(corners: np.ndarray) -> np.ndarray:
    """The marker centre [m] in the camera frame: fronto-parallel at the depth its side gives."""
    z = CAMERA.fx * MARKER_SIZE_M / SIDE_PX
    u, v = corners.mean(axis=0)
    return np.array([(u - CAMERA.cx) * z / CAMERA.fx, (v - CAMERA.cy) * z / CAMERA.fy, z])


@pytest.fixture(scope="module")
def slow_video(tmp_path_factory):
    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    marker = cv2.aruco.generateImageMarker(dictionary, MARKER_ID, SIDE_PX * SUPER)
    rng = np.random.default_rng(7)
    path = tmp_path_factory.mktemp("slow") / "slow.mp4"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"mp4v"), 30.0,
                             (CAMERA.image_width, CAMERA.image_height))
    truth = []
    for k in range(N_FRAMES):
        image, corners = _frame(k, marker, rng)
        writer.write(image)
        truth.append(_true_position(corners))
    writer.release()
    return path, np.array(truth)


@pytest.mark.parametrize("params", [TrackerParams(decode_ahead=False), TrackerParams(search_regions=False)],
                         ids=["windows", "whole frame"])
def test_a_slowly_moving_marker_is_followed_in_every_frame(slow_video, params):
    path, truth = slow_video
    m = track_markers(path, Catalog.builtin(), CAMERA, params=params)
    log = m.logs[MARKER_ID]
    assert np.asarray(log.frames).tolist() == list(range(N_FRAMES)), "the marker is lost in some frames"
    pos = m.T_cam_marker[MARKER_ID][:, :3, 3]
    err_mm = (pos - truth) * 1e3
    sideways = np.linalg.norm(err_mm[:, :2], axis=1)
    assert sideways.max() <= SIDEWAYS_TOLERANCE_MM, (
        f"{sideways.max():.3f} mm off the truth sideways (frame {sideways.argmax()})")
    depth = np.abs(err_mm[:, 2])
    assert depth.max() <= DEPTH_TOLERANCE_MM, f"{depth.max():.3f} mm off the truth in depth (frame {depth.argmax()})"
    steps = np.linalg.norm(np.diff(pos, axis=0), axis=1)
    assert steps.min() > 0, f"the pose stayed the same from frame {steps.argmin()} to the next (frozen)"
    slope = np.polyfit(np.arange(N_FRAMES), pos[:, 0], 1)[0]
    true_slope = np.polyfit(np.arange(N_FRAMES), truth[:, 0], 1)[0]
    assert slope == pytest.approx(true_slope, rel=0.03)
