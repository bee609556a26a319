"""Split round 4 of the pouring paraphrase suite into its development and held-out halves.

Reads ``all-pouring.yaml`` (the single source, next to this script) and writes
``dev/pouring.yaml`` and ``heldout/pouring.yaml``, as
:func:`replan.eval.paraphrase_split.split_pouring` describes (both halves checked with the suite's
own loader). Run from the repository root::

    PYTHONPATH=src python eval/paraphrase/round4/split_pouring.py
"""

from __future__ import annotations

from replan.eval.paraphrase_split import split_pouring

ROUND = 4
SEED = 20261219

if __name__ == "__main__":
    split_pouring(__file__, ROUND, SEED)
