"""Closest points on the exact flank of eq. (22): a measured point's foot and its deviation.

For a point ``X`` and a flank ``r(u, q)`` the foot is the ``(u, q)`` at which ``X - r`` is normal
to the flank: Gauss-Newton on ``|X - r|^2`` with the analytic tangents
(:meth:`~rollerworm.geometry.envelope.Envelope.flank_derivatives`), started from a guess
(the plan's parameters, or the nearest flank sample of a k-d tree for an unlabelled scan). At
the foot, the signed deviation is ``(X - r) . nu`` (``nu`` out of the material: + = material
added) less the probe radius (a CMM reports its ball's centre, which sits ``r_probe`` out along
``nu`` from the touched point).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry.arrays import FloatArray
from .flanks import NominalFlank

_ITERATIONS = 30
_TOL = 1e-13  # converged when the step moves the foot less than this, mm
_MAX_STEP_U = 2.0  # mm
_MAX_STEP_Q = 0.2  # rad


@dataclass(frozen=True)
class Feet:
    """The feet of points on one flank.

    Attributes:
        u, q: (n,) parameters of each foot, mm and rad.
        points: (n, 3) the feet, mm.
        directions: (n, 3) unit normals there, out of the material.
        deviation: (n,) signed normal deviation of each point, probe radius taken off, mm.
        converged: (n,) the iteration converged (a point far off the flank may not).
    """

    u: FloatArray
    q: FloatArray
    points: FloatArray
    directions: FloatArray
    deviation: FloatArray
    converged: NDArray[np.bool_]


def feet(
    flank: NominalFlank,
    measured: FloatArray,
    u0: FloatArray,
    q0: FloatArray,
    probe_radius: float = 0.0,
) -> Feet:
    """The foot on ``flank`` of each point of ``measured`` (n, 3), started from ``(u0, q0)``."""
    u, q = np.array(u0, float), np.array(q0, float)
    done = np.zeros(len(u), bool)
    active = np.arange(len(u))
    for _ in range(_ITERATIONS):
        ua, qa = u[active], q[active]
        r_u, r_q = flank.tangents(ua, qa)
        e = measured[active] - flank.points(ua, qa)
        a11 = np.einsum("ij,ij->i", r_u, r_u)
        a12 = np.einsum("ij,ij->i", r_u, r_q)
        a22 = np.einsum("ij,ij->i", r_q, r_q)
        b1 = np.einsum("ij,ij->i", e, r_u)
        b2 = np.einsum("ij,ij->i", e, r_q)
        det = a11 * a22 - a12 * a12
        du = np.clip((a22 * b1 - a12 * b2) / det, -_MAX_STEP_U, _MAX_STEP_U)
        dq = np.clip((a11 * b2 - a12 * b1) / det, -_MAX_STEP_Q, _MAX_STEP_Q)
        u[active], q[active] = ua + du, qa + dq
        moved = np.linalg.norm(r_u * du[:, None] + r_q * dq[:, None], axis=1)
        done[active] = moved < _TOL
        active = active[moved >= _TOL]
        if not len(active):
            break
    if len(active):  # the last step still moved: converged if it moved little
        done[active] = moved[moved >= _TOL] < 1e-9
    r = flank.points(u, q)
    nu = flank.directions(u, q)
    d = np.einsum("ij,ij->i", measured - r, nu) - probe_radius
    return Feet(u, q, r, nu, d, done)
