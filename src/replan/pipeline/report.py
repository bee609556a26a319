"""The demo's report folder: plans, diffs, plots, and a one-page summary (Markdown and HTML)."""

from __future__ import annotations

import html
import json
from dataclasses import dataclass
from pathlib import Path

from replan import bt
from replan.refine.session import SessionStore
from replan.segmentation.plot import plot_mi
from replan.sim import Report, write_plots

from .story import TaskRun


@dataclass(frozen=True)
class Block:
    """One piece of the summary: ``kind`` is h2, h3, p, pre, img or li."""

    kind: str
    text: str


def numeric_changes(exe0: bt.BehaviorTree, exe_n: bt.BehaviorTree) -> list[str]:
    """Which numbers of each target pose changed from the vision plan to the synthesized one
    (matched by node and index), in words: ``TP3: z -0.0270 -> +0.0000 m``."""
    out: list[str] = []
    for (_, a), (_, b) in zip(exe0.trajectories(), exe_n.trajectories(), strict=False):
        for i, wb in enumerate(b.waypoints, start=1):
            if i > len(a.waypoints):
                same = [k for k, wa in enumerate(a.waypoints, start=1) if wa.target == wb.target]
                origin = f"the numbers of vision TP{same[0]}" if same else "computed from its label"
                out.append(f"TP{i}: new, {origin}")
                continue
            Ta = a.waypoints[i - 1].target.matrix  # type: ignore[union-attr]
            Tb = wb.target.matrix  # type: ignore[union-attr]
            moved = [f"{'xyz'[r]} {Ta[r, 3]:+.4f} -> {Tb[r, 3]:+.4f} m" for r in range(3) if Ta[r, 3] != Tb[r, 3]]
            if (Ta[:3, :3] != Tb[:3, :3]).any():
                moved.append("rotation")
            out.append(f"TP{i}: " + (", ".join(moved) if moved else "unchanged (the vision numbers)"))
    return out


def _verdict(report: Report) -> list[Block]:
    out = [Block("p", f"**{'PASS' if report.passed else 'FAIL'}**")]
    out += [Block("li", r.message) for r in report.reasons]
    return out


