"""Session 9's quantities probe set, with a check per request (run from the repository root):
``PYTHONPATH=src:tests python tests/s9_quant_probe.py [main|aside|all] [-v]``: right / asked / refused /
silently wrong per voice (a non-native, b researcher, c chatty, d transcript). The requests and their
expectations were written before any change of the session (``aside``: the ten never studied)."""

import sys

from interp_cases import POUR, STUDY, VISION, durations, interpret, labels

P = [
    # voice, aside, plan, text, expectation ('|' = alternatives)
    ("a", 0, STUDY, "make more slow the step two please", "slower:2"),
    ("a", 0, POUR, "please to tilt the jug little bit more in step three", "tilt+:3|ask"),
    ("a", 1, VISION, "the step four must take two time longer", "d:2,2.2,1.6,3.2,1.8|ask"),
    ("a", 0, POUR, "is too much fast the pouring, do it more slow", "slower:*|slower:3|slower:2,3|ask"),
    ("a", 0, STUDY, "for the step 3 give it one second more of time", "d:2,1.5,3,2,2"),
    ("a", 0, POUR, "I want that step two is tilting 10 degree less", "a:2=-35"),
    ("a", 1, VISION, "make all steps same speed like step one", "d:2,2,2,2,2|ask"),
    ("a", 0, STUDY, "do better please the cleaning", "ask"),
    ("a", 0, POUR, "please half the time for the step one", "d:1.25,2,2,2.5"),
    ("a", 0, VISION, "step 2 must to be quick like the step 3", "d:2,1.6,1.6,1.6,1.8|ask"),
    ("b", 0, STUDY, "s3 -> 1s", "d:2,1.5,1,2,2"),
    ("b", 0, POUR, "s2 tilt -> -60", "a:2=-60"),
    ("b", 0, VISION, "slwr pls, all steps x1.5", "d:3,3.3,2.4,2.4,2.7"),
    ("b", 0, POUR, "s3 20% faster", "d:2.5,2,1.6,2.5"),
    ("b", 1, STUDY, "dur s1=s2", "d:1.5,1.5,2,2,2|ask"),
    ("b", 0, POUR, "total 6s", "total:6"),
    ("b", 0, STUDY, "s4,s5 +0.5s", "d:2,1.5,2,2.5,2.5"),
    ("b", 0, VISION, "rot s3 less", "ask"),
    ("b", 1, POUR, "s2 dbl time", "d:2.5,4,2,2.5"),
    ("b", 0, STUDY, "improve", "ask"),
    (
        "c",
        0,
        STUDY,
        "honestly it kind of rushes at the end, could it maybe take its time on the last bit?",
        "slower:5|ask",
    ),
    (
        "c",
        0,
        POUR,
        "I feel like the jug doesn't tip quite far enough when it's actually pouring, maybe just a hair more?",
        "tilt+:3|ask",
    ),
    (
        "c",
        1,
        VISION,
        "the whole thing feels a bit sluggish to me, could we shave maybe a second off overall?",
        "total:8.2",
    ),
    (
        "c",
        0,
        POUR,
        "my colleague said step two was way too quick, could it take about as long as the first one?",
        "d:2.5,2.5,2,2.5",
    ),
    ("c", 0, STUDY, "I don't know, something just feels off with the second step", "ask"),
    ("c", 0, VISION, "it would be lovely if it could be a little gentler on the tray", "stiff:low"),
    (
        "c",
        0,
        POUR,
        "would it be possible to make the pour maybe twice as slow? it spills when it's fast",
        "d:2.5,2,4,2.5|d:5,4,4,5|ask",
    ),
    ("c", 1, STUDY, "I think everything could go about ten percent quicker, if that's ok", "d:1.8,1.35,1.8,1.8,1.8"),
    ("c", 1, VISION, "the middle one honestly feels a touch too fast", "slower:3"),
    ("c", 0, POUR, "could you just make it, you know, better? it's not great", "ask"),
    ("d", 0, STUDY, "um so step for should uh take like three seconds", "d:2,1.5,2,3,2"),
    ("d", 0, POUR, "tilt the uh the jug on step to a bit less", "tilt-:2"),
    ("d", 0, VISION, "slow down step three no wait step four by half a second", "d:2,2.2,1.6,2.1,1.8"),
    ("d", 0, STUDY, "make it go twice as fast um all of it", "d:1,0.75,1,1,1"),
    ("d", 0, POUR, "so the the pour step needs to be uh slower way slower", "slower:3|ask"),
    ("d", 1, VISION, "can you make step one take as long as step five", "d:1.8,2.2,1.6,1.6,1.8"),
    ("d", 0, STUDY, "uh make it better i guess", "ask"),
    ("d", 0, POUR, "step three tilt to like eighty or ninety degrees", "ask"),
    ("d", 1, VISION, "give step to an extra half second", "d:2,2.7,1.6,1.6,1.8"),
    ("d", 1, STUDY, "every step should take um one second each", "d:1,1,1,1,1"),
]


