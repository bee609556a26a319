"""The lexicon of one trajectory, generated from the catalog: its reference object's interaction
points (and every way people say them), the rows and columns those points form, the object names.

Nothing here lists sentences. IP mentions are found as maximal runs of words drawn from the IP
names' own vocabulary (plus the label layer's synonyms: "middle"/"midpoint" for "mid",
"centre", "upper", "lower"), matched as bags of words with ``replan.semantic.labels.ip_tokens``,
so "left bottom corner", "the bottom left" and "bottom-left corner" name the same point. A run
that holds several names ("top left corner top right corner") is split where each part is a name.
A run followed by a region noun ("the bottom part", "the right side") is a region, not a point.

A point can also be said by one of its catalog aliases (``ip_aliases``: "next to" for the
glass's ``beside``), as a preposition of its object: "next to the glass" (:func:`aliased_points`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from replan.catalog import Catalog, SurfaceGrid
from replan.semantic.labels import ip_tokens

SYNONYMS = {"middle": "mid", "midpoint": "mid", "centre": "center", "central": "center",
            "centred": "center", "centered": "center", "upper": "top", "lower": "bottom",
            "corners": "corner", "edges": "edge", "rims": "rim"}
CONNECTORS = {"the", "of", "point", "side"}
REGION_NOUNS = {"part", "parts", "side", "sides", "half", "halves", "area", "areas", "region",
                "section", "portion", "zone", "strip", "row", "rows", "column", "columns", "band",
                "third", "surface", "bit"}
DIRECTIONS = {"top": (1, +1), "upper": (1, +1), "bottom": (1, -1), "lower": (1, -1),
              "left": (0, -1), "right": (0, +1)}
"""Direction words of the reference object's frame: (axis 0 = x / 1 = y, sign)."""
LINE_TOL_M = 0.01
_NOT_DIRECTION_AFTER = {"after", "before", "away", "now", "there", "here", "next", "then", "back", "into",
                        "behind", "once"}
_MIDDLE = {"mid", "middle", "midpoint", "center", "centre", "central"}
_STEP_WORDS = {"step", "steps", "1", "one", "ones", "move", "moves", "pose", "poses", "motion", "motions"}
_PLURALS = {"corners", "points", "midpoints", "rims", "edges"}


def aliased_points(text: str, catalog: Catalog, reference: str) -> tuple[str, ...]:
    """The interaction points of ``reference`` that ``text`` (normalised, lower case) says by a
    catalog alias put before the object's name ("next to the glass", "by the side of a glass")."""
    name = r"\s+".join(re.escape(w) for w in re.findall(r"[a-z]+", reference.lower()))
    return tuple(ip for ip, aliases in catalog.ip_aliases(reference).items()
                 if any(re.search(rf"\b{re.escape(a)}\s+(?:the\s+|a\s+|that\s+)?{name}\b", text) for a in aliases))


@dataclass(frozen=True)
class IPMention:
    start: int
    end: int
    ip: str | None
    text: str
    candidates: tuple[str, ...] = ()
    """For an ambiguous mention (ip None): the IPs it could name."""
    exact: bool = True
    """False when the words only name the IP as the one holding them all ("the bottom edge")."""


@dataclass(frozen=True)
class RegionMention:
    start: int
    end: int
    text: str
    words: frozenset[str]
    candidates: tuple[str, ...] | None = None
    """Set when no region noun was said ("the middle"): the IPs the words could also name."""


