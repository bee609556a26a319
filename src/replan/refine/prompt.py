"""The prompt: static context (the versioned guidelines) plus dynamic context (the latest SemBT_j,
the latest request and, optionally, the earlier requests). DESIGN.md section 8, paper II-B.2.

In a conversation the dynamic context also carries the last applied request and the steps it
changed or added (the refiner's :class:`~replan.refine.backend.Focus`), in a delimited
``LAST APPLIED REQUEST`` section, so that "make it slower", "do the same for step 4" and "no, I
meant slower" are read against it; the guidelines' CONVERSATION part says how (docs/llm.md).

The guidelines live in ``guidelines.txt`` in the package; their version travels with every
request stored in a session, so a stored answer can always be related to the text that asked.
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from difflib import SequenceMatcher
from importlib import resources
from string import Template
from typing import Literal

from replan.bt import BehaviorTree, ExecTrajectory, Waypoint, dumps
from replan.catalog import Catalog
from replan.errors import ReplanError

from .backend import MODES, Focus, Mode

Role = Literal["system", "user", "assistant"]
MAX_REQUEST_CHARS = 4000
_SECTION = re.compile(r"^\[\[(\w+)\]\]\s*$", re.MULTILINE)
_VERSION = re.compile(r"version\s+(\d+)")
_TOKEN = re.compile(r"[A-Za-z]+|\d{1,3}|[^\sA-Za-z\d]+")
XML_ANSWER_FACTOR = 2.0
"""In xml mode an answer may be this many times the current SemBT's size (plus a margin):
room for the whole plan and the poses a request adds, not for a rambling model."""
XML_ANSWER_MARGIN_TOKENS = 128
EDITS_ANSWER_TOKENS = 768
"""In edits mode an answer is a short JSON object: a fixed budget."""


@dataclass(frozen=True)
class Guidelines:
    """The static context: a version number and named sections (common, xml, edits)."""

    version: int
    sections: Mapping[str, str]

    def for_mode(self, mode: Mode) -> Template:
        return Template(self.sections["common"].rstrip() + "\n\n" + self.sections[mode].rstrip() + "\n")


@functools.cache
def load_guidelines() -> Guidelines:
    """The guidelines shipped with the package (read once)."""
    text = resources.files("replan.refine").joinpath("guidelines.txt").read_text("utf-8")
    return parse_guidelines(text)


def parse_guidelines(text: str) -> Guidelines:
    parts = _SECTION.split(text)
    header, body = parts[0], parts[1:]
    m = _VERSION.search(header)
    if m is None:
        raise ReplanError("guidelines: the header must say 'version N'")
    sections = {body[i]: body[i + 1].strip("\n") for i in range(0, len(body), 2)}
    missing = [s for s in ("common", *MODES) if s not in sections]
    if missing:
        raise ReplanError(f"guidelines: missing section(s) {', '.join(missing)}")
    return Guidelines(int(m.group(1)), sections)


@dataclass(frozen=True)
class Message:
    role: Role
    content: str

    def as_dict(self) -> dict[str, str]:
        return {"role": self.role, "content": self.content}


@dataclass(frozen=True)
class Prompt:
    """The chat messages of one request, and how large they are."""

    messages: tuple[Message, ...]
    mode: Mode
    guidelines_version: int
    answer_tokens: int = EDITS_ANSWER_TOKENS
    """The longest answer worth waiting for (sent as ``max_tokens``): :func:`answer_budget`."""

    @property
    def token_estimate(self) -> int:
        return sum(estimate_tokens(m.content) + 4 for m in self.messages)

    def as_dicts(self) -> list[dict[str, str]]:
        return [m.as_dict() for m in self.messages]

    def text(self) -> str:
        """The whole prompt as readable text (``--dry-run``)."""
        return "\n\n".join(f"===== {m.role} =====\n{m.content}" for m in self.messages)

    def with_reask(self, answer: str, error: str) -> Prompt:
        """The conversation extended by the rejected answer and the validation error."""
        what = "the complete plan as one XML document" if self.mode == "xml" else "one JSON object of edits"
        note = (f"Your answer could not be used: {error}\n"
                f"Answer again with {what}, following the guidelines and the answer format exactly.")
        return Prompt((*self.messages, Message("assistant", answer[:8000]), Message("user", note)),
                      self.mode, self.guidelines_version, self.answer_tokens)


def estimate_tokens(text: str) -> int:
    """A tokenizer-free estimate of BPE tokens: a word of up to 6 letters is one token (longer
    ones one per 6 letters), digits go in groups of three, runs of signs one token per two.
    Roughly what cl100k/o200k-style tokenizers give on XML plans and English prose (+-25 %)."""
    n = 0
    for tok in _TOKEN.findall(text):
        if tok[0].isalpha():
            n += 1 + (len(tok) - 1) // 6
        elif tok[0].isdigit():
            n += 1
        else:
            n += (len(tok) + 1) // 2
    return n


def answer_budget(sem: BehaviorTree, mode: Mode) -> int:
    """``max_tokens`` for an answer about ``sem``: a few times the plan's size in xml mode (the
    answer is the whole plan again), a fixed budget in edits mode."""
    if mode == "edits":
        return EDITS_ANSWER_TOKENS
    return int(XML_ANSWER_FACTOR * estimate_tokens(dumps(sem))) + XML_ANSWER_MARGIN_TOKENS


def _reference_ips(sem: BehaviorTree, catalog: Catalog) -> str:
    refs = dict.fromkeys(node.reference for _, node in sem.trajectories())
    lines = []
    for ref in refs:
        ips = catalog.ip_names(ref) if ref in catalog else ()
        lines.append(f"- {ref}: " + (", ".join(ips) if ips else "(not in the catalog)"))
    return "\n".join(lines) or "- (the plan has no ExecTrajectory)"


def _step_listing(sem: BehaviorTree) -> str:
    lines = []
    for k, (_, node) in enumerate(sem.trajectories(), start=1):
        assert isinstance(node, ExecTrajectory)
        lines.append(f"node {k}: ExecTrajectory {node.object} relative to {node.reference}, "
                     f"stiffness {node.stiffness}")
        for i, w in enumerate(node.waypoints, start=1):
            lines.append(f"  step {i}: {w.target.to_text()} ({w.duration_s:g} s)")
    return "\n".join(lines)


def _step_text(w: Waypoint) -> str:
    return f"{w.target.to_text()} ({w.duration_s:g} s)"


def _replaced(before: Sequence[Waypoint], after: Sequence[Waypoint], offset: int = 0,
              by_target: bool = False) -> dict[int, Waypoint]:
    """The earlier waypoint of each step of ``after`` (numbered from ``offset + 1``) that took the
    place of one of ``before`` (a changed step); an added step has none. Steps are aligned whole,
    then, where a run of steps was replaced by a run of another length, by their labels (a step
    added before a step whose duration changed)."""
    was: dict[int, Waypoint] = {}
    key = (lambda w: w.target) if by_target else (lambda w: w)
    ops = SequenceMatcher(None, [key(w) for w in before], [key(w) for w in after], autojunk=False).get_opcodes()
    for tag, i1, i2, j1, j2 in ops:
        if (tag == "replace" and i2 - i1 == j2 - j1) or (tag == "equal" and by_target):
            was.update({offset + j + 1: before[i1 + j - j1] for j in range(j1, j2)})
        elif tag == "replace" and not by_target:
            was.update(_replaced(before[i1:i2], after[j1:j2], offset + j1, by_target=True))
    return was


def _focus_listing(sem: BehaviorTree, focus: Focus | None) -> list[str]:
    """The steps of ``sem`` that the last applied request changed or added, as the plan labels them,
    with what each was before when it replaced one step."""
    if focus is None:
        return ["(no single step: it changed the structure, several nodes or several trajectories; "
                "if the request says \"it\" or \"that step\", ask which steps it means)"]
    trajectories = sem.trajectories()
    if not 1 <= focus.trajectory <= len(trajectories):
        return ["(unknown: the plan changed since)"]
    node = trajectories[focus.trajectory - 1][1]
    assert isinstance(node, ExecTrajectory)
    was: dict[int, Waypoint] = {}
    if focus.previous is not None and len(focus.previous.trajectories()) == len(trajectories):
        old = focus.previous.trajectories()[focus.trajectory - 1][1]
        assert isinstance(old, ExecTrajectory)
        was = _replaced(old.waypoints, node.waypoints)
    lines = [f"node {focus.trajectory}: ExecTrajectory {node.object} relative to {node.reference}"]
    for i in focus.steps:
        if 1 <= i <= len(node.waypoints):
            before = f"changed, was {_step_text(was[i])}" if i in was else "new"
            lines.append(f"  step {i}: {_step_text(node.waypoints[i - 1])}  [{before}]")
    return lines


def conversation_context(sem: BehaviorTree, last_request: str | None, focus: Focus | None) -> list[str]:
    """The ``LAST APPLIED REQUEST`` section (empty when nothing was applied before in the session):
    that request's words and the steps of ``sem`` it changed or added."""
    said = last_request if last_request is not None else focus.request if focus is not None else None
    if said is None and focus is None:
        return []
    parts = ["LAST APPLIED REQUEST (applied just before this one: the plan above already has its change):"]
    parts += ["<<<", said.strip()[:MAX_REQUEST_CHARS], ">>>"] if said else ["(its words are not known)"]
    parts += ["WHAT IT CHANGED OR ADDED (numbered as in the plan above):", *_focus_listing(sem, focus),
              "END OF LAST APPLIED REQUEST"]
    return parts


