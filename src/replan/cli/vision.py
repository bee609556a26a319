"""CLI of the vision stages: demos generate, track, segment, plan, extract."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from replan.bounds import MAX_BLUR_SIGMA_PX
from replan.cli.common import Deferred, catalog_from, integer, number, seed, writable, write_text

TYPE_CHECKING = False  # typing itself is not imported: building the parser stays cheap
if TYPE_CHECKING:
    from typing import Any


def _warn(warnings: Sequence[str]) -> None:
    for w in warnings:
        print(f"replan: warning: {w}", file=sys.stderr)


def _seg_params(args: argparse.Namespace) -> Any:
    from dataclasses import replace

    from replan.segmentation import SegmentationParams

    changes = {k: getattr(args, k) for k in ("window", "bin_m", "d_th_oo_m", "mi_on_bits",
                                             "min_prominence_bits") if getattr(args, k) is not None}
    return replace(SegmentationParams(), **changes)


def _add_seg_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("segmentation parameters (defaults: the paper's)")
    g.add_argument("--window", type=integer(3, 10_001), help="MI window w [frames, odd] (31)")
    g.add_argument("--bin-m", type=number(0.0, 1.0, low_open=True, unit="m"),
                   help="MI histogram bin width [m] (0.01)")
    g.add_argument("--d-th-oo-m", type=number(0.0, 3.0, low_open=True, unit="m"),
                   help="approach distance threshold [m] (0.10)")
    g.add_argument("--mi-on-bits", type=number(0.0, 64.0, unit="bits"),
                   help="hand-object interaction threshold [bits] (3.0)")
    g.add_argument("--min-prominence-bits", type=number(0.0, 64.0, unit="bits"),
                   help="prominence of an MI minimum [bits] (1.0)")


def _add_track_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--camera", metavar="YAML", help="camera intrinsics (default: the synthetic demos' camera)")
    p.add_argument("--max-gap-s", type=number(0.0, 60.0, unit="s"), default=0.5,
                   help="interpolate tracking gaps up to this long [s] (0 to 60)")
    p.add_argument("--dictionary", default="DICT_4X4_50", help="ArUco dictionary (DICT_4X4_50)")
    p.add_argument("--moving-camera", action="store_true",
                   help="the camera moves: use the table marker frame by frame")


def _tracker(args: argparse.Namespace) -> tuple[Any, Any]:
    from replan.perception import TrackerParams, load_camera

    camera = load_camera(args.camera) if args.camera else None
    return camera, TrackerParams(dictionary=args.dictionary, max_gap_s=args.max_gap_s,
                                 static_camera=not args.moving_camera)


def _write_plan(exe: Any, args: argparse.Namespace) -> None:
    from replan.bt import dumps
    from replan.semantic import encode

    write_text(args.output, dumps(exe))
    print(f"wrote {args.output}")
    if args.sem:
        write_text(args.sem, dumps(encode(exe, catalog_from(args))))
        print(f"wrote {args.sem}")


def cmd_demos_generate(args: argparse.Namespace) -> int:
    from replan.demos import ErrorModel, generate_demo
    from replan.perception.camera import DEFAULT_CAMERA

    errors = ErrorModel.off() if args.no_errors else ErrorModel(blur_sigma_px=args.blur)
    camera = DEFAULT_CAMERA
    if args.width is not None:
        camera = DEFAULT_CAMERA.scaled_to(args.width, round(args.width * DEFAULT_CAMERA.image_height
                                                            / DEFAULT_CAMERA.image_width))
    files = generate_demo(args.task, args.output, args.seed, errors, catalog_from(args), camera=camera)
    truth = files.truth()
    print(f"wrote {files.video} ({truth.n_frames} frames), {files.truth_json}, {files.truth_npz}, "
          f"{files.camera_yaml}")
    return 0


def cmd_demos_path(args: argparse.Namespace) -> int:
    from replan.demos import default_demo

    print(default_demo(args.task, args.seed, errors=not args.no_errors).video)
    return 0


def cmd_track(args: argparse.Namespace) -> int:
    from replan.perception import track_video

    writable(args.output)
    camera, params = _tracker(args)
    tracks = track_video(args.video, catalog_from(args), camera, params)
    tracks.save(args.output)
    _warn(tracks.meta.get("warnings", ()))
    print(f"wrote {args.output}: {tracks.n_frames} frames of {', '.join(tracks.names)} "
          f"(world frame: {tracks.world_frame})")
    return 0


def cmd_segment(args: argparse.Namespace) -> int:
    from replan.segmentation import segment_with_signals
    from replan.segmentation.plot import plot_mi
    from replan.tracks import load_tracks

    writable(args.output, args.plot)
    params = _seg_params(args)
    result = segment_with_signals(load_tracks(args.tracks), catalog_from(args), params)
    result.keyposes.save(args.output)
    _warn(result.keyposes.warnings)
    n = len(result.keyposes.key_instants)
    print(f"wrote {args.output}: {len(result.keyposes.units)} interaction unit(s), {n} key instant(s)")
    if args.plot:
        print(f"wrote {plot_mi(result, args.plot)}")
    return 0


def cmd_plan(args: argparse.Namespace) -> int:
    from replan.planning import plan_from_keyposes
    from replan.segmentation import KeyPoses

    kp = KeyPoses.load(args.keyposes)
    _warn(kp.warnings)
    _write_plan(plan_from_keyposes(kp), args)
    return 0


def cmd_extract(args: argparse.Namespace) -> int:
    from replan.planning import extract
    from replan.segmentation.plot import plot_mi

    writable(args.output, args.sem, args.plot, args.tracks, args.keyposes)
    seg_params = _seg_params(args)
    camera, params = _tracker(args)
    result = extract(args.video, catalog_from(args), camera, params, seg_params)
    _warn(result.warnings)
    if args.tracks:
        result.tracks.save(args.tracks)
        print(f"wrote {args.tracks}")
    if args.keyposes:
        result.keyposes.save(args.keyposes)
        print(f"wrote {args.keyposes}")
    if args.plot:
        print(f"wrote {plot_mi(result.segmentation, args.plot)}")
    _write_plan(result.exe, args)
    return 0


def register(sub: Any) -> None:
    demos = sub.add_parser("demos", help="synthetic demonstration videos with ground truth")
    dsub = demos.add_subparsers(dest="demos_command", metavar="ACTION", required=True)
    tasks = Deferred("replan.demos.tasks", "TASKS")
    from replan.demos.tasks import TASK_SUMMARIES  # names and one line each, no heavy import

    g = dsub.add_parser("generate", help="render a demo video, its ground truth and camera")
    g.add_argument("--task", required=True, choices=tasks, metavar="TASK",
                   help="; ".join(f"{name}: {what}" for name, what in TASK_SUMMARIES.items()).replace("%", "%%"))
    g.add_argument("--seed", type=seed, default=0, help="random seed (0 to 2^32 - 1)")
    g.add_argument("-o", "--output", required=True, metavar="DIR")
    g.add_argument("--no-errors", action="store_true", help="turn the perception-error model off")
    g.add_argument("--blur", type=number(0.0, MAX_BLUR_SIGMA_PX, unit="px"), default=0.0, metavar="SIGMA_PX",
                   help=f"Gaussian blur of the frames [px] (0 to {MAX_BLUR_SIGMA_PX:g})")
    g.add_argument("--width", type=integer(320, 3840), metavar="PX",
                   help="render at this width, 16:9, the camera scaled to it (default 1280 x 720); "
                        "extract a smaller video with --camera DIR/camera.yaml")
    g.set_defaults(func=cmd_demos_generate)
    pth = dsub.add_parser("path", help="print the bundled demo video (generated into the cache on first use)")
    pth.add_argument("--task", required=True, choices=tasks, metavar="TASK", help="%(choices)s")
    pth.add_argument("--seed", type=seed, default=0, help="random seed (0 to 2^32 - 1)")
    pth.add_argument("--no-errors", action="store_true")
    pth.set_defaults(func=cmd_demos_path)

    t = sub.add_parser("track", help="ArUco tracking of a video -> tracks.npz")
    t.add_argument("video")
    t.add_argument("-o", "--output", required=True, metavar="NPZ")
    _add_track_options(t)
    t.set_defaults(func=cmd_track)

    s = sub.add_parser("segment", help="tracks (.npz or mocap .csv) -> keyposes.json")
    s.add_argument("tracks")
    s.add_argument("-o", "--output", required=True, metavar="JSON")
    s.add_argument("--plot", metavar="PNG", help="also draw the MI plot")
    _add_seg_options(s)
    s.set_defaults(func=cmd_segment)

    p = sub.add_parser("plan", help="keyposes.json -> exeBT_0 (BT.CPP XML)")
    p.add_argument("keyposes")
    p.add_argument("-o", "--output", required=True, metavar="XML")
    p.add_argument("--sem", metavar="XML", help="also write the semantic SemBT_0")
    p.set_defaults(func=cmd_plan)

    e = sub.add_parser("extract", help="video -> exeBT_0 in one go (track, segment, plan)")
    e.add_argument("video")
    e.add_argument("-o", "--output", required=True, metavar="XML")
    e.add_argument("--sem", metavar="XML", help="also write the semantic SemBT_0")
    e.add_argument("--plot", metavar="PNG", help="also draw the MI plot")
    e.add_argument("--tracks", metavar="NPZ", help="also save the tracks")
    e.add_argument("--keyposes", metavar="JSON", help="also save the key poses")
    _add_track_options(e)
    _add_seg_options(e)
    e.set_defaults(func=cmd_extract)


__all__ = ["register"]
