"""The paraphrase suite's file format (``eval/paraphrase/{dev,heldout}/*.yaml``): user YAML, so
pydantic with ``extra="forbid"`` and closed vocabularies.

Each case names a start plan (a bundled example), optional ``before`` requests applied first
(their being applied is a precondition), the request, its category and an objective
expectation. The expectation says which outcome kinds are acceptable (``must: ask``,
``must: refuse``, ``may: [ask]``) and, when an applied edit is acceptable, the checks the
resulting plan must pass: on its labels, its semantics (contact cells of the tray), or the twin.

Every index ``at`` / ``from`` / ``to`` counts target poses (TPs) from 1 in execution order across
the plan's trajectories of the start plan's manipulated object (Repeat decorators unrolled);
negative indices count from the end (-1 = the last TP). "start" always means the plan the
request is applied to: the start plan after the ``before`` requests.
"""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Discriminator, Field, Tag, ValidationError, model_validator

from replan.bt.model import Stiffness
from replan.bt.payload import Axis, Vertical
from replan.examples import EXAMPLE_NAMES
from replan.safeyaml import load_yaml_file

from .judges import ALL_CELLS
from .spec import MAX_EVAL_BYTES, EvalError, Suite, load_suite


class Category(StrEnum):
    """The kinds of phrasing the suite samples (docs/evaluation.md)."""

    TYPOS = "typos"
    SPEECH = "speech"
    NUMBER_WORDS = "number_words"
    NEGATION = "negation"
    RELATIVE = "relative"
    TWO_INTENTS = "two_intents"
    POLITENESS = "politeness"
    COMPLAINTS = "complaints"
    QUANTITIES = "quantities"
    PATH_EDITS = "path_edits"
    VAGUE = "vague"
    OUT_OF_SCOPE = "out_of_scope"
    REPETITION = "repetition"


Half = Literal["dev", "heldout"]
AnswerKind = Literal["ask", "refuse"]
Compare = Literal["less", "greater", "equal"]


def _known_cell(name: str) -> str:
    if name not in ALL_CELLS:
        raise ValueError(f"unknown cell '{name}'; known: {', '.join(sorted(ALL_CELLS))}")
    return name


