"""The effect check (refine/effects.py): a candidate whose effect contradicts the request's plain
words becomes a question, for every backend.

The check is tested independently of the interpreter with a fake backend that returns a chosen
candidate (right or contradicting), and with the real interpreter on sentences of this file's own.
The ground truth is the plan each fake candidate is built to be, never the check's own reading."""

from __future__ import annotations

from collections.abc import Callable
from collections.abc import Sequence as Seq
from dataclasses import replace

import pytest

from replan.bt import BehaviorTree, ExecTrajectory, Repeat, SemanticLabel, Waypoint
from replan.catalog import Catalog
from replan.examples import example
from replan.refine.backend import InterpreterAdapter, OutcomeKind, Proposal
from replan.refine.check import ANYWAY, Prediction
from replan.refine.effects import EffectKind, Way, asked, contradictions
from replan.refine.refiner import Refiner

CATALOG = Catalog.builtin()
CLEAN = example("cleaning-vision", CATALOG)
POUR = example("pouring-correct", CATALOG)

Edit = Callable[[BehaviorTree], BehaviorTree]


def _traj(tree: BehaviorTree) -> tuple[tuple[int, ...], ExecTrajectory]:
    (path, node), = tree.trajectories()
    return path, node


def durations(scale: Callable[[int, float], float]) -> Edit:
    """A candidate whose step k (1-based) takes ``scale(k, old)`` seconds."""
    def edit(tree: BehaviorTree) -> BehaviorTree:
        path, node = _traj(tree)
        wps = tuple(Waypoint(w.target, round(scale(k, w.duration_s), 3)) for k, w in enumerate(node.waypoints, 1))
        return tree.replace_at(path, node.with_waypoints(wps))
    return edit


def label(step: int, **change: object) -> Edit:
    def edit(tree: BehaviorTree) -> BehaviorTree:
        path, node = _traj(tree)
        wps = list(node.waypoints)
        lab = wps[step - 1].target
        assert isinstance(lab, SemanticLabel)
        wps[step - 1] = Waypoint(replace(lab, **change), wps[step - 1].duration_s)  # type: ignore[arg-type]
        return tree.replace_at(path, node.with_waypoints(tuple(wps)))
    return edit


def copy_step(step: int, at: int | None = None) -> Edit:
    def edit(tree: BehaviorTree) -> BehaviorTree:
        path, node = _traj(tree)
        wps = list(node.waypoints)
        wps.insert(len(wps) if at is None else at - 1, wps[step - 1])
        return tree.replace_at(path, node.with_waypoints(tuple(wps)))
    return edit


def drop_step(step: int) -> Edit:
    def edit(tree: BehaviorTree) -> BehaviorTree:
        path, node = _traj(tree)
        wps = list(node.waypoints)
        del wps[step - 1]
        return tree.replace_at(path, node.with_waypoints(tuple(wps)))
    return edit


def stiffness(level: str) -> Edit:
    def edit(tree: BehaviorTree) -> BehaviorTree:
        path, node = _traj(tree)
        return tree.replace_at(path, replace(node, stiffness=level))
    return edit


def repeat(cycles: int) -> Edit:
    def edit(tree: BehaviorTree) -> BehaviorTree:
        path, node = _traj(tree)
        return tree.replace_at(path, Repeat(children=(node,), num_cycles=cycles))
    return edit


def both(*edits: Edit) -> Edit:
    def edit(tree: BehaviorTree) -> BehaviorTree:
        for e in edits:
            tree = e(tree)
        return tree
    return edit


class FixedBackend:
    """A backend that proposes ``edit(sem)`` whatever the request says (an LLM that misread it)."""

    name = "fixed"

    def __init__(self, edit: Edit) -> None:
        self.edit = edit
        self.seen: list[str] = []

    def refine(self, sem: BehaviorTree, request: str, catalog: Catalog, history: Seq[str] = ()) -> Proposal:
        self.seen.append(request)
        return Proposal(self.edit(sem), messages=("did what it did",))


class PouredByTime:
    """A plan check whose twin pours 10 ml for every second the plan takes (a stand-in for the
    MuJoCo twin: more time, more water), into a 300 ml glass; the start plan takes 9 s (90 ml)."""

    def predict(self, exe: BehaviorTree) -> Prediction | None:
        total = sum(w.duration_s for _, t in exe.trajectories() for w in t.waypoints)
        return Prediction(min(300.0, 10.0 * total), max(0.0, 10.0 * total - 300.0), 300.0, "glass")


