"""Session 8: two intents in one request (``interpreter/two_intents.py``, ``structure.py``).

Every sentence here is our own (none is a paraphrase-suite sentence nor a light rewording of one).
Expectations come from the start plans' labels and durations (``interp_cases``: VISION 2, 2.2, 1.6,
1.6, 1.8 s; POUR 2.5, 2, 2, 2.5 s, tilting 0, -45, -90, 0) and from what the sentence plainly asks,
never from the interpreter. A "slower" step takes x1.5 its time, a "faster" one x2/3 (the clause
grammar's factor of a bare comparative), so the tests check only which steps got longer or shorter.

Probe (written before any change, 59 requests over both tasks: cleaning on the vision and user-study
plans, pouring on the correct plan; two or three wishes, same or different steps and aspects, with
ellipsis, gapping, contrast and fast typing):

- before: 46 right, 6 asked (that should have applied), 0 refused, 7 silently wrong;
- after:  58 right, 1 asked ("tilt further and hold it longer" on the pour, whose deepest tilt is
  already -90), 0 refused, 0 silently wrong.

The silent errors came from two causes: a bare number as the step a verb of manner changes ("make 2
slower and 4 too", "speed up 1 and 3": every step changed, the number unread), and a judgement of a
step coordinated with a wish by a comma or no word at all ("step 2 fine, step 4 slower": both
changed). The questions came from a step said with "and also" / "do the same with" and nothing after
it, from gapping with a value after the step's number ("give step 1 3 s and step 5 1 s"), and from a
final "though" ("step 1 is ok, step 5 should be quicker though")."""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, durations, interpret, labels


def _longer(start: list[float], out: list[float]) -> set[int]:
    return {k for k, (a, b) in enumerate(zip(start, out, strict=True), start=1) if b > a}


def _shorter(start: list[float], out: list[float]) -> set[int]:
    return {k for k, (a, b) in enumerate(zip(start, out, strict=True), start=1) if b < a}


def _timed(plan: str, text: str) -> tuple[set[int], set[int]]:
    """(steps made longer, steps made shorter) by ``text``; labels must stay as they were."""
    start, out = applied(plan, text)
    assert labels(out) == labels(start)
    return _longer(durations(start), durations(out)), _shorter(durations(start), durations(out))


# ------------------------------------------------------------- bare numbers as the steps of a verb


@pytest.mark.parametrize(("text", "slower", "faster"), [
    ("make 3 quicker", set(), {3}),
    ("slow 1 and 4 down", {1, 4}, set()),
    ("speed up 2, 3 and 5", set(), {2, 3, 5}),
    ("could you make 4 a bit slower", {4}, set()),
    ("make 1 faster and 5 too", set(), {1, 5}),
    ("slow down 2 and also 3", {2, 3}, set()),
])
def test_bare_numbers_after_a_verb_of_manner_are_steps(text: str, slower: set[int], faster: set[int]) -> None:
    """Before, each of these changed every step of the plan (the number unread, nothing asked)."""
    assert _timed(VISION, text) == (slower, faster)


def test_bare_number_on_the_pour() -> None:
    assert _timed(POUR, "speed up 1 and 4") == (set(), {1, 4})


@pytest.mark.parametrize("text", ["make 8 faster", "slow down 2 and 7"])
def test_a_bare_number_the_plan_has_no_step_for_asks(text: str) -> None:
    r = asked(VISION, text)
    assert "no step" in r.question.text


@pytest.mark.parametrize("text", ["slow everything down by 2 s", "make it 2 times slower"])
def test_a_number_with_a_unit_is_no_step(text: str) -> None:
    _, r = interpret(VISION, text)
    assert not any("as step" in d for d in r.descriptions)


# ------------------------------------------------- a step said with "too", "also", "do the same"


def test_bare_number_with_too_after_a_step() -> None:
    start, out = applied(POUR, "tilt step 2 to -30 and 3 too")
    assert [lab.angle_deg for lab in labels(out)] == [0, -30, -30, 0]
    assert durations(out) == durations(start)


