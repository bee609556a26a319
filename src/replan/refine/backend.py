"""The refinement backend interface and the registry the application owns (DESIGN.md section 8).

A backend turns (SemBT_j, request) into a :class:`Proposal`: the proposed tree plus everything
worth keeping (raw model outputs, repairs, what it did in words, what it did not understand).
Backends are found by name in a :class:`BackendRegistry` object created by the application;
there is no module-level registry. Built-ins register through :func:`register_builtins`, exactly
as a plugin does through the ``replan.backends`` entry-point group: a ``register(registry)``
function.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from importlib import metadata
from pathlib import Path
from typing import Literal, Protocol, runtime_checkable

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.errors import ReplanError

from .check import Predictor

Mode = Literal["xml", "edits"]
MODES: tuple[Mode, ...] = ("xml", "edits")
ENTRY_POINT_GROUP = "replan.backends"


class RefineError(ReplanError):
    """A backend could not produce a valid plan; the previous plan stays.

    ``raw_outputs`` keeps what the model answered on each attempt (stored in the session),
    ``repairs`` what was repaired before the failure.
    """

    def __init__(self, message: str, raw_outputs: Sequence[str] = (), repairs: Sequence[str] = ()) -> None:
        self.raw_outputs = tuple(raw_outputs)
        self.repairs = tuple(repairs)
        super().__init__(message)


class BackendError(ReplanError):
    """A backend cannot be created (unknown name, bad configuration)."""


class OutcomeKind(StrEnum):
    """What one request led to. Only ``APPLIED`` writes a new plan version."""

    APPLIED = "applied"
    QUESTION = "question"
    """The reading was not sure enough to apply: the person is asked (:class:`Question`)."""
    REFUSED = "refused"
    """The request is out of scope (an object or action the plan cannot do): :class:`Refusal`."""
    FAILED = "failed"
    """The backend could not produce a valid plan (model error, invalid answer, no change)."""


@dataclass(frozen=True)
class Question:
    """A question back to the person instead of a silent guess.

    ``text`` is the question as shown ("Did you mean: repeat steps 2-7 once more?");
    ``understood`` what the reading did understand, ``not_understood`` the words it could not
    explain, ``alternatives`` the readings the person can pick from, each phrased as a request
    that the same backend applies without asking again.
    """

    text: str
    understood: tuple[str, ...] = ()
    not_understood: tuple[str, ...] = ()
    alternatives: tuple[str, ...] = ()


@dataclass(frozen=True)
class Refusal:
    """A request that is out of scope: ``text`` names what and says what the plan can do.

    ``out_of_scope`` the objects or actions named that the plan or the catalog lacks;
    ``can_do`` what the plan can do instead, in words.
    """

    text: str
    out_of_scope: tuple[str, ...] = ()
    can_do: tuple[str, ...] = ()


@dataclass(frozen=True)
class Revision:
    """A request that corrects the last applied one instead of changing the plan further ("no no,
    not faster, I meant slower", "oops, not that one, I meant step 2", "put that back how it was").

    The refiner undoes the last applied request (the plan before it, which it kept) and applies
    ``instead`` there; an empty ``instead`` is the undo alone. The backend never guesses the
    inverse of the earlier change."""

    instead: str
    """The corrected request, complete ("slower", "slow down step 2"), or "" for undo only."""


@dataclass(frozen=True)
class Focus:
    """The steps the last applied request touched or added, as they are numbered in the plan
    after it: what "it", "that one", "the new step" refer to in the next request.

    ``trajectory`` is the 1-based index of the ExecTrajectory (``BehaviorTree.trajectories``),
    ``steps`` its 1-based steps. The refiner computes it from the plans before and after the
    applied request and passes it to the next request of the same session (never a global).
    """

    trajectory: int
    steps: tuple[int, ...]
    previous: BehaviorTree | None = field(default=None, compare=False, repr=False)
    """The plan before that request (the version undo would restore): what "do the same for the
    next step" (the change it made) and "put it back how it was" (the values it replaced) are read
    against. None when unknown."""
    request: str | None = field(default=None, compare=False)
    """The words of that request, when known: whether it said a value ("take 3 seconds") or a
    change ("slower"), which the two plans alone do not tell."""


@dataclass(frozen=True)
class Proposal:
    """What a backend proposes for one request.

    ``tree`` is a valid SemBT (already validated and repaired by the backend);
    ``raw_outputs`` the model's answers, one per attempt (empty for the interpreter);
    ``repairs`` the fixes made while reading them; ``messages`` what was done, in words;
    ``not_understood`` the parts of the request that were not acted upon.
    A proposal with a ``question`` or a ``refusal`` is not applied: ``tree`` is then the
    unchanged plan.
    """

    tree: BehaviorTree
    raw_outputs: tuple[str, ...] = ()
    repairs: tuple[str, ...] = ()
    messages: tuple[str, ...] = ()
    not_understood: tuple[str, ...] = ()
    question: Question | None = None
    refusal: Refusal | None = None
    as_said: bool = False
    """The values a plan check could object to were all stated by the person (an angle in degrees):
    the refiner applies the plan and reports a predicted problem instead of asking about it."""
    revision: Revision | None = None
    """Set when the request corrects the last applied one (``tree`` is then the unchanged plan)."""


@runtime_checkable
class Backend(Protocol):
    """Anything that refines a semantic plan from one request."""

    @property
    def name(self) -> str:
        """A short name stored with every request (``interpreter``, ``openai:gpt-4o``)."""
        ...

    def refine(
        self, sem: BehaviorTree, request: str, catalog: Catalog, history: Sequence[str] = ()
    ) -> Proposal:
        """Propose SemBT_{j+1}; raise :class:`RefineError` (or another ReplanError) on failure.

        ``history`` holds the earlier requests of the session, oldest first; backends may ignore it.
        """
        ...


@dataclass(frozen=True)
class BackendOptions:
    """What the CLI or the web UI passes to a backend factory.

    ``extra`` carries backend-specific settings as text (``--backend-option key=value``).
    """

    mode: Mode = "xml"
    llm_config: Path | None = None
    extra: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise BackendError(f"unknown mode '{self.mode}'; valid modes: {', '.join(MODES)}")


BackendFactory = Callable[[BackendOptions], Backend]


@dataclass(frozen=True)
class BackendInfo:
    name: str
    factory: BackendFactory
    description: str


class BackendRegistry:
    """Backends by name. Create one per application; :func:`default_registry` fills one."""

    def __init__(self) -> None:
        self._backends: dict[str, BackendInfo] = {}

    def register(self, name: str, factory: BackendFactory, description: str = "") -> None:
        if not name or not name.replace("-", "").replace("_", "").isalnum():
            raise BackendError(f"backend name '{name}' must be letters, digits, '-' or '_'")
        if name in self._backends:
            raise BackendError(f"backend '{name}' is already registered")
        self._backends[name] = BackendInfo(name, factory, description)

    def create(self, name: str, options: BackendOptions | None = None) -> Backend:
        try:
            info = self._backends[name]
        except KeyError:
            known = ", ".join(self.names) or "none"
            raise BackendError(f"unknown backend '{name}'; known: {known}") from None
        return info.factory(options or BackendOptions())

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self._backends)

    def __contains__(self, name: object) -> bool:
        return name in self._backends

    def __iter__(self) -> Iterator[BackendInfo]:
        return iter(self._backends.values())


def register_builtins(registry: BackendRegistry) -> None:
    """The built-in backends, registered the way a plugin registers its own."""
    registry.register("interpreter", _interpreter, "offline deterministic interpreter (default, no network)")
    registry.register("openai", _openai, "any OpenAI-compatible chat endpoint (OpenAI, Ollama, vLLM, ...)")
    registry.register("scripted", _scripted, "replays recorded answers (tests, demos): answers=FILE.json")


def load_plugins(registry: BackendRegistry, group: str = ENTRY_POINT_GROUP) -> list[str]:
    """Call ``register(registry)`` of every installed plugin; return the plugin names loaded."""
    loaded = []
    for ep in metadata.entry_points(group=group):
        register = ep.load()
        register(registry)
        loaded.append(ep.name)
    return loaded


def default_registry(plugins: bool = True) -> BackendRegistry:
    """A fresh registry with the built-ins and (optionally) installed plugins."""
    registry = BackendRegistry()
    register_builtins(registry)
    if plugins:
        load_plugins(registry)
    return registry


# ----------------------------------------------------------------------------- built-in factories


class InterpreterAdapter:
    """The offline interpreter behind the common interface.

    Its edit list (JSON in the ``edits`` schema) is kept as the raw output, so a session shows
    exactly what the interpreter did, like a model's answer. A question or a refusal of the
    interpreter is passed on as the proposal's, with the unchanged plan."""

    name = "interpreter"
    reads_focus = True
    """The refiner passes it the :class:`Focus` of the previous applied request."""
    reads_check = True
    """The refiner passes it the plan check's prediction (``predict``), for measured amounts."""

    def __init__(self) -> None:
        from .interpreter import InterpreterBackend

        self._inner = InterpreterBackend()

    def refine(self, sem: BehaviorTree, request: str, catalog: Catalog, history: Sequence[str] = (),
               focus: Focus | None = None, predict: Predictor | None = None,
               last_request: str | None = None) -> Proposal:
        from .edits import EditList

        result = self._inner.refine(sem, request, catalog, history, focus=focus, predict=predict,
                                    last_request=last_request)
        raw = (EditList(edits=list(result.edits)).model_dump_json(),) if result.edits else ()
        return Proposal(result.tree, raw, tuple(result.repairs), tuple(result.descriptions),
                        tuple(result.not_understood), question=result.question, refusal=result.refusal,
                        as_said=result.as_said, revision=result.revision)


def _interpreter(options: BackendOptions) -> Backend:
    return InterpreterAdapter()


def _openai(options: BackendOptions) -> Backend:
    from .llm_config import load_llm_config
    from .openai_backend import OpenAIBackend

    return OpenAIBackend(load_llm_config(options.llm_config).with_options(options.extra), mode=options.mode)


def _scripted(options: BackendOptions) -> Backend:
    from .chat_backend import scripted_from_options

    return scripted_from_options(options)


__all__ = [
    "ENTRY_POINT_GROUP", "MODES", "Backend", "BackendError", "BackendFactory", "BackendInfo",
    "BackendOptions", "BackendRegistry", "Focus", "InterpreterAdapter", "Mode", "OutcomeKind", "Proposal", "Question",
    "RefineError", "Refusal", "Revision", "default_registry",
    "load_plugins", "register_builtins",
]
