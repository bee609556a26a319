"""Session 8: path edits, quantities, number words and typos (path_edits.py, quantities.py,
spelling.py, text.py).

Every sentence here is our own (not a paraphrase suite's sentence nor a light rewording of one).
Expectations come from the start plans' labels and durations (listed in tests/interp_cases.py) and
from what each sentence plainly asks, never from the interpreter.

Probe set (40 requests of our own over both tasks, written with the result each must have before
any code was changed; tests/s8_pathnum_probe.tsv, run by ``test_probe_set_has_no_silent_error``):

    before: 29 right, 4 asked though an edit was right, 0 refused, 7 silently wrong
    after:  see docs/interpreter.md, "Session 8: path edits, quantities and typos"

The silent errors of the probe: a value said as a range ("between 2 and 3 seconds": the upper
value taken), an amount of the whole plan ("speed up every step by a quarter": the amount dropped,
x0.667), a merged step word ("make stepthree slower": every step slower), "start at the top
right instead" (the whole path replaced by one point), a count without a number ("a few seconds
longer": dropped), "a dozen times" (dropped), and one reading of an odd request ("the glass pour
should take 3 seconds": every step)."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, durations, interpret, labels, start_plan
from replan.bt import BehaviorTree
from replan.bt.model import Repeat


def _runs(start: BehaviorTree, tree: BehaviorTree) -> int:
    """How many times ``tree`` runs the start plan's steps: Repeat cycles times copies in a row."""
    a, b = labels(start), labels(tree)
    assert len(b) % len(a) == 0 and b == a * (len(b) // len(a)), b
    cycles = 1
    for _, node in tree.walk():
        if isinstance(node, Repeat):
            cycles *= node.num_cycles
    return cycles * len(b) // len(a)

# ----------------------------------------------------------------------------- a value said as a range


@pytest.mark.parametrize(("plan", "text", "said"), [
    (VISION, "step two should last between 2 and 3 seconds", "between 2 and 3 seconds"),
    (VISION, "make step 3 take 2-3 s", "2 - 3 s"),
    (VISION, "step 4 should take 2 or 3 seconds", "2 or 3 seconds"),
    (POUR, "tilt step 2 somewhere between thirty and forty degrees", "between 30 and 40 deg"),
    (VISION, "make steps 2 and 3 10-20% slower", "10 - 20%"),
    (VISION, "loop it 2 to 3 times", "2 to 3 times"),
])
def test_a_range_of_values_is_asked(plan: str, text: str, said: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and said in r.question.not_understood[0]
    assert len(r.question.alternatives) >= 2


def test_the_range_question_offers_the_middle_and_both_ends_and_each_applies() -> None:
    r = asked(POUR, "give step 3 between 1 and 1.5 seconds")
    assert r.question is not None
    got = []
    for alternative in r.question.alternatives:
        _, tree = applied(POUR, alternative)
        got.append(durations(tree)[2])
    assert got == [1.25, 1.0, 1.5]


def test_a_repetition_range_offers_the_two_counts() -> None:
    r = asked(VISION, "repeat everything 2 or 3 times")
    assert r.question is not None
    assert [_runs(*applied(VISION, a)) for a in r.question.alternatives] == [2, 3]


@pytest.mark.parametrize(("plan", "text", "step", "value"), [
    (VISION, "change step 2 from 2 to 3 seconds", 2, 3.0),  # an old value and a new one
    (VISION, "set step 2 to 3 s", 2, 3.0),  # a step and its value
])
def test_near_sentences_with_two_numbers_are_not_ranges(plan: str, text: str, step: int, value: float) -> None:
    _, tree = applied(plan, text)
    assert durations(tree)[step - 1] == value


def test_a_list_of_values_for_a_list_of_steps_is_not_a_range() -> None:
    _, tree = applied(POUR, "set the tilts of steps 2 and 3 to -30 and -60 degrees")
    assert [lab.angle_deg for lab in labels(tree)] == [0, -30, -60, 0]
    _, tree = applied(VISION, "durations 2 and 3 s for steps 1 and 2")
    assert durations(tree)[:2] == [2.0, 3.0]


# ----------------------------------------------------------------------------- a count without a number


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "make step 3 a few seconds longer"),
    (POUR, "make the pour a few seconds longer"),
    (POUR, "tilt step 3 several degrees less"),
    (VISION, "do it a few more times"),
])
def test_a_count_without_a_number_is_asked(plan: str, text: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and len(r.question.alternatives) == 2


def test_the_count_question_keeps_more_and_its_alternatives_apply() -> None:
    r = asked(VISION, "do it a few more times")
    assert r.question is not None
    assert [_runs(*applied(VISION, a)) for a in r.question.alternatives] == [3, 4]


def test_more_time_with_no_count_is_still_read() -> None:
    _, tree = applied(VISION, "give me some more time on step 2")  # no count noun: a bare comparative
    assert durations(tree)[1] > 2.2


# ----------------------------------------------------------------------------- a part of a unit


@pytest.mark.parametrize(("plan", "text", "step", "value"), [
    (VISION, "make step 2 take three quarters of a second", 2, 0.75),
    (VISION, "step 2 three quarters of a second", 2, 0.75),
    (STUDY, "step 5 should last half of a second", 5, 0.5),
    (POUR, "make step 1 a tenth of a second longer", 1, 2.6),
])
def test_a_part_of_a_second_is_that_many_seconds(plan: str, text: str, step: int, value: float) -> None:
    _, tree = applied(plan, text)
    assert durations(tree)[step - 1] == value


def test_a_part_of_the_steps_own_time_is_still_a_factor() -> None:
    _, tree = applied(VISION, "make step 2 take a third of its time")
    assert durations(tree)[1] == pytest.approx(2.2 / 3, abs=0.01)


# ----------------------------------------------------------------------------- an amount of the whole plan

_VISION_TIMES = [2.0, 2.2, 1.6, 1.6, 1.8]
_POUR_TIMES = [2.5, 2.0, 2.0, 2.5]


@pytest.mark.parametrize(("plan", "text", "factor"), [
    (VISION, "speed up every step by a quarter", 0.75),
    (VISION, "slow everything down by a third", 4 / 3),
    (VISION, "make the whole thing a quarter slower", 1.25),
    (VISION, "speed up all steps by 20 percent", 0.8),
    (POUR, "make all the moves 10 percent longer", 1.1),
])
def test_an_amount_of_the_whole_plan_scales_each_step(plan: str, text: str, factor: float) -> None:
    _, tree = applied(plan, text)
    before = _VISION_TIMES if plan == VISION else _POUR_TIMES
    assert durations(tree) == pytest.approx([t * factor for t in before], abs=0.01)


def test_an_amount_of_one_step_stays_on_that_step() -> None:
    start, tree = applied(VISION, "make step 2 a quarter slower")
    assert durations(tree) == [2.0, 2.75, 1.6, 1.6, 1.8]
    assert labels(tree) == labels(start)


# ----------------------------------------------------------------------------- a dozen


@pytest.mark.parametrize(("text", "runs"), [
    ("repeat the whole thing a dozen times", 12),
    ("run the whole motion half a dozen times", 6),
])
def test_a_dozen_is_a_count(text: str, runs: int) -> None:
    assert _runs(*applied(VISION, text)) == runs


# ----------------------------------------------------------------------------- a step noun glued to its number


@pytest.mark.parametrize(("text", "step"), [
    ("make stepthree slower", 3),
    ("stepfour should be slower", 4),
    ("make setp2 slower", 2),
])
def test_a_step_noun_glued_to_its_number_is_that_step(text: str, step: int) -> None:
    _, tree = applied(VISION, text)
    after = durations(tree)
    assert [k for k in range(1, 6) if after[k - 1] != _VISION_TIMES[k - 1]] == [step]
    assert after[step - 1] > _VISION_TIMES[step - 1]


def test_glued_step_numbers_in_a_swap() -> None:
    start, tree = applied(STUDY, "swap stepone and steptwo")
    assert labels(tree) == [labels(start)[1], labels(start)[0], *labels(start)[2:]]


def test_a_plural_step_noun_with_no_number_is_not_split() -> None:
    asked(VISION, "make the steps slower")  # which steps: unchanged by the split


# ----------------------------------------------------------------------------- ending where it started


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "end where you started"),
    (VISION, "go back to the start at the end"),
    (VISION, "when done return to the first pose"),
    (STUDY, "finish where you began"),
    (STUDY, "come back to the starting point when it is finished"),
])
def test_ending_where_it_started_adds_the_first_pose_at_the_end(plan: str, text: str) -> None:
    start = start_plan(plan)
    _, tree = applied(plan, text)
    assert labels(tree) == [*labels(start), labels(start)[0]]
    assert durations(tree)[-1] == durations(start)[0]


