"""The language layer on sentences of its own (round-3 preparation, i10-lang).

Each test exercises one construction with words that are not in the paraphrase suites: the role
of a noun decides a refusal, spelling in context, speech, number words, verbs of raising and
lowering, and a correction of the last request through the refiner's undo. Expectations come from
the start plans' labels and durations (the bundled examples), never from the interpreter.
"""

from __future__ import annotations

import re

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.backend import InterpreterAdapter
from replan.refine.interpreter import InterpreterBackend
from replan.refine.interpreter.scope import object_nouns
from replan.refine.interpreter.spelling import correct, name_words, vocabulary
from replan.refine.interpreter.text import normalize
from replan.refine.refiner import Refiner

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()
NAMES = tuple(sorted({*CAT.names, *(ip for n in CAT.names for ip in CAT.ip_names(n))}))


def _start(plan: str) -> BehaviorTree:
    return example(plan, CAT).sem


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in tree.trajectories()[0][1].waypoints]  # type: ignore[misc]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def _stiffness(tree: BehaviorTree) -> str:
    return tree.trajectories()[0][1].stiffness


def _applied(plan: str, text: str) -> tuple[BehaviorTree, BehaviorTree]:
    start = _start(plan)
    r = BACKEND.refine(start, text, CAT)
    assert r.question is None and r.refusal is None and r.edits, (text, r.question, r.refusal)
    return start, r.tree


# ----------------------------------------------------------------------------- out of scope by role


@pytest.mark.parametrize(("plan", "text", "named"), [
    ("cleaning-user-study", "put a splash of vinegar on the tray first", "vinegar"),  # a measure of a thing
    ("cleaning-user-study", "scrub the corners with a toothbrush", "toothbrush"),  # an instrument
    ("cleaning-user-study", "wipe the counter too", "counter"),  # the object of a verb of wiping
    ("cleaning-user-study", "the sink is filthy, wipe it as well", "sink"),  # a pronoun's antecedent
    ("cleaning-user-study", "hum a tune while you wipe", "tune"),  # the object of a clause-initial verb
    ("pouring-correct", "fetch the kettle and pour from it", "kettle"),
    ("pouring-correct", "pour it into the vase instead", "vase"),  # a place of a verb of pouring
    ("pouring-correct", "pour into the mug", "mug"),  # a real word near 'jug' but commoner: no typo
])
def test_a_thing_in_an_object_role_is_refused(plan: str, text: str, named: str) -> None:
    start = _start(plan)
    r = BACKEND.refine(start, text, CAT)
    assert r.refusal is not None and named in r.refusal.out_of_scope and r.tree == start, (r.refusal, r.question)
    assert r.refusal.can_do


@pytest.mark.parametrize(("plan", "text"), [
    ("cleaning-user-study", "sorry for the hassle, but could step 2 touch the tray"),  # an apology
    ("cleaning-user-study", "i hate to be a nuisance but make step 3 slower"),  # a predicate noun
    ("cleaning-user-study", "keep the sponge firmly in your hand and make step 4 touch"),  # the robot's own
    ("pouring-correct", "that is hardly a sip"),  # a complaint, a predicate noun
    ("pouring-correct", "try a steeper angle on step 3"),  # an adjective before the reader's noun
    ("cleaning-user-study", "take a break at the end"),  # a light verb: its object is an event
])
def test_a_noun_that_is_not_handled_is_not_refused(plan: str, text: str) -> None:
    r = BACKEND.refine(_start(plan), text, CAT)
    assert r.refusal is None, r.refusal


def test_the_head_of_a_noun_phrase_is_its_last_noun() -> None:
    from replan.refine.interpreter.lexicon import Lexicon

    lex = Lexicon(CAT, "tray", "sponge")
    plan = {"tray", "sponge"}
    assert object_nouns(normalize("use a soft bristle brush"), lex, plan) == ["brush"]
    assert object_nouns(normalize("use a different angle"), lex, plan) == []
    assert object_nouns(normalize("go over the whole tray while touching it the whole time"), lex, plan) == []


