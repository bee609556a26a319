"""Round 4's held-out half became development data: the general causes behind its wrong answers and
questions, each tested on sentences of our own (never the suite's sentences nor light rewordings).
Expectations come from the start plans' labels, durations and stiffness (replan examples) and from
what the sentence plainly asks, never from the interpreter."""

from __future__ import annotations

import pytest

from interp_cases import POUR, STUDY, VISION, applied, durations, interpret, labels, trajectory
from replan.bt import BehaviorTree


def _ips(tree: BehaviorTree) -> list[str]:
    return [label.ip for label in labels(tree)]


# ----------------------------------------------------------------------------- word-level self-repair


@pytest.mark.parametrize(("plan", "text", "level"), [
    (VISION, "set it firmer, sorry, softer", "low"),
    (POUR, "uh make the arm softer no wait stiffer", "high"),
    (STUDY, "it should be less stiff i mean more stiff", "high"),
])
def test_a_repaired_word_replaces_the_word_of_its_class(plan: str, text: str, level: str) -> None:
    start, out = applied(plan, text)
    assert trajectory(start).stiffness == "medium" and trajectory(out).stiffness == level
    assert labels(out) == labels(start)


@pytest.mark.parametrize(("text", "step", "slower"), [
    ("step 2 quicker oops slower", 2, True),
    ("make step 4 slower wait no faster", 4, False),
    ("can step 1 go faster, i mean slower", 1, True),
])
def test_a_repaired_comparative_of_time_is_read_as_repaired(text: str, step: int, slower: bool) -> None:
    start, out = applied(VISION, text)
    before, after = durations(start), durations(out)
    assert (after[step - 1] > before[step - 1]) is slower and after[step - 1] != before[step - 1]
    assert [d for k, d in enumerate(after) if k != step - 1] == [d for k, d in enumerate(before) if k != step - 1]


def test_a_repaired_side_of_a_place_is_the_place_said_last() -> None:
    start, out = applied(STUDY, "send step 4 to the top edge no wait the bottom edge")
    assert _ips(out)[3] == "bottom-edge mid point" and _ips(out)[:3] == _ips(start)[:3]


# ----------------------------------------------------------------------------- "not supposed to be that stiff"


@pytest.mark.parametrize(("plan", "text", "level"), [
    (VISION, "the arm isn't meant to be this stiff", "low"),
    (POUR, "it was never intended to be so soft", "high"),
    (STUDY, "the robot is not expected to be that rigid", "low"),
])
def test_a_negated_be_supposed_to_is_a_negated_should(plan: str, text: str, level: str) -> None:
    start, out = applied(plan, text)
    assert trajectory(start).stiffness == "medium" and trajectory(out).stiffness == level


@pytest.mark.parametrize(("text", "steps", "slower"), [
    ("it is not supposed to be this slow", (1, 2, 3, 4, 5), False),
    ("steps 2 and 5 are not meant to be that fast", (2, 5), True),
    ("step 4 was not designed to be this quick", (4,), True),
])
def test_a_negated_speed_said_with_this_or_that_is_the_other_way(text: str, steps: tuple[int, ...],
                                                                  slower: bool) -> None:
    start, out = applied(VISION, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a == b) if k not in steps else ((a > b) is slower and a != b)


def test_be_supposed_to_without_a_negation_is_a_wish() -> None:
    start, out = applied(STUDY, "step 3 was supposed to touch the tray")
    assert labels(out)[2].vertical == "touching" and labels(out)[:2] == labels(start)[:2]


# ----------------------------------------------------------------------------- "never visits X"


@pytest.mark.parametrize(("text", "gone"), [
    ("the robot should never go to the left edge", "left-edge mid point"),
    ("i would rather you did not visit the right edge", "right-edge mid point"),
    ("can you stop heading to the top right corner", "top-right corner"),
    ("it must not pass by the top left corner", "top-left corner"),
])
def test_a_negated_verb_of_going_to_a_place_removes_its_steps(text: str, gone: str) -> None:
    start, out = applied(STUDY, text)
    assert gone in _ips(start) and gone not in _ips(out)
    assert _ips(out) == [ip for ip in _ips(start) if ip != gone]


