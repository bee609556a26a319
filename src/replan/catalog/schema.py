"""The object catalog schema: untrusted user YAML, so pydantic with ``extra="forbid"``.

Frames (DESIGN.md section 3): every object has a body frame. Interaction points (IPs) and the
reference point are given in that body frame, in metres; the IPs lie on the surface that the
manipulated object touches (z of a tray IP is the tray's top face).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

Vec3 = tuple[float, float, float]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class MarkerSpec(_Strict):
    """An ArUco marker glued to an object: its id, side length and pose in the body frame."""

    id: int = Field(ge=0, le=1023)
    size_m: float = Field(gt=0.0, le=1.0)
    xyz_m: Vec3 = (0.0, 0.0, 0.0)
    rpy_deg: Vec3 = (0.0, 0.0, 0.0)
    """Extrinsic xyz Euler angles of the marker frame in the body frame [deg]."""


class BodySpec(_Strict):
    """The physical body used by the digital twin.

    ``box``: ``size_m`` = (x, y, z) with the body origin at the centre of the bottom face,
    except where ``origin`` says ``top`` (the tray's frame sits on its top face).
    ``cylinder`` (solid) and ``cup`` (open at the top, walls ``wall_m`` thick):
    ``size_m`` = (diameter, diameter, height), origin at the centre of the base.
    """

    shape: Literal["box", "cylinder", "cup"]
    size_m: Vec3
    origin: Literal["bottom", "top"] = "bottom"
    wall_m: float = Field(default=0.0, ge=0.0)
    mass_kg: float = Field(default=0.2, gt=0.0)

    @field_validator("size_m")
    @classmethod
    def _positive(cls, v: Vec3) -> Vec3:
        if min(v) <= 0.0:
            raise ValueError(f"size_m must be positive, got {v}")
        return v


class ObjectSpec(_Strict):
    """One object of the catalog."""

    name: str = Field(min_length=1, max_length=64)
    kind: Literal["object", "hand", "table"] = "object"
    markers: tuple[MarkerSpec, ...] = ()
    body: BodySpec | None = None
    reference_point_m: Vec3 = (0.0, 0.0, 0.0)
    """The point tracked when this is the manipulated object o_m (sponge: bottom front edge)."""
    interaction_points: dict[str, Vec3] = Field(default_factory=dict)
    """Named IPs in the body frame, used when this is the background object o_bkg."""
    ip_aliases: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Other words people say for an IP, per IP name (``beside``: "next to"): the interpreter's
    lexicon reads a point by its name or one of these."""
    label_axis: Literal["side bending", "tilting", "turning"] = "turning"
    """The rotation axis a label names when no rotation stands out (the first target pose).

    The design's default is turning; a jug, whose salient rotation is pouring, says tilting."""
    capacity_l: float | None = Field(default=None, gt=0.0)
    """Liquid capacity for containers (glass, jug)."""
    fill_l: float | None = Field(default=None, ge=0.0)
    """Initial liquid volume for a container that is poured from (the jug)."""
    spout_lip_m: float | None = Field(default=None, gt=0.0)
    """Height of the spout lip above the base for a pouring container."""


    @model_validator(mode="after")
    def _aliases_name_points(self) -> ObjectSpec:
        for ip, aliases in self.ip_aliases.items():
            if ip not in self.interaction_points:
                raise ValueError(f"ip_aliases names '{ip}', which is no interaction point of '{self.name}' "
                                 f"(its points: {', '.join(self.interaction_points) or 'none'})")
            for alias in aliases:
                if not alias.strip() or alias != alias.strip().lower():
                    raise ValueError(f"alias {alias!r} of '{ip}' must be lower-case words")
                if alias in self.interaction_points:
                    raise ValueError(f"alias '{alias}' of '{ip}' is itself an interaction point of '{self.name}'")
        return self


class CatalogFile(_Strict):
    """The top level of a catalog YAML file."""

    version: Literal[1] = 1
    objects: tuple[ObjectSpec, ...]
