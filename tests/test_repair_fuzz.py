"""Validation and repair: fuzzed mutations of the golden SemBTs never crash and never yield a
silently wrong plan (any difference from the original comes with a recorded repair)."""

import random
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from replan import bt
from replan.catalog import Catalog
from replan.errors import ReplanError
from replan.examples import EXAMPLE_NAMES, example
from replan.semantic import validate_plan

CAT = Catalog.builtin()
GOLDEN = Path(__file__).parent / "golden"
SEMS = {n: (GOLDEN / f"{n}.sem.xml").read_text("utf-8") for n in EXAMPLE_NAMES}
SETTINGS = settings(max_examples=300, derandomize=True, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def _typo(word: str, rng: random.Random) -> str:
    i = rng.randrange(1, len(word) - 1)
    kind = rng.choice(["drop", "swap", "double"])
    if kind == "drop":
        return word[:i] + word[i + 1:]
    if kind == "swap":
        return word[: i - 1] + word[i] + word[i - 1] + word[i + 1:]
    return word[:i] + word[i] + word[i:]


def drop_closing_tag(text, rng):
    tags = [m for m in re.finditer(r"</(Sequence|BehaviorTree|root)>", text)]
    m = rng.choice(tags)
    return text[: m.start()] + text[m.end():]


def misspell_node(text, rng):
    tag = rng.choice(["Grasp", "ExecTrajectory", "Sequence"])
    typo = _typo(tag, rng)
    return re.sub(rf"(</?){tag}\b", rf"\g<1>{typo}", text)


def misspell_ip(text, rng):
    labels = re.findall(r'target-pose_\d+="([^",]+),', text)
    ip = rng.choice(labels)
    word = rng.choice([w for w in re.findall(r"[a-z]{4,}", ip)])
    return text.replace(f'"{ip},', f'"{ip.replace(word, _typo(word, rng), 1)},', 1)


def shuffle_attributes(text, rng):
    def shuffle(m):
        attrs = re.findall(r'\s([\w-]+="[^"]*")', m.group(2))
        rng.shuffle(attrs)
        return f"<{m.group(1)} {' '.join(attrs)}{m.group(3)}"
    return re.sub(r"<(ExecTrajectory|Grasp)((?:\s[\w-]+=\"[^\"]*\")+)(\s*/?>)", shuffle, text)


def delete_attribute(text, rng):
    body = text.split("<TreeNodesModel>")[0]
    attrs = list(re.finditer(r'\s(object|reference|stiffness|action|duration_\d+)="[^"]*"', body))
    m = rng.choice(attrs)
    return text[: m.start()] + text[m.end():]


def renumber_poses(text, rng):
    offset = rng.randint(1, 5)
    text = re.sub(r"target-pose_(\d+)=", lambda m: f"target-pose_{int(m.group(1)) * 2 + offset}=", text)
    return re.sub(r"duration_(\d+)=", lambda m: f"duration_{int(m.group(1)) * 2 + offset}=", text)


def prose_around(text, rng):
    before = rng.choice(["Sure! Here is the refined plan:\n", "```xml\n", "I changed step 2.\n\n```\n"])
    after = rng.choice(["", "\n```", "\n```\nLet me know if you need anything else."])
    return before + text + after


def random_bytes(text, rng):
    i = rng.randrange(len(text))
    junk = "".join(chr(rng.randrange(0, 256)) for _ in range(rng.randint(1, 8)))
    return text[:i] + junk + text[i:]


MUTATIONS = [drop_closing_tag, misspell_node, misspell_ip, shuffle_attributes, delete_attribute,
             renumber_poses, prose_around, random_bytes]
PRESERVING = {misspell_node, misspell_ip, shuffle_attributes, renumber_poses, prose_around}
"""Mutations after which a repaired plan must equal the original exactly (or be an error)."""


def check(original: bt.BehaviorTree, mutated: str) -> None:
    try:
        result = validate_plan(mutated, CAT, previous=original)
    except ReplanError as exc:
        assert str(exc)
        return
    assert bt.check_btcpp_rules(bt.dumps(result.tree)) == []
    assert bt.loads(bt.dumps(result.tree)) == result.tree
    if result.tree != original:
        assert result.repairs, "the plan changed but no repair was reported"


@SETTINGS
@given(st.sampled_from(EXAMPLE_NAMES), st.sampled_from(MUTATIONS), st.randoms(use_true_random=False))
def test_mutations_never_crash_and_never_silently_change_the_plan(name, mutation, rng):
    original = example(name).sem
    mutated = mutation(SEMS[name], rng)
    check(original, mutated)
    if mutation in PRESERVING:
        try:
            result = validate_plan(mutated, CAT, previous=original)
        except ReplanError:
            return
        assert result.tree == original
        if mutation not in (shuffle_attributes, prose_around):  # a bare code fence is no repair
            assert result.repairs


@SETTINGS
@given(st.sampled_from(EXAMPLE_NAMES), st.lists(st.sampled_from(MUTATIONS), min_size=2, max_size=4),
       st.randoms(use_true_random=False))
def test_stacked_mutations_never_crash(name, mutations, rng):
    text = SEMS[name]
    for m in mutations:
        try:
            text = m(text, rng)
        except (IndexError, ValueError):
            continue  # an earlier mutation removed what this one would change
    check(example(name).sem, text)


@SETTINGS
@given(st.binary(max_size=400))
def test_random_bytes_alone_are_a_clear_error(data):
    with pytest.raises(ReplanError):
        validate_plan(data, CAT)


def test_repairs_are_described_in_words():
    text = SEMS["cleaning-vision"]
    text = text.replace("bottom-left corner", "bottom left corner").replace(' duration_4="1.6"', "")
    text = text.replace(' stiffness="medium"', "").replace("target-pose_5", "target-pose_9")
    result = validate_plan("Here you go:\n" + text, CAT)
    joined = "\n".join(result.repairs)
    assert "'bottom left corner' read as 'bottom-left corner'" in joined
    assert "filled duration_4 = 2.0 s" in joined
    assert "stiffness = medium" in joined
    assert "renumbered target poses 1..5" in joined
    assert "removed the text around the XML" in joined


def test_missing_object_comes_from_the_previous_plan():
    prev = example("cleaning-vision").sem
    text = SEMS["cleaning-vision"].replace(' reference="tray"', "")
    result = validate_plan(text, CAT, previous=prev)
    assert result.tree == prev
    assert any("reference='tray'" in r for r in result.repairs)
    with pytest.raises(ReplanError, match="lacks 'reference'"):
        validate_plan(text, CAT)


def test_unrepairable_input_names_the_problem_and_choices():
    text = SEMS["cleaning-vision"]
    with pytest.raises(ReplanError, match="unknown interaction point 'bottom corner' for tray; known:"):
        validate_plan(text.replace("bottom-left corner", "bottom corner"), CAT)
    with pytest.raises(ReplanError, match="unknown node <Wiggle>; known nodes"):
        validate_plan(text.replace("<Grasp ", "<Wiggle ", 1), CAT)
    with pytest.raises(ReplanError, match="no behavior-tree XML"):
        validate_plan("I cannot help with that.", CAT)
    with pytest.raises(ReplanError, match="vertical"):
        validate_plan(text.replace("center, below,", "center, sideways,"), CAT)
