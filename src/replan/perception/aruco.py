"""ArUco detection and the two IPPE pose candidates of each marker in a frame.

A square marker seen small has two nearly equally good poses (the IPPE ambiguity); both are
kept and the choice is made later over time (:mod:`replan.perception.cleanup`).

Detection can run on regions of the frame only (:class:`MarkerSearch` chooses a window per
marker, ahead of its motion); the detector's size limits are scaled so that a region finds the
markers, and the corners, that the whole frame would.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

import cv2
import numpy as np

from replan.geometry import Array

from .camera import CameraModel
from .errors import PerceptionError
from .video import Frame

DICTIONARIES = {n: getattr(cv2.aruco, n) for n in dir(cv2.aruco) if n.startswith("DICT_")}
CORNER_REFINEMENTS = {
    "apriltag": cv2.aruco.CORNER_REFINE_APRILTAG,
    "subpix": cv2.aruco.CORNER_REFINE_SUBPIX,
    "contour": cv2.aruco.CORNER_REFINE_CONTOUR,
    "none": cv2.aruco.CORNER_REFINE_NONE,
}
"""Corner refinement methods. ``subpix`` (the default) places the corners of 30-40 px markers
about 0.1 px inwards (a depth bias of about 0.4 %, 4 mm at 1 m); ``apriltag`` has no such
bias on average but is noisier per marker and about three times slower."""


@dataclass(frozen=True)
class Detection:
    """One marker in one frame: two candidate poses ``T_cam_marker`` with their RMS
    reprojection errors [px] (best first), and the marker's image area [px^2]."""

    marker_id: int
    poses: tuple[Array, Array]
    errors_px: tuple[float, float]
    area_px: float
    corners_px: Array | None = field(default=None, compare=False)
    """The four image corners (4, 2) [px], in ArUco order."""


FIND_THRESHOLD_WINDOW_PX = 13
"""The one adaptive-threshold window size [px] of :meth:`MarkerDetector.find` (the middle of the
detector's three, 3, 13 and 23 px): it finds every marker the three find on the demos' frames, in a
third of the time."""

PRUNE_PERIMETER = (0.5, 4.0)
"""A window whose owners' last perimeters are known looks only at contours whose perimeter lies
within these factors of them (of the smallest, of the largest): ArUco drops the others before
fitting polygons to them, which saves about a tenth of a window's time; an accepted marker's
corners do not change (the same frames and bit-identical poses on 9 demo videos). 0.6-1.6 lost
detections, 0.6-3.0 lost the one detection of a blurred glass found in the hand's window."""

UNCHANGED_REGIONS_KEPT = 32
"""How many searched regions (grayscale pixels and detections) are kept, to reuse when a region's
pixels are the same in the next frame (a static object in a compressed video often is, bit for
bit)."""

Region = tuple[int, int, int, int]
"""A rectangle of the frame: x0, y0, x1, y1 [px], end exclusive."""


class _Searched(NamedTuple):
    """A region as searched lately: its grayscale (what the detector saw), the markers found
    there, and (once the region was found unchanged) a copy of the decoder's pixels there, which
    compare without a grayscale conversion (equal decoded pixels give equal grayscale)."""

    gray: np.ndarray
    markers: list[tuple[int, np.ndarray]]
    decoded: np.ndarray | None = None


class SearchWindow(NamedTuple):
    """A region searched for one marker (``marker_id``), or for any (None)."""

    region: Region
    marker_id: int | None


