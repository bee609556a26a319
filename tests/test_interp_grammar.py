"""The clause grammar: typed tokens under one overlap rule, then constructions over the tokens."""

from __future__ import annotations

import pytest

from replan.catalog import Catalog
from replan.refine.interpreter.grammar import Kind, Position, StepRef, parse_clause, tokenize
from replan.refine.interpreter.lexicon import Lexicon
from replan.refine.interpreter.text import normalize

CATALOG = Catalog.builtin()
TRAY = Lexicon(CATALOG, "tray", "sponge")
GLASS = Lexicon(CATALOG, "glass", "jug")


def kinds(said: str) -> list[tuple[str, str]]:
    return [(t.kind.value, t.text) for t in tokenize(normalize(said), "tray")]


def test_the_longest_span_wins_whatever_class_it_is():
    # "2 times as slow" is one speed phrase, not a count followed by "as slow"
    assert kinds("twice as slow") == [("SPEED", "2 times as slow")]
    # "1 more time" is a count, not "more time" (slower) after a number
    assert kinds("one more time") == [("EXTRA", "1 more time")]
    assert kinds("1.5 seconds longer") == [("DELTA", "1.5 seconds longer")]


def test_between_equal_spans_the_more_specific_class_wins():
    # "too slow" is both a complaint and a speed phrase ("too slow" -> faster); the complaint is the
    # more specific reading
    assert kinds("too slow") == [("SPEEDC", "too slow")]


def test_words_no_class_covers_are_keywords_or_words():
    assert kinds("fly to the moon") == [("WORD", "fly"), ("TO", "to"), ("THE", "the"), ("WORD", "moon")]


def test_a_token_records_the_words_it_covers():
    toks = tokenize("rotate step 3 by -45 deg", "tray")
    assert [(t.kind, t.start, t.end) for t in toks] == [
        (Kind.ROT, 0, 1), (Kind.STEP, 1, 2), (Kind.NUM, 2, 3), (Kind.BY, 3, 4), (Kind.DEG, 4, 6)]


def read(said: str, lex: Lexicon = TRAY):
    return parse_clause(normalize(said), lex)


@pytest.mark.parametrize(("said", "steps"), [
    ("rotate steps 2 to 4 by 10", (StepRef("range", 2, 4),)),  # the angle is said after the range
    ("turn step 3 to 60", (StepRef("index", 3),)),             # 60 is the angle
    ("make steps 2 to 4 and 6 touching", (StepRef("range", 2, 4), StepRef("index", 6))),
    ("steps 2, 3 and 5", (StepRef("index", 2), StepRef("index", 3), StepRef("index", 5))),
    ("make the step before the last touch", (StepRef("last", 2),)),
    ("the one before the last one", (StepRef("last", 2),)),
    ("every step after the first one", (StepRef("range", 2, None),)),
    ("all steps except step 3", (StepRef("except", 3),)),
    ("the last two steps", (StepRef("tail", 2),)),
    ("from step 3 to the end", (StepRef("range", 3, None),)),
    ("the step that goes below", (StepRef("where", vertical="below"),)),
    ("take 1.5 seconds more to get to step 4", (StepRef("index", 4),)),
])
def test_step_references(said, steps):
    assert read(said).steps == steps


def test_a_range_said_with_step_words_is_a_range_even_in_a_rotation():
    c = read("turn step 2 to step 5 by 30 degrees")
    assert c.steps == (StepRef("range", 2, 5),)
    assert c.angle is not None and (c.angle.value_deg, c.angle.relative) == (30, True)


def test_angles_take_their_value_from_the_construction_not_the_range():
    c = read("rotate steps 2 to 4 by 10")
    assert c.angle is not None and (c.angle.value_deg, c.angle.relative) == (10, True)
    c = read("turn step 3 to 60")
    assert c.angle is not None and (c.angle.value_deg, c.angle.relative, c.angle.axis) == (60, False, "turning")


