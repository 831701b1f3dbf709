"""The colour of each kind of part, for every file and picture (no OCP: a notebook's
thumbnail or a test reads it without loading the CAD kernel)."""

from __future__ import annotations

# sRGB, 0..1, by part kind
COLOURS = {
    "worm": (0.55, 0.6, 0.68),
    "disk": (0.25, 0.45, 0.7),
    "roller": (0.9, 0.55, 0.15),
    "pin": (0.75, 0.75, 0.75),
}
OTHER = (0.7, 0.7, 0.7)  # sRGB of a part of no known kind


def part_kind(name: str) -> str:
    """The kind of a named part (``worm``, ``disk``, ``roller``, ``pin``).

    ``roller_01`` -> ``roller``.
    """
    return name.split("_")[0]


def part_rgb(name: str) -> tuple[float, float, float]:
    """The sRGB colour (0..1) of a named part, by its kind (:data:`COLOURS`)."""
    return COLOURS.get(part_kind(name), OTHER)
