"""Meshing performance along the contact lines: induced curvature, lubrication angle, velocities.

Every quantity is evaluated at contact points ``(u, phi2)`` of a roller at wheel angle
``phi2`` with the worm flank written as the explicit surface ``r(u, p)`` of
:meth:`~rollerworm.geometry.envelope.Envelope.flank_points`, ``p = phi2 / i21`` (the worm
angle at which roller 0 would sit at ``phi2``; other rollers see the same flank turned about
the worm axis, which changes no scalar quantity). Worm speed 1 rad/s, lengths in mm.

Frame at a contact point (all vectors in the worm frame ``S1``):

* ``n``: common unit normal (roller outward normal, pointing into the worm material);
* ``t = r_u / |r_u|``: tangent of the instantaneous contact line (``p`` fixed, ``u`` runs);
* ``q = n x t``: the across direction, tangent to both surfaces, perpendicular to the line.

Definitions (``docs/model.md`` section 4; the paper's eqs. (26)-(31) are the plane-generatrix
special case and are NOT used):

* **Induced normal curvature** ``k_sigma = II_worm(q) - II_roller(q)``: the difference of
  the two surfaces' normal curvatures in ``q``, both signed with the same normal ``n``.
  ``II_worm(q)`` comes from the exact second fundamental form ``L, M, N = r_uu.n, r_up.n,
  r_pp.n`` of the worm flank (second derivatives by a fourth-order central difference of the
  analytic first derivatives :meth:`Envelope.flank_derivatives`; truncation ~1e-13);
  the roller cylinder has ``II_roller(q) = -(q . e_theta)^2 / R`` (``e_theta`` the unit
  circumferential direction of the roller). The normal gap between the two surfaces at
  distance ``s`` along ``q`` is ``k_sigma s^2 / 2 + O(s^3)``. Reported as ``|k_sigma|``.
* **Sliding velocity** ``v_s``: velocity of the roller point relative to the worm,
  :meth:`Envelope.relative_velocity` plus, for a freely turning roller, its spin about its own
  axis, ``omega_s R e_theta``. Tangent to both surfaces (``n . v_s = -Phi = 0``).
* **Lubrication angle** ``mu``: angle between ``v_s`` and the contact line, folded into
  [0, 90] deg: ``mu = atan2(|v_s . q|, |v_s . t|)``; 90 deg means sliding straight across
  the line (best for an oil wedge).
* **Relative entrainment velocity** ``v_e``. Let ``v_w``, ``v_r`` be the material velocities
  of the worm and roller points at the contact point and ``v_c`` the velocity of the contact
  point itself (a geometric point moving along both surfaces), all in one frame; each
  surface's velocity relative to the moving contact is ``v_w - v_c`` and ``v_r - v_c`` (a
  difference of two velocities at one place, hence the same in every frame), and
  ``v_e = ((v_w - v_c) + (v_r - v_c)) / 2 . q``. Only the ``q`` component is meaningful:
  along ``t`` the contact point's velocity depends on how points on the line are labelled.
  In ``S1`` the worm is at rest (``v_w = 0``) and the roller point moves with ``v_s``; the
  contact line of a roller is ``u -> r(u, p(t))`` with ``dp/dt = (dphi2/dt) / i21 = 1``, so
  ``v_c . q = r_p . q``. Hence ``v_e = (v_s / 2 - r_p) . q``; reported as ``|v_e|``
  (the sign of ``q`` is a convention). With a fixed roller this equals
  ``-(v / 2 + i21 theta_phi2 r_theta) . q``, the same value one gets in the roller frame.

Roller spin modes:

* ``"fixed"``: the roller is fixed on the wheel (the paper's model);
* ``"rolling"``: the roller turns freely on its pin; its spin ``omega_s`` (rad/s, relative to
  the wheel, about the roller axis ``+z0``) is chosen so that the circumferential sliding
  component vanishes at the middle of the active contact line (mid ``u`` of the active part).
  The sliding velocity cannot vanish there: its component along the roller axis does not
  depend on the spin (the worm surface speed has an axial component ``~R cos(theta)``
  times the worm speed, about 2 mm/s for the paper's sample), so at mid line only that
  axial residual is left.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import cast

import numpy as np

from .arrays import BoolArray, FloatArray, Floats
from .choices import Flank, RollerSpin
from .design import Design
from .envelope import FLANKS, Envelope
from .errors import DesignError
from .meshing import contact_lines

ROLLER_SPINS: tuple[str, ...] = tuple(spin.value for spin in RollerSpin)
"""The values of :class:`~rollerworm.geometry.choices.RollerSpin`, plain strings (CLI choices)."""

QUANTITIES = ("induced_curvature", "lubrication_angle", "entrainment_velocity", "sliding_velocity")
"""Names of the per-point quantities of :class:`ContactLineMetrics`, in report order."""

UNITS = {
    "induced_curvature": "1/mm",
    "lubrication_angle": "deg",
    "entrainment_velocity": "mm/s",
    "sliding_velocity": "mm/s",
}
LABELS = {
    "induced_curvature": "induced normal curvature",
    "lubrication_angle": "lubrication angle",
    "entrainment_velocity": "relative entrainment velocity",
    "sliding_velocity": "sliding velocity",
}

_H = 1e-3  # step of the 4th-order central differences (mm in u, rad in p)
_STENCIL = ((-2.0, 1.0 / 12.0), (-1.0, -8.0 / 12.0), (1.0, 8.0 / 12.0), (2.0, -1.0 / 12.0))


def _dot(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.einsum("...i,...i->...", a, b)


def _unit(v: FloatArray) -> FloatArray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@dataclass(frozen=True)
class ContactFrame:
    """Local geometry at contact points (arrays broadcast over the sample shape).

    Attributes:
        n: Common unit normal, roller outward, shape (..., 3).
        t: Unit tangent of the contact line (direction of increasing ``u``), (..., 3).
        q: Unit across direction ``n x t``, (..., 3).
        e_theta: Unit circumferential direction of the roller, (..., 3).
        r_u: Flank derivative along ``u`` (dimensionless), (..., 3).
        r_p: Flank derivative along the worm angle, mm/rad, (..., 3).
        v: Velocity of the (fixed) roller point relative to the worm, mm/s, (..., 3).
        worm_curvature: Normal curvature of the worm flank along ``q``, 1/mm (signed, ``n``).
        roller_curvature: Normal curvature of the roller along ``q``, 1/mm (signed, ``n``).
    """

    n: FloatArray
    t: FloatArray
    q: FloatArray
    e_theta: FloatArray
    r_u: FloatArray
    r_p: FloatArray
    v: FloatArray
    worm_curvature: FloatArray
    roller_curvature: FloatArray

    @property
    def induced_curvature(self) -> FloatArray:
        """Signed induced normal curvature ``II_worm(q) - II_roller(q)``, 1/mm."""
        return self.worm_curvature - self.roller_curvature


def _second_derivatives(
    env: Envelope, u: FloatArray, p: FloatArray, flank: str
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(r_uu, r_up, r_pp)`` of the flank by 4th-order differences of the analytic ``r_u, r_p``."""
    r_uu = sum(w * env.flank_derivatives(u + k * _H, p, flank)[0] for k, w in _STENCIL) / _H
    d_p = [(w, env.flank_derivatives(u, p + k * _H, flank)) for k, w in _STENCIL]
    r_up = sum(w * d[0] for w, d in d_p) / _H
    r_pp = sum(w * d[1] for w, d in d_p) / _H
    return cast(FloatArray, r_uu), cast(FloatArray, r_up), cast(FloatArray, r_pp)


