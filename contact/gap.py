"""The wheel turn that brings a roller onto a worm flank: exact, on the flank of eq. (22).

The worm is held at a worm angle; a roller at nominal wheel angle ``psi`` is turned with the
wheel by ``delta`` until its cylinder first touches one flank. A flank point ``P(u, q)`` (flank
parameter ``u``, generating worm angle ``q``, :meth:`Envelope.flank_points`, in the worm frame
turned into ``Sn``) is mapped into the nominal wheel's fixed frame by the inverse error motion
(:meth:`.placement.Placement.to_wheel`): polar ``(rho, beta)`` about the wheel axis, height ``h``
along it. The roller (radius ``R'``) passes through ``P`` when its axis, on the circle of radius
``a``, is ``alpha_c(rho)`` from ``beta``, ``cos alpha_c = (rho^2 + a^2 - R'^2) / (2 a rho)`` (law
of cosines), so the turn to reach ``P`` is

    flank A (ahead of the roller):   delta = (beta - psi) - alpha_c
    flank B (behind it):             delta = (beta - psi) + alpha_c

and the first contact is the smallest ``delta`` over flank A, the largest over flank B. With
``s = +1`` (A) / ``-1`` (B), :func:`turn_function` returns ``g = s (beta - psi) - alpha_c``, to be
minimised; the turn is ``s min g``. The minimum is taken over the part of the flank that exists
and that the roller body can reach: constraints ``c >= 0`` (:data:`CONSTRAINTS`) for the roller's
free end and the wheel face (``u_min <= h <= u_max``), the worm tip (radius ``<= tip``) and the
ends of the worm section (``z_lo <= z1 <= z_hi``).

The minimisation (:func:`min_turn`) is nested: for each ``u`` the minimum over ``q`` (projected
Newton on finite differences, the constraints linearised into bounds on ``q``), then over ``u``
a grid and golden-section refinement. For the nominal drive ``g = 0`` along the whole generating
contact line ``q = p`` (eq. 22 is the envelope), which is the test of zero errors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry.arrays import FloatArray
from ..geometry.choices import flank_sign
from ..geometry.design import Design
from ..geometry.envelope import Envelope, turned_about_axis
from .placement import Placement, Surface, generation_u_range

CONSTRAINTS = ("roller_end", "wheel_face", "worm_tip", "worm_end", "worm_end")
"""What each constraint value of :func:`turn_function` bounds (the last two: both ends)."""
EDGE_TOL_MM = 1e-4  # a constraint within this of zero at the minimum: the contact is on it
_H = 1e-4  # rad: finite-difference step in q
_MAX_STEP = 0.02  # rad: largest Newton step in q
_NEWTON = 5  # projected Newton iterations in q
_WARM_NEWTON = 3  # the same, started from a neighbour's q in the golden section
_GRID = 13  # samples along u before the golden-section refinement
_GOLDEN = 26  # golden-section iterations (bracket of two grid cells -> 1e-5 of it)
_INV_PHI = (math.sqrt(5) - 1) / 2

Values = FloatArray | float
"""Flank parameters or angles: an array (broadcast against each other) or one number."""
Geometry = tuple[FloatArray, FloatArray, FloatArray]
"""``(x_m, y_m, h)``: wheel-frame coordinates of flank points, mm."""


@dataclass(frozen=True)
class TurnProblem:
    """One flank against a set of rollers, all in the model frame.

    Attributes:
        design: The drive.
        placement: The error motion.
        surface: The worm flank and its section.
        p: (n,) worm angle, rad, at which roller 0 would stand where each roller stands (the
            worm is symmetric under turns of ``2 pi / Z1``): ``p = psi_nominal / i21``.
        psi: (n,) nominal wheel angle of each roller (index error included), rad.
        dR: (n,) radius error of each roller, mm; ``None``: the placement's, the same on every
            roller.
        start: (n,) the worm start each roller meets (:attr:`.rollers.Rollers.start`); read
            only for a measured worm (:attr:`.placement.Surface.deviation`).
    """

    design: Design
    placement: Placement
    surface: Surface
    p: FloatArray
    psi: FloatArray
    dR: FloatArray | None = None
    start: NDArray[np.intp] | None = None

    @property
    def sign(self) -> float:
        return flank_sign(self.surface.flank)


def turn_function(
    prob: TurnProblem, u: Values, q: Values, p: Values | None = None, psi: Values | None = None
) -> tuple[FloatArray, FloatArray, Geometry]:
    """``g = s (beta - psi) - alpha_c`` (rad) and the constraint values (mm) at flank points.

    Args:
        prob: The problem.
        u, q: Flank parameters (mm, rad), broadcast against ``p``.
        p, psi: Override ``prob.p`` / ``prob.psi`` (broadcast shapes).

    Returns:
        ``(g, c, geo)``: ``g`` of the shape of the broadcast inputs; ``c`` that shape + (5,),
        feasible where every entry is ``>= 0``; ``geo`` = ``(x_m, y_m, h)`` wheel-frame
        coordinates of the points.
    """
    d, pl, s = prob.design, prob.placement, prob.surface
    p = prob.p if p is None else p
    psi = prob.psi if psi is None else psi
    env = Envelope(d.a, d.i21, d.R + s.offset, 1)
    r1 = env.flank_points(u, q, s.flank)
    rho_w = np.hypot(r1[..., 0], r1[..., 1])
    z1 = r1[..., 2]
    if s.deviation is not None:  # material added moves the flank against its normal
        start = 0 if prob.start is None else prob.start
        dev = s.deviation.value(s.section, s.flank, start, u, q)
        r1 = r1 - dev[..., None] * env.flank_normals(u, q, s.flank)
    pn = turned_about_axis(r1, -np.asarray(p))
    pn[..., 2] += s.shift
    x = pl.to_wheel(pn)
    x_m, y_m, h = d.a - x[..., 0], x[..., 2], x[..., 1]
    rho = np.hypot(x_m, y_m)
    beta = np.arctan2(y_m, x_m)
    r = d.R + (pl.dR if prob.dR is None else prob.dR)
    cos_c = (rho * rho + d.a * d.a - r * r) / (2 * d.a * rho)
    alpha_c = np.arccos(np.clip(cos_c, -1.0, 1.0))
    g = prob.sign * (beta - psi) - alpha_c
    c = np.stack(
        [h - d.u_min, d.u_max - h, d.tip_radius - rho_w, z1 - s.z_lo, s.z_hi - z1], axis=-1
    )
    return g, c, (x_m, y_m, h)


def min_over_q(
    prob: TurnProblem,
    u: Values,
    p: Values,
    psi: Values,
    start: Values | None = None,
    iterations: int = _NEWTON,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Minimum of ``g`` over ``q`` at each ``u`` (shape of ``p``), constraints as bounds.

    Args:
        prob: The problem.
        u: Flank parameter, mm.
        p, psi: As :func:`turn_function`.
        start: First ``q`` (rad); ``None``: ``p``, the generating angle of the roller's place.
        iterations: Projected Newton iterations.

    Returns:
        ``(q, g, c)``; ``g`` is ``inf`` where no feasible ``q`` was found near the line.
    """
    q = np.array(p if start is None else np.broadcast_to(start, np.shape(p)), dtype=float)
    offsets = np.array([-_H, 0.0, _H]).reshape((3,) + (1,) * q.ndim)
    for _ in range(iterations):
        g, c, _ = turn_function(prob, u, q + offsets, p, psi)
        g_q = (g[2] - g[0]) / (2 * _H)
        g_qq = (g[2] - 2 * g[1] + g[0]) / (_H * _H)
        step = np.where(g_qq > 1e-12, -g_q / np.maximum(g_qq, 1e-12), -np.sign(g_q) * _MAX_STEP)
        c0, c_q = c[1], (c[2] - c[0]) / (2 * _H)
        with np.errstate(divide="ignore", invalid="ignore"):
            bound = -c0 / c_q
        lo = np.max(np.where(c_q > 1e-9, bound, -np.inf), axis=-1)
        hi = np.min(np.where(c_q < -1e-9, bound, np.inf), axis=-1)
        step = np.clip(np.clip(step, lo, np.maximum(lo, hi)), -_MAX_STEP, _MAX_STEP)
        q = q + step
    g, c, _ = turn_function(prob, u, q, p, psi)
    g = np.where(np.all(c >= -1e-9, axis=-1), g, np.inf)
    return q, g, c


