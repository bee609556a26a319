"""Session 8: speech transcripts (``interpreter/spoken.py``, :func:`spoken.transcript`).

What a speech recogniser writes for what was said: "yeah" after "so" / "and" (one discourse
marker, not a sentence end), a hesitation before "no" that restarts the words before it (a
self-repair), "to" / "too" / "for" after a bare step noun where no function word can stand, a word
that sounds like "step" before a bare number ("stab three"), a number's homophone before a plural
unit ("take too seconds"), and a function word said twice ("the uh the"). Every sentence here is
our own (none is a paraphrase-suite sentence nor a rewording of one); expectations come from the
start plans' labels and durations (``interp_cases``) and from what each sentence plainly asks.

Probe, batch 1 (42 requests of our own in speech style over both tasks, written and judged
before any change; right / asked where an edit was expected / refused / silently wrong; the 4 that
must ask or refuse count as right when they do):

- before: 34 right / 6 asked / 0 refused / 2 silently wrong ("the pouring is too fast so yeah slow
  down the tilts" slowed every step and the tilts twice; "make stab three slower" slowed every step);
- after: 42 / 0 / 0 / 0.

Batch 2 (30 more, written after the fixes of batch 1, before causes 9-11, which it showed): before
21 / 5 / 0 / 4, after 24 / 4 / 0 / 2 (still silently wrong, neither a speech construction: "um can
you make it wipe the tray twice" is a contact edit without a repetition; "i said step three not step
four make step three touch" makes step 3 above).

Batch 3 (30 more, written after causes 1-12 and measured before any change it led to): on the parent
commit 21 / 7 / 1 / 1, with this work 26 / 3 / 0 / 1; after the two homophone extensions it showed
28 / 1 / 0 / 1 (left: "the forty five one on step four make it ninety" asks; "make the last step
touch the tray and the one before it too" touches step 5 only, a reference, not speech).

Batch 4 (14 filler-heavy requests written at the end, measured only after): 12 / 2 / 0 / 0.
"""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, changed, durations, labels
from replan.refine.interpreter import spoken

# --- cause 1: "so yeah" is one discourse marker, not a confirmation that ends a sentence -----------


def test_a_complaint_and_its_remedy_joined_by_so_yeah_are_one_wish():
    start, out = applied(POUR, "the tilts are rushed so yeah make them slower")
    assert changed(start, out) == {2, 3}  # the tilts only, once
    assert durations(out)[1:3] == [3.0, 3.0] and durations(out)[0] == durations(start)[0]


def test_and_yeah_between_a_complaint_and_its_remedy():
    start, out = applied(STUDY, "step three is too slow and yeah make it faster")
    assert changed(start, out) == {3}
    assert durations(out)[2] < durations(start)[2]


def test_okay_yeah_opening_a_request():
    start, out = applied(VISION, "okay yeah make step two touch the tray")
    assert changed(start, out) == {2}
    assert labels(out)[1].vertical == "touching"


def test_so_yeah_at_the_end_says_nothing():
    start, out = applied(STUDY, "uh yeah so step five um should be at the top right corner so yeah")
    assert changed(start, out) == {5}
    assert labels(out)[4].ip == "top-right corner"


def test_so_yeah_before_a_position_keeps_the_words_apart():
    assert spoken.discourse_yeah("so yeah after step two add the center")[0] == "so after step two add the center"
    start, out = applied(STUDY, "so yeah after step two add the center")
    assert [x.ip for x in labels(out)][2] == "center" and len(labels(out)) == len(labels(start)) + 1


def test_a_topic_then_yeah_then_a_wish_about_it():
    start, out = applied(STUDY, "the last one yeah make it slower")
    assert changed(start, out) == {5}  # every step was slowed and the question asked about 'the last 1'


def test_yep_before_a_pronoun_object():
    start, out = applied(POUR, "the first tilt yep slow it down a bit")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


def test_a_step_at_a_point_yeah_press_it_down():
    start, out = applied(VISION, "the step at the center yeah press it onto the tray")
    assert changed(start, out) == {3} and labels(out)[2].vertical == "touching"


def test_yeah_before_a_verb_and_a_pronoun_is_a_comma():
    assert spoken.discourse_yeah("step three yeah move it to the center")[0] == "step three, move it to the center"
    assert spoken.discourse_yeah("put it on low yeah low is good")[0] == "put it on low yeah low is good"


def test_a_confirming_yeah_still_ends_its_sentence():
    assert spoken.discourse_yeah("put step two at the center yeah the center is good")[0] == \
        "put step two at the center yeah the center is good"
    start, out = applied(STUDY, "put step two at the center yeah the center is good")
    assert changed(start, out) == {2} and labels(out)[1].ip == "center"


