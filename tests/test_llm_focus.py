"""The LLM backends in a conversation: after an applied request, the next request the server
receives carries that request and the steps it changed (the refiner's focus), in both output
modes, in a session, in `replan chat` and in the web page; a correction answered with a revision
goes through the refiner's undo + re-apply. Against the local fake OpenAI-compatible server: no
network, a dummy key. Expected plans are written out by hand from the start plan's listing."""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from dataclasses import replace
from typing import Any

import pytest

from llm_fake_server import FakeLLMServer, Reply, answer
from replan.bt import BehaviorTree, ExecTrajectory, dumps
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.backend import OutcomeKind
from replan.refine.chat import Conversation
from replan.refine.llm_config import LLMConfig
from replan.refine.llm_formats import EndpointMemory
from replan.refine.openai_backend import OpenAIBackend
from replan.refine.refiner import Refiner
from replan.refine.session import SessionStore

CATALOG = Catalog.builtin()
START = example("cleaning-user-study", CATALOG)
START_DURATIONS = [2.0, 1.5, 2.0, 2.0, 2.0]
"""The start plan's durations, as its listing shows them (the same in every test below)."""
SECTION = "LAST APPLIED REQUEST"


@pytest.fixture
def server() -> Iterator[FakeLLMServer]:
    srv = FakeLLMServer()
    yield srv
    srv.close()


def backend(server: FakeLLMServer, mode: str = "edits") -> OpenAIBackend:
    config = LLMConfig(base_url=server.base_url, model="fake-model", api_key="sk-dummy", timeout_s=5.0,
                       max_retries=0)
    return OpenAIBackend(config, mode=mode, memory=EndpointMemory(None))  # type: ignore[arg-type]


def edits(*ops: dict[str, Any], **extra: Any) -> Reply:
    return answer(json.dumps({"edits": list(ops), **extra}))


def user_message(body: dict[str, Any]) -> str:
    return str(body["messages"][-1]["content"])


def context_of(body: dict[str, Any]) -> str:
    """The conversation section of a request body ('' when there is none)."""
    text = user_message(body)
    if SECTION not in text:
        return ""
    start = text.index(SECTION)
    return text[start:text.index("END OF LAST APPLIED REQUEST", start)]


def node_of(tree: BehaviorTree) -> ExecTrajectory:
    node = tree.trajectories()[0][1]
    assert isinstance(node, ExecTrajectory)
    return node


def durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in node_of(tree).waypoints]


def label_texts(tree: BehaviorTree) -> list[str]:
    return [w.target.to_text() for w in node_of(tree).waypoints]


def test_start_plan_is_the_one_these_tests_were_written_for() -> None:
    assert durations(START.sem) == START_DURATIONS
    assert label_texts(START.sem)[:2] == ["top-left corner, above, turning 0°", "top-left corner, above, turning 45°"]


# ----------------------------------------------------------------------------- edits mode, a whole conversation


