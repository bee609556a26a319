"""The twin against its recorded reference, its impedance actuators against the control law, and
its budgets.

tests/data/twin_reference.json was made by benchmarks/twin_reference.py with the twin as it was
before the speed work: ``plans`` as shipped (its Python impedance law read the state of the
previous physics step) and ``plans_without_lag`` (the same old code fed the current state). The
new twin runs the same law inside MuJoCo on the current state.

The reference's ``cells_wiped`` are in the old twin's own row convention (row 0 at the top edge,
+y); since branch i10-reader the grid has one source, ``replan.catalog.SurfaceGrid``, with row 0
at the bottom edge (-y). That renaming is deliberate, so the recorded cells are mapped through
the new convention (row -> rows - 1 - row, same column) before they are compared: the same
physical cells must still be wiped.
"""

import json
import math
import re
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

from replan.bt import NumericPose
from replan.catalog import Catalog
from replan.catalog.surface import SurfaceGrid
from replan.errors import PoseError
from replan.examples import EXAMPLE_NAMES, example
from replan.sim import SimParams, simulate, verify
from replan.sim.controller import G_M_PER_S2, CartesianState, ImpedanceGains, impedance_wrench, wrench_at_com
from replan.sim.metrics import GRAZE_FORCE_N
from replan.sim.motion import hold
from replan.sim.scene import build_scene
from replan.sim.twin import TwinHaltedError, TwinRobot

CATALOG = Catalog.builtin()
REFERENCE = json.loads((Path(__file__).parent / "data" / "twin_reference.json").read_text("utf-8"))
VOLUMES = ("poured_ml", "spilled_ml", "overflow_ml", "glass_ml", "jug_ml")


def _reference_cells(cells: list[list[int]]) -> list[list[int]]:
    """The reference's wiped cells (old convention: row 0 = top edge) as SurfaceGrid cells (row 0
    = bottom edge), sorted as the metrics sort them."""
    rows = SurfaceGrid(1.0, 1.0).rows
    return sorted([rows - 1 - r, c] for r, c in cells)


def _close(a: float, b: float, rel: float = 0.02, abs_tol: float = 0.5) -> bool:
    return math.isclose(a, b, rel_tol=rel, abs_tol=abs_tol)


def _graze(reason: dict) -> bool:
    """A recorded collision whose every contact is a graze by the rule added in session 7
    (``replan.sim.metrics.GRAZE_S``, ``GRAZE_FORCE_N``): no longer a collision (pouring-vision's
    jug brushing the table, 3 N in two one-sample touches)."""
    m = re.search(r"up to (\d+) N; \d+ contacts, (\d+\.\d) s in all", reason.get("message", ""))
    return reason["kind"] == "collision" and m is not None and float(m.group(1)) < GRAZE_FORCE_N and \
        float(m.group(2)) == 0.0


@pytest.fixture(scope="module")
def reports():
    return {name: verify(example(name, CATALOG).exe, CATALOG) for name in EXAMPLE_NAMES}


def test_the_reference_covers_every_bundled_plan():
    assert set(REFERENCE["plans"]) == set(EXAMPLE_NAMES) == set(REFERENCE["plans_without_lag"])


@pytest.mark.parametrize("name", EXAMPLE_NAMES)
def test_verdicts_reasons_volumes_and_contact_match_the_reference(name, reports):
    ref, report = REFERENCE["plans"][name], reports[name]
    m = report.metrics
    assert report.verdict == ref["verdict"]
    reasons = [r for r in ref["reasons"] if not _graze(r)]
    assert [r.kind for r in report.reasons] == [r["kind"] for r in reasons]
    assert [r.tp_index for r in report.reasons] == [r["tp_index"] for r in reasons]
    for key in VOLUMES:
        assert _close(getattr(m, key), ref[key]), key
    assert _close(m.time_in_contact_s, ref["time_in_contact_s"], abs_tol=0.02)
    assert [list(c) for c in m.cells_wiped] == _reference_cells(ref["cells_wiped"])
    assert m.duration_s == pytest.approx(ref["duration_s"], abs=0.011)
    assert m.completed == ref["completed"]


@pytest.mark.parametrize("name", EXAMPLE_NAMES)
def test_peak_forces_match_the_reference(name, reports):
    """Within 2 % of the old twin fed the current state, and of the old twin as shipped wherever
    its one-step-old state did not itself move the figure by more (an impact: pouring-vision)."""
    shipped, current = REFERENCE["plans"][name], REFERENCE["plans_without_lag"][name]
    m = reports[name].metrics
    assert _close(m.peak_force_n, current["peak_force_n"])
    if _close(current["peak_force_n"], shipped["peak_force_n"]):
        assert _close(m.peak_force_n, shipped["peak_force_n"])
    hits = [c for c in current["collisions"] if c["peak_force_n"] >= GRAZE_FORCE_N]  # the rest may be grazes
    for mine, theirs in zip(m.collisions, hits, strict=False):
        assert mine.object == theirs["object"]
    assert {c.object for c in m.collisions} == {c["object"] for c in shipped["collisions"]
                                                if c["peak_force_n"] >= GRAZE_FORCE_N}


