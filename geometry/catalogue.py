"""Catalogue rollers: standard cam followers and ball bearings used as the wheel's rollers.

The table is ``roller_catalogue.csv`` next to this module (installed with the package). Each
row carries its source (manufacturer catalogue, page, where the copy was read); no value is
entered without one. ``roller = "CF10"`` in a design file sets the roller radius ``R = D/2``,
the pin diameter (stud or bore) and the roller's working length (outer ring width ``C``); the
rating life of the bearing is computed in :mod:`rollerworm.load.life`.
"""

from __future__ import annotations

import csv
import functools
import io
from dataclasses import dataclass
from importlib import resources
from typing import TYPE_CHECKING

from .choices import RollerKind

if TYPE_CHECKING:
    from .params import DriveParams

NO_ROLLER = "none"
"""Design-file value of ``roller`` for a plain pin-mounted cylinder (no catalogue part)."""

LIFE_EXPONENTS: dict[RollerKind, float] = {
    RollerKind.CAM_FOLLOWER: 10.0 / 3.0,
    RollerKind.BALL_BEARING: 3.0,
}
"""ISO 281 rating-life exponent p of ``L10 = (C/P)^p``: 10/3 roller (needle) bearings, 3 ball."""


@dataclass(frozen=True)
class CatalogueRoller:
    """One catalogue roller (dimensions in mm, load ratings in N).

    Attributes:
        designation: Catalogue designation, e.g. ``"CF10"`` or ``"6200"``.
        kind: ``"cam_follower"`` (stud-type needle track roller) or ``"ball_bearing"``.
        outer_diameter: Outside diameter D of the outer ring, mm.
        width: Outer ring width C (B for a ball bearing), mm: the roller working length.
        pin_diameter: Stud diameter d1 (cam follower) or bore d (ball bearing), mm.
        dynamic_load_rating: Basic dynamic load rating C, N.
        static_load_rating: Basic static load rating C0, N.
        source: Catalogue, page and where the copy was read.
    """

    designation: str
    kind: RollerKind
    outer_diameter: float
    width: float
    pin_diameter: float
    dynamic_load_rating: float
    static_load_rating: float
    source: str

    @property
    def radius(self) -> float:
        """Roller radius R = D/2, mm."""
        return self.outer_diameter / 2

    @property
    def life_exponent(self) -> float:
        """Exponent p of the ISO 281 basic rating life ``L10 = (C/P)^p``."""
        return LIFE_EXPONENTS[self.kind]


@functools.lru_cache(maxsize=1)
def catalogue() -> dict[str, CatalogueRoller]:
    """Every catalogue roller, by designation (read once from ``roller_catalogue.csv``)."""
    text = resources.files(__package__).joinpath("roller_catalogue.csv").read_text("utf-8")
    rows = csv.DictReader(
        io.StringIO("".join(line for line in text.splitlines(True) if not line.startswith("#")))
    )
    out = {}
    for row in rows:
        out[row["designation"]] = CatalogueRoller(
            designation=row["designation"],
            kind=RollerKind(row["kind"]),
            outer_diameter=float(row["outer_diameter_mm"]),
            width=float(row["width_mm"]),
            pin_diameter=float(row["pin_diameter_mm"]),
            dynamic_load_rating=float(row["dynamic_load_rating_N"]),
            static_load_rating=float(row["static_load_rating_N"]),
            source=row["source"],
        )
    return out


def designations() -> tuple[str, ...]:
    """Allowed values of the design key ``roller``: ``"none"`` and every designation."""
    return (NO_ROLLER, *catalogue())


def lookup(designation: str) -> CatalogueRoller | None:
    """The catalogue roller of a design's ``roller`` key, ``None`` for ``"none"``."""
    return None if designation == NO_ROLLER else catalogue()[designation]


def roller_warnings(params: DriveParams) -> tuple[str, ...]:
    """Warnings about keys a catalogue roller overrides (the design file's ``roller_radius``).

    Args:
        params: The :class:`~rollerworm.geometry.params.DriveParams` of the design.

    Returns:
        One message when ``roller_radius`` differs from the catalogue roller's D/2, else none.
    """
    part = lookup(params.roller)
    if part is None or abs(params.roller_radius - part.radius) < 1e-9:
        return ()
    return (
        f"roller {part.designation} sets roller_radius {part.radius:g} mm (D = "
        f"{part.outer_diameter:g} mm); the design's roller_radius {params.roller_radius:g} mm "
        "is not used",
    )


def describe(designation: str) -> str | None:
    """What a catalogue roller sets, for ``info`` (``None`` without a catalogue roller)."""
    part = lookup(designation)
    if part is None:
        return None
    kind = part.kind.replace("_", " ")
    return (
        f"{part.designation} ({kind}) sets R = {part.radius:g} mm (D {part.outer_diameter:g}), "
        f"roller working length {part.width:g} mm (outer ring width), pin diameter "
        f"{part.pin_diameter:g} mm; dynamic load rating C = {part.dynamic_load_rating:g} N"
    )
