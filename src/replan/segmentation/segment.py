"""Segmentation (paper section II-A): TrackSet -> Interaction Units, key instants, target poses.

1. MI(hand, object)(t) per tracked object; the hand interacts with an object where MI exceeds
   ``mi_on_bits``; runs merged while the hand keeps holding it form Interaction Units.
2. In each unit, the background object o_bkg is the other object that o_m comes closest to
   (the window-mean distance below ``d_th_oo_m`` longest); each stretch below the threshold is
   an object-object phase, whose first frame is the approach key instant.
3. Key instants in a phase are the minima of the smoothed MI with enough prominence (minima in
   the approach's own slow-down excluded); their target poses are T_bkg_m, averaged over a few
   frames.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import find_peaks
from scipy.spatial.transform import Rotation

from replan.catalog import Catalog
from replan.geometry import Array, invert, make_pose
from replan.tracks import TrackSet

from .distance import oo_distance, window_mean
from .keyposes import KeyInstant, KeyPoses, Segment, Unit
from .params import SegmentationError, SegmentationParams
from .signals import fill_nan, hand_object_mi, runs, smooth
from .units import InteractionUnit, find_units, resolve_overlaps


@dataclass(frozen=True, eq=False)
class UnitSignals:
    """The signals behind one unit, for plots and inspection."""

    o_m: str
    o_bkg: str | None
    mi_bits: Array
    mi_smooth_bits: Array
    distance_mean_m: Array | None


@dataclass(frozen=True, eq=False)
class SegmentationResult:
    keyposes: KeyPoses
    timestamps_s: Array
    signals: tuple[UnitSignals, ...]


def hand_name(tracks: TrackSet, catalog: Catalog) -> str:
    hands = [s.name for s in catalog.objects.values() if s.kind == "hand"]
    for h in hands:
        if h in tracks and np.any(tracks.valid_of(h)):
            return h
    markers = ", ".join(str(m.id) for h in hands for m in catalog.get(h).markers)
    raise SegmentationError(f"the hand (marker {markers or '?'}) is never tracked, so no interaction "
                            f"can be found; tracked: {', '.join(tracks.names) or 'nothing'}")


def segment(tracks: TrackSet, catalog: Catalog, params: SegmentationParams = SegmentationParams()) -> KeyPoses:
    """The key poses of a demonstration (see the module docstring)."""
    return segment_with_signals(tracks, catalog, params).keyposes


def segment_with_signals(tracks: TrackSet, catalog: Catalog,
                         params: SegmentationParams = SegmentationParams()) -> SegmentationResult:
    warnings = [str(w) for w in tracks.meta.get("warnings", ())]
    hand = hand_name(tracks, catalog)
    fps = tracks.fps
    objects = [n for n in tracks.names if n in catalog and catalog.get(n).kind == "object"]
    if not objects:
        raise SegmentationError(f"no object tracked besides the hand (tracked: {', '.join(tracks.names)})")
    p_hand = fill_nan(tracks.position(hand))
    mi: dict[str, Array] = {}
    found: list[InteractionUnit] = []
    for obj in objects:
        p_obj = fill_nan(tracks.position(obj))
        mi[obj] = hand_object_mi(p_hand, p_obj, params.window, params.bin_m)
        found += find_units(obj, mi[obj], p_hand, p_obj, fps, params)
    units = resolve_overlaps(found)
    if not units:
        peaks = ", ".join(f"{o} (max {np.nanmax(np.nan_to_num(mi[o])):.1f} bits)" for o in objects)
        raise SegmentationError(
            f"the hand moved no object: MI(hand, object) never stayed above {params.mi_on_bits} bits "
            f"for {params.min_interaction_s} s while the object moved; {peaks}")
    out_units: list[Unit] = []
    signals: list[UnitSignals] = []
    distances: dict[tuple[str, str], Array] = {}
    for u in units:
        unit, sig, w = _unit(u, tracks, catalog, hand, mi[u.obj], params, objects, distances)
        warnings += w
        signals.append(sig)
        if unit is not None:
            out_units.append(unit)
    if not any(u.segments for u in out_units):
        not_seen = _not_seen(tracks, catalog)
        moved = "; ".join(f"{u.obj} in frames {u.first}-{u.last}" for u in units)
        raise SegmentationError(
            f"the hand moved {moved}, but it never came within {params.d_th_oo_m} m of another "
            f"tracked object" + (f"; never seen in the video: {not_seen}" if not_seen else "")
            + "; is a background object's marker hidden or missing from the catalog?")
    kp = KeyPoses(tuple(out_units), params, fps, tracks.n_frames, str(tracks.meta.get("source", "")),
                  tuple(dict.fromkeys(warnings)))
    return SegmentationResult(kp, tracks.timestamps_s, tuple(signals))


def _not_seen(tracks: TrackSet, catalog: Catalog) -> str:
    names = [n for n in tracks.meta.get("not_seen", ()) if n in catalog and catalog.get(n).kind == "object"]
    return ", ".join(f"{n} (marker {', '.join(str(m.id) for m in catalog.get(n).markers)})" for n in names)


def _unit(u: InteractionUnit, tracks: TrackSet, catalog: Catalog, hand: str, mi: Array,
          params: SegmentationParams, objects: list[str],
          distances: dict[tuple[str, str], Array]) -> tuple[Unit | None, UnitSignals, list[str]]:
    warnings: list[str] = []
    t = tracks.timestamps_s
    mis = smooth(mi, params.smooth_frames)
    spec_m = catalog.get(u.obj)
    best: tuple[int, str, Array] | None = None
    for bkg in objects:
        if bkg == u.obj:
            continue
        if (u.obj, bkg) not in distances:
            d = oo_distance(tracks.pose(u.obj), tracks.pose(bkg), spec_m, catalog.get(bkg))
            distances[u.obj, bkg] = window_mean(d, params.window)
        dm = distances[u.obj, bkg]
        near = int(np.sum(np.nan_to_num(dm[u.first:u.last + 1], nan=np.inf) < params.d_th_oo_m))
        if near and (best is None or near > best[0]):
            best = (near, bkg, dm)
    span = f"frames {u.first}-{u.last}"
    if best is None:
        warnings.append(f"{u.obj} moved with the hand in {span} but came within {params.d_th_oo_m} m "
                        f"of no other tracked object: no trajectory for it")
        unit = Unit(u.obj, u.first, u.last, float(t[u.first]), float(t[u.last]), u.released, ())
        return unit, UnitSignals(u.obj, None, mi, mis, None), warnings
    _, bkg, dm = best
    minima, _ = find_peaks(-mis, prominence=params.min_prominence_bits)
    min_len = max(1, round(params.min_interaction_s * tracks.fps))
    below = np.zeros(len(dm), dtype=bool)
    below[u.first:u.last + 1] = np.nan_to_num(dm[u.first:u.last + 1], nan=np.inf) < params.d_th_oo_m
    segments = []
    for a, b in runs(below):
        if b - a + 1 < min_len:
            continue
        frames = [a] + [int(k) for k in minima if a + params.approach_merge_frames < k <= b]
        keys = []
        for i, k in enumerate(frames):
            T, notes = _target_pose(tracks, catalog, u.obj, bkg, hand, k, params)
            for n in notes:
                warnings.append(f"key instant at frame {k}: {n}")
            keys.append(KeyInstant(k, float(t[k]), "approach" if i == 0 else "mi-minimum", T,
                                   float(mis[k]), float(dm[k]), tuple(notes)))
        segments.append(Segment(u.obj, bkg, int(a), int(b), tuple(keys)))
    unit = Unit(u.obj, u.first, u.last, float(t[u.first]), float(t[u.last]), u.released, tuple(segments))
    for name in (hand, u.obj, bkg):
        gaps = runs(~tracks.valid_of(name)[u.first:u.last + 1])
        for g0, g1 in gaps:
            warnings.append(f"{name} not tracked in frames {u.first + g0}-{u.first + g1} during the "
                            f"interaction ({(g1 - g0 + 1) / tracks.fps:.1f} s): the plan may miss or "
                            f"misplace key poses there")
    return unit, UnitSignals(u.obj, bkg, mi, mis, dm), warnings


def _target_pose(tracks: TrackSet, catalog: Catalog, o_m: str, o_bkg: str, hand: str, k: int,
                 params: SegmentationParams) -> tuple[Array, list[str]]:
    """T_bkg_m at frame ``k``, averaged over the valid frames of a small window around it."""
    h = params.pose_avg_frames // 2
    lo, hi = max(0, k - h), min(tracks.n_frames, k + h + 1)
    ok = tracks.valid_of(o_m)[lo:hi] & tracks.valid_of(o_bkg)[lo:hi]
    notes = []
    if not np.any(ok):
        both = np.flatnonzero(tracks.valid_of(o_m) & tracks.valid_of(o_bkg))
        if len(both) == 0:
            raise SegmentationError(f"{o_m} and {o_bkg} are never tracked at the same time")
        near = int(both[np.argmin(np.abs(both - k))])
        notes.append(f"{o_m} or {o_bkg} not tracked here; pose taken from frame {near}")
        lo, hi, ok = near, near + 1, np.array([True])
    frames = np.arange(lo, hi)[ok]
    if np.mean(tracks.observed_of(o_m)[lo:hi]) < 0.5 and not notes:
        notes.append(f"{o_m} mostly interpolated over a tracking gap here")
    T_body_ref = make_pose(t=catalog.get(o_m).reference_point_m)
    Ts = np.stack([invert(tracks.pose(o_bkg)[f]) @ tracks.pose(o_m)[f] @ T_body_ref for f in frames])
    T = np.eye(4)
    T[:3, :3] = Rotation.from_matrix(Ts[:, :3, :3]).mean().as_matrix()
    T[:3, 3] = Ts[:, :3, 3].mean(axis=0)
    return T, notes
