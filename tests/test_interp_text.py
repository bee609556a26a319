"""The interpreter's text layer: normal form, clause splitting, and the lexicon from the catalog."""

from __future__ import annotations

import pytest

from replan.catalog import Catalog
from replan.refine.interpreter.grammar import parse_clause
from replan.refine.interpreter.lexicon import IPMention, Lexicon, RegionMention
from replan.refine.interpreter.text import normalize, split_clauses

CATALOG = Catalog.builtin()
TRAY = Lexicon(CATALOG, "tray", "sponge")
GLASS = Lexicon(CATALOG, "glass", "jug")


@pytest.mark.parametrize(("said", "normal"), [
    ("Rotate TP3 by minus forty-five degrees", "rotate step 3 by -45 deg"),
    ("the third one", "the step 3"),
    ("target-pose_4", "step 4"),
    ("waypoint #2", "step 2"),
    ("one hundred and thirty five°", "135 deg"),
    ("Don't touch it", "do not touch it"),
    ("the second to last step", "the 2nd to last step"),
    ("do it twice", "do it 2 times"),
    ("wait a second", "wait a second"),
])
def test_normal_form(said, normal):
    assert normalize(said) == normal


def test_clauses_split_at_sentences_then_and_new_verbs_but_not_in_lists():
    text = normalize("Wipe the tray; then visit the center and the top-left corner and after that remove step 2. "
                     "Take 3.5 s and go to the bottom-left corner")
    assert split_clauses(text) == [
        "wipe the tray", "visit the center and the top left corner", "remove step 2", "take 3.5 s",
        "go to the bottom left corner",
    ]


@pytest.mark.parametrize(("said", "ips"), [
    ("the left bottom corner", ["bottom-left corner"]),
    ("bottom-left corner", ["bottom-left corner"]),
    ("the right edge middle point", ["right-edge mid point"]),
    ("right edge midpoint", ["right-edge mid point"]),
    ("the middle of the right edge", ["right-edge mid point"]),
    ("the top edge mid", ["top-edge mid point"]),
    ("the centre of the tray", ["center"]),
    ("the upper left corner", ["top-left corner"]),
    ("the bottom left and the bottom right corners", ["bottom-left corner", "bottom-right corner"]),
    ("top right corner top left corner", ["top-right corner", "top-left corner"]),
])
def test_ip_variants_come_from_the_catalog_names(said, ips):
    found = [m for m in TRAY.find(normalize(said)) if isinstance(m, IPMention)]
    assert [m.ip for m in found] == ips


def test_ambiguous_names_list_the_candidates_and_regions_are_not_points():
    (corner,) = TRAY.find(normalize("the top corner"))
    assert isinstance(corner, IPMention) and corner.ip is None
    assert set(corner.candidates) == {"top-left corner", "top-right corner"}
    regions = TRAY.find(normalize("the bottom part and the right side of the tray"))
    assert all(isinstance(r, RegionMention) for r in regions) and len(regions) == 2


def test_the_glass_has_its_own_lexicon():
    assert [m.ip for m in GLASS.find(normalize("over the right rim of the glass"))] == ["right rim"]
    assert not GLASS.is_surface and TRAY.is_surface


def test_rows_and_columns_come_from_ip_positions():
    rows = TRAY.lines["rows"]
    assert rows[0] == ["bottom-left corner", "bottom-edge mid point", "bottom-right corner"]
    assert rows[-1] == ["top-left corner", "top-edge mid point", "top-right corner"]
    assert TRAY.lines["columns"][1] == ["bottom-edge mid point", "center", "top-edge mid point"]


@pytest.mark.parametrize(("said", "field", "value"), [
    ("from step 2 to step 5 touching", "steps", "range 2..5"),
    ("steps 2-4", "steps", "range 2..4"),
    ("from step 3 onwards", "steps", "range 3..end"),
    ("the last two steps", "steps", "tail 2"),
    ("every step after the first one", "steps", "range 2..end"),
    ("between step 3 and step 4 go to the center", "position", "after 3"),
    ("as a final step go to the center", "position", "end"),
    ("after the right edge middle point", "position", "after_ip right-edge mid point"),
    ("at the very beginning", "position", "begin"),
])
def test_step_and_position_references(said, field, value):
    c = parse_clause(normalize(said), TRAY)
    if field == "steps":
        r = c.steps[0]
        got = {"range": f"range {r.start}..{r.end if r.end else 'end'}", "tail": f"tail {r.start}"}[r.kind]
    else:
        p = c.position
        got = p.kind + (f" {p.step}" if p.step else "") + (f" {p.ip}" if p.ip else "")
    assert got == value


@pytest.mark.parametrize(("said", "vertical", "old"), [
    ("you should be touching instead of above", "touching", "above"),
    ("keep touching", "touching", None),
    ("without touching the glass", "above", None),
    ("do not hit the glass", "above", None),
    ("stay under the rim", "below", None),
    ("in contact rather than hovering", "touching", "above"),
])
def test_vertical_words_with_negation_and_contrast(said, vertical, old):
    c = parse_clause(normalize(said), TRAY)
    assert (c.vertical, c.old_vertical) == (vertical, old)


@pytest.mark.parametrize(("said", "angle", "relative", "axis"), [
    ("rotate by minus 45 degrees", -45, True, None),
    ("turn to 0 degrees", 0, False, "turning"),
    ("tilt it to -60°", -60, False, "tilting"),
    ("with 0°", 0, False, None),
    ("set the angle to 90", 90, False, None),
    ("without any rotation", 0, False, None),
])
def test_rotations(said, angle, relative, axis):
    c = parse_clause(normalize(said), TRAY)
    assert c.angle is not None
    assert (c.angle.value_deg, c.angle.relative, c.angle.axis) == (angle, relative, axis)