@pytest.mark.parametrize(("text", "expected"), [
    ("raise step 3 and also step 5", {3: "above", 5: "above"}),
    ("make the last step touch and do the same for step 2", {2: "touching", 5: "touching"}),
    ("make step 2 touch and do the same with step 4", {2: "touching", 4: "touching"}),
    ("put step 1 in contact with the tray, likewise for step 4", {1: "touching", 4: "touching"}),
])
def test_the_same_change_for_another_step(text: str, expected: dict[int, str]) -> None:
    start, out = applied(VISION, text)
    before, after = labels(start), labels(out)
    changed = {k: b.vertical for k, (a, b) in enumerate(zip(before, after, strict=True), start=1) if a != b}
    assert changed == expected
    assert all(a.ip == b.ip for a, b in zip(before, after, strict=True))


def test_speed_for_another_step_with_and_also() -> None:
    assert _timed(VISION, "speed up step 2 and also step 4") == (set(), {2, 4})


def test_also_step_with_its_own_predicate_stays_a_clause() -> None:
    """'and also step 4 should go to the centre' says its own change: not step 2's touch."""
    _, out = applied(VISION, "make step 2 touch and also step 4 should go to the centre")
    after = labels(out)
    assert after[1].vertical == "touching"
    assert (after[3].ip, after[3].vertical) == ("center", "above")


def test_a_bare_number_with_too_the_plan_lacks_asks() -> None:
    r = asked(VISION, "make step 2 slower and 8 too")
    assert "no step 8" in r.question.text


# ------------------------------------------------------------ gapping with a value after the step


@pytest.mark.parametrize(("plan", "text", "expected"), [
    (VISION, "give step 2 4 s and step 3 1 s", {2: 4.0, 3: 1.0}),
    (VISION, "step 2 should last 3 s, step 4 1 s", {2: 3.0, 4: 1.0}),
    (POUR, "step 1 should take 3 seconds, and step 4 2 seconds", {1: 3.0, 4: 2.0}),
    (POUR, "allow step 2 3 seconds and step 3 1.5 seconds", {2: 3.0, 3: 1.5}),
])
def test_each_step_gets_its_own_duration(plan: str, text: str, expected: dict[int, float]) -> None:
    start, out = applied(plan, text)
    got = {k: b for k, (a, b) in enumerate(zip(durations(start), durations(out), strict=True), start=1) if a != b}
    assert got == expected


def test_one_value_and_too_is_shared() -> None:
    start, out = applied(VISION, "give step 2 4 s and step 3 too")
    assert durations(out)[1:3] == [4.0, 4.0]
    assert durations(out)[3:] == durations(start)[3:]


# ---------------------------------------------------- a judgement of a step next to a wish


@pytest.mark.parametrize(("text", "slower", "faster"), [
    ("step 3 fine, step 5 slower please", {5}, set()),
    ("step 1 good step 2 faster", set(), {2}),
    ("make step 4 faster, step 5 is perfect", set(), {4}),
    ("step 1 is ok, step 5 should be quicker though", set(), {5}),
    ("step 2 is fine and step 4 slower", {4}, set()),
])
def test_the_judged_step_is_left_as_it_is(text: str, slower: set[int], faster: set[int]) -> None:
    """Before, the first three changed the judged step too (silently) or asked."""
    assert _timed(VISION, text) == (slower, faster)


def test_judged_step_next_to_a_contact_wish() -> None:
    start, out = applied(VISION, "step 5 has to touch, step 2 is good as is")
    before, after = labels(start), labels(out)
    assert after[4].vertical == "touching"
    assert after[1] == before[1] and after[:4] == before[:4]


def test_judging_steps_only_changes_nothing() -> None:
    _, r = interpret(VISION, "step 2 fine, step 4 fine")
    assert not r.edits and r.question is None


