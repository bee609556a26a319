"""The twin as the refiner's plan check: what a candidate plan pours and spills, before it is applied.

``refine`` defines the surface (:class:`replan.refine.check.PlanCheck`); this module implements it
with the digital twin (``replan.sim.verify``: the twin's own pouring model, no copy of its physics)
and is the one place the CLI, the web page and the evaluation get it from (:func:`plan_check_for`),
so the evaluation measures the refiner users have.

Cost: one twin run per candidate plan (about 50 ms for the four-pose pouring plans on one core),
cached by plan, so the current plan's run is shared by the next request (docs/interpreter.md).
"""

from __future__ import annotations

from collections import OrderedDict

from replan.bt import BehaviorTree, dumps
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.refine.check import Prediction

TYPE_CHECKING = False  # the twin is imported when a plan is first checked
if TYPE_CHECKING:
    from replan.sim import Layout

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
        """The twin's poured and spilled volume for ``exe``; None when it has no pouring or the twin
        cannot run it."""
        pair = pouring_pair(exe, self.catalog)
        if pair is None:
            return None
        key = dumps(exe)
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        from replan.sim import Layout, Limits, verify

        try:
            m = verify(exe, self.catalog, Limits(), layout=self.layout or Layout()).metrics
        except ReplanError:
            found = None
        else:
            container = self.catalog.get(pair[1])
            found = Prediction(m.poured_ml, m.spilled_ml + m.overflow_ml, 1000.0 * (container.capacity_l or 0.0),
                               container.name)
        self._cache[key] = found
        if len(self._cache) > CACHE_PLANS:
            self._cache.popitem(last=False)
        return found


def plan_check_for(plan: BehaviorTree, catalog: Catalog, layout: Layout | None = None) -> TwinCheck | None:
    """The check for a refiner of ``plan``: the twin when the plan pours (a jug over a container of
    the catalog), else None (nothing the twin predicts would change a question)."""
    return TwinCheck(catalog, layout) if pouring_pair(plan, catalog) is not None else None


__all__ = ["CACHE_PLANS", "TwinCheck", "plan_check_for", "pouring_pair"]
