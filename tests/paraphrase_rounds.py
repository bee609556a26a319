"""What the tests of each paraphrase round (tests/test_eval_paraphrase_round*_*.py) share: the
source file read as a suite, normalised text for finding repeats, the documented seeded split
computed here independently of the split scripts, and a round's script loaded as a module."""

from __future__ import annotations

import importlib.util
import random
import re
from pathlib import Path
from types import ModuleType

import yaml

from replan.eval import Category
from replan.eval.paraphrase import ParaphraseCase, ParaphraseSuite, parse_paraphrase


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