@pytest.mark.parametrize(("text", "step"), [("never go below the tray at step 3", 3),
                                            ("step 5 should not go under the tray", 5)])
def test_a_negated_going_to_a_height_is_no_deletion(text: str, step: int) -> None:
    start, out = applied(VISION, text)
    assert _ips(out) == _ips(start)
    assert labels(start)[step - 1].vertical == "below" and labels(out)[step - 1].vertical != "below"


def test_a_negated_going_at_a_speed_is_no_deletion() -> None:
    start, out = applied(VISION, "please do not go so fast")
    assert len(labels(out)) == len(labels(start)) and sum(durations(out)) > sum(durations(start))


# ----------------------------------------------------------------------------- "an extra N ms"


@pytest.mark.parametrize(("text", "step", "delta"), [
    ("step 4 needs an extra 400 ms", 4, 0.4),
    ("step 2 could do with another 0.3 seconds", 2, 0.3),
    ("step 1 wants 2 extra seconds", 1, 2.0),
    ("an additional second for step 5 please", 5, 1.0),
])
def test_an_extra_time_is_an_increment(text: str, step: int, delta: float) -> None:
    start, out = applied(VISION, text)
    want = list(durations(start))
    want[step - 1] = round(want[step - 1] + delta, 3)
    assert durations(out) == want


def test_another_time_said_of_the_pour_never_sets_every_step_to_it() -> None:
    start, r = interpret(POUR, "pour for another 0.5 s")
    assert r.question is not None or (r.edits and min(durations(r.tree)) >= min(durations(start)))


# ----------------------------------------------------------------------------- "-=" and "+="


@pytest.mark.parametrize(("plan", "text", "step", "angle"), [
    (STUDY, "turn of TP3 -= 15", 3, -60),   # -45 - 15
    (STUDY, "step 4 rotation += 20 deg", 4, 65),   # 45 + 20
    (POUR, "tp2 tilt += 15°", 2, -30),   # -45 + 15
])
def test_a_compound_assignment_changes_the_signed_angle(plan: str, text: str, step: int, angle: int) -> None:
    start, out = applied(plan, text)
    assert labels(out)[step - 1].angle_deg == angle
    assert [x for k, x in enumerate(labels(out)) if k != step - 1] == \
        [x for k, x in enumerate(labels(start)) if k != step - 1]


@pytest.mark.parametrize(("text", "step", "delta"), [
    ("time of step 2 += 0.4", 2, 0.4),
    ("waypoint 5 duration -= 0.8 s", 5, -0.8),
    ("step 1: seconds += 1", 1, 1.0),
])
def test_a_compound_assignment_of_a_time_is_an_increment(text: str, step: int, delta: float) -> None:
    start, out = applied(VISION, text)
    want = list(durations(start))
    want[step - 1] = round(want[step - 1] + delta, 3)
    assert durations(out) == want


def test_a_compound_assignment_without_an_attribute_is_asked() -> None:
    _start, r = interpret(VISION, "step 2 += 3")
    assert r.question is not None and not r.edits


# ----------------------------------------------------------------------------- "step 2 on the X" is a place


@pytest.mark.parametrize(("plan", "text", "step", "ip"), [
    (VISION, "place step 4 on the top right corner please", 4, "top-right corner"),
    (STUDY, "so put step 1 on the center instead of the top left one", 1, "center"),
    (VISION, "could you set step 3 on the bottom edge instead of the middle one", 3, "bottom-edge mid point"),
])
def test_a_step_put_on_a_place_changes_that_step_only(plan: str, text: str, step: int, ip: str) -> None:
    start, out = applied(plan, text)
    want = _ips(start)
    want[step - 1] = ip
    assert _ips(out) == want


def test_on_after_a_step_number_without_a_place_is_still_onwards() -> None:
    start, out = applied(VISION, "from step 4 on everything should go slower")
    before, after = durations(start), durations(out)
    assert after[:3] == before[:3] and all(a > b for a, b in zip(after[3:], before[3:], strict=True))