# ----------------------------------------------------------------------------- spelling in context


def test_a_real_word_after_a_determiner_is_read_as_the_plan_noun_it_is_one_edit_from() -> None:
    start, out = _applied("pouring-correct", "tilt the jog to minus 60 at step 2")
    assert _labels(out)[1].angle_deg == -60 and _labels(out)[1].ip == _labels(start)[1].ip


@pytest.mark.parametrize(("text", "read"), [
    ("rotate step 2 to minsu 30", "minus 30"),  # before a number: a word that takes one
    ("wait 5 mins", "5 mins"),  # after a number: the unit stays
    ("tilt it a tad les", "a tad less"),  # after a degree word: a comparative
    ("put it on the trey", "the tray"),
])
def test_a_correction_fits_the_words_around_it(text: str, read: str) -> None:
    fixed, _ = correct(text, vocabulary(NAMES), name_words(NAMES))
    assert read in fixed, fixed


def test_a_turn_said_with_a_misspelt_minus_is_a_negative_angle() -> None:
    start, out = _applied("cleaning-user-study", "turn step 3 to minsu 90 degres")
    assert _labels(out)[2].angle_deg == -90 and _labels(out)[2].axis == "turning"
    assert _labels(out)[:2] == _labels(start)[:2]


# ----------------------------------------------------------------------------- speech


def test_hesitations_and_a_filler_like_say_nothing() -> None:
    start, out = _applied("cleaning-user-study", "uh um so like make step 2 uh touch the tray")
    assert _labels(out)[1].vertical == "touching"
    assert [l.vertical for l in _labels(out)[2:]] == [l.vertical for l in _labels(start)[2:]]


def test_a_confirmation_after_yeah_is_a_sentence_of_its_own() -> None:
    _, out = _applied("cleaning-user-study", "make the stiffness high yeah high is fine")
    assert _stiffness(out) == "high"


def test_a_list_of_steps_without_commas() -> None:
    start, out = _applied("cleaning-user-study", "make steps one two three slower")
    a, b = _durations(start), _durations(out)
    assert all(b[i] > a[i] for i in range(3)) and b[3:] == a[3:]


def test_an_apology_before_the_request_is_politeness() -> None:
    start, out = _applied("cleaning-user-study", "sorry for the trouble, but could step 1 be slower")
    assert _durations(out)[0] > _durations(start)[0] and _durations(out)[1:] == _durations(start)[1:]


def test_a_topic_then_a_verb_of_setting_sets_the_stiffness() -> None:
    _, out = _applied("cleaning-user-study", "the stiffness, um, set it to high please")
    assert _stiffness(out) == "high"


# ----------------------------------------------------------------------------- raising and lowering


@pytest.mark.parametrize(("text", "level"), [
    ("bump up the stiffness", "high"),
    ("dial the stiffness down", "low"),
    ("could you raise the stiffness", "high"),
    ("reduce the stiffness a bit", "low"),
    ("can the stiffness go down to low", "low"),
])
def test_a_verb_of_raising_or_lowering_the_stiffness(text: str, level: str) -> None:
    _, out = _applied("cleaning-user-study", text)
    assert _stiffness(out) == level


def test_turning_the_speed_down_is_slower() -> None:
    start, out = _applied("pouring-correct", "turn down the speed")
    assert sum(_durations(out)) > sum(_durations(start))


def test_a_step_that_is_dragging_is_made_faster() -> None:
    start, out = _applied("pouring-correct", "step 1 is dragging")
    assert _durations(out)[0] < _durations(start)[0] and _durations(out)[1:] == _durations(start)[1:]


def test_twisting_is_turning() -> None:
    _, out = _applied("cleaning-user-study", "twist step 3 to 45 degrees")
    assert (_labels(out)[2].axis, _labels(out)[2].angle_deg) == ("turning", 45)
    _, out = _applied("cleaning-user-study", "no twisting at all")
    assert {l.angle_deg for l in _labels(out)} == {0}


