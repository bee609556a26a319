"""Round 6 of the paraphrase suite, pouring (eval/paraphrase/round6/): the source and its two halves
load with the suite's loader, hold 10 new cases per category, the halves are the documented split of
the source, no request repeats one of rounds 1 to 5, vague requests must ask and out-of-scope ones
must refuse, and the hand-built reference answers pass their checks in the twin while the unchanged
start plans fail them."""

from __future__ import annotations

from paraphrase_rounds import (
    Round,
    check_eval_reads_halves,
    check_expectations,
    check_halves,
    check_no_repeat,
    check_reference_answers,
    check_source_ids,
)

ROUND = Round(6, "pouring", seed=20261221)  # the seed README.md states


def test_source_has_ten_cases_per_category_with_round6_ids() -> None:
    check_source_ids(ROUND)


def test_no_request_repeats_rounds_1_to_5() -> None:
    check_no_repeat(ROUND, min_seen=1300)


def test_halves_are_the_seeded_split_of_the_source() -> None:
    check_halves(ROUND)


def test_replan_eval_reads_both_halves_as_paraphrase_files() -> None:
    check_eval_reads_halves(ROUND)


def test_expectations_fit_the_category_and_the_plans() -> None:
    check_expectations(ROUND)


def test_hand_built_reference_answers_pass_in_the_twin_and_the_unchanged_starts_fail() -> None:
    check_reference_answers(ROUND)
