"""The web server's API through FastAPI's TestClient: sessions, the plan views, edits in the pose
table, refinement, undo/restore, ratings, export, and a restart that restores everything."""

import re
from dataclasses import replace

import pytest

from replan import bt
from replan.examples import example
from replan.refine.backend import BackendRegistry, Proposal
from replan.web import WebConfig, create_app
from web_client import page_client


class TouchBackend:
    """Makes TP2..TP5 of the first trajectory 'touching' and says what it did not understand."""

    name = "touch"

    def refine(self, sem, request, catalog, history=()):
        path, node = sem.trajectories()[0]
        wps = tuple(w if i == 0 else replace(w, target=replace(w.target, vertical="touching"))
                    for i, w in enumerate(node.waypoints))
        return Proposal(sem.replace_at(path, node.with_waypoints(wps)), messages=("touching from TP2",),
                        not_understood=("please",))


def make_app(tmp_path, **kw):
    registry = BackendRegistry()
    registry.register("touch", lambda options: TouchBackend())
    return create_app(WebConfig(session_dir=tmp_path, backend="touch", **kw), registry=registry)


@pytest.fixture()
def client(tmp_path):
    with page_client(make_app(tmp_path)) as c:
        yield c


def new_example(client, name="cleaning-vision"):
    r = client.post("/api/sessions", json={"source": "example", "name": name})
    assert r.status_code == 200, r.text
    return r.json()["session"]["id"]


def test_page_and_local_assets_are_served(client):
    page = client.get("/")
    assert page.status_code == 200 and "replan" in page.text
    links = re.findall(r'(?:src|href)="([^"]*)"', page.text)
    assert links and all(u.startswith(("/", "data:", "#")) for u in links), links
    for asset in ("/static/app.js", "/static/graph.js", "/static/style.css", "/vendor/plotly.min.js"):
        r = client.get(asset)
        assert r.status_code == 200 and len(r.content) > 500, asset
    assert "default-src 'self'" in page.headers["content-security-policy"]
    info = client.get("/api/info").json()
    assert [e["name"] for e in info["examples"]][:2] == ["cleaning-vision", "cleaning-user-study"]
    assert info["backends"] == ["touch"]


def test_example_session_shows_graph_poses_and_exports(client):
    sid = new_example(client)
    s = client.get(f"/api/sessions/{sid}").json()
    cur = s["current"]
    assert s["head"] == 0 and cur["rateable"] is False and s["vision"] is None
    root = cur["tree"]["root"]
    assert root["tag"] == "Sequence" and [c["tag"] for c in root["children"]] == ["Grasp", "ExecTrajectory", "Grasp"]
    ports = dict((n, v) for n, v, _ in root["children"][1]["ports"])
    assert ports["target-pose_2"] == "bottom-left corner, above, turning 0°"
    assert [w["ip"] for w in cur["poses"][0]["waypoints"]][:2] == ["right-edge mid point", "bottom-left corner"]
    assert "tray" in s["catalog"] and "bottom-left corner" in s["catalog"]["tray"]
    exe = client.get(f"/api/sessions/{sid}/export/exe.xml")
    assert exe.status_code == 200 and "attachment" in exe.headers["content-disposition"]
    assert bt.loads(exe.text) == example("cleaning-vision").exe
    assert bt.loads(client.get(f"/api/sessions/{sid}/export/sem.xml").text) == example("cleaning-vision").sem


