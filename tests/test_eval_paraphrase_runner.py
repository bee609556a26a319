"""The paraphrase runner's classes (correct, asked, refused, silently wrong, not applied, not
applied (precondition)) for a fake backend whose every answer is known, and ``replan eval`` on a
paraphrase file with the scripted backend."""

from __future__ import annotations

import json
from collections.abc import Sequence as Seq
from pathlib import Path

import pytest

from replan.bt import BehaviorTree, SemanticLabel, Waypoint, dumps
from replan.catalog import Catalog
from replan.cli.main import main
from replan.eval import CaseClass, Category, load_paraphrase, run_paraphrase
from replan.eval.paraphrase import ParaphraseSuite
from replan.eval.paraphrase_report import to_markdown
from replan.eval.physics import NoPhysics
from replan.examples import example
from replan.refine.backend import Proposal, Question, RefineError, Refusal

CATALOG = Catalog.builtin()
US = example("cleaning-user-study", CATALOG)


def with_tp3(plan: BehaviorTree, ip: str) -> BehaviorTree:
    path, node = plan.trajectories()[0]
    wps = list(node.waypoints)
    lab = wps[2].target
    assert isinstance(lab, SemanticLabel)
    wps[2] = Waypoint(SemanticLabel(ip, lab.vertical, lab.axis, lab.angle_deg), wps[2].duration_s)
    return plan.replace_at(path, node.with_waypoints(tuple(wps)))


class FakeBackend:
    """Answers by the request's text: a right edit, a wrong edit, a question, a refusal, an error."""

    name = "fake"

    def __init__(self) -> None:
        self.seen: list[str] = []

    def refine(self, sem: BehaviorTree, request: str, catalog: Catalog, history: Seq[str] = ()) -> Proposal:
        self.seen.append(request)
        if request == "right":
            return Proposal(with_tp3(sem, "center"), messages=("step 3 -> center",))
        if request == "wrong":
            return Proposal(with_tp3(sem, "bottom-left corner"), messages=("step 3 -> bottom-left corner",))
        if request == "ask":
            return Proposal(sem, question=Question("Which step?", alternatives=("step 3 to the center",)))
        if request == "refuse":
            return Proposal(sem, refusal=Refusal("There is no bowl in the plan.", ("bowl",)))
        raise RefineError("cannot read that")


EDIT = {"checks": [{"tp": {"at": 3, "ip": "center"}}, {"unchanged_except": [3]}]}
EXPECTATIONS = {"edit": EDIT, "edit_or_ask": {**EDIT, "may": ["ask"]}, "ask": {"must": "ask"},
                "refuse": {"must": "refuse"}}
TABLE = [  # expectation, answer, class
    ("edit", "right", CaseClass.CORRECT),
    ("edit", "wrong", CaseClass.SILENTLY_WRONG),
    ("edit", "ask", CaseClass.ASKED),
    ("edit", "refuse", CaseClass.REFUSED),
    ("edit", "error", CaseClass.NOT_APPLIED),
    ("edit_or_ask", "ask", CaseClass.CORRECT),
    ("edit_or_ask", "wrong", CaseClass.SILENTLY_WRONG),
    ("ask", "ask", CaseClass.CORRECT),
    ("ask", "right", CaseClass.SILENTLY_WRONG),
    ("ask", "refuse", CaseClass.REFUSED),
    ("ask", "error", CaseClass.NOT_APPLIED),
    ("refuse", "refuse", CaseClass.CORRECT),
    ("refuse", "ask", CaseClass.ASKED),
    ("refuse", "right", CaseClass.SILENTLY_WRONG),
]


def suite(cases: list[dict]) -> ParaphraseSuite:  # type: ignore[type-arg]
    return ParaphraseSuite.model_validate({"task": "cleaning", "half": "dev", "seed": 1, "name": "t", "cases": cases})


@pytest.mark.parametrize(("expect", "answer", "result"), TABLE)
def test_each_answer_is_classified(expect: str, answer: str, result: CaseClass) -> None:
    s = suite([{"id": "c1", "category": "typos", "start": "cleaning-user-study", "text": answer,
                "expect": EXPECTATIONS[expect]}])
    run = run_paraphrase(s, FakeBackend(), CATALOG, NoPhysics(), progress=False)
    assert run.cases[0].result is result
    assert run.summary["overall"][result.value] == 1 and run.summary["overall"]["cases"] == 1


