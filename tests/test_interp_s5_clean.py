"""Session 5, cleaning and the language layer: the general causes behind round 3's silently wrong
cleaning answers, each tested on sentences of our own (not in the paraphrase suite). Expectations
come from the start plans' labels and durations (replan examples, listed below), never from the
interpreter."""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.interpreter import InterpreterBackend
from replan.refine.interpreter.text import normalize

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()
VISION = "cleaning-vision"  # right-edge above 2 s; bottom-left above 2.2; center below 1.6; left-edge above 1.6;
#                             top-edge below 1.8; all turning 0; stiffness medium
STUDY = "cleaning-user-study"  # top-left 0° 2 s; top-left 45° 1.5 s; top-right -45°; left-edge 45°; right-edge 90°
#                                (2 s each); stiffness medium; 9.5 s in all


def _traj(tree: BehaviorTree):  # type: ignore[no-untyped-def]
    return tree.trajectories()[0][1]


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in _traj(tree).waypoints]  # type: ignore[misc]


def _ips(tree: BehaviorTree) -> list[str]:
    return [lab.ip for lab in _labels(tree)]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in _traj(tree).waypoints]


def _refine(plan: str, text: str):  # type: ignore[no-untyped-def]
    start = example(plan, CAT).sem
    return start, BACKEND.refine(start, text, CAT)


def _applied(plan: str, text: str) -> tuple[BehaviorTree, BehaviorTree]:
    start, r = _refine(plan, text)
    assert r.question is None and r.refusal is None and r.edits, (r.question, r.refusal, r.not_understood)
    return start, r.tree


def _not_applied(plan: str, text: str) -> None:
    start, r = _refine(plan, text)
    assert r.edits == () and r.tree == start and (r.question is not None or r.refusal is not None)


# ----------------------------------------------------------------------------- a change said with "by"


@pytest.mark.parametrize(("text", "total"), [
    ("shorten the overall duration by 1.5 s", 8.0),
    ("reduce the total time by 3 seconds", 6.5),
    ("extend the whole motion by 1 second in total", 10.5),
    ("make the whole thing 2 seconds longer overall", 11.5),
])
def test_a_change_of_the_total_time_is_a_difference_spread_over_the_steps(text: str, total: float) -> None:
    start, out = _applied(STUDY, text)
    assert sum(_durations(out)) == pytest.approx(total, abs=0.02)
    ratios = [b / a for a, b in zip(_durations(start), _durations(out), strict=True)]
    assert max(ratios) == pytest.approx(min(ratios), abs=0.01)  # in proportion
    assert _ips(out) == _ips(start)


@pytest.mark.parametrize(("text", "step", "seconds"), [
    ("cut step 4 by half a second", 4, 1.5),
    ("lengthen step 2 by 1 s", 2, 2.5),
    ("reduce the time of step 5 by 0.5 seconds", 5, 1.5),
])
def test_a_change_of_a_step_time_said_with_by_is_added(text: str, step: int, seconds: float) -> None:
    start, out = _applied(STUDY, text)
    durations = _durations(out)
    assert durations[step - 1] == pytest.approx(seconds)
    assert [d for i, d in enumerate(durations, 1) if i != step] == \
        [d for i, d in enumerate(_durations(start), 1) if i != step]


@pytest.mark.parametrize("text", ["change the total time by 2 s", "alter step 3 by 1 second",
                                  "adjust the duration of step 2 by 0.5 s"])
def test_a_change_said_with_by_and_no_sign_is_asked(text: str) -> None:
    _not_applied(STUDY, text)


# ----------------------------------------------------------------------------- a quantifier over a list


