"""Pass planning: roughing levels, the finishing pass and the split worm's relief passes.

Every pass moves the cutter along the generating path of one worm start
(:mod:`rollerworm.machining.frames`) over every wheel angle at which the roller can touch the
blank (:func:`rollerworm.geometry.groove.groove_phi2_range`, both ends outside the blank, so each
pass starts and ends in the air):

* **roughing**, tool 1 (diameter ``<= 2R``, on the same path, so it leaves ``R - D/2`` on both
  flanks): equal levels of at most ``stepdown`` from the blank's surface (the tip radius) down
  to ``stock`` above the lowest groove floor; a level never goes below ``floor + stock``;
* **finishing**, tool 2 = the roller's diameter: end face on the groove floor of the B-rep worm,
  so the side of the cutter generates both flanks of eq. (22);
* **relief** (split layout): section A's passive flank B and section B's passive flank A are
  cut by the finishing cutter shifted along the worm axis by ``delta`` towards that flank's
  material. A shift moves the flank along its normal by ``delta |n_z|``; ``delta`` is
  ``(flank_relief + tolerance) / min |n_z|`` over the passive flank, so every point is relieved
  by at least ``flank_relief`` after the interpolation error. The shifted groove lies inside the
  exact one on the working side, so the working flank is not touched. Each relief pass stops
  (or starts) where the passive flank's contact line crosses the middle of the gap, ``z = 0``:
  the section's passive flank is done and the other section's working flank, ``gap / 2`` away,
  is not reached.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from typing import cast

import numpy as np

from ..geometry.arrays import FloatArray, Floats
from ..geometry.choices import Layout
from ..geometry.design import Design
from ..geometry.errors import DesignError
from ..geometry.groove import groove_phi2_range
from .frames import blank_angle_deg, cutter_axis
from .interpolation import groove_floor, path_nodes
from .options import CuttingOptions

SAFE_HEIGHT = 5.0  # mm above the tip radius for rapid moves


class PassKind(StrEnum):
    """What a :class:`Pass` cuts."""

    ROUGHING = "roughing"
    FINISHING = "finishing"
    RELIEF = "relief"


@dataclass(frozen=True)
class Pass:
    """One sweep of the cutter along the generating path of one worm start.

    Attributes:
        kind: ``"roughing"``, ``"finishing"`` or ``"relief"``.
        tool: Tool number (1 roughing, 2 finishing; 1 for both when they are the same).
        start: Worm start, 0-based (start 1 of ``worm.step`` is 0).
        phi1: Worm angles of the program points, rad.
        points: Machine positions (n, 4): X, Y, Z in mm, A in deg.
        level: Nominal end-face height of a roughing level, mm (the floor for finishing).
        shift: Axial shift of the cutter (relief), mm.
    """

    kind: PassKind
    tool: int
    start: int
    phi1: FloatArray
    points: FloatArray
    level: float
    shift: float = 0.0


def groove_depth(design: Design) -> float:
    """Deepest groove: tip radius less the lowest groove floor, mm."""
    lo, hi = _phi2_span(design)
    return design.tip_radius - float(groove_floor(design, np.linspace(lo, hi, 721)).min())


def _phi2_span(design: Design) -> tuple[float, float]:
    half = design.worm_length / 2
    return groove_phi2_range(design, (-half, half))


def _points(
    design: Design, phi1: FloatArray, start: int, z: Floats, shift: float = 0.0
) -> FloatArray:
    x, y = cutter_axis(design, design.i21 * phi1)
    return np.stack([x + shift, y, z, blank_angle_deg(phi1, start, design.z1)], axis=-1)


def _passive_normals(
    design: Design, flank: str, z_range: tuple[float, float], n: int = 121
) -> FloatArray:
    """Normals (k, 3) of a passive flank over its section, inside the blank (S1)."""
    env = design.envelope
    lo, hi = groove_phi2_range(design, z_range)
    u = np.linspace(design.u_min, design.u_max, 41)
    phi1 = np.linspace(lo, hi, n) / env.i21
    pts = env.flank_points(u[None, :], phi1[:, None], flank)
    rho = np.hypot(pts[..., 0], pts[..., 1])
    keep = (rho <= design.tip_radius) & (pts[..., 2] >= z_range[0]) & (pts[..., 2] <= z_range[1])
    return env.flank_normals(u[None, :], phi1[:, None], flank)[keep]


def _gap_crossing(design: Design, flank: str) -> float:
    """Wheel angle (rad) at which ``flank``'s contact line (in the blank) is centred on z = 0."""
    env = design.envelope
    u = np.linspace(design.u_min, design.tip_radius, 81)

    def centre(phi2: float) -> tuple[float, float]:
        p = env.flank_points(u, phi2 / env.i21, flank)
        inside = np.hypot(p[:, 0], p[:, 1]) <= design.tip_radius
        if not inside.any():  # far from mid mesh: the roller axis's side is what counts
            return design.hand * design.a * math.sin(phi2), 0.0
        z = p[inside, 2]
        return 0.5 * (z.min() + z.max()), z.max() - z.min()

    lo, hi = -0.5, 0.5  # rad; the axis is at hand a sin(phi2), the contact line beside it
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if design.hand * centre(mid)[0] < 0:
            lo = mid
        else:
            hi = mid
    phi2 = 0.5 * (lo + hi)
    spread = centre(phi2)[1]
    if spread > design.split_gap / 2:
        raise DesignError(
            f"split_gap {design.split_gap:g} mm is too small to machine the "
            f"relief: a contact line spans {spread:.2f} mm axially (at most "
            f"half the gap)",
            "split_gap",
        )
    return phi2