@pytest.mark.parametrize(("said", "position"), [
    ("after the step 2 , stay there for 2 more seconds", Position("after", 2)),
    ("between step 3 and step 4 go to the center", Position("after", 3)),
    ("add the center at position 3", Position("at", 3)),
    ("add it at the very end", Position("end")),
    ("go to the center after the top right corner", Position("after_ip", 0, "top-right corner")),
])
def test_positions(said, position):
    assert read(said).position == position


def test_a_repetition_is_not_read_as_more_time():
    c = read("run the pour one more time", GLASS)
    assert (c.extra_times, c.scale) == (1, None)
    assert c.has("repeat")


def test_the_speed_word_said_is_the_one_used():
    assert read("make the approach faster").scale == pytest.approx(1 / 1.5, abs=1e-3)
    assert read("make it a lot slower").scale == 2.0  # "a lot": the strong degree (1.5 ** 1.71)
    assert read("a bit slower").scale == pytest.approx(1.5 ** 0.55, abs=1e-3)
    assert read("twice as fast").scale == 0.5


@pytest.mark.parametrize(("said", "vertical", "avoid"), [
    ("you should not be touching", "above", True),     # the negation's scope holds the wish
    ("keep touching", "touching", False),
    ("the sponge is not touching the tray", "touching", False),  # a complaint: make it touch
    ("never go below the rim", "above", True),
])
def test_negation_and_wish_scope(said, vertical, avoid):
    c = read(said)
    assert (c.vertical, c.avoid_contact) == (vertical, avoid)


def test_stiffness_negation_reaches_the_adjective():
    assert (read("it should not be that stiff").stiffness, read("it should not be that stiff").stiffness_delta) \
        == (None, -1)
    assert read("be gentle").stiffness == "low"


def test_rest_holds_the_words_no_construction_used():
    c = read("go to the center and dance")
    assert "dance" in c.rest.split()
    assert "center" not in c.rest  # the point is read by the lexicon
    assert read("make step 3 2 seconds longer").rest == "make"


def test_a_placeholder_digit_is_never_a_number():
    # "the center seconds": the point's placeholder ("ip0") must not lend its digit to "seconds"
    c = read("stay at the center seconds")
    assert c.duration_s is None


def test_a_number_right_after_step_is_that_steps():
    # "step 1 more time": step 1, slower (not "1 more time", a count); "step 2's": step 2, not "2 s"
    c = parse_clause(normalize("give step 1 more time"), TRAY)
    assert c.steps == (StepRef("index", 1),) and c.scale == 1.5 and c.extra_times is None
    c = parse_clause(normalize("step 2's height should be above"), TRAY)
    assert c.steps == (StepRef("index", 2),) and c.duration_s is None and c.vertical == "above"
    # a quantifier makes "step" a class, and after the plural the number is not a step's
    c = parse_clause(normalize("give each step 1 second"), TRAY)
    assert c.steps == (StepRef("all"),) and c.duration_s == 1.0
    c = parse_clause(normalize("repeat the tilting steps 1 more time"), GLASS)
    assert c.extra_times == 1 and c.scale is None


def test_a_rotation_noun_with_of_takes_its_value_after_the_step():
    for said, value in (("set the tilt of step 2 to -40 degrees", -40), ("change the angle of step 3 to -70", -70),
                        ("the tilt of step 2 should be -40", -40)):
        c = parse_clause(normalize(said), GLASS)
        assert c.angle is not None and c.angle.value_deg == value and not c.angle.relative, said


def test_from_one_vertical_relation_to_another_is_a_change():
    c = parse_clause(normalize("change step 2's vertical relation from below to above"), GLASS)
    assert (c.vertical, c.old_vertical) == ("above", "below")
    c = parse_clause(normalize("step 3 should go from touching to above"), TRAY)
    assert (c.vertical, c.old_vertical) == ("above", "touching")