@pytest.mark.parametrize(("text", "steps"), [
    ("2.5 s for each of steps 3 and 4", [3, 4]),
    ("every one of steps 2 to 4 should last 1 second", [2, 3, 4]),
    ("all of steps 1, 5 should take 3 seconds", [1, 5]),
])
def test_a_quantifier_over_a_step_list_names_the_list(text: str, steps: list[int]) -> None:
    start, out = _applied(VISION, text)
    for i, (a, b) in enumerate(zip(_durations(start), _durations(out), strict=True), start=1):
        assert (b != a) == (i in steps)


def test_a_quantifier_before_a_duration_is_still_every_step() -> None:
    start, out = _applied(STUDY, "make each step 0.5 seconds longer")
    assert _durations(out) == [pytest.approx(d + 0.5) for d in _durations(start)]


# ----------------------------------------------------------------------------- appending a copy


@pytest.mark.parametrize(("text", "step"), [("append a copy of step 2", 2), ("append a clone of TP4", 4),
                                            ("append a duplicate of pose 1", 1)])
def test_appending_a_copy_puts_it_at_the_end(text: str, step: int) -> None:
    start, out = _applied(STUDY, text)
    assert _labels(out)[:-1] == _labels(start)
    assert _labels(out)[-1] == _labels(start)[step - 1]


def test_a_copy_without_append_stays_next_to_its_step() -> None:
    start, out = _applied(STUDY, "duplicate step 2")
    assert _labels(out)[2] == _labels(start)[1] and len(_labels(out)) == 6


# ----------------------------------------------------------------------------- counts said as runs


@pytest.mark.parametrize(("text", "runs"), [
    ("run steps 2 to 3 for 3 cycles", 3),
    ("steps 2 through 4, five rounds please", 5),
    ("do two more passes over steps 3 to 5", 3),
])
def test_a_count_of_cycles_rounds_or_passes_is_the_number_of_runs(text: str, runs: int) -> None:
    start, out = _applied(VISION, text)
    ips = _ips(out)
    lo, hi = {"run steps 2 to 3 for 3 cycles": (2, 3), "steps 2 through 4, five rounds please": (2, 4)}.get(
        text, (3, 5))
    block = _ips(start)[lo - 1:hi]
    assert len(ips) == len(_ips(start)) + (runs - 1) * len(block)
    assert ips[lo - 1:lo - 1 + runs * len(block)] == block * runs


# ----------------------------------------------------------------------------- "everything except the approach"


@pytest.mark.parametrize("text", ["everything apart from the approach has to touch the tray",
                                  "I'd like everything after the approach to be touching",
                                  "make everything other than the approach touch"])
def test_everything_except_the_approach_is_steps_2_on(text: str) -> None:
    start, out = _applied(VISION, text)
    assert _ips(out) == _ips(start)
    assert _labels(out)[0] == _labels(start)[0]
    assert all(lab.vertical == "touching" for lab in _labels(out)[1:])


def test_repeating_everything_but_the_approach_repeats_steps_2_on() -> None:
    start, out = _applied(VISION, "repeat everything but the approach twice")
    assert _ips(out) == _ips(start) + _ips(start)[1:]


# ----------------------------------------------------------------------------- self-repairs of speech


@pytest.mark.parametrize(("said", "meant"), [
    ("put a new step at the start no wait at the end", "put a new step at the end"),
    ("turn it to the left no to the right", "turn it to the right"),
    ("go to the top left corner i mean the bottom right corner", "go to the bottom right corner"),
    ("make step 2 take three seconds sorry four seconds", "make step 2 take 4 seconds"),
    ("set the angle to 30 or rather 40 degrees", "set the angle to 40 deg"),
])
def test_a_self_repair_replaces_what_it_repairs(said: str, meant: str) -> None:
    assert normalize(said) == meant


@pytest.mark.parametrize("text", ["no rotation on step 3", "there is no step at the center",
                                  "put it on low no high"])
def test_a_no_that_repairs_nothing_stays(text: str) -> None:
    assert normalize(text) == text  # a bare "no" repairs only a stretch that begins as the repair does


