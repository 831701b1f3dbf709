"""Smooth maps of a worm flank's normal deviation over its parameters, and a measured worm.

A measured worm differs from eq. (22) by a normal deviation ``d(u, q)`` on each flank of each
start and section (mm, + = material added: the flank stands proud of eq. (22) towards the
groove). :class:`FlankMap` holds one such map as a polynomial in Legendre form over the flank
parameters ``u`` (mm) and ``q`` (generating worm angle, rad), normalised to ``[-1, 1]`` on the
box it was fitted over: ``d = sum c_ij P_i(s) P_j(t)`` over ``i + j <= degree``. Outside its box
the map holds its value at the box's edge (no polynomial extrapolation).

:class:`WormDeviation` collects the maps of a worm; the tooth contact analysis moves each flank
point of eq. (22) by ``-d n`` (``n`` the flank normal into the material,
:meth:`.envelope.Envelope.flank_normals`), so it analyses the measured worm
(``rollerworm.contact.tca.tca(..., worm_deviation=...)``, ``docs/model.md`` section 18).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.polynomial import legendre
from numpy.typing import NDArray

from .arrays import FloatArray

DEFAULT_DEGREE = 2
"""Total degree of a deviation map unless stated: 6 coefficients (offset, a slope along each
parameter, two curvatures and the twist). A smooth low-order map keeps the measurement noise
out of the extremes the contact analysis takes: on the seed sample, 10,000 points with 0.5 um
of noise predict the backlash within 0.28 arcsec at degree 2 and 0.48 at degree 3 (six seeds,
``tests/test_inspection.py``)."""


def term_count(degree: int) -> int:
    """Number of coefficients of a map of total ``degree``: ``(d + 1)(d + 2) / 2``."""
    return (degree + 1) * (degree + 2) // 2


def _terms(degree: int) -> list[tuple[int, int]]:
    return [(i, t - i) for t in range(degree + 1) for i in range(t + 1)]


@dataclass(frozen=True)
class FlankMap:
    """One flank's normal deviation as a Legendre polynomial over ``(u, q)``.

    Attributes:
        u_range: ``(lo, hi)`` of ``u`` the map was fitted over, mm.
        q_range: ``(lo, hi)`` of ``q`` the map was fitted over, rad.
        degree: Total degree.
        coefficients: One per term ``(i, j)``, ``i + j <= degree`` in the order of increasing
            total degree, mm.
    """

    u_range: tuple[float, float]
    q_range: tuple[float, float]
    degree: int
    coefficients: tuple[float, ...]

    def normalised(self, u: FloatArray | float, q: FloatArray | float) -> tuple[FloatArray, ...]:
        """``(s, t)``: ``u`` and ``q`` taken to ``[-1, 1]`` on the box, clipped to it."""

        def scale(x: FloatArray | float, lo: float, hi: float) -> FloatArray:
            mid, half = 0.5 * (lo + hi), max(0.5 * (hi - lo), 1e-12)
            return np.clip((np.asarray(x, float) - mid) / half, -1.0, 1.0)

        return scale(u, *self.u_range), scale(q, *self.q_range)

    def basis(self, u: FloatArray | float, q: FloatArray | float) -> FloatArray:
        """The basis functions at ``(u, q)``: shape broadcast(u, q) + (terms,)."""
        s, t = np.broadcast_arrays(*self.normalised(u, q))
        ps = legendre.legvander(s, self.degree)
        pt = legendre.legvander(t, self.degree)
        return np.stack([ps[..., i] * pt[..., j] for i, j in _terms(self.degree)], axis=-1)

    def value(self, u: FloatArray | float, q: FloatArray | float) -> FloatArray:
        """The deviation at ``(u, q)``, mm (+ = material added)."""
        return self.basis(u, q) @ np.asarray(self.coefficients)

    @classmethod
    def fit(
        cls,
        u: FloatArray,
        q: FloatArray,
        d: FloatArray,
        degree: int = DEFAULT_DEGREE,
        u_range: tuple[float, float] | None = None,
        q_range: tuple[float, float] | None = None,
    ) -> FlankMap:
        """Least-squares map through deviations ``d`` (mm) at flank parameters ``(u, q)``.

        Args:
            u, q: Flank parameters of the points, mm and rad.
            d: Their normal deviations, mm.
            degree: Total degree of the polynomial.
            u_range, q_range: The box to normalise over; ``None``: the points' own extent.

        Raises:
            ValueError: Fewer points than :func:`term_count` coefficients.
        """
        u, q, d = (np.asarray(x, float).ravel() for x in (u, q, d))
        if len(d) < term_count(degree):
            raise ValueError(f"{len(d)} points for a map of {term_count(degree)} coefficients")
        box_u = u_range or (float(u.min()), float(u.max()))
        box_q = q_range or (float(q.min()), float(q.max()))
        empty = cls(box_u, box_q, degree, (0.0,) * term_count(degree))
        coef, *_ = np.linalg.lstsq(empty.basis(u, q), d, rcond=None)
        return cls(box_u, box_q, degree, tuple(float(c) for c in coef))

    def condition(self, u: FloatArray, q: FloatArray) -> float:
        """Condition number of the fit's matrix at points ``(u, q)`` (how well they pin the
        map down: 1 is ideal; points along a line give infinity)."""
        return float(np.linalg.cond(self.basis(np.ravel(u), np.ravel(q))))


FlankKey = tuple[int, str, int]
"""``(section, flank, start)``: section 0 (single worm, split section A) or 1 (split B), flank
``"A"`` / ``"B"``, start ``0 .. Z1 - 1`` (start ``k`` is start 0 turned by ``2 pi k / Z1``)."""


@dataclass(frozen=True)
class WormDeviation:
    """The measured worm: a :class:`FlankMap` per flank of each start and section.

    Attributes:
        maps: ``(section, flank, start)`` -> its map; a flank without a map has none (0).
        z1: Number of starts.
    """

    maps: dict[FlankKey, FlankMap]
    z1: int

    @property
    def per_start(self) -> bool:
        """The starts differ, so an analysis must cover a whole worm turn, not one pitch."""
        if self.z1 == 1:
            return False
        for (section, flank, _), m in self.maps.items():
            for k in range(self.z1):
                other = self.maps.get((section, flank, k))
                if other is None or other != m:
                    return True
        return False

    def value(
        self,
        section: int,
        flank: str,
        start: NDArray[np.intp] | int,
        u: FloatArray | float,
        q: FloatArray | float,
    ) -> FloatArray:
        """Deviation (mm) at ``(u, q)`` of ``flank`` of ``section`` on each point's ``start``
        (all broadcast together)."""
        u, q, start = np.broadcast_arrays(np.asarray(u, float), np.asarray(q, float), start)
        out = np.zeros(u.shape)
        for k in range(self.z1):
            m = self.maps.get((section, flank, k))
            if m is None:
                continue
            mine = start == k
            if mine.all():
                return m.value(u, q)
            if mine.any():
                out[mine] = m.value(u[mine], q[mine])
        return out
