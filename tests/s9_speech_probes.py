"""Session 9 probe set for transcripts, typos and number words, in four voices (not a test: a
measure). Run: ``PYTHONPATH=src python tests/s9_speech_probes.py [--all]``.

Every request was written by us for this session (no eval sentence, no rewording of one) and its
expected result fixed before it was first run. Voices: (a) a non-native speaker, (b) a researcher
typing fast, (c) a chatty non-expert, (d) a voice transcript. ``ASIDE`` marks the probes kept
aside: run before and after only, never studied or tuned on.

Expectations from the start plans (``interp_cases``): cleaning-vision 1 right-edge above 2 s,
2 bottom-left above 2.2 s, 3 center below 1.6 s, 4 left-edge above 1.6 s, 5 top-edge below 1.8 s;
cleaning-user-study 1 top-left 0° 2 s, 2 top-left 45° 1.5 s, 3 top-right -45° 2 s, 4 left-edge 45°
2 s, 5 right-edge 90° 2 s; pouring-correct 1 left rim 0° 2.5 s, 2 right rim -45° 2 s, 3 right rim
-90° 2 s, 4 left rim 0° 2.5 s.
"""

from __future__ import annotations

import collections
import sys
from collections.abc import Callable
from typing import Any

sys.path.insert(0, __file__.rsplit("/", 1)[0])

from interp_cases import POUR, STUDY, VISION, interpret, steps, trajectory

Check = Callable[[Any, Any], bool]


def only(**want: dict[str, Any]) -> Check:
    """Steps ``s<N>`` have the given fields (dur as a number or a predicate on (before, after));
    every other step is unchanged and the step count is the same."""
    def check(start: Any, out: Any) -> bool:
        a, b = steps(start), steps(out)
        if len(a) != len(b):
            return False
        for k, ((la, da), (lb, db)) in enumerate(zip(a, b, strict=True), start=1):
            w = want.get(f"s{k}")
            if w is None:
                if (la, da) != (lb, db):
                    return False
                continue
            for key, v in w.items():
                if key == "dur":
                    ok = v(da, db) if callable(v) else abs(db - v) < 1e-6
                elif key == "angle":
                    ok = lb.angle_deg == v
                else:
                    ok = getattr(lb, key) == v
                if not ok:
                    return False
            rest = {"ip", "vertical", "angle"} - set(w)
            if ("ip" in rest and la.ip != lb.ip) or ("vertical" in rest and la.vertical != lb.vertical) \
                    or ("angle" in rest and la.angle_deg != lb.angle_deg):
                return False
            if "dur" not in w and da != db:
                return False
        return True
    return check


def deleted(*gone: int) -> Check:
    def check(start: Any, out: Any) -> bool:
        a = [x for k, x in enumerate(steps(start), start=1) if k not in gone]
        return a == steps(out)
    return check


def swapped(i: int, j: int) -> Check:
    def check(start: Any, out: Any) -> bool:
        a = steps(start)
        a[i - 1], a[j - 1] = a[j - 1], a[i - 1]
        return [x[0] for x in a] == [x[0] for x in steps(out)]
    return check


def softer(start: Any, out: Any) -> bool:
    return trajectory(out).stiffness == "low" and steps(start) == steps(out)


def slower(da: float, db: float) -> bool:
    return db > da


def faster(da: float, db: float) -> bool:
    return db < da


ASK, REFUSE = "ask", "refuse"