def test_a_repaired_position_is_applied_where_repaired() -> None:
    start, out = _applied(STUDY, "add a step over the center at the beginning, no wait, at the end")
    assert _ips(out) == [*_ips(start), "center"]


# ----------------------------------------------------------------------------- a verb of raising a setting


@pytest.mark.parametrize(("text", "level"), [
    # a verb of raising a setting is no collision
    pytest.param("bump the stiffness up to high", "high", id="bump-up-to-high"),
    pytest.param("knock the stiffness down to low", "low", id="knock-down-to-low"),
    pytest.param("bump up the stiffness", "high", id="bump-up"),
    # a task verb in a clause of time is no wish to wipe
    pytest.param("it is way too stiff while wiping", "low", id="too-stiff-while-wiping"),
    pytest.param("during the scrubbing the arm is too soft", "high", id="too-soft-during-scrubbing"),
    pytest.param("it feels too rigid when it cleans, make it softer", "low", id="too-rigid-when-it-cleans"),
    # superlatives and verbs of a setting
    pytest.param("put the stiffness on its highest", "high", id="its-highest"),
    pytest.param("set the stiffness to the softest", "low", id="the-softest"),
    pytest.param("please lower the stiffness", "low", id="lower-the-stiffness"),
])
def test_a_stiffness_said_in_other_words_sets_only_the_stiffness(text: str, level: str) -> None:
    start, out = _applied(VISION, text)
    assert _labels(out) == _labels(start) and _traj(out).stiffness == level


def test_a_collision_is_still_one() -> None:
    _start, out = _applied(VISION, "it bumps into the tray at step 3")
    assert _labels(out)[2].vertical == "above"


def test_an_added_touching_step_and_a_stiffness_raise_in_one_sentence() -> None:
    start, out = _applied(VISION, "add a step at the top right corner, on the tray, and crank the stiffness up "
                                  "to high")
    assert _ips(out) == [*_ips(start), "top-right corner"]
    assert _labels(out)[-1].vertical == "touching" and _traj(out).stiffness == "high"


# ----------------------------------------------------------------------------- the task named as a time


# ----------------------------------------------------------------------------- points coordinated


@pytest.mark.parametrize(("text", "steps"), [
    ("press on the bottom left corner and on the top edge as well", [2, 5]),
    ("touch the right edge and the left edge", [1, 4]),
    ("the left edge should touch, and step 2 too", [2, 4]),
])
def test_coordinated_points_of_the_plan_name_their_steps(text: str, steps: list[int]) -> None:
    start, out = _applied(VISION, text)
    assert _ips(out) == _ips(start)  # no step added, none moved
    for i, (a, b) in enumerate(zip(_labels(start), _labels(out), strict=True), start=1):
        assert b.vertical == ("touching" if i in steps else a.vertical)


def test_coordinated_points_with_a_verb_of_the_path_are_still_visited() -> None:
    start, out = _applied(VISION, "then go to the bottom left corner and the left edge")
    assert len(_ips(out)) == len(_ips(start)) + 2


# ----------------------------------------------------------------------------- an ordinal without its noun


@pytest.mark.parametrize(("text", "a", "b"), [("swap the first and the third", 1, 3),
                                              ("could you exchange the fifth with the second", 5, 2),
                                              ("switch the fourth and the first please", 4, 1)])
def test_an_ordinal_after_a_verb_of_editing_steps_is_a_step(text: str, a: int, b: int) -> None:
    start, out = _applied(STUDY, text)
    want = list(_labels(start))
    want[a - 1], want[b - 1] = want[b - 1], want[a - 1]
    assert _labels(out) == want


def test_an_ordinal_before_another_noun_stays_a_word() -> None:
    assert "the second corner" in normalize("swap the second corner with the first")


# ----------------------------------------------------------------------------- stiffness words


@pytest.mark.parametrize(("said", "read"), [("cn you delete step 2", "can you delete step 2"),
                                            ("get rd of step 2", "get rid of step 2"),
                                            ("swap the 2nd and 3rd steps", "swap the 2nd and 3rd steps")])
