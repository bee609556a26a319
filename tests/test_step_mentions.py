"""The one reader of steps named by number (replan.refine.interpreter.stepnames), on sentences
written for this test (normal form: numbers as digits, spaces around commas, as text.py writes)."""

from __future__ import annotations

import re

import pytest

from replan.refine.interpreter.stepnames import (
    STEP_LIST,
    StepItem,
    StepMention,
    named_numbers,
    step_mentions,
)
from replan.refine.interpreter.text import normalize

# (sentence, expected mentions as (span, steps, has_range))
CASES = [
    ("slow down step 4", [("step 4", (4,), False)]),
    ("make steps 1 , 3 and 5 a bit softer", [("steps 1 , 3 and 5", (1, 3, 5), False)]),
    ("tilt steps 2 , and 6 further", [("steps 2 , and 6", (2, 6), False)]),
    ("either step 2 or 3 can go", [("step 2 or 3", (2, 3), False)]),
    ("steps 1 & 2 touch the tray", [("steps 1 & 2", (1, 2), False)]),
    ("step 2 and step 5 above the glass", [("step 2 and step 5", (2, 5), False)]),
    ("rotate steps 3 to 6 by 20 deg", [("steps 3 to 6", (3, 4, 5, 6), True)]),
    ("steps 2 through 4 faster", [("steps 2 through 4", (2, 3, 4), True)]),
    ("steps 1 - 3 should be above", [("steps 1 - 3", (1, 2, 3), True)]),
    ("from step 2 until step 4 slower", [("step 2 until step 4", (2, 3, 4), True)]),
    ("steps 1 to 2 and 7 lower", [("steps 1 to 2 and 7", (1, 2, 7), True)]),
    ("pose 3 higher", [("pose 3", (3,), False)]),
    # numbers with a unit are values, not steps
    ("give step 3 2 s more", [("step 3", (3,), False)]),
    ("step 3 and 2 s for the rest", [("step 3", (3,), False)]),
    ("set step 2 to 30 deg", [("step 2", (2,), False)]),
    ("step 1 to 4 times as slow", [("step 1", (1,), False)]),
    ("step 4 and 50 percent more water", [("step 4", (4,), False)]),
    ("step 4 , 10 % less", [("step 4", (4,), False)]),
    ("step 2 and 3x faster", [("step 2", (2,), False)]),
    ("step 5 to 2.5 s", [("step 5", (5,), False)]),
    ("step 2 , 200 ml please", [("step 2", (2,), False)]),
    ("step 2 to 5s", [("step 2", (2,), False)]),
    ("step 12 s", []),
    ("step 2.5 is odd", []),
    # a range out of order or too long is its first step
    ("move step 5 to 2", [("step 5", (5,), False)]),
    ("steps 2 to 40 slower", [("steps 2", (2,), False)]),
    ("steps 1 and 6 to 3", [("steps 1 and 6", (1, 6), False)]),
    # several mentions
    ("step 2 is fine but step 3 should touch", [("step 2", (2,), False), ("step 3", (3,), False)]),
    ("no steps here", []),
    ("a 3 step plan", []),
    ("end of step 4.", [("step 4", (4,), False)]),
]


@pytest.mark.parametrize(("text", "expected"), CASES, ids=[c[0] for c in CASES])
def test_mentions(text: str, expected: list[tuple[str, tuple[int, ...], bool]]) -> None:
    got = step_mentions(text)
    assert [(m.span, m.steps, m.has_range) for m in got] == expected
    for m in got:
        assert text[m.start:m.end] == m.span


def test_named_numbers_in_order_once() -> None:
    assert named_numbers("steps 4 and 2 , then step 4 again and steps 6 to 7") == (4, 2, 6, 7)


def test_items_keep_lists_and_ranges_apart() -> None:
    (m,) = step_mentions("steps 2 to 4 and 6")
    assert m.items == (StepItem(2, 4), StepItem(6, 6))
    assert isinstance(m, StepMention) and m.items[0].is_range and not m.items[1].is_range


def test_wider_heads() -> None:
    """A caller may let "between", "after" introduce step numbers; by default they do not."""
    text = "insert one between 2 and 3 , after 4"
    assert step_mentions(text) == ()
    got = step_mentions(text, ("step", "steps", "between", "after"))
    assert [m.steps for m in got] == [(2, 3), (4,)]


@pytest.mark.parametrize("raw, steps", [
    ("Make steps two to four slower", (2, 3, 4)),
    ("TP3 and TP5 a bit lower", (3, 5)),
    ("the 3rd and 4th step should touch", (3, 4)),
    ("step #2, 3, and 6", (2, 3, 6)),
    ("give step 3 two seconds more", (3,)),
])
def test_after_normalisation(raw: str, steps: tuple[int, ...]) -> None:
    assert named_numbers(normalize(raw)) == steps


