"""The probe set of tests/test_interp_s8b_place.py: 18 requests of our own, each with the result it
must have, written before any change. Prints what the interpreter does with each; run it with
``PYTHONPATH=src python tests/probe_s8b_place.py`` (not a test: the tallies are in the docstring of
test_interp_s8b_place.py and in docs/interpreter.md)."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from interp_cases import POUR, STUDY, VISION, durations, interpret, labels

PROBES = [
    (VISION, "step 2 ought to clean the middle", "step 2 moved to the centre, touching"),
    (STUDY, "have step 3 go to the bottom right corner", "step 3 at the bottom-right corner"),
    (POUR, "step 2 should be at the left rim", "step 2 at the left rim"),
    (VISION, "could it also scrub the right edge", "the right edge wiped, the other steps unchanged"),
    (VISION, "wipe the top edge too", "the top edge wiped, the other steps unchanged"),
    (STUDY, "please also clean the bottom right corner", "one touching step there, the others unchanged"),
    (POUR, "go back to the left rim more slowly", "step 4 (the return) slower"),
    (STUDY, "come back to the top left corner faster", "must ask (the plan does not return there)"),
    (VISION, "no not step 1, step 2 should press down", "step 2 in contact, step 1 unchanged"),
    (STUDY, "not the first step, make the second one touch", "step 2 touching"),
    (STUDY, "tilt step 3 by 20 degrees", "step 3 turned 20 degrees further, axis unchanged"),
    (POUR, "tilt step 3 by 15 degrees", "step 3 at -105"),
    (STUDY, "rotate step 1 by 30", "step 1 at 30"),
    (POUR, "tip the jug a bit more", "the pouring step tilted further"),
    (POUR, "tilt it slightly further", "the pouring step tilted further"),
    (VISION, "it's really hard to understand what it is doing", "must ask"),
    (STUDY, "the motion is too hard to follow", "must ask (no stiffness change)"),
    (POUR, "it feels too stiff", "softer"),
]

if __name__ == "__main__":
    for plan, text, want in PROBES:
        start, r = interpret(plan, text)
        kind = "asked" if r.question else "refused" if r.refusal else "applied" if r.edits else "nothing"
        print(f"[{kind}] {plan}: {text!r} (must: {want})")
        if r.edits and r.tree is not None:
            print("   ", [(str(lab), d) for lab, d in zip(labels(r.tree), durations(r.tree), strict=True)],
                  r.tree.trajectories()[0][1].stiffness)
