"""An exception to what is kept that carries the change: "keep everything except step 2, which
should go to the center", "leave it all alone apart from the last one: that one has to touch".

The main clause says what stays; the exception names the step(s) to change, and the relative or
resumed clause after it says how. Read as a whole the change would reach every step *but* the
exception (the reading of "all steps except step 2"), the opposite of what was asked; so the request
is read as the exception with its change ("step 2 should go to the center"). Without a clause that
says how the exception changes ("keep everything except step 2") nothing is rewritten."""

from __future__ import annotations

import re

_KEPT = (r"(?:(?:please |just |so |ok |okay )*(?:keep|leave|do not (?:change|touch|alter)|don't (?:change|touch)|"
         r"change nothing|touch nothing)(?: (?:everything|it all|all(?: of)?(?: the)? (?:steps|poses|points|moves|"
         r"rest)|all of it|the rest|the plan|the others|every step|each step|all))?"
         r"|(?:everything|all the steps|all of it|every step|the rest|the plan) (?:stays?|remains?|is|can stay|"
         r"should stay|should remain|can remain))"
         r"(?: (?:the same|as (?:it is|they are|is)|alone|unchanged|untouched|like (?:it is|that|this)|fine|"
         r"where (?:it is|they are)|exactly(?: as (?:it is|they are))?))?")
# a judgement of the whole keeps it too ("everything looks lovely except ...", "all good apart from ...")
_KEPT = (rf"(?:{_KEPT}|(?:(?:honestly|well|so|ok|okay|oh) (?:, )?)*(?:everything(?: else)?|it all|all(?: of it)?|"
         r"the rest|the plan)(?: (?:looks?|seems?|is|feels?|sounds?))? "
         r"(?:(?:really|very|quite|pretty|super|just|all) )?"
         r"(?:fine|good|great|lovely|perfect|nice|ok|okay|alright|right|spot on))")
_EXCEPT = r"(?:except(?: for)?|apart from|other than|besides|but(?: for)?|save for)"
_RESUMED = (r"(?:which|that 1|this 1|that one|this one|that step|this step|it|that|they|those|these|which ones)"
            r"(?: (?:instead|though|however))?")
_PATTERN = re.compile(rf"^{_KEPT}\s*,?\s*{_EXCEPT} (?P<what>[^,:;]+?)\s*(?:[,:;.]|\band\b|\bbut\b)\s*"
                      rf"(?:(?:could|can|would|will) )?(?:{_RESUMED}) (?P<how>\S.*)$")


_ORDERED = re.compile(rf"^{_KEPT}\s*,?\s*{_EXCEPT} (?P<what>[^,:;]+?)\s*(?:[,:;.]|\band\b|\bbut\b)\s*"
                      r"(?:(?:so|just|please|then) )*(?P<verb>make|let|have|get|set|put|move|send|turn|tilt|slow down|"
                      r"speed up) (?:it|that 1|this 1|that step|this step) (?P<how>\S.*)$")
"""The change of the exception said as an order about it ("everything is perfect except step 5, make
it touch the tray"): the order with the exception in place of its pronoun."""


def exception_changed(normal: str) -> str | None:
    """The request as its exception with the change said of it ("step 2 should go to the center"),
    or None where ``normal`` is not a kept-except-this-one request with a change of the exception."""
    o = _ORDERED.match(normal.strip())
    if o is not None:
        return f"{o.group('verb')} {o.group('what').strip()} {o.group('how').strip()}"
    m = _PATTERN.match(normal.strip())
    if m is None:
        return None
    what, how = m.group("what").strip(), m.group("how").strip()
    return f"{what} {how}"


__all__ = ["exception_changed"]