@pytest.mark.parametrize(("text", "step", "ip"), [
    ("set step 2 to the bottom edge, not the top left one", 2, "bottom-edge mid point"),
    ("step 5 should be at the center rather than the right edge one", 5, "center"),
    ("send step 3 to the bottom right corner in place of the top right one", 3, "bottom-right corner"),
])
def test_a_point_described_in_the_rejected_complement_is_no_second_step(text: str, step: int, ip: str) -> None:
    start, out = applied(STUDY, text)
    want = _ips(start)
    want[step - 1] = ip
    assert _ips(out) == want


# ----------------------------------------------------------------------------- bare step numbers


@pytest.mark.parametrize(("plan", "text", "moved"), [
    (VISION, "2 to the top right corner, 3 to the bottom edge", {2: "top-right corner", 3: "bottom-edge mid point"}),
    (STUDY, "1 goes to the center and 5 goes to the bottom left corner",
     {1: "center", 5: "bottom-left corner"}),
    (VISION, "4 -> top left corner; 1 -> left edge", {4: "top-left corner", 1: "left-edge mid point"}),
])
def test_a_bare_number_sent_to_a_place_is_a_step(plan: str, text: str, moved: dict[int, str]) -> None:
    start, out = applied(plan, text)
    want = _ips(start)
    for k, ip in moved.items():
        want[k - 1] = ip
    assert _ips(out) == want


@pytest.mark.parametrize(("text", "steps"), [("3 to 5 should be slower", (3, 4, 5)),
                                             ("1 - 2 need to be slower", (1, 2))])
def test_a_bare_range_as_the_subject_is_those_steps(text: str, steps: tuple[int, ...]) -> None:
    start, out = applied(VISION, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a > b) if k in steps else (a == b)


def test_a_bare_number_past_the_plan_changes_no_step_of_it() -> None:
    start, r = interpret(VISION, "8 to the center")
    assert labels(r.tree)[:5] == labels(start)


# ----------------------------------------------------------------------------- "the first step ... the last"


@pytest.mark.parametrize(("plan", "text", "faster", "slower"), [
    (VISION, "slow down the second step and speed up the last", 5, 2),
    (STUDY, "the first step should be slower, the fourth quicker", 4, 1),
    (POUR, "make step 1 a bit faster but the third slower", 1, 3),
])
def test_an_ordinal_without_its_noun_after_a_step_is_a_step(plan: str, text: str, faster: int,
                                                            slower: int) -> None:
    start, out = applied(plan, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a < b) if k == faster else (a > b) if k == slower else (a == b)


# ----------------------------------------------------------------------------- "and give ..." / "the big tilt"


def _pour_poses(tree: BehaviorTree) -> list[tuple[float, float]]:
    return [(w.target.angle_deg, round(w.duration_s, 3)) for w in trajectory(tree).waypoints]  # type: ignore[union-attr]


@pytest.mark.parametrize(("plan", "text", "want"), [
    (VISION, "remove step 1 and give step 4 2.5 seconds", [2.2, 1.6, 2.5, 1.8]),
    (STUDY, "skip step 5 and hold step 2 for 3 s", [2.0, 3.0, 2.0, 2.0]),
    (VISION, "drop step 2 and give step 1 1.5 s", [1.5, 1.6, 1.6, 1.8]),
])
def test_a_verb_of_giving_time_after_and_starts_its_own_clause(plan: str, text: str, want: list[float]) -> None:
    _start, out = applied(plan, text)
    assert durations(out) == want


@pytest.mark.parametrize(("text", "want"), [
    ("give the deep tilt 2.8 seconds", [(0, 2.5), (-45, 2.0), (-90, 2.8), (0, 2.5)]),
    ("the shallow tilt should take 1.2 s", [(0, 2.5), (-45, 1.2), (-90, 2.0), (0, 2.5)]),
    ("remove the small tilt and give the big tilt 3 s", [(0, 2.5), (-90, 3.0), (0, 2.5)]),
])
def test_a_tilt_described_by_its_size_is_the_extreme_one(text: str, want: list[tuple[float, float]]) -> None:
    _start, out = applied(POUR, text)
    assert _pour_poses(out) == want


