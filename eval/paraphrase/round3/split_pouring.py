"""Split round 3 of the pouring paraphrase suite into its development and held-out halves.

Reads ``all-pouring.yaml`` (the single source, next to this script) and writes
``dev/pouring.yaml`` and ``heldout/pouring.yaml``: the cases of each category, in the order of
:class:`replan.eval.paraphrase.Category`, are shuffled with one ``random.Random(SEED)`` and the
first half of each goes to ``dev``. Both halves are checked with the suite's own loader.

Run from the repository root::

    PYTHONPATH=src python eval/paraphrase/round3/split_pouring.py
"""

from __future__ import annotations

import random
import sys
from pathlib import Path
from typing import Any

import yaml

from replan.eval.paraphrase import Category, ParaphraseCase, load_paraphrase

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "all-pouring.yaml"
TASK = "pouring"
SEED = 20261218
PER_CATEGORY = 10

HEADER = """\
# replan paraphrase suite, round 3: pouring from a jug into a glass ({half} half).
# Written by eval/paraphrase/round3/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# {role}
# Split: the cases of each category were shuffled with random.Random({seed}) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
"""
ROLES = {
    "dev": "Development half: free to read and to tune the interpreter on.",
    "heldout": "Held-out half: do not read it while building or tuning an interpreter; run it once, at the end.",
}


def split(cases: list[dict[str, Any]], seed: int = SEED) -> dict[str, list[dict[str, Any]]]:
    """The two halves: per category (in Category order) a shuffle with one generator, first half to dev."""
    rng = random.Random(seed)
    halves: dict[str, list[dict[str, Any]]] = {"dev": [], "heldout": []}
    for category in Category:
        group = [c for c in cases if c["category"] == category.value]
        if len(group) != PER_CATEGORY:
            raise SystemExit(f"{SOURCE.name}: {len(group)} cases of category '{category}', expected {PER_CATEGORY}")
        rng.shuffle(group)
        half = len(group) // 2
        halves["dev"] += sorted(group[:half], key=lambda c: c["id"])
        halves["heldout"] += sorted(group[half:], key=lambda c: c["id"])
    return halves


def main() -> int:
    data = yaml.safe_load(SOURCE.read_text(encoding="utf-8"))
    if data.get("task") != TASK or data.get("seed") != SEED:
        raise SystemExit(f"{SOURCE.name}: expected task {TASK} and seed {SEED}")
    cases = data["cases"]
    for c in cases:
        ParaphraseCase.model_validate(c)  # one clear error per bad case before anything is written
    known = {c.value for c in Category}
    if stray := sorted({c["category"] for c in cases} - known):
        raise SystemExit(f"{SOURCE.name}: unknown categories {stray}")
    for half, chosen in split(cases).items():
        out = HERE / half / f"{TASK}.yaml"
        out.parent.mkdir(parents=True, exist_ok=True)
        body = yaml.safe_dump({"task": TASK, "half": half, "seed": SEED, "round": 3, "cases": chosen},
                              sort_keys=False, default_flow_style=None, allow_unicode=True, width=100)
        out.write_text(HEADER.format(half=half, role=ROLES[half], seed=SEED) + body, encoding="utf-8")
        suite = load_paraphrase(out)
        print(f"{out.relative_to(HERE.parent.parent.parent)}: {len(suite.cases)} cases")
    return 0


if __name__ == "__main__":
    sys.exit(main())
