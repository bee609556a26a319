"""Which trajectory a request edits on a plan with several (``families.route``), and the
catalog's aliases of interaction points ("next to the glass" is the glass's ``beside``).

The plans are built from the bundled examples: wiping (sponge over the tray, then put back) and
pouring (jug over the glass, then set down beside it) in one sequence, as the ``wipe-then-pour``
demo extracts; and the wiping twice, as ``wipe-twice``. Expectations come from the plans'
structure (which node holds the glass), not from the router.
"""

import pytest
from pydantic import ValidationError

from replan.bt import BehaviorTree, Place, Sequence
from replan.catalog import Catalog
from replan.catalog.schema import ObjectSpec
from replan.examples import example
from replan.refine.edits import AddPlace
from replan.refine.interpreter import canonical
from replan.refine.interpreter.backend import InterpreterBackend

CATALOG = Catalog.builtin()
WIPE = example("cleaning-vision", CATALOG).sem.root.children  # Grasp, ExecTrajectory, Grasp open
POUR = example("pouring-correct", CATALOG).sem.root.children  # Grasp, ExecTrajectory


def _wipe_then_pour() -> BehaviorTree:
    return BehaviorTree(Sequence(children=(WIPE[0], WIPE[1], Place("sponge"), POUR[0], POUR[1],
                                           Place("jug", "glass", "beside"))))


def _wipe_twice() -> BehaviorTree:
    return BehaviorTree(Sequence(children=(WIPE[0], WIPE[1], Place("sponge"), WIPE[0], WIPE[1], Place("sponge"))))


def _node_of(tree: BehaviorTree, reference: str) -> int:
    return next(k for k, (_, t) in enumerate(tree.trajectories(), start=1) if t.reference == reference)


def _read(tree: BehaviorTree, request: str):
    return InterpreterBackend().refine(tree, request, CATALOG)


@pytest.mark.parametrize("request_text", ["Please pour less water.", "pour less water", "tilt the jug less"])
def test_pouring_words_edit_the_pouring_trajectory(request_text):
    tree = _wipe_then_pour()
    r = _read(tree, request_text)
    assert r.question is None and r.refusal is None and r.edits
    assert {getattr(e, "node", None) for e in r.edits} == {_node_of(tree, "glass")}


def test_pouring_request_edits_like_on_the_pouring_plan_alone():
    alone = _read(example("pouring-correct", CATALOG).sem, "Please pour less water.")
    both = _read(_wipe_then_pour(), "Please pour less water.")
    assert [e.model_dump(exclude={"node"}) for e in both.edits] == [e.model_dump(exclude={"node"}) for e in alone.edits]


@pytest.mark.parametrize("request_text", ["clean the whole tray", "wipe more softly", "press more softly"])
def test_wiping_words_edit_the_wiping_trajectory(request_text):
    tree = _wipe_then_pour()
    r = _read(tree, request_text)
    assert r.question is None and r.edits
    assert {getattr(e, "node", None) for e in r.edits} == {_node_of(tree, "tray")}


def test_two_families_in_one_request_each_go_to_their_trajectory():
    tree = _wipe_then_pour()
    r = _read(tree, "wipe the tray and pour less water")
    assert r.question is None
    nodes = [getattr(e, "node", None) for e in r.edits]
    assert _node_of(tree, "tray") in nodes and _node_of(tree, "glass") in nodes


def test_a_request_naming_no_family_asks_which_trajectory():
    tree = _wipe_then_pour()
    r = _read(tree, "make step 2 slower")
    assert r.question is not None and not r.edits and r.tree is tree
    assert "tray" in r.question.text and "glass" in r.question.text
    # each alternative applies without asking, on its own trajectory
    nodes = set()
    for alternative in r.question.alternatives:
        answer = _read(tree, alternative)
        assert answer.question is None and answer.edits
        nodes |= {e.node for e in answer.edits}
    assert nodes == {1, 2}


