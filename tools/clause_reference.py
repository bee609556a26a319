"""Record what the clause reader makes of every clause it is given, for the differential test.

Usage (from the repository root)::

    PYTHONPATH=src python tools/clause_reference.py [--out tests/data/clause_reference.json]

It wraps :func:`replan.refine.interpreter.grammar.parse_clause`, runs the evaluation files (the
paraphrase suite's development AND held-out halves, and the shared suites next to the repository)
and the interpreter's tests in this process, and writes one entry per distinct (clause, lexicon):
the clause text, the lexicon's reference object, manipulated object, IP names and object names,
and the :class:`Clause` as plain JSON (``clause_to_json``). It was run once on the old regex
cascade before the token grammar replaced it; ``tests/test_interp_grammar_reference.py`` asserts
that the grammar reads each clause the same way except for a reviewed list of corrections.
The sealed round-2 paraphrase files are never read.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import fields
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent


def clause_to_json(clause: Any) -> dict[str, Any]:
    """A Clause (or any of its parts) as plain JSON: sets sorted, tuples as lists, dataclasses as
    dicts of their fields; mention offsets are kept (they are part of the reading)."""

    def plain(v: Any) -> Any:
        if hasattr(v, "__dataclass_fields__"):  # a field added after the reference was recorded
            return {f.name: plain(getattr(v, f.name)) for f in fields(v)  # is written only when set
                    if not (f.metadata.get("after_reference") and getattr(v, f.name) == f.default)}
        if isinstance(v, frozenset | set):
            return sorted(plain(x) for x in v)
        if isinstance(v, tuple | list):
            return [plain(x) for x in v]
        return v

    return plain(clause)


def lexicon_key(lex: Any) -> dict[str, Any]:
    return {"reference": lex.reference, "manipulated": lex.manipulated, "ips": list(lex.ips),
            "names": sorted(lex.catalog.names)}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "tests" / "data" / "clause_reference.json")
    args = ap.parse_args(argv)
    from replan.refine.interpreter import backend, grammar

    original = grammar.parse_clause
    seen: dict[str, dict[str, Any]] = {}

    def recording(text: str, lexicon: Any) -> Any:
        clause = original(text, lexicon)
        key = lexicon_key(lexicon)
        ident = json.dumps([text, key], sort_keys=True)
        if ident not in seen:
            seen[ident] = {"text": text, "lexicon": key, "clause": clause_to_json(clause)}
        return clause

    grammar.parse_clause = recording  # type: ignore[assignment]
    backend.parse_clause = recording  # type: ignore[attr-defined]
    from replan.cli.main import main as replan_main

    files = sorted(str(p) for half in ("dev", "heldout") for p in (ROOT / "eval" / "paraphrase" / half).glob("*.yaml"))
    shared = ROOT.parent / "shared" / "eval"
    if not shared.is_dir():
        shared = Path("/work/shared/eval")
    files += sorted(str(p) for p in shared.glob("*.yaml"))
    import contextlib
    import io

    with contextlib.redirect_stdout(io.StringIO()):
        rc = replan_main(["eval", *files, "--physics", "none"])
    print(f"eval: rc {rc}, {len(seen)} clauses", file=sys.stderr)
    import pytest

    tests = sorted(str(p) for p in (ROOT / "tests").glob("test_interp*.py")) + \
        sorted(str(p) for p in (ROOT / "tests").glob("test_refine*.py"))
    rc = pytest.main(["-q", "-x", "-p", "no:randomly", "-p", "no:cacheprovider", *tests])
    print(f"tests: rc {rc}, {len(seen)} clauses", file=sys.stderr)
    entries = sorted(seen.values(), key=lambda e: (e["lexicon"]["reference"], e["text"]))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(entries, indent=1, sort_keys=True) + "\n")
    print(f"wrote {len(entries)} clauses to {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
