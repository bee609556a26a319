"""Round 5 of the paraphrase suite, cleaning (eval/paraphrase/round5/): the source and its two halves
load with the loader ``replan eval`` uses, hold 10 new cases per category (none a request of rounds 1
to 4), the halves are the documented seeded split of the source (and the split script reproduces
them byte for byte), and the expectations fit their categories and the catalog."""

from __future__ import annotations

from pathlib import Path

from paraphrase_rounds import (
    Round,
    check_expectations,
    check_halves,
    check_no_repeat,
    check_reference_answers,
    check_source_ids,
    check_split_script,
)

ROUND = Round(5, "cleaning", seed=20261220)  # the seed README.md states


def test_source_has_ten_cases_per_category_with_round_5_ids() -> None:
    check_source_ids(ROUND)


def test_no_request_repeats_an_earlier_round_or_another_case() -> None:
    check_no_repeat(ROUND, min_seen=1000)


def test_halves_are_the_seeded_split_of_the_source() -> None:
    check_halves(ROUND)


def test_split_script_reproduces_the_committed_halves(tmp_path: Path) -> None:
    check_split_script(ROUND, tmp_path)


def test_expectations_fit_the_category_and_the_catalog() -> None:
    check_expectations(ROUND, starts={"cleaning-user-study", "cleaning-vision"}, min_per_start=40, min_before=8)


def test_hand_built_reference_answers_pass_and_the_unchanged_starts_fail() -> None:
    check_reference_answers(ROUND)
