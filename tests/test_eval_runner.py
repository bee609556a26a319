"""``replan eval`` on small evaluation files written here (the paper's sentences are not used in tests)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from llm_fake_server import recorded
from replan.catalog import Catalog
from replan.cli.main import main
from replan.eval import EvalError, grid_cells, load_suite, pour_index
from replan.eval.judges import ALL_CELLS, CleaningJudge, PouringJudge, tilt_profile_deg
from replan.eval.physics import NoPhysics, physics_judge
from replan.examples import example

CATALOG = Catalog.builtin()

CLEANING_YAML = """
task: cleaning
start_plan: user_study_start
subjects:
  - id: 1
    requests: ["wipe everything please"]
  - id: 2
    naive: true
    requests: ["do something odd", "wipe the upper half"]
"""

POURING_YAML = """
task: pouring
start_plan: pouring_correct
requests:
  - {id: A1, intent: less, paper_ok: true, text: "a smaller glass of water"}
  - {id: A2, intent: more, paper_ok: false, text: "a bigger glass of water"}
"""


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def test_load_suite_checks_the_file(tmp_path: Path) -> None:
    suite = load_suite(write(tmp_path / "c.yaml", CLEANING_YAML))
    assert suite.example_name == "cleaning-user-study" and suite.name == "c"
    assert [len(s.requests) for s in suite.subjects] == [1, 2]
    with pytest.raises(EvalError, match="unknown start_plan 'nowhere'"):
        load_suite(write(tmp_path / "d.yaml", "task: pouring\nstart_plan: nowhere\nrequests: "
                                              "[{id: x, intent: less, text: t}]\n"))
    with pytest.raises(EvalError, match="either 'subjects'"):
        load_suite(write(tmp_path / "e.yaml", "task: cleaning\nstart_plan: user_study_start\n"))
    with pytest.raises(EvalError, match="Extra inputs"):
        load_suite(write(tmp_path / "f.yaml", CLEANING_YAML + "rating: 5\n"))


def test_grid_cells_of_paths() -> None:
    size = (0.40, 0.30)
    top = [np.array([-0.2, 0.15]), np.array([0.2, 0.15])]
    assert grid_cells(top, size) == {"top-left", "top-center", "top-right"}
    z = [np.array(p) for p in ([-0.2, 0.15], [0.2, 0.15], [-0.2, -0.15], [0.2, -0.15])]
    assert grid_cells(z, size) == ALL_CELLS - {"middle-left", "middle-right"}  # a Z misses two cells
    rows = [np.array(p) for p in ([-0.2, 0.15], [0.2, 0.15], [0.2, 0.0], [-0.2, 0.0], [-0.2, -0.15], [0.2, -0.15])]
    assert grid_cells(rows, size) == ALL_CELLS
    assert grid_cells([np.array([0.0, 0.0])], size) == set()
    rng = np.random.default_rng(3)
    for _ in range(50):  # a path inside one cell stays in that cell
        a, b = rng.uniform([-0.19, -0.14], [-0.07, -0.06], size=(2, 2))
        assert grid_cells([a, b], size) == {"bottom-left"}


def test_pour_index_grows_with_tilt_and_time() -> None:
    start = example("pouring-correct", CATALOG).exe
    node = start.trajectories()[0][1]
    t, tilt = tilt_profile_deg(node)  # type: ignore[arg-type]
    assert t[0] == 0.0 and tilt[0] == 0.0 and 80 < tilt.max() < 90
    base = pour_index(node)  # type: ignore[arg-type]
    assert base > 0
    slower = node.with_waypoints(tuple(w.__class__(w.target, w.duration_s * 2) for w in node.waypoints))  # type: ignore[attr-defined]
    assert pour_index(slower) == pytest.approx(2 * base, rel=0.02)
    assert pour_index(node, onset_deg=89.0) == 0.0  # type: ignore[arg-type]


def test_judges_on_the_start_plans() -> None:
    clean = example("cleaning-user-study", CATALOG)
    verdict = CleaningJudge(CATALOG, clean.exe, NoPhysics()).judge(clean.sem)
    assert not verdict.passed
    assert {c.name for c in verdict.checks if c.passed is False} == {"labels", "grid", "stiffness"}
    assert [c.passed for c in verdict.checks if c.name in ("contact", "force")] == [None, None]
    pour = example("pouring-correct", CATALOG)
    judge = PouringJudge(CATALOG, pour.exe, NoPhysics())
    assert not judge.judge(pour.sem, "less").passed and not judge.judge(pour.sem, "more").passed


def test_eval_user_study_via_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    yaml_path = write(tmp_path / "tiny_study.yaml", CLEANING_YAML)
    opt = tmp_path / "answers.json"
    opt.write_text(json.dumps([recorded("good_xml.xml"), "", "", "", recorded("prose_around.txt")]), "utf-8")
    code = main(["eval", str(yaml_path), "--backend", "scripted", "--backend-option", f"answers={opt}",
                 "--physics", "none", "--out", str(tmp_path / "out"), "--no-progress"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "| subjects with a plan that cleans the whole tray | 1/2 | 10/10 |" in out
    assert "| requests | 3 | 24 |" in out and "| rated not satisfied | 1 | 3 |" in out
    data = json.loads((tmp_path / "out" / "tiny_study.json").read_text("utf-8"))
    s1, s2 = data["subjects"]
    assert s1["final"]["passed"] and s1["requests"][0]["rating"] == "satisfied"
    assert s1["final"]["facts"]["cells"] == sorted(ALL_CELLS)
    assert [r["rating"] for r in s2["requests"]] == ["not", "satisfied"]
    assert not s2["final"]["passed"]
    assert any(c["name"] == "grid" and not c["passed"] for c in s2["final"]["checks"])
    assert data["summary"]["first_full_tray_request"] == {"1": 1, "2": None}
    assert (tmp_path / "out" / "tiny_study.md").read_text("utf-8") == out


def _pouring_answers(path: Path) -> str:
    less = {"edits": [{"op": "set_label", "steps": [3], "angle_deg": -70}]}
    more = {"edits": [{"op": "repeat_range", "start": 2, "end": 3}]}
    path.write_text(json.dumps([json.dumps(less), json.dumps(more)]), "utf-8")
    return f"answers={path}"


@pytest.mark.parametrize("physics", ["none", "twin"])
def test_eval_pouring_cases_via_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str], physics: str) -> None:
    if physics == "twin" and isinstance(physics_judge("auto"), NoPhysics):
        pytest.skip("the digital twin is not installed")
    yaml_path = write(tmp_path / "tiny_pour.yaml", POURING_YAML)
    code = main(["eval", str(yaml_path), "--backend", "scripted", "--mode", "edits", "--backend-option",
                 _pouring_answers(tmp_path / "a.json"), "--physics", physics, "--out", str(tmp_path)])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "| adapted plans judged satisfactory | 2/2 | 17/20 |" in out
    assert "| same verdict as the paper's experimenter | 1/2 | - |" in out
    data = json.loads((tmp_path / "tiny_pour.json").read_text("utf-8"))
    a1, a2 = data["cases"]
    names = {c["name"] for c in a1["verdict"]["checks"] if c["counts"]}
    assert names == ({"above", "pour index"} if physics == "none" else {"above", "volume", "collision", "spill"})
    assert a1["verdict"]["facts"]["pour_ratio"] < 0.85 < 1.15 < a2["verdict"]["facts"]["pour_ratio"]
    if physics == "twin":
        assert 0 < a1["verdict"]["facts"]["glass_ml"] < a2["verdict"]["facts"]["glass_ml"]


def test_eval_errors_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["eval", str(tmp_path / "missing.yaml")])
    assert code == 2 and "cannot read" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["eval", str(write(tmp_path / "p.yaml", POURING_YAML)), "--physics", "quantum"])
    assert "invalid choice: 'quantum'" in capsys.readouterr().err
