"""apply_edits: each op on the example plans, errors naming the op and the choices, immutability."""

from __future__ import annotations

import numpy as np
import pytest

from replan.bt import ExecTrajectory, Grasp, SemanticLabel, dumps
from replan.catalog import Catalog
from replan.examples import example
from replan.refine import (
    AddNode,
    Delete,
    EditError,
    Insert,
    Move,
    RemoveNode,
    RepeatRange,
    ReplaceRange,
    SetDuration,
    SetLabel,
    SetStiffness,
    Swap,
    apply_edits,
)
from replan.semantic import validate_plan

CATALOG = Catalog.builtin()


def _plan(name: str = "cleaning-user-study"):
    return example(name, CATALOG).sem


def _labels(tree, node: int = 1) -> list[SemanticLabel]:
    traj = tree.trajectories()[node - 1][1]
    return [w.target for w in traj.waypoints]


def _traj(tree, node: int = 1) -> ExecTrajectory:
    return tree.trajectories()[node - 1][1]


def test_set_label_changes_only_the_given_components():
    sem = _plan()
    out = apply_edits(sem, [SetLabel(steps=[2, 3], vertical="touching")], CATALOG)
    before, after = _labels(sem), _labels(out.tree)
    assert [l.vertical for l in after] == ["above", "touching", "touching", "above", "above"]
    assert [(l.ip, l.axis, l.angle_deg) for l in after] == [(l.ip, l.axis, l.angle_deg) for l in before]
    assert out.descriptions == ("step 2: above -> touching", "step 3: above -> touching")


def test_set_label_reads_ip_variants_and_wraps_angles():
    out = apply_edits(_plan(), [SetLabel(steps=[4], ip="left bottom corner", angle_deg=270)], CATALOG)
    label = _labels(out.tree)[3]
    assert (label.ip, label.angle_deg) == ("bottom-left corner", -90)


def test_set_label_synonyms_are_read_by_the_schema():
    op = SetLabel.model_validate({"op": "set_label", "steps": [1], "vertical": "In Contact", "axis": "tilt"})
    assert (op.vertical, op.axis) == ("touching", "tilting")


def test_insert_at_every_position_keeps_the_others_in_order():
    sem = _plan()
    n = len(_labels(sem))
    for pos in range(1, n + 2):
        out = apply_edits(sem, [Insert(position=pos, labels=["center, touching, turning 0°"])], CATALOG)
        labels = _labels(out.tree)
        assert len(labels) == n + 1
        assert labels[pos - 1] == SemanticLabel("center", "touching", "turning", 0)
        assert labels[:pos - 1] + labels[pos:] == _labels(sem)
        assert _traj(out.tree).waypoints[pos - 1].duration_s == 2.0


def test_insert_reads_labels_tolerantly_and_reports_it():
    out = apply_edits(_plan(), [Insert(position=6, labels=["bottom right corner, in contact, rotate -45"],
                                       durations_s=[3.0])], CATALOG)
    assert _labels(out.tree)[-1] == SemanticLabel("bottom-right corner", "touching", "turning", -45)
    assert _traj(out.tree).waypoints[-1].duration_s == 3.0
    assert any("read as 'bottom-right corner'" in d for d in out.descriptions)


def test_delete_move_swap():
    sem = _plan()
    ips = [l.ip for l in _labels(sem)]
    out = apply_edits(sem, [Delete(steps=[1, 3])], CATALOG)
    assert [l.ip for l in _labels(out.tree)] == [ips[1], ips[3], ips[4]]
    out = apply_edits(sem, [Move(step=5, to=2)], CATALOG)
    assert [l.ip for l in _labels(out.tree)] == [ips[0], ips[4], ips[1], ips[2], ips[3]]
    out = apply_edits(sem, [Swap(a=1, b=5)], CATALOG)
    assert [l.ip for l in _labels(out.tree)] == [ips[4], *ips[1:4], ips[0]]


def test_replace_range_keeps_durations_of_replaced_steps():
    sem = _plan()
    out = apply_edits(sem, [ReplaceRange(start=4, end=5, labels=[
        "bottom-left corner, touching, turning 0°", "bottom-right corner, touching, turning 0°",
        "center, touching, turning 0°"])], CATALOG)
    traj = _traj(out.tree)
    assert [l.ip for l in _labels(out.tree)][3:] == ["bottom-left corner", "bottom-right corner", "center"]
    assert [w.duration_s for w in traj.waypoints][3:] == [2.0, 2.0, 2.0]


def test_repeat_range_default_and_explicit_position():
    sem = _plan("pouring-correct")
    labels = _labels(sem)
    out = apply_edits(sem, [RepeatRange(start=2, end=3, times=2)], CATALOG)
    assert _labels(out.tree) == [labels[0], labels[1], labels[2], labels[1], labels[2],
                                 labels[1], labels[2], labels[3]]
    out = apply_edits(sem, [RepeatRange(start=2, end=4, position=5)], CATALOG)
    assert _labels(out.tree) == labels + labels[1:4]


