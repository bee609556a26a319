"""One refinement iteration: SemBT_j + request -> SemBT_{j+1}, or an error and SemBT_j intact.

Whatever the backend proposes goes through the same validation (structure, labels, same task),
must change something, and must decode to an executable plan against the vision plan exeBT_0
when one is known (DESIGN.md sections 6-8). The outcome keeps everything a session stores.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from difflib import SequenceMatcher
from typing import NamedTuple

from replan.bt import BehaviorTree
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.semantic import decode

from .backend import Backend, Focus, OutcomeKind, Question, RefineError, Refusal, Revision
from .check import (
    ANYWAY,
    PlanCheck,
    Prediction,
    Problem,
    ProblemKind,
    collision_problems,
    fitting_ml,
    new_problems,
    split_anyway,
)
from .effects import Contradiction, contradictions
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
    undone: BehaviorTree | None = None
    """For a correction of the last applied request: the plan before that request, which the
    correction was applied to (the last request undone)."""
    applied: str | None = None
    """For a correction: the request that was applied in the end (the corrected one)."""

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


class LastChange(NamedTuple):
    """The last applied request of a session: the plan before it, the plan it made, and its text."""

    before: BehaviorTree
    after: BehaviorTree
    request: str


class AppliedChange(NamedTuple):
    """An applied request as a session store keeps it: what :meth:`Refiner.recall` restores, so a
    refiner built afresh (the web page, one per request) is in the state the session's own
    refiner (``replan chat``) is in after that request.

    ``base``: the plan the request was applied to; for a correction, the plan before the request
    it corrected (the one it undid). ``after``: the plan it made. ``request``: the words said.
    ``applied``: what was applied in the end: the words themselves for a plain request, the
    corrected request for a correction ("make step 2 slower" for "no, I meant slower"), "" for a
    correction that only undid; None when it is not known whether the request was a correction
    (a store written before corrections were kept): the steps it touched are recalled, but it
    cannot be corrected or said again."""

    base: BehaviorTree
    after: BehaviorTree
    request: str
    applied: str | None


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

    ``check`` (a :class:`~replan.refine.check.PlanCheck`, injected by whoever can run the twin)
    predicts the physical outcome of every candidate before it is applied: a problem the edit
    makes worse (a spill) becomes a question naming it, with "apply anyway" (the request followed
    by :data:`~replan.refine.check.ANYWAY`) among the alternatives. A candidate that hits something
    in the twin where the current plan does not (or more often: a new collision, named by
    :func:`~replan.refine.check.collision_problems`) is asked about too, even when the person stated
    the values ("Not applied: in the twin the jug hits the glass at step 5 (...). Apply it anyway,
    or say it in other words?"); a collision the current plan already has is not asked again. A
    backend that reads amounts
    (``reads_check``) is also given the prediction (``predict``), so "pour 90 ml" can be turned into
    the hold time the twin predicts gives it.
    """

    def __init__(
        self,
        backend: Backend,
        catalog: Catalog,
        *,
        vision_exe: BehaviorTree | None = None,
        vision_sem: BehaviorTree | None = None,
        send_history: bool = False,
        check: PlanCheck | None = None,
    ) -> None:
        self.backend = backend
        self.check = check
        self.check_error: str | None = None
        """Why the check last failed (None when it answered)."""
        self.catalog = catalog
        self.vision_exe = vision_exe
        self.vision_sem = vision_sem
        self.send_history = send_history
        self._focus: tuple[BehaviorTree, Focus] | None = None
        """The plan the last applied request made, and the steps it touched or added there."""
        self._last: LastChange | None = None
        """The plan before the last applied request, the plan it made, and its text: what a
        correction of it ("no, I meant slower") undoes."""

    def recall(self, change: AppliedChange | None) -> None:
        """Restore what the last applied request of a session left (its focus, and what a correction
        such as "no, I meant slower" undoes), for a refiner built afresh for a session that
        already has one (the web page): the same state :meth:`refine` leaves after applying it."""
        if change is None:
            self._focus, self._last = None, None
            return
        self._learn(change.base, change.after, change.request, change.applied)

    def _learn(self, base: BehaviorTree, after: BehaviorTree, request: str, applied: str | None) -> None:
        """The focus and the last change after ``request`` (applied to ``base``, it made ``after``;
        ``applied``: what was applied in the end, see :class:`AppliedChange`)."""
        focus = touched(base, after)
        self.remember(after, replace(focus, request=request) if focus is not None else None)
        self._last = LastChange(base, after, applied) if applied else None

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

    def predict(self, sem: BehaviorTree) -> Prediction | None:
        """What the check predicts of the semantic plan ``sem`` (None without a check, without a
        vision plan, or when the plan cannot be decoded)."""
        if self.check is None or self.vision_exe is None:
            return None
        try:
            exe = self.decode(sem)
        except ReplanError:
            return None
        return self._predict_exe(exe) if exe is not None else None

    def _predict_exe(self, exe: BehaviorTree) -> Prediction | None:
        """The check's prediction; a check that fails says nothing about the plan (the twin's own
        verification still runs before anything moves), and the failure is kept in ``check_error``."""
        if self.check is None:
            return None
        try:
            return self.check.predict(exe)
        except Exception as exc:  # a bug in a check must not cost the person their session
            self.check_error = f"{type(exc).__name__}: {exc}"
            return None

    def refine(self, sem: BehaviorTree, request: str, history: Sequence[str] = ()) -> RefineOutcome:
        outcome = self._refine(sem, request, history)
        if outcome.success:
            self._learn(*applied_change(outcome))
        return outcome

    def _revise(self, sem: BehaviorTree, request: str, revision: Revision, history: Sequence[str],
                failed: RefineOutcome) -> RefineOutcome:
        """A correction of the last applied request: undo it (back to the plan before it, kept by
        this refiner) and apply the corrected request there; the result is a new version after
        ``sem``, so nothing is lost."""
        if self._last is None or self._last.after != sem:
            question = Question(f"'{request.strip()[:120]}' corrects an earlier request, but there is no change of "
                                "this session to correct: what should change? (say e.g. 'make step 4 touch the tray')",
                                (), (request.strip(),))
            return replace(failed, question=question, error=question.text)
        before, _, earlier = self._last
        undid = f"undid '{earlier}'"
        if not revision.instead:
            if before == sem:
                return replace(failed, error="the request left the plan unchanged")
            return replace(failed, success=True, tree=before, exe=self.decode(before), messages=(undid,),
                           undone=before, applied="")
        again = self._refine(before, revision.instead, history, revising=False)
        if not again.success:
            return replace(again, tree=sem, previous=sem, request=request,
                           messages=(undid + " (not applied: the correction was not understood)", *again.messages))
        return replace(again, previous=sem, request=request, messages=(f"{undid} and read '{revision.instead}' instead",
                                                                          *again.messages),
                       undone=before, applied=revision.instead)

    def _refine(self, sem: BehaviorTree, request: str, history: Sequence[str],
                revising: bool = True) -> RefineOutcome:
        failed = RefineOutcome(False, sem, sem, request, self.backend.name)
        said, anyway = split_anyway(request)
        try:
            sent = tuple(history) if self.send_history else ()
            extra: dict[str, object] = {}
            if getattr(self.backend, "reads_focus", False):
                extra["focus"] = self.focus_for(sem)
                last = self._last
                extra["last_request"] = last.request if last is not None and last.after == sem else None
            if getattr(self.backend, "reads_check", False) and self.check is not None:
                extra["predict"] = self.predict
            proposal = self.backend.refine(sem, said, self.catalog, sent, **extra)  # type: ignore[call-arg]
        except RefineError as exc:
            return replace(failed, error=str(exc), raw_outputs=exc.raw_outputs, repairs=exc.repairs)
        except ReplanError as exc:
            return replace(failed, error=str(exc))
        except Exception as exc:  # a backend's bug must not cost the person their session
            return replace(failed, error=f"the {self.backend.name} backend failed: {type(exc).__name__}: {exc}")
        failed = replace(failed, raw_outputs=proposal.raw_outputs, repairs=proposal.repairs,
                         messages=proposal.messages, not_understood=proposal.not_understood)
        if proposal.revision is not None and revising:
            return self._revise(sem, request, proposal.revision, history, failed)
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
        predicted_before: Prediction | None = None  # the twin's, when there is a plan check
        after: Prediction | None = None
        hits: tuple[Problem, ...] = ()  # the twin's new collisions
        if self.check is not None and exe is not None and not anyway:
            self.check_error = None
            after = self._predict_exe(exe)
            predicted_before = self.predict(sem)
            problems = new_problems(predicted_before, after)
            if self.check_error is not None:
                failed = replace(failed, messages=(*failed.messages,
                                                   f"warning: the plan check failed ({self.check_error})"))
            hits = collision_problems(predicted_before, after, checked.tree)  # asked even for stated values
            asked = tuple(p for p in problems if p.kind is ProblemKind.SPILL)
            if asked and after is not None and not proposal.as_said:
                question = problem_question(said, (*hits, *asked), after, proposal.messages)
                return replace(failed, question=question, error=question.text)
            if problems:  # values the person stated, or a spill already accepted: applied, with a warning
                failed = replace(failed, messages=(*failed.messages, *(
                    f"warning: the twin predicts {p.text}" for p in problems)))
        if not anyway:
            found = contradictions(said, sem, checked.tree, predicted_before, after)
            if found or hits:
                question = effect_question(said, found, proposal.messages, hits)
                return replace(failed, question=question, error=question.text)
        return replace(failed, success=True, tree=checked.tree, exe=exe)