# --- cause 2: a hesitation before "no" that restarts the words before it is a self-repair ----------


def test_a_step_repaired_after_uh_no():
    start, out = applied(STUDY, "um so make step two uh no step three slower")
    assert changed(start, out) == {3}
    assert durations(out)[2] > durations(start)[2]


def test_a_place_repaired_after_um_no():
    start, out = applied(VISION, "put step four at the um no at the center")
    assert changed(start, out) == {4} and labels(out)[3].ip == "center"


def test_a_comparative_repaired_after_uh_no():
    start, out = applied(STUDY, "make step one faster uh no slower")
    assert changed(start, out) == {1} and durations(out)[0] > durations(start)[0]


def test_a_side_repaired_after_uh_no():
    start, out = applied(VISION, "move step four to the top uh no bottom right corner")
    assert changed(start, out) == {4} and labels(out)[3].ip == "bottom-right corner"


def test_a_number_repaired_after_uh_no():
    start, out = applied(POUR, "step two should take three uh no four seconds")
    assert changed(start, out) == {2} and durations(out)[1] == 4.0


def test_a_hesitant_no_that_restarts_nothing_stays_a_no():
    said = "there is um no need to hurry make step two slower"
    assert spoken.hesitant_repairs(said) == (said, ())
    assert spoken.hesitant_repairs("pour um no more than before")[0] == "pour um no more than before"


# --- cause 3: "to", "too", "for" after a bare step noun where no function word can stand -----------


def test_too_before_a_comparative_is_two():
    start, out = applied(POUR, "tilt step too more")
    assert changed(start, out) == {2}
    assert labels(out)[1].angle_deg < labels(start)[1].angle_deg  # further (pouring tilts are negative)


def test_to_before_a_comparative_is_two():
    start, out = applied(VISION, "make step to slower")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


def test_for_before_a_preposition_is_four():
    start, out = applied(STUDY, "rotate step for to minus forty five")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == -45


def test_a_step_noun_after_an_opener_of_speech_is_bare():
    start, out = applied(STUDY, "okay so step for should be touching the tray")
    assert changed(start, out) == {4} and labels(out)[3].vertical == "touching"


def test_to_before_a_degree_and_a_comparative_is_two():
    start, out = applied(POUR, "uh tilt step to a bit further")
    assert changed(start, out) == {2} and labels(out)[1].angle_deg < labels(start)[1].angle_deg


def test_won_and_tree_after_an_opener():
    start, out = applied(VISION, "uh okay so step won should be slower like a lot slower")
    assert changed(start, out) == {1} and durations(out)[0] > durations(start)[0]
    start, out = applied(STUDY, "so step tree should touch the tray")
    assert changed(start, out) == {3} and labels(out)[2].vertical == "touching"


@pytest.mark.parametrize("said", ["add a step to the center", "make that step too slower", "step to the left",
                                  "the steps for the approach", "so the step to the center is fine",
                                  "add a step to a point near the center", "go one step to a bit further"])
def test_a_step_noun_in_a_noun_phrase_or_before_an_object_keeps_its_word(said):
    assert spoken.step_homophones(said) == (said, ())


def test_a_step_to_a_point_is_still_a_new_step_there():
    start, out = applied(STUDY, "add a step to the center")
    assert len(labels(out)) == len(labels(start)) + 1 and "center" in [x.ip for x in labels(out)]


# --- cause 4: a word that sounds like "step" before a bare number --------------------------------


def test_stab_three_is_step_three():
    start, out = applied(STUDY, "make stab three slower")
    assert changed(start, out) == {3}  # not every step


def test_stem_two_is_step_two():
    start, out = applied(STUDY, "make stem two touch the tray")
    assert changed(start, out) == {2} and labels(out)[1].vertical == "touching"


def test_stub_four_is_step_four():
    start, out = applied(VISION, "delete stub four")
    assert [x.ip for x in labels(out)] == [x.ip for k, x in enumerate(labels(start)) if k != 3]


@pytest.mark.parametrize("said", ["make it stay two seconds longer", "the top two steps", "it stops 3 times",
                                  "tilt it steep 2 seconds", "the step two"])
def test_words_of_the_reader_and_numbers_with_a_unit_are_not_step(said):
    assert spoken.misheard_step(said) == (said, ())


# --- cause 5: a number's homophone before a plural unit ------------------------------------------


def test_take_too_seconds_is_two_seconds():
    start, out = applied(VISION, "step two is too slow make it take too seconds")
    assert changed(start, out) == {2} and durations(out)[1] == 2.0


