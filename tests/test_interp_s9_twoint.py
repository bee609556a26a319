"""Session 9: two wishes in one request, said in other voices (``interpreter/two_intents.py``,
``structure.py``).

Every sentence here is our own, written for this session in four voices (a non-native speaker,
a researcher typing fast, a chatty non-expert, a voice transcript). What each probe must give is
said in the canonical request language (``canonical.py``, a formal grammar that applies exactly
what it says, independent of the natural-language reader), from the start plans' labels and
durations (``interp_cases``) and the interpreter's documented conventions (a bare "slower" is x1.5,
"faster" x2/3, "a bit" x1.25 / x0.8; touching on the tray lowers the stiffness; pouring "more" holds
the deepest tilt longer, "a bit less" tilts 15 deg less).

PROBE FIGURES (right / asked / refused / silently wrong; "asked" and "refused" count as misses
only where an edit was expected), filled in below.
"""

from __future__ import annotations

import re
from typing import Literal, NamedTuple

import pytest

from interp_cases import POUR, STUDY, VISION, interpret
from replan.bt import BehaviorTree, dumps

Kind = Literal["edit", "ask", "refuse", "edit_or_ask"]
Voice = Literal["a", "b", "c", "d"]
"""(a) non-native speaker, (b) researcher typing fast, (c) chatty non-expert, (d) voice transcript."""


class Want(NamedTuple):
    kind: Kind
    plans: tuple[str, ...] = ()
    """Canonical requests, each a right result (several where the sentence allows several)."""


def edit(*canonical: str) -> Want:
    return Want("edit", canonical)


def edit_or_ask(*canonical: str) -> Want:
    return Want("edit_or_ask", canonical)


ASK = Want("ask")

V2 = "bottom-left corner, above, turning 0°"
V4T = "left-edge mid point, touching, turning 0°"
S5T = "right-edge mid point, touching, turning 90°"
HOLD = 'insert "right rim, above, tilting -90°" for 0.8 s at step 4'
LOW = "set the stiffness to low"


class Probe(NamedTuple):
    voice: Voice
    plan: str
    text: str
    want: Want
    aside: bool = False
    """Set aside: run before and after only, never studied nor tuned on."""