# (id, voice, aside, plan, request, expectation)
PROBES: list[tuple[str, str, bool, str, str, Check | str]] = [
    # (a) non-native speaker
    ("a1", "a", False, STUDY, "make more slow the step two", only(s2={"dur": slower})),
    ("a2", "a", False, VISION, "step four sponge must touching the tray please", only(s4={"vertical": "touching"})),
    ("a3", "a", False, POUR, "for step three the tilt make it to minus sixty please", only(s3={"angle": -60})),
    ("a4", "a", False, STUDY, "step number five please give it three second", only(s5={"dur": 3.0})),
    ("a5", "a", False, POUR, "the step 2 i want it more long, two and half second", only(s2={"dur": 2.5})),
    ("a6", "a", False, VISION, "please the step one put at center of tray",
     only(s1={"ip": "center", "vertical": "above"})),
    ("a7", "a", False, STUDY, "rotation of step 3 must be thirty degree", only(s3={"angle": 30})),
    ("a8", "a", False, POUR, "is too much fast the step 3, do him more slow", only(s3={"dur": slower})),
    ("a11", "a", False, STUDY, "please make it more better", ASK),
    ("a9", "a", True, STUDY, "step 4 is wrong, no 45 but minus forty-five", only(s4={"angle": -45})),
    ("a10", "a", True, VISION, "make the step fiveth more fast", only(s5={"dur": faster})),
    # (b) researcher typing fast
    ("b1", "b", False, STUDY, "s3 -> 2.5s", only(s3={"dur": 2.5})),
    ("b2", "b", False, POUR, "tilt -60 on 3", only(s3={"angle": -60})),
    ("b3", "b", False, STUDY, "slwr pls, stp 2", only(s2={"dur": slower})),
    ("b4", "b", False, VISION, "stp4 touchng", only(s4={"vertical": "touching"})),
    ("b5", "b", False, POUR, "step2 dur 3s", only(s2={"dur": 3.0})),
    ("b6", "b", False, STUDY, "rot s5 to 0", only(s5={"angle": 0})),
    ("b7", "b", False, VISION, "swap 2&3", swapped(2, 3)),
    ("b8", "b", False, POUR, "stpe 3: 1.5 sec", only(s3={"dur": 1.5})),
    ("b11", "b", False, STUDY, "tilt s3 by", ASK),
    ("b9", "b", True, STUDY, "teh step 1 shoud be 3 secs", only(s1={"dur": 3.0})),
    ("b10", "b", True, VISION, "dleete step 5", deleted(5)),
    ("b12", "b", True, STUDY, "step no. 4 rot to a dozen deg", only(s4={"angle": 12})),
    # (c) chatty non-expert
    ("c1", "c", False, POUR, "honestly it kind of rushes at the end, could it maybe take its time on the last bit?",
     only(s4={"dur": slower})),
    ("c2", "c", False, STUDY, "the third one feels like it takes forever, maybe shave half a second off?",
     only(s3={"dur": 1.5})),
    ("c3", "c", False, VISION, "so my daughter watched it and she said step two should really touch the tray, "
     "I think she's right", only(s2={"vertical": "touching"})),
    ("c4", "c", False, POUR, "I'd love it if the second tilt went a bit further, like seventy-five degrees or so",
     only(s3={"angle": -75})),
    ("c5", "c", False, STUDY, "it would be nice if step five took about a second and a half, not the two it takes now",
     only(s5={"dur": 1.5})),
    ("c6", "c", False, VISION, "could you maybe, if it's no trouble, make the sponge press a bit softer?", softer),
    ("c7", "c", False, POUR, "I kind of feel like the first tilt, the forty-five one, could go a tad slower",
     only(s2={"dur": slower})),
    ("c8", "c", False, STUDY, "the rotation on the fourth one looks odd to me, can it be thirty odd degrees instead?",
     only(s4={"angle": 30})),
    ("c11", "c", False, POUR, "could it pour into the mug instead, that would be lovely", REFUSE),
    ("c9", "c", True, VISION, "you know what, I'd rather step three didn't go under the tray, just touching is fine",
     only(s3={"vertical": "touching"})),
    ("c10", "c", True, POUR, "it's a lovely pour but step one dawdles, maybe two seconds would do",
     only(s1={"dur": 2.0})),
    ("c12", "c", True, STUDY, "oh and the 3rd step, could that be one and a half times slower?",
     only(s3={"dur": 3.0})),
    # (d) voice transcript
    ("d1", "d", False, VISION, "um so step for should uh like touch the the tray", only(s4={"vertical": "touching"})),
    ("d2", "d", False, POUR, "make step to uh slower i mean faster", only(s2={"dur": faster})),
    ("d3", "d", False, STUDY, "set step three no four to sixty degrees", only(s4={"angle": 60})),
    ("d4", "d", False, POUR, "tilt step three till minus seventy", only(s3={"angle": -70})),
    ("d5", "d", False, STUDY, "give step won uh two point five seconds", only(s1={"dur": 2.5})),
    ("d6", "d", False, POUR, "you know the poor on step three is like too fast", only(s3={"dur": slower})),
    ("d7", "d", False, VISION, "okay step five should take a sec and a half", only(s5={"dur": 1.5})),
    ("d8", "d", False, STUDY, "um the fourth step should be at the the center of the tray", only(s4={"ip": "center"})),
    ("d11", "d", False, STUDY, "make step for two seconds", ASK),
    ("d9", "d", True, POUR, "make step two like a second longer yeah", only(s2={"dur": 3.0})),
    ("d10", "d", True, VISION, "so delete step too and uh step three", deleted(2, 3)),
]

