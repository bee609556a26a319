"""``replan track`` on the bundled 720p cleaning demo against decoding alone and detection alone.

Run: ``python -m benchmarks.tracking [--repeat 3]``. Measured in the same run, on one core
(``cv2.setNumThreads(1)`` and the process pinned to one CPU), as the process's CPU time (so the
figures hold on a busy machine), in ``--repeat`` rounds that each run every figure once, the best
round of each reported (a neighbour's burst of load then hits all figures alike):

- decode only: ``cv2.VideoCapture.read`` + grayscale of every frame (the decoder's rate, the
  issue's baseline: the target is judged on it); and, for reference, the decoder's BGR output
  alone (no grayscale: the floor of any tracker that needs OpenCV's BGR-to-gray values) and the
  decoder's native format alone (``CAP_PROP_CONVERT_RGB`` off: the Y plane of a yuv420p stream,
  no colour conversion). The tracker reads BGR: the Y plane, even mapped to full range, moves the
  poses by up to 1-6 mm (docs/perception.md), so native reading is a reference here, not its input;
- detection only: whole-frame ArUco detection and pose solving on decoded frames held in memory
  (what tracking cost per frame before it searched windows);
- ``track_video`` with its defaults (on one CPU it decodes in the same thread), and with the
  whole frame searched every frame.

Target: tracking at least 0.6x the decode-only rate on one core. Each rate is printed as the best
round with the spread of the rounds. Then the wall-clock rates with every core the process may use
(run it unpinned): tracking with the decode thread overlapping detection and without it, and
decoding alone; they depend on the machine's load.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Callable

import cv2

from benchmarks import Figure
from replan.catalog import Catalog
from replan.demos import default_demo
from replan.perception import TrackerParams, track_video
from replan.perception.aruco import MarkerDetector
from replan.perception.camera import DEFAULT_CAMERA
from replan.perception.video import frames_of, gray_frames, open_video

LIMIT = 0.6
"""Tracking must run at least this fraction of the decode-only rate on one core."""


def _best(fn: Callable[[], int], repeat: int, clock: Callable[[], float]) -> tuple[float, int]:
    best, n = float("inf"), 0
    for _ in range(repeat):
        t0 = clock()
        n = fn()
        best = min(best, clock() - t0)
    return best, n


def main(argv: list[str] | None = None) -> list[Figure]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per figure; the best is reported")
    args = parser.parse_args(argv)
    files = default_demo("cleaning")
    catalog = Catalog.builtin()
    sizes = {m.id: m.size_m for spec in catalog.objects.values() for m in spec.markers}
    cpus = os.sched_getaffinity(0) if hasattr(os, "sched_getaffinity") else None

    def decode() -> int:
        cap, _ = open_video(files.video)
        n = sum(1 for _ in gray_frames(cap))
        cap.release()
        return n

    def decode_bgr() -> int:
        cap, _ = open_video(files.video)
        n = sum(1 for _ in frames_of(cap))
        cap.release()
        return n

    def decode_native() -> int:
        cap, _ = open_video(files.video)
        cap.set(cv2.CAP_PROP_CONVERT_RGB, 0)
        level = cv2.utils.logging.getLogLevel()
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)  # "treated as 8UC1": the Y plane
        try:
            n, img = 0, None
            while True:
                ok, img = cap.read(img) if img is not None else cap.read()
                if not ok:
                    break
                n += 1
        finally:
            cv2.utils.logging.setLogLevel(level)
            cap.release()
        return n

    cap, info = open_video(files.video)
    held = [g.copy() for g, _ in zip(gray_frames(cap), range(120), strict=False)]
    cap.release()
    detector = MarkerDetector(DEFAULT_CAMERA)

    def detect() -> int:
        for g in held:
            detector.detect(g, sizes)
        return len(held)

    def track(params: TrackerParams) -> Callable[[], int]:
        return lambda: track_video(files.video, catalog, params=params).n_frames

    print(f"video: {files.video} ({info.width}x{info.height})")
    cv2.setNumThreads(1)
    if cpus is not None:
        os.sched_setaffinity(0, {min(cpus)})
    try:
        runs: dict[str, Callable[[], int]] = {
            "decode only": decode, "decoder's BGR alone": decode_bgr,
            "decoder's native format alone": decode_native,
            "detection only (whole frame)": detect, "track_video": track(TrackerParams()),
            "track_video, whole frame every frame": track(TrackerParams(search_regions=False))}
        times: dict[str, list[float]] = {label: [] for label in runs}
        frames = dict.fromkeys(runs, 0)
        for _ in range(args.repeat):
            for label, fn in runs.items():
                t0 = time.process_time()
                frames[label] = fn()
                times[label].append(time.process_time() - t0)
        rates = {label: frames[label] / min(times[label]) for label in runs}
        for label, rate in rates.items():
            slow = frames[label] / max(times[label])
            print(f"[1 core, CPU time] {label:38s} {rate:7.0f} fps (rounds: {slow:.0f}-{rate:.0f})")
    finally:
        if cpus is not None:
            os.sched_setaffinity(0, cpus)
        cv2.setNumThreads(cv2.getNumberOfCPUs())
    dec, det, trk = rates["decode only"], rates["detection only (whole frame)"], rates["track_video"]
    bgr, native = rates["decoder's BGR alone"], rates["decoder's native format alone"]
    print(f"tracking = {trk / dec:.2f}x decode only (the target, at least {LIMIT:g}x), "
          f"{trk / bgr:.2f}x the decoder's BGR alone, {trk / native:.2f}x the decoder's native format alone, "
          f"{trk / det:.2f}x detection only")
    t, n = _best(track(TrackerParams()), args.repeat, time.perf_counter)
    t_one, _ = _best(track(TrackerParams(decode_ahead=False)), args.repeat, time.perf_counter)
    t_dec, _ = _best(decode, args.repeat, time.perf_counter)
    ahead = "decode thread" if cpus is None or len(cpus) > 1 else "one CPU: no decode thread"
    print(f"[{len(cpus) if cpus else '?'} cores, wall] track_video {n / t:.0f} fps ({ahead}), "
          f"{n / t_one:.0f} fps decoding in the same thread, decode only {n / t_dec:.0f} fps "
          "(the machine's load counts here)")
    return [Figure("tracking: track_video / decode only, 1 core", trk / dec, LIMIT, "at least"),
            Figure("tracking: track_video, 1 core (issue: about 160 fps)", trk, 160.0, "at least", "fps")]


if __name__ == "__main__":
    main()
