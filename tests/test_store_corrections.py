"""A correction in a row of corrections gives the same plans in `replan chat` and on the web page.

The page builds a refiner for every request and rebuilds its state from the session store; chat
keeps one refiner for the whole conversation. The store records a correction as one (the request
it corrected and the plan before that request), so the same conversation -- a request, a
correction, a second and a third correction, undo -- ends in the same versions both ways, with
the offline interpreter and with an LLM (the local fake OpenAI-compatible server) answering with
a revision. A store of schema 2 (written by the store itself, its new columns then dropped) is
migrated and its sessions stay readable.

Expected durations are written out by hand from the cleaning-vision example's listing
(2.0, 2.2, 1.6, 1.6, 1.8 s) and docs/interpreter.md ("slower" x1.5, "faster" the inverse); the
LLM's answers say their own scale.
"""

from __future__ import annotations

import io
import json
import sqlite3
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from llm_fake_server import FakeLLMServer, Reply, answer
from replan.bt import BehaviorTree, dumps
from replan.catalog import Catalog
from replan.cli.main import main
from replan.examples import example
from replan.refine.backend import InterpreterAdapter, OutcomeKind
from replan.refine.chat import Conversation
from replan.refine.refiner import Refiner
from replan.refine.session import SCHEMA_VERSION, SessionStore
from replan.web import WebConfig, create_app
from web_client import page_client

CATALOG = Catalog.builtin()
EXAMPLE = "cleaning-vision"
START = [2.0, 2.2, 1.6, 1.6, 1.8]
"""The example's durations, as its listing shows them."""
UNDO = "undo"

INTERPRETER_TALK = ("make step 2 faster", "no, not faster, I meant slower", "oops, I meant step 3",
                    "no, I meant step 4", UNDO)
INTERPRETER_PLANS = [
    START,
    [2.0, 2.2 / 1.5, 1.6, 1.6, 1.8],  # step 2 faster
    [2.0, 2.2 * 1.5, 1.6, 1.6, 1.8],  # not faster but slower: of the start plan, not of the faster one
    [2.0, 2.2, 1.6 * 1.5, 1.6, 1.8],  # step 3 slower instead; step 2 back as it was
    [2.0, 2.2, 1.6, 1.6 * 1.5, 1.8],  # step 4 slower instead
    [2.0, 2.2, 1.6 * 1.5, 1.6, 1.8],  # undo: the plan before the third correction
]


def durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def stored_plans(db: Path, sid: int) -> list[BehaviorTree]:
    with SessionStore(db) as store:
        return [v.sem for v in store.versions(sid)]


def assert_plans(plans: list[BehaviorTree], expected: list[list[float]]) -> None:
    assert len(plans) == len(expected)
    for k, (plan, want) in enumerate(zip(plans, expected, strict=True)):
        assert durations(plan) == pytest.approx(want, abs=1e-3), f"version {k}"


# ----------------------------------------------------------------------------- the two ways of talking


def chat(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], lines: tuple[str, ...],
         *backend: str) -> tuple[Path, str]:
    """``replan chat`` on the example's vision plan, ``lines`` on stdin; the store and what it printed."""
    plan = tmp_path / "vision.exe.xml"
    plan.write_text(dumps(example(EXAMPLE, CATALOG).exe), encoding="utf-8")
    db = tmp_path / "chat.db"
    monkeypatch.setattr(sys, "stdin", io.StringIO("".join(f"{line}\n" for line in lines)))
    capsys.readouterr()
    assert main(["chat", str(plan), "--store", str(db), *backend]) == 0
    return db, capsys.readouterr().out


def page(client: Any, lines: tuple[str, ...]) -> int:
    """The same lines typed in the page: each a request through the HTTP API, ``undo`` its button."""
    r = client.post("/api/sessions", json={"source": "example", "name": EXAMPLE})
    assert r.status_code == 200, r.text
    sid = int(r.json()["session"]["id"])
    version = 0
    for line in lines:
        if line == UNDO:
            r = client.post(f"/api/sessions/{sid}/undo", json={"base_version": version})
            assert r.status_code == 200, r.text
        else:
            r = client.post(f"/api/sessions/{sid}/refine", json={"request": line, "base_version": version})
            assert r.status_code == 200 and r.json()["kind"] == "applied", (line, r.text)
        version = int(r.json()["version"])
    return sid


@pytest.fixture()
def interpreter_page(tmp_path: Path) -> Iterator[Any]:
    app = create_app(WebConfig(session_dir=tmp_path / "web", backend="interpreter"))
    with page_client(app) as client:
        yield client


# ----------------------------------------------------------------------------- the interpreter


def test_interpreter_corrections_in_a_row_give_the_same_plans_in_chat_and_on_the_page(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
        interpreter_page: Any) -> None:
    db, out = chat(tmp_path, monkeypatch, capsys, INTERPRETER_TALK)
    assert "undid 'make step 2 slower' and read 'make step 3 slower' instead" in out
    assert "undid 'make step 3 slower' and read 'make step 4 slower' instead" in out
    in_chat = stored_plans(db, 1)
    assert_plans(in_chat, INTERPRETER_PLANS)

    sid = page(interpreter_page, INTERPRETER_TALK)
    on_page = stored_plans(tmp_path / "web" / "sessions.db", sid)
    assert_plans(on_page, INTERPRETER_PLANS)
    assert [dumps(p) for p in on_page] == [dumps(p) for p in in_chat]


