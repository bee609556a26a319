"""Session 9: quantities, times, speeds and vague requests in other voices. Every sentence is our own;
expectations come from the start plans' durations and labels (``interp_cases``: VISION, STUDY, POUR)
and from what each sentence plainly says, never from the interpreter.

Probe set (``PROBE`` and ``ASIDE`` below: 40 requests over both tasks, written with their results before
any change, in four voices: (a) a non-native speaker, (b) a researcher typing fast, (c) a chatty
non-expert, (d) a voice transcript). ``ASIDE`` (10 of them) was run before and after only, never
studied or tuned on. Figures, right / asked / refused / silently wrong:

| set | voice | before | after |
|---|---|---|---|
| probe (30) | (a) non-native | 7 / 0 / 0 / 1 | 8 / 0 / 0 / 0 |
| probe (30) | (b) researcher | 3 / 1 / 0 / 4 | 8 / 0 / 0 / 0 |
| probe (30) | (c) chatty | 4 / 0 / 0 / 3 | 5 / 0 / 0 / 2 |
| probe (30) | (d) transcript | 6 / 1 / 0 / 0 | 6 / 1 / 0 / 0 |
| probe (30) | all | 20 / 2 / 0 / 8 | 27 / 1 / 0 / 2 |
| set aside (10) | all | 4 / 3 / 1 / 2 | 5 / 3 / 0 / 2 |
| second probe (12, ``PROBE2``, written after the first fixes) | all | 10 / 1 / 0 / 1 (first run) | 12 / 0 / 0 / 0 |

Silent errors before: "s3 -> 1s" set every step to 1 s, "s2 tilt -> -60" tilted step 3, "s3 20% faster" and
"s4,s5 +0.5s" changed every step ("s3" was no step), "do better please the cleaning" set contact, "doesn't tip
quite far enough ... a hair more" held the pour, "step two was way too quick, could it take about as long as the
first one?" set 2.5 s and then x1.5, "make the pour maybe twice as slow? it spills when it's fast" (open).
"""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, changed, durations, interpret, labels, refused

# STUDY durations 2, 1.5, 2, 2, 2 (turning 0, 45, -45, 45, 90); POUR 2.5, 2, 2, 2.5 (tilting 0, -45, -90, 0);
# VISION 2, 2.2, 1.6, 1.6, 1.8 (all turning 0; steps 3 and 5 below)


# --- a typist's step abbreviation: "s3", "st2" ------------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "want"),
    [
        (STUDY, "s3 -> 1s", [2.0, 1.5, 1.0, 2.0, 2.0]),  # before: every step 1 s
        (POUR, "s3 20% faster", [2.5, 2.0, 1.6, 2.5]),  # before: every step x0.8
        (STUDY, "st2 slower", [2.0, 2.25, 2.0, 2.0, 2.0]),
        (VISION, "s4,s5 +0.5s", [2.0, 2.2, 1.6, 2.1, 2.3]),
    ],
)
def test_a_step_abbreviated_to_s_and_its_number(plan: str, text: str, want: list[float]) -> None:
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


def test_an_abbreviated_step_with_an_angle() -> None:
    start, out = applied(POUR, "s2 tilt -> -60")  # before: step 3 tilted to -60
    assert changed(start, out) == {2} and labels(out)[1].angle_deg == -60


def test_seconds_and_words_are_no_step_abbreviation() -> None:
    _, out = applied(STUDY, "3s for each")  # "3s": seconds, not step 3
    assert durations(out) == [3.0] * 5
    r = refused(STUDY, "put the sponge on the stone")  # "stone" is no "st" + "one"
    assert r.refusal.out_of_scope == ("stone",)


