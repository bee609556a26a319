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
from replan.catalog import Catalog
from replan.semantic import validate_tree

from ..backend import Focus, Question, Refusal
from ..edits import EditOp, Insert, ReplaceRange
from . import canonical, changes, cleaning, conditions, explicit, placing, pouring, references, spelling
from .coverage import Coverage, coverage
from .families import Route, TaskFamily, family_of, route
from .grammar import parse_clause
from .planner import ClausePlanner
from .scope import PLACING, condition, refusal, scope_of, unknown_action
from .state import PlanState
from .structure import OTHERS, clauses_of, only_judges
from .text import normalize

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

    @property
    def understood(self) -> bool:
        return self.question is None and self.refusal is None and (
            bool(self.edits) or (bool(self.descriptions) and not self.not_understood))


FAMILIES: tuple[TaskFamily, ...] = (pouring.FAMILY, placing.FAMILY, cleaning.FAMILY, explicit.FAMILY)
"""The task families, most specific first (a task module adds its family here)."""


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
    ) -> Interpretation:
        """Interpret ``request`` on the semantic plan ``sem``. ``history`` is accepted for the
        common backend interface and not used: each request is read on its own, as in the paper,
        except for its references to the steps the previous applied request touched ("make it
        slower", "that one", "the new step"), read against ``focus`` (the refiner's) when given."""
        return self._read(sem, request, catalog, focus=focus)

    def _read(self, sem: BehaviorTree, request: str, catalog: Catalog, node: int | None = None,
              focus: Focus | None = None) -> Interpretation:
        """``refine``, on trajectory ``node`` when given (the alternatives of a question about
        which trajectory), else on the trajectory the request's words choose (``families.route``);
        a request whose words choose no trajectory of several refers to the focus's, if any."""
        if not sem.trajectories():
            return Interpretation((), sem, (), (f"'{request[:80]}': the plan has no ExecTrajectory to edit",), ())
        if not sem.is_semantic:
            return Interpretation((), sem, (), ("the plan is numeric (an exeBT); encode it first",), ())
        text = request[:MAX_REQUEST_CHARS]
        state = PlanState(sem, catalog)
        ips_of = {k: catalog.ip_names(t.reference) for k, (_, t) in enumerate(sem.trajectories(), start=1)}
        exact = canonical.parse(text, ips_of)
        if exact is not None:
            state.apply(*exact)
            return self._result(sem, state, catalog)
        which = self._route(state, text, node)
        fam = family_of(state.labels, state.lex, FAMILIES)
        family, can_do, suggestions = fam.name, fam.can_do, fam.suggestions
        names = tuple(sorted({*catalog.names, *(ip for n in catalog.names for ip in catalog.ip_names(n))}))
        text, fixes = spelling.correct(text, spelling.vocabulary(names))
        text, more_fixes = spelling.correct_phrases(text, tuple(state.lex.ips))
        text, step_fixes = spelling.correct_step_numbers(text)
        fixes = (*fixes, *more_fixes, *step_fixes)
        state.descriptions.extend(f"read '{f.said}' as '{f.read}'" for f in fixes)
        text, resolved = references.resolve(text.lower(), state.labels)
        state.descriptions.extend(r.describe() for r in resolved)
        normal = normalize(text)
        if which and focus is not None and node is None and len(which) == len(sem.trajectories()) and \
                references.resolve_focus(normal, focus, len(state.tree.trajectories()[focus.trajectory - 1][1]
                                                            .waypoints)).resolved:
            state.node, which = focus.trajectory, ()  # "make it slower": the trajectory the last change touched
        on_focus = focus if focus is not None and (len(sem.trajectories()) == 1 or focus.trajectory == state.node) \
            else None
        again = changes.read_change(normal, on_focus, state.tree)
        if again is not None:  # "do the same for the next step", "put it back how it was"
            if again.question is not None:
                return Interpretation((), sem, (), (), (), question=again.question)
            state.apply(*again.ops)
            state.descriptions.extend(again.descriptions)
            if again.then is None:
                return self._result(sem, state, catalog)
            normal = again.then  # "not faster, I meant slower": the revision, read on the restored steps
        focused = references.resolve_focus(normal, on_focus, state.n)
        if focused.question is not None:
            return Interpretation((), sem, (), (), (), question=focused.question)
        normal = focused.text
        state.descriptions.extend(r.describe() for r in focused.resolved)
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
        measured = pouring.measured_amount(normal) if fam is pouring.FAMILY else None
        if measured is not None:
            return Interpretation((), sem, (), (), (), question=Question(
                f"I cannot pour a measured amount ('{measured}') yet: the plan knows how far and how long the "
                "jug tilts, not how much flows. Pour less or more than now?", (), (measured,),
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
        normal, relative = references.resolve_normal(normal, state.labels, points, objects, state.lex)
        state.descriptions.extend(r.describe() for r in relative)
        for clause_text in clauses_of(normal, points, lambda said: self._complement(said, state, n0)):
            clause = parse_clause(clause_text, state.lex)
            before = len(state.edits)
            clause = planner.clause(clause)
            amount = pouring.is_pouring(state.labels) and pouring.read_amount(clause.text, state.traj.object) \
                is not None
            inserted = any(isinstance(e, Insert | ReplaceRange) for e in state.edits[before:])
            gap = coverage(clause, state.lex, objects, amount, inserted)
            other = OTHERS.search(clause_text)
            if other is not None:  # "and the other one too": which steps are "the other"? (not a function word)
                gap = replace(gap, missed=(*gap.missed, other.group(0)))
            if gap.missed or (gap.unknown and len(state.edits) == before):
                gaps.append(gap)
            ambiguous += [(r.text, r.candidates) for r in clause.ips
                          if r.ip is None and len(r.candidates) > 1 and r.role != "relation"]
        planner.finish(touching_before)
        if not state.edits and only_judges(normal):
            state.descriptions.append("the request only judges the plan: nothing to change")
        result = self._result(sem, state, catalog)
        if not result.edits and not result.descriptions and not _VAGUE.search(normal):
            refused = unknown_action(normal, state.lex, frozenset(
                n for _, t in sem.trajectories() for n in (t.object, t.reference)))
            if refused is not None:
                return Interpretation((), sem, (), (), (), refusal=replace(refused, can_do=can_do))
        question = self._question(request, normal, result, gaps, ambiguous, suggestions)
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
                              repairs)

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
            return Question(
                f"I understood {'; '.join(understood) or 'part of it'}, but not what "
                f"{', '.join(repr(w) for w in missed)} should change. Apply only what I understood?",
                understood, missed, alternatives)
        if result.edits or (understood and not result.not_understood):
            return None
        unknown = tuple(dict.fromkeys(w for g in gaps for w in (*g.missed, *g.unknown)))
        vague = _VAGUE.search(normal) is not None
        what = "what should change" if vague or not unknown else f"what {', '.join(repr(w) for w in unknown)} means"
        return Question(f"I do not know {what} in '{request.strip()[:200]}'. Did you mean one of these?",
                        understood, unknown or tuple(result.not_understood), suggestions)


__all__ = ["FAMILIES", "Interpretation", "InterpreterBackend"]
