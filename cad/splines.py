"""B-spline basis functions and not-a-knot cubic interpolation in numpy.

The groove faces are evaluated and their trim curves interpolated many thousand times a build;
these few lines do it without importing scipy (0.6 s and 50 MiB at start-up). Algorithms A2.1
to A2.3 of Piegl and Tiller, *The NURBS Book*, 2nd ed. (1997); the interpolation is scipy's
``make_interp_spline(x, y, k=3)`` (not-a-knot end conditions: the interior knots are the data
sites without the second and the second-last), checked against it in the tests.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from ..geometry.arrays import FloatArray

IndexArray = npt.NDArray[np.intp]


def nonzero_basis(
    knots: FloatArray, k: int, x: FloatArray, derivative: bool = False
) -> tuple[FloatArray, FloatArray | None, IndexArray]:
    """The k + 1 basis functions of degree k that are not zero at each point x: their values
    (len(x), k + 1), their first derivatives (or None) and the index of the first (len(x),).

    x is clamped to the knots' range. Within a span of positive length every denominator of
    the recursion is positive, so no division needs guarding (A2.2); the derivative's may be
    zero at a clamped end, where the function it divides is zero too (A2.3).
    """
    knots = np.asarray(knots, float)
    x = np.maximum(np.minimum(np.asarray(x, float), knots[-k - 1]), knots[k])
    n = len(knots) - k - 1
    span = k + np.searchsorted(knots[k + 1 : n], x, side="right")  # in k .. n - 1
    # one row a knot and a column a point: the recursion's slices are contiguous blocks
    K = knots[span + np.arange(-k + 1, k + 1)[:, None]]  # K[j] = knots[span - k + 1 + j]
    rows = [np.ones((1, len(x)))]
    for p in range(1, k + 1):  # the p + 1 values of degree p from the p of degree p - 1
        upper, lower = K[k : k + p], K[k - p : k]
        temp = rows[-1] / (upper - lower)
        cur = np.zeros((p + 1, len(x)))
        cur[:p] = (upper - x) * temp
        cur[1:] += (x - lower) * temp
        rows.append(cur)
    slope = None
    if derivative:  # N'_j = k (N_{j-1, k-1} / d_{j-1} - N_{j, k-1} / d_j), d_j = K[j + k] - K[j]
        d = K[k:] - K[:k]
        term = np.divide(k * rows[k - 1], d, out=np.zeros_like(d), where=d > 0)
        slope = np.zeros((k + 1, len(x)))
        slope[1:] = term
        slope[:-1] -= term
        slope = np.ascontiguousarray(slope.T)
    # returned a point a row, in memory too: einsum's sums over them keep their order and bits
    return np.ascontiguousarray(rows[k].T), slope, span - k


def basis(knots: FloatArray, k: int, x: FloatArray, derivative: int = 0) -> FloatArray:
    """Values (len(x), n) of all n = len(knots) - k - 1 basis functions of degree k (or their
    first derivatives) at the points x."""
    values, slope, first = nonzero_basis(knots, k, x, bool(derivative))
    if derivative:
        assert slope is not None
        values = slope
    out = np.zeros((len(values), len(knots) - k - 1))
    np.put_along_axis(out, first[:, None] + np.arange(k + 1)[None, :], values, axis=1)
    return out


@dataclass(frozen=True)
class Spline:
    """A B-spline curve: full knot vector ``t``, control points ``c`` (n, d), degree ``k``."""

    t: FloatArray
    c: FloatArray
    k: int

    def __call__(self, x: FloatArray) -> FloatArray:
        """Points (len(x), d) at the parameters x."""
        values, _, first = nonzero_basis(self.t, self.k, x)
        return np.einsum("ma,mad->md", values, self.c[first[:, None] + np.arange(self.k + 1)])


def interpolating(x: FloatArray, y: FloatArray) -> Spline:
    """The spline through the points y (n, d) at the increasing sites x (n,): cubic with
    not-a-knot ends for n >= 4, of degree n - 1 (one Bezier piece) for fewer."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    n = len(x)
    k = min(3, n - 1)
    inner = x[2:-2] if k == 3 else x[:0]
    t = np.concatenate([np.full(k + 1, x[0]), inner, np.full(k + 1, x[-1])])
    c = np.asarray(np.linalg.solve(basis(t, k, x), y), dtype=np.float64)
    return Spline(t, c, k)
