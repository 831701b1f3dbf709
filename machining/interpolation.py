"""The step between program points from the interpolation error of the controller.

Between two program points the controller moves X, Y, Z and A linearly and together. A is the
blank angle, linear in the worm angle ``phi1`` by design, so the rotation is exact; X and Y
carry the cutter axis along the circle of radius ``a`` the roller axis describes about the wheel
axis (:func:`~rollerworm.machining.frames.cutter_axis`), at the constant angular rate ``i21``.
Linear interpolation replaces an arc of that circle by its chord: over a step ``h`` in ``phi1``
the axis is displaced by at most the sagitta

    s(h) = a (1 - cos(i21 h / 2))

(the exact deviation at mid-step), towards the wheel axis. A cutter displaced by ``s`` moves its
side surface, and with it every flank point it generates, by at most ``s`` along the flank
normal (``s |cos theta|`` exactly, ``theta`` the contact angle on the roller), so ``s(h) <= tol``
bounds the flank error. The step is the largest with ``s(h) <= tol``:

    h = (2 / i21) acos(1 - tol / a).

:func:`sampled_flank_error` measures the error itself at points between the program points.
The groove bottom (Z) follows the groove floor of the B-rep worm, constant except where it rises
above the first-kind limit line near the worm ends; segments are split there until its linear
interpolation also stays within the tolerance (:func:`path_nodes`).
"""

from __future__ import annotations

import functools
import math
from typing import Literal, overload

import numpy as np
from numpy.typing import ArrayLike

from ..geometry.arrays import FloatArray, Floats, IntArray
from ..geometry.design import Design
from ..geometry.envelope import FLANKS
from ..geometry.groove import groove_phi2_range, u_rows
from ..geometry.meshing import active_mask
from .frames import cutter_axis

ERROR_SAMPLES = 15  # points sampled inside each segment between program points
ERROR_U = 25  # contact-line points along the roller body per flank and sample
FLOOR_TABLE_TOL = 2e-4  # mm: linear interpolation error of the groove-floor table


def max_step(design: Design, tolerance: float) -> float:
    """Largest worm-angle step (rad) whose sagitta of the cutter-axis circle is ``<= tolerance``."""
    return 2.0 / design.i21 * math.acos(1.0 - tolerance / design.a)


def sagitta(design: Design, step: float) -> float:
    """Largest cutter-axis deviation (mm) of linear interpolation over a worm-angle step (rad)."""
    return design.a * (1.0 - math.cos(design.i21 * step / 2.0))


def groove_floor(design: Design, phi2: Floats) -> FloatArray:
    """Roller coordinate of the groove bottom at wheel angle(s) ``phi2`` (rad), mm.

    The floor of the B-rep worm's groove (:mod:`rollerworm.geometry.groove`): ``u_min - 0.04 R``,
    raised smoothly where the flank would reach its first-kind limit line; read from a table
    (:func:`_floor_table`) by linear interpolation.
    """
    x, y = _floor_table(design)
    return np.interp(np.atleast_1d(np.asarray(phi2, dtype=float)), x, y)


@functools.lru_cache(maxsize=16)
def _floor_table(design: Design) -> tuple[FloatArray, FloatArray]:
    """Wheel angles and floor values whose linear interpolation is within
    :data:`FLOOR_TABLE_TOL` of the floor at every interval's midpoint (bisection refinement;
    the floor is constant over most of the groove, so few values are needed)."""
    half = design.worm_length / 2
    lo, hi = groove_phi2_range(design, (-half, half))
    x = np.linspace(lo - 0.01, hi + 0.01, 25)
    y = u_rows(design, x)[0]
    for _ in range(16):
        mid = 0.5 * (x[1:] + x[:-1])
        y_mid = u_rows(design, mid)[0]
        bad = np.abs(y_mid - 0.5 * (y[1:] + y[:-1])) > FLOOR_TABLE_TOL
        if not bad.any():
            break
        x, y = np.concatenate([x, mid[bad]]), np.concatenate([y, y_mid[bad]])
        order = np.argsort(x)
        x, y = x[order], y[order]
    x.flags.writeable = y.flags.writeable = False  # shared by the cache
    return x, y


