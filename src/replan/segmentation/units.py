"""Interaction Units: the stretches where the hand moves an object, whether it lets go, and
whether it set the object down (held it still at rest) before letting go."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replan.geometry import Array

from .params import SegmentationParams
from .signals import runs


@dataclass(frozen=True)
class InteractionUnit:
    """The hand moves ``obj`` in frames ``first..last``; ``released``: it lets go afterwards."""

    obj: str
    first: int
    last: int
    released: bool
    mean_mi_bits: float


def released_between(p_hand: Array, p_obj: Array, a: int, b: int, params: SegmentationParams,
                     R_obj: Array | None = None) -> bool:
    """Whether the hand let go of the object in frames ``a..b``: the hand moved away by
    ``release_distance_m`` while the object stayed within ``min_motion_m`` of where it was at
    ``a`` and, given its (N, 3, 3) rotations ``R_obj``, turned less than ``release_turn_deg``
    from how it was at ``a``. (A distance test alone would be fooled by a marker's depth error on
    the object; a position test alone by a held object turned about a point near its origin, a
    jug tilted back upright about its spout. Frames whose rotation is unknown (NaN) count as
    unturned.)"""
    if b <= a:
        return False
    dh = np.linalg.norm(p_hand[a:b + 1] - p_hand[a], axis=1)
    do = np.linalg.norm(p_obj[a:b + 1] - p_obj[a], axis=1)
    still = do < params.min_motion_m
    if R_obj is not None:
        turn = turned_deg(R_obj[a:b + 1], R_obj[a])
        still &= ~(turn >= params.release_turn_deg)  # NaN: unknown, not turned
    return bool(np.any((dh > params.release_distance_m) & still))


def turned_deg(R: Array, R_ref: Array) -> Array:
    """(N,) angle [deg] of each rotation in ``R`` (N, 3, 3) relative to ``R_ref`` (NaN stays NaN)."""
    cos = (np.einsum("nij,ij->n", R, R_ref) - 1.0) / 2.0  # trace(R_ref^T R) = 1 + 2 cos(angle)
    with np.errstate(invalid="ignore"):
        return np.asarray(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))), dtype=float)


def find_units(obj: str, mi: Array, p_hand: Array, p_obj: Array, fps: float,
               params: SegmentationParams, R_obj: Array | None = None) -> list[InteractionUnit]:
    """The units of one object: runs of MI > ``mi_on_bits`` long enough, merged while the hand
    keeps holding the object (:func:`released_between`, with the object's rotations ``R_obj``
    when known), in which the object moved."""
    on = np.nan_to_num(mi) > params.mi_on_bits
    min_len = max(1, round(params.min_interaction_s * fps))
    cand = [(a, b) for a, b in runs(on) if b - a + 1 >= min_len]
    merged: list[list[int]] = []
    for a, b in cand:
        if merged and not released_between(p_hand, p_obj, merged[-1][1], a, params, R_obj):
            merged[-1][1] = b
            continue
        merged.append([a, b])
    out = []
    n = len(p_obj)
    for i, (a, b) in enumerate(merged):
        seg = p_obj[a:b + 1]
        if np.nanmax(np.linalg.norm(seg - seg[0], axis=1)) < params.min_motion_m:
            continue
        stop = merged[i + 1][0] if i + 1 < len(merged) else n - 1
        released = released_between(p_hand, p_obj, b, stop, params, R_obj)
        out.append(InteractionUnit(obj, int(a), int(b), released, float(np.nanmean(mi[a:b + 1]))))
    return out


def resolve_overlaps(units: list[InteractionUnit]) -> list[InteractionUnit]:
    """One object at a time: of overlapping units, the one with the higher mean MI wins."""
    kept: list[InteractionUnit] = []
    for u in sorted(units, key=lambda u: -u.mean_mi_bits):
        if all(u.last < k.first or u.first > k.last for k in kept):
            kept.append(u)
    return sorted(kept, key=lambda u: u.first)


BLIP_S = 0.3
"""Shorter excursions of a resting object's track are tracking blips, not motion [s]."""
STILL_WINDOW_S = 0.2
"""The window over which the hand must stay put to be still [s]."""
HAND_BLIP_S = 0.15
"""Shorter breaks in the hand's stillness are its marker's noise, not motion [s]."""


@dataclass(frozen=True)
class SetDown:
    """Where a released object came to rest (``frame``) and how long the hand held it still there."""

    frame: int
    held_s: float


def set_down(p_hand: Array, p_obj: Array, a: int, stop: int, fps: float,
             params: SegmentationParams) -> SetDown | None:
    """Whether the hand set the object down in frames ``a..stop``: the object ends at rest
    (within ``place_still_m`` of where it ends), and the hand, still too, held it there for at
    least ``place_hold_s`` before moving away. None for a quicker let-go, or an object still
    moving at ``stop``. Blips of the object's track shorter than :data:`BLIP_S` (the hand
    covering its marker as it lets go) do not count as motion; the hand is still where it stays
    within half of ``place_still_m`` of its mean over :data:`STILL_WINDOW_S`, breaks in that
    shorter than :data:`HAND_BLIP_S` being its marker's noise."""
    if stop - a < 2:
        return None
    tail = max(a, stop - max(2, round(0.2 * fps)))
    p_rest = np.nanmedian(p_obj[tail:stop + 1], axis=0)
    still = np.linalg.norm(p_obj[a:stop + 1] - p_rest, axis=1) < params.place_still_m
    if not still[-1]:
        return None
    blip = max(1, round(BLIP_S * fps))
    for g0, g1 in runs(~still):
        if g0 > 0 and g1 - g0 + 1 <= blip:
            still[g0:g1 + 1] = True
    moving = np.flatnonzero(~still)
    f_obj = a + (int(moving[-1]) + 1 if len(moving) else 0)
    h = max(1, round(STILL_WINDOW_S * fps / 2))
    hand_still = np.zeros(stop + 1 - f_obj, dtype=bool)
    for i, f in enumerate(range(f_obj, stop + 1)):
        w = p_hand[max(a, f - h):f + h + 1]
        hand_still[i] = float(np.max(np.linalg.norm(w - w.mean(axis=0), axis=1))) < params.place_still_m / 2
    hand_blip = max(1, round(HAND_BLIP_S * fps))
    for g0, g1 in runs(~hand_still):
        if g0 > 0 and g1 < len(hand_still) - 1 and g1 - g0 + 1 <= hand_blip:
            hand_still[g0:g1 + 1] = True
    held = [(g0, g1) for g0, g1 in runs(hand_still) if g0 <= blip]  # still when the object came to rest
    if not held or held[0][1] == len(hand_still) - 1:
        return None  # the hand never left: not a release
    g0, g1 = held[0]
    held_s = (g1 - g0 + 1) / fps
    return SetDown(f_obj + g0, held_s) if held_s >= params.place_hold_s else None
