"""Reading a video as a stream of frames (memory does not grow with its length)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from .errors import PerceptionError


@dataclass(frozen=True)
class VideoInfo:
    path: str
    width: int
    height: int
    fps: float
    n_frames: int
    """As reported by the container; the stream may hold a few frames more or less."""


def open_video(path: str | Path) -> tuple[cv2.VideoCapture, VideoInfo]:
    """Open a video file; anything OpenCV cannot decode is a clear :class:`PerceptionError`."""
    p = Path(path)
    if not p.is_file():
        raise PerceptionError(f"video {p} does not exist")
    cap = cv2.VideoCapture(str(p))
    if not cap.isOpened():
        cap.release()
        raise PerceptionError(f"{p} is not a video OpenCV can read")
    w = int(cap.get(cv2.CAP_PROP_FRAME_WIDTH))
    h = int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT))
    fps = float(cap.get(cv2.CAP_PROP_FPS) or 0.0)
    n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT) or 0)
    if w <= 0 or h <= 0:
        cap.release()
        raise PerceptionError(f"{p} is not a video OpenCV can read (no frame size)")
    if not np.isfinite(fps) or fps <= 0 or fps > 1000:
        fps = 30.0
    return cap, VideoInfo(str(p), w, h, fps, n)


def gray_frames(cap: cv2.VideoCapture) -> Iterator[np.ndarray]:
    """Grayscale frames one at a time until the stream ends."""
    while True:
        ok, img = cap.read()
        if not ok or img is None:
            return
        yield img if img.ndim == 2 else cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