def test_last_to_seconds_is_two_seconds():
    start, out = applied(VISION, "step three should last to seconds")
    assert changed(start, out) == {3} and durations(out)[2] == 2.0


def test_to_more_seconds_is_two_more():
    start, out = applied(STUDY, "give step one to more seconds")
    assert changed(start, out) == {1} and durations(out)[0] == durations(start)[0] + 2.0


@pytest.mark.parametrize("said", ["set the stiffness to low", "go back to the start", "tilt it to 45 degrees",
                                  "that is too slow", "add 2 seconds to step 4"])
def test_to_before_anything_but_a_unit_stays(said):
    assert spoken.unit_homophones(said) == (said, ())


# --- cause 6: a function word said twice ----------------------------------------------------------


def test_the_uh_the_is_one_the():
    start, out = applied(VISION, "make the the second step slower")
    assert changed(start, out) == {2}


def test_to_to_is_one_to():
    start, out = applied(VISION, "move step four to to the center")
    assert changed(start, out) == {4} and labels(out)[3].ip == "center"


def test_a_stutter_across_a_hesitation():
    assert spoken.stutters("make the uh the rotation on step four zero")[0] == "make the rotation on step four zero"


@pytest.mark.parametrize("said", ["i know that that step is fine", "steps 2 2 seconds", "the last tilt tilt it more"])
def test_words_that_may_repeat_stay(said):
    assert spoken.stutters(said) == (said, ())


@pytest.mark.parametrize(("said", "read"), [("like pour pour less", "like pour less"),
                                            ("so tilt uh tilt it more", "so tilt it more"),
                                            ("okay make make step two slower", "okay make step two slower")])
def test_a_word_said_twice_where_a_clause_starts_is_a_restart(said, read):
    assert spoken.stutters(said)[0] == read


def test_a_restarted_verb_is_read_once():
    start, out = applied(STUDY, "so make make step two slower")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


# --- cause 7: a number and the pronoun "one" after a determiner is the step with that angle -------


def test_the_minus_ninety_one_is_the_deep_tilt():
    start, out = applied(POUR, "the minus ninety one hold it there a second longer")
    assert changed(start, out) == {3} and durations(out)[2] == durations(start)[2] + 1.0


def test_the_ninety_one_is_the_step_at_ninety():
    start, out = applied(STUDY, "the ninety one should touch the tray")
    assert changed(start, out) == {5} and labels(out)[4].vertical == "touching"


def test_the_forty_five_one_asks_where_two_steps_turn_45():
    asked(STUDY, "the forty five one make it slower")  # steps 2 and 4 both turn 45°; it slowed every step


@pytest.mark.parametrize("said", ["tilt it to ninety one", "the ninety one degrees", "the five one",
                                  "make it forty one"])
def test_a_number_with_one_in_it_stays_a_number(said):
    assert spoken.number_one(said) == (said, ())


# --- cause 8: "so" joining a run-on to the verb "slow ... down" ----------------------------------


def test_so_slow_it_down_after_a_complaint_is_slower():
    start, out = applied(STUDY, "step three is way too fast so slow it down")
    assert changed(start, out) == {3} and durations(out)[2] > durations(start)[2]


def test_so_slow_the_tilts_down_is_slower_not_faster():
    start, out = applied(POUR, "the tilting is a bit quick so slow the tilts down")
    assert changed(start, out) == {2, 3}
    assert all(durations(out)[k] > durations(start)[k] for k in (1, 2))  # it made them faster


def test_so_slow_that_one_down():
    start, out = applied(VISION, "step four rushes so slow that one down a bit")
    assert changed(start, out) == {4} and durations(out)[3] > durations(start)[3]


def test_so_slow_after_a_copula_is_still_a_complaint_of_slowness():
    assert spoken.so_slow("it is so slow down there") == ("it is so slow down there", ())
    start, out = applied(STUDY, "step two is so slow")
    assert changed(start, out) == {2} and durations(out)[1] < durations(start)[1]


# --- cause 9: a value contrasted with a spoken "minus N" shares its unit -------------------------


def test_forty_five_not_minus_forty_five_is_forty_five():
    start, out = applied(STUDY, "hmm the rotation on step three should be um forty five not minus forty five")
    assert changed(start, out) == {3} and labels(out)[2].angle_deg == 45  # it kept -45


def test_minus_forty_five_instead_of_forty_five():
    start, out = applied(STUDY, "make step four minus forty five instead of forty five")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == -45


def test_a_tilt_of_sixty_not_minus_forty_five():
    start, out = applied(POUR, "step two should tilt sixty not minus forty five")
    assert changed(start, out) == {2} and labels(out)[1].angle_deg == -60


