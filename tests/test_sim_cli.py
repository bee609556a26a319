"""``replan simulate``: report, plots and trace files; exit code 1 on FAIL."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from replan import bt
from replan.cli.main import main
from replan.examples import example


@pytest.mark.parametrize(("name", "rc"), [("pouring-correct", 0), ("pouring-vision", 1)])
def test_simulate_writes_report_plots_and_trace(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                name: str, rc: int) -> None:
    plan = tmp_path / f"{name}.exe.xml"
    bt.dump(example(name).exe, plan)
    out = tmp_path / "out"
    code = main(["simulate", str(plan), "--json", str(out / "report.json"), "--plots", str(out / "plots"),
                 "--trace", str(out / "trace.npz")])
    assert code == rc
    printed = capsys.readouterr().out
    assert printed.startswith("PASS" if rc == 0 else "FAIL")
    report = json.loads((out / "report.json").read_text())
    assert report["passed"] is (rc == 0)
    assert sorted(p.name for p in (out / "plots").iterdir()) == ["height_force.png", "pouring.png", "trajectory.png"]
    assert (out / "trace.npz").stat().st_size > 0
    if rc:
        assert "the jug hits the glass" in printed


def test_simulate_reports_a_semantic_plan_as_a_user_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    plan = tmp_path / "sem.xml"
    bt.dump(example("pouring-correct").sem, plan)
    assert main(["simulate", str(plan)]) == 2
    assert "decode it" in capsys.readouterr().err


def test_force_limit_and_required_contact_are_options(tmp_path: Path) -> None:
    plan = tmp_path / "study.exe.xml"
    bt.dump(example("cleaning-user-study").exe, plan)
    assert main(["simulate", str(plan)]) == 0
    assert main(["simulate", str(plan), "--require-contact", "--json", str(tmp_path / "r.json")]) == 1
    assert json.loads((tmp_path / "r.json").read_text())["reasons"][0]["kind"] == "no_contact"
