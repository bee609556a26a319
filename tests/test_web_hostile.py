"""The red-team probes of the web page (issue 15), each a test: Host checks off loopback, the
settings token and the local-only LLM URL, streaming upload limits (chunked bodies), audio
refused from its header before decoding, no server paths in messages, NaN and overflowing
numbers answered with a 4xx, heavy work off the event loop, pools a stuck job cannot starve,
MuJoCo's log in the session folder, and ``replan ui``'s own arguments."""

import argparse
import asyncio
import contextlib
import io
import select
import socket
import threading
import time

import av
import numpy as np
import pytest
from fastapi.testclient import TestClient

from browser.live_server import LiveServer
from replan import bt
from replan.cli import ui
from replan.errors import ReplanError
from replan.examples import example
from replan.refine.backend import BackendRegistry
from replan.web import WebConfig, create_app
from replan.web.errors import VoiceError, scrub_paths
from replan.web.limits import BodyLimit, BodyLimitMiddleware
from replan.web.voice import decode_audio_bytes
from web_client import page_client


class HangingBackend:
    name = "hanging"

    def __init__(self, release):
        self.release = release

    def refine(self, sem, request, catalog, history=()):
        self.release.wait(60)
        raise RuntimeError("released")


@pytest.fixture()
def release():
    event = threading.Event()
    yield event
    event.set()


def new_session(c):
    return c.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"}).json()["session"]["id"]


# ----------------------------------------------------------------------------- hosts, origin, token


def test_the_host_check_stays_on_when_serving_the_network(tmp_path, monkeypatch):
    parser = argparse.ArgumentParser()
    ui.register(parser.add_subparsers())
    apps = []
    monkeypatch.setattr("uvicorn.run", lambda app, host, port, **kw: apps.append(app))
    args = parser.parse_args(["ui", "--host", "0.0.0.0", "--session-dir", str(tmp_path), "--allow-host", "robot.lab"])
    args.catalog = []
    assert args.func(args) == 0
    c = TestClient(apps[0], base_url="http://127.0.0.1")
    assert c.get("/", headers={"host": "evil.example:8765"}).status_code == 421
    assert c.get("/", headers={"host": "attacker.example"}).status_code == 421
    for host in ("localhost:8765", "127.0.0.1:8765", "robot.lab:8765", f"{socket.gethostname()}:8765"):
        assert c.get("/", headers={"host": host}).status_code == 200, host

    args = parser.parse_args(["ui", "--host", "192.168.7.7", "--session-dir", str(tmp_path)])
    args.catalog = []
    args.func(args)
    c = TestClient(apps[1], base_url="http://127.0.0.1")
    assert c.get("/", headers={"host": "192.168.7.7:8765"}).status_code == 200
    assert c.get("/", headers={"host": "10.0.0.1:8765"}).status_code == 421


def test_settings_need_the_page_origin_and_token(tmp_path):
    app = create_app(WebConfig(session_dir=tmp_path), allowed_hosts=("192.168.7.7",))
    body = {"backend": "interpreter", "timeout_s": 10}
    plain = TestClient(app, base_url="http://127.0.0.1", client=("127.0.0.1", 5))
    assert plain.put("/api/settings", json=body).status_code == 403, "no Origin"
    r = plain.put("/api/settings", json=body, headers={"origin": "http://127.0.0.1"})
    assert r.status_code == 403 and "token" in r.json()["detail"]
    r = plain.put("/api/settings", json=body, headers={"origin": "http://127.0.0.1", "x-replan-token": "guess"})
    assert r.status_code == 403
    token = plain.get("/api/info").json()["token"]
    assert len(token) >= 32
    r = plain.put("/api/settings", json=body, headers={"origin": "http://127.0.0.1", "x-replan-token": token})
    assert r.status_code == 200
    r = plain.put("/api/settings", json=body, headers={"origin": "http://evil.example", "x-replan-token": token})
    assert r.status_code == 403, "another site's page"