def _normal_curvature(
    r_u: FloatArray,
    r_p: FloatArray,
    second: tuple[FloatArray, FloatArray, FloatArray],
    n: FloatArray,
    d: FloatArray,
) -> FloatArray:
    """Normal curvature (1/mm, sign of ``n``) of a parametric surface in tangent direction ``d``."""
    e, f, g = _dot(r_u, r_u), _dot(r_u, r_p), _dot(r_p, r_p)
    bu, bp = _dot(d, r_u), _dot(d, r_p)
    det = e * g - f * f
    a = (g * bu - f * bp) / det  # d = a r_u + b r_p (d lies in the tangent plane)
    b = (e * bp - f * bu) / det
    big_l, big_m, big_n = (_dot(s, n) for s in second)
    return (big_l * a * a + 2 * big_m * a * b + big_n * b * b) / (
        e * a * a + 2 * f * a * b + g * b * b
    )


def contact_frame(env: Envelope, u: Floats, phi2: Floats, flank: str) -> ContactFrame:
    """Local frame, velocities and normal curvatures at contact points.

    Args:
        env: The drive's envelope model.
        u: Roller coordinates, mm (broadcast against ``phi2``).
        phi2: Wheel angles of the roller, rad.
        flank: ``"A"`` or ``"B"``.

    Returns:
        The :class:`ContactFrame` at every point.
    """
    u, phi2 = np.broadcast_arrays(np.asarray(u, float), np.asarray(phi2, float))
    p = phi2 / env.i21
    n = env.flank_normals(u, p, flank)
    r_u, r_p = env.flank_derivatives(u, p, flank)
    t = _unit(r_u)
    q = np.cross(n, t)
    th = env.theta(u, phi2, flank)
    e_theta = env.vector_to_worm(
        np.stack([-np.sin(th), np.cos(th), np.zeros_like(th)], -1), p, phi2
    )
    v = env.relative_velocity(env.roller_point(th, u), p, phi2)
    k_worm = _normal_curvature(r_u, r_p, _second_derivatives(env, u, p, flank), n, q)
    k_roller = -(_dot(q, e_theta) ** 2) / env.R
    return ContactFrame(n, t, q, e_theta, r_u, r_p, v, k_worm, k_roller)


