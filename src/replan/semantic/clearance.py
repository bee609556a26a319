"""How far a held object reaches below its reference point over the object it moves above: what
makes a computed "above" pose clear.

A target pose's height is that of o_m's reference point (the TCP). For a sponge (its reference
point on its bottom face) "above" at the decoder's ``z_above_m`` (15 cm over the IP) leaves 15 cm
of air under it. A jug is held at its spout, on top of its body: upright, it reaches 18 cm below
the spout, so a computed "center, above, tilting 0" put its bottom on the glass's rim (measured in
the twin: 0.8-1.35 s of contact, about 50 N; docs/interpreter.md, "Session 7"). The decoder
therefore raises a computed or changed "above" pose until the part of the held body that is over
the background object's footprint is ``DecoderParams.clearance_m`` over the IP
(:func:`depth_over`, from the catalog's bodies: the shapes the twin collides with). A tilted jug,
whose body swings up and away from the glass, is not raised; demonstrated poses keep their numbers.
"""

from __future__ import annotations

import numpy as np

from replan.catalog import Catalog
from replan.catalog.schema import BodySpec
from replan.geometry import Array

_LEVELS, _ANGLES = 7, 48
"""Sample points of a cylinder's surface (heights x angles), a box's (per edge): 7 x 48 points."""
FOOTPRINT_MARGIN_M = 0.005
"""The background object's footprint is taken this much wider (a rim's edge, the sampling)."""


def _surface_points(body: BodySpec) -> Array:
    """Points of ``body``'s surface in its own frame."""
    sx, sy, sz = body.size_m
    z0 = -sz if body.origin == "top" else 0.0
    zs = np.linspace(z0, z0 + sz, _LEVELS)
    if body.shape == "box":
        xs, ys = np.linspace(-sx / 2, sx / 2, _LEVELS), np.linspace(-sy / 2, sy / 2, _LEVELS)
        return np.array([(x, y, z) for x in xs for y in ys for z in zs])
    a = np.linspace(0.0, 2 * np.pi, _ANGLES, endpoint=False)
    ring = np.stack([0.5 * sx * np.cos(a), 0.5 * sy * np.sin(a)], axis=1)
    return np.array([(x, y, z) for z in zs for x, y in ring])


def _over(body: BodySpec, xy: Array) -> Array:
    """Which of the points ``xy`` (in ``body``'s frame) lie over its footprint."""
    sx, sy, _ = body.size_m
    hx, hy = sx / 2 + FOOTPRINT_MARGIN_M, sy / 2 + FOOTPRINT_MARGIN_M
    if body.shape == "box":
        return np.asarray((np.abs(xy[:, 0]) <= hx) & (np.abs(xy[:, 1]) <= hy))
    return np.asarray((xy[:, 0] / hx) ** 2 + (xy[:, 1] / hy) ** 2 <= 1.0)


def depth_over(catalog: Catalog, held: str, reference: str, T: Array) -> float:
    """How far [m] the body of ``held`` reaches below its reference point, counting only the part
    of it over ``reference``'s footprint, when its reference point has the pose ``T`` in
    ``reference``'s frame; 0 when either has no body or none of it is over the footprint below
    the reference point."""
    if held not in catalog.objects or reference not in catalog.objects:
        return 0.0
    spec, under = catalog.get(held), catalog.get(reference)
    if spec.body is None or under.body is None:
        return 0.0
    rel = (_surface_points(spec.body) - np.asarray(spec.reference_point_m, float)) @ T[:3, :3].T
    over = _over(under.body, rel[:, :2] + T[:2, 3])
    if not over.any():
        return 0.0
    return max(0.0, -float(rel[over, 2].min()))


__all__ = ["FOOTPRINT_MARGIN_M", "depth_over"]
