"""The coverage check's scope operators: a negation, contrast, self-repair, increment or comparison
that the reading left unread makes the request a question; one the reading applied does not.

Sentences are written here, not taken from any eval file. Expected plans come from the start plan's
own labels and durations (the independent source), changed by arithmetic written here.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from replan import bt
from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.cli.main import main
from replan.examples import example
from replan.refine.backend import BackendRegistry, OutcomeKind, register_builtins
from replan.refine.interpreter.coverage import (
    OPERATORS,
    Operator,
    WordClass,
    operator_class,
    operators_in,
    word_class,
)
from replan.refine.interpreter.lexicon import Lexicon
from replan.refine.refiner import Refiner

CAT = Catalog.builtin()
STUDY = example("cleaning-user-study", CAT)
POUR = example("pouring-correct", CAT)


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in tree.trajectories()[0][1].waypoints]  # type: ignore[misc]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def _refine(tree: BehaviorTree, request: str):
    registry = BackendRegistry()
    register_builtins(registry)
    return Refiner(registry.create("interpreter"), CAT).refine(tree, request)  # the backend `replan refine` uses


# ----------------------------------------------------------------------------- the word class


@pytest.mark.parametrize(("word", "family"), [
    ("not", Operator.NEGATION), ("never", Operator.NEGATION), ("no", Operator.NEGATION),
    ("but", Operator.CONTRAST), ("instead of", Operator.CONTRAST), ("rather", Operator.CONTRAST),
    ("except", Operator.CONTRAST), ("only", Operator.CONTRAST),
    ("no wait", Operator.REPAIR), ("i mean", Operator.REPAIR), ("sorry", Operator.REPAIR),
    ("actually", Operator.REPAIR), ("scratch that", Operator.REPAIR),
    ("extra", Operator.INCREMENT), ("another", Operator.INCREMENT), ("additional", Operator.INCREMENT),
    ("-=", Operator.INCREMENT), ("+=", Operator.INCREMENT),
    ("too", Operator.COMPARISON), ("than", Operator.COMPARISON),
])
def test_each_operator_word_has_its_family(word: str, family: Operator) -> None:
    assert operator_class(word) is family
    if " " not in word:
        lex = Lexicon(CAT, "tray", "sponge")
        assert word_class(word, lex, frozenset({"tray", "sponge"})) is WordClass.OPERATOR


@pytest.mark.parametrize("word", ["the", "please", "step", "corner", "slower", "stiff", "tray"])
def test_other_words_are_no_operators(word: str) -> None:
    assert operator_class(word) is None
    lex = Lexicon(CAT, "tray", "sponge")
    assert word_class(word, lex, frozenset({"tray", "sponge"})) is not WordClass.OPERATOR


def test_every_family_has_words_and_a_meaning_a_person_reads() -> None:
    assert {OPERATORS[w] for w in OPERATORS} == set(Operator)
    for family in Operator:
        assert family.means and "_" not in family.means


@pytest.mark.parametrize(("text", "found"), [
    ("make step 4 stiffer no wait softer", [("no wait", Operator.REPAIR)]),  # a phrase beats its words
    ("the arm is way too stiff", [("too", Operator.COMPARISON)]),
    ("wipe the left edge too", []),  # the "too" of "also"
    ("wipe the left edge too and then stop", []),
    ("turn step 2 by -= 5", [("-=", Operator.INCREMENT)]),
    ("go left rather than right", [("rather than", Operator.CONTRAST)]),
    ("knot another notion", [("another", Operator.INCREMENT)]),  # whole words only: no "not" in "knot"
])
def test_operators_in_a_text(text: str, found: list[tuple[str, Operator]]) -> None:
    assert [(o.text, o.operator) for o in operators_in(text)] == found


# ----------------------------------------------------------------------------- unread -> a question

UNREAD = [
    # (family, start plan, request, the operator the question must name)
    (Operator.NEGATION, STUDY, "I would rather the sponge never reaches the center", "never"),
    (Operator.CONTRAST, STUDY, "put step 4 at the center instead of the previous one", "instead of"),
    (Operator.REPAIR, STUDY, "make the arm softer actually stiffer", "actually"),
    (Operator.INCREMENT, STUDY, "make step 2 slower by an extra bit", "extra"),
    (Operator.INCREMENT, STUDY, "move step 3 to the center and another one", "another"),
    (Operator.COMPARISON, STUDY, "the arm is softer than I would like", "than"),
    (Operator.COMPARISON, STUDY, "the arm is stiffer than it should be", "than"),
]
"""Operators no rule reads (yet): each must ask. Sentences a rule learnt to read since moved to
:data:`READ_NOW`, where the reading itself is checked."""

READ_NOW = [
    # (request, the stiffness after it, or the step and duration / turning after it), all on STUDY
    ("the arm is not meant to feel this stiff", ("stiffness", "low")),
    ("make the arm softer no wait stiffer", ("stiffness", "high")),
    ("make the arm softer scratch that stiffer", ("stiffness", "high")),  # read since round 5 (text.py)
    ("press harder sorry softer", ("stiffness", "low")),
    ("step 2 needs an additional 2 seconds", ("duration", 2, +2.0)),
    ("turning of step 4 += 10°", ("turning", 4, +10)),
    ("step 3 is in too big a hurry", ("slower", 3, None)),
]
"""Operators a rule of the interpreter reads: the net stays quiet and the reading is right."""


@pytest.mark.parametrize(("family", "start", "said", "word"), UNREAD, ids=[u[2] for u in UNREAD])
def test_an_unread_operator_asks_instead_of_applying(family: Operator, start, said: str, word: str) -> None:
    out = _refine(start.sem, said)
    assert out.kind is OutcomeKind.QUESTION, out.messages
    assert out.question is not None and word in out.question.not_understood
    assert f"'{word}' ({family.means})" in out.question.text  # named, with what such a word does
    assert out.tree is start.sem  # nothing applied


def test_refine_cli_exits_3_and_writes_nothing(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("REPLAN_SESSION_DB", str(tmp_path / "sessions.db"))
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    bt.dump(STUDY.sem, tmp_path / "plan.sem.xml")
    code = main(["refine", "plan.sem.xml", "-r", "make step 2 slower by an extra bit", "-o", "out.sem.xml"])
    out, err = capsys.readouterr()
    assert code == 3, err
    assert "question:" in out and "'extra' (an addition to what is there, not a new value)" in out
    assert not (tmp_path / "out.sem.xml").exists()


@pytest.mark.parametrize(("said", "want"), READ_NOW, ids=[r[0] for r in READ_NOW])
def test_an_operator_a_rule_reads_is_applied_right(said: str, want: tuple) -> None:
    out = _refine(STUDY.sem, said)
    assert out.kind is OutcomeKind.APPLIED, out.question
    start_d, d = _durations(STUDY.sem), _durations(out.tree)
    if want[0] == "stiffness":
        assert out.tree.trajectories()[0][1].stiffness == want[1]
    elif want[0] == "duration":
        assert d[want[1] - 1] == pytest.approx(start_d[want[1] - 1] + want[2])
    elif want[0] == "turning":
        k = want[1] - 1
        assert _labels(out.tree)[k].angle_deg == _labels(STUDY.sem)[k].angle_deg + want[2]
    else:
        k = want[1] - 1
        assert d[k] > start_d[k]
        assert d[:k] + d[k + 1:] == start_d[:k] + start_d[k + 1:]


# ----------------------------------------------------------------------------- applied -> applied


def test_a_negated_edit_verb_is_applied_as_no_such_edit() -> None:
    out = _refine(STUDY.sem, "do not remove anything, just make step 2 touch the tray")
    assert out.kind is OutcomeKind.APPLIED, out.question
    labels = _labels(out.tree)
    assert len(labels) == len(_labels(STUDY.sem)) and labels[1].vertical == "touching"


def test_a_negated_complaint_is_applied_as_the_complaint() -> None:
    out = _refine(STUDY.sem, "please not so fast on step 4")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert _durations(out.tree)[3] > _durations(STUDY.sem)[3]
    assert _durations(out.tree)[:3] == _durations(STUDY.sem)[:3]


def test_an_exception_is_applied() -> None:
    out = _refine(STUDY.sem, "all steps except step 2 should touch the tray")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert [lab.vertical for lab in _labels(out.tree)] == ["touching", "above", "touching", "touching", "touching"]


def test_instead_of_the_old_value_is_applied() -> None:
    out = _refine(STUDY.sem, "step 2 should take 3 s instead of 1.5")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert _durations(out.tree)[1] == pytest.approx(3.0)
    out = _refine(STUDY.sem, "make step 3 touching instead of above")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert _labels(out.tree)[2].vertical == "touching"


def test_a_resolved_self_repair_is_applied() -> None:
    out = _refine(STUDY.sem, "step 4 no wait step 3 should touch the tray")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert [lab.vertical for lab in _labels(out.tree)][2:4] == ["touching", "above"]


def test_an_increment_read_as_a_change_is_applied() -> None:
    out = _refine(STUDY.sem, "give step 2 two extra seconds")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert _durations(out.tree)[1] == pytest.approx(_durations(STUDY.sem)[1] + 2.0)
    out = _refine(STUDY.sem, "add another step at the center")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert len(_labels(out.tree)) == len(_labels(STUDY.sem)) + 1
    assert _labels(out.tree)[-1].ip == "center"


def test_a_comparison_read_with_its_adjective_and_the_too_of_also_are_applied() -> None:
    out = _refine(STUDY.sem, "it moves too slowly on step 2")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert _durations(out.tree)[1] < _durations(STUDY.sem)[1]
    out = _refine(STUDY.sem, "make step 5 touch the tray too")
    assert out.kind is OutcomeKind.APPLIED, out.question
    assert _labels(out.tree)[4].vertical == "touching"


def test_a_complaint_about_the_amount_is_read_with_its_operators() -> None:
    out = _refine(POUR.sem, "there is not enough water in my glass")
    assert out.kind is OutcomeKind.APPLIED, out.question
    tilt = abs(_labels(POUR.sem)[2].angle_deg)
    assert len(_labels(out.tree)) > len(_labels(POUR.sem)) or sum(_durations(out.tree)) > sum(_durations(POUR.sem))
    for said in ("I do not want so much water", "that is way too much water"):
        out = _refine(POUR.sem, said)
        assert out.kind is OutcomeKind.APPLIED, out.question
        assert abs(_labels(out.tree)[2].angle_deg) < tilt  # less: a shallower tilt


# ----------------------------------------------------------------------------- the request level


@pytest.mark.parametrize("said", ["it always ends up at the center but the dirt is on the bottom left",
                                  "step 2 goes to the center but the crumbs are at the top right"])
def test_a_contrast_between_an_applied_side_and_one_not_understood_asks(said: str) -> None:
    out = _refine(STUDY.sem, said)
    assert out.kind is OutcomeKind.QUESTION, out.messages
    assert out.question is not None and "but" in out.question.not_understood
    assert "'but' (a contrast or an exception" in out.question.text
    assert out.tree is STUDY.sem


def test_a_contrast_between_two_understood_sides_is_applied() -> None:
    out = _refine(STUDY.sem, "step 2 is fine but step 3 should touch the tray")
    assert out.kind is OutcomeKind.APPLIED, out.question
    labels, start = _labels(out.tree), _labels(STUDY.sem)
    assert labels[1] == start[1] and labels[2].vertical == "touching"
