"""Collisions in the refiner's plan check: a candidate that hits something in the twin where the
current plan does not is asked about, never applied silently.

Ground truth is the twin itself (``replan.sim.verify`` on the candidate, run here): the hand-built
candidate below was found with ``replan simulate`` on a hand-edited pouring-correct plan (an upright
pose appended touching the right rim: the upright jug's body is driven into the glass; since
session 7 an upright pose *above* the rim clears it, replan.semantic.clearance); whether a
plan collides, and where, is read from the twin's own report, never from the check under test.
"""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from replan.bt import BehaviorTree, SemanticLabel, Waypoint, dumps
from replan.catalog import Catalog
from replan.examples import example
from replan.pipeline.plan_check import TwinCheck, plan_check_for
from replan.refine.backend import InterpreterAdapter, OutcomeKind, Proposal
from replan.refine.check import (
    ANYWAY,
    CollisionPhase,
    PredictedCollision,
    Prediction,
    ProblemKind,
    collision_problems,
    new_collisions,
)
from replan.refine.refiner import Refiner
from replan.semantic import decode
from replan.sim import Report, verify

CATALOG = Catalog.builtin()
CORRECT = example("pouring-correct", CATALOG)
VISION = example("pouring-vision", CATALOG)


def _append(start, label: SemanticLabel, duration_s: float = 1.0, sem: BehaviorTree | None = None) -> BehaviorTree:
    tree = start.sem if sem is None else sem
    (path, node), = tree.trajectories()
    return tree.replace_at(path, node.with_waypoints((*node.waypoints, Waypoint(label, duration_s))))


def _slower(start, step: int, factor: float = 1.5) -> BehaviorTree:
    (path, node), = start.sem.trajectories()
    wps = tuple(Waypoint(w.target, round(w.duration_s * factor, 3)) if k == step else w
                for k, w in enumerate(node.waypoints, 1))
    return start.sem.replace_at(path, node.with_waypoints(wps))


UPRIGHT_OVER_RIGHT_RIM = SemanticLabel("right rim", "touching", "tilting", 0)  # upright, set on the rim
UPRIGHT_OVER_LEFT_RIM = SemanticLabel("left rim", "above", "tilting", 0)
HITS = _append(CORRECT, UPRIGHT_OVER_RIGHT_RIM)    # the upright jug's body is driven into the glass
CLEAR = _append(CORRECT, UPRIGHT_OVER_LEFT_RIM)    # where the plan already ends: nothing hit


def twin(start, sem: BehaviorTree) -> Report:
    """The twin's verdict on ``sem`` (independent of the check: verify with its default limits)."""
    return verify(decode(sem, start.exe, CATALOG, vision_sem=start.sem), CATALOG)


def hit_at(report: Report) -> set[tuple[str, int | None]]:
    """(object hit, TP) of every collision the twin's report gives."""
    return {(c.object, c.tp_index) for c in report.metrics.collisions}


class FixedBackend:
    """Proposes ``candidate`` whatever the request says (a reading the twin must catch)."""

    name = "fixed"

    def __init__(self, candidate: BehaviorTree) -> None:
        self.candidate = candidate
        self.seen: list[str] = []

    def refine(self, sem: BehaviorTree, request: str, catalog: Catalog, history: Sequence[str] = ()) -> Proposal:
        self.seen.append(request)
        return Proposal(self.candidate, messages=("added a pose at the end",))


def _refiner(start, backend) -> Refiner:
    return Refiner(backend, CATALOG, vision_exe=start.exe, vision_sem=start.sem,
                   check=plan_check_for(start.exe, CATALOG))


# ----------------------------------------------------------------------------- the twin's ground truth


def test_the_hand_built_candidates_do_what_this_file_says_in_the_twin():
    assert hit_at(twin(CORRECT, CORRECT.sem)) == set()
    assert ("glass", 5) in hit_at(twin(CORRECT, HITS))
    assert hit_at(twin(CORRECT, CLEAR)) == set()
    assert ("glass", 2) in hit_at(twin(VISION, VISION.sem))  # the paper's plan: TP2 below the rim


