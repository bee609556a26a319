"""The conversation of the page lives in the session store: a question asked through the page is
what ``replan session show`` prints, the answer picked links back to it (``answers``), and an
older session's answers.json is still read (never written)."""

import json
from dataclasses import replace

import pytest

from replan.cli.main import main
from replan.refine.backend import BackendRegistry, Proposal, Question
from replan.refine.refiner import RefineOutcome
from replan.refine.session import SessionStore
from replan.web import WebConfig, create_app
from web_client import page_client

ALTERNATIVES = ("make steps 2 to 5 touching the tray", "make only step 2 touching the tray")


class AskingBackend:
    """Asks back unless the request is one of its alternatives, which it applies."""

    name = "asker"

    def refine(self, sem, request, catalog, history=()):
        if request not in ALTERNATIVES:
            return Proposal(sem, question=Question("Which steps should touch the tray?", understood=("touching",),
                                                   not_understood=("the wobbly bit",), alternatives=ALTERNATIVES))
        path, node = sem.trajectories()[0]
        wps = tuple(replace(w, target=replace(w.target, vertical="touching")) if i == 1 else w
                    for i, w in enumerate(node.waypoints))
        return Proposal(sem.replace_at(path, node.with_waypoints(wps)), messages=("as you chose",))


@pytest.fixture()
def client(tmp_path):
    registry = BackendRegistry()
    registry.register("asker", lambda options: AskingBackend())
    app = create_app(WebConfig(session_dir=tmp_path, backend="asker"), registry=registry)
    with page_client(app) as c:
        yield c


def new_session(client):
    r = client.post("/api/sessions", json={"source": "example", "name": "cleaning-vision"})
    assert r.status_code == 200, r.text
    return r.json()["session"]["id"]


def cli(capsys, *argv):
    capsys.readouterr()
    assert main(list(argv)) == 0
    return capsys.readouterr().out


def test_a_question_asked_in_the_page_is_in_the_store_and_its_answer_links_back(client, tmp_path, capsys):
    sid = new_session(client)
    r = client.post(f"/api/sessions/{sid}/refine", json={"request": "make the wobbly bit touch", "base_version": 0})
    assert r.status_code == 200, r.text
    asked = r.json()
    assert asked["kind"] == "question" and asked["version"] is None
    assert asked["question"]["alternatives"] == list(ALTERNATIVES)
    db = str(tmp_path / "sessions.db")
    shown = cli(capsys, "session", "show", str(sid), "--store", db)
    assert "asked on version 0: 'make the wobbly bit touch': Which steps should touch the tray?" in shown

    r = client.post(f"/api/sessions/{sid}/refine",
                    json={"request": ALTERNATIVES[1], "base_version": 0, "answers": asked["request_id"]})
    assert r.status_code == 200, r.text
    assert r.json()["kind"] == "applied" and r.json()["answers"] == asked["request_id"]
    exported = json.loads(cli(capsys, "session", "export", str(sid), "--store", db))
    by_text = {q["text"]: q for q in exported["requests"]}
    assert by_text["make the wobbly bit touch"]["kind"] == "question"
    assert by_text["make the wobbly bit touch"]["question"]["not_understood"] == ["the wobbly bit"]
    assert by_text[ALTERNATIVES[1]]["answers"] == asked["request_id"]
    assert "version 1: refine <- 'make only step 2 touching the tray'" in cli(capsys, "session", "show", str(sid),
                                                                             "--store", db)

    turns = client.get(f"/api/sessions/{sid}").json()["conversation"]
    assert [(t["kind"], t["answers"]) for t in turns] == [("question", None), ("applied", asked["request_id"])]
    assert turns[0]["question"]["text"] == "Which steps should touch the tray?"
    assert not list(tmp_path.rglob("answers.json"))  # the store is the one source


def test_answers_must_name_a_question_of_the_session(client, tmp_path):
    sid = new_session(client)
    r = client.post(f"/api/sessions/{sid}/refine", json={"request": ALTERNATIVES[0], "base_version": 0})
    applied = r.json()["request_id"]
    for bad in (applied, applied + 100):
        r = client.post(f"/api/sessions/{sid}/refine",
                        json={"request": ALTERNATIVES[1], "base_version": 1, "answers": bad})
        assert r.status_code == 422 and "is not a question" in r.json()["detail"], r.text
    with SessionStore(tmp_path / "sessions.db") as store:
        assert len(store.requests(sid)) == 1


def test_cancelled_and_old_answers_file_are_shown_without_writing_it(client, tmp_path):
    sid = new_session(client)
    with SessionStore(tmp_path / "sessions.db") as store:
        sem = store.head(sid).sem
        old = store.record(sid, 0, RefineOutcome(False, sem, sem, "old wobbly", "asker", error="asked"))
        store.record(sid, 0, RefineOutcome(False, sem, sem, "think", "asker",
                                             error="cancelled; the plan is unchanged"))
        store.record(sid, 0, RefineOutcome(False, sem, sem, "broken", "asker", error="model down"))
    legacy = {str(old.id): {"kind": "question", "question": {"text": "Which one?", "alternatives": ["this"]}}}
    path = tmp_path / "files" / str(sid) / "answers.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(legacy), encoding="utf-8")
    turns = client.get(f"/api/sessions/{sid}").json()["conversation"]
    assert [t["kind"] for t in turns] == ["question", "cancelled", "failed"]
    assert turns[0]["question"] == {"text": "Which one?", "alternatives": ["this"]}
    client.post(f"/api/sessions/{sid}/refine", json={"request": "more wobbly", "base_version": 0})
    assert json.loads(path.read_text("utf-8")) == legacy


@pytest.fixture()
def interpreter_client(tmp_path):
    app = create_app(WebConfig(session_dir=tmp_path, backend="interpreter"))
    with page_client(app) as c:
        yield c


def _durations(tmp_path, sid, version):
    with SessionStore(tmp_path / "sessions.db") as store:
        node = store.version(sid, version).sem.trajectories()[0][1]
    return [w.duration_s for w in node.waypoints]


def test_a_correction_typed_in_the_page_undoes_the_last_request_as_in_chat(interpreter_client, tmp_path):
    """The page builds a refiner per request: the last applied request comes from the store, so
    "no, not faster, I meant slower" undoes it and applies the corrected one, as `replan chat` does."""
    client = interpreter_client
    sid = new_session(client)
    start = _durations(tmp_path, sid, 0)
    r = client.post(f"/api/sessions/{sid}/refine", json={"request": "make step 2 faster", "base_version": 0})
    assert r.json()["kind"] == "applied", r.text
    assert _durations(tmp_path, sid, 1)[1] < start[1]
    r = client.post(f"/api/sessions/{sid}/refine",
                    json={"request": "no, not faster, I meant slower", "base_version": 1})
    assert r.json()["kind"] == "applied", r.text
    after = _durations(tmp_path, sid, 2)
    assert after[1] > start[1]  # slower than the start, not than the sped-up plan only
    assert [d for i, d in enumerate(after) if i != 1] == [d for i, d in enumerate(start) if i != 1]