@dataclass(frozen=True)
class Turn:
    """The first contact of each roller of a :class:`TurnProblem`.

    Attributes:
        g: (n,) minimum of ``g`` (rad; the turn is ``sign * g``), ``inf`` if the roller cannot
            touch this flank.
        u, q: (n,) flank parameters of the contact.
        h: (n,) height of the contact on the roller (its ``u``), mm.
        theta: (n,) angle of the contact about the roller axis (roller frame ``S0``), rad.
        active: (n, 5) bool, constraint active at the contact (:data:`CONSTRAINTS`).
        spread: (n,) largest minus smallest ``g`` over the feasible grid along ``u`` (rad): 0
            for a line contact.
    """

    g: FloatArray
    u: FloatArray
    q: FloatArray
    h: FloatArray
    theta: FloatArray
    active: NDArray[np.bool_]
    spread: FloatArray


def u_grid(design: Design, n: int = _GRID) -> FloatArray:
    """Flank parameters ``u`` (mm) sampled from the groove floor to the tip."""
    lo, hi = generation_u_range(design)
    return np.linspace(lo, hi, n)


def min_turn(prob: TurnProblem) -> Turn:
    """First contact of every roller of ``prob`` with its flank (see the module docstring)."""
    p, psi = prob.p, prob.psi
    n = p.shape[0]
    grid = u_grid(prob.design)
    _, g_grid, _ = min_over_q(prob, grid[:, None], p[None, :], psi[None, :])
    best = np.argmin(g_grid, axis=0)
    finite = np.isfinite(g_grid)
    spread = np.where(
        finite.any(0),
        np.max(np.where(finite, g_grid, -np.inf), axis=0) - np.min(g_grid, axis=0),
        0.0,
    )
    lo = grid[np.maximum(best - 1, 0)]
    hi = grid[np.minimum(best + 1, len(grid) - 1)]
    # golden section on [lo, hi], the grid minimum inside
    x1 = hi - _INV_PHI * (hi - lo)
    x2 = lo + _INV_PHI * (hi - lo)
    q1, f1, _ = min_over_q(prob, x1, p, psi)
    q2, f2, _ = min_over_q(prob, x2, p, psi)
    for _ in range(_GOLDEN):
        left = f1 <= f2  # minimum in [lo, x2]
        hi = np.where(left, x2, hi)
        lo = np.where(left, lo, x1)
        x_new = np.where(left, hi - _INV_PHI * (hi - lo), lo + _INV_PHI * (hi - lo))
        # the new point lies between the bracket's two inner points: start q from the nearer
        near = np.where(left, q1, q2)
        q_new, f_new, _ = min_over_q(prob, x_new, p, psi, near, _WARM_NEWTON)
        x2, f2, q2, x1, f1, q1 = (
            np.where(left, x1, x_new),
            np.where(left, f1, f_new),
            np.where(left, q1, q_new),
            np.where(left, x_new, x2),
            np.where(left, f_new, f2),
            np.where(left, q_new, q2),
        )
    u = np.where(f1 <= f2, x1, x2)
    # the grid point itself may be best (a flat line or a minimum at a domain end)
    g_best = g_grid[best, np.arange(n)]
    q, g, c = min_over_q(prob, u, p, psi)
    use_grid = ~(g <= g_best)
    if use_grid.any():
        u = np.where(use_grid, grid[best], u)
        q, g, c = min_over_q(prob, u, p, psi)
    _, _, (x_m, y_m, h) = turn_function(prob, u, q)
    # contact angle about the roller axis, with the wheel turned to the contact
    turned = psi + prob.sign * np.where(np.isfinite(g), g, 0.0)
    dx, dy = x_m - prob.design.a * np.cos(turned), y_m - prob.design.a * np.sin(turned)
    ct, st = np.cos(turned), np.sin(turned)
    theta = np.arctan2(-st * dx + ct * dy, ct * dx + st * dy)
    return Turn(g, u, q, h, theta, c <= EDGE_TOL_MM, spread)
