"""The machine frame of the generating method and the cutter kinematics (numpy).

A vertical mill with a rotary A axis along machine X holds the worm blank on its axis. From the
worm's fixed frame ``Sn`` (worm axis ``z_n``, wheel axis parallel to ``y_n`` through
``(a, 0, 0)``; ``docs/model.md`` section 2) the machine axes are the cyclic permutation

    X = z_n,   Y = x_n,   Z = y_n,

so the frame stays right-handed: work zero on the worm axis at the middle of the worm, the
spindle (Z) parallel to the roller axes, Z counted from the worm axis to the cutter's end face.
At ``A = 0`` the worm frame ``S1`` of ``worm.step`` lies on ``Sn`` (``x1 -> Y``, ``y1 -> Z``,
``z1 -> X``). Positive A turns the blank right-handed about +X (LinuxCNC, ISO 841), i.e. a worm
point ``r1`` sits at ``r_n = Rz(A) r1``. The model turns the worm by ``phi1`` as
``r1 = Rz(phi1) r_n`` (eq. 1), so the blank angle that reproduces worm angle ``phi1`` is
``A = -phi1``; start ``k`` of a ``Z1``-start worm is start 1 turned by ``2 pi k / Z1`` about
``z1``, reached at ``A = -(phi1 + 2 pi k / Z1)``.

The roller axis at wheel angle ``phi2`` (eq. 22 with ``x0 = y0 = 0``) lies at
``x_n = a (1 - cos phi2)``, ``z_n = hand a sin phi2``, parallel to ``y_n``: a flat end mill of
the roller's diameter put there, its end face at the groove bottom, removes exactly the volume
the roller sweeps, whose boundary is the flank of eq. (22). A left hand mirrors X.
"""

from __future__ import annotations

import numpy as np

from ..geometry.arrays import ArrayLike, FloatArray, Floats
from ..geometry.design import Design


def cutter_axis(design: Design, phi2: Floats) -> tuple[FloatArray, FloatArray]:
    """Machine ``(X, Y)`` of the cutter axis for the generating roller at wheel angle ``phi2``.

    Args:
        design: The drive.
        phi2: Wheel angle(s) of the generating roller, rad (right-hand model, ``i21 phi1``).

    Returns:
        ``(X, Y)`` arrays, mm: ``X = hand a sin phi2`` (along the worm axis),
        ``Y = a (1 - cos phi2)``.
    """
    phi2 = np.asarray(phi2, dtype=float)
    return design.hand * design.a * np.sin(phi2), design.a * (1.0 - np.cos(phi2))


def blank_angle_deg(phi1: Floats, start: int, z1: int) -> FloatArray:
    """Machine A (deg) that puts the blank at worm angle ``phi1`` (rad) for worm start ``start``."""
    return -np.degrees(np.asarray(phi1, dtype=float) + 2 * np.pi * start / z1)


def worm_to_machine(points: ArrayLike, a_deg: Floats) -> FloatArray:
    """Machine coordinates (..., 3) of worm-frame points (S1, mm) with the blank at ``a_deg``.

    ``a_deg`` broadcasts against ``points[..., 0]``.
    """
    points = np.asarray(points, dtype=float)
    a = np.radians(a_deg)
    c, s = np.cos(a), np.sin(a)
    xn = c * points[..., 0] - s * points[..., 1]
    yn = s * points[..., 0] + c * points[..., 1]
    return np.stack([np.broadcast_to(points[..., 2], xn.shape), xn, yn], axis=-1)


def machine_to_worm(points: ArrayLike, a_deg: Floats) -> FloatArray:
    """Worm-frame points (S1, mm) of machine coordinates (..., 3) with the blank at ``a_deg``."""
    points = np.asarray(points, dtype=float)
    a = np.radians(a_deg)
    c, s = np.cos(a), np.sin(a)
    xn, yn = points[..., 1], points[..., 2]
    return np.stack(
        [c * xn + s * yn, -s * xn + c * yn, np.broadcast_to(points[..., 0], xn.shape)], axis=-1
    )
