"""Reference answers for round 3 of the cleaning paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/cleaning.yaml``; do not read it while building or tuning a
reader.

What is checked, and how (a right answer must pass its case's checks, the plan the request is
applied to must fail them): :mod:`replan.eval.hand_answers`.

    PYTHONPATH=src python eval/paraphrase/round3/answers_cleaning.py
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
    durations,
    ins,
    perm,
    rm,
    s,
    touch,
)

HERE = Path(__file__).resolve().parent
PREFIX = "clean-r3-"
SOURCE = HERE / "all-cleaning.yaml"


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "relative-03": lambda t: [*t, T(BR, "touching")],
    "relative-06": lambda t: s(t, 5, ip=TR),
    "relative-10": lambda t: ins(t, 4, T(C)),
    "complaints-02": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-01": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-08": lambda t: touch(t, 2, 3, 4, 5),
}
"""The ``before`` requests, applied by hand: the plan each case starts from."""

ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    "typos-01": lambda t: touch(t, 5),
    "typos-02": lambda t: s(t, 2, ip=BR),
    "typos-03": lambda t: (t, {"stiff": "low"}),
    "typos-04": lambda t: touch(t, 3),
    "typos-05": lambda t: rm(t, 5),
    "typos-06": lambda t: s(t, 4, d=3.0),
    "typos-07": lambda t: [*t, T(BL, "touching")],
    "typos-08": lambda t: [dict(x, a=90) for x in t],
    "typos-09": lambda t: perm(t, [2, 1, 3, 4, 5]),
    "typos-10": lambda t: s(s(t, 4, d=1.0), 5, d=1.0),
    "speech-01": lambda t: (t, {"stiff": "high"}),
    "speech-02": lambda t: touch(t, 3),
    "speech-03": lambda t: [T(C), *t],
    "speech-04": lambda t: rm(t, 3),
    "speech-05": lambda t: s(t, 1, d=3.0),
    "speech-06": lambda t: s(t, 2, a=0),
    "speech-07": lambda t: touch(t, 2, 4),
    "speech-08": lambda t: [*t, T(BR, "touching")],
    "speech-09": lambda t: s(t, 4, a=15),
    "speech-10": lambda t: perm(t, [1, 4, 3, 2, 5]),
    "number-words-01": lambda t: s(t, 5, d=3.5),
    "number-words-02": lambda t: s(s(s(t, 1, a=30), 2, a=30), 3, a=30),
    "number-words-03": lambda t: rm(t, 4, 5),
    "number-words-04": lambda t: s(t, 2, d=0.5),
    "number-words-05": lambda t: ins(t, 2, T(C)),
    "number-words-06": lambda t: s(t, 3, a=-90),
    "number-words-07": lambda t: s(s(s(t, 3, d=1.0), 4, d=1.0), 5, d=1.0),
    "number-words-08": lambda t: s(t, 1, d=6.0),
    "number-words-09": lambda t: s(t, 4, ip=BR),
    "number-words-10": lambda t: rm(t, 2, 3, 4),
    "negation-01": lambda t: touch(t, 2, 3, 4, 5),
    "negation-02": lambda t: s(t, 5, v="above"),
    "negation-03": lambda t: s(t, 5, a=0),
    "negation-04": lambda t: s(t, 3, ip=BR),
    "negation-05": lambda t: s(t, 2, d=2.5),
    "negation-06": lambda t: (t, {"stiff": "low"}),
    "negation-07": lambda t: touch(t, 2),
    "negation-08": lambda t: s(t, 5, ip=C),
    "negation-09": lambda t: rm(t, 4),
    "negation-10": lambda t: s(t, 1, a=30),
    "relative-01": lambda t: s(t, 4, ip=BE),
    "relative-02": lambda t: touch(t, 3),
    "relative-03": lambda t: s(t, 6, ip=BL),
    "relative-04": lambda t: s(t, 4, d=2.2),
    "relative-05": lambda t: s(t, 4, a=-45),
    "relative-06": lambda t: touch(t, 5),
    "relative-07": lambda t: touch(t, 4),
    "relative-08": lambda t: perm(t, [5, 2, 3, 4, 1]),
    "relative-09": lambda t: [*t, T(TL)],
    "relative-10": lambda t: touch(t, 4),
    "two-intents-01": lambda t: (s(t, 1, d=1.0), {"stiff": "low"}),
    "two-intents-02": lambda t: s(touch(t, 5), 1, ip=TR),
    "two-intents-03": lambda t: s(s(t, 2, d=2.5), 3, d=1.0),
    "two-intents-04": lambda t: s(rm(t, 4), 4, ip=BR),
    "two-intents-05": lambda t: (touch(t, 2, 3, 4, 5), {"stiff": "low"}),
    "two-intents-06": lambda t: [*t, T(BL), T(BL, "touching")],
    "two-intents-07": lambda t: s(s(touch(t, 4, 5), 4, a=0), 5, a=0),
    "two-intents-08": lambda t: durations(perm(t, [2, 1, 3, 4, 5]), lambda d: d + 1),
    "two-intents-09": lambda t: s(t, 1, ip=C, v="touching"),
    "two-intents-10": lambda t: ([*t, T(BR, "touching")], {"stiff": "high"}),
    "politeness-01": lambda t: touch(t, 2),
    "politeness-02": lambda t: s(t, 4, d=1.0),
    "politeness-03": lambda t: s(t, 3, ip=BR),
    "politeness-04": lambda t: rm(t, 3),
    "politeness-05": lambda t: (t, {"stiff": "low"}),
    "politeness-06": lambda t: s(t, 5, a=0),
    "politeness-07": lambda t: s(t, 5, d=2.5),
    "politeness-08": lambda t: [*t, T(BE, "touching")],
    "politeness-09": lambda t: s(t, 1, d=1.0),
    "politeness-10": lambda t: touch(t, 2, 3, 4, 5),
    "complaints-01": lambda t: touch(t, 3, 5),
    "complaints-02": lambda t: [*t, T(BR, "touching")],
    "complaints-03": lambda t: s(t, 4, d=1.0),
    "complaints-04": lambda t: (t, {"stiff": "low"}),
    "complaints-05": lambda t: s(t, 5, a=45),
    "complaints-06": lambda t: touch(t, 2, 3, 4),
    "complaints-07": lambda t: s(t, 1, d=3.0),
    "complaints-08": lambda t: s(t, 1, d=1.0),
    "complaints-09": lambda t: touch(t, 4),
    "complaints-10": lambda t: durations(t, lambda d: d / 2),
    "quantities-01": lambda t: s(t, 3, d=1.5),
    "quantities-02": lambda t: s(s(t, 4, d=2.1), 5, d=2.3),
    "quantities-03": lambda t: s(t, 4, a=90),
    "quantities-04": lambda t: s(s(t, 1, d=1.0), 3, d=1.0),
    "quantities-05": lambda t: s(t, 1, d=0.75),
    "quantities-06": lambda t: s(t, 2, d=1.0),
    "quantities-07": lambda t: s(t, 5, a=30),
    "quantities-08": lambda t: durations(t, lambda d: 2 * d),
    "quantities-09": lambda t: s(t, 1, d=2.5),
    "quantities-10": lambda t: s(s(t, 1, d=1.2), 2, d=1.2),
    "path-edits-01": lambda t: s(t, 4, ip=BL, v="touching"),
    "path-edits-02": lambda t: ins(t, 2, T(BR, "touching")),
    "path-edits-03": lambda t: perm(t, [5, 4, 3, 2, 1]),
    "path-edits-04": lambda t: perm(t, [1, 2, 4, 3, 5]),
    "path-edits-05": lambda t: [*rm(t, 4, 5), T(BE)],
    "path-edits-06": lambda t: perm(t, [2, 3, 4]),
    "path-edits-07": lambda t: [*t, dict(t[2])],
    "path-edits-08": lambda t: touch(t, 3, 5),
    "path-edits-09": lambda t: rm(t, 2),
    "path-edits-10": lambda t: [T(TL), *t],
    "repetition-01": lambda t: (t, {"rep": (2, 5, 2)}),
    "repetition-02": lambda t: (t, {"rep": (2, 4, 4)}),
    "repetition-03": lambda t: [*t, *(dict(x) for x in t[2:5])],
    "repetition-04": lambda t: (t, {"guard": True}),
    "repetition-05": lambda t: (t, {"rep": (1, 5, 3)}),
    "repetition-06": lambda t: [*t[:3], *t[:3], *t[3:]],
    "repetition-07": lambda t: [*t, *t],
    "repetition-08": lambda t: (t, {"rep": (2, 5, 3)}),
    "repetition-09": lambda t: (t, {"rep": (2, 5, 2)}),
    "repetition-10": lambda t: (t, {"rep": (2, 4, 3)}),
}
"""The reference answer of each case that accepts an applied edit (id without ``clean-r3-``)."""


def problems() -> list[str]:
    """Every case whose reference answer fails its checks or whose start passes them."""
    return hand_answers.problems(SOURCE, PREFIX, ANSWERS, BEFORE, cleaning_plan)


if __name__ == "__main__":
    hand_answers.main(problems(), ANSWERS)
