"""The server's safety items (issue 6, item 8): local binding, host and origin checks, no path from
a request outside the session folder, upload limits, XML bombs and non-video files refused, and
backends that fail or hang leave the page usable and the plan unchanged."""

import argparse
import socket
import threading
from importlib import resources

import pytest

from replan import bt
from replan.cli import ui
from replan.examples import example
from replan.refine.backend import BackendRegistry, RefineError
from replan.web import WebConfig, create_app, is_loopback
from web_client import page_client

BILLION_LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">]>
<root BTCPP_format="4"><BehaviorTree ID="MainTree"><Grasp object="&lol3;" action="close"/></BehaviorTree></root>"""
XXE = """<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]>
<root><BehaviorTree ID="MainTree"><Grasp object="&x;" action="close"/></BehaviorTree></root>"""


class FailingBackend:
    name = "failing"

    def refine(self, sem, request, catalog, history=()):
        raise RefineError("the model answered nonsense three times", raw_outputs=("nonsense",))


class CrashingBackend:
    name = "crashing"

    def refine(self, sem, request, catalog, history=()):
        raise ConnectionResetError("connection reset by peer")


class HangingBackend:
    """Blocks until the test releases it, like an LLM endpoint that never answers."""

    name = "hanging"

    def __init__(self, release):
        self.release = release

    def refine(self, sem, request, catalog, history=()):
        self.release.wait(30)
        return self.later  # never reached in time


@pytest.fixture()
def release():
    event = threading.Event()
    yield event
    event.set()


@pytest.fixture()
def client(tmp_path, release):
    registry = BackendRegistry()
    registry.register("failing", lambda o: FailingBackend())
    registry.register("crashing", lambda o: CrashingBackend())
    registry.register("hanging", lambda o: HangingBackend(release))
    config = WebConfig(session_dir=tmp_path / "s", backend="failing", max_video_bytes=200_000, max_plan_bytes=50_000)
    with page_client(create_app(config, registry=registry)) as c:
        yield c


def new_session(client):
    return client.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"}).json()["session"]["id"]


def test_loopback_detection_and_cli_warning(capsys, monkeypatch, tmp_path):
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.5")
    parser = argparse.ArgumentParser()
    ui.register(parser.add_subparsers())
    assert parser.parse_args(["ui"]).host == "127.0.0.1"
    served = []
    monkeypatch.setattr("uvicorn.run", lambda app, host, port, **kw: served.append((host, port)))
    args = parser.parse_args(["ui", "--host", "0.0.0.0", "--port", "9999", "--session-dir", str(tmp_path)])
    args.catalog = []
    assert args.func(args) == 0
    assert served == [("0.0.0.0", 9999)]
    assert "warning" in capsys.readouterr().err


def test_foreign_host_and_cross_site_writes_are_refused(client):
    assert client.get("/", headers={"host": "evil.example:8765"}).status_code == 421
    assert client.get("/", headers={"host": "localhost:8765"}).status_code == 200
    r = client.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"},
                    headers={"origin": "http://evil.example"})
    assert r.status_code == 403
    ok = client.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"},
                     headers={"origin": "http://127.0.0.1"})
    assert ok.status_code == 200
    for origin in ("null", "http://127.0.0.1:9999", "http://localhost"):
        r = client.post("/api/sessions/1/undo", headers={"origin": origin})
        assert r.status_code == 403, origin


def test_no_request_path_leaves_the_session_folder(client, tmp_path):
    sid = new_session(client)
    (tmp_path / "secret.png").write_bytes(b"x")
    for bad in ("../secret.png", "..%2F..%2Fsecret.png", "%2e%2e/%2e%2e/secret.png", "verify/../../sessions.db",
                "sessions.db", "/etc/passwd", "a/b/c/d.png", "VIDEO.MP4"):
        r = client.get(f"/api/sessions/{sid}/files/{bad}")
        assert r.status_code == 404, bad
    for bad_id in ("0", "-1", "abc", "1.5", "../1", "99999999999999999999"):
        assert client.get(f"/api/sessions/{bad_id}").status_code in (404, 422), bad_id
    assert client.get("/api/sessions/77").status_code == 404
    assert client.get("/api/jobs/../../etc").status_code == 404
    assert client.get("/api/jobs/" + "a" * 32).status_code == 404
    assert client.get(f"/api/sessions/{sid}/export/../../x.xml").status_code in (404, 422)
    assert client.get(f"/api/sessions/{sid}/export/passwd.xml").status_code == 422
    assert client.get("/static/../context.py").status_code == 404


def test_upload_limits_and_type_checks(client):
    junk = client.post("/api/sessions/video", files={"file": ("clip.mp4", b"#!/bin/sh\nrm -rf /\n" * 10, "video/mp4")})
    assert junk.status_code == 415 and "not a video" in junk.json()["detail"]
    big = client.post("/api/sessions/video", files={"file": ("big.mp4", b"\0" * 1_300_000, "video/mp4")})
    assert big.status_code == 413
    plan = bt.dumps(example("cleaning-vision").sem).encode()
    huge = plan.replace(b"<Sequence>", b"<Sequence>" + b"<!-- pad -->" * 6000)
    r = client.post("/api/sessions/plan", files={"file": ("p.xml", huge, "text/xml")})
    assert r.status_code == 413 and "limit" in r.json()["detail"]
    r = client.post("/api/sessions/plan", files={"file": ("p.xml", b"\xff\xfe\x00garbage", "text/xml")})
    assert r.status_code == 415 and "UTF-8" in r.json()["detail"]
    r = client.post(f"/api/sessions/{new_session(client)}/transcribe", files={"audio": ("a.webm", b"hello" * 10)})
    assert r.status_code == 415 and "not audio" in r.json()["detail"]


@pytest.mark.parametrize("doc", [BILLION_LAUGHS, XXE], ids=["billion-laughs", "external-entity"])
def test_xml_bombs_are_rejected_with_a_clear_message(client, doc):
    r = client.post("/api/sessions/plan", files={"file": ("bomb.xml", doc.encode(), "text/xml")})
    assert r.status_code == 400
    assert "DTDs and entities are not allowed" in r.json()["detail"]
    assert client.get("/api/sessions").json() == []


@pytest.mark.parametrize("backend", ["failing", "crashing"])
def test_failing_backend_leaves_the_plan_unchanged(client, backend):
    sid = new_session(client)
    client.put("/api/settings", json={"backend": backend})
    before = client.get(f"/api/sessions/{sid}").json()
    r = client.post(f"/api/sessions/{sid}/refine", json={"request": "clean the tray"})
    assert r.status_code == 200 and r.json()["ok"] is False and r.json()["version"] is None
    assert ("nonsense" if backend == "failing" else "connection reset") in r.json()["error"]
    after = client.get(f"/api/sessions/{sid}").json()
    assert after["current"] == before["current"] and after["head"] == 0
    assert after["last_error"]["request"] == "clean the tray"


def test_hanging_backend_times_out_and_the_page_stays_usable(client, release):
    sid = new_session(client)
    assert client.put("/api/settings", json={"backend": "hanging", "timeout_s": 0.3}).status_code == 200
    r = client.post(f"/api/sessions/{sid}/refine", json={"request": "clean the tray"})
    assert r.json()["ok"] is False and "no answer within 0.3 s" in r.json()["error"]
    release.set()
    s = client.get(f"/api/sessions/{sid}").json()
    assert s["head"] == 0 and s["current"]["poses"][0]["waypoints"][1]["vertical"] == "above"
    edit = {"path": "1", "index": 2, "ip": "center", "vertical": "touching", "axis": "turning", "angle_deg": 0,
            "duration_s": 2}
    assert client.post(f"/api/sessions/{sid}/poses", json=edit).json()["version"] == 1


def test_requests_are_bounded(client):
    sid = new_session(client)
    assert client.post(f"/api/sessions/{sid}/refine", json={"request": "x" * 5000}).status_code == 422
    assert client.post(f"/api/sessions/{sid}/refine", json={"request": ""}).status_code == 422
    assert client.post(f"/api/sessions/{sid}/refine", json={"request": "a", "path": "/etc"}).status_code == 422
    r = client.post("/api/sessions/video", content=b"x", headers={"content-length": "999999999999"})
    assert r.status_code == 413
    r = client.post(f"/api/sessions/{sid}/refine", content=b"x", headers={"content-length": "12000000"})
    assert r.status_code == 413 and "limit" in r.json()["detail"]


def test_static_files_reference_nothing_remote():
    static = resources.files("replan.web").joinpath("static")
    for name in ("index.html", "app.js", "graph.js", "mic.js", "verify.js", "style.css"):
        text = static.joinpath(name).read_text("utf-8").replace("http://www.w3.org/2000/svg", "")
        assert "https://" not in text and "http://" not in text.replace("http://127.0.0.1", ""), name


@pytest.fixture()
def silent_endpoint():
    """A local TCP server that accepts connections and never answers (a hung LLM server)."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(8)
    held = []
    stop = threading.Event()

    def accept():
        server.settimeout(0.1)
        while not stop.is_set():
            try:
                held.append(server.accept()[0])
            except OSError:
                continue

    thread = threading.Thread(target=accept, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.getsockname()[1]}/v1"
    stop.set()
    thread.join(2)
    for conn in held:
        conn.close()
    server.close()


def test_openai_endpoint_that_is_down_or_silent_leaves_the_plan(tmp_path, silent_endpoint, monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("REPLAN_LLM_API_KEY", raising=False)
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    with page_client(create_app(WebConfig(session_dir=tmp_path))) as c:
        sid = new_session(c)
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            closed_port = s.getsockname()[1]
        for url, timeout_s in ((f"http://127.0.0.1:{closed_port}/v1", 5), (silent_endpoint, 0.5)):
            assert c.put("/api/settings", json={"backend": "openai", "base_url": url, "model": "m",
                                                "timeout_s": timeout_s}).status_code == 200
            r = c.post(f"/api/sessions/{sid}/refine", json={"request": "clean the tray"}).json()
            assert r["ok"] is False and r["version"] is None and r["error"], r
            assert c.get(f"/api/sessions/{sid}").json()["head"] == 0
