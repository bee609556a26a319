"""The backend interface, the registry object, the scripted backend and the refiner's checks."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from llm_fake_server import recorded
from replan.bt import BehaviorTree, ExecTrajectory, Grasp, SemanticLabel, Sequence, Waypoint
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.examples import example
from replan.refine.backend import (
    Backend,
    BackendError,
    BackendOptions,
    BackendRegistry,
    Proposal,
    RefineError,
    default_registry,
    register_builtins,
)
from replan.refine.chat_backend import ScriptedBackend
from replan.refine.refiner import Refiner
from replan.semantic import decode

CATALOG = Catalog.builtin()
START = example("cleaning-user-study", CATALOG)


class FixedBackend:
    """A plugin-style backend returning a fixed tree (or raising)."""

    def __init__(self, tree: BehaviorTree | None = None, error: Exception | None = None) -> None:
        self.tree, self.error = tree, error
        self.calls: list[tuple[str, tuple[str, ...]]] = []

    @property
    def name(self) -> str:
        return "fixed"

    def refine(self, sem: BehaviorTree, request: str, catalog: Catalog, history=()) -> Proposal:  # type: ignore[no-untyped-def]
        self.calls.append((request, tuple(history)))
        if self.error is not None:
            raise self.error
        assert self.tree is not None
        return Proposal(self.tree, messages=("did it",), not_understood=("the rest",))


def with_labels(tree: BehaviorTree, **changes: object) -> BehaviorTree:
    path, node = tree.trajectories()[0]
    wps = tuple(replace(w, target=replace(w.target, **changes)) for w in node.waypoints)  # type: ignore[arg-type]
    return tree.replace_at(path, node.with_waypoints(wps))


def test_registries_are_independent_objects() -> None:
    a, b = BackendRegistry(), BackendRegistry()
    a.register("fixed", lambda options: FixedBackend())
    assert "fixed" in a and "fixed" not in b
    register_builtins(b)
    assert {"interpreter", "openai", "scripted"} <= set(b.names)
    assert "fixed" not in default_registry(plugins=False)


def test_registry_errors_name_the_choices() -> None:
    reg = default_registry(plugins=False)
    with pytest.raises(BackendError, match="unknown backend 'gpt'; known: interpreter, openai, scripted"):
        reg.create("gpt")
    with pytest.raises(BackendError, match="already registered"):
        reg.register("openai", lambda options: FixedBackend())
    with pytest.raises(BackendError, match="letters, digits"):
        reg.register("bad name!", lambda options: FixedBackend())
    with pytest.raises(BackendError, match="valid modes: xml, edits"):
        BackendOptions(mode="json")  # type: ignore[arg-type]


def test_plugins_register_like_builtins() -> None:
    reg = BackendRegistry()

    def register(registry: BackendRegistry) -> None:  # what a plugin's entry point provides
        registry.register("fixed", lambda options: FixedBackend(START.sem), "a plugin")

    register(reg)
    backend = reg.create("fixed", BackendOptions())
    assert isinstance(backend, Backend)
    assert [i.description for i in reg] == ["a plugin"]


def test_scripted_backend_from_options(tmp_path: Path) -> None:
    answers = tmp_path / "answers.json"
    answers.write_text(json.dumps([recorded("good_xml.xml")]), encoding="utf-8")
    backend = default_registry(plugins=False).create("scripted", BackendOptions(extra={"answers": str(answers)}))
    assert isinstance(backend, ScriptedBackend) and backend.remaining == 1
    with pytest.raises(BackendError, match="answers=FILE.json"):
        default_registry(plugins=False).create("scripted")
    answers.write_text('{"not": "a list"}', encoding="utf-8")
    with pytest.raises(BackendError, match="JSON list of strings"):
        default_registry(plugins=False).create("scripted", BackendOptions(extra={"answers": str(answers)}))


def test_scripted_backend_replays_in_order_and_records_prompts() -> None:
    backend = ScriptedBackend(["", recorded("good_xml.xml"), recorded("prose_around.txt")])
    refiner = Refiner(backend, CATALOG)
    first = refiner.refine(START.sem, "clean and cover the bottom")
    assert first.success and len(first.raw_outputs) == 2
    assert len(backend.prompts) == 2 and "no behavior-tree XML" in backend.prompts[1].messages[-1].content
    second = refiner.refine(first.tree, "go back to the top part only")
    assert second.success and "removed the text around the XML" in second.repairs
    third = refiner.refine(second.tree, "again")
    assert not third.success and third.error is not None and "no recorded answer left" in third.error


def test_refiner_passes_history_only_when_asked() -> None:
    tree = with_labels(START.sem, vertical="touching")
    quiet, chatty = FixedBackend(tree), FixedBackend(tree)
    Refiner(quiet, CATALOG).refine(START.sem, "now", ["before"])
    Refiner(chatty, CATALOG, send_history=True).refine(START.sem, "now", ["before"])
    assert quiet.calls == [("now", ())] and chatty.calls == [("now", ("before",))]


def test_refiner_keeps_messages_and_not_understood() -> None:
    outcome = Refiner(FixedBackend(with_labels(START.sem, vertical="touching")), CATALOG,
                      vision_exe=START.exe).refine(START.sem, "touch")
    assert outcome.success and outcome.changed
    assert outcome.messages == ("did it",) and outcome.not_understood == ("the rest",)
    assert outcome.exe is not None and outcome.exe.is_numeric


@pytest.mark.parametrize(("tree", "error"), [
    (START.sem, "the request left the plan unchanged; not understood: the rest"),
    (BehaviorTree(Sequence(children=(Grasp("sponge", "open"),))), "no ExecTrajectory left"),
    (BehaviorTree(Sequence(children=(ExecTrajectory("jug", "glass", "medium", (
        Waypoint(SemanticLabel("center", "above", "tilting", 0), 2.0),)),))), "lost the task's trajectory"),
    (START.exe, "numeric target poses"),
])
def test_refiner_rejects_proposals_that_are_not_refinements(tree: BehaviorTree, error: str) -> None:
    outcome = Refiner(FixedBackend(tree), CATALOG).refine(START.sem, "whatever")
    assert not outcome.success and outcome.tree is START.sem
    assert outcome.error is not None and error in outcome.error


def test_refiner_reports_backend_errors_with_raw_outputs() -> None:
    failing = FixedBackend(error=RefineError("model down", raw_outputs=("partial",), repairs=("r",)))
    outcome = Refiner(failing, CATALOG).refine(START.sem, "x")
    assert not outcome.success and outcome.error == "model down"
    assert outcome.raw_outputs == ("partial",) and outcome.repairs == ("r",)
    plain = Refiner(FixedBackend(error=ReplanError("odd")), CATALOG).refine(START.sem, "x")
    assert plain.error == "odd" and plain.tree is START.sem
    buggy = Refiner(FixedBackend(error=KeyError("oops")), CATALOG).refine(START.sem, "x")
    assert buggy.error == "the fixed backend failed: KeyError: 'oops'" and buggy.tree is START.sem


def test_refiner_decodes_new_versions_against_the_vision_plan() -> None:
    proposal = with_labels(START.sem, vertical="touching")
    outcome = Refiner(FixedBackend(proposal), CATALOG, vision_exe=START.exe).refine(START.sem, "x")
    assert outcome.exe == decode(proposal, START.exe, CATALOG)
    assert Refiner(FixedBackend(proposal), CATALOG).refine(START.sem, "x").exe is None


def test_interpreter_adapter_keeps_its_edits_as_the_raw_output() -> None:
    from replan.refine.edits import apply_edits, parse_edits

    backend = default_registry(plugins=False).create("interpreter")
    assert backend.name == "interpreter"
    outcome = Refiner(backend, CATALOG, vision_exe=START.exe).refine(START.sem, "step 3 should be touching")
    assert outcome.success, outcome.error
    [raw] = outcome.raw_outputs
    assert apply_edits(START.sem, parse_edits(raw).edits, CATALOG).tree == outcome.tree
    labels = [w.target for w in outcome.tree.trajectories()[0][1].waypoints]  # type: ignore[attr-defined]
    assert labels[2].vertical == "touching" and labels[1].vertical == "above"
    nothing = Refiner(backend, CATALOG).refine(START.sem, "xyzzy plugh")
    assert not nothing.success and nothing.not_understood and nothing.raw_outputs == ()
