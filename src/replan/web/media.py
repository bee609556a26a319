"""Videos for the browser: any container PyAV reads, re-encoded at most 640 px wide as H.264 in MP4
(x264 ``ultrafast``, ~1 s for a 17 s demo on two cores), or VP8 in WebM where this PyAV has no x264.

Demonstration videos are often MPEG-4 Part 2 (OpenCV's ``mp4v``), which browsers do not play.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from .errors import UploadError

MAX_WIDTH_PX = 640
ENCODERS: tuple[tuple[str, str, str, dict[str, str]], ...] = (
    ("libx264", "mp4", ".mp4", {"preset": "ultrafast", "crf": "28"}),
    ("libvpx", "webm", ".webm", {"deadline": "realtime", "cpu-used": "16"}),
)


def _encoder() -> tuple[str, str, str, dict[str, str]]:
    import av

    for entry in ENCODERS:
        try:
            av.codec.Codec(entry[0], "w")
        except Exception:  # this PyAV build lacks the encoder
            continue
        return entry
    raise UploadError("this PyAV has neither libx264 nor libvpx; cannot prepare the video for the browser")


def browser_video(src: Path, folder: Path, stem: str = "video",
                  progress: Callable[[float], None] | None = None) -> tuple[Path, float]:
    """Write ``folder/<stem>.mp4`` (or ``.webm``) from ``src``; return its path and duration [s]."""
    import av

    codec, fmt, suffix, options = _encoder()
    dst = folder / f"{stem}{suffix}"
    part = folder / f"{stem}.part"
    try:
        with av.open(str(src)) as inp:
            if not inp.streams.video:
                raise UploadError("the file has no video stream")
            vin = inp.streams.video[0]
            rate = vin.average_rate or 30
            width = min(MAX_WIDTH_PX, vin.codec_context.width) // 2 * 2
            height = round(vin.codec_context.height * width / vin.codec_context.width) // 2 * 2
            total = vin.frames or 0
            container_options = {"movflags": "+faststart"} if fmt == "mp4" else {}
            with av.open(str(part), "w", format=fmt, options=container_options) as out:
                vout: Any = out.add_stream(codec, rate=rate)
                vout.width, vout.height, vout.pix_fmt = width, height, "yuv420p"
                vout.options = dict(options)
                n = 0
                for frame in inp.decode(vin):
                    for packet in vout.encode(frame.reformat(width=width, height=height, format="yuv420p")):
                        out.mux(packet)
                    n += 1
                    if progress is not None and total and n % 30 == 0:
                        progress(min(n / total, 1.0))
                for packet in vout.encode(None):
                    out.mux(packet)
        part.replace(dst)
    except UploadError:
        raise
    except Exception as exc:  # PyAV's error family
        raise UploadError(f"cannot read the video: {exc}") from exc
    finally:
        part.unlink(missing_ok=True)
    return dst, float(n / rate)