def test_edits_mode_conversation_new_step_then_it_then_a_correction_then_the_same(server: FakeLLMServer) -> None:
    refiner = Refiner(backend(server), CATALOG, vision_exe=START.exe, vision_sem=START.sem)

    server.script(edits({"op": "insert", "position": 3, "labels": ["center, above, turning 0°"], "durations_s": [2]}))
    first = refiner.refine(START.sem, "add a step after step 2 above the center")
    assert first.success, first.error
    assert context_of(server.bodies[0]) == ""  # nothing was applied before the first request
    assert durations(first.tree) == [2.0, 1.5, 2.0, 2.0, 2.0, 2.0]

    # "it" is the new step: the model is told so, and its answer edits step 3 only
    server.script(edits({"op": "set_duration", "steps": [3], "scale": 1.5}))
    slower = refiner.refine(first.tree, "make it slower")
    assert slower.success, slower.error
    context = context_of(server.bodies[1])
    assert "<<<\nadd a step after step 2 above the center\n>>>" in context
    assert "node 1: ExecTrajectory sponge relative to tray" in context
    assert "  step 3: center, above, turning 0° (2 s)  [new]" in context
    assert context.count("  step ") == 1  # only the step that request added
    assert durations(slower.tree) == [2.0, 1.5, 3.0, 2.0, 2.0, 2.0]

    # "no, I meant faster": the model says it corrects the last request; the refiner undoes it and
    # asks for the corrected request on the plan before it
    server.script(edits(revision={"instead": "make step 3 faster"}),
                  edits({"op": "set_duration", "steps": [3], "scale": 0.5}))
    fixed = refiner.refine(slower.tree, "no, I meant faster")
    assert fixed.success, fixed.error
    context = context_of(server.bodies[2])
    assert "<<<\nmake it slower\n>>>" in context
    assert "  step 3: center, above, turning 0° (3 s)  [changed, was center, above, turning 0° (2 s)]" in context
    again = user_message(server.bodies[3])
    assert SECTION not in again  # the corrected request is read on its own, on the plan before "slower"
    assert "<<<\nmake step 3 faster\n>>>" in again
    assert 'duration_3="2.0"' in again and 'duration_3="3.0"' not in again
    assert fixed.undone == first.tree and fixed.applied == "make step 3 faster"
    assert "undid 'make it slower' and read 'make step 3 faster' instead" in fixed.messages
    assert durations(fixed.tree) == [2.0, 1.5, 1.0, 2.0, 2.0, 2.0]  # faster than the new step was, not than 3 s

    # "do the same for step 4": the model sees the change the last (corrected) request made
    server.script(edits({"op": "set_duration", "steps": [4], "scale": 0.5}))
    same = refiner.refine(fixed.tree, "do the same for step 4")
    assert same.success, same.error
    context = context_of(server.bodies[4])
    assert "<<<\nmake step 3 faster\n>>>" in context
    assert "  step 3: center, above, turning 0° (1 s)  [changed, was center, above, turning 0° (2 s)]" in context
    assert durations(same.tree) == [2.0, 1.5, 1.0, 1.0, 2.0, 2.0]
    assert len(server.bodies) == 5


def test_the_guidelines_tell_what_it_the_same_and_a_correction_refer_to(server: FakeLLMServer) -> None:
    for mode, how in (("edits", '"revision": {"instead"'), ("xml", '<Revision instead="')):
        server.script(edits({"op": "set_duration", "steps": [2], "duration_s": 3}) if mode == "edits"
                      else answer(dumps(_touching(START.sem, 2))))
        Refiner(backend(server, mode), CATALOG).refine(START.sem, "make step 2 slower")
        system = server.bodies[-1]["messages"][0]["content"]
        assert "CONVERSATION" in system and '"it", "that step"' in system and '"do the same for step 4"' in system
        assert '"no, I meant slower"' in system and how in system


def test_a_request_that_is_not_applied_keeps_the_context_for_the_next(server: FakeLLMServer) -> None:
    refiner = Refiner(backend(server), CATALOG)
    server.script(edits({"op": "set_duration", "steps": [2], "duration_s": 3}))
    first = refiner.refine(START.sem, "make step 2 take 3 seconds")
    server.script(edits(question="Which step do you mean?", alternatives=["make step 2 touch the tray"]))
    asked = refiner.refine(first.tree, "make it touch")
    assert asked.kind is OutcomeKind.QUESTION
    server.script(edits({"op": "set_label", "steps": [2], "vertical": "touching"}))
    refiner.refine(first.tree, "make that step touch the tray")
    for body in server.bodies[1:]:
        context = context_of(body)
        assert "<<<\nmake step 2 take 3 seconds\n>>>" in context
        assert "  step 2: top-left corner, above, turning 45° (3 s)  [changed, was top-left corner, above, " \
               "turning 45° (1.5 s)]" in context


