"""Helpers shared by the CLI modules: catalog loading and output files."""

from __future__ import annotations

import argparse
from pathlib import Path

from replan.catalog import Catalog
from replan.errors import ReplanError


def catalog_from(args: argparse.Namespace) -> Catalog:
    """The built-in catalog overlaid with the ``--catalog`` files given on the command line."""
    return Catalog.load(getattr(args, "catalog", []) or [])


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path``, creating parent folders; errors become one clear line."""
    p = Path(path)
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise ReplanError(f"cannot write {p}: {exc.strerror}") from exc
    return p
