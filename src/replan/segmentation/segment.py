"""Segmentation (paper section II-A): TrackSet -> Interaction Units, key instants, target poses.

1. MI(hand, object)(t) per tracked object; the hand interacts with an object where MI exceeds
   ``mi_on_bits``; runs merged while the hand keeps holding it form Interaction Units.
2. In each unit, the background object o_bkg is the other object that o_m comes closest to
   (the window-mean distance below ``d_th_oo_m`` longest); each stretch below the threshold is
   an object-object phase, whose first frame is the approach key instant.
3. Key instants in a phase are the minima of the smoothed MI with enough prominence (minima in
   the approach's own slow-down excluded); their target poses are T_bkg_m, averaged over a few
   frames.
4. A released unit ends with a place step when the hand set the object down and held it still
   there for ``place_hold_s`` before letting go (:func:`~replan.segmentation.units.set_down`):
   back at its start if it rests within ``place_start_m`` of where it was grasped, else at the
   interaction point of a tracked object (the table included) that its reference point rests
   over (within ``place_ip_m``, as high above it as it stood above the table when grasped).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
from scipy.signal import find_peaks
from scipy.spatial.transform import Rotation

from replan.catalog import Catalog
from replan.geometry import Array, invert, make_pose
from replan.tracks import TrackSet

from .distance import oo_distance, window_mean
from .keyposes import PLACE_START, KeyInstant, KeyPoses, PlaceStep, Segment, Unit
from .params import SegmentationError, SegmentationParams
from .signals import fill_nan, hand_object_mi, runs, smooth
from .units import InteractionUnit, SetDown, find_units, resolve_overlaps, set_down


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
        found += find_units(obj, mi[obj], p_hand, p_obj, fps, params, tracks.pose(obj)[:, :3, :3])
    units = resolve_overlaps(found)
    if not units:
        peaks = ", ".join(f"{o} (max {np.nanmax(np.nan_to_num(mi[o])):.1f} bits)" for o in objects)
        raise SegmentationError(
            f"the hand moved no object: MI(hand, object) never stayed above {params.mi_on_bits} bits "
            f"for {params.min_interaction_s} s while the object moved; {peaks}")
    out_units: list[Unit] = []
    signals: list[UnitSignals] = []
    distances: dict[tuple[str, str], Array] = {}
    for i, u in enumerate(units):
        stop = units[i + 1].first - 1 if i + 1 < len(units) else tracks.n_frames - 1
        unit, sig, w = _unit(u, tracks, catalog, hand, mi[u.obj], params, objects, distances)
        if unit is not None and unit.released:
            unit, w_place = _with_place(unit, tracks, catalog, p_hand, stop, params)
            w += w_place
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


def _ref_points(tracks: TrackSet, catalog: Catalog, obj: str) -> Array:
    """(N, 3) world positions of ``obj``'s reference point (gaps filled)."""
    T_body_ref = make_pose(t=catalog.get(obj).reference_point_m)
    return fill_nan((tracks.pose(obj) @ T_body_ref)[:, :3, 3])


def _with_place(unit: Unit, tracks: TrackSet, catalog: Catalog, p_hand: Array, stop: int,
                params: SegmentationParams) -> tuple[Unit, list[str]]:
    """The unit with its place step, if the hand set the object down before letting go."""
    p_ref = _ref_points(tracks, catalog, unit.obj)
    # from the last key instant on: the object phase may last past the set-down (a jug set down
    # beside the glass stays near it), which would cut short how long the hand was seen holding it
    a = unit.segments[-1].key_instants[-1].frame if unit.segments else unit.first
    down = set_down(p_hand, p_ref, a, stop, tracks.fps, params)
    if down is None:
        return unit, []
    lo = max(0, unit.first - params.window // 2)
    p_grasp = np.nanmedian(p_ref[lo:unit.first + 1], axis=0)
    p_rest = p_ref[down.frame]
    target = _place_target(tracks, catalog, unit.obj, down, p_grasp, p_rest, params)
    if target is None:
        where = ", ".join(f"{v:.2f}" for v in p_rest)
        return unit, [f"{unit.obj} was set down at ({where}) m, neither where it was taken from nor at an "
                      f"interaction point: the plan lets go of it with Grasp open"]
    step = PlaceStep(target.reference, target.ip, down.frame, float(tracks.timestamps_s[down.frame]),
                     (float(p_rest[0]), float(p_rest[1]), float(p_rest[2])), down.held_s)
    return replace(unit, place=step), []


class PlaceTarget(NamedTuple):
    """Where an object was set down: ``("start", None)`` or an object and one of its IPs."""

    reference: str
    ip: str | None


def _place_target(tracks: TrackSet, catalog: Catalog, obj: str, down: SetDown, p_grasp: Array,
                  p_rest: Array, params: SegmentationParams) -> PlaceTarget | None:
    """Back at its start, at the nearest fitting IP of a tracked object, or None (see the module
    docstring)."""
    if float(np.hypot(*(p_rest[:2] - p_grasp[:2]))) < params.place_start_m:
        return PlaceTarget(PLACE_START, None)
    best: tuple[float, str, str] | None = None
    for name in tracks.names:
        if name == obj or name not in catalog or catalog.get(name).kind == "hand":
            continue
        ips = catalog.get(name).interaction_points
        seen = np.flatnonzero(tracks.valid_of(name))
        if not ips or len(seen) == 0:
            continue
        T = tracks.pose(name)[int(seen[np.argmin(np.abs(seen - down.frame))])]  # it stands still meanwhile
        for ip, xyz in ips.items():
            p_ip = (T @ np.append(np.asarray(xyz, float), 1.0))[:3]
            d_xy = float(np.hypot(*(p_rest[:2] - p_ip[:2])))
            d_z = abs(float(p_rest[2] - p_ip[2]) - float(p_grasp[2]))
            if d_xy < params.place_ip_m and d_z < params.place_ip_m and (best is None or d_xy < best[0]):
                best = (d_xy, name, ip)
    return None if best is None else PlaceTarget(best[1], best[2])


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
