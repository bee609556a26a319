"""Errors of the digital twin."""

from __future__ import annotations

from replan.errors import ReplanError


class SimError(ReplanError):
    """A plan or a scene cannot be simulated (semantic targets, unknown objects, bad parameters)."""


__all__ = ["SimError"]
