"""Reference answers for round 4 of the pouring paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/pouring.yaml``; do not read it while building or tuning a
reader.

What is checked, and how (a right answer must pass its case's checks, the plan the request is
applied to must fail them): :mod:`replan.eval.hand_answers`. The twin checks (poured / spilled ml,
collisions) are judged in the digital twin, so this script needs ``replan.sim`` (MuJoCo).

    PYTHONPATH=src python eval/paraphrase/round4/answers_pouring.py
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from replan.eval import hand_answers
from replan.eval.hand_answers import TP, Answer, C, L, R, T, durations, ins, pouring_plan, rm, s

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "all-pouring.yaml"
PREFIX = "pour-r4-"


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "negation-10": lambda t: s(t, 2, a=-60),
    "relative-04": lambda t: s(t, 3, a=-80),
    "relative-08": lambda t: [*t, T(C, a=0, d=1.0)],
    "relative-10": lambda t: s(t, 3, d=3.0),
    "repetition-08": lambda t: s(t, 3, a=-80),
}
"""The ``before`` requests, applied by hand: the plan each case starts from."""

ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    "typos-01": lambda t: s(t, 3, a=-80),
    "typos-02": lambda t: s(t, 4, d=3.0),
    "typos-03": lambda t: s(t, 3, a=-80),
    "typos-04": lambda t: s(t, 2, v="above"),
    "typos-05": lambda t: (t, {"stiff": "low"}),
    "typos-06": lambda t: s(t, 1, d=1.5),
    "typos-07": lambda t: rm(t, 2),
    "typos-08": lambda t: durations(t, lambda d: d * 1.2),
    "typos-09": lambda t: s(t, 2, a=-60),
    "typos-10": lambda t: s(t, 3, a=-95),
    "speech-01": lambda t: s(t, 3, a=-80),
    "speech-02": lambda t: s(t, 4, d=3.5),
    "speech-03": lambda t: s(t, 3, a=-95),
    "speech-04": lambda t: s(t, 2, v="above"),
    "speech-05": lambda t: (t, {"stiff": "low"}),
    "speech-06": lambda t: s(t, 1, d=1.0),
    "speech-07": lambda t: rm(t, 2),
    "speech-08": lambda t: ins(t, 4, T(R, a=-90, d=1.0)),
    "speech-09": lambda t: durations(t, lambda d: d * 0.8),
    "speech-10": lambda t: s(s(t, 2, ip=C), 3, ip=C),
    "number-words-01": lambda t: s(t, 3, a=-80),
    "number-words-02": lambda t: s(t, 1, d=3.0),
    "number-words-03": lambda t: s(t, 3, d=1.5),
    "number-words-04": lambda t: s(t, 3, d=4.0),
    "number-words-05": lambda t: s(t, 2, a=-60),
    "number-words-06": lambda t: s(t, 4, d=4.0),
    "number-words-07": lambda t: [*t, T(R, a=0, d=1.0)],
    "number-words-08": lambda t: s(t, 3, d=4.0),
    "number-words-09": lambda t: s(s(t, 1, d=1.5), 4, d=1.5),
    "number-words-10": lambda t: s(t, 2, v="above", d=1.5),
    "negation-01": lambda t: s(t, 3, a=-75),
    "negation-02": lambda t: rm(t, 2),
    "negation-03": lambda t: s(t, 4, d=1.5),
    "negation-04": lambda t: (t, {"stiff": "low"}),
    "negation-05": lambda t: s(t, 3, a=-95),
    "negation-06": lambda t: s(t, 3, d=3.0),
    "negation-07": lambda t: s(s(t, 2, d=2.5), 3, d=2.5),
    "negation-08": lambda t: s(t, 2, v="above"),
    "negation-09": lambda t: (t, {"stiff": "high"}),
    "negation-10": lambda t: s(s(t, 2, a=-45), 3, a=-60),
    "relative-01": lambda t: s(t, 4, d=3.0),
    "relative-02": lambda t: s(t, 3, a=-85),
    "relative-03": lambda t: s(t, 2, d=3.0),
    "relative-04": lambda t: s(t, 2, a=-80),
    "relative-05": lambda t: s(t, 2, a=-90),
    "relative-06": lambda t: s(t, 4, ip=C),
    "relative-07": lambda t: s(t, 2, v="above"),
    "relative-08": lambda t: s(t, 5, d=2.0),
    "relative-09": lambda t: s(t, 2, a=-60),
    "relative-10": lambda t: s(t, 4, d=3.5),
    "two-intents-01": lambda t: s(s(t, 3, d=3.0), 4, d=3.5),
    "two-intents-02": lambda t: s(s(t, 2, a=-50), 3, a=-85),
    "two-intents-03": lambda t: (s(t, 1, d=2.0), {"stiff": "low"}),
    "two-intents-04": lambda t: [*s(t, 2, v="above"), T(L, a=0, d=2.5)],
    "two-intents-05": lambda t: s(s(t, 1, d=1.5), 4, d=3.5),
    "two-intents-06": lambda t: s(t, 3, a=-75),
    "two-intents-07": lambda t: durations(s(s(t, 2, ip=C), 3, ip=C), lambda d: d * 0.8),
    "two-intents-08": lambda t: s(rm(t, 2), 2, d=3.0),
    "two-intents-09": lambda t: s(s(t, 2, a=-30), 3, a=-95),
    "two-intents-10": lambda t: (s(s(t, 1, d=2.0), 4, d=2.0), {"stiff": "high"}),
    "politeness-01": lambda t: s(t, 3, a=-80),
    "politeness-02": lambda t: s(t, 4, d=3.5),
    "politeness-03": lambda t: s(t, 1, d=1.5),
    "politeness-04": lambda t: s(t, 2, v="above"),
    "politeness-05": lambda t: s(t, 3, a=-95),
    "politeness-06": lambda t: s(t, 3, a=-85),
    "politeness-07": lambda t: (t, {"stiff": "high"}),
    "politeness-08": lambda t: s(t, 2, d=3.0),
    "politeness-09": lambda t: s(t, 3, d=3.0),
    "politeness-10": lambda t: s(t, 3, ip=C),
    "complaints-01": lambda t: s(t, 3, a=-95),
    "complaints-02": lambda t: rm(t, 2),
    "complaints-03": lambda t: s(t, 4, d=1.5),
    "complaints-04": lambda t: (t, {"stiff": "high"}),
    "complaints-05": lambda t: s(t, 3, a=-80),
    "complaints-06": lambda t: rm(t, 2),
    "complaints-07": lambda t: s(t, 1, d=3.5),
    "complaints-08": lambda t: s(t, 3, d=3.0),
    "complaints-09": lambda t: durations(t, lambda d: d * 0.7),
    "complaints-10": lambda t: s(t, 3, d=4.0),
    "quantities-01": lambda t: s(t, 2, a=-60),
    "quantities-02": lambda t: s(t, 3, d=1.0),
    "quantities-03": lambda t: s(t, 3, a=-100),
    "quantities-04": lambda t: s(t, 1, d=4.5),
    "quantities-05": lambda t: s(t, 3, d=1.5),
    "quantities-06": lambda t: s(t, 4, d=1.25),
    "quantities-07": lambda t: s(t, 3, d=4.0),
    "quantities-08": lambda t: s(t, 3, d=3.0),
    "quantities-09": lambda t: s(t, 2, a=-30),
    "quantities-10": lambda t: s(t, 3, a=-75),
    "path-edits-01": lambda t: s(t, 3, a=-80, d=2.5),
    "path-edits-02": lambda t: ins(t, 2, T(L, a=-20, d=1.0)),
    "path-edits-03": lambda t: rm(t, 4),
    "path-edits-04": lambda t: s(t, 2, ip=L),
    "path-edits-05": lambda t: [*t, dict(t[2])],
    "path-edits-06": lambda t: [*s(t, 2, v="above"), T(L, a=0, d=2.0)],
    "path-edits-07": lambda t: durations(t, lambda d: 2.0),
    "path-edits-08": lambda t: (t, {"stiff": "high"}),
    "path-edits-09": lambda t: s(s(t, 1, ip=C), 4, ip=C),
    "path-edits-10": lambda t: s(t, 3, a=-95),
    "repetition-01": lambda t: (t, {"rep": (2, 4, 2)}),
    "repetition-02": lambda t: (t, {"guard": "present"}),
    "repetition-03": lambda t: (t, {"guard": "holding"}),
    "repetition-04": lambda t: [*t, *t[1:]],
    "repetition-05": lambda t: (t, {"guard": "present"}),
    "repetition-06": lambda t: (t, {"rep": (1, 4, 2)}),
    "repetition-07": lambda t: (t, {"rep": (2, 4, 2)}),
    "repetition-08": lambda t: [*t, *t],
    "repetition-09": lambda t: (t, {"rep": (2, 4, 2)}),
    "repetition-10": lambda t: (t, {"guard": "present"}),
}
"""The reference answer of each case that accepts an applied edit (id without ``pour-r4-``)."""


def problems() -> list[str]:
    """Every case whose reference answer fails its checks or whose start passes them."""
    return hand_answers.problems(SOURCE, PREFIX, ANSWERS, BEFORE, pouring_plan, twin=True)


if __name__ == "__main__":
    hand_answers.main(problems(), ANSWERS)