# ----------------------------------------------------------------------------- number words and values


def test_a_value_said_with_minus_is_an_angle_and_not_a_range() -> None:
    start, out = _applied("cleaning-user-study", "make step 4 minus 30")
    assert _labels(out)[3].angle_deg == -30 and len(_labels(out)) == len(_labels(start))


def test_the_negated_value_is_the_old_one() -> None:
    start, out = _applied("cleaning-user-study", "set step 3 to 60 degrees, not minus 45")
    assert _labels(out)[2].angle_deg == 60 and _labels(start)[2].angle_deg == -45


def test_an_intensifier_before_a_unit() -> None:
    _, out = _applied("cleaning-user-study", "give step 1 three full seconds")
    assert _durations(out)[0] == pytest.approx(3.0)


def test_half_its_time_is_twice_as_fast() -> None:
    start, out = _applied("cleaning-user-study", "do every step in half the time")
    assert _durations(out) == pytest.approx([d / 2 for d in _durations(start)])


def test_a_couple_is_two() -> None:
    assert normalize("repeat the last two steps a couple of times") == "repeat the last 2 steps 2 times"


def test_an_indefinite_ordinal_step_is_a_new_step_at_that_position() -> None:
    start, out = _applied("cleaning-user-study", "add a fourth step over the center")
    a, b = _labels(start), _labels(out)
    assert len(b) == len(a) + 1 and b[3].ip == "center" and b[:3] == a[:3] and b[4:] == a[3:]


# ----------------------------------------------------------------------------- corrections of the last request


def _session(plan: str, *requests: str) -> tuple[BehaviorTree, BehaviorTree, list]:
    ex = example(plan, CAT)
    refiner = Refiner(InterpreterAdapter(), CAT, vision_exe=ex.exe, vision_sem=ex.sem)
    sem, outcomes = ex.sem, []
    for text in requests:
        outcome = refiner.refine(sem, text)
        outcomes.append(outcome)
        if outcome.success:
            sem = outcome.tree
    return ex.sem, sem, outcomes


def test_a_correction_replaces_the_word_it_negates() -> None:
    start, end, outcomes = _session("cleaning-user-study", "make step 2 slower", "no, not slower, i meant faster")
    assert all(o.success for o in outcomes)
    assert _durations(end)[1] < _durations(start)[1] and _durations(end)[2:] == _durations(start)[2:]
    assert any(m.startswith("undid 'make step 2 slower'") for m in outcomes[1].messages)


def test_a_correction_of_the_steps_moves_the_change_to_them() -> None:
    start, end, _ = _session("cleaning-user-study", "make step 3 touch the tray", "oops, wrong one, i meant step 4")
    assert _labels(end)[2] == _labels(start)[2] and _labels(end)[3].vertical == "touching"


def test_putting_it_back_how_it_was_is_the_undo() -> None:
    start, end, outcomes = _session("pouring-correct", "tilt step 3 to minus 70",
                                    "actually, put it back the way it was")
    assert outcomes[1].success and end == start


def test_a_contrast_about_the_plan_is_no_correction_of_the_last_request() -> None:
    start, end, _ = _session("cleaning-user-study", "make step 1 slower",
                             "no, not the top right corner in step 3, the bottom left corner")
    assert _labels(end)[2].ip == "bottom-left corner" and _durations(end)[0] > _durations(start)[0]


def test_a_correction_without_an_earlier_change_asks() -> None:
    _, _, outcomes = _session("cleaning-user-study", "no no, i meant slower")
    assert outcomes[0].question is not None and not outcomes[0].success


def test_a_word_of_a_refusal_is_named_as_said() -> None:
    r = BACKEND.refine(_start("cleaning-user-study"), "wipe the counter too", CAT)
    assert r.refusal is not None and re.search(r"'counter'", r.refusal.text)


