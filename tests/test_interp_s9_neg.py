"""Session 9: negation, keeping and exceptions in other voices. Each cause is tested on sentences of
our own (never the paraphrase suites' sentences nor rewordings of them), with near sentences that must
still ask or keep their reading. Expectations come from the start plans' labels, durations and
stiffness (see interp_cases) and from what each sentence plainly asks, never from the interpreter.

PROBES (the ``PROBE`` table at the end, both tasks), written before any change in four voices:
(a) a non-native speaker, (b) a researcher typing fast, (c) a chatty non-expert, (d) a voice
transcript. 31 were used to find causes; 9 (``aside=True``) were run before and then set aside: not
looked at, not tuned on, run again at the end. Figures: right / asked / refused / silently wrong.

| probes | right | asked | refused | silently wrong |
|---|---:|---:|---:|---:|
| (a) non-native, 8: before / after | 2 / 7 | 5 / 1 | 0 / 0 | 1 / 0 |
| (b) researcher, 8 | 2 / 7 | 2 / 1 | 0 / 0 | 4 / 0 |
| (c) chatty, 7 | 2 / 5 | 3 / 2 | 0 / 0 | 2 / 0 |
| (d) transcript, 8 | 2 / 5 | 5 / 3 | 0 / 0 | 1 / 0 |
| all 31 used | 8 / 24 | 15 / 7 | 0 / 0 | 8 / 0 |
| 9 set aside (2-3 a voice) | 0 / 0 | 6 / 6 | 0 / 0 | 3 / 3 |

The set-aside figure did not move: the causes fixed here were not the ones those nine needed.
PROBE_2 (16, written after the first batch, run once before the second): before its batch 6 right,
5 asked, 2 not applied, 3 silently wrong; after 9 right, 6 asked, 1 not applied, 0 silently wrong.

One expectation was widened after the first run, before any fix: "it's not that the sponge isn't
touching, it's just that it's pressing way too hard" on the vision plan, whose steps 3 and 5 are below
the tray, may also raise those two steps onto the surface (the complaint reader's reading of "presses
too hard" there, which is physically the cause), not only soften the arm; the before figures use the
widened expectation.
"""

from __future__ import annotations

from collections.abc import Callable
from enum import StrEnum

import pytest

from interp_cases import (
    CAT,
    POUR,
    STUDY,
    VISION,
    applied,
    asked,
    changed,
    durations,
    interpret,
    labels,
    only_changed,
    start_plan,
    trajectory,
)
from replan.bt import BehaviorTree
from replan.refine.backend import InterpreterAdapter, OutcomeKind
from replan.refine.refiner import Refiner

# --------------------------------------------------------------- a researcher's step: "s3"


@pytest.mark.parametrize(
    ("plan", "text", "step"),
    [
        (STUDY, "s4 slower", 4),  # before: every step slower, silently
        (STUDY, "keep rest as is, s5 touch", 5),  # before: steps 2-5 touched, silently
        (POUR, "s3 tilt less, not s2", 3),
    ],
)
def test_a_step_typed_as_s_and_its_number(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


def test_a_duration_typed_with_s_stays_a_duration() -> None:
    start, out = applied(STUDY, "make step 3 take 3s")
    assert changed(start, out) == {3} and durations(out)[2] == 3.0


# --------------------------------------------------------------- an exception after the predicate, no verb


@pytest.mark.parametrize(
    ("text", "steps", "slower"),
    [
        ("all steps slower but not step 3", {1, 2, 4, 5}, True),  # before: asked
        ("all faster except step 1", {2, 3, 4, 5}, False),  # before: step 1 faster, asked
        ("everything slower except step 2", {1, 3, 4, 5}, True),
        ("all of them quicker apart from step 4", {1, 2, 3, 5}, False),
        ("all steps do slower but not the step three", {1, 2, 4, 5}, True),
        ("all faster exc. s1", {2, 3, 4, 5}, False),
    ],
)
def test_an_exception_after_a_verbless_universal(text: str, steps: set[int], slower: bool) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == steps
    assert all((durations(out)[k - 1] > durations(start)[k - 1]) == slower for k in steps)


def test_a_contrast_that_is_no_exception_is_not_read_as_one() -> None:
    asked(STUDY, "all steps slower, but not too much")


# --------------------------------------------------------------- everything judged fine except one, then its change


@pytest.mark.parametrize(
    ("text", "step"),
    [
        ("everything looks lovely except the second step, could that one maybe press on the tray?", 2),  # before: 1,3-5
        ("everything is perfect except for step 5, make it touch the tray", 5),  # before: steps 1-4, silently
        ("everything seems fine except step 4, that one has to touch", 4),
        ("all good apart from step 3, which needs to be on the tray", 3),
    ],
)
def test_a_judgement_of_the_whole_with_an_exception_changes_the_exception(text: str, step: int) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].vertical == "touching"


