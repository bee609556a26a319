"""Tracking a video: ArUco markers -> the 6D poses of the hand and every object (a TrackSet).

Per frame: detect the markers, solve both IPPE poses of each. After the stream: choose each
marker's pose candidates consistently over time, drop isolated spikes, express every body in
the world frame (the table's body frame, from its marker, assuming a static camera by default),
fill short gaps (and gaps of bodies that did not move) and flag the rest.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation
from tqdm import tqdm

from replan.catalog import Catalog
from replan.catalog.catalog import T_body_marker
from replan.geometry import Array, invert
from replan.tracks import TrackSet

from .aruco import Detection, MarkerDetector, MarkerSearch
from .camera import DEFAULT_CAMERA, CameraModel
from .cleanup import choose_consistent, fill_gaps, reject_outliers
from .errors import PerceptionError
from .video import Frame, decoded_frames, frames_of, open_video

Progress = Callable[[float], None]


@dataclass(frozen=True)
class TrackerParams:
    """Tracking options (all recorded in the track file's metadata)."""

    dictionary: str = "DICT_4X4_50"
    corner_refinement: str = "subpix"
    """ArUco corner refinement: subpix, apriltag, contour or none (see ``perception.aruco``)."""
    max_gap_s: float = 0.5
    """Gaps up to this long are interpolated; longer ones are flagged (unless the body did not move)."""
    static_camera: bool = True
    """The camera does not move: the world frame is the table marker's pose averaged over the video."""
    deg_per_px: float = 10.0
    """IPPE choice: degrees of rotation jump worth one pixel of reprojection error."""
    search_regions: bool = True
    """Detect each marker in a window ahead of its last motion, the whole frame when one is lost
    and every 30 frames (see ``perception.aruco.MarkerSearch``); False: the whole frame every frame."""
    decode_ahead: bool = True
    """Decode the next frames in a thread while detecting in this one, where the process may run
    on more than one CPU (on one, the thread would only cost: about 10 % more CPU time)."""

    def __post_init__(self) -> None:
        if self.max_gap_s < 0:
            raise PerceptionError(f"max_gap_s must be >= 0, got {self.max_gap_s}")


@dataclass
class MarkerLog:
    """Where one marker was detected: frame indices, both IPPE candidates ``T_cam_marker`` (best
    first), their reprojection errors [px] and the marker's image area [px^2], per detection."""

    frames: list[int]
    poses: list[tuple[Array, Array]]
    errors: list[tuple[float, float]]
    areas: list[float]


@dataclass(frozen=True)
class MarkerTracks:
    """The per-marker result of a video, before bodies and the world frame (:func:`track_markers`)."""

    logs: dict[int, MarkerLog]
    T_cam_marker: dict[int, Array]
    """Per marker, (n_frames, 4, 4): the candidate chosen consistently over time; NaN where the
    marker was not seen or its pose was rejected as a spike."""
    n_frames: int
    fps: float
    camera: CameraModel
    """The intrinsics used (scaled to the video's size where needed)."""
    warnings: tuple[str, ...]
    video_meta: dict[str, object]


def track_video(video: str | Path, catalog: Catalog, camera: CameraModel | None = None,
                params: TrackerParams = TrackerParams(), progress: Progress | None = None) -> TrackSet:
    """The TrackSet of a video; see the module docstring. Never loads the whole video."""
    m = track_markers(video, catalog, camera, params, progress)
    return _assemble(m.T_cam_marker, m.logs, catalog, m.n_frames, m.fps, m.camera, params,
                     list(m.warnings), m.video_meta)


def track_markers(video: str | Path, catalog: Catalog, camera: CameraModel | None = None,
                  params: TrackerParams = TrackerParams(), progress: Progress | None = None) -> MarkerTracks:
    """Every catalog marker's poses in the camera frame, frame by frame (the first half of
    :func:`track_video`)."""
    cap, info = open_video(video)
    warnings: list[str] = []
    cam = camera or DEFAULT_CAMERA
    if (cam.image_width, cam.image_height) != (info.width, info.height):
        if abs(cam.image_width / cam.image_height - info.width / info.height) > 0.01:
            cap.release()
            raise PerceptionError(
                f"camera intrinsics are for {cam.image_width}x{cam.image_height} but {video} is "
                f"{info.width}x{info.height} (another aspect ratio): give its own camera YAML")
        warnings.append(f"camera intrinsics scaled from {cam.image_width}x{cam.image_height} "
                        f"to the video's {info.width}x{info.height}")
        cam = cam.scaled_to(info.width, info.height)
    sizes = {m.id: m.size_m for spec in catalog.objects.values() for m in spec.markers}
    detector = MarkerDetector(cam, params.dictionary, params.corner_refinement)
    logs: dict[int, MarkerLog] = {}
    unknown: dict[int, list[int]] = {}
    n = 0
    total = info.n_frames if info.n_frames > 0 else None
    search = MarkerSearch(info.width, info.height) if params.search_regions else None
    ahead = params.decode_ahead and _usable_cpus() > 1
    frames: Iterator[Frame] = decoded_frames(cap) if ahead else frames_of(cap)
    try:
        for frame in tqdm(frames, total=total, desc="track", unit="frame", leave=False, disable=None):
            regions = search.regions() if search is not None else None
            finding = search is not None and regions is None and search.in_view()
            if finding:  # the periodic look for new markers: the known ones in their windows
                assert search is not None
                regions = search.windows()
            dets, unk = detector.detect(frame, sizes, regions)
            if search is not None and regions is not None:
                missing = search.missing(dets)
                if missing:  # a marker left its window, or is hidden: look in a wider one
                    more, more_unk = detector.detect(frame, sizes, search.retry_regions(missing))
                    dets += [d for d in more if d.marker_id in missing]
                    unk += [u for u in more_unk if u not in unk]
            if finding:
                assert search is not None
                dets, unk = _find_new(detector, search, frame, sizes, dets, unk)
            if search is not None:
                search.update(dets)
            for d in dets:
                log = logs.get(d.marker_id)
                if log is None:
                    log = logs[d.marker_id] = MarkerLog([], [], [], [])
                log.frames.append(n)
                log.poses.append(d.poses)
                log.errors.append(d.errors_px)
                log.areas.append(d.area_px)
            for u in unk:
                unknown.setdefault(u, []).append(n)
            n += 1
            if progress is not None and total and n % 30 == 0:
                progress(min(n / total, 1.0))
    finally:
        close = getattr(frames, "close", None)
        if close is not None:
            close()
        cap.release()
    if n == 0:
        raise PerceptionError(f"{video}: no frame could be decoded; is it a video?")
    if not logs:
        if unknown:
            raise PerceptionError(
                f"{video}: marker id(s) {', '.join(map(str, sorted(unknown)))} seen, but none belongs "
                f"to the catalog (its markers: {_catalog_markers(catalog)}); give a matching --catalog")
        raise PerceptionError(
            f"{video}: no ArUco marker ({params.dictionary}) found in any of its {n} frames")
    for u, seen_in in sorted(unknown.items()):
        warnings.append(f"marker id {u} seen in {len(seen_in)} frames ({seen_in[0]}-{seen_in[-1]}) "
                        f"belongs to no catalog object; ignored")
    T_cam_marker = _choose_marker_poses(logs, n, params.deg_per_px)
    return MarkerTracks(logs, T_cam_marker, n, info.fps, cam, tuple(warnings),
                        {"source": str(video), "width": info.width, "height": info.height})


def _find_new(detector: MarkerDetector, search: MarkerSearch, frame: Frame, sizes: dict[int, float],
              dets: list[Detection], unk: list[int]) -> tuple[list[Detection], list[int]]:
    """This frame's detections in the windows of the known markers (``dets``, ``unk``) completed
    by the markers :meth:`MarkerDetector.find` sees elsewhere in the whole frame: each detected in
    a window of its own there (so its corners are the ones the whole frame gives); one that its
    window does not confirm makes the whole frame searched as before, with all three thresholds."""
    seen = {d.marker_id for d in dets}
    new = [(mid, c) for mid, c in detector.find(frame) if mid not in seen]
    unk = unk + [mid for mid, _ in new if mid not in sizes and mid not in unk]
    windows = [search.window_at(mid, c) for mid, c in new if mid in sizes]
    if not windows:
        return dets, unk
    more, more_unk = detector.detect(frame, sizes, windows)
    wanted = {w.marker_id for w in windows}
    if not wanted <= {d.marker_id for d in more}:
        return detector.detect(frame, sizes, None)
    return dets + [d for d in more if d.marker_id in wanted], unk + [u for u in more_unk if u not in unk]


def _usable_cpus() -> int:
    """The CPUs this process may run on."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def _catalog_markers(catalog: Catalog) -> str:
    return ", ".join(f"{m.id} ({s.name})" for s in catalog.objects.values() for m in s.markers)


def _choose_marker_poses(logs: dict[int, MarkerLog], n: int, deg_per_px: float) -> dict[int, Array]:
    out: dict[int, Array] = {}
    for mid, log in logs.items():
        cands = np.array(log.poses)
        path = choose_consistent(cands, np.array(log.errors), deg_per_px)
        T = np.full((n, 4, 4), np.nan)
        frames = np.array(log.frames)
        T[frames] = cands[np.arange(len(frames)), path]
        valid = np.zeros(n, dtype=bool)
        valid[frames] = True
        valid = reject_outliers(T, valid)
        T[~valid] = np.nan
        out[mid] = T
    return out


def _robust_mean_pose(T: Array) -> Array:
    """Median translation and mean rotation of the poses within 2 cm of the median."""
    p = T[:, :3, 3]
    med = np.median(p, axis=0)
    keep = np.linalg.norm(p - med, axis=1) < 0.02
    if not np.any(keep):
        keep = np.ones(len(T), dtype=bool)
    out = np.eye(4)
    out[:3, :3] = Rotation.from_matrix(T[keep, :3, :3]).mean().as_matrix()
    out[:3, 3] = np.median(p[keep], axis=0)
    return out


def _assemble(T_cam_marker: dict[int, Array], logs: dict[int, MarkerLog], catalog: Catalog, n: int,
              fps: float, cam: CameraModel, params: TrackerParams, warnings: list[str],
              video_meta: dict[str, object]) -> TrackSet:
    # per body: the poses T_cam_body from its biggest visible marker in each frame
    T_cam_body: dict[str, Array] = {}
    not_seen: list[str] = []
    for spec in catalog.objects.values():
        seen = [m for m in spec.markers if m.id in T_cam_marker]
        if not seen:
            if spec.markers:
                not_seen.append(spec.name)
            continue
        area = np.zeros((len(seen), n))
        cands = np.full((len(seen), n, 4, 4), np.nan)
        for j, m in enumerate(seen):
            log = logs[m.id]
            area[j, log.frames] = log.areas
            T = T_cam_marker[m.id]
            ok = np.isfinite(T[:, 0, 0])
            area[j, ~ok] = 0.0
            cands[j, ok] = T[ok] @ invert(T_body_marker(m))
        best = np.argmax(area, axis=0)
        T_cam_body[spec.name] = cands[best, np.arange(n)]
    tables = [s.name for s in catalog.objects.values() if s.kind == "table" and s.name in T_cam_body]
    world = "camera"
    T_world_cam = np.repeat(np.eye(4)[None], n, axis=0)
    if tables:
        T_tab = T_cam_body[tables[0]]
        ok = np.isfinite(T_tab[:, 0, 0])
        world = "table"
        if params.static_camera:
            T_world_cam[:] = invert(_robust_mean_pose(T_tab[ok]))
        else:
            T_fill, v, _ = fill_gaps(tables[0], T_tab, ok, fps, np.inf)
            T_world_cam[v] = np.linalg.inv(T_fill[v])
            T_world_cam[~v] = invert(_robust_mean_pose(T_tab[ok]))
    else:
        warnings.append("no table marker seen: poses are in the camera frame (z is not up)")
    names, poses, valid, observed, gaps = [], [], [], [], []
    for name, T in T_cam_body.items():
        T_w = T_world_cam @ T
        obs = np.isfinite(T_w[:, 0, 0])
        T_f, v, body_gaps = fill_gaps(name, T_w, obs, fps, params.max_gap_s)
        names.append(name)
        poses.append(T_f)
        valid.append(v)
        observed.append(obs)
        gaps += body_gaps
    for g in gaps:
        if not g.filled and g.reason != "never seen":
            warnings.append(f"{g.body} not tracked in frames {g.first}-{g.last} "
                            f"({g.duration_s:.1f} s): {g.reason}")
    if world == "table":
        warnings += _below_table(names, poses, valid, catalog)
    meta = {
        **video_meta, "kind": "video", "fps": fps, "n_frames": n, "camera": asdict(cam),
        "tracker": asdict(params), "gaps": [g.to_dict() for g in gaps], "not_seen": not_seen,
        "warnings": warnings,
    }
    t = np.arange(n) / fps
    return TrackSet(t, tuple(names), np.stack(poses), np.stack(valid), np.stack(observed), world, meta)


def _below_table(names: list[str], poses: list[Array], valid: list[np.ndarray], catalog: Catalog) -> list[str]:
    """Objects that sit clearly below the table top: a wrong marker size or transform."""
    out = []
    for name, T, v in zip(names, poses, valid, strict=True):
        spec = catalog.get(name)
        if spec.kind != "object" or spec.body is None or not np.any(v):
            continue
        z0 = -spec.body.size_m[2] if spec.body.shape == "box" and spec.body.origin == "top" else 0.0
        z = float(np.median(T[v, 2, 3])) + z0
        if z < -0.03:
            size = ", ".join(f"{m.size_m} m" for m in spec.markers)
            out.append(f"{name} appears {abs(z) * 100:.0f} cm below the table top: check its marker "
                       f"size ({size}) and placement in the catalog")
    return out
