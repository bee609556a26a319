"""Reports of a paraphrase-suite run: the per-category table of the six classes (Markdown, JSON,
a stacked-bar figure), then every case that was not correct with what happened."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from matplotlib.figure import Figure

from .paraphrase import CHECK_TYPES, Category
from .paraphrase_runner import CLASSES, CaseClass, CaseResult, ParaphraseRun, summarize_cases
from .report import _cell

CATEGORY_TEXT = {
    Category.TYPOS: "misspelt words (\"cleen the hole tray\", \"pour a littel less watter\")",
    Category.SPEECH: "speech transcripts: lower case, no punctuation, fillers and repeated words "
                     "(\"um so like step five um step five should ...\")",
    Category.NUMBER_WORDS: "numbers said in words (\"step three\", \"forty five degrees\", \"a third less\")",
    Category.NEGATION: "what not to do (\"don't touch the glass\", \"it shouldn't be that stiff\")",
    Category.RELATIVE: "references to an earlier request or step (\"the last one\", \"the step before\", "
                       "\"that corner\"); most give `before:` requests, applied first",
    Category.TWO_INTENTS: "two wishes in one request (\"make step 3 slower and step 4 faster\", "
                          "\"step 2 is fine, but step 3 should be the center\")",
    Category.POLITENESS: "politeness and indirect wishes (\"could you maybe ...\", \"it would be nice if ...\")",
    Category.COMPLAINTS: "complaints that imply the fix (\"it doesn't clean anything\", "
                         "\"the jug bangs into the glass\")",
    Category.QUANTITIES: "amounts and times (\"half a glass\", \"100 ml\", \"a bit less\", \"2.5 seconds\")",
    Category.PATH_EDITS: "explicit edits of steps, ranges, order, angles, durations and stiffness "
                         "(\"rotate steps 2 to 5 by 45 degrees\", \"swap step 3 and step 4\")",
    Category.VAGUE: "requests with no definite change (\"make it better\", \"fix it\"): **must ask**",
    Category.OUT_OF_SCOPE: "objects or actions the plan and the catalog lack (\"polish the glass too\", "
                           "\"pour into the bowl\", \"fly to the moon\"): **must refuse**",
    Category.REPETITION: "repetition and conditions (\"do the whole wiping twice\", \"only pour if the glass is "
                         "there\"): judged on behaviour, so a Repeat node, copied steps or (where the case says so) "
                         "an honest question all qualify",
}
CLASS_TEXT = {
    CaseClass.CORRECT: "the outcome is one the expectation accepts: an applied plan that passes every check, or "
                       "a question / refusal that the expectation names",
    CaseClass.ASKED: "a question where the expectation does not name one (honest, but not correct)",
    CaseClass.REFUSED: "a refusal where the expectation does not name one",
    CaseClass.SILENTLY_WRONG: "applied, but the plan fails the expectation, or the expectation wanted a question "
                              "or a refusal: the worst outcome, a confident wrong change",
    CaseClass.NOT_APPLIED: "the backend failed with an honest error; the plan stays as it was",
    CaseClass.PRECONDITION: "a `before:` request was not applied, so the case itself was not run (a `before:` "
                            "request the refiner only asks to confirm, \"apply it anyway?\", is confirmed, as its "
                            "author would)",
}


def suite_section() -> str:
    """The Markdown section that explains the paraphrase suite (docs/evaluation.md)."""
    lines = [
        "# The paraphrase suite", "",
        "`eval/paraphrase/` holds requests written the way people talk to a robot, not the way the "
        "interpreter reads them, for both tasks (cleaning a tray with a sponge; pouring from a jug into a "
        "glass). Each file is one task and one half: `dev/` may be read and tuned on; `heldout/` is run once, "
        "at the end, and never used to build the interpreter. Each category was split evenly and at random "
        "between the halves (`random.Random(seed)`, the seed is in every file).", "",
        "Categories:", "",
        *[f"- `{c.value}`: {CATEGORY_TEXT[c]}" for c in Category], "",
        "Every case names a start plan (a bundled example, `replan examples`), optional `before:` requests, "
        "the request and an objective expectation, checked by code and independent of how a backend "
        "represents its result. `must: ask` / `must: refuse`: only that answer is right. Otherwise the request "
        "must be applied and pass every check in `checks` (and every check of at least one alternative in "
        "`one_of`, for requests with two defensible readings); `may: [ask]` also accepts a question. TP "
        "indices count the target poses the robot reaches, in tick order (Repeat unrolled), from 1, or from "
        "-1 at the end; \"start\" is the plan the request is applied to (after the `before:` requests).", "",
        "```yaml",
        "- id: clean-two-intents-03",
        "  category: two_intents",
        "  start: cleaning-user-study",
        "  text: step 2 is fine, but step 3 should be the center",
        "  expect:",
        "    checks:",
        "    - tp: {at: 2, same_as_start: true}",
        "    - tp: {at: 3, ip: center}",
        "    - unchanged_except: [3]",
        "- id: pour-relative-07",
        "  category: relative",
        "  start: pouring-correct",
        "  before: [make step 2 slower]",
        "  text: and the next one too",
        "  expect:",
        "    checks:",
        "    - duration: {at: 3, than_start: greater}   # against the plan after 'make step 2 slower'",
        "    - unchanged_except: [3]",
        "```", "",
        "| check | meaning |", "|---|---|",
        *[f"| `{name}` | {_doc(cls)} |" for name, cls in CHECK_TYPES.items()], "",
        "Each case ends in one class:", "",
        *[f"- **{c.value}**: {CLASS_TEXT[c]}" for c in CLASSES], "",
        "Run: `replan eval eval/paraphrase/dev/cleaning.yaml eval/paraphrase/dev/pouring.yaml` (add `--out DIR` "
        "for JSON); the twin judges volumes, spills, forces and collisions when it is installed "
        "(`--physics none`: `poured` falls back to the pour index, the other twin checks are not judged).", "",
    ]
    return "\n".join(lines)


def _doc(cls: type) -> str:
    field = next(iter(cls.model_fields.values()))  # type: ignore[attr-defined]
    text = field.description or (field.annotation.__doc__ if isinstance(field.annotation, type) else "") or ""
    text = " ".join(text.split()).replace("``", "`").replace("|", "\\|")
    prefix = f"`{next(iter(cls.model_fields))}`"  # type: ignore[attr-defined]
    return text.removeprefix(prefix).lstrip(" :").strip()

CLASS_COLOURS = {CaseClass.CORRECT: "#2e9a4a", CaseClass.ASKED: "#5b8fd0", CaseClass.REFUSED: "#8a6bc0",
                 CaseClass.SILENTLY_WRONG: "#c83232", CaseClass.NOT_APPLIED: "#f0a020",
                 CaseClass.PRECONDITION: "#b0b0b0"}


def category_table(summary: dict[str, Any]) -> list[str]:
    """Markdown rows: one per category and the overall line, counts of each class."""
    head = "| category | cases | " + " | ".join(c.value for c in CLASSES) + " |"
    lines = [head, "|---|" + "---:|" * (len(CLASSES) + 1)]
    rows = [*summary["categories"].items(), ("**overall**", summary["overall"])]
    for name, t in rows:
        n = max(t["cases"], 1)
        cells = [f"{t[c.value]}" + (f" ({100 * t[c.value] / n:.0f} %)" if c in (CaseClass.CORRECT,
                                                                            CaseClass.SILENTLY_WRONG) else "")
                 for c in CLASSES]
        lines.append(f"| {name} | {t['cases']} | " + " | ".join(cells) + " |")
    return lines


def _what(r: CaseResult) -> str:
    parts = []
    if r.outcome == "applied":
        parts.append("did: " + "; ".join(r.messages[:3]) + ("; …" if len(r.messages) > 3 else ""))
    if r.question:
        parts.append(f"asked: {r.question}")
    if r.refusal:
        parts.append(f"refused: {r.refusal}")
    if r.error and not (r.question or r.refusal):
        parts.append(f"error: {r.error}")
    if r.verdict is not None:
        parts += r.verdict.failed()
    unread = [t for t in r.not_understood if t not in (r.error or "")]
    if unread:
        parts.append("not understood: " + "; ".join(unread))
    return _cell("; ".join(parts) or "-", 220)


def to_markdown(run: ParaphraseRun) -> str:
    s = run.summary
    o = s["overall"]
    lines = [f"# Paraphrase suite: {run.name} ({run.task}, {run.half} half)", "",
             f"Backend **{run.backend}**, physics **{run.physics}**, {o['cases']} cases, {run.elapsed_s:.1f} s: "
             f"**{s['correct_pct']} % correct, {s['silently_wrong_pct']} % silently wrong**.", "",
             *category_table(s), "",
             "A question or a refusal is correct only where the case's expectation names it.", "",
             "## Cases not correct", "", "| id | category | request | class | accepted | what happened |",
             "|---|---|---|---|---|---|"]
    for r in run.cases:
        if r.result is not CaseClass.CORRECT:
            text = (" / ".join(r.before) + " ⟶ " if r.before else "") + r.text
            lines.append(f"| {r.case} | {r.category} | {_cell(text, 100)} | {r.result.value} | "
                         f"{', '.join(r.accepts)} | {_what(r)} |")
    return "\n".join(lines) + "\n"


def combined_markdown(runs: Sequence[ParaphraseRun], round_: int = 1) -> str:
    """One per-category table over several runs (e.g. both tasks of one half of one round)."""
    cases = tuple(c for r in runs for c in r.cases)
    s = summarize_cases(cases)
    names = ", ".join(r.name for r in runs)
    which = f"round {round_}, " if round_ > 1 else ""
    return "\n".join([f"## Paraphrase suite, {which}{runs[0].half} half: all of {names}", "",
                      f"{s['overall']['cases']} cases: **{s['correct_pct']} % correct, "
                      f"{s['silently_wrong_pct']} % silently wrong**.", "", *category_table(s)]) + "\n"


def to_json(run: ParaphraseRun) -> str:
    return json.dumps(run.as_dict(), indent=2, ensure_ascii=False, default=str) + "\n"


def plot_paraphrase(run: ParaphraseRun, path: str | Path, dpi: int = 90) -> Path:
    """A stacked bar per category: the share of each class."""
    cats = list(run.summary["categories"].items())
    fig = Figure(figsize=(9, 3.2))
    ax = fig.subplots()
    bottom = [0.0] * len(cats)
    for c in CLASSES:
        shares = [t[c.value] / max(t["cases"], 1) for _, t in cats]
        ax.bar(range(len(cats)), shares, bottom=bottom, color=CLASS_COLOURS[c], label=c.value)
        bottom = [b + v for b, v in zip(bottom, shares, strict=True)]
    ax.set_xticks(range(len(cats)), [name for name, _ in cats], fontsize=7, rotation=30, ha="right")
    ax.set_ylabel("share of cases")
    ax.set_title(f"paraphrase suite {run.name}, {run.backend}", fontsize=10)
    ax.legend(fontsize=6, ncol=3, loc="lower right")
    fig.tight_layout()
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(p, dpi=dpi)
    return p


__all__ = ["CATEGORY_TEXT", "CLASS_TEXT", "category_table", "combined_markdown", "plot_paraphrase", "suite_section",
           "to_json", "to_markdown"]
