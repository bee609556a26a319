"""Number words where a step number stands, against the class of bug where a word written into a
rule pattern joins the speller's vocabulary and stops being corrected ("back and forth" made
"forth" a known word, and "delete the forth step" broke).

Ground truth: the step each word names, written out here by hand (not taken from the reader), on a
plan of 22 steps told apart by their durations.
"""

from __future__ import annotations

import pytest

from replan.bt import BehaviorTree, ExecTrajectory, Grasp, SemanticLabel, Sequence, Waypoint
from replan.catalog import Catalog
from replan.refine.interpreter import InterpreterBackend, spelling
from replan.refine.interpreter.text import ORDINALS

CAT = Catalog.builtin()
BACKEND = InterpreterBackend()
N_STEPS = 22
DURATIONS = [round(1.0 + 0.1 * k, 1) for k in range(N_STEPS)]  # step k+1 lasts 1.0 + 0.1 k s: each its own


def _plan() -> BehaviorTree:
    ips = CAT.ip_names("tray")
    wps = tuple(Waypoint(SemanticLabel(ips[k % len(ips)], "above", "turning", 0), d) for k, d in enumerate(DURATIONS))
    return BehaviorTree(Sequence(children=(Grasp("sponge", "close"), ExecTrajectory("sponge", "tray", "medium", wps),
                                           Grasp("sponge", "open"))))


PLAN = _plan()

CARDINALS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
             "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16,
             "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20}
ORDINAL_INDEX = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
                 "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12}
CARDINAL_SLIPS = {  # misspellings and a transcript's sound-alikes
    "won": 1, "to": 2, "too": 2, "tree": 3, "thre": 3, "for": 4, "fore": 4, "fuor": 4, "fiev": 5, "fvie": 5,
    "sicks": 6, "siz": 6, "sevn": 7, "seben": 7, "ate": 8, "eigt": 8, "nien": 9, "nin": 9, "elevn": 11, "elven": 11,
    "twelv": 12, "thirten": 13, "fourten": 14, "fiveteen": 15, "sixten": 16, "seventen": 17, "eightteen": 18,
    "ninteen": 19, "twentey": 20, "tweny": 20}
ORDINAL_SLIPS = {
    "frist": 1, "fisrt": 1, "fist": 1, "secnd": 2, "secound": 2, "scond": 2, "seccond": 2, "thrid": 3, "tird": 3,
    "forth": 4, "fourht": 4, "foruth": 4, "fort": 4, "fith": 5, "fifht": 5, "fivth": 5, "sixt": 6, "sixht": 6,
    "sevnth": 7, "seveth": 7, "eigth": 8, "eight": 8, "nineth": 9, "nineht": 9, "tenht": 10, "tength": 10,
    "elevnth": 11, "twelth": 12, "twelvth": 12}


def _deleted(text: str) -> int | None:
    """The one step ``text`` deleted from PLAN (None: not exactly one deleted, or a question)."""
    r = BACKEND.refine(PLAN, text, CAT)
    if r.question is not None or r.refusal is not None:
        return None
    after = [w.duration_s for w in r.tree.trajectories()[0][1].waypoints]
    gone = [k for k, d in enumerate(DURATIONS, start=1) if d not in after]
    return gone[0] if len(gone) == 1 and len(after) == N_STEPS - 1 else None


def test_the_table_covers_every_ordinal_the_reader_knows() -> None:
    """An ordinal added to the reader is added here too (with its index written by hand)."""
    assert set(ORDINALS) == set(ORDINAL_INDEX)


@pytest.mark.parametrize(("word", "step"), [*CARDINALS.items(), *CARDINAL_SLIPS.items()],
                         ids=[*CARDINALS, *(f"slip-{w}" for w in CARDINAL_SLIPS)])
def test_delete_step_number_word(word: str, step: int) -> None:
    assert _deleted(f"delete step {word}") == step


@pytest.mark.parametrize(("word", "step"), [*ORDINAL_INDEX.items(), *ORDINAL_SLIPS.items()],
                         ids=[*ORDINAL_INDEX, *(f"slip-{w}" for w in ORDINAL_SLIPS)])
def test_delete_the_ordinal_step(word: str, step: int) -> None:
    assert _deleted(f"delete the {word} step") == step


@pytest.mark.parametrize(("word", "step"), [("forth", 4), ("secnd", 2), ("third", 3), ("fith", 5), ("tenht", 10)])
def test_remove_the_ordinal_one(word: str, step: int) -> None:
    assert _deleted(f"remove the {word} one please") == step


def test_a_word_as_close_to_two_numbers_is_asked() -> None:
    """"tne" is one edit from both "one" and "ten": no step is guessed."""
    r = BACKEND.refine(PLAN, "delete step tne", CAT)
    assert r.question is not None and r.tree == PLAN


@pytest.mark.parametrize("text", [
    "add a step to the center",          # "to" is a preposition when its clause goes on
    "do the same for that step too",     # "too" after a determined step noun
    "slow the steps for the approach",
    "wipe back and forth between the corners",
    "so on and so forth",
    "the eight steps are too slow",       # a count of steps, not an ordinal
    "the next step and the last one",
    "a step for the right edge",
    "slow down step 2 and the remaining steps too",
    "make the final step to go to the center slower",
    "set every step to 2 seconds",
    "the last step to the end",
    "the remaining step too",
])
def test_number_homophones_outside_a_number_stay_as_written(text: str) -> None:
    assert spelling.correct_step_numbers(text)[0] == text


@pytest.mark.parametrize(("said", "read"), [
    ("delete step to", "delete step two"), ("delete step too, please", "delete step two, please"),
    ("step for and step 5", "step four and step 5"), ("step won", "step one"),
    ("remove the forth step", "remove the fourth step"), ("the nineht one", "the ninth one"),
    ("delete step sicks", "delete step six"),
    ("okay step too should be at zero", "okay step two should be at zero"),
    ("put step for over the right rim", "put step four over the right rim"),
])
def test_number_homophones_where_a_number_stands(said: str, read: str) -> None:
    assert spelling.correct_step_numbers(said)[0] == read