def _inside(nodes: FloatArray, k: int) -> tuple[IntArray, FloatArray]:
    """(segment index, t) of ``k`` samples strictly inside every segment of ``nodes``."""
    t = np.linspace(0.0, 1.0, k + 2)[1:-1]
    seg = np.repeat(np.arange(len(nodes) - 1), k)
    return seg, np.tile(t, len(nodes) - 1)


def path_nodes(design: Design, phi1_lo: float, phi1_hi: float, tolerance: float) -> np.ndarray:
    """Worm angles (rad) of the program points of one pass from ``phi1_lo`` to ``phi1_hi``.

    Uniform at the step of :func:`max_step` (or less, to fit the span), then every segment
    over which the groove floor's linear interpolation leaves it by more than ``tolerance`` is
    halved until none does.
    """
    h = max_step(design, tolerance)
    nodes = np.linspace(phi1_lo, phi1_hi, max(2, math.ceil((phi1_hi - phi1_lo) / h - 1e-9) + 1))
    for _ in range(20):
        err = floor_error(design, nodes, per_segment=True)
        bad = np.flatnonzero(err > tolerance)
        if bad.size == 0:
            break
        nodes = np.sort(np.concatenate([nodes, 0.5 * (nodes[bad] + nodes[bad + 1])]))
    return nodes


@overload
def floor_error(design: Design, nodes: ArrayLike, per_segment: Literal[False] = ...) -> float: ...


@overload
def floor_error(design: Design, nodes: ArrayLike, per_segment: Literal[True]) -> FloatArray: ...


def floor_error(design: Design, nodes: ArrayLike, per_segment: bool = False) -> float | FloatArray:
    """Largest deviation (mm) of the linearly interpolated Z from the groove floor between nodes."""
    nodes = np.asarray(nodes, dtype=float)
    i21 = design.i21
    seg, t = _inside(nodes, ERROR_SAMPLES)
    z_nodes = groove_floor(design, i21 * nodes)
    phi = nodes[seg] + t * (nodes[seg + 1] - nodes[seg])
    lin = z_nodes[seg] + t * (z_nodes[seg + 1] - z_nodes[seg])
    err = np.abs(lin - groove_floor(design, i21 * phi))
    if per_segment:
        out = np.zeros(len(nodes) - 1)
        np.maximum.at(out, seg, err)
        return out
    return float(err.max())


def sampled_flank_error(
    design: Design, nodes: ArrayLike, samples: int = ERROR_SAMPLES, n_u: int = ERROR_U
) -> float:
    """Largest flank error (mm) between program points, measured, not bounded.

    At ``samples`` worm angles inside each segment the contact points of the generating roller
    (both flanks, ``n_u`` points along the roller body, kept in the working zone) lie on the
    ideal cutter; their distance from the cylinder of the interpolated cutter axis, ``R`` less
    the distance from that axis in the machine XY plane, is the error along the normal of the
    machined flank (positive: cut too deep).

    Args:
        design: The drive.
        nodes: Worm angles of the program points of one pass, rad.
        samples: Sample worm angles inside each segment.
        n_u: Points along the roller body per flank.
    """
    nodes = np.asarray(nodes, dtype=float)
    env = design.envelope
    seg, t = _inside(nodes, samples)
    phi1 = nodes[seg] + t * (nodes[seg + 1] - nodes[seg])
    x0, y0 = cutter_axis(design, env.i21 * nodes)
    xc = x0[seg] + t * (x0[seg + 1] - x0[seg])
    yc = y0[seg] + t * (y0[seg + 1] - y0[seg])
    u = np.linspace(design.u_min, design.u_max, n_u)
    worst = 0.0
    for flank in FLANKS:
        pts = env.flank_points(u[None, :], phi1[:, None], flank)  # S1
        keep = active_mask(design, pts, flank)
        # the contact points in the machine frame, with the blank at worm angle phi1:
        # X = z_n = z1 and Y = x_n; the rotation about the worm axis is exact
        c, s = np.cos(phi1)[:, None], np.sin(phi1)[:, None]
        xn = c * pts[..., 0] + s * pts[..., 1]
        err = design.R - np.hypot(pts[..., 2] - xc[:, None], xn - yc[:, None])
        if keep.any():
            worst = max(worst, float(np.abs(err[keep]).max()))
    return worst