# batch 2: written after the fixes of batch 1, on the constructions of the topic batch 1 did not try
# (homophones of "pour", "till", counts said in words, "2x", "the 3rd", "step no. 4", typos in task words)
PROBES2: list[tuple[str, str, bool, str, str, Check | str]] = [
    ("e1", "a", False, STUDY, "please the step no. 4 rotation put to zero", only(s4={"angle": 0})),
    ("e2", "a", False, POUR, "the 3rd step tilt must be less, only minus sixty", only(s3={"angle": -60})),
    ("e3", "a", False, VISION, "step two duration make a couple of seconds", only(s2={"dur": 2.0})),
    ("e4", "a", False, STUDY, "make step 1 one and half time more slow", only(s1={"dur": 3.0})),
    ("e5", "a", False, POUR, "the poor is too fast in step two, please more slow", only(s2={"dur": slower})),
    ("e6", "b", False, STUDY, "s2 rot 45->90", only(s2={"angle": 90})),
    ("e7", "b", False, POUR, "stp3 tlt -70", only(s3={"angle": -70})),
    ("e8", "b", False, VISION, "s1 dur=2.5", only(s1={"dur": 2.5})),
    ("e9", "b", False, STUDY, "2x slower on s4", only(s4={"dur": 4.0})),
    ("e10", "b", False, VISION, "del s5 pls", deleted(5)),
    ("e11", "b", False, STUDY, "s9 slower", ASK),
    ("e12", "c", False, POUR, "I think the first tilt should take a couple of seconds longer, it looks a bit hasty",
     only(s2={"dur": 4.0})),
    ("e13", "c", False, STUDY, "could the last one take a dozen seconds? I want to watch it closely",
     only(s5={"dur": 12.0})),
    ("e14", "c", False, VISION, "step three lingers a bit, maybe a second less?", only(s3={"dur": 0.6})),
    ("e15", "c", False, POUR, "oh and step number four, can we give it one and a half times as long",
     only(s4={"dur": 3.75})),
    ("e16", "c", False, STUDY, "honestly the 2nd one could turn forty-five degrees more, it'd look nicer",
     only(s2={"angle": 90})),
    ("e17", "d", False, POUR, "tilt step three till its at minus eighty", only(s3={"angle": -80})),
    ("e18", "d", False, STUDY, "um step too should take too seconds", only(s2={"dur": 2.0})),
    ("e19", "d", False, VISION, "so the sponge on step for should be be touching", only(s4={"vertical": "touching"})),
    ("e20", "d", False, POUR, "make step won um take like three seconds", only(s1={"dur": 3.0})),
    ("e21", "d", False, STUDY, "rotate step five uh to forty five no fifty degrees", only(s5={"angle": 50})),
    ("e22", "d", False, VISION, "and uh step three should take one sec and uh a half", only(s3={"dur": 1.5})),
    ("e23", "d", False, POUR, "the the second tilt should go to minus seventy five", only(s3={"angle": -75})),
    ("e24", "b", False, STUDY, "step four should be at the top rihgt cornr", only(s4={"ip": "top-right corner"})),
    ("e25", "d", False, STUDY, "make step for a bit", ASK),
]

