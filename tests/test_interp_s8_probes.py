"""Session 8: the constructions behind last session's silent errors. Each cause is tested on
sentences of our own (never the suites' sentences nor light rewordings of them), with a near
sentence that must still ask or refuse. Expected values come from the start plans (``replan
examples``, listed in ``interp_cases``) and plain arithmetic on what each sentence says, never
from the interpreter.

The probe set (``PROBES``, 40 requests written before any code was changed, over both tasks)
is this session's own small blind measure. Scored with :func:`score` (right / asked / refused /
silently wrong; "asked" and "refused" count here only where the expectation wanted an edit):

- before (the code at the start of session 8, commit b910c46): 23 right, 0 asked, 1 refused, 16 silently
  wrong;
- after: 40 right, 0 asked, 0 refused, 0 silently wrong.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from types import MappingProxyType
from typing import Literal, NamedTuple

import pytest

from interp_cases import POUR, STUDY, VISION, applied, asked, interpret, trajectory
from replan.bt import BehaviorTree

Kind = Literal["edit", "ask", "refuse", "edit_or_ask"]


class Want(NamedTuple):
    """What a probe must give: ``changes`` maps a step to the fields it must have afterwards
    (``vertical``, ``angle``, ``ip``, ``duration``); every other step stays as it was."""

    kind: Kind
    changes: Mapping[int, Mapping[str, object]] = MappingProxyType({})


def _edit(**steps: dict[str, object]) -> Want:
    return Want("edit", {int(k[1:]): v for k, v in steps.items()})


ASK = Want("ask")

PROBES: list[tuple[str, str, Want]] = [
    # a dismissal of one step, then a wish about another
    (STUDY, "never mind step 2, step 3 should touch the tray", _edit(s3={"vertical": "touching"})),
    (VISION, "ignore step 1, just make step 2 slower", _edit(s2={"duration": 3.3})),
    (POUR, "forget step 2, make step 3 take 3 seconds", Want("edit_or_ask", {3: {"duration": 3.0}})),
    (POUR, "leave step 1 alone and make step 4 slower", _edit(s4={"duration": 3.75})),
    (VISION, "don't bother with step 5, have step 4 touch the tray", _edit(s4={"vertical": "touching"})),
    (STUDY, "forget about step 2", ASK),
    # a direction gives the sign of an angle
    (POUR, "tilt step 2 down by 10 degrees", _edit(s2={"angle": -55})),
    (POUR, "step 3 should tilt back by 15 degrees", _edit(s3={"angle": -75})),
    (POUR, "tilt step 3 15 degrees less", _edit(s3={"angle": -75})),
    (POUR, "tilt step 2 10 degrees towards the glass", _edit(s2={"angle": -55})),
    (POUR, "tilt step 3 away from the glass by 20 degrees", _edit(s3={"angle": -70})),
    (STUDY, "rotate step 3 up by 10 degrees", ASK),
    (STUDY, "turn step 2 10 degrees more", _edit(s2={"angle": 55})),
    (STUDY, "turn step 5 back by 30 degrees", Want("edit_or_ask", {5: {"angle": 60}})),
    (STUDY, "twist step 4 20 degrees less", _edit(s4={"angle": 25})),
    (POUR, "raise step 2 by 10 degrees", Want("edit_or_ask", {2: {"angle": -35}})),
    # a relation said, the opposite one denied
    (STUDY, "step 3 should be on the tray, not under it", _edit(s3={"vertical": "touching"})),
    (VISION, "step 3 should touch the tray rather than go below it", _edit(s3={"vertical": "touching"})),
    (VISION, "not below but just touching for step 5", _edit(s5={"vertical": "touching"})),
    (VISION, "step 3 above the tray, not pressing into it", _edit(s3={"vertical": "above"})),
    (POUR, "step 4 should be over the right rim rather than the left", _edit(s4={"ip": "right rim"})),
    (VISION, "step 1 should be at the center, not the right edge", _edit(s1={"ip": "center"})),
    (STUDY, "step 1 should go to the top right, not top left", _edit(s1={"ip": "top-right corner"})),
    # a range of values for one value
    (STUDY, "repeat it 2 to 3 times", ASK),
    (VISION, "do the wiping two or three times", ASK),
    (POUR, "make step 2 take 3 to 4 seconds", ASK),
    (POUR, "tilt step 3 between 80 and 85 degrees", ASK),
    (STUDY, "turn step 2 40-50 degrees", ASK),
    (POUR, "make step 2 take 3.5 seconds", _edit(s2={"duration": 3.5})),
    # enumerations of steps
    (STUDY, "the first, the second and the third should touch",
     _edit(s1={"vertical": "touching"}, s2={"vertical": "touching"}, s3={"vertical": "touching"})),
    (VISION, "one, two and four should touch the tray",
     _edit(s1={"vertical": "touching"}, s2={"vertical": "touching"}, s4={"vertical": "touching"})),
    (STUDY, "steps 1,2 & 3 slower", _edit(s1={"duration": 3.0}, s2={"duration": 2.25}, s3={"duration": 3.0})),
    (VISION, "the first three should touch",
     _edit(s1={"vertical": "touching"}, s2={"vertical": "touching"}, s3={"vertical": "touching"})),
    (STUDY, "all but the last should touch", _edit(**{f"s{k}": {"vertical": "touching"} for k in range(1, 5)})),
    (POUR, "steps one and four should take 3 seconds", _edit(s1={"duration": 3.0}, s4={"duration": 3.0})),
    (STUDY, "make the 2nd, 3rd and 5th steps faster",
     _edit(s2={"duration": 1.0}, s3={"duration": 1.333}, s5={"duration": 1.333})),
    (POUR, "all steps except the first should be slower",
     _edit(s2={"duration": 3.0}, s3={"duration": 3.0}, s4={"duration": 3.75})),
    (VISION, "the last two steps should touch", _edit(s4={"vertical": "touching"}, s5={"vertical": "touching"})),
    # a factor of a step's time
    (POUR, "triple the time of step 4", _edit(s4={"duration": 7.5})),
    (STUDY, "step 2 should take triple its time", _edit(s2={"duration": 4.5})),
]

Outcome = Literal["right", "asked", "refused", "silently wrong"]


def _fields(tree: BehaviorTree) -> list[dict[str, object]]:
    return [{"vertical": w.target.vertical, "angle": w.target.angle_deg, "ip": w.target.ip,
             "duration": round(w.duration_s, 3)} for w in trajectory(tree).waypoints]


def _matches(start: BehaviorTree, out: BehaviorTree, changes: Mapping[int, Mapping[str, object]]) -> bool:
    a, b = _fields(start), _fields(out)
    if len(a) != len(b):
        return False
    for k, (x, y) in enumerate(zip(a, b, strict=True), start=1):
        want = {**x, **changes.get(k, {})}
        if not _same(y, want) or (k in changes and x == y):
            return False
    return True


def _same(got: dict[str, object], want: dict[str, object]) -> bool:
    """Fields equal, durations to 0.01 s (a third of a second is said as 1.333)."""
    return got.keys() == want.keys() and all(
        abs(float(got[f]) - float(want[f])) < 0.01 if f == "duration" else got[f] == want[f]  # type: ignore[arg-type]
        for f in got)


def outcome(plan: str, text: str, want: Want) -> Outcome:
    """How the interpreter answers one probe, against what it must give."""
    start, r = interpret(plan, text)
    if r.refusal is not None:
        return "right" if want.kind == "refuse" else "refused"
    if r.question is not None:
        return "right" if want.kind in ("ask", "edit_or_ask") else "asked"
    if want.kind in ("edit", "edit_or_ask") and r.edits and _matches(start, r.tree, want.changes):
        return "right"
    return "silently wrong"


def score() -> dict[Outcome, int]:
    """The probe set's figures (the module docstring records them before and after)."""
    out: dict[Outcome, int] = {"right": 0, "asked": 0, "refused": 0, "silently wrong": 0}
    for plan, text, want in PROBES:
        out[outcome(plan, text, want)] += 1
    return out


