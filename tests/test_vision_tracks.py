"""TrackSet: construction, .npz round trip, CSV import."""

from typing import NamedTuple

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from replan.geometry import pose_from_euler
from replan.tracks import TrackError, TrackSet, load_csv, load_tracks


def _tracks(n=20):
    rng = np.random.default_rng(3)
    t = np.arange(n) / 30.0
    hand = np.stack([pose_from_euler(rng.normal(size=3), rng.normal(size=3)) for _ in range(n)])
    box = np.repeat(pose_from_euler([0, 0, 0.3], [0.1, 0.2, 0.0])[None], n, axis=0)
    box[5:8] = np.nan
    return TrackSet.from_poses(t, {"hand": hand, "tray": box}, meta={"source": "unit", "fps": 30.0})


def test_npz_round_trip(tmp_path):
    ts = _tracks()
    back = TrackSet.load(ts.save(tmp_path / "t.npz"))
    assert back.names == ts.names and back.world_frame == "table"
    np.testing.assert_array_equal(back.timestamps_s, ts.timestamps_s)
    np.testing.assert_array_equal(back.poses, ts.poses)
    np.testing.assert_array_equal(back.valid, ts.valid)
    assert back.meta == {"source": "unit", "fps": 30.0}
    assert not back.valid_of("tray")[5:8].any() and back.valid_of("tray")[8]
    assert abs(back.fps - 30.0) < 1e-9


def test_bad_files_and_shapes(tmp_path):
    (tmp_path / "x.npz").write_text("not a zip")
    with pytest.raises(TrackError, match="not a replan track file"):
        TrackSet.load(tmp_path / "x.npz")
    with pytest.raises(TrackError, match="cannot read"):
        TrackSet.load(tmp_path / "missing.npz")
    with pytest.raises(TrackError, match="shape"):
        TrackSet(np.arange(3.0), ("a",), np.zeros((1, 2, 4, 4)), np.ones((1, 3), bool), np.ones((1, 3), bool))
    with pytest.raises(TrackError, match="increasing"):
        TrackSet.from_poses([0.0, 0.0], {"a": np.repeat(np.eye(4)[None], 2, axis=0)})
    with pytest.raises(TrackError, match="no track for 'jug'"):
        _tracks().pose("jug")


def test_csv_import(tmp_path):
    q = Rotation.from_euler("z", 30, degrees=True).as_quat()
    lines = ["# mocap export", "t_s,object,x_m,y_m,z_m,qx,qy,qz,qw,extra"]
    for k in range(4):
        lines.append(f"{k / 100},hand,{k * 0.01},0,0.2,0,0,0,1,x")
        if k != 2:
            lines.append(f"{k / 100},tray,0.1,0.2,0.0,{q[0]},{q[1]},{q[2]},{q[3]},y")
    (tmp_path / "m.csv").write_text("\n".join(lines))
    ts = load_tracks(str(tmp_path / "m.csv"))
    assert ts.names == ("hand", "tray") and ts.n_frames == 4 and ts.world_frame == "world"
    assert ts.valid_of("tray").tolist() == [True, True, False, True]
    np.testing.assert_allclose(ts.position("hand")[:, 0], [0, 0.01, 0.02, 0.03])
    np.testing.assert_allclose(ts.pose("tray")[0, :3, :3], Rotation.from_quat(q).as_matrix(), atol=1e-12)