def test_going_back_to_the_start_with_no_word_of_ending_is_asked() -> None:
    asked(VISION, "go back to the start")  # now, or at the end?


def test_a_plan_that_already_ends_where_it_starts_gets_no_copy() -> None:
    _, r = interpret(POUR, "end where you started")  # the pour ends upright over the left rim already
    assert not r.edits


# ----------------------------------------------------------------------------- starting somewhere else


@pytest.mark.parametrize(("plan", "text", "ip"), [
    (STUDY, "start at the top right instead", "top-right corner"),
    (STUDY, "begin from the centre rather", "center"),
    (VISION, "could you start at the bottom-right corner instead", "bottom-right corner"),
])
def test_starting_somewhere_else_instead_moves_the_first_step(plan: str, text: str, ip: str) -> None:
    start, tree = applied(plan, text)
    assert labels(tree)[0].ip == ip
    assert labels(tree)[1:] == labels(start)[1:]
    assert len(labels(tree)) == len(labels(start))


def test_starting_somewhere_with_no_instead_is_asked_with_both_readings() -> None:
    r = asked(STUDY, "start at the top right")
    assert r.question is not None and len(r.question.alternatives) == 2
    moved, added = (applied(STUDY, a)[1] for a in r.question.alternatives)
    start = start_plan(STUDY)
    assert labels(moved)[0].ip == "top-right corner" and len(labels(moved)) == 5
    assert labels(added)[0].ip == "top-right corner" and labels(added)[1:] == labels(start)


