"""Refinement from the page: requests (typed or spoken), edits in the pose table, undo, restore, rating.

Every change goes through :class:`replan.refine.refiner.Refiner` (validation, same-task checks,
decoding against the vision plan) and is recorded in the session store, successful or not.
A backend that fails or hangs (past the timeout) leaves the plan as it was: the backend runs in
a daemon thread, and an answer that comes after the timeout is dropped, never stored.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

from lxml import etree
from pydantic import BaseModel, ConfigDict, Field

from replan.bt import BehaviorTree, ExecTrajectory, dumps
from replan.bt.safexml import parse_element
from replan.bt.xmlio import main_tree_element
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.refine.backend import Backend, BackendOptions, Proposal
from replan.refine.refiner import RefineOutcome, Refiner
from replan.refine.session import SessionError
from replan.semantic import validate_plan

from .config import RefineSettings
from .context import AppContext
from .errors import WebError
from .views import parse_path

T = TypeVar("T")
MAX_REQUEST_CHARS = 4000


class RefineBody(BaseModel):
    model_config = ConfigDict(extra="forbid")
    request: str = Field(min_length=1, max_length=MAX_REQUEST_CHARS)


class PoseEditBody(BaseModel):
    """One row of the pose table as the user left it."""

    model_config = ConfigDict(extra="forbid")
    path: str = Field(max_length=200)
    index: int = Field(ge=1, le=10_000)
    ip: str = Field(min_length=1, max_length=100)
    vertical: str = Field(min_length=1, max_length=40)
    axis: str = Field(min_length=1, max_length=40)
    angle_deg: float = Field(ge=-100_000, le=100_000)
    duration_s: float = Field(gt=0, le=3600)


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


def call_with_timeout(fn: Callable[[], T], timeout_s: float) -> T:
    """``fn()`` in a daemon thread; :class:`TimeoutError` if it has not returned in time."""
    box: dict[str, Any] = {}
    done = threading.Event()

    def run() -> None:
        try:
            box["value"] = fn()
        except BaseException as exc:  # handed to the caller's thread below
            box["error"] = exc
        finally:
            done.set()

    threading.Thread(target=run, name="replan-refine", daemon=True).start()
    if not done.wait(timeout_s):
        raise TimeoutError
    if "error" in box:
        raise box["error"]
    return box["value"]  # type: ignore[no-any-return]


def _run(ctx: AppContext, session_id: int, request: str, backend: Backend, timeout_s: float,
         mode: str | None) -> dict[str, Any]:
    with ctx.lock(session_id):
        with ctx.store() as store:
            head = store.head(session_id)
            vision = store.vision_exe(session_id)
            history = [r.text for r in store.requests(session_id)]
        refiner = Refiner(backend, ctx.catalog, vision_exe=vision)
        sem = head.sem
        try:
            outcome = call_with_timeout(lambda: refiner.refine(sem, request, history), timeout_s)
        except TimeoutError:
            outcome = RefineOutcome(False, sem, sem, request, backend.name,
                                    error=f"the {backend.name} backend gave no answer within {timeout_s:g} s; "
                                          "the plan is unchanged")
        except Exception as exc:  # a backend bug must not lose the page; the plan stays
            outcome = RefineOutcome(False, sem, sem, request, backend.name,
                                    error=f"the {backend.name} backend failed: {type(exc).__name__}: {exc}")
        with ctx.store() as store:
            record = store.record(session_id, head.number, outcome, mode=mode)
    return {"ok": outcome.success, "error": outcome.error, "version": record.version}


def refine(ctx: AppContext, session_id: int, request: str) -> dict[str, Any]:
    """One request to the configured backend; ``ok`` False with ``error`` leaves the plan as it was."""
    settings = ctx.settings()
    try:
        backend = make_backend(ctx, settings)
    except ReplanError as exc:
        raise WebError(f"cannot use the {settings.backend} backend: {exc}") from exc
    mode = settings.mode if settings.backend != "interpreter" else None
    return _run(ctx, session_id, request.strip(), backend, settings.timeout_s, mode)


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


def edit_pose(ctx: AppContext, session_id: int, body: PoseEditBody) -> dict[str, Any]:
    try:
        path = parse_path(body.path)
    except ValueError as exc:
        raise WebError(str(exc)) from exc
    angle = f"{body.angle_deg:g}"
    label = f"{body.ip}, {body.vertical}, {body.axis} {angle}°"
    edit = TableEdit(path, body.index, label, body.duration_s)
    request = f"table: TP{body.index} = '{label}', {body.duration_s:g} s"
    return _run(ctx, session_id, request, edit, ctx.config.llm_timeout_s, None)


# ----------------------------------------------------------------------------- history


def undo(ctx: AppContext, session_id: int) -> int:
    with ctx.lock(session_id), ctx.store() as store:
        try:
            return store.undo(session_id).number
        except SessionError as exc:
            raise WebError(str(exc), status=409) from exc


def restore(ctx: AppContext, session_id: int, number: int) -> int:
    with ctx.lock(session_id), ctx.store() as store:
        try:
            return store.restore(session_id, number).number
        except SessionError as exc:
            raise WebError(str(exc), status=404) from exc


def rate(ctx: AppContext, session_id: int, number: int, rating: str) -> None:
    """Rate the adaptation that made version ``number`` (it must be the head: what the user sees)."""
    with ctx.lock(session_id), ctx.store() as store:
        head = store.head(session_id)
        if number != head.number:
            raise WebError(f"only the current version ({head.number}) can be rated", status=409)
        if head.request_id is None:
            raise WebError(f"version {number} was not made by a request ({head.kind}); nothing to rate",
                           status=409)
        try:
            store.rate(session_id, rating)
        except SessionError as exc:
            raise WebError(str(exc)) from exc
