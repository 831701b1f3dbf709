"""The contact lines of the rollers in mesh at one worm angle, cut into slices.

For every roller in mesh (either flank) the active part of its contact line (the working
zone of :mod:`rollerworm.geometry.meshing`) is found to round-off: a coarse grid along ``u``
brackets its two ends, bisection refines them. The part is then sampled at ``n`` equally spaced
``u`` nodes (slice boundaries; trapezoid weights ``|r_u| du``), where the meshing quantities of
:mod:`rollerworm.geometry.performance` and the moment arm about the wheel axis are evaluated.

Moment arm: a rigid turn ``d phi2`` of the wheel (worm held) moves a roller point by
``w d phi2``, ``w = d r1 / d phi2`` at fixed worm angle and roller point, computed here from the
frames of eq. (22) (``docs/model.md`` section 11). Its normal part ``h = n . w`` (mm/rad) is both
the normal approach per unit wheel turn and the arm of a normal force about the wheel axis.
All vectors are in the worm frame of the generating roller (``p = phi2 / i21``), where
:func:`~rollerworm.geometry.performance.contact_frame` works; worm at 1 rad/s.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from ..geometry.arrays import ArrayLike, FloatArray, Floats
from ..geometry.choices import Flank, RollerSpin
from ..geometry.design import Design
from ..geometry.envelope import FLANKS, Envelope
from ..geometry.meshing import active_mask, contact_lines
from ..geometry.performance import contact_frame, point_quantities, rolling_spin

_COARSE = 161  # grid along u that brackets the ends of the active part
_BISECTIONS = 48  # halvings of the bracket: far below round-off of the working length


class LineEnd(StrEnum):
    """What bounds an active contact line at one end (:attr:`LineSlices.ends`)."""

    ROLLER_END = "roller end"
    WHEEL_FACE = "wheel face"
    WORM_TIP = "worm tip"
    WORM_END = "worm end"


@dataclass(frozen=True)
class LineSlices:
    """One roller's active contact line on one flank, sampled at ``n`` nodes.

    Attributes:
        pair: Position in the mesh, 1 = entry (most negative wheel angle).
        roller: Model index ``j`` of the roller on the wheel (0-based; the files print the
            CAD number, :func:`~rollerworm.geometry.wheel.roller_number`).
        flank: ``"A"`` or ``"B"``.
        phi1: Worm angle, rad.
        phi2: Wheel angle of the roller, rad.
        spin: Roller spin relative to the wheel, rad/s at a worm speed of 1 rad/s.
        u: Roller coordinates of the nodes, mm, (n,).
        weights: Trapezoid weights (arc length), mm, (n,).
        arm: ``h = n . w``, mm/rad, (n,).
        normal: Unit normals (roller outward), (n, 3).
        points: Contact points, mm, (n, 3).
        wheel_motion: ``w``, mm/rad, (n, 3).
        sliding: Sliding velocity of the roller relative to the worm, mm/s, (n, 3).
        roller_axis: Unit roller axis direction, (3,).
        curvature: ``|k_sigma|`` across the line, 1/mm, (n,).
        entrainment: ``|v_e|`` across the line, mm/s, (n,).
        ends: What bounds the line at its low-``u`` and high-``u`` end: ``"roller end"``,
            ``"wheel face"`` (the roller's ends), ``"worm tip"`` or ``"worm end"``.
    """

    pair: int
    roller: int
    flank: Flank
    phi1: float
    phi2: float
    spin: float
    u: FloatArray
    weights: FloatArray
    arm: FloatArray
    normal: FloatArray
    points: FloatArray
    wheel_motion: FloatArray
    sliding: FloatArray
    roller_axis: FloatArray
    curvature: FloatArray
    entrainment: FloatArray
    ends: tuple[LineEnd, LineEnd]

    @property
    def length(self) -> float:
        """Arc length of the active line, mm."""
        return float(self.weights.sum())


def wheel_motion(env: Envelope, p0: ArrayLike, phi1: Floats, phi2: Floats) -> FloatArray:
    """``d r1 / d phi2`` of roller points ``p0`` (S0) at fixed worm angle, mm/rad (eq. 22)."""
    p0 = np.asarray(p0, dtype=float)
    x0, y0 = p0[..., 0], p0[..., 1]
    c1, s1, c2, s2 = np.cos(phi1), np.sin(phi1), np.cos(phi2), np.sin(phi2)
    dxn = (env.a + x0) * s2 + y0 * c2
    dzn = (env.a + x0) * c2 - y0 * s2
    return np.stack([dxn * c1, dxn * s1, env.hand * dzn], axis=-1)


def _end_reason(design: Design, point: FloatArray, u: float, flank: str) -> LineEnd:
    """Why the point just outside an end of the active part is outside the working zone."""
    if u <= design.u_min + 1e-9:
        return LineEnd.ROLLER_END
    if u >= design.u_max - 1e-9:
        return LineEnd.WHEEL_FACE
    rho = float(np.hypot(point[0], point[1]))
    return LineEnd.WORM_TIP if rho > design.tip_radius else LineEnd.WORM_END


def _refine(
    design: Design,
    env: Envelope,
    inside: FloatArray,
    outside: FloatArray,
    phi1: float,
    phi2: FloatArray,
    flank: str,
) -> tuple[FloatArray, FloatArray]:
    """Bisect between active ``inside`` and inactive ``outside`` u values (arrays)."""
    inside, outside = inside.copy(), outside.copy()
    for _ in range(_BISECTIONS):
        mid = 0.5 * (inside + outside)
        ok = active_mask(design, env.contact_point(mid, phi1, phi2, flank), flank, mid)
        inside = np.where(ok, mid, inside)
        outside = np.where(ok, outside, mid)
    return inside, outside


def line_slices(
    design: Design, phi1: float, n: int = 41, roller_spin: str = RollerSpin.FIXED
) -> tuple[LineSlices, ...]:
    """Every active contact line at worm angle ``phi1``, sampled at ``n`` nodes.

    Args:
        design: The resolved drive.
        phi1: Worm angle, rad.
        n: Nodes per line (``n - 1`` slices), at least 3.
        roller_spin: ``"fixed"`` or ``"rolling"`` (free roller rolling at mid line, as
            :func:`~rollerworm.geometry.performance.analyze_mesh`).

    Returns:
        Tuple of :class:`LineSlices` ordered by pair, then flank.
    """
    env = design.envelope
    coarse = contact_lines(design, float(phi1), _COARSE)
    u, phi2 = coarse["u"], coarse["phi2"][0]
    act = {f: coarse[f]["active"][0] for f in FLANKS}
    in_mesh = {f: np.any(act[f][:, 1:] & act[f][:, :-1], axis=-1) for f in FLANKS}
    rollers = np.nonzero(in_mesh[Flank.A] | in_mesh[Flank.B])[0]
    rollers = rollers[np.argsort(phi2[rollers])]
    pair_of = {int(j): k for k, j in enumerate(rollers, start=1)}
    out: list[LineSlices] = []
    for flank in FLANKS:
        js = [int(j) for j in rollers if in_mesh[flank][j]]
        if not js:
            continue
        first = np.array([np.argmax(act[flank][j]) for j in js])
        last = np.array([u.size - 1 - np.argmax(act[flank][j][::-1]) for j in js])
        ph = phi2[js]
        lo, hi = u[first].copy(), u[last].copy()
        low_out = first > 0
        high_out = last < u.size - 1
        if low_out.any():
            lo[low_out] = _refine(
                design, env, u[first[low_out]], u[first[low_out] - 1], phi1, ph[low_out], flank
            )[0]
        if high_out.any():
            hi[high_out] = _refine(
                design, env, u[last[high_out]], u[last[high_out] + 1], phi1, ph[high_out], flank
            )[0]
        t = np.linspace(0.0, 1.0, n)
        uu = lo[:, None] + (hi - lo)[:, None] * t  # (L, n)
        pp = ph[:, None]
        frame = contact_frame(env, uu, pp, flank)
        spins = np.zeros(len(js))
        if roller_spin == RollerSpin.ROLLING:
            spins = rolling_spin(env, 0.5 * (lo + hi), ph, flank)
        values = point_quantities(env, uu, pp, flank, spins[:, None])
        p = pp / env.i21
        theta = env.theta(uu, pp, flank)
        p0 = env.roller_point(theta, uu)
        points = env.to_worm(p0, p, pp)
        w = wheel_motion(env, p0, p, pp)
        sliding = frame.v + (spins[:, None] * env.R)[..., None] * frame.e_theta
        du = (hi - lo) / (n - 1)
        weights = np.linalg.norm(frame.r_u, axis=-1) * du[:, None]
        weights[:, [0, -1]] *= 0.5
        axis = env.vector_to_worm(np.array([0.0, 0.0, 1.0]), p[:, 0], ph)
        for k, j in enumerate(js):
            below = env.contact_point(max(lo[k] - 1e-7, 0.0), phi1, ph[k], flank)
            above = env.contact_point(hi[k] + 1e-7, phi1, ph[k], flank)
            ends = (
                _end_reason(design, below, lo[k] - 1e-7, flank),
                _end_reason(design, above, hi[k] + 1e-7, flank),
            )
            out.append(
                LineSlices(
                    pair=pair_of[j],
                    roller=j,
                    flank=flank,
                    phi1=float(phi1),
                    phi2=float(ph[k]),
                    spin=float(spins[k]),
                    u=uu[k],
                    weights=weights[k],
                    arm=np.einsum("ij,ij->i", frame.n[k], w[k]),
                    normal=frame.n[k],
                    points=points[k],
                    wheel_motion=w[k],
                    sliding=sliding[k],
                    roller_axis=axis[k],
                    curvature=values["induced_curvature"][k],
                    entrainment=values["entrainment_velocity"][k],
                    ends=ends,
                )
            )
    out.sort(key=lambda line: (line.pair, line.flank))
    return tuple(out)
