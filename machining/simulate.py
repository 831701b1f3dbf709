"""Virtual machining: where a replayed program leaves the surface, point by point (numpy).

The cutter is a flat end mill, the solid ``{(Xm, Ym, Zm): (Xm - X)^2 + (Ym - Y)^2 <= r^2,
Zm >= Z}`` in the machine frame at the machine position ``(X, Y, Z, A)`` (flutes taken as long
as needed). Between program positions the controller moves X, Y, Z and A linearly and together,
so the position is piecewise linear in one parameter ``T`` (segment index plus fraction).

For a worm point ``p`` (frame S1, the blank at ``A``: :func:`~.frames.worm_to_machine`) and a unit
direction ``m`` out of the material, the line ``p + s m`` meets the cutter in one interval of
``s`` per position (a quadratic for the side, a half space for the end face). The machined
surface along the line is where the removed region begins: ``s_b = min`` over the whole motion
of the interval's entry, counting only intervals that cover the line on the groove side of ``p``
and begin within ``window`` of it (``hi > 0``, ``lo <= window``): a cut elsewhere on the line,
such as the neighbouring groove behind a thin thread, belongs to another surface.
``s_b < 0`` means the cutter went ``-s_b`` beyond ``p`` into the material, ``s_b > 0`` that
material of thickness ``s_b`` was left standing over ``p``; ``inf``, that nothing came within
the window.

The minimum over the continuous motion is found by sampling every segment (at most
:data:`SUB_DEG` of A and :data:`SUB_MM` of travel apart) and refining the two best samples of
each point by golden-section search over ``T``; the entry is smooth in ``T`` near its minimum.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

from ..geometry.arrays import BoolArray, FloatArray
from .frames import worm_to_machine

SUB_DEG = 1.0  # deg of A between samples of a segment
SUB_MM = 0.25  # mm of X, Y, Z travel between samples of a segment
_GOLDEN = 40  # golden-section iterations (the bracket shrinks by 0.618 each)
_CHUNK = 128  # points per vectorised block


def _entry(
    p: FloatArray, m: FloatArray, state: FloatArray, radius: FloatArray, window: float
) -> FloatArray:
    """Entry ``s`` of the line ``p + s m`` into the cutter (inf where it stays clear).

    ``p``, ``m`` (..., 3) in S1 and ``state`` (..., 4), ``radius`` (...) broadcast together.
    """
    q = worm_to_machine(p, state[..., 3])
    w = worm_to_machine(m, state[..., 3])
    dx, dy = q[..., 0] - state[..., 0], q[..., 1] - state[..., 1]
    a = w[..., 0] ** 2 + w[..., 1] ** 2
    b = dx * w[..., 0] + dy * w[..., 1]
    c = dx * dx + dy * dy - radius**2
    disc = b * b - a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(np.maximum(disc, 0.0))
        lo = np.where(a > 1e-12, (-b - root) / a, np.where(c <= 0, -np.inf, np.inf))
        hi = np.where(a > 1e-12, (-b + root) / a, np.where(c <= 0, np.inf, -np.inf))
        miss = (a > 1e-12) & (disc < 0)
        wz = w[..., 2]
        t = (state[..., 2] - q[..., 2]) / wz
        lo = np.maximum(
            lo,
            np.where(wz > 0, t, np.where((wz == 0) & (q[..., 2] < state[..., 2]), np.inf, -np.inf)),
        )
        hi = np.minimum(hi, np.where(wz < 0, t, np.inf))
    ok = ~miss & (lo <= hi) & (hi > 0) & (lo <= window)
    return np.where(ok, lo, np.inf)


def sample_motion(
    positions: FloatArray, radii: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Sampled states of a piecewise linear motion.

    Args:
        positions: Program positions (n, 4): X, Y, Z mm, A deg.
        radii: Cutter radius during each of the n - 1 moves, mm.

    Returns:
        ``(T, states, radius)``: motion parameter (k,), states (k, 4), radius (k,).
    """
    d = np.diff(positions, axis=0)
    k = np.maximum(
        1, np.ceil(np.maximum(np.abs(d[:, 3]) / SUB_DEG, np.linalg.norm(d[:, :3], axis=1) / SUB_MM))
    ).astype(int)
    # strictly increasing T: each segment's samples without its end, then the last position
    seg = np.concatenate([np.repeat(np.arange(len(d)), k), [len(d) - 1]])
    frac = np.concatenate([np.arange(n) / n for n in k] + [[1.0]])
    states = positions[seg] + frac[:, None] * d[seg]
    return seg + frac, states, radii[seg]


def _state_at(T: FloatArray, positions: FloatArray) -> FloatArray:
    i = np.clip(np.floor(T).astype(int), 0, len(positions) - 2)
    f = T - i
    return positions[i] + f[..., None] * (positions[i + 1] - positions[i])


