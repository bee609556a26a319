"""The step-scope check (``interpreter/step_scope.py``, session 9 second wave): a guard after the
edits, independent of the reading, that asks where a request limits itself to steps it names by
number and the edits change other steps.

Probe figures (own requests, four voices: (a) a learner of English, (b) a researcher typing fast,
(c) a chatty non-expert, (d) a voice transcript; every one names steps by number, some with
widening words; right / asked / refused / silently wrong):

- first batch, 22 tuned on: before the check a 6/0/0/0, b 5/0/0/1, c 4/1/0/1, d 4/0/0/0;
  after: the same (the two silent errors are not of scope: "tilt +5 on s2" tilts less,
  "could we tone that one down a touch" on a tilt sets contact).
- first batch, 8 set aside (written and run before the check, not studied): before a 1/1/0/0,
  b 2/0/0/0, c 2/0/0/0, d 2/0/0/0; after: the same. The check turned no right reading into a question.
- second batch, 10 written after seeing the bare-list class ("2 and 4 slower", read as every
  step): before 1 right, 9 silently wrong (a 2, b 2, c 2, d 3); after 1 right, 8 asked, 1 silently
  wrong ("in 4 and 5 it should go slower": the pronoun keeps the check out).

Expectations come from the start plans (``interp_cases``) and what each sentence plainly asks.
"""

from __future__ import annotations

import pytest

from interp_cases import BACKEND, CAT, POUR, STUDY, VISION, applied, changed, durations, interpret, labels
from replan.bt import SemanticLabel
from replan.refine.interpreter.step_scope import StepScope, limited_steps, restricted, widened
from replan.refine.interpreter.text import normalize


def _label(ip: str, vertical: str = "above") -> SemanticLabel:
    return SemanticLabel(ip, vertical, "turning", 0)  # type: ignore[arg-type]


FIVE = [(_label(ip), d) for ip, d in (("a", 2.0), ("b", 2.2), ("c", 1.6), ("d", 1.6), ("e", 1.8))]


def _scaled(steps: set[int], by: float = 1.5) -> list[tuple[SemanticLabel, float]]:
    return [(lab, d * by if k in steps else d) for k, (lab, d) in enumerate(FIVE, start=1)]


# --- the words: limited to numbered steps, or not -------------------------------------------------

@pytest.mark.parametrize(("text", "steps"), [
    ("step 3 should take 2 s", (3,)),
    ("steps 2 and 4 slower please", (2, 4)),
    ("make steps 2 to 4 a little faster", (2, 3, 4)),
    ("step 5 slower and step 1 too", (5, 1)),
    ("slower on 2 and 4", (2, 4)),
    ("um so 1 and 3 uh faster", (1, 3)),
    ("#3 slower", (3,)),
    ("nr 4 faster", (4,)),
    ("( 2 ) slower please", (2,)),
    ("steps #2 and #4 faster", (2, 4)),
])
def test_words_limited_to_numbered_steps(text: str, steps: tuple[int, ...]) -> None:
    assert limited_steps(normalize(text), count=5) == steps


@pytest.mark.parametrize("text", [
    "make step 2 slower and all the others faster",
    "step 2 slower and every step should touch",
    "slow down step 3 and the rest too",
    "step 2 slower, it should also touch",
    "make step 3 slower, the last one as well",
    "from step 2 on it should touch",
    "leave just step 5",
    "insert a step after step 2",
    "step 3 twice",
    "the whole thing 2 s slower, starting at step 3",
    "touching for tp3..tp5",  # a dotted range the step reader does not read
    "make it 2 and 3 seconds",  # numbers with a unit: not steps
    "slower on 2 and 9",  # 9 is no step of a five-step plan
    "the second tilt slower",
    "1/2 speed please",  # a fraction, not a list of steps
    "#3 is fine, the others slower",
])
def test_words_that_widen_or_move_the_scope_keep_the_check_out(text: str) -> None:
    assert limited_steps(normalize(text), count=5) == ()


def test_an_ordinal_the_normal_form_turned_into_a_number_keeps_the_check_out() -> None:
    said = "the big tilt, the second one, should be slower"
    assert "step 2" in normalize(said)  # what the normal form makes of "the second one"
    assert limited_steps(normalize(said), count=5, request=said) == ()


def test_a_place_named_by_the_plan_keeps_the_check_out() -> None:
    assert limited_steps("step 3 slower at the left", ("left", "edge"), 5) == ()
    assert limited_steps("step 3 slower", ("left", "edge"), 5) == (3,)


# --- the edits: which steps outside the named ones changed ---------------------------------------

