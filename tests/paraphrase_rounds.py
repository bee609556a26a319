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
