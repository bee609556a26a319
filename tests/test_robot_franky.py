"""``replan execute`` against a real franky-sim on a free loopback address (one simulator for the module).

Ground truth: the target poses come from the plan file (the demo's refined pouring exeBT, built
here from the bundled vision example and the paper's requests); the measured poses come from the
simulator over libfranka's protocol; the reach/force verdicts from the twin.
"""

from __future__ import annotations

import json
import os
import random
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("franky", reason="franky-control cannot be installed on this platform")
pytest.importorskip("franky_sim", reason="franky-sim cannot be installed on this platform")

from replan import bt
from replan.catalog import Catalog
from replan.examples import example
from replan.pipeline.story import PILOT_REQUESTS
from replan.refine.backend import default_registry
from replan.refine.refiner import Refiner

LIBFRANKA_PORTS = (1337, 1338)  # the arm's command port and the gripper's, fixed by libfranka
MAX_TRIES = 20
CLI = [sys.executable, "-c", "import sys; from replan.cli.main import main; sys.exit(main(sys.argv[1:]))"]
SRC = Path(__file__).resolve().parents[1] / "src"
SHUTDOWN_TIMEOUT_S = 10.0


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(SRC) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _replan(*args: str, timeout: float = 300.0) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CLI, *args], capture_output=True, text=True,
                          env=_env(), timeout=timeout)


@pytest.fixture(scope="session")
def plans(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The demo's refined pouring exeBT (vision example + the paper's pilot requests) and the vision plan."""
    catalog = Catalog.builtin()
    ex = example("pouring-vision", catalog)
    refiner = Refiner(default_registry().create("interpreter"), catalog, vision_exe=ex.exe, vision_sem=ex.sem)
    sem, exe = ex.sem, ex.exe
    for request in PILOT_REQUESTS["pouring"]:
        outcome = refiner.refine(sem, request, [])
        assert outcome.success, request
        sem = outcome.tree
        exe = outcome.exe if outcome.exe is not None else refiner.decode(sem)
    folder = tmp_path_factory.mktemp("plans")
    (folder / "pouring_n.exe.xml").write_text(bt.dumps(exe))
    (folder / "pouring_0.exe.xml").write_text(bt.dumps(ex.exe))
    return {"refined": folder / "pouring_n.exe.xml", "vision": folder / "pouring_0.exe.xml"}


def _bindable(host: str) -> bool:
    """Whether libfranka's fixed ports (1337 arm, 1338 gripper) are free on ``host`` right now."""
    for port in LIBFRANKA_PORTS:
        with socket.socket() as s:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as franky-sim binds
            try:
                s.bind((host, port))
            except OSError:
                return False
    return True


def _start_simulator(host: str) -> subprocess.Popen[str] | None:
    """``replan robot-sim --host host``, once it listens; None if it could not bind there."""
    proc = subprocess.Popen([*CLI, "robot-sim", "--host", host],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=_env())
    assert proc.stdout is not None
    deadline = time.monotonic() + 60
    seen = []
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        seen.append(line)
        if "listens on" in line:
            return proc
    proc.wait(timeout=SHUTDOWN_TIMEOUT_S)
    output = "".join(seen)
    assert "cannot serve a simulated Franka" in output, f"franky-sim did not start on {host}: {output!r}"
    return None


def _stop(proc: subprocess.Popen[str]) -> None:
    t0 = time.monotonic()
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=SHUTDOWN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=5)
    assert proc.poll() is not None
    assert time.monotonic() - t0 < SHUTDOWN_TIMEOUT_S + 6


