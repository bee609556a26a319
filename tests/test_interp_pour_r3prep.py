"""Pouring, round-3 preparation: physical consequences checked before applying, measured amounts,
and the timing scope of motion phases, on sentences of our own (not the eval's).

Ground truth: the amount or step the sentence names, and the twin's own measurement of the plan
that was applied (``replan.sim.verify``), as the evaluation judges it.
"""

from __future__ import annotations

import json

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.pipeline.plan_check import TwinCheck, plan_check_for
from replan.refine.backend import InterpreterAdapter, OutcomeKind
from replan.refine.chat_backend import ScriptedBackend
from replan.refine.check import ANYWAY, Prediction, ProblemKind, new_problems, split_anyway
from replan.refine.refiner import Refiner
from replan.semantic import decode
from replan.sim import verify

CATALOG = Catalog.builtin()
START = example("pouring-correct", CATALOG)
GLASS_ML = 1000 * CATALOG.get("glass").capacity_l


def _refiner(check: bool = True, backend=None) -> Refiner:
    return Refiner(backend or InterpreterAdapter(), CATALOG, vision_exe=START.exe, vision_sem=START.sem,
                   check=plan_check_for(START.exe, CATALOG) if check else None)


def _measure(sem: BehaviorTree):
    return verify(decode(sem, START.exe, CATALOG, vision_sem=START.sem), CATALOG).metrics


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in tree.trajectories()[0][1].waypoints]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


START_ML = _measure(START.sem).poured_ml


# ----------------------------------------------------------------------------- the check's surface


def _p(poured: float, spilled: float) -> Prediction:
    return Prediction(poured, spilled, 300.0, "glass")


def test_a_new_spill_is_a_problem_and_a_spill_already_there_only_grows():
    assert new_problems(_p(175, 0), _p(200, 3)) == ()  # within the tolerance
    (spill,) = new_problems(_p(175, 0), _p(300, 70))
    assert spill.kind is ProblemKind.SPILL and "70 ml" in spill.text and "300 ml" in spill.text
    (more,) = new_problems(_p(300, 60), _p(300, 120))
    assert more.kind is ProblemKind.MORE_SPILL
    assert new_problems(None, None) == ()


@pytest.mark.parametrize(("said", "kept", "anyway"), [
    (f"pour it again {ANYWAY}", "pour it again", True),
    ("repeat the pour, anyway", "repeat the pour", True),
    ("pour more", "pour more", False),
    ("anyway", "anyway", False),
])
def test_apply_anyway_is_read_off_the_request(said, kept, anyway):
    assert split_anyway(said) == (kept, anyway)


# ----------------------------------------------------------------------------- spills become questions


@pytest.mark.parametrize("request_text", ["run the whole pour two more times", "pour it three times in a row"])
def test_a_repetition_that_would_overflow_asks_and_apply_anyway_applies(request_text):
    refiner = _refiner()
    asked = refiner.refine(START.sem, request_text)
    assert asked.kind is OutcomeKind.QUESTION and asked.tree == START.sem
    assert "spill" in asked.question.text and f"{GLASS_ML:.0f} ml" in asked.question.text
    anyway, safe = asked.question.alternatives
    assert anyway.endswith(ANYWAY)
    applied = refiner.refine(START.sem, anyway)
    assert applied.success
    m = _measure(applied.tree)
    assert m.spilled_ml + m.overflow_ml > 5  # what was asked about is what the twin measures
    fitted = refiner.refine(START.sem, safe)  # "pour about 270 ml": what the glass holds with a margin
    assert fitted.success
    m = _measure(fitted.tree)
    assert m.spilled_ml + m.overflow_ml <= 5 and m.poured_ml > START_ML


def test_without_a_check_the_same_request_applies_as_before():
    assert _refiner(check=False).refine(START.sem, "run the whole pour two more times").success