@pytest.mark.parametrize(("plan", "text", "want"), PROBES)
def test_probe(plan: str, text: str, want: Want) -> None:
    assert outcome(plan, text, want) == "right"


def test_no_probe_is_silently_wrong() -> None:
    assert score()["silently wrong"] == 0


def _changes(start: BehaviorTree, out: BehaviorTree) -> dict[int, dict[str, object]]:
    """The fields each step changed (step -> {field: new value})."""
    return {k: {f: v for f, v in y.items() if x[f] != v}
            for k, (x, y) in enumerate(zip(_fields(start), _fields(out), strict=True), start=1) if x != y}


# ----------------------------------------------------------------------------- dismissal, then a wish


@pytest.mark.parametrize(("plan", "text", "changes"), [
    (STUDY, "forget about step 4, step 5 should be slower", {5: {"duration": 3.0}}),
    (VISION, "ok never mind step 3 and make step 1 touch the tray", {1: {"vertical": "touching"}}),
    (POUR, "don't worry about step 1 - just step 3 should take 4 s", {3: {"duration": 4.0}}),
    (VISION, "do not bother about steps 2 and 3, the last step should touch", {5: {"vertical": "touching"}}),
    (STUDY, "ignore step 5, only make step 1 quicker", {1: {"duration": 1.333}}),
])
def test_a_dismissed_step_stays_and_the_wish_applies(plan: str, text: str,
                                                      changes: dict[int, dict[str, object]]) -> None:
    start, out = applied(plan, text)
    got = _changes(start, out)
    assert got.keys() == changes.keys() and all(_same({**got[k]}, {**changes[k]}) for k in got)


