"""CSV import for motion-capture data (one row per body per sample, long format).

Columns (header required, any order, extra columns ignored)::

    t_s, object, x_m, y_m, z_m, qx, qy, qz, qw

``t_s`` is the sample time [s]; rows with the same ``t_s`` form one frame; ``object`` is a
catalog name (the hand included); position in metres and orientation as a unit quaternion
(scalar last) of the body frame in the world frame. A body missing from a frame is invalid
there. Lines starting with ``#`` are comments.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from .trackset import TrackError, TrackSet

CSV_COLUMNS = ("t_s", "object", "x_m", "y_m", "z_m", "qx", "qy", "qz", "qw")
MAX_CSV_ROWS = 5_000_000


def load_csv(path: str | Path, world_frame: str = "world") -> TrackSet:
    """A :class:`TrackSet` from a long-format CSV file (see the module docstring)."""
    p = Path(path)
    try:
        with p.open(newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(line for line in f if not line.lstrip().startswith("#")))
    except OSError as exc:
        raise TrackError(f"cannot read {p}: {exc.strerror}") from exc
    except (UnicodeDecodeError, csv.Error) as exc:
        raise TrackError(f"{p} is not a CSV text file: {exc}") from exc
    if not rows:
        raise TrackError(f"{p}: no data rows; expected columns {', '.join(CSV_COLUMNS)}")
    if len(rows) > MAX_CSV_ROWS:
        raise TrackError(f"{p}: more than {MAX_CSV_ROWS} rows")
    missing = [c for c in CSV_COLUMNS if c not in rows[0]]
    if missing:
        raise TrackError(f"{p}: missing column(s) {', '.join(missing)}; "
                         f"expected {', '.join(CSV_COLUMNS)}")
    try:
        t = np.array([float(r["t_s"]) for r in rows])
        names = [str(r["object"]).strip() for r in rows]
        xyz = np.array([[float(r[c]) for c in ("x_m", "y_m", "z_m")] for r in rows])
        quat = np.array([[float(r[c]) for c in ("qx", "qy", "qz", "qw")] for r in rows])
    except (TypeError, ValueError) as exc:
        raise TrackError(f"{p}: a value is not a number: {exc}") from exc
    norms = np.linalg.norm(quat, axis=1)
    bad = np.flatnonzero(~np.isfinite(norms) | (norms < 1e-9) | ~np.all(np.isfinite(xyz), axis=1))
    if len(bad):
        raise TrackError(f"{p}: invalid pose on data row {int(bad[0]) + 1} (zero or non-finite)")
    times, frame_of_row = np.unique(t, return_inverse=True)
    objects = list(dict.fromkeys(names))
    P = np.full((len(objects), len(times), 4, 4), np.nan)
    V = np.zeros((len(objects), len(times)), dtype=bool)
    R = Rotation.from_quat(quat / norms[:, None]).as_matrix()
    for k, name in enumerate(objects):
        rows_k = np.flatnonzero(np.array(names) == name)
        frames = frame_of_row[rows_k]
        if len(np.unique(frames)) != len(frames):
            raise TrackError(f"{p}: '{name}' appears twice at the same t_s")
        P[k, frames] = np.eye(4)
        P[k, frames, :3, :3] = R[rows_k]
        P[k, frames, :3, 3] = xyz[rows_k]
        V[k, frames] = True
    meta = {"source": str(p), "kind": "csv"}
    return TrackSet(times, tuple(objects), P, V, V.copy(), world_frame, meta)
