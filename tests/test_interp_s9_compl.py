"""Session 9: complaints and indirect wishes in other voices (``complaints.py``). Every sentence is
our own, written in four voices (a non-native speaker, a researcher typing fast, a chatty
non-expert, a voice transcript), never a paraphrase suite's sentence or a light rewording of one.
Expectations come from the start plans' labels, durations and stiffness (``interp_cases``: VISION,
STUDY, POUR) and from what each sentence plainly says.

Probe set (``tests/probe_s9_compl.py``: 32 requests, 8 a voice, over both tasks, written and given
their results before any change; run it with ``PYTHONPATH=src python tests/probe_s9_compl.py
--aside``). Right (a question counted right only where one was acceptable) / asked / refused /
silently wrong, BEFORE: (a) non-native 6 / 2 / 0 / 0, (b) fast typist 5 / 1 / 0 / 2, (c) chatty
6 / 0 / 0 / 2, (d) transcript 6 / 0 / 0 / 2; all 23 / 3 / 0 / 6. AFTER: (a) 8 / 0 / 0 / 0, (b)
7 / 1 / 0 / 0, (c) 8 / 0 / 0 / 0, (d) 8 / 0 / 0 / 0; all 31 / 1 / 0 / 0 (left: "s4 hovers, never
contacts tray", "s4" for step 4 is not read). These sentences found the causes, so the after figure
is not blind. Set aside (8 more, two a voice, run before and after only): before 8 / 0 / 0 / 0
(two of them right by asking), after: see docs/interpreter.md, "Session 9: complaints in other voices".
"""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, changed, durations, interpret, labels


def _slower(plan: str, text: str) -> tuple[set[int], bool]:
    """The steps the request changed, and whether each got slower; poses unchanged."""
    start, out = applied(plan, text)
    assert labels(out) == labels(start)
    steps = changed(start, out)
    ds, do = durations(start), durations(out)
    ways = {do[k - 1] > ds[k - 1] for k in steps}
    assert len(ways) == 1, (ds, do)
    return steps, ways.pop()


def _deepest(tree) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """The deepest tilt [deg] and how long the plan spends at it [s]."""
    tilts = [abs(label.angle_deg) for label in labels(tree)]
    deepest = max(tilts)
    return deepest, sum(d for t, d in zip(tilts, durations(tree), strict=True) if t == deepest)


def _poured_more(text: str) -> bool:
    start, out = applied(POUR, text)
    (a, ta), (b, tb) = _deepest(start), _deepest(out)
    return b > a or (b == a and tb > ta)


# --- a speed judged of the first or the last move -----------------------------------------------------------------

@pytest.mark.parametrize(("plan", "text", "step", "slower"), [
    (POUR, "the last bit is rushed", 4, True),
    (POUR, "end retract too abrupt", 4, True),
    (POUR, "the final move is way too slow", 4, False),
    (STUDY, "it dawdles at the start", 1, False),
    (STUDY, "the very beginning feels hurried", 1, True),
    (STUDY, "it rushes at the end", 5, True),
])
def test_a_pace_of_the_first_or_last_move_changes_that_step(plan: str, text: str, step: int, slower: bool) -> None:
    assert _slower(plan, text) == ({step}, slower)


def test_a_pace_from_the_start_to_the_end_is_not_one_step() -> None:
    _, r = interpret(STUDY, "it rushes from the start to the end")
    assert r.question is not None or changed(*applied(STUDY, "it rushes from the start to the end")) == {1, 2, 3, 4, 5}


def test_rushing_back_to_the_start_is_not_the_first_move() -> None:
    _, r = interpret(STUDY, "it rushes back to the start")
    assert r.question is not None or 1 not in changed(*applied(STUDY, "it rushes back to the start"))


# --- a place said as the subject of a pace, and "when it gets to" a place -----------------------------------------

@pytest.mark.parametrize(("plan", "text", "steps", "slower"), [
    (STUDY, "corners rushed", {1, 2, 3}, True),  # STUDY: steps 1-3 at the top corners
    (STUDY, "the left edge feels way too slow", {4}, False),
    (VISION, "the top edge is kind of rushed", {5}, True),
    (STUDY, "I don't know, it feels like it's in a big hurry when it gets to the right edge", {5}, True),
    (VISION, "it crawls once it reaches the centre", {3}, False),
    (STUDY, "it goes way too quick as soon as it comes to the left edge", {4}, True),
])
def test_a_pace_of_a_place_changes_the_steps_there(plan: str, text: str, steps: set[int], slower: bool) -> None:
    assert _slower(plan, text) == (steps, slower)


def test_a_place_no_step_visits_said_as_rushed_is_asked() -> None:
    asked(STUDY, "the bottom right corner feels rushed")


def test_hurrying_between_two_places_is_not_the_steps_at_both() -> None:
    asked(STUDY, "it hurries when it goes from the left edge to the right edge")


# --- spilling: said of the water (existential), or as a degree of spilling -----------------------------------------

@pytest.mark.parametrize("text", ["theres water all over the table after", "there's water on the table every time",
                                  "it would be lovely if it didn't splash so much", "it spills so much"])
def test_spilling_with_no_amount_is_asked(text: str) -> None:
    r = asked(POUR, text)
    assert "pour less water" in r.question.alternatives


def test_spilling_an_amount_of_water_keeps_pouring_less() -> None:
    start, out = applied(POUR, "it spills too much water")
    assert _deepest(out)[0] < _deepest(start)[0]


# --- a restrictive focus on the filling: the amount now, too little -------------------------------------------------

@pytest.mark.parametrize("text", ["it only fills the glass like half way", "the robot just gives me a bit of water",
                                  "it barely fills a third of the glass"])
def test_only_filling_part_of_the_glass_pours_more(text: str) -> None:
    assert _poured_more(text)


def test_an_imperative_to_fill_part_of_the_glass_pours_less() -> None:
    start, out = applied(POUR, "just fill the glass half way")
    assert _deepest(out)[0] < _deepest(start)[0]


# --- dropped articles and subjects, progressive states ---------------------------------------------------------------

def test_flying_over_it_with_no_contact_is_hovering() -> None:
    start, out = applied(STUDY, "sponge is not touching tray never, only flying over it")
    assert [label.vertical for label in labels(out)][1:] == ["touching"] * 4
    assert labels(out)[0] == labels(start)[0]


def test_flying_over_the_tray_alone_is_not_read_as_hovering() -> None:
    _, r = interpret(STUDY, "it's flying over the tray")
    assert r.question is not None or all(label.vertical == "above" for label in labels(r.tree))


@pytest.mark.parametrize("text", ["is taking too much long time, whole thing", "takes way too long"])
def test_the_whole_taking_too_long_with_no_subject(text: str) -> None:
    start, out = applied(STUDY, text)
    assert labels(out) == labels(start)
    assert all(b < a for a, b in zip(durations(start), durations(out), strict=True))


def test_a_part_taking_too_long_with_no_subject_is_not_the_whole() -> None:
    _, r = interpret(STUDY, "takes forever to get to the corner")
    assert r.question is not None


@pytest.mark.parametrize(("text", "step"), [("the left edge is staying dirty after cleaning", 4),
                                            ("the bottom left corner is remaining dirty", 2)])
def test_a_place_staying_dirty_touches_there(text: str, step: int) -> None:
    start, out = applied(VISION, text)  # VISION: steps 3 and 5 below, 1, 2 and 4 above
    assert changed(start, out) == {step} and labels(out)[step - 1].vertical == "touching"
