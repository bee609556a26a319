"""The names of the demo tasks and what each shows, light to import (the CLI's ``--task``
choices and help, the web page's list); the scripts are in :mod:`replan.demos.script`."""

from __future__ import annotations

TASKS = ("cleaning", "pouring", "sponge-wipe-return", "jug-pour-place", "wipe-then-pour", "wipe-twice")
MULTI_STEP_TASKS = ("sponge-wipe-return", "jug-pour-place")
"""The demos whose Interaction Unit ends by setting the object down (a Place step)."""
MULTI_UNIT_TASKS = ("wipe-then-pour", "wipe-twice")
"""The demos with several Interaction Units, one after the other
(:class:`~replan.demos.script.TaskSequence`)."""
TASK_SUMMARIES = {
    "cleaning": "one unit: wipe the tray with the sponge, let go (the paper's cleaning task)",
    "pouring": "one unit: pour from the jug into the glass, keep holding it (the paper's pouring task)",
    "sponge-wipe-return": "one unit: wipe the tray, set the sponge back where it was",
    "jug-pour-place": "one unit: pour, set the jug down on the table's center mark",
    "wipe-then-pour": "two units: wipe the tray and set the sponge back, then pour and set the jug down beside "
                      "the glass",
    "wipe-twice": "two units: wipe the tray's bottom and set the sponge back, then grasp it again, wipe the "
                  "tray's right part and set it back",
}
"""One line per task, for the CLI's help and the web page's list of demos."""
