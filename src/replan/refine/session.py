"""The session store: every version, request, raw model output, repair and rating, in SQLite.

Versions are numbered 0 (the start plan), 1, 2, ... per session and never change or disappear.
Undo adds a NEW head that copies the version before the current one (SemBT_{j-1}); restore adds a
new head copying any version. Each version remembers its logical predecessor, so undo after undo
keeps walking back. The database runs in WAL mode and every write is one ``BEGIN IMMEDIATE``
transaction: a process killed in the middle of a refinement leaves the store exactly as it was
after the last completed one (the request, its raw outputs, its repairs and its version are
written together or not at all).

A correction ("no, I meant slower") is recorded as one: which request it corrected (``revises``),
what was applied in the end (``applied``: the corrected request) and the version it was applied
to (``applied_to``: the plan before the corrected request). :meth:`SessionStore.last_change`
gives that back, so a refiner built afresh for every request (the web page) recalls the state
the session's own refiner has in ``replan chat``, and a second correction in a row corrects the
corrected request, not the first correction. Undo is not affected: a correction's version still
goes back to the version it was made on.
"""

from __future__ import annotations

import json
import os
import sqlite3
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, Literal

from replan.bt import BehaviorTree, dumps, loads
from replan.errors import ReplanError

from .backend import OutcomeKind, Question, Refusal
from .records import RequestRecord, SessionInfo, Version
from .refiner import AppliedChange, RefineOutcome, applied_change