# batch 3: written at the end, after every fix, and measured once (not tuned on)
PROBES3: list[tuple[str, str, bool, str, str, Check | str]] = [
    ("f1", "a", False, VISION, "step three please the sponge not go under, only touch",
     only(s3={"vertical": "touching"})),
    ("f2", "a", False, POUR, "the tilt of step two i want minus fifty, no more", only(s2={"angle": -50})),
    ("f3", "a", False, STUDY, "for the step five you make it two second and half", only(s5={"dur": 2.5})),
    ("f4", "a", False, VISION, "make the first step more long one second", only(s1={"dur": 3.0})),
    ("f5", "b", False, POUR, "s2 tilt -> -55", only(s2={"angle": -55})),
    ("f6", "b", False, STUDY, "s4,s5 fstr", only(s4={"dur": faster}, s5={"dur": faster})),
    ("f7", "b", False, VISION, "stpe 1 -> cntre pls", only(s1={"ip": "center"})),
    ("f8", "b", False, STUDY, "rot s3 +15", only(s3={"angle": -30})),
    ("f9", "c", False, POUR,
     "I feel like the very last move back is a touch rushed, maybe give it an extra half second?",
     only(s4={"dur": 3.0})),
    ("f10", "c", False, STUDY, "would it be awful if step one took, like, a second and a half instead?",
     only(s1={"dur": 1.5})),
    ("f11", "c", False, VISION, "my only gripe: step four floats above the tray, it really ought to be touching it",
     only(s4={"vertical": "touching"})),
    ("f12", "c", False, POUR, "the second tilt goes a bit too far for my taste, maybe stop at seventy or so?",
     only(s3={"angle": -70})),
    ("f13", "d", False, STUDY, "okay um so the the third step uh should take like four seconds", only(s3={"dur": 4.0})),
    ("f14", "d", False, POUR, "tilt step too uh to minus fifty five no sixty", only(s2={"angle": -60})),
    ("f15", "d", False, VISION, "step for should uh be at the centre no the right edge",
     only(s4={"ip": "right-edge mid point"})),
    ("f16", "d", False, STUDY, "so yeah make step five um a bit slower yeah", only(s5={"dur": slower})),
]


def outcome(plan: str, text: str, expect: Check | str) -> tuple[str, str]:
    """(kind, note): kind is right / asked / refused / wrong."""
    start, r = interpret(plan, text)
    if r.question is not None:
        return ("right" if expect == ASK else "asked"), str(r.question)[:160]
    if r.refusal is not None:
        return ("right" if expect == REFUSE else "refused"), str(r.refusal)[:160]
    if isinstance(expect, str):
        return "wrong", "; ".join(r.descriptions)
    try:
        ok = expect(start, r.tree)
    except Exception as e:  # a plan that changed shape
        ok = False
        return "wrong", f"{e!r} {'; '.join(r.descriptions)}"
    return ("right" if ok else "wrong"), "; ".join(r.descriptions)


def main() -> None:
    show_aside = "--aside" in sys.argv
    verbose = "-v" in sys.argv
    table: dict[tuple[str, bool], collections.Counter[str]] = collections.defaultdict(collections.Counter)
    batch = PROBES3 if "--batch3" in sys.argv else PROBES2 if "--batch2" in sys.argv else PROBES
    for pid, voice, aside, plan, text, expect in batch:
        kind, note = outcome(plan, text, expect)
        table[(voice, aside)][kind] += 1
        if verbose and (not aside or show_aside) and kind != "right":
            print(f"{pid:4} {kind:7} {text!r}\n        {note}")
    for aside in (False, True):
        print("set aside" if aside else "probes")
        tot: collections.Counter[str] = collections.Counter()
        for voice in "abcd":
            c = table[(voice, aside)]
            tot += c
            print(f"  ({voice}) right {c['right']} / asked {c['asked']} / refused {c['refused']} / wrong {c['wrong']}")
        print(f"  all right {tot['right']} / asked {tot['asked']} / refused {tot['refused']} / wrong {tot['wrong']}")


if __name__ == "__main__":
    main()