@pytest.mark.parametrize(("plan", "text", "dismissed"), [
    (POUR, "ignore step 2 and make step 3 slower", 2),  # ignore: leave it, or skip it when running?
    (STUDY, "forget step 1, step 2 should touch", 1),
])
def test_a_dismissal_that_may_mean_drop_asks_with_the_keep_reading(plan: str, text: str, dismissed: int) -> None:
    r = asked(plan, text)
    assert len(r.question.alternatives) == 1 and "alone" in r.question.alternatives[0]
    start, out = applied(plan, r.question.alternatives[0])  # the alternative applies without asking
    assert _changes(start, out) and dismissed not in _changes(start, out)


@pytest.mark.parametrize(("plan", "text", "steps"), [
    (VISION, "ignore step 4", "step 4"),
    (POUR, "ok never mind steps 1 and 2", "steps 1 and 2"),
    (STUDY, "don't worry about step 5 for now", "step 5"),
])
def test_a_dismissal_alone_asks_whether_to_delete(plan: str, text: str, steps: str) -> None:
    r = asked(plan, text)
    assert r.question is not None and r.question.alternatives == (f"delete {steps}",)


def test_a_keep_clause_then_a_comma_keeps_its_step() -> None:
    start, out = applied(VISION, "leave step 1 alone, have step 2 touch the tray")
    assert _changes(start, out) == {2: {"vertical": "touching"}}
    start, out = applied(STUDY, "leave the first step alone, do not touch it, but step 3 should be on the tray")
    assert _changes(start, out) == {3: {"vertical": "touching"}}


# ----------------------------------------------------------------------------- a direction gives the sign


@pytest.mark.parametrize(("text", "step", "angle"), [
    ("tip step 3 forward by 5 degrees", 3, -95),  # the pour deepens: more tilt, towards the glass
    ("lean step 2 15 deg into the glass", 2, -60),
    ("tilt step 2 up 5 degrees", 2, -40),  # up: back towards upright
    ("step 3: tilt it backwards by 20 degrees", 3, -70),
    ("tip step 2 towards the glass a bit", 2, None),  # further, by the reader's own step
    ("tilt step 3 down", 3, None),
])
def test_a_direction_gives_the_sign_of_a_pouring_tilt(text: str, step: int, angle: int | None) -> None:
    start, out = applied(POUR, text)
    changed = _changes(start, out)
    assert set(changed) == {step}
    before = _fields(start)[step - 1]["angle"]
    assert isinstance(before, int)
    new = changed[step]["angle"]
    assert isinstance(new, int)
    assert new == angle if angle is not None else new < before  # more negative: tilted further


@pytest.mark.parametrize("text", [
    "rotate step 2 down 15 degrees",
    "turn step 4 forward by 10 degrees",
    "twist step 5 towards the tray by 20 degrees",
])
def test_a_direction_a_turn_does_not_have_asks_both_senses(text: str) -> None:
    r = asked(STUDY, text)
    assert len(r.question.alternatives) == 2 and any(a.endswith("more") for a in r.question.alternatives)
    assert any(a.endswith("less") for a in r.question.alternatives)


def test_back_on_a_turn_is_towards_no_turn() -> None:
    start, out = applied(STUDY, "turn step 4 back 15 degrees")
    assert _changes(start, out) == {4: {"angle": 30}}


# ----------------------------------------------------------------------------- said, then the opposite denied


@pytest.mark.parametrize(("plan", "text", "changes"), [
    (STUDY, "step 5 must be on the tray, not above it", {5: {"vertical": "touching"}}),
    (VISION, "the second step should be touching the tray, not over it", {2: {"vertical": "touching"}}),
    (VISION, "step 5: not under the tray but on it", {5: {"vertical": "touching"}}),
    (VISION, "not below but touching for step 3", {3: {"vertical": "touching"}}),
    (STUDY, "step 2 not above but on the tray", {2: {"vertical": "touching"}}),
])
def test_the_relation_said_wins_over_the_one_denied(plan: str, text: str,
                                                     changes: dict[int, dict[str, object]]) -> None:
    start, out = applied(plan, text)
    assert {k: {f: v for f, v in c.items() if f == "vertical"} for k, c in _changes(start, out).items()
            if "vertical" in c} == changes


