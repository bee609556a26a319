"""Reference answers for round 5 of the pouring paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/pouring.yaml``; do not read it while building or tuning a
reader.

What is checked, and how (a right answer must pass its case's checks, the plan the request is
applied to must fail them): :mod:`replan.eval.hand_answers`. The twin checks (poured / spilled ml,
collisions) are judged in the digital twin, so this script needs ``replan.sim`` (MuJoCo).

    PYTHONPATH=src python eval/paraphrase/round5/answers_pouring.py
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from replan.eval import hand_answers
from replan.eval.hand_answers import TP, Answer, C, L, R, T, copies, durations, ins, pouring_plan, rm, s

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "all-pouring.yaml"
PREFIX = "pour-r5-"


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "negation-08": lambda t: s(t, 2, d=3.0),
    "relative-03": lambda t: s(t, 2, a=-60),
    "relative-04": lambda t: s(t, 4, d=3.0),
    "relative-07": lambda t: s(t, 2, v="above"),
    "relative-08": lambda t: ins(t, 5, T(C, a=0, d=1.5)),
    "complaints-05": lambda t: s(t, 3, a=-110),
    "repetition-05": lambda t: s(t, 2, v="above"),
    "repetition-09": lambda t: s(t, 3, a=-75),
}

ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    # typos
    "typos-01": lambda t: s(t, 3, a=-85),
    "typos-02": lambda t: s(t, 4, d=1.5),
    "typos-03": lambda t: s(t, 3, a=-80),
    "typos-04": lambda t: s(t, 2, v="above"),
    "typos-05": lambda t: (t, {"stiff": "high"}),
    "typos-06": lambda t: s(t, 1, d=3.0),
    "typos-07": lambda t: s(t, 4, ip=C),
    "typos-08": lambda t: s(t, 3, d=3.0),
    "typos-09": lambda t: durations(t, lambda d: 2.0),
    "typos-10": lambda t: s(t, 4, ip=R),
    # speech
    "speech-01": lambda t: s(t, 4, d=3.0),
    "speech-02": lambda t: s(t, 3, a=-95),
    "speech-03": lambda t: s(t, 2, v="above"),
    "speech-04": lambda t: s(t, 1, d=1.5),
    "speech-05": lambda t: s(t, 3, a=-95),
    "speech-06": lambda t: rm(t, 2),
    "speech-07": lambda t: durations(t, lambda d: d * 0.75),
    "speech-08": lambda t: (t, {"stiff": "low"}),
    "speech-09": lambda t: s(t, 1, d=4.0),
    "speech-10": lambda t: s(t, 2, a=-70),
    # number_words
    "number-words-01": lambda t: s(t, 3, a=-80),
    "number-words-02": lambda t: s(t, 1, d=3.5),
    "number-words-03": lambda t: s(t, 4, d=1.5),
    "number-words-04": lambda t: s(t, 2, a=-60),
    "number-words-05": lambda t: s(t, 4, d=5.0),
    "number-words-06": lambda t: [*t, T(C, a=0, d=1.0)],
    "number-words-07": lambda t: s(t, 3, a=-100),
    "number-words-08": lambda t: s(s(t, 2, d=2.5), 3, d=2.5),
    "number-words-09": lambda t: s(t, 3, a=-75),
    "number-words-10": lambda t: s(t, 4, d=1.5),
    # negation
    "negation-01": lambda t: s(t, 2, d=3.0),
    "negation-02": lambda t: (t, {"stiff": "high"}),
    "negation-03": lambda t: s(t, 3, a=-80),
    "negation-04": lambda t: (t, {"stiff": "low"}),
    "negation-05": lambda t: s(t, 3, d=3.0),
    "negation-06": lambda t: s(t, 1, ip=C),
    "negation-07": lambda t: s(t, 2, v="above"),
    "negation-08": lambda t: s(s(t, 2, d=2.0), 3, d=3.0),
    "negation-09": lambda t: s(t, 4, ip=R),
    "negation-10": lambda t: s(t, 3, a=-80),
    # relative
    "relative-01": lambda t: s(t, 4, d=3.0),
    "relative-02": lambda t: s(t, 3, d=3.0),
    "relative-03": lambda t: s(t, 3, a=-95),
    "relative-04": lambda t: s(t, 1, d=3.0),
    "relative-05": lambda t: s(t, 3, d=2.5),
    "relative-06": lambda t: s(t, 2, d=1.0),
    "relative-07": lambda t: [*t, T(L, a=0, d=2.5)],
    "relative-08": lambda t: s(t, 5, ip=R),
    "relative-09": lambda t: s(t, 3, a=-80),
    "relative-10": lambda t: s(s(t, 2, d=1.5), 3, d=1.5),
    # two_intents
    "two-intents-01": lambda t: s(s(t, 3, a=-80), 1, d=2.0),
    "two-intents-02": lambda t: s(s(t, 1, d=3.5), 4, d=1.5),
    "two-intents-03": lambda t: (rm(t, 2), {"stiff": "high"}),
    "two-intents-04": lambda t: [*s(t, 2, v="above"), T(L, a=0, d=2.5)],
    "two-intents-05": lambda t: s(t, 3, a=-85, d=3.0),
    "two-intents-06": lambda t: (s(t, 3, a=-95), {"stiff": "low"}),
    "two-intents-07": lambda t: s(s(t, 3, ip=C), 4, d=2.0),
    "two-intents-08": lambda t: s(s(t, 1, d=2.0), 4, d=2.0),
    "two-intents-09": lambda t: s(s(t, 2, a=-30), 3, a=-95),
    "two-intents-10": lambda t: (s(s(t, 1, d=2.0), 4, d=2.0), {"stiff": "high"}),
    # politeness
    "politeness-01": lambda t: s(t, 3, a=-95),
    "politeness-02": lambda t: (t, {"stiff": "low"}),
    "politeness-03": lambda t: s(t, 4, d=3.0),
    "politeness-04": lambda t: s(t, 3, a=-95),
    "politeness-05": lambda t: s(s(t, 2, ip=C), 3, ip=C),
    "politeness-06": lambda t: s(t, 4, d=3.5),
    "politeness-07": lambda t: s(t, 2, d=1.0),
    "politeness-08": lambda t: ins(t, 2, T(C, a=0, d=1.0)),
    "politeness-09": lambda t: (t, {"stiff": "high"}),
    "politeness-10": lambda t: s(t, 3, a=-95),
    # complaints
    "complaints-01": lambda t: s(t, 3, a=-95),
    "complaints-02": lambda t: durations(t, lambda d: d * 0.7),
    "complaints-03": lambda t: s(t, 2, v="above"),
    "complaints-04": lambda t: s(t, 4, d=3.5),
    "complaints-05": lambda t: s(t, 3, a=-90),
    "complaints-06": lambda t: (t, {"stiff": "low"}),
    "complaints-07": lambda t: s(t, 3, d=3.0),
    "complaints-08": lambda t: rm(t, 2),
    "complaints-09": lambda t: s(t, 3, a=-80),
    "complaints-10": lambda t: s(t, 4, d=1.5),
    # quantities
    "quantities-01": lambda t: s(t, 3, a=-95),
    "quantities-02": lambda t: s(t, 3, a=-75),
    "quantities-03": lambda t: s(t, 3, a=-98),
    "quantities-04": lambda t: s(t, 3, a=-75),
    "quantities-05": lambda t: s(t, 1, d=3.75),
    "quantities-06": lambda t: durations(t, lambda d: d / 2),
    "quantities-07": lambda t: s(t, 3, d=3.0),
    "quantities-08": lambda t: s(t, 3, a=-75),
    "quantities-09": lambda t: s(t, 3, a=-98),
    "quantities-10": lambda t: s(t, 2, a=-60),
    # path_edits
    "path-edits-01": lambda t: ins(t, 2, T(C, a=0, d=1.0)),
    "path-edits-02": lambda t: [t[0], t[2], t[1], t[3]],
    "path-edits-03": lambda t: rm(t, 4),
    "path-edits-04": lambda t: [*t, T(L, a=0, d=2.5)],
    "path-edits-05": lambda t: s(t, 3, ip=C),
    "path-edits-06": lambda t: ins(t, 4, dict(t[2])),
    "path-edits-07": lambda t: ins(t, 4, T(L, a=-45, d=1.5)),
    "path-edits-08": lambda t: s(t, 2, v="above"),
    "path-edits-09": lambda t: s(t, 1, ip=C, d=2.0),
    "path-edits-10": lambda t: s(s(t, 2, ip=L), 3, ip=L),
    # repetition
    "repetition-01": lambda t: copies(t, 2, 3),
    "repetition-02": lambda t: (t, {"rep": (1, 4, 3)}),
    "repetition-03": lambda t: copies(t, 2, 3),
    "repetition-04": lambda t: (t, {"rep": (2, 4, 2)}),
    "repetition-05": lambda t: copies(t, 1, 3),
    "repetition-06": lambda t: copies(t, 2, 4),
    "repetition-07": lambda t: copies(t, 2, 3, 3),
    "repetition-08": lambda t: copies(t, 2, 4),
    "repetition-09": lambda t: (t, {"rep": (2, 3, 3)}),
    "repetition-10": lambda t: (t, {"rep": (1, 4, 2), "stiff": "high"}),
}


def problems() -> list[str]:
    return hand_answers.problems(SOURCE, PREFIX, ANSWERS, BEFORE, pouring_plan, twin=True)


if __name__ == "__main__":
    hand_answers.main(problems(), ANSWERS)