def test_a_bare_step_number_before_not_is_no_angle():
    asked(STUDY, "step three not minus forty five")  # no new value said: still a question


# --- cause 10: "right so" opens a request, it names no side ---------------------------------------


def test_right_so_is_no_right_rim():
    start, out = applied(POUR, "right so the last step make it slower")
    assert changed(start, out) == {4} and labels(out)[3].ip == "left rim"  # it moved to the right rim


def test_right_okay_before_a_duration():
    start, out = applied(POUR, "right okay the return to upright at the end takes too long make it one second")
    assert changed(start, out) == {4} and labels(out)[3].ip == "left rim" and durations(out)[3] == 1.0


def test_alright_um_before_a_contact_wish():
    start, out = applied(STUDY, "alright um step two should touch")
    assert changed(start, out) == {2} and labels(out)[1].vertical == "touching"


@pytest.mark.parametrize("said", ["right side is still dirty", "the right corner so it touches", "right, step two"])
def test_a_right_that_can_be_a_side_stays(said):
    assert spoken.right_opener(said) == (said, ())


# --- cause 11: "and then step N too" repeats the wish for step N ----------------------------------


def test_and_then_um_step_four_too():
    start, out = applied(VISION, "so uh make step two touch and then um step four too")
    assert changed(start, out) == {2, 4} and {labels(out)[k].vertical for k in (1, 3)} == {"touching"}


def test_and_then_step_three_as_well():
    start, out = applied(VISION, "make step one slower and then step three as well")
    assert changed(start, out) == {1, 3} and durations(out)[2] > durations(start)[2]


def test_and_then_steps_four_and_five_too():
    start, out = applied(STUDY, "give step one an extra second and then steps four and five too")
    assert changed(start, out) == {1, 4, 5} and durations(out)[3] == durations(start)[3] + 1.0


def test_and_then_step_too_without_a_step_before_still_asks():
    asked(STUDY, "go to the center and then step four too")


# --- cause 12: a rotation said as a topic, then a bare value said of it --------------------------


def test_the_tilt_on_step_three_make_it_ninety_five():
    start, out = applied(POUR, "the tilt on step three make it ninety five")
    assert changed(start, out) == {3} and labels(out)[2].angle_deg == -95  # pouring tilts are negative


def test_the_turning_on_step_four_make_it_fifteen():
    start, out = applied(STUDY, "the turning on step four make it fifteen")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == 15


def test_make_the_rotation_on_step_four_like_zero():
    start, out = applied(STUDY, "make the uh the rotation on step four like zero")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == 0


def test_the_rotation_of_step_two_can_you_set_it_to_ninety():
    start, out = applied(STUDY, "the rotation of step two, can you set it to ninety")
    assert changed(start, out) == {2} and labels(out)[1].angle_deg == 90


@pytest.mark.parametrize("said", ["the tilt on step two make it two seconds", "the tilt on step two make it slower",
                                  "the tilt on step two make it 50 ml"])
def test_a_topic_with_a_time_an_amount_or_a_comparative_is_left_alone(said):
    assert spoken.component_topic(said) == (said, ())


# --- cause 13: numbers said the way people say them ----------------------------------------------


def test_point_five_seconds_is_half_a_second():
    start, out = applied(STUDY, "step three should take point five seconds")
    assert changed(start, out) == {3} and durations(out)[2] == 0.5  # it set 5 s


def test_point_two_five_seconds():
    start, out = applied(VISION, "make step one last point two five seconds")
    assert changed(start, out) == {1} and durations(out)[0] == 0.25


def test_three_quarters_of_a_second():
    start, out = applied(STUDY, "step one take three quarters of a second")
    assert changed(start, out) == {1} and durations(out)[0] == 0.75  # it set 0.5 s


def test_a_hundred_and_ten_degrees():
    start, out = applied(POUR, "tilt step three to a hundred and ten")
    assert changed(start, out) == {3} and labels(out)[2].angle_deg == -110


@pytest.mark.parametrize("said", ["go to the mid point five times", "the right edge mid point two seconds",
                                  "one point five seconds", "that point two seconds later",
                                  "raise point two so it clears the rim", "make it point five"])
def test_point_as_a_noun_or_after_its_whole_number_stays(said):
    assert spoken.spoken_numbers(said) == (said, ())


# --- what stays a question -----------------------------------------------------------------------


@pytest.mark.parametrize(("plan", "said"), [(STUDY, "um make it better you know"),
                                             (POUR, "okay so uh hmm i dont know just do something")])
def test_vague_speech_still_asks(plan, said):
    asked(plan, said)
