"""Diffs between plan versions, per node, per target pose and per attribute."""

from __future__ import annotations

import json

from replan.bt import BehaviorTree, Grasp, Sequence
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.diff import diff_plans
from replan.refine.edits import apply_edits, parse_edits

CATALOG = Catalog.builtin()
START = example("cleaning-user-study", CATALOG).sem


def edited(*ops: dict) -> BehaviorTree:  # type: ignore[type-arg]
    return apply_edits(START, parse_edits(json.dumps({"edits": list(ops)})).edits, CATALOG).tree


def test_identical_plans_have_no_diff() -> None:
    d = diff_plans(START, START)
    assert d.empty and d.text() == "no changes"


def test_label_components_and_durations_are_separate_attributes() -> None:
    new = edited({"op": "set_label", "steps": [3], "vertical": "touching", "angle_deg": 0},
                 {"op": "set_duration", "steps": [3], "duration_s": 4.0})
    [node] = diff_plans(START, new).nodes
    [pose] = node.poses
    assert (pose.kind, pose.old_index, pose.new_index) == ("changed", 3, 3)
    assert [(c.attribute, c.old, c.new) for c in pose.changes] == [
        ("vertical", "above", "touching"), ("rotation", "turning -45°", "turning 0°"), ("duration_s", "2", "4")]
    assert "~ TP3: vertical above -> touching; rotation turning -45° -> turning 0°; duration_s 2 -> 4" in node.text()


def test_an_insertion_is_one_addition_not_a_cascade() -> None:
    new = edited({"op": "insert", "position": 3, "labels": ["center, touching, turning 0°"]})
    [node] = diff_plans(START, new).nodes
    assert [(p.kind, p.new_index) for p in node.poses] == [("added", 3)]
    assert node.poses[0].text() == "+ TP3: center, touching, turning 0° (2 s)"


def test_deletion_stiffness_and_moves() -> None:
    new = edited({"op": "delete", "steps": [1]}, {"op": "set_stiffness", "stiffness": "low"})
    [node] = diff_plans(START, new).nodes
    assert [(a.attribute, a.old, a.new) for a in node.attributes] == [("stiffness", "medium", "low")]
    assert [(p.kind, p.old_index) for p in node.poses] == [("removed", 1)]
    assert "stiffness medium -> low" in node.text() and "- TP1 (removed)" in node.text()


def test_added_and_removed_nodes() -> None:
    assert isinstance(START.root, Sequence)
    kids = START.root.children
    new = BehaviorTree(Sequence(children=(*kids[:2], Grasp("sponge", "open"), Grasp("tray", "close"))))
    d = diff_plans(START, new)
    assert [(n.kind, n.title) for n in d.nodes] == [("added", "Grasp tray close")]
    gone = diff_plans(new, START)
    assert [(n.kind, n.old_index) for n in gone.nodes] == [("removed", 4)]
    assert json.loads(json.dumps(d.as_dict()))["nodes"][0]["kind"] == "added"


def test_numeric_plans_diff_by_pose() -> None:
    exe = example("cleaning-user-study", CATALOG).exe
    other = example("cleaning-vision", CATALOG).exe
    [node] = diff_plans(exe, other).nodes
    assert node.poses and all("xyz=(" in p.text() for p in node.poses)
