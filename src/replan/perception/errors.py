"""Errors of the perception stage."""

from __future__ import annotations

from replan.errors import ReplanError


class PerceptionError(ReplanError):
    """A video cannot be read, or what it shows cannot be tracked."""