def rolling_spin(env: Envelope, u_mid: Floats, phi2: Floats, flank: str) -> FloatArray:
    """Roller spin (rad/s relative to the wheel, about ``+z0``) that rolls at ``u_mid``.

    The spin cancels the circumferential component of the sliding velocity at the contact
    point ``u_mid``; the component along the roller axis is left (spin cannot change it).

    Args:
        env: The drive's envelope model.
        u_mid: Roller coordinate of the rolling point, mm.
        phi2: Wheel angle of the roller, rad.
        flank: ``"A"`` or ``"B"``.

    Returns:
        Spin rate(s), rad/s for a worm at 1 rad/s.
    """
    f = contact_frame(env, u_mid, phi2, flank)
    return -_dot(f.v, f.e_theta) / env.R


def point_quantities(
    env: Envelope, u: Floats, phi2: Floats, flank: str, spin: Floats = 0.0
) -> dict[str, FloatArray]:
    """Meshing quantities at contact points.

    Args:
        env: The drive's envelope model.
        u: Roller coordinates, mm.
        phi2: Wheel angles of the roller, rad (broadcast against ``u``).
        flank: ``"A"`` or ``"B"``.
        spin: Roller spin relative to the wheel, rad/s (0: fixed roller), broadcast.

    Returns:
        Mapping of :data:`QUANTITIES` to arrays: ``|k_sigma|`` (1/mm), ``mu`` (deg, [0, 90]),
        ``|v_e|`` (mm/s) and ``|v_s|`` (mm/s); worm at 1 rad/s.
    """
    f = contact_frame(env, u, phi2, flank)
    v_s = f.v + (np.asarray(spin, float) * env.R)[..., None] * f.e_theta
    return {
        "induced_curvature": np.abs(f.induced_curvature),
        "lubrication_angle": np.degrees(np.arctan2(np.abs(_dot(v_s, f.q)), np.abs(_dot(v_s, f.t)))),
        "entrainment_velocity": np.abs(_dot(0.5 * v_s - f.r_p, f.q)),
        "sliding_velocity": np.linalg.norm(v_s, axis=-1),
    }


@dataclass(frozen=True)
class ContactLineMetrics:
    """The active part of one roller's contact line on one flank, with its quantities.

    Attributes:
        pair: Position in the mesh, 1 = entry ... ``n`` = exit (ascending wheel angle).
        roller: Roller index on the wheel (0 .. Z2-1).
        flank: ``"A"`` or ``"B"``.
        phi1: Worm angle, rad.
        phi2: Wheel angle of this roller, rad.
        spin: Roller spin relative to the wheel, rad/s (0 for a fixed roller).
        u: Roller coordinates of the active samples, mm, shape (k,).
        theta: Roller angle of the samples, rad, shape (k,).
        points: Contact points in the worm frame at ``phi1``, mm, shape (k, 3).
        values: Mapping of :data:`QUANTITIES` to arrays of shape (k,).
    """

    pair: int
    roller: int
    flank: Flank
    phi1: float
    phi2: float
    spin: float
    u: FloatArray
    theta: FloatArray
    points: FloatArray
    values: dict[str, FloatArray]

    def mean(self, name: str) -> float:
        """Arc-length weighted mean of quantity ``name`` over the active contact line."""
        y = self.values[name]
        if y.size < 2:
            return float(y.mean()) if y.size else float("nan")
        ds = np.linalg.norm(np.diff(self.points, axis=0), axis=-1)
        return float(np.sum(0.5 * (y[1:] + y[:-1]) * ds) / np.sum(ds))