# ----------------------------------------------------------------------------- "take a picture"


@pytest.mark.parametrize(("plan", "text", "named"), [
    (VISION, "take a photo of the tray when it is clean", "photo"),
    (POUR, "please make a beep once the glass is full", "beep"),
    (STUDY, "then make a sketch of the sponge", "sketch"),
])
def test_an_activity_said_with_a_light_verb_is_refused(plan: str, text: str, named: str) -> None:
    start, r = interpret(plan, text)
    assert r.refusal is not None and named in r.refusal.out_of_scope and not r.edits
    assert r.tree == start


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "take a bit more time at step 2"),
    (VISION, "make a copy of step 2 at the end"),
    (POUR, "take a little more time over the pour"),
])
def test_a_light_verb_with_an_event_of_the_motion_is_no_refusal(plan: str, text: str) -> None:
    start, out = applied(plan, text)
    assert out != start


def test_a_pause_said_with_a_light_verb_is_not_refused() -> None:
    _start, r = interpret(VISION, "take a break after step 2")
    assert r.refusal is None


# ----------------------------------------------------------------------------- the stream is too fast


@pytest.mark.parametrize("text", [
    "the stream is much too strong",
    "ugh the water sloshes out",
    "the jug is pouring a bit too quickly",
])
def test_a_complaint_about_the_stream_slows_the_move_into_the_deepest_tilt(text: str) -> None:
    start, out = applied(POUR, text)
    before, after = durations(start), durations(out)
    deepest = max(range(4), key=lambda i: abs(labels(start)[i].angle_deg))
    assert deepest == 2 and after[deepest] > before[deepest]
    assert [d for k, d in enumerate(after) if k != deepest] == [d for k, d in enumerate(before) if k != deepest]
    assert labels(out) == labels(start)


def test_an_imperative_to_pour_slower_still_slows_the_whole_pour() -> None:
    start, out = applied(POUR, "pour more slowly please")
    assert all(a > b for a, b in zip(durations(out), durations(start), strict=True))


# ----------------------------------------------------------------------------- "in too much of a hurry"


@pytest.mark.parametrize(("plan", "text", "step"), [
    (POUR, "the way back is done in such a rush", 4),
    (VISION, "step 2 moves in too much of a hurry", 2),
    (STUDY, "step 5 happens in way too much of a rush", 5),
])
def test_haste_complained_of_is_too_fast(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a > b) if k == step else (a == b)


def test_a_wish_to_hurry_is_still_faster() -> None:
    start, out = applied(VISION, "hurry up step 3")
    assert durations(out)[2] < durations(start)[2]


# ----------------------------------------------------------------------------- "no rush, but ..."


@pytest.mark.parametrize(("plan", "text", "step"), [
    (VISION, "no hurry, but could step 4 be a little slower", 4),
    (STUDY, "there is no rush at all, just make step 1 faster", 1),
    (POUR, "whenever you can, but the second step should be slower", 2),
])
def test_a_hedge_about_the_asking_is_no_speed(plan: str, text: str, step: int) -> None:
    start, out = applied(plan, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a != b) if k == step else (a == b)


def test_no_hurry_said_alone_is_still_slower() -> None:
    start, out = applied(VISION, "there is no hurry, take your time")
    assert all(a > b for a, b in zip(durations(out), durations(start), strict=True))


# ----------------------------------------------------------------------------- "digging into the tray in the middle"


@pytest.mark.parametrize(("text", "step"), [
    ("it hits the tray in the middle of the tray", 3),
    ("ugh the sponge bumps into the tray at the top edge", 5),
    ("it crashes down into the tray around the centre", 3),
])
def test_a_complaint_said_with_where_it_happens_names_the_step_there(text: str, step: int) -> None:
    start, out = applied(VISION, text)
    before, after = labels(start), labels(out)
    assert before[step - 1].vertical == "below" and after[step - 1].vertical != "below"
    assert [x for k, x in enumerate(after) if k != step - 1] == [x for k, x in enumerate(before) if k != step - 1]


