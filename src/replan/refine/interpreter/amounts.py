"""Amounts with the twin's prediction: measured amounts, and amounts kept within the glass.

Both need a :data:`~replan.refine.check.Predictor` (the digital twin, injected by whoever can run
it: the refiner passes it on); without one, a measured amount is asked about as before.

Measured amounts ("just 90 ml", "half a glass", "a third less", "cut the water down to a third",
"fill it halfway", "not more than half a glass") are read into a target volume: an absolute
volume, a fraction of the container's capacity (the catalog's ``capacity_l``), or a fraction of
what the plan pours now (the twin's prediction). The target is then reached by one plan parameter
searched with the twin (bisection; the poured volume grows with each):

- more than now: hold the deepest tilt longer (a copy of the deepest pose after it, its duration
  searched in ``[0, MAX_HOLD_S]``);
- less than now: tilt at most to an angle searched between the jug's pour onset and the deepest
  tilt (every pouring pose beyond it is capped).

The result is applied when the twin predicts the target within ``max(TOLERANCE_ML,
TOLERANCE_FRACTION * target)``, with what it did in words ("hold the deepest tilt (90°) 0.62 s
longer: the twin predicts about 90 ml"); a target the container cannot take, or one the search
cannot reach, is a question.

Kept within the glass (:func:`fit`): a magnitude the reader chose itself ("tilt further", "pour
more": a deeper tilt or a longer hold than the plan had) that the twin predicts would overflow the
glass is scaled back towards the plan's value to the largest fraction that does not, and the
person is told.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

from replan.bt import BehaviorTree, SemanticLabel
from replan.catalog import Catalog, pour_onset_deg

from ..backend import Question
from ..check import Prediction, Predictor, fitting_ml, new_problems
from ..edits import EditOp, Insert, SetLabel
from . import words
from .pouring import MIN_POUR_DEG, VOLUME_UNITS_ML, phases, pour_sign
from .state import PlanState

MAX_HOLD_S = 8.0
"""The longest hold at the deepest tilt that the search tries [s]."""
TOLERANCE_ML = 10.0
TOLERANCE_FRACTION = 0.1
"""A measured amount is reached when the prediction is within max(10 ml, 10 %) of it."""
SEARCH_STEPS = 9
"""Bisection steps of a search (each one twin run)."""
MIN_FIT = 0.1
"""The smallest fraction of a chosen magnitude :func:`fit` keeps."""
FIT_SPILL_ML = 1.0
""":func:`fit` keeps what it scales back within this much more spill than the plan had [ml] (a margin
below the refiner's question threshold, ``SPILL_TOLERANCE_ML``)."""

_UNITS = "(?P<unit>" + "|".join(re.escape(u) for u in sorted(VOLUME_UNITS_ML, key=len, reverse=True)) + ")"
_DENOMINATORS = {"half": 2, "halves": 2, "third": 3, "thirds": 3, "3rd": 3, "3rds": 3, "3nd": 3, "quarter": 4,
                 "quarters": 4, "fourth": 4, "fourths": 4, "4th": 4, "4ths": 4, "4nd": 4, "fifth": 5, "fifths": 5,
                 "5th": 5, "5ths": 5, "sixth": 6, "sixths": 6, "6th": 6, "6ths": 6, "eighth": 8, "eighths": 8,
                 "8th": 8, "8ths": 8, "tenth": 10, "tenths": 10, "10th": 10, "10ths": 10}
"""The parts a fraction is said in ("a quarter", "1 quarter", "3 4ths", "2 thirds"): one table for
every numerator, so "1 quarter" (the normaliser's "one quarter") reads as "a quarter" does."""
_DENOMINATOR = "(?:" + "|".join(re.escape(d) for d in sorted(_DENOMINATORS, key=len, reverse=True)) + ")"
_PERCENT = r"\d+(?:\.\d+)? ?(?:%|percent|per cent|pct)"
"""A percentage: of the glass when it says how full ("80 percent full"), else of what is poured now."""
_FRACTION = (rf"(?P<frac>(?:a|an|1|2|3|4|5|6|7|8|9) {_DENOMINATOR}|\d+ ?/ ?\d+|{_PERCENT}|(?:a )?half)"
             rf"(?![\w/])")


_NOT_WATER = (r"\b(?:fast\w*|slow\w*|quick\w*|speed\w*|time|times|seconds?|secs?|duration\w*|long\w*|short\w*|"
              r"tilt\w*|angle\w*|inclin\w*|deg|degrees?|steep\w*|deeper|stiff\w*|soft\w*|force)\b")
"""Words that make a percentage a change of a time, a tilt or a stiffness, not of the water."""


def fraction(said: str) -> float:
    """The value of a fraction matched by ``_FRACTION`` ("a quarter" 0.25, "3 4ths" 0.75, "1/3",
    "10 percent" 0.1, "half" 0.5)."""
    said = said.strip()
    if m := re.fullmatch(r"(\d+(?:\.\d+)?) ?(?:%|percent|per cent|pct)", said):
        return float(m.group(1)) / 100
    if m := re.fullmatch(r"(\d+) ?/ ?(\d+)", said):
        return int(m.group(1)) / max(int(m.group(2)), 1)
    if re.fullmatch(r"(?:a )?half", said):
        return 0.5
    num, den = said.split(" ", 1)
    return (1 if num in ("a", "an") else int(num)) / _DENOMINATORS[den]


_CONTAINER = r"(?:a |the |my |your |this |that )?(?:glass|glassful|cup)\b"
_VERB = r"\b(?:fill\w*|pour\w*|make|get|top)\b"
_COPULA = rf"\b(?:{words.AS_IT_IS}|not even){words.HEDGE}$"  # "it is only about half full"
"""Before "half full": a description of the glass as it is ("it is only half full"), not a wish."""
_TIMES = {"twice": 2.0, "2 times": 2.0, "double": 2.0, "3 times": 3.0, "triple": 3.0, "thrice": 3.0}

Basis = Literal["ml", "capacity", "current"]


@dataclass(frozen=True)
class Measured:
    """A measured amount as said: ``value`` ml (basis ``ml``), or a fraction of the container's
    capacity or of what the plan pours now; ``delta`` when it is said as a change ("50 ml more",
    "a third less": ``value`` is then signed); ``at_most`` for a bound ("not more than ...")."""

    said: str
    basis: Basis
    value: float
    delta: bool = False
    at_most: bool = False

    def target_ml(self, current_ml: float, capacity_ml: float) -> float:
        base = {"ml": 1.0, "capacity": capacity_ml, "current": current_ml}[self.basis]
        return current_ml + self.value * base if self.delta else self.value * base


def _volume(m: re.Match[str]) -> float:
    return float(m.group("n")) * VOLUME_UNITS_ML[m.group("unit")]


def read_measured(text: str) -> Measured | None:
    """The measured amount of a (normalised) request, or None when it states none that this module
    reads (a cup of unknown size, a description of the glass as it is: "it is only half full")."""
    s = f" {text} "
    if re.search(_NOT_WATER, s):  # "20 percent faster", "tilt 10 % less": a percentage of a time or a tilt
        s = re.sub(_PERCENT, " ", s)
    bound = re.search(r"\b(?:not|never|no|without)\b(?: \w+){0,3}? more than\b|\b(?:at most|no more than|"
                      r"max(?:imum)?(?: of)?)\b", s) is not None
    m = re.search(rf"\b(?P<n>\d+(?:\.\d+)?) ?{_UNITS}(?P<dir> (?:more|less|fewer|extra))?\b", s)
    if m:
        direction = (m.group("dir") or "").strip()
        sign = 0 if not direction else (1 if direction in ("more", "extra") else -1)
        if not sign:  # "knock 50 ml off", "reduce it by 50 ml", "up it by 30 ml": a change, said by its verb
            after, before = s[m.end():], s[:m.start()]
            if re.match(r" *(?:off|away)\b", after) or re.search(
                    r"\b(?:reduc\w*|cut\w*|lower\w*|decreas\w*|trim\w*|drop\w*)\b(?: \w+){0,4}? by $", before) or \
                    re.search(r"\b(?:minus|subtract)\w* $", before):
                sign = -1
            elif re.search(r"\b(?:increas\w*|rais\w*|up|boost\w*|bump\w*)\b(?: \w+){0,4}? by $", before) or \
                    re.search(r"\bplus $", before):
                sign = 1
        ml = _volume(m)
        return Measured(m.group(0).strip(), "ml", sign * ml if sign else ml, delta=bool(sign), at_most=bound)
    m = re.search(rf"\b{_FRACTION}(?: of)? (?:a |an )?{_UNITS}\b", s)
    if m:  # "half a litre"
        ml = fraction(m.group("frac")) * VOLUME_UNITS_ML[m.group("unit")]
        return Measured(m.group(0).strip(), "ml", ml, at_most=bound)
    m = re.search(rf"\b{_FRACTION}(?: of)? {_CONTAINER}", s)
    if m:
        return Measured(m.group(0).strip(), "capacity", fraction(m.group("frac")), at_most=bound)
    m = re.search(rf"\b(?:cut|reduce|bring|take|lower|drop|trim)\w*(?: \w+){{0,3}}? (?:down )?to {_FRACTION}\b"
                  rf"(?! {_CONTAINER})", s)
    if m:
        return Measured(m.group(0).strip(), "current", fraction(m.group("frac")))
    m = re.search(rf"{_VERB}(?: \w+){{0,3}}? (?:(?P<half>halfway|half way|half full)|(?:to )?(?:about |around |roughly "
                  rf"|maybe )?{_FRACTION} (?:full|of the way(?: up)?)|to (?:about |around |roughly |maybe )?"
                  rf"{_FRACTION.replace('?P<frac>', '?P<frac2>')}(?! (?:less|more|fewer)))\b", s)
    if m:
        return Measured(m.group(0).strip(), "capacity",
                        0.5 if m.group("half") else fraction(m.group("frac") or m.group("frac2")), at_most=bound)
    for m in re.finditer(rf"\b(?:{_FRACTION}|(?P<halfway>halfway|half way)) full\b", s):
        if not re.search(_COPULA, s[:m.start()].rstrip()):  # "I want it 3/4 full", "half full please"
            return Measured(m.group(0).strip(), "capacity",
                            0.5 if m.group("halfway") else fraction(m.group("frac")), at_most=bound)
    m = re.search(rf"\b(?:(?P<times>{'|'.join(_TIMES)})|{_FRACTION}) as much\b|\b(?P<verb>double|triple) (?:the |my )?"
                  r"(?:water|amount|pour|it)\b", s)
    if m:
        factor = _TIMES[m.group("times") or m.group("verb")] if (m.group("times") or m.group("verb")) else \
            fraction(m.group("frac"))
        return Measured(m.group(0).strip(), "current", factor)
    m = re.search(rf"\b(?:about |around |roughly |some )?{_FRACTION} (?P<dir>less|more|fewer|extra)\b", s)
    if m:
        f = fraction(m.group("frac"))
        return Measured(m.group(0).strip(), "current", f if m.group("dir") in ("more", "extra") else -f, delta=True)
    m = re.search(rf"\b(?P<dir>less|fewer|more|extra|reduc\w*|cut\w*|lower\w*|decreas\w*|trim\w*|increas\w*|"
                  rf"rais\w*)\b(?: \w+){{0,3}}?(?: ,)? (?:by |about |around |roughly |maybe |say |so |some )*"
                  rf"{_FRACTION}(?! (?:of|full)\b)", s)
    if m and not re.search(_NOT_WATER, s):
        # "a bit less, 10 percent", "reduce it by a quarter", "more by 20 %": a change of what is poured now
        f = fraction(m.group("frac"))
        grows = re.match(r"more|extra|increas|rais", m.group("dir")) is not None
        return Measured(m.group(0).strip(), "current", f if grows else -f, delta=True)
    return None


@dataclass(frozen=True)
class Reached:
    """A measured amount turned into edits, with what was done in words."""

    edits: tuple[EditOp, ...]
    description: str


def _pouring(labels: list[SemanticLabel]) -> tuple[int, float, int] | None:
    """(index of the deepest pouring pose of the last pouring run, its |tilt| [deg], the tilt sign)."""
    ph = phases(labels)
    if not ph:
        return None
    deepest = max(ph[-1], key=lambda i: (abs(labels[i - 1].angle_deg), i))
    return deepest, abs(labels[deepest - 1].angle_deg), pour_sign(labels)


def _bisect(lo: float, hi: float, poured: Callable[[float], float | None], target: float,
            integer: bool = False) -> tuple[float, float] | None:
    """The parameter in [lo, hi] whose (increasing) poured volume is closest to ``target``, and that
    volume; None when a prediction fails."""
    best: tuple[float, float] | None = None
    for _ in range(SEARCH_STEPS):
        mid = round((lo + hi) / 2) if integer else (lo + hi) / 2
        got = poured(mid)
        if got is None:
            return None
        if best is None or abs(got - target) < abs(best[1] - target):
            best = (mid, got)
        if got < target:
            lo = mid
        else:
            hi = mid
        if (integer and hi - lo <= 1) or abs(got - target) <= 1.0:
            break
    return best


def reach(measured: Measured, sem: BehaviorTree, catalog: Catalog, node: int,
          predict: Predictor) -> Reached | Question:
    """The edits that pour ``measured`` in the twin, or a question when it cannot be reached."""
    state = PlanState(sem, catalog, node=node)
    labels, jug = state.labels, catalog.get(state.traj.object)
    now = predict(sem)
    found = _pouring(labels)
    if now is None or found is None:
        return Question(f"I cannot predict how much this plan pours, so I cannot pour a measured amount "
                        f"('{measured.said}'). Pour less or more than now?", (), (measured.said,),
                        ("pour less water", "pour more water"))
    capacity = now.capacity_ml
    target = measured.target_ml(now.poured_ml, capacity)
    tolerance = max(TOLERANCE_ML, TOLERANCE_FRACTION * abs(target))
    where = f"the {now.container} holds {capacity:.0f} ml; the plan pours about {now.poured_ml:.0f} ml now"
    if measured.at_most and now.poured_ml <= target:
        return Question(f"The plan already pours about {now.poured_ml:.0f} ml, not more than {measured.said} "
                        f"({target:.0f} ml): nothing to change. Pour less anyway?", (), (measured.said,),
                        ("pour less water",))
    if measured.at_most:
        target = max(target - tolerance, TOLERANCE_ML)
    if target <= 0:
        return Question(f"'{measured.said}' leaves no water to pour ({where}). How much should it pour?",
                        (), (measured.said,), ("pour less water",))
    if target > capacity:
        fit_ml = fitting_ml(capacity)
        return Question(f"'{measured.said}' is about {target:.0f} ml, more than the {now.container} holds "
                        f"({capacity:.0f} ml). Pour about {fit_ml:.0f} ml instead?", (), (measured.said,),
                        (f"pour about {fit_ml:.0f} ml",))
    if abs(now.poured_ml - target) <= tolerance:
        return Question(f"The plan already pours about {now.poured_ml:.0f} ml, which is {measured.said} "
                        f"(about {target:.0f} ml). Change it anyway?", (), (measured.said,),
                        ("pour a bit less water", "pour a bit more water"))
    deepest, top, sign = found
    d = labels[deepest - 1]

    def candidate(ops: list[EditOp]) -> Prediction | None:
        trial = PlanState(sem, catalog, node=node)
        return predict(trial.tree) if trial.apply(*ops) else None

    def poured_with(ops: list[EditOp]) -> float | None:
        p = candidate(ops)
        return None if p is None else p.poured_ml

    if target > now.poured_ml:
        def hold(seconds: float) -> list[EditOp]:
            return [Insert(node=node, position=deepest + 1, labels=[d.to_text()], durations_s=[round(seconds, 2)])]

        best = _bisect(0.0, MAX_HOLD_S, lambda s: poured_with(hold(s)), target)
        ops, what = (hold(best[0]), f"hold the deepest tilt ({top:.0f}°) {round(best[0], 2):g} s longer") \
            if best else ([], "")
    else:
        onset = math.ceil(pour_onset_deg(jug))
        pouring_steps = [i for p in phases(labels) for i in p]

        def cap(angle: float) -> list[EditOp]:
            steps = [i for i in pouring_steps if abs(labels[i - 1].angle_deg) > angle]
            return [SetLabel(node=node, steps=steps, angle_deg=sign * int(angle))] if steps else []

        best = _bisect(float(onset), float(top) - 1, lambda a: poured_with(cap(a)), target, integer=True)
        ops, what = (cap(best[0]), f"tilt at most {best[0]:.0f}° instead of {top:.0f}°") if best else ([], "")
    if not best or not ops:
        return Question(f"I could not predict a plan that pours {measured.said} ({where}). Pour less or more "
                        "than now?", (), (measured.said,), ("pour less water", "pour more water"))
    after = candidate(ops)
    if after is None or abs(after.poured_ml - target) > tolerance or new_problems(now, after):
        got = "nothing" if after is None else f"about {after.poured_ml:.0f} ml"
        return Question(f"The closest I can get to {measured.said} (about {target:.0f} ml) is {got} by "
                        f"changing how long or how far the jug tilts ({where}). Apply that, or pour less or "
                        "more than now?", (), (measured.said,), ("pour less water", "pour more water"))
    return Reached(tuple(ops), f"{what}: the twin predicts about {after.poured_ml:.0f} ml in the {after.container} "
                               f"(asked: {measured.said}, about {target:.0f} ml)")


# ----------------------------------------------------------------------------- fit within the glass


def _scaled(ops: tuple[EditOp, ...], sem: BehaviorTree, catalog: Catalog,
            t: float) -> tuple[list[EditOp], list[str]] | None:
    """``ops`` with each magnitude the reader chose (a deeper tilt, a pouring pose inserted) moved a
    fraction ``t`` of the way from the plan's value; None when there is none to scale."""
    state = PlanState(sem, catalog)
    out: list[EditOp] = []
    notes: list[str] = []
    for op in ops:
        node = getattr(op, "node", None)
        state.node = node if isinstance(node, int) else state.node
        labels = state.labels
        repl: list[EditOp] = [op]
        if isinstance(op, SetLabel) and op.angle_deg is not None and op.ip is None and op.vertical is None \
                and op.axis in (None, "tilting"):
            repl = []
            for step in op.steps:
                old = labels[step - 1]
                if old.axis == "tilting" and abs(op.angle_deg) > abs(old.angle_deg) and \
                        abs(op.angle_deg) >= MIN_POUR_DEG:
                    angle = round(old.angle_deg + t * (op.angle_deg - old.angle_deg))
                    repl.append(op.model_copy(update={"steps": [step], "angle_deg": angle}))
                    notes.append(f"step {step} tilts to {angle}° instead of {op.angle_deg}°")
                else:
                    repl.append(op.model_copy(update={"steps": [step]}))
        elif isinstance(op, Insert) and op.durations_s and len(op.labels) == len(op.durations_s) and \
                op.position >= 2:
            prev = labels[op.position - 2]
            texts, durations = [], []
            for text, seconds in zip(op.labels, op.durations_s, strict=True):
                label = SemanticLabel.parse(text)
                if label.axis == "tilting" and prev.axis == "tilting" and abs(label.angle_deg) >= MIN_POUR_DEG and \
                        abs(label.angle_deg) >= abs(prev.angle_deg):
                    angle = round(prev.angle_deg + t * (label.angle_deg - prev.angle_deg))
                    short = round(max(0.05, t * seconds), 2)
                    text = SemanticLabel(label.ip, label.vertical, label.axis, angle).to_text()
                    notes.append(f"the added pouring pose ({angle}°) lasts {short:g} s instead of {seconds:g} s"
                                 if angle == label.angle_deg else
                                 f"the added pouring pose tilts to {angle}° for {short:g} s instead of "
                                 f"{label.angle_deg}° for {seconds:g} s")
                    seconds = short
                texts.append(text)
                durations.append(seconds)
            repl = [op.model_copy(update={"labels": texts, "durations_s": durations})]
        if not state.apply(*repl):
            return None
        out.extend(repl)
    return (out, notes) if notes else None


@dataclass(frozen=True)
class Fitted:
    """Edits scaled back by :func:`fit`: the plan they make, and their descriptions (``applied``: what
    applying them did, replacing what applying the edits as first read did, ``first``)."""

    edits: tuple[EditOp, ...]
    tree: BehaviorTree
    first: tuple[str, ...]
    applied: tuple[str, ...]
    description: str


def fit(ops: tuple[EditOp, ...], sem: BehaviorTree, catalog: Catalog, predict: Predictor) -> Fitted | None:
    """``ops`` with the magnitudes the reader chose scaled back so the twin predicts no new spill,
    when the plan ``ops`` make would spill and such a fraction exists; else None."""
    now = predict(sem)
    if now is None:
        return None

    first = PlanState(sem, catalog)
    if not first.apply(*ops):
        return None

    def trial(t: float) -> tuple[list[EditOp], list[str], PlanState, Prediction | None] | None:
        made = _scaled(ops, sem, catalog, t)
        if made is None:
            return None
        state = PlanState(sem, catalog)
        if not state.apply(*made[0]):
            return None
        return made[0], made[1], state, predict(state.tree)

    def spills(p: Prediction | None) -> bool:
        return bool(new_problems(now, p, tolerance_ml=FIT_SPILL_ML))

    full = trial(1.0)
    if full is None or not new_problems(now, full[3]):
        return None
    low = trial(MIN_FIT)
    if low is None or spills(low[3]):
        return None
    lo, hi, best = MIN_FIT, 1.0, low
    for _ in range(6):
        mid = (lo + hi) / 2
        got = trial(mid)
        if got is None:
            break
        if spills(got[3]):
            hi = mid
        else:
            lo, best = mid, got
    edits, notes, state, pred = best
    over = full[3].spilled_ml if full[3] is not None else 0.0
    poured = f"about {pred.poured_ml:.0f} ml" if pred is not None else "less"
    said = (f"kept within what the {now.container} holds ({now.capacity_ml:.0f} ml): as first read it would "
            f"spill about {over:.0f} ml, so {'; '.join(notes)} (the twin predicts {poured} in the {now.container})")
    return Fitted(tuple(edits), state.tree, tuple(first.descriptions), tuple(state.descriptions), said)


__all__ = ["MAX_HOLD_S", "TOLERANCE_FRACTION", "TOLERANCE_ML", "Fitted", "Measured", "Reached", "fit", "reach",
           "read_measured"]
