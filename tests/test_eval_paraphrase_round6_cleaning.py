"""Round 6 of the paraphrase suite, cleaning (eval/paraphrase/round6/): the source and its two halves
load with the loader ``replan eval`` uses, hold 10 new cases per category (none a request of rounds 1
to 5), the halves are the documented seeded split of the source (and the split script reproduces
them byte for byte), and the expectations fit their categories and the catalog."""

from __future__ import annotations

import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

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

ROOT = Path(__file__).resolve().parents[1]
PARAPHRASE = ROOT / "eval" / "paraphrase"
ROUND6 = PARAPHRASE / "round6"
SEED = 20261221  # the seed README.md states
HALVES = ("dev", "heldout")

SOURCE = read_source(ROUND6 / "all-cleaning.yaml")


def test_source_has_ten_cases_per_category_with_round_6_ids() -> None:
    assert (SOURCE.task, SOURCE.seed, SOURCE.round) == ("cleaning", SEED, 6)
    counts = Counter(c.category for c in SOURCE.cases)
    assert {cat: counts[cat] for cat in Category} == {cat: 10 for cat in Category}
    for cat in Category:
        ids = [c.id for c in SOURCE.cases if c.category is cat]
        assert ids == [f"clean-r6-{cat.value.replace('_', '-')}-{k:02d}" for k in range(1, 11)]


def test_no_request_repeats_an_earlier_round_or_another_case() -> None:
    earlier = [p for p in PARAPHRASE.rglob("*.yaml") if ROUND6 not in p.parents and "all-" not in p.name]
    assert len(earlier) >= 20  # rounds 1 to 5, both tasks, both halves
    assert {PARAPHRASE / r / h / f"{t}.yaml" for r in ("round2", "round3", "round4", "round5") for h in HALVES
            for t in ("cleaning", "pouring")} <= set(earlier)
    seen = {normalised(c.text) for p in earlier for c in load_paraphrase(p).cases}
    assert len(seen) > 1250
    texts = [normalised(c.text) for c in SOURCE.cases]
    assert len(set(texts)) == len(texts)
    assert not set(texts) & seen


def test_halves_are_the_seeded_split_of_the_source() -> None:
    want = seeded_split(SOURCE.cases, SEED)
    by_id = {c.id: c for c in SOURCE.cases}
    for half in HALVES:
        suite = load_eval_file(ROUND6 / half / "cleaning.yaml")  # what `replan eval` reads
        assert isinstance(suite, ParaphraseSuite)
        assert (suite.task, suite.half, suite.seed, suite.round, suite.name) == (
            "cleaning", half, SEED, 6, f"cleaning-r6-{half}")
        assert [c.id for c in suite.cases] == want[half]
        assert all(c == by_id[c.id] for c in suite.cases)
        assert Counter(c.category for c in suite.cases) == {cat: 5 for cat in Category}
    assert set(want["dev"]).isdisjoint(want["heldout"])
    assert len(want["dev"]) + len(want["heldout"]) == 130


def test_split_script_reproduces_the_committed_halves(tmp_path: Path) -> None:
    # a copy of the script and the source, as deep as in the repo (it prints paths three folders up)
    nested = tmp_path / "eval" / "paraphrase" / "round6"
    nested.mkdir(parents=True)
    for name in ("split_cleaning.py", "all-cleaning.yaml"):
        shutil.copy(ROUND6 / name, nested / name)
    run = subprocess.run([sys.executable, str(nested / "split_cleaning.py")], capture_output=True, text=True,
                         env={"PYTHONPATH": str(ROOT / "src"), "PATH": ""}, check=False)
    assert run.returncode == 0, run.stderr
    for half in HALVES:
        assert (nested / half / "cleaning.yaml").read_bytes() == (ROUND6 / half / "cleaning.yaml").read_bytes()


def test_expectations_fit_the_category_and_the_catalog() -> None:
    catalog = Catalog.builtin()
    ips = set(catalog.get("tray").interaction_points)
    starts = Counter(c.start for c in SOURCE.cases)
    assert set(starts) == {"cleaning-user-study", "cleaning-vision"}
    assert min(starts.values()) >= 40
    assert sum(1 for c in SOURCE.cases if c.before) >= 8
    for c in SOURCE.cases:
        assert example(c.start, catalog).sem.trajectories()[0][1].reference == "tray", c.id
        assert c.note, c.id
        assert_fits_its_category(c)
        assert set(named_ips(c)) <= ips, (c.id, named_ips(c))
    assert speech_is_unpunctuated(SOURCE.cases)


def test_hand_built_reference_answers_pass_and_the_unchanged_starts_fail() -> None:
    module = load_script(ROUND6 / "answers_cleaning.py")
    assert module.problems() == []
    assert len(module.ANSWERS) == sum(1 for c in SOURCE.cases if c.expect.must is None)
    assert set(module.ALTERNATIVES) <= set(module.ANSWERS)
