"""The guard against silent partial readings, spelling of function words and units, and
interjections (round-3 development half, guard and language layer).

Sentences are written here, not taken from the eval suites. Expected plans come from the start
plan's own labels and durations (the independent source), changed by arithmetic written here.
"""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.interpreter import InterpreterBackend
from replan.refine.interpreter.coverage import kept_steps, named_steps, unmet
from replan.refine.interpreter.spelling import unstretch, vocabulary
from replan.refine.interpreter.text import normalize

CAT = Catalog.builtin()
STUDY = example("cleaning-user-study", CAT).sem
POUR = example("pouring-correct", CAT).sem


def _labels(tree: BehaviorTree) -> list[SemanticLabel]:
    return [w.target for w in tree.trajectories()[0][1].waypoints]  # type: ignore[misc]


def _durations(tree: BehaviorTree) -> list[float]:
    return [w.duration_s for w in tree.trajectories()[0][1].waypoints]


def _read(tree: BehaviorTree, request: str):
    return InterpreterBackend().refine(tree, request, CAT)


# ----------------------------------------------------------------------------- the guard


@pytest.mark.parametrize(("text", "named"), [
    ("make steps 2 and 3 slower", (2, 3)),
    ("steps 1 to 3 should touch", (1, 2, 3)),
    ("leave step 4 alone, step 5 should be slower", (5,)),
    ("step 2 is fine, step 3 should be lower", (3,)),
    ("make step 3 the same as step 1", ()),
    ("insert a point after step 2", ()),
    ("make step 1 take 2 seconds", (1,)),
    ("step 1 to 2 seconds", (1,)),
])
def test_named_steps_leave_out_sparing_parts(text: str, named: tuple[int, ...]) -> None:
    assert named_steps(text) == named


def test_kept_steps() -> None:
    assert kept_steps("leave step 4 alone , step 5 slower") == (4,)
    assert kept_steps("step 4 no wait step 3 slower") == (4,)
    assert kept_steps("keep step 4 where it is") == ()
    assert kept_steps("not so fast on step 2") == ()
    assert kept_steps("leave the corners as they are and make step 2 slower") == ()
    assert kept_steps("steps 2 and 3 are fine") == (2, 3)


def _plan(*angles: int) -> list[tuple[SemanticLabel, float]]:
    return [(SemanticLabel("center", "above", "turning", a), 2.0) for a in angles]


def test_unmet_finds_a_named_step_no_edit_touched() -> None:
    before = _plan(0, 10, 20, 30)
    after = [before[0], (SemanticLabel("center", "above", "turning", 10), 1.0), before[2], before[3]]
    left = unmet("steps 2 and 4 should take 1 s", before, after, [1, 2, 3, 4], whole=False)
    assert left.steps == (4,)
    assert unmet("steps 2 and 4 should take 1 s", before, after, [1, 2, 3, 4], whole=True).missed == ()


def test_unmet_finds_a_value_no_edit_uses() -> None:
    before = _plan(0, 10, 20)
    after = [before[0], (SemanticLabel("center", "above", "turning", 10), 3.0), before[2]]
    assert unmet("step 2 should take 3 s", before, after, [1, 2, 3], whole=False).missed == ()
    assert unmet("step 2 should take 3 s", before, after, [1, 2, 3], whole=False).values == ()
    assert unmet("step 2 should take 4 s", before, after, [1, 2, 3], whole=False).values == ("4 s",)
    more = [before[0], (SemanticLabel("center", "above", "turning", 40), 2.0), before[2]]
    assert unmet("turn step 2 30 deg more", before, more, [1, 2, 3], whole=False).values == ()  # 40 - 10
    assert unmet("turn step 2 to 45 deg", before, more, [1, 2, 3], whole=False).values == ("45 deg",)


def test_unmet_each_counts_the_steps() -> None:
    before = _plan(0, 10, 20, 30)
    after = [before[0], before[1], before[2], (SemanticLabel("center", "above", "turning", 30), 1.0)]
    assert unmet("the last 2 steps 1 s each", before, after, [1, 2, 3, 4], whole=False).each is not None
    both = [before[0], before[1], (SemanticLabel("center", "above", "turning", 20), 1.0), after[3]]
    assert unmet("the last 2 steps 1 s each", before, both, [1, 2, 3, 4], whole=False).each is None


def test_unmet_copies_and_moves_touch_their_steps() -> None:
    before = _plan(0, 10, 20)
    copied = [*before, before[1]]  # step 2 copied to the end
    assert unmet("copy step 2 to the end", before, copied, [1, 2, 3, None], whole=False).steps == ()
    swapped = [before[0], before[2], before[1]]
    assert unmet("swap steps 2 and 3", before, swapped, [1, 3, 2], whole=False).steps == ()


def test_a_kept_step_that_an_edit_changes_is_asked_about() -> None:
    r = _read(STUDY, "slow down steps 1 to 3, step 1 is fine")
    assert r.question is not None and "step 1" in r.question.text
    assert _durations(r.tree) == _durations(STUDY)


def test_a_judged_step_after_a_comma_is_no_part_of_the_edit() -> None:
    """'slow down step 3, step 1 is fine': the judgement is a conjunct of its own (session 8), so
    step 1 is never in the edit and nothing needs asking."""
    r = _read(STUDY, "slow down step 3, step 1 is fine")
    assert r.question is None
    d0, d1 = _durations(STUDY), _durations(r.tree)
    assert d1[2] > d0[2] and d1[:2] == d0[:2] and d1[3:] == d0[3:]