def static_context(sem: BehaviorTree, catalog: Catalog, mode: Mode = "xml") -> str:
    """The guidelines with the catalog's objects and the plan's reference IPs filled in."""
    from .edits import EditList  # the edits schema, shared with the interpreter

    schema = json.dumps(EditList.model_json_schema(), separators=(",", ":")) if mode == "edits" else ""
    return load_guidelines().for_mode(mode).substitute(
        objects=", ".join(catalog.names), reference_ips=_reference_ips(sem, catalog), edit_schema=schema)


def dynamic_context(sem: BehaviorTree, request: str, mode: Mode = "xml", history: Sequence[str] = (),
                    last_request: str | None = None, focus: Focus | None = None) -> str:
    """The latest plan, the optional request history, the last applied request and what it changed
    (:func:`conversation_context`), and the latest request."""
    parts = ["CURRENT PLAN:", dumps(sem, nodes_model=False).strip()]  # the fixed node library costs only tokens
    if mode == "edits":
        parts += ["", "ITS STEPS:", _step_listing(sem)]
    if history:
        parts += ["", "EARLIER REQUESTS (already applied to the plan above, oldest first):"]
        parts += [f"{i}. {h.strip()[:MAX_REQUEST_CHARS]}" for i, h in enumerate(history, start=1)]
    context = conversation_context(sem, last_request, focus)
    if context:
        parts += ["", *context]
    parts += ["", "REQUEST (the user's words, between <<< and >>>):", "<<<", request.strip(), ">>>"]
    return "\n".join(parts)


