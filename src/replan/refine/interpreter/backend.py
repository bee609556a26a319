"""The offline refiner: a request in plain language -> edits on the SemBT, deterministic, no network.

``InterpreterBackend.refine`` reads a request in five steps:

1. a request written in the canonical language (``canonical.py``, what the interpreter's own
   questions offer) is applied exactly;
2. a request about an object or a behaviour the plan cannot have is refused (``scope.py``);
3. the request is normalised and cut into clauses by its structure (``text.py``, ``structure.py``),
   each clause read into slots (``grammar.py``) and turned into edits by the task knowledge of the
   plan's family and the path edits (``planner.py``);
4. the coverage of each clause (``coverage.py``): a word of the reader's vocabulary that the
   reading did not use, or a name with several readings, makes it a :class:`Question` with what
   was understood, what was not, and alternatives the person can pick (each a request that applies
   without asking);
5. a request with nothing understood in it asks what to change ("make it better").

It never guesses silently: only a reading that explains every instruction word is applied.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from replan.bt import BehaviorTree
from replan.catalog import Catalog, pour_onset_deg
from replan.semantic import validate_tree

from ..backend import Focus, Question, Refusal, Revision
from ..check import Predictor
from ..edits import Delete, EditOp, Insert, Move, RepeatRange, ReplaceRange, SetDuration, SetLabel, Swap
from . import (
    amounts,
    canonical,
    changes,
    cleaning,
    complaints,
    conditions,
    explicit,
    negation,
    path_edits,
    phases,
    placing,
    pouring,
    quantities,
    references,
    repetition,
    spelling,
    spoken,
    step_scope,
    two_intents,
    unplaced,
)
from .coverage import Coverage, Operator, coverage, dropped_operators, unmet
from .directions import contradicted, contradiction_question
from .exception import exception_changed
from .families import Route, TaskFamily, family_of, route
from .fragments import join_amount
from .grammar import StepRef, parse_clause
from .planner import ClausePlanner
from .relative import (
    described_steps,
    equatives,
    focus_place,
    generic_places,
    middle_one,
    more_of_the_change,
    occurrences,
    positional,
    steps_between,
    trajectory_steps,
    unread_neighbour,
    unread_tilt_superlative,
    unsettled_partial_tilt,
)
from .removal import removed_setting
from .scope import PLACING, condition, refusal, scope_of, unknown_action
from .state import PlanState
from .stepnames import STEP_LIST
from .structure import OTHERS, clauses_of, only_judges
from .text import normalize
from .unplaced_end import unplaced_question
from .unspecified import retry_after_judgement, unspecified_change, unspecified_place

MAX_REQUEST_CHARS = 4000
_REPAIR = re.compile(r"^(?:actually|oops|no wait|wait no|no no|sorry i meant|i meant|i mean|correction)\b")
"""A self-repair marker: the request revises an earlier one, whose pronouns it keeps ("actually,
lower it so it touches")."""
_VAGUE = re.compile(r"\b(?:better|nicer|improve\w*|optimi[sz]e\w*|fix (?:it|this|that)|properly|correctly|"
                    r"good|right|well|wrong|bad|weird|strange|off|do (?:it|something)|something|tweak\w*|tune|tuning|"
                    r"enhance\w*|refine|polish (?:it|this|that|the \w+ing))\b")
"""Words of an unspecified change: such a request asks what to change (it is vague, not out of scope)."""
_NAMES_STEP = re.compile(r"\b(?:steps?|poses?|tp|points?) ?\d|\bthe (?:first|second|third|last|next|previous|"
                         r"final) (?:step|pose|one)s?\b")
"""A request that names steps: on several trajectories it asks which one's steps."""
_STATED_ANGLE = re.compile(r"-?\d+(?:\.\d+)? ?(?:deg|degrees?|°)\b|\b(?:to|at|be|of) -\d+\b|"
                           r"\b(?:as (?:much|far|deep|steep|steeply) as|same (?:tilt|angle) as)\b")
"""A request that states the pouring angle it wants: in degrees, a negative angle alone ("tilt it to
-100"), or as another step's ("as much as step 3")."""
_IT_OBJECT = re.compile(r"\b(make|makes|tilt|tip|move|set|turn|rotate|slow|speed|lower|raise|put|have|get|let) "
                        r"(?:it|them)\b"
                        r"(?! (?:is|was|does|did|are|were|do)\b)")
"""'it' as the object of a verb, in a clause that names no step of its own: the steps the clause
before it named ("tilt step 3 further and make it quicker": step 3 quicker)."""


def _steps_said(refs: tuple[StepRef, ...]) -> str:
    """Step references said again in words (index and range references only)."""
    return " and ".join(f"step {r.start}" if r.kind == "index" else
                        f"steps {r.start} to {r.end}" if r.end is not None else f"steps {r.start} to the last step"
                        for r in refs)


_UNDO = re.compile(r"\b(?:undo|revert|cancel) (?:that|it|this|the last (?:change|edit|one|request))\b"
                   r"|\b(?:put|set|bring|change|make|turn) (?:it|that|this|that 1|this 1|them|those|these|everything) "
                   r"back (?:to )?(?:how|the way|as|like|what) (?:it|they|that|this) (?:was|were)\b"
                   r"|\b(?:go|change it) back to (?:how|the way|what) (?:it|that) was\b|\bas it was before\b")
"""An undo said in words: "undo that", "put that one back how it was"."""
_MEANT = re.compile(r"\bi (?:meant|mean)\b(?: to say)?(?: it)?(?: ,)?\s*(?P<instead>.+)$")
_CORRECTING = re.compile(r"^(?:(?:no|nope|oops|sorry|wait|actually|wrong|correction|hang on|hold on)\b[\s,.!]*)+")
_NOT_THAT = re.compile(r"^(?:not (?P<old>[^,]+?)|that is wrong|that is not (?:it|right|what i (?:meant|wanted)))\s*,\s*"
                       r"(?:but |i meant |rather |instead )?(?P<instead>.+)$")
_STEP_REF = re.compile(rf"^(?:(?:the|on|for|at|to|with) )?(?:{STEP_LIST}|"
                       r"the (?:first|last|next|previous|other|middle|2nd|penultimate) (?:1|one|step|move|pose)s?)$")
_SAID_STEPS = re.compile(rf"{STEP_LIST}|\bthe (?:first|last|next|previous|other|"
                         r"middle) (?:1|one|step|move|pose)s?\b|\b(?:it|that 1|that|this 1|this)\b")


def revision_of(request: str, last_request: str | None) -> Revision | None:
    """The correction of the last applied request that ``request`` says, else None.

    A correction is marked: it starts with a repair word ("no", "oops", "actually", "sorry") and
    says what was meant ("I meant slower", "not faster, slower"), or it undoes in words ("put that
    one back how it was"). What it meant is a complete request ("slower"), or only other steps
    ("not that one, I meant step 2"): then it is the last request with its steps replaced by those;
    "not X, (I meant) Y" where the last request said X is that request with Y for X ("make step 2
    faster", then "no, not faster, I meant slower": "make step 2 slower").
    Without a last request (none applied in this session) the revision is returned all the same:
    the caller asks what it corrects."""
    normal = normalize(request)
    marked = _CORRECTING.match(normal)
    if _UNDO.search(normal) and (marked or re.match(r"^(?:please )?(?:undo|revert|put|set|bring|go|change)\b", normal)):
        return Revision("") if last_request else Revision("?")
    rest = normal[marked.end():].strip(" ,.") if marked else normal
    meant = _MEANT.search(rest)
    if marked is None and (meant is None or meant.start() > 0):
        return None  # "I meant step 2" alone is a correction; "no" without what was meant is not
    contrast = _NOT_THAT.match(rest)
    instead = (meant.group("instead") if meant else contrast.group("instead") if contrast else "").strip(" ,.")
    if not instead:
        return None
    if contrast and negation.NEIGHBOUR_OF_CHANGE.fullmatch(instead):
        return None  # "no, not that one, the step after it": the change moved, read against the focus (changes.py)
    old = contrast.group("old").strip() if contrast and contrast.group("old") else ""
    earlier = normalize(last_request) if last_request else ""
    said_before = bool(old) and re.search(rf"\b{re.escape(old)}\b", earlier) is not None
    if meant is None and not said_before and not re.fullmatch(r"(?:that|this|it|the same)(?: 1| one| step)?", old):
        return None  # "no, not the top right corner in step 3, the bottom one": a correction of the plan
    if not last_request:
        return Revision(instead)  # a correction of nothing this session applied: the refiner asks
    if said_before and not _STEP_REF.match(instead):
        # "not faster, I meant slower" after "make step 2 faster": the earlier request with the word replaced
        return Revision(re.sub(rf"\b{re.escape(old)}\b", instead, earlier, count=1))
    if _STEP_REF.match(instead):
        if _SAID_STEPS.search(earlier) is None:
            return None
        return Revision(_SAID_STEPS.sub(instead.removeprefix("the ") if instead.startswith("the step") else instead,
                                        earlier, count=1))
    return Revision(instead)


_REF = (rf"(?:{STEP_LIST}|the next (?:1|one|step|move)|the (?:1|one|step|move) "
        r"(?:after|before) (?:it|that|this|that 1|this 1)|the previous (?:1|one|step|move)|the step before)")
_LEAD = r"^(?:(?:and|now|then|also|ok|okay|so|please) )*"
_SAME_FOR = re.compile(rf"{_LEAD}(?:do |apply |make )?(?:the same|the same thing|that|this|it)(?: change)? "
                       rf"(?:for|to|with|on|at) (?P<ref>{_REF})(?: too| as well| also)?$")
_REF_TOO = re.compile(rf"{_LEAD}(?:(?:for|to|with|on|at) )?(?P<ref>{_REF})"
                      r"(?: (?:the same way|the same|likewise|in the same way|too|as well|also))+$")
"""The last request said again for other steps: "do the same for step 4", "and the next one too"."""


def again_of(request: str, last_request: str | None, focus: Focus | None) -> str | None:
    """The last applied request said again for other steps ("do the same for the next step",
    "now step 3 the same way", "and the one after it as well"): that request with its steps
    replaced by the ones named, else None. "The next one" / "the one after it" count from the
    steps the last request touched (``focus``, numbered in the current plan)."""
    if not last_request:
        return None
    normal = normalize(request)
    m = _SAME_FOR.match(normal) or _REF_TOO.match(normal)
    if m is None:
        return None
    ref = m.group("ref")
    if not ref.startswith("step"):
        if focus is None or not focus.steps:
            return None
        k = max(focus.steps) + 1 if re.search(r"\bnext\b|\bafter\b", ref) else min(focus.steps) - 1
        if k < 1:
            return None
        ref = f"step {k}"
    earlier = normalize(last_request)
    if _SAID_STEPS.search(earlier) is None:
        return None
    return _SAID_STEPS.sub(ref, earlier, count=1)


def _where_said(word: str, request: str) -> int:
    """Where ``word`` stands in ``request`` (lower case), for reporting corrections in the order
    said; a word the request does not contain (a correction of a correction) comes last."""
    at = request.find(word.lower())
    return at if at >= 0 else len(request)


@dataclass(frozen=True)
class Interpretation:
    """What the interpreter made of one request."""

    edits: tuple[EditOp, ...]
    tree: BehaviorTree
    """The plan with the edits applied, validated (``replan.semantic.validate_tree``)."""
    descriptions: tuple[str, ...]
    not_understood: tuple[str, ...]
    repairs: tuple[str, ...]
    question: Question | None = None
    """Set when the reading is not sure enough to apply: ``tree`` is then the unchanged plan."""
    refusal: Refusal | None = None
    """Set when the request is out of scope: ``tree`` is then the unchanged plan."""
    as_said: bool = False
    """Every pouring angle the edits set was stated by the person (in degrees, or as another step's):
    a plan check reports its predicted problems instead of asking (``Proposal.as_said``)."""
    revision: Revision | None = None
    """Set when the request corrects the last applied one: ``tree`` is then the unchanged plan and
    the refiner undoes that request and applies ``revision.instead``."""

    @property
    def understood(self) -> bool:
        return self.question is None and self.refusal is None and (
            bool(self.edits) or (bool(self.descriptions) and not self.not_understood))


_STEP_EDITS = (SetLabel, SetDuration, Insert, Delete, Move, Swap, ReplaceRange, RepeatRange)
"""Edits of single steps of one trajectory: the guard (``coverage.unmet``) checks what they touch."""

def _addressed(e: EditOp, n: int) -> tuple[int, ...]:
    """The steps an edit names, though it may leave some as they were (the middle of a reversed
    range, a step already above)."""
    if isinstance(e, SetLabel | SetDuration):
        return tuple(e.steps) or tuple(range(1, n + 1))
    if isinstance(e, ReplaceRange | RepeatRange):
        return tuple(range(e.start, e.end + 1))
    if isinstance(e, Swap):
        return e.a, e.b
    if isinstance(e, Move):
        return e.step, e.to
    return tuple(e.steps) if isinstance(e, Delete) else ()


FAMILIES: tuple[TaskFamily, ...] = (pouring.FAMILY, placing.FAMILY, cleaning.FAMILY, explicit.FAMILY)
"""The task families, most specific first (a task module adds its family here)."""


def _contrast_gap(normal: str, clauses: Sequence[str], result: Interpretation) -> list[Coverage]:
    """A contrast the split into clauses used ("X but Y": each side a clause) while one side was
    not understood and another applied: "but" relates the sides, so the applied side alone may be
    the opposite of the wish ("it keeps going to the top right corner but the dirt is at the
    bottom": the first side is a complaint, not a wish to go there). Measured on the paraphrase
    suites: the split used up a "but" in 26 requests, 21 of them answered right, so a used-up "but"
    alone is no reason to ask; next to a side not understood it is (no right answer had both)."""
    contrast = [op for op in dropped_operators(normal, clauses) if op.operator is Operator.CONTRAST]
    sides = [n.split("': ", 1)[0].strip("'") for n in result.not_understood if n.startswith("'")]
    if not contrast or not result.edits or not sides:
        return []
    return [Coverage(normal, (*sides, contrast[0].text), (), (contrast[0],))]


class InterpreterBackend:
    """The ``interpreter`` backend: grammar and lexicon over the catalog's names."""

    name = "interpreter"

    def refine(
        self,
        sem: BehaviorTree,
        request: str,
        catalog: Catalog,
        history: Sequence[str] = (),
        focus: Focus | None = None,
        predict: Predictor | None = None,
        last_request: str | None = None,
    ) -> Interpretation:
        """Interpret ``request`` on the semantic plan ``sem``. ``history`` is accepted for the
        common backend interface and not used: each request is read on its own, as in the paper,
        except for its references to the steps the previous applied request touched ("make it
        slower", "that one", "the new step"), read against ``focus`` (the refiner's) when given, and
        a correction of the last applied request (``last_request``, see :func:`revision_of`).

        ``predict`` (the refiner's plan check, on SemBTs) turns measured amounts into the plan
        change the twin predicts gives them, and scales back a magnitude the reader chose that
        would overflow the container (``amounts.py``)."""
        revision = revision_of(request, last_request)
        if revision is not None and last_request is not None:  # "no, not that one, the step after it"
            at, read = positional(normalize(request), trajectory_steps(sem, focus), focus)
            revision = (revision_of(at, last_request) or revision) if read else revision
        if revision is not None and last_request is None:
            return Interpretation((), sem, (), (), (), question=Question(
                f"'{request.strip()[:120]}' corrects an earlier request, but no change of this session is there to "
                "correct: what should change, and how? (say e.g. 'make step 4 touch the tray')", (),
                (request.strip(),)))
        if revision is not None:
            return Interpretation((), sem, (), (), (), revision=revision)
        # "do the same for the next step": the change itself, read from the two plans (changes.read_change, in
        # _read), whenever the plan before it is known; the last request said again only where it is not
        again = again_of(request, last_request, focus) if focus is None or focus.previous is None else None
        if again is not None:  # "do the same for the next step": the last request, on that step
            result = self._read(sem, again, catalog, focus=None, predict=predict)
            result = replace(result, descriptions=(f"read as '{again}'", *result.descriptions))
            said = again
        else:
            result = self._read(sem, request, catalog, focus=focus, predict=predict)
            said = request
        if predict is None or not result.edits or result.question is not None or result.refusal is not None:
            return result
        stated = result.as_said or _STATED_ANGLE.search(normalize(said.lower())) is not None
        stated = stated or path_edits.exact_copy(normalize(said.lower()))  # a copy is the same poses and times
        fitted = None if stated else amounts.fit(result.edits, sem, catalog, predict)
        if fitted is None:
            return replace(result, as_said=stated)
        checked = validate_tree(fitted.tree, catalog, previous=sem)
        kept = [d for d in result.descriptions if d not in fitted.first]  # spelling, references, strategy
        return replace(result, edits=fitted.edits, tree=checked.tree,
                       descriptions=(*kept, *fitted.applied, fitted.description),
                       repairs=tuple(dict.fromkeys((*result.repairs, *checked.repairs))))

    def _read(self, sem: BehaviorTree, request: str, catalog: Catalog, node: int | None = None,
              focus: Focus | None = None, predict: Predictor | None = None) -> Interpretation:
        """``refine``, on trajectory ``node`` when given (the alternatives of a question about
        which trajectory), else on the trajectory the request's words choose (``families.route``);
        a request whose words choose no trajectory of several refers to the focus's, if any."""
        if not sem.trajectories():
            return Interpretation((), sem, (), (f"'{request[:80]}': the plan has no ExecTrajectory to edit",), ())
        if not sem.is_semantic:
            return Interpretation((), sem, (), ("the plan is numeric (an exeBT); encode it first",), ())
        text = request[:MAX_REQUEST_CHARS]
        state = PlanState(sem, catalog, checked=predict is not None)
        ips_of = {k: catalog.ip_names(t.reference) for k, (_, t) in enumerate(sem.trajectories(), start=1)}
        exact = canonical.parse(text, ips_of)
        if exact is not None:
            state.apply(*exact)
            return self._result(sem, state, catalog)
        which = self._route(state, text, node)
        fam = family_of(state.labels, state.lex, FAMILIES)
        family, can_do, suggestions = fam.name, fam.can_do, fam.suggestions
        names = tuple(sorted({*catalog.names, *(ip for n in catalog.names for ip in catalog.ip_names(n))}))
        original = text.lower()
        text, transcribed = spoken.transcript(text)  # "stab three", "take too seconds": what a recogniser wrote
        text, joined = spoken.join_split(text)  # "the stiff ness": a word a transcript split
        joined = (*transcribed, *joined)
        text, toos = spoken.too_for_to(text)  # "goes to fast": too
        text, tills = spoken.till_for_tilt(text)  # "the till on step 3": tilt
        toos = (*toos, *tills)
        text, step_fixes = spelling.correct_step_numbers(text)  # numbers where numbers stand, before the rest
        step_fixes = (*joined, *toos, *step_fixes)
        text, fixes = spelling.correct(text, spelling.vocabulary(names), spelling.name_words(names))
        text, more_fixes = spelling.correct_phrases(text, tuple(state.lex.ips))
        fixes = tuple(sorted((*fixes, *more_fixes, *step_fixes), key=lambda f: _where_said(f.said, original)))
        state.descriptions.extend(f"read '{f.said}' as '{f.read}'" for f in fixes)
        unresolved = normalize(text)
        if fam is pouring.FAMILY:  # "approach faster and return slower": the parts of a pour
            text, verbs = two_intents.phase_verbs(text.lower())
            state.descriptions.extend(verbs)
        text, resolved = references.resolve(text.lower(), state.labels)
        state.descriptions.extend(r.describe() for r in resolved)
        unpicked = references.unpicked_tilt(text, state.labels)  # "the second to last tilt" of no tilts
        if unpicked is not None:
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=unpicked)
        normal = normalize(text)
        normal, units = two_intents.elided_units(normal)  # "2 s for step 1 and 3 for step 4"
        state.descriptions.extend(units)
        pointed = quantities.directed(normal, state.labels, normalize(state.traj.reference))  # "tilt it down by 10"
        if pointed.question is not None:
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=pointed.question)
        normal = pointed.text
        state.descriptions.extend(pointed.read)
        if fam is pouring.FAMILY:  # "leave the angles alone, just pour less": the amount by time only
            normal, state.keep_angles = pouring.angles_kept(normal, unresolved)
            if state.keep_angles:
                state.descriptions.append("the angles stay as they are")
            normal, read = pouring.angle_words(normal, state.labels, catalog.get(state.traj.object))
            state.descriptions.extend(read)
            state.stated_angles = bool(read)
        normal = join_amount(normal)  # "make step 2 slower. say 4 seconds": the amount of that wish
        excepted = exception_changed(normal)
        if excepted is not None:  # "keep everything except step 2, which should ...": step 2 should ...
            state.descriptions.append(f"read '{normal}' as '{excepted}'")
            normal = excepted
        alone = negation.only_set_aside(normal)
        if alone is not None:  # "forget about step 2": no change, or delete it?
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=Question(
                f"'{request.strip()[:120]}' asks for no change to {alone}: should "
                f"{'they' if alone.startswith('steps') else 'it'} be deleted, or what should change?", (), (normal,),
                (f"delete {alone}",)))
        aside = negation.set_aside(normal)
        if aside is not None and not aside.sure:  # "ignore step 2, make step 3 slower": not touched, or dropped?
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=Question(
                f"Should {aside.steps} stay as it is (you set it aside), or be deleted? Did you mean: "
                f"{aside.text}? (to delete it, say 'delete {aside.steps}')", (), (normal,), (aside.text,)))
        if aside is not None:  # "forget about step 2, make step 3 touch": step 2 stays as it is
            state.descriptions.append(f"read '{normal}' as '{aside.text}'")
            normal = aside.text
        unrotated = removed_setting(normal)
        if unrotated is not None:  # "skip the rotation on step 2": the rotation goes, not the step
            state.descriptions.append(f"read '{normal.strip()}' as '{unrotated.strip()}'")
            normal = unrotated
        heard = complaints.read(normal, state.labels, [w.duration_s for w in state.traj.waypoints], state.lex,
                                normalize(state.traj.reference), fam is pouring.FAMILY,
                                pour_onset_deg(catalog.get(state.traj.object)) if fam is pouring.FAMILY else None)
        if heard is not None and heard.question is not None:  # "it never goes near the center": add it where?
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=heard.question)
        if heard is not None:  # "it keeps stabbing into the tray": the steps below it should touch it
            state.descriptions.append(f"read '{normal.strip()}' as '{heard.request}'")
            normal = heard.request
        unsaid = unspecified_change(normal, fam is pouring.FAMILY) or retry_after_judgement(normal) or \
            unspecified_place(normal)
        unsaid = unsaid or quantities.value_range(normal)  # "between 2 and 3 s": which value?
        unsaid = unsaid or quantities.task_time(normal, state.labels)  # "the pour should take 3 s": in all?
        unsaid = unsaid or negation.unit_mismatch(normal)  # "never tilt past 3 seconds": degrees or time?
        unsaid = unsaid or quantities.pause(normal, state.labels, [w.duration_s for w in state.traj.waypoints])
        unsaid = unsaid or negation.path_bound(normal, state.n)  # "do not go past step 3": end there?
        unsaid = unsaid or negation.denied_step_pronoun(normal)  # "not step 1, make it touch": which step?
        if unsaid is not None:  # "adjust the speed a little": which way, and how much?
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=unsaid)
        if which and focus is not None and node is None and len(which) == len(sem.trajectories()) and \
                references.resolve_focus(normal, focus, len(state.tree.trajectories()[focus.trajectory - 1][1]
                                                            .waypoints)).resolved:
            state.node, which = focus.trajectory, ()  # "make it slower": the trajectory the last change touched
        on_focus = focus if focus is not None and (len(sem.trajectories()) == 1 or focus.trajectory == state.node) \
            else None
        normal = more_of_the_change(normal, on_focus, state.tree)  # "go a little further than that": that step
        again = changes.read_change(normal, on_focus, state.tree)
        if again is None and on_focus is not None:  # "same for the last one", "now the opening move too"
            at, by_place = positional(normal, state.n, on_focus)
            again = changes.read_change(at, on_focus, state.tree) if at != normal else None
            if again is not None and again.question is None:
                state.descriptions.extend(r.describe() for r in by_place)
        if again is not None:  # "do the same for the next step", "put it back how it was"
            if again.question is not None:
                return Interpretation((), sem, (), (), (), question=again.question)
            state.apply(*again.ops)
            state.descriptions.extend(again.descriptions)
            if again.then is None:
                return self._result(sem, state, catalog)
            normal = again.then  # "not faster, I meant slower": the revision, read on the restored steps
        normal, placed_as_before = focus_place(normal, on_focus, state.labels)  # "put step 5 at that corner too"
        state.descriptions.extend(placed_as_before)
        focused = references.resolve_focus(normal, on_focus, state.n)
        if focused.question is not None:
            return Interpretation((), sem, (), (), (), question=focused.question)
        normal = focused.text
        state.descriptions.extend(r.describe() for r in focused.resolved)
        normal, once = path_edits.approach_once(normal, state.n, state.after_approach()[0] if state.n else 1)
        state.descriptions.extend(once)  # "twice through the wiping, the approach only once": no condition
        normal, factor = path_edits.multiplied(normal)  # "give step 2 triple its time": no unknown verb
        state.descriptions.extend(factor)
        normal, speed = repetition.speed_factor(normal)  # "speed it up 1.5 times": a factor, not 2 runs
        state.descriptions.extend(speed)
        normal, runs = repetition.more_runs(normal)  # "give it another pass", "one more go": the task once more
        state.descriptions.extend(runs)
        normal, compared = equatives(normal, state.n)  # "as long as the step after it", "where step 1 is"
        state.descriptions.extend(r.describe() for r in compared)
        at_points, point_names = [normalize(label.ip) for label in state.labels], tuple(map(normalize, state.lex.ips))
        for rewrite in (generic_places, occurrences, middle_one, steps_between):  # "instead of the corner"; "of the
            # two ..., the later one"; "the one in the middle"; "the steps in between the first and the last"
            read_in_plan = rewrite(normal, at_points, point_names)
            if read_in_plan.unsettled:
                return Interpretation((), sem, tuple(state.descriptions), read_in_plan.unsettled, (), question=Question(
                    f"{'; '.join(read_in_plan.unsettled)}: which steps do you mean? (say their numbers)", (),
                    read_in_plan.unsettled))
            normal = read_in_plan.text
            state.descriptions.extend(r.describe() for r in read_in_plan.resolved)
        normal, described = described_steps(normal, [label.angle_deg if label.axis == "tilting" else 0
                                                     for label in state.labels])  # "whichever step sits at X"
        state.descriptions.extend(r.describe() for r in described)
        partial = unsettled_partial_tilt(normal, [label.angle_deg if label.axis == "tilting" else 0
                                                  for label in state.labels])  # "the in-between tilt": none
        if partial is not None:
            return Interpretation((), sem, tuple(state.descriptions), (partial,), (), question=Question(
                f"{partial}: which step do you mean? (say its number)", (), (partial,)))
        main = condition(normal)
        frame = conditions.read(normal, sem, conditional=main is not None)
        if frame is not None:
            return self._conditioned(sem, frame, catalog)
        if main is not None:
            return self._condition(sem, request, main, catalog)
        placed = placing.read(normal, sem, catalog)
        if isinstance(placed, Refusal):
            return Interpretation((), sem, (), (), (), refusal=placed)
        refused = refusal(normal, scope_of(sem, catalog, family, can_do), catalog, state.lex)
        if refused is not None and (placed is None or (refused.out_of_scope != PLACING and not set(
                refused.out_of_scope) <= set(catalog.names))):
            return Interpretation((), sem, (), (), (), refusal=refused)  # "put it back in the bucket": no bucket
        if placed is not None:
            state.apply(placed)
            return self._result(sem, state, catalog)
        wanted = amounts.read_measured(normal) if fam is pouring.FAMILY and predict is not None else None
        if wanted is not None and predict is not None:
            reached = amounts.reach(wanted, state.tree, catalog, state.node, predict)
            if isinstance(reached, Question):
                return Interpretation((), sem, tuple(state.descriptions), (), (), question=reached)
            state.apply(*reached.edits)
            state.descriptions.append(reached.description)
            return self._result(sem, state, catalog)
        measured = pouring.measured_amount(normal) if fam is pouring.FAMILY else None
        if measured is not None and predict is not None:  # a cup of unknown size
            return Interpretation((), sem, (), (), (), question=Question(
                f"I do not know how much '{measured}' is: say it in ml or as a part of the glass ('half a "
                "glass'). Pour less or more than now?", (), (measured,), ("pour less water", "pour more water")))
        if measured is not None:
            return Interpretation((), sem, (), (), (), question=Question(
                f"I cannot pour a measured amount ('{measured}') without the digital twin's prediction (it needs "
                "the vision plan): the plan knows how far and how long the jug tilts, not how much flows. Pour "
                "less or more than now?", (), (measured,),
                ("pour less water", "pour more water")))
        if _REPAIR.match(normal) and not re.search(r"\bstep \d|\bsteps \d", normal) and re.search(
                r"\b(?:it|that|this|that 1|this 1|the same)\b", normal):
            return Interpretation((), sem, (), (), (), question=Question(
                f"'{request.strip()[:120]}' corrects an earlier request, which I do not see: which step should "
                "change, and how? (say e.g. 'make step 4 touch the tray')", (), (request.strip(),), suggestions))
        if which:
            return self._each(sem, request, catalog, state, which, normal) or \
                self._which(sem, request, catalog, state, which)
        planner = ClausePlanner(state)
        touching_before = sum(l.vertical == "touching" for l in state.labels)
        objects = frozenset(w for _, t in sem.trajectories() for n in (t.object, t.reference)
                            for w in re.findall(r"[a-z]+", n))
        gaps: list[Coverage] = []
        ambiguous: list[tuple[str, tuple[str, ...]]] = []
        points = [normalize(ip) for ip in state.lex.ips]
        n0 = state.n
        node0 = state.node
        steps_before = [(w.target, w.duration_s) for w in state.traj.waypoints]
        stiffness_before = state.traj.stiffness
        normal, relative = references.resolve_normal(normal, state.labels, points, objects, state.lex)
        state.descriptions.extend(r.describe() for r in relative)
        bound = negation.duration_bound(normal, [w.duration_s for w in state.traj.waypoints])
        if bound is not None and bound.question is not None:  # "step 2 should not take more than 3 s": it does not
            return Interpretation((), sem, (*state.descriptions, bound.said), (), (), question=Question(
                bound.question, (bound.said,), ()))
        if bound is not None and bound.text is not None:  # "none of the steps should take longer than 1.5 s"
            state.descriptions.append(bound.said)
            normal = bound.text
        normal, there = two_intents.there_too(normal, points)  # "start over the right rim, finish there too"
        state.descriptions.extend(there)
        normal, whole_time = two_intents.whole_time_clause(normal)  # "slow step 2, it should touch the whole time"
        state.descriptions.extend(whole_time)
        normal, ellipsis = two_intents.elliptic(normal)  # "make 2 slower and 4 too"
        state.descriptions.extend(ellipsis)
        normal, subject = two_intents.shared_subject(normal)  # "step 4 should touch and take 3 s"
        state.descriptions.extend(subject)
        normal, phased = phases.resolve(normal, state.labels, normalize(state.traj.reference))  # "the way back"
        state.descriptions.extend(r.describe() for r in phased)
        mismatched = path_edits.mismatched_values(normal, state.n)  # "durations 2, 3 s for steps 1 to 3"
        if mismatched is not None:
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=mismatched)
        normal, reordered, order_question = path_edits.kind_order(normal, state.labels)  # "the corners in reverse"
        if order_question is not None:
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=order_question)
        state.descriptions.extend(reordered)
        normal, started, start_question = path_edits.start_at(normal, state.labels, state.lex)  # "start at X instead"
        if start_question is not None:
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=start_question)
        state.descriptions.extend(started)
        normal, ordered, visit_question = path_edits.visit_order(normal, state.labels, state.lex)  # "X first"
        if visit_question is not None:
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=visit_question)
        state.descriptions.extend(ordered)
        normal, stretched = path_edits.rewrite(normal, state.labels, [w.duration_s for w in state.traj.waypoints],
                                                    state.lex)  # "the A to B part twice"
        state.descriptions.extend(stretched)
        normal, distributed = two_intents.distribute(normal)  # "tilt less on step 2 but more on step 3"
        normal, amounted = quantities.resolve(normal, state.labels, [w.duration_s for w in state.traj.waypoints])
        state.descriptions.extend((*distributed, *amounted))
        picked = unread_tilt_superlative(normal, [label.angle_deg if label.axis == "tilting" else 0
                                                  for label in state.labels])  # "the lowest tilt": which?
        unread = picked or unread_neighbour(normal)  # "the move just before the middle of the tray": which step?
        if unread is not None:
            return Interpretation((), sem, tuple(state.descriptions), (unread,), (), question=Question(
                f"{unread}: which step do you mean? (say its number)", (), (unread,)))
        point_words = frozenset(w for ip in points for w in re.findall(r"[a-z]+", ip)) - {"point", "mid"}
        unplaced_new = unplaced.ask(normal, state.labels, point_words | {"middle", "centre", "midpoint"})
        if unplaced_new is not None:  # "add a step between steps 1 and 2, tilted -15": at which point?
            return Interpretation((), sem, tuple(state.descriptions), (), (), question=unplaced_new)
        named: tuple[StepRef, ...] = ()
        said_clauses = clauses_of(normal, points, lambda said: self._complement(said, state, n0))
        for clause_text in said_clauses:
            clause = parse_clause(clause_text, state.lex)
            if named and not clause.steps and not clause.targets and two_intents.IT_SUBJECT.search(clause_text):
                clause_text = two_intents.IT_SUBJECT.sub(rf"\1{_steps_said(named)}", clause_text)
                clause = parse_clause(clause_text, state.lex)  # "make step 2 slower and it should also touch"
            if named and not clause.steps and not clause.targets and _IT_OBJECT.search(clause_text):
                clause_text = _IT_OBJECT.sub(rf"\1 {_steps_said(named)}", clause_text)
                clause = parse_clause(clause_text, state.lex)  # "tilt step 3 further and make it quicker"
            if named and not clause.steps and not clause.targets and repetition.REPEATED_THEM.search(clause_text):
                clause_text = repetition.REPEATED_THEM.sub(rf"\1 {_steps_said(named)}", clause_text)
                clause = parse_clause(clause_text, state.lex)  # "make steps 2 and 3 slower and repeat them twice"
            named = tuple(r for r in clause.steps if r.kind in ("index", "range")) or named
            before = len(state.edits)
            clause = planner.clause(clause)
            amount = pouring.is_pouring(state.labels) and pouring.read_amount(clause.text, state.traj.object) \
                is not None
            inserted = any(isinstance(e, Insert | ReplaceRange) for e in state.edits[before:])
            gap = coverage(clause, state.lex, objects, amount, inserted, clause.text in planner.amounts_read)
            other = OTHERS.search(clause_text)
            if other is not None:  # "and the other one too": which steps are "the other"? (not a function word)
                gap = replace(gap, missed=(*gap.missed, other.group(0)))
            if gap.missed or (gap.unknown and len(state.edits) == before):
                gaps.append(gap)
            ambiguous += [(r.text, r.candidates) for r in clause.ips
                          if r.ip is None and len(r.candidates) > 1 and r.role != "relation"]
        planner.finish(touching_before)
        if state.edits and state.node == node0:  # the guard: nothing said explicitly is left out silently
            whole = any(not isinstance(e, _STEP_EDITS) or getattr(e, "node", node0) != node0 for e in state.edits)
            after = [(w.target, w.duration_s) for w in state.traj.waypoints]
            addressed = frozenset(k for e in state.edits for k in _addressed(e, len(after)))
            left = unmet(normal, steps_before, after, state.origin[node0], whole, addressed)
            if left.missed:
                gaps.append(Coverage(normal, left.missed, ()))
            crossed = contradicted(unresolved, steps_before, after, state.origin[node0],
                                   (stiffness_before, state.traj.stiffness), fam is pouring.FAMILY)
            if crossed:  # the second guard: the edits go against the direction the words ask for
                return Interpretation((), sem, tuple(state.descriptions), (), (), question=contradiction_question(
                    request, crossed, state.descriptions, canonical.render(list(state.edits)), state.traj.reference))
            scoped = step_scope.widened(unresolved, steps_before, after, state.origin[node0], point_words,
                                        request)
            if scoped is not None:  # the third guard: the edits change steps the words do not name
                return Interpretation((), sem, tuple(state.descriptions), (), (), question=step_scope.scope_question(
                    request, scoped, state.descriptions, canonical.render(list(state.edits)), step_scope.restricted(
                        scoped, steps_before, after, state.origin[node0], node0,
                        (stiffness_before, state.traj.stiffness))))
        if not state.edits and only_judges(normal):
            state.descriptions.append("the request only judges the plan: nothing to change")
        result = self._result(sem, state, catalog)
        gaps += _contrast_gap(normal, said_clauses, result)
        dropped = path_edits.unread_count(normal, result.edits)  # "wipe the tray 3 times": no repetition read
        if dropped is not None:
            gaps.append(Coverage(normal, (dropped,), ()))
        if not result.edits and not result.descriptions and not _VAGUE.search(normal):
            refused = unknown_action(normal, state.lex, frozenset(
                n for _, t in sem.trajectories() for n in (t.object, t.reference)))
            if refused is not None:
                return Interpretation((), sem, (), (), (), refusal=replace(refused, can_do=can_do))
        question = self._question(request, normal, result, gaps, ambiguous, suggestions) or \
            unplaced_question(state.unplaced, result)
        if question is None and not result.edits and result.descriptions and not only_judges(normal):
            question = path_edits.nothing_changes(request, result.descriptions, suggestions)  # not an error
        if question is not None:
            return Interpretation((), sem, result.descriptions, result.not_understood, (), question=question)
        return result

    @staticmethod
    def _route(state: PlanState, text: str, node: int | None) -> tuple[int, ...]:
        """Put ``state`` on the trajectory the request edits; returns the candidates to ask
        between when its words choose none or several of a plan's trajectories (else empty).

        The rule (``families.route``): the objects named, else the words of a task family; a
        request that names no family, or fits several trajectories, is asked about, never
        given to the first trajectory silently."""
        trajectories = state.tree.trajectories()
        if len(trajectories) < 2:
            return ()
        routes = []
        for k in range(1, len(trajectories) + 1):
            state.node = k
            t = state.traj
            routes.append(Route(k, t.object, t.reference, family_of(state.labels, state.lex, FAMILIES)))
        state.routes = tuple(routes)
        if node is not None:
            state.node = node
            return ()
        names = tuple(sorted({*state.catalog.names,
                              *(ip for n in state.catalog.names for ip in state.catalog.ip_names(n))}))
        said = normalize(spelling.correct(text, spelling.vocabulary(names))[0].lower())
        hits = route(said, state.routes)
        state.node = hits[0] if hits else 1
        return hits if len(hits) > 1 else () if hits else tuple(range(1, len(trajectories) + 1))

    def _each(self, sem: BehaviorTree, request: str, catalog: Catalog, state: PlanState,
              candidates: tuple[int, ...], normal: str) -> Interpretation | None:
        """A request whose words fit several trajectories alike ("press more softly" on a plan
        that wipes the tray twice) and that names no step: what it says holds for each of them,
        so it is read on each and applied to all. None (ask which) when the words name no
        trajectory, when it names steps (step 3 of which?), or when a reading is not sure."""
        if len(route(normal, state.routes)) < 2 or _NAMES_STEP.search(normal):
            return None
        edits: list[EditOp] = []
        descriptions: list[str] = []
        for k in candidates:
            reading = self._read(sem, request, catalog, node=k)
            if not reading.understood or not reading.edits or reading.not_understood or any(
                    getattr(e, "node", None) != k for e in reading.edits):
                return None
            edits += reading.edits
            descriptions += [f"trajectory {k}: {d}" for d in reading.descriptions]
        combined = PlanState(sem, catalog)
        if not combined.apply(*edits):
            return None
        combined.descriptions[:] = descriptions
        return self._result(sem, combined, catalog)

    def _which(self, sem: BehaviorTree, request: str, catalog: Catalog, state: PlanState,
               candidates: tuple[int, ...]) -> Interpretation:
        """Ask which trajectory a request edits; each alternative is the request read on one of
        ``candidates``, in the canonical language (it applies without asking)."""
        alternatives: list[str] = []
        for k in candidates:
            reading = self._read(sem, request, catalog, node=k)
            said = canonical.render(list(reading.edits)) if reading.understood and reading.edits else None
            if said:
                alternatives.append(said)
            elif reading.question is not None:  # offered requests that themselves choose one trajectory
                alternatives += [a for a in reading.question.alternatives if len(route(a, state.routes)) == 1]
        routes = {r.node: r for r in state.routes}
        listed = "; ".join(f"{k}: the {routes[k].object} over the {routes[k].reference} ({routes[k].family.name})"
                           for k in candidates)
        return Interpretation((), sem, (), (), (), question=Question(
            f"The plan has {len(routes)} trajectories and '{request.strip()[:120]}' could change "
            f"{'any' if len(candidates) > 2 else 'either'} of these: {listed}. Which one? (name its object or task, "
            "e.g. 'the " + routes[candidates[0]].reference + "')", (), (request.strip(),),
            tuple(dict.fromkeys(alternatives))))

    @staticmethod
    def _complement(said: list[str], state: PlanState, n0: int) -> str | None:
        """The steps of the plan before the request (``n0`` of them) that none of the clauses
        ``said`` names, as text."""
        named: set[int] = set()
        for text in said:
            for r in parse_clause(text, state.lex).steps:
                if r.kind == "index":
                    named.add(r.start)
                elif r.kind == "range":
                    named.update(range(r.start, (r.end or n0) + 1))
                elif r.kind == "last":
                    named.add(n0 - r.start + 1)
                elif r.kind == "tail":
                    named.update(range(max(1, n0 - r.start + 1), n0 + 1))
                else:
                    return None  # "all", "except", "where": no complement to take
        rest = [i for i in range(1, n0 + 1) if i not in named]
        return references.steps_text(rest) if named and rest else None

    def _conditioned(self, sem: BehaviorTree, frame: conditions.ConditionFrame, catalog: Catalog) -> Interpretation:
        """A condition the plan's condition nodes can test: the rest of the request (read on its
        own) and then the condition node, in one version."""
        state = PlanState(sem, catalog)
        if frame.rest:
            rest = self.refine(sem, frame.rest, catalog)
            if rest.question is not None or rest.refusal is not None or not rest.edits:
                alternative = canonical.render([frame.op])
                return Interpretation((), sem, (), (), (), question=Question(
                    f"I understood the condition ('{frame.said}') but not what '{frame.rest}' should change. "
                    "Add only the condition?", rest.descriptions, (frame.rest,),
                    (alternative,) if alternative else ()))
            state.apply(*rest.edits)
            state.descriptions[:] = rest.descriptions
            state.not_understood[:] = rest.not_understood
        state.apply(frame.op)
        return self._result(sem, state, catalog)

    def _condition(self, sem: BehaviorTree, request: str, main: str, catalog: Catalog) -> Interpretation:
        """A request with a condition: the plan cannot test conditions yet, so ask whether to apply
        the rest of it unconditionally."""
        rest = self.refine(sem, main, catalog) if main else None
        alternatives: tuple[str, ...] = ()
        if rest is not None and rest.edits and rest.question is None and rest.refusal is None:
            alternatives = tuple(a for a in (canonical.render(list(rest.edits)),) if a)
        text = ("the plan can test two conditions: that an object it uses is there ('only pour if the glass is "
                "there') and that the gripper still holds an object ('if the sponge slips, grasp it again'); "
                "this condition is neither, so the plan would run the same sequence every time.")
        text += " Apply the rest without the condition?" if alternatives else " Nothing was changed."
        return Interpretation((), sem, (), (), (), question=Question(
            text, rest.descriptions if rest is not None else (), (request.strip(),), alternatives))

    @staticmethod
    def _result(sem: BehaviorTree, state: PlanState, catalog: Catalog) -> Interpretation:
        repairs: tuple[str, ...] = ()
        if not state.edits:
            tree = sem
        else:
            checked = validate_tree(state.tree, catalog, previous=sem)
            tree, repairs = checked.tree, checked.repairs
        return Interpretation(tuple(state.edits), tree, tuple(state.descriptions), tuple(state.not_understood),
                              repairs, as_said=state.stated_angles)

    @staticmethod
    def _question(request: str, normal: str, result: Interpretation, gaps: list[Coverage],
                  ambiguous: list[tuple[str, tuple[str, ...]]], suggestions: tuple[str, ...]) -> Question | None:
        understood = result.descriptions
        if ambiguous:
            said, candidates = ambiguous[0]
            alternatives = tuple(re.sub(rf"\b(?:the )?{re.escape(said)}\b", f"the {c}", normal, count=1)
                                 for c in candidates)
            return Question(f"'{said}' could be {' or '.join(f'the {c}' for c in candidates)}: which one?",
                            understood, (said,), alternatives)
        missed = tuple(dict.fromkeys(w for g in gaps for w in g.missed))
        if not missed and result.edits:  # a whole clause that led to nothing, next to one that did
            missed = tuple(n.strip("'") for n in result.not_understood if n.startswith("'") and n.endswith("'"))
        if missed and result.edits:
            applied = canonical.render(list(result.edits))
            alternatives = (applied,) if applied else ()
            operators = {op.text: op for g in gaps for op in g.operators}
            words_ = [w for w in missed if w not in operators]
            said = (f"not what {', '.join(repr(w) for w in words_)} should change" if words_ else "") + (
                " and " if words_ and operators else "") + (
                f"my reading leaves out {', '.join(op.describe() for op in operators.values())}, which may change "
                "what you meant" if operators else "")
            return Question(
                f"I understood {'; '.join(understood) or 'part of it'}, but {said}. Apply only what I understood?",
                understood, missed, alternatives)
        if result.edits or (understood and not result.not_understood):
            return None
        unknown = tuple(dict.fromkeys(w for g in gaps for w in (*g.missed, *g.unknown)))
        reasons = [n.split("': ", 1)[1] for n in result.not_understood if n.startswith("'") and "': " in n]
        if reasons and not unknown:  # a clause that was read but cannot be done as said: say why
            return Question(f"'{request.strip()[:200]}': {reasons[0]}. Did you mean one of these?", understood,
                            tuple(result.not_understood), suggestions)
        vague = _VAGUE.search(normal) is not None
        what = "what should change" if vague or not unknown else f"what {', '.join(repr(w) for w in unknown)} means"
        return Question(f"I do not know {what} in '{request.strip()[:200]}'. Did you mean one of these?",
                        understood, unknown or tuple(result.not_understood), suggestions)


__all__ = ["FAMILIES", "Interpretation", "InterpreterBackend"]
