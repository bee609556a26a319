"""Round 3 of the paraphrase suite, pouring (eval/paraphrase/round3/): the source and its two halves
load with the suite's loader, hold 10 new cases per category, the halves are the documented split of
the source, and no request repeats one of rounds 1 or 2."""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

from paraphrase_rounds import named_ips, normalised, read_source, seeded_split
from replan.catalog import Catalog
from replan.eval import Category, load_paraphrase
from replan.eval.paraphrase import ParaphraseSuite, load_eval_file
from replan.examples import example

PARAPHRASE = Path(__file__).resolve().parents[1] / "eval" / "paraphrase"
ROUND3 = PARAPHRASE / "round3"
SEED = 20261218  # the seed README.md states
TASK, PREFIX, REFERENCE = "pouring", "pour", "glass"
HALF_NAMES = ("dev", "heldout")


SOURCE = read_source(ROUND3 / f"all-{TASK}.yaml")
HALVES = {h: load_paraphrase(ROUND3 / h / f"{TASK}.yaml") for h in HALF_NAMES}


def test_source_has_ten_cases_per_category_with_round3_ids() -> None:
    assert (SOURCE.task, SOURCE.seed, SOURCE.round) == (TASK, SEED, 3)
    counts = Counter(c.category for c in SOURCE.cases)
    assert {cat: counts[cat] for cat in Category} == {cat: 10 for cat in Category}
    for c in SOURCE.cases:
        assert re.fullmatch(rf"{PREFIX}-r3-{c.category.value.replace('_', '-')}-\d\d", c.id), c.id
    assert len({normalised(c.text) for c in SOURCE.cases}) == len(SOURCE.cases)


def test_no_request_repeats_rounds_1_or_2() -> None:
    earlier = [PARAPHRASE / h / f"{TASK}.yaml" for h in HALF_NAMES]
    earlier += [PARAPHRASE / "round2" / h / f"{TASK}.yaml" for h in HALF_NAMES]
    seen = {normalised(text) for path in earlier for c in load_paraphrase(path).cases for text in (c.text, *c.before)}
    assert len(seen) > 200  # both earlier rounds were read
    repeats = sorted(c.id for c in SOURCE.cases if normalised(c.text) in seen)
    assert not repeats


def test_halves_are_the_seeded_split_of_the_source() -> None:
    want = {h: set(ids) for h, ids in seeded_split(SOURCE.cases, SEED).items()}
    by_id = {c.id: c for c in SOURCE.cases}
    for half, suite in HALVES.items():
        assert (suite.task, suite.half, suite.seed, suite.round) == (TASK, half, SEED, 3)
        assert suite.name == f"{TASK}-r3-{half}"
        assert {c.id for c in suite.cases} == want[half]
        assert all(c == by_id[c.id] for c in suite.cases)
        assert Counter(c.category for c in suite.cases) == {cat: 5 for cat in Category}
    assert not {c.id for c in HALVES["dev"].cases} & {c.id for c in HALVES["heldout"].cases}


def test_replan_eval_reads_both_halves_as_paraphrase_files() -> None:
    for half in HALF_NAMES:
        assert isinstance(load_eval_file(ROUND3 / half / f"{TASK}.yaml"), ParaphraseSuite)


def test_expectations_fit_the_category_and_the_plans() -> None:
    catalog = Catalog.builtin()
    ips = set(catalog.get(REFERENCE).interaction_points)
    for c in SOURCE.cases:
        assert example(c.start, catalog).sem.trajectories()[0][1].reference == REFERENCE, c.id
        if c.category is Category.VAGUE:
            assert c.expect.must == "ask", c.id
        if c.category is Category.OUT_OF_SCOPE:
            assert c.expect.must == "refuse", c.id
        if c.category is Category.RELATIVE:
            assert c.expect.must is None, c.id  # a reference that can be resolved is applied
        assert c.note, c.id
        assert set(named_ips(c)) <= ips, (c.id, named_ips(c))
