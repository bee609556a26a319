"""What the tests of each paraphrase round (tests/test_eval_paraphrase_round*_*.py) share: the
source file read as a suite, normalised text for finding repeats, the documented seeded split
computed here independently of the split scripts, a round's script loaded as a module, and the
checks every round makes of its files (``check_*``: each round's test file states only its round,
seed and counts, and calls them)."""

from __future__ import annotations

import importlib.util
import random
import re
import shutil
import subprocess
import sys
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from types import ModuleType
from typing import Literal

import pytest
import yaml

from replan.catalog import Catalog
from replan.eval import Category, load_paraphrase
from replan.eval.paraphrase import ParaphraseCase, ParaphraseSuite, load_eval_file, parse_paraphrase
from replan.examples import example

ROOT = Path(__file__).resolve().parents[1]
PARAPHRASE = ROOT / "eval" / "paraphrase"
HALF_NAMES = ("dev", "heldout")
Task = Literal["cleaning", "pouring"]
TASKS: dict[Task, tuple[str, str]] = {"cleaning": ("clean", "tray"), "pouring": ("pour", "glass")}
"""task -> (id prefix, the reference object of its start plans)"""


def read_source(path: Path) -> ParaphraseSuite:
    """A round's source (``all-<task>.yaml``) of both halves; it may say ``half: dev`` or nothing,
    because the loader requires a half."""
    return parse_paraphrase({"half": "dev", **yaml.safe_load(path.read_text(encoding="utf-8"))}, path)


def normalised(text: str) -> str:
    """Lower case, punctuation dropped, whitespace collapsed: 'Pour less!' == 'pour  less'."""
    return " ".join(re.sub(r"[^a-z0-9]+", " ", text.lower()).split())


def seeded_split(cases: tuple[ParaphraseCase, ...] | list[ParaphraseCase], seed: int,
                 per_half: int = 5) -> dict[str, list[str]]:
    """The ids of each half as the round's README states the split: each category's cases (source
    order, categories in the order of Category) shuffled with one ``random.Random(seed)``, the first
    ``per_half`` to dev; each category's ids sorted within its half."""
    rng = random.Random(seed)
    want: dict[str, list[str]] = {"dev": [], "heldout": []}
    for cat in Category:
        ids = [c.id for c in cases if c.category is cat]
        rng.shuffle(ids)
        want["dev"] += sorted(ids[:per_half])
        want["heldout"] += sorted(ids[per_half:])
    return want