# --- a signed or multiplied amount typed as a symbol --------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "want"),
    [
        (STUDY, "step 2 -0.5s", [2.0, 1.0, 2.0, 2.0, 2.0]),  # before: asked ('-0.5s')
        (VISION, "steps 2 and 4 -0.5 s each", [2.0, 1.7, 1.6, 1.1, 1.8]),
        (STUDY, "all steps x2 slower", [4.0, 3.0, 4.0, 4.0, 4.0]),  # before: x1.5, the "x2" dropped
        (POUR, "step 3 ×3 faster", [2.5, 2.0, 0.667, 2.5]),
        (STUDY, "step 2 time x2", [2.0, 3.0, 2.0, 2.0, 2.0]),
    ],
)
def test_a_signed_or_multiplied_amount(plan: str, text: str, want: list[float]) -> None:
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


@pytest.mark.parametrize("text", ["step 2 x2", "slower please, all steps x3"])
def test_a_bare_product_is_asked_not_dropped(text: str) -> None:
    asked(STUDY, text)  # twice as long, or twice over? (before: "x3" dropped, x1.5 applied)


def test_a_range_with_a_dash_is_still_a_range() -> None:
    asked(STUDY, "2-3 s for step 2")


# --- vowels left out by a typist ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "want"),
    [
        (STUDY, "slwr pls", [3.0, 2.25, 3.0, 3.0, 3.0]),  # before: asked ('slwr')
        (STUDY, "step 2 fstr", [2.0, 1.0, 2.0, 2.0, 2.0]),
        (VISION, "step 1 qckr pls", [1.333, 2.2, 1.6, 1.6, 1.8]),
    ],
)
def test_a_word_typed_without_its_vowels(plan: str, text: str, want: list[float]) -> None:
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


def test_a_vowelless_word_of_two_readings_is_not_guessed() -> None:
    asked(STUDY, "make step 4 lngr")  # longer or linger: left unread


# --- tilting the jug more, said alone ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "angle"),
    [
        ("tip the jug a bit more", -105),  # before: the deepest tilt held 0.5 s longer (a pose inserted)
        ("tilt the jug more", -105),  # before: a new -120 deg pose after step 3
        ("please tilt it slightly more", -105),
        ("tilt the jug a lot more", -135),
    ],
)
def test_tilting_more_alone_tilts_the_pour_further(text: str, angle: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {3} and labels(out)[2].angle_deg == angle


def test_tilting_more_for_more_water_is_still_the_amount() -> None:
    start, out = applied(POUR, "the glass is too empty, tilt more")  # a wish about water: the amount reader
    assert len(labels(out)) == len(labels(start)) + 1


def test_tilting_more_on_a_plan_with_no_tilt_asks() -> None:
    asked(STUDY, "tilt it a bit more")


# --- a judgement of the task with no change said -------------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text"),
    [
        (STUDY, "do better please the cleaning"),  # before: contact on steps 2-5
        (STUDY, "make the cleaning better"),  # before: refused ('better': not something this plan has)
        (VISION, "clean better"),
        (STUDY, "wipe it properly"),
        (STUDY, "the wiping should be better"),
        (POUR, "do the pouring better"),
        (POUR, "make the pour better"),
    ],
)
def test_a_judgement_of_the_task_asks(plan: str, text: str) -> None:
    r = asked(plan, text)
    assert r.question.alternatives  # the task's suggestions


@pytest.mark.parametrize(("plan", "text"), [(STUDY, "can you sort out the cleaning"),  # before: contact set
                                            (STUDY, "work on the wiping a bit"),
                                            (POUR, "do something about the pouring")])
def test_seeing_to_the_task_asks(plan: str, text: str) -> None:
    assert asked(plan, text).question.alternatives


def test_the_task_as_a_purpose_is_no_judgement() -> None:
    start, out = applied(POUR, "it never tilts far enough to pour properly")  # a complaint: more water
    assert len(labels(out)) == len(labels(start)) + 1


