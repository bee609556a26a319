"""Refinement from the page: requests (typed or spoken), edits in the pose table, undo, restore, rating.

Every change goes through :class:`replan.refine.refiner.Refiner` (validation, same-task checks,
decoding against the vision plan) and is recorded in the session store, successful or not.
A backend that fails, hangs (past the timeout) or is cancelled from the page leaves the plan as
it was: the backend runs in its own daemon thread, and an answer that comes later is dropped.

Optimistic concurrency: every write names the version it was made on (``base_version``); if the
session has moved on since (another tab, the CLI), nothing is written and the answer is a 409
"changed in another tab, reload". No lock is held while a backend thinks, so any number of
requests wait for slow models in parallel.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from lxml import etree
from pydantic import BaseModel, ConfigDict, Field
from starlette.concurrency import run_in_threadpool

from replan.bt import BehaviorTree, ExecTrajectory, dumps
from replan.bt.safexml import parse_element
from replan.bt.xmlio import main_tree_element
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.pipeline.plan_check import plan_check_for
from replan.refine.backend import Backend, BackendOptions, OutcomeKind, Proposal
from replan.refine.interpreter.backend import revision_of
from replan.refine.records import Version
from replan.refine.refiner import AppliedChange, RefineOutcome, Refiner
from replan.refine.session import SessionError
from replan.semantic import validate_plan

from .config import RefineSettings
from .context import AppContext
from .conversation import CANCELLED_ERROR, CancelledError, TimedOutError, entry, kind_of, run_bounded
from .errors import WebError, stale
from .views import parse_path

MAX_REQUEST_CHARS = 4000
VersionField = Field(default=None, ge=0, le=2**62, description="the version the page showed when the write was made")


class RefineBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    request: str = Field(min_length=1, max_length=MAX_REQUEST_CHARS)
    base_version: int | None = VersionField
    ticket: str | None = Field(default=None, pattern=r"^[A-Za-z0-9_-]{8,64}$")
    answers: int | None = Field(default=None, ge=1, le=2**62,
                                description="the id of the question (a stored request) this request answers")


class WriteBody(BaseModel):
    """Undo, restore: only the version the page showed."""

    model_config = ConfigDict(extra="forbid")
    base_version: int | None = VersionField


class PoseEditBody(BaseModel):
    """One row of the pose table as the user left it."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    path: str = Field(max_length=200)
    index: int = Field(ge=1, le=10_000)
    ip: str = Field(min_length=1, max_length=100)
    vertical: str = Field(min_length=1, max_length=40)
    axis: str = Field(min_length=1, max_length=40)
    angle_deg: float = Field(ge=-360, le=360)
    duration_s: float = Field(gt=0, le=3600)
    base_version: int | None = VersionField


def make_backend(ctx: AppContext, settings: RefineSettings) -> Backend:
    """The backend chosen in the settings. ``openai`` gets the page's base URL, model and timeout
    on top of the usual configuration (file and environment, where the key comes from)."""
    extra: dict[str, str] = {}
    if settings.backend == "openai":
        extra = {"timeout_s": str(settings.timeout_s), "max_retries": "0"}
        if settings.base_url:
            extra["base_url"] = settings.base_url
        if settings.model:
            extra["model"] = settings.model
    return ctx.registry.create(settings.backend, BackendOptions(mode=settings.mode, extra=extra))  # type: ignore[arg-type]


class SessionState(NamedTuple):
    """What a refiner built for one request needs of its session."""

    head: Version
    vision: BehaviorTree | None
    history: list[str]
    last: AppliedChange | None
    """The last request that made a version, as the store keeps it (a correction with the plan
    it undid): the refiner recalls from it what ``replan chat``'s refiner keeps, the steps it
    touched ("make it slower" next) and what "no, I meant ..." corrects."""


