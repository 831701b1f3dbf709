"""Design rules: from :class:`DriveParams` to a resolved, checked :class:`Design`.

Rules (every one can be overridden by setting the key):

* reference radius ``r1 = k1 a`` (model-notes section 4: k1 is a radius coefficient);
* tip radius ``r1 + R/2``, root radius ``r1 - R/2``;
* roller working length ``[root + root_clearance, tip + tip_clearance]`` along ``u``, with
  both clearances ``0.15 R``: the free roller end stays above the root, the wheel face above
  the tip;
* worm length: the longest worm centred on ``z1 = 0`` whose working zone has no undercut
  and whose thread land at the tip stays at least ``min_thread_land`` (``0.1 R``), capped where
  the rollers stop reaching the worm (see :mod:`rollerworm.geometry.limits`);
* split layout: flank A works on the section ``z1 < -gap/2``, flank B on ``z1 > gap/2``,
  gap ``R``;
* wheel: thickness ``1.5 R``, bore ``0.3 a``, roller pins of diameter ``R``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from .envelope import Envelope
from .errors import DesignError
from .params import DriveParams, format_value


@dataclass(frozen=True)
class Design:
    """A resolved drive: every dimension the geometry and CAD need, in mm and rad.

    Build it with :func:`resolve`, which applies the rules and the validity checks.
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
    layout: str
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
        if self.layout == "single":
            return (-half, half)
        g = self.split_gap / 2
        return (-half, -g) if flank == "A" else (g, half)

    def with_length(self, worm_length: float) -> "Design":
        """Copy with another worm length (used by the length rule)."""
        return dataclasses.replace(self, worm_length=worm_length)


def _rule(params: DriveParams, name: str, value: float) -> float:
    given = getattr(params, name)
    return value if given is None else given


# resolved value of each rule-derived key, for messages about a key the user left unset
_RESOLVED = {
    "worm_reference_radius": lambda d: d.reference_radius,
    "worm_tip_radius": lambda d: d.tip_radius,
    "worm_root_radius": lambda d: d.root_radius,
    "root_clearance": lambda d: d.u_min - d.root_radius,
    "tip_clearance": lambda d: d.u_max - d.tip_radius,
    "roller_u_min": lambda d: d.u_min,
    "roller_u_max": lambda d: d.u_max,
    "worm_length": lambda d: d.worm_length,
    "split_gap": lambda d: d.split_gap,
    "wheel_bore_diameter": lambda d: d.wheel_bore_diameter,
    "pin_diameter": lambda d: d.pin_diameter,
}


def describe_value(design: "Design", name: str) -> str:
    """The value of key ``name`` with its unit; ``(rule)`` marks a value the rules derived."""
    value = getattr(design.params, name)
    if value is None and name in _RESOLVED:
        return f"{format_value(name, float(_RESOLVED[name](design)))} (rule)"
    return format_value(name, value)


def _fail(design: "Design", name: str, message: str) -> None:
    raise DesignError(f"{name} {describe_value(design, name)} {message}", name)


def resolve(params: DriveParams) -> Design:
    """Apply the design rules and check the design.

    Args:
        params: Validated user parameters.

    Returns:
        The resolved design with its worm length rule applied.

    Raises:
        DesignError: The design cannot work; the message names the parameter, its value and
            the geometric reason.
    """
    from . import limits

    p = params
    a, R = p.centre_distance, p.roller_radius
    r1 = _rule(p, "worm_reference_radius", p.throat_coefficient * a)
    tip = _rule(p, "worm_tip_radius", r1 + R / 2)
    root = _rule(p, "worm_root_radius", r1 - R / 2)
    root_c = _rule(p, "root_clearance", 0.15 * R)
    tip_c = _rule(p, "tip_clearance", 0.15 * R)
    design = Design(
        params=p, a=a, z1=p.worm_starts, z2=p.roller_count, R=R, reference_radius=r1,
        tip_radius=tip, root_radius=root,
        u_min=_rule(p, "roller_u_min", root + root_c), u_max=_rule(p, "roller_u_max", tip + tip_c),
        worm_length=p.worm_length or 0.0, hand=1 if p.hand == "right" else -1, layout=p.layout,
        split_gap=_rule(p, "split_gap", R), min_thread_land=_rule(p, "min_thread_land", 0.1 * R),
        min_roller_gap=_rule(p, "min_roller_gap", 0.2 * R),
        wheel_thickness=_rule(p, "wheel_thickness", 1.5 * R),
        wheel_bore_diameter=_rule(p, "wheel_bore_diameter", 0.3 * a),
        pin_diameter=_rule(p, "pin_diameter", R),
    )
    _check_proportions(design)
    found = limits.violations(design)
    longest = limits.longest_valid_length(design, found)
    if p.worm_length is None:
        design = design.with_length(longest)
    else:
        limits.check_working_zone(design, found)
        if design.worm_length > longest + 1e-6:
            design = dataclasses.replace(design, warnings=design.warnings + (
                f"worm_length {design.worm_length:g} mm is longer than the rollers reach "
                f"({longest:.1f} mm): the ends carry plain blank",))
    section = (design.worm_length - design.split_gap) / 2
    if design.layout == "split" and section < design.axial_pitch:
        _fail(design, "split_gap", f"leaves split sections of {section:.2f} mm on a "
                              f"{design.worm_length:.2f} mm worm: each section needs at least "
                              f"one axial pitch ({design.axial_pitch:.2f} mm)")
    return design


