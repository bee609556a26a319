"""Task knowledge for placing an object: "put the sponge back where it was", "put the jug down on
the table at the center".

Two things are placing here:

- a trajectory whose reference object is a table (catalog ``kind: table``) moves the held object
  to a point of the table before it is released; its path is edited like any path;
- a request to put the held object down (:func:`read`) becomes a ``Place`` node (the ``place``
  edit): back where it was grasped (``reference="start"``: "put it back", "where it was", "to its
  original place"), or at an interaction point of a catalog object ("on the table at the center",
  "on the center of the tray"). The Place replaces the object's last ``Grasp open`` (a Place lets
  go itself). A place that is no interaction point of any catalog object is refused with what can
  be done instead; a place the catalog does not know at all ("in the dishwasher") is left to the
  scope check, which refuses it by name.
"""

from __future__ import annotations

import re

from replan.bt import BehaviorTree, Grasp
from replan.catalog import Catalog

from ..backend import Refusal
from ..edits import AddPlace
from .families import TaskFamily
from .lexicon import aliased_points
from .text import normalize

CAN_DO = ("move the object to another point of the table before releasing it", "go above or touch a point",
          "add, remove, move or repeat steps", "go slower or faster")
SUGGESTIONS = ("make every step slower", "touch the table at the last step")
FAMILY = TaskFamily("placing", CAN_DO, SUGGESTIONS,
                    lambda labels, lex: lex.catalog.get(lex.reference).kind == "table")

_VERB = r"\b(?:put|set|place|lay|leave|drop|return|release)\b"
_BACK = re.compile(r"\bback\b|\bwhere (?:it|you) (?:was|were|found it|took it|got it|picked it up|grasped it)\b|"
                   r"\b(?:its|the) (?:original|starting|start|old|initial) (?:place|position|spot|point|location)\b|"
                   r"\bwhere it (?:came|comes) from\b|\bwhere it belongs\b")
_STEP_NOUNS = re.compile(r"\b(?:steps?|poses?|target poses?|tp\d*)\b")
_STEPS = re.compile(r"\b(?:the )?(?:last|first|end|beginning)\b")
_ORIENTATION = re.compile(r"\b(?:back )?(?:up ?right|to (?:upright|vertical|level)|level again|straight again)\b")
"""'Put the jug back upright': an orientation (the way back of a pour), not a place to put it down."""


def _words(name: str) -> frozenset[str]:
    return frozenset(re.findall(r"[a-z]+", name.lower()))


def _held(tree: BehaviorTree) -> list[str]:
    """The objects the plan grasps (in order), else the moved objects of its trajectories."""
    grasped = [g.object for _, g in tree.walk() if isinstance(g, Grasp) and g.action == "close"]
    return list(dict.fromkeys(grasped or [t.object for _, t in tree.trajectories()]))


def _options(obj: str, catalog: Catalog) -> tuple[str, ...]:
    where = [f"at the {ip} of the {n}" for n in catalog.names for ip in catalog.ip_names(n)
             if catalog.get(n).kind in ("table", "object") and n != obj]
    return (f"put the {obj} back where it was", *(f"put the {obj} down {w}" for w in where[:6]))


def read(normal: str, tree: BehaviorTree, catalog: Catalog) -> AddPlace | Refusal | None:
    """The ``place`` edit a normalised request asks for, a refusal for a place no catalog object
    has, or None when the request is not about putting the held object down."""
    if not re.search(_VERB, normal) or re.search(r"\b(?:if|unless)\b", normal) or _STEP_NOUNS.search(normal) \
            or _ORIENTATION.search(normal):
        return None
    said = _words(normal)
    held = _held(tree)
    named = [o for o in held if _words(o) <= said]
    pronoun = re.search(rf"{_VERB} (?:it|that|this)\b", normal) is not None
    if not named and not (pronoun and held):
        return None
    if not named and _BACK.search(normal):
        return None  # "put it back (where it was)": maybe the last change, not the object; the reader asks
    if not named and len(held) > 1:  # "put it next to the glass": the object that works at the glass
        near = [o for o in held if any(t.object == o and _words(t.reference) <= said for _, t in tree.trajectories())]
        if len(near) != 1:
            return None  # which object "it" is: the reader asks
        named = near
    obj = named[0] if named else held[0]
    rest = said - _words(obj)
    refs = [n for n in catalog.names if n != obj and catalog.ip_names(n) and _words(n) <= rest]
    down = re.search(r"\b(?:down|on|onto|at|in|into)\b", normal) is not None
    if _BACK.search(normal) and not refs:
        return AddPlace(object=obj, reference="start")
    if _STEPS.search(normal) and not refs:
        return None  # "put the sponge at the end": a step of the path, not a place
    trajectory_refs = [t.reference for _, t in tree.trajectories() if t.object == obj]
    candidates = refs or [r for r in trajectory_refs if catalog.ip_names(r)]
    for ref in candidates:
        hits = [ip for ip in catalog.ip_names(ref) if _words(normalize(ip)) <= rest]
        # the longest names only ("center" inside "top-edge center" would not count)
        hits = [ip for ip in hits if not any(_words(normalize(ip)) < _words(normalize(h)) for h in hits)]
        hits = hits or list(aliased_points(normal, catalog, ref))  # "next to the glass": its alias
        if len(hits) == 1:
            return AddPlace(object=obj, reference=ref, ip=hits[0])
    if refs or (down and re.search(r"\bdown\b", normal)):
        place = normal.split(obj, 1)[-1].strip() if obj in normal else normal
        points = "; ".join(f"the {r}'s points: {', '.join(catalog.ip_names(r))}" for r in (refs or candidates))
        return Refusal(f"'{place}' is no interaction point of a catalog object ({points}); the {obj} can be put "
                       "back where it was or down at one of those points; nothing was changed",
                       (place,), _options(obj, catalog))
    return None


__all__ = ["CAN_DO", "FAMILY", "SUGGESTIONS", "read"]