def test_before_requests_are_a_precondition() -> None:
    backend = FakeBackend()
    s = suite([
        {"id": "p1", "category": "relative", "start": "cleaning-user-study", "before": ["error"], "text": "right",
         "expect": EDIT},
        {"id": "p2", "category": "relative", "start": "cleaning-user-study", "before": ["ask"], "text": "right",
         "expect": EDIT},
        # after "wrong" (TP3 bottom-left), "right" moves TP3 to the center; only TP3 differs from that start
        {"id": "p3", "category": "relative", "start": "cleaning-user-study", "before": ["wrong"], "text": "right",
         "expect": EDIT},
    ])
    run = run_paraphrase(s, backend, CATALOG, NoPhysics(), progress=False)
    assert [c.result for c in run.cases] == [CaseClass.PRECONDITION, CaseClass.PRECONDITION, CaseClass.CORRECT]
    assert run.cases[1].outcome == "question" and "precondition 'ask'" in (run.cases[1].error or "")
    assert backend.seen == ["error", "ask", "wrong", "right"]  # the case's own request is not sent after a failed one


def test_summary_and_report_per_category() -> None:
    s = suite([
        {"id": "a", "category": "typos", "start": "cleaning-user-study", "text": "right", "expect": EDIT},
        {"id": "b", "category": "typos", "start": "cleaning-user-study", "text": "wrong", "expect": EDIT},
        {"id": "c", "category": "vague", "start": "cleaning-user-study", "text": "ask", "expect": {"must": "ask"}},
        {"id": "d", "category": "vague", "start": "cleaning-user-study", "text": "error", "expect": {"must": "ask"}},
    ])
    run = run_paraphrase(s, FakeBackend(), CATALOG, NoPhysics(), progress=False)
    cats = run.summary["categories"]
    assert (cats["typos"]["correct"], cats["typos"]["silently wrong"]) == (1, 1)
    assert (cats["vague"]["correct"], cats["vague"]["not applied"]) == (1, 1)
    assert run.summary["correct_pct"] == 50.0 and run.summary["silently_wrong_pct"] == 25.0
    md = to_markdown(run)
    assert "| typos | 2 | 1 (50 %) | 0 | 0 | 1 (50 %) | 0 | 0 |" in md
    assert "| **overall** | 4 | 2 (50 %) |" in md
    assert "| b | typos | wrong | silently wrong |" in md and "| a | typos |" not in md


def test_replan_eval_runs_a_paraphrase_file_with_the_scripted_backend(tmp_path: Path,
                                                                      capsys: pytest.CaptureFixture[str]) -> None:
    answers = tmp_path / "answers.json"
    answers.write_text(json.dumps([dumps(with_tp3(US.sem, "center"))] * 2), "utf-8")
    path = tmp_path / "suite.yaml"
    path.write_text(
        "task: cleaning\nhalf: dev\nseed: 7\ncases:\n"
        "  - {id: s1, category: path_edits, start: cleaning-user-study, text: step 3 to the center,\n"
        "     expect: {checks: [{tp: {at: 3, ip: center}}, {unchanged_except: [3]}]}}\n"
        "  - {id: s2, category: vague, start: cleaning-user-study, text: make it better, expect: {must: ask}}\n",
        "utf-8")
    assert load_paraphrase(path).name == "suite-dev"
    out = tmp_path / "out"
    report = tmp_path / "docs" / "evaluation.md"
    code = main(["eval", str(path), "--backend", "scripted", "--backend-option", f"answers={answers}",
                 "--physics", "none", "--out", str(out), "--no-progress", "--report", str(report)])
    assert code == 0
    text = capsys.readouterr().out
    assert "| path_edits | 1 | 1 (100 %) |" in text
    assert "| vague | 1 | 0 (0 %) | 0 | 0 | 1 (100 %) |" in text  # an edit where a question was due
    data = json.loads((out / "suite-dev.json").read_text("utf-8"))
    assert [c["result"] for c in data["cases"]] == ["correct", "silently wrong"]
    assert data["summary"]["overall"]["cases"] == 2
    doc = report.read_text("utf-8")
    assert "# The paraphrase suite" in doc and "| `unchanged_except` |" in doc
    assert all(f"- `{c.value}`:" in doc for c in Category)
    assert "![suite-dev](img/eval-suite-dev.png)" in doc
    assert (report.parent / "img" / "eval-suite-dev.png").stat().st_size > 0