def test_a_structural_change_has_no_single_step_and_the_model_is_told_to_ask(server: FakeLLMServer) -> None:
    refiner = Refiner(backend(server), CATALOG)
    server.script(edits({"op": "repeat_nodes", "node": 1, "times": 2}))
    first = refiner.refine(START.sem, "do the wiping twice")
    assert first.success, first.error
    server.script(edits({"op": "set_stiffness", "stiffness": "low"}))
    refiner.refine(first.tree, "and make it softer")
    context = context_of(server.bodies[1])
    assert "<<<\ndo the wiping twice\n>>>" in context and "(no single step" in context and "ask which" in context


# ----------------------------------------------------------------------------- corrections


def test_a_revision_with_edits_as_well_is_reasked(server: FakeLLMServer) -> None:
    refiner = Refiner(backend(server), CATALOG)
    server.script(edits({"op": "set_duration", "steps": [2], "scale": 0.5}))
    first = refiner.refine(START.sem, "make step 2 faster")
    server.script(edits({"op": "set_duration", "steps": [2], "scale": 2}, revision={"instead": "make step 2 slower"}),
                  edits(revision={"instead": "make step 2 slower"}),
                  edits({"op": "set_duration", "steps": [2], "scale": 2}))
    fixed = refiner.refine(first.tree, "no, slower")
    assert fixed.success, fixed.error
    reask = user_message(server.bodies[2])
    assert "both edits and a revision" in reask
    assert durations(fixed.tree) == [2.0, 3.0, 2.0, 2.0, 2.0]  # 1.5 s doubled: the correction of the start plan


def test_a_revision_with_nothing_applied_before_is_a_question(server: FakeLLMServer) -> None:
    server.script(edits(revision={"instead": "make step 2 slower"}))
    outcome = Refiner(backend(server), CATALOG).refine(START.sem, "no, I meant slower")
    assert outcome.kind is OutcomeKind.QUESTION and "no change of this session to correct" in (outcome.error or "")
    assert outcome.tree is START.sem and len(server.bodies) == 1


def _touching(tree: BehaviorTree, step: int) -> BehaviorTree:
    path, node = tree.trajectories()[0]
    wps = tuple(replace(w, target=replace(w.target, vertical="touching")) if i == step else w
                for i, w in enumerate(node.waypoints, start=1))
    return tree.replace_at(path, node.with_waypoints(wps))


def test_xml_mode_carries_the_context_and_an_undo_restores_the_plan(server: FakeLLMServer) -> None:
    refiner = Refiner(backend(server, "xml"), CATALOG, vision_exe=START.exe, vision_sem=START.sem)
    server.script(answer(dumps(_touching(START.sem, 2))))
    first = refiner.refine(START.sem, "make step 2 touch the tray")
    assert first.success, first.error
    assert label_texts(first.tree)[1] == "top-left corner, touching, turning 45°"
    assert context_of(server.bodies[0]) == ""

    server.script(answer('<Revision instead=""/>'))
    undone = refiner.refine(first.tree, "undo that")
    assert undone.success, undone.error
    context = context_of(server.bodies[1])
    assert "<<<\nmake step 2 touch the tray\n>>>" in context
    assert "  step 2: top-left corner, touching, turning 45° (1.5 s)  [changed, was top-left corner, above, " \
           "turning 45° (1.5 s)]" in context
    assert undone.tree == START.sem and undone.messages == ("undid 'make step 2 touch the tray'",)
    assert len(server.bodies) == 2  # an undo alone asks nothing more

    server.script(answer(dumps(_touching(START.sem, 3))))
    refiner.refine(undone.tree, "make step 3 touch the tray")
    assert context_of(server.bodies[2]) == ""  # after an undo nothing is the last change


def test_xml_mode_correction_applies_the_corrected_request_on_the_plan_before(server: FakeLLMServer) -> None:
    refiner = Refiner(backend(server, "xml"), CATALOG)
    server.script(answer(dumps(_touching(START.sem, 2))))
    first = refiner.refine(START.sem, "make step 2 touch the tray")
    server.script(answer("```xml\n<Revision instead='make step 3 touch the tray'/>\n```"),
                  answer(dumps(_touching(START.sem, 3))))
    fixed = refiner.refine(first.tree, "oops, not that one, step 3")
    assert fixed.success, fixed.error
    assert "<<<\nmake step 3 touch the tray\n>>>" in user_message(server.bodies[2])
    assert [t.split(", ")[1] for t in label_texts(fixed.tree)] == ["above", "above", "touching", "above", "above"]
    assert fixed.undone == START.sem