def write_task(run: TaskRun, folder: Path, store: SessionStore | None = None,
               ui_dir: Path | None = None) -> list[Block]:
    """Write one task's artifacts into ``folder`` and return its part of the summary.

    With a session ``store`` the story is also stored as a session (its versions, requests and
    repairs); with ``ui_dir`` (the store's folder) the web page also gets its video and MI plot."""
    folder.mkdir(parents=True, exist_ok=True)
    plans = folder / "plans"
    plans.mkdir(exist_ok=True)
    ex = run.extraction
    bt.dump(ex.exe, plans / "exe0.xml")
    bt.dump(run.sem0, plans / "sem0.xml")
    ex.tracks.save(folder / "tracks.npz")
    (folder / "keyposes.json").write_text(json.dumps(ex.keyposes.to_dict(), indent=2), encoding="utf-8")
    mi = plot_mi(ex.segmentation, folder / "mi.png")
    before = write_plots(run.before[1], run.before[0], folder / "twin-before")
    (folder / "twin-before" / "report.json").write_text(run.before[0].to_json(), encoding="utf-8")
    diffs = []
    for j, step in enumerate(run.steps, start=1):
        if step.outcome.success:
            bt.dump(step.outcome.tree, plans / f"sem{j}.xml")
        diffs.append(f"## request {j}: {step.request}\n{step.diff_text or step.outcome.error}\n")
    (folder / "diffs.md").write_text("\n".join(diffs), encoding="utf-8")
    bt.dump(run.exe_n, plans / "exeN.xml")
    after = write_plots(run.after[1], run.after[0], folder / "twin-after")
    (folder / "twin-after" / "report.json").write_text(run.after[0].to_json(), encoding="utf-8")
    if store is not None:
        sid = store.create_session(f"demo: {run.task}", run.sem0, exe=ex.exe, vision_exe=ex.exe,
                                   source=str(run.demo.video))
        head = 0
        for step in run.steps:
            store.record(sid, head, step.outcome)
            head += int(step.outcome.success)
        if ui_dir is not None:
            from replan.web.extraction import write_vision

            write_vision(ui_dir / "files" / str(sid), ex, run.demo.video, f"demo:{run.task}")

    def rel(p: Path) -> str:
        return str(Path(p).relative_to(folder.parent))

    n_key = sum(len(s.key_instants) for u in ex.keyposes.units for s in u.segments)
    blocks = [Block("h2", f"{run.task.capitalize()} task"),
              Block("p", f"Demonstration video: `{run.demo.video}` ({n_key} key instants)."),
              Block("img", rel(mi)), Block("h3", "SemBT_0, the plan explained"), Block("pre", bt.render(run.sem0)),
              Block("h3", "The vision plan in the twin")]
    blocks += _verdict(run.before[0]) + [Block("img", rel(p)) for p in before]
    for j, step in enumerate(run.steps, start=1):
        blocks.append(Block("h3", f"Request {j}: \u201c{step.request}\u201d"))
        o = step.outcome
        if not o.success:
            blocks.append(Block("p", f"Not applied: {o.error}"))
            continue
        blocks += [Block("li", m) for m in o.messages]
        blocks += [Block("li", f"repair: {r}") for r in o.repairs]
        blocks += [Block("li", f"not understood: {n}") for n in o.not_understood]
        blocks.append(Block("pre", step.diff_text))
    blocks += [Block("h3", "SemBT_N, the refined plan"), Block("pre", bt.render(run.sem_n)),
               Block("h3", "exeBT_N against exeBT_0: the numbers that changed"),
               Block("pre", "\n".join(numeric_changes(ex.exe, run.exe_n))),
               Block("h3", "The refined plan in the twin")]
    blocks += _verdict(run.after[0]) + [Block("p", run.after[0].summary().splitlines()[0])]
    blocks += [Block("img", rel(p)) for p in after]
    return blocks


def to_markdown(title: str, blocks: list[Block]) -> str:
    out = [f"# {title}", ""]
    for b in blocks:
        if b.kind in ("h2", "h3"):
            out += [f"{'#' * int(b.kind[1])} {b.text}", ""]
        elif b.kind == "pre":
            out += ["```", b.text.rstrip(), "```", ""]
        elif b.kind == "img":
            out += [f"![{Path(b.text).stem}]({b.text})", ""]
        elif b.kind == "li":
            out.append(f"- {b.text}")
        else:
            out += ["", b.text, ""]
    return "\n".join(out) + "\n"


def to_html(title: str, blocks: list[Block]) -> str:
    body = []
    in_list = False
    for b in blocks:
        if b.kind == "li" and not in_list:
            body.append("<ul>")
            in_list = True
        if b.kind != "li" and in_list:
            body.append("</ul>")
            in_list = False
        t = html.escape(b.text)
        if b.kind in ("h2", "h3"):
            body.append(f"<{b.kind}>{t}</{b.kind}>")
        elif b.kind == "pre":
            body.append(f"<pre>{t}</pre>")
        elif b.kind == "img":
            body.append(f'<img src="{t}" alt="{html.escape(Path(b.text).stem)}">')
        elif b.kind == "li":
            body.append(f"<li>{t}</li>")
        else:
            t = t.replace("**PASS**", "<b class=pass>PASS</b>").replace("**FAIL**", "<b class=fail>FAIL</b>")
            body.append(f"<p>{t}</p>")
    if in_list:
        body.append("</ul>")
    style = ("body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em}"
             "pre{background:#f4f4f4;padding:.6em;overflow-x:auto}img{max-width:100%;margin:.4em 0}"
             ".pass{color:#176b2c}.fail{color:#a31515}")
    return (f"<!doctype html><html><head><meta charset=utf-8><title>{html.escape(title)}</title>"
            f"<style>{style}</style></head><body><h1>{html.escape(title)}</h1>{''.join(body)}</body></html>\n")
