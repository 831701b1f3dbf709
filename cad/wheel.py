"""The roller wheel: disk with hub and bore, Z2 rollers and their pins, as separate solids.

Frame: the wheel frame ``S2`` -- wheel axis ``z``, roller 1's axis through ``(a, 0, 0)``,
roller ``j`` at angle ``2 pi (j - 1) / Z2``. The roller coordinate ``u`` is ``z``: a roller
spans ``u_min <= z <= u_max`` and stands on the disk face ``z = u_max``; the disk extends
to ``z = u_max + wheel_thickness``. Rules (not user keys): disk radius ``a + 1.25 R``; hub
on the back face, radius ``min(a - R, bore/2 + R)``, length ``wheel_thickness``; each pin
(diameter ``pin_diameter``) runs from the roller's free end through the roller and the
disk to the disk's back face, in a hole of the same diameter in roller and disk.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..geometry.design import Design
from . import surfaces as sf
from .worm import _blank_profile, _rotated

DISK_OVERHANG = 1.25  # x R: disk radius beyond the roller axis circle


@dataclass(frozen=True)
class WheelParts:
    """Solids of the wheel in the wheel frame S2 (``TopoDS_Shape``).

    Attributes:
        disk: Disk with hub, bore and pin holes.
        rollers: Roller tubes, roller 1 first.
        pins: Pins, pin 1 in roller 1.
    """

    disk: object
    rollers: tuple
    pins: tuple

    def named(self) -> list[tuple[str, object]]:
        """(name, solid) pairs: ``disk``, ``roller_01`` .., ``pin_01`` .."""
        width = max(2, len(str(len(self.rollers))))
        out = [("disk", self.disk)]
        out += [(f"roller_{j + 1:0{width}d}", s) for j, s in enumerate(self.rollers)]
        out += [(f"pin_{j + 1:0{width}d}", s) for j, s in enumerate(self.pins)]
        return out


def _translated_x(shape, dx: float):
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Trsf, gp_Vec

    t = gp_Trsf()
    t.SetTranslation(gp_Vec(dx, 0.0, 0.0))
    return BRepBuilderAPI_Transform(shape, t, True).Shape()


def build_wheel(design: Design) -> WheelParts:
    """Build the wheel solids of a design.

    Args:
        design: A resolved drive.

    Returns:
        The disk, rollers and pins in the wheel frame S2.
    """
    d = design
    face, back = d.u_max, d.u_max + d.wheel_thickness
    bore = d.wheel_bore_diameter / 2
    hub = min(d.a - d.R, bore + d.R)
    r_disk = d.a + DISK_OVERHANG * d.R
    r_pin = d.pin_diameter / 2
    disk_profile = [(bore, face), (r_disk, face), (r_disk, back), (hub, back),
                    (hub, back + d.wheel_thickness), (bore, back + d.wheel_thickness)]
    roller0 = _translated_x(sf.revolved(_blank_profile(d.R, r_pin, d.u_min, d.u_max, 0.0)), d.a)
    pin0 = _translated_x(sf.revolved([(0.0, d.u_min), (r_pin, d.u_min), (r_pin, back),
                                      (0.0, back)]), d.a)
    rollers = tuple(_rotated(roller0, 2 * math.pi * j / d.z2) if j else roller0
                    for j in range(d.z2))
    pins = tuple(_rotated(pin0, 2 * math.pi * j / d.z2) if j else pin0 for j in range(d.z2))
    disk = sf.single_solid(sf.boolean("cut", [sf.revolved(disk_profile)], list(pins)),
                           "the wheel disk")
    return WheelParts(disk, rollers, pins)