def _check_proportions(d: Design) -> None:
    """Checks that need no sampling of the flank."""
    p = d.params
    which = lambda key, alt: key if key in p.explicit_keys else alt  # noqa: E731
    if d.z1 >= d.z2:
        _fail(d, "worm_starts", f"must be smaller than roller_count {d.z2}")
    if d.R >= d.a / 2:
        _fail(d, "roller_radius", f"must be below half the centre distance ({d.a / 2:g} mm)")
    gap = d.roller_chord_pitch - 2 * d.R
    if gap < d.min_roller_gap:
        _fail(d, "roller_radius", f"with roller_count {d.z2} makes neighbouring rollers collide "
                                  f"on the wheel: roller pitch "
                       f"{d.roller_chord_pitch:.2f} mm needs 2R + gap = {2 * d.R:.2f} + "
                       f"{d.min_roller_gap:.2f} mm <= pitch")
    land = d.axial_pitch - 2 * d.R
    if land < d.min_thread_land:
        _fail(d, "roller_radius", f"with roller_count {d.z2} leaves no thread land: pitch {d.axial_pitch:.2f} mm needs 2R + land = "
              f"{2 * d.R:.2f} + {d.min_thread_land:.2f} mm < pitch")
    if not d.root_radius < d.reference_radius < d.tip_radius:
        name = which("worm_root_radius", which("worm_tip_radius", "worm_reference_radius"))
        raise DesignError(
            f"{name}: radii must satisfy root {d.root_radius:g} < reference "
            f"{d.reference_radius:g} < tip {d.tip_radius:g} mm", name)
    if d.tip_radius >= d.a - d.R:
        _fail(d, which("worm_tip_radius", "throat_coefficient"),
              f"gives a worm tip radius {d.tip_radius:g} mm that reaches the roller circle: "
              f"needs tip < a - R = {d.a - d.R:g} mm")
    if d.u_min <= d.root_radius:
        name = which("roller_u_min", "root_clearance")
        _fail(d, name, f"puts the roller end at u = {d.u_min:g} mm, inside the worm root "
                       f"radius {d.root_radius:g} mm")
    if d.u_max <= d.tip_radius:
        name = which("roller_u_max", "tip_clearance")
        _fail(d, name, f"puts the wheel face at u = {d.u_max:g} mm, inside the worm tip "
                       f"radius {d.tip_radius:g} mm")
    if p.worm_bore_diameter / 2 > 0.8 * d.root_radius:
        _fail(d, "worm_bore_diameter", f"leaves too thin a wall: bore radius must be <= 0.8 x "
                                       f"root radius ({0.8 * d.root_radius:.2f} mm)")
    inner = d.a - d.R - d.pin_diameter
    if d.wheel_bore_diameter / 2 >= inner:
        _fail(d, "wheel_bore_diameter", f"cuts into the roller circle: needs bore radius < "
                                        f"a - R - pin diameter = {inner:.2f} mm")
    if d.pin_diameter >= 2 * d.R:
        _fail(d, "pin_diameter", f"must be smaller than the roller diameter {2 * d.R:g} mm")


def describe(design: Design) -> dict:
    """Plain summary used by ``info`` and ``report.json`` (angles in degrees, lengths in mm)."""
    from . import limits, mesh

    zone = mesh.working_zone(design)
    count = mesh.rollers_in_mesh_over_pitch(design)
    return {
        "centre_distance_mm": design.a,
        "roller_radius_mm": design.R,
        "worm_starts": design.z1,
        "roller_count": design.z2,
        "ratio": design.z2 / design.z1,
        "hand": design.params.hand,
        "layout": design.layout,
        "throat_coefficient": design.reference_radius / design.a,
        "worm_reference_radius_mm": design.reference_radius,
        "worm_tip_radius_mm": design.tip_radius,
        "worm_root_radius_mm": design.root_radius,
        "roller_working_length_mm": [design.u_min, design.u_max],
        "worm_length_mm": design.worm_length,
        "split_gap_mm": design.split_gap if design.layout == "split" else None,
        "axial_pitch_mm": design.axial_pitch,
        "roller_pitch_mm": design.roller_chord_pitch,
        "wheel_working_angle_deg": [math.degrees(zone.phi2_min), math.degrees(zone.phi2_max)],
        "rollers_in_mesh": {"min": count.min, "max": count.max},
        "rollers_in_mesh_by_flank": count.by_flank,
        "undercut_margin_mm": limits.undercut_margin(design),
        "min_thread_land_mm": limits.min_tip_land(design),
        "second_kind_limit_in_working_zone": limits.second_kind_in_zone(design),
        "wheel_thickness_mm": design.wheel_thickness,
        "wheel_bore_diameter_mm": design.wheel_bore_diameter,
        "pin_diameter_mm": design.pin_diameter,
        "worm_bore_diameter_mm": design.params.worm_bore_diameter,
        "warnings": list(design.warnings),
    }
