"""Verification from the page: a background job runs the twin on the current version; the report,
plots and 3D trajectory are served from the session folder and survive a restart."""

import json

import pytest
from fastapi.testclient import TestClient

from replan.web import WebConfig, create_app
from web_client import wait_job


def test_verify_job_reports_fail_with_reasons_plots_and_trajectory(tmp_path, monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "egl")
    app = create_app(WebConfig(session_dir=tmp_path))
    with TestClient(app, base_url="http://127.0.0.1") as c:
        sid = c.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"}).json()["session"]["id"]
        job = c.post(f"/api/sessions/{sid}/verify").json()["job"]
        assert job["kind"] == "verify" and job["state"] in ("queued", "running", "done")
        again = c.post(f"/api/sessions/{sid}/verify")
        assert again.status_code in (200, 409)
        done = wait_job(c, job)
        assert done["state"] == "done" and done["result"]["session"] == sid, done
        report = c.get(f"/api/sessions/{sid}").json()["verify"]
    assert report["version"] == 0 and report["passed"] is False and report["verdict"] == "FAIL"
    assert any("contact" in r or "force" in r for r in report["reasons"])
    assert report["metrics"]["peak_force_n"] > 0
    rows = {r["key"]: r for r in report["metric_rows"]}
    assert report["task"] == "contact" and "poured_ml" not in rows and "glass_ml" not in rows
    assert rows["peak_force_n"]["name"] == "peak contact force" and rows["peak_force_n"]["unit"] == "N"
    assert rows["wiped_fraction"]["value"] == pytest.approx(100 * report["metrics"]["wiped_fraction"], abs=0.05)
    assert {u.rsplit("/", 1)[-1] for u in report["plots"]} >= {"trajectory.png", "height_force.png"}
    traj = report["trajectory"]
    assert traj["frame"] == "sponge in the tray frame" and len(traj["actual"]) == len(traj["desired"]) > 10
    assert len(traj["targets"]) == 5
    with TestClient(create_app(WebConfig(session_dir=tmp_path)), base_url="http://127.0.0.1") as c:
        assert c.get(f"/api/sessions/{sid}").json()["verify"] == report
        png = c.get(report["plots"][0])
        assert png.status_code == 200 and png.content[:8] == b"\x89PNG\r\n\x1a\n"



def _far_pouring_plan() -> str:
    """pouring-correct with TP3 1.5 m from the FR3's base (the FR3 reaches 0.855 m, Franka's datasheet)."""
    import dataclasses

    import numpy as np

    from replan import bt
    from replan.bt import NumericPose, Waypoint
    from replan.catalog import Catalog
    from replan.examples import example
    from replan.geometry import invert
    from replan.sim.arm import DEFAULT_T_BASE_WORLD

    plan = example("pouring-correct", Catalog.builtin()).exe
    traj = plan.root.children[1]
    wps = list(traj.waypoints)
    T = wps[2].target.matrix.copy()
    base = invert(DEFAULT_T_BASE_WORLD)[:3, 3]
    T[:3, 3] = base + np.array([0.0, 1.5, 0.3 - base[2]])
    assert np.linalg.norm(T[:3, 3] - base) > 1.4
    wps[2] = Waypoint(NumericPose.from_matrix(T), wps[2].duration_s)
    root = dataclasses.replace(plan.root, children=(plan.root.children[0],
                               dataclasses.replace(traj, waypoints=tuple(wps)), *plan.root.children[2:]))
    return bt.dumps(dataclasses.replace(plan, root=root))


