"""Tensor-product B-spline surfaces evaluated in numpy: the groove faces of the worm.

The CAD layer fits each groove grid with a bicubic B-spline (``cad/surfaces.bspline_face``)
and hands its poles and knots here, so the worm's faces can be trimmed
(:mod:`rollerworm.cad.trim`) on exactly the surfaces the B-rep carries. Units: mm for
points, the surface's own parameters for ``(s, t)``.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from numpy.polynomial.legendre import leggauss  # imported with OCP, not in the worm's build

from ..geometry.arrays import FloatArray
from ..geometry.errors import InternalError
from ..geometry.point_ids import PointIds
from .splines import basis, nonzero_basis


@dataclass(frozen=True, eq=False)
class Patch:
    """A non-rational B-spline surface ``S(s, t)``.

    Attributes:
        poles: Control points (n_s, n_t, 3), mm.
        s_knots: Full (flat) knot vector in ``s``.
        t_knots: Full (flat) knot vector in ``t``.
        s_degree: Degree in ``s``.
        t_degree: Degree in ``t``.
    """

    poles: FloatArray
    s_knots: FloatArray
    t_knots: FloatArray
    s_degree: int
    t_degree: int

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """Parameter range ``(s0, s1, t0, t1)``."""
        ks, kt = self.s_degree, self.t_degree
        return (
            float(self.s_knots[ks]),
            float(self.s_knots[-ks - 1]),
            float(self.t_knots[kt]),
            float(self.t_knots[-kt - 1]),
        )

    @functools.cached_property
    def size(self) -> float:
        """Diagonal of the poles' bounding box per unit of parameter diagonal, mm."""
        s0, s1, t0, t1 = self.bounds
        extent = np.ptp(self.poles.reshape(-1, 3), axis=0)
        return float(np.linalg.norm(extent) / np.hypot(s1 - s0, t1 - t0))

    def _basis(self, which: str, x: FloatArray, derivative: bool = False):
        knots, k = (self.s_knots, self.s_degree) if which == "s" else (self.t_knots, self.t_degree)
        return nonzero_basis(knots, k, np.ravel(x), derivative)

    def _poles_at(self, fs, ft) -> FloatArray:
        """The poles (m, ks + 1, kt + 1, 3) weighted at each point, from the first indices of
        its non-zero basis functions in s and in t."""
        rows = fs[:, None] + np.arange(self.s_degree + 1)
        cols = ft[:, None] + np.arange(self.t_degree + 1)
        return self.poles[rows[:, :, None], cols[:, None, :]]

    @staticmethod
    def _combine(vs, vt, poles) -> FloatArray:
        """Points (m, 3) from the non-zero basis values in s and in t and their poles."""
        return np.einsum("ma,mb,mabc->mc", vs, vt, poles)

    def points(self, s: FloatArray, t: FloatArray) -> FloatArray:
        """``S`` at the parameter pairs ``(s, t)`` (equal shapes): points (..., 3), mm."""
        s, t = np.asarray(s, float), np.asarray(t, float)
        vs, _, fs = self._basis("s", s)
        vt, _, ft = self._basis("t", t)
        return self._combine(vs, vt, self._poles_at(fs, ft)).reshape(*s.shape, 3)

    def derivatives(
        self, s: FloatArray, t: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``S``, ``dS/ds`` and ``dS/dt`` at the parameter pairs, each (..., 3)."""
        s, t = np.asarray(s, float), np.asarray(t, float)
        vs, ds, fs = self._basis("s", s, True)
        vt, dt, ft = self._basis("t", t, True)
        poles = self._poles_at(fs, ft)
        shape = (*s.shape, 3)
        return (
            self._combine(vs, vt, poles).reshape(shape),
            self._combine(ds, vt, poles).reshape(shape),
            self._combine(vs, dt, poles).reshape(shape),
        )

    def grid(self, s: FloatArray, t: FloatArray) -> FloatArray:
        """``S`` on the grid ``s x t``: points (len(s), len(t), 3), mm."""
        n_s, n_t, _ = self.poles.shape
        bs = basis(self.s_knots, self.s_degree, s)
        rows = (bs @ self.poles.reshape(n_s, n_t * 3)).reshape(len(s), n_t, 3)
        bt = basis(self.t_knots, self.t_degree, t)
        return np.tensordot(rows, bt, axes=([1], [1])).transpose(0, 2, 1)


def _side_paths(p: Patch) -> tuple[FloatArray, FloatArray]:
    """The four sides of the parameter rectangle, counter-clockwise, 3 points each: their
    parameters ``s`` and ``t`` (4, 3), the sides in the order ``t = t0``, ``s = s1``,
    ``t = t1``, ``s = s0``."""
    s0, s1, t0, t1 = p.bounds
    f = np.array([0.0, 0.5, 1.0])
    s = np.stack([s0 + f * (s1 - s0), np.full(3, s1), s1 - f * (s1 - s0), np.full(3, s0)])
    t = np.stack([np.full(3, t0), t0 + f * (t1 - t0), np.full(3, t1), t1 - f * (t1 - t0)])
    return s, t


def orient(patches: list[Patch]) -> tuple[float, ...]:
    """Signs that turn each patch's natural normal ``dS/ds x dS/dt`` outward of the closed
    surface the patches form (the groove of one start).

    Neighbours sharing a whole side get opposite traversal directions of it (a consistent
    orientation); a side met by several shorter sides (the ends of the groove top against
    the split cap) is skipped, the rest keeps the patches connected. The sign of the enclosed
    volume (divergence theorem, 4 x 4 Gauss points per patch) then fixes the global sense.

    Raises:
        InternalError: The patches do not form one connected, orientable closed surface.
    """
    sides: dict[tuple[int, frozenset[int]], list[tuple[int, FloatArray]]] = {}
    ids = PointIds(1e-5)  # mm: the sides' points agree to round-off, distinct ones are far apart
    for j, p in enumerate(patches):
        pts = p.points(*_side_paths(p))  # (side, 3 points, 3)
        pts = pts[~(np.linalg.norm(pts[:, 0] - pts[:, 2], axis=1) < 1e-9)]  # not collapsed
        side_ids = np.reshape(ids.ids(pts[:, [1, 0, 2]].reshape(-1, 3)), (-1, 3))
        for (middle, a, b), ends in zip(side_ids.tolist(), pts[:, 0]):
            sides.setdefault((middle, frozenset((a, b))), []).append((j, ends))
    links: dict[int, list[tuple[int, float]]] = {j: [] for j in range(len(patches))}
    for found in sides.values():
        if len(found) == 1:
            continue
        if len(found) != 2:
            raise InternalError(f"a groove face side is shared by {len(found)} faces")
        (j, a), (k, b) = found
        rel = -1.0 if np.linalg.norm(a - b) < 1e-6 else 1.0
        links[j].append((k, rel))
        links[k].append((j, rel))
    sign = {0: 1.0}
    todo = [0]
    while todo:
        j = todo.pop()
        for k, rel in links[j]:
            if k not in sign:
                sign[k] = sign[j] * rel
                todo.append(k)
            elif sign[k] != sign[j] * rel:
                raise InternalError("the groove faces cannot be oriented consistently")
    if len(sign) != len(patches):
        raise InternalError("the groove faces do not form one connected surface")
    x, w = leggauss(4)
    volume = 0.0
    for j, p in enumerate(patches):
        s0, s1, t0, t1 = p.bounds
        S, T = np.meshgrid(
            0.5 * (s0 + s1 + (s1 - s0) * x), 0.5 * (t0 + t1 + (t1 - t0) * x), indexing="ij"
        )
        P, Ps, Pt = p.derivatives(S, T)
        weight = np.outer(w, w) * 0.25 * (s1 - s0) * (t1 - t0)
        flux = np.einsum("ijc,ijc->ij", P, np.cross(Ps, Pt))
        volume += sign[j] * float((flux * weight).sum()) / 3
    g = 1.0 if volume > 0 else -1.0
    return tuple(g * sign[j] for j in range(len(patches)))