def test_duplicate_is_a_repetition_word() -> None:
    start = _start("pouring-correct")
    r = BACKEND.refine(start, "duplicate the first two steps", CAT)
    assert r.question is None and r.refusal is None
    before = [w.target for w in start.trajectories()[0][1].waypoints]
    after = [w.target for w in r.tree.trajectories()[0][1].waypoints]
    assert after == before[:2] + before[:2] + before[2:]  # a copy of steps 1-2 right after them


def test_keeping_the_object_at_an_angle_holds_for_every_step() -> None:
    _, out = _applied("cleaning-vision", "keep the sponge at 45 degrees")
    assert {l.angle_deg for l in _labels(out)} == {45}


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    ("cleaning-user-study", "step 3 turns too far, 20 is plenty", 3, -20),  # (its turn, -45°, made smaller)
    ("pouring-correct", "do not rotate step 2 that hard, minus 30 would be fine", 2, -30),
])
def test_a_bare_value_said_to_be_enough_for_a_rotation_is_its_angle(plan: str, text: str, step: int,
                                                                     angle: int) -> None:
    start, out = _applied(plan, text)
    assert _labels(out)[step - 1].angle_deg == angle
    assert [l for k, l in enumerate(_labels(out)) if k != step - 1] == \
        [l for k, l in enumerate(_labels(start)) if k != step - 1]


def test_a_step_said_to_be_fine_is_no_angle() -> None:
    assert "deg" not in normalize("step 2 is fine, but tilt step 3 more")


def test_the_noun_move_is_a_step_and_no_verb_of_moving() -> None:
    start, out = _applied("cleaning-user-study", "the last move over to the left, give it three seconds")
    assert _labels(out) == _labels(start) and _durations(out)[-1] == pytest.approx(3.0)


def test_after_a_verb_of_placing_to_the_end_is_the_destination() -> None:
    start, out = _applied("cleaning-user-study", "shift step 1 to the very end")
    assert _labels(out) == [*_labels(start)[1:], _labels(start)[0]]


def test_after_the_last_one_said_as_a_number_word_is_a_position() -> None:
    start, out = _applied("cleaning-vision", "after the last one go to the center and press it there")
    a, b = _labels(start), _labels(out)
    assert b[:len(a)] == a and [(l.ip, l.vertical) for l in b[len(a):]] == [("center", "touching")]


def test_the_middle_steps_are_counted_from_both_ends() -> None:
    start, out = _applied("cleaning-user-study", "the middle three steps should be slower")
    a, b = _durations(start), _durations(out)
    assert [b[i] > a[i] for i in range(5)] == [False, True, True, True, False]
    r = BACKEND.refine(_start("pouring-correct"), "make the middle step slower", CAT)  # 4 steps: no middle one
    assert r.question is not None and r.edits == ()


def test_the_same_for_other_steps_repeats_the_last_request_there() -> None:
    start, end, outcomes = _session("cleaning-vision", "tilt step 1 to 30 degrees",
                                    "and the one before step 3 the same way")
    assert not outcomes[1].success  # "the one before step 3" is no reference this reads: it asks, never guesses
    start, end, outcomes = _session("cleaning-vision", "make step 2 take 3 seconds", "apply that to step 5 too")
    assert all(o.success for o in outcomes)
    assert _durations(end)[1] == pytest.approx(3.0) and _durations(end)[4] == pytest.approx(3.0)
    assert _durations(end)[2:4] == _durations(start)[2:4]


def test_the_next_one_counts_from_the_steps_the_last_request_touched() -> None:
    start, end, outcomes = _session("cleaning-vision", "make step 2 touch the tray", "the next step as well")
    assert all(o.success for o in outcomes)
    assert [l.vertical for l in _labels(end)[1:3]] == ["touching", "touching"]
    assert _labels(end)[3:] == _labels(start)[3:]


@pytest.mark.parametrize("text", ["never delete anything, only make step 2 slower",
                                  "do not swap or drop steps, just make step 2 slower"])
def test_a_negated_verb_of_an_edit_asks_for_no_such_edit(text: str) -> None:
    start, out = _applied("cleaning-vision", text)
    assert _labels(out) == _labels(start) and _durations(out)[1] > _durations(start)[1]
