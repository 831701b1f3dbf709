"""The roller wheel as checked against the worm: rollers, pins and wheel disk, and their poses.

Every part is a solid of revolution about an axis parallel to the wheel axis, described in the
roller frame ``S0`` of roller ``j`` (``z0 = u`` along the wheel axis, wheel axis through
``(-a, 0)``):

* roller: cylinder of radius ``R`` about the roller axis, ``u_min <= u <= u_max`` (its top sits
  on the wheel face at ``u_max``);
* pin: cylinder of ``pin_diameter`` about the roller axis through the roller and the wheel,
  ``u_min <= u <= u_max + wheel_thickness``;
* wheel disk: annulus about the wheel axis between the bore radius and ``a + 1.25 R``
  (:data:`rollerworm.cad.wheel.DISK_OVERHANG`), ``u_max <= u <= u_max + wheel_thickness``; the
  hub sits on the back face, away from the worm, and is not checked.

Tessellation (manifold3d): a circle of radius ``r`` gets the smallest segment count ``n`` with
sagitta ``r (1 - cos(pi/n)) <= tol``. The checked solids are shrunk so that every point of the
polygonal part lies at least ``tol`` inside the TRUE part: outer polygons have their vertices on
radius ``r - tol`` (an inscribed polygon is already inside its circle), bores are circumscribed
polygons around ``r + tol``, and flat faces move ``tol`` inwards. Hence a non-empty intersection
with the worm mesh means the mesh enters a true part deeper than ``tol``, and a mesh that enters
deeper than ``2 tol`` always gives a non-empty intersection.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import manifold3d as m3d
import numpy as np

from ..geometry.design import Design

PART_KINDS = ("roller", "pin", "wheel")


def segments_for(radius: float, tol: float) -> int:
    """Smallest polygon segment count whose sagitta on ``radius`` (mm) is ``<= tol`` (mm)."""
    if tol >= radius:
        return 8
    return max(8, math.ceil(math.pi / math.acos(1.0 - tol / radius)))


@dataclass(frozen=True)
class WheelGeometry:
    """Dimensions of the checked wheel parts, mm (see the module docstring).

    Attributes:
        a: Centre distance (roller axis radius on the wheel).
        R: Roller radius.
        u_min, u_max: Roller body along ``u``.
        pin_radius: Pin radius.
        thickness: Wheel disk thickness above ``u_max``.
        bore_radius: Wheel bore radius.
        outer_radius: Wheel disk outer radius, ``a + DISK_OVERHANG R``.
        z2: Number of rollers.
    """

    a: float
    R: float
    u_min: float
    u_max: float
    pin_radius: float
    thickness: float
    bore_radius: float
    outer_radius: float
    z2: int

    @classmethod
    def of(cls, design: Design) -> "WheelGeometry":
        """Wheel parts of ``design``."""
        from ..cad.wheel import DISK_OVERHANG

        return cls(a=design.a, R=design.R, u_min=design.u_min, u_max=design.u_max,
                   pin_radius=design.pin_diameter / 2, thickness=design.wheel_thickness,
                   bore_radius=design.wheel_bore_diameter / 2,
                   outer_radius=design.a + DISK_OVERHANG * design.R,
                   z2=design.z2)

    @property
    def top(self) -> float:
        """``u`` of the wheel's back face, mm."""
        return self.u_max + self.thickness

    def shrunk_solids(self, tol: float) -> dict:
        """Part kind -> manifold3d solid shrunk by ``tol`` (mm), roller frame ``S0``.

        Besides the :data:`PART_KINDS`, ``"assembly"`` is the roller united with its pin.

        The roller and pin are centred on the roller axis; the wheel disk on the wheel axis
        ``(-a, 0)``.
        """
        def cyl(r, z0, z1, n):
            return m3d.Manifold.cylinder(z1 - z0, r, r, n).translate((0.0, 0.0, z0))

        r = self.R - tol
        roller = cyl(r, self.u_min + tol, self.u_max, segments_for(self.R, tol))
        p = self.pin_radius - tol
        pin = cyl(p, self.u_min + tol, self.top - tol, segments_for(self.pin_radius, tol))
        outer = cyl(self.outer_radius - tol, self.u_max + tol, self.top - tol,
                    segments_for(self.outer_radius, tol))
        n_b = segments_for(self.bore_radius, tol)
        bore_r = (self.bore_radius + tol) / math.cos(math.pi / n_b)
        bore = cyl(bore_r, self.u_max, self.top, n_b)
        wheel = (outer - bore).translate((-self.a, 0.0, 0.0))
        return {"roller": roller, "pin": pin, "wheel": wheel, "assembly": roller + pin}

    def shrunk_bounds(self, tol: float) -> dict:
        """True solids of revolution containing the :meth:`shrunk_solids` (for :mod:`.prefilter`).

        Returns:
            ``"roller"`` / ``"pin"``: (radius, u0, u1) of a cylinder about the roller axis;
            ``"wheel"``: (r_in, r_out, u0, u1) of an annulus about the wheel axis ``(-a, 0)``.
            Polygon vertices of the outer walls lie on these radii (inscribed), the bore
            polygon is circumscribed around ``r_in``, so each polygonal part lies inside.
        """
        return {"roller": (self.R - tol, self.u_min + tol, self.u_max),
                "pin": (self.pin_radius - tol, self.u_min + tol, self.top - tol),
                "wheel": (self.bore_radius + tol, self.outer_radius - tol, self.u_max + tol,
                          self.top - tol)}


def roller_affine(design: Design, phi1: float, phi2: float) -> np.ndarray:
    """Affine 3x4 matrix mapping roller-frame points of a roller at ``phi2`` into the worm frame.

    Args:
        design: The drive (its envelope gives the kinematics, eq. 22).
        phi1: Worm angle, rad.
        phi2: Wheel angle of the roller (right-hand model), rad.

    Returns:
        ``[A | t]`` with ``r1 = A p0 + t``.
    """
    basis = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    pts = design.envelope.to_worm(basis, phi1, phi2)
    return np.column_stack([pts[1] - pts[0], pts[2] - pts[0], pts[3] - pts[0], pts[0]])