def stiff(t):
    return t.trajectories()[0][1].stiffness


def check(spec, start, r):
    if spec == "ask":
        return r.question is not None and not r.edits
    if spec == "refuse":
        return r.refusal is not None and not r.edits
    if r.question is not None or r.refusal is not None or not r.edits:
        return False
    out = r.tree
    try:
        L0, L1, D0, D1 = labels(start), labels(out), durations(start), durations(out)
    except AssertionError:
        return False
    if len(L0) != len(L1):
        return False
    kind, _, arg = spec.partition(":")
    if kind == "d":
        want = [float(x) for x in arg.split(",")]
        return L0 == L1 and all(abs(a - b) < 0.011 for a, b in zip(want, D1, strict=True))
    if kind == "total":
        return (
            L0 == L1
            and abs(sum(D1) - float(arg)) < 0.02
            and all(abs(D1[i] / D0[i] - D1[0] / D0[0]) < 0.01 for i in range(len(D0)))
        )
    if kind in ("slower", "faster"):
        ks = set(range(1, len(D0) + 1)) if arg == "*" else {int(x) for x in arg.split(",")}
        for i in range(len(D0)):
            if i + 1 in ks:
                if not ((D1[i] > D0[i]) if kind == "slower" else (D1[i] < D0[i])):
                    return False
            elif D1[i] != D0[i]:
                return False
        return L0 == L1
    if kind in ("tilt+", "tilt-"):
        k = int(arg)
        for i in range(len(L0)):
            if i + 1 == k:
                a0, a1 = L0[i].angle_deg, L1[i].angle_deg
                if (L1[i].ip, L1[i].vertical) != (L0[i].ip, L0[i].vertical):
                    return False
                if kind == "tilt+" and not (abs(a1) > abs(a0) and a1 * a0 >= 0):
                    return False
                if kind == "tilt-" and not (abs(a1) < abs(a0) and a1 * a0 >= 0):
                    return False
            elif L1[i] != L0[i]:
                return False
        return D0 == D1
    if kind == "a":
        k, v = arg.split("=")
        return D0 == D1 and all(
            (L1[i].angle_deg == int(v)) if i + 1 == int(k) else L1[i] == L0[i] for i in range(len(L0))
        )
    if kind == "stiff":
        return stiff(out) == arg and L0 == L1 and D0 == D1
    raise ValueError(spec)


def outcome(start, r, spec):
    if any(check(s, start, r) for s in spec.split("|")):
        return "right"
    if r.question is not None:
        return "asked"
    if r.refusal is not None:
        return "refused"
    if not r.edits:
        return "asked"
    return "WRONG"


def main():
    which = sys.argv[1] if len(sys.argv) > 1 else "main"
    verbose = "-v" in sys.argv
    from collections import Counter

    per = {}
    for v, aside, plan, text, spec in P:
        if (which == "aside") != bool(aside) and which != "all":
            continue
        start, r = interpret(plan, text)
        o = outcome(start, r, spec)
        per.setdefault(v, Counter())[o] += 1
        if verbose and o != "right":
            what = r.question.text if r.question else (r.refusal if r.refusal else "; ".join(r.descriptions))
            print(f"[{v}] {o:7} {text!r} want {spec}\n        -> {str(what)[:300]}")
    tot = Counter()
    for v in sorted(per):
        c = per[v]
        tot += c
        print(v, " / ".join(f"{k} {c[k]}" for k in ("right", "asked", "refused", "WRONG")))
    print("all", " / ".join(f"{k} {tot[k]}" for k in ("right", "asked", "refused", "WRONG")))


main()
