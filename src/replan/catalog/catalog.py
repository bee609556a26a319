"""The object catalog: built-in objects plus user YAML files, looked up by name."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from replan.errors import CatalogError, UnknownInteractionPointError, UnknownObjectError
from replan.geometry import Array, pose_from_euler
from replan.safeyaml import load_yaml_file, load_yaml_text

from .schema import CatalogFile, MarkerSpec, ObjectSpec
from .surface import SurfaceGrid

MAX_CATALOG_BYTES = 1_000_000


@dataclass(frozen=True)
class Catalog:
    """An immutable mapping from object name to :class:`ObjectSpec`."""

    objects: Mapping[str, ObjectSpec]

    @classmethod
    def builtin(cls) -> Catalog:
        """The objects shipped with replan (hand, table, tray, sponge, glass, jug)."""
        text = resources.files("replan.catalog").joinpath("builtin.yaml").read_text("utf-8")
        return cls.from_yaml_text(text, source="built-in catalog")

    @classmethod
    def from_yaml_text(cls, text: str, source: str = "<string>") -> Catalog:
        """Parse catalog YAML; every schema violation is a :class:`CatalogError`."""
        return cls._from_data(load_yaml_text(text, source, CatalogError, MAX_CATALOG_BYTES), source)

    @classmethod
    def _from_data(cls, data: Any, source: str) -> Catalog:
        try:
            parsed = CatalogFile.model_validate(data)
        except ValidationError as exc:
            problems = "; ".join(
                f"{'.'.join(str(p) for p in e['loc'])}: {e['msg']}" for e in exc.errors()
            )
            raise CatalogError(f"{source}: invalid catalog: {problems}") from exc
        return cls._from_specs(parsed.objects, source)

    @classmethod
    def load(cls, paths: Iterable[str | Path] = (), with_builtin: bool = True) -> Catalog:
        """The built-ins (optionally) overlaid with user catalog files; later files win."""
        merged: dict[str, ObjectSpec] = dict(cls.builtin().objects) if with_builtin else {}
        for path in paths:
            data = load_yaml_file(path, "catalog", CatalogError, MAX_CATALOG_BYTES)
            merged.update(cls._from_data(data, str(path)).objects)
        return cls._from_specs(merged.values(), "merged catalog")

    @classmethod
    def _from_specs(cls, specs: Iterable[ObjectSpec], source: str) -> Catalog:
        objects: dict[str, ObjectSpec] = {}
        marker_owner: dict[int, str] = {}
        for spec in specs:
            if spec.name in objects:
                raise CatalogError(f"{source}: object '{spec.name}' defined twice")
            for m in spec.markers:
                if m.id in marker_owner:
                    raise CatalogError(
                        f"{source}: marker id {m.id} used by both '{marker_owner[m.id]}'"
                        f" and '{spec.name}'"
                    )
                marker_owner[m.id] = spec.name
            objects[spec.name] = spec
        return cls(objects)

    def __contains__(self, name: object) -> bool:
        return name in self.objects

    def __iter__(self) -> Iterator[str]:
        return iter(self.objects)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.objects)

    def get(self, name: str) -> ObjectSpec:
        """The object called ``name``; an unknown name lists the known ones."""
        try:
            return self.objects[name]
        except KeyError:
            raise UnknownObjectError(name, self.objects) from None

    def ip_names(self, obj: str) -> tuple[str, ...]:
        """The interaction point names of ``obj``, in catalog order."""
        return tuple(self.get(obj).interaction_points)

    def ip_aliases(self, obj: str) -> dict[str, tuple[str, ...]]:
        """The other words said for ``obj``'s interaction points, per IP name (catalog ``ip_aliases``)."""
        return dict(self.get(obj).ip_aliases)

    def ip_position(self, obj: str, ip: str) -> Array:
        """The position [m] of interaction point ``ip`` in ``obj``'s body frame."""
        spec = self.get(obj)
        try:
            return np.asarray(spec.interaction_points[ip], dtype=float)
        except KeyError:
            raise UnknownInteractionPointError(ip, obj, spec.interaction_points) from None

    def surface_grid(self, obj: str) -> SurfaceGrid | None:
        """The wiping grid over ``obj``'s top face (a box body), else None."""
        body = self.get(obj).body
        if body is None or body.shape != "box":
            return None
        return SurfaceGrid(float(body.size_m[0]), float(body.size_m[1]))

    def marker_owner(self, marker_id: int) -> str | None:
        """The object a marker id is glued to, or None."""
        for spec in self.objects.values():
            if any(m.id == marker_id for m in spec.markers):
                return spec.name
        return None


def T_body_marker(marker: MarkerSpec) -> Array:
    """The pose of a marker in its object's body frame."""
    return pose_from_euler(np.radians(marker.rpy_deg), marker.xyz_m)