def test_the_store_records_which_request_a_correction_corrected(tmp_path: Path, interpreter_page: Any) -> None:
    sid = page(interpreter_page, INTERPRETER_TALK[:3])
    with SessionStore(tmp_path / "web" / "sessions.db") as store:
        first, second, third = store.requests(sid)
        assert (first.revises, first.applied, first.applied_to) == (None, "make step 2 faster", 0)
        assert (second.revises, second.applied, second.applied_to) == (first.id, "make step 2 slower", 0)
        assert (third.revises, third.applied, third.applied_to) == (second.id, "make step 3 slower", 0)
        assert second.version == 2 and third.version == 3 and store.version(sid, 3).prev == 2  # undo: version 2
        exported = store.export(sid)["requests"]
    assert [r["revises"] for r in exported] == [None, first.id, second.id]


def test_an_undo_after_a_correction_gives_the_plan_before_the_correction_and_a_correction_then_asks(
        tmp_path: Path, interpreter_page: Any) -> None:
    """As in chat: after undo the last change is not the plan shown, so there is nothing to correct."""
    sid = page(interpreter_page, INTERPRETER_TALK[:2] + (UNDO,))
    plans = stored_plans(tmp_path / "web" / "sessions.db", sid)
    assert_plans(plans, [*INTERPRETER_PLANS[:3], INTERPRETER_PLANS[1]])
    r = interpreter_page.post(f"/api/sessions/{sid}/refine", json={"request": "oops, I meant step 3",
                                                                   "base_version": 3})
    assert r.json()["kind"] == "question", r.text


# ----------------------------------------------------------------------------- an LLM answering with revisions


def edits(*ops: dict[str, Any], **extra: Any) -> Reply:
    return answer(json.dumps({"edits": list(ops), **extra}))


def slower(step: int, scale: float) -> Reply:
    return edits({"op": "set_duration", "steps": [step], "scale": scale})


LLM_TALK = ("make step 2 faster", "that was the wrong way round, slower please", "wrong step, step 3 is the one",
            "still the wrong one: step 4", UNDO)
"""Corrections only the model reads as corrections (the interpreter's reader does not)."""
LLM_ANSWERS = (
    slower(2, 0.5),
    edits(revision={"instead": "make step 2 slower"}), slower(2, 2),
    edits(revision={"instead": "make step 3 slower"}), slower(3, 2),
    edits(revision={"instead": "make step 4 slower"}), slower(4, 2),
)
LLM_PLANS = [
    START,
    [2.0, 1.1, 1.6, 1.6, 1.8],
    [2.0, 4.4, 1.6, 1.6, 1.8],  # the start plan's step 2 twice as long, not the faster plan's
    [2.0, 2.2, 3.2, 1.6, 1.8],
    [2.0, 2.2, 1.6, 3.2, 1.8],
    [2.0, 2.2, 3.2, 1.6, 1.8],
]


