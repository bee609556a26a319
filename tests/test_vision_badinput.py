"""Bad input: each case gives a clear error naming the object and frames, or a warning."""

import cv2
import numpy as np
import pytest

from replan.catalog import Catalog
from replan.demos import ErrorModel, Occlusion, generate_demo
from replan.demos.script import SCRIPTS
from replan.demos.trajectory import build_motion
from replan.perception import PerceptionError, track_video
from replan.planning import extract
from replan.segmentation import SegmentationError, segment
from replan.tracks import TrackSet

CATALOG = Catalog.builtin()


def true_tracks(task, drop=(), lose=None):
    """Noise-free tracks of a scripted demo, without some bodies or with a gap."""
    m = build_motion(SCRIPTS[task](CATALOG), CATALOG, 30.0, 0)
    poses = {k: v.copy() for k, v in m.poses.items() if k not in drop}
    valid = {k: np.ones(len(m.timestamps_s), bool) for k in poses}
    if lose is not None:
        name, a, b = lose
        valid[name][a:b] = False
    meta = {"not_seen": list(drop), "source": "truth"}
    return TrackSet.from_poses(m.timestamps_s, poses, valid, meta=meta), m


def write_video(path, frames):
    w = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"mp4v"), 30, frames[0].shape[1::-1])
    for f in frames:
        w.write(f)
    w.release()
    return path


def test_true_tracks_segment_exactly():
    tracks, m = true_tracks("cleaning")
    kp = segment(tracks, CATALOG)
    assert len(kp.key_instants) == 1 + len(m.key_frames) and kp.warnings == ()


def test_not_a_video(tmp_path):
    (tmp_path / "a.mp4").write_text("hello")
    with pytest.raises(PerceptionError, match="not a video"):
        track_video(tmp_path / "a.mp4", CATALOG)
    with pytest.raises(PerceptionError, match="does not exist"):
        track_video(tmp_path / "b.mp4", CATALOG)


def test_video_without_markers(tmp_path):
    path = write_video(tmp_path / "blank.mp4", [np.full((90, 160, 3), 90, np.uint8)] * 10)
    with pytest.raises(PerceptionError, match=r"no ArUco marker \(DICT_4X4_50\).* 10 frames"):
        track_video(path, CATALOG)


def test_markers_not_in_catalog(tmp_path):
    img = np.full((180, 320, 3), 255, np.uint8)
    marker = cv2.aruco.generateImageMarker(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50), 17, 96)
    img[40:136, 100:196] = marker[:, :, None]
    path = write_video(tmp_path / "m.mp4", [img] * 5)
    with pytest.raises(PerceptionError, match=r"marker id\(s\) 17 seen, but none belongs to the catalog"):
        track_video(path, CATALOG)


def test_background_object_never_seen():
    tracks, _ = true_tracks("cleaning", drop=("tray",))
    expected = r"moved sponge in frames \d+-\d+.*never seen in the video: tray \(marker 2\)"
    with pytest.raises(SegmentationError, match=expected):
        segment(tracks, CATALOG)


def test_hand_never_seen():
    tracks, _ = true_tracks("pouring", drop=("hand",))
    with pytest.raises(SegmentationError, match=r"the hand \(marker 0\) is never tracked"):
        segment(tracks, CATALOG)


def test_nothing_moved():
    tracks, m = true_tracks("pouring")
    still = {n: np.repeat(tracks.pose(n)[:1], tracks.n_frames, axis=0) for n in tracks.names if n != "hand"}
    still["hand"] = tracks.pose("hand")
    with pytest.raises(SegmentationError, match="the hand moved no object"):
        segment(TrackSet.from_poses(m.timestamps_s, still), CATALOG)


def test_marker_lost_two_seconds_is_reported_with_frames():
    tracks, _ = true_tracks("cleaning", lose=("sponge", 250, 310))
    kp = segment(tracks, CATALOG)
    assert any("sponge not tracked in frames 250-309" in w for w in kp.warnings)


def test_rendered_marker_loss_and_catalog_mismatch(tmp_path):
    files = generate_demo("pouring", tmp_path / "d",
                          errors=ErrorModel.off((Occlusion("jug", 7.0, 2.0),)))
    result = extract(files.video, CATALOG)
    assert any(w.startswith("jug not tracked in frames 21") and "2.0 s" in w for w in result.warnings)
    # a catalog whose jug marker is twice too large puts the jug far below the table
    (tmp_path / "c.yaml").write_text(
        "version: 1\nobjects:\n  - name: jug\n    markers: [{id: 5, size_m: 0.08, xyz_m: [0.0, -0.056, 0.09],"
        " rpy_deg: [90.0, 0.0, 0.0]}]\n    body: {shape: cup, size_m: [0.11, 0.11, 0.18]}\n"
        "    reference_point_m: [-0.06, 0.0, 0.18]\n")
    tracks = track_video(files.video, Catalog.load([tmp_path / "c.yaml"]))
    assert any("jug appears" in w and "below the table" in w and "0.08 m" in w for w in tracks.meta["warnings"])
