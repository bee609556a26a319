"""The interpreter on cleaning plans: contact, stiffness, covering regions (checked geometrically)."""

from __future__ import annotations

import numpy as np
import pytest

from replan.bt import SemanticLabel
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.interpreter import InterpreterBackend
from replan.semantic import decode

CATALOG = Catalog.builtin()
BACKEND = InterpreterBackend()
TRAY_X, TRAY_Y = 0.40, 0.30


def _run(name: str, *requests: str):
    ex = example(name, CATALOG)
    tree = ex.sem
    results = []
    for request in requests:
        r = BACKEND.refine(tree, request, CATALOG)
        results.append(r)
        tree = r.tree
    return ex, tree, results


def _labels(tree) -> list[SemanticLabel]:
    return [w.target for w in tree.trajectories()[0][1].waypoints]


def _cells_crossed(ex, tree, tol_m: float = 1e-3) -> set[tuple[int, int]]:
    """Cells of a 3x3 grid over the tray's top face crossed by the decoded contact path."""
    exe = decode(tree, ex.exe, CATALOG)
    xy = [w.target.matrix[:2, 3] for w in exe.trajectories()[0][1].waypoints]
    touching = [l.vertical == "touching" for l in _labels(tree)]
    cells = set()
    for k in range(len(xy) - 1):
        if not (touching[k] and touching[k + 1]):
            continue
        for t in np.linspace(0.0, 1.0, 200):
            x, y = xy[k] + t * (xy[k + 1] - xy[k])
            fx = (x + TRAY_X / 2) / TRAY_X * 3
            fy = (y + TRAY_Y / 2) / TRAY_Y * 3
            for cx in {int(np.floor(fx - tol_m * 3 / TRAY_X)), int(np.floor(fx + tol_m * 3 / TRAY_X))}:
                for cy in {int(np.floor(fy - tol_m * 3 / TRAY_Y)), int(np.floor(fy + tol_m * 3 / TRAY_Y))}:
                    cells.add((min(max(cy, 0), 2), min(max(cx, 0), 2)))
    return cells


ALL_CELLS = {(r, c) for r in range(3) for c in range(3)}


def _contact_after_approach(tree) -> bool:
    return all(l.vertical == "touching" for l in _labels(tree)[1:])


@pytest.mark.parametrize("request_text", [
    "The robot wipes the tray with the sponge.",
    "this is a scrubbing job, so the sponge must stay on the tray",
    "We are washing the tray.",
    "the sponge has to keep in contact with the tray the whole time",
])
def test_cleaning_means_contact_after_the_approach_and_low_stiffness(request_text):
    ex, tree, (r,) = _run("cleaning-vision", request_text)
    labels = _labels(tree)
    assert labels[0] == _labels(ex.sem)[0]
    assert _contact_after_approach(tree)
    assert [l.ip for l in labels] == [l.ip for l in _labels(ex.sem)]
    assert tree.trajectories()[0][1].stiffness == "low"
    assert r.not_understood == ()


@pytest.mark.parametrize("request_text", [
    "I need the sponge to wipe every part of the tray",
    "Please scrub the entire surface of the tray.",
    "clean all of the tray",
    "Wipe the tray completely.",
])
def test_whole_tray_from_the_user_study_plan_covers_all_nine_cells(request_text):
    ex, tree, (r,) = _run("cleaning-user-study", request_text)
    labels = _labels(tree)
    assert _contact_after_approach(tree)
    assert tree.trajectories()[0][1].stiffness == "low"
    assert _cells_crossed(ex, tree) == ALL_CELLS
    added = labels[len(_labels(ex.sem)):]
    assert added and all(l.angle_deg == 0 and l.axis == "turning" for l in added)
    assert [l.ip for l in labels[:5]] == [l.ip for l in _labels(ex.sem)]
    assert r.not_understood == ()


def test_the_first_request_alone_does_not_cover_the_bottom_row():
    ex, tree, _ = _run("cleaning-user-study", "you are cleaning the tray")
    assert not {(0, 0), (0, 1), (0, 2)} <= _cells_crossed(ex, tree)


