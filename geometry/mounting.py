"""Bore features that mount worm and wheel on their shafts: keyway, double-D flat, set screw.

Plain arithmetic on standard tables (no OCP). Every feature sits in a bore, so the part is the
*hub* of a shaft-hub joint: a keyway in a bore is a hub keyway. Frames: the worm frame ``S1``
and the wheel frame ``S2``, bore axis ``z``. The wheel's keyway lies on ``+x`` (towards roller
1), the worm's keyway and set screw hole on ``+y`` (:data:`WORM_FEATURE_ANGLE`), the direction
in which the groove of start 1 crosses ``z = 0`` (the axis of the generating roller at
``phi1 = phi2 = 0``): there the set screw hole opens into the groove bottom, off the flanks.

Rules (each size can be overridden by its key):

* keyway (worm ``worm_bore_feature = "keyway"``, wheel ``wheel_bore_feature = "keyway"``):
  parallel key form A by DIN 6885-1:1968 (Passfedern, hohe Form), the row whose shaft diameter
  range ``over d_lo up to d_hi`` holds the bore diameter: keyway width ``b`` and hub keyway
  depth ``t2``, measured from the bore surface on the keyway's centre line (the drawing
  dimension ``d + t2``); the key height ``h`` and the shaft keyseat depth ``t1`` of the row
  are reported for the mating shaft. Table rows 6 < d <= 230 mm (:data:`DIN6885_ROWS`,
  checked against the DIN 6885-1 table reproduced in Siemens catalogue MD 31.1 (2016), p. 7/3,
  for d > 38 mm, and by engineeringhardware.com "DIN 6885 Parallel Keys" for d <= 58 mm);
* double-D flat (``"flat"``): two flats across the bore at ``x = +-(d/2 - f)`` for a motor
  shaft with two flats, depth ``f = 0.1 d`` (the common D-cut of stepper/servo shafts, e.g.
  a 5 mm NEMA 17 shaft flattened to 4.5 mm); ``f`` at most ``0.25 d`` (half the bore stays
  across the flats);
* set screw (``"setscrew"``): a radial tapped hole ``M D`` through the wall on ``+y`` at
  ``z = 0``, ``D`` the largest ISO 261 coarse size with ``D <= d/2`` (the rule of thumb of
  set-screw makers, e.g. Unbrako: "the screw diameter should be roughly 1/2 that of the
  shaft"); the B-rep holds the tap-drill hole (ISO 2306, e.g. 3.3 mm for M4, 6.8 mm for M8);
  threads are not modelled;
* wall: a bore feature keeps the same wall as the bore itself (the bore rule of
  :mod:`rollerworm.geometry.rules`: bore radius <= 0.8 x root radius): its outermost point
  stays inside ``(1 - MIN_WALL_SHARE)`` x the radius it sits under -- for the worm the smaller
  of the root radius and the groove bottom ``u_min - END_MARGIN R``, for the wheel the hub
  radius (:class:`rollerworm.geometry.wheel.WheelLayout`); a set screw needs a thread
  engagement of at least one nominal diameter in that wall (longer than the height of an
  ISO 4032 nut, about 0.8-0.9 D), and its tap drill must be narrower than R (and than the
  split gap), so that the hole stays inside the groove bottom (the neck of a split worm) and
  never breaks a flank.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar, cast

from .choices import BoreFeatureKind
from .design import Design
from .errors import DesignError
from .limits import END_MARGIN
from .wheel import WheelLayout

# DIN 6885-1 parallel keys, high form: (d over, d up to, b, h, t1 shaft, t2 hub), mm
DIN6885_ROWS = (
    (6, 8, 2, 2, 1.2, 1.0),
    (8, 10, 3, 3, 1.8, 1.4),
    (10, 12, 4, 4, 2.5, 1.8),
    (12, 17, 5, 5, 3.0, 2.3),
    (17, 22, 6, 6, 3.5, 2.8),
    (22, 30, 8, 7, 4.0, 3.3),
    (30, 38, 10, 8, 5.0, 3.3),
    (38, 44, 12, 8, 5.0, 3.3),
    (44, 50, 14, 9, 5.5, 3.8),
    (50, 58, 16, 10, 6.0, 4.3),
    (58, 65, 18, 11, 7.0, 4.4),
    (65, 75, 20, 12, 7.5, 4.9),
    (75, 85, 22, 14, 9.0, 5.4),
    (85, 95, 25, 14, 9.0, 5.4),
    (95, 110, 28, 16, 10.0, 6.4),
    (110, 130, 32, 18, 11.0, 7.4),
    (130, 150, 36, 20, 12.0, 8.4),
    (150, 170, 40, 22, 13.0, 9.4),
    (170, 200, 45, 25, 15.0, 10.4),
    (200, 230, 50, 28, 17.0, 11.4),
)

# ISO 261 coarse threads, first-choice sizes of ISO 4026-4029 set screws:
# (D, pitch P, tap drill of ISO 2306 / DIN 336), mm
ISO261_COARSE = (
    (1.6, 0.35, 1.25),
    (2.0, 0.4, 1.6),
    (2.5, 0.45, 2.05),
    (3.0, 0.5, 2.5),
    (4.0, 0.7, 3.3),
    (5.0, 0.8, 4.2),
    (6.0, 1.0, 5.0),
    (8.0, 1.25, 6.8),
    (10.0, 1.5, 8.5),
    (12.0, 1.75, 10.2),
    (16.0, 2.0, 14.0),
    (20.0, 2.5, 17.5),
    (24.0, 3.0, 21.0),
)

WORM_FEATURE_ANGLE = math.pi / 2  # rad about z: worm keyway and set screw on +y
FLAT_DEPTH_SHARE = 0.1  # x bore diameter: depth of each flat of a double-D bore
MAX_FLAT_SHARE = 0.25  # x bore diameter: deepest flat allowed
SETSCREW_SHARE = 0.5  # x bore diameter: largest set screw size
MIN_WALL_SHARE = 0.2  # x the radius a bore feature sits under: wall kept outside it
MIN_ENGAGEMENT = 1.0  # x nominal diameter: thread engagement of the set screw


@dataclass(frozen=True)
class KeyRow:
    """One row of DIN 6885-1, mm: shaft diameters ``d_over < d <= d_upto``."""

    d_over: float
    d_upto: float
    b: float
    h: float
    t1: float
    t2: float


def din6885_row(diameter: float) -> KeyRow | None:
    """The DIN 6885-1 row for a shaft (= bore) of ``diameter`` mm; ``None`` outside 6 < d <= 230."""
    for row in DIN6885_ROWS:
        if row[0] < diameter <= row[1]:
            return KeyRow(*map(float, row))
    return None


def setscrew_size(diameter: float) -> tuple[float, float, float] | None:
    """(D, P, tap drill) of the set screw for a ``diameter`` mm bore: largest ``D <= d/2``."""
    fits = [s for s in ISO261_COARSE if s[0] <= SETSCREW_SHARE * diameter + 1e-9]
    return fits[-1] if fits else None


@dataclass(frozen=True)
class BoreFeature:
    """What every bore feature holds, mm.

    Attributes:
        bore_diameter: Diameter of the round bore the feature belongs to.
        rule: Where its sizes came from (``"DIN 6885-1"``, ``"override"``, ...).
    """

    bore_diameter: float
    rule: str
    kind: ClassVar[BoreFeatureKind] = BoreFeatureKind.NONE

    @property
    def outer_radius(self) -> float:
        """Farthest point of the bore with its feature inside the part, mm (here: the bore)."""
        return self.bore_diameter / 2


@dataclass(frozen=True)
class Keyway(BoreFeature):
    """A hub keyway in a bore, mm.

    Attributes:
        width: Keyway width b.
        depth: Depth beyond the bore surface on the keyway's centre line (DIN 6885-1 ``t2``).
        length: Axial length (through the part).
        row: The DIN 6885-1 row of the bore (``None`` outside the table).
    """

    width: float
    depth: float
    length: float
    row: KeyRow | None
    kind: ClassVar[BoreFeatureKind] = BoreFeatureKind.KEYWAY

    @property
    def bottom_radius(self) -> float:
        """Distance of the keyway bottom from the bore axis, mm (``d/2 + t2``)."""
        return self.bore_diameter / 2 + self.depth

    @property
    def outer_radius(self) -> float:
        """Distance of the keyway's bottom corners from the bore axis, mm."""
        return math.hypot(self.bottom_radius, self.width / 2)