def test_the_task_said_with_a_place_or_a_change_is_still_read() -> None:
    _, out = applied(STUDY, "wipe the corners properly")  # a place said: contact there
    assert {labels(out)[k - 1].vertical for k in (1, 2, 3)} == {"touching"}
    applied(STUDY, "make the wiping slower")


# --- a complaint about a step's time and the time said with another step ----------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "step", "want"),
    [
        (POUR, "my colleague said step two was way too quick, could it take about as long as the first one?", 2, 2.5),
        (STUDY, "step 2 is too quick, it should take as long as step 1", 2, 2.0),  # before: 2 s, then x1.5
        (STUDY, "step 2 is too quick, make it as slow as step 1", 2, 2.0),
        (VISION, "step 5 is way too slow, it should be as quick as step 4", 5, 1.6),
    ],
)
def test_a_time_copied_from_a_step_is_the_complaints_remedy(plan: str, text: str, step: int, want: float) -> None:
    start, out = applied(plan, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] == pytest.approx(want, abs=0.01)


def test_a_complaint_alone_still_scales() -> None:
    _, out = applied(STUDY, "step 2 is too quick")
    assert durations(out)[1] > 1.5


# --- a time complained of that no step takes ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "alternatives"),
    [
        (STUDY, "3 seconds for step 2 is too short", ("make step 2 slower", "step 2 should take 3 s")),
        (STUDY, "5 seconds for step 3 is too long", ("make step 3 faster", "step 3 should take 5 s")),
        (POUR, "4 seconds on the last step feels like way too much",
         ("make the last step faster", "the last step should take 4 s")),
    ],
)
def test_a_time_no_step_takes_is_asked(plan: str, text: str, alternatives: tuple[str, ...]) -> None:
    assert asked(plan, text).question.alternatives == alternatives  # before: the step set to that time


def test_a_time_the_step_takes_is_still_the_complaint() -> None:
    start, out = applied(STUDY, "1.5 seconds for step 2 is too short")
    assert changed(start, out) == {2} and durations(out)[1] > 1.5


@pytest.mark.parametrize(("text", "want"), [("give 3 seconds for step 2", 3.0),
                                            ("please give like 4 s for the last step", None),
                                            ("give 1 second more for step 2", 2.5),
                                            ("add 3 seconds to step 2", 4.5)])
def test_seconds_given_for_a_step_are_its_time(text: str, want: float | None) -> None:
    _, out = applied(STUDY, text)  # before: "give 3 seconds for step 2" was 3 s more
    if want is None:
        assert durations(out)[4] == 4.0
    else:
        assert durations(out)[1] == pytest.approx(want, abs=0.01)


# --- a choice of two values after "step N to" ------------------------------------------------------------


@pytest.mark.parametrize(
    ("plan", "text", "first"),
    [
        (STUDY, "turn step 1 to 20 or 30 degrees", "turn step 1 to 25 deg"),  # before: "there is no step 20"
        (STUDY, "set step 2 to 2 or 3 seconds", "set step 2 to 2.5 seconds"),
        (POUR, "tilt step 3 to 80-100 deg", "tilt step 3 to 90 deg"),
    ],
)
def test_a_choice_of_values_after_a_step_is_asked(plan: str, text: str, first: str) -> None:
    assert asked(plan, text).question.alternatives[0] == first


def test_a_range_of_steps_with_an_amount_is_still_a_range() -> None:
    start, out = applied(STUDY, "rotate steps 1 to 3 by 10 deg")
    assert changed(start, out) == {1, 2, 3}


# --- a clause about every step after a clause about one --------------------------------------------------


@pytest.mark.parametrize(
    ("text", "slower"),
    [
        ("slow down step 2, every step should touch the tray", {2}),  # before: every step slower
        ("slow down step 2 and every step should touch the tray", {2}),
        ("make steps 2 and 3 slower and every step should touch the tray", {2, 3}),
    ],
)
def test_every_step_after_one_step_is_a_wish_of_its_own(text: str, slower: set[int]) -> None:
    start, out = applied(VISION, text)
    assert {k for k in range(1, 6) if durations(out)[k - 1] > durations(start)[k - 1]} == slower
    assert {label.vertical for label in labels(out)} == {"touching"}


