"""Python API: ``build(params_or_design)`` -> the worm, the wheel and their assembly.

Frames: ``worm`` in the worm frame S1 (eq. 22, worm axis z, phi1 = 0, centred on z = 0);
``wheel`` in the wheel frame S2 (axis z, roller 1's axis through (a, 0, 0)); ``assembly`` in
the worm fixed frame Sn with both placed at the chosen worm angle (see
:mod:`rollerworm.cad.assembly`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry.design import Design
from ..geometry.groove import Groove
from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from .assembly import (
    Node,
    drive_assembly,
    drive_tree,
    matrix,
    wheel_assembly,
    wheel_placement,
    wheel_tree,
    worm_placement,
)
from .wheel import WheelParts, build_wheel
from .worm import WormSolid, build_worm


@dataclass(frozen=True)
class DriveModel:
    """Solids of one drive.

    Attributes:
        design: The resolved design.
        worm_solid: Worm B-rep (S1) and construction figures.
        wheel_parts: Disk, rollers and pins (S2).
        phi1: Worm angle of the assembly, rad.
    """

    design: Design
    worm_solid: WormSolid
    wheel_parts: WheelParts
    phi1: float = 0.0

    @property
    def worm(self):
        """The worm as a cadquery ``Solid`` in S1 (imports cadquery)."""
        import cadquery as cq

        return cq.Solid(self.worm_solid.shape)

    @property
    def wheel(self):
        """The wheel's named solids (``disk``, ``roller_01`` .., ``pin_01`` ..) in S2, as a
        cadquery ``Assembly`` (imports cadquery)."""
        return wheel_assembly(self.wheel_parts)

    @property
    def assembly(self):
        """Worm and wheel placed in the worm fixed frame Sn at ``phi1``, as a cadquery
        ``Assembly`` (imports cadquery)."""
        return drive_assembly(self.design, self.worm_solid.shape, self.wheel_parts, self.phi1)

    @property
    def wheel_tree(self) -> Node:
        """:attr:`wheel` as a plain OCP assembly tree (what ``wheel.step`` is written from)."""
        return wheel_tree(self.wheel_parts)

    @property
    def assembly_tree(self) -> Node:
        """:attr:`assembly` as a plain OCP assembly tree (``assembly.step`` is written from it)."""
        return drive_tree(self.design, self.worm_solid.shape, self.wheel_parts, self.phi1)

    @property
    def placements(self) -> dict[str, np.ndarray]:
        """4x4 matrices (mm, column vectors) placing ``worm`` (S1 -> Sn) and ``wheel``
        (S2 -> Sn) in the assembly at ``phi1``."""
        return {
            "worm": matrix(worm_placement(self.phi1)),
            "wheel": matrix(wheel_placement(self.design, self.phi1)),
        }

    def to_build123d(self) -> dict:
        """The parts as build123d objects (build123d is imported only here).

        Returns:
            ``{"worm": Solid, "wheel": Compound}``; the wheel's children carry the part names
            as ``label``.

        Raises:
            ImportError: build123d is not installed (``pip install rollerworm[build123d]``).
        """
        import build123d as bd

        children = []
        for name, shape in self.wheel_parts.named():
            solid = bd.Solid(shape)
            solid.label = name
            children.append(solid)
        worm = bd.Solid(self.worm_solid.shape)
        worm.label = "worm"
        return {"worm": worm, "wheel": bd.Compound(children=children, label="wheel")}


def build(
    params_or_design: DriveParams | Design,
    phi1_deg: float = 0.0,
    grooves: tuple[Groove, ...] | None = None,
) -> DriveModel:
    """Build the worm, the wheel and their assembly.

    Args:
        params_or_design: User parameters (resolved here) or a resolved design.
        phi1_deg: Worm angle of the assembly, degrees.
        grooves: The worm sections' sampled grooves, if sampled already (see
            :func:`~rollerworm.cad.worm.build_worm`).

    Returns:
        The drive's solids.

    Raises:
        DesignError: Invalid parameters or a design whose solids cannot be built.
    """
    design = params_or_design if isinstance(params_or_design, Design) else resolve(params_or_design)
    worm = build_worm(design, grooves)
    return DriveModel(design, worm, build_wheel(design), math.radians(phi1_deg))
