"""The rows of the session store as immutable records (read side of ``session.py``)."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

from replan.bt import BehaviorTree, loads

from .backend import OutcomeKind, Question, Refusal


@dataclass(frozen=True)
class Version:
    """One plan version. ``kind``: start, refine, undo or restore. ``source``: the version it was
    refined from (refine) or copies (undo, restore); ``prev``: the version an undo goes back to."""

    session_id: int
    number: int
    kind: str
    sem_xml: str
    exe_xml: str | None
    request_id: int | None
    source: int | None
    prev: int | None
    created_at: str

    @property
    def sem(self) -> BehaviorTree:
        return loads(self.sem_xml)

    @property
    def exe(self) -> BehaviorTree | None:
        return None if self.exe_xml is None else loads(self.exe_xml)

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class RequestRecord:
    """One request and everything that came back; ``version`` is the version it made (or None).

    ``kind`` is what the request led to (applied, question, refused, failed); ``question`` and
    ``refusal`` what the person was told; ``answers`` the id of the question this request answers
    (None when it was not an answer). For an applied request, ``applied`` is what was applied in
    the end (the words themselves, or for a correction the corrected request, "" for an undo
    alone) and ``applied_to`` the version it was applied to (for a correction: the plan before the
    request it corrected, ``revises``); None for a request not applied or stored before schema 3."""

    id: int
    session_id: int
    base_version: int
    text: str
    backend: str
    mode: str | None
    guidelines_version: int | None
    status: str
    error: str | None
    messages: tuple[str, ...]
    not_understood: tuple[str, ...]
    raw_outputs: tuple[str, ...]
    repairs: tuple[str, ...]
    version: int | None
    ratings: tuple[str, ...]
    created_at: str
    kind: OutcomeKind = OutcomeKind.FAILED
    question: Question | None = None
    refusal: Refusal | None = None
    answers: int | None = None
    applied: str | None = None
    applied_to: int | None = None
    revises: int | None = None

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        for k in ("messages", "not_understood", "raw_outputs", "repairs", "ratings"):
            d[k] = list(d[k])
        d["kind"] = self.kind.value
        for k in ("question", "refusal"):
            if d[k] is not None:
                d[k] = {key: list(v) if isinstance(v, tuple) else v for key, v in d[k].items()}
        return d


@dataclass(frozen=True)
class SessionInfo:
    id: int
    name: str
    source: str | None
    created_at: str
    head: int
    versions: int
    requests: int

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


__all__ = ["RequestRecord", "SessionInfo", "Version"]