def build_prompt(
    sem: BehaviorTree, request: str, catalog: Catalog, mode: Mode = "xml", history: Sequence[str] = (),
    *, last_request: str | None = None, focus: Focus | None = None,
) -> Prompt:
    """System message = guidelines; user message = plan and request, after the last applied request
    of the session and the steps of ``sem`` it changed (``focus``) when there is one."""
    if mode not in MODES:
        raise ReplanError(f"unknown mode '{mode}'; valid modes: {', '.join(MODES)}")
    if not request.strip():
        raise ReplanError("the request is empty")
    if len(request) > MAX_REQUEST_CHARS:
        raise ReplanError(f"the request is longer than {MAX_REQUEST_CHARS} characters")
    return Prompt(
        (Message("system", static_context(sem, catalog, mode)),
         Message("user", dynamic_context(sem, request, mode, history, last_request, focus))),
        mode, load_guidelines().version, answer_budget(sem, mode),
    )


__all__ = [
    "EDITS_ANSWER_TOKENS",
    "MAX_REQUEST_CHARS",
    "XML_ANSWER_FACTOR",
    "Guidelines",
    "Message",
    "Prompt",
    "answer_budget",
    "build_prompt",
    "conversation_context",
    "dynamic_context",
    "estimate_tokens",
    "load_guidelines",
    "parse_guidelines",
    "static_context",
]
