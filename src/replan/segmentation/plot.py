"""The MI plot of a segmentation, like the paper's Fig. 4a / 5a."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .segment import SegmentationResult


def plot_mi(result: SegmentationResult, path: str | Path, dpi: int = 90) -> Path:
    """MI(hand, o_m)(t) raw and smoothed, the o_m to o_bkg window-mean distance on a second
    axis with the threshold d_th_oo, and the key instants; one panel per Interaction Unit's object.

    Uses matplotlib's object API (no pyplot state), so it is safe in a server's worker threads."""
    from matplotlib.figure import Figure

    kp = result.keyposes
    t = result.timestamps_s
    sigs = {s.o_m: s for s in result.signals} or {}
    n = max(len(sigs), 1)
    fig = Figure(figsize=(9, 3.2 * n))
    axes = fig.subplots(n, 1, squeeze=False)
    for ax, (obj, sig) in zip(axes[:, 0], sigs.items(), strict=False):
        ax.plot(t, sig.mi_bits, color="#f5a142", lw=1.0, label=f"MI(hand, {obj})")
        ax.plot(t, sig.mi_smooth_bits, color="#d62728", lw=1.8, label="MI filtered")
        for u in kp.units:
            if u.obj == obj:
                ax.axvspan(u.start_s, u.end_s, color="0.92", zorder=0)
        keys = [k for u in kp.units if u.obj == obj for s in u.segments for k in s.key_instants]
        for i, k in enumerate(keys, start=1):
            ax.plot(k.time_s, sig.mi_smooth_bits[k.frame], "ko", ms=6, zorder=5)
            ax.annotate(f"TP{i}", (k.time_s, sig.mi_smooth_bits[k.frame]), textcoords="offset points",
                        xytext=(0, 8), ha="center", fontsize=8)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("MI [bits]")
        ax.set_ylim(bottom=0)
        handles, labels = ax.get_legend_handles_labels()
        if sig.distance_mean_m is not None and sig.o_bkg is not None:
            ax2 = ax.twinx()
            ax2.plot(t, sig.distance_mean_m, color="#1f77b4", lw=1.5, label=f"mean d({obj}, {sig.o_bkg})")
            ax2.axhline(kp.params.d_th_oo_m, color="#1f77b4", ls=":", lw=1.0,
                        label=f"d_th_oo = {kp.params.d_th_oo_m:.2f} m")
            ax2.set_ylabel("distance [m]", color="#1f77b4")
            finite = sig.distance_mean_m[np.isfinite(sig.distance_mean_m)]
            ax2.set_ylim(0, max(0.3, float(np.percentile(finite, 95)) * 1.1) if len(finite) else 0.3)
            h2, l2 = ax2.get_legend_handles_labels()
            handles, labels = handles + h2, labels + l2
        ax.legend(handles, labels, loc="upper right", fontsize=7, framealpha=0.85)
        ax.set_title(f"{obj}" + (f" on {sig.o_bkg}" if sig.o_bkg else ""), fontsize=10)
    fig.tight_layout()
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(p, dpi=dpi)
    return p
