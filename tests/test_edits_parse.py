"""parse_edits on recorded-style model outputs, good and bad; the JSON schema for structured outputs."""

from __future__ import annotations

import json

import pytest

from replan.refine import EditError, EditList, Insert, SetLabel, SetStiffness, parse_edits

GOOD = {"edits": [{"op": "set_label", "steps": [2, 3], "vertical": "touching"},
                  {"op": "set_stiffness", "stiffness": "low"}], "message": "contact task"}


@pytest.mark.parametrize("wrap", [
    "{}",
    "```json\n{}\n```",
    "Here are the edits you asked for:\n```\n{}\n```\nLet me know!",
    "Sure. {} Hope this helps.",
])
def test_json_is_found_in_prose_and_fences(wrap):
    out = parse_edits(wrap.replace("{}", json.dumps(GOOD)))
    assert isinstance(out.edits[0], SetLabel) and out.edits[0].steps == [2, 3]
    assert isinstance(out.edits[1], SetStiffness) and out.edits[1].stiffness == "low"
    assert out.message == "contact task"


def test_bare_list_and_single_op_are_accepted():
    assert len(parse_edits(json.dumps(GOOD["edits"])).edits) == 2
    one = parse_edits('{"op": "insert", "position": 1, "labels": ["center, touching, turning 0°"]}')
    assert isinstance(one.edits[0], Insert) and one.edits[0].node == 1


def test_synonyms_in_enums_are_normalised():
    out = parse_edits('[{"op": "set_label", "steps": [1], "vertical": "over", "axis": "Turn"},'
                      ' {"op": "set_stiffness", "stiffness": "Compliant"}]')
    assert (out.edits[0].vertical, out.edits[0].axis, out.edits[1].stiffness) == ("above", "turning", "low")


@pytest.mark.parametrize(("text", "needle"), [
    ("", "empty answer"),
    ("   ", "empty answer"),
    ("I cannot do that.", "no JSON found"),
    ('{"edits": [{"op": "teleport"}]}', "unknown op; valid ops: set_label"),
    ('{"edits": [{"op": "delete", "steps": [1], "why": "x"}]}', "edits.0.delete.why"),
    ('{"edits": [{"op": "delete"}]}', "edits.0.delete.steps"),
    ('{"edits": [{"op": "set_stiffness", "stiffness": "wobbly"}]}', "'low', 'medium' or 'high'"),
    ('{"changes": []}', "edits"),
    ('"just a string"', "not an object"),
    ('{"edits": [{"op": "delete", "steps": [1]}', "cut off"),
    ('Note [1]: nothing to change.', "no JSON found"),
])
def test_bad_outputs_are_clear_errors(text, needle):
    with pytest.raises(EditError) as info:
        parse_edits(text)
    assert needle in str(info.value)
    assert info.value.index is None


def test_schema_is_a_discriminated_union_with_every_op():
    schema = EditList.model_json_schema()
    text = json.dumps(schema)
    for op in ("set_label", "insert", "delete", "move", "swap", "replace_range", "repeat_range",
               "set_stiffness", "set_duration", "add_node", "remove_node"):
        assert f'"{op}"' in text
    assert schema["additionalProperties"] is False
    assert all(d.get("additionalProperties") is False for d in schema["$defs"].values())


def test_round_trip_through_json():
    parsed = parse_edits(json.dumps(GOOD))
    assert parse_edits(parsed.model_dump_json()) == parsed
