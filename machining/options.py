"""Cutting options of the generating method and their allowed ranges.

:data:`CUTTING_RANGES` is the table of the ranges; :func:`cutting_ranges` completes it with the
bounds a drive sets (the tool at most 2R, the stock less than the groove depth). The checks
(:func:`check_ranges`, :func:`validate`) raise
:class:`~rollerworm.geometry.errors.ArgumentError` naming the option as a field of
:class:`CuttingOptions` (``feed``, ``tool_diameter``); the ``machine`` command shows it as its
flag (``--feed``, ``--tool-diameter``: :mod:`rollerworm.cli.flags`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..geometry.numbers import Range, checked_argument

FEED_RANGE = (1.0, 10000.0)  # mm/min, cutter end-face centre relative to the blank
RPM_RANGE = (50.0, 40000.0)  # spindle, 1/min
TOLERANCE_RANGE = (0.0, 0.1)  # mm, lower bound open
DEFAULT_FEED = 150.0  # mm/min: a slotting feed for a 14 mm end mill in steel
DEFAULT_RPM = 2000  # 1/min
DEFAULT_STEPDOWN = 1.0  # mm
DEFAULT_STOCK = 0.2  # mm
DEFAULT_TOLERANCE = 0.002  # mm


@dataclass(frozen=True)
class CuttingOptions:
    """What the user chooses for ``rollerworm machine``.

    Attributes:
        tool_diameter: Roughing end mill diameter, mm; ``None`` for the roller's diameter 2R.
            Finishing always uses the roller's diameter.
        stepdown: Depth of each roughing level below the previous one, from the blank's
            surface, mm.
        stock: Material the roughing leaves on the groove bottom for finishing, mm.
        feed: Feed of the cutter's end-face centre relative to the blank, mm/min.
        rpm: Spindle speed, 1/min.
        tolerance: Largest flank error the linear interpolation between program points may
            cause, mm.
    """

    tool_diameter: float | None = None
    stepdown: float = DEFAULT_STEPDOWN
    stock: float = DEFAULT_STOCK
    feed: float = DEFAULT_FEED
    rpm: float = DEFAULT_RPM
    tolerance: float = DEFAULT_TOLERANCE


CUTTING_RANGES: dict[str, Range] = {
    "tool_diameter": Range(0.0, None, lo_open=True, unit="mm"),  # at most 2R: cutting_ranges
    "stepdown": Range(0.0, None, lo_open=True, unit="mm"),
    "stock": Range(0.0, None, unit="mm"),  # less than the groove depth: cutting_ranges
    "feed": Range(*FEED_RANGE, unit="mm/min"),
    "rpm": Range(*RPM_RANGE, unit="1/min"),
    "tolerance": Range(*TOLERANCE_RANGE, lo_open=True, unit="mm"),
}
"""Allowed value of each field of :class:`CuttingOptions` that no drive sets."""


def cutting_ranges(roller_radius: float, groove_depth: float | None = None) -> dict[str, Range]:
    """:data:`CUTTING_RANGES` with the bounds of a drive.

    Args:
        roller_radius: R, mm: a roughing cutter is at most the roller diameter 2R.
        groove_depth: Deepest groove, mm (``None``: unknown): the stock must be less.
    """
    out = dict(CUTTING_RANGES)
    out["tool_diameter"] = replace(
        out["tool_diameter"],
        hi=2 * roller_radius,
        why=f"at most the roller diameter 2R = {2 * roller_radius:g} mm",
    )
    if groove_depth is not None:
        out["stock"] = replace(
            out["stock"],
            hi=groove_depth,
            hi_open=True,
            why=f"less than the groove depth {groove_depth:.3f} mm",
        )
    return out


def check_ranges(options: CuttingOptions, roller_radius: float) -> CuttingOptions:
    """Check the options that need no resolved design: every range, the tool against 2R.

    Args:
        options: The options as given.
        roller_radius: R of the drive, mm: the finishing cutter is 2R and a roughing cutter
            may not be larger.
    Returns:
        The options with ``tool_diameter`` resolved (2R when not given).

    Raises:
        ArgumentError: Naming the option (``argument`` its field, e.g. ``feed``), its value
            and the allowed range.
    """
    ranges = cutting_ranges(roller_radius)
    d = 2 * roller_radius if options.tool_diameter is None else options.tool_diameter
    given = dict(
        tool_diameter=d,
        stepdown=options.stepdown,
        stock=options.stock,
        feed=options.feed,
        rpm=options.rpm,
        tolerance=options.tolerance,
    )
    return CuttingOptions(**{f: checked_argument(v, f, ranges[f]) for f, v in given.items()})


def validate(options: CuttingOptions, roller_radius: float, groove_depth: float) -> CuttingOptions:
    """:func:`check_ranges`, then the stock against the groove depth.

    Args:
        options: The options as given.
        roller_radius: R of the drive, mm.
        groove_depth: Deepest groove, from the tip radius to the groove floor, mm; the stock
            must be less.
    Returns:
        The checked options.

    Raises:
        ArgumentError: Naming the option.
    """
    checked = check_ranges(options, roller_radius)
    checked_argument(checked.stock, "stock", cutting_ranges(roller_radius, groove_depth)["stock"])
    return checked
