"""The shared algorithm of every chat-model backend: prompt -> answer -> parse -> validate ->
re-ask with the validation error, a bounded number of times (STYLE.md item 10).

Subclasses implement one method, :meth:`ChatBackend.complete` (the model call). The OpenAI
backend calls an HTTP endpoint; the scripted backend replays recorded answers.

In ``edits`` mode the answer may carry the model's assumptions (shown with the result), a
question (the model is not sure: the person is asked, nothing is applied) or an out-of-scope
statement (a refusal when it comes with no edits).

In a conversation the refiner passes the last applied request and its :class:`Focus` (the
backend ``reads_focus``); they go into the prompt. A model that reads the request as a correction
of that last one ("no, I meant slower", "undo that") answers with a revision (edits mode: a
``revision`` object; xml mode: ``<Revision instead="..."/>``), which becomes the proposal's
:class:`Revision`: the refiner undoes the last request and applies the corrected one, exactly as
for the offline interpreter. Everything a model wrote that reaches a
terminal or a page goes through :func:`printable` first: control characters (terminal escape
codes included) are shown as ``\\xNN`` escapes, never sent raw.
"""

from __future__ import annotations

import json
import re
import time
from abc import ABC, abstractmethod
from collections.abc import Sequence
from pathlib import Path
from xml.sax.saxutils import unescape

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.errors import ReplanError

from .backend import (
    MODES,
    BackendError,
    BackendOptions,
    Focus,
    Mode,
    Proposal,
    Question,
    RefineError,
    Refusal,
    Revision,
)
from .edits import EditError, EditList, parse_edits
from .prompt import Prompt, build_prompt
from .validation import CheckedPlan, check_edits_answer, check_xml_answer

DEFAULT_MAX_REASKS = 2
_XML_REVISION = re.compile(r"""<Revision\s+instead\s*=\s*(?:"(?P<dq>[^"]*)"|'(?P<sq>[^']*)')\s*/?>""")
"""The xml-mode answer to a correction: this one element (text around it is ignored, as around a
plan), in an answer that holds no plan."""
_XML_PLAN = re.compile(r"<(?:root|BehaviorTree|Sequence)\b")
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u200e\u200f\u202a-\u202e\u2066-\u2069]")


def printable(text: str) -> str:
    """``text`` safe for a terminal: control and bidi-override characters as visible escapes."""
    return _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}" if ord(m.group()) < 0x100
                        else f"\\u{ord(m.group()):04x}", text)


