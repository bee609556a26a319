"""Speed and size benchmarks (``python -m benchmarks``); each measures its own baseline in the same run."""

from __future__ import annotations

import os
from typing import Literal, NamedTuple


def on_one_core() -> None:
    """Pin this process to one CPU core (where the platform can), so that timings of one thread
    are not spread over cores."""
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})


class Figure(NamedTuple):
    """One measured figure and its limit, both from the same run (or a fixed limit)."""

    name: str
    value: float
    limit: float
    kind: Literal["at most", "at least"]
    unit: str = "x"

    @property
    def of_limit(self) -> float:
        """The figure as a fraction of its limit: at most 1 when it meets it."""
        return self.value / self.limit if self.kind == "at most" else self.limit / self.value

    @property
    def meets(self) -> bool:
        return self.of_limit <= 1.0

    def line(self) -> str:
        return (f"{self.name:58s} {self.value:9.3g} {self.unit:3s} {self.kind} {self.limit:<7.3g} "
                f"{self.of_limit:5.2f} of it  {'meets' if self.meets else 'MISSES'}")