def test_a_two_consonant_typo_is_read_as_the_one_word_it_can_be(said: str, read: str) -> None:
    from replan.refine.interpreter import spelling

    vocab = spelling.vocabulary(("tray", "sponge"))
    assert spelling.correct(said, vocab)[0] == read


# ----------------------------------------------------------------------------- deleting and keeping


@pytest.mark.parametrize(("text", "kept"), [
    # "go" with no place after a modal deletes
    pytest.param("step 2 has to go", [1, 3, 4, 5], id="step-2-has-to-go"),
    pytest.param("steps 3 and 4 can both go", [1, 2, 5], id="steps-3-and-4-can-go"),
    pytest.param("the last two steps can go now", [1, 2, 3], id="last-two-can-go"),
    # keeping only some steps deletes the others
    pytest.param("keep only steps 1 and 2", [1, 2], id="keep-only-1-and-2"),
    pytest.param("only keep steps 2 to 4", [2, 3, 4], id="only-keep-2-to-4"),
    pytest.param("leave just step 5", [5], id="leave-just-5"),
])
def test_a_step_that_can_go_or_is_not_kept_is_deleted(text: str, kept: list[int]) -> None:
    start, out = _applied(STUDY, text)
    assert _labels(out) == [lab for i, lab in enumerate(_labels(start), 1) if i in kept]


def test_a_step_that_should_go_somewhere_is_moved_not_deleted() -> None:
    start, out = _applied(VISION, "step 2 should go to the top edge")
    assert len(_labels(out)) == len(_labels(start)) and _ips(out)[1] == "top-edge mid point"


# ----------------------------------------------------------------------------- a value with a complaint


@pytest.mark.parametrize(("text", "steps", "seconds"), [
    ("steps 2 and 3 drag on, make them 1 s each", [2, 3], 1.0),
    ("step 1 takes too long, make it 0.8 seconds", [1], 0.8),
    ("step 5 is quite slow, make it take 1.2 s", [5], 1.2),
])
def test_a_duration_said_with_a_speed_word_is_the_target(text: str, steps: list[int], seconds: float) -> None:
    start, out = _applied(VISION, text)
    for i, (a, b) in enumerate(zip(_durations(start), _durations(out), strict=True), start=1):
        assert b == (pytest.approx(seconds) if i in steps else a)


# ----------------------------------------------------------------------------- a complete clause before a comma


@pytest.mark.parametrize(("text", "changed"), [
    ("keep steps 1 and 2 as they are, make step 3 touch", [3]),
    ("leave step 4 alone, put step 5 on the tray", [5]),
    ("steps 2 and 3 are fine, make step 1 touch the tray", [1]),
])
def test_a_kept_scope_before_a_comma_is_not_the_next_wish_s(text: str, changed: list[int]) -> None:
    start, out = _applied(STUDY, text)
    for i, (a, b) in enumerate(zip(_labels(start), _labels(out), strict=True), start=1):
        assert (b.vertical == "touching") if i in changed else (b == a)


# ----------------------------------------------------------------------------- a part of the time


@pytest.mark.parametrize(("text", "step", "factor"), [("trim step 3's time by a quarter", 3, 0.75),
                                                      ("extend step 1 by 20 %", 1, 1.2),
                                                      ("make step 4 longer by 10 percent", 4, 1.1)])
def test_a_change_by_a_part_of_the_time_scales_it(text: str, step: int, factor: float) -> None:
    start, out = _applied(STUDY, text)
    for i, (a, b) in enumerate(zip(_durations(start), _durations(out), strict=True), start=1):
        assert b == (pytest.approx(a * factor, abs=0.01) if i == step else a)


def test_a_part_of_the_time_with_no_sign_is_asked() -> None:
    _not_applied(STUDY, "alter step 2's time by a third")