def test_starting_where_it_already_starts_is_asked() -> None:
    asked(STUDY, "start at the top left instead")


# ----------------------------------------------------------------------------- a time given to the task by its noun


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "the pour should take 3 seconds"),
    (POUR, "the pouring should last 4 s"),
    (VISION, "the wiping should take 8 seconds"),
])
def test_a_time_given_to_the_task_is_asked(plan: str, text: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and r.question.alternatives[0].startswith("the whole thing")


def test_the_task_time_alternatives_are_the_whole_motion_and_the_pour_pose() -> None:
    r = asked(POUR, "the pour should take 3 seconds")
    assert r.question is not None
    whole, pose = (durations(applied(POUR, a)[1]) for a in r.question.alternatives)
    assert sum(whole) == pytest.approx(3.0, abs=0.02)
    assert pose == [2.5, 2.0, 3.0, 2.5]  # step 3, the deepest tilt


def test_a_time_given_to_a_step_is_still_that_steps() -> None:
    _, tree = applied(POUR, "make the deepest tilt take 3 seconds")
    assert durations(tree) == [2.5, 2.0, 3.0, 2.5]


# ----------------------------------------------------------------------------- a count the reading dropped


@pytest.mark.parametrize(("plan", "text", "count"), [
    (VISION, "touch the tray at every step 2 times", "2 times"),  # "wipe the tray 3 times": 3 runs (s8b_rep)
    (STUDY, "every step touching, 3 times", "3 times"),
    (VISION, "scrub the sponge across the tray a dozen times", "12 times"),
])
def test_a_count_of_runs_the_reading_does_not_repeat_is_asked(plan: str, text: str, count: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and count in " ".join(r.question.not_understood)


@pytest.mark.parametrize(("text", "runs"), [
    ("repeat the whole motion 3 times", 3),
    ("loop the whole thing 3 times", 3),
])
def test_a_count_that_is_read_is_applied(text: str, runs: int) -> None:
    assert _runs(*applied(STUDY, text)) == runs


def test_a_factor_in_times_is_no_count_of_runs() -> None:
    _, tree = applied(VISION, "make step 2 3 times slower")
    assert durations(tree)[1] == pytest.approx(6.6)


# ------------------------------------------------------------------- mixed numbers, a comparative after the amount


@pytest.mark.parametrize(("plan", "text", "step", "value"), [
    (VISION, "make step 3 one and a quarter seconds", 3, 1.25),
    (POUR, "step 2 should take 2 and a half seconds", 2, 2.5),
    (STUDY, "make step 4 take a third longer", 4, 2.667),
    (STUDY, "make step 4 take a quarter less", 4, 1.5),
])
def test_mixed_numbers_and_the_comparative_after_an_amount(plan: str, text: str, step: int, value: float) -> None:
    _, tree = applied(plan, text)
    assert durations(tree)[step - 1] == pytest.approx(value, abs=0.01)


# ----------------------------------------------------------------------------- a decimal point is no sentence end


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    (POUR, "tilt step 3 one point five times as far", 3, -135),
    (POUR, "tilt step 2 1.5 times as far", 2, -68),  # 67.5, rounded as every computed angle
    (STUDY, "turn step 4 0.5 times as much", 4, 22),
])
def test_a_decimal_factor_of_a_rotation(plan: str, text: str, step: int, angle: float) -> None:
    start, tree = applied(plan, text)
    got = labels(tree)
    assert got[step - 1].angle_deg == angle
    assert [lab for k, lab in enumerate(got, 1) if k != step] == [
        lab for k, lab in enumerate(labels(start), 1) if k != step]


