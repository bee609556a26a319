"""Figures of an evaluation run: the user study like the paper's Fig. 6 (one bar per request,
coloured by rating, per subject) and the pouring requests' volumes against the start plan."""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure
from matplotlib.patches import Patch

from .runner import SuiteResult

RATING_COLOURS = {"satisfied": "#2e9a4a", "partly": "#f0a020", "not": "#c83232"}


def plot_suite(result: SuiteResult, path: str | Path, dpi: int = 90) -> Path:
    """Draw ``result`` into ``path`` (PNG) and return the path."""
    fig = Figure(figsize=(9, 3.2))
    ax = fig.subplots()
    if result.subjects:
        x = 0.0
        ticks = []
        for s in result.subjects:
            start = x
            for r in s.requests:
                ax.bar(x, 1.0, width=0.8, color=RATING_COLOURS.get(r.rating, "0.6"), edgecolor="white")
                x += 1.0
            ticks.append(((start + x - 1.0) / 2, f"S{s.id}" + ("*" if s.naive else "")))
            ax.text((start + x - 1.0) / 2, 1.08, "whole tray" if s.final.passed else "not whole",
                    ha="center", fontsize=7, color="#2e9a4a" if s.final.passed else "#c83232", rotation=90,
                    va="bottom")
            x += 0.8
        ax.set_xticks([t for t, _ in ticks], [label for _, label in ticks], fontsize=8)
        ax.set_yticks([])
        ax.set_ylim(0, 2.2)
        ax.set_title(f"user study, {result.backend}: one bar per request (* naive subject)", fontsize=10)
        ax.legend(handles=[Patch(color=c, label=k) for k, c in RATING_COLOURS.items()], fontsize=7,
                  loc="upper right", ncol=3)
    else:
        names = [c.case for c in result.cases]
        ml = [c.verdict.facts.get("glass_ml", 0.0) if c.verdict else 0.0 for c in result.cases]
        start_ml = next((c.verdict.facts.get("start_glass_ml") for c in result.cases if c.verdict), None)
        colours = ["#2e9a4a" if c.verdict and c.verdict.passed else "#c83232" for c in result.cases]
        ax.bar(range(len(names)), ml, color=colours)
        if start_ml is not None:
            ax.axhline(start_ml, color="0.3", ls="--", lw=1, label=f"start plan ({start_ml:.0f} ml)")
            ax.legend(fontsize=7, loc="upper left")
        for i, c in enumerate(result.cases):
            ax.text(i, 2, c.intent or "", ha="center", va="bottom", fontsize=6, rotation=90, color="white")
        ax.set_xticks(range(len(names)), names, fontsize=7, rotation=90)
        ax.set_ylabel("water in the glass [ml]")
        ax.set_title(f"pouring requests, {result.backend}: green = fulfilled (twin)", fontsize=10)
    fig.tight_layout()
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(p, dpi=dpi)
    return p


__all__ = ["plot_suite"]