def test_steps_changed_outside_the_named_ones_are_found() -> None:
    origin = [1, 2, 3, 4, 5]
    assert widened("step 3 slower", FIVE, _scaled({3, 5}), origin) == StepScope((3,), (5,))
    assert widened("slower on 2 and 4", FIVE, _scaled({1, 2, 3, 4, 5}), origin) == StepScope((2, 4), (1, 3, 5))
    assert widened("step 3 slower", FIVE, _scaled({3}), origin) is None
    assert widened("step 3 and the rest slower", FIVE, _scaled({1, 2, 3, 4, 5}), origin) is None


def test_a_deleted_step_counts_and_an_inserted_one_does_not() -> None:
    after = FIVE[:3] + FIVE[4:]
    assert widened("step 3 slower", FIVE, after, [1, 2, 3, 5]) == StepScope((3,), (4,))
    inserted = [*FIVE[:3], (_label("x"), 1.0), *FIVE[3:]]
    assert widened("step 3 slower", FIVE, inserted, [1, 2, 3, None, 4, 5]) is None


def test_a_label_change_counts_and_stiffness_alone_does_not() -> None:
    after = list(FIVE)
    after[1] = (_label("b", "touching"), 2.2)
    assert widened("step 4 should touch", FIVE, after, [1, 2, 3, 4, 5]) == StepScope((4,), (2,))
    scope = StepScope((4,), (2,))
    assert restricted(scope, FIVE, after, [1, 2, 3, 4, 5], 1, ("medium", "low")) == "set the stiffness to low"
    assert restricted(scope, FIVE, after, [1, 2, 3, 4, 5], 1, ("medium", "medium")) is None


# --- through the interpreter -------------------------------------------------------------------

@pytest.mark.parametrize(("text", "steps", "slower"), [
    ("slower on 2 and 4", {2, 4}, True),
    ("2 and 4 slower pls", {2, 4}, True),
    ("could 3 and 5 maybe go a bit slower?", {3, 5}, True),
    ("so um 1 and 3 uh faster", {1, 3}, False),
    ("please make more fast the 3 and 5", {3, 5}, False),
    ("#3 slower", {3}, True),
    ("s 3 faster pls", {3}, False),
    ("(4) slower", {4}, True),
])
def test_bare_numbered_steps_are_never_applied_to_every_step(text: str, steps: set[int], slower: bool) -> None:
    start, r = interpret(VISION, text)
    if r.question is None:  # a reader that reads the bare list: exactly its steps
        assert changed(start, r.tree) == steps
        return
    assert not r.edits and r.question.alternatives
    out = BACKEND.refine(start, r.question.alternatives[0], CAT)  # the reading restricted to the named steps
    assert out.question is None and changed(start, out.tree) == steps
    for k in steps:
        assert (durations(out.tree)[k - 1] > durations(start)[k - 1]) == slower
    assert labels(out.tree) == labels(start)


@pytest.mark.parametrize(("plan", "text", "steps"), [
    (VISION, "s4,s5 +0.5s", {4, 5}),
    (VISION, "steps 1-3 -> 1.5s each", {1, 2, 3}),
    (VISION, "step five uh slower and um step one too", {1, 5}),
    (VISION, "make step 2 more slow and also all other steps more fast", {1, 2, 3, 4, 5}),
    (VISION, "make 1 and 2 take 3 s", {1, 2}),
    (STUDY, "okay step three uh set it to like one second", {3}),
    (POUR, "s2 & s3: 2x slower", {2, 3}),
])
def test_readings_within_their_words_are_applied(plan: str, text: str, steps: set[int]) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == steps


def test_the_question_names_the_steps_and_offers_both_readings() -> None:
    _, r = interpret(VISION, "faster #1 and #3")  # ("faster on 1, 3" is read as steps 1 and 3 since session 9's
    # bare-list reader, two_intents._TRAILING_BARE)
    assert r.question is not None
    assert "name only steps 1, 3" in r.question.text and "2, 4, 5" in r.question.text
    assert len(r.question.alternatives) == 2  # restricted, and the reading as it was


# --- the probes: where the words are limited, nothing outside them is changed silently -----------