def test_a_speed_complaint_said_with_where_it_happens_names_the_step_there() -> None:
    start, out = applied(VISION, "it is way too jerky around the bottom left corner")
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a > b) if k == 2 else (a == b)


# ----------------------------------------------------------------------------- "keeps going to X but the mess is at Y"


@pytest.mark.parametrize(("plan", "text", "old", "new"), [
    (STUDY, "it always wipes the left edge, but the dirt is on the bottom edge", "left-edge mid point",
     "bottom-edge mid point"),
    (STUDY, "you keep going over the top right corner while the crumbs are near the center", "top-right corner",
     "center"),
    (VISION, "it only cleans the right edge but the stains are on the top left corner.", "right-edge mid point",
     "top-left corner"),
])
def test_a_place_visited_contrasted_with_where_the_dirt_is_is_replaced(plan: str, text: str, old: str,
                                                                       new: str) -> None:
    start, out = applied(plan, text)
    want = [new if ip == old else ip for ip in _ips(start)]
    assert _ips(start).count(old) == 1 and _ips(out) == want


# ----------------------------------------------------------------------------- "the whole wipe done in 8 s"


@pytest.mark.parametrize(("plan", "text", "total"), [
    (STUDY, "the entire cleaning job should be finished in 12 seconds", 12.0),  # 9.5 s now
    (POUR, "I would like the full pour done within 7 s", 7.0),  # 9 s now
    (VISION, "get it all done in 6 seconds tops", 6.0),  # 9.2 s now
])
def test_a_time_for_the_whole_task_is_its_total(plan: str, text: str, total: float) -> None:
    start, out = applied(plan, text)
    assert abs(sum(durations(out)) - total) < 0.02
    assert labels(out) == labels(start)


def test_a_time_for_a_named_step_stays_that_step_s() -> None:
    start, out = applied(VISION, "do step 4 in 3 seconds")
    assert durations(out) == [*durations(start)[:3], 3.0, durations(start)[4]]


def test_a_bare_number_after_between_n_and_is_no_step() -> None:
    start, out = applied(POUR, "put a new step between 1 and 2 at the left rim")
    assert len(labels(out)) == len(labels(start)) + 1 and labels(out)[1].ip == "left rim"
    assert labels(out)[2:] == labels(start)[1:]


# ----------------------------------------------------------------------------- "the step where it goes under X"


@pytest.mark.parametrize(("text", "step"), [
    ("the step where it goes to the left edge should be slower", 4),
    ("the pose where the sponge hovers over the right edge needs more time", 1),
    ("um the one that visits the bottom left corner, yeah that one, slow it down", 2),
])
def test_a_step_described_by_a_relative_clause_is_the_step_at_its_point(text: str, step: int) -> None:
    start, out = applied(VISION, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a > b) if k == step else (a == b)
    assert labels(out) == labels(start)


def test_a_relative_clause_naming_a_point_no_step_visits_is_asked() -> None:
    start, r = interpret(VISION, "the step where it goes to the bottom right corner should be slower")
    assert r.question is not None and not r.edits and r.tree == start


# ----------------------------------------------------------------------------- "before heading to the left edge"


@pytest.mark.parametrize(("text", "ip", "at"), [
    ("add the top left corner before it goes to the center", "top-left corner", 3),
    ("insert a stop at the bottom edge after going to the left edge", "bottom-edge mid point", 5),
    ("go to the top right corner after visiting the center", "top-right corner", 4),
])
def test_going_on_to_a_visited_point_is_a_position(text: str, ip: str, at: int) -> None:
    start, out = applied(VISION, text)
    want = _ips(start)
    want.insert(at - 1, ip)
    assert _ips(out) == want


# ----------------------------------------------------------------------------- "drop that right edge step"


