"""Writes ``tracking_reference.npz``: what ``track_video`` gives on the bundled cleaning and
pouring demos, per frame per marker (both IPPE candidates, the chosen pose) and per body (the
TrackSet), for ``tests/test_tracking_reference.py`` to hold later versions of the tracker to.

Run from the repository root only when the reference must change on purpose (a new demo
generator version, a deliberate change to the tracker's output), and say why in the commit:
``PYTHONPATH=src python tests/data/dump_tracking_reference.py``.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from replan.catalog import Catalog
from replan.demos import default_demo
from replan.demos.generate import GENERATOR_VERSION
from replan.perception import track_markers, track_video

TASKS = ("cleaning", "pouring")
OUT = Path(__file__).with_name("tracking_reference.npz")


def reference(task: str) -> dict[str, np.ndarray]:
    """The arrays of one demo, keys prefixed with the task."""
    video = default_demo(task).video
    catalog = Catalog.builtin()
    markers = track_markers(video, catalog)
    logs, chosen = markers.logs, markers.T_cam_marker
    tracks = track_video(video, catalog)
    p = f"{task}/"
    arrays: dict[str, np.ndarray] = {
        p + "video_sha256": np.array(hashlib.sha256(video.read_bytes()).hexdigest()),
        p + "names": np.array(tracks.names),
        p + "poses": tracks.poses[..., :3, :].astype(np.float32),  # float32: 0.1 um at 1 m
        p + "valid": tracks.valid, p + "observed": tracks.observed,
        p + "marker_ids": np.array(sorted(logs), dtype=int),
    }
    for mid in sorted(logs):
        log = logs[mid]
        q = f"{p}marker{mid}/"
        arrays[q + "frames"] = np.array(log.frames, dtype=int)
        cands = np.array(log.poses)  # (k, 2, 4, 4) T_cam_marker
        arrays[q + "candidates"] = cands[..., :3, :].astype(np.float32)
        arrays[q + "errors_px"] = np.array(log.errors, dtype=np.float32)
        arrays[q + "areas_px"] = np.array(log.areas, dtype=np.float32)
        T = chosen[mid][log.frames]  # the candidate kept in each frame seen; -1: dropped as a spike
        pick = np.full(len(log.frames), -1, dtype=np.int8)
        for j in (1, 0):
            pick[np.all(np.isclose(T, cands[:, j], rtol=0, atol=1e-12), axis=(1, 2))] = j
        arrays[q + "chosen"] = pick
    return arrays


def main() -> None:
    arrays: dict[str, np.ndarray] = {"generator_version": np.array(GENERATOR_VERSION)}
    for task in TASKS:
        arrays.update(reference(task))
    np.savez_compressed(OUT, **arrays)
    print(f"wrote {OUT} ({OUT.stat().st_size} bytes)")


if __name__ == "__main__":
    main()
