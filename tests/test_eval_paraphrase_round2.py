"""Round 2 of the paraphrase suite, both tasks (eval/paraphrase/round2/): the source and its two halves
load, hold 10 new cases per category, and the halves are the documented split of the source."""

from __future__ import annotations

import random
from collections import Counter
from pathlib import Path

import pytest
import yaml

from replan.catalog import Catalog
from replan.eval import Category, load_paraphrase
from replan.eval.paraphrase import ParaphraseSuite, parse_paraphrase
from replan.examples import example

PARAPHRASE = Path(__file__).resolve().parents[1] / "eval" / "paraphrase"
ROUND2 = PARAPHRASE / "round2"
SEED = 20261217  # the seed README.md states
TASKS = {"cleaning": ("clean", "tray"), "pouring": ("pour", "glass")}
"""task -> (id prefix, the reference object of its start plans)"""


def _source(name: str) -> ParaphraseSuite:
    """The source file of a task's round 2 (both halves; it names no half, or says dev only for the loader)."""
    path = ROUND2 / f"all-{name}.yaml"
    return parse_paraphrase({"half": "dev", **yaml.safe_load(path.read_text(encoding="utf-8"))}, path)


SOURCE = {t: _source(t) for t in TASKS}
HALVES = {t: {h: load_paraphrase(ROUND2 / h / f"{t}.yaml") for h in ("dev", "heldout")} for t in TASKS}
task = pytest.mark.parametrize("name", sorted(TASKS))


@task
def test_source_has_ten_new_cases_per_category(name: str) -> None:
    prefix = TASKS[name][0]
    counts = Counter(c.category for c in SOURCE[name].cases)
    assert {cat: counts[cat] for cat in Category} == {cat: 10 for cat in Category}
    for c in SOURCE[name].cases:
        assert c.id.startswith(f"{prefix}-r2-{c.category.value.replace('_', '-')}-"), c.id
    round1 = {c.text.lower() for h in ("dev", "heldout")
              for c in load_paraphrase(PARAPHRASE / h / f"{name}.yaml").cases}
    assert not {c.text.lower() for c in SOURCE[name].cases} & round1


@task
def test_halves_are_the_seeded_split_of_the_source(name: str) -> None:
    rng = random.Random(SEED)
    want: dict[str, set[str]] = {"dev": set(), "heldout": set()}
    for cat in Category:
        ids = [c.id for c in SOURCE[name].cases if c.category is cat]
        rng.shuffle(ids)
        want["dev"] |= set(ids[:5])
        want["heldout"] |= set(ids[5:])
    by_id = {c.id: c for c in SOURCE[name].cases}
    for half, suite in HALVES[name].items():
        assert (suite.task, suite.half, suite.seed) == (name, half, SEED)
        assert {c.id for c in suite.cases} == want[half]
        assert all(c == by_id[c.id] for c in suite.cases)
        assert Counter(c.category for c in suite.cases) == {cat: 5 for cat in Category}
    assert not {c.text for c in HALVES[name]["dev"].cases} & {c.text for c in HALVES[name]["heldout"].cases}


@task
def test_expectations_fit_the_category_and_the_reference_object(name: str) -> None:
    catalog = Catalog.builtin()
    reference = TASKS[name][1]
    ips = set(catalog.get(reference).interaction_points)
    for c in SOURCE[name].cases:
        assert example(c.start, catalog).sem.trajectories()[0][1].reference == reference, c.id
        if c.category is Category.VAGUE:
            assert c.expect.must == "ask", c.id
        if c.category is Category.OUT_OF_SCOPE:
            assert c.expect.must == "refuse", c.id
        assert c.note, c.id
        for check in (*c.expect.checks, *(x for alt in c.expect.one_of for x in alt)):
            spec = check.spec
            named = ([spec.ip] if check.name in ("tp", "tps") else
                     [*(spec.eq or ()), *spec.contains, *spec.excludes] if check.name == "ips" else [])
            assert all(ip in ips for ip in named if ip is not None), (c.id, named)