def test_the_prediction_carries_the_twin_s_collisions_by_plan_step():
    report = twin(CORRECT, HITS)
    predicted = TwinCheck(CATALOG).predict(decode(HITS, CORRECT.exe, CATALOG, vision_sem=CORRECT.sem))
    assert predicted is not None
    assert predicted.collision_count == len(predicted.collisions) >= 1
    assert {(c.hit, c.step) for c in predicted.collisions} == hit_at(report)
    (c,) = predicted.collisions
    assert (c.held, c.phase, c.trajectory, c.run) == ("jug", CollisionPhase.STEP, 1, 1)
    assert c.contacts == sum(1 for h in report.metrics.collisions if h.object == "glass")
    assert c.peak_force_n == pytest.approx(max(h.peak_force_n for h in report.metrics.collisions))
    assert c.text() == "the jug hits the glass at step 5"
    assert predicted.poured_ml == pytest.approx(report.metrics.poured_ml)
    clear = TwinCheck(CATALOG).predict(CORRECT.exe)
    assert clear is not None and clear.collisions == ()


def test_a_bouncing_contact_in_one_step_is_one_collision():
    """The paper's plan grazes the glass twice on the way to TP2 (the twin reports two contacts):
    one collision of that step, with both contacts counted."""
    report = twin(VISION, VISION.sem)
    glass = [h for h in report.metrics.collisions if h.object == "glass" and h.tp_index == 2]
    assert len(glass) >= 2
    predicted = TwinCheck(CATALOG).predict(VISION.exe)
    assert predicted is not None
    (c,) = [p for p in predicted.collisions if p.hit == "glass"]
    assert (c.step, c.contacts) == (2, len(glass))


# ----------------------------------------------------------------------------- the refiner asks


def test_a_colliding_candidate_is_asked_about_and_apply_it_anyway_applies_it():
    backend = FixedBackend(HITS)
    refiner = _refiner(CORRECT, backend)
    out = refiner.refine(CORRECT.sem, "add an upright pose at the end")
    assert out.kind is OutcomeKind.QUESTION and not out.success and out.tree == CORRECT.sem
    assert out.question is not None
    assert out.question.text == ("Not applied: in the twin the jug hits the glass at step 5 (right rim, touching, "
                                 "tilting 0°). Apply it anyway, or say it in other words?")
    assert out.question.understood == ("added a pose at the end",)
    assert out.question.alternatives == (f"add an upright pose at the end {ANYWAY}",)
    again = refiner.refine(CORRECT.sem, out.question.alternatives[0])
    assert again.kind is OutcomeKind.APPLIED and again.tree == HITS
    assert backend.seen == ["add an upright pose at the end"] * 2  # the backend never sees "(apply anyway)"


def test_a_candidate_that_hits_nothing_is_applied():
    out = _refiner(CORRECT, FixedBackend(CLEAR)).refine(CORRECT.sem, "add an upright pose at the end")
    assert out.kind is OutcomeKind.APPLIED, out.error
    assert out.tree == CLEAR


def test_a_collision_the_current_plan_already_has_is_not_asked_again():
    """The paper's plan hits the glass on the way to TP2; making step 3 slower keeps exactly that
    collision (the twin says so), and is applied."""
    slower = _slower(VISION, 3)
    assert hit_at(twin(VISION, slower)) == hit_at(twin(VISION, VISION.sem)) != set()
    out = _refiner(VISION, FixedBackend(slower)).refine(VISION.sem, "make step 3 slower")
    assert out.kind is OutcomeKind.APPLIED, out.error


def test_a_new_collision_on_a_plan_that_already_collides_is_asked():
    """On the paper's plan, an upright pose appended on the glass's centre adds a hit at the new step
    (the twin: a glass contact at TP4 the start plan has not): asked, naming only the new one."""
    candidate = _append(VISION, SemanticLabel("center", "touching", "tilting", 0))
    assert ("glass", 4) in hit_at(twin(VISION, candidate)) - hit_at(twin(VISION, VISION.sem))
    out = _refiner(VISION, FixedBackend(candidate)).refine(VISION.sem, "add an upright pose at the end")
    assert out.kind is OutcomeKind.QUESTION and out.question is not None
    assert "the jug hits the glass at step 4" in out.question.text
    assert "step 2" not in out.question.text


