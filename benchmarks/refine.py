"""Refinement benchmarks (issue 4).

Run: ``python -m benchmarks.refine``.

- ``bench_interpreter``: one interpreter refinement iteration on a 50-pose SemBT: everything but a
  model call (correct typos, normalise, parse the structure and the clauses, check scope and
  coverage, plan and apply the edits, validate the plan); target under 20 ms (issue 10). The
  baseline of the ratio column is the validation alone (``validate_plan(dumps(plan))``), which
  every backend pays, measured in the same run.
- ``bench_answer_size``: the size of the model's answer in ``edits`` mode against ``xml`` mode on the
  example plans for typical edits (the baseline: the whole edited SemBT, ``dumps``); target: edits at
  most a quarter of xml.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from benchmarks import Figure
from replan.bt import BehaviorTree, ExecTrajectory, Grasp, SemanticLabel, Sequence, Waypoint, dumps
from replan.catalog import Catalog
from replan.refine.interpreter import InterpreterBackend
from replan.semantic import validate_plan

REQUESTS = (
    "from step 2 to step 50 the sponge must touch the tray, add the center after step 10 and be softer",
    "I want to clean the whole tray",
    "swap steps 3 and 4, then remove the last step and make step 7 take 3 seconds",
    "Rotate steps 2 to 5 by 45 degrees",
    "Step 2 is fine, but step 3 should be the center",
    "Make step 3 slower and step 4 faster",
    "plese make the spnge tuch the tray from step two onwards",
    "put the sponge in the dishwasher",
)
TARGET_S = 0.020


def cleaning_plan(n: int) -> BehaviorTree:
    """A SemBT with one ExecTrajectory of ``n`` labels cycling over the tray's IPs."""
    catalog = Catalog.builtin()
    ips = catalog.ip_names("tray")
    wps = tuple(
        Waypoint(SemanticLabel(ips[k % len(ips)], "above" if k % 3 else "below", "turning", 45 * (k % 4)), 1.5)
        for k in range(n)
    )
    node = ExecTrajectory("sponge", "tray", "medium", wps)
    return BehaviorTree(Sequence(children=(Grasp("sponge", "close"), node, Grasp("sponge", "open"))))


