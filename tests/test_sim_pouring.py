"""The pouring model: geometry of the tilted liquid and the weir law over the spout lip."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from replan.catalog import Catalog
from replan.sim import Jug, JugGeometry, PouringParams
from replan.sim.pouring import landing_point


def _geometry() -> JugGeometry:
    jug = Catalog.builtin().get("jug")
    assert jug.body is not None
    return JugGeometry.from_cup(jug.body.size_m[0], jug.body.size_m[2], jug.body.wall_m, jug.reference_point_m)


def _tilt(deg: float) -> np.ndarray:
    """The jug tilted towards its spout (a negative rotation about y, as in the plans)."""
    return np.asarray(Rotation.from_euler("xyz", [0.0, -math.radians(deg), 0.0]).as_matrix())


def test_discretised_volume_matches_the_cylinder() -> None:
    g = _geometry()
    jug = Jug(g, 0.0)
    up = np.array([0.0, 0.0, 1.0])
    assert jug.volume_below(up, g.rim_m) == pytest.approx(g.capacity_m3, rel=1e-9)
    assert jug.volume_below(up, g.floor_m + 0.05) == pytest.approx(math.pi * g.radius_m**2 * 0.05, rel=1e-9)


@pytest.mark.parametrize("deg", [0.0, 20.0, 45.0, 70.0, 85.0, 90.0, 120.0])
def test_surface_level_holds_the_volume_at_any_tilt(deg: float) -> None:
    jug = Jug(_geometry(), 0.6e-3)
    n = _tilt(deg)[2, :]
    c = jug.surface_level(n)
    assert jug.volume_below(n, c) == pytest.approx(0.6e-3, rel=2e-3)


def test_no_flow_upright_or_at_45_degrees_with_0_6_litres() -> None:
    jug = Jug(_geometry(), 0.6e-3)
    for deg in (0.0, 30.0, 45.0, 55.0):
        assert jug.outflow(_tilt(deg))[0] == 0.0


def test_flow_grows_with_tilt_and_with_the_volume() -> None:
    g = _geometry()
    rates = [Jug(g, 0.6e-3).outflow(_tilt(d))[0] for d in (62, 66, 70, 75, 80, 85, 90)]
    assert all(b > a for a, b in itertools.pairwise(rates))
    assert rates[0] > 0.0
    assert Jug(g, 0.8e-3).outflow(_tilt(75))[0] > Jug(g, 0.6e-3).outflow(_tilt(75))[0]


def test_weir_law_exponent() -> None:
    """Q ~ w h^1.5: doubling the spout width doubles the flow; the head is geometric."""
    g = _geometry()
    narrow = Jug(g, 0.6e-3, PouringParams(spout_width_m=0.01)).outflow(_tilt(80))[0]
    wide = Jug(g, 0.6e-3, PouringParams(spout_width_m=0.02)).outflow(_tilt(80))[0]
    assert wide == pytest.approx(2 * narrow)
    jug = Jug(g, 0.6e-3)
    n = _tilt(80)[2, :]
    head = jug.surface_level(n) - float(n @ np.asarray(g.lip_body_m))
    p = jug.params
    expected = p.discharge_coefficient * 2 / 3 * math.sqrt(2 * 9.81) * p.spout_width_m * head**1.5
    assert jug.outflow(_tilt(80))[0] == pytest.approx(expected)


def test_stream_falls_under_the_spout_by_default() -> None:
    q, outlet, v = Jug(_geometry(), 0.6e-3).outflow(_tilt(80))
    assert q > 0 and np.allclose(outlet, _geometry().lip_body_m)
    assert np.array_equal(v, np.zeros(3))
    assert np.allclose(landing_point(np.array([0.03, 0.01, 0.2]), v, 0.1), [0.03, 0.01, 0.1])


def test_a_thrown_stream_leaves_towards_the_spout_side_and_falls() -> None:
    q, outlet, v = Jug(_geometry(), 0.6e-3, PouringParams(throw_factor=1.0)).outflow(_tilt(80))
    assert q > 0 and np.allclose(outlet, _geometry().lip_body_m)
    assert v[0] < 0 and v[2] == 0.0  # the jug's mouth faces -x when tilted towards its spout
    land = landing_point(np.array([0.0, 0.0, 0.2]), v, 0.1)
    t = math.sqrt(2 * 0.1 / 9.81)
    assert np.allclose(land, [v[0] * t, 0.0, 0.1])
    assert np.allclose(landing_point(np.array([0.0, 0.0, 0.05]), v, 0.1)[:2], 0.0)  # below the rim: in place


def test_remove_never_takes_more_than_there_is() -> None:
    jug = Jug(_geometry(), 1e-4)
    assert jug.remove(5e-4) == pytest.approx(1e-4)
    assert jug.volume_m3 == 0.0
    assert jug.outflow(_tilt(90))[0] == 0.0


def _fresh_level(jug: Jug, n: np.ndarray) -> float:
    """The free surface solved from scratch (no guess: the bracketed regula falsi)."""
    return jug.surface_level(n)


@pytest.mark.parametrize("seed", range(4))
def test_a_pour_stepped_sample_by_sample_keeps_the_level_of_a_fresh_solve(seed: int) -> None:
    """Jug.flow starts each solve from the levels found before (one or two integrals per sample);
    along a random tilting pour its head and rate equal a solve from scratch at every sample."""
    rng = np.random.default_rng(seed)
    g = _geometry()
    # a pour: tilting from 50 to 95 degrees with some wobble and a random turn about the axis
    degs = np.linspace(50.0, 95.0, 150) + rng.normal(0.0, 0.3, 150)
    yaw = rng.uniform(-0.3, 0.3)
    Rs = np.stack([Rotation.from_euler("zy", [yaw, -math.radians(d)]).as_matrix() for d in degs])
    fast, fresh = Jug(g, 0.8e-3), Jug(g, 0.8e-3)
    outlets = fast.outlets(Rs)
    flowed = 0
    for i, R in enumerate(Rs):
        q, outlet, _ = fast.flow(outlets, i)
        n = R[2, :]
        level = float(outlets.level[i])
        head = max(_fresh_level(fresh, n) - level, 0.0)
        p = fresh.params
        width = p.spout_width_m if np.allclose(outlet, g.lip_body_m) else p.rim_width_m
        expected = p.discharge_coefficient * 2 / 3 * math.sqrt(2 * 9.81) * width * head**1.5
        assert q == pytest.approx(expected, rel=1e-4, abs=1e-12)
        flowed += q > 0.0
        dv = q * 0.01
        fast.remove(dv)
        fresh.remove(dv)
    assert flowed > 50  # the sweep does pour


def test_vectorised_outlets_match_one_rotation_at_a_time() -> None:
    rng = np.random.default_rng(3)
    Rs = Rotation.random(200, random_state=rng).as_matrix()
    jug = Jug(_geometry(), 0.6e-3)
    many = jug.outlets(Rs)
    for i, R in enumerate(Rs):
        one = jug.outlets(R[None])
        for field in ("up", "point_body", "level", "width_m", "mouth"):
            np.testing.assert_allclose(getattr(one, field)[0], getattr(many, field)[i], rtol=1e-12, atol=1e-15)
        n = R[2, :]
        rim = (n @ np.stack([[math.cos(a), math.sin(a), 0.0] for a in np.linspace(0, 2 * math.pi, 72, endpoint=False)])
               .T * jug.geometry.radius_m).min() + n[2] * jug.geometry.rim_m
        lip = float(n @ np.asarray(jug.geometry.lip_body_m))
        assert many.level[i] == pytest.approx(min(rim, lip))  # the lowest outlet
