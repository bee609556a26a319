"""One refinement iteration: SemBT_j + request -> SemBT_{j+1}, or an error and SemBT_j intact.

Whatever the backend proposes goes through the same validation (structure, labels, same task),
must change something, and must decode to an executable plan against the vision plan exeBT_0
when one is known (DESIGN.md sections 6-8). The outcome keeps everything a session stores.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from difflib import SequenceMatcher

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.semantic import decode

from .backend import Backend, Focus, OutcomeKind, Question, RefineError, Refusal
from .validation import check_tree


@dataclass(frozen=True)
class RefineOutcome:
    """The result of one request. ``tree`` is the new plan on success, else the previous one."""

    success: bool
    tree: BehaviorTree
    previous: BehaviorTree
    request: str
    backend: str
    exe: BehaviorTree | None = None
    error: str | None = None
    raw_outputs: tuple[str, ...] = ()
    repairs: tuple[str, ...] = ()
    messages: tuple[str, ...] = ()
    not_understood: tuple[str, ...] = ()
    question: Question | None = None
    refusal: Refusal | None = None

    @property
    def kind(self) -> OutcomeKind:
        if self.success:
            return OutcomeKind.APPLIED
        if self.question is not None:
            return OutcomeKind.QUESTION
        if self.refusal is not None:
            return OutcomeKind.REFUSED
        return OutcomeKind.FAILED

    @property
    def changed(self) -> bool:
        return self.success and self.tree != self.previous


def touched(before: BehaviorTree, after: BehaviorTree) -> Focus | None:
    """The steps of ``after`` that an applied request changed or added (aligned with ``before``
    step by step), when they lie in one ExecTrajectory; None when none did (a structural edit
    only: a repetition, a condition, deleted steps), when several trajectories changed, or when
    the trajectories themselves were added or removed."""
    old, new = before.trajectories(), after.trajectories()
    if len(old) != len(new):
        return None
    found: list[Focus] = []
    for k, ((_, a), (_, b)) in enumerate(zip(old, new, strict=True), start=1):
        ops = SequenceMatcher(None, list(a.waypoints), list(b.waypoints), autojunk=False).get_opcodes()
        steps = tuple(j + 1 for tag, _, _, j1, j2 in ops if tag in ("replace", "insert") for j in range(j1, j2))
        if steps:
            found.append(Focus(k, steps, before))
    return found[0] if len(found) == 1 else None


class Refiner:
    """Runs a backend and checks its proposal.

    ``vision_exe`` (exeBT_0) lets every new SemBT be decoded to its exeBT; ``vision_sem`` is its
    SemBT_0 when already known (saves one encoding). ``send_history`` passes the earlier requests
    to the backend (the paper sends none, so it is off by default).

    A Refiner lives for one session: it keeps the :class:`Focus` of the last applied request (the
    steps it touched or added, numbered in the plan it made) and passes it with the next request
    to a backend that reads it (``reads_focus``), so "make it slower" after "add a step after
    step 2" means the new step. A request that is not applied keeps the focus (the plan did not
    change); ``focus`` may be set by the owner (the web page derives it from its store).
    """

    def __init__(
        self,
        backend: Backend,
        catalog: Catalog,
        *,
        vision_exe: BehaviorTree | None = None,
        vision_sem: BehaviorTree | None = None,
        send_history: bool = False,
    ) -> None:
        self.backend = backend
        self.catalog = catalog
        self.vision_exe = vision_exe
        self.vision_sem = vision_sem
        self.send_history = send_history
        self._focus: tuple[BehaviorTree, Focus] | None = None
        """The plan the last applied request made, and the steps it touched or added there."""

    def remember(self, plan: BehaviorTree, focus: Focus | None) -> None:
        """Set the focus: ``focus`` are steps of ``plan``."""
        self._focus = (plan, focus) if focus is not None else None

    def focus_for(self, sem: BehaviorTree) -> Focus | None:
        """The focus when it refers to ``sem`` (the plan about to be refined), else None."""
        if self._focus is None or self._focus[0] != sem:
            return None
        return self._focus[1]

    def decode(self, sem: BehaviorTree) -> BehaviorTree | None:
        """exeBT of ``sem`` against the vision plan (None when there is none)."""
        if self.vision_exe is None:
            return None
        return decode(sem, self.vision_exe, self.catalog, vision_sem=self.vision_sem)

    def refine(self, sem: BehaviorTree, request: str, history: Sequence[str] = ()) -> RefineOutcome:
        outcome = self._refine(sem, request, history)
        if outcome.success:
            focus = touched(outcome.previous, outcome.tree)
            self.remember(outcome.tree, replace(focus, request=request) if focus is not None else None)
        return outcome

    def _refine(self, sem: BehaviorTree, request: str, history: Sequence[str]) -> RefineOutcome:
        failed = RefineOutcome(False, sem, sem, request, self.backend.name)
        try:
            sent = tuple(history) if self.send_history else ()
            if getattr(self.backend, "reads_focus", False):
                proposal = self.backend.refine(sem, request, self.catalog, sent,  # type: ignore[call-arg]
                                               focus=self.focus_for(sem))
            else:
                proposal = self.backend.refine(sem, request, self.catalog, sent)
        except RefineError as exc:
            return replace(failed, error=str(exc), raw_outputs=exc.raw_outputs, repairs=exc.repairs)
        except ReplanError as exc:
            return replace(failed, error=str(exc))
        except Exception as exc:  # a backend's bug must not cost the person their session
            return replace(failed, error=f"the {self.backend.name} backend failed: {type(exc).__name__}: {exc}")
        failed = replace(failed, raw_outputs=proposal.raw_outputs, repairs=proposal.repairs,
                         messages=proposal.messages, not_understood=proposal.not_understood)
        if proposal.question is not None:
            return replace(failed, question=proposal.question, error=proposal.question.text)
        if proposal.refusal is not None:
            return replace(failed, refusal=proposal.refusal, error=proposal.refusal.text)
        try:
            checked = check_tree(proposal.tree, self.catalog, sem)
        except ReplanError as exc:
            return replace(failed, error=f"the proposed plan is not valid: {exc}")
        failed = replace(failed, repairs=tuple(dict.fromkeys((*proposal.repairs, *checked.repairs))))
        if checked.tree == sem:
            why = "the request left the plan unchanged"
            if proposal.not_understood:
                why += "; not understood: " + "; ".join(proposal.not_understood)
            return replace(failed, error=why)
        try:
            exe = self.decode(checked.tree)
        except ReplanError as exc:
            return replace(failed, error=f"the new plan cannot be made executable: {exc}")
        return replace(failed, success=True, tree=checked.tree, exe=exe)


__all__ = ["RefineOutcome", "Refiner", "touched"]