class Lexicon:
    """Names and geometry of the reference object ``reference`` of one trajectory."""

    def __init__(self, catalog: Catalog, reference: str, manipulated: str) -> None:
        self.catalog = catalog
        self.reference = reference
        self.manipulated = manipulated
        self.ips = catalog.ip_names(reference)
        self._drop = tuple(re.findall(r"[a-z]+", reference.lower()))
        self.bags = {ip: ip_tokens(ip, self._drop) for ip in self.ips}
        vocab: set[str] = set()
        for ip in self.ips:
            vocab.update(re.findall(r"[a-z]+", ip.lower()))
        vocab.update(w for w, canon in SYNONYMS.items() if canon in vocab)
        self.vocab = frozenset(vocab)
        self.object_words = frozenset(w for name in catalog.names for w in re.findall(r"[a-z]+", name))
        self.positions = {ip: catalog.ip_position(reference, ip) for ip in self.ips}

    # ------------------------------------------------------------------ names

    def find(self, text: str) -> list[IPMention | RegionMention]:
        """IP and region mentions in a normalised clause, in order."""
        words = [(m.start(), m.end(), m.group(0)) for m in re.finditer(r"\S+", text)]
        for k in range(len(words)):  # "right after", "right now", "all right": not a direction
            nxt = words[k + 1][2] if k + 1 < len(words) else ""
            prev = words[k - 1][2] if k > 0 else ""
            # "that right edge step": after "that", "right" before a place or step noun is a direction
            that_right = prev == "that" and nxt not in ("edge", "corner", "side", "rim", "half", "part", "midpoint",
                                                       "mid", "one", "1", "step", "top", "bottom", "hand")
            if words[k][2] == "right" and (nxt in _NOT_DIRECTION_AFTER or prev in ("all", "is", "alright") or
                                           that_right):
                words[k] = (words[k][0], words[k][1], "_right")
            after = words[k + 2][2] if k + 2 < len(words) else ""
            if words[k][2] == "middle" and (nxt in _STEP_WORDS or (nxt.isdigit() and after in _STEP_WORDS)):
                words[k] = (words[k][0], words[k][1], "_middle")  # "the middle 2 steps": steps, not a point
                # ("the center step" stays the step at the center)
        out: list[IPMention | RegionMention] = []
        i = 0
        while i < len(words):
            if (words[i][2] not in self.vocab and words[i][2] not in DIRECTIONS) or words[i][2] in CONNECTORS:
                i += 1
                continue
            j = i
            while j < len(words) and (words[j][2] in self.vocab or words[j][2] in DIRECTIONS
                                      or words[j][2] in CONNECTORS or words[j][2] in self._drop
                                      or (words[j][2] == "and" and j + 1 < len(words)
                                          and words[j + 1][2] in DIRECTIONS)):
                j += 1
            while j > i and words[j - 1][2] in {"the", "of", "and", *self._drop}:
                j -= 1
            run = words[i:j]
            if not run:
                i += 1
                continue
            nxt = words[j][2] if j < len(words) else ""
            prev = words[i - 1][2] if i > 0 else ""
            out.extend(self._read_run(text, run, nxt, prev))
            i = max(j, i + 1)
        return out

    def _read_run(self, text: str, run: list[tuple[int, int, str]], nxt: str,
                  prev: str) -> list[IPMention | RegionMention]:
        toks = [w for _, _, w in run]
        start, end = run[0][0], run[-1][1]
        if nxt in REGION_NOUNS or "side" in toks or prev in ("whole", "entire"):
            region_end = end if nxt not in REGION_NOUNS else end + 1 + len(nxt)
            return [RegionMention(start, region_end, text[start:region_end], frozenset(toks) | {nxt})]
        if " and " in f" {' '.join(toks)} ":
            parts, k = [], 0
            for n, w in enumerate(toks + ["and"]):
                if w == "and":
                    parts.append(run[k:n])
                    k = n + 1
            return [m for p in parts if p for m in self._read_run(text, p, "", "")]
        whole = self.match(" ".join(toks))
        if whole.ip is not None:
            return [IPMention(start, end, whole.ip, text[start:end], exact=whole.exact)]
        if whole.candidates and any(t in _PLURALS for t in toks):  # "the bottom corners": each of them
            return [IPMention(start, end, ip, text[start:end]) for ip in whole.candidates]
        split = self._split(run)
        if split:
            return [IPMention(a[0][0], a[-1][1], self.match(" ".join(w for _, _, w in a)).ip,
                              text[a[0][0]:a[-1][1]]) for a in split]
        if all(w in DIRECTIONS or w in _MIDDLE or w in CONNECTORS for w in toks):
            return [RegionMention(start, end, text[start:end], frozenset(toks), whole.candidates)]
        return [IPMention(start, end, None, text[start:end], whole.candidates)]

    def _split(self, run: list[tuple[int, int, str]]) -> list[list[tuple[int, int, str]]] | None:
        """The run cut into parts that each name one IP exactly, or None."""
        n = len(run)
        for cut in range(1, n):
            a, b = run[:cut], run[cut:]
            if a[-1][2] in CONNECTORS or b[0][2] in CONNECTORS - {"the"}:
                continue
            ma = self.match(" ".join(w for _, _, w in a), exact=True)
            if ma.ip is None:
                continue
            mb = self.match(" ".join(w for _, _, w in b), exact=True)
            if mb.ip is not None:
                return [a, b]
            rest = self._split(b)
            if rest:
                return [a, *rest]
        return None

    def match(self, text: str, exact: bool = False) -> IPMention:
        """The IP a phrase names (exact bag, else the one IP holding all its words)."""
        want = frozenset(SYNONYMS.get(t, t) for t in ip_tokens(text, self._drop))
        hits = [ip for ip, bag in self.bags.items() if bag == want]
        if len(hits) == 1:
            return IPMention(0, 0, hits[0], text)
        if exact or not want:
            return IPMention(0, 0, None, text, ())
        supersets = tuple(ip for ip, bag in self.bags.items() if want <= bag)
        if len(supersets) == 1:
            return IPMention(0, 0, supersets[0], text, exact=False)
        return IPMention(0, 0, None, text, supersets)

    # ------------------------------------------------------------------ geometry

    @cached_property
    def lines(self) -> dict[str, list[list[str]]]:
        """IPs grouped in rows (same y, sorted by x) and columns (same x, sorted by y)."""
        return {"rows": self._group(1, 0), "columns": self._group(0, 1)}

    def _group(self, same: int, along: int) -> list[list[str]]:
        groups: list[list[str]] = []
        for ip in sorted(self.ips, key=lambda k: self.positions[k][same]):
            if groups and abs(self.positions[groups[-1][0]][same] - self.positions[ip][same]) < LINE_TOL_M:
                groups[-1].append(ip)
            else:
                groups.append([ip])
        return [sorted(g, key=lambda k: self.positions[k][along]) for g in groups]

    @cached_property
    def bounds(self) -> tuple[float, float, float, float]:
        xy = np.array([self.positions[ip][:2] for ip in self.ips])
        return float(xy[:, 0].min()), float(xy[:, 0].max()), float(xy[:, 1].min()), float(xy[:, 1].max())

    @cached_property
    def grid(self) -> SurfaceGrid:
        """The catalog's wiping grid of the reference (a box); else one over the IPs' bounds."""
        grid = self.catalog.surface_grid(self.reference)
        if grid is not None:
            return grid
        x0, x1, y0, y1 = self.bounds
        return SurfaceGrid(max(x1 - x0, 1e-3), max(y1 - y0, 1e-3), len(self.lines["rows"]),
                           len(self.lines["columns"]))

    @property
    def is_surface(self) -> bool:
        """True when the IPs span a 2-D grid (several rows and columns), like a tray."""
        return len(self.lines["rows"]) >= 2 and len(self.lines["columns"]) >= 2


__all__ = ["DIRECTIONS", "REGION_NOUNS", "IPMention", "Lexicon", "RegionMention", "aliased_points"]
