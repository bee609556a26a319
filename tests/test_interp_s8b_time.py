"""Session 8, second wave: times and speeds (``quantities.change_by``, ``quantities.task_time``,
``negation.unit_mismatch``, ``negation.path_bound``). Every sentence is our own, written before the
rules; expectations come from the start plans' durations and labels (``interp_cases``: VISION, STUDY,
POUR) and from what each sentence plainly says.

Probe set (``PROBE`` at the end of this file, 20 requests over both tasks, results given before any change): BEFORE
7 right / 4 asked / 0 refused / 9 silently wrong ("slow it down 2 seconds" set every step to 2 s,
"speed step 3 up half a second" set it to 0.5 s, "add 2 seconds to the whole thing" made the whole
motion 2 s, "make step 4 quicker by a second" divided its time by 1.5, "slow the pouring down a
second" scaled every step, "never tilt past 3 seconds" set the tilts upright and every step to 3 s,
"dont go beyond step 3" deleted a step, "the tilt should last 3 seconds" set every step, "slow
down step 2, it should be on the tray the whole time" made only step 2 touch). AFTER 17 right (5
of them the right question) / 2 asked / 0 refused / 1 open ("slow the pouring down a second": 1 s more
on every step; it could mean 1 s in all).
"""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, changed, durations, labels

# STUDY durations 2, 1.5, 2, 2, 2; POUR 2.5, 2, 2, 2.5; VISION 2, 2.2, 1.6, 1.6, 1.8


# --- a change by an amount said without "by" ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "want"),
    [
        (STUDY, "slow it down 2 seconds", [4.0, 3.5, 4.0, 4.0, 4.0]),  # before: every step 2 s
        (POUR, "speed step 3 up half a second", [2.5, 2.0, 1.5, 2.5]),  # before: step 3 0.5 s
        (STUDY, "slow step 2 down a second", [2.0, 2.5, 2.0, 2.0, 2.0]),
        (STUDY, "slow down step 2 1 s", [2.0, 2.5, 2.0, 2.0, 2.0]),  # before: step 2 1 s
        (POUR, "speed everything up 1 second", [1.5, 1.0, 1.0, 1.5]),
        (VISION, "make step 4 quicker by a second", [2.0, 2.2, 1.6, 0.6, 1.8]),  # before: 1.6 / 1.5
    ],
)
def test_a_change_by_an_amount_said_without_by(plan: str, text: str, want: list[float]) -> None:
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


@pytest.mark.parametrize(
    ("plan", "text", "total"),
    [
        (POUR, "add 2 seconds to the whole thing", 11.0),  # before: the whole motion 2 s
        (STUDY, "add 3 seconds in total", 12.5),
        (POUR, "take 2 s off the whole motion", 7.0),
    ],
)
def test_seconds_added_to_the_whole_motion_change_its_total(plan: str, text: str, total: float) -> None:
    _, out = applied(plan, text)
    assert sum(durations(out)) == pytest.approx(total, abs=0.02)


@pytest.mark.parametrize(
    ("plan", "text", "want"),
    [
        (STUDY, "speed up step 2 to 1 s", [2.0, 1.0, 2.0, 2.0, 2.0]),  # "to": the value itself
        (STUDY, "slow down steps 2 and 3 to 3 s", [2.0, 3.0, 3.0, 2.0, 2.0]),
    ],
)
def test_a_value_said_with_to_stays_the_value(plan: str, text: str, want: list[float]) -> None:
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


def test_the_whole_motion_taking_a_time_is_still_its_total() -> None:
    _, out = applied(POUR, "the whole motion should take 12 s in total")  # "take": not a cut
    assert sum(durations(out)) == pytest.approx(12.0, abs=0.02)


def test_a_second_before_a_noun_is_an_ordinal() -> None:
    r = asked(STUDY, "add a second pose after step 2")  # not "1 s"
    assert "1 s" not in r.question.text


# --- a phase noun with a time ---------------------------------------------------------------------------------


@pytest.mark.parametrize("text", ["the tilt should last 3 seconds", "make the tilt last 3 s",
                                  "the tilting should take 3 secs"])
def test_the_tilt_with_a_time_asks_the_deepest_tilt_first(text: str) -> None:
    r = asked(POUR, text)  # POUR: deepest tilt step 3 (-90°)
    assert r.question.alternatives[0] == "step 3 should take 3 s"
    assert "the whole thing should take 3 s" in r.question.alternatives


