"""Reference answers for round 4 of the cleaning paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/cleaning.yaml``; do not read it while building or tuning a
reader.

What is checked, and how (a right answer must pass its case's checks, the plan the request is
applied to must fail them): :mod:`replan.eval.hand_answers`.

    PYTHONPATH=src python eval/paraphrase/round4/answers_cleaning.py
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from replan.eval import hand_answers
from replan.eval.hand_answers import (
    BE,
    BL,
    BR,
    RE,
    TL,
    TP,
    TR,
    Answer,
    C,
    T,
    cleaning_plan,
    durations,
    ins,
    perm,
    rm,
    s,
    touch,
)

HERE = Path(__file__).resolve().parent
PREFIX = "clean-r4-"
SOURCE = HERE / "all-cleaning.yaml"


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "relative-03": lambda t: s(t, 4, ip=BL),
    "relative-06": lambda t: [*t, T(BR, "touching")],
    "relative-09": lambda t: [*t, T(C)],
    "complaints-05": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-03": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-10": lambda t: touch(t, 2, 3, 4, 5),
}
"""The ``before`` requests, applied by hand: the plan each case starts from."""

ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    "typos-01": lambda t: (t, {"stiff": "high"}),
    "typos-02": lambda t: perm(t, [1, 2, 3, 5, 4]),
    "typos-03": lambda t: rm(t, 2),
    "typos-04": lambda t: touch(t, 1, 2, 3, 4, 5),
    "typos-05": lambda t: s(t, 3, a=0),
    "typos-06": lambda t: s(t, 1, d=1.0),
    "typos-07": lambda t: [*t, T(BE, "touching")],
    "typos-08": lambda t: (t, {"stiff": "low"}),
    "typos-09": lambda t: s(t, 5, ip=BR),
    "typos-10": lambda t: durations(t, lambda d: d * 0.75),
    "speech-01": lambda t: touch(t, 5),
    "speech-02": lambda t: rm(t, 3),
    "speech-03": lambda t: (t, {"stiff": "low"}),
    "speech-04": lambda t: s(t, 4, d=3.0),
    "speech-05": lambda t: ins(t, 4, T(C, "touching")),
    "speech-06": lambda t: s(t, 1, d=1.2),
    "speech-07": lambda t: s(t, 2, a=-90),
    "speech-08": lambda t: s(t, 2, ip=BR),
    "speech-09": lambda t: touch(t, 2, 3, 4, 5),
    "speech-10": lambda t: s(t, 5, v="above"),
    "number-words-01": lambda t: s(t, 5, d=2.5),
    "number-words-02": lambda t: s(t, 3, a=30),
    "number-words-03": lambda t: s(t, 2, d=1.5),
    "number-words-04": lambda t: rm(t, 4, 5),
    "number-words-05": lambda t: s(t, 4, ip=BR),
    "number-words-06": lambda t: durations(t, lambda d: 3.0),
    "number-words-07": lambda t: perm(t, [3, 2, 1, 4, 5]),
    "number-words-08": lambda t: s(t, 1, a=-60),
    "number-words-09": lambda t: s(t, 5, d=0.5),
    "number-words-10": lambda t: [*t, T(BL, "touching")],
    "negation-01": lambda t: touch(t, 3),
    "negation-02": lambda t: s(t, 4, a=0),
    "negation-03": lambda t: touch(t, 2),
    "negation-04": lambda t: (t, {"stiff": "low"}),
    "negation-05": lambda t: touch(t, 4),
    "negation-06": lambda t: rm(t, 3),
    "negation-07": lambda t: rm(t, 1),
    "negation-08": lambda t: s(t, 3, d=3.0),
    "negation-09": lambda t: s(t, 4, ip=RE),
    "negation-10": lambda t: [dict(x, a=0) for x in t],
    "relative-01": lambda t: s(t, 2, d=2.5),
    "relative-02": lambda t: touch(t, 4),
    "relative-03": lambda t: touch(t, 4),
    "relative-04": lambda t: s(t, 2, d=2.0),
    "relative-05": lambda t: touch(t, 2),
    "relative-06": lambda t: [*t, T(TR, "touching")],
    "relative-07": lambda t: s(t, 5, a=0),
    "relative-08": lambda t: touch(t, 3),
    "relative-09": lambda t: s(t, 6, d=3.0),
    "relative-10": lambda t: s(t, 4, ip=BL),
    "two-intents-01": lambda t: s(touch(t, 3), 5, a=45),
    "two-intents-02": lambda t: (s(t, 2, d=3.0), {"stiff": "low"}),
    "two-intents-03": lambda t: s(rm(t, 5), 1, d=3.0),
    "two-intents-04": lambda t: s(s(t, 3, d=1.2), 5, d=2.4),
    "two-intents-05": lambda t: s(s(t, 4, ip=BL), 5, ip=BR),
    "two-intents-06": lambda t: (touch(t, 3, 5), {"stiff": "low"}),
    "two-intents-07": lambda t: [*s(t, 2, a=0), T(C)],
    "two-intents-08": lambda t: s(t, 1, ip=TR, d=1.0),
    "two-intents-09": lambda t: touch(perm(t, [2, 1, 3, 4, 5]), 3),
    "two-intents-10": lambda t: ins(touch(t, 4), 5, T(BR)),
    "politeness-01": lambda t: s(t, 2, d=2.0),
    "politeness-02": lambda t: (t, {"stiff": "low"}),
    "politeness-03": lambda t: touch(t, 3),
    "politeness-04": lambda t: s(t, 5, ip=BE),
    "politeness-05": lambda t: [*t, T(C)],
    "politeness-06": lambda t: s(s(t, 2, d=2.0), 4, d=2.0),
    "politeness-07": lambda t: s(t, 5, a=-45),
    "politeness-08": lambda t: touch(t, 4),
    "politeness-09": lambda t: durations(t, lambda d: d * 0.8),
    "politeness-10": lambda t: s(t, 5, d=2.8),
    "complaints-01": lambda t: touch(t, 3),
    "complaints-02": lambda t: touch(t, 2, 3, 4, 5),
    "complaints-03": lambda t: s(t, 2, d=3.0),
    "complaints-04": lambda t: s(t, 1, d=1.0),
    "complaints-05": lambda t: [*t, T(BR, "touching")],
    "complaints-06": lambda t: touch(t, 5),
    "complaints-07": lambda t: s(t, 2, d=2.5),
    "complaints-08": lambda t: s(t, 3, ip=BR),
    "complaints-09": lambda t: s(t, 4, a=15),
    "complaints-10": lambda t: (t, {"stiff": "high"}),
    "quantities-01": lambda t: s(t, 3, d=2.75),
    "quantities-02": lambda t: s(t, 2, d=1.1),
    "quantities-03": lambda t: s(t, 4, a=65),
    "quantities-04": lambda t: durations(t, lambda d: round(d - 0.4, 2)),
    "quantities-05": lambda t: durations(t, lambda d: d * 8.0 / 9.5),
    "quantities-06": lambda t: s(t, 5, d=2.05),
    "quantities-07": lambda t: s(t, 2, d=3.0),
    "quantities-08": lambda t: s(t, 1, d=1.4),
    "quantities-09": lambda t: s(t, 5, a=60),
    "quantities-10": lambda t: s(s(s(t, 3, d=1.5), 4, d=1.5), 5, d=1.5),
    "path-edits-01": lambda t: perm(t, [5, 4, 3, 2, 1]),
    "path-edits-02": lambda t: ins(t, 4, T(BL, "touching")),
    "path-edits-03": lambda t: ins(t, 4, T(BR)),
    "path-edits-04": lambda t: [T(C), *t],
    "path-edits-05": lambda t: perm(t, [2, 1, 3, 4, 5]),
    "path-edits-06": lambda t: [*rm(t, 4, 5), T(BR)],
    "path-edits-07": lambda t: ins(t, 3, T(BE, "touching")),
    "path-edits-08": lambda t: [*t, T(TL)],
    "path-edits-09": lambda t: rm(t, 2, 3, 4),
    "path-edits-10": lambda t: ins(t, 5, dict(t[3])),
    "repetition-01": lambda t: (t, {"rep": (1, 5, 2)}),
    "repetition-02": lambda t: (t, {"rep": (3, 5, 3)}),
    "repetition-03": lambda t: (t, {"rep": (2, 5, 2)}),
    "repetition-04": lambda t: (t, {"guard": True}),
    "repetition-05": lambda t: (t, {"rep": (3, 4, 4)}),
    "repetition-06": lambda t: (t, {"rep": (2, 3, 2)}),
    "repetition-07": lambda t: (t, {"rep": (2, 5, 10)}),
    "repetition-08": lambda t: [*t, *(dict(x) for x in t[3:5])],
    "repetition-09": lambda t: [*t, dict(t[4]), dict(t[4])],
    "repetition-10": lambda t: (t, {"rep": (2, 5, 3)}),
}
"""The reference answer of each case that accepts an applied edit (id without ``clean-r4-``)."""


def problems() -> list[str]:
    """Every case whose reference answer fails its checks or whose start passes them."""
    return hand_answers.problems(SOURCE, PREFIX, ANSWERS, BEFORE, cleaning_plan)


if __name__ == "__main__":
    hand_answers.main(problems(), ANSWERS)
