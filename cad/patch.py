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
from scipy.interpolate import BSpline

from ..geometry.arrays import FloatArray
from ..geometry.errors import InternalError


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

    @functools.cached_property
    def _bases(self) -> dict[tuple[str, int], BSpline]:
        out = {}
        for name, knots, k in (
            ("s", self.s_knots, self.s_degree),
            ("t", self.t_knots, self.t_degree),
        ):
            b = BSpline(knots, np.eye(len(knots) - k - 1), k, extrapolate=True)
            out[(name, 0)], out[(name, 1)] = b, b.derivative(1)
        return out

    def _combine(self, bs: FloatArray, bt: FloatArray) -> FloatArray:
        n_s, n_t, _ = self.poles.shape
        rows = (bs @ self.poles.reshape(n_s, n_t * 3)).reshape(len(bs), n_t, 3)
        return (rows * bt[:, :, None]).sum(1)

    def points(self, s: FloatArray, t: FloatArray) -> FloatArray:
        """``S`` at the parameter pairs ``(s, t)`` (equal shapes): points (..., 3), mm."""
        s, t = np.asarray(s, float), np.asarray(t, float)
        b = self._bases
        out = self._combine(b[("s", 0)](s.ravel()), b[("t", 0)](t.ravel()))
        return out.reshape(*s.shape, 3)

    def derivatives(
        self, s: FloatArray, t: FloatArray
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``S``, ``dS/ds`` and ``dS/dt`` at the parameter pairs, each (..., 3)."""
        s, t = np.asarray(s, float), np.asarray(t, float)
        b = self._bases
        bs, bt = b[("s", 0)](s.ravel()), b[("t", 0)](t.ravel())
        ds, dt = b[("s", 1)](s.ravel()), b[("t", 1)](t.ravel())
        shape = (*s.shape, 3)
        return (
            self._combine(bs, bt).reshape(shape),
            self._combine(ds, bt).reshape(shape),
            self._combine(bs, dt).reshape(shape),
        )

    def grid(self, s: FloatArray, t: FloatArray) -> FloatArray:
        """``S`` on the grid ``s x t``: points (len(s), len(t), 3), mm."""
        b = self._bases
        n_s, n_t, _ = self.poles.shape
        rows = (b[("s", 0)](s) @ self.poles.reshape(n_s, n_t * 3)).reshape(len(s), n_t, 3)
        return np.tensordot(rows, b[("t", 0)](t), axes=([1], [1])).transpose(0, 2, 1)


def _side_paths(p: Patch) -> dict[int, tuple[FloatArray, FloatArray]]:
    """The four sides of the parameter rectangle, counter-clockwise, 3 parameters each:
    0 ``s = s0``, 1 ``t = t1``, 2 ``s = s1``, 3 ``t = t0``."""
    s0, s1, t0, t1 = p.bounds
    f = np.array([0.0, 0.5, 1.0])
    return {
        3: (s0 + f * (s1 - s0), np.full(3, t0)),
        2: (np.full(3, s1), t0 + f * (t1 - t0)),
        1: (s1 - f * (s1 - s0), np.full(3, t1)),
        0: (np.full(3, s0), t1 - f * (t1 - t0)),
    }


def orient(patches: list[Patch]) -> tuple[float, ...]:
    """Signs that turn each patch's natural normal ``dS/ds x dS/dt`` outward of the closed
    surface the patches form (the groove of one start).

    Neighbours sharing a whole side get opposite traversal directions of it (a consistent
    orientation); a side met by several shorter sides (the ends of the groove top against
    the split cap) is skipped, the rest keeps the patches connected. The sign of the enclosed
    volume (divergence theorem, 8 x 8 Gauss points per patch) then fixes the global sense.

    Raises:
        InternalError: The patches do not form one connected, orientable closed surface.
    """
    sides: dict[tuple, list[tuple[int, FloatArray]]] = {}
    for j, p in enumerate(patches):
        for ss, tt in _side_paths(p).values():
            pts = p.points(ss, tt)
            if np.linalg.norm(pts[0] - pts[2]) < 1e-9:
                continue  # a collapsed side
            ends = frozenset((tuple(np.round(pts[0], 5)), tuple(np.round(pts[2], 5))))
            sides.setdefault((tuple(np.round(pts[1], 5)), ends), []).append((j, pts[0]))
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
    x, w = np.polynomial.legendre.leggauss(8)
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
