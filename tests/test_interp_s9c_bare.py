"""Bare step numbers as the steps of a change, said without "step" ("2 and 4 slower", "slower on 2 and 4").

Before session 9's last change the reader read them as every step (the step-scope check of
``step_scope.py`` then asked). ``two_intents.elliptic`` now reads a list of two or more bare numbers
before a change word (with hedges between: "could 2 and 4 maybe go a bit slower") and one or more
after a change and its preposition, at the end of a clause ("faster for 3 please"), as steps. A number
with a unit stays a value, and a number the plan lacks is asked about as a step."""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, changed, durations, labels


@pytest.mark.parametrize(("plan", "text", "steps", "slower"), [
    (VISION, "2 and 4 slower", {2, 4}, True),
    (VISION, "could 2 and 4 maybe go a bit slower?", {2, 4}, True),
    (STUDY, "1 & 5 faster pls", {1, 5}, False),
    (POUR, "2 and 3 faster", {2, 3}, False),
    (VISION, "slower on 2 and 4", {2, 4}, True),
    (STUDY, "faster for 3 please", {3}, False),
    (VISION, "go faster on 1 , 3", {1, 3}, False),
])
def test_bare_numbers_around_a_change_are_its_steps(plan: str, text: str, steps: set[int], slower: bool) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == steps
    for k in steps:
        assert (durations(out)[k - 1] > durations(start)[k - 1]) == slower


def test_bare_numbers_before_a_contact_word_are_its_steps() -> None:
    start, out = applied(STUDY, "2 and 4 should touch")
    assert [label.vertical for label in labels(out)][1:4:2] == ["touching", "touching"]
    assert labels(out)[2] == labels(start)[2]


def test_a_number_with_a_unit_stays_a_value() -> None:
    start, out = applied(VISION, "make it 3 seconds slower")  # no bare list: a value
    assert all(b > a for a, b in zip(durations(start), durations(out), strict=True))


def test_a_bare_number_the_plan_lacks_is_asked_about() -> None:
    r = asked(VISION, "2 and 9 slower")
    assert "no step 9" in r.question.text