@dataclass(frozen=True)
class MeshAnalysis:
    """Meshing quantities of every roller in mesh at one worm angle.

    Attributes:
        phi1: Worm angle, rad.
        roller_spin: ``"fixed"`` or ``"rolling"``.
        n_pairs: Rollers in mesh (on either flank).
        lines: Active contact lines, ordered by pair then flank.
    """

    phi1: float
    roller_spin: RollerSpin
    n_pairs: int
    lines: tuple[ContactLineMetrics, ...]

    def line(self, pair: int, flank: str) -> ContactLineMetrics | None:
        """The contact line of ``pair`` on ``flank``, or ``None`` if that flank is not in mesh."""
        for line in self.lines:
            if line.pair == pair and line.flank == flank:
                return line
        return None


def pair_label(pair: int, n_pairs: int) -> str:
    """``"entry"``, ``"pair k"`` or ``"exit"``, the paper's names of the pairs in mesh."""
    if pair == 1:
        return "entry"
    if pair == n_pairs:
        return "exit"
    return f"pair {pair}"


def _segments_ok(active: BoolArray) -> BoolArray:
    """Rows with at least two neighbouring active samples (a contact line of positive length)."""
    return np.any(active[..., 1:] & active[..., :-1], axis=-1)


def check_analysis_inputs(phi1: float, roller_spin: str) -> None:
    """Validate the worm angle and the roller spin mode of an analysis.

    Args:
        phi1: Worm angle, rad.
        roller_spin: One of :data:`ROLLER_SPINS`.

    Raises:
        DesignError: Naming ``phi1`` (not a finite number) or ``roller_spin``.
    """
    try:
        finite = math.isfinite(phi1)
    except TypeError:
        finite = False
    if not finite:
        raise DesignError(f"phi1 must be a finite angle in rad, got {phi1!r}", "phi1")
    if roller_spin not in ROLLER_SPINS:
        raise DesignError(
            f"roller_spin {roller_spin!r} is not one of {', '.join(ROLLER_SPINS)}", "roller_spin"
        )


def analyze_mesh(
    design: Design, phi1: float = 0.0, roller_spin: str = RollerSpin.FIXED, n_u: int = 200
) -> MeshAnalysis:
    """Quantities along the contact line of every roller in mesh at worm angle ``phi1``.

    Args:
        design: The resolved drive.
        phi1: Worm angle, rad.
        roller_spin: ``"fixed"`` (roller fixed on the wheel) or ``"rolling"`` (free roller
            rolling at the middle of its active contact line).
        n_u: Samples along the roller working length.

    Returns:
        The :class:`MeshAnalysis`; pairs are numbered from the entry side (most negative
        wheel angle) to the exit.

    Raises:
        DesignError: ``phi1`` is not finite, ``roller_spin`` or ``n_u`` is invalid.
    """
    check_analysis_inputs(phi1, roller_spin)
    if int(n_u) < 3:
        raise DesignError(f"n_u must be at least 3, got {n_u}", "n_u")
    env = design.envelope
    lines = contact_lines(design, float(phi1), n_u)
    u, phi2 = lines["u"], lines["phi2"][0]
    in_mesh = {f: _segments_ok(lines[f]["active"][0]) for f in FLANKS}
    rollers = np.nonzero(np.logical_or(*in_mesh.values()))[0]
    rollers = rollers[np.argsort(phi2[rollers])]
    out = []
    for pair, j in enumerate(rollers, start=1):
        for flank in FLANKS:
            if not in_mesh[flank][j]:
                continue
            act = lines[flank]["active"][0, j]
            spin = 0.0
            if roller_spin == RollerSpin.ROLLING:
                spin = float(rolling_spin(env, 0.5 * (u[act].min() + u[act].max()), phi2[j], flank))
            values = point_quantities(env, u[act], phi2[j], flank, spin)
            out.append(
                ContactLineMetrics(
                    pair=pair,
                    roller=int(j),
                    flank=flank,
                    phi1=float(phi1),
                    phi2=float(phi2[j]),
                    spin=spin,
                    u=u[act],
                    theta=lines[flank]["theta"][0, j][act],
                    points=lines[flank]["points"][0, j][act],
                    values=values,
                )
            )
    return MeshAnalysis(float(phi1), RollerSpin(roller_spin), len(rollers), tuple(out))
