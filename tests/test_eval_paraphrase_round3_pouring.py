"""Round 3 of the paraphrase suite, pouring (eval/paraphrase/round3/): the source and its two halves
load with the suite's loader, hold 10 new cases per category, the halves are the documented split of
the source, and no request repeats one of rounds 1 or 2."""

from __future__ import annotations

from paraphrase_rounds import (
    Round,
    check_eval_reads_halves,
    check_expectations,
    check_halves,
    check_no_repeat,
    check_source_ids,
)
from replan.eval import Category

ROUND = Round(3, "pouring", seed=20261218)  # the seed README.md states


def test_source_has_ten_cases_per_category_with_round3_ids() -> None:
    check_source_ids(ROUND)


def test_no_request_repeats_rounds_1_or_2() -> None:
    check_no_repeat(ROUND, min_seen=400)


def test_halves_are_the_seeded_split_of_the_source() -> None:
    check_halves(ROUND)


def test_replan_eval_reads_both_halves_as_paraphrase_files() -> None:
    check_eval_reads_halves(ROUND)


def test_expectations_fit_the_category_and_the_plans() -> None:
    check_expectations(ROUND, fits_its_category=False)
    for c in ROUND.source.cases:  # round 3 states its categories' expectations so (no speech rule yet)
        if c.category is Category.VAGUE:
            assert c.expect.must == "ask", c.id
        if c.category is Category.OUT_OF_SCOPE:
            assert c.expect.must == "refuse", c.id
        if c.category is Category.RELATIVE:
            assert c.expect.must is None, c.id  # a reference that can be resolved is applied