def run(start, edit: Edit, text: str, check: object | None = None):  # type: ignore[no-untyped-def]
    backend = FixedBackend(edit)
    refiner = Refiner(backend, CATALOG, vision_exe=start.exe, vision_sem=start.sem, check=check)  # type: ignore[arg-type]
    return refiner, backend, refiner.refine(start.sem, text)


# ---------------------------------------------------------------------------------------------
# the signature, from the words alone

@pytest.mark.parametrize(("text", "way"), [
    ("could you ease off the speed, it feels rushed", Way.UP),
    ("give it a little more time on the way down", Way.UP),
    ("no hurry at all, take your time", Way.UP),
    ("this drags, speed it up please", Way.DOWN),
    ("a good deal quicker, if you can", Way.DOWN),
])
def test_a_time_direction_is_read_from_the_speed_words(text: str, way: Way) -> None:
    assert asked(text).time is way


@pytest.mark.parametrize("text", [
    "please do not make it any faster",   # a negation: says nothing
    "step 1 slower and step 3 quicker",  # both ways: says nothing
    "it is quick enough",                 # a description, neither a wish nor a complaint for sure
    "not so slow",
])
def test_no_time_direction_where_the_words_cannot_tell(text: str) -> None:
    assert asked(text).time is None


@pytest.mark.parametrize(("text", "way", "slight", "percent"), [
    ("just a smidge more water", Way.UP, True, None),
    ("pour about 30 percent less", Way.DOWN, False, 0.3),
    ("that is too much", Way.DOWN, False, None),
    ("leave a bit less room at the top", Way.UP, True, None),  # less room is more water
])
def test_an_amount_direction_and_its_size(text: str, way: Way, slight: bool, percent: float | None) -> None:
    a = asked(text)
    assert (a.amount, a.slight, a.percent) == (way, slight, percent)


@pytest.mark.parametrize(("text", "fill"), [
    ("make the glass half full", 0.5),
    ("fill it three quarters of the way", 0.75),
    ("fill it up to the brim", 1.0),
    ("carry on till there is no space left in the glass", 1.0),
    ("the glass is only half full", None),     # a description of the glass, not a wish
    ("there is no room left in it now", None),
])
def test_a_fill_level(text: str, fill: float | None) -> None:
    assert asked(text).fill == fill


@pytest.mark.parametrize(("text", "keeps"), [
    ("please do not add anything, just go slower", True),
    ("keep it softer", True),
    ("without removing any step, make it quicker", True),
    ("slower, and add a stop at the center", False),
    ("the corners never get wiped", False),
    ("pour more slowly", False),   # pouring may add a hold
])
def test_whether_the_words_keep_the_steps(text: str, keeps: bool) -> None:
    assert asked(text).keeps_steps is keeps


@pytest.mark.parametrize(("text", "cycles"), [
    ("repeat steps 2 and 3 five times", (5, 6)),
    ("run the loop 3 cycles", (3, 4)),
    ("do it 2 more times", (3,)),
    ("make it 3 times faster", ()),      # a ratio, not a count
    ("never repeat it 4 times", ()),
])
def test_a_said_count_of_repetitions(text: str, cycles: tuple[int, ...]) -> None:
    assert asked(text).cycles == cycles


@pytest.mark.parametrize(("text", "steps"), [
    ("3 seconds for each of steps 2 and 4", (2, 4)),
    ("make tp2 through tp4 touch", (2, 3, 4)),
    ("set the third step to 1 s", (3,)),
    ("from step 2 onwards, touch", ()),    # a range to the end: no bound
    ("step 2 slower and the next one faster", ()),
    ("make each step 20% longer", ()),
])
def test_steps_named_by_number_alone(text: str, steps: tuple[int, ...]) -> None:
    assert asked(text).steps == steps


@pytest.mark.parametrize(("text", "angles"), [
    ("tip it to minus 70", (-70.0,)),
    ("the second tilt should be -100 degrees", (-100.0,)),
    ("rotate it by 30 degrees", ()),          # a change, not a value
    ("not -60 deg, that is too far", ()),
])
def test_an_angle_said_as_a_value(text: str, angles: tuple[float, ...]) -> None:
    assert asked(text).angles == angles


# ---------------------------------------------------------------------------------------------
# a contradicting candidate from any backend is asked about; the plan survives

