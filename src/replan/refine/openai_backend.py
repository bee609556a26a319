"""The ``openai`` backend: any OpenAI-compatible chat endpoint through the official SDK.

OpenAI itself, Ollama, vLLM, llama.cpp's server and LM Studio all speak this protocol. In
``edits`` mode the answer format is asked for with structured outputs (``response_format`` of type
``json_schema``); a server that refuses it is asked again in JSON mode (``json_object``), then with
no format at all, and the backend remembers what worked. Transport failures (timeouts, refused
connections, HTTP 408/409/429/5xx) are retried a bounded number of times with exponential backoff;
the SDK's own retries are off so that the policy is this module's, and visible. The API key is
scrubbed from every message this backend produces.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import openai

from .backend import Mode, RefineError
from .chat_backend import ChatBackend
from .llm_config import LLMConfig
from .prompt import Prompt

FORMATS = ("json_schema", "json_object", "none")
RETRYABLE_STATUS = frozenset({408, 409, 429, 500, 502, 503, 504})


class _FormatRefusedError(Exception):
    """The server rejected the requested response_format."""


class OpenAIBackend(ChatBackend):
    """Chat completions against ``config.base_url`` with ``config.model``."""

    def __init__(
        self, config: LLMConfig, mode: Mode = "xml", sleep: Callable[[float], None] = time.sleep
    ) -> None:
        super().__init__(mode, config.max_reasks)
        self.config = config
        self._sleep = sleep
        self._client: openai.OpenAI | None = None
        self._format = FORMATS.index("json_schema" if config.structured_outputs else "json_object")
        self.calls = 0
        """HTTP requests sent so far (retries and format fallbacks included)."""

    @property
    def name(self) -> str:
        return f"openai:{self.config.model}"

    @property
    def response_format(self) -> str:
        """The answer format this backend asks for now (``none`` in xml mode)."""
        return FORMATS[self._format] if self.mode == "edits" else "none"

    def client(self) -> openai.OpenAI:
        if self._client is None:
            self._client = openai.OpenAI(
                api_key=self.config.key_or_placeholder(), base_url=self.config.base_url,
                timeout=self.config.timeout_s, max_retries=0)
        return self._client

    def complete(self, prompt: Prompt) -> str:
        while True:
            fmt = self.response_format
            try:
                return self._with_retries(prompt, fmt)
            except _FormatRefusedError:
                self._format += 1  # json_schema -> json_object -> none; "none" never raises this

    def _request_format(self, fmt: str) -> dict[str, Any] | None:
        if fmt == "json_object":
            return {"type": "json_object"}
        if fmt == "json_schema":
            from .edits import EditList

            schema = EditList.model_json_schema()
            spec = {"name": "EditList", "schema": schema, "strict": False}
            return {"type": "json_schema", "json_schema": spec}
        return None

    def _with_retries(self, prompt: Prompt, fmt: str) -> str:
        kwargs: dict[str, Any] = {"model": self.config.model, "messages": prompt.as_dicts(),
                                  "temperature": self.config.temperature}
        response_format = self._request_format(fmt)
        if response_format is not None:
            kwargs["response_format"] = response_format
        delay = self.config.backoff_s
        attempts = self.config.max_retries + 1
        problem = ""
        for attempt in range(1, attempts + 1):
            self.calls += 1
            try:
                response = self.client().chat.completions.create(**kwargs)
            except openai.APITimeoutError:
                problem = f"no answer within {self.config.timeout_s:g} s"
            except openai.APIConnectionError as exc:
                problem = f"cannot reach the endpoint ({self._scrub(str(exc))})"
            except openai.APIStatusError as exc:
                detail = self._scrub(_error_text(exc))
                refused = exc.status_code in (400, 415, 422) and _about_format(detail)
                if refused and response_format is not None:
                    raise _FormatRefusedError() from None
                if exc.status_code not in RETRYABLE_STATUS:
                    raise RefineError(f"{self.config.describe()} refused the request "
                                      f"(HTTP {exc.status_code}): {detail}") from None
                problem = f"HTTP {exc.status_code}: {detail}"
            else:
                return _content(response)
            if attempt < attempts:
                self._sleep(delay)
                delay *= 2
        raise RefineError(f"{self.config.describe()}: {problem} (after {attempts} attempts)")

    def _scrub(self, text: str) -> str:
        key = self.config.api_key
        return text.replace(key, "***") if key else text


def _content(response: Any) -> str:
    choices = getattr(response, "choices", None) or []
    if not choices:
        return ""
    message = choices[0].message
    return str(message.content or getattr(message, "refusal", None) or "")


def _error_text(exc: openai.APIStatusError) -> str:
    body = exc.body
    if isinstance(body, dict):
        err = body.get("error", body)
        if isinstance(err, dict) and err.get("message"):
            return " ".join(str(err["message"]).split())[:300]
        if isinstance(err, str):
            return err[:300]
    return " ".join(str(exc.message).split())[:300]


def _about_format(detail: str) -> bool:
    low = detail.lower()
    return any(w in low for w in ("response_format", "json_schema", "json_object", "structured output"))


__all__ = ["FORMATS", "OpenAIBackend"]