@dataclass(frozen=True)
class DoubleFlat(BoreFeature):
    """Two parallel flats across a bore (a double-D bore; they add material), mm.

    Attributes:
        depth: Depth of each flat from the bore circle.
    """

    depth: float
    kind: ClassVar[BoreFeatureKind] = BoreFeatureKind.FLAT

    @property
    def across_flats(self) -> float:
        """Distance between the two flats, mm."""
        return self.bore_diameter - 2 * self.depth


@dataclass(frozen=True)
class SetScrew(BoreFeature):
    """A radial tapped hole through the wall at ``z = 0`` (it leaves the part), mm.

    Attributes:
        size: Nominal thread diameter D (``M D``).
        pitch: ISO 261 coarse pitch P.
        tap_drill: Tap-drill diameter (ISO 2306), the hole the B-rep holds.
    """

    size: float
    pitch: float
    tap_drill: float
    kind: ClassVar[BoreFeatureKind] = BoreFeatureKind.SETSCREW

    @property
    def thread(self) -> str:
        """Thread designation, e.g. ``"M4"``."""
        return f"M{self.size:g}"


def _given(design: Design, name: str, rule_value: float) -> tuple[float, bool]:
    value = getattr(design.params, name)
    return (rule_value, True) if value is None else (value, False)


