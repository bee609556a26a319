"""Test-wide setup: the suite never writes into the user's own data directory.

``replan refine`` and the web page keep sessions in ``$XDG_DATA_HOME/replan/sessions.db``
(``~/.local/share/replan`` by default). Tests that run the CLI without ``--session`` would otherwise
add to, or migrate, the person's real session store; a store written by a newer replan would also
make an older checkout's tests fail. One temporary data directory for the whole run instead.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator

import pytest


@pytest.fixture(autouse=True, scope="session")
def _private_data_home() -> Iterator[None]:
    before = os.environ.get("XDG_DATA_HOME")
    with tempfile.TemporaryDirectory(prefix="replan-test-data-") as d:
        os.environ["XDG_DATA_HOME"] = d
        try:
            yield
        finally:
            if before is None:
                os.environ.pop("XDG_DATA_HOME", None)
            else:
                os.environ["XDG_DATA_HOME"] = before