@pytest.mark.parametrize(
    ("plan", "text", "step", "slower"),
    [
        (STUDY, "it all looks great apart from the last step, it should be slower", 5, True),
        (POUR, "all good except the last step, make it faster", 4, False),
        (STUDY, "keep everything except step 2, make it slower", 2, True),
    ],
)
def test_the_exception_of_a_judgement_or_keep_said_as_an_order(plan: str, text: str, step: int, slower: bool) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    assert (durations(out)[step - 1] > durations(start)[step - 1]) == slower


def test_a_judgement_with_an_exception_and_no_change_changes_nothing() -> None:
    _, r = interpret(STUDY, "everything is fine except step 2")
    assert not r.edits


# --------------------------------------------------------------- a list kept, "the other ones", "the rest should"


@pytest.mark.parametrize(
    ("text", "steps"),
    [
        ("leave steps 1 and 2 alone and make the others slower", {3, 4, 5}),  # before: steps 2-5, asked
        ("okay so leave step one and step two alone and make the other ones um slower", {3, 4, 5}),  # before: asked
        ("leave step 1 and step 5 alone, make the others slower", {2, 3, 4}),
        ("keep steps 1, 2 and 3 as they are and make the rest slower", {4, 5}),
    ],
)
def test_the_steps_not_in_a_kept_list(text: str, steps: set[int]) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == steps
    assert all(durations(out)[k - 1] > durations(start)[k - 1] for k in steps)


@pytest.mark.parametrize(
    ("text", "steps"),
    [
        ("leave step 1 alone, the rest should touch", {2, 3, 4, 5}),  # before: step 1 touched (the kept one), silently
        ("leave steps 1 and 2 alone, the rest should touch", {3, 4, 5}),  # before: steps 1 and 2, silently
        ("step 3 can stay as it is , the others should touch", {1, 2, 4, 5}),
    ],
)
def test_the_rest_as_a_subject_after_a_keep_clause(text: str, steps: set[int]) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == steps and all(labels(out)[k - 1].vertical == "touching" for k in steps)


def test_a_kept_step_changed_after_the_list_is_still_asked() -> None:
    asked(STUDY, "leave steps 1 and 2 alone and make step 2 slower")


# --------------------------------------------------------------- a keep-clause said after its step


@pytest.mark.parametrize(
    ("plan", "text", "step"),
    [
        (STUDY, "step four please let like it is, and step five make touch the tray", 5),  # before: 4 and 5, silently
        (STUDY, "steps 1 and 2 keep them like they are and make step 4 touch", 4),
        (VISION, "step 2 leave it as it is, step 1 should touch", 1),
    ],
)
def test_a_keep_clause_after_the_step_it_keeps(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].vertical == "touching"


def test_a_keep_clause_alone_after_its_step_changes_nothing() -> None:
    _, r = interpret(STUDY, "step 3 let it unchanged")
    assert not r.edits


# --------------------------------------------------------------- "it's not that X, it's (just) that Y"


@pytest.mark.parametrize(
    ("plan", "text", "step", "check"),
    [
        (
            VISION,
            "it's not that it is too slow, it's that it does not touch the tray at step 2",
            2,
            lambda s, o: labels(o)[1].vertical == "touching",
        ),
        (
            STUDY,
            "honestly it's not like the speed is wrong, it's just that step 2 should be on the tray",
            2,
            lambda s, o: labels(o)[1].vertical == "touching",
        ),
        (
            POUR,
            "it's not that it pours too little, it's just that step 1 is too slow",
            1,
            lambda s, o: durations(o)[0] < durations(s)[0],
        ),
    ],
)
def test_what_is_not_the_problem_then_what_is(plan: str, text: str, step: int, check: object) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and callable(check) and check(start, out)


def test_what_is_not_the_problem_said_alone_is_asked() -> None:
    asked(STUDY, "it's not that step 2 is too slow")  # before: step 2 faster, silently


# --------------------------------------------------------------- clefts: "it's not X, it's Y that ..."


