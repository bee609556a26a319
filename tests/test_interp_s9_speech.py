"""Session 9: transcripts, typos and number words in other voices (``interpreter/spoken.py``,
``interpreter/spelling.py``).

Every sentence here is our own (none is a paraphrase-suite sentence nor a rewording of one);
expectations come from the start plans' labels and durations (``interp_cases``) and from what each
sentence plainly asks.

Probe set (``tests/s9_speech_probes.py``: 36 requests of our own in four voices, 9 each: (a) a
non-native speaker, (b) a researcher typing fast, (c) a chatty non-expert, (d) a voice transcript;
written with their expected results before any change; right / asked where an edit was expected /
refused / silently wrong, a "must ask" or "must refuse" probe counts as right when it does):

- before: (a) 7 / 2 / 0 / 0, (b) 4 / 4 / 0 / 1, (c) 8 / 1 / 0 / 0, (d) 6 / 2 / 0 / 1;
  all 25 / 9 / 0 / 2 (silently wrong: "s3 -> 2.5s" set every step to 2.5 s; "okay step five should
  take a sec and a half" set 1 s);
- after: (a) 9 / 0 / 0 / 0, (b) 8 / 1 / 0 / 0, (c) 9 / 0 / 0 / 0, (d) 9 / 0 / 0 / 0; all 35 / 1 / 0 / 0
  (left: "tilt -60 on 3" asks what "3" changes).

Set aside (10 more, written with the others, run before and after only, never studied): before
7 / 3 / 0 / 0 (per voice a 1/1/0/0, b 3/0/0/0, c 1/2/0/0, d 2/0/0/0), after 7 / 3 / 0 / 0, the
same per voice: the fixes did not reach them.

Batch 2 (25 more, written after the fixes of the probe set, on constructions it did not try;
measured on the parent commit and before the changes it led to): parent 18 / 4 / 1 / 2 (silently
wrong: "2x slower on s4" slowed every step, "s9 slower" slowed every step), with the first version
of causes 1-7 20 / 4 / 1 / 0, after the additions it showed ("=" and "->" in cause 2, "del" / "dur"
in cause 3, the repaired value in cause 4) 24 / 0 / 1 / 0 (left: "could the last one take a dozen
seconds? I want to watch it closely" is refused for "watch", a scope question outside this topic).
Causes 8-14 came from about 105 sentences tried by hand while fixing (docs/interpreter.md).

Batch 3 (16 more, 4 a voice, written after causes 1-14, measured once): parent 7 / 6 / 0 / 3, with
causes 1-14 10 / 2 / 0 / 4; its silently wrong cases were then studied and gave the last tests
("+15", "a touch rushed", "longer one second", "two second and half"): 14 / 2 / 0 / 0."""

from __future__ import annotations

from interp_cases import POUR, STUDY, VISION, applied, asked, changed, durations, labels, trajectory
from replan.bt import BehaviorTree, Repeat
from replan.refine.interpreter import spelling, spoken

# --- cause 1: a whole and a half said the short way ---------------------------------------------


def test_a_sec_and_a_half_is_one_and_a_half_seconds():
    start, out = applied(VISION, "okay so step two should take a sec and a half")
    assert changed(start, out) == {2} and durations(out)[1] == 1.5  # it was read as 'take 1 s'


def test_an_extra_second_and_a_half_adds_both():
    start, out = applied(STUDY, "give step five an extra second and a half")
    assert changed(start, out) == {5} and durations(out)[4] == 3.5  # it added 1 s


def test_another_sec_and_a_half():
    start, out = applied(POUR, "the first tilt needs another sec and a half")
    assert changed(start, out) == {2} and durations(out)[1] == 3.5


def test_a_whole_and_half_without_the_article():
    start, out = applied(STUDY, "step four take three and half second please")
    assert changed(start, out) == {4} and durations(out)[3] == 3.5


def test_a_minute_and_a_half_said_short():
    assert spoken.spoken_numbers("make it a min and a half")[0] == "make it 1.5 minutes"


def test_and_half_of_a_step_is_no_fraction():
    assert spoken.spoken_numbers("make step three and half of step four slower")[1] == ()
    assert spoken.spoken_numbers("wipe a second and half the tray")[1] == ()


