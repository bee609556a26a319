"""Reading a model's ``edits`` answer: JSON in prose or code fences, validated against the schema."""

from __future__ import annotations

import json
import re
from typing import Any

from pydantic import ValidationError

from .schema import MAX_EDIT_TEXT_CHARS, OP_NAMES, EditError, EditList

_FENCE = re.compile(r"```[a-zA-Z]*\s*\n?(.*?)```", re.DOTALL)


def parse_edits(text: str) -> EditList:
    """An :class:`EditList` from raw model output (JSON, possibly inside prose or code fences).

    A bare list of edits or a single edit object is accepted too.
    """
    if not isinstance(text, str) or not text.strip():
        raise EditError('empty answer; expected a JSON object {"edits": [...]}')
    if len(text) > MAX_EDIT_TEXT_CHARS:
        raise EditError(f"answer longer than {MAX_EDIT_TEXT_CHARS} characters")
    data = _find_json(text)
    if isinstance(data, list):
        data = {"edits": data}
    elif isinstance(data, dict) and "op" in data:
        data = {"edits": [data]}
    if not isinstance(data, dict):
        raise EditError('the JSON is not an object; expected {"edits": [...]}')
    try:
        return EditList.model_validate(data)
    except ValidationError as exc:
        raise EditError(f"the edits do not follow the schema: {_problems(exc)}") from None


def _find_json(text: str) -> Any:
    candidates = [m.group(1) for m in _FENCE.finditer(text)] + [text]
    decoder = json.JSONDecoder()
    for chunk in candidates:
        chunk = chunk.strip()
        try:
            return json.loads(chunk)
        except ValueError:
            pass
        for m in re.finditer(r"[\[{]", chunk):
            try:
                value, _ = decoder.raw_decode(chunk, m.start())
            except json.JSONDecodeError as exc:
                if exc.pos >= len(chunk):
                    raise EditError("the JSON is cut off: a bracket or a string is never closed") from None
                continue
            if isinstance(value, dict) or (isinstance(value, list) and value
                                           and all(isinstance(v, dict) for v in value)):
                return value
    raise EditError('no JSON found in the answer; expected {"edits": [{"op": ...}, ...]}')


def _problems(exc: ValidationError) -> str:
    out = []
    for e in exc.errors()[:6]:
        loc = ".".join(str(p) for p in e["loc"])
        msg = e["msg"]
        if e["type"] == "union_tag_invalid" or "tag" in e["type"]:
            msg = f"unknown op; valid ops: {', '.join(OP_NAMES)}"
        out.append(f"{loc}: {msg}" if loc else msg)
    return "; ".join(out)
