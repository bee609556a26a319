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