def test_a_denied_relation_alone_still_reads_as_its_opposite() -> None:
    start, out = applied(VISION, "step 3 should not be under the tray")
    assert _changes(start, out)[3]["vertical"] in ("above", "touching")


# ----------------------------------------------------------------------------- a range for one value


@pytest.mark.parametrize(("plan", "text", "ends"), [
    (STUDY, "do the whole thing 3 or 4 times", ("3 times", "4 times")),
    (POUR, "step 3 should last between 2 and 3 seconds", ("2 seconds", "3 seconds")),
    (VISION, "turn step 1 by 20 or 30 degrees", ("20 deg", "30 deg")),
    (POUR, "slow step 2 down by 1 to 2 s", ("1 s", "2 s")),
])
def test_a_range_of_values_asks_naming_both_ends(plan: str, text: str, ends: tuple[str, str]) -> None:
    r = asked(plan, text)
    assert r.question is not None
    said = [re.sub(r"\b(\d+(?:\.\d+)?) ?(?:seconds?|secs?)\b", r"\1 s",
                   re.sub(r"\b(\d+(?:\.\d+)?) ?degrees?\b", r"\1 deg", a)) for a in r.question.alternatives]
    for end in ends:  # both ends are offered (a middle value may be offered too)
        assert any(re.search(rf"(?<![\d.]){re.escape(end.split()[0])} ", a) for a in said), (end, said)
    for alternative in r.question.alternatives:
        applied(plan, alternative)  # each alternative applies without asking


@pytest.mark.parametrize(("plan", "text", "changes"), [
    (POUR, "steps 2 to 3 should take 3 seconds", {2: {"duration": 3.0}, 3: {"duration": 3.0}}),
    (VISION, "change step 2 from 2.2 to 3 seconds", {2: {"duration": 3.0}}),
    (STUDY, "rotate steps 2 to 4 to 0 deg", {2: {"angle": 0}, 3: {"angle": 0}, 4: {"angle": 0}}),
])
def test_a_step_range_or_a_change_from_one_value_is_no_value_range(
        plan: str, text: str, changes: dict[int, dict[str, object]]) -> None:
    start, out = applied(plan, text)
    assert _changes(start, out) == changes


# ----------------------------------------------------------------------------- enumerations of steps


@pytest.mark.parametrize(("plan", "text", "steps"), [
    (VISION, "the second, the fourth and the fifth should be slower", {2, 4, 5}),
    (STUDY, "two, three and five should touch the tray", {2, 3, 5}),
    (POUR, "make the 1st and 4th moves quicker", {1, 4}),
    (STUDY, "the first, third & fifth steps need to be slower", {1, 3, 5}),
])
def test_an_enumeration_names_those_steps(plan: str, text: str, steps: set[int]) -> None:
    start, out = applied(plan, text)
    assert set(_changes(start, out)) == steps


@pytest.mark.parametrize("text", [
    "make step 2 take 1 s and step 3 3 s",
    "step 2 should take 1 second and step 3 3 seconds",
    "give step 2 1 s and step 3 3 s",
])
def test_a_value_after_each_steps_number_is_that_steps(text: str) -> None:
    """Gapping with a number right after the step's number ("and step 3 3 s"): its own value,
    not the list "steps 2 and 3" given the last value."""
    start, out = applied(POUR, text)
    assert _changes(start, out) == {2: {"duration": 1.0}, 3: {"duration": 3.0}}


def test_a_list_of_steps_then_one_value_is_still_a_list() -> None:
    start, out = applied(POUR, "steps 2 and 3 should take 3 s")
    assert _changes(start, out) == {2: {"duration": 3.0}, 3: {"duration": 3.0}}


# ----------------------------------------------------------------------------- a deletion, then another step's wish


def _kept(tree: BehaviorTree) -> list[tuple[str, int, float]]:
    return [(w.target.ip, w.target.angle_deg, round(w.duration_s, 2)) for w in trajectory(tree).waypoints]


