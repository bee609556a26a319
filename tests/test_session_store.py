"""The SQLite session store: versions, requests, undo as a new head, nothing deleted, crash safety."""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys
import textwrap
from dataclasses import replace
from pathlib import Path

import pytest

from replan.bt import BehaviorTree, dumps
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.refiner import RefineOutcome
from replan.refine.session import SCHEMA_VERSION, SessionError, SessionStore, default_store_path

CATALOG = Catalog.builtin()
START = example("cleaning-user-study", CATALOG)


def variant(tree: BehaviorTree, vertical: str = "touching", stiffness: str = "medium") -> BehaviorTree:
    path, node = tree.trajectories()[0]
    wps = tuple(replace(w, target=replace(w.target, vertical=vertical)) for w in node.waypoints)  # type: ignore[arg-type]
    return tree.replace_at(path, replace(node, stiffness=stiffness, waypoints=wps))


def ok(previous: BehaviorTree, tree: BehaviorTree, request: str = "touch it") -> RefineOutcome:
    return RefineOutcome(True, tree, previous, request, "scripted", exe=None, raw_outputs=("<root/>", "answer 2"),
                         repairs=("renumbered target poses 1..5",), messages=("step 2: above -> touching",),
                         not_understood=("and sing",))


def failed(previous: BehaviorTree) -> RefineOutcome:
    return RefineOutcome(False, previous, previous, "nonsense", "scripted", error="no valid plan",
                         raw_outputs=("garbage",))


A = START.sem
B = variant(A)
C = variant(A, stiffness="low")


@pytest.fixture
def store(tmp_path: Path):  # type: ignore[no-untyped-def]
    with SessionStore(tmp_path / "sessions.db") as s:
        yield s


def test_a_session_starts_at_version_0(store: SessionStore) -> None:
    sid = store.create_session("demo", A, exe=START.exe, vision_exe=START.exe, source="a.xml")
    head = store.head(sid)
    assert (head.number, head.kind, head.prev, head.request_id) == (0, "start", None, None)
    assert head.sem == A and head.exe == START.exe and store.vision_exe(sid) == START.exe
    [info] = store.sessions()
    assert (info.id, info.name, info.head, info.versions, info.requests) == (sid, "demo", 0, 1, 0)


def test_records_keep_everything_and_failures_add_no_version(store: SessionStore) -> None:
    sid = store.create_session("demo", A)
    rec = store.record(sid, 0, ok(A, B), mode="xml", guidelines_version=1)
    assert rec.version == 1 and rec.status == "ok" and rec.base_version == 0
    assert rec.raw_outputs == ("<root/>", "answer 2") and rec.repairs == ("renumbered target poses 1..5",)
    assert rec.messages == ("step 2: above -> touching",) and rec.not_understood == ("and sing",)
    assert (rec.backend, rec.mode, rec.guidelines_version) == ("scripted", "xml", 1)
    bad = store.record(sid, 1, failed(B))
    assert bad.version is None and bad.status == "error" and bad.error == "no valid plan"
    assert bad.raw_outputs == ("garbage",)
    assert store.head(sid).number == 1 and store.head(sid).sem == B
    assert [r.status for r in store.requests(sid)] == ["ok", "error"]


def test_undo_adds_new_heads_and_walks_back(store: SessionStore) -> None:
    sid = store.create_session("demo", A)
    store.record(sid, 0, ok(A, B))
    store.record(sid, 1, ok(B, C))
    v3 = store.undo(sid)
    assert (v3.number, v3.kind, v3.source) == (3, "undo", 1) and v3.sem == B
    v4 = store.undo(sid)
    assert (v4.number, v4.source) == (4, 0) and v4.sem == A
    with pytest.raises(SessionError, match="nothing to undo"):
        store.undo(sid)
    assert [v.number for v in store.versions(sid)] == [0, 1, 2, 3, 4]  # nothing deleted
    assert [v.sem for v in store.versions(sid)] == [A, B, C, B, A]


def test_restore_any_version_then_undo(store: SessionStore) -> None:
    sid = store.create_session("demo", A)
    store.record(sid, 0, ok(A, B))
    store.record(sid, 1, ok(B, C))
    store.undo(sid)
    v4 = store.restore(sid, 2)
    assert (v4.number, v4.kind, v4.source) == (4, "restore", 2) and v4.sem == C
    assert store.undo(sid).sem == B  # the predecessor of version 2
    rec = store.record(sid, 5, ok(B, A, "back to the start"))
    assert rec.version == 6 and store.head(sid).prev == 5
    with pytest.raises(SessionError, match="no version 9; versions: 0..6"):
        store.restore(sid, 9)


