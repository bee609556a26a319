"""Task knowledge for wiping a surface: contact, and covering a region with a zig-zag.

The surface's grid is the catalog's (``replan.catalog.SurfaceGrid``, the same cells the eval
judges and the twin count: 3 x 3 over the tray's top face, row 0 at the bottom edge); strokes run
along the rows (same y) and columns (same x) of the surface's IPs, one IP line per grid line. The contact
path is the polyline through consecutive touching target poses. Covering a region means: find the
cells of the region the path does not cross yet, then add strokes along the rows (or columns) of
IPs holding those cells, each stroke starting at the end nearer to where the sponge is.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from replan.bt import SemanticLabel
from replan.catalog import Cell

from .families import TaskFamily
from .lexicon import DIRECTIONS, Lexicon

_MIDDLE = {"mid", "middle", "midpoint", "center", "centre", "central"}


@dataclass(frozen=True)
class Region:
    cells: frozenset[Cell]
    orientation: str | None
    """'rows' or 'columns' when the region is a band of rows or columns; None: either."""
    name: str


def grid_shape(lex: Lexicon) -> tuple[int, int]:
    return lex.grid.rows, lex.grid.cols


def region_of(words: Iterable[str], lex: Lexicon, whole: bool = False, name: str = "") -> Region | None:
    """The cells named by region words ("bottom part", "right half", "middle"); None if none."""
    nr, nc = grid_shape(lex)
    all_cells = frozenset(Cell(r, c) for r in range(nr) for c in range(nc))
    ws = set(words)
    if whole:
        return Region(all_cells, None, "the whole surface")
    half = bool(ws & {"half", "halves"})
    rows: set[int] = set()
    cols: set[int] = set()
    for w in ws:
        if w in DIRECTIONS:
            axis, sign = DIRECTIONS[w]
            n = nr if axis == 1 else nc
            if half:
                band = set(range(n // 2, n)) if sign > 0 else set(range(0, (n + 1) // 2))
            else:
                band = {n - 1} if sign > 0 else {0}
            (rows if axis == 1 else cols).update(band)
    if ws & _MIDDLE:
        if ws & {"column", "columns", "vertical"}:
            cols.add(nc // 2)
        else:
            rows.add(nr // 2)
    if not rows and not cols:
        return None
    if rows and cols:
        cells = frozenset(Cell(r, c) for r in rows for c in cols)
        return Region(cells, None, name or " ".join(sorted(ws)))
    if rows:
        return Region(frozenset(Cell(r, c) for r in rows for c in range(nc)), "rows", name or " ".join(sorted(ws)))
    return Region(frozenset(Cell(r, c) for r in range(nr) for c in cols), "columns", name or " ".join(sorted(ws)))


def covered_cells(labels: Sequence[SemanticLabel], lex: Lexicon, step_m: float = 0.002) -> set[Cell]:
    """The cells crossed by the straight segments between consecutive touching target poses
    (counted as the eval judge counts them)."""
    pairs = [(lex.positions[a.ip][:2], lex.positions[b.ip][:2]) for a, b in itertools.pairwise(labels)
             if a.vertical == "touching" and b.vertical == "touching"]
    if not pairs:
        return set()
    a = np.array([p for p, _ in pairs])
    b = np.array([q for _, q in pairs])
    n = max(2, int(np.ceil(float(np.linalg.norm(b - a, axis=1).max()) / step_m)) + 1)
    t = np.linspace(0.0, 1.0, n)[None, :, None]
    return lex.grid.cells_of((a[:, None, :] + t * (b - a)[:, None, :]).reshape(-1, 2))


def zigzag(region: Region, covered: set[Cell], lex: Lexicon, start_ip: str | None) -> list[str]:
    """The IPs of strokes that cover the region's missing cells, starting near ``start_ip``."""
    missing = set(region.cells) - covered
    if not missing:
        return []
    options = []
    for orientation in ("rows", "columns"):
        if region.orientation not in (None, orientation):
            continue
        idx = 0 if orientation == "rows" else 1
        needed = sorted({cell[idx] for cell in missing})
        options.append((len(needed), 0 if orientation == "rows" else 1, orientation, needed))
    _, _, orientation, needed = min(options)
    lines = lex.lines[orientation]
    here = lex.positions[start_ip][:2] if start_ip is not None else None
    path: list[str] = []
    todo = list(needed)
    while todo:
        at = here
        k = min(todo, key=lambda j: _distance(lex, lines[j], at, j))
        todo.remove(k)
        ends = [lines[k][0], lines[k][-1]]
        if here is not None and np.linalg.norm(lex.positions[ends[1]][:2] - here) < np.linalg.norm(
                lex.positions[ends[0]][:2] - here):
            ends.reverse()
        for ip in ends:
            if (path[-1] if path else start_ip) != ip:
                path.append(ip)
        here = lex.positions[path[-1]][:2] if path else here
    return path


def _distance(lex: Lexicon, line: list[str], here: np.ndarray | None, k: int) -> float:
    if here is None:
        return float(k)
    return min(float(np.linalg.norm(lex.positions[ip][:2] - here)) for ip in (line[0], line[-1]))


STEP_AT_PLACE = re.compile(
    r"^(?:(?:and|so|then|also|please|ok|okay) (?:, )?)*(?:the )?step \d+ (?:(?:should|must|could|can|will|shall|"
    r"would|ought to|needs? to|has to|have to|is to|is supposed to|is meant to|really|really should|instead|"
    r"actually) )*(?:wipe|wipes|clean|cleans|scrub|scrubs|rub|rubs|polish|polishes|mop|mops)\b")
"""'step 4 should wipe the centre', 'step 1 needs to scrub the bottom right corner': a step said as the
subject of a verb of wiping at one point is that step moved there, touching (before: the step
touched where it was and a new step was added at the point)."""

__all__ = ["CAN_DO", "FAMILY", "STEP_AT_PLACE", "SUGGESTIONS", "Region", "covered_cells", "grid_shape",
           "region_of", "zigzag"]

CAN_DO = ("wipe a region (the bottom part, the right half, ...) or the whole surface",
          "touch or lift the sponge at given steps", "press more softly or more firmly (stiffness)",
          "add, remove, move, swap or repeat steps", "go slower or faster")
SUGGESTIONS = ("clean the whole tray", "make the wiping slower", "press more softly")
"""Requests offered when a wiping request is too vague to apply ("make it better")."""
FAMILY = TaskFamily("wiping", CAN_DO, SUGGESTIONS, lambda labels, lex: lex.is_surface, frozenset(
    "wipe wipes wiped wiping clean cleans cleaned cleaning scrub scrubs scrubbed scrubbing press presses "  # noqa: SIM905
    "pressed pressing dirt dirty".split()))
"""A trajectory over a surface whose IPs form a 2-D grid (the tray)."""
