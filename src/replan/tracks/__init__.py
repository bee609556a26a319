"""Tracks: per-frame 6D poses of the hand and the objects in one world frame (.npz, CSV)."""

from .csvio import CSV_COLUMNS, load_csv
from .trackset import TrackError, TrackSet

__all__ = ["CSV_COLUMNS", "TrackError", "TrackSet", "load_csv", "load_tracks"]


def load_tracks(path: str) -> TrackSet:
    """A TrackSet from ``.npz`` (replan's format) or ``.csv`` (motion capture), by extension."""
    if str(path).lower().endswith(".csv"):
        return load_csv(path)
    return TrackSet.load(path)