def test_a_model_backend_goes_through_the_same_check():
    edits = json.dumps({"edits": [{"op": "repeat_nodes", "node": 1, "times": 3}]})
    backend = ScriptedBackend([edits], mode="edits")
    out = _refiner(backend=backend).refine(START.sem, "three times please")
    assert out.kind is OutcomeKind.QUESTION and "spill" in out.question.text


def test_an_angle_the_person_states_is_applied_with_the_twins_warning():
    out = _refiner().refine(START.sem, "set the third step to minus 125 degrees")
    assert out.success and _labels(out.tree)[2].angle_deg == -125
    assert any(m.startswith("warning:") and "spill" in m for m in out.messages)


@pytest.mark.parametrize("request_text", ["tip step 3 a bit further", "lean the deepest tilt further",
                                          "tilt it further so more water comes out"])
def test_a_deeper_tilt_the_reader_chooses_is_kept_within_the_glass(request_text):
    out = _refiner().refine(START.sem, request_text)
    assert out.success, out.error
    m = _measure(out.tree)
    assert m.spilled_ml + m.overflow_ml <= 5
    assert max(abs(l.angle_deg) for l in _labels(out.tree)) > 90
    assert any("kept within what the glass holds" in d for d in out.messages)


# ----------------------------------------------------------------------------- measured amounts


@pytest.mark.parametrize(("request_text", "target_ml"), [
    ("I'd like 130 ml", 130), ("pour roughly 60 millilitres", 60), ("make it a quarter of a glass", GLASS_ML / 4),
    ("fill the glass two thirds of the way", 2 * GLASS_ML / 3), ("pour 25 ml more", START_ML + 25),
    ("pour a fifth less", 0.8 * START_ML), ("reduce the water to half", START_ML / 2),
    ("could I get 2.4 dl", 240), ("fill it up to about a third", GLASS_ML / 3),
    ("I'd want it 3/4 full", 0.75 * GLASS_ML),
    ("halfway full, please", GLASS_ML / 2), ("just half as much as now", START_ML / 2),
])
def test_a_measured_amount_is_poured_within_ten_percent(request_text, target_ml):
    out = _refiner().refine(START.sem, request_text)
    assert out.success, out.error
    m = _measure(out.tree)
    assert abs(m.poured_ml - target_ml) <= max(10.0, 0.1 * target_ml) + 3.0  # the search's tolerance, judged anew
    assert m.spilled_ml + m.overflow_ml <= 5
    assert any("the twin predicts about" in d for d in out.messages)


def test_more_than_the_glass_holds_asks_with_the_catalogs_capacity():
    out = _refiner().refine(START.sem, "pour half a litre")
    assert out.kind is OutcomeKind.QUESTION and f"{GLASS_ML:.0f} ml" in out.question.text
    assert out.question.alternatives and "ml" in out.question.alternatives[0]


def test_a_bound_already_met_changes_nothing_silently():
    out = _refiner().refine(START.sem, "never pour more than 250 ml")
    assert out.kind is OutcomeKind.QUESTION and "already pours" in out.question.text


def test_without_the_twin_a_measured_amount_still_asks():
    out = _refiner(check=False).refine(START.sem, "I'd like 130 ml")
    assert out.kind is OutcomeKind.QUESTION and "130 ml" in out.question.text


def test_the_check_is_not_made_for_a_plan_without_a_container():
    assert plan_check_for(example("cleaning-user-study", CATALOG).exe, CATALOG) is None
    assert isinstance(plan_check_for(START.exe, CATALOG), TwinCheck)


# ----------------------------------------------------------------------------- emptying, complaints


def test_pouring_until_the_jug_is_empty_asks_when_the_glass_is_smaller():
    out = _refiner().refine(START.sem, "continue pouring until the jug is empty")
    assert out.kind is OutcomeKind.QUESTION and "sense" in out.question.text


