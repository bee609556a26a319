"""Extraction from the page: a bundled demonstration or an uploaded video becomes a session whose
version 0 is the vision plan, with the video (re-encoded for the browser), the key instants and
the MI plot; bad uploads are refused before anything runs."""

import io

import av
import numpy as np
import pytest
from fastapi.testclient import TestClient

from mi_dots import dot_centres, image_width
from replan.demos import default_demo
from replan.web import WebConfig, create_app
from web_client import wait_job


def blank_video(frames=12) -> bytes:
    buf = io.BytesIO()
    with av.open(buf, "w", format="mp4") as out:
        s = out.add_stream("mpeg4", rate=12)
        s.width, s.height, s.pix_fmt = 320, 180, "yuv420p"
        for _ in range(frames):
            img = np.full((180, 320, 3), 128, np.uint8)
            for p in s.encode(av.VideoFrame.from_ndarray(img, format="rgb24")):
                out.mux(p)
        for p in s.encode(None):
            out.mux(p)
    return buf.getvalue()


@pytest.fixture(scope="module")
def demo_video():
    return default_demo("cleaning").video.read_bytes()


@pytest.fixture()
def client(tmp_path):
    config = WebConfig(session_dir=tmp_path, max_video_bytes=4_000_000)
    with TestClient(create_app(config), base_url="http://127.0.0.1") as c:
        yield c


def test_uploaded_video_becomes_a_session_with_its_demonstration(client, demo_video, tmp_path):
    r = client.post("/api/sessions/video", files={"file": ("my demo.mp4", demo_video, "video/mp4")})
    assert r.status_code == 200, r.text
    job = wait_job(client, r.json()["job"])
    assert job["state"] == "done", job
    sid = job["result"]["session"]
    s = client.get(f"/api/sessions/{sid}").json()
    assert s["source"] == {"kind": "video", "name": "my demo"}
    poses = s["current"]["poses"]
    assert poses[0]["reference"] == "tray" and sum(len(p["waypoints"]) for p in poses) >= 3
    vision = s["vision"]
    assert 15 < vision["duration_s"] < 20
    labels = [k["label"] for k in vision["key_instants"]]
    expected = [f"TP{i}" if n == 1 else f"{n}:TP{i}" for n, p in enumerate(poses, start=1)
                for i in range(1, len(p["waypoints"]) + 1)]
    assert labels == expected
    assert all(0 < k["t_s"] < vision["duration_s"] for k in vision["key_instants"])
    video = client.get(vision["video_url"], headers={"range": "bytes=0-99"})
    assert video.status_code == 206 and video.content[4:8] == b"ftyp" and len(video.content) == 100
    png = client.get(vision["mi_plot_url"]).content
    assert png[:4] == b"\x89PNG"
    # the page is told where the MI plot's time axis lies: each key instant's x from the axes the
    # server sends falls on the dot matplotlib drew for it (found in the pixels, tests/mi_dots.py)
    (panel,) = vision["mi_axes"]
    assert {k["object"] for k in vision["key_instants"]} == {panel["object"]}
    dots, width = dot_centres(png), image_width(png)
    assert len(dots) == len(vision["key_instants"])
    for k, (dot_x, _) in zip(sorted(vision["key_instants"], key=lambda k: k["t_s"]), dots, strict=True):
        x = (panel["left"] + (k["t_s"] - panel["t0_s"]) / (panel["t1_s"] - panel["t0_s"])
             * (panel["right"] - panel["left"])) * width
        assert abs(x - dot_x) < 1.5, (k, x, dot_x)
    assert list((tmp_path / "uploads").iterdir()) == [], "the work folder is removed"


def test_bundled_demo_is_extracted(client):
    r = client.post("/api/sessions", json={"source": "demo", "name": "pouring"})
    job = wait_job(client, r.json()["job"])
    assert job["state"] == "done", job
    s = client.get(f"/api/sessions/{job['result']['session']}").json()
    assert s["source"] == {"kind": "demo", "name": "pouring"} and s["current"]["poses"][0]["reference"] == "glass"
    assert client.post("/api/sessions", json={"source": "demo", "name": "juggling"}).status_code == 400


def test_bad_videos_are_refused_with_a_clear_message(client, tmp_path):
    text = client.post("/api/sessions/video", files={"file": ("a.mp4", b"GIF89a" + b"\0" * 100, "video/mp4")})
    assert text.status_code == 415 and "not a video" in text.json()["detail"]
    fake = client.post("/api/sessions/video", files={"file": ("b.mp4", b"\0\0\0\x18ftypmp42" + b"\x07" * 5000)})
    assert fake.status_code == 415 and "cannot be opened" in fake.json()["detail"]
    big = client.post("/api/sessions/video", files={"file": ("c.mp4", b"\0\0\0\x18ftypmp42" + b"\0" * 4_500_000)})
    assert big.status_code == 413 and "limit" in big.json()["detail"]
    assert list((tmp_path / "uploads").iterdir()) == []
    blank = client.post("/api/sessions/video", files={"file": ("blank.mp4", blank_video(), "video/mp4")})
    job = wait_job(client, blank.json()["job"])
    assert job["state"] == "failed" and "no ArUco marker" in job["message"] and "blank" in job["message"], job
    assert str(tmp_path) not in job["message"], "no server path in messages"
    assert client.get("/api/sessions").json() == []