def test_the_deepest_tilt_with_a_time_is_still_applied() -> None:
    start, out = applied(POUR, "the deepest tilt should last 3 seconds")
    assert changed(start, out) == {3} and durations(out)[2] == 3.0


# --- a rotation bound said in seconds ------------------------------------------------------------------------


@pytest.mark.parametrize(("text", "noun"), [("never tilt past 3 seconds", "tilt"),
                                             ("don't turn it more than 2 secs", "turn"),
                                             ("the jug should never tip beyond 4 s", "tilt")])
def test_a_rotation_bound_in_seconds_asks_naming_the_mismatch(text: str, noun: str) -> None:
    r = asked(POUR, text)
    assert "degrees, not seconds" in r.question.text
    assert any(a.startswith(f"never {noun} past") for a in r.question.alternatives)


def test_a_rotation_bound_in_degrees_is_not_asked_about_units() -> None:
    _, out = applied(POUR, "never tilt past 45 deg")
    assert all(abs(label.angle_deg) <= 45 for label in labels(out))


# --- a bound on the path ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "alt"),
    [
        (STUDY, "dont go beyond step 3", "delete steps 4 to 5"),  # before: a step deleted
        (VISION, "please don't go further than step 4", "delete step 5"),
        (POUR, "the arm should not move past step 2", "delete steps 3 to 4"),
    ],
)
def test_a_bound_on_the_path_asks_to_end_there(plan: str, text: str, alt: str) -> None:
    r = asked(plan, text)
    assert r.question.alternatives == (alt,)


def test_the_alternative_removes_the_steps_after_the_bound() -> None:
    start, out = applied(STUDY, "delete steps 4 to 5")
    assert labels(out) == labels(start)[:3]


def test_a_bound_at_the_last_step_changes_nothing() -> None:
    r = asked(VISION, "it should never go past step 5")
    assert "already the last step" in r.question.text and not r.question.alternatives


def test_a_denied_step_is_still_a_denial() -> None:
    start, out = applied(STUDY, "skip step 3")
    assert len(labels(out)) == len(labels(start)) - 1


# --- "the whole time" after a clause that named a step ----------------------------------------------------------


@pytest.mark.parametrize("text", ["slow down step 2, it should touch the tray the whole time",
                                  "step 2 slower, it should always touch",
                                  "make step 2 slower, but the sponge should touch the tray all the time"])
def test_the_whole_time_after_a_named_step_is_the_whole_motion(text: str) -> None:
    start, out = applied(VISION, text)  # as "it should touch the tray the whole time" alone: steps 2-5
    assert durations(out)[1] == pytest.approx(3.3, abs=0.01) and durations(out)[2:] == durations(start)[2:]
    assert [label.vertical for label in labels(out)][1:] == ["touching"] * 4


def test_a_clause_without_the_whole_time_stays_the_named_steps() -> None:
    start, out = applied(VISION, "make step 3 faster, it should touch the tray")
    assert changed(start, out) == {3} and labels(out)[2].vertical == "touching"


def test_a_whole_time_wish_the_reader_cannot_read_is_asked_not_given_to_the_step() -> None:
    r = asked(VISION, "slow down step 2, it should be on the tray the whole time")  # before: step 2 only, silently
    assert r.question.alternatives == ("scale the duration of step 2 by 1.5",)


# --- a change of the whole pace with an exception of the opposite sense ---------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "want"),
    [
        (STUDY, "make every step faster and step 2 slower", [1.334, 2.25, 1.334, 1.334, 1.334]),  # before: 1.5
        (POUR, "speed everything up but slow down step 3", [1.667, 1.334, 3.0, 1.667]),
        (STUDY, "make all steps faster but step 2 should be slower", [1.334, 2.25, 1.334, 1.334, 1.334]),
        (VISION, "slow it all down, and speed step 5 up", [3.0, 3.3, 2.4, 2.4, 1.2]),
    ],
)
def test_the_named_step_gets_the_opposite_change(plan: str, text: str, want: list[float]) -> None:
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


def test_the_same_sense_twice_still_compounds() -> None:
    _, out = applied(STUDY, "make every step faster and step 2 faster still")  # the ordinary reading: both
    assert durations(out)[1] < 1.0 and durations(out)[0] == pytest.approx(1.334, abs=0.01)


