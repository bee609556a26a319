"""Paraphrases written for these tests (not from the evaluation files): the direction of the
change must follow the request."""

import pytest

from replan.catalog import Catalog
from replan.eval.judges import pour_index, pour_onset_deg
from replan.examples import example
from replan.refine.interpreter import InterpreterBackend
from replan.semantic import decode

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()


def _index(sem):
    node = decode(sem, example("pouring-correct").exe, CAT).trajectories()[0][1]
    return pour_index(node, pour_onset_deg(CAT, node.object))


@pytest.mark.parametrize("request_text", ["Make it a short pour.", "Just a brief pour please.",
                                          "Only a small amount this time.", "Not so much water, thanks."])
def test_less_water_paraphrases_pour_less(request_text):
    start = example("pouring-correct").sem
    out = BACKEND.refine(start, request_text, CAT)
    assert out.edits and not out.not_understood
    assert 0 < _index(out.tree) < _index(start)


@pytest.mark.parametrize("request_text", ["I want a big serving of water.", "A generous pour, please.",
                                          "I could drink a large amount."])
def test_more_water_paraphrases_pour_more(request_text):
    start = example("pouring-correct").sem
    out = BACKEND.refine(start, request_text, CAT)
    assert out.edits and not out.not_understood
    assert _index(out.tree) > _index(start)


def test_clean_everywhere_keeps_the_approach_above():
    out = BACKEND.refine(example("cleaning-user-study").sem, "Clean the tray everywhere.", CAT)
    labels = [w.target for w in out.tree.trajectories()[0][1].waypoints]
    assert labels[0].vertical == "above"
    assert all(label.vertical == "touching" for label in labels[1:])


def _labels(tree):
    return [w.target for w in tree.trajectories()[0][1].waypoints]


@pytest.mark.parametrize("request_text", ["Put the sponge on the tray for every step after the first.",
                                          "Touch the tray in all steps except the first one."])
def test_every_step_after_the_first_keeps_the_approach(request_text):
    out = BACKEND.refine(example("cleaning-user-study").sem, request_text, CAT)
    labels = _labels(out.tree)
    assert labels[0].vertical == "above" and all(lab.vertical == "touching" for lab in labels[1:])


def test_plural_corners_name_each_corner_of_the_row():
    out = BACKEND.refine(example("cleaning-user-study").sem, "Add the bottom corners at the end.", CAT)
    assert [lab.ip for lab in _labels(out.tree)[-2:]] == ["bottom-left corner", "bottom-right corner"]
    assert not out.not_understood


def test_all_the_angles_to_zero_without_a_unit():
    out = BACKEND.refine(example("cleaning-user-study").sem, "Set all the angles to zero.", CAT)
    assert {lab.angle_deg for lab in _labels(out.tree)} == {0}


def test_extending_the_zig_zag_to_a_region_wipes_it():
    request_text = "Please extend the zig-zag to the bottom of the tray."
    out = BACKEND.refine(example("cleaning-user-study").sem, request_text, CAT)
    ips = [lab.ip for lab in _labels(out.tree)]
    assert "bottom-left corner" in ips and "bottom-right corner" in ips
    assert out.tree.trajectories()[0][1].stiffness == "low"


def test_tilt_only_to_an_angle_caps_the_pouring_tilt():
    out = BACKEND.refine(example("pouring-correct").sem, "Tilt the jug only to 60 degrees.", CAT)
    tilts = [lab.angle_deg for lab in _labels(out.tree) if lab.axis == "tilting"]
    assert min(tilts) == -60 and -45 in tilts


def test_ordinals_joined_by_and_share_their_noun():
    out = BACKEND.refine(example("cleaning-vision").sem, "Swap the second and the third step.", CAT)
    before = [lab.ip for lab in _labels(example("cleaning-vision").sem)]
    after = [lab.ip for lab in _labels(out.tree)]
    assert after[1:3] == [before[2], before[1]]


def test_everything_faster_is_a_speed_not_a_region():
    start = example("cleaning-vision").sem
    out = BACKEND.refine(start, "Make everything twice as fast.", CAT)
    assert _labels(out.tree) == _labels(start)
    durations = [w.duration_s for w in out.tree.trajectories()[0][1].waypoints]
    assert durations == pytest.approx([w.duration_s / 2 for w in start.trajectories()[0][1].waypoints])
