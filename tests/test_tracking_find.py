"""The periodic look for new markers: one adaptive threshold over the whole frame finds where
markers are, each is then detected in a window of its own (corners as the whole frame gives them)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from replan.catalog import Catalog
from replan.demos.errormodel import ErrorModel, Occlusion
from replan.demos.generate import generate_demo
from replan.perception import TrackerParams, track_markers
from replan.perception.aruco import MarkerDetector, MarkerSearch
from replan.perception.camera import DEFAULT_CAMERA


def test_find_gives_each_marker_roughly_and_its_window_holds_it():
    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    gray = np.full((720, 1280), 220, np.uint8)
    placed = {4: (100, 80, 36), 7: (900, 500, 48)}  # id: x, y, side [px]
    for mid, (x, y, side) in placed.items():
        gray[y:y + side, x:x + side] = cv2.aruco.generateImageMarker(dictionary, mid, side)
    gray = cv2.GaussianBlur(gray, (3, 3), 0.8)
    detector = MarkerDetector(DEFAULT_CAMERA)
    found = dict(detector.find(gray))
    assert sorted(found) == [4, 7]
    search = MarkerSearch(1280, 720)
    whole = {d.marker_id: d for d in detector.detect(gray, {4: 0.03, 7: 0.04})[0]}
    for mid, (x, y, side) in placed.items():
        c = found[mid]
        assert c.shape == (4, 2)
        assert np.abs(c.min(axis=0) - (x, y)).max() <= 2 and np.abs(c.max(axis=0) - (x + side, y + side)).max() <= 2
        window = search.window_at(mid, c)
        x0, y0, x1, y1 = window.region
        assert window.marker_id == mid
        assert x0 <= x - side // 2 and y0 <= y - side // 2 and x1 >= x + side + side // 2 and y1 >= y + side + side // 2
        alone, _ = MarkerDetector(DEFAULT_CAMERA).detect(gray, {mid: 0.04}, [window])
        assert [d.marker_id for d in alone] == [mid]  # the window finds it, with the whole frame's corners
        np.testing.assert_allclose(alone[0].corners_px, whole[mid].corners_px, rtol=0, atol=1e-3)
    assert detector.find(np.full((720, 1280), 200, np.uint8)) == []


@pytest.fixture(scope="module")
def late_sponge(tmp_path_factory):
    """The cleaning demo with the sponge's marker hidden for its first 4 s (the generator's
    occlusion: visible from frame 120 on)."""
    errors = ErrorModel().with_occlusions(Occlusion("sponge", 0.0, 4.0))
    return generate_demo("cleaning", tmp_path_factory.mktemp("late"), errors=errors).video


def test_a_marker_that_appears_mid_video_is_found_on_the_next_periodic_search(late_sponge, monkeypatch):
    """The sponge's marker (id 3) appears at frame 120, a periodic search frame: the region tracker
    finds it there, as the whole frame every frame does, with the same poses; the three-threshold
    whole-frame detection runs only while no marker is in view (the first frame)."""
    catalog = Catalog.builtin()
    whole = track_markers(late_sponge, catalog, params=TrackerParams(search_regions=False, decode_ahead=False))
    wholes: list[int] = []
    real = MarkerDetector.detect

    def recording(self, image, sizes, regions=None):
        if regions is None:
            wholes.append(len(wholes))
        return real(self, image, sizes, regions)

    monkeypatch.setattr(MarkerDetector, "detect", recording)
    fast = track_markers(late_sponge, catalog, params=TrackerParams(decode_ahead=False))
    assert len(wholes) == 1
    assert whole.logs[3].frames[0] == 120 and fast.logs[3].frames[0] == 120
    assert sorted(fast.logs) == sorted(whole.logs)
    for mid, log in whole.logs.items():
        assert fast.logs[mid].frames == log.frames, mid
        a = np.array([p[0] for p in fast.logs[mid].poses])
        b = np.array([p[0] for p in log.poses])
        assert np.abs(a[:, :3, 3] - b[:, :3, 3]).max() <= 1e-4


def test_a_window_of_known_markers_prunes_other_sizes_and_keeps_the_corners():
    """Once its owner's perimeter is known, a window looks only at candidates of about that size:
    the owner keeps its corners to the bit; a marker a fifth of its size there is not looked at."""
    from replan.perception.aruco import SearchWindow

    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    gray = np.full((720, 1280), 225, np.uint8)
    gray[300:400, 400:500] = cv2.aruco.generateImageMarker(dictionary, 2, 100)
    gray[420:444, 520:544] = cv2.aruco.generateImageMarker(dictionary, 6, 24)  # a small one nearby
    gray = cv2.GaussianBlur(gray, (3, 3), 0.8)
    sizes = {2: 0.05, 6: 0.01}
    window = [SearchWindow((330, 230, 580, 470), 2)]
    plain, _ = MarkerDetector(DEFAULT_CAMERA).detect(gray, sizes, window)  # owner's size unknown yet
    assert sorted(d.marker_id for d in plain) == [2, 6]
    detector = MarkerDetector(DEFAULT_CAMERA)
    detector.detect(gray, sizes, window)
    gray[231, 331] = 0  # one pixel changed: detected again, now with the owner's perimeter known
    pruned, _ = detector.detect(gray, sizes, window)
    assert [d.marker_id for d in pruned] == [2]
    np.testing.assert_array_equal(pruned[0].corners_px, plain[0].corners_px)