# --- cause 2: a fast typist's shorthand: "s3", "2&3", "dur=2", "45->90" ---------------------------


def test_s_glued_to_a_number_is_that_step():
    start, out = applied(STUDY, "s3 -> 2.5s")
    assert changed(start, out) == {3} and durations(out)[2] == 2.5  # every step was set to 2.5 s


def test_s_step_with_a_rotation():
    start, out = applied(STUDY, "s4: turn 30")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == 30


def test_ampersand_glued_between_steps():
    start, out = applied(VISION, "swap 2&3")
    assert [x.ip for x in labels(out)][1:3] == [labels(start)[2].ip, labels(start)[1].ip]


def test_ampersand_between_s_steps():
    start, out = applied(STUDY, "delete s1&s2")
    assert labels(out) == labels(start)[2:]


def test_equals_glued_after_an_attribute():
    start, out = applied(STUDY, "s1 dur=2.5")
    assert changed(start, out) == {1} and durations(out)[0] == 2.5


def test_an_arrow_from_the_old_value_to_the_new():
    start, out = applied(STUDY, "s2 rot 45->90")
    assert changed(start, out) == {2} and labels(out)[1].angle_deg == 90


def test_seconds_glued_and_an_arrow_after_no_attribute_keep_their_reading():
    assert spoken.typed_shorthand("make it 3s longer")[1] == ()
    assert spoken.typed_shorthand("move step 2 -> 4")[1] == ()
    asked(STUDY, "move step 2 -> 4")


def test_a_step_the_plan_does_not_have_asks():
    asked(STUDY, "s9 slower")  # it slowed every step


# --- cause 3: words typed without their vowels, and a typist's short forms -------------------------


def test_slower_typed_without_vowels():
    start, out = applied(STUDY, "slwr pls, stp 2")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


def test_faster_typed_without_vowels():
    start, out = applied(STUDY, "stp 2 fstr")
    assert changed(start, out) == {2} and durations(out)[1] < durations(start)[1]


def test_a_point_typed_without_vowels():
    start, out = applied(VISION, "make step 2 the bttm rght corner")
    assert changed(start, out) == {2} and labels(out)[1].ip == "bottom-right corner"


def test_touching_typed_without_vowels():
    start, out = applied(VISION, "stp4 tchng")
    assert labels(out)[3].vertical == "touching" and labels(out)[:3] == labels(start)[:3]


def test_rot_and_del_are_rotate_and_delete():
    start, out = applied(STUDY, "rot s5 to 0")
    assert changed(start, out) == {5} and labels(out)[4].angle_deg == 0
    start, out = applied(VISION, "del s5 pls")
    assert labels(out) == labels(start)[:4]


def test_a_skeleton_of_two_words_is_left_alone():
    vocab = spelling.vocabulary(())
    # "lngr": longer or linger; "lft": left or lift
    assert spelling.correct("stp 2 lngr", vocab)[0] == "step 2 lngr"
    asked(STUDY, "stp 2 lngr")


# --- cause 4: a number repaired with a bare "no" --------------------------------------------------


def test_step_three_no_four():
    start, out = applied(STUDY, "set step three no four to sixty degrees")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == 60


def test_step_digits_no_digits():
    start, out = applied(STUDY, "make step 2 no 3 slower")
    assert changed(start, out) == {3}


def test_step_five_no_four_at_a_point():
    start, out = applied(VISION, "step five no four should be at the center")
    assert changed(start, out) == {4} and labels(out)[3].ip == "center"


def test_a_value_repaired_with_no():
    start, out = applied(STUDY, "rotate step five uh to forty five no fifty degrees")
    assert changed(start, out) == {5} and labels(out)[4].angle_deg == 50
    start, out = applied(STUDY, "step 3 should take 2 no 3 seconds")
    assert durations(out)[2] == 3.0


def test_a_step_number_no_a_duration_still_asks():
    assert spoken.step_number_repairs("give step three no four seconds")[1] == ()
    asked(STUDY, "give step three no four seconds")
    assert spoken.step_number_repairs("slow step 3 by 2 no more")[1] == ()


# --- cause 5: a number's homophone after a step noun, a hesitation before the comparative ----------


