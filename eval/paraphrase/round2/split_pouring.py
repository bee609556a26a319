"""Split round 2 of the pouring paraphrase suite into its development and held-out halves.

Reads ``all-pouring.yaml`` (the single source, next to this script) and writes
``dev/pouring.yaml`` and ``heldout/pouring.yaml``, as
:func:`replan.eval.paraphrase_split.split_pouring` describes (both halves checked with the suite's
own loader). Run from the repository root::

    PYTHONPATH=src python eval/paraphrase/round2/split_pouring.py
"""

from __future__ import annotations

from replan.eval.paraphrase_split import split_pouring

ROUND = 2
SEED = 20261217

HEADER = """\
# replan paraphrase suite, round 2: pouring from a jug into a glass ({half} half).
# Written by eval/paraphrase/round2/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# {role}
# Split: the cases of each category were shuffled with random.Random({seed}) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; about 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); the jug hits the glass
"""
"""Round 2's own header: its start-plan lines differ from those of the later rounds
(``POURING_HEADER``)."""

if __name__ == "__main__":
    split_pouring(__file__, ROUND, SEED, HEADER)
