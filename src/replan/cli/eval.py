"""``replan eval``: run evaluation files with a backend; the paper's files are reported next to the
paper, the paraphrase suite's per category (correct, asked, refused, silently wrong, not applied)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from functools import partial
from pathlib import Path

from .common import Deferred, catalog_from, writable, write_text
from .refine import add_backend_args, backend_options

PHYSICS_CHOICES = Deferred("replan.eval", "PHYSICS_CHOICES")


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("eval", help="run an evaluation file (shared/eval/*.yaml, eval/paraphrase/*/*.yaml) "
                                    "and judge the plans")
    p.add_argument("files", type=Path, nargs="+", metavar="FILE",
                   help="evaluation YAML(s): a user study (subjects), cases (requests) or a paraphrase-suite file")
    add_backend_args(p)
    p.add_argument("--physics", choices=PHYSICS_CHOICES, default="auto", metavar="WHERE",
                   help="judge force, contact and volume in the digital twin: %(choices)s "
                        "(default auto: when installed)")
    p.add_argument("--out", type=Path, help="folder for NAME.md and NAME.json")
    p.add_argument("--report", type=Path,
                   help="one Markdown file with every suite, e.g. docs/evaluation.md")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                   help="progress bar on stderr (default: on a terminal)")
    p.set_defaults(func=cmd_eval)


def cmd_eval(args: argparse.Namespace) -> int:
    from replan.eval import physics_judge, run_suite, to_json, to_markdown
    from replan.eval.paraphrase import ParaphraseSuite, load_eval_file
    from replan.eval.paraphrase_report import combined_markdown, plot_paraphrase, suite_section
    from replan.eval.paraphrase_report import to_json as para_json
    from replan.eval.paraphrase_report import to_markdown as para_markdown
    from replan.eval.paraphrase_runner import ParaphraseRun, run_paraphrase
    from replan.eval.plot import plot_suite
    from replan.refine.backend import default_registry

    writable(args.report)
    writable(args.out, folder=True)
    catalog = catalog_from(args)
    suites = [load_eval_file(f) for f in args.files]
    backend = default_registry().create(args.backend, backend_options(args))
    judge = physics_judge(args.physics)
    parts: list[str] = []
    runs: list[ParaphraseRun] = []
    rounds: list[int] = []
    last_of_half: dict[tuple[int, str], int] = {}
    for suite in suites:
        draw: Callable[[Path], Path]
        if isinstance(suite, ParaphraseSuite):
            run = run_paraphrase(suite, backend, catalog, judge, send_history=args.history, progress=args.progress)
            runs.append(run)
            rounds.append(suite.round)
            last_of_half[(suite.round, run.half)] = len(parts)
            markdown, js = para_markdown(run), para_json(run)
            draw = partial(plot_paraphrase, run)
        else:
            result = run_suite(suite, backend, catalog, judge, send_history=args.history, progress=args.progress)
            markdown, js = to_markdown(result), to_json(result)
            draw = partial(plot_suite, result)
        sys.stdout.write(markdown)
        if args.report:
            figure = draw(args.report.parent / "img" / f"eval-{suite.name}.png")
            title, _, rest = markdown.partition("\n")
            markdown = f"{title}\n\n![{suite.name}](img/{figure.name})\n{rest}"
        parts.append(markdown)
        if args.out:
            md = write_text(args.out / f"{suite.name}.md", markdown)
            jf = write_text(args.out / f"{suite.name}.json", js)
            print(f"wrote {md} and {jf}", file=sys.stderr)
    for (rnd, half), last in sorted(last_of_half.items(), key=lambda item: -item[1]):  # later ones first
        same = [r for r, n in zip(runs, rounds, strict=True) if r.half == half and n == rnd]
        if len(same) > 1:
            combined = combined_markdown(same, rnd)
            sys.stdout.write("\n" + combined)
            parts.insert(last + 1, combined)
    if args.report:
        files = " ".join(str(f) for f in args.files)
        with_paper = len(runs) < len(suites)
        title = ("Evaluation: the paper's experiments and the paraphrase suite" if runs and with_paper
                 else "Paraphrase suite" if runs else "Evaluation against the paper")
        header = (
            f"# {title}\n\n"
            f"Backend: `{backend.name}`; physics: `{args.physics}`. Regenerate with:\n\n"
            f"```\nreplan eval {files} --backend {args.backend} --report {args.report}\n```\n\n"
        )
        if runs:  # the suite's explanation before its first table
            first = next(k for k, part in enumerate(parts) if part.startswith("# Paraphrase suite"))
            parts.insert(first, suite_section())
        write_text(args.report, header + "\n".join(parts))
        print(f"wrote {args.report}", file=sys.stderr)
    return 0