def test_step_to_uh_faster():
    start, out = applied(POUR, "make step to uh slower i mean faster")
    assert changed(start, out) == {2} and durations(out)[1] < durations(start)[1]  # every step but 2


def test_step_for_um_like_slower():
    start, out = applied(STUDY, "make step for um like slower")
    assert changed(start, out) == {4} and durations(out)[3] > durations(start)[3]


def test_step_too_er_longer():
    start, out = applied(VISION, "so make step too er a bit longer")
    assert changed(start, out) == {2}


def test_a_step_to_a_point_after_a_hesitation_keeps_to():
    start, out = applied(STUDY, "add a step to uh the center")
    assert len(labels(out)) == len(labels(start)) + 1


# --- cause 6: round figures: "thirty odd degrees", "forty-ish" ------------------------------------


def test_thirty_odd_degrees():
    start, out = applied(STUDY, "the rotation on the fourth one looks odd to me, can it be thirty odd degrees instead?")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == 30


def test_forty_ish_degrees():
    _, out = applied(STUDY, "rotate step four to forty-ish degrees")
    assert labels(out)[3].angle_deg == 40  # 'ish' was read as 'wish'


def test_three_ish_seconds():
    start, out = applied(STUDY, "step 3 should take 3ish seconds")
    assert changed(start, out) == {3} and durations(out)[2] == 3.0


def test_odd_without_a_unit_after_a_number_stays():
    assert spoken.spoken_numbers("swap the odd steps")[1] == ()
    assert spoken.spoken_numbers("one odd thing is step two")[1] == ()


# --- cause 7: comparatives a learner builds word by word ------------------------------------------


def test_more_long_is_longer():
    start, out = applied(STUDY, "make step two more long")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


def test_more_short_and_more_soft():
    start, out = applied(STUDY, "make step two more short please")
    assert changed(start, out) == {2} and durations(out)[1] < durations(start)[1]
    _, out = applied(VISION, "make it press more soft")
    assert trajectory(out).stiffness == "low"


def test_too_much_fast_is_too_fast():
    start, out = applied(POUR, "is too much fast the step 3, do him more slow")
    assert changed(start, out) == {3} and durations(out)[2] > durations(start)[2]


def test_more_before_a_comparison_and_too_much_before_a_noun_keep_their_words():
    assert spoken.learner_comparatives("make step 2 more slow than step 3")[1] == ()
    assert spoken.learner_comparatives("too much pressure on step 3")[1] == ()


# --- cause 9: a fraction said as the adjective of its unit: "a quarter second" --------------------


def test_a_half_second_faster():
    start, out = applied(VISION, "step five a half second faster")
    assert changed(start, out) == {5} and durations(out)[4] == 1.3  # x0.667


def test_should_take_a_quarter_second():
    start, out = applied(VISION, "step five should take a quarter second")
    assert changed(start, out) == {5} and durations(out)[4] == 0.25  # 1.35 s


def test_a_half_second_with_a_hyphen():
    start, out = applied(VISION, "make step 2 a half-second longer")
    assert changed(start, out) == {2} and durations(out)[1] == 2.7


def test_one_and_a_half_seconds_and_a_quarter_of_a_second_keep_their_reading():
    assert spoken.spoken_numbers("step 2 one and a half seconds")[1] == ()
    assert spoken.spoken_numbers("give step one a quarter of a second more")[1] == ()
    start, out = applied(VISION, "step 2 one and a half seconds")
    assert changed(start, out) == {2} and durations(out)[1] == 1.5


# --- cause 10: a short function word run into the next word: "thecenter" --------------------------


def test_the_run_into_a_point():
    start, out = applied(VISION, "move step 2 to thecenter")
    assert changed(start, out) == {2} and labels(out)[1].ip == "center"


def test_to_the_run_together():
    start, out = applied(VISION, "move step 2 tothe center")
    assert changed(start, out) == {2} and labels(out)[1].ip == "center"


def test_more_run_into_an_adverb():
    start, out = applied(STUDY, "make step 2 moreslowly")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


def test_an_english_word_that_splits_stays():
    vocab = spelling.vocabulary(())
    assert spelling.correct("put it atop the tray", vocab)[1] == ()  # "a top"
    assert spelling.correct("go onto the tray", vocab)[1] == ()  # "on to"