@pytest.mark.parametrize(
    ("plan", "text", "step"),
    [
        (STUDY, "it is not step 2, it is step 3 that should be slower", 3),  # before: steps 2 and 3, silently
        (VISION, "its not the center its the left edge that should um touch", 4),  # before: step 3 moved, silently
        (VISION, "it's not the left edge, it's the centre that needs to touch", 3),
        (POUR, "it's not step 2 it's step 3 that should tilt less", 3),
        (STUDY, "leave step 1 alone, it's the last one that feels way too slow", 5),  # before: steps 1 and 5
    ],
)
def test_a_cleft_names_what_the_change_is_for(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


# --------------------------------------------------------------- "should not be below, on the surface instead"


@pytest.mark.parametrize(
    ("plan", "text", "step"),
    [
        (VISION, "s3 shouldnt be below, on surface instead", 3),  # before: step 3 above, silently
        (VISION, "step 3 should not be below the tray, but on it", 3),  # before: asked
        (VISION, "step 5 must not be under the tray , rather on the surface", 5),
        (STUDY, "step 1 should not be above, just touching", 1),
    ],
)
def test_a_relation_denied_then_the_relation_wished(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].vertical == "touching"


def test_a_relation_denied_then_above_is_above() -> None:
    start, out = applied(VISION, "step 3 should not be below , above")
    assert changed(start, out) == {3} and labels(out)[2].vertical == "above"


# --------------------------------------------------------------- "..., but not step N" at the end


@pytest.mark.parametrize(
    ("plan", "text", "step"),
    [
        (STUDY, "step 4 should touch but not step 5", 4),  # before: asked
        (STUDY, "um so step for should uh like touch the the tray but not step five", 4),
        (POUR, "step 3 should tilt less and not step 2", 3),
    ],
)
def test_a_step_excluded_at_the_end_changes_nothing(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}


def test_not_with_no_step_after_a_change_is_still_asked() -> None:
    asked(STUDY, "step 2 should be slower but not much")


# --------------------------------------------------------------- "I wouldn't touch step 1"


@pytest.mark.parametrize(
    ("text", "steps"),
    [
        ("honestly I wouldn't touch the first step at all, it's the last one that feels way too slow to me", {5}),
        ("I would not change step 2, make step 3 slower", {3}),
        ("i would never touch steps 1 and 2, the rest should be slower", {3, 4, 5}),  # before: steps 1 and 2, silently
    ],
)
def test_advice_not_to_touch_a_step_keeps_it(text: str, steps: set[int]) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == steps


# --------------------------------------------------------------- a negated wish, then the wish (no "do", no comma)


@pytest.mark.parametrize(
    ("plan", "text", "step", "check"),
    [
        (STUDY, "please not make step 2 more fast, make more slow", 2, lambda s, o: durations(o)[1] > durations(s)[1]),
        (STUDY, "dont make it any faster just make step 3 touch", 3, lambda s, o: labels(o)[2].vertical == "touching"),
        (
            STUDY,
            "do not make step 2 slower, make it touch instead",
            2,  # before: steps 2-5 touched, silently
            lambda s, o: labels(o)[1].vertical == "touching",
        ),
        (STUDY, "never make step 4 faster, make it slower", 4, lambda s, o: durations(o)[3] > durations(s)[3]),
    ],
)
def test_a_negated_wish_then_the_wish(plan: str, text: str, step: int, check: object) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and callable(check) and check(start, out)


def test_a_negated_wish_before_the_same_wish_for_another_step() -> None:
    start, out = applied(STUDY, "don't make step 3 touch, make step 4 touch")
    assert changed(start, out) == {4}


# --------------------------------------------------------------- "don't tilt so much on step 3"


@pytest.mark.parametrize(
    ("text", "step"),
    [
        ("dont tilt so much on step three", 3),  # before: step 3 upright, silently
        ("please never tip that far at step 2", 2),
        ("do not tilt it so much on step 3", 3),
    ],
)
def test_not_so_much_tilt_at_a_step_said_after_it(text: str, step: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {step}
    assert labels(start)[step - 1].angle_deg < labels(out)[step - 1].angle_deg < 0


def test_not_so_much_tilt_with_no_step_keeps_its_reading() -> None:
    _, out = applied(POUR, "do not tilt so much")
    assert labels(out)[1].angle_deg == -45 and -90 < labels(out)[2].angle_deg < 0


# --------------------------------------------------------------- a denied step, then a pronoun


@pytest.mark.parametrize(
    ("plan", "text"),
    [
        (STUDY, "not step 1, make it touch"),  # before: step 1 "unchanged", applied
        (STUDY, "no, not step 3 - it should be slower"),
        (POUR, "not step 2, tilt it less"),
    ],
)
def test_a_denied_step_then_a_pronoun_is_asked(plan: str, text: str) -> None:
    asked(plan, text)


@pytest.mark.parametrize(
    ("text", "step"),
    [
        ("not step 1, make the last one touch", 5),  # before: steps 1 and 5 "unchanged", applied
        ("not step 1, the last one should touch", 5),  # before: asked
        ("not step 2, step 3 should touch", 3),
    ],
)
def test_a_denied_step_then_the_step_meant(text: str, step: int) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].vertical == "touching"


# --------------------------------------------------------------- "more slow", "more long"


@pytest.mark.parametrize(
    ("text", "slower"),
    [
        ("step 2 more slow please", True),
        ("make step 3 take more long", True),
        ("step 4 should be more short", False),
    ],
)
def test_a_comparative_said_with_more(text: str, slower: bool) -> None:
    start, out = applied(STUDY, text)
    k = next(iter(changed(start, out)))
    assert len(changed(start, out)) == 1 and (durations(out)[k - 1] > durations(start)[k - 1]) == slower


def test_more_than_is_no_comparative_form() -> None:
    asked(STUDY, "make step 2 more slow than step 3")


# ------------------------------------------------- a bound said of the motion, emphasis, "no need so much"


@pytest.mark.parametrize(
    ("text", "angle"),
    [
        ("oh and whatever you do, please never let it go past fifty degrees", -50),  # before: asked
        ("no matter what, do not let the jug tilt beyond 70 deg", -70),
        ("never let it tip further than 60", -60),
    ],
)
def test_a_bound_said_of_what_it_may_do(text: str, angle: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {3} and labels(out)[2].angle_deg == angle


def test_emphasis_before_a_wish_that_is_no_denial_keeps_its_reading() -> None:
    _, out = applied(POUR, "whatever you do, tilt more")
    assert min(label.angle_deg for label in labels(out)) < -90


@pytest.mark.parametrize(
    ("text", "step"),
    [
        ("is not need so much tilt for the step three", 3),  # before: asked
        ("there is no need for so much tilt on step 3", 3),  # before: asked
        ("no need for that much tilt at step 2", 2),
    ],
)
def test_no_need_for_so_much_tilt(text: str, step: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {step}
    assert labels(start)[step - 1].angle_deg < labels(out)[step - 1].angle_deg < 0


# --------------------------------------------------------------- second batch (after probe set 2)


@pytest.mark.parametrize(
    ("text", "steps"),
    [
        ("don't change steps 1 or 2, make the others faster", {3, 4, 5}),  # before: steps 1 and 2, asked
        ("do not touch step 2 or step 4 and make the rest faster", {1, 3, 5}),
        ("never change step 1, 2 or 3, make the others faster", {4, 5}),
    ],
)
def test_a_negation_over_a_disjunction_keeps_each_step(text: str, steps: set[int]) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == steps and all(durations(out)[k - 1] < durations(start)[k - 1] for k in steps)


def test_a_negated_disjunction_of_changes_is_still_asked() -> None:
    asked(STUDY, "don't make step 2 or 3 faster")  # nothing to do: the plan is as wished


@pytest.mark.parametrize(
    ("text", "steps"),
    [
        ("all the steps make them touch, only the first not", {2, 3, 4, 5}),  # before: every step, silently
        ("make every step touch, just step 2 not", {1, 3, 4, 5}),
        ("all of them should touch but the last one not", {1, 2, 3, 4}),
    ],
)
def test_a_step_named_before_a_final_not_is_the_exception(text: str, steps: set[int]) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == steps and all(labels(out)[k - 1].vertical == "touching" for k in steps)


@pytest.mark.parametrize(
    ("plan", "text", "step", "value"),
    [
        (POUR, "so the second tilt not minus ninety more like minus eighty five", 3, -85),  # before: unchanged
        (POUR, "step 3 not -90 more like -80", 3, -80),
        (STUDY, "not 2 seconds on step 3, more like 3", 3, 3.0),  # before: set to 2 s, silently
    ],
)
def test_a_negated_value_then_more_like_the_value(plan: str, text: str, step: int, value: float) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step}
    said = labels(out)[step - 1].angle_deg if value < 0 else durations(out)[step - 1]
    assert said == value


@pytest.mark.parametrize(
    ("text", "step"),
    [
        ("the step five no more turning please", 5),  # before: asked
        ("no more twisting on step 2", 2),
        ("step 4, no rotation", 4),
    ],
)
def test_no_more_turning_at_a_step(text: str, step: int) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].angle_deg == 0


@pytest.mark.parametrize(
    "text",
    [
        "oh no, I didn't mean all of them, just step 2 should go slower",  # before: every step slower, silently
        "sorry i did not mean every step, only step 4",
        "we did not mean all the steps, just the last one",
    ],
)
def test_a_scope_taken_back_is_asked(text: str) -> None:
    asked(STUDY, text)


# --------------------------------------------------------------- an exception with a change of its own


@pytest.mark.parametrize(
    ("plan", "text", "steps", "check"),
    [
        (
            STUDY,
            "make all the steps slower except step 1, which should be faster",
            {1, 2, 3, 4, 5},  # before: asked
            lambda s, o: (
                durations(o)[0] < durations(s)[0] and all(durations(o)[k] > durations(s)[k] for k in (1, 2, 3, 4))
            ),
        ),
        (
            STUDY,
            "set all steps to 2 seconds apart from step 4 which should take 3 seconds",
            {2, 4},
            lambda s, o: durations(o) == [2.0, 2.0, 2.0, 3.0, 2.0],
        ),
        (
            POUR,
            "make every step faster except step 3, which should be slower",
            {1, 2, 3, 4},
            lambda s, o: durations(o)[2] > durations(s)[2] and durations(o)[0] < durations(s)[0],
        ),
    ],
)
def test_an_exception_with_a_change_of_its_own(plan: str, text: str, steps: set[int], check: object) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == steps and callable(check) and check(start, out)


def test_an_exception_to_what_is_kept_keeps_its_reading() -> None:
    start, out = applied(STUDY, "keep everything except step 2, which should go to the center")
    assert changed(start, out) == {2} and labels(out)[1].ip == "center"


# --------------------------------------------------------------- the probe set


def _st(t: BehaviorTree) -> str:
    return trajectory(t).stiffness


_only = only_changed


def _v(o: BehaviorTree, k: int) -> str:
    return labels(o)[k - 1].vertical


def _a(o: BehaviorTree, k: int) -> int:
    return labels(o)[k - 1].angle_deg


def _d(o: BehaviorTree, k: int) -> float:
    return durations(o)[k - 1]


def slower(s: BehaviorTree, o: BehaviorTree, ks: list[int]) -> bool:
    return all(_d(o, k) > _d(s, k) for k in ks)


def faster(s: BehaviorTree, o: BehaviorTree, ks: list[int]) -> bool:
    return all(_d(o, k) < _d(s, k) for k in ks)


def less_tilt(s: BehaviorTree, o: BehaviorTree, k: int) -> bool:
    return _a(s, k) < _a(o, k) < 0


Check = Callable[[BehaviorTree, BehaviorTree], bool]
PROBE: list[tuple[str, str, str, Check | str, bool]] = []


def add(voice: str, plan: str, text: str, exp: Check | str, aside: bool = False) -> None:
    PROBE.append((voice, plan, text, exp, aside))


# (a) non-native
add("a", STUDY, "please not make step 2 more fast, make more slow", lambda s, o: _only(s, o, {2}) and slower(s, o, [2]))
add(
    "a",
    STUDY,
    "the sponge must stay on tray in corner, not in air, for step one",
    lambda s, o: _only(s, o, {1}) and _v(o, 1) == "touching",
)
add(
    "a",
    STUDY,
    "all steps do slower but not the step three",
    lambda s, o: _only(s, o, {1, 2, 4, 5}) and slower(s, o, [1, 2, 4, 5]),
)
add("a", POUR, "is not need so much tilt for the step three", lambda s, o: _only(s, o, {3}) and less_tilt(s, o, 3))
add(
    "a",
    STUDY,
    "step four please let like it is, and step five make touch the tray",
    lambda s, o: _only(s, o, {5}) and _v(o, 5) == "touching",
)
add("a", POUR, "no more than 60 degree tilt please", lambda s, o: _only(s, o, {3}) and _a(o, 3) == -60, aside=True)
add("a", VISION, "I want not that step 3 go under tray", lambda s, o: _only(s, o, {3}) and _v(o, 3) != "below")
add(
    "a",
    STUDY,
    "except the first, every step must take more long time",
    lambda s, o: _only(s, o, {2, 3, 4, 5}) and slower(s, o, [2, 3, 4, 5]),
)
add(
    "a",
    POUR,
    "tilt not minus 90 in step three, but minus 80",
    lambda s, o: _only(s, o, {3}) and _a(o, 3) == -80,
    aside=True,
)
add("a", STUDY, "don't making the steps 2 or 3 more fast", "ask")
# (b) researcher typing fast
add("b", STUDY, "s2,s3 no touch; s4 touch", lambda s, o: _only(s, o, {4}) and _v(o, 4) == "touching")
add("b", POUR, "tilt never > 70°", lambda s, o: _only(s, o, {3}) and _a(o, 3) == -70)
add("b", STUDY, "all faster exc. s1", lambda s, o: _only(s, o, {2, 3, 4, 5}) and faster(s, o, [2, 3, 4, 5]))
add("b", STUDY, "s4 slower, not s3", lambda s, o: _only(s, o, {4}) and slower(s, o, [4]))
add("b", POUR, "dont chg s1/s4, s2 -> 3s", lambda s, o: _only(s, o, {2}) and _d(o, 2) == 3.0, aside=True)
add("b", STUDY, "keep rest as is, s5 touch", lambda s, o: _only(s, o, {5}) and _v(o, 5) == "touching")
add("b", VISION, "s3 shouldnt be below, on surface instead", lambda s, o: _only(s, o, {3}) and _v(o, 3) == "touching")
add("b", STUDY, "no step < 2s", lambda s, o: _only(s, o, {2}) and _d(o, 2) == 2.0)
add(
    "b",
    STUDY,
    "stiffness not high not low, keep med. s1 faster",
    lambda s, o: _only(s, o, {1}) and faster(s, o, [1]) and _st(o) == "medium",
    aside=True,
)
add("b", POUR, "s3 tilt less, not s2", lambda s, o: _only(s, o, {3}) and less_tilt(s, o, 3))
# (c) chatty non-expert
add(
    "c",
    STUDY,
    "honestly I wouldn't touch the first step at all, it's the last one that feels way too slow to me",
    lambda s, o: _only(s, o, {5}) and faster(s, o, [5]),
)
add(
    "c",
    POUR,
    "I don't think it needs to tip quite that far on the big pour, if that makes sense",
    lambda s, o: _only(s, o, {3}) and less_tilt(s, o, 3),
)
add(
    "c",
    STUDY,
    "everything looks lovely except the second step, could that one maybe actually press on the tray?",
    lambda s, o: _only(s, o, {2}) and _v(o, 2) == "touching",
)
add(
    "c",
    VISION,
    "it's not that the sponge isn't touching, it's just that it's pressing way too hard",
    lambda s, o: (
        _st(o) == "low" and (changed(s, o) == set() or (changed(s, o) == {3, 5} and _v(o, 3) == _v(o, 5) == "touching"))
    ),
)
add(
    "c",
    POUR,
    "I'd rather it didn't rush the pour so much, but please leave the going back part as it is",
    lambda s, o: (
        changed(s, o)
        and changed(s, o) <= {1, 2, 3}
        and all(_d(o, k) >= _d(s, k) for k in (1, 2, 3))
        and _only(s, o, {1, 2, 3})
    ),
    aside=True,
)
add(
    "c",
    STUDY,
    "could you make all of them a touch quicker, well, apart from the very first one, that one's fine",
    lambda s, o: _only(s, o, {2, 3, 4, 5}) and faster(s, o, [2, 3, 4, 5]),
    aside=True,
)
add(
    "c",
    POUR,
    "oh and whatever you do, please never let it go past fifty degrees",
    lambda s, o: _only(s, o, {3}) and _a(o, 3) == -50,
)
add(
    "c",
    STUDY,
    "I really don't want the sponge twisting around at all, none of the steps should turn",
    lambda s, o: len(labels(o)) == 5 and all(_a(o, k) == 0 for k in range(1, 6)) and _st(o) == "medium",
)
add(
    "c",
    STUDY,
    "it would be nice if it didn't hang around so long at step one",
    lambda s, o: _only(s, o, {1}) and faster(s, o, [1]),
    aside=True,
)
add(
    "c",
    VISION,
    "please don't skip the centre, but it really shouldn't be going under the tray there",
    lambda s, o: _only(s, o, {3}) and _v(o, 3) != "below",
)
# (d) voice transcript
add(
    "d",
    STUDY,
    "um so step for should uh like touch the the tray but not step five",
    lambda s, o: _only(s, o, {4}) and _v(o, 4) == "touching",
)
add(
    "d",
    POUR,
    "uh dont tilt so much on step three no i mean step two",
    lambda s, o: _only(s, o, {2}) and less_tilt(s, o, 2),
)
add(
    "d",
    STUDY,
    "okay so leave step one and step two alone and make the other ones um slower",
    lambda s, o: _only(s, o, {3, 4, 5}) and slower(s, o, [3, 4, 5]),
)
add(
    "d",
    POUR,
    "no more than forty degrees on the the second one",
    lambda s, o: _only(s, o, {2}) and _a(o, 2) == -40,
    aside=True,
)
add(
    "d",
    STUDY,
    "so like every step except uh the last one should be faster",
    lambda s, o: _only(s, o, {1, 2, 3, 4}) and faster(s, o, [1, 2, 3, 4]),
)
add(
    "d",
    VISION,
    "its not the center its the left edge that should um touch",
    lambda s, o: _only(s, o, {4}) and _v(o, 4) == "touching",
)
add(
    "d",
    STUDY,
    "step three should not take less than two seconds uh and step two neither",
    lambda s, o: _only(s, o, {2}) and _d(o, 2) == 2.0,
)
add(
    "d",
    POUR,
    "dont make it any faster just uh make the tilt on step three a bit smaller",
    lambda s, o: _only(s, o, {3}) and less_tilt(s, o, 3),
)
add(
    "d",
    STUDY,
    "the sponge shouldnt be so stiff you know like not so hard",
    lambda s, o: changed(s, o) == set() and _st(o) == "low",
)
add(
    "d",
    STUDY,
    "dont change nothing else but step two should take three seconds",
    lambda s, o: _only(s, o, {2}) and _d(o, 2) == 3.0,
    aside=True,
)


# PROBE_2: 16 more, written after the first batch of fixes and run once before the second.
PROBE_2: list[tuple[str, str, str, Check | str, bool]] = []


def add2(voice: str, plan: str, text: str, exp: Check | str) -> None:
    PROBE_2.append((voice, plan, text, exp, False))


# (a) non-native
add2(
    "a", STUDY, "for step 3 is not good the touching, it must be in air", "ask"
)  # step 3 already above: nothing to change
add2(
    "a",
    STUDY,
    "all the steps make them touch, only the first not",
    lambda s, o: _only(s, o, {2, 3, 4, 5}) and all(_v(o, k) == "touching" for k in (2, 3, 4, 5)),
)
add2("a", POUR, "not so fast the step two please, more slow", lambda s, o: _only(s, o, {2}) and slower(s, o, [2]))
add2("a", STUDY, "the step five no more turning please", lambda s, o: _only(s, o, {5}) and _a(o, 5) == 0)
# (b) researcher
add2("b", STUDY, "s1 & s4: no change. s2 -> touching", lambda s, o: _only(s, o, {2}) and _v(o, 2) == "touching")
add2("b", POUR, "tilt s3 -80 not -90", lambda s, o: _only(s, o, {3}) and _a(o, 3) == -80)
add2("b", STUDY, "dur >= 2s everywhere", lambda s, o: _only(s, o, {2}) and _d(o, 2) == 2.0)
add2("b", VISION, "s3,s5 touching not below", lambda s, o: _only(s, o, {3, 5}) and _v(o, 3) == _v(o, 5) == "touching")
# (c) chatty
add2(
    "c",
    STUDY,
    "I hate to be picky but the fourth step really shouldn't be hovering, it ought to be on the tray like the others "
    "should be",
    lambda s, o: 4 in changed(s, o) and _v(o, 4) == "touching",
)
add2(
    "c",
    POUR,
    "the tipping back at the end is fine, I wouldn't change that, but the big tilt could be gentler",
    lambda s, o: _only(s, o, {3}) and less_tilt(s, o, 3),
)
add2(
    "c",
    STUDY,
    "oh no, I didn't mean all of them, just step 2 should go slower",
    lambda s, o: _only(s, o, {2}) and slower(s, o, [2]),
)
add2(
    "c",
    VISION,
    "none of the steps should be digging into the tray, honestly",
    lambda s, o: _only(s, o, {3, 5}) and _v(o, 3) != "below" and _v(o, 5) != "below",
)
# (d) transcript
add2(
    "d",
    STUDY,
    "um dont change step one or two just make three four and five uh faster",
    lambda s, o: _only(s, o, {3, 4, 5}) and faster(s, o, [3, 4, 5]),
)
add2(
    "d",
    POUR,
    "so the second tilt not minus ninety more like minus eighty five",
    lambda s, o: _only(s, o, {3}) and _a(o, 3) == -85,
)
add2(
    "d",
    STUDY,
    "no no not step two i said step three should touch",
    lambda s, o: _only(s, o, {3}) and _v(o, 3) == "touching",
)
add2(
    "d",
    VISION,
    "the centre one it should not go under the tray it should uh just touch",
    lambda s, o: _only(s, o, {3}) and _v(o, 3) == "touching",
)


class Verdict(StrEnum):
    RIGHT = "right"
    ASKED = "asked"
    REFUSED = "refused"
    NOT_APPLIED = "not applied"  # the refiner said that the request changed nothing
    WRONG = "silently wrong"


def judge(plan: str, text: str, exp: Check | str) -> Verdict:
    """One probe's outcome against its expectation ("ask" or a check of (start, after))."""
    start = start_plan(plan)
    out = Refiner(InterpreterAdapter(), CAT).refine(start, text, [])
    if out.kind is OutcomeKind.QUESTION:
        return Verdict.RIGHT if exp == "ask" else Verdict.ASKED
    if out.kind is OutcomeKind.REFUSED:
        return Verdict.REFUSED
    if out.kind is OutcomeKind.FAILED:
        return Verdict.NOT_APPLIED
    ok = out.kind is OutcomeKind.APPLIED and exp != "ask" and callable(exp) and exp(start, out.tree)
    return Verdict.RIGHT if ok else Verdict.WRONG


SET_ASIDE_WRONG = frozenset(
    (
        "dont chg s1/s4, s2 -> 3s",
        "I'd rather it didn't rush the pour so much, but please leave the going back part as it is",
        "could you make all of them a touch quicker, well, apart from the very first one, that one's fine",
    )
)
"""Set-aside probes still silently wrong at the end (not looked at: they measure how far the fixes
carry over, and are reported, not tuned on)."""


def _probe_params() -> list[object]:
    """The probes; the set-aside ones still silently wrong are strict expected failures: the day one is
    read right, its test passes and (strict) fails the suite, so it is moved out of SET_ASIDE_WRONG."""
    return [pytest.param(*p, id=p[2][:40], marks=pytest.mark.xfail(
        strict=True, reason="set aside, not tuned on: still silently wrong")) if p[2] in SET_ASIDE_WRONG
        else pytest.param(*p, id=p[2][:40]) for p in PROBE + PROBE_2]


@pytest.mark.parametrize(("voice", "plan", "text", "exp", "aside"), _probe_params())
def test_probe_set(voice: str, plan: str, text: str, exp: Check | str, aside: bool) -> None:
    """Every probe is right or asks, as measured after this work (AFTER); none is silently wrong
    except the set-aside ones listed in SET_ASIDE_WRONG, which were not tuned on."""
    got = judge(plan, text, exp)
    assert got is AFTER.get(text, Verdict.RIGHT), got


# The probes' verdicts after this work, where not right (asked: a question, never a silent change).
AFTER: dict[str, Verdict] = {
    "the sponge must stay on tray in corner, not in air, for step one": Verdict.ASKED,  # which corner?
    "no step < 2s": Verdict.ASKED,
    "I don't think it needs to tip quite that far on the big pour, if that makes sense": Verdict.ASKED,
    "please don't skip the centre, but it really shouldn't be going under the tray there": Verdict.ASKED,
    "uh dont tilt so much on step three no i mean step two": Verdict.ASKED,
    "step three should not take less than two seconds uh and step two neither": Verdict.ASKED,
    "dont make it any faster just uh make the tilt on step three a bit smaller": Verdict.ASKED,
    # probe set 2
    "for step 3 is not good the touching, it must be in air": Verdict.NOT_APPLIED,  # it is in the air already
    "s1 & s4: no change. s2 -> touching": Verdict.ASKED,
    "I hate to be picky but the fourth step really shouldn't be hovering, it ought to be on the tray like the others "
    "should be": Verdict.ASKED,
    "the tipping back at the end is fine, I wouldn't change that, but the big tilt could be gentler": Verdict.ASKED,
    "oh no, I didn't mean all of them, just step 2 should go slower": Verdict.ASKED,
    "none of the steps should be digging into the tray, honestly": Verdict.ASKED,
    "um dont change step one or two just make three four and five uh faster": Verdict.ASKED,
    # set aside (not looked at, not tuned on)
    "no more than 60 degree tilt please": Verdict.ASKED,
    "tilt not minus 90 in step three, but minus 80": Verdict.ASKED,
    "stiffness not high not low, keep med. s1 faster": Verdict.ASKED,
    "it would be nice if it didn't hang around so long at step one": Verdict.ASKED,
    "no more than forty degrees on the the second one": Verdict.ASKED,
    "dont change nothing else but step two should take three seconds": Verdict.ASKED,
}