def _legacy(change: AppliedChange | None) -> AppliedChange | None:
    """A request stored before the store kept corrections (``applied`` None): read as a plain
    request, as the page did then, unless the interpreter reads it as a correction (whose undone
    plan is not known: its steps are recalled, and a correction of it asks)."""
    if change is None or change.applied is not None or revision_of(change.request, change.request) is not None:
        return change
    return change._replace(applied=change.request)


def _read(ctx: AppContext, session_id: int, base: int | None, answers: int | None = None) -> SessionState:
    with ctx.store() as store:
        head = store.head(session_id)
        last = _legacy(store.last_change(session_id))
        if base is not None and head.number != base:
            raise stale(head.number, base)
        requests = store.requests(session_id)
        if answers is not None:
            asked = next((r for r in requests if r.id == answers), None)
            if asked is None or asked.kind is not OutcomeKind.QUESTION:
                raise WebError(f"request {answers} of session {session_id} is not a question; "
                               "answers must name a request that was answered with a question", status=422,
                               fields={"answers": "not a question of this session"})
        return SessionState(head, store.vision_exe(session_id), [r.text for r in requests], last)


def _record(ctx: AppContext, session_id: int, base: int, outcome: RefineOutcome, mode: str | None,
            answers: int | None) -> dict[str, Any]:
    with ctx.lock(session_id), ctx.store() as store:
        try:
            record = store.record(session_id, base, outcome, mode=mode, answers=answers)
        except SessionError as exc:
            head = store.head(session_id).number
            if head != base:
                raise stale(head, base) from exc
            raise
    shown = entry(record, [])
    return {"ok": outcome.success, "error": outcome.error, "version": record.version,
            "kind": kind_of(record, outcome.changed).value,
            "request_id": record.id, "answers": record.answers, "question": shown["question"],
            "refusal": shown["refusal"]}


async def run_request(ctx: AppContext, session_id: int, request: str, backend: Backend, timeout_s: float,
                      mode: str | None, base: int | None, ticket: str | None = None,
                      answers: int | None = None) -> dict[str, Any]:
    """One request through the refiner, bounded in time, recorded whatever happens; ``answers``:
    the id of the question it answers (an alternative picked, or words typed after a question)."""
    head, vision, history, last = await run_in_threadpool(_read, ctx, session_id, base, answers)
    refiner = Refiner(backend, ctx.catalog, vision_exe=vision,
                      check=plan_check_for(vision, ctx.catalog) if vision is not None else None)
    sem = head.sem
    refiner.recall(last)
    cancel = ctx.cancellations.open(ticket) if ticket else None
    try:
        outcome = await run_bounded(lambda: refiner.refine(sem, request, history), timeout_s, cancel)
    except TimedOutError:
        outcome = RefineOutcome(False, sem, sem, request, backend.name,
                                error=f"the {backend.name} backend gave no answer within {timeout_s:g} s; "
                                      "the plan is unchanged")
    except CancelledError:
        outcome = RefineOutcome(False, sem, sem, request, backend.name, error=CANCELLED_ERROR)
    except Exception as exc:  # a backend bug must not lose the page; the plan stays
        outcome = RefineOutcome(False, sem, sem, request, backend.name,
                                error=f"the {backend.name} backend failed: {type(exc).__name__}: {exc}")
    finally:
        if ticket:
            ctx.cancellations.close(ticket)
    return await run_in_threadpool(_record, ctx, session_id, head.number, outcome, mode, answers)


async def refine(ctx: AppContext, session_id: int, body: RefineBody) -> dict[str, Any]:
    """One request to the configured backend; ``ok`` False with ``error`` leaves the plan as it was."""
    settings = ctx.settings()
    try:
        backend = make_backend(ctx, settings)
    except ReplanError as exc:
        raise WebError(f"cannot use the {settings.backend} backend: {exc}") from exc
    mode = settings.mode if settings.backend != "interpreter" else None
    return await run_request(ctx, session_id, body.request.strip(), backend, settings.timeout_s, mode,
                             body.base_version, body.ticket, body.answers)


# ----------------------------------------------------------------------------- the pose table


