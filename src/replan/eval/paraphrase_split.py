"""Splitting a round of the paraphrase suite into its development and held-out halves.

Each round's ``split_<task>.py`` (``eval/paraphrase/roundN/``) holds that round's number and seed
and calls :func:`split_cleaning` or :func:`split_pouring`, which write the header every round's
files share (:data:`CLEANING_HEADER`, :data:`POURING_HEADER`) with :func:`split_blocks` or
:func:`split_dump`. The cases of each category, categories in the order
of :class:`~replan.eval.paraphrase.Category`, are shuffled with ONE ``random.Random(seed)`` and the
first half of each goes to ``dev``; both halves are read back with the suite's loader.
"""

from __future__ import annotations

import random
import re
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from .paraphrase import Category, ParaphraseCase, load_paraphrase

HALVES = ("dev", "heldout")


def _shown(path: Path) -> Path:
    """``path`` (``eval/paraphrase/roundN/<half>/<task>.yaml``) from the repository root."""
    return path.relative_to(path.parents[4])


def _case_blocks(source: Path, text: str) -> dict[str, str]:
    """The text of each case (from its ``- id:`` line to the next case or comment line), by id."""
    body = text.split("\ncases:\n", 1)[1]
    blocks: dict[str, str] = {}
    current: list[str] = []

    def close() -> None:
        m = re.fullmatch(r"- id: (\S+)\s*", current[0])
        if m is None:
            sys.exit(f"{source}: cannot read the case id in '{current[0]}'")
        blocks[m[1]] = "\n".join(current) + "\n"

    for line in body.splitlines():
        if line.startswith("- id:") or line.startswith("#"):
            if current:
                close()
            current = [line] if line.startswith("- id:") else []
        elif current:
            current.append(line)
    if current:
        close()
    return blocks


