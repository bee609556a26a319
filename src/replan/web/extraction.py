"""Video -> plan from the page: a bundled demonstration or an uploaded video, extracted in a
background job (``replan.planning.extract``: tracking, segmentation, planning), then a new
session whose version 0 is the vision plan exeBT_0.

The job also draws the MI plot (``replan.segmentation.plot.plot_mi``) and re-encodes the video
for the browser. It works in ``uploads/<hex>/`` and moves the files into the session's folder
only once the session exists, so a failed extraction leaves no half session behind.
"""

from __future__ import annotations

import json
import shutil
import uuid
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fastapi import UploadFile

from replan.errors import ReplanError
from replan.perception import CameraModel, load_camera

from .context import AppContext
from .errors import WebError
from .jobs import Job, Report
from .media import browser_video
from .sessions import create_from_vision, safe_name
from .uploads import save_video

if TYPE_CHECKING:
    from replan.planning import ExtractionResult
    from replan.segmentation import KeyPoses

DEMO_DESCRIPTIONS = {
    "cleaning": "synthetic video: a hand wipes a tray with a sponge",
    "pouring": "synthetic video: a hand pours water from a jug into a glass",
}


def demos() -> list[dict[str, str]]:
    from replan.demos import TASK_SUMMARIES, TASKS

    return [{"name": t, "description": DEMO_DESCRIPTIONS.get(t, f"synthetic video, {TASK_SUMMARIES[t]}")}
            for t in TASKS]


def _stage_progress(report: Report) -> Any:
    spans = {"track": (0.05, 0.7), "segment": (0.7, 0.75), "plan": (0.75, 0.8)}
    words = {"track": "tracking the markers", "segment": "finding the key instants", "plan": "building the plan"}

    def progress(stage: str, fraction: float) -> None:
        a, b = spans.get(stage, (0.0, 0.8))
        report(a + (b - a) * fraction, words.get(stage, stage))

    return progress


def _extract(ctx: AppContext, work: Path, video: Path, camera: CameraModel | None, name: str, source: str,
             report: Report) -> dict[str, Any]:
    try:
        return _extract_in(ctx, work, video, camera, name, source, report)
    except ReplanError as exc:  # say which video, never where the server keeps it
        raise WebError(str(exc).replace(str(video), f"'{name}'").replace(str(work), "")) from exc
    finally:
        shutil.rmtree(work, ignore_errors=True)


def write_vision(folder: Path, result: ExtractionResult, video: Path, source: str,
                 report: Report | None = None) -> None:
    """The demonstration view's files in ``folder``: ``vision.json``, ``mi.png`` and the video
    re-encoded for the browser. ``folder`` is a session's, ``<session_dir>/files/<id>/`` (so the
    CLI's pipeline can attach its extraction to a session it stores), or a work folder."""
    from replan.segmentation.plot import plot_mi_axes

    def say(fraction: float, message: str) -> None:
        if report is not None:
            report(fraction, message)

    folder.mkdir(parents=True, exist_ok=True)
    say(0.8, "drawing the mutual information")
    panels = plot_mi_axes(result.segmentation, folder / "mi.png")
    say(0.85, "preparing the video for the browser")
    shown, duration_s = browser_video(video, folder, "video", lambda f: say(0.85 + 0.13 * f, "encoding video"))
    vision = {
        "video": shown.name, "mi_plot": "mi.png", "duration_s": duration_s,
        "mi_axes": [asdict(p) for p in panels],
        "key_instants": key_instants(result.keyposes), "warnings": list(result.warnings), "source": source,
    }
    (folder / "vision.json").write_text(json.dumps(vision, indent=1), encoding="utf-8")


def _extract_in(ctx: AppContext, work: Path, video: Path, camera: CameraModel | None, name: str, source: str,
                report: Report) -> dict[str, Any]:
    from replan.planning import extract

    result = extract(video, ctx.catalog, camera=camera, progress=_stage_progress(report))
    shown = work / "shown"
    write_vision(shown, result, video, source, report)
    sid = create_from_vision(ctx, name, source, result.exe)
    folder = ctx.session_folder(sid)
    folder.parent.mkdir(parents=True, exist_ok=True)
    shown.replace(folder)
    return {"session": sid, "warnings": list(result.warnings)}


def key_instants(keyposes: KeyPoses) -> list[dict[str, Any]]:
    """The key instants for the timeline, labelled like the plan: ``TP3`` in the first trajectory,
    ``2:TP1`` for the first target pose of the second one."""
    out = []
    segments = [(u, s) for u in keyposes.units for s in u.segments]
    for n, (unit, seg) in enumerate(segments, start=1):
        for i, k in enumerate(seg.key_instants, start=1):
            label = f"TP{i}" if n == 1 else f"{n}:TP{i}"
            out.append({"t_s": round(float(k.time_s), 3), "label": label, "kind": k.kind,
                        "trajectory": n, "index": i, "object": unit.obj})
    return out


def _work_folder(ctx: AppContext) -> tuple[str, Path]:
    token = uuid.uuid4().hex
    folder = ctx.root / "uploads" / token
    folder.mkdir(parents=True, exist_ok=True)
    return token, folder


def start_demo(ctx: AppContext, name: str) -> Job:
    from replan.demos import TASKS, default_demo

    if name not in TASKS:
        raise WebError(f"unknown demonstration '{name}'; known: {', '.join(TASKS)}")
    token, work = _work_folder(ctx)

    def run(report: Report) -> dict[str, Any]:
        report(0.0, "rendering the demonstration video (first time only)")
        files = default_demo(name)
        return _extract(ctx, work, files.video, load_camera(files.camera_yaml), f"{name} demo", f"demo:{name}",
                        report)

    return ctx.jobs.submit("extract", f"upload:{token}", run)


async def start_upload(ctx: AppContext, file: UploadFile) -> Job:
    """Check and store the upload (size, magic bytes, a video stream), then extract in a job."""
    token, work = _work_folder(ctx)
    try:
        video = await save_video(file, work, ctx.config.max_video_bytes)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    name = safe_name(file.filename or "video", "video")
    return ctx.jobs.submit("extract", f"upload:{token}",
                           lambda report: _extract(ctx, work, video, None, name, f"video:{name}", report))