def test_verify_offers_the_fr3_arm_and_says_why_not_without_franky_sim(tmp_path, monkeypatch):
    """Verify's choice of twin, as /api/info lists it; an unknown one is a 422 naming the field;
    without franky-sim the arm is listed disabled with the reason and a request for it is refused."""
    import sys

    from replan.web import verifying

    has_franky_sim = verifying.importlib.util.find_spec("franky_sim") is not None
    with TestClient(create_app(WebConfig(session_dir=tmp_path)), base_url="http://127.0.0.1") as c:
        robots = {r["name"]: r for r in c.get("/api/info").json()["verify_robots"]}
        assert robots["gripper"] == {"name": "gripper", "label": "floating gripper (fast)", "available": True,
                                     "reason": None}
        assert robots["fr3"]["label"] == "FR3 arm" and robots["fr3"]["available"] is has_franky_sim
        sid = c.post("/api/sessions", json={"source": "example", "name": "pouring-correct"}).json()["session"]["id"]
        bad = c.post(f"/api/sessions/{sid}/verify", json={"base_version": 0, "robot": "ur5"})
        assert bad.status_code == 422 and "robot" in bad.json()["fields"]
        assert "'gripper' or 'fr3'" in bad.json()["detail"]

        monkeypatch.setitem(sys.modules, "franky_sim", None)  # import franky_sim now fails
        real_find_spec = verifying.importlib.util.find_spec
        monkeypatch.setattr(verifying.importlib.util, "find_spec",
                            lambda name, *a: None if name == "franky_sim" else real_find_spec(name, *a))
        verifying.unavailable.cache_clear()
        try:
            fr3 = {r["name"]: r for r in c.get("/api/info").json()["verify_robots"]}["fr3"]
            assert fr3["available"] is False and "franky-sim" in fr3["reason"] and "pip install" in fr3["reason"]
            refused = c.post(f"/api/sessions/{sid}/verify", json={"base_version": 0, "robot": "fr3"})
            assert refused.status_code == 422 and "franky-sim" in refused.json()["detail"]
            assert refused.json()["fields"]["robot"] == fr3["reason"]
            assert c.get(f"/api/sessions/{sid}").json()["verify"] is None, "nothing ran"
        finally:
            verifying.unavailable.cache_clear()


def test_verify_with_the_fr3_arm_names_a_pose_out_of_reach(tmp_path, monkeypatch):
    """The FR3 arm (`replan simulate --robot fr3`'s twin, run in the bounded child process) FAILs
    a plan whose TP3 lies 1.5 m from the robot base, naming it."""
    pytest.importorskip("franky_sim", reason="the FR3 arm twin needs franky-sim (pip install 'replan[robot]')")
    monkeypatch.setenv("MUJOCO_GL", "egl")
    with TestClient(create_app(WebConfig(session_dir=tmp_path)), base_url="http://127.0.0.1") as c:
        r = c.post("/api/sessions/plan", files={"file": ("far.exe.xml", _far_pouring_plan(), "text/xml")})
        assert r.status_code == 200, r.text
        sid = r.json()["session"]["id"]
        job = c.post(f"/api/sessions/{sid}/verify", json={"base_version": 0, "robot": "fr3"}).json()["job"]
        done = wait_job(c, job, timeout_s=240.0)
        assert done["state"] == "done", done
        report = c.get(f"/api/sessions/{sid}").json()["verify"]
    assert report["robot"] == "fr3" and report["robot_label"] == "FR3 arm"
    assert report["passed"] is False
    assert any("TP3 is out of reach" in reason for reason in report["reasons"]), report["reasons"]


def test_a_demo_session_is_verified_in_its_demo_layout(tmp_path, monkeypatch):
    """A session extracted from a bundled demo (source ``demo:NAME``) runs in that demo's layout
    (``replan.pipeline.task_layout``, the story's), any other session in the twin's default layout.
    Here the demo's layout is replaced by one without the glass: the pour then fails at the glass."""
    from replan.catalog import Catalog
    from replan.examples import example
    from replan.sim import Layout
    from replan.web import verifying

    assert verifying.demo_of("demo:wipe-then-pour") == "wipe-then-pour"
    assert verifying.demo_of("example:pouring-correct") is None and verifying.demo_of(None) is None
    monkeypatch.setenv("MUJOCO_GL", "egl")
    asked: list[str] = []

    def layout(task: str) -> Layout:
        asked.append(task)
        return Layout(absent=frozenset({"glass"}))

    monkeypatch.setattr("replan.pipeline.task_layout", layout)
    catalog = Catalog.builtin()
    exe = example("pouring-correct", catalog).exe
    plain = verifying.run_twin(catalog, exe, tmp_path / "plain", 1, 0, lambda f, m: None)
    assert plain["passed"] and asked == []
    demo = verifying.run_twin(catalog, exe, tmp_path / "demo", 1, 0, lambda f, m: None, demo="jug-pour-place")
    assert asked == ["jug-pour-place"] and not demo["passed"]
    reasons = json.loads((tmp_path / "demo" / "report.json").read_text())["reasons"]
    assert any("glass" in r for r in reasons), reasons
