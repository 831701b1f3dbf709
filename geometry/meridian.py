"""The turned blank of a worm section as its meridian polygon (pure numpy, mm).

The blank (tip cylinder, chamfer cones, end planes, bore) is the solid of revolution of a
convex polygon in the ``(r, z)`` half-plane. Each polygon edge sweeps one face: a plane
(``z`` constant), a cylinder (``r`` constant) or a cone; an edge on the axis (``r = 0``, no
bore) sweeps nothing. A point is inside the blank when it is on the inner side of every edge
line, so ``max_i g_i <= 0`` with ``g_i`` the signed distance of its ``(r, z)`` to edge ``i``.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from .arrays import FloatArray


class FaceKind(enum.Enum):
    """The surface an edge of the meridian polygon sweeps."""

    PLANE = "plane"
    CYLINDER = "cylinder"
    CONE = "cone"
    AXIS = "axis"


def chamfered_tube(r_out: float, r_in: float, z0: float, z1: float, chamfer: float) -> list:
    """(r, z) polygon (mm) of a (hollow) cylinder with both outer edges chamfered by ``chamfer``."""
    c = min(chamfer, 0.45 * (z1 - z0), 0.45 * (r_out - r_in))
    outer = (
        [(r_out - c, z0), (r_out, z0 + c), (r_out, z1 - c), (r_out - c, z1)]
        if c > 0
        else [(r_out, z0), (r_out, z1)]
    )
    return [(r_in, z0)] + outer + [(r_in, z1)]


@dataclass(frozen=True)
class Meridian:
    """A convex meridian polygon, vertices ``(r, z)`` in mm, clockwise in the ``(r, z)`` plane
    (the order of :func:`chamfered_tube`): edge ``i`` runs from vertex ``i`` to ``i + 1``."""

    vertices: tuple[tuple[float, float], ...]

    def edge(self, i: int) -> tuple[tuple[float, float], tuple[float, float]]:
        """End vertices of edge ``i``."""
        v = self.vertices
        return v[i], v[(i + 1) % len(v)]

    def __len__(self) -> int:
        return len(self.vertices)

    def kind(self, i: int) -> FaceKind:
        """The surface edge ``i`` sweeps."""
        (r0, z0), (r1, z1) = self.edge(i)
        if abs(z1 - z0) < 1e-12:
            return FaceKind.PLANE
        if abs(r1 - r0) < 1e-12:
            return FaceKind.AXIS if r0 < 1e-9 else FaceKind.CYLINDER
        return FaceKind.CONE

    def normal(self, i: int) -> tuple[float, float, float, float]:
        """Outward unit normal ``(n_r, n_z)`` of edge ``i`` and its first vertex ``(r0, z0)``."""
        (r0, z0), (r1, z1) = self.edge(i)
        length = math.hypot(r1 - r0, z1 - z0)
        return (z1 - z0) / length, -(r1 - r0) / length, r0, z0

    def distances(self, r: FloatArray, z: FloatArray) -> FloatArray:
        """Signed distances (len, ...) of points ``(r, z)`` to every edge line, + outside, mm."""
        out = []
        for i in range(len(self)):
            nr, nz, r0, z0 = self.normal(i)
            out.append(nr * (r - r0) + nz * (z - z0))
        return np.stack(out)

    def coords(self, i: int, pts: FloatArray) -> FloatArray:
        """2D coordinates on face ``i`` of points (n, 3) on it: ``(x, y)`` on a plane,
        ``(theta, z)`` on a cylinder or cone (theta unwrapped along the points, rad)."""
        if self.kind(i) is FaceKind.PLANE:
            return pts[:, :2].copy()
        return np.stack([np.unwrap(np.arctan2(pts[:, 1], pts[:, 0])), pts[:, 2]], -1)

    def point(self, i: int, q: FloatArray) -> FloatArray:
        """Points (n, 3) of face ``i`` at 2D coordinates ``q`` (n, 2), inverse of :meth:`coords`."""
        (r0, z0), (r1, z1) = self.edge(i)
        if self.kind(i) is FaceKind.PLANE:
            return np.stack([q[:, 0], q[:, 1], np.full(len(q), z0)], -1)
        rho = r0 + (q[:, 1] - z0) * (r1 - r0) / (z1 - z0)
        return np.stack([rho * np.cos(q[:, 0]), rho * np.sin(q[:, 0]), q[:, 1]], -1)

    def param_normal(self, i: int, p: FloatArray) -> FloatArray:
        """``d/dx x d/dy`` (plane) or ``d/dtheta x d/dz`` (cylinder, cone) at the point ``p``:
        the normal the face's 2D coordinates are counter-clockwise about (not unit)."""
        if self.kind(i) is FaceKind.PLANE:
            return np.array([0.0, 0.0, 1.0])
        (r0, z0), (r1, z1) = self.edge(i)
        slope = (r1 - r0) / (z1 - z0)
        th = math.atan2(p[1], p[0])
        c, s = math.cos(th), math.sin(th)
        rho = math.hypot(p[0], p[1])
        return np.cross([-rho * s, rho * c, 0.0], [slope * c, slope * s, 1.0])
