"""Reference answers for round 5 of the cleaning paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/cleaning.yaml``; do not read it while building or tuning a
reader.

What is checked, and how (a right answer must pass its case's checks, the plan the request is
applied to must fail them): :mod:`replan.eval.hand_answers`.

    PYTHONPATH=src python eval/paraphrase/round5/answers_cleaning.py
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from replan.eval import hand_answers
from replan.eval.hand_answers import (
    BE,
    BL,
    BR,
    LE,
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
PREFIX = "clean-r5-"
SOURCE = HERE / "all-cleaning.yaml"


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "relative-02": lambda t: s(t, 3, ip=BR),
    "relative-04": lambda t: [*t, T(BR)],
    "relative-06": lambda t: s(t, 2, d=3.0),
    "relative-08": lambda t: [*t, T(TR)],
    "relative-09": lambda t: s(t, 5, ip=BR),
    "complaints-04": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-03": lambda t: touch(t, 2, 3, 4, 5),
    "repetition-10": lambda t: touch(t, 2, 3, 4, 5),
}
"""The ``before`` requests, applied by hand: the plan each case starts from."""

ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    "typos-01": lambda t: touch(t, 3),
    "typos-02": lambda t: rm(t, 3),
    "typos-03": lambda t: s(t, 4, a=-45),
    "typos-04": lambda t: (t, {"stiff": "low"}),
    "typos-05": lambda t: perm(t, [3, 2, 1, 4, 5]),
    "typos-06": lambda t: s(t, 2, d=3.0),
    "typos-07": lambda t: [T(C), *t],
    "typos-08": lambda t: touch(t, 5),
    "typos-09": lambda t: s(t, 5, ip=BE),
    "typos-10": lambda t: s(t, 3, d=2.4),
    "speech-01": lambda t: touch(t, 2, 3, 4, 5),
    "speech-02": lambda t: touch(t, 4),
    "speech-03": lambda t: s(t, 2, d=2.5),
    "speech-04": lambda t: rm(t, 1),
    "speech-05": lambda t: [dict(x, a=0) for x in t],
    "speech-06": lambda t: (t, {"stiff": "low"}),
    "speech-07": lambda t: s(t, 1, ip=C),
    "speech-08": lambda t: ins(t, 3, T(BR, "touching")),
    "speech-09": lambda t: durations(t, lambda d: d * 0.7),
    "speech-10": lambda t: touch(t, 3, 5),
    "number-words-01": lambda t: s(t, 5, a=45),
    "number-words-02": lambda t: s(t, 2, d=3.5),
    "number-words-03": lambda t: rm(t, 2, 3),
    "number-words-04": lambda t: s(t, 4, d=1.2),
    "number-words-05": lambda t: s(t, 3, a=-90),
    "number-words-06": lambda t: [*t, T(TR, "touching")],
    "number-words-07": lambda t: s(t, 2, d=2.0),
    "number-words-08": lambda t: perm(t, [1, 2, 5, 4, 3]),
    "number-words-09": lambda t: s(t, 4, a=135),
    "number-words-10": lambda t: durations(t, lambda d: d * 12.0 / 9.2),
    "negation-01": lambda t: touch(t, 3, 5),
    "negation-02": lambda t: rm(t, 2),
    "negation-03": lambda t: s(t, 3, d=3.0),
    "negation-04": lambda t: (t, {"stiff": "low"}),
    "negation-05": lambda t: s(t, 4, ip=BL),
    "negation-06": lambda t: s(t, 1, ip=C),
    "negation-07": lambda t: s(t, 5, a=0),
    "negation-08": lambda t: touch(t, 2, 4),
    "negation-09": lambda t: touch(t, 2, 3, 4, 5),
    "negation-10": lambda t: s(t, 3, ip=BE),
    "relative-01": lambda t: s(t, 2, d=2.0),
    "relative-02": lambda t: touch(t, 3),
    "relative-03": lambda t: touch(t, 3),
    "relative-04": lambda t: touch(t, 6),
    "relative-05": lambda t: s(t, 5, ip=TL),
    "relative-06": lambda t: s(s(t, 2, d=2.2), 4, d=3.0),
    "relative-07": lambda t: touch(t, 2),
    "relative-08": lambda t: perm(t, [6, 1, 2, 3, 4, 5]),
    "relative-09": lambda t: touch(t, 5),
    "relative-10": lambda t: rm(t, 4),
    "two-intents-01": lambda t: s(touch(t, 2), 4, d=2.6),
    "two-intents-02": lambda t: s(t, 2, ip=BR),
    "two-intents-03": lambda t: (touch(t, 3), {"stiff": "low"}),
    "two-intents-04": lambda t: s(s(t, 2, d=1.6), 3, d=2.2),
    "two-intents-05": lambda t: touch(rm(t, 1), 1, 2, 3, 4),
    "two-intents-06": lambda t: [*s(t, 4, ip=BE), T(C)],
    "two-intents-07": lambda t: s(t, 5, a=0, d=3.0),
    "two-intents-08": lambda t: (touch(t, 3, 5), {"stiff": "low"}),
    "two-intents-09": lambda t: [*t, T(BL), T(BL, "touching")],
    "two-intents-10": lambda t: s(s(t, 2, d=1.6), 4, ip=RE),
    "politeness-01": lambda t: touch(t, 3),
    "politeness-02": lambda t: (t, {"stiff": "low"}),
    "politeness-03": lambda t: s(t, 5, d=2.5),
    "politeness-04": lambda t: [*t, T(BR, "touching")],
    "politeness-05": lambda t: s(t, 4, ip=C),
    "politeness-06": lambda t: rm(t, 4),
    "politeness-07": lambda t: s(t, 2, a=0),
    "politeness-08": lambda t: s(t, 1, d=3.0),
    "politeness-09": lambda t: ins(t, 4, T(BE)),
    # a boustrophedon in contact: top row left to right, down the right edge, the middle row back,
    # the bottom row to the right
    "politeness-10": lambda t: ([T(TL), *(T(ip, "touching") for ip in (TL, TR, RE, LE, BL, BR))], {"stiff": "low"}),
    "complaints-01": lambda t: touch(t, 3),
    "complaints-02": lambda t: touch(t, 2, 3, 4, 5),
    "complaints-03": lambda t: s(t, 1, d=1.4),
    "complaints-04": lambda t: [*t, T(BR, "touching"), T(BL, "touching")],
    "complaints-05": lambda t: s(t, 2, d=1.5),
    "complaints-06": lambda t: (t, {"stiff": "low"}),
    "complaints-07": lambda t: rm(t, 1),
    "complaints-08": lambda t: [dict(x, a=0) for x in t],
    "complaints-09": lambda t: [*t, T(RE)],
    "complaints-10": lambda t: ins(t, 4, T(C)),
    "quantities-01": lambda t: s(t, 2, d=1.1),
    "quantities-02": lambda t: durations(t, lambda d: d + 0.5),
    "quantities-03": lambda t: s(t, 3, d=2.4),
    "quantities-04": lambda t: s(t, 4, a=30),
    "quantities-05": lambda t: durations(t, lambda d: d * 7.2 / 9.2),
    "quantities-06": lambda t: s(t, 1, d=1.8),
    "quantities-07": lambda t: s(t, 4, d=1.92),
    "quantities-08": lambda t: s(t, 2, d=3.0),
    "quantities-09": lambda t: s(t, 5, d=0.9),
    "quantities-10": lambda t: s(t, 3, d=1.75),
    "path-edits-01": lambda t: perm(t, [1, 2, 5, 4, 3]),
    "path-edits-02": lambda t: ins(t, 2, T(BR, "touching")),
    "path-edits-03": lambda t: s(s(s(t, 3, a=0), 4, a=0), 5, a=0),
    "path-edits-04": lambda t: touch(t, 2, 3, 4),
    "path-edits-05": lambda t: perm(t, [2, 3, 4, 5, 1]),
    "path-edits-06": lambda t: s(t, 4, ip=BR, v="touching"),
    "path-edits-07": lambda t: ins(t, 4, dict(t[2])),
    "path-edits-08": lambda t: [*rm(t, 4, 5), T(TL, "touching")],
    "path-edits-09": lambda t: s(s(t, 1, d=1.0), 2, d=1.0),
    "path-edits-10": lambda t: s(t, 3, ip=BE, v="touching"),
    "repetition-01": lambda t: (t, {"rep": (1, 5, 3)}),
    "repetition-02": lambda t: (t, {"rep": (2, 4, 2)}),
    "repetition-03": lambda t: (t, {"rep": (2, 5, 2)}),
    "repetition-04": lambda t: (t, {"guard": "present"}),
    "repetition-05": lambda t: (t, {"rep": (4, 5, 3)}),
    "repetition-06": lambda t: ins(t, 4, dict(t[2])),
    "repetition-07": lambda t: [*t, dict(t[2]), dict(t[3])],
    "repetition-08": lambda t: (t, {"rep": (4, 5, 5)}),
    "repetition-09": lambda t: [*t, dict(t[0])],
    "repetition-10": lambda t: (t, {"rep": (2, 5, 2)}),
}
"""The reference answer of each case that accepts an applied edit (id without ``clean-r5-``)."""

ALTERNATIVES: dict[str, Callable[[list[TP]], Answer]] = {
    "typos-01": lambda t: s(t, 3, v="below"),
    "speech-01": lambda t: touch(t, 1, 2, 3, 4, 5),
    "negation-01": lambda t: s(touch(t, 5), 3, v="above"),
    "complaints-01": lambda t: s(t, 3, v="above"),
    "complaints-02": lambda t: touch(t, 1, 2, 3, 4, 5),
    "complaints-07": lambda t: (rm(t, 1), {"stiff": "low"}),
    "complaints-09": lambda t: s(t, 5, ip=RE),
    "complaints-10": lambda t: s(t, 3, ip=C),
    "number-words-10": lambda t: s(t, 1, d=4.8),
    "quantities-05": lambda t: s(s(t, 2, d=1.2), 1, d=1.0),
    "quantities-07": lambda t: s(t, 4, d=2.0),
    "repetition-01": lambda t: [*t, *(dict(x) for x in t[1:]), *(dict(x) for x in t[1:])],
    "repetition-02": lambda t: [*t[:4], *(dict(x) for x in t[1:4]), t[4]],
    "repetition-03": lambda t: (t, {"rep": (1, 5, 2)}),
    "repetition-05": lambda t: (t, {"rep": (4, 5, 4)}),
    "repetition-10": lambda t: [*t, *(dict(x) for x in t[1:])],
}
"""A second right answer for cases that accept more than one reading or way of doing it: each must
pass its case's checks too."""


def problems() -> list[str]:
    """Every case whose reference answer (or alternative answer) fails its checks, or whose start
    passes them."""
    return hand_answers.all_problems(SOURCE, PREFIX, ANSWERS, ALTERNATIVES, BEFORE, cleaning_plan)


if __name__ == "__main__":
    hand_answers.main(problems(), ANSWERS)