@pytest.mark.parametrize("text", ["step 3 is fine, step 3 slower", "step 3 is fine and step 3 slower"])
def test_a_step_judged_and_changed_asks(text: str) -> None:
    asked(VISION, text)


# --------------------------------------------- a second predicate that shares the step as subject


@pytest.mark.parametrize(("plan", "text", "step", "vertical", "slower"), [
    (VISION, "step 5 needs to touch and be slower", 5, "touching", True),
    (VISION, "step 3 should be faster and touch the tray", 3, "touching", False),
    (VISION, "the last step should be slower and touch", 5, "touching", True),
    (VISION, "make step 2 touch and be slower", 2, "touching", True),
])
def test_the_second_predicate_changes_the_same_step(plan: str, text: str, step: int, vertical: str,
                                                   slower: bool) -> None:
    """Before, the second predicate (a clause with no step) changed every step (silently)."""
    start, out = applied(plan, text)
    before, after = labels(start), labels(out)
    assert after[step - 1].vertical == vertical
    assert [lab for k, lab in enumerate(after, start=1) if k != step] == \
        [lab for k, lab in enumerate(before, start=1) if k != step]
    assert _longer(durations(start), durations(out)) == ({step} if slower else set())
    assert _shorter(durations(start), durations(out)) == (set() if slower else {step})


@pytest.mark.parametrize(("plan", "text", "step", "seconds"), [
    (VISION, "step 4 has to go to the centre and take 3 seconds", 4, 3.0),
    (POUR, "step 2 should tilt to -30 and take 3 seconds", 2, 3.0),
    (POUR, "make step 2 tilt to -30 and last 1.5 seconds", 2, 1.5),
    (VISION, "make step 3 go to the top left corner and take 2 seconds", 3, 2.0),
])
def test_a_duration_said_after_another_change_of_the_step(plan: str, text: str, step: int,
                                                          seconds: float) -> None:
    start, out = applied(plan, text)
    d0, d1 = durations(start), durations(out)
    assert d1[step - 1] == seconds
    assert d1[:step - 1] + d1[step:] == d0[:step - 1] + d0[step:]
    assert labels(out)[step - 1] != labels(start)[step - 1]


def test_the_second_predicate_takes_its_value_from_another_step() -> None:
    start, out = applied(VISION, "step 4 should touch and take as long as step 2")
    assert durations(out)[3] == durations(start)[1]
    assert labels(out)[3].vertical == "touching"
    assert durations(out)[:3] == durations(start)[:3]


def test_then_after_the_step_is_a_motion_of_its_own() -> None:
    """'should touch and then go to the centre' goes on after the step: not the step moved."""
    start, out = applied(VISION, "step 4 should touch and then go to the centre")
    assert labels(out)[3].ip == labels(start)[3].ip == "left-edge mid point"
    assert labels(out)[3].vertical == "touching"


def test_go_after_a_made_step_is_not_read_as_that_step() -> None:
    """'make step 2 touch and go to the centre': "go" may be a new pose; step 2 stays at its point."""
    start, r = interpret(VISION, "make step 2 touch and go to the centre")
    assert not any("as 'make step 2 touch ; make step 2 go" in d for d in r.descriptions)
    if r.question is None:
        assert labels(r.tree)[1].ip == labels(start)[1].ip


# ------------------------------------------------- speech: particles, "same for 4", no commas


@pytest.mark.parametrize(("plan", "text", "slower", "faster"), [
    (VISION, "slow step 1 down a bit and speed step 5 up a lot", {1}, {5}),
    (VISION, "speed the last step up", set(), {5}),
    (POUR, "speed step 2 up and slow step 4 down", {4}, {2}),
])
def test_a_verb_with_its_particle_after_the_step(plan: str, text: str, slower: set[int], faster: set[int]) -> None:
    """Before, 'speed step 5 up' was an unknown use of 'speed' (asked)."""
    assert _timed(plan, text) == (slower, faster)


