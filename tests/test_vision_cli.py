"""The vision CLI run in an isolated folder: demos generate, track, segment, plan, extract."""

import json

import pytest

from replan import bt
from replan.cli.main import main


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    assert main(["demos", "generate", "--task", "pouring", "--seed", "0", "-o", str(d / "demo")]) == 0
    return d


def test_stage_by_stage_equals_extract(demo, capsys):
    d = demo
    assert main(["track", str(d / "demo" / "video.mp4"), "-o", str(d / "t.npz")]) == 0
    assert main(["segment", str(d / "t.npz"), "-o", str(d / "kp.json"), "--plot", str(d / "mi.png")]) == 0
    assert main(["plan", str(d / "kp.json"), "-o", str(d / "exe.xml"), "--sem", str(d / "sem.xml")]) == 0
    assert main(["extract", str(d / "demo" / "video.mp4"), "-o", str(d / "exe2.xml"), "--sem", str(d / "sem2.xml"),
                 "--keyposes", str(d / "kp2.json")]) == 0
    assert (d / "exe.xml").read_text() == (d / "exe2.xml").read_text()
    sem = bt.load(d / "sem.xml")
    assert [str(w.target) for _, n in sem.trajectories() for w in n.waypoints][1].startswith("right rim, below")
    kp = json.loads((d / "kp.json").read_text())
    assert kp["params"]["bin_m"] == 0.01 and kp["params"]["window"] == 31 and kp["params"]["d_th_oo_m"] == 0.1
    assert (d / "mi.png").stat().st_size > 1000
    out = capsys.readouterr().out
    assert "3 key instant(s)" in out


def test_parameters_reach_the_output(demo):
    d = demo
    assert main(["segment", str(d / "demo" / "truth.npz"), "-o", str(d / "kp3.json"), "--window", "21",
                 "--d-th-oo-m", "0.12"]) == 0
    params = json.loads((d / "kp3.json").read_text())["params"]
    assert params["window"] == 21 and params["d_th_oo_m"] == 0.12


def test_errors_are_one_line(tmp_path, capsys):
    (tmp_path / "x.mp4").write_text("no video")
    assert main(["extract", str(tmp_path / "x.mp4"), "-o", str(tmp_path / "e.xml")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("replan: error:") and "not a video" in err and "Traceback" not in err
    assert main(["segment", str(tmp_path / "x.mp4"), "-o", str(tmp_path / "k.json"), "--window", "30"]) == 2
    assert "window must be an odd number" in capsys.readouterr().err