@pytest.mark.parametrize("request_text", ["that's barely a gulp", "that was barely a mouthful of water"])
def test_barely_a_mouthful_is_too_little(request_text):
    out = _refiner().refine(START.sem, request_text)
    assert out.success, out.error
    assert _measure(out.tree).poured_ml > START_ML


def test_do_not_spill_said_as_all_over_the_table_is_a_bound():
    out = _refiner().refine(START.sem, "more water please, but not all over the table")
    assert out.success, out.error
    m = _measure(out.tree)
    assert m.poured_ml > START_ML and m.spilled_ml + m.overflow_ml <= 5


# ----------------------------------------------------------------------------- timing scope


def _changed(before: BehaviorTree, after: BehaviorTree) -> list[int]:
    a, b = before.trajectories()[0][1].waypoints, after.trajectories()[0][1].waypoints
    return [i for i, (x, y) in enumerate(zip(a, b, strict=True), start=1) if x != y]


@pytest.mark.parametrize(("request_text", "steps", "faster"), [
    ("reaching the glass takes ages", [1], True),
    ("going over to the glass is far too slow", [1], True),
    ("the trip to the glass should be quicker", [1], True),
    ("the swing back to the start should be slower", [4], False),
    ("the final movement back is too quick", [4], False),
    ("the 2 middle steps are too slow", [2, 3], True),
    ("make the middle two poses slower", [2, 3], False),
    ("the tilting part should be quicker", [2, 3], True),
    ("the last step drags on", [4], True),
    ("move step 3 to minus 80 degrees and make it quicker", [3], True),
])
def test_a_duration_said_about_a_phase_changes_that_phase_only(request_text, steps, faster):
    out = _refiner(check=False).refine(START.sem, request_text)
    assert out.success, out.error
    assert _changed(START.sem, out.tree) == steps
    old, new = _durations(START.sem), _durations(out.tree)
    for k in steps:
        if k != 3 or "80" not in request_text:
            assert (new[k - 1] < old[k - 1]) == faster


def test_the_middle_step_of_an_even_plan_is_not_guessed():
    out = _refiner(check=False).refine(START.sem, "the middle step is too slow")
    assert out.kind is not OutcomeKind.APPLIED or len(_changed(START.sem, out.tree)) != 1


# ----------------------------------------------------------------------------- more pouring constructions


@pytest.mark.parametrize(("request_text", "deeper"), [
    ("tilt step 3 a little less", False), ("tip the jug a bit less at the third step", False),
    ("lean step 2 a bit further", True),
])
def test_a_bit_further_or_less_on_a_named_tilt_changes_that_tilt(request_text, deeper):
    out = _refiner().refine(START.sem, request_text)
    assert out.success, out.error
    (k,) = _changed(START.sem, out.tree)
    old, new = abs(_labels(START.sem)[k - 1].angle_deg), abs(_labels(out.tree)[k - 1].angle_deg)
    assert (new > old) == deeper and new != old


@pytest.mark.parametrize(("request_text", "runs"), [("pour it 2 more times", 3), ("do the pour 4 times", 4)])
def test_a_repeated_pour_is_counted(request_text, runs):
    out = _refiner(check=False).refine(START.sem, request_text)
    assert out.success, out.error
    assert any(f"repeat {runs} times" in m for m in out.messages)


def test_the_way_back_over_another_point_changes_the_return_step():
    out = _refiner().refine(START.sem, "when it has poured, take it back over the right rim instead of the left")
    assert out.success, out.error
    assert len(_labels(out.tree)) == 4 and _labels(out.tree)[3].ip == "right rim"
    assert _changed(START.sem, out.tree) == [4]


def test_adding_the_next_numbered_step_appends_it():
    out = _refiner(check=False).refine(START.sem, "add a fifth pose above the center")
    assert out.success, out.error
    assert len(_labels(out.tree)) == 5 and _labels(out.tree)[4].ip == "center"