def test_a_decimal_value_beside_an_amount() -> None:
    _, tree = applied(VISION, "step 1 should take 2.5 s and step 2 a quarter longer")
    assert durations(tree)[:2] == [2.5, 2.75]


# ----------------------------------------------------------------------------- the middle as a new step's point


@pytest.mark.parametrize(("plan", "text", "at"), [
    (VISION, "add a step over the middle between 1 and 2", 2),
    (VISION, "put a stop above the middle of the tray between steps 3 and 4", 4),
    (POUR, "add a pose above the middle of the glass after step 1", 2),
])
def test_the_middle_is_the_center_for_a_new_step(plan: str, text: str, at: int) -> None:
    start, tree = applied(plan, text)
    got = labels(tree)
    assert len(got) == len(labels(start)) + 1 and got[at - 1].ip == "center"
    assert got[:at - 1] + got[at:] == labels(start)


def test_the_middle_of_an_edge_stays_that_edge() -> None:
    _, tree = applied(VISION, "add a step at the middle of the top edge after step 1")
    assert labels(tree)[1].ip == "top-edge mid point" and len(labels(tree)) == 6


def test_the_middle_steps_are_still_steps() -> None:
    start, tree = applied(VISION, "make the middle step slower")  # no new step: no point read
    assert labels(tree) == labels(start)
    assert durations(tree)[2] > 1.6 and durations(tree)[:2] == [2.0, 2.2]


# ----------------------------------------------------------------------------- steps of a kind in the other order


@pytest.mark.parametrize(("plan", "text", "order"), [
    (STUDY, "do the corners in the other order", [3, 2, 1, 4, 5]),  # steps 1-3 are at corners
    (STUDY, "could you visit the corners the opposite way round", [3, 2, 1, 4, 5]),
    (STUDY, "do the edge steps in the other order", [1, 2, 3, 5, 4]),  # steps 4-5 at edge mid points
    (VISION, "do steps 2 to 4 in the reverse order", [1, 4, 3, 2, 5]),
])
def test_steps_of_a_kind_in_the_other_order_are_reversed(plan: str, text: str, order: list[int]) -> None:
    start, tree = applied(plan, text)
    assert labels(tree) == [labels(start)[k - 1] for k in order]


