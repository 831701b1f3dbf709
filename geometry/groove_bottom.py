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

import numpy as np

from .envelope import Envelope

_ARC_STEP = np.radians(0.25)  # angular step of the dense rim polyline, rad


def _wrap(t):
    return np.mod(t, 2 * np.pi)


def _rim_signs(env: Envelope, u_end: float, phi2: float, t):
    """(v . n_side, v . n_end) on rim angles ``t`` (right-hand model)."""
    side = -env.meshing_function(u_end, t, phi2)
    end = -(env.a * (1 - np.cos(phi2)) - env.R * np.cos(t + phi2))
    return side, end


def profile_polyline(env: Envelope, u_end: float, phi2: float) -> np.ndarray:
    """Dense bottom profile at wheel angle ``phi2``: points (k, 2) ``(x0, y0)`` in the end plane.

    Starts at ``P_A`` and ends at ``P_B``; rim parts are sampled every 0.25 deg, the chord
    by its end points (it is straight).
    """
    R = env.R
    th_a = float(_wrap(env.theta(u_end, phi2, "A")))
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

    def arc(t0, t1):
        m = max(2, int(np.ceil(abs(t1 - t0) / _ARC_STEP)) + 1)
        t = np.linspace(t0, t1, m)
        return np.stack([R * np.cos(t), R * np.sin(t)], -1)

    k = kinds.index("A")
    pieces, at, came_from = [], k, None
    for _ in range(n + 1):
        # the boundary arc leaving break `at` that we did not arrive on
        fwd, back = at % n, (at - 1) % n
        if on[fwd] and came_from != ("arc", fwd):
            pieces.append(arc(angles[at], ends[at]))
            came_from, at = ("arc", fwd), (at + 1) % n
        elif on[back] and came_from != ("arc", back):
            pieces.append(arc(angles[at], angles[back]
                              - (2 * np.pi if angles[back] > angles[at] else 0.0)))
            came_from, at = ("arc", back), back
        else:
            raise ValueError(f"no boundary arc at phi2 = {np.degrees(phi2):.3f} deg")
        if kinds[at] == "B":
            break
        if kinds[at] == "C":  # jump along the chord to the other chord end
            other = [i for i in range(n) if kinds[i] == "C" and i != at][0]
            pieces.append(np.array([[R * np.cos(angles[other]), R * np.sin(angles[other])]]))
            came_from, at = ("chord", None), other
    else:
        raise ValueError(f"bottom profile does not reach P_B at phi2 = {np.degrees(phi2):.3f} deg")
    pts = np.concatenate(pieces)
    keep = np.ones(len(pts), bool)
    keep[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-12
    return pts[keep]


def resample(poly: np.ndarray, n: int) -> np.ndarray:
    """``n`` points evenly spaced by arc length along a polyline (k, dim), ends kept."""
    seg = np.linalg.norm(np.diff(poly, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    t = np.linspace(0.0, s[-1], n)
    return np.stack([np.interp(t, s, poly[:, j]) for j in range(poly.shape[1])], -1)


def bottom_profiles(env: Envelope, u_end, phi2, n: int, offsets: dict | None = None):
    """Bottom profiles in the roller frame, one per wheel angle.

    Args:
        env: The roller family (right-hand model; the hand mirror is applied by ``to_worm``).
        u_end: End plane per column, mm, shape (m,) or scalar.
        phi2: Wheel angles, rad, shape (m,).
        n: Points per profile (evenly spaced by arc length, ``P_A`` first, ``P_B`` last).
        offsets: Flank -> normal offset (mm) of that flank; the profile end on that flank moves
            out radially by it, blended linearly along the profile.

    Returns:
        Points (n, m, 3) ``(x0, y0, u_end)`` in S0.
    """
    phi2 = np.atleast_1d(np.asarray(phi2, float))
    u_end = np.broadcast_to(np.asarray(u_end, float), phi2.shape)
    offsets = offsets or {}
    out = np.empty((n, phi2.size, 3))
    w = np.linspace(0.0, 1.0, n)
    for j, (p2, ue) in enumerate(zip(phi2, u_end)):
        xy = resample(profile_polyline(env, float(ue), float(p2)), n)
        for flank, weight in (("A", 1 - w), ("B", w)):
            off = offsets.get(flank, 0.0)
            if off:
                th = env.theta(ue, p2, flank)
                xy = xy + off * weight[:, None] * np.array([np.cos(th), np.sin(th)])[None]
        out[:, j, :2] = xy
        out[:, j, 2] = ue
    return out
