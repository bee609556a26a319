"""Session 8 probe set for complaints and indirect wishes: 40 requests of our own (PROBE, written
and given their results before any change of that session) and 12 more (PROBE2, written after the
first fixes). Each has a start plan, the request, the expected result (a check on the edited plan,
or ASK) and whether a question is also acceptable. Not a test: a small measure, run as

    PYTHONPATH=src python tests/probe_s8_compl.py

and reported in docs/interpreter.md, "Session 8: complaints"."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from interp_cases import POUR, STUDY, VISION, durations, interpret, labels

POURV = "pouring-vision"


def L(t):
    return labels(t)


def D(t):
    return durations(t)


def touch_min(steps, allowed):
    """steps must touch; only `allowed` may change."""

    def f(s, o):
        a, b = L(s), L(o)
        if len(a) != len(b):
            return False
        if not all(b[k - 1].vertical == "touching" for k in steps):
            return False
        return all(a[k - 1] == b[k - 1] for k in range(1, len(a) + 1) if k not in allowed)

    return f


def faster_all(s, o):
    return (
        len(L(o)) == len(L(s))
        and sum(D(o)) < sum(D(s)) - 1e-6
        and [(l.ip, l.vertical, l.angle_deg) for l in L(o)] == [(l.ip, l.vertical, l.angle_deg) for l in L(s)]
    )


def slower_steps(steps):
    def f(s, o):
        if len(L(o)) != len(L(s)):
            return False
        ds, do = D(s), D(o)
        return (
            all(do[k - 1] > ds[k - 1] for k in steps)
            and all(do[k - 1] == ds[k - 1] for k in range(1, len(ds) + 1) if k not in steps)
            and L(o) == L(s)
        )

    return f


def slower_all(s, o):
    return L(o) == L(s) and all(a > b for a, b in zip(D(o), D(s), strict=True))


def no_rot(s, o):
    return [l.angle_deg for l in L(o)] == [0] * len(L(o)) and [l.ip for l in L(o)] == [l.ip for l in L(s)]


def maxtilt(t):
    return max(abs(l.angle_deg) for l in L(t))


def more_pour(s, o):
    return maxtilt(o) > maxtilt(s) or (maxtilt(o) == maxtilt(s) and sum(D(o)) > sum(D(s)))


def less_pour(s, o):
    return (maxtilt(o) < maxtilt(s) and maxtilt(o) > 0) or (maxtilt(o) == maxtilt(s) and D(o)[2] < D(s)[2])


def less_tilt(s, o):
    return 0 < maxtilt(o) < maxtilt(s)


def more_tilt(s, o):
    return maxtilt(o) > maxtilt(s)


def above_steps(steps):
    def f(s, o):
        return all(L(o)[k - 1].vertical == "above" for k in steps) and len(L(o)) == len(L(s))

    return f


def softer(s, o):
    return getattr(o.trajectories()[0][1], "stiffness", None) in ("low",) and L(o) == L(s)


def softer_or_touch35(s, o):
    return softer(s, o) or touch_min([3, 5], {3, 5})(s, o)


def stiffer(s, o):
    return getattr(o.trajectories()[0][1], "stiffness", None) in ("high",)


ASK = "ask"

# (plan, text, expected: callable or "ask"; alt_ask: whether asking also counts right)
PROBE = [
    (STUDY, "the sponge never actually touches the tray", touch_min([2, 3, 4, 5], {1, 2, 3, 4, 5}), False),
    (
        STUDY,
        "it's just waving about in the air above the tray, nothing gets cleaned",
        touch_min([2, 3, 4, 5], {1, 2, 3, 4, 5}),
        False,
    ),
    (STUDY, "it doesnt clean anything at all", touch_min([2, 3, 4, 5], {1, 2, 3, 4, 5}), False),
    (
        STUDY,
        "the top right corner is still filthy",
        lambda s, o: touch_min([3], {3})(s, o) or touch_min([2, 3, 4, 5], {2, 3, 4, 5})(s, o),
        True,
    ),
    (STUDY, "it completely misses the bottom right corner", ASK, False),
    (VISION, "it scrubs way too hard", softer_or_touch35, True),
    (STUDY, "it presses much too hard on the tray", ASK, False),
    (VISION, "the tray slides around while it wipes", softer_or_touch35, True),
    (STUDY, "it's painfully slow", faster_all, False),
    (STUDY, "would be nice if it went a bit quicker", faster_all, False),
    (VISION, "I'd rather it didn't press so hard", softer_or_touch35, True),
    (STUDY, "could it maybe go a little lower over the tray", touch_min([2, 3, 4, 5], {1, 2, 3, 4, 5}), True),
    (VISION, "the left edge doesn't get wiped at all", touch_min([4], {4}), True),
    (STUDY, "it rushes through the corners", slower_steps([1, 2, 3]), True),
    (STUDY, "it sort of lurches when it begins", slower_steps([1]), True),
    (STUDY, "why does it keep spinning the sponge round for no reason", no_rot, False),
    (STUDY, "honestly the middle never gets cleaned", touch_min([2, 3, 4, 5], {2, 3, 4, 5}), True),
    (VISION, "it just hovers over the centre instead of wiping it", ASK, False),
    (VISION, "it goes too fast over the top edge", slower_steps([5]), False),
    (VISION, "I wonder if it could wipe the bottom left corner as well", touch_min([2], {2}), True),
    (VISION, "the wiping is too gentle, the dirt just stays there", stiffer, True),
    (VISION, "there's a dry streak along the left edge", touch_min([4], {4}), True),
    # pouring
    (POUR, "nothing comes out of the jug", ASK, False),
    (POUR, "the glass overflows every time", less_pour, True),
    (POUR, "half of it ended up on the table", ASK, False),
    (POUR, "it pours way too early", ASK, False),
    (POUR, "it stops before the glass is full", more_pour, False),
    (POUR, "the jug keeps banging into the rim of the glass", ASK, False),
    (POURV, "the jug keeps banging into the rim of the glass", above_steps([2]), False),
    (POUR, "it tips the jug way too far", less_tilt, True),
    (POUR, "would be great if it poured a bit more", more_pour, False),
    (POUR, "could it maybe tilt the jug a bit less", less_tilt, False),
    (POUR, "I'd rather it didn't tip it so much", less_tilt, False),
    (POUR, "the jug ends up too far away from the glass", ASK, False),
    (POUR, "it barely tilts the jug", more_pour, True),
    (POUR, "I wish it didn't take so long", faster_all, False),
    (POUR, "the water goes everywhere, it's way too much", less_pour, True),
    (POUR, "ugh it gives me way too little water", more_pour, False),
    (
        POUR,
        "I wonder if it could pour a little slower",
        lambda s, o: slower_steps([2, 3])(s, o) or slower_all(s, o),
        False,
    ),
    (POUR, "it kind of yanks the jug back at the end", slower_steps([4]), False),
]


def run(P):
    tally = {"right": 0, "right~ask": 0, "asked": 0, "refused": 0, "silent": 0}
    for plan, text, exp, alt_ask in P:
        s, r = interpret(plan, text)
        if r.refusal is not None:
            kind = "refused"
        elif r.question is not None:
            kind = "asked"
        elif not r.edits:
            kind = "noop"
        else:
            kind = "applied"
        ok = kind == "asked" if exp == ASK else (kind == "applied" and exp(s, r.tree)) or (alt_ask and kind == "asked")
        if ok:
            res = "right" if kind != "asked" or exp == ASK else "right~ask"
        elif kind == "asked":
            res = "asked"
        elif kind == "refused":
            res = "refused"
        elif kind == "noop":
            res = "asked"
        else:
            res = "silent"
        tally[res] += 1
        detail = (
            r.question.text
            if r.question is not None and hasattr(r.question, "text")
            else (r.question if r.question else (r.refusal or r.descriptions))
        )
        print(f"{res:7s} {kind:8s} [{plan}] {text}\n      -> {str(detail)[:300]}")
        if kind == "applied" and res != "right":
            print("      labels", [str(l) for l in L(r.tree)], D(r.tree))
    print(tally, len(P))


PROBE2 = [
    (VISION, "man it grinds the sponge into the centre way too hard", touch_min([3], {3}), True),
    (STUDY, "it zooms across the left edge", slower_steps([4]), True),
    (
        POUR,
        "it dawdles at the left rim",
        lambda s, o: L(o) == L(s) and D(o)[0] < D(s)[0] and D(o)[3] < D(s)[3] and D(o)[1:3] == D(s)[1:3],
        True,
    ),
    (POUR, "I'd prefer it if it didn't take ages", faster_all, False),
    (POUR, "water dribbles down the side of the glass onto the table", ASK, False),
    (STUDY, "it always misses the centre of the tray", ASK, False),
    (VISION, "the top edge stays grimy even after it's done", touch_min([5], {5}), True),
    (STUDY, "would be lovely if it didn't spin the sponge for no reason", no_rot, True),
    (VISION, "it's using way too much force at the top edge", touch_min([5], {5}), True),
    (
        STUDY,
        "it goes way too slowly over the top right corner",
        lambda s, o: (
            L(o) == L(s)
            and D(o)[2] < D(s)[2]
            and [d for k, d in enumerate(D(o)) if k != 2] == [d for k, d in enumerate(D(s)) if k != 2]
        ),
        True,
    ),
    (POUR, "the robot hardly tips the jug", more_pour, True),
    (VISION, "i wonder if it could press a little softer", softer_or_touch35, True),
]


if __name__ == "__main__":
    run(PROBE)
    run(PROBE2)
