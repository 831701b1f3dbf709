"""The resolved drive: :class:`Design`, every dimension the geometry and CAD need.

:func:`rollerworm.geometry.rules.resolve` builds it from the user's
:class:`~rollerworm.geometry.params.DriveParams` by the design rules.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass, field

from .catalogue import NO_ROLLER
from .choices import Flank, KeySource, Layout
from .envelope import Envelope
from .html_table import html_table
from .params import DriveParams, describe_parameters, format_value


@dataclass(frozen=True)
class Design:
    """A resolved drive: every dimension the geometry and CAD need, in mm and rad.

    Build it with :func:`rollerworm.geometry.rules.resolve`, which applies the rules and the
    validity checks.
    """

    params: DriveParams
    a: float
    z1: int
    z2: int
    R: float
    reference_radius: float
    tip_radius: float
    root_radius: float
    u_min: float
    u_max: float
    worm_length: float
    hand: int
    layout: Layout
    split_gap: float
    min_thread_land: float
    min_roller_gap: float
    wheel_thickness: float
    wheel_bore_diameter: float
    pin_diameter: float
    warnings: tuple[str, ...] = field(default=())

    @property
    def i21(self) -> float:
        """Wheel turns per worm turn, Z1/Z2."""
        return self.z1 / self.z2

    @property
    def envelope(self) -> Envelope:
        """The enveloping-equation model of this drive."""
        return Envelope(self.a, self.i21, self.R, self.hand)

    @property
    def axial_pitch(self) -> float:
        """Axial distance between neighbouring grooves at the worm centre, ``2 pi a / Z2``, mm."""
        return 2 * math.pi * self.a / self.z2

    @property
    def roller_chord_pitch(self) -> float:
        """Distance between neighbouring roller axes on the wheel, mm."""
        return 2 * self.a * math.sin(math.pi / self.z2)

    def flank_z_range(self, flank: str) -> tuple[float, float]:
        """Axial extent of the worm section on which ``flank`` works, mm (worm frame)."""
        half = self.worm_length / 2
        if self.layout == Layout.SINGLE:
            return (-half, half)
        g = self.split_gap / 2
        return (-half, -g) if flank == Flank.A else (g, half)

    def flank_offset(self, flank: str) -> float:
        """How far the working ``flank`` lies inside the worm material from eq. (22), mm.

        The print clearance (0 unless set): a printed worm's flanks are moved into the worm.
        """
        return self.params.print_clearance

    def sections(self) -> list[tuple[tuple[float, float], dict[str, float]]]:
        """(z range, flank -> offset into the worm material in mm) of each worm section.

        Every flank carries the print clearance; the passive flank of a split section carries
        the relief on top. Zero offsets are left out.
        """
        c = self.params.print_clearance
        offsets: list[dict[str, float]]
        if self.layout == Layout.SINGLE:
            offsets = [{Flank.A: c, Flank.B: c}]
        else:
            r = self.params.flank_relief
            offsets = [{Flank.A: c, Flank.B: r + c}, {Flank.A: r + c, Flank.B: c}]
        ranges = [self.flank_z_range(Flank.A)] + (
            [self.flank_z_range(Flank.B)] if self.layout == Layout.SPLIT else []
        )
        return [
            (z, {f: v for f, v in off.items() if v}) for z, off in zip(ranges, offsets, strict=True)
        ]

    @property
    def worm_bearing_span(self) -> float:
        """Distance between the worm shaft's bearing centres, mm.

        Rule: ``worm_length + 2 root_radius``, each bearing centred half a root diameter
        beyond its worm end (a bearing about as wide as the shaft is thick, seated against the
        worm).
        """
        given = self.params.worm_bearing_span
        return self.worm_length + 2 * self.root_radius if given is None else given

    def _repr_html_(self) -> str:
        """The resolved design as a table, for Jupyter."""
        rows: list[tuple[str, object]] = [
            ("centre distance a (mm)", self.a),
            ("worm starts Z1 / rollers Z2", f"{self.z1} / {self.z2} (ratio {self.z2 / self.z1:g})"),
            ("roller radius R (mm)", self.R),
            ("hand, layout", f"{'right' if self.hand > 0 else 'left'}, {self.layout.value}"),
            ("worm reference / tip / root radius (mm)",
             f"{self.reference_radius:.6g} / {self.tip_radius:.6g} / {self.root_radius:.6g}"),
            ("roller working length u (mm)", f"{self.u_min:.6g} .. {self.u_max:.6g}"),
            ("worm length (mm)", self.worm_length),
            ("print clearance (mm)", self.params.print_clearance),
        ]  # fmt: skip
        rows += [("warning", w) for w in self.warnings]
        return html_table("rollerworm design", rows)

    def with_length(self, worm_length: float) -> Design:
        """Copy with another worm length (used by the length rule)."""
        return dataclasses.replace(self, worm_length=worm_length)


# resolved value of each rule-derived key, for messages about a key the user left unset
_RESOLVED: dict[str, Callable[[Design], float]] = {
    "worm_reference_radius": lambda d: d.reference_radius,
    "worm_tip_radius": lambda d: d.tip_radius,
    "worm_root_radius": lambda d: d.root_radius,
    "root_clearance": lambda d: d.u_min - d.root_radius,
    "tip_clearance": lambda d: d.u_max - d.tip_radius,
    "roller_u_min": lambda d: d.u_min,
    "roller_u_max": lambda d: d.u_max,
    "worm_length": lambda d: d.worm_length,
    "split_gap": lambda d: d.split_gap,
    "wheel_thickness": lambda d: d.wheel_thickness,
    "wheel_bore_diameter": lambda d: d.wheel_bore_diameter,
    "pin_diameter": lambda d: d.pin_diameter,
    "worm_bearing_span": lambda d: d.worm_bearing_span,
}


def describe_value(design: Design, name: str) -> str:
    """The value of key ``name`` with its unit; ``(rule)`` marks a value the rules derived."""
    value = getattr(design.params, name)
    if name == "roller_radius" and design.params.roller != NO_ROLLER:
        return f"{format_value(name, design.R)} (roller {design.params.roller})"
    if value is None and name in _RESOLVED:
        return f"{format_value(name, float(_RESOLVED[name](design)))} (rule)"
    return format_value(name, value)


@dataclass(frozen=True)
class KeyValue:
    """One design key as resolved: what the report's design table shows.

    Attributes:
        key: The design file's key.
        value: The resolved value (mm, deg or none, as ``unit``); ``None`` when unset.
        unit: The key's unit (empty: none).
        source: What set the value.
        meaning: The key's one-line meaning, with its rule where a rule derives it.
    """

    key: str
    value: float | int | str | None
    unit: str
    source: KeySource
    meaning: str


SPLIT_KEYS = frozenset({"split_gap", "flank_relief", "split_adjustment"})
"""The keys only a split worm (``layout = "split"``) reads."""


def key_values(design: Design) -> tuple[KeyValue, ...]:
    """Every key of the design file, in the file's order, with its resolved value and source.

    A key whose value equals its default is reported as ``default`` (a file that repeats the
    default cannot be told apart from one that leaves it out); a split worm's key
    (:data:`SPLIT_KEYS`) in a single worm's design as ``not used``.
    """
    rows = []
    for row in describe_parameters():
        name = row["key"]
        given = getattr(design.params, name)
        value: float | int | str | None = given if given is None else _plain(given)
        if name in SPLIT_KEYS and design.layout != Layout.SPLIT:
            source = KeySource.UNUSED
        elif name == "roller_radius" and design.params.roller != NO_ROLLER:
            value, source = design.R, KeySource.CATALOGUE
        elif given is None and name in _RESOLVED:
            value, source = float(_RESOLVED[name](design)), KeySource.RULE
        elif given is None:
            source = KeySource.UNSET
        elif row["default"] is not None and given == row["default"]:
            source = KeySource.DEFAULT
        else:
            source = KeySource.FILE
        rows.append(KeyValue(name, value, row["unit"], source, row["doc"]))
    return tuple(rows)


def _plain(value: object) -> float | int | str:
    """A key's value as a plain number or text (an enum member as its text)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    return value