@pytest.fixture(scope="session")
def simulator() -> Iterator[str]:
    """``replan robot-sim`` on a loopback address no one else serves on; yields that address.

    libfranka's ports are fixed, so a free simulator is a free address, not a free port: 127.0.0.x
    in a random order (never 127.0.0.1, the default of a simulator a person runs by hand), skipping
    those where the ports are taken and retrying where another suite took them between probe and
    start. The simulator is stopped within a bounded time at the end.
    """
    candidates = [f"127.0.0.{x}" for x in random.sample(range(2, 255), 253)]
    for host in candidates[:MAX_TRIES]:
        if not _bindable(host):
            continue
        proc = _start_simulator(host)
        if proc is not None:
            break
    else:
        pytest.fail(f"no free loopback address for franky-sim among {candidates[:MAX_TRIES]}")
    yield host
    _stop(proc)


def test_refined_pouring_plan_reaches_every_tp(simulator, plans, tmp_path):
    out = tmp_path / "r.json"
    result = _replan("execute", str(plans["refined"]), "--robot", "franky", "--host", simulator, "--json", str(out))
    assert result.returncode == 0, result.stderr
    report = json.loads(out.read_text())
    assert report["completed"] and report["failure"] is None
    plan = bt.load(plans["refined"])
    planned = [(i, w.target.matrix) for i, (_, n) in enumerate(plan.walk())
               for w in getattr(n, "waypoints", ())]
    reached = [t for t in report["targets"] if t["tp_index"] > 0]
    assert len(reached) == len(planned)
    glass = np.eye(4)  # the twin's default layout: the first o_bkg at the world origin
    for t, (_, T_bkg) in zip(reached, planned, strict=True):
        T_world = glass @ T_bkg
        assert np.allclose(t["commanded_xyz_m"], T_world[:3, 3], atol=1e-5)
        err_mm = np.linalg.norm(np.asarray(t["measured_xyz_m"]) - T_world[:3, 3]) * 1000
        assert err_mm < 5.0, t
        assert t["rotation_error_deg"] < 2.0, t
    # the stiffness of the plan (medium = 1500 N/m) and the gripper commands were sent
    assert any(c["translational_n_per_m"] == 1500.0 for c in report["stiffness_commands"])
    kinds = [e["kind"] for e in report["events"]]
    assert "grasp" in kinds and kinds[-1] == "stop"
    assert any("40 N" in e["message"] for e in report["events"] if e["kind"] == "stiffness")


def test_dry_run_moves_nothing(simulator, plans, tmp_path):
    import franky

    robot = franky.Robot(simulator, realtime_config=franky.RealtimeConfig.Ignore)
    before = np.asarray(robot.current_joint_positions)
    out = tmp_path / "dry.json"
    result = _replan("execute", str(plans["refined"]), "--host", simulator, "--dry-run", "--json", str(out))
    assert result.returncode == 0, result.stderr
    assert "joint solution" in result.stdout and result.stdout.count(" q = [") == 5
    time.sleep(0.5)
    after = np.asarray(robot.current_joint_positions)
    assert np.abs(after - before).max() < 0.01  # rad; the plan would turn joints by tens of degrees
    del robot
    report = json.loads(out.read_text())
    assert report["dry_run"] and report["targets"] == []
    assert not any(e["kind"] == "connect" for e in report["events"])


def test_failing_plan_is_refused(simulator, plans):
    result = _replan("execute", str(plans["vision"]), "--host", simulator)
    assert result.returncode == 2
    assert "twin FAILs" in result.stderr and "jug hits the glass" in result.stderr
    assert "Traceback" not in result.stderr


def test_sigint_stops_the_arm(simulator, plans, tmp_path):
    out = tmp_path / "int.json"
    proc = subprocess.Popen([*CLI, "execute", str(plans["refined"]),
                             "--host", simulator, "--force", "--json", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    assert proc.stdout is not None
    line = ""
    while "running on the arm" not in line:
        line = proc.stdout.readline()
        assert line, "execute ended before it ran on the arm"
    time.sleep(3.0)  # a few seconds of motion
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    report = json.loads(out.read_text())
    kinds = [e["kind"] for e in report["events"]]
    assert "interrupted" in kinds and "stop" in kinds
    assert not report["completed"]
    import franky

    robot = franky.Robot(simulator, realtime_config=franky.RealtimeConfig.Ignore)
    assert not robot.is_in_control