@pytest.mark.parametrize(("requests", "cells"), [
    (("We clean the tray.", "Wipe the right side as well."), {(0, 2), (1, 2), (2, 2)}),
    (("We clean the tray.", "now the lower part too"), {(0, 0), (0, 1), (0, 2)}),
    (("Wipe the tray, and go over the whole tray please",), ALL_CELLS),
    (("We clean the tray.", "finish the cleaning job"), ALL_CELLS),
])
def test_regions_on_the_vision_plan(requests, cells):
    ex, tree, results = _run("cleaning-vision", *requests)
    assert cells <= _cells_crossed(ex, tree)
    assert _contact_after_approach(tree)
    assert all(r.not_understood == () for r in results)
    assert [l.ip for l in _labels(tree)[:5]] == [l.ip for l in _labels(ex.sem)]


def test_a_region_already_covered_adds_nothing_and_says_so():
    _ex, tree, (first, second) = _run("cleaning-user-study", "clean the whole tray", "also clean the top part")
    assert len(_labels(tree)) == len(_labels(first.tree))
    assert any("already covers" in d for d in second.descriptions)


def test_named_points_with_contact_words():
    ex, tree, (_r,) = _run(
        "cleaning-user-study",
        "From step 2 you must rub the tray. After the last step, go to the bottom-right corner and then "
        "to the bottom left one, pressing on the tray.")
    labels = _labels(tree)
    assert [l.ip for l in labels[5:]] == ["bottom-right corner", "bottom-left corner"]
    assert _contact_after_approach(tree)
    assert _cells_crossed(ex, tree) == ALL_CELLS


def test_narrating_the_plan_references_existing_steps():
    _ex, tree, (_r,) = _run(
        "cleaning-user-study",
        "The sponge should press on the top left corner, then go to the top right corner while touching; "
        "after that it goes to the bottom left corner in contact and finally to the bottom right corner.")
    ips = [l.ip for l in _labels(tree)]
    assert ips[:3] == ["top-left corner", "top-left corner", "top-right corner"]
    assert ips.index("bottom-left corner") == 3 and ips.index("bottom-right corner") == 4
    assert ips.count("top-right corner") == 1


def test_a_path_that_starts_somewhere_replaces_the_path_after_the_approach():
    ex, tree, (_r,) = _run(
        "cleaning-user-study",
        "We wipe the tray: start from the bottom left corner, bottom edge midpoint, bottom right corner, "
        "then the right edge mid point, the center and the left edge mid point.")
    labels = _labels(tree)
    assert labels[0] == _labels(ex.sem)[0]
    assert [l.ip for l in labels[1:]] == ["bottom-left corner", "bottom-edge mid point", "bottom-right corner",
                                         "right-edge mid point", "center", "left-edge mid point"]
    assert _contact_after_approach(tree)


def test_pass_by_after_a_named_point():
    _ex, tree, (_r,) = _run("cleaning-user-study",
                          "once past the top right corner, pass through the center with the sponge on the tray")
    ips = [l.ip for l in _labels(tree)]
    assert ips[ips.index("top-right corner") + 1] == "center"
    assert _labels(tree)[ips.index("center")].vertical == "touching"


def test_without_touching_lifts_every_pose():
    _ex, tree, _ = _run("cleaning-vision", "do it without touching the tray")
    assert all(l.vertical == "above" for l in _labels(tree))


def test_an_edge_to_clean_is_a_region_not_its_mid_point():
    ex, tree, _ = _run("cleaning-user-study", "the bottom edge has not been wiped yet")
    assert {(0, 0), (0, 1), (0, 2)} <= _cells_crossed(ex, tree)
    assert "bottom-edge mid point" not in [l.ip for l in _labels(tree)]


def test_a_rotation_rule_next_to_cleaning_words_holds_for_every_step():
    _, tree, _ = _run("cleaning-user-study", "keep the sponge straight during the whole wipe")
    assert {l.angle_deg for l in _labels(tree)} == {0}
    assert _contact_after_approach(tree)
