"""Differential test of the clause grammar against the old regex cascade's readings.

``tests/data/clause_reference.json`` holds what the old cascade (an ordered chain of destructive
regex extractors) made of every clause the evaluation files (both paraphrase halves and the
shared suites) and the interpreter's tests gave it, recorded once by ``tools/clause_reference.py``
before the token grammar replaced it. The grammar must read each clause the same way, except for
the reviewed corrections in :data:`CORRECTED` (the old reading was wrong, the new one right).
"""

from __future__ import annotations

import json
from dataclasses import fields
from pathlib import Path
from typing import Any

import pytest

from replan.refine.interpreter.coverage import WordClass, word_class
from replan.refine.interpreter.grammar import parse_clause
from replan.refine.interpreter.lexicon import Lexicon

REFERENCE = json.loads((Path(__file__).parent / "data" / "clause_reference.json").read_text())

CORRECTED: dict[str, str] = {
}
"""Clause -> why the old reading was wrong and the grammar's is right (reviewed one by one)."""


class _Names:
    """The part of a catalog a lexicon reads: names only (positions are not part of a reading)."""

    def __init__(self, key: dict[str, Any]) -> None:
        self.names = key["names"]
        self._ips = {key["reference"]: key["ips"]}

    def ip_names(self, name: str) -> list[str]:
        return list(self._ips.get(name, []))

    def ip_position(self, name: str, ip: str) -> tuple[float, float, float]:
        return (0.0, 0.0, 0.0)


_LEXICONS: dict[str, Lexicon] = {}
_ANY = Lexicon(_Names({"reference": "none", "manipulated": "none", "ips": [], "names": []}),  # type: ignore[arg-type]
               "none", "none")


def _lexicon(key: dict[str, Any]) -> Lexicon:
    ident = json.dumps(key, sort_keys=True)
    if ident not in _LEXICONS:
        _LEXICONS[ident] = Lexicon(_Names(key), key["reference"], key["manipulated"])  # type: ignore[arg-type]
    return _LEXICONS[ident]


def plain(v: Any) -> Any:
    """The JSON form ``tools/clause_reference.py`` wrote."""
    if hasattr(v, "__dataclass_fields__"):
        return {f.name: plain(getattr(v, f.name)) for f in fields(v)}
    if isinstance(v, frozenset | set):
        return sorted(plain(x) for x in v)
    if isinstance(v, tuple | list):
        return [plain(x) for x in v]
    return v


def _content(rest: str) -> list[str]:
    return [w for w in rest.split() if word_class(w, _ANY, frozenset()) is not WordClass.FUNCTION]


def _diff(old: dict[str, Any], new: dict[str, Any]) -> dict[str, tuple[Any, Any]]:
    """The fields read differently; ``rest`` compared by its content words, the only ones coverage
    reads (a function word such as "the" or "bit" left over or used changes nothing)."""
    out = {k: (old[k], new[k]) for k in old if k != "rest" and old[k] != new.get(k)}
    if _content(old["rest"]) != _content(new["rest"]):
        out["rest"] = (old["rest"], new["rest"])
    return out


def test_the_reference_covers_the_suites_and_the_tests():
    assert len(REFERENCE) > 700
    assert {e["lexicon"]["reference"] for e in REFERENCE} >= {"tray", "glass"}
    assert not set(CORRECTED) - {e["text"] for e in REFERENCE}, "a correction for a clause not in the reference"


@pytest.mark.parametrize("entry", REFERENCE, ids=lambda e: f"{e['lexicon']['reference']}:{e['text'][:60]}")
def test_the_grammar_reads_each_clause_as_the_old_reader_did(entry):
    new = plain(parse_clause(entry["text"], _lexicon(entry["lexicon"])))
    diff = _diff(entry["clause"], new)
    if entry["text"] in CORRECTED:
        assert diff, f"listed as corrected but read as before: {entry['text']!r}"
    else:
        assert not diff, diff
