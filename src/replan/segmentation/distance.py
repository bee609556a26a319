"""The object-object distance d(o_m, o_bkg) used for the approach key instant.

Choice (the paper only says "object-object distance"): the smallest distance between o_m's
points (its reference point and the eight corners of its body's bounding box) and o_bkg's
bounding box. A jug approaching with its spout 0.22 m above the glass is 4 cm from the glass
(its base is just above the rim), which a point-to-point distance would miss. An object
without a body in the catalog is a point (its reference point) and a background object without
a body is its interaction points and origin.
"""

from __future__ import annotations

import numpy as np

from replan.catalog.schema import ObjectSpec
from replan.geometry import Array


def body_box(spec: ObjectSpec) -> tuple[Array, Array] | None:
    """(lo, hi) corners of the body's axis-aligned bounding box in its body frame, or None."""
    if spec.body is None:
        return None
    sx, sy, sz = spec.body.size_m
    z0 = -sz if spec.body.shape == "box" and spec.body.origin == "top" else 0.0
    return np.array([-sx / 2, -sy / 2, z0]), np.array([sx / 2, sy / 2, z0 + sz])


def object_points(spec: ObjectSpec) -> Array:
    """(P, 3) points of o_m in its body frame: reference point and bounding-box corners."""
    pts = [np.asarray(spec.reference_point_m, dtype=float)]
    box = body_box(spec)
    if box is not None:
        lo, hi = box
        pts += [np.array([x, y, z]) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    return np.stack(pts)


def oo_distance(T_world_m: Array, T_world_bkg: Array, spec_m: ObjectSpec, spec_bkg: ObjectSpec) -> Array:
    """(N,) distance [m] between o_m and o_bkg per frame (NaN where a pose is NaN)."""
    P = object_points(spec_m)
    pts_world = np.matmul(T_world_m[:, None, :3, :3], P[None, :, :, None])[..., 0] + T_world_m[:, None, :3, 3]
    R_t = np.swapaxes(T_world_bkg[:, :3, :3], 1, 2)
    pts_bkg = np.matmul(R_t[:, None], (pts_world - T_world_bkg[:, None, :3, 3])[..., None])[..., 0]
    box = body_box(spec_bkg)
    if box is not None:
        lo, hi = box
        gap = np.maximum(np.maximum(lo - pts_bkg, 0.0), pts_bkg - hi)
        d = np.linalg.norm(gap, axis=2)
    else:
        targets = np.array([*spec_bkg.interaction_points.values(), (0.0, 0.0, 0.0)], dtype=float)
        d = np.linalg.norm(pts_bkg[:, :, None, :] - targets[None, None], axis=3).min(axis=2)
    return np.asarray(d.min(axis=1), dtype=float)


def window_mean(x: Array, w: int) -> Array:
    """Centred moving mean over ``w`` frames (truncated at the ends), ignoring NaN."""
    h = w // 2
    finite = np.isfinite(x)
    v = np.where(finite, x, 0.0)
    c = np.concatenate([[0.0], np.cumsum(v)])
    k = np.concatenate([[0], np.cumsum(finite)])
    idx = np.arange(len(x))
    lo, hi = np.clip(idx - h, 0, len(x)), np.clip(idx + h + 1, 0, len(x))
    cnt = k[hi] - k[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(cnt > 0, (c[hi] - c[lo]) / np.maximum(cnt, 1), np.nan)