@pytest.mark.parametrize(("text", "slower"), [
    ("make step 3 slower; same for 4", {3, 4}),
    ("make step 3 slower. same goes for step 5", {3, 5}),
    ("step 1 should be slower, the same with 2", {1, 2}),
])
def test_same_for_another_step_in_the_next_sentence(text: str, slower: set[int]) -> None:
    assert _timed(VISION, text) == (slower, set())


@pytest.mark.parametrize(("plan", "text", "slower", "faster"), [
    (VISION, "step two slower step four faster", {2}, {4}),
    (POUR, "step 1 quicker step 4 slower please", {4}, {1}),
    (VISION, "step 5 faster step 1 slower step 3 faster", {1}, {3, 5}),
])
def test_conjuncts_said_without_a_comma(plan: str, text: str, slower: set[int], faster: set[int]) -> None:
    """Speech transcripts drop the commas: each step its own modifier (before: asked)."""
    assert _timed(plan, text) == (slower, faster)


def test_a_vertical_before_a_step_is_no_end_of_a_conjunct() -> None:
    """'touch step 3 and step 4': the modifier before the step is the verb of both."""
    start, out = applied(VISION, "touch step 3 and step 4")
    after = labels(out)
    assert [lab.vertical for lab in after] == ["above", "above", "touching", "touching", "below"]
    assert durations(out) == durations(start)


# ------------------------------------------ gapping after a subject-first conjunct, and a place


@pytest.mark.parametrize(("text", "angles"), [
    ("step 2 rotate to 0 and step 3 to 90", [0, 0, 90, 45, 90]),
    ("step 4 should turn to 0 and step 5 to -45", [0, 45, -45, 0, -45]),
])
def test_the_second_step_takes_the_verb_of_the_first(text: str, angles: list[int]) -> None:
    """Before, 'step 3 to 90' (no verb) was asked about."""
    start, out = applied(STUDY, text)
    assert [lab.angle_deg for lab in labels(out)] == angles
    assert durations(out) == durations(start)


@pytest.mark.parametrize(("plan", "text", "moved"), [
    (VISION, "make step 2 touch and step 4 to the centre", {4: "center"}),
    (POUR, "step 1 should go to the right rim and step 4 to the centre", {1: "right rim", 4: "center"}),
    (VISION, "make step 3 slower and step 4 over the top left corner", {4: "top-left corner"}),
])
def test_a_place_of_the_second_step_is_its_own(plan: str, text: str, moved: dict[int, str]) -> None:
    start, out = applied(plan, text)
    got = {k: b.ip for k, (a, b) in enumerate(zip(labels(start), labels(out), strict=True), start=1) if a.ip != b.ip}
    assert got == moved


def test_a_place_after_a_touch_is_not_the_touched_steps() -> None:
    """'step 2 needs to touch and step 3 to the centre': before, step 2 went to the centre too and
    step 3 touched (silently)."""
    start, out = applied(VISION, "step 2 needs to touch and step 3 to the centre")
    before, after = labels(start), labels(out)
    assert (after[1].ip, after[1].vertical) == (before[1].ip, "touching")
    assert after[2] == before[2]  # step 3 already is at the centre


# ------------------------------------------------ the parts of a pour said by their verbs


@pytest.mark.parametrize(("text", "slower", "faster"), [
    ("approach faster and return slower", {4}, {1}),
    ("please approach more slowly but come back quickly", {1}, {4}),
    ("come back a bit slower", {4}, set()),
])
def test_approach_and_return_said_as_verbs(text: str, slower: set[int], faster: set[int]) -> None:
    """The pouring plan: step 1 is the approach, step 4 the tilt back. Before, the manner went to
    every step (silently)."""
    assert _timed(POUR, text) == (slower, faster)


def test_return_with_a_place_is_no_manner_of_the_return() -> None:
    _, r = interpret(POUR, "return to the left rim slower")
    assert not any("as the return" in d for d in r.descriptions)


# ------------------------------------------------------ a unit said once for two values


