"""Session 8, second wave: repetition and counts (``interpreter/repetition.py``, ``two_intents.py``).

Every sentence here is our own (none is a paraphrase-suite sentence nor a light rewording of one).
Expectations come from the start plans (``interp_cases``: VISION 2, 2.2, 1.6, 1.6, 1.8 s, steps 3
and 5 below, the rest above; STUDY all above, 2, 1.5, 2, 2, 2 s; POUR 2.5, 2, 2, 2.5 s) and from what
each sentence plainly asks, never from the interpreter.

Probe (written before any change: 36 requests over both tasks, cleaning on the vision and
user-study plans, pouring on the correct plan; counts after a task verb, factors of speed said
with a count, a count with a second change, a relative step in an elliptic conjunct, further runs
said with a noun; "wipe step 2 twice" must ask):

- before: 22 right, 9 asked (that should have applied), 0 refused, 5 silently wrong;
- after:  36 right, 0 asked, 0 refused, 0 silently wrong.

The silent errors: "speed it up 1.5 times" and "slow it down 2 times" (also repeated the task),
"touch the tray at every step 2 times" (repeated the plan, the touching dropped), "make step 3
touch and the one after it too" / "make step 5 touch and the one before it too" (only the step
named first). The questions: a count after a cleaning verb ("wipe it twice please", "scrub it four
times", "clean the tray 2 more times": the count was left over), "another pass" / "another round
of pouring" ("another" unknown) and "tilt step 2 to -60 and the one after it too". Found while
fixing (not in the probe): "one more go" added a step; "make steps 2 and 3 slower and repeat them
twice" repeated the whole task; "steps 4 and 5 should touch, and loop them 3 times" dropped the
touching."""

from __future__ import annotations

import pytest

from interp_cases import (
    POUR,
    STUDY,
    VISION,
    applied,
    asked,
    durations,
    labels,
    repeated,
    session_outcome,
    steps,
)
from replan.bt import BehaviorTree, Repeat
from replan.refine.backend import OutcomeKind


def _cycles(tree: BehaviorTree) -> int:
    """The runs of the plan's Repeat node (1 without one)."""
    out = 1
    for _, node in tree.walk():
        if isinstance(node, Repeat):
            out *= node.num_cycles
    return out


def _verticals(tree: BehaviorTree) -> list[str]:
    return [lab.vertical for lab in labels(tree)]


# ----------------------------------------------------------------------------- a factor of speed said as a count


@pytest.mark.parametrize(("plan", "text", "factor"), [
    (STUDY, "speed it up 1.5 times", 1 / 1.5),
    (POUR, "slow it down 2 times", 2.0),
    (VISION, "speed things up 2 times", 0.5),
    (POUR, "slow the pouring down 3x", 3.0),
])
def test_a_count_after_a_verb_of_speed_is_its_factor(plan: str, text: str, factor: float) -> None:
    start, tree = applied(plan, text)
    assert _cycles(tree) == 1 and labels(tree) == labels(start)  # no run more, no copy
    assert durations(tree) == pytest.approx([d * factor for d in durations(start)], abs=0.01)


def test_a_count_after_a_verb_of_speed_on_one_step() -> None:
    _, tree = applied(VISION, "speed up step 3 by 2 times")
    assert durations(tree) == [2.0, 2.2, 0.8, 1.6, 1.8] and _cycles(tree) == 1


def test_a_count_of_runs_said_apart_from_the_speed_is_kept() -> None:
    start, tree = applied(STUDY, "speed it up and do it 2 more times")
    assert _cycles(tree) == 3 and all(b < a for a, b in zip(durations(start), durations(tree), strict=True))


# ----------------------------------------------------------------------------- a count after a task verb


@pytest.mark.parametrize(("plan", "text", "runs"), [
    (VISION, "have it wipe the tray three times", 3),
    (STUDY, "wipe it twice please", 2),
    (VISION, "scrub it four times", 4),
    (STUDY, "wipe the tray 3x", 3),
    (VISION, "clean the tray 2 more times", 3),
])
def test_a_count_after_a_cleaning_verb_runs_the_wiping_that_often(plan: str, text: str, runs: int) -> None:
    start, tree = applied(plan, text)
    assert _cycles(tree) == runs
    assert _verticals(tree) == ["above"] + ["touching"] * (len(labels(start)) - 1)  # the verb: contact after
    assert durations(tree) == durations(start)  # the approach


def test_a_count_after_a_cleaning_verb_on_a_plan_that_wipes_only_repeats() -> None:
    _, before, out = session_outcome(VISION, "make steps 2 to 5 touch the tray", "wipe it three times")
    assert out.kind is OutcomeKind.APPLIED and _cycles(out.tree) == 3 and labels(out.tree) == labels(before)


