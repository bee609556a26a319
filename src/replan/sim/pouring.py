"""A physical pouring model: liquid in a tilted cylindrical jug flowing over its spout lip.

The jug is an open cylinder (inner radius ``radius_m``, inner floor at ``floor_m``, rim at
``rim_m`` in its body frame, z up) with a spout lip at ``lip_body_m`` (the catalog's reference
point). The liquid surface is horizontal: in the body frame it is the plane ``n . p = c`` with
``n`` the world's up axis expressed in the body frame. The volume under that plane is integrated
over the jug discretised into columns (square cells of side ``cell_m``) or, when the jug lies
more than 45 degrees over, into slices (circular segments), and ``c`` is found so that it holds the
current volume (Newton's method from the last levels, regula falsi when that fails). The head
``h = c - n . p_lip`` is the height of the free surface above the lip; when positive the liquid
leaves over the lip as over a sharp-crested rectangular weir, ``Q = Cd * 2/3 * sqrt(2 g) * w * h^1.5``.
If the plain rim (not the spout) is the lowest outlet, it spills there the same way with the
rim's width.

The stream leaves horizontally, along the jug's axis out of its mouth, at ``throw_factor`` times
the critical-flow speed ``sqrt(g * 2/3 * h)`` (0 by default: straight down under the spout) and
falls ballistically; it lands in a receiving container when it crosses
that container's rim plane inside its opening, otherwise it is spilled. A container overflows above
its capacity. The model is pure numpy; the twin computes the :meth:`Jug.outlets` of a whole run
at once and calls :meth:`Jug.flow` at the samples where the jug may pour.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from replan.geometry import Array

G_M_PER_S2 = 9.81


@dataclass(frozen=True)
class PouringParams:
    """Parameters of the flow law (documented in docs/twin.md)."""

    discharge_coefficient: float = 0.62
    """Cd of a sharp-crested weir (0.6-0.65 in hydraulics handbooks)."""
    spout_width_m: float = 0.006
    """Effective width of the spout notch (chosen so that the corrected pouring plan fills about half
    the glass; docs/twin.md)."""
    rim_width_m: float = 0.04
    """Effective width when liquid spills over the plain rim instead of the spout."""
    cell_m: float = 0.004
    """Side of the square cells that discretise the jug's cross-section."""
    throw_factor: float = 0.0
    """Horizontal speed of the stream as a fraction of the weir's critical-flow speed
    ``sqrt(g * 2/3 * h)``: 0 (default) lets the stream fall straight down under the spout, as the
    design states; 1 throws it along the jug's mouth, which makes the landing point depend on the
    head (a 3 cm head throws the stream about 5 cm over a 6 cm fall)."""


@dataclass(frozen=True)
class JugGeometry:
    """The inside of a cylindrical jug in its body frame (z up, origin at the base centre)."""

    radius_m: float
    floor_m: float
    rim_m: float
    lip_body_m: tuple[float, float, float]

    @classmethod
    def from_cup(cls, diameter_m: float, height_m: float, wall_m: float,
                 lip_body_m: tuple[float, float, float]) -> JugGeometry:
        return cls(diameter_m / 2.0 - wall_m, wall_m, height_m, lip_body_m)

    @property
    def capacity_m3(self) -> float:
        return math.pi * self.radius_m**2 * (self.rim_m - self.floor_m)


class _Section(NamedTuple):
    """What the volume under the planes ``n . p = c`` needs of ``n`` (see :meth:`Jug._section`)."""

    columns: bool
    """Near upright: cut into columns (else into slices across the axis)."""
    offsets: Array
    """Per column ``(n_x x + n_y y) / n_z``, or per slice ``n_z z k``."""
    scale: float
    """``1 / n_z`` for columns, ``k = 1 / (n_xy r)`` for slices."""
    n_c: float
    """``n_z`` for columns, ``n_xy`` for slices."""


@dataclass(frozen=True)
class Outlets:
    """Where a jug pours from at each of m rotations: what its outflow needs that does not
    depend on the volume it holds (see :meth:`Jug.outlets`)."""

    up: Array
    """(m, 3): the world's up axis in the jug's body frame."""
    point_body: Array
    """(m, 3): the outlet in the body frame (the spout, or the plain rim's lowest point)."""
    level: Array
    """(m,): the outlet's offset ``up . point`` [m]."""
    width_m: Array
    """(m,): the effective width of the outlet [m]."""
    mouth: Array
    """(m, 3): the jug's mouth direction made horizontal (world frame, unit; 0 upright)."""