@pytest.mark.parametrize(("plan", "text", "gone"), [
    (VISION, "we do not need that left edge step, drop it", 4),
    (VISION, "drop the top edge step please", 5),
    (STUDY, "leave out that right edge one", 5),
])
def test_a_step_named_by_its_place_and_dropped_is_deleted_not_placed(plan: str, text: str, gone: int) -> None:
    start, out = applied(plan, text)
    assert labels(out) == [x for k, x in enumerate(labels(start), 1) if k != gone]


def test_dropping_the_held_object_is_still_placing() -> None:
    _start, r = interpret(VISION, "drop the sponge")
    assert r.refusal is not None and not r.edits


@pytest.mark.parametrize("text", ["nah, not like that", "nope, the other way", "meh, do it differently"])
def test_a_vague_answer_opened_by_a_particle_is_asked_not_refused(text: str) -> None:
    _start, r = interpret(VISION, text)
    assert r.question is not None and r.refusal is None and not r.edits


@pytest.mark.parametrize(("text", "named"), [("brush the dirt into the bin", "bin"),
                                             ("sweep the mess off the tray into a bucket", "bucket")])
def test_sweeping_the_dirt_into_a_container_the_plan_lacks_is_refused(text: str, named: str) -> None:
    _start, r = interpret(VISION, text)
    assert r.refusal is not None and named in r.refusal.out_of_scope and not r.edits


# ----------------------------------------------------------------------------- floppy, snappier, every single, nd


@pytest.mark.parametrize(("plan", "text"), [
    (VISION, "the arm feels kind of flimsy"),
    (POUR, "it is a bit limp when it holds the jug"),
    (STUDY, "way too mushy, firm it up"),
])
def test_an_arm_that_gives_too_much_is_too_soft(plan: str, text: str) -> None:
    start, out = applied(plan, text)
    assert trajectory(out).stiffness == "high" and labels(out) == labels(start)


@pytest.mark.parametrize(("text", "step"), [("could step 2 be snappier", 2), ("make the last step zippier", 5),
                                            ("step 3 should be brisker", 3)])
def test_a_comparative_of_a_quick_manner_is_faster(text: str, step: int) -> None:
    start, out = applied(VISION, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a < b) if k == step else (a == b)


@pytest.mark.parametrize(("text", "seconds"), [("each and every step should take 2.5 s", 2.5),
                                               ("give every last step 1.5 seconds", 1.5),
                                               ("set every single step to 4 s", 4.0)])
def test_every_single_step_is_every_step(text: str, seconds: float) -> None:
    _start, out = applied(STUDY, text)
    assert durations(out) == [seconds] * 5


@pytest.mark.parametrize(("text", "a", "b"), [("swap steps 1 nd 3", 1, 3), ("switch step 2 n step 5", 2, 5),
                                              ("exchange 3 nd 4", 3, 4)])
def test_a_typed_and_shorthand_is_and(text: str, a: int, b: int) -> None:
    start, out = applied(STUDY, text)
    want = list(labels(start))
    want[a - 1], want[b - 1] = want[b - 1], want[a - 1]
    assert labels(out) == want


@pytest.mark.parametrize(("text", "a", "b"), [("swap 1 and 2", 1, 2), ("switch 2 with 5", 2, 5)])
def test_bare_numbers_as_the_objects_of_a_verb_of_steps_are_steps(text: str, a: int, b: int) -> None:
    start, out = applied(VISION, text)
    want = list(labels(start))
    want[a - 1], want[b - 1] = want[b - 1], want[a - 1]
    assert labels(out) == want


def test_a_bare_number_deleted_is_that_step() -> None:
    start, out = applied(VISION, "ok delete 3")
    assert labels(out) == [x for k, x in enumerate(labels(start), 1) if k != 3]


# ----------------------------------------------------------------------------- "both tilting steps"


@pytest.mark.parametrize("text", ["both tilted poses should be a little slower", "slow down the two pouring steps",
                                  "the 2 tilting moves need more time"])
