"""Differential test of the clause grammar against the old regex cascade's readings.

``tests/data/clause_reference.json`` holds what the old cascade (an ordered chain of destructive
regex extractors) made of every clause the evaluation files (both paraphrase halves and the
shared suites) and the interpreter's tests gave it, recorded once by ``tools/clause_reference.py``
before the token grammar replaced it. The grammar must read each clause the same way, except for
the reviewed corrections in :data:`CORRECTED` (the old reading was wrong, the new one right).
"""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from replan.refine.interpreter.coverage import WordClass, word_class
from replan.refine.interpreter.grammar import parse_clause
from replan.refine.interpreter.lexicon import Lexicon


def _tool(name: str) -> ModuleType:
    """A script of tools/ (not a package) as a module."""
    spec = importlib.util.spec_from_file_location(name, Path(__file__).parents[1] / "tools" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


plain = _tool("clause_reference").clause_to_json  # the JSON form the tool wrote: one source
REFERENCE = json.loads((Path(__file__).parent / "data" / "clause_reference.json").read_text())

CORRECTED: dict[str, str] = {
    "i wonder if you could make the whole pour a bit quicker":
        "'the whole pour' is the whole motion, a total (the reader's total words gained 'the whole/full/entire "
        "cycle, pour, sequence'); the old reader left it unexplained (the same steps change)",
    "it takes forever":
        "a complaint that the motion is too slow (the reader's complaint words gained 'takes forever'): "
        "speed up, as for 'it is too slow'",
    "after the step 2 , stay at that angle for 2 more seconds":
        "'after the step 2' names step 2; the old reader took 'after the step' as 'after the whole plan' (end)",
    "could you maybe have the sponge actually touch the tray after the step 1":
        "'after the step 1' is after step 1, not at the end of the plan",
    "make everything after the step 1 touch the tray , the 8 are all wrong":
        "'after the step 1' is after step 1, not at the end of the plan",
    "make the approach faster and the return slower":
        "the speed word said about 'the approach' is 'faster'; the old reader tried slower words before faster ones",
    "repeat the tilting steps 1 more time":
        "'1 more time' is one more repetition; the old reader took 'steps 1' as step 1 and 'more time' as slower",
    "run the pour 1 more time":
        "'1 more time' is one more repetition, not 'more time' (slower): durations were read before counts",
    "do it all again 1 more time":
        "'1 more time' is a repetition, not 'more time' (slower)",
    "take 1.5 seconds more to get to step 4":
        "'to get to step 4' names step 4 (its duration), it is not 'insert at position 4'",
    "finish the cleaning job":
        "the old reader matched 'finish the clean' inside 'cleaning' and left the half word 'ing' over",
    "i want to complete the cleaning of the tray":
        "the old reader matched 'complete the clean' inside 'cleaning' and left the half word 'ing' over",
    "like rotate step 3 to 0 um 0 deg":
        "'rotate ... to 0' is read as an angle construction (the same 0 the '0 deg' says), so no word is left over",
    "2 times after wipe and below right deg below before deg":
        "fuzz words: the old reader took the digit of a region placeholder ('rg4 deg') as an angle of 4",
    "steps step always back step 5 move edge seconds touching step 5 steps and left":
        "fuzz words: the old reader took the digit of a point placeholder ('ip3 seconds') as a duration",
    "steps beginning side steps should step 5 3 clean faster touching":
        "fuzz words: a wish's scope ('should ... touching') no longer reaches over words other rules had removed; "
        "'should 3 clean' are reported instead of silently read",
    "uh set the stiffness to to low":
        "the level after its noun and a verb of setting ('the stiffness ... to low') is the stiffness level (i10-lang: "
        "a speech repetition no longer hides it)",
    "do not move 3 without last add of":
        "fuzz words: a verb of an edit right after a negation ('do not move') is no wish for that edit (i10-lang)",
    "rotate slower top not again empty 3 swap to be":
        "fuzz words: 'not again' is no wish to repeat (a negated verb of an edit, i10-lang)",
    "3 - 45 between 3 seconds room , again faster":
        "fuzz words: a duration said with a speed word is the target duration, the speed word is not applied on top "
        "of it (session 5: 'they take too long, make them 1 s each')",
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


def _content(rest: str) -> list[str]:
    # (scope operators were function words when the reference was recorded: their check is
    # tests/test_coverage_operators.py)
    return [w for w in rest.split() if word_class(w, _ANY, frozenset()) not in (WordClass.FUNCTION, WordClass.OPERATOR)]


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
    if entry["text"] not in CORRECTED:
        assert not diff, diff


def test_each_correction_reads_differently_from_the_old_reader():
    changed = {e["text"] for e in REFERENCE if e["text"] in CORRECTED
               and _diff(e["clause"], plain(parse_clause(e["text"], _lexicon(e["lexicon"]))))}
    assert changed == set(CORRECTED), set(CORRECTED) - changed