def test_refine_marks_changes_and_undo_restore_rate(client):
    sid = new_example(client)
    r = client.post(f"/api/sessions/{sid}/refine", json={"request": "touch the tray please"})
    assert {k: r.json()[k] for k in ("ok", "error", "version", "kind")} == {
        "ok": True, "error": None, "version": 1, "kind": "applied"}
    cur = client.get(f"/api/sessions/{sid}").json()["current"]
    statuses = [w["status"] for w in cur["poses"][0]["waypoints"]]
    assert statuses == ["", "changed", "changed", "changed", "changed"]
    marked = {n for n, _, st in cur["tree"]["root"]["children"][1]["ports"] if st}
    assert marked == {"target-pose_2", "target-pose_3", "target-pose_4", "target-pose_5"}
    assert "touching from TP2" in cur["message"] and "not understood: 'please'" in cur["message"]
    assert any("vertical above -> touching" in c for c in cur["changes"])
    exe = bt.loads(client.get(f"/api/sessions/{sid}/export/exe.xml").text)
    z = [w.target.matrix[2, 3] for w in exe.trajectories()[0][1].waypoints]
    assert z[0] == example("cleaning-vision").exe.trajectories()[0][1].waypoints[0].target.matrix[2, 3]
    assert all(abs(v) < 1e-9 for v in z[1:]), "touching poses decode to the tray's surface"

    assert client.post(f"/api/sessions/{sid}/versions/1/rating", json={"rating": "partly"}).status_code == 200
    assert client.post(f"/api/sessions/{sid}/versions/1/rating", json={"rating": "great"}).status_code == 422
    assert client.post(f"/api/sessions/{sid}/undo").json() == {"version": 2}
    s = client.get(f"/api/sessions/{sid}").json()
    assert s["current"]["poses"][0]["waypoints"][1]["vertical"] == "above"
    assert [v["rating"] for v in s["versions"]] == [None, "partly", None]
    assert client.post(f"/api/sessions/{sid}/versions/2/rating", json={"rating": "not"}).status_code == 409
    assert client.post(f"/api/sessions/{sid}/versions/1/restore").json() == {"version": 3}
    s = client.get(f"/api/sessions/{sid}").json()
    assert s["current"]["poses"][0]["waypoints"][1]["vertical"] == "touching"
    assert [v["kind"] for v in s["versions"]] == ["start", "refine", "undo", "restore"]
    assert client.post(f"/api/sessions/{sid}/versions/9/restore").status_code == 404


def test_pose_table_edit_goes_through_validation(client):
    sid = new_example(client)
    row = {"path": "1", "index": 3, "ip": "bottom left corner", "vertical": "touching", "axis": "tilting",
           "angle_deg": 200, "duration_s": 2.5}
    r = client.post(f"/api/sessions/{sid}/poses", json=row)
    assert r.status_code == 200 and r.json()["version"] == 1
    cur = client.get(f"/api/sessions/{sid}").json()["current"]
    wp = cur["poses"][0]["waypoints"][2]
    assert (wp["ip"], wp["vertical"], wp["axis"], wp["angle_deg"], wp["duration_s"]) == (
        "bottom-left corner", "touching", "tilting", -160, 2.5)
    assert wp["status"] == "changed" and cur["poses"][0]["waypoints"][1]["status"] == ""
    assert any("read as 'bottom-left corner'" in x for x in cur["repairs"])
    bad = client.post(f"/api/sessions/{sid}/poses", json={**row, "ip": "the moon"})
    assert bad.status_code == 422 and "the moon" in bad.json()["detail"] and "known:" in bad.json()["detail"]
    assert client.post(f"/api/sessions/{sid}/poses", json={**row, "index": 42}).status_code == 422
    assert client.post(f"/api/sessions/{sid}/poses", json={**row, "path": "../1"}).status_code == 422
    assert client.get(f"/api/sessions/{sid}").json()["head"] == 1, "failed edits make no version"