def test_the_interpreter_s_reading_that_collides_asks_then_applies_when_told():
    """Through the offline interpreter: a fifth pose touching the right rim, upright, is read as
    asked, and the twin's collision turns it into a question."""
    text = "add a fifth pose at the end: right rim, touching, upright, one second"
    refiner = _refiner(CORRECT, InterpreterAdapter())
    out = refiner.refine(CORRECT.sem, text)
    assert out.kind is OutcomeKind.QUESTION and out.question is not None
    assert "in the twin the jug hits the glass at step 5" in out.question.text
    again = refiner.refine(CORRECT.sem, out.question.alternatives[0])
    assert again.kind is OutcomeKind.APPLIED
    assert ("glass", 5) in hit_at(twin(CORRECT, again.tree))


# ----------------------------------------------------------------------------- the CLI, chat and the page


def test_replan_refine_exits_3_on_a_collision_and_writes_nothing(tmp_path, capsys):
    from replan.cli.main import main

    plan = tmp_path / "plan.exe.xml"
    plan.write_text(dumps(CORRECT.exe), "utf-8")  # an exeBT: its own vision plan, so the twin checks
    out = tmp_path / "out.xml"
    text = "add a fifth pose at the end: right rim, touching, upright, one second"
    code = main(["refine", str(plan), "-r", text, "-o", str(out), "--store", str(tmp_path / "s.db")])
    assert code == 3 and not out.exists()
    assert "the jug hits the glass at step 5" in capsys.readouterr().out
    code = main(["refine", str(plan), "-r", f"{text} {ANYWAY}", "-o", str(out), "--store", str(tmp_path / "s.db")])
    assert code == 0 and out.exists()
    from replan.bt import load

    written = load(out)
    assert len(written.trajectories()[0][1].waypoints) == 5
    assert ("glass", 5) in hit_at(twin(CORRECT, written))


def test_replan_chat_asks_and_the_answer_applies_it(tmp_path):
    import io

    from replan.refine.chat import Conversation
    from replan.refine.session import SessionStore

    with SessionStore(tmp_path / "s.db") as store:
        sid = store.create_session("pouring-correct", CORRECT.sem, exe=CORRECT.exe, vision_exe=CORRECT.exe)
        shown = io.StringIO()
        chat = Conversation(_refiner(CORRECT, FixedBackend(HITS)), store, sid, shown)
        asked = chat.request("add an upright pose at the end")
        assert asked.kind is OutcomeKind.QUESTION
        assert "question: Not applied: in the twin the jug hits the glass at step 5" in shown.getvalue()
        applied = chat.request("1")
        assert applied.kind is OutcomeKind.APPLIED and store.head(sid).sem == HITS


def test_the_web_page_asks_about_a_collision_and_applies_the_answer(tmp_path):
    from replan.web import WebConfig, create_app
    from web_client import page_client

    app = create_app(WebConfig(session_dir=tmp_path, backend="interpreter"))
    with page_client(app) as client:
        r = client.post("/api/sessions", json={"source": "example", "name": "pouring-correct"})
        assert r.status_code == 200, r.text
        sid = r.json()["session"]["id"]
        text = "add a fifth pose at the end: right rim, touching, upright, one second"
        r = client.post(f"/api/sessions/{sid}/refine", json={"request": text, "base_version": 0})
        asked = r.json()
        assert asked["kind"] == "question" and asked["version"] is None, r.text
        assert "the jug hits the glass at step 5" in asked["question"]["text"]
        r = client.post(f"/api/sessions/{sid}/refine", json={"request": asked["question"]["alternatives"][0],
                                                             "base_version": 0, "answers": asked["request_id"]})
        assert r.json()["kind"] == "applied", r.text
        assert r.json()["answers"] == asked["request_id"]


# ----------------------------------------------------------------------------- the comparison itself


def _c(hit: str, step: int, target: float, contacts: int = 1, run: int = 1) -> PredictedCollision:
    pose = (1.0, 0.0, 0.0, target, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.1, 0.0, 0.0, 0.0, 1.0)
    return PredictedCollision("jug", hit, CollisionPhase.STEP, 1, step, float(step), 10.0, contacts, run, pose)


def _pred(*collisions: PredictedCollision) -> Prediction:
    return Prediction(175.0, 0.0, 300.0, "glass", collisions)


