"""Bundled example plans (the paper's situations), generated from the catalog."""

from .plans import EXAMPLE_NAMES, Example, example

__all__ = ["EXAMPLE_NAMES", "Example", "example"]
