"""The twin's physics: contact force equals the impedance's, scenes follow the catalog and layout."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from replan.bt import STIFFNESS_N_PER_M, BehaviorTree, ExecTrajectory, Grasp, NumericPose, Sequence, Waypoint
from replan.catalog import Catalog
from replan.examples import example
from replan.geometry import make_pose
from replan.sim import Layout, SimError, SimParams, build_scene, simulate
from replan.sim.scene import plan_objects

CATALOG = Catalog.builtin()


def _press_plan(stiffness: str, depth_m: float, release: bool = False) -> BehaviorTree:
    above = make_pose(t=(0.05, 0.0, 0.05))
    pressed = make_pose(t=(0.05, 0.0, -depth_m))
    nodes: list = [Grasp("sponge", "close"), ExecTrajectory("sponge", "tray", stiffness, (  # type: ignore[arg-type]
        Waypoint(NumericPose.from_matrix(above), 1.5), Waypoint(NumericPose.from_matrix(pressed), 1.0)))]
    if release:
        nodes.append(Grasp("sponge", "open"))
    return BehaviorTree(Sequence(children=tuple(nodes)))


@pytest.mark.parametrize("stiffness", ["low", "medium", "high"])
def test_steady_contact_force_is_stiffness_times_commanded_penetration(stiffness: str) -> None:
    """The sponge is rigid and the contact stiff: the impedance alone sets the force."""
    for depth in (0.01, 0.03):
        trace = simulate(_press_plan(stiffness, depth), CATALOG, SimParams(hold_s=1.5))
        k = trace.index_of("tray")
        settled = trace.t_s > trace.t_s[-1] - 0.5
        force = float(trace.force_n[settled, k].mean())
        assert force == pytest.approx(STIFFNESS_N_PER_M[stiffness] * depth, rel=0.05)
        assert trace.force_n[settled, k].std() < 0.01 * force


def test_released_sponge_rests_on_the_tray() -> None:
    trace = simulate(_press_plan("low", 0.0, release=True), CATALOG, SimParams(release_s=1.0))
    assert not trace.grasped[-1]
    k = trace.index_of("tray")
    assert abs(trace.gap_m[-1, k]) < 0.001
    assert trace.force_n[-1, k] == pytest.approx(0.02 * 9.81, rel=0.1)  # only its own weight


def test_scene_follows_the_catalog_and_the_default_layout() -> None:
    scene = build_scene(example("pouring-correct").exe, CATALOG)
    assert [o.name for o in scene.static] == ["table", "glass"] and [o.name for o in scene.held] == ["jug"]
    model = scene.compile()
    walls = [model.geom(i).name for i in range(model.ngeom) if model.geom(i).name.startswith("glass_wall")]
    assert len(walls) == 20  # a hollow cup: the jug can hit its rim and walls
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rim = max(data.geom_xpos[model.geom(w).id][2] + model.geom(w).size[2] for w in walls)
    assert rim == pytest.approx(0.12)
    tray = build_scene(example("cleaning-vision").exe, CATALOG).static_pose("tray")
    assert np.allclose(tray[:3, 3], [0.0, 0.0, 0.04])  # its frame on its top face, standing on the table


def test_layout_overrides_poses() -> None:
    T = make_pose(t=(0.1, 0.2, 0.0))
    scene = build_scene(example("pouring-correct").exe, CATALOG, Layout(poses={"glass": T}))
    assert np.allclose(scene.static_pose("glass"), T)
    with pytest.raises(SimError, match="not a static object"):
        scene.static_pose("jug")


def test_a_semantic_plan_or_an_object_without_body_is_refused() -> None:
    with pytest.raises(SimError, match="decode it"):
        simulate(example("pouring-correct").sem, CATALOG)
    plan = BehaviorTree(Sequence(children=(Grasp("hand", "close"),)))
    with pytest.raises(SimError, match="no body"):
        build_scene(plan, CATALOG)
    both = BehaviorTree(Sequence(children=(Grasp("tray", "close"), ExecTrajectory("sponge", "tray"))))
    with pytest.raises(SimError, match="both as reference and as manipulated"):
        plan_objects(both)


def test_save_strip_puts_frames_side_by_side(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from replan.sim.render import save_strip

    frames = [np.full((40, 50, 3), v, np.uint8) for v in (0, 128, 255)]
    path = save_strip(frames, ["a", "b", "c"], tmp_path / "strip.png")
    assert path.read_bytes()[:4] == b"\x89PNG"