def test_every_step_alone_is_read_as_before() -> None:
    start, out = applied(VISION, "every step should touch the tray")
    assert durations(out) == durations(start) and {label.vertical for label in labels(out)} == {"touching"}


# --- a pause at a step -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "secs"),
    [
        ("stop after step 4 for 2 s", 2),  # before: step 5 set to 2 s
        ("pause for 2 s after step 4", 2),
        ("wait 2 seconds after step 4", 2),
        ("after step 4, wait there for 1.5 s", 1.5),
        ("stay at step 4 for 1 s", 1),  # before: step 4 set to 1 s
    ],
)
def test_a_pause_at_a_step_asks_to_dwell_there(text: str, secs: float) -> None:
    r = asked(VISION, text)
    assert r.question.alternatives[0] == (
        f'insert "left-edge mid point, above, turning 0°" at step 5; set the duration of step 5 to {secs:g} s')
    moved = 4 if text.startswith("stay at") else 5  # the other reading: the move into step 4, or out of it
    assert r.question.alternatives[1:] == (f"set the duration of step {moved} to {secs:g} s",)


def test_the_pause_alternative_applies() -> None:
    start, r = interpret(VISION, "pause for 2 s after step 4")
    _, out = applied(VISION, r.question.alternatives[0])
    assert labels(out)[4] == labels(start)[3] and durations(out)[4] == 2.0 and len(labels(out)) == 6


def test_a_negated_pause_asks_and_deletes_nothing() -> None:
    r = asked(VISION, "don't stop after step 4 for 2 s")  # before: step 5 deleted
    assert r.question.alternatives == ()


def test_a_time_for_a_step_is_no_pause() -> None:
    start, out = applied(VISION, "step 4 should take 2 s")
    assert changed(start, out) == {4}
    asked(VISION, "stop after step 4")  # a bound on the path, as before


# --- the probe sets (results as written before any change) ------------------------------------------------