@pytest.mark.parametrize(("plan", "text", "expected"), [
    (VISION, "4 seconds for step 2 and 1 for step 5", {2: 4.0, 5: 1.0}),
    (POUR, "3 s for step 2, 1.5 for step 3", {2: 3.0, 3: 1.5}),
    (VISION, "make step 1 3 seconds and step 2 4", {1: 3.0, 2: 4.0}),
    (VISION, "step 2 3 seconds, step 3 4, step 5 1.5", {2: 3.0, 3: 4.0, 5: 1.5}),
    (VISION, "i'd like step 2 to take 4 seconds and step 5 to take 1", {2: 4.0, 5: 1.0}),
])
def test_the_second_value_has_the_unit_of_the_first(plan: str, text: str, expected: dict[int, float]) -> None:
    """Before: '1 for step 5' read step 1 and 5 as a list, so steps 1, 2 and 5 took 4 s (silently);
    'step 2 4' was a list of steps; 'to take 1' asked."""
    start, out = applied(plan, text)
    got = {k: b for k, (a, b) in enumerate(zip(durations(start), durations(out), strict=True), start=1) if a != b}
    assert got == expected


def test_a_range_after_a_value_stays_a_range() -> None:
    start, out = applied(VISION, "3 seconds for steps 2 to 4")
    assert durations(out) == [durations(start)[0], 3.0, 3.0, 3.0, durations(start)[4]]


def test_a_count_is_no_duration() -> None:
    """'repeat step 4 2 times': 'times' is the unit of the count, not seconds."""
    start, out = applied(VISION, "make step 2 take 3 s and repeat step 4 2 times")
    assert durations(out)[1] == 3.0
    assert len(labels(out)) == len(labels(start)) + 1


def test_a_wait_said_with_a_second_value_is_not_read_as_a_duration() -> None:
    """'wait 2 seconds at step 2 and 3 at step 4': before, step 2 took 2 s (silently)."""
    asked(VISION, "wait 2 seconds at step 2 and 3 at step 4")


# ------------------------------------------- 'it' as the subject of the second wish


@pytest.mark.parametrize(("plan", "text", "step"), [
    (VISION, "make step 2 slower and it should also touch", 2),
    (VISION, "speed up step 4, and it needs to touch the tray", 4),
    (VISION, "step 1 slower please, also it has to press on the tray", 1),
])
def test_it_after_a_named_step_is_that_step(plan: str, text: str, step: int) -> None:
    """Before, 'it should also touch' made every step from step 2 on touch (silently)."""
    start, out = applied(plan, text)
    before, after = labels(start), labels(out)
    assert after[step - 1].vertical == "touching"
    assert [lab for k, lab in enumerate(after, start=1) if k != step] == \
        [lab for k, lab in enumerate(before, start=1) if k != step]


def test_it_with_a_place_after_then_is_a_new_pose() -> None:
    """'and then it should go to the centre' goes on after the plan: step 2 stays where it is."""
    start, out = applied(VISION, "make step 2 slower and then it should go to the centre")
    assert labels(out)[1] == labels(start)[1]


def test_a_value_before_its_step_in_a_complaint_stays_a_complaint() -> None:
    """'2.2 seconds for step 2 is much too slow' judges the step's time: step 2 faster, not 2.2 s."""
    start, out = applied(VISION, "2.2 seconds for step 2 is much too slow")
    assert durations(out)[1] < durations(start)[1]
    assert durations(out)[2:] == durations(start)[2:]


def test_a_second_amount_off_a_step_is_never_the_first_amount() -> None:
    """'take 0.5 s off step 1 and 1 off step 4': before, both steps lost 0.5 s (silently); the unit
    is now given to the second amount, and the sentence is asked about rather than misread."""
    _, r = interpret(POUR, "take 0.5 s off step 1 and 1 off step 4")
    if r.question is None:
        start, out = applied(POUR, "take 0.5 s off step 1 and 1 off step 4")
        assert durations(out) == [durations(start)[0] - 0.5, *durations(start)[1:3], durations(start)[3] - 1.0]
    else:
        assert not r.edits
