"""The shared algorithm of every chat-model backend: prompt -> answer -> parse -> validate ->
re-ask with the validation error, a bounded number of times (STYLE.md item 10).

Subclasses implement one method, :meth:`ChatBackend.complete` (the model call). The OpenAI
backend calls an HTTP endpoint; the scripted backend replays recorded answers.
"""

from __future__ import annotations

import json
from abc import ABC, abstractmethod
from collections.abc import Sequence
from pathlib import Path

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.errors import ReplanError

from .backend import MODES, BackendError, BackendOptions, Mode, Proposal, RefineError
from .prompt import Prompt, build_prompt
from .validation import CheckedPlan, check_edits_answer, check_xml_answer

DEFAULT_MAX_REASKS = 2


class ChatBackend(ABC):
    """A backend that asks a chat model; ``max_reasks`` bounds the re-asks after a bad answer."""

    def __init__(self, mode: Mode = "xml", max_reasks: int = DEFAULT_MAX_REASKS) -> None:
        if mode not in MODES:
            raise BackendError(f"unknown mode '{mode}'; valid modes: {', '.join(MODES)}")
        if not 0 <= max_reasks <= 5:
            raise BackendError(f"max_reasks must be 0..5, got {max_reasks}")
        self.mode: Mode = mode
        self.max_reasks = max_reasks

    @property
    @abstractmethod
    def name(self) -> str: ...

    @abstractmethod
    def complete(self, prompt: Prompt) -> str:
        """The model's answer to the conversation; transport failures raise :class:`RefineError`."""

    def check(self, answer: str, catalog: Catalog, previous: BehaviorTree) -> CheckedPlan:
        if self.mode == "edits":
            return check_edits_answer(answer, catalog, previous)
        return check_xml_answer(answer, catalog, previous)

    def refine(
        self, sem: BehaviorTree, request: str, catalog: Catalog, history: Sequence[str] = ()
    ) -> Proposal:
        prompt = build_prompt(sem, request, catalog, self.mode, history)
        raws: list[str] = []
        rejected: list[str] = []
        error = ""
        for attempt in range(1, self.max_reasks + 2):
            try:
                answer = self.complete(prompt)
            except RefineError as exc:
                raise RefineError(str(exc), (*raws, *exc.raw_outputs)) from exc
            raws.append(answer)
            try:
                checked = self.check(answer, catalog, sem)
            except ReplanError as exc:
                error = _one_line(str(exc))
                rejected.append(f"answer {attempt} rejected: {error}")
                prompt = prompt.with_reask(answer, error)
                continue
            return Proposal(checked.tree, tuple(raws), checked.repairs, (*rejected, *checked.messages))
        raise RefineError(
            f"no valid plan after {len(raws)} answers from {self.name}; last problem: {error}", raws)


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

    def complete(self, prompt: Prompt) -> str:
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
    reasks = int(options.extra.get("max_reasks", DEFAULT_MAX_REASKS))
    return ScriptedBackend(answers, options.mode, reasks)


__all__ = ["DEFAULT_MAX_REASKS", "ChatBackend", "ScriptedBackend", "scripted_from_options"]