@dataclass(frozen=True)
class TableEdit:
    """A backend for one edit made in the pose table: the row's new label and duration are
    written into the XML and go through ``validate_plan`` like any model answer."""

    path: tuple[int, ...]
    index: int
    label: str
    duration_s: float

    @property
    def name(self) -> str:
        return "table"

    def refine(self, sem: BehaviorTree, request: str, catalog: Catalog, history: Sequence[str] = ()) -> Proposal:
        node = sem.node_at(self.path)
        if not isinstance(node, ExecTrajectory) or not 1 <= self.index <= len(node.waypoints):
            raise WebError(f"no target pose {self.index} at node {'.'.join(map(str, self.path)) or 'root'}")
        root = parse_element(dumps(sem))
        el = main_tree_element(root)[0]
        for i in self.path:
            el = [c for c in el if isinstance(c.tag, str)][i]
        el.set(f"target-pose_{self.index}", self.label)
        el.set(f"duration_{self.index}", repr(float(self.duration_s)))
        result = validate_plan(etree.tostring(root, encoding="unicode"), catalog, previous=sem)
        return Proposal(result.tree, repairs=result.repairs, messages=(f"set TP{self.index} in the table",))


FIELD_WORDS = (("interaction point", "ip"), ("vertical", "vertical"), ("axis", "axis"), ("angle", "angle_deg"),
               ("duration", "duration_s"))


def field_of(message: str) -> str:
    """The table column a validation message is about (``row`` when it names none)."""
    low = message.lower()
    return next((f for word, f in FIELD_WORDS if word in low), "row")


async def edit_pose(ctx: AppContext, session_id: int, body: PoseEditBody) -> dict[str, Any]:
    try:
        path = parse_path(body.path)
    except ValueError as exc:
        raise WebError(str(exc), status=422, fields={"path": str(exc)}) from exc
    if not (math.isfinite(body.angle_deg) and math.isfinite(body.duration_s)):  # pydantic refuses them already
        raise WebError("angle and duration must be finite numbers", status=422)
    angle = f"{body.angle_deg:g}"
    label = f"{body.ip}, {body.vertical}, {body.axis} {angle}°"
    edit = TableEdit(path, body.index, label, body.duration_s)
    request = f"table: TP{body.index} = '{label}', {body.duration_s:g} s"
    result = await run_request(ctx, session_id, request, edit, ctx.config.llm_timeout_s, None, body.base_version)
    if not result["ok"]:
        error = str(result["error"])
        raise WebError(f"the edit was not applied: {error}", status=422, fields={field_of(error): error})
    return result


# ----------------------------------------------------------------------------- history


def _check_base(store: Any, session_id: int, base: int | None) -> None:
    head = store.head(session_id).number
    if base is not None and head != base:
        raise stale(head, base)


def undo(ctx: AppContext, session_id: int, base: int | None = None) -> int:
    with ctx.lock(session_id), ctx.store() as store:
        _check_base(store, session_id, base)
        try:
            return store.undo(session_id).number
        except SessionError as exc:
            raise WebError(str(exc), status=409) from exc


def restore(ctx: AppContext, session_id: int, number: int, base: int | None = None) -> int:
    with ctx.lock(session_id), ctx.store() as store:
        _check_base(store, session_id, base)
        try:
            return store.restore(session_id, number).number
        except SessionError as exc:
            raise WebError(str(exc), status=404) from exc


def rate(ctx: AppContext, session_id: int, number: int, rating: str) -> None:
    """Rate the adaptation that made version ``number`` (it must be the head: what the user sees)."""
    with ctx.lock(session_id), ctx.store() as store:
        head = store.head(session_id)
        if number != head.number:
            raise stale(head.number, number)
        if head.request_id is None:
            raise WebError(f"version {number} was not made by a request ({head.kind}); nothing to rate",
                           status=409)
        try:
            store.rate(session_id, rating)
        except SessionError as exc:
            raise WebError(str(exc)) from exc