def test_a_stale_base_stores_nothing(store: SessionStore) -> None:
    sid = store.create_session("demo", A)
    store.record(sid, 0, ok(A, B))
    with pytest.raises(SessionError, match="moved on to version 1"):
        store.record(sid, 0, ok(A, C))
    assert len(store.requests(sid)) == 1 and store.head(sid).number == 1


def test_ratings(store: SessionStore) -> None:
    sid = store.create_session("demo", A)
    rec = store.record(sid, 0, ok(A, B))
    store.rate(sid, "partly", note="only half")
    assert store.request(rec.id).ratings == ("partly",)
    with pytest.raises(SessionError, match="valid: satisfied, partly, not"):
        store.rate(sid, "great")


def test_export_is_json_and_complete(store: SessionStore) -> None:
    sid = store.create_session("demo", A, vision_exe=START.exe)
    store.record(sid, 0, ok(A, B))
    store.record(sid, 1, failed(B))
    store.undo(sid)
    data = json.loads(json.dumps(store.export(sid)))
    assert data["session"]["head"] == 2 and data["vision_exe"] == dumps(START.exe)
    assert [v["kind"] for v in data["versions"]] == ["start", "refine", "undo"]
    assert [r["raw_outputs"] for r in data["requests"]] == [["<root/>", "answer 2"], ["garbage"]]


def test_unknown_ids_are_clear_errors(store: SessionStore) -> None:
    with pytest.raises(SessionError, match="no session 7"):
        store.head(7)
    with pytest.raises(SessionError, match="no session 7"):
        store.export(7)
    with pytest.raises(SessionError, match="no request 3"):
        store.request(3)


def test_wal_mode_and_persistence(tmp_path: Path) -> None:
    path = tmp_path / "deep" / "s.db"
    with SessionStore(path) as s:
        sid = s.create_session("demo", A)
        s.record(sid, 0, ok(A, B))
    with sqlite3.connect(path) as db:
        assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    with SessionStore(path) as s:
        assert s.head(sid).sem == B and len(s.requests(sid)) == 1


def test_default_path_follows_the_environment(tmp_path: Path) -> None:
    assert default_store_path({"REPLAN_SESSION_DB": str(tmp_path / "x.db")}) == tmp_path / "x.db"
    assert default_store_path({"XDG_DATA_HOME": str(tmp_path)}) == tmp_path / "replan" / "sessions.db"


def test_a_file_that_is_not_a_database_is_a_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.db"
    bad.write_bytes(b"this is not sqlite" * 100)
    with pytest.raises(SessionError, match="cannot open the session store"):
        SessionStore(bad)


# ----------------------------------------------------------------------------- killed mid-write

CHILD = textwrap.dedent("""
    import sqlite3, sys
    connections = []
    _connect = sqlite3.connect
    def connect(*args, **kwargs):
        connections.append(_connect(*args, **kwargs))
        return connections[-1]
    sqlite3.connect = connect

    from dataclasses import replace
    from replan.examples import example
    from replan.refine.refiner import RefineOutcome
    from replan.refine.session import SessionStore

    path, completed, operation = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    start = example("cleaning-user-study").sem
    p, node = start.trajectories()[0]
    trees = [start.replace_at(p, replace(node, waypoints=node.waypoints[:k])) for k in range(1, 6)]
    store = SessionStore(path)
    sid = store.create_session("crash", trees[-1])
    def refinement(j):
        big = "x" * 200_000
        return RefineOutcome(True, trees[j % 4], trees[(j - 1) % 4], f"request {j}", "scripted",
                             raw_outputs=(big, big), repairs=tuple(f"repair {i}" for i in range(50)))
    for j in range(1, completed + 1):
        store.record(sid, store.head(sid).number, refinement(j))
        print("done", j, flush=True)
    def stop_inside(statement):
        if statement.lstrip().upper().startswith("INSERT INTO VERSIONS"):
            print("inside the transaction", flush=True)
            sys.stdin.read()  # blocks until the parent kills this process
    connections[0].set_trace_callback(stop_inside)
    if operation == "record":
        store.record(sid, store.head(sid).number, refinement(completed + 1))
    else:
        store.undo(sid)
    print("not killed", flush=True)
""")