class ChatBackend(ABC):
    """A backend that asks a chat model; ``max_reasks`` bounds the re-asks after a bad answer and
    ``budget_s`` (None: unbounded) the time of one refinement, all answers together."""

    reads_focus = True
    """The refiner passes the last applied request and its :class:`Focus` (put into the prompt)."""

    def __init__(self, mode: Mode = "xml", max_reasks: int = DEFAULT_MAX_REASKS,
                 budget_s: float | None = None) -> None:
        if mode not in MODES:
            raise BackendError(f"unknown mode '{mode}'; valid modes: {', '.join(MODES)}")
        if not 0 <= max_reasks <= 5:
            raise BackendError(f"max_reasks must be 0..5, got {max_reasks}")
        self.mode: Mode = mode
        self.max_reasks = max_reasks
        self.budget_s = budget_s

    @property
    @abstractmethod
    def name(self) -> str: ...

    @abstractmethod
    def complete(self, prompt: Prompt, deadline: float | None = None) -> str:
        """The model's answer to the conversation, before ``deadline`` (``time.monotonic()``
        seconds; None: none); transport failures raise :class:`RefineError`."""

    def check(self, answer: str, catalog: Catalog, previous: BehaviorTree) -> CheckedPlan:
        if self.mode == "edits":
            parsed = self._edit_list(answer)
            if parsed is not None and parsed.revision is not None and parsed.edits:
                raise EditError("the answer has both edits and a revision: a correction of the last request "
                                'has no edits ({"edits": [], "revision": {...}}), a new change no revision')
            return check_edits_answer(answer, catalog, previous)
        return check_xml_answer(answer, catalog, previous)

    def refine(
        self, sem: BehaviorTree, request: str, catalog: Catalog, history: Sequence[str] = (),
        focus: Focus | None = None, last_request: str | None = None,
    ) -> Proposal:
        """Ask the model; ``last_request`` and ``focus`` (the refiner's: the last applied request
        of the session and the steps of ``sem`` it touched) go into the prompt when given."""
        prompt = build_prompt(sem, request, catalog, self.mode, history, last_request=last_request, focus=focus)
        deadline = None if self.budget_s is None else time.monotonic() + self.budget_s
        raws: list[str] = []
        rejected: list[str] = []
        error = ""
        for attempt in range(1, self.max_reasks + 2):
            if deadline is not None and attempt > 1 and time.monotonic() >= deadline:
                raise RefineError(f"no valid plan from {self.name} within {self.budget_s:g} s "
                                  f"({len(raws)} answers); last problem: {error}", raws)
            try:
                answer = self.complete(prompt, deadline)
            except RefineError as exc:
                before = f"; the answer before was rejected: {error}" if error else ""
                raise RefineError(printable(_one_line(str(exc))) + before, (*raws, *exc.raw_outputs)) from exc
            raws.append(answer)
            early = self._question_or_refusal(answer, sem, raws)
            if early is not None:
                return early
            try:
                checked = self.check(answer, catalog, sem)
            except ReplanError as exc:
                error = printable(_one_line(str(exc)))
                rejected.append(f"answer {attempt} rejected: {error}")
                prompt = prompt.with_reask(answer, error)
                continue
            notes = self._assumptions(answer)
            return Proposal(checked.tree, tuple(raws), tuple(printable(r) for r in checked.repairs),
                            tuple(printable(m) for m in (*rejected, *checked.messages, *notes)))
        raise RefineError(
            f"no valid plan after {len(raws)} answers from {self.name}; last problem: {error}", raws)

    def _edit_list(self, answer: str) -> EditList | None:
        if self.mode != "edits":
            return None
        try:
            return parse_edits(answer)
        except ReplanError:
            return None

    def _question_or_refusal(self, answer: str, sem: BehaviorTree, raws: list[str]) -> Proposal | None:
        """A Proposal that asks, refuses or revises the last request when the model said it is
        unsure, out of scope, or correcting the last request."""
        if self.mode == "xml":
            m = _XML_REVISION.search(answer)
            if m is None or _XML_PLAN.search(answer):
                return None
            return _revision(unescape(m.group("dq") if m.group("dq") is not None else m.group("sq"),
                                      {"&quot;": '"', "&apos;": "'"}), sem, raws)
        parsed = self._edit_list(answer)
        if parsed is None:
            return None
        assumed = tuple(printable(_one_line(a)) for a in parsed.assumptions if a.strip())
        if parsed.revision is not None and not parsed.edits and not (parsed.question and parsed.question.strip()):
            return _revision(parsed.revision.instead, sem, raws, assumed)
        if parsed.question and parsed.question.strip():
            question = Question(printable(_one_line(parsed.question)), understood=assumed,
                                alternatives=tuple(printable(_one_line(a)) for a in parsed.alternatives if a.strip()))
            return Proposal(sem, tuple(raws), question=question)
        if parsed.out_of_scope and parsed.out_of_scope.strip() and not parsed.edits:
            what = printable(_one_line(parsed.out_of_scope))
            return Proposal(sem, tuple(raws), refusal=Refusal(f"out of scope: {what}", out_of_scope=(what,)))
        return None

    def _assumptions(self, answer: str) -> tuple[str, ...]:
        parsed = self._edit_list(answer)
        if parsed is None:
            return ()
        notes = [f"model assumed: {_one_line(a)}" for a in parsed.assumptions if a.strip()]
        if parsed.out_of_scope and parsed.out_of_scope.strip():
            notes.append(f"model: not done, out of scope: {_one_line(parsed.out_of_scope)}")
        return tuple(notes)


def _revision(instead: str, sem: BehaviorTree, raws: list[str], assumed: tuple[str, ...] = ()) -> Proposal:
    """The model read the request as a correction of the last applied one: the refiner undoes that
    and applies ``instead`` (one line, control characters shown escaped)."""
    said = printable(_one_line(instead))
    return Proposal(sem, tuple(raws), messages=tuple(f"model assumed: {a}" for a in assumed),
                    revision=Revision(said))


def _one_line(text: str, limit: int = 600) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


class ScriptedBackend(ChatBackend):
    """Replays recorded answers in order, one per model call; keeps every prompt it received.

    The offline stand-in for a model in tests and demos (like llm's ``MockModel``).
    """

    def __init__(
        self, answers: Sequence[str], mode: Mode = "xml", max_reasks: int = DEFAULT_MAX_REASKS
    ) -> None:
        super().__init__(mode, max_reasks)
        self._answers = list(answers)
        self.prompts: list[Prompt] = []

    @property
    def name(self) -> str:
        return "scripted"

    @property
    def remaining(self) -> int:
        return len(self._answers)

    def complete(self, prompt: Prompt, deadline: float | None = None) -> str:
        self.prompts.append(prompt)
        if not self._answers:
            raise RefineError("the scripted backend has no recorded answer left")
        return self._answers.pop(0)


def scripted_from_options(options: BackendOptions) -> ScriptedBackend:
    """``--backend scripted --backend-option answers=FILE.json`` (a JSON list of answer strings)."""
    path = options.extra.get("answers")
    if not path:
        raise BackendError("the scripted backend needs --backend-option answers=FILE.json")
    try:
        answers = json.loads(Path(path).read_text("utf-8"))
    except (OSError, ValueError) as exc:
        raise BackendError(f"cannot read recorded answers from {path}: {exc}") from exc
    if not isinstance(answers, list) or not all(isinstance(a, str) for a in answers):
        raise BackendError(f"{path} must hold a JSON list of strings")
    text = options.extra.get("max_reasks", str(DEFAULT_MAX_REASKS)).strip()
    if not text.isdigit():
        raise BackendError(f"max_reasks='{text}' is not a whole number 0..5")
    return ScriptedBackend(answers, options.mode, int(text))


__all__ = ["DEFAULT_MAX_REASKS", "ChatBackend", "ScriptedBackend", "printable", "scripted_from_options"]