CONTRADICTING = [
    ("cleaning", durations(lambda k, d: d / 2), "could you take a little more time", EffectKind.TIME),
    ("cleaning", durations(lambda k, d: d * 2), "hurry it up a bit", EffectKind.TIME),
    ("cleaning", both(copy_step(2), durations(lambda k, d: d / 2)), "give the motion more time", EffectKind.TIME),
    ("cleaning", both(copy_step(3), durations(lambda k, d: d * 1.5)), "please do not add any steps, just slower",
     EffectKind.STRUCTURE),
    ("cleaning", copy_step(5), "take the last pose out", EffectKind.STRUCTURE),
    ("cleaning", repeat(2), "do steps 1 to 5 four times over, a repeat", EffectKind.COUNT),
    ("cleaning", copy_step(4), "append a copy of step 2", EffectKind.COPY),
    ("cleaning", stiffness("low"), "stiffer, it is too floppy", EffectKind.STIFFNESS),
    ("cleaning", stiffness("low"), "put the stiffness on high", EffectKind.STIFFNESS),
    ("cleaning", durations(lambda k, d: 3.0), "3 s for each of steps 2 and 3", EffectKind.STEPS),
    ("pouring", label(3, angle_deg=-80), "make the deep tilt -100 degrees", EffectKind.ANGLE),
    ("pouring", label(2, angle_deg=-30), "tilt the first tilt a little deeper", EffectKind.TILT),
    ("pouring", label(2, vertical="below", angle_deg=-50), "make the first tilt -50 deg", EffectKind.VERTICAL),
    ("cleaning", durations(lambda k, d: d - 1.0 if k == 2 else d), "cut the total time by 0.5 s", EffectKind.TIME),
]


@pytest.mark.parametrize(("task", "edit", "text", "kind"), CONTRADICTING)
def test_a_contradicting_candidate_becomes_a_question(task: str, edit: Edit, text: str, kind: EffectKind) -> None:
    start = CLEAN if task == "cleaning" else POUR
    found = contradictions(text, start.sem, edit(start.sem))
    assert kind in {c.kind for c in found}
    refiner, backend, out = run(start, edit, text)
    assert out.kind is OutcomeKind.QUESTION and not out.success
    assert out.tree == start.sem  # the previous plan survives
    assert out.question is not None and out.question.understood == ("did what it did",)
    assert out.question.not_understood and out.question.alternatives == (f"{text} {ANYWAY}",)
    # the answer "apply anyway" applies the same candidate, without asking again
    again = refiner.refine(start.sem, out.question.alternatives[0])
    assert again.kind is OutcomeKind.APPLIED and again.tree == edit(start.sem)
    assert backend.seen == [text, text]  # the backend never sees "(apply anyway)"


AGREEING = [
    ("cleaning", durations(lambda k, d: d * 2), "could you take a little more time"),
    ("cleaning", durations(lambda k, d: d / 2), "no need to be so slow, faster"),
    ("cleaning", durations(lambda k, d: d / 2), "do not make it slower, rather faster"),
    ("cleaning", drop_step(5), "take the last pose out"),
    ("cleaning", repeat(4), "do steps 1 to 5 four times over, a repeat"),
    ("cleaning", copy_step(2), "append a copy of step 2"),
    ("cleaning", stiffness("high"), "put the stiffness on high"),
    ("cleaning", durations(lambda k, d: 3.0 if k in (2, 3) else d), "3 s for each of steps 2 and 3"),
    ("cleaning", copy_step(3), "the corners at the top never get wiped"),  # may add steps: not a contradiction
    ("pouring", label(3, angle_deg=-100), "make the deep tilt -100 degrees"),
    ("pouring", label(2, angle_deg=-60), "tilt the first tilt a little deeper"),
    ("pouring", label(2, vertical="below", angle_deg=-50), "lower the jug and make the first tilt -50 deg"),
    ("cleaning", durations(lambda k, d: d - 0.5 if k == 2 else d), "cut the total time by 0.5 s"),
    ("cleaning", durations(lambda k, d: d * 3 if k in (1, 3) else d), "step 1 slower and step 3 quicker"),
    # (both ways: the time cannot tell, so step 3 slower is not asked about)
]


@pytest.mark.parametrize(("task", "edit", "text"), AGREEING)
def test_a_candidate_that_does_what_was_asked_is_applied(task: str, edit: Edit, text: str) -> None:
    start = CLEAN if task == "cleaning" else POUR
    _, _, out = run(start, edit, text)
    assert out.kind is OutcomeKind.APPLIED, out.error
    assert out.tree == edit(start.sem)