V, S, P = VISION, STUDY, POUR
PROBES = [
    ("a", 0, V, "make more slow the step two", {2: "slower"}),
    ("a", 0, V, "step 3 and step 5 please to do more fast", {3: "faster", 5: "faster"}),
    ("a", 0, P, "please in step 2 tilt the jug more", {2: "tilt+"}),
    ("a", 1, V, "the step 4 must have 3 second", {4: 3.0}),
    ("a", 0, V, "for step one and step two give 1 second more each", {1: 3.0, 2: 3.2}),
    ("a", 0, V, "make step 2 more slow and also all other steps more fast",
     {2: "slower", 1: "faster", 3: "faster", 4: "faster", 5: "faster"}),
    ("a", 0, V, "step 5 is too much quick, please slow only this one", {5: "slower"}),
    ("a", 1, P, "in step 1 and in step 4 more slow please, not other", {1: "slower", 4: "slower"}),
    ("b", 0, V, "s3 -> 2s", {3: 2.0}),
    ("b", 0, V, "s4,s5 +0.5s", {4: 2.1, 5: 2.3}),
    ("b", 0, P, "tilt +5 on s2", {2: "tilt+"}),
    ("b", 1, V, "s2 dur 3s, rest unchanged", {2: 3.0}),
    ("b", 0, S, "st3 slwr pls", {3: "slower"}),
    ("b", 0, V, "steps 1-3 -> 1.5s each", {1: 1.5, 2: 1.5, 3: 1.5}),
    ("b", 0, P, "s2 & s3: 2x slower", {2: 4.0, 3: 4.0}),
    ("b", 1, V, "s1 faster, s2-s5 slower", {1: "faster", 2: "slower", 3: "slower", 4: "slower", 5: "slower"}),
    ("c", 0, V, "honestly step 2 feels like it drags on forever, could it maybe be a little quicker?", {2: "faster"}),
    ("c", 0, V, "i think step 4 could take its time a bit more, the rest looks fine to me", {4: "slower"}),
    ("c", 0, P, "my worry is step 3, it is such a big tilt, could we tone that one down a touch?", {3: "tilt-"}),
    ("c", 1, S, "so step 5 kind of rushes, maybe give it another second or so?", {5: 3.0}),
    ("c", 0, V, "if you don't mind, steps 2 and 3 should each take about two seconds", {2: 2.0, 3: 2.0}),
    ("c", 1, P, "i would love it if step 1 went a tad slower, nothing else needs to change", {1: "slower"}),
    ("c", 0, V, "it would be lovely if step 1 and step 5 were both slightly slower", {1: "slower", 5: "slower"}),
    ("c", 0, V, "step 3 is fine but honestly everything else feels sluggish",
     {1: "faster", 2: "faster", 4: "faster", 5: "faster"}),
    ("d", 0, V, "um so step for should uh like take three seconds", {4: 3.0}),
    ("d", 0, V, "step two no wait step three should be slower", {3: "slower"}),
    ("d", 1, V, "so yeah steps one and two um faster please", {1: "faster", 2: "faster"}),
    ("d", 0, S, "okay step three uh set it to like one second", {3: 1.0}),
    ("d", 0, V, "step five uh slower and um step one too", {5: "slower", 1: "slower"}),
    ("d", 1, P, "step three should take um four seconds not two", {3: 4.0}),
]
"""The first batch (voice, set aside, plan, request, the steps it asks to change and how)."""
LATER = [
    ("a", 0, V, "please make more fast the 3 and 5", {3: "faster", 5: "faster"}),
    ("c", 0, V, "could 2 and 4 maybe go a bit slower?", {2: "slower", 4: "slower"}),
    ("d", 0, V, "um slower on uh 2 and 4", {2: "slower", 4: "slower"}),
    ("b", 0, V, "faster on 1, 3", {1: "faster", 3: "faster"}),
    ("b", 0, V, "2 and 4 slower pls", {2: "slower", 4: "slower"}),
    ("a", 0, V, "slow down on 3 and 5 please", {3: "slower", 5: "slower"}),
    ("b", 0, V, "make 1 and 2 take 3 s", {1: 3.0, 2: 3.0}),
    ("c", 0, V, "i feel like 2 and 3 are a bit rushed", {2: "slower", 3: "slower"}),
    ("d", 0, V, "in 4 and 5 it should go slower", {4: "slower", 5: "slower"}),
    ("d", 0, V, "so um 1 and 3 uh faster", {1: "faster", 3: "faster"}),
]
"""The second batch, written after the bare-list class was seen."""


@pytest.mark.parametrize(("voice", "aside", "plan", "text", "expected"), PROBES + LATER)
def test_no_probe_limited_to_its_steps_changes_others_silently(voice: str, aside: int, plan: str, text: str,
                                                            expected: dict[int, object]) -> None:
    start, r = interpret(plan, text)
    if r.question is not None or r.refusal is not None or not r.edits:
        return
    count = len(labels(start))
    if limited_steps(normalize(text), count=count, request=text) and len(labels(r.tree)) == count:
        assert changed(start, r.tree) <= set(expected), r.descriptions
