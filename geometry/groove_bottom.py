"""Bottom of the groove swept by a finite roller: its end disk and rim (pure numpy).

The roller body is ``x0^2 + y0^2 <= R^2, u_end <= z0 <= u_max`` in the roller frame S0.
Besides the side envelope (flanks A and B, :mod:`rollerworm.geometry.envelope`), the boundary
of its swept volume holds, per instant ``phi2``, the points of the roller end where

* on the end disk: ``v . k0 = 0``. ``v . k0`` equals the worm-fixed-frame coordinate
  ``x_n = a (1 - cos phi2) - x0 cos phi2 + y0 sin phi2``, so these points form the chord
  ``x_n = 0`` at distance ``d = a (1 - cos phi2)`` from the disk centre; it exists for
  ``d < R``. Its points lie at ``x_n = 0, y_n = u_end``: they sweep the cylinder
  ``rho = u_end`` about the worm axis, the smallest groove radius;
* on the rim (edge of side and end face): ``v . n_side`` and ``v . n_end`` of opposite sign,
  with ``v . n_side = -Phi`` (meshing function) and ``v . n_end = -v . k0 = -x_n``.

The bottom profile at one instant runs in the end plane from the flank-A contact point
``P_A`` (``theta_A`` at ``u_end``) to ``P_B`` (``theta_A + pi``): rim arc, chord, rim arc
while the chord exists, otherwise the half rim circle on which the sign rule holds.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Literal, cast, overload

import numpy as np

from .arrays import FloatArray, Floats
from .choices import Flank
from .envelope import Envelope

_ARC_STEP = np.radians(0.25)  # angular step of the dense rim polyline, rad
PIECE_SHARE = (0.18, 0.22, 0.2, 0.22, 0.18)  # share of the profile rows per piece (resample)


def _wrap(t: Floats) -> FloatArray:
    return np.mod(t, 2 * np.pi)


def _rim_signs(
    env: Envelope, u_end: float, phi2: float, t: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """(v . n_side, v . n_end) on rim angles ``t`` (right-hand model)."""
    side = -env.meshing_function(u_end, t, phi2)
    end = -(env.a * (1 - np.cos(phi2)) - env.R * np.cos(t + phi2))
    return side, end


def profile_polyline(
    env: Envelope, u_end: float, phi2: float, round_length: float = 0.0
) -> np.ndarray:
    """Dense bottom profile at wheel angle ``phi2``: points (k, 2) ``(x0, y0)`` in the end plane.

    Starts at ``P_A`` and ends at ``P_B``; rim parts are sampled every 0.25 deg, the chord
    by its end points (it is straight). With ``round_length > 0`` the kinks at the chord
    ends are rounded inside the disk (:func:`_round_kinks`).
    """
    R = env.R
    th_a = float(_wrap(env.theta(u_end, phi2, Flank.A)))
    th_b = float(_wrap(th_a + np.pi))
    d = env.a * (1 - np.cos(phi2))
    breaks = [(th_a, "A"), (th_b, "B")]
    if d < R:
        g = np.arccos(d / R)
        breaks += [(float(_wrap(-phi2 + g)), "C"), (float(_wrap(-phi2 - g)), "C")]
    breaks.sort()
    angles = np.array([b[0] for b in breaks])
    kinds = [b[1] for b in breaks]
    n = len(breaks)
    # arc k runs from breaks[k] to breaks[k+1] (counter-clockwise); keep it when the signs differ
    ends = np.append(angles[1:], angles[0] + 2 * np.pi)
    side, end = _rim_signs(env, u_end, phi2, 0.5 * (angles + ends))
    on = side * end < 0

    def arc(t0: float, t1: float) -> FloatArray:
        m = max(2, int(np.ceil(abs(t1 - t0) / _ARC_STEP)) + 1)
        t = np.linspace(t0, t1, m)
        return np.stack([R * np.cos(t), R * np.sin(t)], -1)

    k = kinds.index("A")
    pieces: list[FloatArray] = []
    at = k
    came_from: tuple[str, int | None] | None = None
    for _ in range(n + 1):
        # the boundary arc leaving break `at` that we did not arrive on
        fwd, back = at % n, (at - 1) % n
        if on[fwd] and came_from != ("arc", fwd):
            pieces.append(arc(angles[at], ends[at]))
            came_from, at = ("arc", fwd), (at + 1) % n
        elif on[back] and came_from != ("arc", back):
            pieces.append(
                arc(angles[at], angles[back] - (2 * np.pi if angles[back] > angles[at] else 0.0))
            )
            came_from, at = ("arc", back), back
        else:
            raise ValueError(f"no boundary arc at phi2 = {np.degrees(phi2):.3f} deg")
        if kinds[at] == "B":
            break
        if kinds[at] == "C":  # jump along the chord to the other chord end
            other = next(i for i in range(n) if kinds[i] == "C" and i != at)
            pieces.append(np.array([[R * np.cos(angles[other]), R * np.sin(angles[other])]]))
            came_from, at = ("chord", None), other
    else:
        raise ValueError(f"bottom profile does not reach P_B at phi2 = {np.degrees(phi2):.3f} deg")
    pts = np.concatenate(pieces)
    keep = np.ones(len(pts), bool)
    keep[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-12
    pts = pts[keep]
    if round_length > 0:
        pts = _round_kinks(pts, round_length)[0]
    return pts


def _round_kinks(
    pts: FloatArray, length: float, min_angle: float = np.radians(0.5)
) -> tuple[FloatArray, FloatArray]:
    """Replace each corner of a polyline by a quadratic Bezier curve (G1), inside the corner.

    Returns ``(polyline, marks)``: the rounded polyline and the arc lengths along it of the
    start and end of every rounded piece (two per corner, in order).

    Corners are the vertices where the direction turns by more than ``min_angle`` (the chord
    ends; the rim is sampled finely enough to turn less). The Bezier runs from the point at
    arc length ``length`` before the corner to the one ``length`` after it (less where the
    neighbouring piece is shorter: at most 0.45 of a piece between two corners, 0.9 of an
    end piece), with the corner as its middle control point.
    """
    seg = np.diff(pts, axis=0)
    seglen = np.linalg.norm(seg, axis=1)
    s = np.concatenate([[0.0], np.cumsum(seglen)])
    dirs = seg / seglen[:, None]
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", dirs[:-1], dirs[1:]), -1, 1))
    corners = np.nonzero(turn > min_angle)[0] + 1
    if corners.size == 0:
        return pts, np.zeros(0)
    marks = np.concatenate([[0.0], s[corners], [s[-1]]])
    pieces = []
    last = len(corners) - 1
    for k, c in enumerate(corners):
        # a piece between two corners is shared by both roundings, an end piece is not
        before = (0.9 if k == 0 else 0.45) * (marks[k + 1] - marks[k])
        after = (0.9 if k == last else 0.45) * (marks[k + 2] - marks[k + 1])
        pieces.append((s[c] - min(length, before), s[c] + min(length, after), pts[c]))
    res: list[FloatArray] = [pts[0]]
    cursor = 0.0

    def interp(t: FloatArray) -> FloatArray:
        return np.stack([np.interp(t, s, pts[:, j]) for j in range(pts.shape[1])], -1)

    at = []
    for a, b, corner in pieces:
        inner = s[(s > cursor) & (s < a)]
        res += list(interp(inner))
        at.append(len(res))
        res.append(interp(np.array([a]))[0])
        p0, p2 = interp(np.array([a]))[0], interp(np.array([b]))[0]
        w = np.linspace(0, 1, 33)[1:-1, None]
        res += list((1 - w) ** 2 * p0 + 2 * w * (1 - w) * corner + w**2 * p2)
        at.append(len(res))
        res.append(p2)
        cursor = b
    inner = s[(s > cursor)]
    res += list(interp(inner))
    rounded = np.array(res)
    keep = np.ones(len(rounded), bool)
    keep[1:] = np.linalg.norm(np.diff(rounded, axis=0), axis=1) > 1e-12
    rounded = rounded[keep]
    s_new = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(rounded, axis=0), axis=1))])
    return rounded, s_new[np.cumsum(keep)[at] - 1]


def resample(poly: FloatArray, n: int, marks: FloatArray | None = None) -> FloatArray:
    """``n`` points along a polyline (k, dim), ends kept.

    Without ``marks`` evenly spaced by arc length. With ``marks`` (arc lengths of the ends of
    the rounded corners, 4 for the two kinks of a chord profile) every piece between marks
    gets a fixed share of the points (evenly spaced within the piece), so that the kinks of
    neighbouring profiles lie on the same grid rows: the surface's high-curvature bands then
    follow iso-lines instead of running diagonally across the face.
    """
    seg = np.linalg.norm(np.diff(poly, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    if marks is None or len(marks) != 4:
        t = np.linspace(0.0, s[-1], n)
    else:
        knots = np.concatenate([[0.0], marks, [s[-1]]])
        counts = np.diff(piece_rows(n))
        t = np.concatenate(
            [np.linspace(knots[k], knots[k + 1], c, endpoint=False) for k, c in enumerate(counts)]
            + [[s[-1]]]
        )
    return np.stack([np.interp(t, s, poly[:, j]) for j in range(poly.shape[1])], -1)


def piece_rows(n: int) -> list[int]:
    """First and last grid row of each of the five pieces of an aligned bottom profile.

    The pieces are rim arc, rounded kink, chord, rounded kink, rim arc (see :func:`resample`);
    consecutive pieces share their boundary row.
    """
    return [0] + [int(c) for c in np.round(np.cumsum(PIECE_SHARE) * (n - 1))]


@overload
def bottom_profiles(
    env: Envelope,
    u_end: Floats,
    phi2: Floats,
    n: int,
    offsets: Mapping[str, float] | None = ...,
    round_length: float = ...,
    with_alignment: Literal[False] = ...,
) -> FloatArray: ...


@overload
def bottom_profiles(
    env: Envelope,
    u_end: Floats,
    phi2: Floats,
    n: int,
    offsets: Mapping[str, float] | None = ...,
    round_length: float = ...,
    *,
    with_alignment: Literal[True],
) -> tuple[FloatArray, bool]: ...


def bottom_profiles(
    env: Envelope,
    u_end: Floats,
    phi2: Floats,
    n: int,
    offsets: Mapping[str, float] | None = None,
    round_length: float = 0.0,
    with_alignment: bool = False,
) -> FloatArray | tuple[FloatArray, bool]:
    """Bottom profiles in the roller frame, one per wheel angle.

    Args:
        env: The roller family (right-hand model; the hand mirror is applied by ``to_worm``).
        u_end: End plane per column, mm, shape (m,) or scalar.
        phi2: Wheel angles, rad, shape (m,).
        n: Points per profile (``P_A`` first, ``P_B`` last).
        offsets: Flank -> normal offset (mm) of that flank; the profile end on that flank moves
            out radially by it, blended linearly along the profile.
        round_length: Arc length (mm) over which each kink is rounded, see
            :func:`profile_polyline`. When positive and some profile has the chord, the
            points are placed piecewise (:func:`resample`) so that the kinks of all profiles
            lie on the rows :func:`piece_rows`; profiles without the chord (half rim circle)
            take the piece fractions of the nearest profile with it.
        with_alignment: Also return whether the rows are aligned that way.

    Returns:
        Points (n, m, 3) ``(x0, y0, u_end)`` in S0 (and the alignment flag).
    """
    phi2 = np.atleast_1d(np.asarray(phi2, float))
    u_end = np.broadcast_to(np.asarray(u_end, float), phi2.shape)
    offsets = offsets or {}
    out = np.empty((n, phi2.size, 3))
    w = np.linspace(0.0, 1.0, n)
    polys: list[FloatArray] = []
    marks: list[FloatArray | None] = []
    for p2, ue in zip(phi2, u_end, strict=True):
        poly = profile_polyline(env, float(ue), float(p2))
        m: FloatArray | None = None
        if round_length > 0:
            poly, m = _round_kinks(poly, round_length)
            m = m if len(m) == 4 else None
        polys.append(poly)
        marks.append(m)
    have = [j for j, m in enumerate(marks) if m is not None]
    aligned = bool(have)
    if aligned:
        length = [float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) for p in polys]
        for j in range(len(marks)):
            if marks[j] is None:
                near = min(have, key=lambda i: abs(i - j))
                marks[j] = cast(FloatArray, marks[near]) / length[near] * length[j]
    for j, (p2, ue) in enumerate(zip(phi2, u_end, strict=True)):
        xy = resample(polys[j], n, marks[j] if aligned else None)
        for flank, weight in ((Flank.A, 1 - w), (Flank.B, w)):
            off = offsets.get(flank, 0.0)
            if off:
                th = env.theta(ue, p2, flank)
                xy = xy + off * weight[:, None] * np.array([np.cos(th), np.sin(th)])[None]
        out[:, j, :2] = xy
        out[:, j, 2] = ue
    return (out, aligned) if with_alignment else out