def test_the_impedance_actuators_produce_the_control_law(rng=np.random.default_rng(7)):
    """MuJoCo's actuator forces on the held object equal controller.impedance_wrench (applied at
    the centre of mass) in random states, gravity compensation included."""
    robot = TwinRobot(build_scene(example("cleaning-vision", CATALOG).exe, CATALOG))
    m, d = robot.model, robot.data
    robot.grasp("sponge")
    b, s = m.body("sponge").id, m.site("sponge_tcp").id
    target = m.body("twin__target").mocapid[0]
    for stiffness in (1000.0, 1500.0, 2000.0):
        for _ in range(10):
            d.qpos[:3] = rng.normal(size=3) * 0.1
            q = rng.normal(size=4)
            d.qpos[3:7] = q / np.linalg.norm(q)
            d.qvel[:6] = rng.normal(size=6)
            mujoco.mj_forward(m, d)
            p_d = d.site_xpos[s] + rng.normal(size=3) * 0.05
            q_d = rng.normal(size=4)
            q_d /= np.linalg.norm(q_d)
            robot.command(hold(robot.time_s, p_d, q_d, 1, 1), stiffness)
            d.mocap_pos[target], d.mocap_quat[target] = p_d, q_d
            mujoco.mj_forward(m, d)
            vel = np.zeros(6)
            mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_SITE, s, vel, 0)
            state = CartesianState(d.site_xpos[s].copy(), d.xquat[b].copy(), vel[3:], vel[:3], d.xipos[b].copy())
            inertia = robot._apparent_inertia("sponge")
            gains = ImpedanceGains.critically_damped(stiffness, float(m.body_mass[b]), inertia)
            force, torque = impedance_wrench(state, p_d, q_d, gains)
            w = wrench_at_com(force, torque, state.p, state.com)
            expected = np.zeros(m.nv)
            mujoco.mj_applyFT(m, d, w[:3], w[3:], d.xipos[b], b, expected)
            got = d.qfrc_actuator.copy()
            mujoco.mj_applyFT(m, d, np.array([0.0, 0.0, m.body_mass[b] * G_M_PER_S2]), np.zeros(3),
                              d.xipos[b], b, got)
            np.testing.assert_allclose(got[:6], expected[:6], rtol=1e-9, atol=1e-9)


def _unchecked_pose(values: list[float]) -> NumericPose:
    """A NumericPose that skips its validation. Since branch i15-hostile, reading a plan (and
    NumericPose itself) refuses a target outside the ±3 m workspace (replan.numbers), so a pose
    at x = 1e308 cannot come from a file any more; the twin's divergence check is its last line
    of defence (a plan built in code by some future path, a bug upstream), tested here on purpose."""
    pose = object.__new__(NumericPose)
    object.__setattr__(pose, "values", tuple(values))
    return pose


def _with_pose_x(x_m: float):
    exe = example("cleaning-vision", CATALOG).exe
    path, node = exe.trajectories()[0]
    w = node.waypoints[1]
    values = list(w.target.values)
    values[3] = x_m
    wps = (node.waypoints[0], replace(w, target=_unchecked_pose(values)), *node.waypoints[2:])
    return exe.replace_at(path, replace(node, waypoints=wps))


def test_reading_refuses_a_pose_at_x_1e308():
    values = list(example("cleaning-vision", CATALOG).exe.trajectories()[0][1].waypoints[1].target.values)
    values[3] = 1e308
    with pytest.raises(PoseError, match="outside the workspace"):
        NumericPose(tuple(values))


def test_the_twin_stops_when_its_physics_diverges():
    """The check where it lives: a target at x = 1e308 (on the way to TP2) blows the state up."""
    robot = TwinRobot(build_scene(example("cleaning-vision", CATALOG).exe, CATALOG))
    robot.grasp("sponge")
    p, q = robot.commanded_pose()
    robot.command(hold(robot.time_s, np.array([1e308, p[1], p[2]]), q, 2, 1), 1000.0)
    with pytest.raises(TwinHaltedError, match=r"diverged .* while moving sponge to TP2"):
        for _ in range(100):
            robot.step(0.01)


def test_a_pose_at_x_1e308_ends_the_run_with_a_clear_reason():
    report = verify(_with_pose_x(1e308), CATALOG, params=SimParams(max_wall_s=5.0))
    assert report.verdict == "FAIL"
    assert not report.metrics.completed
    assert report.reasons[0].kind == "execution"
    assert "diverged" in report.reasons[0].message and "TP2" in report.reasons[0].message


def test_the_wall_clock_and_step_budgets_end_a_run():
    plan = example("cleaning-vision", CATALOG).exe
    trace = simulate(plan, CATALOG, SimParams(max_wall_s=0.0))
    assert not trace.completed and "wall-clock budget" in (trace.failure or "")
    trace = simulate(plan, CATALOG, SimParams(max_duration_s=1.0))
    assert not trace.completed and trace.duration_s <= 1.1
