"""Perception: ArUco tracking of a demonstration video into a TrackSet (DESIGN.md section 1)."""

from .aruco import Detection, MarkerDetector
from .camera import DEFAULT_CAMERA, CameraModel, load_camera
from .errors import PerceptionError
from .tracker import MarkerLog, MarkerTracks, TrackerParams, track_markers, track_video
from .video import VideoInfo, open_video

__all__ = [
    "DEFAULT_CAMERA", "CameraModel", "Detection", "MarkerDetector", "MarkerLog", "MarkerTracks",
    "PerceptionError", "TrackerParams", "VideoInfo", "load_camera", "open_video", "track_markers",
    "track_video",
]