PROBES: list[Probe] = [
    # (a) a non-native speaker
    Probe("a", VISION, "make more slow the step two and step four must touch on tray",
          edit(f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("a", POUR, "please to tilt little bit less and to do everything more slow",
          edit('set steps 3 to "right rim, above, tilting -75°"; scale the duration of all steps by 1.5')),
    Probe("a", STUDY, "step one go more fast, and step five it must be on the tray",
          edit(f'scale the duration of step 1 by 0.6667; set steps 5 to "{S5T}"; {LOW}')),
    Probe("a", VISION, "is needed to remove step three and also press more strong",
          edit("delete step 3; set the stiffness to high")),
    Probe("a", POUR, "the step two make it longer, two second more, and step four more quick",
          edit("set the duration of step 2 to 4 s; scale the duration of step 4 by 0.6667")),
    Probe("a", STUDY, "do two times the wiping and more fast please",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 0.6667")),
    Probe("a", VISION, "step 1 must go to center and step 5 is more slow",
          edit('set steps 1 to "center, above, turning 0°"; scale the duration of step 5 by 1.5')),
    Probe("a", POUR, "pour more long plus come back more slow",
          edit(f"{HOLD}; scale the duration of step 5 by 1.5"), aside=True),
    Probe("a", STUDY, "rotate step two to zero degree, and last step it must rotate to zero also",
          edit('set steps 2 to "top-left corner, above, turning 0°"; '
               'set steps 5 to "right-edge mid point, above, turning 0°"'), aside=True),
    Probe("a", VISION, "make step 2 more slow and make the tray shine like mirror", ASK, aside=True),
    # (b) a researcher typing fast
    Probe("b", VISION, "s2 slower + s4 touch", edit(f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("b", POUR, "s3 tilt -80, s4 faster",
          edit('set steps 3 to "right rim, above, tilting -80°"; scale the duration of step 4 by 0.6667')),
    Probe("b", STUDY, "s1->3s, s5->1s", edit("set the duration of step 1 to 3 s; set the duration of step 5 to 1 s")),
    Probe("b", VISION, "del s3; stiffer", edit("delete step 3; set the stiffness to high")),
    Probe("b", POUR, "pour more & slwr return", edit(f"{HOLD}; scale the duration of step 5 by 1.5")),
    Probe("b", STUDY, "rpt 2x, also faster",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 0.6667")),
    Probe("b", VISION, "s1 center, s5 touching",
          edit(f'set steps 1 to "center, above, turning 0°"; set steps 5 to "top-edge mid point, touching, turning 0°"; '
               f'{LOW}')),
    Probe("b", STUDY, "rot s2 to 0 & s4 to 90",
          edit('set steps 2 to "top-left corner, above, turning 0°"; set steps 4 to "left-edge mid point, above, '
               'turning 90°"'), aside=True),
    Probe("b", POUR, "s2 3s; s3 -80deg",
          edit('set the duration of step 2 to 3 s; set steps 3 to "right rim, above, tilting -80°"'), aside=True),
    Probe("b", POUR, "s2 faster + frobnicate s3", ASK),
    # (c) a chatty non-expert
    Probe("c", VISION, "honestly the second step feels a bit rushed, and I'd love it if step four actually touched "
          "the tray", edit(f'scale the duration of step 2 by 1.25; set steps 4 to "{V4T}"; {LOW}',
                           f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("c", POUR, "I think it could pour a little more, and maybe the whole thing could go a bit quicker too?",
          edit('insert "right rim, above, tilting -90°" for 0.5 s at step 4; scale the duration of all steps by 0.8',
               'scale the duration of all steps by 0.8; insert "right rim, above, tilting -90°" for 0.5 s at step 4')),
    Probe("c", STUDY, "it would be great if step 1 took its time, say 3 seconds, and oh, could step 5 be on the tray "
          "as well", edit(f'set the duration of step 1 to 3 s; set steps 5 to "{S5T}"; {LOW}')),
    Probe("c", VISION, "you know what, let's drop step 3 altogether, and while you're at it press a little harder",
          edit("delete step 3; set the stiffness to high")),
    Probe("c", POUR, "the pour itself is lovely but it takes ages to come back, and I'd rather it tilted a bit less",
          edit('scale the duration of step 4 by 0.6667; set steps 3 to "right rim, above, tilting -75°"')),
    Probe("c", STUDY, "could you maybe run it twice, and a bit slower if that's ok?",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 1.25")),
    Probe("c", VISION, "I'd like step 1 to start at the center, and the last one should take a bit longer I guess",
          edit('set steps 1 to "center, above, turning 0°"; scale the duration of step 5 by 1.25')),
    Probe("c", STUDY, "my colleague said step 2 should be turned to 0, and step 3 too, if that makes sense",
          edit('set steps 2 to "top-left corner, above, turning 0°"; set steps 3 to "top-right corner, above, '
               'turning 0°"'), aside=True),
    Probe("c", POUR, "it's a bit slow overall, so speed it up, and please skip the second step",
          edit("scale the duration of all steps by 0.6667; delete step 2", "delete step 2; scale the duration of "
               "all steps by 0.6667"), aside=True),
    Probe("c", STUDY, "could step 4 be a bit quicker, and also make it look more elegant somehow?", ASK, aside=True),
    # (d) a voice transcript
    Probe("d", VISION, "um so step two should be uh slower and and step for should like touch the the tray",
          edit(f'scale the duration of step 2 by 1.5; set steps 4 to "{V4T}"; {LOW}')),
    Probe("d", POUR, "okay tilt a bit less and uh make it slower no wait faster",
          edit_or_ask('set steps 3 to "right rim, above, tilting -75°"; scale the duration of all steps by 0.6667')),
    Probe("d", STUDY, "step one three seconds and um step five one second",
          edit("set the duration of step 1 to 3 s; set the duration of step 5 to 1 s")),
    Probe("d", VISION, "get rid of step three and uh press harder", edit("delete step 3; set the stiffness to high")),
    Probe("d", POUR, "pour more and then uh come back slower", edit(f"{HOLD}; scale the duration of step 5 by 1.5")),
    Probe("d", STUDY, "do it twice and um faster",
          edit("repeat trajectory 1 so it runs 2 times; scale the duration of all steps by 0.6667")),
    Probe("d", VISION, "step one should go to the center and uh the last one slower",
          edit('set steps 1 to "center, above, turning 0°"; scale the duration of step 5 by 1.5')),
    Probe("d", STUDY, "rotate step to to zero and step four to ninety",
          edit('set steps 2 to "top-left corner, above, turning 0°"; set steps 4 to "left-edge mid point, above, '
               'turning 90°"'), aside=True),
    Probe("d", POUR, "make step two take three seconds and step three tilt to eighty",
          edit('set the duration of step 2 to 3 s; set steps 3 to "right rim, above, tilting -80°"'), aside=True),
    Probe("d", POUR, "uh slow down and and also um the thing with the with the glass", ASK),
]

Outcome = Literal["right", "asked", "refused", "silently wrong"]


def _main_tree(tree: BehaviorTree) -> str:
    """The plan's main tree as XML, durations to 0.01 s (x2/3 is said as 0.6667 or 0.667)."""
    xml = dumps(tree)
    main = xml[xml.index("<BehaviorTree"):xml.index("</BehaviorTree>")]
    return re.sub(r'duration_(\d+)="([\d.]+)"', lambda m: f'duration_{m.group(1)}="{float(m.group(2)):.2f}"', main)


def expected(plan: str, canonical: str) -> str:
    """The main tree that the canonical request ``canonical`` gives on ``plan``."""
    start, r = interpret(plan, canonical)
    assert r.question is None and r.refusal is None and r.edits, (canonical, r.question, r.refusal)
    return _main_tree(r.tree)


def outcome(probe: Probe) -> Outcome:
    """How the interpreter answers one probe, against what it must give."""
    start, r = interpret(probe.plan, probe.text)
    want = probe.want
    if r.refusal is not None:
        return "right" if want.kind == "refuse" else "refused"
    if r.question is not None:
        return "right" if want.kind in ("ask", "edit_or_ask") else "asked"
    if want.kind in ("edit", "edit_or_ask") and r.edits and \
            _main_tree(r.tree) in {expected(probe.plan, c) for c in want.plans}:
        return "right"
    return "silently wrong"


def score(aside: bool) -> dict[Voice, dict[Outcome, int]]:
    """Per voice, the figures of the studied probes (``aside=False``) or of the set-aside ones."""
    out: dict[Voice, dict[Outcome, int]] = {}
    for p in PROBES:
        if p.aside == aside:
            row = out.setdefault(p.voice, {"right": 0, "asked": 0, "refused": 0, "silently wrong": 0})
            row[outcome(p)] += 1
    return out


@pytest.mark.parametrize("probe", [p for p in PROBES if not p.aside], ids=lambda p: p.text[:40])
def test_probe(probe: Probe) -> None:
    assert outcome(probe) == "right"


@pytest.mark.parametrize("probe", PROBES, ids=lambda p: p.text[:40])
def test_expectation_is_a_plan(probe: Probe) -> None:
    """Each expectation is a canonical request that applies (a check of the probe set itself)."""
    for c in probe.want.plans:
        expected(probe.plan, c)