def test_new_collisions_are_those_the_current_plan_has_not_by_pose_not_by_step_number():
    before = _pred(_c("glass", 2, 0.03, contacts=2))
    assert new_collisions(before, _pred(_c("glass", 3, 0.03, contacts=3))) == ()  # a step inserted before it
    assert new_collisions(before, _pred()) == ()
    added = _c("glass", 5, 0.05)
    assert new_collisions(before, _pred(_c("glass", 2, 0.03), added)) == (added,)
    twice = _c("glass", 2, 0.03, run=2)
    assert new_collisions(before, _pred(_c("glass", 2, 0.03), twice)) == (twice,)  # a repetition hits again
    table = _c("table", 2, 0.03)
    assert new_collisions(before, _pred(_c("glass", 2, 0.03), table)) == (table,)  # something else hit
    assert new_collisions(None, _pred(added)) == (added,)
    assert new_collisions(before, None) == ()


def test_a_collision_problem_names_the_step_and_its_pose_in_plain_words():
    (p,) = collision_problems(_pred(), _pred(_c("glass", 5, 0.05)), HITS)
    assert p.kind is ProblemKind.COLLISION and p.amount == 10.0
    assert p.text == "in the twin the jug hits the glass at step 5 (right rim, touching, tilting 0°)"
    (again,) = collision_problems(_pred(), _pred(_c("glass", 2, 0.05, run=3)))
    assert again.text == "in the twin the jug hits the glass at step 2 on its 3rd run"
    lift = PredictedCollision("jug", "table", CollisionPhase.LIFT, None, None, 1.0, 3.0)
    assert lift.text() == "the jug hits the table while lifting it after the grasp"



class StandIn:
    """A plan check that predicts a collision at step 5 for a plan of five steps and a spill for a
    plan that takes longer than 12 s, 25 ml a second (a stand-in for the twin, to combine the two)."""

    def predict(self, exe: BehaviorTree) -> Prediction:
        (_, node), = exe.trajectories()
        total = sum(w.duration_s for w in node.waypoints)
        hits = (_c("glass", 5, 0.05),) if len(node.waypoints) == 5 else ()
        return Prediction(min(300.0, 25.0 * total), max(0.0, 25.0 * total - 300.0), 300.0, "glass", hits)


def test_a_candidate_that_spills_and_collides_gets_one_question_naming_both():
    slow = _slower(CORRECT, 3, factor=3.0)
    candidate = _append(CORRECT, UPRIGHT_OVER_RIGHT_RIM, sem=slow)
    refiner = Refiner(FixedBackend(candidate), CATALOG, vision_exe=CORRECT.exe, vision_sem=CORRECT.sem,
                      check=StandIn())
    out = refiner.refine(CORRECT.sem, "add an upright pose at the end")
    assert out.kind is OutcomeKind.QUESTION and out.question is not None
    assert out.question.text.startswith(
        "In the twin the jug hits the glass at step 5 (right rim, touching, tilting 0°);")
    assert "spill" in out.question.text
    assert out.question.alternatives[0] == f"add an upright pose at the end {ANYWAY}"


def test_a_collision_and_a_contradiction_are_one_question():
    """'slower' read as faster, in a candidate that also collides: both named, one answer applies it."""
    (path, node), = CORRECT.sem.trajectories()
    faster = tuple(Waypoint(w.target, w.duration_s / 2) for w in node.waypoints)
    candidate = CORRECT.sem.replace_at(path, node.with_waypoints((*faster, Waypoint(UPRIGHT_OVER_RIGHT_RIM, 0.5))))
    refiner = Refiner(FixedBackend(candidate), CATALOG, vision_exe=CORRECT.exe, vision_sem=CORRECT.sem,
                      check=StandIn())
    out = refiner.refine(CORRECT.sem, "make it slower")
    assert out.kind is OutcomeKind.QUESTION and out.question is not None
    assert out.question.text.startswith("Not applied: in the twin the jug hits the glass at step 5")
    assert "you asked for" in out.question.text
    again = refiner.refine(CORRECT.sem, out.question.alternatives[0])
    assert again.kind is OutcomeKind.APPLIED and again.tree == candidate
