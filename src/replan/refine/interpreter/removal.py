"""A verb of removal whose object is a setting, not a step: "skip the rotation on step 2", "drop the
turning at the corners", "could we lose the twist on the last one".

"Skip", "drop", "leave out", "omit", "remove", "lose", "get rid of" delete what they take as their
object; with a step ("skip step 2") that is the step. With a rotation noun as the object, what goes is
the rotation, and the step stays: the request is read as "no rotation on step 2". Before, the verb
deleted the step the rest of the clause named (the step and its rotation both gone, silently)."""

from __future__ import annotations

import re

_REMOVE = (r"(?:skip|skips|skipping|skipped|drop|drops|dropping|dropped|omit|omits|omitting|remove|removes|removing|"
           r"lose|loses|losing|ditch|ditches|ditching|scrap|scraps|scrapping|cut out|get rid of|do away with|"
           r"leave out|leaves out|leaving out|take out|do without|forget|forgo|dispense with)")
_SETTING = (r"(?:(?:the|that|this|all the|any|those|these|its) )?(?:\w+ )?"
            r"(?:rotations?|rotating|turning|turns?|twists?|twisting|spin|spinning)")
_PATTERN = re.compile(rf"\b{_REMOVE} {_SETTING}\b(?! (?:steps?|poses?|points?)\b)")


def removed_setting(normal: str) -> str | None:
    """``normal`` with a removal of the rotation said as "use no rotation" ("skip the rotation on
    step 2" -> "use no rotation on step 2"), or None where no verb of removal takes a rotation noun."""
    if _PATTERN.search(normal) is None:
        return None
    return _PATTERN.sub("use no rotation", normal)


__all__ = ["removed_setting"]