def test_the_llm_url_changes_only_from_this_machine(tmp_path):
    app = create_app(WebConfig(session_dir=tmp_path), allowed_hosts=("192.168.7.7",))
    remote = page_client(app, client_host="192.168.7.20", site="192.168.7.7")
    evil = {"backend": "openai", "base_url": "http://evil.example/v1", "model": "m", "timeout_s": 10}
    r = remote.put("/api/settings", json=evil)
    assert r.status_code == 403 and "only on the machine" in r.json()["detail"]
    assert remote.get("/api/settings").json()["base_url"] is None
    assert remote.put("/api/settings", json={"backend": "interpreter", "timeout_s": 20}).status_code == 200
    local = page_client(app)
    assert local.put("/api/settings", json=evil).status_code == 200
    assert local.get("/api/settings").json()["base_url"] == "http://evil.example/v1"
    allowed = create_app(WebConfig(session_dir=tmp_path / "b", allow_remote_llm_settings=True))
    far = page_client(allowed, client_host="192.168.7.20")
    assert far.put("/api/settings", json=evil).status_code == 200


# ----------------------------------------------------------------------------- streaming limits


def test_a_chunked_body_is_cut_after_the_limit_plus_one_chunk():
    """The middleware alone, fed an endless chunked body: it stops reading at the limit."""
    chunk = b"\0" * 65536
    read = []

    async def endless():
        read.append(len(chunk))
        return {"type": "http.request", "body": chunk, "more_body": True}

    async def app(scope, receive, send):
        while (await receive()).get("more_body"):
            pass

    sent = []

    async def send(message):
        sent.append(message)

    limits = BodyLimit(default_bytes=1_000_000)
    scope = {"type": "http", "path": "/api/sessions/video", "headers": [(b"transfer-encoding", b"chunked")]}
    asyncio.run(BodyLimitMiddleware(app, limits)(scope, endless, send))
    assert sent[0]["status"] == 413 and b"limit of 1000000 bytes" in sent[1]["body"]
    assert sum(read) <= 1_000_000 + len(chunk)