@pytest.mark.parametrize("text", [c[0] for c in CASES])
def test_pattern_agrees_with_the_reader(text: str) -> None:
    """STEP_LIST (the shape embedded in other rules) starts where a mention starts; it is never
    narrower than the reader (it does not check a range's order)."""
    starts = [m.start() for m in re.finditer(STEP_LIST, text)]
    mentions = step_mentions(text)
    assert starts == [m.start for m in mentions]
    for m, p in zip(mentions, re.finditer(STEP_LIST, text), strict=True):
        assert p.end() >= m.end


# Rules elsewhere that embed STEP_LIST or read step_mentions: the shape is read as here, lists,
# ranges and the normal form's spaced commas included.

def test_kept_tilts_resolved_to_a_range_or_a_list() -> None:
    """'keep the tilts as they are' with the tilts resolved to their steps (as references.steps_text
    writes them: a range or an 'and' list) is still the wish to keep the angles."""
    from replan.refine.interpreter.pouring import angles_kept

    said = "keep the tilts as they are and pour 50 ml more"
    for steps in ("steps 2 to 4", "steps 2 and 4 and 6", "steps 2 , 3"):
        assert angles_kept(f"keep {steps} as they are and pour 50 ml more", said) == ("and pour 50 ml more", True)
    # without the wish in what was said, a step kept is not the angles kept
    assert angles_kept("keep steps 2 to 4 as they are", "keep steps 2 to 4 as they are")[1] is False


@pytest.mark.parametrize(("raw", "normal"), [
    ("go back and forth between steps 3 and 4 four times", "repeat steps 3 and 4 4 times"),
    ("go back and forth between steps 2, 3 and 4 twice", "repeat steps 2 , 3 and 4 2 times"),
    ("go back and forth between steps 3-4 three times", "repeat steps 3 - 4 3 times"),
    ("wipe back and forth over step 3", "wipe back and forth over step 3"),  # one step: a scrubbing motion
])
def test_back_and_forth_between_steps(raw: str, normal: str) -> None:
    assert normalize(raw) == normal


@pytest.mark.parametrize(("raw", "written"), [
    ("every step but step 3 should touch", "all steps except step 3 should touch"),
    ("every step but steps 2 and 3 should touch", "all steps except steps 2 and 3 should touch"),
    ("every step but 2 should touch", "all steps except step 2 should touch"),
    ("all steps but the last one should touch", "all steps except step 5 should touch"),
])
def test_exceptive_reads_the_steps_said(raw: str, written: str) -> None:
    from replan.refine.interpreter.references import _exceptive

    assert _exceptive(normalize(raw), 5) == written


@pytest.mark.parametrize(("text", "only"), [
    ("keep only steps 2 , 4", True),
    ("only keep step 3", True),
    ("keep just steps 1 to 3", True),
    ("keep only the steps that touch", False),
    ("keep only 2 s between them", False),
])
def test_only_keep_names_steps(text: str, only: bool) -> None:
    from replan.refine.interpreter.explicit import _ONLY_KEEP

    assert bool(_ONLY_KEEP.search(text)) is only


@pytest.mark.parametrize(("raw", "resolved"), [
    ("the tilting is fine , the step after step 1 to the left", "steps 2 to 3 is fine , step 2 to the left"),
    ("the tilting is fine , the step before step 3 slower", "steps 2 to 3 is fine , step 2 slower"),
    # a list or a range is no one step's neighbour
    ("the tilting is fine , the step after step 1 and 3 slower",
     "steps 2 to 3 is fine , the step after step 1 and 3 slower"),
    ("the tilting is fine , the step after steps 1 to 2 slower",
     "steps 2 to 3 is fine , the step after steps 1 to 2 slower"),
])
def test_the_step_beside_a_numbered_step(raw: str, resolved: str) -> None:
    """In the pouring example (left rim 0, right rim -45, right rim -90, left rim 0: the tilting is
    steps 2 and 3), 'the step after step N' is step N + 1 when one step is named."""
    from replan.catalog import Catalog
    from replan.examples import example
    from replan.refine.interpreter.phases import resolve

    ex = example("pouring-correct", Catalog.builtin())
    traj = next(c for c in ex.sem.root.children if hasattr(c, "waypoints"))
    assert resolve(normalize(raw), [w.target for w in traj.waypoints], traj.reference)[0] == resolved
