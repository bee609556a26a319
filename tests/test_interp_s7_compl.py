"""Session 7: complaints that name a symptom, polite hedges, removals of a setting, and requests
about things the plan lacks. Every sentence is our own (never a paraphrase suite's sentence or a
light rewording of one). Expectations come from the start plans' labels and durations (replan
examples, listed in interp_cases.py) and from what the sentence plainly asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import BACKEND, CAT, POUR, POUR_VISION, STUDY, VISION, applied, interpret
from interp_cases import durations as _durations
from interp_cases import labels as _labels
from replan.bt import BehaviorTree
from replan.refine.edits import AddCondition
from replan.refine.effects import Way, asked


def _others(durations: list[float], step: int) -> list[float]:
    return [d for k, d in enumerate(durations, start=1) if k != step]


def _verticals(tree: BehaviorTree) -> list[str]:
    return [label.vertical for label in _labels(tree)]


# --- pressing into the surface: the steps below it (at the place named) touch it instead --------------------------


@pytest.mark.parametrize(("text", "touching"), [
    ("it jams the sponge down into the surface, way too hard", {3, 5}),
    ("the sponge digs into the tray on the top edge", {5}),
    ("ugh it plunges into the tray near the center", {3}),
    ("step 5 digs into the tray", {5}),
    ("careful, it will crack the tray in the middle", {3}),
])
def test_pressing_makes_the_steps_below_touch(text: str, touching: set[int]) -> None:
    sem, after = applied(VISION, text)
    before = _verticals(sem)
    for k, v in enumerate(_verticals(after), start=1):
        assert v == ("touching" if k in touching else before[k - 1]), (k, v)
    assert [label.ip for label in _labels(after)] == [label.ip for label in _labels(sem)]


def test_pressing_imperative_is_a_wish_not_a_complaint() -> None:
    _, r = interpret(VISION, "shove the sponge into the tray at the center")
    assert not any(d.startswith("read 'shove") for d in r.descriptions)
    assert _verticals(r.tree)[2] == "below"


def test_pressing_on_a_plan_that_never_goes_below_or_touches_is_not_rewritten() -> None:
    _, r = interpret(STUDY, "it keeps stabbing into the tray")  # every step above: no fact fits the symptom
    assert not r.edits


# --- not reaching the surface at a place: the steps there touch it ---------------------------------------------


@pytest.mark.parametrize(("plan", "text", "step"), [
    (VISION, "at the right edge the sponge does not even touch the tray", 1),
    (VISION, "the bottom left corner stays short of the tray", 2),
    (STUDY, "it never reaches the tray at the top right corner", 3),
])
def test_short_of_the_surface_at_a_place(plan: str, text: str, step: int) -> None:
    sem, after = applied(plan, text)
    before = _verticals(sem)
    assert _verticals(after) == [("touching" if k == step else v) for k, v in enumerate(before, start=1)]


def test_short_of_the_surface_without_a_place_is_not_rewritten() -> None:
    _, r = interpret(VISION, "it does not reach the tray")
    assert not any(d.startswith("read 'it does not reach") for d in r.descriptions)


# --- hitting the glass: the step below the rim goes above -------------------------------------------------------


@pytest.mark.parametrize("text", ["the jug keeps banging into the glass", "it knocks against the glass on the way down",
                                  "honestly the jug rattles on the glass"])
def test_colliding_lifts_the_step_below(text: str) -> None:
    sem, after = applied(POUR_VISION, text)
    before = _labels(sem)
    labels = _labels(after)
    assert labels[1].vertical == "above" and labels[1].ip == before[1].ip
    assert labels[0] == before[0] and labels[2:] == before[2:]


def test_colliding_where_nothing_is_below_changes_nothing() -> None:
    _, r = interpret(POUR, "the jug bumps the glass")
    assert not r.edits


# --- abrupt: the move of the phase named takes longer -----------------------------------------------------------


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "it yanks the jug upright at the end", 4),
    (VISION, "it always jerks at the start", 1),
    (STUDY, "it jerks at the end, very sudden", 5),
    (POUR, "the tilt back at the end is really sudden", 4),
])
def test_abrupt_phase_takes_longer(plan: str, text: str, step: int) -> None:
    sem, after = applied(plan, text)
    before, now = _durations(sem), _durations(after)
    assert now[step - 1] > before[step - 1]
    assert _others(now, step) == _others(before, step)


def test_abrupt_without_a_phase_is_not_rewritten() -> None:
    _, r = interpret(POUR, "it jerks around")
    assert not r.edits


# --- needless turning: no rotation -------------------------------------------------------------------------------


def test_pointless_spinning_removes_every_rotation() -> None:
    sem, after = applied(STUDY, "why does it keep spinning the sponge around, pointless")
    assert [label.angle_deg for label in _labels(after)] == [0, 0, 0, 0, 0]
    assert [label.ip for label in _labels(after)] == [label.ip for label in _labels(sem)]


def test_useless_wiggle_at_a_place_removes_its_rotation_only() -> None:
    _, after = applied(STUDY, "the sponge wiggles back and forth at the top left corner for no reason, "
                               "that is useless")
    assert [label.angle_deg for label in _labels(after)] == [0, 0, -45, 45, 90]


def test_a_wish_to_rotate_back_and_forth_is_no_complaint() -> None:
    _, r = interpret(VISION, "keep rotating the sponge back and forth at the corners")
    assert not any("no rotation" in d for d in r.descriptions)


def test_twisting_complaint_on_a_plan_without_rotation_changes_nothing() -> None:
    _, r = interpret(VISION, "it keeps twisting the sponge back and forth")
    assert not r.edits


# --- a step's own duration judged too long: that step takes less --------------------------------------------------


@pytest.mark.parametrize(("plan", "text", "step"), [
    (STUDY, "1.5 seconds for the second step is way too much", 2),
    (POUR, "2.5 seconds for the last move, that is forever", 4),
    (VISION, "2.2 s on the move to the bottom left corner is a waste", 2),
])
def test_overlong_step_gets_shorter(plan: str, text: str, step: int) -> None:
    sem, after = applied(plan, text)
    before, now = _durations(sem), _durations(after)
    assert now[step - 1] < before[step - 1]
    assert _others(now, step) == _others(before, step)


def test_a_duration_other_than_the_steps_is_no_complaint_of_it() -> None:
    _, r = interpret(VISION, "3 seconds for the first move is silly")  # step 1 takes 2 s: 3 s is no judgement of it
    assert _durations(r.tree)[0] >= 2.0


# --- too little poured, said as the present amount: pour more ----------------------------------------------------


@pytest.mark.parametrize("text", ["the glass is only a third full, not enough",
                                  "it barely fills a quarter of the glass, I need more"])
def test_too_little_poured_pours_more(text: str) -> None:
    sem, r = interpret(POUR, text)
    assert r.question is None and r.refusal is None
    assert any(d.startswith("pour more") for d in r.descriptions), r.descriptions
    assert sum(_durations(r.tree)) > sum(_durations(sem))


def test_a_satisfied_description_changes_nothing() -> None:
    _, r = interpret(POUR, "the glass is half full, which is perfect")
    assert not r.edits


# --- polite hedges after "only if" are no conditions -------------------------------------------------------------


@pytest.mark.parametrize(("text", "step", "angle"), [
    ("no rotation on step 2, only if you can", 2, 0),
    ("perhaps step 4 could turn to 0, but only if that's alright by you", 4, 0),
])
def test_only_if_hedge_is_politeness(text: str, step: int, angle: int) -> None:
    _, after = applied(STUDY, text)
    assert _labels(after)[step - 1].angle_deg == angle


def test_only_if_fine_with_you_keeps_the_speed_change() -> None:
    sem, after = applied(STUDY, "make step 3 slower. only if that is fine with you.")
    assert _durations(after)[2] > _durations(sem)[2]


def test_only_if_with_a_real_condition_is_still_a_condition() -> None:
    _, r = interpret(STUDY, "make step 2 touch only if the tray is there")
    assert any(isinstance(e, AddCondition) for e in r.edits)


# --- a verb of removal with a rotation as its object removes the rotation, not the step ---------------------------


@pytest.mark.parametrize(("text", "step"), [
    ("drop the rotation on step 4", 4),
    ("leave out the twist on step 5", 5),
    ("could we get rid of the turns at the top right corner", 3),
    ("skip the turning on step 3, only if you don't mind", 3),
])
def test_removing_a_rotation_keeps_the_step(text: str, step: int) -> None:
    sem, after = applied(STUDY, text)
    assert len(_labels(after)) == len(_labels(sem))
    angles = [label.angle_deg for label in _labels(sem)]
    angles[step - 1] = 0
    assert [label.angle_deg for label in _labels(after)] == angles


def test_skipping_a_step_still_deletes_it() -> None:
    sem, after = applied(STUDY, "skip step 2")
    assert len(_labels(after)) == len(_labels(sem)) - 1


# --- things the plan lacks: refused, naming them -----------------------------------------------------------------


@pytest.mark.parametrize(("plan", "text", "named"), [
    (VISION, "swap the sponge for a paper roll", "paper"),  # a noun modifying a word of the reader ('roll')
    (VISION, "give the tray a dusting of flour", "flour"),  # a light verb with an indirect object
    (POUR, "give the glass a splash of syrup", "syrup"),
    (VISION, "when it is done, rinse the tray", "rinse"),  # an unknown verb starting a later clause
    (POUR, "after pouring, stir the glass", "stir"),
    (VISION, "first, shake the sponge dry", "shake"),
    (POUR, "pour it through the funnel", "funnel"),  # a place of the motion after "through"
    (POUR, "make it lemonade", "lemonade"),  # what the drink should become
    (POUR, "turn it into orange juice please", "juice"),
    (POUR, "make it a cocktail", "cocktail"),
    (POUR, "refill the jug from the tap first", "tap"),  # filling the held object somewhere
    (POUR, "top it up at the sink", "sink"),
    (POUR, "put 3 sugar cubes in the glass", "cubes"),  # a count before the thing
    (POUR, "add 2 lemon slices to the glass", "lemon"),
])
def test_things_the_plan_lacks_are_refused(plan: str, text: str, named: str) -> None:
    _, r = interpret(plan, text)
    assert r.refusal is not None, (r.question, r.descriptions)
    assert named in r.refusal.out_of_scope
    assert not r.edits


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "make it better"),  # vague: asks
    (POUR, "make it smoother"),
    (VISION, "make the whole thing less stretched"),
    (VISION, "the duration is too long"),
])
def test_harmless_real_words_are_not_refused(plan: str, text: str) -> None:
    _, r = interpret(plan, text)
    assert r.refusal is None


@pytest.mark.parametrize(("plan", "text"), [
    (POUR, "make it a bit faster"),
    (VISION, "swap steps 2 and 3"),
    (POUR, "make it go faster"),
])
def test_requests_of_the_plan_still_apply(plan: str, text: str) -> None:
    _, r = interpret(plan, text)
    assert r.refusal is None and r.question is None and r.edits


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "it either hovers above the tray or grinds into it"),  # two symptoms: no one edit removes both
    (VISION, "steps 3 and 5 dig in too deep, make them touch"),  # the remedy is said: read as said
    (STUDY, "do not touch step 1 at all, but step 2 should touch the tray"),  # a negated imperative, no symptom
])
def test_complaints_with_two_symptoms_or_a_remedy_are_not_rewritten(plan: str, text: str) -> None:
    _, r = interpret(plan, text)
    assert not any(d.startswith("read '") and "' as '" in d and d.endswith("tray'") for d in r.descriptions)


@pytest.mark.parametrize("text", ["the glass only gets about a third full, not enough",
                                  "it ends up roughly half full every time, too little"])
def test_the_effect_check_reads_a_present_fill_level_as_no_target(text: str) -> None:
    wanted = asked(text)
    assert wanted.fill is None  # the glass as it is, not the level wished for
    assert wanted.amount is Way.UP


def test_the_effect_check_still_reads_a_wished_fill_level() -> None:
    assert asked("fill it about half full please").fill == 0.5


# --- a place no step visits: asked, with the visit added at the end or after the approach as alternatives ----------


@pytest.mark.parametrize(("plan", "text", "ip"), [
    (STUDY, "it never visits the bottom edge", "bottom-edge mid point"),
    (STUDY, "the robot does not even go to the bottom right corner", "bottom-right corner"),
    (VISION, "it never goes near the bottom right corner", "bottom-right corner"),
])
def test_a_place_never_visited_asks_where_to_add_it(plan: str, text: str, ip: str) -> None:
    sem, r = interpret(plan, text)
    assert r.question is not None and not r.edits and ip in r.question.text
    assert len(r.question.alternatives) == 2
    n = len(_labels(sem))
    for alternative in r.question.alternatives:  # each alternative applies as said, without asking again
        picked = BACKEND.refine(sem, alternative, CAT)
        assert picked.question is None and picked.refusal is None
        labels = _labels(picked.tree)
        assert len(labels) == n + 1 and ip in [label.ip for label in labels]


def test_a_place_the_plan_does_visit_said_as_never_visited_asks() -> None:
    # steps 1 and 2 are there: the complaint contradicts
    _, r = interpret(STUDY, "it never goes to the top left corner")
    assert r.question is not None and not r.edits and "steps 1 and 2" in r.question.text


def test_never_go_there_as_a_wish_still_deletes() -> None:
    _, after = applied(STUDY, "never go to the top left corner")
    assert "top-left corner" not in [label.ip for label in _labels(after)]


def test_a_place_never_wiped_is_a_wish_to_wipe_there_not_a_question() -> None:
    _, r = interpret(VISION, "the top right corner never gets cleaned")  # a passive of the task: wipe there
    assert r.question is None and r.edits
    assert "top-right corner" in [label.ip for label in _labels(r.tree)]


def test_a_wish_that_it_never_goes_somewhere_is_no_complaint() -> None:
    sem, after = applied(STUDY, "I would rather it never goes to the top right corner")  # a wish: read as before
    assert len(_labels(after)) == len(_labels(sem)) - 1
    assert "top-right corner" not in [label.ip for label in _labels(after)]