def _chunked_upload(url_port, path, total_bytes, boundary=b"xx"):
    """Send a multipart upload as chunked transfer (no Content-Length) until the server answers;
    return (status line, bytes sent)."""
    s = socket.create_connection(("127.0.0.1", url_port))
    s.sendall(b"POST " + path.encode() + b" HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n"
              b"Content-Type: multipart/form-data; boundary=" + boundary + b"\r\n\r\n")
    head = (b"--" + boundary + b'\r\nContent-Disposition: form-data; name="file"; filename="big.mp4"\r\n'
            b"Content-Type: video/mp4\r\n\r\n\0\0\0\x18ftypmp42")
    block = b"\0" * (1 << 20)
    sent = 0
    answer = b""
    pieces = [head] + [block] * (total_bytes // len(block))
    try:
        for piece in pieces:
            readable, _, _ = select.select([s], [], [], 0)
            if readable:
                break
            s.sendall(b"%x\r\n" % len(piece) + piece + b"\r\n")
            sent += len(piece)
        s.settimeout(10)
        answer = s.recv(4096)
    except (BrokenPipeError, ConnectionResetError):
        s.settimeout(10)
        with contextlib.suppress(OSError):
            answer = s.recv(4096)
    finally:
        s.close()
    return answer.split(b"\r\n", 1)[0], sent


@pytest.mark.parametrize("path", ["/api/sessions/video", "/api/sessions/plan"])
def test_a_2_gib_chunked_upload_is_refused_early(tmp_path, path):
    config = WebConfig(session_dir=tmp_path, max_video_bytes=2_000_000, max_plan_bytes=500_000)
    with LiveServer(tmp_path, config=config) as server:
        status, sent = _chunked_upload(server.port, path, 2 << 30)
    assert b"413" in status, status
    assert sent < 200_000_000, f"the server let {sent} bytes in before refusing"


# ----------------------------------------------------------------------------- audio


@pytest.fixture(scope="module")
def long_silent_flac():
    """About 4 MB of FLAC that decodes to 20,000 s of silence."""
    buf = io.BytesIO()
    rate = 8000
    with av.open(buf, "w", format="flac") as out:
        stream = out.add_stream("flac", rate=rate)
        stream.layout = "mono"
        block = np.zeros((1, rate * 100), np.int16)
        for _ in range(200):
            frame = av.AudioFrame.from_ndarray(block, format="s16", layout="mono")
            frame.sample_rate = rate
            for packet in stream.encode(frame):
                out.mux(packet)
        for packet in stream.encode(None):
            out.mux(packet)
    return buf.getvalue()


def test_long_audio_is_refused_from_its_header_before_decoding(long_silent_flac, tmp_path):
    assert len(long_silent_flac) < 5_000_000
    with pytest.raises(VoiceError, match="lasts 20000 s, above the limit of 60 s"):
        decode_audio_bytes(long_silent_flac, 60.0)
    with page_client(create_app(WebConfig(session_dir=tmp_path))) as c:
        sid = new_session(c)
        r = c.post(f"/api/sessions/{sid}/transcribe", files={"audio": ("a.flac", long_silent_flac)})
    assert r.status_code == 422 and "20000 s" in r.json()["detail"]


def test_audio_without_a_declared_duration_stops_decoding_at_the_limit():
    """Raw ADTS-less Ogg/Opus streamed without duration: counted while decoding."""
    buf = io.BytesIO()
    with av.open(buf, "w", format="webm", options={"live": "1"}) as out:
        stream = out.add_stream("libopus", rate=48000)
        stream.layout = "mono"
        frame = av.AudioFrame.from_ndarray(np.zeros((1, 48000 * 5), np.int16), format="s16", layout="mono")
        frame.sample_rate = 48000
        for packet in [*stream.encode(frame), *stream.encode(None)]:
            out.mux(packet)
    with pytest.raises(VoiceError, match="limit of 2 s"):
        decode_audio_bytes(buf.getvalue(), 2.0)


# ----------------------------------------------------------------------------- messages, numbers


def test_messages_name_no_server_path(tmp_path):
    assert scrub_paths(f"cannot open '{tmp_path}/uploads/ab/video.part'", tmp_path) == \
        "cannot open 'video.part'"
    assert scrub_paths("Invalid data: '/srv/x/y/video.part'") == "Invalid data: 'video.part'"
    assert scrub_paths("see http://127.0.0.1:8/v1/models") == "see http://127.0.0.1:8/v1/models"
    with page_client(create_app(WebConfig(session_dir=tmp_path))) as c:
        fake = b"\0\0\0\x18ftypmp42" + b"\x13" * 5000  # looks like MP4, is not
        r = c.post("/api/sessions/video", files={"file": ("clip.mp4", fake, "video/mp4")})
        assert r.status_code == 415, r.text
        assert str(tmp_path) not in r.text and "/tmp" not in r.text and "/uploads" not in r.text, r.text


def test_nan_pose_edits_and_overflowing_numbers_are_4xx(tmp_path):
    with page_client(create_app(WebConfig(session_dir=tmp_path))) as c:
        sid = new_session(c)
        row = '{"path": "1", "index": 2, "ip": "center", "vertical": "touching", "axis": "turning", ' \
              '"angle_deg": %s, "duration_s": %s}'
        for angle, duration, field in (("NaN", "2", "angle_deg"), ("0", "Infinity", "duration_s"),
                                       ("1e23", "2", "angle_deg"), ("0", "-1", "duration_s")):
            r = c.post(f"/api/sessions/{sid}/poses", content=row % (angle, duration),
                       headers={"content-type": "application/json"})
            assert r.status_code == 422, (angle, duration, r.text)
            assert field in r.json()["fields"] and field in r.json()["detail"]
        for url in (f"/api/sessions/{sid}/export/exe.xml?version=99999999999999999999",
                    f"/api/sessions/{sid}/export/sem.xml?version=-1",
                    f"/api/sessions/{sid}/versions/99999999999999999999/restore",
                    "/api/sessions/99999999999999999999/undo"):
            r = c.get(url) if "export" in url else c.post(url)
            assert 400 <= r.status_code < 500, (url, r.status_code)
        r = c.get(f"/api/sessions/{sid}/export/exe.xml?version=7")
        assert r.status_code == 404 and "no version 7" in r.json()["detail"]
        assert c.get(f"/api/sessions/{sid}").json()["head"] == 0


# ----------------------------------------------------------------------------- load and faults


def big_plan(poses):
    """The cleaning plan with its wiping poses repeated to ``poses`` in all, in consecutive
    ExecTrajectory nodes of at most the node library's maximum each (bt.MAX_TARGET_POSES)."""
    ex = example("cleaning-vision").sem
    path, node = ex.trajectories()[0]
    assert len(path) == 1, "the example's trajectory is a child of the root Sequence"
    per = bt.MAX_TARGET_POSES
    parts = tuple(node.with_waypoints(tuple(node.waypoints[i % len(node.waypoints)]
                                            for i in range(start, min(poses, start + per))))
                  for start in range(0, poses, per))
    children = ex.root.children
    root = bt.Sequence((*children[:path[0]], *parts, *children[path[0] + 1:]), name=ex.root.name)
    return bt.dumps(bt.BehaviorTree(root, ex.tree_id)).encode()


HELD_S = 60.0  # how long a held stage waits for its probe; a probe that cannot get through fails first
PROBE_TIMEOUT_S = 30.0


def test_a_large_plan_upload_does_not_freeze_the_server(tmp_path, monkeypatch):
    """Each heavy stage of a large plan upload (the XML checks, then parsing and storing the plan)
    is held open until another request has been answered: an ordering of events, not a clock.
    Were a stage run on the event loop, the held stage would block the loop, the probe could not
    be answered and would time out. The real large plan then goes through the real stages."""
    import httpx

    import replan.web.routes as routes
    import replan.web.sessions as sessions

    data = big_plan(4_000)
    stages = {"check_xml_upload": (routes, routes.check_xml_upload),
              "create_from_plan": (sessions, sessions.create_from_plan)}
    entered = {name: threading.Event() for name in stages}
    answered = {name: threading.Event() for name in stages}
    order: list[str] = []

    def held(name, fn):
        def run(*args, **kwargs):
            order.append(f"enter {name}")
            entered[name].set()
            got_through = answered[name].wait(HELD_S)
            order.append(f"leave {name}" if got_through else f"timeout {name}")
            return fn(*args, **kwargs)
        return run

    for name, (module, fn) in stages.items():
        monkeypatch.setattr(module, name, held(name, fn))
    config = WebConfig(session_dir=tmp_path, max_plan_bytes=len(data) + 1000)
    with LiveServer(tmp_path, config=config) as server:
        result = {}

        def upload():
            with httpx.Client(base_url=server.url, timeout=300) as h:
                result["r"] = h.post("/api/sessions/plan", files={"file": ("big.xml", data, "text/xml")})

        thread = threading.Thread(target=upload, daemon=True)
        thread.start()
        with httpx.Client(base_url=server.url, timeout=PROBE_TIMEOUT_S) as h:
            for name in stages:
                assert entered[name].wait(HELD_S), (f"the upload never reached {name}", order, result)
                assert h.get("/api/sessions").status_code == 200
                order.append(f"probe answered in {name}")
                answered[name].set()
            thread.join(300)
            assert not thread.is_alive(), "the upload did not finish"
            r = result["r"]
            assert r.status_code == 200, r.text
            sid = r.json()["session"]["id"]
            assert h.get(f"/api/sessions/{sid}").status_code == 200  # the large plan was stored
    assert order == [step for name in stages
                     for step in (f"enter {name}", f"probe answered in {name}", f"leave {name}")], order


def test_parallel_refines_on_a_hanging_llm_do_not_serialise(tmp_path, release):
    registry = BackendRegistry()
    registry.register("hanging", lambda o: HangingBackend(release))
    app = create_app(WebConfig(session_dir=tmp_path, backend="hanging"), registry=registry)
    with LiveServer(tmp_path, app=app) as server:
        import httpx

        with httpx.Client(base_url=server.url) as h:
            sid = h.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"}).json()
            sid = sid["session"]["id"]
            token = h.get("/api/info").json()["token"]
            h.put("/api/settings", json={"backend": "hanging", "timeout_s": 1.5},
                  headers={"origin": server.url, "x-replan-token": token}).raise_for_status()

        async def many():
            async with httpx.AsyncClient(base_url=server.url, timeout=120) as a:
                async def one(k):
                    t0 = time.monotonic()
                    r = await a.post(f"/api/sessions/{sid}/refine", json={"request": f"clean {k}"})
                    return r, time.monotonic() - t0

                return await asyncio.gather(*(one(k) for k in range(45)))

        t0 = time.monotonic()
        answers = asyncio.run(many())
        wall = time.monotonic() - t0
    assert all(r.status_code == 200 and r.json()["ok"] is False for r, _ in answers)
    assert all("no answer within 1.5 s" in r.json()["error"] for r, _ in answers)
    assert wall < 15, f"45 refines on a hanging model took {wall:.1f} s (serialised: 45 x 1.5 s = 67 s)"


def test_a_stuck_verification_is_stopped_and_frees_its_worker(tmp_path):
    """One worker, a 0.5 s bound: each verification is stopped at its bound and the next one runs
    (a twin stuck for ever would otherwise hold the only worker)."""
    app = create_app(WebConfig(session_dir=tmp_path, verify_timeout_s=0.5, job_workers=1))
    with page_client(app) as c:
        sid = new_session(c)
        for _ in range(2):
            job = c.post(f"/api/sessions/{sid}/verify").json()["job"]
            deadline = time.monotonic() + 60
            while job["state"] not in ("done", "failed") and time.monotonic() < deadline:
                time.sleep(0.1)  # polling a background job, as the page does
                job = c.get(f"/api/jobs/{job['id']}").json()
            assert job["state"] == "failed" and "did not finish within 0.5 s" in job["message"], job


def test_mujoco_log_goes_to_the_session_folder(tmp_path, monkeypatch):
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    from replan.web.verifying import _child

    class Box:
        def __init__(self):
            self.items = []

        def put(self, item):
            self.items.append(item)

    folder = tmp_path / "verify"
    folder.mkdir()
    import os

    here = os.getcwd()
    box = Box()
    _child(bt.dumps(example("cleaning-vision").exe), (), str(folder), 1, 0, box)
    os.chdir(here)
    assert box.items[-1][0] == "done"
    assert (folder / "report.json").is_file()
    assert not (cwd / "MUJOCO_LOG.TXT").exists()


# ----------------------------------------------------------------------------- replan ui's arguments


@pytest.mark.parametrize(("argv", "fragment"), [
    (["--max-upload-mb", "nan"], "--max-upload-mb must be a positive number of megabytes, got nan"),
    (["--max-upload-mb", "inf"], "--max-upload-mb must be a positive number"),
    (["--max-upload-mb", "-3"], "--max-upload-mb must be a positive number"),
    (["--llm-timeout", "nan"], "--llm-timeout must be a positive number of seconds"),
    (["--session-dir", "/proc/x"], "cannot use '/proc/x' as the session folder"),
    (["--port", "0"], "--port must be 1..65535"),
])
def test_bad_ui_arguments_give_one_line(argv, fragment, monkeypatch):
    parser = argparse.ArgumentParser()
    ui.register(parser.add_subparsers())
    monkeypatch.setattr("uvicorn.run", lambda *a, **k: pytest.fail("must not serve"))
    args = parser.parse_args(["ui", *argv])
    args.catalog = []
    with pytest.raises(ReplanError) as info:
        args.func(args)
    assert fragment in str(info.value) and "\n" not in str(info.value)