PROBE = (  # (voice, plan, request, what it must do)
    ("a", STUDY, "make more slow the step two please", "step 2 slower"),
    ("a", POUR, "please to tilt the jug little bit more in step three", "step 3 tilted further, or ask"),
    ("a", POUR, "is too much fast the pouring, do it more slow", "the pour (or all) slower, or ask"),
    ("a", STUDY, "for the step 3 give it one second more of time", "step 3 3 s"),
    ("a", POUR, "I want that step two is tilting 10 degree less", "step 2 -35"),
    ("a", STUDY, "do better please the cleaning", "ask"),
    ("a", POUR, "please half the time for the step one", "step 1 1.25 s"),
    ("a", VISION, "step 2 must to be quick like the step 3", "step 2 1.6 s, or ask"),
    ("b", STUDY, "s3 -> 1s", "step 3 1 s"),
    ("b", POUR, "s2 tilt -> -60", "step 2 -60"),
    ("b", VISION, "slwr pls, all steps x1.5", "every step x1.5"),
    ("b", POUR, "s3 20% faster", "step 3 1.6 s"),
    ("b", POUR, "total 6s", "the whole motion 6 s, scaled"),
    ("b", STUDY, "s4,s5 +0.5s", "steps 4, 5 2.5 s"),
    ("b", VISION, "rot s3 less", "ask (step 3 is unturned)"),
    ("b", STUDY, "improve", "ask"),
    ("c", STUDY, "honestly it kind of rushes at the end, could it maybe take its time on the last bit?",
     "step 5 slower, or ask"),
    ("c", POUR, "I feel like the jug doesn't tip quite far enough when it's actually pouring, maybe just a hair more?",
     "step 3 tilted further, or ask"),
    ("c", POUR, "my colleague said step two was way too quick, could it take about as long as the first one?",
     "step 2 2.5 s"),
    ("c", STUDY, "I don't know, something just feels off with the second step", "ask"),
    ("c", VISION, "it would be lovely if it could be a little gentler on the tray", "stiffness low"),
    ("c", POUR, "would it be possible to make the pour maybe twice as slow? it spills when it's fast",
     "step 3 (or all) x2, or ask"),
    ("c", POUR, "could you just make it, you know, better? it's not great", "ask"),
    ("d", STUDY, "um so step for should uh take like three seconds", "step 4 3 s"),
    ("d", POUR, "tilt the uh the jug on step to a bit less", "step 2 tilted less"),
    ("d", VISION, "slow down step three no wait step four by half a second", "step 4 2.1 s"),
    ("d", STUDY, "make it go twice as fast um all of it", "every step x0.5"),
    ("d", POUR, "so the the pour step needs to be uh slower way slower", "step 3 slower, or ask"),
    ("d", STUDY, "uh make it better i guess", "ask"),
    ("d", POUR, "step three tilt to like eighty or ninety degrees", "ask"),
)
ASIDE = (  # never studied: run before and after only
    ("a", VISION, "the step four must take two time longer", "step 4 3.2 s, or ask"),
    ("a", VISION, "make all steps same speed like step one", "every step 2 s, or ask"),
    ("b", STUDY, "dur s1=s2", "step 1 1.5 s, or ask"),
    ("b", POUR, "s2 dbl time", "step 2 4 s"),
    ("c", VISION, "the whole thing feels a bit sluggish to me, could we shave maybe a second off overall?",
     "the whole motion 8.2 s"),
    ("c", STUDY, "I think everything could go about ten percent quicker, if that's ok", "every step x0.9"),
    ("c", VISION, "the middle one honestly feels a touch too fast", "step 3 slower"),
    ("d", VISION, "can you make step one take as long as step five", "step 1 1.8 s"),
    ("d", VISION, "give step to an extra half second", "step 2 2.7 s"),
    ("d", STUDY, "every step should take um one second each", "every step 1 s"),
)

PROBE2 = (  # written after the first fixes; its first run is the figure for sentences nobody had tuned on
    ("a", STUDY, "the step five please more fast, it is take too long", "step 5 faster"),
    ("a", POUR, "make the tilting in step three less much, 20 degree less", "step 3 -70"),
    ("a", VISION, "all the steps is need one second more each", "every step 1 s longer"),
    ("b", STUDY, "s1..s3 1.5s", "steps 1-3 1.5 s"),
    ("b", POUR, "s2 -> -30deg, s3 -> -80deg", "step 2 -30, step 3 -80"),
    ("b", VISION, "total dur -> 10s", "the whole motion 10 s, scaled"),
    ("c", STUDY, "it's kind of a lot slower than I'd like at the start, maybe speed up the first bit a tad?",
     "step 1 faster, or ask"),
    ("c", POUR, "hmm I guess it's fine but the pouring could be sort of, I don't know, nicer?", "ask"),
    ("c", VISION, "my feeling is that step 3 drags on, halve it maybe?", "step 3 0.8 s, or ask"),
    ("d", STUDY, "okay so uh make step two um three seconds no sorry two seconds", "step 2 2 s"),
    ("d", POUR, "can you uh tilt it a little less at step three like ten degrees less", "step 3 -80"),
    ("d", VISION, "make everything uh a bit faster except uh the second one", "every step but 2 faster"),
)


