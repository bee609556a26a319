"""Object catalog: names, markers, bodies and interaction points (DESIGN.md section 3)."""

from .catalog import Catalog, T_body_marker
from .schema import BodySpec, CatalogFile, MarkerSpec, ObjectSpec

__all__ = ["BodySpec", "Catalog", "CatalogFile", "MarkerSpec", "ObjectSpec", "T_body_marker"]