def load_script(path: Path) -> ModuleType:
    """A round's script (``answers_<task>.py``) as a module, without running its main."""
    spec = importlib.util.spec_from_file_location(f"{path.parent.name}_{path.stem}", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def named_ips(case: ParaphraseCase) -> list[str]:
    """The interaction points a case's checks name (``tp``/``tps`` and ``ips`` checks, alternatives included)."""
    out: list[str] = []
    for check in (*case.expect.checks, *(x for alt in case.expect.one_of for x in alt)):
        spec = check.spec
        named = ([spec.ip] if check.name in ("tp", "tps") else
                 [*(spec.eq or ()), *spec.contains, *spec.excludes] if check.name == "ips" else [])
        out.extend(ip for ip in named if ip is not None)
    return out


def assert_fits_its_category(case: ParaphraseCase) -> None:
    """Vague requests must ask, out-of-scope ones must refuse (neither also accepting something else),
    and every other request can be applied."""
    if case.category is Category.VAGUE:
        assert (case.expect.must, case.expect.may) == ("ask", ()), case.id
    elif case.category is Category.OUT_OF_SCOPE:
        assert (case.expect.must, case.expect.may) == ("refuse", ()), case.id
    else:
        assert case.expect.must is None, case.id


def speech_is_unpunctuated(cases: tuple[ParaphraseCase, ...] | list[ParaphraseCase]) -> bool:
    """Speech transcripts are lower case, without punctuation."""
    speech = [c.text for c in cases if c.category is Category.SPEECH]
    return all(t == t.lower() and not re.search(r"[.,;:!?]", t) for t in speech)


@dataclass(frozen=True)
class Round:
    """One task of one paraphrase round: its folder ``eval/paraphrase/round<number>/`` and the seed
    its README states."""

    number: int
    task: Task
    seed: int

    @property
    def folder(self) -> Path:
        return PARAPHRASE / f"round{self.number}"

    @property
    def prefix(self) -> str:
        return TASKS[self.task][0]

    @property
    def reference(self) -> str:
        return TASKS[self.task][1]

    @cached_property
    def source(self) -> ParaphraseSuite:
        return read_source(self.folder / f"all-{self.task}.yaml")

    @cached_property
    def halves(self) -> dict[str, ParaphraseSuite]:
        return {h: load_paraphrase(self.folder / h / f"{self.task}.yaml") for h in HALF_NAMES}


def earlier_halves(rounds: Iterable[int], tasks: Iterable[str] = tuple(TASKS)) -> list[Path]:
    """The half files of earlier rounds, of both tasks unless told (round 1 lives in
    ``eval/paraphrase/{dev,heldout}/``)."""
    bases = [PARAPHRASE if n == 1 else PARAPHRASE / f"round{n}" for n in rounds]
    return [base / h / f"{task}.yaml" for base in bases for h in HALF_NAMES for task in tasks]


def check_source_ids(rnd: Round) -> None:
    """The source states its task, seed and round, holds ids ``<prefix>-r<N>-<category>-01`` to
    ``-10`` for each category, in order, and no two of its requests are the same."""
    source = rnd.source
    assert (source.task, source.seed, source.round) == (rnd.task, rnd.seed, rnd.number)
    counts = Counter(c.category for c in source.cases)
    assert {cat: counts[cat] for cat in Category} == {cat: 10 for cat in Category}
    for cat in Category:
        ids = [c.id for c in source.cases if c.category is cat]
        assert ids == [f"{rnd.prefix}-r{rnd.number}-{cat.value.replace('_', '-')}-{k:02d}" for k in range(1, 11)]
    assert len({normalised(c.text) for c in source.cases}) == len(source.cases)


def check_no_repeat(rnd: Round, min_seen: int) -> None:
    """No request of the source repeats a request or a ``before`` of the earlier rounds (both tasks,
    both halves: more than ``min_seen`` texts, so all were read), a request of any other half file of
    the suite, or another request of the source."""
    earlier = earlier_halves(range(1, rnd.number))
    seen = {normalised(text) for path in earlier for c in load_paraphrase(path).cases for text in (c.text, *c.before)}
    assert len(seen) > min_seen
    others = [p for p in PARAPHRASE.rglob("*.yaml") if rnd.folder not in p.parents and "all-" not in p.name]
    assert set(earlier) <= set(others)
    seen |= {normalised(c.text) for p in others for c in load_paraphrase(p).cases}
    texts = [normalised(c.text) for c in rnd.source.cases]
    assert len(set(texts)) == len(texts)
    repeats = sorted(c.id for c in rnd.source.cases if normalised(c.text) in seen)
    assert not repeats


def check_halves(rnd: Round) -> None:
    """Each half, read as ``replan eval`` reads it, states its task, half, seed, round and name and
    holds the seeded split of the source in the documented order, 5 cases per category, the source's
    cases unchanged; no id is in both halves and together they hold all 130."""
    want = seeded_split(rnd.source.cases, rnd.seed)
    by_id = {c.id: c for c in rnd.source.cases}
    for half in HALF_NAMES:
        suite = load_eval_file(rnd.folder / half / f"{rnd.task}.yaml")  # what `replan eval` reads
        assert isinstance(suite, ParaphraseSuite)
        assert (suite.task, suite.half, suite.seed, suite.round, suite.name) == (
            rnd.task, half, rnd.seed, rnd.number, f"{rnd.task}-r{rnd.number}-{half}")
        assert [c.id for c in suite.cases] == want[half]
        assert all(c == by_id[c.id] for c in suite.cases)
        assert Counter(c.category for c in suite.cases) == {cat: 5 for cat in Category}
    assert not {c.id for c in rnd.halves["dev"].cases} & {c.id for c in rnd.halves["heldout"].cases}
    assert len(want["dev"]) + len(want["heldout"]) == 130


def check_eval_reads_halves(rnd: Round) -> None:
    """``replan eval``'s loader reads both halves as paraphrase files."""
    for half in HALF_NAMES:
        assert isinstance(load_eval_file(rnd.folder / half / f"{rnd.task}.yaml"), ParaphraseSuite)


def check_split_script(rnd: Round, tmp_path: Path) -> None:
    """The round's split script, run on a copy of itself and the source, writes the committed halves
    byte for byte."""
    # a copy of the script and the source, as deep as in the repo (it prints paths three folders up)
    nested = tmp_path / "eval" / "paraphrase" / rnd.folder.name
    nested.mkdir(parents=True)
    for name in (f"split_{rnd.task}.py", f"all-{rnd.task}.yaml"):
        shutil.copy(rnd.folder / name, nested / name)
    run = subprocess.run([sys.executable, str(nested / f"split_{rnd.task}.py")], capture_output=True, text=True,
                         env={"PYTHONPATH": str(ROOT / "src"), "PATH": ""}, check=False)
    assert run.returncode == 0, run.stderr
    for half in HALF_NAMES:
        name = f"{half}/{rnd.task}.yaml"
        assert (nested / name).read_bytes() == (rnd.folder / name).read_bytes()


def check_expectations(rnd: Round, starts: set[str] | None = None, min_per_start: int = 0, min_before: int = 0,
                       fits_its_category: bool = True) -> None:
    """Each case starts from a plan on the task's reference object, has a note and names only that
    object's interaction points; with ``fits_its_category`` its expectation fits its category and
    speech is unpunctuated (a round that checks categories its own way says False and does so). Where
    given: the start plans used (each at least ``min_per_start`` times), and at least ``min_before``
    cases with earlier requests."""
    catalog = Catalog.builtin()
    ips = set(catalog.get(rnd.reference).interaction_points)
    cases = rnd.source.cases
    if starts is not None:
        counts = Counter(c.start for c in cases)
        assert set(counts) == starts
        assert min(counts.values()) >= min_per_start
    assert sum(1 for c in cases if c.before) >= min_before
    for c in cases:
        assert example(c.start, catalog).sem.trajectories()[0][1].reference == rnd.reference, c.id
        assert c.note, c.id
        if fits_its_category:
            assert_fits_its_category(c)
        assert set(named_ips(c)) <= ips, (c.id, named_ips(c))
    if fits_its_category:
        assert speech_is_unpunctuated(cases)


def check_reference_answers(rnd: Round) -> None:
    """The round's hand-built answers (``answers_<task>.py``) pass their checks while the unchanged
    start plans fail them (``problems()`` is empty), one for each case that is applied, and its
    alternative answers (where it has them) answer cases it answers; pouring runs in the twin."""
    if rnd.task == "pouring":
        pytest.importorskip("mujoco")
    module = load_script(rnd.folder / f"answers_{rnd.task}.py")
    assert module.problems() == []
    assert len(module.ANSWERS) == sum(1 for c in rnd.source.cases if c.expect.must is None)
    assert set(getattr(module, "ALTERNATIVES", {})) <= set(module.ANSWERS)
