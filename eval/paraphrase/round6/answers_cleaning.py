"""Reference answers for round 6 of the cleaning paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/cleaning.yaml``; do not read it while building or tuning a
reader.

What is checked, and how (a right answer must pass its case's checks, the plan the request is
applied to must fail them): :mod:`replan.eval.hand_answers`.

    PYTHONPATH=src python eval/paraphrase/round6/answers_cleaning.py
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from replan.eval import hand_answers
from replan.eval.hand_answers import (
    BE,
    BL,
    BR,
    TL,
    TP,
    TR,
    Answer,
    C,
    T,
    cleaning_plan,
    copies,
    durations,
    ins,
    perm,
    rm,
    s,
    touch,
)

HERE = Path(__file__).resolve().parent
PREFIX = "clean-r6-"
SOURCE = HERE / "all-cleaning.yaml"


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "relative-03": lambda t: [*t, T(BE)],
    "relative-04": lambda t: s(t, 2, ip=BR),
    "relative-07": lambda t: touch(t, 3),
    "relative-08": lambda t: s(t, 1, d=3.0),
    "relative-10": lambda t: [*t, T(TR)],
    "complaints-08": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-04": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-09": lambda t: touch(t, 2, 3, 4, 5),
}
"""The ``before`` requests, applied by hand: the plan each case starts from."""

ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    "typos-01": lambda t: touch(t, 4),
    "typos-02": lambda t: rm(t, 5),
    "typos-03": lambda t: (t, {"stiff": "low"}),
    "typos-04": lambda t: s(t, 2, d=3.0),
    "typos-05": lambda t: s(t, 5, ip=BR),
    "typos-06": lambda t: touch(t, 3),
    "typos-07": lambda t: s(t, 2, a=90),
    "typos-08": lambda t: [*t, T(BR)],
    "typos-09": lambda t: touch(t, 2, 3, 4, 5),
    "typos-10": lambda t: s(t, 4, d=2.2),
    "speech-01": lambda t: touch(t, 3),
    "speech-02": lambda t: s(t, 2, d=1.5),
    "speech-03": lambda t: (t, {"stiff": "low"}),
    "speech-04": lambda t: rm(t, 4),
    "speech-05": lambda t: [*t, T(C, "touching")],
    "speech-06": lambda t: touch(t, 5),
    "speech-07": lambda t: s(t, 4, a=0),
    "speech-08": lambda t: durations(t, lambda d: round(d * 0.7, 2)),
    "speech-09": lambda t: s(t, 1, ip=BR),
    "speech-10": lambda t: s(t, 2, ip=C),
    "number-words-01": lambda t: s(t, 3, d=2.5),
    "number-words-02": lambda t: s(t, 4, a=30),
    "number-words-03": lambda t: s(t, 5, a=-45),
    "number-words-04": lambda t: s(t, 1, d=3.0),
    "number-words-05": lambda t: rm(t, 2, 3),
    "number-words-06": lambda t: s(t, 2, d=1.7),
    "number-words-07": lambda t: s(t, 1, d=4.0),
    "number-words-08": lambda t: s(t, 5, d=1.2),
    "number-words-09": lambda t: [*t, T(C, "touching")],
    "number-words-10": lambda t: durations(t, lambda d: 2.0),
    "negation-01": lambda t: touch(t, 2, 3, 4, 5),
    "negation-02": lambda t: touch(t, 3),
    "negation-03": lambda t: (t, {"stiff": "high"}),
    "negation-04": lambda t: rm(t, 1),
    "negation-05": lambda t: s(t, 5, a=0),
    "negation-06": lambda t: touch(t, 4),
    "negation-07": lambda t: touch(t, 2, 3, 4, 5),
    "negation-08": lambda t: rm(t, 2),
    "negation-09": lambda t: s(t, 2, a=-45),
    "negation-10": lambda t: s(t, 3, d=3.0),
    "relative-01": lambda t: s(t, 2, d=2.5),
    "relative-02": lambda t: touch(t, 5),
    "relative-03": lambda t: touch(t, 6),
    "relative-04": lambda t: touch(t, 2),
    "relative-05": lambda t: s(t, 4, a=0),
    "relative-06": lambda t: touch(t, 3),
    "relative-07": lambda t: touch(t, 4, 5),
    "relative-08": lambda t: s(t, 1, d=2.0),
    "relative-09": lambda t: touch(t, 1, 2),
    "relative-10": lambda t: perm(t, [1, 2, 3, 4, 6, 5]),
    "two-intents-01": lambda t: s(s(t, 1, d=3.0), 2, d=1.0),
    "two-intents-02": lambda t: (touch(t, 3), {"stiff": "low"}),
    "two-intents-03": lambda t: rm(s(t, 4, ip=BL), 5),
    "two-intents-04": lambda t: touch(t, 1, 2),
    "two-intents-05": lambda t: s(t, 3, a=0, d=3.0),
    "two-intents-06": lambda t: [*rm(t, 5), T(BR)],
    "two-intents-07": lambda t: (touch(t, 1), {"stiff": "high"}),
    "two-intents-08": lambda t: s(s(t, 2, d=2.7), 4, d=1.1),
    "two-intents-09": lambda t: s(s(t, 1, d=1.5), 5, d=2.5),
    "two-intents-10": lambda t: touch(t, 3, 5),
    "politeness-01": lambda t: touch(t, 3),
    "politeness-02": lambda t: (t, {"stiff": "low"}),
    "politeness-03": lambda t: s(t, 2, d=2.0),
    "politeness-04": lambda t: rm(t, 4),
    "politeness-05": lambda t: [*t, T(BR)],
    "politeness-06": lambda t: s(t, 1, d=1.7),
    "politeness-07": lambda t: [dict(x, a=0) for x in t],
    "politeness-08": lambda t: touch(t, 3),
    "politeness-09": lambda t: [*t, T(C, "touching")],
    "politeness-10": lambda t: s(t, 5, d=2.0),
    "complaints-01": lambda t: touch(t, 2, 3, 4, 5),
    "complaints-02": lambda t: touch(t, 3),
    "complaints-03": lambda t: durations(t, lambda d: d / 2),
    "complaints-04": lambda t: (t, {"stiff": "low"}),
    "complaints-05": lambda t: s(t, 5, a=0),
    "complaints-06": lambda t: ins(touch(t, 2, 3, 4), 5, T(TL, "touching")),
    "complaints-07": lambda t: rm(t, 1),
    "complaints-08": lambda t: [*t, T(TR, "touching")],
    "complaints-09": lambda t: s(t, 5, ip=C),
    "complaints-10": lambda t: touch(t, 5),
    "quantities-01": lambda t: s(t, 3, d=2.5),
    "quantities-02": lambda t: durations(t, lambda d: round(d / 2, 2)),
    "quantities-03": lambda t: s(t, 4, a=90),
    "quantities-04": lambda t: s(t, 1, d=2.5),
    "quantities-05": lambda t: s(t, 1, d=1.6),
    "quantities-06": lambda t: s(t, 2, d=3.0),
    "quantities-07": lambda t: s(t, 5, d=1.0),
    "quantities-08": lambda t: s(t, 4, a=90),
    "quantities-09": lambda t: s(t, 2, d=4.5),
    "quantities-10": lambda t: s(s(t, 3, d=2.0), 4, d=2.0),
    "path-edits-01": lambda t: ins(t, 3, T(BR, "touching")),
    "path-edits-02": lambda t: perm(t, [5, 4, 3, 2, 1]),
    "path-edits-03": lambda t: ins(t, 4, T(BR)),
    "path-edits-04": lambda t: s(t, 2, ip=BE),
    "path-edits-05": lambda t: perm(t, [1, 5, 2, 3, 4]),
    "path-edits-06": lambda t: [*t[:3], T(TL, "touching")],
    "path-edits-07": lambda t: [*t, dict(t[2])],
    "path-edits-08": lambda t: ins(t, 4, T(BR, "touching")),
    "path-edits-09": lambda t: [T(BL), T(BL, "touching"), T(BR, "touching")],
    "path-edits-10": lambda t: perm(t, [2, 1, 3, 4, 5]),
    "repetition-01": lambda t: (t, {"rep": (1, 5, 2)}),
    "repetition-02": lambda t: (t, {"rep": (3, 4, 3)}),
    "repetition-03": lambda t: (t, {"rep": (3, 5, 2)}),
    "repetition-04": lambda t: (t, {"rep": (2, 5, 3)}),
    "repetition-05": lambda t: (t, {"rep": (4, 5, 4)}),
    "repetition-06": lambda t: (t, {"guard": True}),
    "repetition-07": lambda t: (t, {"rep": (4, 5, 3)}),
    "repetition-08": lambda t: (t, {"rep": (1, 5, 2)}),
    "repetition-09": lambda t: (t, {"rep": (2, 5, 3)}),
    "repetition-10": lambda t: (t, {"rep": (3, 4, 4)}),
}
"""The plan a careful person would write for each case that accepts an edit."""

ALTERNATIVES: dict[str, Callable[[list[TP]], Answer]] = {
    "number-words-02": lambda t: s(t, 4, a=-30),
    "negation-07": lambda t: touch(t, 1, 2, 3, 4, 5),
    "relative-03": lambda t: s(t, 6, v="below"),
    "politeness-01": lambda t: s(t, 3, v="below"),
    "politeness-05": lambda t: s(t, 5, ip=BR),
    "complaints-01": lambda t: touch(t, 1, 2, 3, 4, 5),
    "complaints-02": lambda t: s(t, 3, v="above"),
    "complaints-07": lambda t: rm(t, 2),
    "complaints-10": lambda t: (t, {"stiff": "low"}),
    "quantities-05": lambda t: s(t, 1, d=1.5),
    "quantities-08": lambda t: s(t, 4, a=-90),
    "path-edits-09": lambda t: [T(BL, "touching"), T(BR, "touching")],
    "repetition-01": lambda t: [*t, *(dict(x) for x in t[1:])],
    "repetition-02": lambda t: copies(t, 3, 4, 3),
    "repetition-03": lambda t: copies(t, 3, 5, 2),
    "repetition-05": lambda t: copies(t, 4, 5, 4),
    "repetition-08": lambda t: [*t, *(dict(x) for x in t)],
    "repetition-10": lambda t: copies(t, 3, 4, 4),
}
"""A second right answer for cases that accept more than one reading or way of doing it: each must
pass its case's checks too."""


def problems() -> list[str]:
    """Every case whose reference answer (or alternative answer) fails its checks, or whose start
    passes them."""
    return hand_answers.all_problems(SOURCE, PREFIX, ANSWERS, ALTERNATIVES, BEFORE, cleaning_plan)


if __name__ == "__main__":
    hand_answers.main(problems(), ANSWERS)