def test_the_counted_tilting_steps_are_the_plan_s_tilts(text: str) -> None:
    start, out = applied(POUR, text)
    before, after = durations(start), durations(out)
    assert after[1] > before[1] and after[2] > before[2] and after[0] == before[0] and after[3] == before[3]


def test_a_count_that_is_not_the_plan_s_tilts_is_not_read_as_them() -> None:
    start, r = interpret(POUR, "the three tilted poses should be slower")
    assert r.question is not None and not r.edits and r.tree == start


# ----------------------------------------------------------------------------- "the right rim no the center"


@pytest.mark.parametrize(("plan", "text", "step", "ip"), [
    (VISION, "send step 4 to the top left corner no the bottom right corner", 4, "bottom-right corner"),
    (STUDY, "put step 2 at the center no the bottom edge", 2, "bottom-edge mid point"),
    (VISION, "move step 1 over the left edge no the top edge please", 1, "top-edge mid point"),
])
def test_a_noun_phrase_repaired_after_a_bare_no_is_the_one_said_last(plan: str, text: str, step: int,
                                                                      ip: str) -> None:
    start, out = applied(plan, text)
    want = _ips(start)
    want[step - 1] = ip
    assert _ips(out) == want


# ----------------------------------------------------------------------------- "duration 2.5", "run 3 s"


@pytest.mark.parametrize(("text", "step", "seconds"), [
    ("step 2: duration 1.2", 2, 1.2),
    ("tp4 time = 3", 4, 3.0),
    ("make the last step last 2.4 s", 5, 2.4),
    ("let step 1 run for 1.5 seconds", 1, 1.5),
])
def test_a_bare_time_after_a_word_of_time_or_a_time_run_is_a_duration(text: str, step: int, seconds: float) -> None:
    start, out = applied(VISION, text)
    want = list(durations(start))
    want[step - 1] = seconds
    assert durations(out) == want and len(out.root.children) == len(start.root.children)


# ----------------------------------------------------------------------------- order and deletion words


@pytest.mark.parametrize("text", ["please do everything backwards", "reverse the order of the steps",
                                  "could you go through the points in the opposite order"])
def test_the_order_said_reversed_reverses_the_steps(text: str) -> None:
    start, out = applied(VISION, text)
    assert labels(out) == list(reversed(labels(start)))
    assert durations(out) == list(reversed(durations(start)))  # each step keeps its own time


@pytest.mark.parametrize(("text", "kept"), [("keep only the first 2 steps", 2), ("i just want the first 4", 4),
                                            ("we only need the first 3 poses, lose the rest", 3)])
def test_a_wish_to_keep_the_first_steps_deletes_the_rest(text: str, kept: int) -> None:
    start, out = applied(VISION, text)
    assert labels(out) == labels(start)[:kept]


def test_lose_is_a_verb_of_deleting() -> None:
    start, out = applied(STUDY, "lose step 2 and step 4")
    assert labels(out) == [x for k, x in enumerate(labels(start), 1) if k not in (2, 4)]


# ----------------------------------------------------------------------------- "the same as the first"


@pytest.mark.parametrize(("text", "step", "like"), [
    ("step 4 should take the same time as the second", 4, 2),
    ("give the fifth step the same duration as the third", 5, 3),
])
def test_an_ordinal_after_the_same_as_is_a_step(text: str, step: int, like: int) -> None:
    start, out = applied(VISION, text)
    want = list(durations(start))
    want[step - 1] = want[like - 1]
    assert durations(out) == want


@pytest.mark.parametrize(("text", "step", "like"), [
    ("have step 3 rotate just like step 2", 3, 2),
    ("the first step should be turned the same as step 5 is", 1, 5),
])
def test_a_verb_of_turning_the_same_as_a_step_copies_its_angle(text: str, step: int, like: int) -> None:
    start, out = applied(STUDY, text)
    want = [label.angle_deg for label in labels(start)]
    want[step - 1] = want[like - 1]
    assert [label.angle_deg for label in labels(out)] == want and _ips(out) == _ips(start)