@pytest.mark.parametrize("operation", ["record", "undo"])
def test_killed_during_a_write_leaves_the_last_completed_version(tmp_path: Path, operation: str) -> None:
    path = tmp_path / "crash.db"
    child = tmp_path / "child.py"
    child.write_text(CHILD, encoding="utf-8")
    proc = subprocess.Popen([sys.executable, str(child), str(path), "3", operation], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        lines = []
        assert proc.stdout is not None
        for line in proc.stdout:
            lines.append(line.strip())
            if line.startswith("inside"):
                proc.kill()
                break
    finally:
        proc.kill()
        _, err = proc.communicate(timeout=30)
    assert lines == ["done 1", "done 2", "done 3", "inside the transaction"], err
    with sqlite3.connect(path) as db:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        assert db.execute("PRAGMA foreign_key_check").fetchall() == []
        orphans = db.execute("SELECT COUNT(*) FROM raw_outputs WHERE request_id NOT IN (SELECT id FROM requests)")
        assert orphans.fetchone()[0] == 0
    with SessionStore(path) as store:
        [info] = store.sessions()
        assert (info.head, info.versions, info.requests) == (3, 4, 3)
        requests = store.requests(info.id)
        assert [r.text for r in requests] == ["request 1", "request 2", "request 3"]
        assert all(r.version == r.base_version + 1 and len(r.raw_outputs) == 2 and len(r.repairs) == 50
                   for r in requests)
        head = store.head(info.id)
        assert head.kind == "refine" and head.request_id == requests[-1].id
        assert len(head.sem.trajectories()[0][1].waypoints) == 4  # trees[3 % 4]: the last completed plan
        # the store keeps working after the crash
        assert store.undo(info.id).number == 4


_V1_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE sessions (id INTEGER PRIMARY KEY, name TEXT NOT NULL, source TEXT, vision_exe TEXT,
    created_at TEXT NOT NULL);
CREATE TABLE requests (id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES sessions(id),
    base_version INTEGER NOT NULL, text TEXT NOT NULL, backend TEXT NOT NULL, mode TEXT,
    guidelines_version INTEGER, status TEXT NOT NULL CHECK (status IN ('ok', 'error')),
    error TEXT, messages TEXT NOT NULL, not_understood TEXT NOT NULL, created_at TEXT NOT NULL);
CREATE TABLE versions (id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES sessions(id),
    number INTEGER NOT NULL, kind TEXT NOT NULL, sem_xml TEXT NOT NULL, exe_xml TEXT,
    request_id INTEGER REFERENCES requests(id), source INTEGER, prev INTEGER, created_at TEXT NOT NULL,
    UNIQUE (session_id, number));
INSERT INTO meta VALUES ('schema_version', '1');
INSERT INTO sessions VALUES (1, 'old', NULL, NULL, '2026-01-01');
INSERT INTO requests VALUES (1, 1, 0, 'touch it', 'interpreter', NULL, NULL, 'ok', NULL, '[]', '[]', '2026-01-01');
INSERT INTO requests VALUES (2, 1, 1, 'sing', 'interpreter', NULL, NULL, 'error', 'no', '[]', '[]', '2026-01-01');
"""


def test_a_version_1_store_is_migrated_and_stays_readable(tmp_path: Path) -> None:
    from replan.refine.backend import OutcomeKind, Question

    path = tmp_path / "old.db"
    db = sqlite3.connect(path)
    db.executescript(_V1_SCHEMA)
    db.execute("INSERT INTO versions VALUES (1, 1, 0, 'start', ?, NULL, NULL, NULL, NULL, '2026-01-01')",
               (dumps(START.sem),))
    db.execute("INSERT INTO versions VALUES (2, 1, 1, 'refine', ?, NULL, 1, 0, 0, '2026-01-01')",
               (dumps(variant(START.sem)),))
    db.commit()
    db.close()
    with SessionStore(path) as store:
        old = store.requests(1)
        assert [r.kind for r in old] == [OutcomeKind.APPLIED, OutcomeKind.FAILED]
        assert old[0].version == 1 and old[1].question is None and old[1].answers is None
        q = Question("which corner?", ("go",), ("corner",), ("go to the bottom-left corner",))
        asked = replace(failed(store.head(1).sem), request="go to the corner", question=q, error=q.text)
        rq = store.record(1, 1, asked)
        answer = store.record(1, 1, ok(store.head(1).sem, variant(START.sem, "above")), answers=rq.id)
        assert rq.kind is OutcomeKind.QUESTION and rq.question == q and answer.answers == rq.id
    with SessionStore(path) as store:  # reopened: the current schema now
        assert store.request(rq.id).question == q
        assert sqlite3.connect(path).execute("SELECT value FROM meta").fetchone()[0] == str(SCHEMA_VERSION)
