"""Parameters of the segmentation (paper section II-A), all recorded in keyposes.json."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

from replan.errors import ReplanError


class SegmentationError(ReplanError):
    """Tracks cannot be segmented into a plan (nothing moved, no background object, ...)."""


@dataclass(frozen=True)
class SegmentationParams:
    """Every threshold of the segmentation; defaults are the paper's where it gives them."""

    bin_m: float = 0.01
    """Histogram bin width per axis [m]; bins are anchored at 0, so a still object gives MI = 0."""
    window: int = 31
    """Centred window w [frames] of the MI and of the mean object-object distance (odd)."""
    d_th_oo_m: float = 0.10
    """Approach threshold on the window-mean o_m to o_bkg distance [m]."""
    mi_on_bits: float = 3.0
    """Hand-object interaction where MI exceeds this [bits]. 0 in the paper's noise-free terms; a
    still object whose noisy position straddles a bin boundary gives up to 1 bit per axis."""
    min_interaction_s: float = 0.5
    """Shorter stretches of MI above ``mi_on_bits`` are not interactions [s]."""
    min_motion_m: float = 0.03
    """An object that never moves this far during an interaction was not moved by the hand [m]."""
    release_distance_m: float = 0.05
    """The hand released o_m when their distance changes this much after the interaction [m]."""
    release_turn_deg: float = 20.0
    """... while o_m stays put: it moves less than ``min_motion_m`` and turns less than this [deg]."""
    smooth_frames: int = 15
    """Moving-average length of the smoothed MI(t) whose minima are key instants [frames]."""
    min_prominence_bits: float = 1.0
    """A minimum of the smoothed MI is a key instant only if this prominent [bits]."""
    approach_merge_frames: int = 31
    """Minima this close after the approach key instant are its own slow-down [frames]."""
    pose_avg_frames: int = 5
    """Target poses are averaged over this many frames around each key instant."""
    place_hold_s: float = 1.0
    """A released object is a place step if the hand held it still where it was let go for at
    least this long [s]; a quicker let-go stays the paper's ``Grasp open``."""
    place_still_m: float = 0.01
    """Still, for ``place_hold_s``: o_m and the hand within this of where o_m came to rest [m]."""
    place_start_m: float = 0.03
    """Set down within this (horizontally) of where it was grasped: back at its start [m]."""
    place_ip_m: float = 0.04
    """Else set down within this (horizontally and in height) of an interaction point [m]."""

    def __post_init__(self) -> None:
        if self.bin_m <= 0:
            raise SegmentationError(f"bin_m must be > 0, got {self.bin_m}")
        if self.window < 3 or self.window % 2 == 0:
            raise SegmentationError(f"window must be an odd number of frames >= 3, got {self.window}")
        for name in ("smooth_frames", "pose_avg_frames"):
            if getattr(self, name) < 1:
                raise SegmentationError(f"{name} must be >= 1, got {getattr(self, name)}")
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, float) and v < 0:
                raise SegmentationError(f"{f.name} must be >= 0, got {v}")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SegmentationParams:
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise SegmentationError(f"unknown segmentation parameter(s) {', '.join(unknown)}; "
                                    f"known: {', '.join(sorted(known))}")
        return cls(**data)
