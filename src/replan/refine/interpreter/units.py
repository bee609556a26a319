"""Units the reader's patterns share: one source for how a request may write seconds."""

SECOND_WORDS = r"s|sec|secs|seconds?"
"""The ways a request writes seconds, as alternatives to splice into a larger group."""
SECONDS = rf"(?:{SECOND_WORDS})"
"""The same as one non-capturing group."""

__all__ = ["SECONDS", "SECOND_WORDS"]