@pytest.mark.parametrize("request_text", ["keep the tilts as they are and pour a little less",
                                          "pour less, without changing the angles"])
def test_less_with_the_angles_kept_pours_less_by_time(request_text):
    out = _refiner().refine(START.sem, request_text)
    assert out.success, out.error
    assert [l.angle_deg for l in _labels(out.tree)] == [l.angle_deg for l in _labels(START.sem)]
    assert _measure(out.tree).poured_ml < START_ML


# ----------------------------------------------------------------------------- the CLI wiring


@pytest.fixture
def pour_dir(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("REPLAN_SESSION_DB", str(tmp_path / "sessions.db"))
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    from replan import bt

    bt.dump(START.exe, tmp_path / "pour.exe.xml")
    return tmp_path


def test_replan_refine_asks_about_a_spill_and_writes_nothing(pour_dir, capsys):
    from replan.cli.main import main

    code = main(["refine", "pour.exe.xml", "-r", "pour it 2 more times", "-o", "out.xml"])
    out = capsys.readouterr().out
    assert code == 3 and "spill" in out and not (pour_dir / "out.xml").exists()
    code = main(["refine", "pour.exe.xml", "-r", f"pour it 2 more times {ANYWAY}", "-o", "out.xml"])
    assert code == 0 and (pour_dir / "out.xml").exists()


def test_replan_chat_applies_the_answer_apply_anyway(pour_dir, capsys, monkeypatch):
    import io

    from replan.cli.main import main

    monkeypatch.setattr("sys.stdin", io.StringIO("\n".join(["pour it 2 more times", "1", "quit"]) + "\n"))
    assert main(["chat", "pour.exe.xml"]) == 0
    out = capsys.readouterr().out
    assert "spill" in out and f"applying: pour it 2 more times {ANYWAY}" in out
    assert main(["session", "export", "1"]) == 0
    reqs = json.loads(capsys.readouterr().out)["requests"]
    assert [r["kind"] for r in reqs] == ["question", "applied"] and reqs[1]["answers"] == reqs[0]["id"]


def test_the_web_page_asks_about_a_spill_and_applies_apply_anyway(tmp_path):
    from fastapi.testclient import TestClient

    from replan.web import WebConfig, create_app

    app = create_app(WebConfig(session_dir=tmp_path, backend="interpreter"))
    with TestClient(app, base_url="http://127.0.0.1", client=("127.0.0.1", 50000),
                    headers={"origin": "http://127.0.0.1"}) as c:
        c.headers["x-replan-token"] = c.get("/api/info").json()["token"]
        r = c.post("/api/sessions", json={"source": "example", "name": "pouring-correct"})
        sid = r.json()["session"]["id"]
        asked = c.post(f"/api/sessions/{sid}/refine", json={"request": "pour it 2 more times", "base_version": 0})
        assert asked.status_code == 200, asked.text
        assert asked.json()["kind"] == "question" and "spill" in asked.json()["question"]["text"]
        anyway = asked.json()["question"]["alternatives"][0]
        r = c.post(f"/api/sessions/{sid}/refine",
                   json={"request": anyway, "base_version": 0, "answers": asked.json()["request_id"]})
        assert r.status_code == 200 and r.json()["kind"] == "applied", r.text


@pytest.mark.parametrize(("request_text", "step", "angle"), [
    ("step 2 should just be minus 70", 2, -70), ("put the third one at minus 85", 3, -85),
    ("change step 2 to - 50", 2, -50),
])
def test_a_negative_number_alone_is_a_tilt_on_a_pouring_plan(request_text, step, angle):
    out = _refiner(check=False).refine(START.sem, request_text)
    assert out.success, out.error
    assert _changed(START.sem, out.tree) == [step] and _labels(out.tree)[step - 1].angle_deg == angle


def test_a_range_with_a_dash_is_still_a_range():
    out = _refiner(check=False).refine(START.sem, "make steps 2 - 3 slower")
    assert out.success, out.error
    assert _changed(START.sem, out.tree) == [2, 3]


@pytest.mark.parametrize("request_text", ["tip step 2 slowly until the water begins to flow",
                                          "at the second step, lean it until it starts to drip"])
def test_tilting_until_the_water_starts_is_tilting_just_past_the_onset(request_text):
    from replan.catalog import pour_onset_deg

    out = _refiner(check=False).refine(START.sem, request_text)
    assert out.success, out.error
    tilt = abs(_labels(out.tree)[1].angle_deg)
    assert _changed(START.sem, out.tree) == [2]
    assert pour_onset_deg(CATALOG.get("jug")) < tilt < abs(_labels(START.sem)[2].angle_deg)
    assert _measure(out.tree).poured_ml > START_ML  # the water does start to flow there


@pytest.mark.parametrize(("request_text", "step", "deeper"), [
    ("the last tilt is too steep", 3, False), ("step 3 leans too far", 3, False),
    ("the first tilt is not steep enough", 2, True),
])
def test_a_complaint_about_a_named_tilt_changes_it_the_other_way(request_text, step, deeper):
    out = _refiner(check=False).refine(START.sem, request_text)
    assert out.success, out.error
    assert _changed(START.sem, out.tree) == [step]
    assert (abs(_labels(out.tree)[step - 1].angle_deg) > abs(_labels(START.sem)[step - 1].angle_deg)) == deeper


class _CountingCheck:
    """A stand-in check, independent of the twin: each target pose pours 60 ml into a 300 ml glass."""

    def predict(self, exe):
        n = sum(len(t.waypoints) for _, t in exe.trajectories())
        return Prediction(60.0 * n, max(0.0, 60.0 * n - 300.0), 300.0, "glass")


class _BrokenCheck:
    def predict(self, exe):
        raise RuntimeError("no twin today")


def test_the_refiner_asks_whatever_check_it_is_given():
    refiner = Refiner(InterpreterAdapter(), CATALOG, vision_exe=START.exe, vision_sem=START.sem,
                      check=_CountingCheck())
    out = refiner.refine(START.sem, "add a step at the end over the center")  # 5 poses: 300 ml, no spill
    assert out.success
    out = refiner.refine(out.tree, "add a step at the end over the right rim")  # 6 poses: 60 ml spill
    assert out.kind is OutcomeKind.QUESTION and "about 60 ml" in out.question.text


def test_a_failing_check_does_not_lose_the_request_and_says_so():
    refiner = Refiner(InterpreterAdapter(), CATALOG, vision_exe=START.exe, vision_sem=START.sem,
                      check=_BrokenCheck())
    out = refiner.refine(START.sem, "make step 2 slower")
    assert out.success and any("plan check failed" in m and "no twin today" in m for m in out.messages)


@pytest.mark.parametrize("request_text", ["the glass is half full", "it looks three quarters full"])
def test_a_glass_described_as_it_is_is_not_a_measured_wish(request_text):
    from replan.refine.interpreter.amounts import read_measured
    from replan.refine.interpreter.text import normalize

    assert read_measured(normalize(request_text)) is None


def test_double_the_water_more_than_the_glass_holds_asks():
    out = _refiner().refine(START.sem, "double the water")
    assert out.kind is OutcomeKind.QUESTION and f"{GLASS_ML:.0f} ml" in out.question.text


def test_a_tilt_said_as_a_bare_number_is_applied_as_said_not_scaled_back():
    out = _refiner().refine(START.sem, "make step 3 minus 120")
    assert out.success and _labels(out.tree)[2].angle_deg == -120
    assert any(m.startswith("warning:") for m in out.messages)


def test_until_the_water_starts_on_a_step_that_already_pours_is_not_guessed():
    out = _refiner(check=False).refine(START.sem, "tilt step 3 until the water starts running")
    assert not out.success
