"""What a machinist reads from the deviations: cutter radius, index and lead error per start.

Per start (and section) both flanks' deviations ``d_i`` (mm, + = material added) are fitted by
least squares to three motions of the thread:

* a common offset ``c`` of both flanks: the thread stands proud by ``c`` on each side, which a
  cutter (a roller of radius ``R + dR``, :mod:`rollerworm.machining`) too small by ``c`` leaves:
  ``cutter radius error dR = -c`` (an offset of the envelope is the envelope of the offset
  roller);
* a turn ``e`` of the start about the worm axis: ``d_i = e (z x Y_i) . nu_i``; its index error is
  ``e`` less the mean over the starts (for one start: its angular position, which ``full``
  registration takes out); an axial shift of ``k e`` (``k = a i21``) is nearly the same motion;
* a lead error ``L`` (mm per turn): the thread moved axially by ``L (q_i - q_mean) / (2 pi)``,
  ``d_i = L nu_z (q_i - q_mean) / (2 pi)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry.arrays import FloatArray
from ..geometry.units import ARCSEC


@dataclass(frozen=True)
class StartErrors:
    """The equivalent errors of one start of one section.

    Attributes:
        section: 0 (single worm, split section A) or 1.
        start: The start.
        points: Points fitted (both flanks).
        cutter_radius_error_um: ``dR`` of the cutter that would leave this thread, um.
        angular_position_arcsec: The start's turn about the axis, arcsec of worm angle.
        index_error_arcsec: That turn less the mean over the starts, arcsec.
        lead_error_um_per_turn: Axial lead error, um per worm turn.
    """

    section: int
    start: int
    points: int
    cutter_radius_error_um: float
    angular_position_arcsec: float
    index_error_arcsec: float
    lead_error_um_per_turn: float


def _columns(moved: FloatArray, directions: FloatArray, q: FloatArray) -> FloatArray:
    """(n, 3): the deviation of a unit common offset, turn (rad) and lead (mm per turn)."""
    turn = np.cross(np.array([0.0, 0.0, 1.0]), moved)
    t = np.einsum("ij,ij->i", turn, directions)
    lead = directions[:, 2] * (q - q.mean()) / (2 * math.pi)
    return np.stack([np.ones(len(q)), t, lead], axis=1)


def shape_columns(
    thread: NDArray[np.intp], moved: FloatArray, directions: FloatArray, q: FloatArray, turns: bool
) -> FloatArray:
    """(n, m) the equivalent errors' deviation patterns of every thread, for the registration.

    Args:
        thread: (n,) each point's thread (``section * Z1 + start``).
        moved, directions, q: The points, their normals (out of the material), their ``q``.
        turns: Include the first thread's turn (``False`` where the registration fits the
            turn about the axis, which it would duplicate).
    """
    out = []
    for k, th in enumerate(np.unique(thread)):
        mine = thread == th
        cols = np.zeros((len(q), 3))
        cols[mine] = _columns(moved[mine], directions[mine], q[mine])
        out.append(cols if (turns or k > 0) else cols[:, [0, 2]])
    return np.concatenate(out, axis=1) if out else np.zeros((len(q), 0))


def start_errors(
    section: int,
    starts: FloatArray,
    moved: FloatArray,
    directions: FloatArray,
    q: FloatArray,
    deviation: FloatArray,
    z1: int,
) -> list[StartErrors]:
    """The equivalent errors of each start of ``section`` from its points on both flanks.

    Args:
        section: The section.
        starts: (n,) start of each point.
        moved: (n, 3) registered points, mm.
        directions: (n, 3) flank normals out of the material at their feet.
        q: (n,) generating angle of each foot, rad.
        deviation: (n,) normal deviations, mm.
        z1: Number of starts.
    """
    fits = []
    for s in range(z1):
        mine = starts == s
        if mine.sum() < 3:
            continue
        basis = _columns(moved[mine], directions[mine], q[mine])
        (c, e, lead_mm), *_ = np.linalg.lstsq(basis, deviation[mine], rcond=None)
        fits.append((s, int(mine.sum()), float(c), float(e), float(lead_mm)))
    mean_turn = float(np.mean([f[3] for f in fits])) if fits else 0.0
    return [
        StartErrors(section, s, n, -1000 * c, e / ARCSEC, (e - mean_turn) / ARCSEC, 1000 * lead)
        for s, n, c, e, lead in fits
    ]
