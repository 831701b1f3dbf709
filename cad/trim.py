"""Groove faces trimmed by the turned blank: the boundary curves of the worm's faces.

Numpy (with contourpy's filled contours), worm frame, mm. A groove
face :class:`~rollerworm.cad.patch.Patch` keeps the part inside the blank, the region
``G(s, t) = max_i g_i(S(s, t)) <= 0`` of its parameter rectangle (``g_i``: signed distance to
meridian edge ``i``, :class:`~rollerworm.geometry.meridian.Meridian`). The region is found
on a grid FINE times the patch's own (contourpy), then every boundary point is moved onto the
exact surface and constraint by Newton's method:

* a point on a trim curve onto ``g_i = 0`` for its active ``i`` (the nearest such point in
  parameter space); where the active edge changes, the corner ``g_i = g_j = 0``;
* where the curve meets a side of the rectangle, onto ``g_i = 0`` along that side; the
  neighbouring face shares the side's curve, so both find the same point.

Each trim curve is then sampled evenly and densely enough (:func:`_resampled`) that the cubic
splines through its points in the groove face's parameters and in the blank face's coordinates (one
parameter, :func:`parameter`) meet the constraint and each other within
TOLERANCE; the CAD layer builds both pcurves of the edge from exactly these splines.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, replace

import contourpy
import numpy as np

# contourpy's first call imports numpy.ma (0.04-0.08 s): imported here, it loads with OCP while
# the design child runs, not in each process that trims after the fork
import numpy.ma  # noqa: F401

from ..geometry.arrays import FloatArray
from ..geometry.errors import InternalError
from ..geometry.meridian import Meridian
from .patch import Patch
from .splines import Spline, interpolating

FINE = 4  # contour grid per patch grid cell
STEP = 2.0  # mm, first spacing of a trim curve's points
TOLERANCE = 1e-5  # mm, trim curves on both faces and on the constraint (sewing: 1e-4)
MAX_POINTS = 4096
"""Most points a trim curve may take (the samples' take at most 190): the interpolation is a
dense solve, so a curve that keeps halving its spacing would take minutes and gigabytes (a
random design took 14.7 GB in 900 s); beyond it the faces give up and the Boolean cut is
tried."""
PARAMETER_WEIGHT = 0.1  # of the patch's size: the parameter's share of a trim curve's parameter
CUTS = (0.3173, 0.3173 + math.pi)  # rad: lines theta = const splitting every revolved face


class Side(enum.IntEnum):
    """Sides of a patch's parameter rectangle, in counter-clockwise order of its boundary."""

    S0 = 0  # s = s0
    T1 = 1  # t = t1
    S1 = 2  # s = s1
    T0 = 3  # t = t0


@dataclass(frozen=True)
class Run:
    """One boundary curve of a trimmed groove face.

    Attributes:
        side: The rectangle side it runs along, or None for a trim curve.
        label: The meridian edge (blank face) a trim curve lies on; -1 for a side.
        st: Parameters (n, 2) on the patch, in the face boundary's counter-clockwise order.
        xyz: Points (n, 3), mm, exactly on the patch (and on the blank face for a trim).
    """

    side: Side | None
    label: int
    st: FloatArray
    xyz: FloatArray
    par: FloatArray | None = None  # trim runs: the parameter of both pcurves (:func:`parameter`)


@dataclass(frozen=True)
class Trim:
    """A groove face against the blank: ``rings`` of runs bounding each kept region
    (counter-clockwise in ``(s, t)``); ``whole`` when all of it is inside, and no rings and
    not whole when all of it is outside."""

    rings: tuple[tuple[Run, ...], ...]
    whole: bool


def parameter(patch: Patch, st: FloatArray) -> FloatArray:
    """The pcurves' common parameter along a trim curve, mm: its 3D chord length plus its
    chord length in the patch's parameters times PARAMETER_WEIGHT of the patch's size. Where
    the patch is pinched (a groove-bottom piece a few micrometres wide), the curve turns in the
    parameters within a micrometre in space; this parameter still spaces the points there, so
    neither spline
    rings."""
    d3 = np.linalg.norm(np.diff(patch.points(st[:, 0], st[:, 1]), axis=0), axis=1)
    d2 = np.linalg.norm(np.diff(st, axis=0), axis=1) * (PARAMETER_WEIGHT * patch.size)
    return np.r_[0.0, np.cumsum(d3 + d2)]


def interp(par: FloatArray, pts: FloatArray) -> Spline:
    """Interpolating spline of a pcurve: cubic not-a-knot (lower degree for few points)."""
    return interpolating(par, pts)


def _g(patch: Patch, m: Meridian, i: int, st: FloatArray) -> tuple[FloatArray, FloatArray]:
    """g_i and its gradient (n, 2) in (s, t) at the parameters st (n, 2)."""
    nr, nz, r0, z0 = m.normal(i)
    P, Ps, Pt = patch.derivatives(st[:, 0], st[:, 1])
    r = np.hypot(P[:, 0], P[:, 1])
    g = nr * (r - r0) + nz * (P[:, 2] - z0)
    grad = [nr * (P[:, 0] * D[:, 0] + P[:, 1] * D[:, 1]) / r + nz * D[:, 2] for D in (Ps, Pt)]
    return g, np.stack(grad, -1)


def _theta(patch: Patch, st: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Polar angle and its gradient (n, 2) in (s, t)."""
    P, Ps, Pt = patch.derivatives(st[:, 0], st[:, 1])
    r2 = P[:, 0] ** 2 + P[:, 1] ** 2
    grad = [(P[:, 0] * D[:, 1] - P[:, 1] * D[:, 0]) / r2 for D in (Ps, Pt)]
    return np.arctan2(P[:, 1], P[:, 0]), np.stack(grad, -1)


def _onto(
    patch: Patch, m: Meridian, i: int, st: FloatArray, fixed: int | None = None
) -> FloatArray:
    """Newton: parameters moved onto g_i = 0, freely (least-norm step) or along a side
    (``fixed`` = 0 keeps s, 1 keeps t)."""
    st = st.copy()
    for _ in range(12):
        g, grad = _g(patch, m, i, st)
        if np.abs(g).max() < 1e-11:
            return st
        if fixed is None:
            st -= (g / (grad**2).sum(-1))[:, None] * grad
        else:
            st[:, 1 - fixed] -= g / grad[:, 1 - fixed]
    return st


def _solve2(patch: Patch, st: FloatArray, fun) -> FloatArray:
    """Newton on two equations ``fun(st) -> (f (n, 2), jacobian (n, 2, 2))``."""
    st = st.copy()
    for _ in range(15):
        f, jac = fun(st)
        if np.abs(f).max() < 1e-12:
            break
        st -= np.linalg.solve(jac, f[..., None])[..., 0]
    return st


def _corner(patch: Patch, m: Meridian, i: int, j: int, st: FloatArray) -> FloatArray:
    """The point g_i = g_j = 0 near st (1, 2)."""

    def fun(q):
        gi, di = _g(patch, m, i, q)
        gj, dj = _g(patch, m, j, q)
        return np.stack([gi, gj], -1), np.stack([di, dj], 1)

    return _solve2(patch, st, fun)


def _labels(patch: Patch, m: Meridian, st: FloatArray) -> FloatArray:
    P = patch.points(st[:, 0], st[:, 1])
    return m.distances(np.hypot(P[:, 0], P[:, 1]), P[:, 2]).argmax(0)


def _onto_max(patch: Patch, m: Meridian, st: FloatArray, fixed: int | None = None):
    """Points onto G = 0, each with its active edge: (parameters, labels)."""
    st = st.copy()
    lab = _labels(patch, m, st)
    for _ in range(5):
        for i in np.unique(lab):
            sel = lab == i
            st[sel] = _onto(patch, m, int(i), st[sel], fixed)
        new = _labels(patch, m, st)
        if (new == lab).all():
            break
        lab = new
    return st, lab


def trim(patch: Patch, m: Meridian, n_s: int, n_t: int) -> Trim:
    """The part of a patch inside the blank.

    Args:
        patch: The groove face.
        m: The blank's meridian polygon.
        n_s, n_t: The patch's grid size (rows, columns): the contour grid is FINE times finer.

    Raises:
        InternalError: A kept region with a hole, or a boundary that does not resolve.
    """
    s0, s1, t0, t1 = patch.bounds
    ss = np.linspace(s0, s1, FINE * (n_s - 1) + 1)
    tt = np.linspace(t0, t1, FINE * (n_t - 1) + 1)
    P = patch.grid(ss, tt)
    G = m.distances(np.hypot(P[..., 0], P[..., 1]), P[..., 2]).max(0)
    if G.min() > 0:
        return Trim((), False)
    if G.max() < 0:
        return Trim((), True)
    generator = contourpy.contour_generator(tt, ss, G, fill_type="OuterOffset")
    polys, offsets = generator.filled(float(G.min()) - 1.0, 0.0)[:2]
    rings = []
    for poly, off in zip(polys, offsets, strict=True):
        assert poly is not None and off is not None  # OuterOffset: points and offsets per polygon
        if len(off) > 2:
            raise InternalError("a groove face keeps a region with a hole inside the blank")
        ring = poly[off[0] : off[1]][:, ::-1]  # contourpy's (x, y) is (t, s)
        if np.allclose(ring[0], ring[-1]):
            ring = ring[:-1]
        x, y = ring[:, 0], ring[:, 1]
        if np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) < 0:
            ring = ring[::-1]
        rings.append(tuple(_runs(patch, m, ring, (s0, s1, t0, t1))))
    return Trim(tuple(rings), False)


def _sides_at(p: FloatArray, b: tuple[float, float, float, float]) -> set[Side]:
    s0, s1, t0, t1 = b
    found = {Side.S0: p[0] - s0, Side.T1: p[1] - t1, Side.S1: p[0] - s1, Side.T0: p[1] - t0}
    return {k for k, v in found.items() if abs(v) < 1e-9}


def _runs(patch: Patch, m: Meridian, ring: FloatArray, b) -> list[Run]:
    """A contour ring split into side runs and exact trim runs, in ring order."""
    n = len(ring)
    at = [_sides_at(p, b) for p in ring]
    cls = [min(at[k] & at[(k + 1) % n], default=None) for k in range(n)]  # segment k's side
    start = next((k for k in range(n) if cls[k] != cls[k - 1]), None)
    if start is None:
        raise InternalError("a groove face boundary lies on one side only")
    pieces: list[tuple[Side | None, FloatArray]] = []
    seq: list[int] = []
    for step in range(n + 1):
        k = (start + step) % n
        if step == n or (seq and cls[k] != cls[seq[0]]):
            pieces.append((cls[seq[0]], ring[seq + [(seq[-1] + 1) % n]]))
            seq = []
            if step == n:
                break
        seq.append(k)
    runs: list[Run] = []
    for side, st in pieces:
        if side is None:
            runs += _trim_runs(patch, m, st, b)
        else:
            runs.append(Run(side, -1, st[[0, -1]], np.empty((0, 3))))
    # side runs end where their neighbouring trim runs (already exact) end
    out = []
    for k, run in enumerate(runs):
        if run.side is not None:
            st = np.array([runs[k - 1].st[-1], runs[(k + 1) % len(runs)].st[0]])
            run = replace(run, st=st, xyz=patch.points(st[:, 0], st[:, 1]))
        out.append(run)
    return out


def _trim_runs(patch: Patch, m: Meridian, st: FloatArray, b) -> list[Run]:
    """A contour polyline between two rectangle sides as exact runs, one per active edge."""
    st = st.copy()
    lab = np.zeros(len(st), int)
    if len(st) > 2:
        st[1:-1], lab[1:-1] = _onto_max(patch, m, st[1:-1])
    for k in (0, len(st) - 1):
        sides = _sides_at(st[k], b)
        fixed = None if not sides else (0 if min(sides) in (Side.S0, Side.S1) else 1)
        q, lq = _onto_max(patch, m, st[k : k + 1], fixed)
        st[k], lab[k] = q[0], lq[0]
    pieces = []
    label, cur = int(lab[0]), [st[0]]
    for k in range(1, len(st)):
        if lab[k] != label:
            c = _corner(patch, m, label, int(lab[k]), (0.5 * (st[k] + st[k - 1]))[None])[0]
            pieces.append((label, np.array(cur + [c])))
            label, cur = int(lab[k]), [c]
        cur.append(st[k])
    pieces.append((label, np.array(cur)))
    out = []
    for label, seg in _without_slivers(patch, pieces):
        seg = _resampled(patch, m, label, seg)
        out.append(Run(None, label, seg, patch.points(seg[:, 0], seg[:, 1]), parameter(patch, seg)))
    return out


SLIVER = 1e-7  # mm: a trim piece shorter than this (a corner found twice) is dropped


def _without_slivers(patch: Patch, pieces: list) -> list:
    """Pieces (label, parameters) with the ones shorter than SLIVER removed; their neighbours
    meet at the removed piece's start (the side's exact point when it was the first)."""
    pieces = [(label, seg.copy()) for label, seg in pieces]

    def length(seg):
        return parameter(patch, seg)[-1]

    while len(pieces) > 1:
        short = next((k for k, (_, seg) in enumerate(pieces) if length(seg) < SLIVER), None)
        if short is None:
            break
        _, seg = pieces.pop(short)
        if short == 0:
            pieces[0][1][0] = seg[0]
        elif short == len(pieces):
            pieces[-1][1][-1] = seg[-1]
        else:
            pieces[short][1][0] = pieces[short - 1][1][-1]
            if pieces[short][0] == pieces[short - 1][0]:
                label, a = pieces.pop(short - 1)
                pieces[short - 1] = (label, np.concatenate([a, pieces[short - 1][1][1:]]))
    return pieces


def _distinct(patch: Patch, seg: FloatArray) -> FloatArray:
    """The points without consecutive repeats (closer than 1e-9 mm), both ends kept."""
    d = np.linalg.norm(np.diff(patch.points(seg[:, 0], seg[:, 1]), axis=0), axis=1)
    keep = np.r_[True, d > 1e-9]
    keep[-1] = True
    if len(seg) > 2 and not keep[-2] and d[-1] <= 1e-9:
        keep[-2] = False
    return seg[keep]


def _resampled(patch: Patch, m: Meridian, i: int, seg: FloatArray) -> FloatArray:
    """The trim curve's points evenly by arc length, STEP apart or closer: the spacing is
    halved until both pcurves' splines meet g_i = 0 and each other within TOLERANCE at every
    midpoint of the parameter (even spacing keeps the not-a-knot splines from ringing)."""
    seg = _distinct(patch, seg)
    step = STEP
    for _ in range(14):
        for _ in range(2 if step == STEP else 1):  # later rounds start from even points
            d = parameter(patch, seg)
            if d[-1] < 1e-9:
                return seg[[0, -1]]
            count = max(4, math.ceil(d[-1] / step) + 1)
            if count > MAX_POINTS:
                raise InternalError(
                    f"a trim curve of the worm does not converge to its faces within "
                    f"{MAX_POINTS} points ({d[-1]:.1f} mm at {step:.2g} mm)"
                )
            want = np.linspace(0.0, d[-1], count)
            new = np.stack([np.interp(want, d, seg[:, 0]), np.interp(want, d, seg[:, 1])], -1)
            new[1:-1] = _onto(patch, m, i, new[1:-1])
            new[0], new[-1] = seg[0], seg[-1]
            seg = new
        if _accurate(patch, m, i, seg):
            return seg
        step /= 2
    raise InternalError("a trim curve of the worm does not converge to its faces")


def _accurate(patch: Patch, m: Meridian, i: int, seg: FloatArray) -> bool:
    """Whether the splines of both pcurves meet g_i = 0 and each other within TOLERANCE at
    the parameter midpoints."""
    nr, nz, r0, z0 = m.normal(i)
    P = patch.points(seg[:, 0], seg[:, 1])
    par = parameter(patch, seg)
    mid = 0.5 * (par[1:] + par[:-1])
    st_mid = interp(par, seg)(mid)
    on_patch = patch.points(st_mid[:, 0], st_mid[:, 1])
    g = nr * (np.hypot(on_patch[:, 0], on_patch[:, 1]) - r0) + nz * (on_patch[:, 2] - z0)
    on_blank = m.point(i, interp(par, m.coords(i, P))(mid))
    gap = np.linalg.norm(on_blank - on_patch, axis=1)
    return bool(np.abs(g).max() <= TOLERANCE and gap.max() <= TOLERANCE)


def split_at_cuts(patch: Patch, m: Meridian, run: Run, turn: float) -> list[Run]:
    """A trim run on a revolved face split where it crosses the cut lines (``CUTS`` + k 2 pi,
    world angle; the patch is turned by ``turn`` rad in the world); a piece whose splines are
    no longer accurate (the exact crossing point next to a close one) is resampled."""
    th = np.unwrap(np.arctan2(run.xyz[:, 1], run.xyz[:, 0])) + turn
    k = np.floor((th - CUTS[0]) / math.pi)
    if (k == k[0]).all():
        return [run]

    def crossing(st, theta_c):
        def fun(q):
            g, dg = _g(patch, m, run.label, q)
            t, dt = _theta(patch, q)
            f = np.stack([g, np.mod(t - theta_c + math.pi, 2 * math.pi) - math.pi], -1)
            return f, np.stack([dg, dt], 1)

        return _solve2(patch, st[None], fun)[0]

    pieces, cur = [], [run.st[0]]
    for j in range(1, len(run.st)):
        if k[j] != k[j - 1]:
            c = crossing(
                0.5 * (run.st[j] + run.st[j - 1]), CUTS[0] + max(k[j], k[j - 1]) * math.pi - turn
            )
            pieces.append(np.array(cur + [c]))
            cur = [c]
        cur.append(run.st[j])
    pieces.append(np.array(cur))
    out = []
    for seg in pieces:
        d = np.linalg.norm(seg - seg[0], axis=1), np.linalg.norm(seg - seg[-1], axis=1)
        keep = (
            [0]
            + [j for j in range(1, len(seg) - 1) if min(d[0][j], d[1][j]) > 1e-6]
            + [len(seg) - 1]
        )
        seg = seg[keep]
        if len(seg) >= 2 and np.linalg.norm(seg[-1] - seg[0]) > 1e-12:
            if len(seg) < 4 or not _accurate(patch, m, run.label, seg):
                seg = _resampled(patch, m, run.label, seg)
            out.append(
                Run(None, run.label, seg, patch.points(seg[:, 0], seg[:, 1]), parameter(patch, seg))
            )
    return out
