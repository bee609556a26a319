"""Round 6 of the paraphrase suite, pouring (eval/paraphrase/round6/): the source and its two halves
load with the suite's loader, hold 10 new cases per category, the halves are the documented split of
the source, no request repeats one of rounds 1 to 5, vague requests must ask and out-of-scope ones
must refuse, and the hand-built reference answers pass their checks in the twin while the unchanged
start plans fail them."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import pytest

from paraphrase_rounds import (
    assert_fits_its_category,
    load_script,
    named_ips,
    normalised,
    read_source,
    seeded_split,
    speech_is_unpunctuated,
)
from replan.catalog import Catalog
from replan.eval import Category, load_paraphrase
from replan.eval.paraphrase import ParaphraseSuite, load_eval_file
from replan.examples import example

PARAPHRASE = Path(__file__).resolve().parents[1] / "eval" / "paraphrase"
ROUND6 = PARAPHRASE / "round6"
SEED = 20261221  # the seed README.md states
TASK, PREFIX, REFERENCE = "pouring", "pour", "glass"
HALF_NAMES = ("dev", "heldout")
EARLIER = (PARAPHRASE, *(PARAPHRASE / f"round{n}" for n in range(2, 6)))  # rounds 1 to 5


SOURCE = read_source(ROUND6 / f"all-{TASK}.yaml")
HALVES = {h: load_paraphrase(ROUND6 / h / f"{TASK}.yaml") for h in HALF_NAMES}


def test_source_has_ten_cases_per_category_with_round6_ids() -> None:
    assert (SOURCE.task, SOURCE.seed, SOURCE.round) == (TASK, SEED, 6)
    counts = Counter(c.category for c in SOURCE.cases)
    assert {cat: counts[cat] for cat in Category} == {cat: 10 for cat in Category}
    for c in SOURCE.cases:
        assert re.fullmatch(rf"{PREFIX}-r6-{c.category.value.replace('_', '-')}-\d\d", c.id), c.id
    assert len({normalised(c.text) for c in SOURCE.cases}) == len(SOURCE.cases)


def test_no_request_repeats_rounds_1_to_5() -> None:
    earlier = [base / h / f"{task}.yaml" for base in EARLIER for h in HALF_NAMES for task in ("cleaning", "pouring")]
    seen = {normalised(text) for path in earlier for c in load_paraphrase(path).cases for text in (c.text, *c.before)}
    assert len(seen) > 1300  # all five earlier rounds of both tasks were read (260 requests each)
    repeats = sorted(c.id for c in SOURCE.cases if normalised(c.text) in seen)
    assert not repeats


def test_halves_are_the_seeded_split_of_the_source() -> None:
    want = {h: set(ids) for h, ids in seeded_split(SOURCE.cases, SEED).items()}
    by_id = {c.id: c for c in SOURCE.cases}
    for half, suite in HALVES.items():
        assert (suite.task, suite.half, suite.seed, suite.round) == (TASK, half, SEED, 6)
        assert suite.name == f"{TASK}-r6-{half}"
        assert {c.id for c in suite.cases} == want[half]
        assert all(c == by_id[c.id] for c in suite.cases)
        assert Counter(c.category for c in suite.cases) == {cat: 5 for cat in Category}
    assert not {c.id for c in HALVES["dev"].cases} & {c.id for c in HALVES["heldout"].cases}


def test_replan_eval_reads_both_halves_as_paraphrase_files() -> None:
    for half in HALF_NAMES:
        assert isinstance(load_eval_file(ROUND6 / half / f"{TASK}.yaml"), ParaphraseSuite)


def test_expectations_fit_the_category_and_the_plans() -> None:
    catalog = Catalog.builtin()
    ips = set(catalog.get(REFERENCE).interaction_points)
    for c in SOURCE.cases:
        assert example(c.start, catalog).sem.trajectories()[0][1].reference == REFERENCE, c.id
        assert_fits_its_category(c)
        assert c.note, c.id
        assert set(named_ips(c)) <= ips, (c.id, named_ips(c))
    assert speech_is_unpunctuated(SOURCE.cases)


def test_hand_built_reference_answers_pass_in_the_twin_and_the_unchanged_starts_fail() -> None:
    pytest.importorskip("mujoco")
    module = load_script(ROUND6 / "answers_pouring.py")
    assert module.problems() == []
    assert len(module.ANSWERS) == sum(1 for c in SOURCE.cases if c.expect.must is None)
