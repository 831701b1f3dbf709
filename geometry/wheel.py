"""The roller wheel's dimensions: the one wheel model that the CAD and the checker both build.

Frame: the wheel frame ``S2`` -- wheel axis ``z``, roller 1's axis through ``(a, 0, 0)``,
roller ``j`` (1-based) at angle ``2 pi (j - 1) / Z2``. The roller coordinate ``u`` is ``z``: a
roller spans ``u_min <= z <= u_max`` and stands on the disk face ``z = u_max``; the disk
extends to ``z = u_max + wheel_thickness``. Rules (not user keys): disk radius
``a + DISK_OVERHANG R``; hub on the back face, radius ``min(a - R, bore/2 + R)``, length
``wheel_thickness``; each pin (diameter ``pin_diameter``) runs from the roller's free end
through the roller and the disk to the disk's back face, in a hole of the same diameter in
roller and disk.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .design import Design

DISK_OVERHANG = 1.25  # x R: disk radius beyond the roller axis circle


@dataclass(frozen=True)
class WheelLayout:
    """Dimensions of the wheel parts, mm (see the module docstring).

    Attributes:
        a: Centre distance, the radius of the roller axis circle.
        R: Roller radius.
        z2: Number of rollers.
        u_min: Roller free end along ``u``.
        u_max: Disk face, where the rollers stand.
        pin_radius: Pin radius (also the hole in roller and disk).
        thickness: Disk thickness beyond ``u_max``; the hub is as long again.
        bore_radius: Wheel bore radius.
        outer_radius: Disk outer radius, ``a + DISK_OVERHANG R``.
        hub_radius: Hub radius on the back face.
    """

    a: float
    R: float
    z2: int
    u_min: float
    u_max: float
    pin_radius: float
    thickness: float
    bore_radius: float
    outer_radius: float
    hub_radius: float

    @classmethod
    def of(cls, design: Design) -> WheelLayout:
        """The wheel of ``design``."""
        bore = design.wheel_bore_diameter / 2
        return cls(
            a=design.a,
            R=design.R,
            z2=design.z2,
            u_min=design.u_min,
            u_max=design.u_max,
            pin_radius=design.pin_diameter / 2,
            thickness=design.wheel_thickness,
            bore_radius=bore,
            outer_radius=design.a + DISK_OVERHANG * design.R,
            hub_radius=min(design.a - design.R, bore + design.R),
        )

    @property
    def back(self) -> float:
        """``u`` of the disk's back face, mm."""
        return self.u_max + self.thickness

    def roller_angle(self, index: int) -> float:
        """Angle of roller ``index`` (0-based) about the wheel axis, rad."""
        return 2 * math.pi * index / self.z2

    def part_names(self) -> list[str]:
        """Names of the parts as users read them: ``disk``, ``roller_01`` .., ``pin_01`` .."""
        width = max(2, len(str(self.z2)))
        return (
            ["disk"]
            + [f"roller_{j + 1:0{width}d}" for j in range(self.z2)]
            + [f"pin_{j + 1:0{width}d}" for j in range(self.z2)]
        )


def roller_number(design: Design, index: int) -> int:
    """Number users read (CAD part ``roller_NN``, 1-based) of the kinematic roller ``index``.

    eq. (22) and the checker number rollers ``j = 0 .. Z2-1`` in the right-hand model; a left
    hand is its mirror ``z1 -> -z1``, which maps roller ``j`` onto the wheel's roller ``-j``.
    The physical roller is therefore ``hand * j mod Z2`` (0-based), ``roller_01`` being 0.
    """
    return (design.hand * int(index)) % design.z2 + 1
