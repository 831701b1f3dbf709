"""The worm's flanks as a measurement sees them: every flank of every start and section in the
physical worm frame, with the working zone a plan covers and the edges a probe must keep clear of.

Frame (the built worm's, ``rollerworm build``): worm axis ``z``, origin on the axis at the middle
of the worm's length, the worm at ``phi1 = 0``; start ``k`` is start 0 turned by ``2 pi k / Z1``
about ``z``. A flank point is eq. (22)
(:meth:`~rollerworm.geometry.envelope.Envelope.flank_points`) at its parameters ``u`` (mm) and
``q`` (generating worm angle, rad), for a roller of radius ``R`` plus the split relief (the
passive flank of a split section lies that far inside). The direction of a positive deviation
``nu`` is out of the material, towards the groove: minus the flank normal of
:meth:`~rollerworm.geometry.envelope.Envelope.flank_normals`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..contact.placement import generation_u_range
from ..geometry.arrays import BoolArray, FloatArray
from ..geometry.design import Design
from ..geometry.envelope import FLANKS, Envelope, turned_about_axis
from ..geometry.flank_maps import FlankKey
from ..geometry.meshing import reach_angle


@dataclass(frozen=True)
class NominalFlank:
    """One flank of one start and section, as designed.

    Attributes:
        key: ``(section, flank, start)``.
        envelope: The enveloping model of this flank (roller radius ``R`` + relief, the hand).
        z_range: Axial extent of the section, mm.
        tip_radius: The worm's tip radius, mm.
        u_floor: Flank parameter where the flank meets the groove bottom, mm.
        zone_u: ``(u_min, u_max)``: the roller body, the working zone's extent in ``u``, mm.
        zone_q: ``(lo, hi)`` of ``q`` over which a roller within reach generates the flank, rad.
        turn: Angle of the start about the worm axis, ``2 pi start / Z1``, rad.
    """

    key: FlankKey
    envelope: Envelope
    z_range: tuple[float, float]
    tip_radius: float
    u_floor: float
    zone_u: tuple[float, float]
    zone_q: tuple[float, float]
    turn: float

    @property
    def flank(self) -> str:
        return self.key[1]

    def points(self, u: FloatArray | float, q: FloatArray | float) -> FloatArray:
        """Flank points (..., 3) at ``(u, q)`` in the physical worm frame, mm."""
        return turned_about_axis(self.envelope.flank_points(u, q, self.flank), self.turn)

    def directions(self, u: FloatArray | float, q: FloatArray | float) -> FloatArray:
        """Unit direction (..., 3) of a positive deviation (out of the material) at ``(u, q)``."""
        return -turned_about_axis(self.envelope.flank_normals(u, q, self.flank), self.turn)

    def tangents(
        self, u: FloatArray | float, q: FloatArray | float
    ) -> tuple[FloatArray, FloatArray]:
        """``(r_u, r_q)``: tangent vectors (..., 3) at ``(u, q)``, analytic."""
        r_u, r_q = self.envelope.flank_derivatives(u, q, self.flank)
        return turned_about_axis(r_u, self.turn), turned_about_axis(r_q, self.turn)

    def exists(self, points: FloatArray, u: FloatArray) -> BoolArray:
        """Mask of points (..., 3) at parameter ``u`` on the worm: inside the tip cylinder,
        above the groove bottom and between the section's ends."""
        rho = np.hypot(points[..., 0], points[..., 1])
        z = points[..., 2]
        lo, hi = self.z_range
        return (rho <= self.tip_radius) & (z >= lo) & (z <= hi) & (u >= self.u_floor)

    def in_zone(self, points: FloatArray, u: FloatArray, q: FloatArray) -> BoolArray:
        """Mask of points that exist and lie in the working zone (roller body, reach)."""
        return (
            self.exists(points, u)
            & (u >= self.zone_u[0])
            & (u <= self.zone_u[1])
            & (q >= self.zone_q[0])
            & (q <= self.zone_q[1])
        )


def nominal_flanks(design: Design) -> list[NominalFlank]:
    """Every flank of every start and section of ``design``'s worm (print clearance left out:
    a measurement is compared with the flank designed; the clearance shows as its deviation)."""
    reach = reach_angle(design)
    q_half = reach / design.i21
    u_floor = generation_u_range(design)[0]
    out = []
    for section, (z_range, offsets) in enumerate(design.sections()):
        for flank in FLANKS:
            relief = float(offsets.get(flank, 0.0)) - design.params.print_clearance
            env = Envelope(design.a, design.i21, design.R + relief, design.hand)
            for start in range(design.z1):
                out.append(
                    NominalFlank(
                        (section, flank, start),
                        env,
                        z_range,
                        design.tip_radius,
                        u_floor,
                        (design.u_min, design.u_max),
                        (-q_half, q_half),
                        2 * math.pi * start / design.z1,
                    )
                )
    return out


def key_text(key: FlankKey, sections: int) -> str:
    """``"flank A start 1"``, with ``"section B, "`` before it on a split worm."""
    section, flank, start = key
    where = f"section {'AB'[section]}, " if sections > 1 else ""
    return f"{where}flank {flank} start {start}"