SCHEMA_VERSION = 3
"""2: requests keep what they led to (kind), the question or refusal shown, and which question a
request answers. 3: an applied request keeps what was applied in the end and the version it was
applied to, and a correction the request it corrected. An older store is migrated in place when
opened (version-1 rows: applied or failed; rows written before 3: not known to be corrections)."""
Rating = Literal["satisfied", "partly", "not"]
RATINGS: tuple[Rating, ...] = ("satisfied", "partly", "not")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS sessions (
    id INTEGER PRIMARY KEY, name TEXT NOT NULL, source TEXT, vision_exe TEXT,
    created_at TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS requests (
    id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES sessions(id),
    base_version INTEGER NOT NULL, text TEXT NOT NULL, backend TEXT NOT NULL, mode TEXT,
    guidelines_version INTEGER, status TEXT NOT NULL CHECK (status IN ('ok', 'error')),
    error TEXT, messages TEXT NOT NULL, not_understood TEXT NOT NULL, created_at TEXT NOT NULL,
    kind TEXT, question TEXT, refusal TEXT, answers INTEGER REFERENCES requests(id),
    applied TEXT, applied_to INTEGER, revises INTEGER REFERENCES requests(id));
CREATE TABLE IF NOT EXISTS raw_outputs (
    id INTEGER PRIMARY KEY, request_id INTEGER NOT NULL REFERENCES requests(id),
    attempt INTEGER NOT NULL, text TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS repairs (
    id INTEGER PRIMARY KEY, request_id INTEGER NOT NULL REFERENCES requests(id),
    position INTEGER NOT NULL, text TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS versions (
    id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES sessions(id),
    number INTEGER NOT NULL, kind TEXT NOT NULL CHECK (kind IN ('start', 'refine', 'undo', 'restore')),
    sem_xml TEXT NOT NULL, exe_xml TEXT, request_id INTEGER REFERENCES requests(id),
    source INTEGER, prev INTEGER, created_at TEXT NOT NULL, UNIQUE (session_id, number));
CREATE TABLE IF NOT EXISTS ratings (
    id INTEGER PRIMARY KEY, session_id INTEGER NOT NULL REFERENCES sessions(id),
    request_id INTEGER REFERENCES requests(id), version INTEGER,
    rating TEXT NOT NULL CHECK (rating IN ('satisfied', 'partly', 'not')), note TEXT NOT NULL,
    created_at TEXT NOT NULL);
"""


class SessionError(ReplanError):
    """A session, version or request that does not exist, or an operation that cannot apply."""


def default_store_path(env: dict[str, str] | None = None) -> Path:
    """``$REPLAN_SESSION_DB``, else ``$XDG_DATA_HOME/replan/sessions.db`` (``~/.local/share``)."""
    env = dict(os.environ) if env is None else env
    if env.get("REPLAN_SESSION_DB"):
        return Path(env["REPLAN_SESSION_DB"])
    base = env.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "replan" / "sessions.db"


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="microseconds")


class SessionStore:
    """One SQLite file holding any number of sessions. Use as a context manager or ``close()``."""

    def __init__(self, path: str | Path, clock: Callable[[], str] = _now) -> None:
        self.path = Path(path)
        self._clock = clock
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(str(self.path), isolation_level=None, timeout=10.0)
            self._db.row_factory = sqlite3.Row
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.execute("PRAGMA foreign_keys=ON")
            with self._tx():
                self._refuse_foreign()
                for stmt in _SCHEMA.split(";"):
                    if stmt.strip():
                        self._db.execute(stmt)
                row = self._db.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
                if row is None:
                    self._db.execute("INSERT INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
                else:
                    _migrate(self._db, row[0], self.path)
        except sqlite3.DatabaseError as exc:
            raise SessionError(f"cannot open the session store {self.path}: {exc}") from exc

    def _refuse_foreign(self) -> None:
        """Refuse a database that another program (or another schema) owns: never write into it."""
        tables = {str(r[0]) for r in self._db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        if not tables:
            return
        version = None
        if "meta" in tables:
            try:
                row = self._db.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
            except sqlite3.DatabaseError:
                row = None
            version = None if row is None else row[0]
        if version is None:
            shown = ", ".join(sorted(tables)[:5])
            raise SessionError(f"{self.path} is not a replan session store (it holds the table(s) {shown})")

    def close(self) -> None:
        self._db.close()

    def __enter__(self) -> SessionStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    @contextmanager
    def _tx(self) -> Iterator[sqlite3.Connection]:
        self._db.execute("BEGIN IMMEDIATE")
        try:
            yield self._db
        except BaseException:
            self._db.execute("ROLLBACK")
            raise
        self._db.execute("COMMIT")

    # ------------------------------------------------------------------------- writing

    def create_session(self, name: str, sem: BehaviorTree, *, exe: BehaviorTree | None = None,
                       vision_exe: BehaviorTree | None = None, source: str | None = None) -> int:
        """A new session whose version 0 is ``sem`` (and its exeBT, when known)."""
        now = self._clock()
        with self._tx() as db:
            vision = None if vision_exe is None else dumps(vision_exe)
            cur = db.execute("INSERT INTO sessions (name, source, vision_exe, created_at) "
                             "VALUES (?, ?, ?, ?)", (name, source, vision, now))
            sid = int(cur.lastrowid or 0)
            self._add_version(sid, 0, "start", sem, exe, None, None, None, now)
        return sid

    def record(self, session_id: int, base_version: int, outcome: RefineOutcome, *,
               mode: str | None = None, guidelines_version: int | None = None,
               answers: int | None = None) -> RequestRecord:
        """Store one refinement: the request and what came back, plus a new version on success.

        ``base_version`` must still be the head (another process may have moved it on);
        ``answers``: the id of the question (a stored request) this request answers."""
        now = self._clock()
        with self._tx() as db:
            head = self._head_number(session_id)
            if head != base_version:
                raise SessionError(f"session {session_id} moved on to version {head} "
                                   f"while refining version {base_version}; nothing stored")
            cur = db.execute(
                "INSERT INTO requests (session_id, base_version, text, backend, mode, guidelines_version, "
                "status, error, messages, not_understood, created_at, kind, question, refusal, answers, applied, "
                "applied_to, revises) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (session_id, base_version, outcome.request, outcome.backend, mode, guidelines_version,
                 "ok" if outcome.success else "error", outcome.error, json.dumps(list(outcome.messages)),
                 json.dumps(list(outcome.not_understood)), now, outcome.kind.value,
                 _to_json(outcome.question), _to_json(outcome.refusal), answers,
                 *self._correction(session_id, base_version, outcome)))
            rid = int(cur.lastrowid or 0)
            db.executemany("INSERT INTO raw_outputs (request_id, attempt, text) VALUES (?, ?, ?)",
                           [(rid, k, t) for k, t in enumerate(outcome.raw_outputs, start=1)])
            db.executemany("INSERT INTO repairs (request_id, position, text) VALUES (?, ?, ?)",
                           [(rid, k, t) for k, t in enumerate(outcome.repairs, start=1)])
            if outcome.success:
                self._add_version(session_id, head + 1, "refine", outcome.tree, outcome.exe, rid,
                                  base_version, base_version, now)
        return self.request(rid)

    def _correction(self, session_id: int, base_version: int,
                    outcome: RefineOutcome) -> tuple[str | None, int | None, int | None]:
        """``applied``, ``applied_to`` and ``revises`` of a request (None for one not applied).

        A correction revises the request of the last version a request made (the one
        :meth:`last_change` gives back) and was applied to the plan before that request: the
        version holding the plan the refiner undid (``outcome.undone``), that request's own
        ``applied_to`` first. None there when no version holds it (a refiner that was not fed
        from this store): that correction cannot be corrected again (a correction then asks)."""
        if not outcome.success:
            return None, None, None
        change = applied_change(outcome)
        if outcome.undone is None:
            return change.applied, base_version, None
        last = self._last_refine(session_id)
        if last is None or last["request_id"] is None:
            return change.applied, self._holding(session_id, change.base, None), None
        revised = self._db.execute("SELECT applied, applied_to FROM requests WHERE id = ?",
                                   (last["request_id"],)).fetchone()
        expected = last["source"] if revised["applied"] is None else revised["applied_to"]
        return change.applied, self._holding(session_id, change.base, expected), int(last["request_id"])

    def _holding(self, session_id: int, plan: BehaviorTree, expected: int | None) -> int | None:
        """The number of a version whose plan is ``plan``: ``expected`` when it does, else the newest."""
        if expected is not None and loads(self._version_row(session_id, int(expected))["sem_xml"]) == plan:
            return int(expected)
        rows = self._db.execute("SELECT number, sem_xml FROM versions WHERE session_id = ? ORDER BY number DESC",
                                (session_id,))
        return next((int(r["number"]) for r in rows if loads(r["sem_xml"]) == plan), None)

    def _last_refine(self, session_id: int) -> sqlite3.Row | None:
        """The newest version a request made (kind refine), or None."""
        return self._db.execute(  # type: ignore[no-any-return]
            "SELECT * FROM versions WHERE session_id = ? AND kind = 'refine' ORDER BY number DESC LIMIT 1",
            (session_id,)).fetchone()

    def undo(self, session_id: int) -> Version:
        """A new head equal to the version before the current one."""
        with self._tx():
            head = self._version_row(session_id, self._head_number(session_id))
            if head["prev"] is None:
                raise SessionError(f"nothing to undo in session {session_id}: the head is the start plan")
            return self._copy(session_id, int(head["prev"]), "undo")

    def restore(self, session_id: int, number: int) -> Version:
        """A new head equal to version ``number``."""
        with self._tx():
            return self._copy(session_id, number, "restore")

    def rate(self, session_id: int, rating: str, *, request_id: int | None = None, note: str = "") -> None:
        """A person's rating of an adaptation (default: the request that made the head)."""
        if rating not in RATINGS:
            raise SessionError(f"unknown rating '{rating}'; valid: {', '.join(RATINGS)}")
        with self._tx() as db:
            head = self._version_row(session_id, self._head_number(session_id))
            rid = request_id if request_id is not None else head["request_id"]
            db.execute("INSERT INTO ratings (session_id, request_id, version, rating, note, created_at) "
                       "VALUES (?, ?, ?, ?, ?, ?)",
                       (session_id, rid, head["number"], rating, note, self._clock()))

    def _copy(self, session_id: int, number: int, kind: str) -> Version:
        src = self._version_row(session_id, number)
        new = self._head_number(session_id) + 1
        self._db.execute(
            "INSERT INTO versions (session_id, number, kind, sem_xml, exe_xml, request_id, source, prev, "
            "created_at) VALUES (?, ?, ?, ?, ?, NULL, ?, ?, ?)",
            (session_id, new, kind, src["sem_xml"], src["exe_xml"], number, src["prev"], self._clock()))
        return _version(self._version_row(session_id, new))

    def _add_version(self, sid: int, number: int, kind: str, sem: BehaviorTree, exe: BehaviorTree | None,
                     rid: int | None, source: int | None, prev: int | None, now: str) -> None:
        self._db.execute(
            "INSERT INTO versions (session_id, number, kind, sem_xml, exe_xml, request_id, source, prev, "
            "created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (sid, number, kind, dumps(sem), None if exe is None else dumps(exe), rid, source, prev, now))

    # ------------------------------------------------------------------------- reading

    def _head_number(self, session_id: int) -> int:
        _check_number(session_id, "session")
        row = self._db.execute("SELECT MAX(number) FROM versions WHERE session_id = ?",
                               (session_id,)).fetchone()
        if row is None or row[0] is None:
            raise SessionError(f"no session {session_id}; list them with 'replan session list'")
        return int(row[0])

    def _version_row(self, session_id: int, number: int) -> sqlite3.Row:
        _check_number(session_id, "session")
        _check_number(number, "version")
        row = self._db.execute("SELECT * FROM versions WHERE session_id = ? AND number = ?",
                               (session_id, number)).fetchone()
        if row is None:
            head = self._head_number(session_id)
            raise SessionError(f"session {session_id} has no version {number}; versions: 0..{head}")
        return row  # type: ignore[no-any-return]

    def head(self, session_id: int) -> Version:
        return _version(self._version_row(session_id, self._head_number(session_id)))

    def version(self, session_id: int, number: int) -> Version:
        return _version(self._version_row(session_id, number))

    def versions(self, session_id: int) -> list[Version]:
        self._head_number(session_id)
        rows = self._db.execute("SELECT * FROM versions WHERE session_id = ? ORDER BY number", (session_id,))
        return [_version(r) for r in rows]

    def last_change(self, session_id: int) -> AppliedChange | None:
        """The last request of the session that made a version (whatever came after it: an undo,
        a restore, a question), as :meth:`Refiner.recall <replan.refine.refiner.Refiner.recall>`
        takes it; None when no request made one, or for a correction whose undone plan no version
        holds. The refiner uses it only while the plan it made is the plan being refined (as the
        session's own refiner does in ``replan chat``). A request written before schema 3 comes
        back with ``applied`` None (it is not known whether it was a correction)."""
        self._head_number(session_id)
        last = self._last_refine(session_id)
        if last is None or last["request_id"] is None:
            return None
        req = self._db.execute("SELECT text, applied, applied_to FROM requests WHERE id = ?",
                               (last["request_id"],)).fetchone()
        base = last["source"] if req["applied"] is None else req["applied_to"]
        if base is None:
            return None
        return AppliedChange(self.version(session_id, int(base)).sem, loads(last["sem_xml"]), req["text"],
                             req["applied"])

    def vision_exe(self, session_id: int) -> BehaviorTree | None:
        _check_number(session_id, "session")
        row = self._db.execute("SELECT vision_exe FROM sessions WHERE id = ?", (session_id,)).fetchone()
        if row is None:
            raise SessionError(f"no session {session_id}; list them with 'replan session list'")
        return None if row[0] is None else loads(row[0])

    def request(self, request_id: int) -> RequestRecord:
        _check_number(request_id, "request")
        row = self._db.execute("SELECT * FROM requests WHERE id = ?", (request_id,)).fetchone()
        if row is None:
            raise SessionError(f"no request {request_id}")
        raws = [r[0] for r in self._db.execute(
            "SELECT text FROM raw_outputs WHERE request_id = ? ORDER BY attempt", (request_id,))]
        fixes = [r[0] for r in self._db.execute(
            "SELECT text FROM repairs WHERE request_id = ? ORDER BY position", (request_id,))]
        made = self._db.execute("SELECT number FROM versions WHERE request_id = ?", (request_id,)).fetchone()
        ratings = [r[0] for r in self._db.execute(
            "SELECT rating FROM ratings WHERE request_id = ? ORDER BY id", (request_id,))]
        return RequestRecord(
            id=row["id"], session_id=row["session_id"], base_version=row["base_version"], text=row["text"],
            backend=row["backend"], mode=row["mode"], guidelines_version=row["guidelines_version"],
            status=row["status"], error=row["error"], messages=tuple(json.loads(row["messages"])),
            not_understood=tuple(json.loads(row["not_understood"])), raw_outputs=tuple(raws),
            repairs=tuple(fixes), version=None if made is None else int(made[0]), ratings=tuple(ratings),
            created_at=row["created_at"], kind=_kind(row), question=_question(row["question"]),
            refusal=_refusal(row["refusal"]), answers=row["answers"], applied=row["applied"],
            applied_to=row["applied_to"], revises=row["revises"])

    def requests(self, session_id: int) -> list[RequestRecord]:
        self._head_number(session_id)
        ids = [r[0] for r in self._db.execute("SELECT id FROM requests WHERE session_id = ? ORDER BY id",
                                              (session_id,))]
        return [self.request(i) for i in ids]

    def sessions(self) -> list[SessionInfo]:
        rows = self._db.execute(
            "SELECT s.id, s.name, s.source, s.created_at, MAX(v.number) AS head, COUNT(v.id) AS n, "
            "(SELECT COUNT(*) FROM requests r WHERE r.session_id = s.id) AS nreq "
            "FROM sessions s JOIN versions v ON v.session_id = s.id GROUP BY s.id ORDER BY s.id")
        return [SessionInfo(r["id"], r["name"], r["source"], r["created_at"], r["head"], r["n"], r["nreq"])
                for r in rows]

    def export(self, session_id: int) -> dict[str, Any]:
        """Everything about one session as JSON-ready data."""
        info = next((s for s in self.sessions() if s.id == session_id), None)
        if info is None:
            raise SessionError(f"no session {session_id}; list them with 'replan session list'")
        vision = self.vision_exe(session_id)
        return {
            "session": info.as_dict(),
            "vision_exe": None if vision is None else dumps(vision),
            "versions": [v.as_dict() for v in self.versions(session_id)],
            "requests": [r.as_dict() for r in self.requests(session_id)],
        }


_SQL_INT_MAX = 2**63 - 1


def _check_number(value: int, what: str) -> None:
    """A session, version or request number SQLite can hold (others exist nowhere)."""
    if not 0 <= int(value) <= _SQL_INT_MAX:
        raise SessionError(f"no {what} {value}: {what} numbers lie between 0 and {_SQL_INT_MAX}")


def _add_request_columns(db: sqlite3.Connection, columns: tuple[tuple[str, str], ...]) -> None:
    have = {r[1] for r in db.execute("PRAGMA table_info(requests)")}
    for column, decl in columns:
        if column not in have:
            db.execute(f"ALTER TABLE requests ADD COLUMN {column} {decl}")


def _migrate_1_to_2(db: sqlite3.Connection) -> None:
    """Version 1 -> 2: the request columns of questions and refusals (old rows keep NULL there)."""
    _add_request_columns(db, (("kind", "TEXT"), ("question", "TEXT"), ("refusal", "TEXT"),
                              ("answers", "INTEGER REFERENCES requests(id)")))


def _migrate_2_to_3(db: sqlite3.Connection) -> None:
    """Version 2 -> 3: what an applied request applied, to which version, and what a correction
    corrected. Old rows keep NULL there: not known to be corrections (the store did not say)."""
    _add_request_columns(db, (("applied", "TEXT"), ("applied_to", "INTEGER"),
                              ("revises", "INTEGER REFERENCES requests(id)")))


_MIGRATIONS = (_migrate_1_to_2, _migrate_2_to_3)
"""``_MIGRATIONS[k]`` takes a store of schema k + 1 to schema k + 2."""


def _migrate(db: sqlite3.Connection, stored: object, path: Path) -> None:
    """Bring a store of an older schema to :data:`SCHEMA_VERSION` (inside the opening transaction)."""
    text = str(stored)
    found = int(text) if text.isdigit() else None
    if found is None or not 1 <= found <= SCHEMA_VERSION:
        raise SessionError(f"{path}: session schema {text}, this replan reads 1..{SCHEMA_VERSION}")
    if found == SCHEMA_VERSION:
        return
    for step in _MIGRATIONS[found - 1:]:
        step(db)
    db.execute("UPDATE meta SET value = ? WHERE key = 'schema_version'", (str(SCHEMA_VERSION),))


def _to_json(value: Question | Refusal | None) -> str | None:
    if value is None:
        return None
    return json.dumps({k: list(v) if isinstance(v, tuple) else v for k, v in value.__dict__.items()})


def _kind(row: sqlite3.Row) -> OutcomeKind:
    if row["kind"]:
        return OutcomeKind(row["kind"])
    return OutcomeKind.APPLIED if row["status"] == "ok" else OutcomeKind.FAILED  # a version-1 row


def _question(text: str | None) -> Question | None:
    if text is None:
        return None
    d = json.loads(text)
    return Question(d["text"], tuple(d.get("understood", ())), tuple(d.get("not_understood", ())),
                    tuple(d.get("alternatives", ())))


def _refusal(text: str | None) -> Refusal | None:
    if text is None:
        return None
    d = json.loads(text)
    return Refusal(d["text"], tuple(d.get("out_of_scope", ())), tuple(d.get("can_do", ())))


def _version(row: sqlite3.Row) -> Version:
    return Version(session_id=row["session_id"], number=row["number"], kind=row["kind"],
                   sem_xml=row["sem_xml"], exe_xml=row["exe_xml"], request_id=row["request_id"],
                   source=row["source"], prev=row["prev"], created_at=row["created_at"])


__all__ = ["RATINGS", "SCHEMA_VERSION", "Rating", "SessionError", "SessionStore", "default_store_path"]