def _keyway(design: Design, bore: float, prefix: str, length: float) -> Keyway:
    """The keyway of a bore of diameter ``bore``; keys ``{prefix}_keyway_width/_depth``."""
    row = din6885_row(bore)
    width_key, depth_key = f"{prefix}_keyway_width", f"{prefix}_keyway_depth"
    if row is None and (
        getattr(design.params, width_key) is None or getattr(design.params, depth_key) is None
    ):
        raise DesignError(
            f"{prefix}_bore_diameter {bore:g} mm is outside the DIN 6885-1 "
            f"keyway table (6 < d <= 230 mm): set {width_key} and {depth_key}",
            f"{prefix}_bore_diameter",
        )
    width, w_rule = _given(design, width_key, row.b if row else 0.0)
    depth, d_rule = _given(design, depth_key, row.t2 if row else 0.0)
    rule = {(True, True): "DIN 6885-1", (False, False): "override"}.get(
        (w_rule, d_rule), "DIN 6885-1 width" if w_rule else "DIN 6885-1 depth"
    )
    return Keyway(bore, rule, width=width, depth=depth, length=length, row=row)


def worm_feature(design: Design) -> BoreFeature | None:
    """The worm's bore feature with its sizes by the rules (unchecked; see ``rules``).

    Raises:
        DesignError: A keyway on a bore outside the DIN 6885-1 table without both sizes
            given, or a set screw on a bore too small for the smallest size.
    """
    p = design.params
    bore = p.worm_bore_diameter
    if p.worm_bore_feature == BoreFeatureKind.KEYWAY:
        return _keyway(design, bore, "worm", design.worm_length)
    if p.worm_bore_feature == BoreFeatureKind.FLAT:
        depth, rule = _given(design, "worm_flat_depth", FLAT_DEPTH_SHARE * bore)
        return DoubleFlat(bore, f"{FLAT_DEPTH_SHARE:g} x bore" if rule else "override", depth)
    if p.worm_bore_feature == BoreFeatureKind.SETSCREW:
        if p.worm_setscrew_size is None:
            size = setscrew_size(bore)
            if size is None:
                raise DesignError(
                    f"worm_bore_diameter {bore:g} mm is too small for a set "
                    f"screw (smallest M{ISO261_COARSE[0][0]:g} needs a "
                    f"{ISO261_COARSE[0][0] / SETSCREW_SHARE:g} mm bore)",
                    "worm_bore_diameter",
                )
            return SetScrew(bore, f"largest D <= {SETSCREW_SHARE:g} x bore", *size)
        size = next((s for s in ISO261_COARSE if s[0] == p.worm_setscrew_size), None)
        if size is None:
            raise DesignError(
                f"worm_setscrew_size {p.worm_setscrew_size:g} mm is not an ISO 261 "
                f"coarse size: use one of "
                f"{', '.join(f'{s[0]:g}' for s in ISO261_COARSE)}",
                "worm_setscrew_size",
            )
        return SetScrew(bore, "override", *size)
    return None


