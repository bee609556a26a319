"""The plan-core CLI, run in an isolated folder through its entry point."""

import os
import subprocess
import sys

import pytest

from replan import bt
from replan.cli import main
from replan.examples import example


@pytest.fixture()
def in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_examples_export_explain_synthesize_round_trip(in_tmp, capsys):
    assert main(["examples", "-o", "ex"]) == 0
    assert (in_tmp / "ex" / "pouring-vision.exe.xml").exists()
    assert main(["explain", "ex/cleaning-vision.exe.xml", "-o", "sem.xml"]) == 0
    assert bt.load("sem.xml") == example("cleaning-vision").sem
    assert main(["synthesize", "sem.xml", "--vision", "ex/cleaning-vision.exe.xml", "-o", "exe.xml"]) == 0
    assert bt.load("exe.xml") == example("cleaning-vision").exe


def test_validate_prints_repairs_and_fails_cleanly(in_tmp, capsys):
    text = bt.dumps(example("cleaning-vision").sem).replace("bottom-left corner", "bottom left corner")
    (in_tmp / "p.xml").write_text("Here it is:\n" + text)
    assert main(["validate", "p.xml", "-o", "fixed.xml"]) == 0
    out = capsys.readouterr().out
    assert "'bottom left corner' read as 'bottom-left corner'" in out
    assert bt.load("fixed.xml") == example("cleaning-vision").sem
    (in_tmp / "bad.xml").write_text(text.replace("center", "middle of nowhere"))
    assert main(["validate", "bad.xml"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("replan: error:") and "known:" in err and "Traceback" not in err


def test_show_and_errors_are_one_line(in_tmp, capsys):
    main(["examples", "pouring-vision", "-o", "."])
    assert main(["show", "pouring-vision.sem.xml"]) == 0
    assert "right rim, below, tilting -45°" in capsys.readouterr().out
    assert main(["show", "missing.xml"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "cannot read missing.xml" in err[0]
    assert main(["explain", "pouring-vision.sem.xml"]) == 2


def test_console_script_runs(in_tmp):
    exe = os.path.join(os.path.dirname(sys.executable), "replan")
    out = subprocess.run([exe, "examples"], capture_output=True, text=True, check=True)
    assert "cleaning-user-study" in out.stdout
