"""The exception hierarchy of replan: one base, a few specific subclasses per stage.

Every error carries its context as attributes so that callers (the CLI, the web UI, a
refinement loop) can show a precise, one-line message and decide what to do next.
"""

from __future__ import annotations

from collections.abc import Iterable


class ReplanError(Exception):
    """Base class of every error raised on purpose by replan."""


class CatalogError(ReplanError):
    """An object catalog is malformed or does not contain what was asked for."""


class UnknownObjectError(CatalogError):
    """An object name is not in the catalog."""

    def __init__(self, name: str, known: Iterable[str]) -> None:
        self.name = name
        self.known = tuple(sorted(known))
        super().__init__(f"unknown object '{name}'; known: {', '.join(self.known)}")


class UnknownInteractionPointError(CatalogError):
    """An interaction point name is not defined for an object."""

    def __init__(self, name: str, obj: str, known: Iterable[str]) -> None:
        self.name = name
        self.obj = obj
        self.known = tuple(known)
        super().__init__(
            f"unknown interaction point '{name}' for {obj}; known: {', '.join(self.known)}"
        )


class PlanError(ReplanError):
    """A behavior tree is malformed or cannot be turned into a valid plan."""


class XMLSecurityError(PlanError):
    """An XML document was rejected because it could be hostile (entities, DTD, size)."""


class LabelError(PlanError):
    """A semantic target-pose label cannot be read."""

    def __init__(self, label: str, reason: str) -> None:
        self.label = label
        self.reason = reason
        super().__init__(f"cannot read target-pose label '{label}': {reason}")