# --- cause 8: wishes about two steps said in one breath -------------------------------------------


def test_two_durations_run_on():
    start, out = applied(STUDY, "step 2 three seconds step 3 four seconds")
    assert changed(start, out) == {2, 3} and durations(out)[1:3] == [3.0, 4.0]  # it asked


def test_two_angles_run_on_in_words():
    start, out = applied(STUDY, "step two sixty degrees step three thirty degrees")
    assert changed(start, out) == {2, 3} and [x.angle_deg for x in labels(out)[1:3]] == [60, 30]


def test_a_run_on_with_hesitations():
    start, out = applied(STUDY, "um step two like three seconds uh step three four seconds")
    assert changed(start, out) == {2, 3} and durations(out)[1:3] == [3.0, 4.0]


def test_a_comparative_then_a_height_run_on():
    start, out = applied(VISION, "step two slower uh step four touching")
    assert durations(out)[1] > durations(start)[1] and labels(out)[3].vertical == "touching"


def test_a_step_after_a_preposition_or_with_nothing_said_keeps_its_words():
    assert spoken.run_on_steps("move step 2 after step 3")[1] == ()
    assert spoken.run_on_steps("step 2 three seconds step 3 too")[1] == ()
    assert spoken.run_on_steps("slow down by 2 seconds steps 3 and 4")[1] == ()
    assert spoken.run_on_steps("make step 2 three seconds longer than step 3")[1] == ()


# --- cause 11: "sec and" between a determiner and a step noun is "second" ---------------------------


def test_the_sec_and_one():
    start, out = applied(STUDY, "make the sec and one faster")
    assert changed(start, out) == {2}  # every step was made faster


def test_the_sec_and_step():
    start, out = applied(STUDY, "make the sec and step slower")
    assert changed(start, out) == {2} and durations(out)[1] > durations(start)[1]


def test_the_sec_and_tilt():
    start, out = applied(POUR, "so the sec and tilt should tilt further")
    assert changed(start, out) == {3} and labels(out)[2].angle_deg < labels(start)[2].angle_deg


def test_a_sec_and_a_step_keep_their_words():
    assert spoken.sec_and_second("step 2 should take a sec and step 3 two secs")[1] == ()
    assert spoken.sec_and_second("give it a sec and then step 3")[1] == ()


# --- cause 12: "half again as long": 1.5 times ----------------------------------------------------


def test_half_again_as_long():
    start, out = applied(STUDY, "step three half again as long")
    assert changed(start, out) == {3} and durations(out)[2] == 3.0  # a repetition of step 3


def test_half_as_long_again():
    start, out = applied(STUDY, "make step 4 half as long again")
    assert changed(start, out) == {4} and durations(out)[3] == 3.0


def test_half_again_as_slow_on_a_step():
    start, out = applied(VISION, "can step one be half again as slow")
    assert changed(start, out) == {1} and durations(out)[0] == 3.0


def test_half_as_long_is_half():
    assert spoken.spoken_numbers("step 2 half as long")[1] == ()
    start, out = applied(STUDY, "step 2 half as long")
    assert changed(start, out) == {2} and durations(out)[1] == 0.75


# --- cause 13: a decimal written with a comma before its unit -------------------------------------


def test_a_decimal_comma_in_seconds():
    start, out = applied(STUDY, "step 2 2,5 seconds")
    assert changed(start, out) == {2} and durations(out)[1] == 2.5  # 5 s


def test_a_decimal_comma_glued_to_its_unit():
    start, out = applied(POUR, "stp3 1,5s pls")
    assert changed(start, out) == {3} and durations(out)[2] == 1.5


def test_a_decimal_comma_in_a_sentence():
    start, out = applied(VISION, "the last step should take 3,5 sec")
    assert changed(start, out) == {5} and durations(out)[4] == 3.5


def test_a_comma_after_a_step_noun_lists_steps():
    assert spoken.spoken_numbers("steps 2,5 slower")[1] == ()
    start, out = applied(STUDY, "steps 2,5 slower")
    assert changed(start, out) == {2, 5}
    assert spoken.spoken_numbers("step 2,5 s")[1] == ()


