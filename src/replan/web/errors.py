"""Errors of the web UI; each becomes an HTTP answer with one clear ``detail`` line."""

from __future__ import annotations

from replan.errors import ReplanError


class WebError(ReplanError):
    """A request the server refuses; ``status`` is the HTTP status code to answer with."""

    status: int = 400

    def __init__(self, message: str, status: int | None = None) -> None:
        if status is not None:
            self.status = status
        super().__init__(message)


class NotFoundError(WebError):
    """A session, version, job or file that does not exist."""

    status = 404


class UploadError(WebError):
    """An upload that is too large or not of an accepted type."""

    status = 415


class TooLargeError(UploadError):
    status = 413


class VoiceError(WebError):
    """Audio that cannot be decoded or transcribed."""

    status = 422


class BusyError(WebError):
    """A job of the same kind is already running for the session."""

    status = 409