def test_a_count_after_a_cleaning_verb_on_one_step_is_still_asked() -> None:
    r = asked(STUDY, "wipe step 2 twice")  # step 2 touching twice, or copied? not said
    assert r.question is not None and "2 times" in " ".join(r.question.not_understood)


# ----------------------------------------------------------------------------- a count with a second change


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "touch the tray at every step 2 times"),
    (STUDY, "every step touching, 3 times"),
    (POUR, "tilt step 2 to -60 3 times"),
])
def test_a_bare_count_with_a_change_of_the_steps_is_asked(plan: str, text: str) -> None:
    r = asked(plan, text)  # the change twice, or the changed plan run twice?
    assert r.question is not None and any("times" in x for x in r.question.not_understood)


def test_a_change_said_with_a_repetition_of_its_steps_is_kept() -> None:
    start, tree = applied(VISION, "steps 4 and 5 should touch, and loop them 3 times")
    touched = [(lab if k < 3 else type(lab)(lab.ip, "touching", lab.axis, lab.angle_deg), d)
               for k, (lab, d) in enumerate(steps(start))]
    assert steps(tree) == touched[:3] + touched[3:5] * 3


def test_a_repetition_of_steps_that_already_touch_changes_nothing_else() -> None:
    start, tree = applied(STUDY, "repeat steps 2 to 3 three times")
    assert steps(tree) == repeated(start, 2, 3, 2)


# ----------------------------------------------------------------------------- "them": the steps named before


@pytest.mark.parametrize(("plan", "text", "lo", "hi", "more"), [
    (STUDY, "make steps 2 and 3 slower and repeat them twice", 2, 3, 1),
    (POUR, "tilt steps 2 and 3 to -60 then do those again", 2, 3, 1),
    (VISION, "slow down steps 1 to 2, then loop them 3 times", 1, 2, 2),
])
def test_them_after_named_steps_repeats_those_steps(plan: str, text: str, lo: int, hi: int, more: int) -> None:
    start, tree = applied(plan, text)
    assert _cycles(tree) == 1 and len(labels(tree)) == len(labels(start)) + (hi - lo + 1) * more


def test_them_without_named_steps_is_still_the_task() -> None:
    _, tree = applied(STUDY, "make every step slower and repeat them twice")
    assert _cycles(tree) == 2


# ----------------------------------------------------------------------------- further runs said with a noun


@pytest.mark.parametrize(("plan", "text", "runs"), [
    (VISION, "give it another pass", 2),
    (POUR, "another round of pouring", 2),
    (STUDY, "have another go at it", 2),
    (POUR, "one more go", 2),
    (POUR, "2 more rounds of pouring please", 3),
])
def test_another_run_said_with_a_noun_runs_the_task_once_more(plan: str, text: str, runs: int) -> None:
    start, tree = applied(plan, text)
    assert _cycles(tree) == runs and steps(tree) == steps(start)


def test_another_run_of_named_steps() -> None:
    start, tree = applied(STUDY, "give steps 2 to 4 another pass")
    assert steps(tree) == repeated(start, 2, 4, 1)


def test_another_pass_with_a_place_is_no_run_of_the_task() -> None:
    start, tree = applied(VISION, "another pass over the left edge")
    assert _cycles(tree) == 1 and len(labels(tree)) == len(labels(start)) + 1  # a visit there


# ----------------------------------------------------------------------------- the one before / after it, too


@pytest.mark.parametrize(("plan", "text", "which", "vertical"), [
    (STUDY, "make step 3 touch and the one after it too", [3, 4], "touching"),
    (VISION, "make step 5 touch and the one before it too", [4, 5], "touching"),
    (VISION, "have step 2 go over the centre and the one after it as well", [2, 3], "above"),
])
def test_the_step_beside_the_named_one_in_an_elliptic_conjunct(plan: str, text: str, which: list[int],
                                                               vertical: str) -> None:
    start, tree = applied(plan, text)
    got = {k for k, (a, b) in enumerate(zip(labels(start), labels(tree), strict=True), start=1) if a != b}
    assert got == set(which) and all(_verticals(tree)[k - 1] == vertical for k in which)


def test_the_step_after_in_an_elliptic_conjunct_with_a_value() -> None:
    _, tree = applied(POUR, "tilt step 2 to -60 and the one after it too")
    assert [lab.angle_deg for lab in labels(tree)] == [0, -60, -60, 0]



@pytest.mark.parametrize(("text", "lo", "hi", "more"), [
    ("loop over steps 3 to 5 once more", 3, 5, 1),
    ("repeat steps 3 and 4 over the tray twice more", 3, 4, 2),
])
def test_over_in_a_repetition_of_steps_is_no_height(text: str, lo: int, hi: int, more: int) -> None:
    start, tree = applied(VISION, text)  # steps 3 and 5 stay below the tray, as they are
    assert steps(tree) == repeated(start, lo, hi, more)
