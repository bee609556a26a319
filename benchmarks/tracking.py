"""Frames per second of ``replan track`` on the bundled 720p cleaning demo, on one core.

Run: ``python -m benchmarks.tracking``. The baseline of the ratio is decoding the same video
alone (cv2.VideoCapture.read + grayscale), measured in the same run. Target: >= 60 fps.
"""

from __future__ import annotations

import time

import cv2

from replan.catalog import Catalog
from replan.demos import default_demo
from replan.perception import track_video
from replan.perception.video import gray_frames, open_video


def main() -> None:
    files = default_demo("cleaning")
    catalog = Catalog.builtin()
    print(f"video: {files.video}")
    for threads in (1, 0):
        cv2.setNumThreads(threads if threads else cv2.getNumberOfCPUs())
        label = "1 core" if threads == 1 else f"{cv2.getNumberOfCPUs()} cores"
        cap, info = open_video(files.video)
        t0 = time.perf_counter()
        n = sum(1 for _ in gray_frames(cap))
        t_dec = time.perf_counter() - t0
        cap.release()
        t0 = time.perf_counter()
        tracks = track_video(files.video, catalog)
        t_track = time.perf_counter() - t0
        print(f"[{label}] {info.width}x{info.height}, {n} frames: decode only {n / t_dec:6.0f} fps; "
              f"replan track {tracks.n_frames / t_track:6.0f} fps (target >= 60 on one core); "
              f"tracking costs {t_track / t_dec:.1f} x decoding")


if __name__ == "__main__":
    main()