@pytest.mark.parametrize("text,match", [
    ("t_s,object,x_m\n0,hand,1\n", "missing column"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n0,hand,a,0,0,0,0,0,1\n", "not a number"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n0,hand,0,0,0,0,0,0,0\n", "invalid pose"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n", "no data rows"),
    ("t_s,object,x_m,y_m,z_m,qx,qy,qz,qw\n0,hand,0,0,0,0,0,0,1\n0,hand,0,0,0,0,0,0,1\n", "twice"),
])
def test_csv_errors(tmp_path, text, match):
    (tmp_path / "m.csv").write_text(text)
    with pytest.raises(TrackError, match=match):
        load_csv(tmp_path / "m.csv")


# ----------------------------------------------------------------------------- tracking speed-ups


def test_region_search_tracks_the_demo_as_the_whole_frame_does():
    """Regions around the last corners, decoding ahead in a thread: the same TrackSet as the
    whole-frame detection of every frame (within 0.1 mm and 0.001 of rotation entries)."""
    from replan.catalog import Catalog
    from replan.demos import default_demo
    from replan.perception import TrackerParams, track_video

    catalog = Catalog.builtin()
    video = default_demo("cleaning").video
    fast = track_video(video, catalog)
    whole = track_video(video, catalog, params=TrackerParams(search_regions=False, decode_ahead=False))
    assert fast.names == whole.names
    np.testing.assert_array_equal(fast.valid, whole.valid)
    np.testing.assert_array_equal(fast.observed, whole.observed)
    v = whole.valid
    np.testing.assert_allclose(fast.poses[v][:, :3, 3], whole.poses[v][:, :3, 3], rtol=0, atol=1e-4)
    np.testing.assert_allclose(fast.poses[v][:, :3, :3], whole.poses[v][:, :3, :3], rtol=0, atol=1e-3)


def test_marker_search_windows_follow_each_marker_and_fall_back_to_the_frame():
    from replan.perception.aruco import Detection, MarkerSearch, SearchWindow

    def det(mid, x, y, side=40.0):
        c = np.array([[x, y], [x + side, y], [x + side, y + side], [x, y + side]], np.float32)
        return Detection(mid, (np.eye(4), np.eye(4)), (0.1, 0.2), side * side, c)

    def inside(region, x, y, side=40.0):
        x0, y0, x1, y1 = region
        return x0 < x and y0 < y and x1 > x + side and y1 > y + side

    search = MarkerSearch(1280, 720, margin=0.5, pad_px=10, full_every=10)
    assert search.regions() is None  # nothing known yet: the whole frame
    search.update([det(1, 100, 100), det(2, 1000, 600)])
    windows = search.regions()
    assert windows is not None and [w.marker_id for w in windows] == [1, 2]
    assert all(isinstance(w, SearchWindow) for w in windows)
    assert inside(windows[0].region, 100, 100) and inside(windows[1].region, 1000, 600)
    x0, _, x1, _ = windows[0].region
    assert x1 - x0 < 40 + 2 * (20 + 10) + 3  # the marker, half its size and 10 px on each side
    search.update([det(1, 120, 100), det(2, 1000, 600)])  # marker 1 moves 20 px to the right
    x0, _, x1, _ = search.regions()[0].region
    assert x1 > 120 + 40 + 20 + 30 - 1 and x0 < 120 - 30 + 1  # ahead of its motion, and where it is
    assert search.missing([det(2, 1000, 600)]) == [1]
    assert not search.complete([det(2, 1000, 600)], windows) and search.complete([det(2, 1000, 600)], None)
    wide = search.retry_regions([1])[0].region
    assert wide[2] - wide[0] > x1 - x0  # a missed marker: a wider window
    search.update([det(2, 1000, 600)])  # marker 1 went missing: looked for where it was last seen
    windows = search.regions()
    assert [w.marker_id for w in windows] == [2, 1]
    assert inside(windows[1].region, 120, 100)
    widths = []
    for _ in range(5):  # its window grows while it stays missing, up to a limit
        widths.append(windows[1].region[2] - windows[1].region[0])
        search.update([det(2, 1000, 600)])
        windows = search.regions() or windows
    assert widths[1] > widths[0] and widths[-1] == widths[-2]
    search = MarkerSearch(1280, 720, full_every=10)
    whole = []
    for _ in range(25):  # with every marker in view, the whole frame every full_every frames
        whole.append(search.regions() is None)
        search.update([det(1, 130, 100)])
    assert [f for f, w in enumerate(whole) if w] == [0, 10, 20]
    search.update([])
    assert search.regions() is None  # no marker in view: the whole frame


class MarkerScene(NamedTuple):
    """Marker 2 (60 px) with its top-left corner at (400, 300) px on a light 1280x720 frame, in
    grayscale and BGR (read-only: a test that changes pixels changes a copy), and the one search
    window around it."""

    gray: np.ndarray
    bgr: np.ndarray
    windows: list


SIZES = {2: 0.05, 3: 0.05}  # marker id -> side [m]


def marker_frame(placements, background, blur=False):
    """A grayscale 1280x720 frame of ``background`` with 60 px markers of DICT_4X4_50 at
    ``placements`` ((id, x, y) of their top-left corners [px]); ``blur`` makes the corners sub-pixel."""
    import cv2

    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    gray = np.full((720, 1280), background, np.uint8)
    for mid, x, y in placements:
        gray[y:y + 60, x:x + 60] = cv2.aruco.generateImageMarker(dictionary, mid, 60)
    return cv2.GaussianBlur(gray, (3, 3), 0.8) if blur else gray


@pytest.fixture(scope="module")
def scene() -> MarkerScene:
    from replan.perception.aruco import SearchWindow

    gray = marker_frame([(2, 400, 300)], background=230)
    bgr = np.repeat(gray[..., None], 3, axis=2)
    gray.setflags(write=False)
    bgr.setflags(write=False)
    return MarkerScene(gray, bgr, [SearchWindow((350, 250, 510, 410), 2)])


@pytest.fixture()
def detector():
    from replan.perception.aruco import MarkerDetector
    from replan.perception.camera import DEFAULT_CAMERA

    return MarkerDetector(DEFAULT_CAMERA)


def count_region_detections(detector) -> list:
    """From now on, each call of the detector's region detection is appended to the list returned."""
    calls = []
    real = detector._window_detector

    def counting(*args):
        calls.append(args)
        return real(*args)

    detector._window_detector = counting
    return calls


def test_unchanged_windows_reuse_their_detections_exactly(scene, detector):
    """A window whose pixels equal the last frame's gives the same detections without detecting
    again; one pixel changed, and it detects again."""
    gray = scene.gray.copy()
    first, _ = detector.detect(gray, SIZES, scene.windows)
    calls = count_region_detections(detector)
    again, _ = detector.detect(gray.copy(), SIZES, scene.windows)
    assert calls == [] and again[0] is first[0]
    gray[255, 355] = 0  # one pixel in the window, far from the marker
    changed, _ = detector.detect(gray, SIZES, scene.windows)
    assert len(calls) == 1 and changed[0].marker_id == 2
    np.testing.assert_array_equal(changed[0].corners_px, first[0].corners_px)


def test_unchanged_windows_of_decoded_frames_compare_what_the_detector_sees(scene, detector):
    """Decoded (BGR) frames: a window is the same when its grayscale is (a BGR change that leaves
    the gray value alone is reused); a window cut from a whole-frame grayscale buffer is kept as a
    copy, so the next frame writing that buffer is seen as a change."""
    import cv2

    from replan.perception.video import Frame

    bgr = scene.bgr.copy()
    first, _ = detector.detect(Frame(bgr), SIZES, scene.windows)
    calls = count_region_detections(detector)
    bgr[255, 355] = (231, 230, 230)  # blue + 1: 0.114 of a gray level, the same gray
    assert cv2.cvtColor(bgr[255:256, 355:356], cv2.COLOR_BGR2GRAY)[0, 0] == 230
    again, _ = detector.detect(Frame(bgr), SIZES, scene.windows)
    assert calls == [] and again[0] is first[0]
    bgr[255, 355] = 0  # black: another gray value
    detector.detect(Frame(bgr), SIZES, scene.windows)
    assert len(calls) == 1

    buf = np.empty((720, 1280), np.uint8)
    bgr[256, 356] = 0
    whole = Frame(bgr, buf)
    whole.gray()  # the whole frame in grayscale, into buf: its windows are views into buf
    detector.detect(whole, SIZES, scene.windows)
    assert len(calls) == 2
    bgr[257, 357] = 0
    after = Frame(bgr, buf)
    after.gray()  # the next frame writes its grayscale into the same buffer
    detector.detect(after, SIZES, scene.windows)
    assert len(calls) == 3

def test_decoding_ahead_gives_the_frames_of_plain_decoding(tmp_path):
    import cv2

    from replan.perception.video import decoded_frames, decoded_gray, gray_frames, open_video

    path = tmp_path / "v.avi"
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 30.0, (64, 48))
    rng = np.random.default_rng(0)
    for _ in range(25):
        writer.write(rng.integers(0, 255, (48, 64, 3), dtype=np.uint8))
    writer.release()
    cap, _ = open_video(path)
    plain = [g.copy() for g in gray_frames(cap)]
    cap.release()
    cap, _ = open_video(path)
    ahead = [g.copy() for g in decoded_gray(cap, depth=3)]
    cap.release()
    assert len(plain) == len(ahead) == 25
    for a, b in zip(plain, ahead, strict=True):
        np.testing.assert_array_equal(a, b)
    cap, _ = open_video(path)
    for frame, gray in zip(decoded_frames(cap, depth=2), plain, strict=True):
        np.testing.assert_array_equal(frame.gray_region(5, 7, 40, 30), gray[7:30, 5:40])  # a region alone
        np.testing.assert_array_equal(frame.gray(), gray)
    cap.release()
    cap, _ = open_video(path)
    frames = decoded_gray(cap)
    next(frames)
    frames.close()  # stopping early ends the decode thread
    cap.release()
    import threading

    assert not any(t.name == "replan-decode" and t.is_alive() for t in threading.enumerate())


