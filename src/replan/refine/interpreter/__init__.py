"""The offline natural-language interpreter (the ``interpreter`` backend)."""

from .backend import Interpretation, InterpreterBackend

__all__ = ["Interpretation", "InterpreterBackend"]
