"""Round 5 (both halves) became development data: the general causes behind its wrong answers and
questions, each tested on sentences of our own (never the suite's sentences nor light rewordings).
Expectations come from the start plans' labels, durations and stiffness (replan examples) and from
what the sentence plainly asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import BACKEND, CAT, POUR, STUDY, VISION, applied, asked, durations, interpret, labels, trajectory
from replan.bt import BehaviorTree
from replan.examples import example


def _ips(tree: BehaviorTree) -> list[str]:
    return [label.ip for label in labels(tree)]


# ----------------------------------------------------------------------------- "no actually" repairs a word


@pytest.mark.parametrize(("plan", "text", "level"), [
    (VISION, "put the stiffness on medium no actually high", "high"),
    (POUR, "stiffness low, no, make it high", "high"),
    (STUDY, "go with high stiffness no actually low", "low"),
])
def test_no_actually_and_no_make_it_repair_the_word_before(plan: str, text: str, level: str) -> None:
    start, out = applied(plan, text)
    assert trajectory(out).stiffness == level and labels(out) == labels(start)


def test_scratch_that_repairs_a_number() -> None:
    start, out = applied(STUDY, "step 2 should take 3 seconds scratch that 4 seconds")
    assert durations(out) == [2.0, 4.0, 2.0, 2.0, 2.0] and durations(start)[1] == 1.5


# ----------------------------------------------------------------------------- a degree word under negation


@pytest.mark.parametrize(("plan", "text", "level"), [
    (POUR, "i don't like how tightly it grips the jug, not so tight", "low"),
    (STUDY, "the arm should not be that rigid", "low"),
    (STUDY, "the grip on the sponge should not be this tight", "low"),
    (POUR, "don't let it hold the jug so loosely", "high"),
    (VISION, "it should never be this floppy", "high"),
])
def test_so_or_too_with_a_manner_word_under_negation_asks_for_less_of_it(plan: str, text: str, level: str) -> None:
    start, out = applied(plan, text)
    assert trajectory(start).stiffness == "medium" and trajectory(out).stiffness == level
    assert labels(out) == labels(start) and durations(out) == durations(start)


# ----------------------------------------------------------------------------- a quantity named with no direction


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "could you adjust the speed a little"),
    (POUR, "mess around with the angles a bit"),
    (POUR, "can you rework the timing of the moves"),
    (STUDY, "tweak the stiffness slightly please"),
    (VISION, "fiddle with the positions"),
    (VISION, "could you alter the angle of step 2 a bit"),
])
def test_a_quantity_to_change_with_no_direction_or_amount_is_asked(plan: str, text: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and "which way" in r.question.text


@pytest.mark.parametrize(("plan", "text", "expect"), [
    (VISION, "adjust the speed a little", "faster"),
    (POUR, "mess around with the angles a bit", "deeper"),
    (STUDY, "tweak the stiffness slightly", "stiffer"),
])
def test_the_question_s_first_alternative_applies_as_said(plan: str, text: str, expect: str) -> None:
    r = asked(plan, text)
    start, out = applied(plan, r.question.alternatives[0])  # type: ignore[union-attr]
    if expect == "faster":
        assert all(a < b for a, b in zip(durations(out), durations(start), strict=True))
    elif expect == "stiffer":
        assert trajectory(out).stiffness == "high"
    else:  # pour more: the jug tilts as deep and pours longer
        assert sum(durations(out)) > sum(durations(start))


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "adjust the speed of step 2 to 3 seconds"),
    (STUDY, "change the angle of step 2 to 45 degrees"),
    (STUDY, "tweak the stiffness up to high"),
])
def test_a_direction_or_a_value_makes_it_an_ordinary_request(plan: str, text: str) -> None:
    applied(plan, text)


# ----------------------------------------------------------------------------- a proportion of the durations


@pytest.mark.parametrize(("plan", "text", "factor"), [
    (POUR, "double every duration", 2.0),
    (POUR, "the times should be cut by half", 0.5),
    (POUR, "chop all the durations in half", 0.5),
    (VISION, "please double the timings", 2.0),
    (POUR, "double the durations of all the moves", 2.0),
])
def test_halving_or_doubling_the_durations_scales_time_and_nothing_else(plan: str, text: str, factor: float) -> None:
    start, out = applied(plan, text)
    assert durations(out) == [round(d * factor, 3) for d in durations(start)]
    assert labels(out) == labels(start)  # the tilt (the amount poured) stays as it was


# ----------------------------------------------------------------------------- a change of the whole motion's time


@pytest.mark.parametrize(("plan", "text", "delta"), [
    (POUR, "make it softer and the whole motion 2 seconds longer", 2.0),
    (VISION, "the entire sequence should be 1.5 s shorter", -1.5),
    (STUDY, "can the whole thing take 3 seconds more", 3.0),
])
def test_seconds_more_or_less_for_the_whole_motion_change_its_total(plan: str, text: str, delta: float) -> None:
    start, out = applied(plan, text)
    before, after = durations(start), durations(out)
    assert sum(after) == pytest.approx(sum(before) + delta, abs=0.05)
    ratios = [a / b for a, b in zip(after, before, strict=True)]
    assert max(ratios) - min(ratios) < 0.02  # every step in proportion, none cut to a fixed time


def test_each_step_of_the_whole_motion_is_each_step_s_own_change() -> None:
    start, out = applied(VISION, "make every step of the whole motion 0.5 seconds shorter")
    assert durations(out) == [round(d - 0.5, 3) for d in durations(start)]


# ----------------------------------------------------------------------------- 'it all' after a one-step change


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "run it all once more"),
    (VISION, "go through it all a second time"),
    (STUDY, "repeat it all from the start"),
])
def test_it_all_is_the_whole_motion_even_after_a_one_step_change(plan: str, text: str) -> None:
    from replan.refine.backend import Focus
    start = example(plan, CAT).sem
    r = BACKEND.refine(start, text, CAT, focus=Focus(1, (2,)))
    assert r.question is None and r.refusal is None and r.edits, (r.question, r.not_understood)
    # the whole motion runs twice (a repeat of the trajectory or a copy of all its steps), not step 2 alone
    traj_steps = len(trajectory(r.tree).waypoints)
    repeated_node = any(getattr(e, "op", "") == "repeat_nodes" for e in r.edits)
    assert repeated_node or traj_steps == 2 * len(trajectory(start).waypoints), r.edits
    assert not any(getattr(e, "start", None) == 2 and getattr(e, "end", None) == 2 for e in r.edits)


# ----------------------------------------------------------------------------- an exception that carries the change


@pytest.mark.parametrize(("plan", "text", "step", "ip", "vertical"), [
    (POUR, "leave everything as it is except step 2, which should go to the center", 2, "center", None),
    (VISION, "keep all the steps apart from the last one, which should be touching", 5, None, "touching"),
    (STUDY, "everything stays the same except the second pose, which needs to be at the center", 2, "center", None),
    (STUDY, "keep everything except step 3: that one should be at the center", 3, "center", None),
])
def test_the_exception_to_what_is_kept_is_the_step_that_changes(
        plan: str, text: str, step: int, ip: str | None, vertical: str | None) -> None:
    start, out = applied(plan, text)
    before, after = labels(start), labels(out)
    assert [k for k in range(len(before)) if before[k] != after[k]] == [step - 1]
    if ip is not None:
        assert after[step - 1].ip == ip
    if vertical is not None:
        assert after[step - 1].vertical == vertical


def test_an_exception_with_no_change_said_changes_nothing_silently() -> None:
    _, r = interpret(STUDY, "keep everything except step 3")
    assert not r.edits


# ----------------------------------------------------------------------------- the time of the move from A to B


@pytest.mark.parametrize(("plan", "text", "step", "faster"), [
    (STUDY, "it takes forever to go from the left edge to the right edge", 5, True),
    (STUDY, "getting from the top right corner over to the left edge is way too slow", 4, True),
    (POUR, "the move from the left rim to the right rim drags", 2, True),
    (VISION, "moving from the right edge to the bottom left corner should take 4 seconds", 2, False),
])
def test_the_time_of_the_move_from_one_point_to_the_next_is_that_step_s(
        plan: str, text: str, step: int, faster: bool) -> None:
    start, out = applied(plan, text)
    before, after = durations(start), durations(out)
    assert len(after) == len(before) and labels(out) == labels(start)  # no pose added
    assert [k + 1 for k in range(len(before)) if before[k] != after[k]] == [step]
    assert (after[step - 1] < before[step - 1]) is faster


# ----------------------------------------------------------------------------- an amount said as a sentence of its own


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (VISION, "could step 2 go a bit slower? say 4 seconds.", 2, 4.0),
    (POUR, "the last move should be slower. maybe 3.5 seconds", 4, 3.5),
    (STUDY, "I'd like step 3 to be quicker. about 1 second would be nice.", 3, 1.0),
])
def test_an_amount_after_a_full_stop_is_the_amount_of_the_wish_before_it(
        plan: str, text: str, step: int, seconds: float) -> None:
    start, out = applied(plan, text)
    before, after = durations(start), durations(out)
    assert after[step - 1] == seconds
    assert [d for k, d in enumerate(after) if k != step - 1] == [d for k, d in enumerate(before) if k != step - 1]


def test_a_sentence_with_a_step_of_its_own_is_not_joined() -> None:
    start, out = applied(VISION, "make step 2 slower. step 4 should take 3 seconds")
    assert durations(out)[3] == 3.0 and durations(out)[1] > durations(start)[1]


# ----------------------------------------------------------------------------- 'two times' grading a comparative


@pytest.mark.parametrize(("plan", "text", "step", "factor"), [
    (VISION, "make step 3 two times more slow", 3, 2.0),
    (POUR, "step 2 twice faster please", 2, 0.5),
    (STUDY, "the fourth move should be 2 times quicker", 4, 0.5),
])
def test_two_times_before_a_comparative_of_speed_is_its_factor_not_a_repetition(
        plan: str, text: str, step: int, factor: float) -> None:
    start, out = applied(plan, text)
    assert labels(out) == labels(start)  # nothing repeated
    before, after = durations(start), durations(out)
    assert after[step - 1] == pytest.approx(before[step - 1] * factor, abs=0.01)
    assert [d for k, d in enumerate(after) if k != step - 1] == [d for k, d in enumerate(before) if k != step - 1]


# ----------------------------------------------------------------------------- a stroke between two steps, N times


@pytest.mark.parametrize(("plan", "text", "first", "last", "runs"), [
    (VISION, "keep scrubbing between steps 2 and 3, say 4 times", 2, 3, 4),
    (STUDY, "keep wiping between steps 2 and 3 three times", 2, 3, 3),
    (STUDY, "wipe between steps 3 and 4 repeatedly, like 3 times", 3, 4, 3),
])
def test_wiping_between_two_steps_with_a_count_repeats_those_two_steps(
        plan: str, text: str, first: int, last: int, runs: int) -> None:
    start, out = applied(plan, text)
    before, after = _ips(start), _ips(out)
    stroke = before[first - 1:last]
    expected = before[:first - 1] + stroke * runs + before[last:]
    assert after == expected


# ----------------------------------------------------------------------------- 'what is left' after a deletion


@pytest.mark.parametrize(("plan", "text", "deleted"), [
    (VISION, "delete the first step, then lower all that is left onto the tray", 1),
    (STUDY, "remove the approach, then make the ones that are left touch the tray", 1),
    (VISION, "remove step 5, then bring whatever remains down onto the tray", 5),
])
def test_what_is_left_after_a_deletion_is_the_remaining_steps_not_the_left_side(
        plan: str, text: str, deleted: int) -> None:
    start, out = applied(plan, text)
    expected_ips = [ip for k, ip in enumerate(_ips(start)) if k != deleted - 1]
    assert _ips(out) == expected_ips  # no pose added, none moved to the left
    assert all(label.vertical == "touching" for label in labels(out))


def test_what_remains_after_a_deletion_is_sped_up_alone() -> None:
    start, out = applied(POUR, "delete step 2 and make what remains faster")
    kept = [d for k, d in enumerate(durations(start)) if k != 1]
    assert len(durations(out)) == 3 and all(a < b for a, b in zip(durations(out), kept, strict=True))


def test_what_is_left_of_the_tray_is_not_read_as_steps() -> None:
    _, r = interpret(VISION, "move step 2 to what is left of the tray")
    assert "remaining steps" not in " ".join(r.not_understood) + (r.question.text if r.question else "")


# ----------------------------------------------------------------------------- 'whatever comes after X'


def test_whatever_follows_a_point_is_the_step_after_it() -> None:
    start, out = applied(STUDY, "whatever follows the top right corner should touch the tray")
    assert _ips(out) == _ips(start)  # no new visit of the corner
    assert [label.vertical for label in labels(out)] == ["above", "above", "above", "touching", "above"]


@pytest.mark.parametrize(("plan", "text", "step", "slower"), [
    (VISION, "what comes just after the center needs to be slower", 4, True),
    (POUR, "the one that precedes the last step should be quicker", 3, False),
    (STUDY, "whatever comes after step 2 should take longer", 3, True),
])
def test_what_comes_after_or_precedes_a_step_is_its_neighbour(plan: str, text: str, step: int, slower: bool) -> None:
    start, out = applied(plan, text)
    before, after = durations(start), durations(out)
    assert len(after) == len(before) and _ips(out) == _ips(start)
    assert [k + 1 for k in range(len(before)) if before[k] != after[k]] == [step]
    assert (after[step - 1] > before[step - 1]) is slower


# ----------------------------------------------------------------------------- 'a full N seconds'


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (POUR, "could the first move take a full 4 seconds", 1, 4.0),
    (POUR, "step 2 should last a full three seconds please", 2, 3.0),
    (VISION, "give step 2 a good 3 seconds", 2, 3.0),
])
def test_a_full_or_good_before_a_time_is_an_intensifier_not_a_full_glass(
        plan: str, text: str, step: int, seconds: float) -> None:
    start, out = applied(plan, text)
    before, after = durations(start), durations(out)
    assert labels(out) == labels(start)  # nothing poured more
    assert after[step - 1] == seconds
    assert [d for k, d in enumerate(after) if k != step - 1] == [d for k, d in enumerate(before) if k != step - 1]


# ----------------------------------------------------------------------------- a verb of pouring said too fast


@pytest.mark.parametrize("text", [
    "it pours way too fast",
    "it tips the water out too quickly",
    "the robot empties everything out much too fast",
])
def test_the_jug_pouring_too_fast_slows_the_move_into_the_deepest_tilt(text: str) -> None:
    start, out = applied(POUR, text)
    before, after = durations(start), durations(out)
    assert labels(out) == labels(start)
    assert [k + 1 for k in range(len(before)) if before[k] != after[k]] == [3]  # -90°: where the water flows
    assert after[2] > before[2]


# ----------------------------------------------------------------------------- 'not right, try again'


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "nope, that's not it, give it another go"),
    (STUDY, "meh not great, try once more"),
    (POUR, "that's not what i wanted, have another try"),
])
def test_a_judgement_with_a_retry_and_nothing_named_is_asked(plan: str, text: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and "what is not right" in r.question.text


def test_the_retry_question_offers_running_it_again_which_applies() -> None:
    r = asked(POUR, "that's not what i wanted, have another try")
    start, out = applied(POUR, r.question.alternatives[0])  # type: ignore[union-attr]
    assert len(trajectory(out).waypoints) == 2 * len(trajectory(start).waypoints)


# ----------------------------------------------------------------------------- the task again on a plan that does it


@pytest.mark.parametrize("text", ["scrub it all once more", "wipe the tray again", "clean the tray another time"])
def test_the_task_again_on_a_plan_that_already_does_it_repeats_the_wiping(text: str) -> None:
    start = BACKEND.refine(example(STUDY, CAT).sem, "make steps 2 to 5 touch the tray", CAT).tree
    r = BACKEND.refine(start, text, CAT)
    assert r.question is None and r.edits, (r.question, r.not_understood)
    before, after = _ips(start), _ips(r.tree)
    assert after == before + before[1:]  # steps 2-5 (the contact) once more, the approach once
    assert all(label.vertical == "touching" for label in labels(r.tree)[1:])


# ----------------------------------------------------------------------------- places to see to, nothing said of how


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "the edges, can you deal with them?"),
    (STUDY, "could you sort out the corners"),
    (POUR, "those poses, please fix them"),
])
def test_places_to_see_to_with_no_change_said_are_asked_about(plan: str, text: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and "what should change there" in r.question.text


def test_places_with_the_change_said_are_applied() -> None:
    start, out = applied(VISION, "fix step 2 so it touches")
    assert labels(out)[1].vertical == "touching" and _ips(out) == _ips(start)


# ----------------------------------------------------------------------------- every excepted step


@pytest.mark.parametrize(("said", "spared"), [
    ("every step but steps 2 and 3 should touch the tray", {2, 3}),
    ("all steps except steps 2, 3 and 5 should touch the tray", {2, 3, 5}),
    ("every step except step 1 and step 4 should touch the tray", {1, 4}),
    ("all steps except step 2 should touch the tray", {2}),
])
def test_all_steps_except_a_list_spares_every_step_of_the_list(said: str, spared: set[int]) -> None:
    """An exception names each step it spares; reading only the first of them ("except steps 2 and
    3" sparing step 2 only) changed a step the person had excluded, with no question."""
    start = example("cleaning-user-study", CAT).sem
    r = BACKEND.refine(start, said, CAT)
    assert r.question is None and r.refusal is None, (r.question, r.refusal)
    before = [w.target.vertical for w in trajectory(start).waypoints]  # type: ignore[union-attr]
    after = [w.target.vertical for w in trajectory(r.tree).waypoints]  # type: ignore[union-attr]
    assert len(after) == len(before)
    for k, (b, a) in enumerate(zip(before, after, strict=True), start=1):
        assert a == (b if k in spared else "touching"), (k, b, a)
