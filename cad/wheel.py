"""The roller wheel as B-rep: disk with hub and bore, Z2 rollers and their pins, as separate solids.

Dimensions and frame: :class:`rollerworm.geometry.wheel.WheelLayout` (wheel frame ``S2``). A
hub keyway (:mod:`rollerworm.geometry.mounting`) runs on ``+x`` through disk and hub, cut in the
same Boolean as the pin holes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import mounting
from ..geometry.design import Design
from ..geometry.meridian import chamfered_tube
from ..geometry.wheel import WheelLayout
from . import surfaces as sf
from .tessellation import ANGULAR_DEFLECTION, tessellate


@dataclass(frozen=True)
class WheelParts:
    """Solids of the wheel in the wheel frame S2 (``TopoDS_Shape``).

    Attributes:
        layout: The dimensions they were built from.
        disk: Disk with hub, bore (and its keyway) and pin holes.
        rollers: Roller tubes, roller 1 first.
        pins: Pins, pin 1 in roller 1.
    """

    layout: WheelLayout
    disk: object
    rollers: tuple
    pins: tuple

    def named(self) -> list[tuple[str, object]]:
        """(name, solid) pairs: ``disk``, ``roller_01`` .., ``pin_01`` .."""
        return list(zip(self.layout.part_names(), (self.disk, *self.rollers, *self.pins)))


def build_wheel(design: Design) -> WheelParts:
    """Build the wheel solids of a design.

    Args:
        design: A resolved drive.

    Returns:
        The disk, rollers and pins in the wheel frame S2.
    """
    w = WheelLayout.of(design)
    face, back = w.u_max, w.back
    disk_profile = [
        (w.bore_radius, face),
        (w.outer_radius, face),
        (w.outer_radius, back),
        (w.hub_radius, back),
        (w.hub_radius, back + w.thickness),
        (w.bore_radius, back + w.thickness),
    ]
    roller0 = sf.translated(
        sf.revolved(chamfered_tube(w.R, w.pin_radius, w.u_min, w.u_max, 0.0)), (w.a, 0.0, 0.0)
    )
    pin0 = sf.translated(
        sf.revolved([(0.0, w.u_min), (w.pin_radius, w.u_min), (w.pin_radius, back), (0.0, back)]),
        (w.a, 0.0, 0.0),
    )
    rollers = tuple(sf.rotated_z(roller0, w.roller_angle(j)) if j else roller0 for j in range(w.z2))
    pins = tuple(sf.rotated_z(pin0, w.roller_angle(j)) if j else pin0 for j in range(w.z2))
    keyway = mounting.wheel_feature(design)
    holes = (
        list(pins)
        if keyway is None
        else list(pins)
        + [
            sf.keyway_prism(
                keyway.bottom_radius, keyway.width, face - 1.0, back + w.thickness + 1.0
            )
        ]
    )
    disk = sf.single_solid(sf.boolean("cut", [sf.revolved(disk_profile)], holes), "the wheel disk")
    return WheelParts(w, disk, rollers, pins)


def wheel_meshes(
    parts: WheelParts, tolerance: float, angular: float = ANGULAR_DEFLECTION, parallel: bool = True
) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Triangle meshes of every wheel part in S2, in the order of :meth:`WheelParts.named`.

    The disk, roller 1 and pin 1 are tessellated; every other roller and pin is the mesh of
    roller 1 / pin 1 turned about the wheel axis by its roller angle, as :func:`build_wheel`
    turns the solids (tessellating the Z2 copies one by one took 0.24 s of the sample's build).

    Args:
        parts: The wheel solids.
        tolerance: Linear deflection, mm.
        angular: Angular deflection, rad.
        parallel: See :func:`~rollerworm.cad.tessellation.tessellate`.

    Returns:
        ``(name, vertices (n, 3), triangles (m, 3))`` per part, mm.
    """
    w = parts.layout
    disk, roller, pin = (
        tessellate(s, tolerance, angular, parallel)
        for s in (parts.disk, parts.rollers[0], parts.pins[0])
    )

    def turned(mesh, j):
        c, s = np.cos(w.roller_angle(j)), np.sin(w.roller_angle(j))
        return mesh[0] @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]).T, mesh[1]

    meshes = (
        [disk] + [turned(roller, j) for j in range(w.z2)] + [turned(pin, j) for j in range(w.z2)]
    )
    return [(name, v, t) for (name, _), (v, t) in zip(parts.named(), meshes, strict=True)]