def test_opening_a_saved_plan_file(client):
    ex = example("pouring-vision")
    r = client.post("/api/sessions/plan", files={"file": ("../../pour.exe.xml", bt.dumps(ex.exe), "text/xml")})
    assert r.status_code == 200, r.text
    s = client.get(f"/api/sessions/{r.json()['session']['id']}").json()
    assert s["name"] == "pour.exe" and s["source"] == {"kind": "plan", "name": "pour.exe"}
    assert bt.loads(s["current"]["sem_xml"]) == ex.sem
    sem_only = client.post("/api/sessions/plan", files={"file": ("p.sem.xml", bt.dumps(ex.sem), "text/xml")})
    sid = sem_only.json()["session"]["id"]
    exe = bt.loads(client.get(f"/api/sessions/{sid}/export/exe.xml").text)
    assert exe.is_numeric and len(exe.trajectories()[0][1].waypoints) == 3
    broken = client.post("/api/sessions/plan", files={"file": ("x.xml", b"<root><Nothing/></root>", "text/xml")})
    assert broken.status_code == 400 and "known nodes" in broken.json()["detail"]


def test_settings_are_kept_and_never_hold_a_key(client, tmp_path, monkeypatch):
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-secret")
    s = client.get("/api/settings").json()
    assert s["backend"] == "touch" and s["api_key_present"] is True and "sk-test" not in str(s)
    put = client.put("/api/settings", json={"backend": "touch", "base_url": "http://127.0.0.1:9/v1",
                                            "model": "m", "timeout_s": 5})
    assert put.status_code == 200 and put.json()["model"] == "m"
    assert "sk-test" not in (tmp_path / "settings.json").read_text()
    assert client.put("/api/settings", json={"backend": "nope"}).status_code == 400
    assert client.put("/api/settings", json={"backend": "touch", "api_key": "x"}).status_code == 422


def test_restart_restores_the_session_exactly(tmp_path):
    with page_client(make_app(tmp_path)) as c:
        sid = new_example(c)
        c.post(f"/api/sessions/{sid}/refine", json={"request": "touch"})
        c.post(f"/api/sessions/{sid}/versions/1/rating", json={"rating": "satisfied"})
        before = c.get(f"/api/sessions/{sid}").json()
    with page_client(make_app(tmp_path)) as c:
        after = c.get(f"/api/sessions/{sid}").json()
        assert [s["id"] for s in c.get("/api/sessions").json()] == [sid]
    before.pop("job"), after.pop("job")
    assert after == before


def test_sessions_stored_by_the_command_line_open_in_the_page(tmp_path):
    from replan.refine.session import SessionStore

    ex = example("pouring-correct")
    with SessionStore(tmp_path / "sessions.db") as store:
        sid = store.create_session("from the CLI", ex.sem, exe=ex.exe, vision_exe=ex.exe,
                                   source="/home/me/plans/pour.exe.xml")
    with page_client(make_app(tmp_path)) as c:
        s = c.get(f"/api/sessions/{sid}").json()
    assert s["name"] == "from the CLI" and s["source"] == {"kind": "file", "name": "pour.exe.xml"}
    assert bt.loads(s["current"]["sem_xml"]) == ex.sem


def test_static_files_are_cached_compressed_and_plotly_is_not_on_the_page(client):
    page = client.get("/")
    assert "plotly" not in page.text, "plotly is fetched only when the 3D view opens"
    assert page.headers["cache-control"] == "no-store"
    scripts = re.findall(r'src="(/static/[0-9a-f]{12}/app\.js)"', page.text)
    assert scripts, page.text
    r = client.get(scripts[0], headers={"accept-encoding": "gzip"})
    assert r.status_code == 200 and r.headers["content-encoding"] == "gzip"
    assert "immutable" in r.headers["cache-control"] and "max-age=31536000" in r.headers["cache-control"]
    module = client.get(scripts[0].replace("app.js", "chat.js"))
    assert module.status_code == 200 and "immutable" in module.headers["cache-control"]
    plotly = client.get("/vendor/plotly.min.js", headers={"accept-encoding": "gzip"})
    assert plotly.headers["content-encoding"] == "gzip" and "immutable" in plotly.headers["cache-control"]
    assert len(plotly.content) > 1_000_000  # httpx decodes it: the whole library arrived
    wire = int(plotly.headers["content-length"])
    assert wire < 0.5 * len(plotly.content)
