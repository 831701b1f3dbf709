"""Samples of a flank and the edges that bound it (tip, groove bottom, section ends).

A flank is sampled on a grid of its parameters fine enough in mm (:data:`SPACING_MM`); where
the grid crosses a boundary of the flank (the tip cylinder, an end plane of the section, or the
groove bottom at ``u_floor``) the crossing is found by linear interpolation of the violated
bound between the two neighbouring samples, so an edge point lies on the edge to second order
in the spacing. Distances to the edges then come from a k-d tree of those points
(:class:`scipy.spatial.cKDTree`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial import cKDTree

from ..geometry.arrays import BoolArray, FloatArray
from .flanks import NominalFlank

SPACING_MM = 0.25
"""Grid spacing of the flank samples along both parameters, about, mm."""


@dataclass(frozen=True)
class FlankSamples:
    """A grid of one flank's points.

    Attributes:
        u, q: (m, n) parameters, mm and rad.
        points: (m, n, 3) points, physical worm frame, mm.
        exists: (m, n) the point is on the worm.
        edges: (k, 3) points on the flank's edges, mm.
    """

    u: FloatArray
    q: FloatArray
    points: FloatArray
    exists: BoolArray
    edges: FloatArray

    @cached_property
    def _edge_tree(self) -> cKDTree:
        return cKDTree(self.edges)

    def edge_distance(self, points: FloatArray) -> FloatArray:
        """Distance (mm) from each of ``points`` (..., 3) to the nearest edge point."""
        d, _ = self._edge_tree.query(np.reshape(points, (-1, 3)))
        return np.reshape(d, np.shape(points)[:-1])


def _bounds(flank: NominalFlank, points: FloatArray, u: FloatArray) -> FloatArray:
    """Bound values (..., 4), each >= 0 where the point exists: tip, both ends, groove bottom."""
    rho = np.hypot(points[..., 0], points[..., 1])
    lo, hi = flank.z_range
    z = points[..., 2]
    return np.stack([flank.tip_radius - rho, z - lo, hi - z, u - flank.u_floor], axis=-1)


def q_extent(flank: NominalFlank) -> tuple[float, float]:
    """Range of ``q`` (rad) over which the flank can reach the section: the generating roller
    axis ``a sin(i21 q)`` within a roller diameter of the section's ends."""
    env = flank.envelope
    lo, hi = flank.z_range
    pad = 2.0 * env.R
    hand = env.hand

    def q_of(z: float) -> float:
        return math.asin(max(-1.0, min(1.0, hand * z / env.a))) / env.i21

    ends = sorted((q_of(lo - pad), q_of(hi + pad)))
    return ends[0], ends[1]


def sample_flank(flank: NominalFlank, spacing: float = SPACING_MM) -> FlankSamples:
    """The flank on a grid of about ``spacing`` mm, with its edges (see the module docstring)."""
    u_lo, u_hi = flank.u_floor, flank.tip_radius
    q_lo, q_hi = q_extent(flank)
    n_u = max(int(math.ceil((u_hi - u_lo) / spacing)) + 1, 3)
    n_q = max(int(math.ceil((q_hi - q_lo) * flank.tip_radius / spacing)) + 1, 3)
    u, q = np.meshgrid(np.linspace(u_lo, u_hi, n_u), np.linspace(q_lo, q_hi, n_q), indexing="ij")
    points = flank.points(u, q)
    bounds = _bounds(flank, points, u)
    inside = np.all(bounds >= 0.0, axis=-1)
    edges = [points[0][inside[0]]]  # the groove bottom: the first row is u = u_floor
    for axis in (0, 1):
        a = [slice(None)] * 2
        b = [slice(None)] * 2
        a[axis], b[axis] = slice(0, -1), slice(1, None)
        ia, ib = inside[tuple(a)], inside[tuple(b)]
        pa, pb = points[tuple(a)], points[tuple(b)]
        ca, cb = bounds[tuple(a)], bounds[tuple(b)]
        for keep_a in (True, False):
            cross = (ia & ~ib) if keep_a else (ib & ~ia)
            if not cross.any():
                continue
            p_in, p_out = (pa, pb) if keep_a else (pb, pa)
            c_in, c_out = (ca, cb) if keep_a else (cb, ca)
            c_in, c_out = c_in[cross], c_out[cross]
            # the bound that fails first going out: the smallest crossing fraction
            with np.errstate(divide="ignore", invalid="ignore"):
                t = np.where(c_out < 0, c_in / (c_in - c_out), np.inf)
            t = np.clip(np.min(t, axis=-1), 0.0, 1.0)[:, None]
            edges.append(p_in[cross] + t * (p_out[cross] - p_in[cross]))
    return FlankSamples(u, q, points, inside, np.concatenate(edges))