def applied_change(outcome: RefineOutcome) -> AppliedChange:
    """What an applied ``outcome`` leaves for the next request (what a store keeps of it)."""
    if outcome.undone is None:
        return AppliedChange(outcome.previous, outcome.tree, outcome.request, outcome.request)
    return AppliedChange(outcome.undone, outcome.tree, outcome.request, outcome.applied or "")


def effect_question(request: str, found: tuple[Contradiction, ...], understood: tuple[str, ...] = (),
                    collisions: tuple[Problem, ...] = ()) -> Question:
    """The question for a candidate whose effect contradicts the request's words
    (:func:`~replan.refine.effects.contradictions`) or that hits something in the twin where the
    current plan does not (``collisions``, :func:`~replan.refine.check.collision_problems`): what
    was understood, what is wrong with it, and "apply anyway" (the request followed by
    :data:`~replan.refine.check.ANYWAY`) as the answer that applies it; otherwise the person says it
    again in other words."""
    wrong = (*(p.text for p in collisions), *(c.text for c in found))
    return Question(f"Not applied: {'; '.join(wrong)}. Apply it anyway, or say it in other words?", understood,
                    wrong, (f"{request} {ANYWAY}",))


def problem_question(request: str, problems: tuple[Problem, ...], after: Prediction,
                     understood: tuple[str, ...] = ()) -> Question:
    """The question for a candidate with predicted problems: apply it anyway, or pour what the
    container holds with a margin (:func:`~replan.refine.check.fitting_ml`)."""
    named = "; ".join(p.text for p in problems)
    return Question(f"{named[:1].upper()}{named[1:]}. Apply anyway, or pour less?", understood,
                    tuple(p.text for p in problems),
                    (f"{request} {ANYWAY}", f"pour about {fitting_ml(after.capacity_ml):.0f} ml"))


__all__ = ["AppliedChange", "LastChange", "RefineOutcome", "Refiner", "applied_change", "effect_question",
           "problem_question", "touched"]
