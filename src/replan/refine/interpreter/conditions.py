"""Conditions and recovery: "only pour if the glass is there", "if the grasp fails, try once more".

A request that states a condition is read into one condition frame (:class:`ConditionFrame`):

- a **guard** on an object of the plan being there ("only pour if the glass is there", "if the
  glass is missing, stop", "check that the glass is there before pouring", "stop unless the glass
  is there") becomes an ``ObjectPresent`` check just before the first node that uses the object
  (``AddCondition``): the plan stops there, and says why, when the object is not in the scene;
- a **held-object** condition ("if the grasp fails", "if the sponge slips", "if you drop it") with
  a retry ("try once more", "grasp it again", "retry") becomes a ``Fallback`` around the object's
  grasp whose first branch checks ``Holding`` (``AddFallback``): a failed grasp is tried once more;
  with "stop" instead ("if the sponge slips, stop") it is a ``Holding`` check after the grasp.

Anything else said with the condition ("only pour if the glass is there and pour more") is read as
a request of its own and applied with the condition. A condition on something else (the plan's
own timing, an object it does not use, an inverted guard such as "only pour if the glass is
missing") is not a frame: the backend asks, as before.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from replan.bt import BehaviorTree, Grasp

from ..edits import AddCondition, AddFallback, EditOp

_GATE = r"only if|if and only if|as long as|provided that|only when"
_IF = r"if|in case|whenever|once|as soon as|when"
_UNLESS = r"unless"
_PRESENT = (r"(?:is|are) (?:(?:still |really )?(?:there|here|present|in place|in its place|on the table|in the scene|"
            r"available|in front of you|where it should be|set out|set up|in position))"
            r"|(?:exists|can be (?:found|seen))"
            r"|(?:has|have) been (?:set out|set up|put (?:out|down|there|in place)|placed|brought|provided)")
_ABSENT = (r"(?:is|are) (?:not (?:there|here|present|in place|on the table|in the scene|available)|missing|absent|gone|"
           r"away|removed)|(?:is|are) not (?:found|seen)|(?:cannot|can not) be (?:found|seen)")
_STOP = (r"\b(?:stop|abort|halt|cancel|give up|do nothing|hold off|"
         r"do not (?:pour|wipe|clean|continue|go on|move|do it|start)|"
         r"(?:do not|never) do anything|skip (?:it|the \w+)|stay|wait)\b")
_GRASP_FAILS = (r"(?:the )?(?:grasp|grasping|grip|gripping|pick|picking)(?: of the \w+)? (?:fails|failed|"
                r"does not work|is not (?:good|successful)|misses|slips)|(?:the )?(?P<obj>\w+) (?:slips|slipped|"
                r"drops|dropped|falls|fell|is dropped|is not held|is lost|falls out)|you (?:drop|lose|miss|"
                r"(?:have |had )?(?:dropped|lost|missed)) "
                r"(?:it|the (?P<obj2>\w+))|it (?:slips|drops|falls)")
_RETRY = (r"\b(?:try (?:1 more time|again|once more|1 more)|retry|re ?grasp|grasp (?:it |the \w+ )?again|"
          r"pick (?:it |the \w+ )?up again|grab (?:it |the \w+ )?again|(?:do|try) it again|try to grasp (?:it )?again|"
          r"once more|1 more time|again)\b")
_CHECK = re.compile(r"\b(?:first )?(?:(?:check|make sure|verify|ensure|confirm|see)(?: first)?(?: that| whether| if)?|"
                    r"look(?: first)?(?: whether| if)) "
                    r"(?:(?:the )?(?P<obj>\w+(?: \w+)?) " rf"(?P<pred>{_PRESENT}|{_ABSENT})"
                    r"|there (?:is|are) (?:a |an |the |some |still (?:a |an |the )?)?"
                    r"(?P<there>\w+(?: (?!at all\b|first\b)\w+)?))"
                    r"(?: at all)?"
                    r"(?: (?:before|first|prior to) (?:(?:you )?(?:pour|wipe|clean|start|move|do)\w*(?: it| anything)?|"
                    r"the \w+|anything))?(?: first)?")
_TASK_ONLY = re.compile(r"^(?:(?:and|then|please|only|just|you|can|should|must|do|the|it|go|on|continue|start|"
                        r"go ahead|ahead|with|proceed|carry on|at all|water|the water|"
                        r"pour|pouring|the pour|wipe|wiping|clean|cleaning|move|moving|do it|otherwise|else|"
                        r"not|stop|abort|halt|cancel|nothing|anything|plan|task|to|a|in that case|that case|"
                        r"before|starts|begins|starting|beginning|any)"
                        r"\s*,?\s*)*$")
"""A rest that only names the task or stopping ("pour", "stop", "do not pour"): nothing else asked."""


@dataclass(frozen=True)
class ConditionFrame:
    """A condition read from a request: the edit that states it, and the rest of the request."""

    op: EditOp
    rest: str
    """What else the request asks, without the condition ("" when nothing)."""
    said: str
    """The condition as said."""


def _plan_object(words: str, tree: BehaviorTree) -> str | None:
    names = {n for _, t in tree.trajectories() for n in (t.object, t.reference)}
    names |= {g.object for _, g in tree.walk() if isinstance(g, Grasp)}
    said = set(re.findall(r"[a-z]+", words))
    hits = [n for n in sorted(names) if set(re.findall(r"[a-z]+", n)) <= said and n != "hand"]
    return hits[0] if len(hits) == 1 else None


def _held_grasp(tree: BehaviorTree, obj: str | None) -> tuple[int, str] | None:
    """(1-based root position, object) of the first ``Grasp close`` of ``obj`` (or of any object)."""
    for k, child in enumerate(tree.root.children, start=1):
        if isinstance(child, Grasp) and child.action == "close" and obj in (None, child.object):
            return k, child.object
    return None


def _rest(*parts: str) -> str:
    """The parts of a request around its condition that ask something else, joined."""
    kept = []
    for part in parts:
        part = re.sub(r"^(?:and|then|but|,|\s)+", "", re.sub(r"\s*,\s*", " , ", part)).strip(" ,")
        if part and not _TASK_ONLY.match(part):
            kept.append(part)
    return " , ".join(kept)


_HELD_CHECK = re.compile(r"\b(?:first )?(?:check|make sure|verify|ensure|confirm|see)(?: first)?"
                         r"(?: that| whether| if)? "
                         r"(?:(?:you are|you have|the robot (?:is|has)|it (?:is|has)|"
                         r"the (?:gripper|hand|arm) (?:is|has))"
                         r"(?: still| really| actually)? (?:holding|gripping|grasping|carrying|got|grabbed) "
                         r"(?:the (?P<obj>\w+)|it)|(?:it|you|the robot|the (?:gripper|hand|arm)) (?:still |really |"
                         r"actually )?(?:holds|grips|grasps|carries|hold|grip) the (?P<obj2>\w+)|"
                         r"the (?P<held>\w+) is (?:still |really |actually |securely |firmly )?"
                         r"(?:in (?:the|your) (?:gripper|hand|grip|fingers)|held|grasped|gripped|in hand))"
                         r"(?: (?:before|first|prior to) (?:(?:you )?(?:pour|move|start|do|lift|wip|clean)"
                         r"\w*(?: it| anything| the \w+)?|the \w+|anything))?(?: first)?")
"""'Check that you are holding the jug before you move it': a held-object check after its grasp."""
_OTHERWISE = re.compile(r"^\s*,?\s*(?:and )?(?:if not|otherwise|else|if you are not|if it is not)\s*,?\s*"
                        r"(?P<what>.*)$")


def _held_check(normal: str, tree: BehaviorTree) -> ConditionFrame | None:
    m = _HELD_CHECK.search(normal)
    if m is None:
        return None
    named = m.group("obj") or m.group("obj2") or m.group("held")
    obj = _plan_object(named, tree) if named else None
    if named and obj is None:
        return None
    found = _held_grasp(tree, obj)
    if found is None:
        return None
    after = normal[m.end():]
    otherwise = _OTHERWISE.match(after)
    if otherwise is not None:
        if not re.search(_STOP, otherwise.group("what")):
            return None  # "if not, grasp it again" is a retry (the if-frames read it), not a stop
        after = _GIVE_UP.sub("", re.sub(_STOP, "", otherwise.group("what")))
    position, held = found
    return ConditionFrame(AddCondition(condition="Holding", object=held, position=position + 1),
                          _rest(normal[:m.start()], after), m.group(0))


def read(normal: str, tree: BehaviorTree, conditional: bool) -> ConditionFrame | None:
    """The condition frame of a normalised request, or None when it states no condition the plan's
    condition nodes can test. ``conditional``: the scope check found a condition word in it (not
    a polite "if you could")."""
    held = _held_check(normal, tree)
    if held is not None:
        return held
    m = _CHECK.search(normal)
    if m is not None:
        obj = _plan_object(m.group("obj") or m.group("there"), tree)
        if obj is None or (m.group("pred") and re.fullmatch(_ABSENT, m.group("pred"))):
            return None
        rest = _rest(normal[:m.start()], normal[m.end():])
        return ConditionFrame(AddCondition(condition="ObjectPresent", object=obj), rest, m.group(0))
    if not conditional and not re.search(r"\bonly\b.*\b(?:once|when|as soon as)\b|^(?:when|once|as soon as)\b", normal):
        return None  # "only go ahead with the pour once you can see the glass", "when there is no glass, stop"
    for kind, words in (("gate", _GATE), ("unless", _UNLESS), ("if", _IF)):
        c = re.search(rf"\b(?:{words})\b", normal)
        if c is None:
            continue
        before, after = normal[:c.start()].strip(" ,"), normal[c.end():].strip(" ,")
        if kind == "if" and re.search(r"\bonly\b", before):  # "only pour if ...": a gate
            kind = "gate"
        if before:  # "only pour if the glass is there": the condition runs to the end
            cond, action = after, re.sub(r"\bonly\b\s*", "", before).strip()
        else:  # "if the glass is missing , stop"
            cond, _, action = (p.strip() for p in after.partition(","))
            if not action:
                cond, action = after, ""
        return _frame(kind, cond, action, tree)
    return None


_THERE = (re.compile(r"^there (?:is|are) (?:no|not any|not an?|not the) (?P<obj>.+)$"),
          re.compile(r"^there (?:is|are) (?:an?|the|some) (?P<obj>.+)$"))
_SEEN = re.compile(r"^(?:you|i|we|the (?:robot|camera|vision)) (?P<neg>can not |cannot |do not |does not )?(?:can )?"
                   r"(?:see|sees|spot|spots|find|finds|detect|detects) (?P<obj>.+)$")
_GIVE_UP = re.compile(r"\b(?:do not|never) (?:keep|carry on|go on|continue)(?: on)? \w+ing\b[^,]*")
"""'Stop, do not keep waving your empty hand around': stopping said again, not a request of its own."""


def _existence(cond: str) -> str:
    """``cond`` with existence or sight said as presence: "there is no glass" -> "glass is missing",
    "you can see the glass" -> "glass is there" (the presence predicates this module reads)."""
    if m := _THERE[0].match(cond):
        return f"{m.group('obj')} is missing"
    if m := _THERE[1].match(cond):
        return f"{m.group('obj')} is there"
    if m := _SEEN.match(cond):
        return f"{m.group('obj')} {'is missing' if m.group('neg') else 'is there'}"
    return cond


def _frame(kind: str, cond: str, action: str, tree: BehaviorTree) -> ConditionFrame | None:
    stop = re.search(_STOP, action) is not None
    cond = _existence(cond)
    grasp = re.search(_GRASP_FAILS, cond)
    if grasp is not None:
        named = grasp.group("obj") or grasp.group("obj2")
        obj = _plan_object(named, tree) if named else None
        if named and obj is None and named not in ("grasp", "grip", "it"):
            return None
        found = _held_grasp(tree, obj)
        if found is None or kind != "if":
            return None
        position, held = found
        if re.search(_RETRY, action) and not stop:
            op: EditOp = AddFallback(position=position, check="Holding", check_object=held)
            rest = _rest(re.sub(_RETRY, "", action))
        elif stop:
            op = AddCondition(condition="Holding", object=held, position=position + 1)
            rest = _rest(_GIVE_UP.sub("", re.sub(_STOP, "", action)))
        else:
            return None
        return ConditionFrame(op, rest, cond)
    m = re.search(rf"^(?:the )?(?P<obj>.+?) (?P<pred>{_PRESENT}|{_ABSENT})\b", cond)
    if m is None:
        return None
    obj = _plan_object(m.group("obj"), tree)
    if obj is None:
        return None
    present = re.fullmatch(_ABSENT, m.group("pred")) is None
    guard = (present and not stop) if kind == "gate" else (present == stop) if kind == "unless" else (present != stop)
    if not guard:
        return None
    extra = cond[m.end():].strip(" ,")
    rest = _rest(re.sub(_STOP, "", action), extra)
    return ConditionFrame(AddCondition(condition="ObjectPresent", object=obj), rest, cond)


__all__ = ["ConditionFrame", "read"]
