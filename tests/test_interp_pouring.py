"""The interpreter on pouring plans: amount (less / more / empty), avoiding the glass, tilting back."""

from __future__ import annotations

import pytest

from replan.bt import SemanticLabel
from replan.catalog import Catalog, pour_onset_deg
from replan.examples import example
from replan.refine.interpreter import InterpreterBackend

CATALOG = Catalog.builtin()
BACKEND = InterpreterBackend()


def _refine(name: str, request: str):
    sem = example(name, CATALOG).sem
    return sem, BACKEND.refine(sem, request, CATALOG)


def _traj(tree):
    return tree.trajectories()[0][1]


def _labels(tree) -> list[SemanticLabel]:
    return [w.target for w in _traj(tree).waypoints]


def _max_tilt(tree) -> int:
    return max(abs(l.angle_deg) for l in _labels(tree) if l.axis == "tilting")


def _tilted(tree, at_least: int = 30) -> list[int]:
    return [i for i, l in enumerate(_labels(tree)) if l.axis == "tilting" and abs(l.angle_deg) >= at_least]


def _time_tilted_s(tree, at_least: int = 60) -> float:
    """Seconds spent moving into, holding at, or out of the poses tilted at least ``at_least``."""
    wps = _traj(tree).waypoints
    deep = set(_tilted(tree, at_least))
    return sum(w.duration_s for i, w in enumerate(wps) if i in deep or (i - 1) in deep)


LESS = [
    "Pour a smaller quantity please",
    "Only a little water for me",
    "That's way too much water",
    "I do not want the glass to be full",
    "careful, it will overflow",
    "Less water, please",
    "reduce the amount you pour",
    "leave a little room at the top of the glass",
    "not that much!",
    "I'd rather not have the glass filled to the top",
    "stop pouring a bit earlier",
]
MORE = [
    "Give me extra water",
    "pour a larger amount",
    "I want my glass full",
    "fill it to the brim",
    "the glass is still half empty",
    "that is not enough water",
    "I'm very thirsty",
    "keep pouring a little longer",
    "do the pouring again",
    "could you leave less empty space in the glass?",
    "don't give me less, give me more",
]


@pytest.mark.parametrize("request_text", LESS)
def test_pour_less_reduces_tilt_or_time_and_never_adds_pouring(request_text):
    sem, r = _refine("pouring-correct", request_text)
    assert r.edits and r.not_understood == ()
    assert _max_tilt(r.tree) <= _max_tilt(sem)
    assert len(_tilted(r.tree)) <= len(_tilted(sem))
    assert _max_tilt(r.tree) < _max_tilt(sem) or _time_tilted_s(r.tree) < _time_tilted_s(sem)
    assert _labels(r.tree)[-1] == _labels(sem)[-1]  # still tilts back


@pytest.mark.parametrize("request_text", MORE)
def test_pour_more_tilts_deeper_holds_or_repeats(request_text):
    sem, r = _refine("pouring-correct", request_text)
    assert r.edits and r.not_understood == ()
    assert _max_tilt(r.tree) >= _max_tilt(sem)
    assert _max_tilt(r.tree) > _max_tilt(sem) or len(_tilted(r.tree)) > len(_tilted(sem)) or _runs(r.tree) > 1
    assert _labels(r.tree)[-1] == _labels(sem)[-1]


def _runs(tree):
    """How often the pouring trajectory runs (its BT.CPP Repeat's num_cycles, else 1)."""
    from replan.bt import Repeat

    return next((n.num_cycles for _, n in tree.walk() if isinstance(n, Repeat)), 1)


def test_pour_less_keeps_the_tilt_above_the_onset_computed_from_the_catalog():
    onset = pour_onset_deg(CATALOG.get("jug"))
    assert 40 < onset < 75  # the water in the 1 l jug reaches the spout at about 60°
    tilts = {}
    for text in ("pour a bit less water", "pour less water", "pour much less water"):
        _, r = _refine("pouring-correct", text)
        tilts[text] = -_labels(r.tree)[2].angle_deg
        assert [l.angle_deg for k, l in enumerate(_labels(r.tree)) if k != 2] == [0, -45, 0]
    assert 90 > tilts["pour a bit less water"] > tilts["pour less water"] > tilts["pour much less water"] > onset


def test_pour_more_holds_the_demonstrated_deepest_tilt_instead_of_tilting_further():
    sem, r = _refine("pouring-correct", "pour more water")
    labels = _labels(r.tree)
    assert _max_tilt(r.tree) == _max_tilt(sem) and labels[3] == labels[2]
    _, tilt = _refine("pouring-correct", "more water please, tilt the jug further")
    assert _max_tilt(tilt.tree) > _max_tilt(sem)