def test_overlapping_windows_are_searched_once_as_their_bounding_rectangle():
    from replan.perception.aruco import merge_windows

    a, b = (100, 100, 200, 200), (150, 120, 260, 210)  # overlapping: the rectangle has fewer pixels
    far = (600, 100, 700, 200)
    touching = (200, 100, 300, 200)  # shares an edge with a: the rectangle has as many pixels
    out = merge_windows([(0, a, frozenset({1})), (1, far, frozenset({2})), (2, b, frozenset({3}))])
    assert out == [(0, (100, 100, 260, 210), frozenset({1, 3})), (1, far, frozenset({2}))]
    assert merge_windows([(0, a, frozenset({1})), (1, touching, frozenset({2}))]) == [
        (0, a, frozenset({1})), (1, touching, frozenset({2}))]
    chain = merge_windows([(0, (0, 0, 100, 100), frozenset({1})), (1, (300, 0, 400, 100), frozenset({2})),
                           (2, (80, 0, 320, 100), frozenset({3}))])  # the third joins the other two
    assert chain == [(0, (0, 0, 400, 100), frozenset({1, 2, 3}))]


def test_markers_in_overlapping_windows_get_the_corners_the_whole_frame_gives(detector):
    """Two markers side by side: their windows overlap, one detection covers both, and each gets
    the corners a whole-frame detection of the same image gives."""
    from replan.perception.aruco import MarkerDetector, SearchWindow
    from replan.perception.camera import DEFAULT_CAMERA

    gray = marker_frame([(2, 400, 300), (3, 490, 300)], background=225, blur=True)
    whole, _ = MarkerDetector(DEFAULT_CAMERA).detect(gray, SIZES)
    calls = count_region_detections(detector)
    windows = [SearchWindow((350, 250, 510, 410), 2), SearchWindow((440, 250, 600, 410), 3)]
    found, _ = detector.detect(gray, SIZES, windows)
    assert len(calls) == 1  # one rectangle for both
    assert sorted(d.marker_id for d in found) == [2, 3]
    by_id = {d.marker_id: d for d in whole}
    for d in found:  # (float32 corners moved by the window's offset: equal to 1e-4 px)
        np.testing.assert_allclose(d.corners_px, by_id[d.marker_id].corners_px, rtol=0, atol=1e-3)