@pytest.mark.parametrize(("plan", "text", "want"), [
    (STUDY, "s3 -> 1s", [2.0, 1.5, 1.0, 2.0, 2.0]),
    (POUR, "please half the time for the step one", [1.25, 2.0, 2.0, 2.5]),
    (VISION, "slow down step three no wait step four by half a second", [2.0, 2.2, 1.6, 2.1, 1.8]),
    (STUDY, "make it go twice as fast um all of it", [1.0, 0.75, 1.0, 1.0, 1.0]),
    (STUDY, "um so step for should uh take like three seconds", [2.0, 1.5, 2.0, 3.0, 2.0]),
    (STUDY, "for the step 3 give it one second more of time", [2.0, 1.5, 3.0, 2.0, 2.0]),
])
def test_probe_times(plan: str, text: str, want: list[float]) -> None:
    _, out = applied(plan, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


@pytest.mark.parametrize(("plan", "text"), [(STUDY, "improve"), (STUDY, "uh make it better i guess"),
                                            (POUR, "could you just make it, you know, better? it's not great"),
                                            (STUDY, "I don't know, something just feels off with the second step"),
                                            (VISION, "rot s3 less"),
                                            (POUR, "step three tilt to like eighty or ninety degrees")])
def test_probe_asks(plan: str, text: str) -> None:
    asked(plan, text)


def test_hold_a_step_for_seconds_is_still_its_time() -> None:
    start, out = applied(STUDY, "hold step 2 for 3 s")  # the round-4 suite's reading: the step's time
    assert changed(start, out) == {2} and durations(out)[1] == 3.0


# --- a misheard number before a degree word -----------------------------------------------------------------


@pytest.mark.parametrize(("text", "step"), [("make step to a little faster", 2), ("step for slower please", 4),
                                            ("step to a bit quicker", 2)])
def test_a_homophone_of_a_number_before_a_degree_word_is_the_step(text: str, step: int) -> None:
    start, out = applied(STUDY, text)
    assert changed(start, out) == {step} and durations(out)[step - 1] != durations(start)[step - 1]


def test_a_preposition_before_its_object_is_still_a_preposition() -> None:
    _, out = applied(STUDY, "add a step to the center")
    assert labels(out)[-1].ip == "center"


# --- a range of abbreviated steps and a phase narrowed by its step -------------------------------------------


@pytest.mark.parametrize(("text", "want"), [("s1..s3 1.5s", [1.5, 1.5, 1.5, 2.0, 2.0]),  # before: every step
                                            ("steps 2...4 slower", [2.0, 2.25, 3.0, 3.0, 2.0]),
                                            ("s2-s4 faster", [2.0, 1.0, 1.333, 1.333, 2.0])])
def test_a_range_of_steps_typed_with_dots_or_a_dash(text: str, want: list[float]) -> None:
    _, out = applied(STUDY, text)
    assert durations(out) == pytest.approx(want, abs=0.01)


@pytest.mark.parametrize(("text", "step", "angle"), [
    ("make the tilting in step three less much, 20 degree less", 3, -70),  # before: steps 2 and 3
    ("the tilting on step 2 should be 10 deg deeper", 2, -55),
    ("reduce the tilting at step 3 by 15 deg", 3, -75),
])
def test_the_tilting_of_a_named_step_is_that_step(text: str, step: int, angle: int) -> None:
    start, out = applied(POUR, text)
    assert changed(start, out) == {step} and labels(out)[step - 1].angle_deg == angle


def test_the_tilting_alone_is_still_every_pouring_pose() -> None:
    start, out = applied(POUR, "the tilting should be slower")
    assert changed(start, out) == {2, 3}


# --- places judged, with no change said -------------------------------------------------------------------


@pytest.mark.parametrize("text", ["the corners need work", "make the corners nicer", "the edges could be better",
                                  "um the corners still need some attention please"])
def test_places_judged_with_no_change_said_ask(text: str) -> None:
    asked(STUDY, text)  # before: "the corners need work" / "make the corners nicer" inserted the missing corners


def test_a_place_with_a_change_said_is_not_a_judgement() -> None:
    _, out = applied(STUDY, "make the corner steps slower")
    assert durations(out)[:3] == [3.0, 2.25, 3.0]