# ----------------------------------------------------------------------------- replan chat and the web page


def test_chat_passes_the_focus_to_the_llm(server: FakeLLMServer, tmp_path) -> None:  # type: ignore[no-untyped-def]
    with SessionStore(tmp_path / "s.db") as store:
        sid = store.create_session("chat", START.sem)
        out = io.StringIO()
        chat = Conversation(Refiner(backend(server), CATALOG), store, sid, out, mode="edits")
        server.script(edits({"op": "insert", "position": 6, "labels": ["center, touching, turning 0°"]}),
                      edits({"op": "set_duration", "steps": [6], "duration_s": 4}))
        chat.handle("add a step at the end touching the center")
        chat.handle("make it take 4 seconds")
        assert "  step 6: center, touching, turning 0° (2 s)  [new]" in context_of(server.bodies[1])
        assert durations(store.head(sid).sem) == [*START_DURATIONS, 4.0]


@pytest.fixture
def web(server: FakeLLMServer, tmp_path, monkeypatch):  # type: ignore[no-untyped-def]
    from fastapi.testclient import TestClient

    from replan.web import WebConfig, create_app

    for name in ("REPLAN_LLM_BASE_URL", "REPLAN_LLM_MODEL", "REPLAN_LLM_API_KEY", "OPENAI_BASE_URL", "OPENAI_API_KEY"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    app = create_app(WebConfig(session_dir=tmp_path / "web", backend="interpreter"))
    with TestClient(app, base_url="http://127.0.0.1", client=("127.0.0.1", 50000),
                    headers={"origin": "http://127.0.0.1"}) as client:
        client.headers["x-replan-token"] = client.get("/api/info").json()["token"]
        r = client.put("/api/settings", json={"backend": "openai", "base_url": server.base_url,
                                              "model": "fake-model", "mode": "edits", "timeout_s": 20})
        assert r.status_code == 200, r.text
        yield client


def test_the_web_page_passes_the_focus_and_the_last_request_to_the_llm(web, server: FakeLLMServer,  # type: ignore[no-untyped-def]
                                                                       tmp_path) -> None:
    r = web.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"})
    assert r.status_code == 200, r.text
    sid = r.json()["session"]["id"]

    def head_durations() -> list[float]:
        with SessionStore(tmp_path / "web" / "sessions.db") as store:
            return durations(store.head(sid).sem)

    start = head_durations()
    assert start == [2.0, 2.2, 1.6, 1.6, 1.8]  # the cleaning-vision example's listing
    server.script(edits({"op": "insert", "position": 3, "labels": ["center, above, turning 0°"], "durations_s": [2]}))
    r = web.post(f"/api/sessions/{sid}/refine", json={"request": "add a step after step 2 above the center",
                                                      "base_version": 0})
    assert r.json()["kind"] == "applied", r.text
    assert context_of(server.bodies[0]) == ""

    server.script(edits({"op": "set_duration", "steps": [3], "scale": 1.5}))
    r = web.post(f"/api/sessions/{sid}/refine", json={"request": "make it slower", "base_version": 1})
    assert r.json()["kind"] == "applied", r.text
    context = context_of(server.bodies[1])  # a fresh refiner per request: rebuilt from the store
    assert "<<<\nadd a step after step 2 above the center\n>>>" in context
    assert "  step 3: center, above, turning 0° (2 s)  [new]" in context
    assert head_durations() == [2.0, 2.2, 3.0, 1.6, 1.6, 1.8]

    server.script(edits(revision={"instead": "make step 3 faster"}),
                  edits({"op": "set_duration", "steps": [3], "scale": 0.5}))
    r = web.post(f"/api/sessions/{sid}/refine", json={"request": "no, I meant faster", "base_version": 2})
    assert r.json()["kind"] == "applied", r.text
    assert "<<<\nmake it slower\n>>>" in context_of(server.bodies[2])
    assert head_durations() == [2.0, 2.2, 1.0, 1.6, 1.6, 1.8]


def test_a_step_added_before_a_changed_step_is_new_and_the_changed_one_says_what_it_was() -> None:
    from replan.refine.edits import EditList, apply_edits
    from replan.refine.prompt import build_prompt
    from replan.refine.refiner import touched

    ops = EditList.model_validate({"edits": [
        {"op": "insert", "position": 3, "labels": ["center, above, turning 0°"]},
        {"op": "set_duration", "steps": [4], "duration_s": 4}]}).edits
    after = apply_edits(START.sem, ops, CATALOG).tree
    for mode in ("xml", "edits"):
        text = build_prompt(after, "make it slower", CATALOG, mode, last_request="add a step after step 2 above the "  # type: ignore[arg-type]
                            "center and slow down the old step 3", focus=touched(START.sem, after)).messages[1].content
        context = text[text.index(SECTION):]
        assert "  step 3: center, above, turning 0° (2 s)  [new]\n" in context
        assert "  step 4: top-right corner, above, turning -45° (4 s)  [changed, was top-right corner, above, " \
               "turning -45° (2 s)]\n" in context
        assert context.index("END OF LAST APPLIED REQUEST") < context.index("REQUEST (the user's words")


@pytest.mark.parametrize(("text", "instead"), [
    ('<Revision instead="make step 3 touch the tray"/>', "make step 3 touch the tray"),
    ("Sure, this corrects it:\n```xml\n<Revision instead='make step 3 touch the tray'></Revision>\n```",
     "make step 3 touch the tray"),
    ('<Revision instead="make step 3 &quot;touch&quot; the tray"/>', 'make step 3 "touch" the tray'),
    ('<Revision instead=""/>', ""),
])
def test_xml_mode_reads_a_revision_element(text: str, instead: str) -> None:
    from replan.refine.chat_backend import ScriptedBackend

    proposal = ScriptedBackend([text], mode="xml").refine(START.sem, "no, step 3", CATALOG,
                                                          last_request="make step 2 touch the tray")
    assert proposal.revision is not None and proposal.revision.instead == instead
    assert proposal.tree is START.sem


def test_a_plan_in_xml_mode_is_a_plan_even_with_a_revision_element_in_it() -> None:
    from replan.refine.chat_backend import ScriptedBackend

    text = dumps(_touching(START.sem, 3)).replace("<Sequence>", '<Sequence>\n<!-- <Revision instead="x"/> -->', 1)
    proposal = ScriptedBackend([text], mode="xml").refine(START.sem, "make step 3 touch the tray", CATALOG)
    assert proposal.revision is None
    assert label_texts(proposal.tree)[2] == "top-right corner, touching, turning -45°"


@pytest.mark.parametrize("refused", [set(), {"json_schema"}])
def test_the_answer_schema_sent_has_the_revision_in_every_format(server: FakeLLMServer, refused: set[str]) -> None:
    server.refuse_formats = refused
    server.script(edits({"op": "set_duration", "steps": [2], "duration_s": 3}))
    Refiner(backend(server), CATALOG).refine(START.sem, "make step 2 take 3 seconds")
    fmt = server.bodies[-1]["response_format"]
    schema = fmt["json_schema"]["schema"] if fmt["type"] == "json_schema" else fmt["schema"]
    assert fmt["type"] == ("json_object" if refused else "json_schema")
    ref = next(s["$ref"] for s in schema["properties"]["revision"]["anyOf"] if "$ref" in s)
    revision = schema["$defs"][ref.rsplit("/", 1)[1]]
    assert revision["required"] == ["instead"] and revision["additionalProperties"] is False
    assert "revision" in server.bodies[-1]["messages"][0]["content"]  # the schema in the prompt too