# --- a complaint about a value with an elliptic second step ------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "steps"),
    [
        ("2 seconds for the first step is too long, and 2 for step 3 as well", {1, 3}),  # before: step 3 dropped
        ("2 s on step 1 is too long and 2 s on step 3 too", {1, 3}),
        ("2 seconds for step 1 is way too much, step 4 too", {1, 4}),
    ],
)
def test_a_value_complaint_with_an_elliptic_second_step_speeds_both(text: str, steps: set[int]) -> None:
    start, out = applied(STUDY, text)  # STUDY: steps 1, 3, 4, 5 take 2 s
    assert changed(start, out) == steps
    assert all(durations(out)[k - 1] < durations(start)[k - 1] for k in steps)


def test_a_second_value_no_step_has_is_not_read_as_the_complaint() -> None:
    r = asked(STUDY, "2 seconds for step 1 is too long, and 7 for step 3 as well")
    assert r.question is not None


PROBE = (  # (plan, request, what it must do): the own probe set, as written before the rules
    (STUDY, "slow it down 2 seconds", "every step 2 s longer"),
    (POUR, "speed step 3 up half a second", "step 3 1.5 s"),
    (STUDY, "take a second off step 2", "step 2 0.5 s"),
    (POUR, "add 2 seconds to the whole thing", "total 11 s"),
    (VISION, "make step 4 quicker by a second", "step 4 0.6 s"),
    (STUDY, "every step a bit faster but step 2 slower", "step 2 slower, the others faster"),
    (POUR, "make all the steps slower except step 1, which should be faster", "that, or ask"),
    (STUDY, "1.5 seconds for step 2 is too short, and 2 for step 3 too", "steps 2, 3 slower, or ask"),
    (VISION, "slow down step 2, it should be on the tray the whole time", "step 2 slower, all touch, or ask"),
    (POUR, "never tilt past 3 seconds", "ask: seconds for a tilt"),
    (STUDY, "dont go beyond step 3", "steps 4-5 removed, or ask"),
    (POUR, "the tilt should last 3 seconds", "step 3 3 s, or ask"),
    (POUR, "the pour should take 4 seconds", "ask: step 3 or the whole"),
    (STUDY, "cut half a second from every step", "every step 0.5 s shorter"),
    (POUR, "slow the pouring down a second", "1 s more (which steps: open)"),
    (VISION, "step 5 needs another second", "step 5 2.8 s, or ask"),
    (STUDY, "stop after step 4", "step 5 removed, or ask"),
    (POUR, "the tilting part should last longer, like 3 seconds", "steps 2, 3 3 s"),
    (VISION, "shave a second off the centre step", "step 3 0.6 s"),
    (STUDY, "give step 1 two extra seconds", "step 1 4 s"),
)


# --- "another second" and a stop after a step ----------------------------------------------------------------


@pytest.mark.parametrize(("text", "want"), [("step 5 needs another second", 2.8),
                                            ("give step 5 another second", 2.8),
                                            ("step 5 should get an extra second", 2.8)])
def test_another_second_is_one_second_more(text: str, want: float) -> None:
    start, out = applied(VISION, text)  # VISION step 5: 1.8 s
    assert changed(start, out) == {5} and durations(out)[4] == pytest.approx(want, abs=0.01)


def test_another_second_before_a_noun_is_not_a_time() -> None:
    r = asked(STUDY, "add another second pose")
    assert "1 s" not in r.question.text


@pytest.mark.parametrize(("plan", "text", "alt"), [(VISION, "stop after step 4", "delete step 5"),
                                                   (POUR, "the arm should end right after step 2",
                                                    "delete steps 3 to 4")])
def test_a_stop_after_a_step_asks_to_end_there(plan: str, text: str, alt: str) -> None:
    assert asked(plan, text).question.alternatives == (alt,)


@pytest.mark.parametrize(
    ("plan", "text", "steps"),
    [
        (STUDY, "1.5 seconds for step 2 is too short, and 2 for step 3 too", {2, 3}),
        (STUDY, "1.5 s for step 2 is way too fast", {2}),
        (POUR, "2 seconds on step 2 feels rushed", {2}),
    ],
)
def test_a_value_said_to_be_too_short_makes_the_step_slower(plan: str, text: str, steps: set[int]) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == steps
    assert all(durations(out)[k - 1] > durations(start)[k - 1] for k in steps)