def test_less_after_more_by_repetition_removes_the_repetition():
    sem, more = _refine("pouring-correct", "pour it again")
    assert _labels(more.tree) == _labels(sem) and _runs(more.tree) == 2  # a Repeat around the pour, no copies
    less = BACKEND.refine(more.tree, "now that is too much", CATALOG)
    assert less.tree == sem


EMPTY = ["pour out all the water", "empty the whole jug into the glass", "pour until the jug is empty"]


@pytest.mark.parametrize("request_text", EMPTY[:2])
def test_emptying_a_jug_larger_than_the_glass_fills_the_glass_and_says_why(request_text):
    sem, r = _refine("pouring-correct", request_text)
    labels = _labels(r.tree)
    assert _max_tilt(r.tree) == _max_tilt(sem) and labels.count(labels[2]) == 2
    assert _traj(r.tree).waypoints[3].duration_s >= 1.0
    jug, glass = CATALOG.get("jug").fill_l, CATALOG.get("glass").capacity_l
    assert jug > glass and any(f"{jug:g} l" in d and f"{glass:g} l" in d for d in r.descriptions)


@pytest.mark.parametrize("request_text", EMPTY)
def test_emptying_a_jug_that_fits_tilts_to_135_and_holds(request_text):
    small = CATALOG.get("jug").model_copy(update={"fill_l": 0.2})
    catalog = Catalog({**CATALOG.objects, "jug": small})
    sem = example("pouring-correct", catalog).sem
    r = BACKEND.refine(sem, request_text, catalog)
    tilts = [l.angle_deg for l in _labels(r.tree)]
    assert min(tilts) == -135 and tilts.count(-135) >= 2
    assert _time_tilted_s(r.tree, 120) >= 3.0


@pytest.mark.parametrize("request_text", [
    "pour without touching the glass", "please don't bump into the glass", "the jug hits the glass",
])
def test_avoiding_the_glass_means_above(request_text):
    sem, r = _refine("pouring-vision", request_text)
    assert [l.vertical for l in _labels(r.tree)] == ["above", "above", "above"]
    assert [(l.ip, l.angle_deg) for l in _labels(r.tree)] == [(l.ip, l.angle_deg) for l in _labels(sem)]


@pytest.mark.parametrize("request_text", [
    "tilt the jug back at the end", "afterwards, return the jug upright", "then bring it back to the start",
])
def test_tilting_back_appends_the_approach_pose(request_text):
    _sem, r = _refine("pouring-vision", request_text)
    labels = _labels(r.tree)
    assert len(labels) == 4 and labels[-1] == labels[0]


def test_tilting_back_twice_adds_nothing():
    sem, r = _refine("pouring-correct", "tilt the jug back when you are done")
    assert r.edits == () and _labels(r.tree) == _labels(sem)
    assert any("already ends" in d for d in r.descriptions)


def test_the_paper_pilot_in_one_request():
    _sem, r = _refine("pouring-vision", "Pour without hitting the glass and then tilt the jug back.")
    labels = _labels(r.tree)
    assert [l.vertical for l in labels] == ["above"] * 4 and labels[-1] == labels[0]


def test_more_slowly_is_about_time_not_water():
    sem, r = _refine("pouring-correct", "tilt the jug more slowly")
    assert _max_tilt(r.tree) == _max_tilt(sem) and len(_labels(r.tree)) == len(_labels(sem))
    assert sum(w.duration_s for w in _traj(r.tree).waypoints) > sum(w.duration_s for w in _traj(sem).waypoints)


def test_amount_words_on_a_plan_without_pouring_are_not_guessed():
    _sem, r = _refine("cleaning-vision", "pour more water")
    assert r.edits == () and r.not_understood


def test_a_hold_time_that_is_said_is_used():
    sem, r = _refine("pouring-correct", "hold the jug tilted for 2 more seconds")
    labels = _labels(r.tree)
    assert _max_tilt(r.tree) == _max_tilt(sem) and labels[3] == labels[2]
    assert _traj(r.tree).waypoints[3].duration_s == 2.0


def test_amount_and_speed_in_one_clause():
    sem, r = _refine("pouring-correct", "pour more slowly and a little less")
    assert _max_tilt(r.tree) < _max_tilt(sem)
    assert all(a.duration_s > b.duration_s for a, b in zip(_traj(r.tree).waypoints, _traj(sem).waypoints,
                                                            strict=True))


def test_slower_tilt_back_changes_only_the_last_move():
    sem, r = _refine("pouring-correct", "tilt the jug back more slowly")
    before = [w.duration_s for w in _traj(sem).waypoints]
    after = [w.duration_s for w in _traj(r.tree).waypoints]
    assert after[:3] == before[:3] and after[3] > before[3]
