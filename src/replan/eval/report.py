"""Summaries and reports of an evaluation run, next to the paper's own figures (Markdown, JSON)."""

from __future__ import annotations

import json
from collections import Counter
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .runner import RequestResult, SuiteResult

PAPER = {
    "cleaning": {"subjects": 10, "subjects_full_tray": 10, "requests": 24, "mean_iterations": 2.4,
                 "satisfied": 17, "partly": 4, "not": 3, "model": "GPT-4o"},
    "pouring": {"cases": 20, "ok": 17, "model": "GPT-4o"},
}
"""What the paper reports (section III-B and Table I; shared/eval/*.yaml headers)."""


def summarize(result: SuiteResult) -> dict[str, Any]:
    """The headline numbers of a run, with the paper's next to them."""
    if result.subjects:
        reqs = [r for s in result.subjects for r in s.requests]
        ratings = Counter(r.rating for r in reqs)
        first_full = {}
        for s in result.subjects:
            hit = next((r.index for r in s.requests if r.verdict is not None and r.verdict.passed), None)
            first_full[s.id] = hit
        return {
            "subjects": len(result.subjects),
            "subjects_full_tray": sum(s.final.passed for s in result.subjects),
            "requests": len(reqs),
            "mean_iterations": round(len(reqs) / len(result.subjects), 2),
            "satisfied": ratings["satisfied"], "partly": ratings["partly"], "not": ratings["not"],
            "first_full_tray_request": first_full,
            "paper": PAPER["cleaning"],
        }
    cases = list(result.cases)
    by_intent: dict[str, list[int]] = {}
    for c in cases:
        ok = bool(c.verdict and c.verdict.passed)
        by_intent.setdefault(c.intent or "?", [0, 0])
        by_intent[c.intent or "?"][0] += ok
        by_intent[c.intent or "?"][1] += 1
    agree = sum(bool(c.verdict and c.verdict.passed) == c.paper_ok for c in cases if c.paper_ok is not None)
    return {
        "cases": len(cases),
        "ok": sum(bool(c.verdict and c.verdict.passed) for c in cases),
        "applied": sum(c.applied for c in cases),
        "by_intent": {k: f"{v[0]}/{v[1]}" for k, v in by_intent.items()},
        "agree_with_paper": agree,
        "paper": {**PAPER["pouring"], "ok_cases": [c.case for c in cases if c.paper_ok]},
    }


def _cell(text: str, limit: int = 90) -> str:
    text = " ".join(str(text).split()).replace("|", "\\|")
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _did(r: RequestResult) -> str:
    parts = list(r.messages[:4]) + (["…"] if len(r.messages) > 4 else [])
    if r.error:
        parts.append(f"error: {r.error}")
    if r.not_understood:
        parts.append("not understood: " + "; ".join(r.not_understood))
    return _cell("; ".join(parts), 160)


def to_markdown(result: SuiteResult) -> str:
    s = result.summary
    lines = [f"# Evaluation: {result.name} ({result.task})", "",
             f"Backend **{result.backend}**, physics **{result.physics}**, start plan `{result.start_plan}`, "
             f"{result.elapsed_s:.1f} s.", ""]
    paper = s["paper"]
    lines += [f"| | replan ({result.backend}) | paper ({paper['model']}) |", "|---|---|---|"]
    if result.subjects:
        lines += [
            f"| subjects with a plan that cleans the whole tray | {s['subjects_full_tray']}/{s['subjects']} "
            f"| {paper['subjects_full_tray']}/{paper['subjects']} |",
            f"| requests | {s['requests']} | {paper['requests']} |",
            f"| mean iterations per subject | {s['mean_iterations']} | {paper['mean_iterations']} |",
            f"| rated satisfied | {s['satisfied']} | {paper['satisfied']} |",
            f"| rated partly satisfied | {s['partly']} | {paper['partly']} |",
            f"| rated not satisfied | {s['not']} | {paper['not']} |", "",
            "Ratings here are automatic: satisfied = applied and fully understood, partly = applied with "
            "parts not understood, not = not applied (error or no change). The paper's are the subjects' own.",
            "", "## Per subject", "",
            "| subject | naive | requests | ratings | whole tray | IP sequence | unmet criteria |",
            "|---|---|---|---|---|---|---|"]
        for sub in result.subjects:
            ratings = ", ".join(r.rating for r in sub.requests)
            seq = " → ".join(sub.final.facts.get("ip_sequence", []))
            lines.append(f"| {sub.id} | {'yes' if sub.naive else 'no'} | {len(sub.requests)} | {ratings} | "
                         f"{'yes' if sub.final.passed else 'no'} | {_cell(seq, 200)} | "
                         f"{_cell('; '.join(sub.final.failed()) or '-', 200)} |")
        lines += ["", "## Per request", "", "| subject | # | request | rating | whole tray after | what happened |",
                  "|---|---|---|---|---|---|"]
        for sub in result.subjects:
            for r in sub.requests:
                tray = "yes" if r.verdict is not None and r.verdict.passed else "no"
                lines.append(f"| {sub.id} | {r.index} | {_cell(r.text)} | {r.rating} | {tray} | {_did(r)} |")
    else:
        lines += [f"| adapted plans judged satisfactory | {s['ok']}/{s['cases']} | {paper['ok']}/{paper['cases']} |",
                  f"| requests applied (plan changed) | {s['applied']}/{s['cases']} | - |",
                  f"| same verdict as the paper's experimenter | {s['agree_with_paper']}/{s['cases']} | - |", "",
                  "By intent: " + ", ".join(f"{k} {v}" for k, v in s["by_intent"].items()), "",
                  "## Per request", "", "| id | intent | request | applied | ok | paper | measured | what happened |",
                  "|---|---|---|---|---|---|---|---|"]
        for c in result.cases:
            ok = bool(c.verdict and c.verdict.passed)
            measured = "; ".join(ch.detail for ch in c.verdict.checks if ch.counts) if c.verdict else "-"
            paper_ok = "-" if c.paper_ok is None else ("yes" if c.paper_ok else "no")
            lines.append(f"| {c.case} | {c.intent} | {_cell(c.text, 70)} | {'yes' if c.applied else 'no'} | "
                         f"{'yes' if ok else 'no'} | {paper_ok} | {_cell(measured, 120)} | {_did(c)} |")
    return "\n".join(lines) + "\n"


def to_json(result: SuiteResult) -> str:
    return json.dumps(result.as_dict(), indent=2, ensure_ascii=False, default=str) + "\n"


__all__ = ["PAPER", "summarize", "to_json", "to_markdown"]
