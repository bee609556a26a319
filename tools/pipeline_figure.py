"""Draw docs/img/pipeline.png, the pipeline figure of the README: ``python tools/pipeline_figure.py``."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

STAGES = [
    ("video.mp4", "one demonstration", "#dfe7f2"),
    ("tracks", "ArUco 6D poses", "#dfe7f2"),
    ("key poses", "mutual information", "#dfe7f2"),
    ("exeBT_0", "behavior tree", "#dfe7f2"),
    ("SemBT_0", "Plan Explainer", "#fbeccc"),
    ("SemBT_N", "refine by talking\n(LLM or offline)", "#fbeccc"),
    ("exeBT_N", "Plan Synthesizer", "#fbeccc"),
    ("twin", "MuJoCo: PASS / FAIL", "#d9f0dc"),
    ("robot", "execute", "#d9f0dc"),
]


def main() -> None:
    fig, ax = plt.subplots(figsize=(13, 2.2), dpi=110)
    ax.set_xlim(0, len(STAGES) * 1.35)
    ax.set_ylim(0, 2)
    ax.axis("off")
    for i, (name, what, colour) in enumerate(STAGES):
        x = 0.1 + i * 1.35
        ax.add_patch(FancyBboxPatch((x, 0.55), 1.05, 0.9, boxstyle="round,pad=0.04", fc=colour, ec="#444"))
        ax.text(x + 0.525, 1.15, name, ha="center", va="center", fontsize=10, weight="bold")
        ax.text(x + 0.525, 0.8, what, ha="center", va="center", fontsize=6.6)
        if i:
            ax.add_patch(FancyArrowPatch((x - 0.26, 1.0), (x - 0.02, 1.0), arrowstyle="-|>", mutation_scale=12))
    ax.annotate("undo / restore", xy=(0.1 + 5 * 1.35 + 0.5, 1.5), xytext=(0.1 + 5 * 1.35 + 0.5, 1.9),
                ha="center", fontsize=8, arrowprops={"arrowstyle": "<->"})
    out = Path(__file__).resolve().parents[1] / "docs" / "img" / "pipeline.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, bbox_inches="tight")
    print("wrote", out)


if __name__ == "__main__":
    main()