def test_a_window_that_stays_unchanged_is_compared_on_its_decoded_pixels_kept_as_a_copy(scene, detector):
    """Once a window is found unchanged its decoded (BGR) pixels are kept and compared: equal ones
    reuse the detections, a BGR change with the same gray is still reused (gray compared then), and
    the decoder writing a change into its reused buffer is seen (the pixels kept are a copy)."""
    from replan.perception.video import Frame

    bgr = scene.bgr.copy()
    first, _ = detector.detect(Frame(bgr), SIZES, scene.windows)
    calls = count_region_detections(detector)
    for _ in range(3):  # unchanged: first compared in gray, then on the decoded pixels kept
        again, _ = detector.detect(Frame(bgr), SIZES, scene.windows)
        assert calls == [] and again[0] is first[0]
    bgr[255, 355] = (231, 230, 230)  # the same gray value
    again, _ = detector.detect(Frame(bgr), SIZES, scene.windows)
    assert calls == [] and again[0] is first[0]
    bgr[256, 356] = 0  # written into the same buffer, as the decoder does
    detector.detect(Frame(bgr), SIZES, scene.windows)
    assert len(calls) == 1


def test_poses_are_solved_with_the_cameras_distortion_and_without_it_when_there_is_none():
    """No distortion: the poses OpenCV gives for zero coefficients, to the bit (solved without
    them, which is faster); a distorted camera's poses use its coefficients."""
    from dataclasses import replace

    import cv2

    from replan.perception.aruco import MarkerDetector, marker_object_points
    from replan.perception.camera import DEFAULT_CAMERA

    gray = marker_frame([(2, 900, 200)], background=225, blur=True)
    distorted = replace(DEFAULT_CAMERA, dist_coeffs=(0.12, -0.05, 0.001, 0.0, 0.0))
    for camera in (DEFAULT_CAMERA, distorted):
        (det,), _ = MarkerDetector(camera).detect(gray, SIZES)
        _, rvecs, tvecs, errs = cv2.solvePnPGeneric(
            marker_object_points(0.05), det.corners_px, camera.K, np.asarray(camera.dist_coeffs, float),
            flags=cv2.SOLVEPNP_IPPE_SQUARE)
        for j in range(2):
            np.testing.assert_array_equal(det.poses[j][:3, 3], tvecs[j].reshape(3))
            np.testing.assert_array_equal(det.poses[j][:3, :3], cv2.Rodrigues(rvecs[j])[0])
            assert det.errors_px[j] == float(np.asarray(errs).reshape(-1)[j])
    (plain,), _ = MarkerDetector(DEFAULT_CAMERA).detect(gray, SIZES)
    (bent,), _ = MarkerDetector(distorted).detect(gray, SIZES)
    assert np.linalg.norm(plain.poses[0][:3, 3] - bent.poses[0][:3, 3]) > 1e-3  # the distortion counts
