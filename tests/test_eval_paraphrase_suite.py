"""The paraphrase suite's files (eval/paraphrase/): they load, validate, and hold what the issue asks."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from replan.catalog import Catalog
from replan.eval import Category, EvalError, load_eval_file, load_paraphrase
from replan.eval.paraphrase import ParaphraseSuite
from replan.examples import example

ROOT = Path(__file__).resolve().parents[1] / "eval" / "paraphrase"
FILES = sorted(p for p in ROOT.glob("*/*.yaml") if p.parent.name in ("dev", "heldout"))  # round 1 (round2/ apart)
CATALOG = Catalog.builtin()
MIN_PER_TASK, MIN_PER_CATEGORY_HALF = 110, 4
REFERENCE = {"cleaning": "tray", "pouring": "glass"}
PLAN_KINDS = {"applied", "question", "refused"}


def _suites() -> list[ParaphraseSuite]:
    return [load_paraphrase(f) for f in FILES]


def test_both_halves_of_both_tasks_exist() -> None:
    assert sorted((f.parent.name, f.stem) for f in FILES) == [
        ("dev", "cleaning"), ("dev", "pouring"), ("heldout", "cleaning"), ("heldout", "pouring")]
    for f in FILES:
        suite = load_paraphrase(f)
        assert (suite.half, suite.task) == (f.parent.name, f.stem)


def test_sizes_and_categories() -> None:
    suites = _suites()
    per_task = Counter()
    for s in suites:
        per_task[s.task] += len(s.cases)
        counts = Counter(c.category for c in s.cases)
        short = {c.value: counts[c] for c in Category if counts[c] < MIN_PER_CATEGORY_HALF}
        assert not short, f"{s.name}: categories under {MIN_PER_CATEGORY_HALF}: {short}"
    assert sum(per_task.values()) >= 220
    assert all(per_task[t] >= MIN_PER_TASK for t in ("cleaning", "pouring")), per_task


def test_each_category_is_split_evenly_between_halves() -> None:
    by = {(s.task, s.half): Counter(c.category for c in s.cases) for s in _suites()}
    for task in ("cleaning", "pouring"):
        for cat in Category:
            dev, held = by[(task, "dev")][cat], by[(task, "heldout")][cat]
            assert abs(dev - held) <= 1, (task, cat, dev, held)


def test_ids_are_unique_and_texts_not_repeated_across_halves() -> None:
    suites = _suites()
    ids = [c.id for s in suites for c in s.cases]
    assert len(ids) == len(set(ids))
    for task in ("cleaning", "pouring"):
        dev = {c.text.lower() for s in suites if (s.task, s.half) == (task, "dev") for c in s.cases}
        held = {c.text.lower() for s in suites if (s.task, s.half) == (task, "heldout") for c in s.cases}
        # the generic vague / out-of-scope sentences may coincide across tasks, never within one
        assert not dev & held, dev & held


def test_expectations_fit_the_category_and_the_start_plan() -> None:
    for s in _suites():
        for c in s.cases:
            exp = c.expect
            assert exp.accepts <= PLAN_KINDS
            if c.category is Category.VAGUE:
                assert exp.must == "ask", c.id
            if c.category is Category.OUT_OF_SCOPE:
                assert exp.must == "refuse", c.id
            if c.category is Category.RELATIVE and c.before:
                assert all(b.strip() for b in c.before)
            start = example(c.start, CATALOG).sem
            node = start.trajectories()[0][1]
            assert node.reference == REFERENCE[s.task], (c.id, c.start)
            ips = set(CATALOG.get(node.reference).interaction_points)
            for check in (*exp.checks, *(x for alt in exp.one_of for x in alt)):
                spec = check.spec
                if check.name in ("tp", "tps"):
                    named = [spec.ip]
                elif check.name == "ips":
                    named = [*(spec.eq or ()), *spec.contains, *spec.excludes]
                else:
                    continue
                unknown = [ip for ip in named if isinstance(ip, str) and ip not in ips]
                assert not unknown, (c.id, unknown)


def test_the_suite_has_the_issue_s_own_examples() -> None:
    texts = {c.text.lower() for s in _suites() for c in s.cases}
    for sentence in ("rotate steps 2 to 5 by 45 degrees", "step 2 is fine, but step 3 should be the center",
                     "make step 3 slower and step 4 faster", "go above the center and then touch it",
                     "pour until it is nearly overflowing", "polish the glass too", "pour into the bowl",
                     "put the sponge in the dishwasher"):
        assert sentence in texts, sentence


def test_load_eval_file_tells_the_formats_apart(tmp_path: Path) -> None:
    assert isinstance(load_eval_file(FILES[0]), ParaphraseSuite)
    bad = tmp_path / "bad.yaml"
    bad.write_text("task: cleaning\nhalf: dev\nseed: 1\ncases:\n  - id: x1\n    category: rhymes\n"
                   "    start: cleaning-user-study\n    text: hi\n    expect: {must: ask}\n", "utf-8")
    with pytest.raises(EvalError, match=r"bad.yaml: cases\.x1\.category"):
        load_eval_file(bad)
    bad.write_text("task: cleaning\nhalf: dev\nseed: 1\ncases:\n  - id: x1\n    category: vague\n"
                   "    start: cleaning-user-study\n    text: hi\n"
                   "    expect: {must: ask, checks: [{count: {eq: 3}}]}\n", "utf-8")
    with pytest.raises(EvalError, match="takes no checks"):
        load_eval_file(bad)
    bad.write_text("task: cleaning\nhalf: dev\nseed: 1\ncases:\n  - id: x1\n    category: vague\n"
                   "    start: cleaning-user-study\n    text: hi\n    expect: {checks: [{stifness: low}]}\n", "utf-8")
    with pytest.raises(EvalError, match="known checks: tp, tps"):
        load_eval_file(bad)
    bad.write_text("task: cleaning\nhalf: dev\nseed: 1\ncases:\n  - id: x1\n    category: vague\n"
                   "    start: the-kitchen\n    text: hi\n    expect: {must: ask}\n", "utf-8")
    with pytest.raises(EvalError, match="unknown start plan 'the-kitchen'"):
        load_eval_file(bad)


def test_no_before_list_of_any_round_is_split_at_a_comma() -> None:
    """A `before:` flow list that YAML splits at a comma ("before: [add a step at the end, upright]")
    makes two requests of one, so the case starts from a plan its writer never meant. Several
    requests in one flow list must each be quoted; an unquoted list holds one request."""
    import re

    import yaml

    halves = sorted(p for p in ROOT.rglob("*.yaml") if p.parent.name in ("dev", "heldout"))
    assert len(halves) >= 16  # four rounds, two tasks, two halves
    bad = []
    for path in halves:
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            m = re.match(r"\s*before: (\[.*\])\s*$", line)
            if m and len(yaml.safe_load(m.group(1))) > 1 and not re.search(r"['\"]", m.group(1)):
                bad.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not bad, bad
