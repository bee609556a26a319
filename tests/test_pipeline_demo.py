"""`replan demo`: the paper's story on the bundled demonstration, end to end."""

import sqlite3

import pytest

from replan import bt
from replan.catalog import Catalog
from replan.cli import main
from replan.examples import example
from replan.pipeline import numeric_changes
from replan.semantic import decode


@pytest.fixture(scope="module")
def cleaning_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    code = main(["demo", "-o", str(out), "--task", "cleaning"])
    return code, out


def test_demo_fails_before_and_passes_after_refinement(cleaning_report, capsys):
    code, out = cleaning_report
    assert code == 0  # non-zero unless the vision plan FAILs and the refined plan PASSes
    summary = (out / "summary.md").read_text()
    assert summary.index("**FAIL**") < summary.index("**PASS**")
    assert "loses contact" in summary
    for name in ("exe0.xml", "sem0.xml", "sem1.xml", "sem2.xml", "exeN.xml"):
        assert bt.check_btcpp_rules((out / "cleaning" / "plans" / name).read_text()) == []
    for plot in ("mi.png", "twin-before/report.json", "twin-after/report.json"):
        assert (out / "cleaning" / plot).stat().st_size > 0
    assert (out / "summary.html").read_text().startswith("<!doctype html>")


def test_demo_sessions_open_in_the_web_ui(cleaning_report):
    _, out = cleaning_report
    db = sqlite3.connect(out / "ui" / "sessions.db")
    versions = db.execute("SELECT COUNT(*) FROM versions").fetchone()[0]
    assert versions == 3  # SemBT_0 and one version per request
    assert (out / "ui" / "files" / "1" / "vision.json").exists()


def test_only_z_changes_for_the_corrected_heights():
    ex = example("cleaning-vision")
    text = bt.dumps(ex.sem).replace("above, turning", "touching, turning")
    text = text.replace("below, turning", "touching, turning")
    text = text.replace('target-pose_1="right-edge mid point, touching', 'target-pose_1="right-edge mid point, above')
    exe_n = decode(bt.loads(text), ex.exe, Catalog.builtin())
    lines = numeric_changes(ex.exe, exe_n)
    assert lines[0] == "TP1: unchanged (the vision numbers)"
    assert all(line.startswith(f"TP{i}: z ") and "-> +0.0000 m" in line for i, line in enumerate(lines[1:], start=2))