def test_a_take_back_is_not_applied_to_the_step_taken_back() -> None:
    r = _read(STUDY, "step two no wait step four should take five seconds")
    d0, d1 = _durations(STUDY), _durations(r.tree)
    assert r.question is None and d1[3] == 5  # the step said after the take-back, only
    assert [d for k, d in enumerate(d1) if k != 3] == [d for k, d in enumerate(d0) if k != 3]


def test_values_said_are_used_or_asked() -> None:
    r = _read(STUDY, "make step 2 and step 4 last 1.5 seconds")
    assert r.question is None, r.question
    d0, d1 = _durations(STUDY), _durations(r.tree)
    assert d1[1] == 1.5 and d1[3] == 1.5
    assert [d for k, d in enumerate(d1) if k not in (1, 3)] == [d for k, d in enumerate(d0) if k not in (1, 3)]


def test_a_full_reading_is_not_asked() -> None:
    for request in ("turn step 3 to 30 degrees", "steps 1 and 2 should take 2.5 s each",
                    "reverse the order of steps 2 to 4"):
        r = _read(STUDY, request)
        assert r.question is None and r.edits, (request, r.question)


# ----------------------------------------------------------------------------- spelling


@pytest.mark.parametrize(("said", "read"), [
    ("sooooo", "so"), ("looooong", "long"), ("faaast", "fast"), ("toooo", "too"), ("reaaally", "really"),
])
def test_stretched_letters_are_collapsed(said: str, read: str) -> None:
    names = tuple(sorted({*CAT.names, *(ip for n in CAT.names for ip in CAT.ip_names(n))}))
    assert unstretch(said, vocabulary(names)) == read


@pytest.mark.parametrize(("said", "normal"), [
    ("step 3: 1200 ms", "step 3 : 1.2 s"),
    ("make it 500 milliseconds", "make it 0.5 s"),
    ("it takes to long", "it takes too long"),
    ("the whole thing is far to slow", "the whole thing is far too slow"),
    ("you sped the pouring up", "you speed the pouring up"),
    ("to slow down step 2", "to slow down step 2"),
])
def test_shorthand(said: str, normal: str) -> None:
    assert normalize(said) == normal


def test_transposed_function_words_and_chat_shorthand() -> None:
    r = _read(STUDY, "mkae steps 2 adn 3 take 2 s eahc plz")
    assert r.question is None, r.question
    d1 = _durations(r.tree)
    assert d1[1] == 2.0 and d1[2] == 2.0


def test_stretched_complaint_is_read() -> None:
    r = _read(STUDY, "step 2 is waaaay tooo slooow")
    assert r.question is None, r.question
    assert _durations(r.tree)[1] < _durations(STUDY)[1]


# ----------------------------------------------------------------------------- interjections, manner


@pytest.mark.parametrize("request_", [
    "ugh, step 2 should take 3 seconds",
    "honestly, step 2 should take 3 seconds",
    "argh. step 2 should take 3 seconds",
    "many thanks for your patience. step 2 should take 3 seconds",
    "step 2 should um what was it oh right take 3 seconds",
])
def test_interjections_do_not_block(request_: str) -> None:
    r = _read(STUDY, request_)
    assert r.question is None and r.refusal is None, (r.question, r.refusal)
    assert _durations(r.tree)[1] == 3.0


@pytest.mark.parametrize(("request_", "slower"), [
    ("step 3 feels a bit hasty", True),
    ("the third step is rushed", True),
    ("step 3 is rather sluggish", False),
    ("step 3 is laggy", False),
])
def test_manner_adjectives_are_speed_complaints(request_: str, slower: bool) -> None:
    r = _read(STUDY, request_)
    assert r.question is None and r.refusal is None, (r.question, r.refusal)
    before, after = _durations(STUDY)[2], _durations(r.tree)[2]
    assert (after > before) if slower else (after < before)


def test_an_unlisted_manner_adjective_is_not_guessed() -> None:
    r = _read(STUDY, "step 3 is wobbly")
    assert not r.understood or not r.edits


# ----------------------------------------------------------------------------- two constructions of the normal form


@pytest.mark.parametrize(("request_", "step", "extra"), [
    ("give step 3 an extra second", 3, 1.0),
    ("give step two 2 more seconds", 2, 2.0),
    ("give step 4 2 additional s", 4, 2.0),
    ("add 0.5 s to step 5", 5, 0.5),
])
def test_time_given_to_a_step(request_: str, step: int, extra: float) -> None:
    r = _read(STUDY, request_)
    assert r.question is None, r.question
    d0, d1 = _durations(STUDY), _durations(r.tree)
    assert d1[step - 1] == pytest.approx(d0[step - 1] + extra)
    assert [d for k, d in enumerate(d1) if k != step - 1] == [d for k, d in enumerate(d0) if k != step - 1]


def test_a_list_of_ordinals_before_a_plural_step_noun() -> None:
    r = _read(STUDY, "exchange the 1st and 4th steps")
    assert r.question is None, r.question
    a, b = _labels(STUDY), _labels(r.tree)
    assert b[0] == a[3] and b[3] == a[0]
