"""Values no plan can take, said to the offline interpreter: an angle beyond the edit schema's limit
and a time scaled to nothing. Each must come back as one line that names the value (a question the
refiner asks), never as the backend's own failure ("the interpreter backend failed: ..."), and the
plan must stay as it was. Found by mutating this session's own test sentences (numbers replaced by
0, huge or negative ones)."""

from __future__ import annotations

import pytest

from interp_cases import CAT, POUR, STUDY, VISION, start_plan
from replan.numbers import ANGLE_LIMIT_DEG
from replan.refine.backend import InterpreterAdapter, OutcomeKind
from replan.refine.refiner import Refiner


def _outcome(plan: str, text: str):  # type: ignore[no-untyped-def]
    start = start_plan(plan)
    return start, Refiner(InterpreterAdapter(), CAT).refine(start, text)


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, f"rotate step 2 to {int(ANGLE_LIMIT_DEG) + 639} deg"),
    (POUR, f"tilt step 3 to -{int(ANGLE_LIMIT_DEG) + 40} degrees"),
    (STUDY, "turn step 4 to 999999999999 degrees"),
])
def test_an_angle_beyond_the_limit_is_named_not_a_backend_failure(plan: str, text: str) -> None:
    start, out = _outcome(plan, text)
    assert out.kind is not OutcomeKind.APPLIED and out.tree == start
    assert out.error is not None and "backend failed" not in out.error and "\n" not in out.error
    assert "degrees is beyond the limit" in out.error and f"{ANGLE_LIMIT_DEG:g}" in out.error


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "make it 0 times as fast"),
    (VISION, "speed things up zero times"),
    (STUDY, "make step 2 last 0 times what it does now"),
    (POUR, "make the pouring 0 times as long"),
])
def test_a_time_scaled_to_nothing_is_refused_with_what_was_said(plan: str, text: str) -> None:
    start, out = _outcome(plan, text)
    assert out.kind is not OutcomeKind.APPLIED and out.tree == start
    assert out.error is not None and "backend failed" not in out.error and "\n" not in out.error
    assert "0 times" in out.error


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, f"tilt step 3 to -{int(ANGLE_LIMIT_DEG) - 260} degrees"),  # within the limit
    (VISION, "make step 2 twice as fast"),
])
def test_near_values_within_the_limits_still_apply(plan: str, text: str) -> None:
    _, out = _outcome(plan, text)
    assert out.kind is OutcomeKind.APPLIED, out.error