def wheel_feature(design: Design) -> Keyway | None:
    """The wheel hub's bore feature (a keyway through disk and hub), unchecked."""
    if design.params.wheel_bore_feature != BoreFeatureKind.KEYWAY:
        return None
    w = WheelLayout.of(design)
    return _keyway(design, design.wheel_bore_diameter, "wheel", 2 * w.thickness)


def worm_wall_radius(design: Design) -> float:
    """Radius the worm's bore features sit under, mm: the root radius or the groove bottom.

    The groove bottom's smallest radius is ``u_end = u_min - END_MARGIN R``, where the chord
    of the lengthened roller's end sweeps a cylinder (:mod:`rollerworm.geometry.groove_bottom`).
    """
    return min(design.root_radius, design.u_min - END_MARGIN * design.R)


def wheel_wall_radius(design: Design) -> float:
    """Radius the wheel's bore feature sits under: the hub radius, mm."""
    return WheelLayout.of(design).hub_radius


# keys that size each feature, for the refusal of a size given to a feature not chosen
FEATURE_KEYS: dict[tuple[str, BoreFeatureKind], tuple[str, ...]] = {
    ("worm", BoreFeatureKind.KEYWAY): ("worm_keyway_width", "worm_keyway_depth"),
    ("worm", BoreFeatureKind.FLAT): ("worm_flat_depth",),
    ("worm", BoreFeatureKind.SETSCREW): ("worm_setscrew_size",),
    ("wheel", BoreFeatureKind.KEYWAY): ("wheel_keyway_width", "wheel_keyway_depth"),
}


def summary(feature: BoreFeature | None) -> dict[str, Any]:
    """Plain dict of a resolved bore feature for ``info`` and ``report.json`` (mm)."""
    if feature is None:
        return {"kind": BoreFeatureKind.NONE}
    out: dict[str, Any] = {
        "kind": feature.kind,
        "rule": feature.rule,
        "bore_diameter_mm": feature.bore_diameter,
    }
    if isinstance(feature, Keyway):
        out.update(
            standard="DIN 6885-1 parallel key form A, hub keyway",
            width_mm=feature.width,
            depth_mm=feature.depth,
            bottom_radius_mm=feature.bottom_radius,
            length_mm=feature.length,
        )
        if feature.row is not None:
            r = feature.row
            out.update(
                din6885_row_mm=[r.d_over, r.d_upto],
                key_mm=[r.b, r.h],
                shaft_keyseat_depth_t1_mm=r.t1,
                hub_keyway_depth_t2_mm=r.t2,
            )
    elif isinstance(feature, DoubleFlat):
        out.update(flat_depth_mm=feature.depth, across_flats_mm=feature.across_flats)
    else:
        feature = cast(SetScrew, feature)
        out.update(
            thread=feature.thread,
            pitch_mm=feature.pitch,
            tap_drill_diameter_mm=feature.tap_drill,
            axial_position_mm=0.0,
        )
    return out