def split_blocks(source: Path, task: str, seed: int, header: str, rules: Mapping[str, str]) -> None:
    """Write ``dev/<task>.yaml`` and ``heldout/<task>.yaml`` next to ``source``, copying each case's
    text block as written (comments and layout survive; within a half, the source's order per
    category). ``header`` is formatted with ``half``, ``seed`` and ``rule`` (``rules[half]``)."""
    suite = load_paraphrase(source)
    blocks = _case_blocks(source, source.read_text(encoding="utf-8"))
    if list(blocks) != [c.id for c in suite.cases]:
        sys.exit(f"{source}: the case blocks do not match the parsed cases")
    by_category: dict[Category, list[str]] = {}
    for c in suite.cases:
        by_category.setdefault(c.category, []).append(c.id)
    rng = random.Random(seed)
    halves: dict[str, list[str]] = {h: [] for h in HALVES}
    for category in Category:
        ids = list(by_category.get(category, []))
        rng.shuffle(ids)
        halves["dev"] += ids[: len(ids) // 2]
        halves["heldout"] += ids[len(ids) // 2:]
    parsed = {c.id: c for c in suite.cases}
    for half, ids in halves.items():
        chosen = set(ids)
        keep = [i for cat in Category for i in by_category.get(cat, []) if i in chosen]
        out = source.parent / half / f"{task}.yaml"
        out.parent.mkdir(exist_ok=True)
        out.write_text(header.format(half=half, seed=seed, rule=rules[half]) + "".join(blocks[i] for i in keep),
                       encoding="utf-8")
        written = load_paraphrase(out)
        if [c.id for c in written.cases] != keep or any(c != parsed[c.id] for c in written.cases):
            sys.exit(f"{out}: does not read back as the source's cases")
        counts = ", ".join(f"{cat.value} {sum(1 for i in keep if parsed[i].category == cat)}" for cat in Category)
        print(f"wrote {_shown(out)}: {len(keep)} cases ({counts})")


def split_dump(source: Path, task: str, seed: int, round_: int, header: str, roles: Mapping[str, str],
               per_category: int = 10) -> None:
    """Write ``dev/<task>.yaml`` and ``heldout/<task>.yaml`` next to ``source`` as YAML dumps of the
    cases (sorted by id within each category). ``header`` is formatted with ``half``, ``role``
    (``roles[half]``) and ``seed``; every category must have ``per_category`` cases."""
    data = yaml.safe_load(source.read_text(encoding="utf-8"))
    if data.get("task") != task or data.get("seed") != seed:
        raise SystemExit(f"{source.name}: expected task {task} and seed {seed}")
    cases: list[dict[str, Any]] = data["cases"]
    for c in cases:
        ParaphraseCase.model_validate(c)  # one clear error per bad case before anything is written
    if stray := sorted({c["category"] for c in cases} - {c.value for c in Category}):
        raise SystemExit(f"{source.name}: unknown categories {stray}")
    rng = random.Random(seed)
    halves: dict[str, list[dict[str, Any]]] = {h: [] for h in HALVES}
    for category in Category:
        group = [c for c in cases if c["category"] == category.value]
        if len(group) != per_category:
            raise SystemExit(f"{source.name}: {len(group)} cases of category '{category}', expected {per_category}")
        rng.shuffle(group)
        half = len(group) // 2
        halves["dev"] += sorted(group[:half], key=lambda c: c["id"])
        halves["heldout"] += sorted(group[half:], key=lambda c: c["id"])
    for name, chosen in halves.items():
        out = source.parent / name / f"{task}.yaml"
        out.parent.mkdir(parents=True, exist_ok=True)
        body = yaml.safe_dump({"task": task, "half": name, "seed": seed, "round": round_, "cases": chosen},
                              sort_keys=False, default_flow_style=None, allow_unicode=True, width=100)
        out.write_text(header.format(half=name, role=roles[name], seed=seed) + body, encoding="utf-8")
        print(f"{_shown(out)}: {len(load_paraphrase(out).cases)} cases")



CLEANING_HEADER = """\
# replan paraphrase suite, round {round}: cleaning a tray with a sponge ({half} half).
# Requests written the way people talk to a robot (typos, speech transcripts, number words,
# negation, relative references, two wishes at once, politeness, complaints, quantities, explicit
# path edits, vague requests, out-of-scope requests, repetition and conditions), each with an
# objective expectation checked by code (docs/evaluation.md, "The paraphrase suite").
# Written on 2026-12-16 without reading the interpreter or running it on these requests
# (eval/paraphrase/round{round}/README.md).
# {rule}
# Split: generated by split_cleaning.py from all-cleaning.yaml (do not edit this file by hand): the
# cases of each category were shuffled with random.Random({seed}) (one generator, categories in the
# order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples):
#   cleaning-user-study  TP1 top-left corner, above, turning 0 (2 s); TP2 top-left corner, above, turning 45
#                        (1.5 s); TP3 top-right corner, above, turning -45; TP4 left-edge mid point, above,
#                        turning 45; TP5 right-edge mid point, above, turning 90 (2 s each); stiffness medium
#   cleaning-vision      TP1 right-edge mid point, above (2 s); TP2 bottom-left corner, above (2.2 s);
#                        TP3 center, below (1.6 s); TP4 left-edge mid point, above (1.6 s);
#                        TP5 top-edge mid point, below (1.8 s); all turning 0; stiffness medium
task: cleaning
half: {half}
seed: {seed}
round: {round}
cases:
"""
"""The header of a cleaning round's halves: ``{round}`` is the round's number, then
:func:`split_blocks` fills ``{half}``, ``{seed}`` and ``{rule}``."""
CLEANING_RULES = {
    "dev": "Development half: free to read and to tune the interpreter on.",
    "heldout": "HELD-OUT half: do not read it while building the interpreter; it is run once, at the end.",
}
"""What each half of a cleaning round says about reading it."""

POURING_HEADER = """\
# replan paraphrase suite, round {round}: pouring from a jug into a glass ({half} half).
# Written by eval/paraphrase/round{round}/split_pouring.py from all-pouring.yaml: edit that file, not this one.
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
"""The header of a pouring round's halves (from round 3 on): ``{round}`` is the round's number,
then :func:`split_dump` fills ``{half}``, ``{role}`` and ``{seed}``."""
POURING_ROLES = {
    "dev": "Development half: free to read and to tune the interpreter on.",
    "heldout": "Held-out half: do not read it while building or tuning an interpreter; run it once, at the end.",
}
"""What each half of a pouring round says about reading it."""


def split_cleaning(script: str | Path, round_: int, seed: int) -> None:
    """What a cleaning round's ``split_cleaning.py`` (``script``) does: :func:`split_blocks` of the
    ``all-cleaning.yaml`` next to it, under :data:`CLEANING_HEADER`."""
    source = Path(script).resolve().parent / "all-cleaning.yaml"
    split_blocks(source, "cleaning", seed, CLEANING_HEADER.replace("{round}", str(round_)), CLEANING_RULES)


def split_pouring(script: str | Path, round_: int, seed: int, header: str | None = None) -> None:
    """What a pouring round's ``split_pouring.py`` (``script``) does: :func:`split_dump` of the
    ``all-pouring.yaml`` next to it, under ``header`` (default :data:`POURING_HEADER`)."""
    source = Path(script).resolve().parent / "all-pouring.yaml"
    text = header if header is not None else POURING_HEADER.replace("{round}", str(round_))
    split_dump(source, "pouring", seed, round_, text, POURING_ROLES)


__all__ = ["CLEANING_HEADER", "CLEANING_RULES", "HALVES", "POURING_HEADER", "POURING_ROLES", "split_blocks",
           "split_cleaning", "split_dump", "split_pouring"]