def relief_passes(design: Design, tolerance: float, tool: int) -> list[Pass]:
    """The relief passes of a split worm (none for one section), start 0."""
    if design.layout != Layout.SPLIT:
        return []
    out: list[Pass] = []
    for z_range, offsets in design.sections():
        if not offsets:  # flank_relief = 0: nothing to relieve
            continue
        passive = max(offsets, key=lambda flank: offsets[flank])
        nz = _passive_normals(design, passive, z_range)[:, 2]
        # the tolerance on top: the interpolation may leave that much of the relief standing
        delta = (design.params.flank_relief + tolerance) / float(np.abs(nz).min())
        shift = math.copysign(delta, float(nz.mean()))  # towards the passive flank's material
        lo, hi = groove_phi2_range(design, z_range)
        cross = _gap_crossing(design, passive)
        if design.hand * (z_range[0] + z_range[1]) < 0:
            hi = cross
        else:
            lo = cross
        phi1 = path_nodes(design, lo / design.i21, hi / design.i21, tolerance)
        out.append(
            Pass(
                PassKind.RELIEF,
                tool,
                0,
                phi1,
                _points(design, phi1, 0, groove_floor(design, design.i21 * phi1), shift),
                float(groove_floor(design, 0.0)[0]),
                shift,
            )
        )
    return out


def plan_passes(design: Design, options: CuttingOptions) -> list[Pass]:
    """Every pass of the program in machining order: roughing of every start, then finishing.

    Args:
        design: The drive.
        options: Validated options (:func:`rollerworm.machining.options.validate`).
    """
    lo, hi = _phi2_span(design)
    phi1 = path_nodes(design, lo / design.i21, hi / design.i21, options.tolerance)
    floor = groove_floor(design, design.i21 * phi1)
    same_tool = math.isclose(
        cast(float, options.tool_diameter), 2 * design.R, rel_tol=0, abs_tol=1e-9
    )
    finish_tool = 1 if same_tool else 2
    bottom = float(floor.min()) + options.stock
    # equal levels of at most `stepdown` from the blank's surface down to floor + stock
    n = max(1, math.ceil((design.tip_radius - bottom) / options.stepdown - 1e-9))
    levels = [design.tip_radius - (k + 1) * (design.tip_radius - bottom) / n for k in range(n)]
    relief = relief_passes(design, options.tolerance, finish_tool)
    passes: list[Pass] = []
    for start in range(design.z1):
        for level in levels:
            zz = np.maximum(level, floor + options.stock)
            passes.append(
                Pass(PassKind.ROUGHING, 1, start, phi1, _points(design, phi1, start, zz), level)
            )
    for start in range(design.z1):
        passes.append(
            Pass(
                PassKind.FINISHING,
                finish_tool,
                start,
                phi1,
                _points(design, phi1, start, floor),
                float(floor.min()),
            )
        )
        for rp in relief:
            pts = rp.points.copy()
            pts[:, 3] = blank_angle_deg(rp.phi1, start, design.z1)
            passes.append(
                Pass(PassKind.RELIEF, finish_tool, start, rp.phi1, pts, rp.level, rp.shift)
            )
    return passes