@pytest.fixture
def server(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> Iterator[FakeLLMServer]:
    for name in ("REPLAN_LLM_BASE_URL", "REPLAN_LLM_MODEL", "REPLAN_LLM_API_KEY", "OPENAI_BASE_URL",
                 "OPENAI_API_KEY"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    srv = FakeLLMServer()
    yield srv
    srv.close()


def llm_page(tmp_path: Path, server: FakeLLMServer) -> Iterator[Any]:
    app = create_app(WebConfig(session_dir=tmp_path / "web", backend="interpreter"))
    with page_client(app) as client:
        r = client.put("/api/settings", json={"backend": "openai", "base_url": server.base_url,
                                              "model": "fake-model", "mode": "edits", "timeout_s": 20})
        assert r.status_code == 200, r.text
        yield client


def test_llm_corrections_in_a_row_give_the_same_plans_and_prompts_in_chat_and_on_the_page(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
        server: FakeLLMServer) -> None:
    server.script(*LLM_ANSWERS)
    monkeypatch.setenv("REPLAN_LLM_BASE_URL", server.base_url)
    monkeypatch.setenv("REPLAN_LLM_MODEL", "fake-model")
    db, out = chat(tmp_path, monkeypatch, capsys, LLM_TALK, "--backend", "openai", "--mode", "edits")
    monkeypatch.delenv("REPLAN_LLM_BASE_URL")
    monkeypatch.delenv("REPLAN_LLM_MODEL")
    assert "undid 'make step 2 slower' and read 'make step 3 slower' instead" in out
    in_chat = stored_plans(db, 1)
    assert_plans(in_chat, LLM_PLANS)
    chat_prompts = [b["messages"] for b in server.bodies]
    assert len(chat_prompts) == len(LLM_ANSWERS)

    server.bodies.clear()
    server.script(*LLM_ANSWERS)
    pages = llm_page(tmp_path, server)
    client = next(pages)
    sid = page(client, LLM_TALK)
    pages.close()
    on_page = stored_plans(tmp_path / "web" / "sessions.db", sid)
    assert_plans(on_page, LLM_PLANS)
    assert [dumps(p) for p in on_page] == [dumps(p) for p in in_chat]
    # the model was told the same both ways: the last applied request is the corrected one
    assert [b["messages"] for b in server.bodies] == chat_prompts
    assert "<<<\nmake step 2 slower\n>>>" in chat_prompts[3][-1]["content"]


# ----------------------------------------------------------------------------- old stores

V2_REQUEST_COLUMNS = ["id", "session_id", "base_version", "text", "backend", "mode", "guidelines_version", "status",
                      "error", "messages", "not_understood", "created_at", "kind", "question", "refusal", "answers"]
"""The requests table of schema 2, column by column."""


def downgrade_to_2(db: Path) -> None:
    """Make a store written by this code a store of schema 2: its new request columns dropped."""
    con = sqlite3.connect(db)
    for column in ("revises", "applied_to", "applied"):
        con.execute(f"ALTER TABLE requests DROP COLUMN {column}")
    con.execute("UPDATE meta SET value = '2' WHERE key = 'schema_version'")
    con.commit()
    assert [r[1] for r in con.execute("PRAGMA table_info(requests)")] == V2_REQUEST_COLUMNS
    con.close()


def conversation(db: Path, lines: tuple[str, ...]) -> int:
    """``lines`` through the chat conversation on the example; the session id."""
    ex = example(EXAMPLE, CATALOG)
    with SessionStore(db) as store:
        sid = store.create_session("old", ex.sem, exe=ex.exe, vision_exe=ex.exe)
        talk = Conversation(Refiner(InterpreterAdapter(), CATALOG, vision_exe=ex.exe), store, sid, io.StringIO())
        for line in lines:
            assert talk.handle(line)
    return sid


def test_a_schema_2_store_is_migrated_and_its_sessions_stay_readable(tmp_path: Path,
                                                                      interpreter_page: Any) -> None:
    db = tmp_path / "web" / "sessions.db"
    db.parent.mkdir(exist_ok=True)
    plain = conversation(db, INTERPRETER_TALK[:1])
    corrected = conversation(db, INTERPRETER_TALK[:2])
    downgrade_to_2(db)

    with SessionStore(db) as store:  # opened: migrated to the current schema, in place
        assert [s.id for s in store.sessions()] == [plain, corrected]
        old = store.requests(corrected)
        assert [r.text for r in old] == list(INTERPRETER_TALK[:2])
        assert [r.kind for r in old] == [OutcomeKind.APPLIED, OutcomeKind.APPLIED]
        assert [(r.applied, r.applied_to, r.revises) for r in old] == [(None, None, None)] * 2
        assert_plans([v.sem for v in store.versions(corrected)], INTERPRETER_PLANS[:3])
    con = sqlite3.connect(db)
    assert con.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()[0] == str(SCHEMA_VERSION)
    con.close()

    # an old plain request is read as a plain request: it can be corrected
    r = interpreter_page.post(f"/api/sessions/{plain}/refine",
                              json={"request": "no, not faster, I meant slower", "base_version": 1})
    assert r.json()["kind"] == "applied", r.text
    # an old correction is not known to the store: correcting it again asks, as the page did then
    r = interpreter_page.post(f"/api/sessions/{corrected}/refine",
                              json={"request": "oops, I meant step 3", "base_version": 2})
    assert r.json()["kind"] == "question", r.text
    # a new request on the old session is recorded whole: corrections in a row work from there
    for k, line in enumerate(("make step 5 faster", "no, not faster, I meant slower", "oops, I meant step 1"), 2):
        r = interpreter_page.post(f"/api/sessions/{corrected}/refine", json={"request": line, "base_version": k})
        assert r.json()["kind"] == "applied", (line, r.text)
    with SessionStore(db) as store:
        assert durations(store.version(plain, 2).sem) == pytest.approx(INTERPRETER_PLANS[2], abs=1e-3)
        assert durations(store.head(corrected).sem) == pytest.approx([3.0, 3.3, 1.6, 1.6, 1.8], abs=1e-3)
        assert store.undo(corrected).number == 6 and store.head(corrected).sem == store.version(corrected, 4).sem


@pytest.mark.parametrize("stored", ["4", "two"])
def test_a_store_of_an_unknown_schema_is_refused_and_left_alone(tmp_path: Path, stored: str) -> None:
    from replan.refine.session import SessionError

    db = tmp_path / "new.db"
    conversation(db, INTERPRETER_TALK[:1])
    con = sqlite3.connect(db)
    con.execute("UPDATE meta SET value = ? WHERE key = 'schema_version'", (stored,))
    con.commit()
    con.close()
    with pytest.raises(SessionError, match=rf"session schema {stored}, this replan reads 1\.\.{SCHEMA_VERSION}"):
        SessionStore(db)
    con = sqlite3.connect(db)
    assert con.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()[0] == stored
    con.close()
