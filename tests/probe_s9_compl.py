"""Session 9 probe set for complaints and indirect wishes, in four voices: (a) a non-native
speaker, (b) a researcher typing fast, (c) a chatty non-expert, (d) a voice transcript. PROBE (32
requests) was written and given its results before any change of that session; ASIDE (8 more, two
a voice) was written at the same time, run before the change and again only at the end (never
studied or tuned on). Each has a voice, a start plan, the request, the expected result (a check on
the edited plan, or ASK) and whether a question also counts right. Not a test: a small measure, run as

    PYTHONPATH=src python tests/probe_s9_compl.py

and reported in docs/interpreter.md, "Session 9: complaints in other voices"."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

from interp_cases import POUR, STUDY, VISION, durations, interpret, labels

POURV = "pouring-vision"
ASK = "ask"


def L(t):
    return labels(t)


def D(t):
    return durations(t)


def touch_min(steps, allowed):
    """steps must touch; only `allowed` may change."""

    def f(s, o):
        a, b = L(s), L(o)
        if len(a) != len(b) or not all(b[k - 1].vertical == "touching" for k in steps):
            return False
        return all(a[k - 1] == b[k - 1] for k in range(1, len(a) + 1) if k not in allowed)

    return f


def timed(steps, slower):
    """steps slower (or faster), the rest and every pose as they were."""

    def f(s, o):
        if L(o) != L(s):
            return False
        ds, do = D(s), D(o)
        return all((do[k - 1] > ds[k - 1]) if slower else (do[k - 1] < ds[k - 1]) for k in steps) and all(
            do[k - 1] == ds[k - 1] for k in range(1, len(ds) + 1) if k not in steps)

    return f


def slower_all(s, o):
    return L(o) == L(s) and all(a > b for a, b in zip(D(o), D(s), strict=True))


def faster_all(s, o):
    return L(o) == L(s) and all(a < b for a, b in zip(D(o), D(s), strict=True))


def no_rot(s, o):
    return [l.angle_deg for l in L(o)] == [0] * len(L(o)) and [l.ip for l in L(o)] == [l.ip for l in L(s)]


def maxtilt(t):
    return max(abs(l.angle_deg) for l in L(t))


def more_pour(s, o):
    return maxtilt(o) > maxtilt(s) or (maxtilt(o) == maxtilt(s) and sum(D(o)) > sum(D(s)))


def above_steps(steps):
    def f(s, o):
        return len(L(o)) == len(L(s)) and all(L(o)[k - 1].vertical == "above" for k in steps)

    return f


def softer(s, o):
    return getattr(o.trajectories()[0][1], "stiffness", None) == "low" and L(o) == L(s)


def softer_or_touch(steps):
    def f(s, o):
        return softer(s, o) or touch_min(steps, set(steps))(s, o)

    return f


ALL_STUDY = {1, 2, 3, 4, 5}
# (voice, plan, text, expected: callable or ASK, a question also right)
PROBE = [
    # (a) non-native speaker
    ("a", STUDY, "sponge is not touching tray never, only flying over it", touch_min([2, 3, 4, 5], ALL_STUDY), False),
    ("a", VISION, "robot is pressing too much strong in the centre", softer_or_touch([3]), True),
    ("a", STUDY, "it go very fast in the corners, I am not liking", timed([1, 2, 3], True), True),
    ("a", POUR, "water is going out of glass on table", ASK, False),
    ("a", POUR, "the jug is coming back too much sudden in the end", timed([4], True), False),
    ("a", STUDY, "is taking too much long time, whole thing", faster_all, False),
    ("a", VISION, "the left edge is staying dirty after cleaning", touch_min([4], {4}), True),
    ("a", POUR, "in glass is coming only little bit water, not enough", more_pour, False),
    # (b) researcher typing fast
    ("b", VISION, "too much force @ centre", softer_or_touch([3]), True),
    ("b", STUDY, "pointless twisting b/w steps", no_rot, True),
    ("b", POUR, "end retract too abrupt", timed([4], True), False),
    ("b", POUR, "spills. fix", ASK, False),
    ("b", STUDY, "corners rushed", timed([1, 2, 3], True), True),
    ("b", VISION, "s4 hovers, never contacts tray", touch_min([4], {4}), False),
    ("b", POUR, "jug barely tilted, no flow", more_pour, True),
    ("b", STUDY, "wayyy too slow overall", faster_all, False),
    # (c) chatty non-expert
    ("c", STUDY, "I don't know, it feels like it's in a big hurry when it gets to the right edge", timed([5], True),
     True),
    ("c", VISION, "my worry is it's going to scratch the tray, it pushes down so hard in the middle",
     softer_or_touch([3]), True),
    ("c", STUDY, "to be honest I watched it three times and the sponge never once got near the bottom right corner",
     ASK, False),
    ("c", POUR, "my glass always ends up half empty, which is a bit sad", more_pour, False),
    ("c", POUR, "it looks a bit off to me, the pour I mean", ASK, False),
    ("c", STUDY, "it's sweet but it seems almost scared of the tray, like it hovers and never commits",
     touch_min([2, 3, 4, 5], ALL_STUDY), False),
    ("c", VISION, "I'd be happier if it didn't dig into the tray like that", softer_or_touch([3, 5]), True),
    ("c", POUR, "it would be lovely if it didn't splash so much", ASK, False),
    # (d) voice transcript
    ("d", STUDY, "um so the the sponge it doesnt actually like touch the tray at all",
     touch_min([2, 3, 4, 5], ALL_STUDY), False),
    ("d", VISION, "uh its pressing way to hard on the uh center", softer_or_touch([3]), True),
    ("d", POUR, "so yeah it kinda jerks the jug back up at the end there", timed([4], True), False),
    ("d", STUDY, "it goes way too fast along the uh left edge no wait the right edge", timed([5], True), True),
    ("d", POUR, "theres water all over the table after", ASK, False),
    ("d", VISION, "um the the whole thing takes forever honestly", faster_all, False),
    ("d", POUR, "it only fills the glass like half way", more_pour, False),
    ("d", STUDY, "hmm it kind of looks weird", ASK, False),
]


def center_added(s, o):
    return len(L(o)) == len(L(s)) + 1 and any(l.ip == "center" for l in L(o))


def step2_or(s, o):
    return timed([2], True)(s, o)


PROBE2 = [  # a second wave, written after the first fixes and scored before looking at its answers
    ("a", STUDY, "robot is too much careful, very slow everywhere", faster_all, False),
    ("a", POUR, "glass is never enough full for me", more_pour, False),
    ("a", VISION, "in the middle nothing is happening, only on edges", ASK, False),
    ("a", STUDY, "why it is losing time in beginning so much", timed([1], False), True),
    ("b", POUR, "jerk @ pour start", step2_or, True),
    ("b", STUDY, "way too careful", faster_all, False),
    ("b", VISION, "ctr: dawdles", timed([3], False), True),
    ("b", POUR, "pour looks off", ASK, False),
    ("c", STUDY, "honestly it hovers like it's scared of the tray, bless it", touch_min([2, 3, 4, 5], ALL_STUDY),
     False),
    ("c", POUR, "wouldn't it be better if it went a bit slower when it tips the jug?",
     lambda s, o: timed([2, 3], True)(s, o) or slower_all(s, o), True),
    ("c", STUDY, "it would be nice if the middle got cleaned too", center_added, True),
    ("c", VISION, "could it maybe not rush so much around the corner", timed([2], True), True),
    ("d", POUR, "uh it kinda jerks when it um starts pouring", step2_or, True),
    ("d", VISION, "so it like wastes a lot of time at the start you know", timed([1], False), True),
    ("d", POUR, "the water it spills", ASK, False),
    ("d", STUDY, "it looks kind of weird when it um turns the sponge", ASK, False),
]

def less_pour(s, o):
    return 0 < maxtilt(o) < maxtilt(s) or (maxtilt(o) == maxtilt(s) and sum(D(o)) < sum(D(s)))


PROBE3 = [  # a third wave, written after the second wave's fixes and scored before looking at its answers
    ("a", VISION, "the sponge is pushing too strong on top edge", softer_or_touch([5]), True),
    ("a", POUR, "pouring is making too much fast the water go out",
     lambda s, o: L(o) == L(s) and D(o)[2] > D(s)[2], True),
    ("a", STUDY, "it is not go to the middle of tray never", ASK, False),
    ("b", POUR, "overfills every run", less_pour, True),
    ("b", VISION, "top edge way too rough", softer_or_touch([5]), True),
    ("b", STUDY, "rotation = pointless, kill it", no_rot, True),
    ("c", POUR, "I feel like it's kind of stingy with the water, you know?", more_pour, True),
    ("c", VISION, "it seems to struggle a bit at the left edge, like it barely makes contact", touch_min([4], {4}),
     True),
    ("c", STUDY, "my kids were laughing because it waves the sponge around like a flag",
     touch_min([2, 3, 4, 5], ALL_STUDY), True),
    ("d", POUR, "and then it like slams back down at the end", timed([4], True), True),
    ("d", STUDY, "its its kind of slow on the uh the first corner",
     lambda s, o: timed([1], False)(s, o) or timed([1, 2], False)(s, o), True),
    ("d", VISION, "the center is like uh not getting wiped properly", ASK, False),
]
ASIDE = [
    ("a", VISION, "for me it is moving too slow on top edge", timed([5], False), True),
    ("a", POURV, "the jug is hitting on the glass when pouring", above_steps([2]), False),
    ("b", VISION, "ctr + top edge: too hard", softer_or_touch([3, 5]), True),
    ("b", POUR, "return to upright = too jerky", timed([4], True), False),
    ("c", STUDY, "it's kind of weird how it keeps twirling the sponge around, doesn't seem to do anything", no_rot,
     True),
    ("c", POUR, "wouldn't it be nicer if it took its time a bit more", slower_all, True),
    ("d", VISION, "the bottom left corner uh stays dirty every time", touch_min([2], {2}), True),
    ("d", POUR, "it barely pours anything like just a trickle", more_pour, True),
]


def run(probes, show=True):
    kinds = ("right", "right~ask", "asked", "refused", "silent")
    tally = {v: dict.fromkeys(kinds, 0) for v in "abcd"}
    for voice, plan, text, exp, alt_ask in probes:
        s, r = interpret(plan, text)
        kind = ("refused" if r.refusal is not None else "asked" if r.question is not None
                else "noop" if not r.edits else "applied")
        if exp == ASK:
            res = "right" if kind == "asked" else "refused" if kind == "refused" else "asked" \
                if kind == "noop" else "silent"
        elif kind == "applied":
            res = "right" if exp(s, r.tree) else "silent"
        elif kind == "asked" and alt_ask:
            res = "right~ask"
        else:
            res = "refused" if kind == "refused" else "asked"
        tally[voice][res] += 1
        if show:
            detail = r.question.text if r.question is not None else (r.refusal or r.descriptions)
            print(f"{res:9s} ({voice}) [{plan}] {text}\n      -> {str(detail)[:240]}")
            if kind == "applied" and res != "right":
                print("      labels", [str(l) for l in L(r.tree)], D(r.tree))
    for v, t in tally.items():
        print(v, t)
    total = {k: sum(t[k] for t in tally.values()) for k in kinds}
    print("all", total, len(probes))


if __name__ == "__main__":
    run(PROBE)
    if "--second" in sys.argv:
        run(PROBE2)
        run(PROBE3)
    if "--aside" in sys.argv:
        run(ASIDE, show="--show" in sys.argv)
