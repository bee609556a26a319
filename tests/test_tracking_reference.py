"""The tracker against its own output before it was made faster (``tests/data/tracking_reference.npz``,
written by ``tests/data/dump_tracking_reference.py``): on the cleaning and pouring demos every marker
is found in the same frames, the same pose candidate is kept, and every pose, per marker and per body,
stays within 0.1 mm and 0.1 degree."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest

from replan.catalog import Catalog
from replan.demos import default_demo
from replan.demos.generate import GENERATOR_VERSION
from replan.perception import TrackerParams, track_markers, track_video

REFERENCE = Path(__file__).parent / "data" / "tracking_reference.npz"
MM = 1e-3
DEG = np.pi / 180


def _rotation_deg(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """The angle [deg] between the rotations of two stacks of 3x4 or 4x4 poses."""
    R = np.einsum("...ji,...jk->...ik", A[..., :3, :3], B[..., :3, :3])
    c = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1) / 2, -1.0, 1.0)
    return np.degrees(np.arccos(c))


def _assert_close(label: str, A: np.ndarray, B: np.ndarray) -> None:
    dp = np.linalg.norm(A[..., :3, 3] - B[..., :3, 3], axis=-1)
    dr = _rotation_deg(A, B)
    assert dp.max(initial=0) <= 0.1 * MM, f"{label}: position moved {dp.max() / MM:.3f} mm (frame {dp.argmax()})"
    assert dr.max(initial=0) <= 0.1, f"{label}: rotation moved {dr.max():.3f} deg (frame {dr.argmax()})"


@pytest.fixture(scope="module")
def reference():
    ref = np.load(REFERENCE)
    if int(ref["generator_version"]) != GENERATOR_VERSION:
        pytest.fail(f"{REFERENCE.name} is for demo generator version {int(ref['generator_version'])}, "
                    f"the demos are now version {GENERATOR_VERSION}: rerun tests/data/dump_tracking_reference.py "
                    "with the tracker before the change")
    return ref


@pytest.mark.parametrize("task", ["cleaning", "pouring"])
def test_tracking_matches_the_reference_per_marker_and_per_body(reference, task):
    video = default_demo(task).video
    p = f"{task}/"
    digest = hashlib.sha256(video.read_bytes()).hexdigest()
    assert digest == str(reference[p + "video_sha256"]), (
        f"the {task} demo video is not the one the reference was made from (another OpenCV encoder?)")
    catalog = Catalog.builtin()
    markers = track_markers(video, catalog)
    assert sorted(markers.logs) == reference[p + "marker_ids"].tolist()
    for mid, log in markers.logs.items():
        q = f"{p}marker{mid}/"
        frames = reference[q + "frames"]
        np.testing.assert_array_equal(log.frames, frames, err_msg=f"marker {mid}: found in other frames")
        cands = np.array(log.poses)
        ref_cands = reference[q + "candidates"].astype(float)
        pick = reference[q + "chosen"]
        chosen = markers.T_cam_marker[mid][frames]
        kept = pick >= 0
        assert np.array_equal(np.isfinite(chosen[:, 0, 0]), kept), f"marker {mid}: other frames dropped as spikes"
        _assert_close(f"marker {mid}, chosen pose", chosen[kept], ref_cands[kept, pick[kept]])
        _assert_close(f"marker {mid}, best IPPE candidate", cands[:, 0], ref_cands[:, 0])
        np.testing.assert_allclose(log.areas, reference[q + "areas_px"], rtol=0.01,
                                   err_msg=f"marker {mid}: image areas")
    tracks = track_video(video, catalog)
    assert list(tracks.names) == reference[p + "names"].tolist()
    np.testing.assert_array_equal(tracks.valid, reference[p + "valid"])
    np.testing.assert_array_equal(tracks.observed, reference[p + "observed"])
    v = tracks.valid
    _assert_close("TrackSet", tracks.poses[v], reference[p + "poses"][v].astype(float))


def test_the_comparison_fails_when_poses_drift(reference):
    """The tolerance check itself: a pose 0.2 mm or 0.2 degree off is reported."""
    from scipy.spatial.transform import Rotation

    A = reference["cleaning/poses"][:, :50].astype(float)
    _assert_close("same", A, A.copy())
    moved = A.copy()
    moved[1, 7, 2, 3] += 0.2 * MM
    with pytest.raises(AssertionError, match="position moved 0.200 mm"):
        _assert_close("moved", moved, A)
    turned = A.copy()
    turned[2, 9, :3, :3] = Rotation.from_euler("x", 0.2, degrees=True).as_matrix() @ A[2, 9, :3, :3]
    with pytest.raises(AssertionError, match="rotation moved 0.200 deg"):
        _assert_close("turned", turned, A)


@pytest.mark.parametrize("params", [TrackerParams(search_regions=False, decode_ahead=False),
                                    TrackerParams(decode_ahead=False)], ids=["whole frame", "one thread"])
def test_whole_frame_and_single_thread_tracking_match_the_reference_too(reference, params):
    """The whole-frame fallback (no window search, no decode thread), and the window search
    without the decode thread (what one CPU gets), give the same TrackSet."""
    tracks = track_video(default_demo("pouring").video, Catalog.builtin(), params=params)
    np.testing.assert_array_equal(tracks.valid, reference["pouring/valid"])
    np.testing.assert_array_equal(tracks.observed, reference["pouring/observed"])
    v = tracks.valid
    _assert_close("TrackSet", tracks.poses[v], reference["pouring/poses"][v].astype(float))
