"""TrackSet: the 6D poses of the hand and of each object per frame, in one world frame.

The world frame is the table's body frame when the table marker was seen (``world_frame =
"table"``), otherwise the camera frame (``"camera"``); a CSV import names its own frame.
``observed`` says where a pose was measured; ``valid`` adds the frames filled by interpolation
across short gaps. Poses of invalid frames are NaN.
"""

from __future__ import annotations

import json
import zipfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from replan.errors import ReplanError
from replan.geometry import Array

FORMAT_VERSION = 1


class TrackError(ReplanError):
    """A track file is malformed, or a track asked for does not exist."""


@dataclass(frozen=True, eq=False)
class TrackSet:
    """Per-frame poses ``T_world_body`` [m] of named bodies.

    ``poses``: (K, N, 4, 4) for K names and N frames; ``valid`` and ``observed``: (K, N) bool;
    ``timestamps_s``: (N,) increasing. ``meta``: JSON-serialisable notes (source, fps, gaps).
    """

    timestamps_s: Array
    names: tuple[str, ...]
    poses: Array
    valid: np.ndarray
    observed: np.ndarray
    world_frame: str = "table"
    meta: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        n = len(self.timestamps_s)
        k = len(self.names)
        if self.poses.shape != (k, n, 4, 4):
            raise TrackError(f"poses must have shape ({k}, {n}, 4, 4), got {self.poses.shape}")
        for label, mask in (("valid", self.valid), ("observed", self.observed)):
            if mask.shape != (k, n) or mask.dtype != bool:
                raise TrackError(f"{label} must be a ({k}, {n}) bool array")
        if len(set(self.names)) != k:
            raise TrackError(f"track names must be unique, got {self.names}")
        if n > 1 and not np.all(np.diff(self.timestamps_s) > 0):
            raise TrackError("timestamps must be strictly increasing")

    # ------------------------------------------------------------------ constructors
    @classmethod
    def from_poses(cls, timestamps_s: Sequence[float] | Array, poses: Mapping[str, Array],
                   valid: Mapping[str, np.ndarray] | None = None, world_frame: str = "table",
                   meta: Mapping[str, Any] | None = None) -> TrackSet:
        """From a dict name -> (N, 4, 4); ``valid`` defaults to the finite frames."""
        t = np.asarray(timestamps_s, dtype=float)
        names = tuple(poses)
        P = np.stack([np.asarray(poses[n], dtype=float) for n in names]) if names else \
            np.zeros((0, len(t), 4, 4))
        if valid is None:
            V = np.all(np.isfinite(P.reshape(len(names), len(t), 16)), axis=2)
        else:
            V = np.stack([np.asarray(valid[n], dtype=bool) for n in names])
        P = P.copy()
        P[~V] = np.nan
        return cls(t, names, P, V, V.copy(), world_frame, dict(meta or {}))

    # ------------------------------------------------------------------ access
    @property
    def n_frames(self) -> int:
        return len(self.timestamps_s)

    @property
    def fps(self) -> float:
        """The mean frame rate [1/s]."""
        if self.n_frames < 2:
            return float(self.meta.get("fps", 30.0))
        return float((self.n_frames - 1) / (self.timestamps_s[-1] - self.timestamps_s[0]))

    def __contains__(self, name: object) -> bool:
        return name in self.names

    def index(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            raise TrackError(
                f"no track for '{name}'; tracked: {', '.join(self.names) or 'none'}"
            ) from None

    def pose(self, name: str) -> Array:
        """(N, 4, 4) poses of ``name`` in the world frame (NaN where invalid)."""
        return self.poses[self.index(name)]

    def position(self, name: str) -> Array:
        """(N, 3) positions [m] of ``name``'s body origin."""
        return self.poses[self.index(name), :, :3, 3]

    def valid_of(self, name: str) -> np.ndarray:
        return self.valid[self.index(name)]

    def observed_of(self, name: str) -> np.ndarray:
        return self.observed[self.index(name)]

    # ------------------------------------------------------------------ I/O
    def save(self, path: str | Path) -> Path:
        """Write an ``.npz`` file (arrays plus the metadata as JSON)."""
        p = Path(path)
        try:
            p.parent.mkdir(parents=True, exist_ok=True)
            with p.open("wb") as f:
                np.savez_compressed(
                    f, format_version=np.array(FORMAT_VERSION), timestamps_s=self.timestamps_s,
                    names=np.array(self.names, dtype=str), poses=self.poses, valid=self.valid,
                    observed=self.observed, world_frame=np.array(self.world_frame),
                    meta=np.array(json.dumps(dict(self.meta))),
                )
        except OSError as exc:
            raise TrackError(f"cannot write {p}: {exc.strerror}") from exc
        return p

    @classmethod
    def load(cls, path: str | Path) -> TrackSet:
        """Read a file written by :meth:`save`; anything else is a :class:`TrackError`."""
        p = Path(path)
        try:
            with np.load(p, allow_pickle=False) as z:
                version = int(z["format_version"])
                if version != FORMAT_VERSION:
                    raise TrackError(f"{p}: track format {version}, expected {FORMAT_VERSION}")
                names = tuple(str(n) for n in z["names"])
                return cls(
                    np.asarray(z["timestamps_s"], dtype=float), names,
                    np.asarray(z["poses"], dtype=float).reshape(len(names), -1, 4, 4),
                    np.asarray(z["valid"], dtype=bool).reshape(len(names), -1),
                    np.asarray(z["observed"], dtype=bool).reshape(len(names), -1),
                    str(z["world_frame"]), json.loads(str(z["meta"])),
                )
        except OSError as exc:
            raise TrackError(f"cannot read tracks {p}: {exc.strerror or exc}") from exc
        except (KeyError, ValueError, EOFError, zipfile.BadZipFile, json.JSONDecodeError) as exc:
            raise TrackError(f"{p} is not a replan track file (.npz written by 'replan track')") from exc