@pytest.mark.parametrize("text", [
    "do the edges in the other order",  # steps 1, 4, 5: apart
    "do the corners in reverse order",  # one corner step: nothing to reorder
])
def test_steps_of_a_kind_that_are_no_run_are_asked(text: str) -> None:
    asked(VISION, text)


# ----------------------------------------------------------------------------- the probe set

_PROBES = (Path(__file__).with_name("s8_pathnum_probe.tsv"), Path(__file__).with_name("s8_pathnum_probe2.tsv"))


def _probe(*files: Path) -> list[tuple[str, str, str]]:
    out = []
    for file in files or _PROBES:
        with file.open() as f:
            out += [(row[0], row[1], row[2]) for row in csv.reader(f, delimiter="\t")
                    if row and not row[0].startswith("#")]
    return out


@pytest.mark.parametrize(("plan", "text", "expected"), _probe())
def test_probe_set_has_no_silent_error(plan: str, text: str, expected: str) -> None:
    """Each probe request ends as its expectation says: 'ask', or the edit stated (checked by
    ``_check``), or a question (an asked request is a miss, never a silent error)."""
    start, r = interpret(plan, text)
    if expected == "ask":
        assert r.question is not None and not r.edits
        return
    if r.question is not None or r.refusal is not None:
        return  # a miss the probe figures count, never a wrong edit
    assert _check(start, r.tree, expected), (text, expected, r.descriptions)


def _check(start, tree, expected: str) -> bool:  # type: ignore[no-untyped-def]
    """``expected``: 'dur K V' (step K takes V s, others unchanged), 'order 1,3,2' (the start's
    steps in that order), 'append K' (step K's pose once more at the end), 'angle K V' (step K
    at V deg, others unchanged), 'ip K NAME' (step K at that point, others unchanged), 'scale F'
    (every step's time times F), 'runs N' (the whole plan N times), 'insert K NAME' (a new step K
    at that point, others kept)."""
    a, b = labels(start), labels(tree)
    da, db = durations(start), durations(tree)
    kind, *args = expected.split(" ", 1)[0], *expected.split(" ")[1:]
    if kind == "dur":
        k, v = int(args[0]), float(args[1])
        return b == a and db[k - 1] == pytest.approx(v, abs=0.01) and all(
            x == y for i, (x, y) in enumerate(zip(da, db, strict=True), 1) if i != k)
    if kind == "order":
        return b == [a[int(i) - 1] for i in args[0].split(",")]
    if kind == "append":
        return b == [*a, a[int(args[0]) - 1]]
    if kind == "angle":
        k, v = int(args[0]), float(args[1])
        return len(a) == len(b) and b[k - 1].angle_deg == v and all(
            x == y for i, (x, y) in enumerate(zip(a, b, strict=True), 1) if i != k) and db == da
    if kind == "ip":
        k, name = int(args[0]), " ".join(args[1:])
        return len(a) == len(b) and b[k - 1].ip == name and all(
            x == y for i, (x, y) in enumerate(zip(a, b, strict=True), 1) if i != k)
    if kind == "scale":
        return b == a and db == pytest.approx([t * float(args[0]) for t in da], abs=0.01)
    if kind == "runs":
        return _runs(start, tree) == int(args[0])
    if kind == "insert":
        k, name = int(args[0]), " ".join(args[1:])
        return len(b) == len(a) + 1 and b[k - 1].ip == name and b[:k - 1] + b[k:] == a
    if kind == "delete":
        k = int(args[0])
        return b == a[:k - 1] + a[k:]
    if kind == "repeat":  # 'repeat K': step K once more right after itself
        k = int(args[0])
        return b == a[:k] + [a[k - 1]] + a[k:]
    if kind == "scale_minus":  # every step's time less that many seconds
        return b == a and db == pytest.approx([t - float(args[0]) for t in da], abs=0.01)
    if kind == "rangeruns":  # 'rangeruns K L N': steps K..L run N times in a row, the rest kept
        k, last, n = int(args[0]), int(args[1]), int(args[2])
        return b == a[:last] + a[k - 1:last] * (n - 1) + a[last:]
    if kind == "same":
        return b == a and db == da
    raise AssertionError(f"unknown expectation {expected!r}")