def best_of(fn: Callable[[], object], repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench_interpreter(n_poses: int = 50, repeat: int = 30) -> list[tuple[str, float, float]]:
    """(request, seconds per iteration, seconds of validation alone) for each benchmark request."""
    catalog = Catalog.builtin()
    backend = InterpreterBackend()
    plan = cleaning_plan(n_poses)
    out = []
    for request in REQUESTS:
        backend.refine(plan, request, catalog)  # warm caches (regex compilation)
        t = best_of(lambda request=request: backend.refine(plan, request, catalog), repeat)
        b = best_of(lambda: validate_plan(dumps(plan), catalog, previous=plan), repeat)
        out.append((request, t, b))
    return out


PLAN_CHECK_REQUESTS = ("pour a bit more", "tilt step 3 further", "pour 100 ml", "make step 2 slower")


def bench_plan_check(repeat: int = 3) -> list[tuple[str, str, float, float]]:
    """(plan, request, seconds with the twin's plan check, seconds without) of one refinement through
    the :class:`~replan.refine.refiner.Refiner` on the two pouring plans. The check starts cold each
    time (a fresh ``TwinCheck``: the current plan and every candidate are simulated); in a session
    the current plan's run is cached from the request before. Not part of the 20 ms target, which
    is the interpreter's iteration without a check (``bench_interpreter``)."""
    from replan.examples import Example, example
    from replan.pipeline.plan_check import TwinCheck
    from replan.refine.backend import InterpreterAdapter
    from replan.refine.refiner import Refiner

    catalog = Catalog.builtin()
    out = []
    for name in ("pouring-correct", "pouring-vision"):
        start = example(name, catalog)
        for request in PLAN_CHECK_REQUESTS:
            def run(check: bool, request: str = request, start: Example = start) -> None:
                Refiner(InterpreterAdapter(), catalog, vision_exe=start.exe, vision_sem=start.sem,
                        check=TwinCheck(catalog) if check else None).refine(start.sem, request)

            run(True)  # warm the twin's model compilation
            out.append((name, request, best_of(lambda: run(True), repeat), best_of(lambda: run(False), repeat)))
    return out


# ----------------------------------------------------------------------------- answer size, edits vs xml

Ops = list[dict[str, object]]
ANSWER_SIZE_CASES: dict[str, list[tuple[str, Callable[[int], Ops]]]] = {
    "cleaning": [
        ("touch from step 2, low stiffness", lambda n: [
            {"op": "set_label", "steps": list(range(2, n + 1)), "vertical": "touching"},
            {"op": "set_stiffness", "stiffness": "low"}]),
        ("add the two bottom corners", lambda n: [
            {"op": "insert", "position": n + 1, "labels": ["bottom-left corner, touching, turning 0°",
                                                           "bottom-right corner, touching, turning 0°"]}]),
        ("step 4 should be the center", lambda n: [{"op": "set_label", "steps": [4], "ip": "center"}]),
        ("slower", lambda n: [{"op": "set_duration", "steps": [], "scale": 1.5}]),
    ],
    "pouring": [
        ("pour without touching the glass", lambda n: [{"op": "set_label", "steps": [2], "vertical": "above"}]),
        ("tilt back at the end", lambda n: [
            {"op": "insert", "position": n + 1, "labels": ["left rim, above, tilting 0°"]}]),
        ("pour a bit less", lambda n: [{"op": "set_label", "steps": [3], "angle_deg": -60}]),
        ("pour the same again", lambda n: [{"op": "repeat_range", "start": 2, "end": 3}]),
    ],
}


def bench_answer_size() -> float:
    """Size of the model's answer in ``edits`` mode against ``xml`` mode, for typical edits on the
    bundled example plans: the xml answer is the whole edited SemBT (``dumps``), the edits answer
    the JSON object of edits under the shared schema. Target: edits <= 1/4 of xml, in characters
    and in estimated tokens. Also shown: against a terse xml answer without TreeNodesModel.
    Returns the largest ratio against ``dumps``."""
    import json

    from lxml import etree

    from replan.bt.xmlio import to_element
    from replan.examples import EXAMPLE_NAMES, example
    from replan.refine.edits import EditList, apply_edits
    from replan.refine.prompt import estimate_tokens

    def terse(tree: BehaviorTree) -> str:
        el = to_element(tree)
        model = el.find("TreeNodesModel")
        if model is not None:
            el.remove(model)
        return etree.tostring(el, encoding="unicode")

    catalog = Catalog.builtin()
    print(f"\n{'answer size':22} {'edit':34} {'xml chars':>9} {'edits chars':>11} {'ratio':>6} {'tokens':>7}"
          f" {'vs terse xml':>12}")
    worst = worst_terse = 0.0
    for name in EXAMPLE_NAMES:
        sem = example(name, catalog).sem
        node = sem.trajectories()[0][1]
        assert isinstance(node, ExecTrajectory)
        for what, make in ANSWER_SIZE_CASES["pouring" if node.reference == "glass" else "cleaning"]:
            answer = json.dumps({"edits": make(len(node.waypoints))}, ensure_ascii=False)
            edited = apply_edits(sem, EditList.model_validate_json(answer).edits, catalog).tree
            xml = dumps(edited)
            ratio, tokens = len(answer) / len(xml), estimate_tokens(answer) / estimate_tokens(xml)
            short = len(answer) / len(terse(edited))
            worst, worst_terse = max(worst, ratio, tokens), max(worst_terse, short)
            print(f"{name:22} {what:34} {len(xml):9d} {len(answer):11d} {ratio:6.3f} {tokens:7.3f} {short:12.3f}")
    verdict = "PASS" if worst <= 0.25 else "FAIL"
    print(f"largest edits/xml ratio: {worst:.3f} (target <= 0.25: {verdict}); against terse xml: {worst_terse:.3f}")
    return worst


def main() -> list[Figure]:
    print("interpreter: one refinement iteration on a 50-pose plan (parse, edit, validate)")
    print(f"{'iteration':>10} {'validation alone':>17} {'ratio':>6}  request")
    slowest = 0.0
    for request, t, b in bench_interpreter():
        slowest = max(slowest, t)
        print(f"{t * 1e3:>7.2f} ms {b * 1e3:>14.2f} ms {t / b:>6.1f}  {request[:60]}")
    verdict = "PASS" if slowest < TARGET_S else "FAIL"
    print(f"slowest iteration {slowest * 1e3:.2f} ms (target under {TARGET_S * 1e3:.0f} ms: {verdict})")
    worst = bench_answer_size()
    print("\nplan check: one refinement with the twin's prediction (cold: every plan simulated) vs without")
    for name, request, with_check, without in bench_plan_check():
        print(f"{name:16} {request:22} {with_check * 1e3:8.1f} ms with the check {without * 1e3:7.1f} ms without"
              f" {with_check / without:6.1f} x")
    return [Figure("refine: slowest interpreter iteration, 50 poses", slowest * 1e3, TARGET_S * 1e3, "at most", "ms"),
            Figure("refine: edits-mode answer / XML answer", worst, 0.25, "at most")]


if __name__ == "__main__":
    main()