def merge_windows(windows: Sequence[tuple[int, Region, frozenset[int]]]) -> list[tuple[int, Region, frozenset[int]]]:
    """Windows (each with its place in the search and its owners) where every two that overlap
    so much that their bounding rectangle has fewer pixels than the two together are replaced by
    that rectangle, owned by both and in the place of the first: one detection over fewer pixels.
    A rectangle holds each window it replaces, so a marker finds there the context its own window
    gives it (and at least as much)."""
    out = list(windows)
    merged = True
    while merged:
        merged = False
        for a in range(len(out)):
            for b in range(a + 1, len(out)):
                ka, ra, oa = out[a]
                kb, rb, ob = out[b]
                if ra[0] >= rb[2] or rb[0] >= ra[2] or ra[1] >= rb[3] or rb[1] >= ra[3]:
                    continue  # apart: their rectangle has at least as many pixels as the two
                u = (min(ra[0], rb[0]), min(ra[1], rb[1]), max(ra[2], rb[2]), max(ra[3], rb[3]))
                if _area(u) < _area(ra) + _area(rb):
                    out[a] = (min(ka, kb), u, oa | ob)
                    del out[b]
                    merged = True
                    break
            if merged:
                break
    return out


def _same_pixels(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two images of one shape are equal (comparing every 8th row first was measured:
    more calls, no less time, 0.050-0.064 ms per frame against 0.041-0.048 ms)."""
    return bool(cv2.norm(a, b, cv2.NORM_INF) == 0)


def _area(r: Region) -> int:
    return (r[2] - r[0]) * (r[3] - r[1])


def marker_object_points(size_m: float) -> np.ndarray:
    """Corners in the marker frame in ArUco order (top-left, top-right, bottom-right, bottom-left)."""
    h = size_m / 2
    return np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]], dtype=np.float32)


class MarkerDetector:
    """Detects markers of one dictionary and solves their poses for known sizes."""

    def __init__(self, camera: CameraModel, dictionary: str = "DICT_4X4_50",
                 corner_refinement: str = "subpix") -> None:
        if dictionary not in DICTIONARIES:
            raise PerceptionError(
                f"unknown ArUco dictionary '{dictionary}'; e.g. DICT_4X4_50, DICT_5X5_100, DICT_6X6_250"
            )
        if corner_refinement not in CORNER_REFINEMENTS:
            raise PerceptionError(f"unknown corner refinement '{corner_refinement}'; "
                                  f"known: {', '.join(CORNER_REFINEMENTS)}")
        self._corner_refinement = CORNER_REFINEMENTS[corner_refinement]
        params = self._detector_params(1.0)
        self._dictionary = cv2.aruco.getPredefinedDictionary(DICTIONARIES[dictionary])
        self._detector = cv2.aruco.ArucoDetector(self._dictionary, params)
        self._region_detectors: dict[tuple[int, int], cv2.aruco.ArucoDetector] = {}
        finder = self._detector_params(1.0)
        finder.adaptiveThreshWinSizeMin = finder.adaptiveThreshWinSizeMax = FIND_THRESHOLD_WINDOW_PX
        finder.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_NONE
        self._finder = cv2.aruco.ArucoDetector(self._dictionary, finder)
        self._min_rate, self._max_rate = params.minMarkerPerimeterRate, params.maxMarkerPerimeterRate
        self._pruned_params = self._detector_params(1.0)
        self._pruned = cv2.aruco.ArucoDetector(self._dictionary, self._pruned_params)
        """The detector of windows whose owners' perimeters are known, its limits set per window."""
        self._owner_sets: dict[int | None, frozenset[int]] = {None: frozenset()}
        self._unchanged: dict[Region, _Searched] = {}
        """Per region searched lately: its pixels and what they held."""
        self._solved: dict[int, tuple[bytes, float, Detection]] = {}
        self._perimeters: dict[int, float] = {}
        """Per marker, the perimeter [px] of its last corners."""
        self._object_points: dict[float, np.ndarray] = {}
        self.camera = camera
        self._K = camera.K
        self._dist: np.ndarray | None = camera.dist if any(camera.dist_coeffs) else None
        """None without distortion: OpenCV then skips undistorting the corners and distorting the
        reprojections (the same poses and errors to the bit, in half the time of ``solvePnPGeneric``)."""

    def _detector_params(self, perimeter_scale: float) -> cv2.aruco.DetectorParameters:
        """The detector's parameters, its marker perimeter limits (relative to the image's larger
        side) multiplied by ``perimeter_scale``."""
        params = cv2.aruco.DetectorParameters()
        params.cornerRefinementMethod = self._corner_refinement
        if hasattr(params, "relativeCornerRefinmentWinSize"):  # OpenCV >= 4.7 (sic)
            params.relativeCornerRefinmentWinSize = 0.5
        params.minMarkerPerimeterRate *= perimeter_scale
        params.maxMarkerPerimeterRate *= perimeter_scale
        return params

    def _region_detector(self, frame_dim: int, region_dim: int) -> cv2.aruco.ArucoDetector:
        """A detector for a region whose marker perimeter limits, in pixels, are the frame's."""
        key = (frame_dim, region_dim)
        if key not in self._region_detectors:
            params = self._detector_params(frame_dim / region_dim)
            self._region_detectors[key] = cv2.aruco.ArucoDetector(self._dictionary, params)
        return self._region_detectors[key]

    def _corners(self, image: np.ndarray | Frame,
                 regions: Sequence[Region | SearchWindow] | None) -> list[tuple[int, np.ndarray]]:
        if regions is None:
            gray = image.gray() if isinstance(image, Frame) else image
            corners, ids, _ = self._detector.detectMarkers(gray)
            if ids is None:
                return []
            return [(int(i), c) for i, c in zip(ids.reshape(-1).tolist(), corners, strict=True)]
        height, width = image.shape[:2]
        frame_dim = max(width, height)
        unchanged = self._unchanged
        results: list[tuple[int, frozenset[int], list[tuple[int, np.ndarray]]]] = []
        """Per window searched or reused: its place in ``regions``, its owners, what it holds."""
        pending: list[tuple[int, Region, frozenset[int]]] = []
        crops: dict[Region, tuple[np.ndarray, bool]] = {}
        """Grayscale crops made for a comparison, for the detection to reuse."""
        owner_sets = self._owner_sets
        bgr = image.image if isinstance(image, Frame) and not image.is_gray else None
        for k, window in enumerate(regions):
            region, owner = window if isinstance(window, SearchWindow) else (window, None)
            owners = owner_sets.get(owner)
            if owners is None:
                owners = owner_sets[owner] = frozenset() if owner is None else frozenset((owner,))
            last = unchanged.get(region)
            if last is not None:  # searched last frame: the same pixels give the same detections
                same = False
                x0, y0, x1, y1 = region
                decoded = bgr[y0:y1, x0:x1] if bgr is not None else None
                if last.decoded is not None and decoded is not None:
                    same = _same_pixels(last.decoded, decoded)
                if not same:
                    kept = crops[region] = self._gray_crop(image, region)
                    same = _same_pixels(last.gray, kept[0])
                    if same and decoded is not None:  # a window that stays the same: next time
                        last = last._replace(decoded=decoded.copy())  # compare the decoder's pixels
                if same:
                    del unchanged[region]
                    unchanged[region] = last  # (last used last: the oldest go first)
                    results.append((k, owners, last.markers))
                    continue
            pending.append((k, region, owners))
        for k, region, owners in merge_windows(pending):
            x0, y0, x1, y1 = region
            made = crops.get(region)
            crop, owned = made if made is not None else self._gray_crop(image, region)
            corners, ids, _ = self._window_detector(frame_dim, max(x1 - x0, y1 - y0), owners).detectMarkers(crop)
            markers: list[tuple[int, np.ndarray]] = []
            if ids is not None:
                offset = np.array([x0, y0], dtype=np.float32)
                for c in corners:
                    c += offset  # ArUco's own arrays, moved into the frame
                markers = [(int(i), c) for i, c in zip(ids.reshape(-1).tolist(), corners, strict=True)]
            unchanged.pop(region, None)
            unchanged[region] = _Searched(crop if owned else crop.copy(), markers)
            results.append((k, owners, markers))
        found: dict[int, np.ndarray] = {}
        own: set[int] = set()
        for _, owners, markers in sorted(results, key=lambda r: r[0]):
            for i, c in markers:
                if i in owners:  # a marker's own window decides its corners
                    if i not in own:
                        own.add(i)
                        found[i] = c
                elif i not in found:
                    found[i] = c
        while len(unchanged) > UNCHANGED_REGIONS_KEPT:
            del unchanged[next(iter(unchanged))]
        perimeters = self._perimeters
        for i, c in found.items():
            perimeters[i] = cv2.arcLength(c, True)
        return list(found.items())

    def _window_detector(self, frame_dim: int, region_dim: int, owners: frozenset[int]) -> cv2.aruco.ArucoDetector:
        """A detector for a window whose owners' last perimeters are known: its perimeter limits
        narrowed to PRUNE_PERIMETER around them (within the frame's own limits), else the frame's."""
        perimeters = self._perimeters
        known = [perimeters[m] for m in owners if m in perimeters]
        if not known or len(known) != len(owners):
            return self._region_detector(frame_dim, region_dim)
        lo = max(self._min_rate * frame_dim, PRUNE_PERIMETER[0] * min(known))
        hi = min(self._max_rate * frame_dim, PRUNE_PERIMETER[1] * max(known))
        params = self._pruned_params  # one detector, its limits set per window (as a new one would be)
        params.minMarkerPerimeterRate = lo / region_dim
        params.maxMarkerPerimeterRate = hi / region_dim
        self._pruned.setDetectorParameters(params)
        return self._pruned

    def find(self, image: np.ndarray | Frame) -> list[tuple[int, np.ndarray]]:
        """Where the markers are in the whole frame, roughly: each id with its unrefined corners
        (4, 2) [px], found with one adaptive threshold (:data:`FIND_THRESHOLD_WINDOW_PX`) instead of
        three. Only to know where to search: the corners that give poses come from a window there
        (:meth:`detect`), which finds what the whole frame would."""
        gray = image.gray() if isinstance(image, Frame) else image
        corners, ids, _ = self._finder.detectMarkers(gray)
        if ids is None:
            return []
        return [(int(i), c.reshape(4, 2)) for i, c in zip(ids.reshape(-1).tolist(), corners, strict=True)]

    @staticmethod
    def _gray_crop(image: np.ndarray | Frame, region: Region) -> tuple[np.ndarray, bool]:
        """A region in grayscale (what the detector sees), and whether it is an array of its own
        (else a view into a buffer the next frame overwrites)."""
        x0, y0, x1, y1 = region
        if isinstance(image, Frame):
            return image.gray_region(x0, y0, x1, y1), not image.is_gray
        return image[y0:y1, x0:x1], False

    def detect(self, image: np.ndarray | Frame, sizes_m: dict[int, float],
               regions: Sequence[Region | SearchWindow] | None = None) -> tuple[list[Detection], list[int]]:
        """Detections of the markers whose size is known, and the ids of the unknown ones, in the
        whole frame (a grayscale image or a decoded :class:`Frame`) or (``regions``) in those
        rectangles of it only. A marker found in several regions takes its corners from its own
        window (:class:`SearchWindow`), else from the first region that holds it. Regions that
        overlap are searched as one rectangle (:func:`merge_windows`); a region whose pixels are
        the ones it had when last searched reuses what was found there."""
        out: list[Detection] = []
        unknown: list[int] = []
        all_solved = self._solved
        for mid, c in self._corners(image, regions):
            size = sizes_m.get(mid)
            if size is None:
                unknown.append(mid)
                continue
            key = c.tobytes()
            solved = all_solved.get(mid)
            if solved is not None and solved[0] == key and solved[1] == size:
                out.append(solved[2])  # the same corners as in the last frame: the same poses
                continue
            corners = c.reshape(4, 2)  # ArUco's float32 corners
            img_pts = corners.astype(np.float64)
            obj_pts = self._object_points.get(size)
            if obj_pts is None:
                obj_pts = self._object_points[size] = marker_object_points(size)
            n, rvecs, tvecs, errs = cv2.solvePnPGeneric(obj_pts, img_pts, self._K, self._dist,
                                                        flags=_IPPE_SQUARE)
            if n < 1:
                continue
            first = _pose(rvecs[0], tvecs[0])
            if n > 1:
                e0, e1 = errs.ravel().tolist()[:2]
                det = Detection(mid, (first, _pose(rvecs[1], tvecs[1])), (e0, e1),
                                abs(cv2.contourArea(corners)), img_pts)
            else:
                e0 = float(errs.flat[0])
                det = Detection(mid, (first, first), (e0, e0), abs(cv2.contourArea(corners)), img_pts)
            all_solved[mid] = (key, size, det)
            out.append(det)
        return out, unknown


@dataclass
class MarkerSearch:
    """Where to look for the markers in the next frame: one window per marker, around where its
    last two detections say it goes (constant velocity).

    A window reaches ``margin`` marker sizes plus ``pad_px`` beyond the predicted corners (and the
    last ones): enough that ArUco, which groups every square candidate whose corners lie within
    about half a marker side of another's, sees in the window the candidates it sees in the whole
    frame, so a window finds the corners the whole frame would (measured on the demos: smaller
    windows find the hand marker in frames where the whole frame does not). A marker missing from
    its window is looked for, in the same frame, in a window ``retry_scale`` times as wide
    (:meth:`retry_regions`). A marker that stays missing is looked for where it was last seen, in
    a window that grows by ``gone_growth`` sizes per frame up to ``gone_max`` sizes; the whole
    frame is searched on the first frame, whenever no marker is in view, and every ``full_every``
    frames, which finds new markers and ones that come back far from where they went missing (at
    most ``full_every`` frames late).
    """

    width: int
    height: int
    margin: float = 0.5
    pad_px: float = 24.0
    retry_scale: float = 2.0
    gone_growth: float = 0.5
    gone_max: float = 1.5
    full_every: int = 30
    _bounds: dict[int, tuple[list[float], list[float]]] = field(default_factory=dict)
    """Per marker in view, the x and the y of its last corners [px]."""
    _gone: dict[int, tuple[list[float], list[float]]] = field(default_factory=dict)
    _prev_bounds: dict[int, tuple[list[float], list[float]]] = field(default_factory=dict)
    _missing: dict[int, int] = field(default_factory=dict)
    _boxes: dict[int, tuple[float, float, float, float, float]] = field(default_factory=dict)
    """Per marker in view, the rectangle x0, y0, x1, y1 [px] of its last corners and where they go
    at their last speed, and the larger side of its last corners' rectangle [px] (what a window
    pads by), computed once per detection."""
    _frame: int = 0

    def regions(self) -> list[SearchWindow] | None:
        """The windows to search in this frame, or None for the whole frame (the tracker then
        searches the windows too where :meth:`in_view` says markers are, and looks for new markers
        with :meth:`MarkerDetector.find`)."""
        if not self._bounds or self._frame % self.full_every == 0:
            return None
        return self.windows()

    def in_view(self) -> bool:
        """Whether a marker was seen in the last frame (else there is no window to search)."""
        return bool(self._bounds)

    def window_at(self, marker_id: int, corners: np.ndarray) -> SearchWindow:
        """The window of a marker found at ``corners`` (4, 2) [px] (by :meth:`MarkerDetector.find`)
        but not in a window of its own: as wide as a window around its last corners."""
        xy = np.asarray(corners, dtype=np.float64).reshape(4, 2)
        x0, y0 = float(xy[:, 0].min()), float(xy[:, 1].min())
        x1, y1 = float(xy[:, 0].max()), float(xy[:, 1].max())
        pad = self.margin * max(x1 - x0, y1 - y0) + self.pad_px
        return SearchWindow(self._clip(x0 - pad, y0 - pad, x1 + pad, y1 + pad), marker_id)

    def windows(self) -> list[SearchWindow]:
        """One window per marker in view, and one where each missing marker was last seen."""
        windows = [SearchWindow(self._window(mid, self.margin, self.pad_px), mid) for mid in self._bounds]
        for mid, (xs, ys) in self._gone.items():
            x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
            grow = min(self.gone_max, self.margin + self.gone_growth * self._missing.get(mid, 0))
            pad = grow * max(x1 - x0, y1 - y0) + self.pad_px
            windows.append(SearchWindow(self._clip(x0 - pad, y0 - pad, x1 + pad, y1 + pad), mid))
        return windows

    def missing(self, detections: Sequence[Detection]) -> list[int]:
        """The markers of the previous frame that these detections lack."""
        seen = {d.marker_id for d in detections}
        return [mid for mid in self._bounds if mid not in seen]

    def retry_regions(self, marker_ids: Sequence[int]) -> list[SearchWindow]:
        """Wider windows for markers their first window did not find."""
        return [SearchWindow(self._window(mid, self.retry_scale * self.margin, self.retry_scale * self.pad_px), mid)
                for mid in marker_ids if mid in self._bounds]

    def complete(self, detections: Sequence[Detection], searched: Sequence[object] | None) -> bool:
        """Whether a search found every marker of the previous frame (else: search the whole frame)."""
        return searched is None or not self.missing(detections)

    def update(self, detections: Sequence[Detection]) -> None:
        """Record this frame's detections (from the whole frame or the windows)."""
        seen: dict[int, tuple[list[float], list[float]]] = {}
        for d in detections:
            if d.corners_px is not None:
                xy = np.asarray(d.corners_px).ravel().tolist()  # x0, y0, x1, y1, ...
                seen[d.marker_id] = (xy[0::2], xy[1::2])
        for mid in list(self._bounds) + list(self._missing):
            if mid not in seen:
                self._missing[mid] = self._missing.get(mid, 0) + 1
                if mid in self._bounds:
                    self._gone[mid] = self._bounds.pop(mid)
        self._prev_bounds = {mid: self._bounds[mid] for mid in seen if mid in self._bounds}
        boxes = self._boxes
        for mid in [m for m in boxes if m not in seen]:
            del boxes[mid]
        for mid, bounds in seen.items():
            self._bounds[mid] = bounds
            self._missing.pop(mid, None)
            self._gone.pop(mid, None)
            xs, ys = bounds
            x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
            side = max(x1 - x0, y1 - y0)
            prev = self._prev_bounds.get(mid)
            if prev is not None:  # where it goes at its last speed
                px, py = prev
                ax = (2 * xs[0] - px[0], 2 * xs[1] - px[1], 2 * xs[2] - px[2], 2 * xs[3] - px[3])
                ay = (2 * ys[0] - py[0], 2 * ys[1] - py[1], 2 * ys[2] - py[2], 2 * ys[3] - py[3])
                x0, x1, y0, y1 = min(x0, *ax), max(x1, *ax), min(y0, *ay), max(y1, *ay)
            boxes[mid] = (x0, y0, x1, y1, side)
        self._frame += 1

    def _window(self, mid: int, margin: float, pad_px: float) -> Region:
        x0, y0, x1, y1, side = self._boxes[mid]
        pad = margin * side + pad_px
        return self._clip(x0 - pad, y0 - pad, x1 + pad, y1 + pad)

    def _clip(self, x0: float, y0: float, x1: float, y1: float) -> Region:
        return (max(0, int(x0)), max(0, int(y0)), min(self.width, math.ceil(x1) + 1),
                min(self.height, math.ceil(y1) + 1))


_IPPE_SQUARE = cv2.SOLVEPNP_IPPE_SQUARE
_LAST_ROW = np.array([0.0, 0.0, 0.0, 1.0])


def _pose(rvec: np.ndarray, tvec: np.ndarray) -> Array:
    T = np.empty((4, 4))
    cv2.Rodrigues(rvec, T[:3, :3])  # written in place
    T[:3, 3:] = tvec
    T[3] = _LAST_ROW
    return T