def test_set_stiffness_and_durations():
    sem = _plan()
    out = apply_edits(sem, [SetStiffness(stiffness="low"), SetDuration(steps=[2], duration_s=3.5),
                            SetDuration(scale=2.0)], CATALOG)
    traj = _traj(out.tree)
    assert traj.stiffness == "low"
    base = [w.duration_s for w in _traj(sem).waypoints]
    assert [w.duration_s for w in traj.waypoints] == pytest.approx(
        [2 * d if i != 1 else 7.0 for i, d in enumerate(base)])
    assert out.descriptions[0] == "stiffness medium -> low"


def test_add_and_remove_nodes():
    sem = _plan()
    out = apply_edits(sem, [
        AddNode(position=4, node_type="ExecTrajectory", object="sponge", reference="tray",
                stiffness="low", labels=["center, touching, turning 0°"]),
        AddNode(position=5, node_type="Grasp", object="sponge", action="open"),
        RemoveNode(position=3),
    ], CATALOG)
    kids = out.tree.root.children
    assert [k.tag for k in kids] == ["Grasp", "ExecTrajectory", "ExecTrajectory", "Grasp"]
    assert isinstance(kids[2], ExecTrajectory) and kids[2].stiffness == "low"
    assert isinstance(kids[3], Grasp) and kids[3].action == "open"
    # edits refer to the tree left by the previous edit: node 2 is the new trajectory
    out2 = apply_edits(out.tree, [SetLabel(node=2, steps=[1], vertical="above")], CATALOG)
    assert _labels(out2.tree, 2)[0].vertical == "above"


@pytest.mark.parametrize(("edit", "needle"), [
    (SetLabel(steps=[6], vertical="touching"), "valid steps: 1..5"),
    (SetLabel(node=2, steps=[1], vertical="touching"), "ExecTrajectory nodes 1..1"),
    (SetLabel(steps=[1], ip="the moon"), "known: top-left corner"),
    (SetLabel(steps=[1]), "nothing to set"),
    (Insert(position=7, labels=["center, touching, turning 0°"]), "valid positions: 1..6"),
    (Insert(position=1, labels=["center, touching"]), "no rotation axis"),
    (Insert(position=1, labels=["center, touching, turning 0°"], durations_s=[1.0, 2.0]), "one per label"),
    (Delete(steps=[1, 2, 3, 4, 5]), "at least one target pose"),
    (Move(step=1, to=9), "target position 9"),
    (ReplaceRange(start=4, end=2, labels=["center, touching, turning 0°"]), "after end"),
    (RepeatRange(start=1, end=2, times=0), "times must be"),
    (SetDuration(steps=[1]), "exactly one of"),
    (SetDuration(scale=-1.0), "must be in"),
    (AddNode(position=2, node_type="Grasp", object="spoon", action="open"), "known:"),
    (AddNode(position=2, node_type="Grasp", object="sponge"), "close or open"),
    (RemoveNode(position=4), "valid positions: 1..3"),
])
def test_invalid_edits_name_the_op_and_the_choices(edit, needle):
    sem = _plan()
    before = dumps(sem)
    with pytest.raises(EditError) as info:
        apply_edits(sem, [SetStiffness(stiffness="low"), edit], CATALOG)
    assert info.value.index == 2 and info.value.op == edit.op
    assert needle in str(info.value) and str(info.value).startswith(f"edit 2 ({edit.op}):")
    assert dumps(sem) == before


def test_constructed_bad_stiffness_is_an_edit_error():
    bad = SetStiffness.model_construct(op="set_stiffness", node=1, stiffness="wobbly")
    with pytest.raises(EditError, match="valid: low, medium, high"):
        apply_edits(_plan(), [bad], CATALOG)


def test_numeric_plans_refuse_label_edits():
    with pytest.raises(EditError, match="semantic plans"):
        apply_edits(example("pouring-correct", CATALOG).exe, [SetLabel(steps=[1], angle_deg=0)], CATALOG)


def test_random_edit_sequences_give_valid_plans_and_never_touch_the_input():
    rng = np.random.default_rng(7)
    ips = CATALOG.ip_names("tray")
    for name in ("cleaning-vision", "cleaning-user-study"):
        sem = _plan(name)
        before = dumps(sem)
        for _ in range(40):
            tree = sem
            for _ in range(4):
                n = len(_labels(tree))
                label = f"{ips[rng.integers(len(ips))]}, touching, turning {int(rng.choice([0, 45, -90]))}°"
                choices = [
                    SetLabel(steps=[int(rng.integers(1, n + 1))], vertical="below"),
                    Insert(position=int(rng.integers(1, n + 2)), labels=[label]),
                    Move(step=int(rng.integers(1, n + 1)), to=int(rng.integers(1, n + 1))),
                    RepeatRange(start=1, end=int(rng.integers(1, n + 1))),
                    SetDuration(scale=float(rng.uniform(0.5, 2.0))),
                ]
                if n > 1:
                    choices.append(Delete(steps=[int(rng.integers(1, n + 1))]))
                tree = apply_edits(tree, [choices[int(rng.integers(len(choices)))]], CATALOG).tree
            checked = validate_plan(dumps(tree), CATALOG, previous=sem)
            assert checked.tree == tree and checked.repairs == ()
        assert dumps(sem) == before
