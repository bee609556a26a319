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
is not blind. A second wave (16, ``PROBE2``, written after those fixes and scored before looking at
its answers): before 10 / 1 / 1 / 4, after 14 / 0 / 1 / 1 (per voice in docs/interpreter.md,
"Session 9: complaints in other voices"). Set aside (8 more, two a voice, run before and after
only): before 8 / 0 / 0 / 0 (two of them right by asking), after the same. A third wave (12,
``PROBE3``, after the second wave's fixes): before 11 / 0 / 0 / 1, after 12 / 0 / 0 / 0.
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


# --- second wave: care judged too much, a wish asked as a negative question, the start of the pour -------------------

@pytest.mark.parametrize(("plan", "text"), [(STUDY, "way too careful"), (POUR, "honestly it's overly cautious"),
                                            (VISION, "robot is too much careful, very slow everywhere")])
def test_too_careful_is_too_slow(plan: str, text: str) -> None:
    start, out = applied(plan, text)
    assert labels(out) == labels(start)
    assert all(b < a for a, b in zip(durations(start), durations(out), strict=True))


def test_too_careful_at_a_place_is_those_steps() -> None:
    assert _slower(STUDY, "it's overly cautious around the corners") == ({1, 2, 3}, False)


def test_a_gentle_wipe_is_not_too_careful() -> None:
    start, r = interpret(VISION, "the wiping is too gentle, the dirt just stays there")
    assert durations(r.tree) == durations(start)  # force (session 8: stiffer, or asked), not speed


@pytest.mark.parametrize(("plan", "text"), [(POUR, "wouldn't it be better if it went a bit slower"),
                                            (STUDY, "couldn't it go a bit slower"),
                                            (POUR, "so shouldn't it be better to go slower")])
def test_a_wish_asked_as_a_negative_question(plan: str, text: str) -> None:
    start, out = applied(plan, text)
    assert labels(out) == labels(start)
    assert all(b > a for a, b in zip(durations(start), durations(out), strict=True))


def test_a_negative_statement_keeps_its_negation() -> None:
    _, r = interpret(POUR, "it would not be better if it went slower")
    assert r.question is not None or durations(r.tree) == durations(interpret(POUR, "hello")[0])


@pytest.mark.parametrize("text", ["uh it kinda jerks when it um starts pouring", "jerk @ pour start",
                                  "it lurches the moment it begins to tilt"])
def test_abrupt_when_the_pour_starts_asks_which_tilting_move(text: str) -> None:
    r = asked(POUR, text)  # POUR: steps 2 (-45°) and 3 (-90°) tilt the jug; the flow starts past 52°, in step 3
    assert "make step 2 slower" in r.question.alternatives and "make step 3 slower" in r.question.alternatives


def test_abrupt_at_the_start_is_still_the_first_move() -> None:
    assert _slower(POUR, "it jerks at the very start") == ({1}, True)


@pytest.mark.parametrize("text", ["glass is never enough full for me", "the cup is never filled enough",
                                  "my glass is not ever full"])
def test_the_glass_never_full_pours_more(text: str) -> None:
    assert _poured_more(text)


def test_an_imperative_never_to_fill_it_full_pours_less() -> None:
    start, out = applied(POUR, "never fill the glass full")
    assert _deepest(out)[0] < _deepest(start)[0]


@pytest.mark.parametrize(("text", "step"), [
    ("nothing happens at the left edge", 4),  # VISION: step 4 at the left edge, above
    ("nothing really happens on the bottom left corner, it just wipes the centre", 2),
    ("the left edge never gets wiped, only the centre does", 4),
])
def test_nothing_happening_at_a_place_touches_there_not_at_the_contrast(text: str, step: int) -> None:
    start, out = applied(VISION, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].vertical == "touching"


def test_nothing_happening_where_the_plan_presses_is_asked() -> None:
    asked(VISION, "in the middle nothing is happening, only on edges")  # step 3 at the center goes below


# --- third wave: "too much" as a degree, strong as force, slamming as abrupt ---------------------------------------

@pytest.mark.parametrize(("plan", "text", "steps", "slower"), [
    (STUDY, "it goes too much fast on the left edge", {4}, True),
    (POUR, "the end is too much slow", {4}, False),
    (STUDY, "is too much slow, whole thing", {1, 2, 3, 4, 5}, False),
])
def test_too_much_before_an_adjective_is_its_degree(plan: str, text: str, steps: set[int], slower: bool) -> None:
    assert _slower(plan, text) == (steps, slower)


def test_too_much_before_a_noun_is_still_an_amount() -> None:
    start, out = applied(POUR, "it pours too much water")
    assert _deepest(out)[0] < _deepest(start)[0]


@pytest.mark.parametrize(("text", "steps"), [("the sponge is pushing too strong on top edge", [5]),
                                             ("it presses too much strong", [3, 5]),
                                             ("honestly it scrubs way too strongly in the centre", [3])])
def test_too_strong_is_force(text: str, steps: list[int]) -> None:
    start, out = applied(VISION, text)  # VISION: steps 3 and 5 below
    assert changed(start, out) == set(steps) and all(labels(out)[k - 1].vertical == "touching" for k in steps)


def test_not_strong_enough_is_not_too_much_force() -> None:
    _, r = interpret(VISION, "the sponge is not strong enough")
    assert r.question is not None or all(label.vertical != "touching" for label in labels(r.tree))


@pytest.mark.parametrize("text", ["and then it like slams back down at the end", "it whips the jug back at the end",
                                  "it slams back upright"])
def test_slamming_back_at_the_end_is_the_last_move_slower(text: str) -> None:
    assert _slower(POUR, text) == ({4}, True)


# --- care asked for at a place: slower there, or a softer arm (asked; no pose added) -------------------------------

@pytest.mark.parametrize(("text", "steps"), [("be careful at the corners", "steps 1 , 2 and 3"),
                                             ("go carefully around the corners", "steps 1 , 2 and 3"),
                                             ("please be extra careful on the left edge", "step 4")])
def test_care_at_a_place_asks_slower_or_softer(text: str, steps: str) -> None:
    r = asked(STUDY, text)  # before: "be careful at the corners" inserted the two corners the plan lacks
    assert f"make {steps} slower" in r.question.alternatives and "make the arm softer" in r.question.alternatives


def test_care_at_a_place_no_step_visits_is_asked() -> None:
    asked(STUDY, "please be extra careful near the bottom right corner")


def test_care_at_the_rim_of_the_glass_asks_slower() -> None:
    r = asked(POUR, "be careful at the right rim")  # POUR: steps 2 and 3 at the right rim
    assert "make steps 2 and 3 slower" in r.question.alternatives


def test_gentle_at_a_place_keeps_its_reading() -> None:
    start, out = applied(STUDY, "please be gentle on the left edge")
    assert labels(out) == labels(start)
