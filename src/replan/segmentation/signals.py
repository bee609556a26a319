"""Signals of the segmentation computed from a TrackSet: MI(hand, object) and distances."""

from __future__ import annotations

import numpy as np
from scipy.ndimage import uniform_filter1d

from replan.geometry import Array

from .mi import sliding_mi


def fill_nan(x: Array) -> Array:
    """Positions with NaN runs replaced by linear interpolation (held at the ends), per column."""
    x = np.array(x, dtype=float, copy=True)
    cols = x.reshape(len(x), -1)
    idx = np.arange(len(x))
    for j in range(cols.shape[1]):
        ok = np.isfinite(cols[:, j])
        if not np.any(ok):
            cols[:, j] = 0.0
        elif not np.all(ok):
            cols[:, j] = np.interp(idx, idx[ok], cols[ok, j])
    return cols.reshape(x.shape)


def hand_object_mi(p_hand: Array, p_obj: Array, window: int, bin_m: float) -> Array:
    """MI(t) [bits] of two (N, 3) position tracks, NaN where the window is not full."""
    return sliding_mi(fill_nan(p_hand), fill_nan(p_obj), window, bin_m)


def smooth(x: Array, frames: int) -> Array:
    """Centred moving average (NaN counted as 0) of ``frames`` samples."""
    if frames <= 1:
        return np.nan_to_num(np.asarray(x, dtype=float))
    return np.asarray(uniform_filter1d(np.nan_to_num(np.asarray(x, dtype=float)), frames, mode="nearest"),
                      dtype=float)


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) frames of each run of True."""
    m = np.concatenate([[False], np.asarray(mask, dtype=bool), [False]])
    d = np.diff(m.astype(int))
    return list(zip(np.flatnonzero(d == 1).tolist(), (np.flatnonzero(d == -1) - 1).tolist(), strict=True))
