"""Intersection volumes of the worm mesh with the placed, shrunk wheel parts (manifold3d).

Speed: a boolean costs time in proportion to the triangles of both operands, and the worm has
1e5-1e6 of them while the wheel touches a small part. Every wheel point has roller coordinate
``u >= u_min`` and lies at ``y_n = u`` in the worm's fixed frame, so only the worm inside the
half-space ``y_n >= u_min - tol`` can meet the wheel: in the worm frame a sector of half-angle
``acos((u_min - tol) / r_max)`` around the direction ``pi/2 + phi1``. The worm is split once
into angular wedges (:class:`WormWedges`, exact plane cuts); at each step the rollers whose
bounding box meets the worm's (roller united with its pin) and the wheel disk, if its box does,
are composed into one solid and intersected with the wedges of the sector only. When that total
is non-empty the parts are intersected one by one to attribute it. The parts are shrunk by the
tolerance (:mod:`.wheel_parts`), so a non-empty result means the worm mesh enters a true part
deeper than the tolerance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import manifold3d as m3d
import numpy as np

from .wheel_parts import PART_KINDS

VOLUME_EPS = 1e-9  # mm^3: volumes below this are round-off of touching faces


def _box(solid: m3d.Manifold) -> np.ndarray:
    b = solid.bounding_box()
    return np.array([b[:3], b[3:]])


def boxes_overlap(box: np.ndarray, other: np.ndarray) -> bool:
    """True if two axis-aligned boxes ``[[min xyz], [max xyz]]`` meet."""
    return bool(np.all(box[0] <= other[1]) and np.all(box[1] >= other[0]))


@dataclass(frozen=True)
class WormWedges:
    """The worm solid (axis z) cut into equal angular wedges.

    Attributes:
        solids: Wedge ``w`` spans polar angles ``[2 pi w / n, 2 pi (w + 1) / n]``.
        bounds: (2, 3) bounding box of the whole worm, mm.
        r_max: Largest worm radius, mm.
    """

    solids: tuple
    bounds: np.ndarray
    r_max: float

    @classmethod
    def split(cls, worm: m3d.Manifold, vertices: np.ndarray, wedges: int = 12) -> "WormWedges":
        """Cut ``worm`` into ``wedges`` wedges; ``vertices`` (n, 3) give its largest radius."""
        cells = []
        for w in range(wedges):
            t0, t1 = 2 * math.pi * w / wedges, 2 * math.pi * (w + 1) / wedges
            cell = worm.trim_by_plane((-math.sin(t0), math.cos(t0), 0.0), 0.0)
            cell = cell.trim_by_plane((math.sin(t1), -math.cos(t1), 0.0), 0.0)
            cell.num_tri()  # evaluate now, not lazily inside the first step
            cells.append(cell)
        r_max = float(np.hypot(vertices[:, 0], vertices[:, 1]).max())
        return cls(tuple(cells), _box(worm), r_max)

    def sector(self, phi1: float, y_min: float) -> list:
        """Wedges meeting the half-space ``y_n >= y_min`` of the fixed frame at worm angle ``phi1``."""
        n = len(self.solids)
        if y_min <= -self.r_max:
            return list(self.solids)
        half = math.acos(min(1.0, max(-1.0, y_min / self.r_max)))
        centre = math.pi / 2 + phi1
        out = []
        for w in range(n):
            mid = 2 * math.pi * (w + 0.5) / n
            off = abs((mid - centre + math.pi) % (2 * math.pi) - math.pi)
            if off <= half + math.pi / n:
                out.append(self.solids[w])
        return out


def _volume(cells: list, part: m3d.Manifold) -> float:
    v = float(sum((c ^ part).volume() for c in cells))
    return v if v > VOLUME_EPS else 0.0


def step_volumes(worm: WormWedges, solids: dict, roller_mats: dict, wheel_mat: np.ndarray,
                 z2: int, phi1: float, y_min: float) -> tuple[dict, int]:
    """Intersection volume of every part with the worm at one step.

    Args:
        worm: The split worm.
        solids: Part kind -> shrunk solid in its roller frame
            (:meth:`~.wheel_parts.WheelGeometry.shrunk_solids`, with ``"assembly"``).
        roller_mats: Roller index -> 3x4 affine (roller frame -> worm frame), all rollers.
        wheel_mat: 3x4 affine of any roller frame, for the wheel disk.
        z2: Number of rollers.
        phi1: Worm angle of the step, rad.
        y_min: Lowest fixed-frame ``y_n`` (roller coordinate ``u``) of any part, mm.

    Returns:
        (part kind -> (Z2,) volumes in mm^3, the wheel's total in every entry of "wheel";
        number of rollers whose box meets the worm and were tested).
    """
    out = {kind: np.zeros(z2) for kind in PART_KINDS}
    placed = {}
    for j, mat in roller_mats.items():
        assembly = solids["assembly"].transform(mat)
        if boxes_overlap(_box(assembly), worm.bounds):
            placed[j] = assembly
    wheel = solids["wheel"].transform(wheel_mat)
    with_wheel = boxes_overlap(_box(wheel), worm.bounds)
    parts = list(placed.values()) + ([wheel] if with_wheel else [])
    if not parts:
        return out, 0
    cells = worm.sector(phi1, y_min)
    if _volume(cells, m3d.Manifold.compose(parts)) == 0.0:
        return out, len(placed)
    for j in placed:
        if _volume(cells, placed[j]) > 0.0:
            for kind in ("roller", "pin"):
                out[kind][j] = _volume(cells, solids[kind].transform(roller_mats[j]))
    if with_wheel:
        out["wheel"][:] = _volume(cells, wheel)
    return out, len(placed)
