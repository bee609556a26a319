"""Draw docs/img/labels.png: how the Plan Explainer labels the cleaning-vision plan.

``python tools/labels_figure.py``
"""

from pathlib import Path

from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from replan.catalog import Catalog
from replan.examples import example
from replan.semantic import EncoderParams


def main() -> None:
    catalog = Catalog.builtin()
    ex = example("cleaning-vision", catalog)
    exe = ex.exe.trajectories()[0][1]
    sem = ex.sem.trajectories()[0][1]
    fig = Figure(figsize=(10, 3.6))
    top, side = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.25, 1]})
    top.add_patch(Rectangle((-0.2, -0.15), 0.4, 0.3, fc="#dfe7f2", ec="#446"))
    for name, (x, y, _) in catalog.get("tray").interaction_points.items():
        top.plot(x, y, "s", color="#446", ms=5)
        top.annotate(name, (x, y), textcoords="offset points", xytext=(0, -11), ha="center", fontsize=6.5)
    for i, (w, s) in enumerate(zip(exe.waypoints, sem.waypoints, strict=True), start=1):
        T = w.target.matrix
        ip = catalog.ip_position("tray", s.target.ip)
        top.plot(T[0, 3], T[1, 3], "o", color="#d62728", ms=6)
        top.plot([T[0, 3], ip[0]], [T[1, 3], ip[1]], color="#d62728", lw=0.8)
        top.annotate(f"TP{i}", (T[0, 3], T[1, 3]), textcoords="offset points", xytext=(6, 4), fontsize=8,
                     color="#d62728")
    top.set_aspect("equal")
    top.set_xlim(-0.27, 0.27)
    top.set_ylim(-0.2, 0.2)
    top.set_title("1. position: the nearest interaction point (top view)", fontsize=9)
    top.set_xlabel("x [m]")
    top.set_ylabel("y [m]")
    z_th = EncoderParams().z_th_m
    side.axhspan(-z_th, z_th, color="#d9f0dc", label=f"touching (|dz| <= {z_th:.2f} m)")
    for i, (w, s) in enumerate(zip(exe.waypoints, sem.waypoints, strict=True), start=1):
        dz = w.target.matrix[2, 3] - catalog.ip_position("tray", s.target.ip)[2]
        side.bar(i, dz, color="#d62728" if s.target.vertical != "touching" else "#2e9a4a", width=0.5)
        side.annotate(s.target.vertical, (i, dz), textcoords="offset points",
                      xytext=(0, 4 if dz > 0 else -11), ha="center", fontsize=8)
    side.axhline(0, color="0.3", lw=0.8)
    side.set_xticks(range(1, len(exe.waypoints) + 1), [f"TP{i}" for i in range(1, len(exe.waypoints) + 1)])
    side.set_ylabel("dz = z_sponge - z_IP [m]")
    side.set_title("2. vertical: dz against z_th (wrong heights from vision)", fontsize=9)
    side.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    out = Path(__file__).resolve().parents[1] / "docs" / "img" / "labels.png"
    fig.savefig(out, dpi=90)
    print("wrote", out)


if __name__ == "__main__":
    main()