def test_each_round_of_the_suite_gets_its_own_combined_table(tmp_path: Path,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    """Round 1 and round 2 files of the same half are summed per round, never together: a used-up
    held-out half must not dilute a blind one (names tell the rounds apart too)."""
    files = []
    for rnd, task, folder in ((1, "cleaning", "r1"), (1, "pouring", "r1"), (2, "cleaning", "r2"), (2, "pouring", "r2")):
        start = "cleaning-user-study" if task == "cleaning" else "pouring-correct"
        path = tmp_path / folder / f"{task}.yaml"
        path.parent.mkdir(exist_ok=True)
        path.write_text(
            f"task: {task}\nhalf: heldout\nseed: 7\n" + (f"round: {rnd}\n" if rnd > 1 else "") + "cases:\n"
            f"  - {{id: v{rnd}, category: vague, start: {start}, text: make it better, expect: {{must: ask}}}}\n",
            "utf-8")
        files.append(str(path))
    assert load_paraphrase(files[2]).name == "cleaning-r2-heldout"
    assert load_paraphrase(files[0]).name == "cleaning-heldout"
    code = main(["eval", *files, "--backend", "interpreter", "--physics", "none", "--no-progress"])
    assert code == 0
    text = capsys.readouterr().out
    assert "## Paraphrase suite, heldout half: all of cleaning-heldout, pouring-heldout" in text
    assert "## Paraphrase suite, round 2, heldout half: all of cleaning-r2-heldout, pouring-r2-heldout" in text


def test_a_before_request_the_refiner_only_asks_to_confirm_is_confirmed() -> None:
    """A set-up request whose candidate hits the glass in the twin gets "apply it anyway?"; its
    author said it, so the runner confirms it and runs the case. Ground truth of the collision: the
    twin's own verification of the plan the set-up makes."""
    from replan.eval.physics import TwinPhysics
    from replan.pipeline.plan_check import plan_check_for
    from replan.refine.backend import BackendRegistry, OutcomeKind, register_builtins
    from replan.refine.check import ANYWAY
    from replan.refine.refiner import Refiner
    from replan.semantic import decode
    from replan.sim import Layout, Limits, verify

    setup = "add a step at the end at the right rim, below, upright"  # the jug's base in the glass wall
    start = example("pouring-correct", CATALOG)
    registry = BackendRegistry()
    register_builtins(registry)
    refiner = Refiner(registry.create("interpreter"), CATALOG, vision_exe=start.exe, vision_sem=start.sem,
                      check=plan_check_for(start.exe, CATALOG))
    asked = refiner.refine(start.sem, setup)
    assert asked.kind is OutcomeKind.QUESTION, asked.messages  # a real hit asks (an upright pose above clears it)
    assert asked.question is not None and f"{setup} {ANYWAY}" in asked.question.alternatives
    confirmed = refiner.refine(start.sem, f"{setup} {ANYWAY}")
    assert confirmed.kind is OutcomeKind.APPLIED
    exe = decode(confirmed.tree, start.exe, CATALOG, vision_sem=start.sem)
    assert verify(exe, CATALOG, Limits(), layout=Layout()).metrics.collisions  # the twin: it does hit

    s = ParaphraseSuite.model_validate({"task": "pouring", "half": "dev", "seed": 1, "name": "t", "cases": [
        {"id": "b1", "category": "relative", "start": "pouring-correct", "before": [setup],
         "text": "make the last step take 3 seconds", "expect": {"checks": [{"duration": {"at": -1, "seconds": 3.0}}]}},
    ]})
    run = run_paraphrase(s, registry.create("interpreter"), CATALOG, TwinPhysics(), progress=False)
    assert run.cases[0].result is not CaseClass.PRECONDITION, run.cases[0].error