@pytest.mark.parametrize(("edit", "text", "applied"), [
    (durations(lambda k, d: d * 0.8), "pour a bit more", False),             # less water for "more"
    (durations(lambda k, d: d * 1.2), "pour a bit more", True),
    (durations(lambda k, d: d * 1.3), "pour less please", False),
    (durations(lambda k, d: d * 0.9), "pour less please", True),
    (durations(lambda k, d: d * 1.8), "just a tiny bit more", False),        # far more than "a tiny bit"
    (durations(lambda k, d: d * 1.1), "just a tiny bit more", True),
    (durations(lambda k, d: d * 0.5), "about 10 percent less", False),       # 50 % less for "10 percent"
    (durations(lambda k, d: d * 0.88), "about 10 percent less", True),
    (durations(lambda k, d: d * 2), "make the glass a quarter full", False),  # 180 ml for 75 ml
    (durations(lambda k, d: d * 0.85), "make the glass a quarter full", True),
    (durations(lambda k, d: d * 0.6), "keep going till there is no space left in the glass", False),
])
def test_the_water_poured_against_the_amount_asked(edit: Edit, text: str, applied: bool) -> None:
    _, _, out = run(POUR, edit, text, check=PouredByTime())
    assert (out.kind is OutcomeKind.APPLIED) is applied, out.error
    if not applied:
        assert out.question is not None and "ml" in out.question.text


def test_no_check_of_amounts_without_a_prediction() -> None:
    # without a twin there is nothing to compare the amount with: the words alone never ask
    _, _, out = run(POUR, durations(lambda k, d: d * 0.5), "pour a bit more")
    assert out.kind is OutcomeKind.APPLIED


# ---------------------------------------------------------------------------------------------
# with the real interpreter

@pytest.fixture(scope="module")
def twin_check():  # type: ignore[no-untyped-def]
    from replan.pipeline.plan_check import plan_check_for

    return plan_check_for(POUR.exe, CATALOG)


def interpreter(start, text: str, check: object | None = None):  # type: ignore[no-untyped-def]
    refiner = Refiner(InterpreterAdapter(), CATALOG, vision_exe=start.exe, vision_sem=start.sem,
                      check=check)  # type: ignore[arg-type]
    return refiner.refine(start.sem, text)


def test_the_interpreter_is_right_or_asks_on_steps_named_by_number() -> None:
    """The interpreter once set every step to 2 s here; the check would ask. Whatever it reads now,
    a plan where steps other than 3 and 4 changed is never applied silently."""
    out = interpreter(CLEAN, "2 s for each of steps 3 and 4")
    if out.kind is OutcomeKind.QUESTION:
        assert out.tree == CLEAN.sem
        return
    assert out.kind is OutcomeKind.APPLIED
    before = [w.duration_s for w in _traj(CLEAN.sem)[1].waypoints]
    after = [w.duration_s for w in _traj(out.tree)[1].waypoints]
    assert after == [2.0 if k in (3, 4) else d for k, d in enumerate(before, 1)]


def test_a_removal_read_as_a_repetition_is_asked() -> None:
    """The interpreter reads "pull that last step out again" as repeating the last step (a copy):
    the request asks for a removal, so a plan with more steps is asked about. Ground truth of the
    contradiction is built here with a fake candidate; the interpreter's own answer must be a
    removal or a question."""
    _, _, out = run(POUR, copy_step(4), "pull that last step out again")
    assert out.kind is OutcomeKind.QUESTION and out.question is not None
    assert "you asked for a step removed" in out.question.text
    real = interpreter(POUR, "pull that last step out again")
    if real.kind is OutcomeKind.APPLIED:
        assert len(_traj(real.tree)[1].waypoints) < len(_traj(POUR.sem)[1].waypoints)
    else:
        assert real.kind is OutcomeKind.QUESTION and real.tree == POUR.sem


def test_the_interpreter_s_ten_percent_is_right_or_asked(twin_check) -> None:  # type: ignore[no-untyped-def]
    """"10 percent less" must end about 10 % under the start's volume, by the twin's own figures;
    a reading that misses that by more than the check's tolerance is asked ("10 % less water")."""
    from replan.semantic import decode

    start_ml = twin_check.predict(POUR.exe).poured_ml
    out = interpreter(POUR, "just a little less, say 10 percent", twin_check)
    if out.kind is OutcomeKind.QUESTION:
        assert out.question is not None and "10 % less water" in out.question.text
        return
    assert out.kind is OutcomeKind.APPLIED
    after_ml = twin_check.predict(decode(out.tree, POUR.exe, CATALOG, vision_sem=POUR.sem)).poured_ml
    assert 0.8 * start_ml <= after_ml <= 0.97 * start_ml, (start_ml, after_ml)