class Jug:
    """The liquid state of one jug: the volume it holds and how it flows out when tilted."""

    def __init__(self, geometry: JugGeometry, volume_m3: float, params: PouringParams = PouringParams()):
        self.geometry = geometry
        self.params = params
        self.volume_m3 = min(volume_m3, geometry.capacity_m3)
        r = geometry.radius_m
        k = max(2, math.ceil(2 * r / params.cell_m))
        edges = np.linspace(-r, r, k + 1)
        mids = 0.5 * (edges[1:] + edges[:-1])
        x, y = np.meshgrid(mids, mids, indexing="ij")
        inside = x**2 + y**2 <= r**2
        self._x = x[inside]
        self._y = y[inside]
        # cell areas scaled so that the discretised floor area equals pi r^2 exactly
        self._a = math.pi * r**2 / self._x.size
        n_slices = max(2, math.ceil((geometry.rim_m - geometry.floor_m) / (params.cell_m / 2)))
        self._dz = (geometry.rim_m - geometry.floor_m) / n_slices
        self._z = geometry.floor_m + self._dz * (np.arange(n_slices) + 0.5)
        self._lip = np.asarray(geometry.lip_body_m, dtype=float)
        angles = np.linspace(0.0, 2 * math.pi, 72, endpoint=False)
        self._rim = np.stack([r * np.cos(angles), r * np.sin(angles), np.full(72, geometry.rim_m)], axis=1)
        self._last_levels: tuple[float | None, float | None] = (None, None)

    def volume_below(self, n: Array, c: float) -> float:
        """The volume [m^3] inside the jug under the plane ``n . p = c`` (body frame, n unit).

        Near upright (|n_z| >= |n_xy|) the cross-section is cut into columns along the axis, each
        holding liquid up to the plane; nearer horizontal the height is cut into slices, each a
        disk whose wet part is a circular segment. Both are exact for a plane up to the cells'
        midpoint rule."""
        return self._volume_and_slope(self._section(n), c)[0]

    def _section(self, n: Array) -> _Section:
        """What the volume under the planes ``n . p = c`` needs of ``n``, computed once for all ``c``."""
        n0, n1, n2 = float(n[0]), float(n[1]), float(n[2])
        n_xy = math.hypot(n0, n1)
        if abs(n2) >= n_xy:  # columns: the liquid height of cell i is c / n2 - w_i
            return _Section(True, np.divide(n0 * self._x + n1 * self._y, n2), 1.0 / n2, n2)
        # slices: the surface line of slice j lies at x_j = c k - e_j radii from its centre
        k = 1.0 / (n_xy * self.geometry.radius_m)
        return _Section(False, np.multiply(self._z, n2 * k), k, n_xy)

    def _volume_and_slope(self, section: _Section, c: float) -> tuple[float, float]:
        """:meth:`volume_below` and its derivative in ``c`` [m^2] (the wet free-surface area) for
        the plane's :meth:`_section`. (Ufuncs and reductions rather than np.clip and friends: this
        runs once or twice per sample.)"""
        g = self.geometry
        columns, offsets, scale, n_c = section
        if columns:
            z = c * scale - offsets
            zc = np.minimum(np.maximum(z, g.floor_m), g.rim_m)
            wet = np.count_nonzero(zc == z)  # cells the plane crosses between floor and rim
            total = float(np.add.reduce(zc))
            count = z.size
            length = total - count * g.floor_m if n_c > 0.0 else count * g.rim_m - total
            return length * self._a, wet * self._a / abs(n_c)
        r = g.radius_m
        x = np.minimum(np.maximum(c * scale - offsets, -1.0), 1.0)
        half_chord = np.sqrt(1.0 - x * x)  # in radii
        # the wet segment of a disk: r^2 (pi - arccos x + x sqrt(1 - x^2))
        area = x.size * math.pi - float(np.add.reduce(np.arccos(x))) + float(x @ half_chord)
        return r * r * area * self._dz, 2.0 * r * float(np.add.reduce(half_chord)) * self._dz / n_c

    def surface_level(self, n: Array, above: float | None = None, guess: float | None = None) -> float:
        """The plane offset ``c`` [m] of the free surface that holds the current volume (to 0.1 um;
        ``above``: a level known to lie below the surface, which narrows the search; ``guess``: a
        level near the answer, such as the last one, from which Newton's method starts)."""
        return self._level(self._section(n), n, above, guess)

    def _level(self, section: _Section, n: Array, above: float | None,
               guess: float | None) -> float:
        g = self.geometry
        spread = g.radius_m * math.hypot(n[0], n[1])
        zs = (g.floor_m * n[2], g.rim_m * n[2])
        lo, hi = min(zs) - spread, max(zs) + spread
        if above is not None:
            lo = max(lo, above)
        volume = self.volume_m3
        if guess is not None and lo < guess < hi:  # Newton from a level near the answer: V is
            c = guess                              # piecewise linear or smooth in c, so a step
            for _ in range(6):                     # under 0.1 um leaves an error far below that
                v, slope = self._volume_and_slope(section, c)
                f = v - volume
                if abs(f) <= 1e-13:
                    return c
                if slope <= 0.0:
                    break
                step = f / slope
                c_next = c - step
                if not lo <= c_next <= hi:
                    break
                if abs(step) < 1e-5:
                    return c_next
                c = c_next
        f_lo = f_hi = None
        if guess is not None and lo < guess < hi:
            for h in (1e-4, 1e-3):  # a bracket around the guess, if the surface is that close
                a, b = max(lo, guess - h), min(hi, guess + h)
                fa = self._volume_and_slope(section, a)[0] - volume
                fb = self._volume_and_slope(section, b)[0] - volume
                if fa < 0.0 < fb:
                    lo, hi, f_lo, f_hi = a, b, fa, fb
                    break
        # regula falsi with the Illinois step on V(c) - volume, which is monotonic in c: a few
        # evaluations where bisection to the same 0.1 um takes twenty
        if f_lo is None or f_hi is None:
            f_lo = self._volume_and_slope(section, lo)[0] - volume
            f_hi = self._volume_and_slope(section, hi)[0] - volume
        if f_lo >= 0.0:
            return lo
        if f_hi <= 0.0:
            return hi
        side = 0
        while hi - lo > 1e-7:
            c = hi - f_hi * (hi - lo) / (f_hi - f_lo)
            if not lo < c < hi:
                c = 0.5 * (lo + hi)
            f = self._volume_and_slope(section, c)[0] - volume
            if abs(f) <= 1e-13:  # 1e-7 ml: the level is known far better than to 0.1 um
                return c
            if f < 0.0:
                lo, f_lo = c, f
                if side == -1:
                    f_hi *= 0.5
                side = -1
            else:
                hi, f_hi = c, f
                if side == 1:
                    f_lo *= 0.5
                side = 1
        return 0.5 * (lo + hi)

    def may_flow(self, R_world_body: Array) -> np.ndarray:
        """For each rotation (m, 3, 3): False where :meth:`outflow` certainly gives no flow now
        or later (the volume only decreases). Vectorised, to skip the still samples at once."""
        n = np.asarray(R_world_body)[:, 2, :]
        g = self.geometry
        lip = n @ self._lip
        rim = (n @ self._rim.T).min(axis=1)
        level = np.minimum(lip, rim)
        n_xy = np.hypot(n[:, 0], n[:, 1])
        # a cheap exact bound first: near upright, every column holds liquid up to at least
        # (level - n_xy r) / n_z, so the volume under the outlet is at least pi r^2 times that
        upright = n[:, 2] >= n_xy
        with np.errstate(divide="ignore", invalid="ignore"):
            low = np.clip((level - n_xy * g.radius_m) / np.where(upright, n[:, 2], 1.0), g.floor_m, g.rim_m)
        full = upright & (math.pi * g.radius_m**2 * (low - g.floor_m) >= self.volume_m3)
        out = np.zeros(len(n), bool)
        rest = ~full
        if not rest.any() or self.volume_m3 <= 0.0:
            return out
        n, level, n_xy = n[rest], level[rest], n_xy[rest]
        below = np.empty(len(n))
        cols = np.abs(n[:, 2]) >= n_xy
        if cols.any():
            nc, c = n[cols], level[cols]
            sc = c[:, None] - nc[:, 0, None] * self._x[None] - nc[:, 1, None] * self._y[None]
            with np.errstate(divide="ignore", invalid="ignore"):
                z = np.clip(sc / nc[:, 2, None], g.floor_m, g.rim_m)
            length = np.where(nc[:, 2, None] > 0.0, z - g.floor_m, g.rim_m - z)
            below[cols] = length.sum(axis=1) * self._a
        if (~cols).any():
            ns, c, nxy = n[~cols], level[~cols], n_xy[~cols]
            r = g.radius_m
            d = np.clip((c[:, None] - ns[:, 2, None] * self._z[None]) / nxy[:, None], -r, r)
            area = r * r * (np.pi - np.arccos(d / r)) + d * np.sqrt(r * r - d * d)
            below[~cols] = area.sum(axis=1) * self._dz
        out[rest] = below < self.volume_m3
        return out

    def outlets(self, R_world_body: Array) -> Outlets:
        """What the outflow at each rotation (m, 3, 3) needs that does not depend on the volume
        (vectorised): the outlet, the spout or the lowest point of the plain rim if that is lower."""
        R = np.asarray(R_world_body, dtype=float)
        n = R[:, 2, :]  # the world's up axis in body coordinates
        lip = n @ self._lip
        rim_levels = n @ self._rim.T
        i_rim = np.argmin(rim_levels, axis=1)
        rim = rim_levels[np.arange(len(n)), i_rim]
        over_rim = rim < lip
        point = np.where(over_rim[:, None], self._rim[i_rim], self._lip)
        level = np.where(over_rim, rim, lip)
        width = np.where(over_rim, self.params.rim_width_m, self.params.spout_width_m)
        axis = np.stack([R[:, 0, 2], R[:, 1, 2], np.zeros(len(n))], axis=1)  # the mouth, made horizontal
        norm = np.linalg.norm(axis, axis=1)
        mouth = np.where((norm > 1e-9)[:, None], axis / np.where(norm > 1e-9, norm, 1.0)[:, None], 0.0)
        return Outlets(n, point, level, width, mouth)

    def flow(self, outlets: Outlets, i: int) -> tuple[float, Array, Array]:
        """The flow rate [m^3/s] out of the jug at rotation ``i`` of ``outlets`` with the volume it
        holds now, the outlet point (body frame) and the stream's initial velocity [m/s] (world
        frame, horizontal). Successive calls start from the levels found before, so a pour
        stepped sample by sample costs one or two volume integrals per sample."""
        n, outlet, level = outlets.up[i], outlets.point_body[i], float(outlets.level[i])
        no_flow = (0.0, outlet, np.zeros(3))
        if self.volume_m3 <= 0.0:
            return no_flow
        last = self._last_levels
        guess = 2.0 * last[1] - last[0] if last[0] is not None and last[1] is not None else last[1]
        surface = self._level(self._section(n), n, None, guess)
        self._last_levels = (last[1], surface)
        head = surface - level
        if head <= 0.0:
            return no_flow
        p = self.params
        q = p.discharge_coefficient * (2.0 / 3.0) * math.sqrt(2 * G_M_PER_S2) * float(outlets.width_m[i]) * head**1.5
        return q, outlet, outlets.mouth[i] * p.throw_factor * math.sqrt(G_M_PER_S2 * 2.0 / 3.0 * head)

    def outflow(self, R_world_body: Array) -> tuple[float, Array, Array]:
        """:meth:`flow` at one rotation (3, 3) of the jug in the world."""
        return self.flow(self.outlets(np.asarray(R_world_body)[None]), 0)

    def remove(self, volume_m3: float) -> float:
        """Take out up to ``volume_m3``; returns what was taken."""
        taken = min(max(volume_m3, 0.0), self.volume_m3)
        self.volume_m3 -= taken
        return taken


def landing_point(start_world: Array, velocity_world: Array, height_m: float) -> Array:
    """Where a stream leaving ``start_world`` horizontally at ``velocity_world`` crosses the
    horizontal plane at ``height_m`` (straight down when it starts below that plane)."""
    drop = float(start_world[2]) - height_m
    t = math.sqrt(2.0 * drop / G_M_PER_S2) if drop > 0.0 else 0.0
    return np.array([start_world[0] + velocity_world[0] * t, start_world[1] + velocity_world[1] * t, height_m])


__all__ = ["G_M_PER_S2", "Jug", "JugGeometry", "Outlets", "PouringParams", "landing_point"]
