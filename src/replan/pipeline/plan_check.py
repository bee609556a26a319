"""The twin as the refiner's plan check: what a candidate plan pours and spills, and what it hits,
before it is applied.

``refine`` defines the surface (:class:`replan.refine.check.PlanCheck`); this module implements it
with the digital twin (``replan.sim.simulate`` and ``evaluate``: the twin's own pouring model and
contact rules, no copy of its physics) and is the one place the CLI, the web page and the
evaluation get it from (:func:`plan_check_for`), so the evaluation measures the refiner users have.
The twin's collisions (``Metrics.collisions``: what the held object touched that it must not, when,
on the way to which TP) become :class:`~replan.refine.check.PredictedCollision` values, each placed
in the plan step that ran then (the trace's own log of steps), so the refiner can say "the jug hits
the glass at step 5".

Cost: one twin run per candidate plan (about 50 ms for the four-pose pouring plans on one core),
cached by plan, so the current plan's run is shared by the next request (docs/interpreter.md).
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import replace

from replan.bt import BehaviorTree, ExecTrajectory, NumericPose, dumps
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.refine.check import CollisionPhase, PredictedCollision, Prediction

TYPE_CHECKING = False  # the twin is imported when a plan is first checked
if TYPE_CHECKING:
    from replan.sim import Collision, ExecutionTrace, Layout, PlanStep

CACHE_PLANS = 256
"""Plans whose prediction is kept (a session revisits its versions; the evaluation its start plans)."""


def pouring_pair(plan: BehaviorTree, catalog: Catalog) -> tuple[str, str] | None:
    """(jug, container) of the first trajectory of ``plan`` that moves an object holding water over
    one that holds it (catalog ``fill_l`` and ``capacity_l``), else None."""
    for _, t in plan.trajectories():
        if t.object not in catalog.objects or t.reference not in catalog.objects:
            continue
        held, under = catalog.get(t.object), catalog.get(t.reference)
        if held.fill_l and under.capacity_l:
            return t.object, t.reference
    return None


class TwinCheck:
    """:class:`~replan.refine.check.PlanCheck` by simulation in the twin (default limits; ``layout``
    the twin's placement of the objects, default ``replan.sim.Layout()``, as ``replan verify``)."""

    def __init__(self, catalog: Catalog, layout: Layout | None = None) -> None:
        self.catalog = catalog
        self.layout = layout
        self._cache: OrderedDict[str, Prediction | None] = OrderedDict()

    def predict(self, exe: BehaviorTree) -> Prediction | None:
        """The twin's poured and spilled volume for ``exe`` and its collisions; None when it has no
        pouring or the twin cannot run it."""
        pair = pouring_pair(exe, self.catalog)
        if pair is None:
            return None
        key = dumps(exe)
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        from replan.sim import Layout, Limits, evaluate, simulate

        try:
            trace = simulate(exe, self.catalog, layout=self.layout or Layout())
            m = evaluate(trace, Limits()).metrics
        except ReplanError:
            found = None
        else:
            container = self.catalog.get(pair[1])
            found = Prediction(m.poured_ml, m.spilled_ml + m.overflow_ml, 1000.0 * (container.capacity_l or 0.0),
                               container.name, twin_collisions(exe, trace, m.collisions))
        self._cache[key] = found
        if len(self._cache) > CACHE_PLANS:
            self._cache.popitem(last=False)
        return found


_MOVING = ("Grasp", "ExecTrajectory", "Place")
"""The plan steps during which the robot moves what it holds (the twin's own list, ``verify``)."""


def _step_at(trace: ExecutionTrace, t_s: float) -> PlanStep | None:
    """The run of a moving plan step in progress at ``t_s`` (the later one at a boundary)."""
    found = None
    for step in trace.steps:
        if step.tag in _MOVING and step.t_start_s - 1e-9 <= t_s <= step.t_end_s + 1e-9:
            found = step
            if t_s < step.t_end_s - 1e-9:
                break
    return found


def twin_collisions(exe: BehaviorTree, trace: ExecutionTrace,
                    hits: tuple[Collision, ...]) -> tuple[PredictedCollision, ...]:
    """The twin's collisions (``hits``, from ``evaluate(trace).metrics``) of ``exe`` as
    :class:`PredictedCollision` values: each in the plan step whose run was in progress when it
    began (the trace's log of steps), with the object held then, the step's number and target pose
    (T_bkg_m of the TP the twin reports for it); the contacts of one held object with one object in
    one run of one step joined into one collision (the twin counts a bouncing graze as several)."""
    nodes = [n for _, n in exe.walk()]
    order = {path: k for k, (path, _) in enumerate(exe.trajectories(), start=1)}
    paths = [path for path, _ in exe.walk()]
    joined: dict[tuple[object, ...], PredictedCollision] = {}
    for c in hits:
        step = _step_at(trace, c.t_start_s)
        held = step.object if step is not None and step.object else trace.om
        phase, trajectory, number, target = CollisionPhase.STEP, None, None, None
        if step is not None and step.tag == "Grasp":
            phase = CollisionPhase.LIFT
        elif step is not None and step.tag == "Place":
            phase = CollisionPhase.PLACE
        elif step is not None:
            node = nodes[step.node_index]
            trajectory = order.get(paths[step.node_index])
            if isinstance(node, ExecTrajectory) and c.tp_index is not None and 1 <= c.tp_index <= len(node.waypoints):
                number = c.tp_index
                pose = node.waypoints[number - 1].target
                if isinstance(pose, NumericPose):
                    target = tuple(round(v, 6) for v in pose.values)
        run = (step.node_index, step.t_start_s) if step is not None else None
        key = (run, held, c.object, phase, number)
        was = joined.get(key)
        if was is None:
            nth = sum(1 for s in trace.steps if step is not None and s.node_index == step.node_index
                      and s.t_start_s <= step.t_start_s)
            joined[key] = PredictedCollision(held, c.object, phase, trajectory, number, c.t_start_s,
                                             c.peak_force_n, 1, max(nth, 1), target)
        else:
            joined[key] = replace(was, peak_force_n=max(was.peak_force_n, c.peak_force_n), contacts=was.contacts + 1)
    return tuple(sorted(joined.values(), key=lambda p: p.t_s))


def plan_check_for(plan: BehaviorTree, catalog: Catalog, layout: Layout | None = None) -> TwinCheck | None:
    """The check for a refiner of ``plan``: the twin when the plan pours (a jug over a container of
    the catalog), else None (nothing the twin predicts would change a question)."""
    return TwinCheck(catalog, layout) if pouring_pair(plan, catalog) is not None else None


__all__ = ["CACHE_PLANS", "TwinCheck", "plan_check_for", "pouring_pair", "twin_collisions"]