def test_a_vague_request_on_two_trajectories_offers_requests_of_both_families():
    r = _read(_wipe_then_pour(), "make it better")
    assert r.question is not None
    assert any("pour" in a for a in r.question.alternatives) and any("tray" in a for a in r.question.alternatives)


def test_words_that_fit_two_trajectories_alike_apply_to_both():
    tree = _wipe_twice()
    r = _read(tree, "clean the whole tray")
    assert r.question is None
    alone = _read(example("cleaning-vision", CATALOG).sem, "clean the whole tray")
    for k in (1, 2):  # each wiping gets what the wiping alone would get
        mine = [e.model_dump(exclude={"node"}) for e in r.edits if e.node == k]
        assert mine == [e.model_dump(exclude={"node"}) for e in alone.edits]


def test_steps_of_two_trajectories_of_one_family_ask_which():
    tree = _wipe_twice()
    r = _read(tree, "make step 3 touch the tray")
    assert r.question is not None and not r.edits
    rendered = r.question.alternatives
    assert len(rendered) == 2 and rendered[1].startswith("in trajectory 2:")
    assert canonical.parse(rendered[1], {1: CATALOG.ip_names("tray"), 2: CATALOG.ip_names("tray")})


def test_one_trajectory_plans_are_not_asked():
    r = _read(example("cleaning-vision", CATALOG).sem, "make step 2 slower")
    assert r.question is None and r.edits


# ---------------------------------------------------------------------- aliases of points


@pytest.mark.parametrize("request_text", [
    "put the jug down next to the glass", "put the jug next to the glass", "set the jug down by the glass",
    "put the jug down by the side of the glass", "put the jug beside the glass"])
def test_synonyms_of_beside_place_the_jug_there(request_text):
    r = _read(_wipe_then_pour(), request_text)
    assert r.refusal is None and r.question is None
    assert r.edits == (AddPlace(object="jug", reference="glass", ip="beside"),)


def test_an_alias_without_the_object_after_it_is_no_point():
    # "by" is the alias only as a preposition of the glass: "by hand" names no point
    r = _read(_wipe_then_pour(), "put the jug down by hand")
    assert not any(isinstance(e, AddPlace) and e.ip == "beside" for e in r.edits)


def test_catalog_aliases_come_from_the_catalog_file():
    assert "next to" in CATALOG.ip_aliases("glass")["beside"]
    assert CATALOG.ip_aliases("tray") == {}


def test_catalog_rejects_aliases_of_unknown_points():
    with pytest.raises(ValidationError, match="no interaction point"):
        ObjectSpec(name="cup", interaction_points={"rim": (0.0, 0.0, 0.1)}, ip_aliases={"side": ("next to",)})
    with pytest.raises(ValidationError, match="itself an interaction point"):
        ObjectSpec(name="cup", interaction_points={"rim": (0.0, 0.0, 0.1), "top": (0.0, 0.0, 0.2)},
                   ip_aliases={"rim": ("top",)})


def test_it_is_the_held_object_that_works_at_the_named_place():
    r = _read(_wipe_then_pour(), "put it next to the glass")  # the jug pours into the glass
    assert r.edits == (AddPlace(object="jug", reference="glass", ip="beside"),)


def test_it_with_two_held_objects_and_no_hint_asks():
    r = _read(_wipe_then_pour(), "put it on the table")
    assert r.question is not None and not r.edits


def test_a_reference_to_the_last_change_goes_to_the_trajectory_it_touched():
    """"make it slower" names no task: on a plan of several trajectories it would ask which one;
    right after a change to the pouring it is that change's step, on the pouring trajectory."""
    from replan.refine.backend import Focus

    tree = _wipe_then_pour()
    pour = _node_of(tree, "glass")
    assert _read(tree, "make it slower").question is not None  # no focus: which trajectory?
    r = InterpreterBackend().refine(tree, "make it slower", CATALOG, focus=Focus(pour, (2,)))
    assert r.question is None and r.refusal is None and r.edits
    assert {(getattr(e, "node", None), tuple(getattr(e, "steps", ()))) for e in r.edits} == {(pour, (2,))}
