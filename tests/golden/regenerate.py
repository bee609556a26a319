"""Regenerate the golden XML files ON PURPOSE only: ``python tests/golden/regenerate.py``.

Never run this to make a failing test pass; a golden diff is a format change to review.
"""

from pathlib import Path

from replan import bt
from replan.examples import EXAMPLE_NAMES, example

HERE = Path(__file__).parent

if __name__ == "__main__":
    for name in EXAMPLE_NAMES:
        ex = example(name)
        (HERE / f"{name}.exe.xml").write_text(bt.dumps(ex.exe), encoding="utf-8")
        (HERE / f"{name}.sem.xml").write_text(bt.dumps(ex.sem), encoding="utf-8")
        print("wrote", name)