Cell = Annotated[str, AfterValidator(_known_cell)]
"""A cell of the tray's 3x3 grid, e.g. ``bottom-left`` (the grid of :func:`replan.eval.judges.grid_cells`)."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True, use_attribute_docstrings=True)


def _nonzero(i: int) -> int:
    if i == 0:
        raise ValueError("TP indices count from 1 (or from -1 at the end); 0 is not an index")
    return i


class LabelSpec(_Strict):
    """Label components a TP must have; unset ones are not checked."""

    ip: str | None = None
    vertical: Vertical | None = None
    axis: Axis | None = None
    angle: int | None = None
    abs_angle_min: int | None = None
    """|angle| >= this [deg] (pouring: tilted at least this far, either sign)."""
    abs_angle_max: int | None = None


class TPSpec(LabelSpec):
    """``tp``: the TP at ``at`` has these label components; ``same_as_start``: equal to the start's
    TP at ``start_at`` (default ``at``), label and duration."""

    at: int
    same_as_start: bool = False
    start_at: int | None = None

    @model_validator(mode="after")
    def _check(self) -> TPSpec:
        _nonzero(self.at)
        if self.start_at is not None:
            _nonzero(self.start_at)
        return self


class SpanSpec(LabelSpec):
    """``tps``: every TP from ``from`` to ``to`` (inclusive) has these label components."""

    from_: int = Field(1, alias="from")
    to: int = -1

    @model_validator(mode="after")
    def _check(self) -> SpanSpec:
        _nonzero(self.from_)
        _nonzero(self.to)
        return self


class CountSpec(_Strict):
    """``count``: the number of TPs (``eq``, bounds, or against the start plan's)."""

    eq: int | None = None
    min: int | None = None
    max: int | None = None
    than_start: Compare | None = None


class DurationSpec(_Strict):
    """``duration``: duration_i [s] of the TP at ``at`` against the start's TP ``start_at``
    (default ``at``), or equal to ``seconds`` (within 0.05 s); without ``at`` the time of the
    whole sequence. ``less``/``greater``: strictly."""

    than_start: Compare | None = None
    seconds: float | None = Field(None, gt=0)
    at: int | None = None
    start_at: int | None = None

    @model_validator(mode="after")
    def _check(self) -> DurationSpec:
        if (self.than_start is None) == (self.seconds is None):
            raise ValueError("give one of 'than_start' or 'seconds'")
        if self.at is not None:
            _nonzero(self.at)
        return self


class IPSpec(_Strict):
    """``ips``: the sequence of IPs: exactly ``eq``; ``contains`` as an ordered subsequence;
    none of ``excludes``."""

    eq: tuple[str, ...] | None = None
    contains: tuple[str, ...] = ()
    excludes: tuple[str, ...] = ()


class CellSpec(_Strict):
    """``cells``: cells of the tray's 3x3 grid crossed by the contact path (consecutive touching
    TPs, decoded against the vision plan)."""

    all: bool = False
    include: tuple[Cell, ...] = ()
    exclude: tuple[Cell, ...] = ()
    min: int | None = Field(None, ge=0, le=9)


class RepeatSpec(_Strict):
    """``repeated``: the start's TPs ``from``..``to`` (labels) run, one after the other, at least
    ``times`` times in the executed sequence (a Repeat node or copied TPs both qualify)."""

    from_: int = Field(alias="from")
    to: int
    times: int = Field(ge=2)


class PouredSpec(_Strict):
    """``poured`` (twin): the volume in the glass against the start plan's: ``less`` <= 0.85 x and
    more than a drip, ``greater`` >= 1.15 x or the glass full, ``equal`` in between; ``ratio_min`` /
    ``ratio_max`` against the start's volume, ``min_ml`` / ``max_ml`` absolute."""

    than_start: Compare | None = None
    ratio_min: float | None = None
    ratio_max: float | None = None
    min_ml: float | None = None
    max_ml: float | None = None


class BoundSpec(_Strict):
    """``peak_force`` [N], ``contact_time`` [s], ``spilled`` [ml] (outside the glass, overflow
    included), ``collisions`` (count) (twin): bounds or against the start's (``less`` /
    ``greater``: by more than 10 %, ``equal``: within 10 %)."""

    than_start: Compare | None = None
    max: float | None = None
    min: float | None = None
    ratio_min: float | None = None
    """The measured value over the start's at least this (e.g. contact time ratio)."""
    ratio_max: float | None = None


CheckName = Literal["tp", "tps", "count", "stiffness", "duration", "ips", "cells", "unchanged_except",
                    "repeated", "guarded", "poured", "peak_force", "contact_time", "spilled", "collisions"]
TWIN_CHECKS: frozenset[str] = frozenset({"poured", "peak_force", "contact_time", "spilled", "collisions"})


class _One(_Strict):
    """A check written as a one-key mapping, ``{tp: {...}}``."""

    @property
    def name(self) -> str:
        return next(iter(type(self).model_fields))

    @property
    def spec(self) -> Any:
        return getattr(self, self.name)


class TPCheck(_One):
    tp: TPSpec


class SpanCheck(_One):
    tps: SpanSpec


class CountCheck(_One):
    count: CountSpec


class StiffnessCheck(_One):
    stiffness: Stiffness
    """Every trajectory of the manipulated object has this stiffness."""


class DurationCheck(_One):
    duration: DurationSpec


class IPCheck(_One):
    ips: IPSpec


class CellCheck(_One):
    cells: CellSpec


class UnchangedCheck(_One):
    unchanged_except: tuple[int, ...]
    """As many TPs as the start, every TP not listed equal to the start's (label and duration);
    ``[]``: no TP changed (stiffness is checked by ``stiffness``)."""


class RepeatCheck(_One):
    repeated: RepeatSpec


class GuardCheck(_One):
    guarded: bool
    """True: a Condition node is ticked before the trajectory, in the same sequence."""


class PouredCheck(_One):
    poured: PouredSpec


class ForceCheck(_One):
    peak_force: BoundSpec
    """(twin) The peak contact force [N]: ``max`` / ``min``, or ``than_start`` (by more than 10 %)."""


class ContactCheck(_One):
    contact_time: BoundSpec
    """(twin) The time in contact [s] of the manipulated and the reference object: bounds, ``than_start``
    or a ratio to the start's (``ratio_min`` / ``ratio_max``)."""


class SpillCheck(_One):
    spilled: BoundSpec
    """(twin) Water spilled outside the glass plus overflow [ml]: ``max`` / ``min``."""

    @model_validator(mode="after")
    def _bounds_only(self) -> SpillCheck:
        s = self.spilled
        if s.than_start is not None or s.ratio_min is not None or s.ratio_max is not None:
            raise ValueError("'spilled' takes only 'max' / 'min' [ml]")
        return self


class CollisionCheck(_One):
    collisions: BoundSpec
    """(twin) The number of collisions the twin reports (``max: 0``: none)."""


CHECK_TYPES: dict[str, type[_One]] = {
    "tp": TPCheck, "tps": SpanCheck, "count": CountCheck, "stiffness": StiffnessCheck, "duration": DurationCheck,
    "ips": IPCheck, "cells": CellCheck, "unchanged_except": UnchangedCheck, "repeated": RepeatCheck,
    "guarded": GuardCheck, "poured": PouredCheck, "peak_force": ForceCheck, "contact_time": ContactCheck,
    "spilled": SpillCheck, "collisions": CollisionCheck,
}


def _check_key(value: Any) -> str | None:
    if isinstance(value, dict):
        return next(iter(value)) if len(value) == 1 and next(iter(value)) in CHECK_TYPES else None
    return value.name if isinstance(value, _One) else None


PlanCheck = Annotated[
    Annotated[TPCheck, Tag("tp")] | Annotated[SpanCheck, Tag("tps")] | Annotated[CountCheck, Tag("count")]
    | Annotated[StiffnessCheck, Tag("stiffness")] | Annotated[DurationCheck, Tag("duration")]
    | Annotated[IPCheck, Tag("ips")] | Annotated[CellCheck, Tag("cells")]
    | Annotated[UnchangedCheck, Tag("unchanged_except")] | Annotated[RepeatCheck, Tag("repeated")]
    | Annotated[GuardCheck, Tag("guarded")] | Annotated[PouredCheck, Tag("poured")]
    | Annotated[ForceCheck, Tag("peak_force")] | Annotated[ContactCheck, Tag("contact_time")]
    | Annotated[SpillCheck, Tag("spilled")] | Annotated[CollisionCheck, Tag("collisions")],
    Discriminator(_check_key, custom_error_type="unknown_check",
                  custom_error_message=f"a check is a one-key mapping; known checks: {', '.join(CHECK_TYPES)}"),
]


class Expectation(_Strict):
    """Which outcomes are right. ``must``: that answer is right (with ``may``'s), no edit is.
    Otherwise an applied plan is right when it passes every check of ``checks`` and, where
    ``one_of`` lists alternative readings, every check of at least one of them; a question or a
    refusal is right only when ``may`` lists it."""

    must: AnswerKind | None = None
    may: tuple[AnswerKind, ...] = ()
    checks: tuple[PlanCheck, ...] = ()
    one_of: tuple[tuple[PlanCheck, ...], ...] = ()

    @model_validator(mode="after")
    def _consistent(self) -> Expectation:
        if self.must is not None and (self.checks or self.one_of):
            raise ValueError(f"'must: {self.must}' takes no checks (an applied edit is wrong by definition)")
        if self.must is None and not self.checks and not self.one_of:
            raise ValueError("give 'must: ask|refuse' or at least one check of the applied plan")
        if any(not alt for alt in self.one_of):
            raise ValueError("every 'one_of' alternative needs at least one check")
        return self

    @property
    def accepts(self) -> frozenset[str]:
        """The acceptable outcome kinds: ``applied``, ``question``, ``refused``."""
        kinds = {"ask": "question", "refuse": "refused"}
        out = {kinds[k] for k in (*self.may, *([self.must] if self.must else []))}
        return frozenset(out | ({"applied"} if self.must is None else set()))

    @property
    def needs_twin(self) -> bool:
        return any(c.name in TWIN_CHECKS for c in (*self.checks, *(c for alt in self.one_of for c in alt)))


class ParaphraseCase(_Strict):
    id: str = Field(min_length=1)
    category: Category
    start: str
    text: str = Field(min_length=1)
    before: tuple[str, ...] = ()
    """Requests applied first, in order; each must be applied (a precondition of the case)."""
    expect: Expectation
    note: str = ""
    """Why this expectation (for a reader of the suite)."""

    @model_validator(mode="after")
    def _known_start(self) -> ParaphraseCase:
        if self.start not in EXAMPLE_NAMES:
            raise ValueError(f"unknown start plan '{self.start}'; known: {', '.join(EXAMPLE_NAMES)}")
        return self


class ParaphraseSuite(_Strict):
    """One file of the paraphrase suite: one task, one half."""

    task: Literal["cleaning", "pouring"]
    half: Half
    seed: int
    round: int = Field(1, ge=1, le=99)
    """Which round of the suite (``eval/paraphrase/round2/``: 2): a held-out half is blind once;
    after it has been run and read, a new round measures again."""
    cases: tuple[ParaphraseCase, ...] = Field(min_length=1)
    name: str = ""

    @model_validator(mode="after")
    def _unique_ids(self) -> ParaphraseSuite:
        seen: set[str] = set()
        for c in self.cases:
            if c.id in seen:
                raise ValueError(f"case id '{c.id}' appears twice")
            seen.add(c.id)
        return self


def is_paraphrase_file(data: Any) -> bool:
    return isinstance(data, dict) and "cases" in data


def parse_paraphrase(data: dict[str, Any], path: Path) -> ParaphraseSuite:
    """Validate a parsed paraphrase file; errors name the file, the case and the problem."""
    try:
        return ParaphraseSuite.model_validate(data)
    except ValidationError as exc:
        problems = []
        for e in exc.errors()[:5]:
            loc = list(e["loc"])
            if len(loc) >= 2 and loc[0] == "cases" and isinstance(loc[1], int):
                cases = data.get("cases") or []
                if loc[1] < len(cases) and isinstance(cases[loc[1]], dict):
                    loc[1] = cases[loc[1]].get("id", loc[1])
            problems.append(f"{'.'.join(map(str, loc))}: {e['msg']}")
        more = f" (and {len(exc.errors()) - 5} more)" if len(exc.errors()) > 5 else ""
        raise EvalError(f"{path}: {'; '.join(problems)}{more}") from None


def _read(path: str | Path) -> tuple[Path, Any]:
    p = Path(path)
    return p, load_yaml_file(p, "evaluation file", EvalError, MAX_EVAL_BYTES)


def load_paraphrase(path: str | Path) -> ParaphraseSuite:
    """Read and check a paraphrase-suite file; errors name the file, the case and the problem."""
    p, data = _read(path)
    if not is_paraphrase_file(data):
        raise EvalError(f"{p}: expected a mapping with task, half, seed and cases")
    rnd = data.get("round", 1)
    tag = f"r{rnd}-" if isinstance(rnd, int) and rnd > 1 else ""
    data.setdefault("name", f"{p.stem}-{tag}{data.get('half', p.parent.name)}")
    return parse_paraphrase(data, p)


def load_eval_file(path: str | Path) -> Suite | ParaphraseSuite:
    """Any evaluation file: a paraphrase-suite file (``cases``) or a paper file (``subjects`` /
    ``requests``, :func:`replan.eval.spec.load_suite`)."""
    _, data = _read(path)
    return load_paraphrase(path) if is_paraphrase_file(data) else load_suite(path)


__all__ = [
    "CHECK_TYPES", "TWIN_CHECKS", "AnswerKind", "Category", "Cell", "CheckName", "Compare", "Expectation", "Half",
    "ParaphraseCase", "ParaphraseSuite", "PlanCheck", "is_paraphrase_file", "load_eval_file",
    "load_paraphrase", "parse_paraphrase",
]
