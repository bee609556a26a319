"""Refinement subcommands: ``refine`` (one-shot), ``chat`` (a terminal loop) and ``session``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from replan.errors import ReplanError

from .common import Deferred, catalog_from, resolve, write_text

TYPE_CHECKING = False  # typing itself is not imported: building the parser stays cheap
if TYPE_CHECKING:
    from replan import bt
    from replan.catalog import Catalog
    from replan.refine.backend import BackendOptions
    from replan.refine.refiner import Refiner
    from replan.refine.session import SessionStore

MODES = Deferred("replan.refine.backend", "MODES")
DEFAULT_STORE = Deferred("replan.refine.session", "default_store_path", call=True)

EXIT_QUESTION = 3
"""``replan refine`` asked a question instead of applying a request (nothing written)."""
EXIT_REFUSED = 4
"""``replan refine`` refused a request as out of scope (nothing written)."""


def add_backend_args(p: argparse.ArgumentParser) -> None:
    """--backend, --mode, --llm-config, --backend-option, --history (shared with ``replan eval``)."""
    p.add_argument("--backend", default="interpreter",
                   help="refinement backend (built in: interpreter, openai, scripted; default interpreter)")
    p.add_argument("--mode", choices=MODES, default="xml", metavar="MODE",
                   help="what an LLM answers (%(choices)s): the whole SemBT (xml, the paper's) "
                        "or edit operations (edits)")
    p.add_argument("--llm-config", type=Path, help="YAML with base_url, model, api_key_env, timeout_s, ...")
    p.add_argument("--backend-option", action="append", default=[], metavar="KEY=VALUE",
                   help="backend-specific setting (repeatable), e.g. answers=FILE.json for scripted")
    p.add_argument("--history", action="store_true", help="also send the earlier requests of the session")


def _backend_args(p: argparse.ArgumentParser) -> None:
    add_backend_args(p)
    p.add_argument("--vision", type=Path, help="the vision exeBT_0 (to store each version's exeBT)")
    p.add_argument("--store", type=Path, default=DEFAULT_STORE,
                   help="session database (default %(default)s)")


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser("refine", help="refine a plan with one or more requests, print the diffs and repairs",
                       description="Exit status: 0 all applied; 1 a request failed; 3 the backend asked a "
                                   "question (nothing after it is read, -o/--exe-out are not written); 4 a "
                                   "request was refused as out of scope (nothing is written).")
    p.add_argument("plan", type=Path, help="SemBT to refine (an exeBT is explained first and used as vision)")
    p.add_argument("-r", "--request", action="append", default=[], required=True,
                   help="a request (repeatable)")
    p.add_argument("-o", "--out", type=Path, help="write the refined SemBT here")
    p.add_argument("--exe-out", type=Path, help="write the refined exeBT here (needs a vision plan)")
    p.add_argument("--dry-run", action="store_true", help="print the prompt and its size; call nothing")
    _backend_args(p)
    p.set_defaults(func=cmd_refine)

    p = sub.add_parser("chat", help="refine a plan in a terminal conversation (reads stdin)")
    p.add_argument("plan", type=Path, help="SemBT to refine (an exeBT is explained first and used as vision)")
    p.add_argument("-o", "--out", type=Path, help="default path of 'save'")
    _backend_args(p)
    p.set_defaults(func=cmd_chat)

    p = sub.add_parser("session", help="inspect stored refinement sessions")
    store = argparse.ArgumentParser(add_help=False)
    store.add_argument("--store", type=Path, default=DEFAULT_STORE,
                   help="session database (default %(default)s)")
    s = p.add_subparsers(dest="session_command", metavar="ACTION", required=True)
    q = s.add_parser("list", help="every session with its head version", parents=[store])
    q.set_defaults(func=cmd_session_list)
    q = s.add_parser("show", help="a session's versions and requests, and one version's plan", parents=[store])
    q.add_argument("id", type=int)
    q.add_argument("--version", type=int, help="plan to print (default: the head)")
    q.set_defaults(func=cmd_session_show)
    q = s.add_parser("diff", help="differences between two versions (default: the last change)", parents=[store])
    q.add_argument("id", type=int)
    q.add_argument("a", type=int, nargs="?")
    q.add_argument("b", type=int, nargs="?")
    q.add_argument("--json", action="store_true", help="print the diff as JSON data")
    q.set_defaults(func=cmd_session_diff)
    q = s.add_parser("export", help="everything about a session as JSON", parents=[store])
    q.add_argument("id", type=int)
    q.add_argument("-o", "--out", type=Path, help="JSON file (stdout if omitted)")
    q.set_defaults(func=cmd_session_export)


# ----------------------------------------------------------------------------- shared


def _store(args: argparse.Namespace) -> SessionStore:
    from replan.refine.session import SessionStore

    return SessionStore(resolve(args.store))


def backend_options(args: argparse.Namespace) -> BackendOptions:
    from replan.refine.backend import BackendError, BackendOptions

    extra = {}
    for item in args.backend_option:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise BackendError(f"--backend-option wants KEY=VALUE, got '{item}'")
        extra[key.strip()] = value.strip()
    return BackendOptions(mode=args.mode, llm_config=args.llm_config, extra=extra)


def _load_plans(args: argparse.Namespace, catalog: Catalog) -> tuple[bt.BehaviorTree, bt.BehaviorTree | None]:
    """The SemBT to refine and the vision exeBT_0 (from --vision, or the input when it is numeric)."""
    from replan import bt
    from replan.semantic import encode

    plan = bt.load(args.plan)
    vision = bt.load(args.vision) if args.vision else None
    if plan.is_numeric:
        vision = vision or plan
        plan = encode(plan, catalog)
    if vision is not None and not vision.is_numeric:
        raise ReplanError(f"{args.vision} holds semantic labels; --vision needs the exeBT_0")
    return plan, vision


def _refiner(args: argparse.Namespace, catalog: Catalog, vision: bt.BehaviorTree | None) -> Refiner:
    from replan.pipeline.plan_check import plan_check_for
    from replan.refine.backend import default_registry
    from replan.refine.refiner import Refiner
    from replan.semantic import encode

    backend = default_registry().create(args.backend, backend_options(args))
    vision_sem = encode(vision, catalog) if vision is not None else None
    check = plan_check_for(vision, catalog) if vision is not None else None  # the twin predicts spills
    return Refiner(backend, catalog, vision_exe=vision, vision_sem=vision_sem, send_history=args.history,
                   check=check)


def _start(store: SessionStore, args: argparse.Namespace, refiner: Refiner, plan: bt.BehaviorTree,
           vision: bt.BehaviorTree | None) -> int:
    sid = store.create_session(args.plan.name, plan, exe=refiner.decode(plan), vision_exe=vision,
                               source=str(args.plan))
    print(f"session {sid} in {store.path}", file=sys.stderr)
    return sid


# ----------------------------------------------------------------------------- refine and chat


def cmd_refine(args: argparse.Namespace) -> int:
    from replan import bt
    from replan.refine.backend import OutcomeKind
    from replan.refine.chat import describe_outcome
    from replan.refine.prompt import build_prompt, load_guidelines

    catalog = catalog_from(args)
    plan, vision = _load_plans(args, catalog)
    if args.dry_run:
        history: list[str] = []
        for request in args.request:
            prompt = build_prompt(plan, request, catalog, args.mode, history if args.history else ())
            print(prompt.text())
            print(f"\n[prompt: {len(prompt.text())} characters, about {prompt.token_estimate} tokens, "
                  f"guidelines v{prompt.guidelines_version}, mode {args.mode}]")
            history.append(request)
        return 0
    if args.exe_out and vision is None:
        raise ReplanError("--exe-out needs a vision plan: give --vision EXE0.xml or refine an exeBT")
    refiner = _refiner(args, catalog, vision)
    failures = 0
    stopped: OutcomeKind | None = None
    with _store(args) as store:
        sid = _start(store, args, refiner, plan, vision)
        for k, request in enumerate(args.request, start=1):
            head = store.head(sid)
            done = [r.text for r in store.requests(sid) if r.status == "ok"]
            outcome = refiner.refine(head.sem, request, done)
            record = store.record(sid, head.number, outcome, mode=args.mode,
                                  guidelines_version=load_guidelines().version)
            print(f"request {k}: {request}")
            print(describe_outcome(outcome))
            failures += not outcome.success
            if record.version is not None:
                print(f"(session {sid}, version {record.version})")
            if outcome.kind in (OutcomeKind.QUESTION, OutcomeKind.REFUSED):
                stopped = outcome.kind
                left = len(args.request) - k
                if left:
                    print(f"{left} later request(s) not read: they may depend on the answer")
                break
        final = store.head(sid)
    if stopped is not None:
        print(f"nothing written; answer with 'replan chat' or rephrase the request (session {sid})",
              file=sys.stderr)
        return EXIT_QUESTION if stopped is OutcomeKind.QUESTION else EXIT_REFUSED
    if args.out:
        write_text(args.out, bt.dumps(final.sem))
        print(f"wrote {args.out}", file=sys.stderr)
    if args.exe_out and final.exe_xml is not None:
        write_text(args.exe_out, final.exe_xml)
        print(f"wrote {args.exe_out}", file=sys.stderr)
    return 1 if failures else 0


def cmd_chat(args: argparse.Namespace) -> int:
    from replan.refine.chat import Conversation

    catalog = catalog_from(args)
    plan, vision = _load_plans(args, catalog)
    refiner = _refiner(args, catalog, vision)
    with _store(args) as store:
        sid = _start(store, args, refiner, plan, vision)
        talk = Conversation(refiner, store, sid, sys.stdout, mode=args.mode, write=write_text,
                            default_save=args.out)
        talk.say(f"refining {args.plan} with {refiner.backend.name}; type 'help' for the commands")
        talk.handle("show")
        interactive = sys.stdin.isatty()
        while True:
            if interactive:
                sys.stdout.write("> ")
                sys.stdout.flush()
            line = sys.stdin.readline()
            if not line or not talk.handle(line):
                break
    return 0


# ----------------------------------------------------------------------------- session


def cmd_session_list(args: argparse.Namespace) -> int:
    with _store(args) as store:
        sessions = store.sessions()
        if not sessions:
            print(f"no sessions in {store.path}")
        for s in sessions:
            print(f"{s.id:4d}  {s.created_at[:19]}  {s.name}  head v{s.head}, {s.versions} versions, "
                  f"{s.requests} requests")
    return 0


def cmd_session_show(args: argparse.Namespace) -> int:
    from replan import bt

    with _store(args) as store:
        versions = store.versions(args.id)
        for v in versions:
            line = f"version {v.number}: {v.kind}"
            if v.kind in ("undo", "restore"):
                line += f" of version {v.source}"
            if v.request_id is not None:
                r = store.request(v.request_id)
                line += f" <- '{r.text}' ({r.backend})"
            print(line)
        for r in store.requests(args.id):
            answer = f" (answer to request {r.answers})" if r.answers is not None else ""
            if r.question is not None:
                print(f"asked on version {r.base_version}: '{r.text}'{answer}: {r.question.text}")
            elif r.refusal is not None:
                print(f"refused on version {r.base_version}: '{r.text}'{answer}: {r.refusal.text}")
            elif r.status != "ok":
                print(f"failed on version {r.base_version}: '{r.text}' ({r.backend}){answer}: {r.error}")
        shown = store.version(args.id, args.version) if args.version is not None else store.head(args.id)
        print(f"\nplan of version {shown.number}:")
        print(bt.render(shown.sem))
    return 0


def cmd_session_diff(args: argparse.Namespace) -> int:
    import json

    from replan.refine.diff import diff_plans

    with _store(args) as store:
        head = store.head(args.id)
        b = args.b if args.b is not None else head.number
        a = args.a if args.a is not None else max(b - 1, 0)
        d = diff_plans(store.version(args.id, a).sem, store.version(args.id, b).sem)
    if args.json:
        print(json.dumps(d.as_dict(), indent=2, ensure_ascii=False))
    else:
        print(f"version {a} -> {b}:")
        print(d.text())
    return 0


def cmd_session_export(args: argparse.Namespace) -> int:
    import json

    with _store(args) as store:
        text = json.dumps(store.export(args.id), indent=2, ensure_ascii=False) + "\n"
    if args.out:
        write_text(args.out, text)
        print(f"wrote {args.out}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    return 0
