"""Split round 3 of the cleaning paraphrase suite into its two halves.

Reads ``all-cleaning.yaml`` (the source: all 130 cases) and writes ``dev/cleaning.yaml`` and
``heldout/cleaning.yaml`` next to it, as :func:`replan.eval.paraphrase_split.split_cleaning`
describes (each case's text block copied as written; both halves read back and checked).

    PYTHONPATH=src python eval/paraphrase/round3/split_cleaning.py
"""

from __future__ import annotations

from replan.eval.paraphrase_split import split_cleaning

ROUND = 3
SEED = 20261218

if __name__ == "__main__":
    split_cleaning(__file__, ROUND, SEED)