@pytest.mark.parametrize(("plan", "text", "left"), [
    (POUR, "delete step 2 , make step 3 take 3 seconds",
     [("left rim", 0, 2.5), ("right rim", -90, 3.0), ("left rim", 0, 2.5)]),
    (POUR, "remove step 1, step 3 should take 3 s",
     [("right rim", -45, 2.0), ("right rim", -90, 3.0), ("left rim", 0, 2.5)]),
    (STUDY, "drop steps 2 and 3, make step 5 slower",
     [("top-left corner", 0, 2.0), ("left-edge mid point", 45, 2.0), ("right-edge mid point", 90, 3.0)]),
])
def test_a_deletion_then_a_comma_ends_the_deletion(plan: str, text: str, left: list[tuple[str, int, float]]) -> None:
    """'delete step 2, make step 3 ...': the comma after a complete deletion ends it; step 3 (named
    in the plan as it was) gets the wish, it is not deleted too."""
    _, out = applied(plan, text)
    assert _kept(out) == left


def test_a_deletion_of_a_list_is_still_one_deletion() -> None:
    _, out = applied(VISION, "delete step 2, 3 and 4")
    assert [ip for ip, _, _ in _kept(out)] == ["right-edge mid point", "top-edge mid point"]


# ----------------------------------------------------------------------------- found by a second probe round

PROBES_2: list[tuple[str, str, Want]] = [
    (POUR, "uh tilt the third one down a further 5 degrees", _edit(s3={"angle": -95})),
    (POUR, "tip step 2 back up by 10", _edit(s2={"angle": -35})),
    (STUDY, "rotate step 4 back 45 degrees", _edit(s4={"angle": 0})),
    (STUDY, "never mind the first step, the fourth one should be on the tray", _edit(s4={"vertical": "touching"})),
    (VISION, "forget about steps 4 and 5, step 1 should be slower", _edit(s1={"duration": 3.0})),
    (POUR, "the first and the last should take 3 seconds", _edit(s1={"duration": 3.0}, s4={"duration": 3.0})),
    (VISION, "steps two, three & five should touch",
     _edit(s2={"vertical": "touching"}, s3={"vertical": "touching"}, s5={"vertical": "touching"})),
    (STUDY, "step 5 on the tray not over it", _edit(s5={"vertical": "touching"})),
    (VISION, "step 2 should be resting on the tray rather than floating above it", _edit(s2={"vertical": "touching"})),
    (POUR, "pour for 3 or 4 seconds on step 3", ASK),
    (STUDY, "do the whole thing 2-3 times", ASK),
    (VISION, "make step 1 about 2 to 2.5 seconds", ASK),
    (STUDY, "the 1st, 2nd and 4th should be quicker",
     _edit(s1={"duration": 1.333}, s2={"duration": 1.0}, s4={"duration": 1.333})),
    (VISION, "ignore step 2 for now", ASK),
]
"""A second round of own requests, written after the first fixes to see whether they carry over
(14 of its 16 sentences; "tilt step 3 forwards" and "steps 2,3 and 4 a bit slower please" have no
independent exact value and are tested by direction and list above). At the start of the session:
5 right, 0 asked, 9 silently wrong of these 14."""


@pytest.mark.parametrize(("plan", "text", "want"), PROBES_2)
def test_second_probe(plan: str, text: str, want: Want) -> None:
    assert outcome(plan, text, want) == "right"



@pytest.mark.parametrize(("plan", "text", "steps"), [
    (POUR, "the first and the last should take 3 seconds", {1, 4}),
    (STUDY, "the second and the last should touch the tray", {2, 5}),
    (VISION, "the third & last need to be slower", {3, 5}),
])
def test_an_ordinal_and_the_last_name_those_two_steps(plan: str, text: str, steps: set[int]) -> None:
    start, out = applied(plan, text)
    assert set(_changes(start, out)) == steps


@pytest.mark.parametrize(("plan", "text", "step", "vertical"), [
    (VISION, "step 2 should be on the tray rather than floating above it", 2, "touching"),
    (VISION, "step 5 should sit on the tray instead of digging into it", 5, "touching"),
    (STUDY, "step 1 should touch rather than hovering over the tray", 1, "touching"),
])
def test_the_relation_replaced_said_with_a_verb_of_manner(plan: str, text: str, step: int, vertical: str) -> None:
    start, out = applied(plan, text)
    assert _changes(start, out) == {step: {"vertical": vertical}}


def test_every_step_dismissed_before_a_wish_reads_the_wish() -> None:
    """'forget about steps 4 and 5, step 1 ...': a piece of keep-clauses only reads as nothing (it
    used to end in an IndexError)."""
    start, out = applied(VISION, "forget about steps 4 and 5, step 1 should be slower")
    assert _changes(start, out) == {1: {"duration": 3.0}}