# ----------------------------------------------------------------------------- negated wishes, "tilt 2", "measly"


@pytest.mark.parametrize("text", ["we do not want it to turn at all", "i would rather not have it rotate",
                                  "i never want the sponge to twist"])
def test_a_negated_wish_of_rotation_is_no_rotation(text: str) -> None:
    start, out = applied(STUDY, text)
    assert all(label.angle_deg == 0 for label in labels(out)) and _ips(out) == _ips(start)


@pytest.mark.parametrize(("text", "step", "slower"), [
    ("do not speed it up, make step 2 slower instead", 2, True),
    ("no need to rush things up, just give step 4 more time", 4, True),
])
def test_a_negated_speed_wish_before_the_wish_itself_says_nothing(text: str, step: int, slower: bool) -> None:
    start, out = applied(VISION, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert ((a > b) is slower and a != b) if k == step else (a == b)


@pytest.mark.parametrize("text", ["such a measly trickle of water", "that was a paltry amount"])
def test_a_complaint_of_a_small_amount_pours_more(text: str) -> None:
    start, r = interpret(POUR, text)
    assert r.edits and r.question is None
    start_tilt = max(abs(label.angle_deg) for label in labels(start))
    out_tilt = max(abs(label.angle_deg) for label in labels(r.tree))
    assert out_tilt >= start_tilt and sum(durations(r.tree)) > sum(durations(start))


@pytest.mark.parametrize(("text", "step", "angle"), [("tilt 3 should be -70", 3, -70), ("tilt 2 is -30 now", 2, -30)])
def test_a_tilt_counted_by_its_step_number_is_that_step(text: str, step: int, angle: int) -> None:
    start, out = applied(POUR, text)
    want = [label.angle_deg for label in labels(start)]
    want[step - 1] = angle
    assert [label.angle_deg for label in labels(out)] == want


# ----------------------------------------------------------------------------- "the step between X and Y"


@pytest.mark.parametrize(("text", "steps"), [
    ("make the step between the right edge and the center slower", (2,)),
    ("the steps between the right edge and the top edge should be slower", (2, 3, 4)),
    ("uh the pose in between the bottom left corner and the left edge, slow it down", (3,)),
])
def test_the_steps_between_two_visited_points_are_those_steps(text: str, steps: tuple[int, ...]) -> None:
    start, out = applied(VISION, text)
    for k, (b, a) in enumerate(zip(durations(start), durations(out), strict=True), 1):
        assert (a > b) if k in steps else (a == b)


# ----------------------------------------------------------------------------- "the last 2 steps 2 more times"


@pytest.mark.parametrize(("text", "block", "copies"), [
    ("do the first 2 steps 1 more time at the end", [1, 2], 1),
    ("repeat the last 3 steps 2 more times", [3, 4, 5], 2),
    ("the last 2 steps one more time please", [4, 5], 1),
])
def test_a_count_after_a_counted_step_noun_is_runs_not_a_step(text: str, block: list[int], copies: int) -> None:
    start, out = applied(VISION, text)
    tail = [labels(start)[k - 1] for k in block] * copies
    assert labels(out) == labels(start) + tail


@pytest.mark.parametrize(("text", "seconds"), [("make the last one run for 2 seconds", 2.0),
                                               ("let the final one run 3.5 s", 3.5)])
def test_one_run_for_a_time_is_a_duration_not_a_count(text: str, seconds: float) -> None:
    start, out = applied(POUR, text)
    assert durations(out) == [*durations(start)[:3], seconds]
    assert len(out.root.children) == len(start.root.children)


def test_a_count_of_runs_is_still_a_repetition() -> None:
    start, out = applied(POUR, "do 3 runs")
    assert len(out.root.children) == len(start.root.children) and out != start
    assert labels(out) == labels(start)


def test_a_tiny_bit_more_is_a_degree_not_a_complaint_of_too_little() -> None:
    from replan.refine.interpreter.text import normalize

    assert "too little" not in normalize("just a tiny bit more")
    assert "too little" in normalize("such a measly trickle of water")
