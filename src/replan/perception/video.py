"""Reading a video as a stream of frames (memory does not grow with its length).

:func:`decoded_frames` decodes in a background thread into a small ring of reused buffers, so
that decoding the next frame overlaps the work on this one (OpenCV releases the GIL while it
decodes and while it detects). A :class:`Frame` keeps the decoder's own output and turns into
grayscale only what is asked for: the whole frame, or just the regions a tracker searches.
"""

from __future__ import annotations

import contextlib
import queue
import threading
from collections.abc import Generator, Iterator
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


class Frame:
    """One decoded frame as the decoder gave it (BGR, or grayscale where the stream is), turned
    into grayscale on demand: whole (once per frame, into a reused buffer) or one region at a time
    (only those pixels, giving exactly the whole conversion's values there)."""

    __slots__ = ("_buf", "_gray", "_image", "_whole")

    def __init__(self, image: np.ndarray, gray_buf: np.ndarray | None = None) -> None:
        self._image = image
        self._buf = gray_buf
        self._gray: np.ndarray | None = image if image.ndim == 2 else None
        self._whole = image.ndim == 2

    @property
    def shape(self) -> tuple[int, int]:
        """Height and width [px]."""
        return int(self._image.shape[0]), int(self._image.shape[1])

    def gray(self) -> np.ndarray:
        """The whole frame in grayscale (valid as long as the frame)."""
        if not self._whole:
            buf = self._buf if self._buf is not None and self._buf.shape == self.shape else None
            self._gray = cv2.cvtColor(self._image, cv2.COLOR_BGR2GRAY, dst=buf)
            self._buf = self._gray
            self._whole = True
        assert self._gray is not None
        return self._gray

    @property
    def is_gray(self) -> bool:
        """Whether the whole frame is in grayscale already (then :meth:`gray_region` gives views
        into it; else each region is a new array)."""
        return self._whole

    def gray_region(self, x0: int, y0: int, x1: int, y1: int) -> np.ndarray:
        """The rectangle x0 <= x < x1, y0 <= y < y1 in grayscale: a view into the whole frame's
        grayscale where it is converted already (:attr:`is_gray`), else a new array."""
        if self._whole:
            assert self._gray is not None
            return self._gray[y0:y1, x0:x1]
        return cv2.cvtColor(self._image[y0:y1, x0:x1], cv2.COLOR_BGR2GRAY)

    @property
    def image(self) -> np.ndarray:
        """The decoder's output (BGR, or grayscale)."""
        return self._image

    @property
    def gray_buffer(self) -> np.ndarray | None:
        """The grayscale buffer this frame owns (handed on to the next frame of its slot)."""
        return self._buf


def frames_of(cap: cv2.VideoCapture) -> Iterator[Frame]:
    """Frames one at a time until the stream ends, into reused buffers (each valid until the next
    one is asked for)."""
    img: np.ndarray | None = None
    gray: np.ndarray | None = None
    while True:
        ok, img = cap.read(img) if img is not None else cap.read()
        if not ok or img is None:
            return
        frame = Frame(img, gray)
        yield frame
        gray = frame.gray_buffer


_END = object()


def decoded_frames(cap: cv2.VideoCapture, depth: int = 4) -> Generator[Frame, None, None]:
    """Frames decoded ahead in a thread, ``depth`` frames at most, into a ring of reused buffers.

    Each frame yielded stays valid until the next one is asked for (copy what you keep).
    Stopping the iteration early stops the thread."""
    free: queue.Queue[tuple[np.ndarray | None, np.ndarray | None]] = queue.Queue()
    ready: queue.Queue[object] = queue.Queue(maxsize=depth)
    stop = threading.Event()
    for _ in range(depth + 2):
        free.put((None, None))  # a slot: decoder buffer, grayscale buffer (allocated on first use)

    def decode() -> None:
        try:
            while not stop.is_set():
                img, gray = free.get()
                if stop.is_set():
                    break
                ok, img = cap.read(img) if img is not None else cap.read()
                if not ok or img is None:
                    break
                ready.put(Frame(img, gray))
        except Exception as exc:  # handed to the reader, raised there
            ready.put(exc)
            return
        ready.put(_END)

    thread = threading.Thread(target=decode, name="replan-decode", daemon=True)
    thread.start()
    previous: Frame | None = None
    try:
        while True:
            item = ready.get()
            if previous is not None:
                free.put((previous.image, previous.gray_buffer))
                previous = None
            if item is _END:
                return
            if isinstance(item, Exception):
                raise PerceptionError(f"decoding the video failed: {item}") from item
            assert isinstance(item, Frame)
            previous = item
            yield item
    finally:
        stop.set()
        free.put((None, None))
        while thread.is_alive():
            with contextlib.suppress(queue.Empty):
                ready.get(timeout=0.05)
            thread.join(timeout=0.05)


def decoded_gray(cap: cv2.VideoCapture, depth: int = 4) -> Iterator[np.ndarray]:
    """Grayscale frames decoded ahead in a thread (:func:`decoded_frames`, each converted whole);
    each stays valid until the next one is asked for."""
    frames = decoded_frames(cap, depth)
    try:
        for frame in frames:
            yield frame.gray()
    finally:
        frames.close()