def test_nr_is_number():
    start, out = applied(STUDY, "step nr 3 slower")
    assert changed(start, out) == {3}


# --- cause 14: a count's homophone before "times" or between "the last" and a plural step noun ------


def _cycles(tree: BehaviorTree) -> int:
    """The runs of the plan's Repeat nodes (1 without one)."""
    out = 1
    for _, node in tree.walk():
        if isinstance(node, Repeat):
            out *= node.num_cycles
    return out


def test_for_times_is_four_times():
    start, out = applied(VISION, "do the whole wipe for times")
    assert _cycles(start) == 1 and _cycles(out) == 4  # a contact edit with no repetition


def test_repeat_it_for_times():
    _, out = applied(POUR, "um repeat it for times")
    assert _cycles(out) == 4


def test_the_last_to_steps():
    start, out = applied(POUR, "the last to steps slower")
    assert changed(start, out) == {3, 4}  # it asked


def test_the_first_too_steps():
    start, out = applied(STUDY, "um the first too steps a bit faster")
    assert changed(start, out) == {1, 2}
    assert all(a < b for a, b in zip(durations(out)[:2], durations(start)[:2], strict=True))


def test_the_last_for_steps():
    start, out = applied(STUDY, "so the last for steps should go faster")
    assert changed(start, out) == {2, 3, 4, 5}


def test_for_the_times_and_the_last_step_to_keep_their_words():
    assert spoken.unit_homophones("thanks for the times you helped")[1] == ()
    assert spoken.unit_homophones("the last step to the center")[1] == ()


# --- found by batch 3 (measured once, then its silently wrong cases studied) ----------------------


def test_a_plus_sign_is_a_change_by_it():
    start, out = applied(STUDY, "rot s3 +15")
    assert changed(start, out) == {3} and labels(out)[2].angle_deg == -30  # set to 15°


def test_a_plus_sign_on_a_duration():
    start, out = applied(STUDY, "step 3 +2s")
    assert changed(start, out) == {3} and durations(out)[2] == 4.0


def test_a_plus_sign_on_an_angle_in_degrees():
    start, out = applied(STUDY, "turn step 4 +10 deg please")
    assert changed(start, out) == {4} and labels(out)[3].angle_deg == 55


def test_by_plus_keeps_its_words():
    assert spoken.typed_shorthand("rotate step 3 by +15")[1] == ()


def test_a_touch_after_a_verb_of_being_is_a_degree():
    start, out = applied(POUR, "the last move is a touch rushed")
    assert changed(start, out) == {4} and labels(out) == labels(start)  # it touched the glass


def test_a_touch_after_feels_and_looks():
    start, out = applied(STUDY, "step two feels a touch hurried")
    assert changed(start, out) == {2} and labels(out) == labels(start)
    start, out = applied(VISION, "honestly step 5 looks a touch slow")
    assert changed(start, out) == {5} and durations(out)[4] < durations(start)[4]


def test_a_touch_as_a_contact_keeps_its_reading():
    start, out = applied(VISION, "step 4 should be a touch")
    assert labels(out)[3].vertical == "touching" and labels(start)[3].vertical == "above"


def test_a_comparative_then_its_amount():
    start, out = applied(STUDY, "make the first step more long one second")
    assert changed(start, out) == {1} and durations(out)[0] == 3.0  # set 1 s


def test_slower_then_seconds():
    start, out = applied(STUDY, "step 1 slower 2 seconds")
    assert changed(start, out) == {1} and durations(out)[0] == 4.0


def test_shorter_then_a_sec_and_a_half():
    start, out = applied(STUDY, "step 3 shorter a second and a half")
    assert changed(start, out) == {3} and durations(out)[2] == 0.5


def test_a_comparative_then_than_or_a_comma_keeps_its_words():
    assert spoken.learner_comparatives("step 1 faster than 2 seconds")[1] == ()
    assert spoken.learner_comparatives("make step 2 faster, 1 second")[1] == ()


def test_a_unit_and_half():
    start, out = applied(STUDY, "for the step five you make it two second and half")
    assert changed(start, out) == {5} and durations(out)[4] == 2.5  # 2 s
    assert spoken.spoken_numbers("step 5 two seconds and half the speed")[1] == ()
