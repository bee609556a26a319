"""Round 2 of the paraphrase suite, both tasks (eval/paraphrase/round2/): the source and its two halves
load, hold 10 new cases per category, and the halves are the documented split of the source."""

from __future__ import annotations

from collections import Counter

import pytest

from paraphrase_rounds import TASKS, Round, earlier_halves, named_ips, seeded_split
from replan.catalog import Catalog
from replan.eval import Category, load_paraphrase
from replan.examples import example

SEED = 20261217  # the seed README.md states
ROUNDS = {t: Round(2, t, SEED) for t in TASKS}
task = pytest.mark.parametrize("name", sorted(TASKS))


@task
def test_source_has_ten_new_cases_per_category(name: str) -> None:
    rnd = ROUNDS[name]
    counts = Counter(c.category for c in rnd.source.cases)
    assert {cat: counts[cat] for cat in Category} == {cat: 10 for cat in Category}
    for c in rnd.source.cases:
        assert c.id.startswith(f"{rnd.prefix}-r2-{c.category.value.replace('_', '-')}-"), c.id
    round1 = {c.text.lower() for path in earlier_halves((1,), (name,)) for c in load_paraphrase(path).cases}
    assert not {c.text.lower() for c in rnd.source.cases} & round1


@task
def test_halves_are_the_seeded_split_of_the_source(name: str) -> None:
    rnd = ROUNDS[name]
    want = {h: set(ids) for h, ids in seeded_split(rnd.source.cases, SEED).items()}
    by_id = {c.id: c for c in rnd.source.cases}
    for half, suite in rnd.halves.items():
        assert (suite.task, suite.half, suite.seed) == (name, half, SEED)
        assert {c.id for c in suite.cases} == want[half]
        assert all(c == by_id[c.id] for c in suite.cases)
        assert Counter(c.category for c in suite.cases) == {cat: 5 for cat in Category}
    assert not {c.text for c in rnd.halves["dev"].cases} & {c.text for c in rnd.halves["heldout"].cases}


@task
def test_expectations_fit_the_category_and_the_reference_object(name: str) -> None:
    rnd = ROUNDS[name]
    catalog = Catalog.builtin()
    ips = set(catalog.get(rnd.reference).interaction_points)
    for c in rnd.source.cases:
        assert example(c.start, catalog).sem.trajectories()[0][1].reference == rnd.reference, c.id
        if c.category is Category.VAGUE:
            assert c.expect.must == "ask", c.id
        if c.category is Category.OUT_OF_SCOPE:
            assert c.expect.must == "refuse", c.id
        assert c.note, c.id
        assert all(ip in ips for ip in named_ips(c)), (c.id, named_ips(c))