def test_the_effect_check_asks_about_ten_percent_read_as_far_less() -> None:
    """A candidate that pours far less than the 10 % asked (a stand-in twin) is asked about."""
    _, _, out = run(POUR, durations(lambda k, d: d * 0.5), "just a little less, say 10 percent",
                    check=PouredByTime())
    assert out.kind is OutcomeKind.QUESTION
    assert out.question is not None and "10 % less water" in out.question.text


@pytest.mark.parametrize(("start", "text"), [
    (CLEAN, "make step 3 slower"),
    (CLEAN, "use low stiffness"),
    (CLEAN, "repeat steps 2 to 4 five times"),
    (POUR, "could the second step tilt a little further, to -55?"),
    (POUR, "take more time on the last step"),
    (CLEAN, "2 s for each of steps 3 and 4"),  # once misread as every step (the check asked then)
])
def test_the_interpreter_s_right_readings_are_applied(start, text: str) -> None:  # type: ignore[no-untyped-def]
    out = interpreter(start, text)
    assert out.kind is OutcomeKind.APPLIED, out.error


def test_replan_refine_exits_3_on_a_contradiction(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from replan.bt import dumps
    from replan.cli.main import main

    plan = tmp_path / "plan.xml"
    plan.write_text(dumps(POUR.sem), "utf-8")
    out = tmp_path / "out.xml"
    code = main(["refine", str(plan), "-r", "pull that last step out again", "-o", str(out)])
    assert code == 3 and not out.exists()  # read as a copy of the last step: a removal was asked
    assert "you asked for a step removed" in capsys.readouterr().out


@pytest.mark.parametrize(("edit", "text", "applied"), [
    (copy_step(2, at=3), "append a copy of step 2", False),   # inserted in the middle, not at the end
    (copy_step(5), "append a copy of step 5", True),          # at the end (the same label twice in a row)
    (copy_step(1, at=2), "add a final pose like step 1 at the very end", False),
    (copy_step(1), "add a final pose like step 1 at the very end", True),
    (copy_step(4, at=2), "add a step before step 2 and one at the end", True),  # two places: no check
])
def test_a_new_step_said_to_go_at_the_end(edit: Edit, text: str, applied: bool) -> None:
    _, _, out = run(CLEAN, edit, text)
    assert (out.kind is OutcomeKind.APPLIED) is applied, out.error


@pytest.mark.parametrize("text", ["wipe it over and over until I say stop", "repeat the pour forever",
                                  "keep doing it again and again"])
def test_a_repetition_without_end_is_asked(text: str) -> None:
    _, _, out = run(CLEAN, repeat(3), text)
    assert out.kind is OutcomeKind.QUESTION
    assert out.question is not None and "without end" in out.question.text


def test_it_takes_forever_is_a_speed_not_an_endless_repetition() -> None:
    assert not asked("it takes forever, faster please").endless
    _, _, out = run(CLEAN, durations(lambda k, d: d / 2), "it takes forever, faster please")
    assert out.kind is OutcomeKind.APPLIED


@pytest.mark.parametrize(("text", "fill"), [
    ("fill it up to about a third", 1 / 3),      # "fill it up" to a level is that level, not full
    ("fill the jug's target to roughly 40 percent", 0.4),
    ("fill it to about half", 0.5),
    ("fill it up", 1.0),
])
def test_a_fill_level_said_as_the_goal_of_filling(text: str, fill: float) -> None:
    assert asked(text).fill == pytest.approx(fill)


def test_an_angle_said_outside_the_label_range_is_found_on_the_circle() -> None:
    # a table edit of 200 deg is stored as -160 deg: the same angle
    assert not contradictions("step 2 at 200 deg", POUR.sem, label(2, angle_deg=-160)(POUR.sem))
    assert contradictions("step 2 at 200 deg", POUR.sem, label(2, angle_deg=-150)(POUR.sem))


@pytest.mark.parametrize("text", ["remove the step at -45 deg", "delete the -45 deg step",
                                  "drop the step where it only goes to 45"])
def test_an_angle_that_names_a_step_is_no_angle_asked_for(text: str) -> None:
    assert asked(text).angles == ()
    out = interpreter(POUR, text)
    assert out.kind is OutcomeKind.APPLIED, out.question
