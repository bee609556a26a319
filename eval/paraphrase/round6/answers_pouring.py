"""Reference answers for round 6 of the pouring paraphrase suite, written by hand by the suite's
author: HELD-OUT CONTENT, like ``heldout/pouring.yaml``; do not read it while building or tuning a
reader.

What is checked, and how (a right answer must pass its case's checks, the plan the request is
applied to must fail them): :mod:`replan.eval.hand_answers`. The twin checks (poured / spilled ml,
collisions) are judged in the digital twin, so this script needs ``replan.sim`` (MuJoCo). For 12
cases with two readings or several ways to do it (a longer TP3 or a held pose, a Repeat node or
copied TPs, moving the last TP or adding one), ``ALTERNATIVES`` holds a second right answer, checked
the same way.

    PYTHONPATH=src python eval/paraphrase/round6/answers_pouring.py
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from replan.eval import hand_answers
from replan.eval.hand_answers import TP, Answer, C, L, R, T, copies, durations, ins, perm, pouring_plan, rm, s

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "all-pouring.yaml"
PREFIX = "pour-r6-"


BEFORE: dict[str, Callable[[list[TP]], list[TP]]] = {
    "relative-04": lambda t: s(t, 3, a=-80),
    "relative-05": lambda t: s(t, 1, d=3.0),
    "relative-08": lambda t: [*t, T(C, a=0, d=2.0)],
    "relative-10": lambda t: s(t, 3, a=-95),
    "complaints-07": lambda t: s(t, 3, a=-110),
    "repetition-05": lambda t: s(t, 3, a=-75),
    "repetition-08": lambda t: s(t, 2, ip=C),
    "repetition-09": lambda t: s(t, 3, a=-75),
}

ANSWERS: dict[str, Callable[[list[TP]], Answer]] = {
    # typos
    "typos-01": lambda t: s(t, 3, a=-95),
    "typos-02": lambda t: (t, {"stiff": "low"}),
    "typos-03": lambda t: s(t, 1, d=4.0),
    "typos-04": lambda t: s(t, 3, a=-95),
    "typos-05": lambda t: s(t, 2, v="above"),
    "typos-06": lambda t: rm(t, 4),
    "typos-07": lambda t: s(t, 3, a=-75),
    "typos-08": lambda t: durations(t, lambda d: d * 0.8),
    "typos-09": lambda t: s(t, 4, ip=C),
    "typos-10": lambda t: s(t, 3, d=3.0),
    # speech
    "speech-01": lambda t: s(t, 3, a=-100),
    "speech-02": lambda t: s(t, 1, d=1.5),
    "speech-03": lambda t: (t, {"stiff": "low"}),
    "speech-04": lambda t: s(t, 3, a=-95),
    "speech-05": lambda t: s(t, 4, ip=R),
    "speech-06": lambda t: s(t, 2, v="above"),
    "speech-07": lambda t: rm(t, 2),
    "speech-08": lambda t: s(t, 3, a=-95),
    "speech-09": lambda t: [*t, T(C, a=0, d=2.0)],
    "speech-10": lambda t: durations(t, lambda d: d * 2),
    # number_words
    "number-words-01": lambda t: s(t, 3, a=-95),
    "number-words-02": lambda t: s(t, 1, d=3.5),
    "number-words-03": lambda t: s(t, 4, d=1.0),
    "number-words-04": lambda t: s(t, 2, a=-60),
    "number-words-05": lambda t: s(t, 3, d=4.0),
    "number-words-06": lambda t: s(t, 4, d=4.5),
    "number-words-07": lambda t: (t, {"rep": (1, 4, 2)}),
    "number-words-08": lambda t: s(t, 1, d=0.8),
    "number-words-09": lambda t: s(t, 3, a=-85),
    "number-words-10": lambda t: durations(t, lambda d: 1.0),
    # negation
    "negation-01": lambda t: s(t, 3, a=-75),
    "negation-02": lambda t: (t, {"stiff": "high"}),
    "negation-03": lambda t: s(t, 4, ip=R),
    "negation-04": lambda t: s(t, 2, v="above"),
    "negation-05": lambda t: s(t, 2, d=1.5),
    "negation-06": lambda t: s(t, 3, d=3.0),
    "negation-07": lambda t: rm(t, 2),
    "negation-08": lambda t: s(t, 3, a=-80),
    "negation-09": lambda t: s(t, 1, ip=C),
    "negation-10": lambda t: s(t, 4, d=3.5),
    # relative
    "relative-01": lambda t: s(t, 4, d=4.0),
    "relative-02": lambda t: s(t, 3, a=-95),
    "relative-03": lambda t: s(t, 2, ip=C),
    "relative-04": lambda t: s(t, 2, a=-60),
    "relative-05": lambda t: s(t, 4, d=3.0),
    "relative-06": lambda t: s(t, 2, v="above"),
    "relative-07": lambda t: ins(t, 4, T(R, a=-90, d=1.0)),
    "relative-08": lambda t: s(t, 5, d=1.0),
    "relative-09": lambda t: s(t, 2, a=-30),
    "relative-10": lambda t: s(t, 3, d=3.0),
    # two_intents
    "two-intents-01": lambda t: s(s(t, 3, a=-85), 1, d=2.0),
    "two-intents-02": lambda t: (s(t, 4, d=2.0), {"stiff": "low"}),
    "two-intents-03": lambda t: s(s(t, 2, ip=C), 3, d=3.0),
    "two-intents-04": lambda t: [*s(t, 2, v="above"), T(L, a=0, d=2.5)],
    "two-intents-05": lambda t: s(s(t, 3, a=-95), 4, d=2.0),
    "two-intents-06": lambda t: (rm(t, 2), {"stiff": "high"}),
    "two-intents-07": lambda t: s(s(t, 1, d=1.5), 4, d=3.5),
    "two-intents-08": lambda t: s(s(t, 3, a=-80), 2, a=-50),
    "two-intents-09": lambda t: s(rm(t, 4), 3, d=3.0),
    "two-intents-10": lambda t: s(s(t, 1, ip=R), 4, ip=R),
    # politeness
    "politeness-01": lambda t: s(t, 3, a=-95),
    "politeness-02": lambda t: (t, {"stiff": "low"}),
    "politeness-03": lambda t: s(t, 1, d=3.0),
    "politeness-04": lambda t: s(t, 3, a=-80),
    "politeness-05": lambda t: s(t, 4, ip=C),
    "politeness-06": lambda t: rm(t, 2),
    "politeness-07": lambda t: s(s(t, 1, d=2.0), 4, d=2.0),
    "politeness-08": lambda t: s(t, 3, a=-98),
    "politeness-09": lambda t: s(t, 2, v="above"),
    "politeness-10": lambda t: (t, {"stiff": "high"}),
    # complaints
    "complaints-01": lambda t: s(t, 3, a=-95),
    "complaints-02": lambda t: s(t, 3, a=-75),
    "complaints-03": lambda t: s(t, 2, v="above"),
    "complaints-04": lambda t: durations(t, lambda d: d * 0.7),
    "complaints-05": lambda t: (t, {"stiff": "low"}),
    "complaints-06": lambda t: s(t, 4, d=4.0),
    "complaints-07": lambda t: s(t, 3, a=-90),
    "complaints-08": lambda t: rm(t, 2),
    "complaints-09": lambda t: s(t, 3, d=3.0),
    "complaints-10": lambda t: s(t, 1, ip=R),
    # quantities
    "quantities-01": lambda t: s(t, 3, a=-95),
    "quantities-02": lambda t: s(t, 3, a=-75),
    "quantities-03": lambda t: s(t, 3, d=2.5),
    "quantities-04": lambda t: s(t, 3, a=-98),
    "quantities-05": lambda t: s(t, 3, a=-75),
    "quantities-06": lambda t: s(t, 3, a=-100),
    "quantities-07": lambda t: s(t, 3, d=3.0),
    "quantities-08": lambda t: s(t, 3, a=-75),
    "quantities-09": lambda t: s(t, 3, a=-80),
    "quantities-10": lambda t: durations(t, lambda d: d * 0.75),
    # path_edits
    "path-edits-01": lambda t: ins(t, 2, T(C, a=0, d=1.0)),
    "path-edits-02": lambda t: perm(t, [1, 3, 2, 4]),
    "path-edits-03": lambda t: s(t, 3, ip=C),
    "path-edits-04": lambda t: [*t, T(L, a=0, d=2.5)],
    "path-edits-05": lambda t: ins(t, 4, dict(t[2])),
    "path-edits-06": lambda t: rm(t, 1),
    "path-edits-07": lambda t: s(s(t, 2, ip=L), 3, ip=L),
    "path-edits-08": lambda t: ins(t, 4, T(R, a=-60, d=1.5)),
    "path-edits-09": lambda t: s(t, 1, ip=C, d=2.0),
    "path-edits-10": lambda t: [*t, T("beside", a=0, d=2.5)],
    # repetition
    "repetition-01": lambda t: copies(t, 2, 3),
    "repetition-02": lambda t: (t, {"rep": (2, 3, 3)}),
    "repetition-03": lambda t: (t, {"rep": (1, 4, 2)}),
    "repetition-04": lambda t: copies(t, 3, 3),
    "repetition-05": lambda t: (t, {"rep": (2, 3, 3)}),
    "repetition-06": lambda t: copies(t, 2, 4),
    "repetition-07": lambda t: (t, {"rep": (1, 4, 2), "stiff": "high"}),
    "repetition-08": lambda t: copies(t, 1, 4),
    "repetition-09": lambda t: (t, {"rep": (1, 4, 3)}),
    "repetition-10": lambda t: (t, {"rep": (2, 4, 2)}),
}


ALTERNATIVES: dict[str, Callable[[list[TP]], Answer]] = {
    # a second right answer where a case accepts two readings or several ways to do it
    "number-words-05": lambda t: ins(t, 4, T(R, a=-90, d=2.0)),
    "negation-06": lambda t: ins(t, 4, T(R, a=-90, d=1.0)),
    "relative-07": lambda t: s(t, 3, d=3.0),
    "politeness-07": lambda t: durations(t, lambda d: d * 0.8),
    "complaints-07": lambda t: s(t, 3, a=-95),
    "complaints-09": lambda t: s(t, 3, a=-95),
    "quantities-03": lambda t: s(t, 3, a=-87),
    "quantities-07": lambda t: s(s(t, 2, d=3.0), 3, d=3.0),
    "path-edits-10": lambda t: s(t, 4, ip="beside"),
    "repetition-01": lambda t: (t, {"rep": (1, 4, 2)}),
    "repetition-04": lambda t: (t, {"rep": (3, 3, 2)}),
    "repetition-06": lambda t: (t, {"rep": (1, 4, 2)}),
}


def problems() -> list[str]:
    """Every case whose reference answer (or alternative answer) fails its checks, or whose start
    passes them."""
    return hand_answers.all_problems(SOURCE, PREFIX, ANSWERS, ALTERNATIVES, BEFORE, pouring_plan, twin=True)


if __name__ == "__main__":
    hand_answers.main(problems(), ANSWERS)
