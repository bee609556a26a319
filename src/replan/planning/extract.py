"""From one demonstration video to exeBT_0 in one call: tracking, segmentation, planning."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.perception import CameraModel, TrackerParams, track_video
from replan.segmentation import KeyPoses, SegmentationParams, SegmentationResult, segment_with_signals
from replan.tracks import TrackSet

from .plan import plan_from_keyposes

ProgressCallback = Callable[[str, float], None]
"""Called with a stage name (``track``, ``segment``, ``plan``) and its fraction done (0..1)."""


@dataclass(frozen=True, eq=False)
class ExtractionResult:
    """Every artifact of the extraction, for the CLI, the pipeline and the web UI."""

    tracks: TrackSet
    keyposes: KeyPoses
    exe: BehaviorTree
    warnings: tuple[str, ...]
    segmentation: SegmentationResult


def extract(video_path: str | Path, catalog: Catalog, camera: CameraModel | None = None,
            tracker: TrackerParams = TrackerParams(), params: SegmentationParams = SegmentationParams(),
            progress: ProgressCallback | None = None) -> ExtractionResult:
    """Track ``video_path``, segment it and build exeBT_0. Errors are ReplanError subclasses
    with a one-line message; what is doubtful but usable is in ``warnings``."""
    def report(stage: str, fraction: float) -> None:
        if progress is not None:
            progress(stage, fraction)

    report("track", 0.0)
    tracks = track_video(video_path, catalog, camera, tracker, lambda f: report("track", f))
    report("track", 1.0)
    report("segment", 0.0)
    seg = segment_with_signals(tracks, catalog, params)
    report("segment", 1.0)
    report("plan", 0.0)
    exe = plan_from_keyposes(seg.keyposes)
    report("plan", 1.0)
    return ExtractionResult(tracks, seg.keyposes, exe, seg.keyposes.warnings, seg)
