"""Checks on uploaded files: size limits, container sniffing from magic bytes, XML plans.

The extension and the browser's ``Content-Type`` are never trusted; what decides is the first
bytes of the file (and, for videos, PyAV finding a video stream in it).
"""

from __future__ import annotations

from pathlib import Path

from fastapi import UploadFile

from replan.bt.safexml import check_untrusted
from replan.errors import XMLSecurityError

from .errors import TooLargeError, UploadError

CHUNK_BYTES = 1 << 20

_VIDEO_MAGIC: tuple[tuple[str, int, bytes], ...] = (
    ("mp4", 4, b"ftyp"),
    ("webm", 0, b"\x1a\x45\xdf\xa3"),
    ("avi", 8, b"AVI "),
)
VIDEO_SUFFIX = {"mp4": ".mp4", "webm": ".webm", "avi": ".avi"}


def sniff_video(head: bytes) -> str:
    """The video container from the first bytes: mp4 (also MOV), webm (also MKV) or avi."""
    for name, offset, magic in _VIDEO_MAGIC:
        if head[offset : offset + len(magic)] == magic and (name != "avi" or head[:4] == b"RIFF"):
            return name
    raise UploadError(
        "this file is not a video replan can read: expected MP4/MOV, WebM/MKV or AVI "
        f"(its first bytes are {head[:12].hex() or 'empty'})"
    )


async def read_limited(upload: UploadFile, max_bytes: int, what: str) -> bytes:
    """The whole upload in memory, refusing more than ``max_bytes``."""
    chunks: list[bytes] = []
    size = 0
    while chunk := await upload.read(CHUNK_BYTES):
        size += len(chunk)
        if size > max_bytes:
            raise TooLargeError(f"the {what} is larger than the limit of {max_bytes} bytes")
        chunks.append(chunk)
    return b"".join(chunks)


async def save_video(upload: UploadFile, folder: Path, max_bytes: int) -> Path:
    """Stream a video upload to ``folder/video.<ext>`` after sniffing; return the path.

    The file name is chosen here, never taken from the request."""
    head = await upload.read(64)
    container = sniff_video(head)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"video{VIDEO_SUFFIX[container]}"
    part = path.with_suffix(".part")
    size = len(head)
    try:
        with part.open("wb") as f:
            f.write(head)
            while chunk := await upload.read(CHUNK_BYTES):
                size += len(chunk)
                if size > max_bytes:
                    raise TooLargeError(f"the video is larger than the limit of {max_bytes} bytes")
                f.write(chunk)
        probe_video(part)
        part.replace(path)
    finally:
        part.unlink(missing_ok=True)
    return path


def probe_video(path: Path) -> None:
    """Open the file with PyAV and insist on a decodable video stream."""
    import av

    try:
        with av.open(str(path)) as container:
            if not container.streams.video:
                raise UploadError("the file has no video stream")
    except UploadError:
        raise
    except Exception as exc:  # PyAV's error family
        raise UploadError(f"the file looks like a video but cannot be opened: {exc}") from exc


def check_xml_upload(data: bytes, max_bytes: int) -> str:
    """The text of an uploaded plan, refusing oversized documents, DTDs and entities."""
    if len(data) > max_bytes:
        raise TooLargeError(f"the plan file is {len(data)} bytes, above the limit of {max_bytes} bytes")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        raise UploadError("the plan file is not UTF-8 text (expected BT.CPP XML)") from None
    try:
        return check_untrusted(text, max_bytes)
    except XMLSecurityError as exc:
        raise UploadError(str(exc), status=400) from exc