def machined_offsets(
    points: ArrayLike,
    directions: ArrayLike,
    positions: ArrayLike,
    radii: ArrayLike,
    window: float = 0.5,
) -> FloatArray:
    """Where the motion leaves the surface along each point's line, ``s_b`` (mm, see above).

    Args:
        points: Worm-frame points (k, 3), mm.
        directions: Unit directions (k, 3) out of the material.
        positions: Program positions (n, 4) in order, X, Y, Z mm, A deg.
        radii: Cutter radius of each move (n - 1,), mm.
        window: Only cuts reaching within this distance of the point count, mm.

    Returns:
        ``s_b`` per point (k,), mm; ``inf`` where no cut came within ``window``.
    """
    points = np.asarray(points, float)
    directions = np.asarray(directions, float)
    positions = np.asarray(positions, float)
    radii = np.asarray(radii, float)
    T, states, rad = sample_motion(positions, radii)
    out = np.full(len(points), np.inf)
    order = np.argsort(points[:, 2])
    reach = rad.max() + window
    for c0 in range(0, len(points), _CHUNK):
        idx = order[c0 : c0 + _CHUNK]
        p, m = points[idx], directions[idx]
        z0, z1 = p[:, 2].min(), p[:, 2].max()
        rho = np.hypot(p[:, 0], p[:, 1]).max()
        near = (
            (states[:, 0] >= z0 - reach)
            & (states[:, 0] <= z1 + reach)
            & (states[:, 2] <= rho + window)
        )
        if not near.any():
            continue
        sel = np.flatnonzero(near)
        e = _entry(p[:, None, :], m[:, None, :], states[sel][None], rad[sel][None], window)
        best = np.argmin(e, axis=1)
        found = np.isfinite(e[np.arange(len(idx)), best])
        # a second candidate away from the first (another pass over the same point)
        far = np.abs(sel[None, :] - sel[best][:, None]) > 4
        second = np.argmin(np.where(far, e, np.inf), axis=1)
        result = np.full(len(idx), np.inf)
        for cand in (best, second):
            g = sel[cand]
            lo_t = T[np.maximum(g - 1, 0)]
            hi_t = T[np.minimum(g + 1, len(T) - 1)]
            result = np.minimum(result, _golden(p, m, lo_t, hi_t, positions, radii, window))
            result = np.minimum(result, e[np.arange(len(idx)), cand])
        out[idx] = np.where(found, result, np.inf)
    return out


def _golden(
    p: FloatArray,
    m: FloatArray,
    lo: FloatArray,
    hi: FloatArray,
    positions: FloatArray,
    radii: FloatArray,
    window: float,
) -> FloatArray:
    """Smallest entry over ``T`` in ``[lo, hi]`` per point (golden-section search)."""
    ratio = (math.sqrt(5) - 1) / 2

    def f(T: FloatArray) -> FloatArray:
        seg = np.clip(np.floor(T).astype(int), 0, len(radii) - 1)
        return _entry(p, m, _state_at(T, positions), radii[seg], window)

    a, b = lo.copy(), hi.copy()
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(_GOLDEN):
        left = fc <= fd
        b = np.where(left, d, b)
        a = np.where(left, a, c)
        c_new, d_new = b - ratio * (b - a), a + ratio * (b - a)
        c, d = np.where(left, c_new, d), np.where(left, c, d_new)
        fc, fd = np.where(left, f(c), fd), np.where(left, fc, f(d))
    return np.minimum(fc, fd)


EDGE_COS = math.cos(math.radians(20.0))  # vertex on an edge: incident faces turn more than this


def machined_mesh(
    vertices: ArrayLike,
    faces: ArrayLike,
    positions: ArrayLike,
    radii: ArrayLike,
    window: float = 0.05,
    in_blank: Callable[[FloatArray], BoolArray] | None = None,
) -> tuple[FloatArray, FloatArray]:
    """The worm a program leaves, as a triangle mesh: each vertex of a mesh of the intended
    worm moved along its normal onto the machined surface.

    Vertex normals are the area-weighted normals of the incident triangles (outward winding).
    A vertex no cut comes near (blank surface, end faces) stays; so does a vertex on an edge
    (incident faces turning by more than 20 deg), where the line along a blended normal does
    not measure either surface -- such a vertex lies on the intended edge, between two
    surfaces each measured at its other vertices. A vertex on the blank's own surface (the
    line leaves the blank right beyond it, ``in_blank``) can only be cut deeper: beyond it is
    air, whatever the cutter does there.

    Args:
        vertices: (n, 3) vertices of the intended worm, S1, mm.
        faces: (m, 3) triangles, outward winding.
        positions, radii: The replayed program (:func:`machined_offsets`).
        window: Largest move of a vertex, mm.
        in_blank: Optional predicate, points (k, 3) -> bool (k,): inside the turned blank
            (:func:`rollerworm.machining.blank.in_blank`).

    Returns:
        ``(moved vertices (n, 3), offsets s_b (n,), NaN where the vertex stayed)``.
    """
    v = np.asarray(vertices, dtype=float)
    f = np.asarray(faces)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    vn = np.zeros_like(v)
    for k in range(3):
        np.add.at(vn, f[:, k], fn)
    vn /= np.linalg.norm(vn, axis=1, keepdims=True)
    unit = fn / np.maximum(np.linalg.norm(fn, axis=1, keepdims=True), 1e-300)
    spread = np.ones(len(v))
    for k in range(3):
        np.minimum.at(spread, f[:, k], np.einsum("ij,ij->i", unit, vn[f[:, k]]))
    s = np.full(len(v), np.nan)
    smooth = spread >= EDGE_COS
    got = machined_offsets(v[smooth], vn[smooth], positions, radii, window)
    s[np.flatnonzero(smooth)] = np.where(np.isfinite(got), got, np.nan)
    if in_blank is not None:
        on_blank = ~in_blank(v + 1e-4 * vn)
        s = np.where(on_blank, np.minimum(s, 0.0), s)
    return v + np.nan_to_num(s)[:, None] * vn, s
