"""Kinematics and the enveloping equation (22) of the end-face roller worm, vectorised numpy.

Frames (paper, eq. 1-10, with its typos fixed: ``docs/model.md`` section 2):

* ``Sn`` worm fixed frame, worm axis ``z_n``; ``S1`` worm frame, ``r1 = Rz(phi1) r_n``.
* ``Sm`` wheel fixed frame, ``x_m = a - x_n, y_m = z_n, z_m = y_n``; wheel axis ``z_m``.
* ``S2`` wheel frame, ``r_m = Rz(phi2) r2``; ``S0`` roller frame, origin ``O0 = (a, 0, 0)`` in
  ``S2``, axes parallel to ``S2``. Roller surface ``(R cos t, R sin t, u)`` in ``S0``.

The worm turns by ``phi1`` and the wheel by ``phi2 = i21 phi1``. A point ``p0`` of the roller
maps into the worm frame as ``r1 = Rz(phi1) (B(phi2) p0 + t(phi2))`` which is eq. (22).

Relative velocity convention: ``v = d r1 / d phi1`` at fixed roller point, i.e. the velocity of
the roller point relative to the worm, in ``S1``, for a worm speed of 1 rad/s. With the outward
roller normal ``n``, ``n . v = -Phi`` where ``Phi`` is the meshing function (16).

Flank A uses ``theta = atan2(u cos phi2, u sin phi2 - a i21)`` (closed form of eq. 19);
flank B is ``theta + pi``. A left-hand drive is the mirror image ``z1 -> -z1`` of the
right-hand one; its wheel turns the other way (``phi2 = -i21 phi1``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .arrays import ArrayLike, FloatArray, Floats
from .choices import Flank

FLANKS: tuple[Flank, Flank] = (Flank.A, Flank.B)


def turned_about_axis(points: ArrayLike, angle: Floats) -> FloatArray:
    """Points (..., 3) turned by ``angle`` (rad, broadcast against ``points[..., 0]``) about z."""
    points = np.asarray(points, dtype=float)
    c, s = np.cos(angle), np.sin(angle)
    x, y = points[..., 0], points[..., 1]
    return np.stack([c * x - s * y, s * x + c * y, points[..., 2]], axis=-1)


def _flank_offset(flank: str) -> float:
    if flank not in FLANKS:
        raise ValueError(f"flank must be 'A' or 'B', got {flank!r}")
    return 0.0 if flank == Flank.A else np.pi


@dataclass(frozen=True)
class Envelope:
    """The roller family and its envelope for one drive geometry.

    Attributes:
        a: Centre distance, mm.
        i21: Ratio Z1/Z2 (wheel turns per worm turn).
        R: Roller radius, mm.
        hand: +1 right hand (the paper's frames), -1 left hand (mirror ``z1 -> -z1``).
    """

    a: float
    i21: float
    R: float
    hand: int = 1

    # -- roller -> worm transformation -------------------------------------------------------
    def to_worm(self, p0: ArrayLike, phi1: Floats, phi2: Floats) -> FloatArray:
        """Map roller points ``p0`` (..., 3) in ``S0`` to the worm frame ``S1``.

        Args:
            p0: Points in the roller frame, mm, shape (..., 3).
            phi1: Worm angle, rad (broadcast against ``p0[..., 0]``).
            phi2: Wheel angle of this roller, rad (independent of ``phi1`` here).

        Returns:
            Points in ``S1``, shape (..., 3).
        """
        p0 = np.asarray(p0, dtype=float)
        x0, y0, z0 = p0[..., 0], p0[..., 1], p0[..., 2]
        c1, s1, c2, s2 = np.cos(phi1), np.sin(phi1), np.cos(phi2), np.sin(phi2)
        a = self.a
        xn = a - (a + x0) * c2 + y0 * s2
        zn = (a + x0) * s2 + y0 * c2
        return np.stack([xn * c1 - z0 * s1, xn * s1 + z0 * c1, self.hand * zn], axis=-1)

    def vector_to_worm(self, d0: ArrayLike, phi1: Floats, phi2: Floats) -> FloatArray:
        """Map direction vectors (..., 3) from ``S0`` to ``S1`` (no translation)."""
        d0 = np.asarray(d0, dtype=float)
        x0, y0, z0 = d0[..., 0], d0[..., 1], d0[..., 2]
        c1, s1, c2, s2 = np.cos(phi1), np.sin(phi1), np.cos(phi2), np.sin(phi2)
        xn = -x0 * c2 + y0 * s2
        zn = x0 * s2 + y0 * c2
        return np.stack([xn * c1 - z0 * s1, xn * s1 + z0 * c1, self.hand * zn], axis=-1)

    def relative_velocity(self, p0: ArrayLike, phi1: Floats, phi2: Floats) -> FloatArray:
        """Velocity of roller points relative to the worm, in ``S1``, worm at 1 rad/s (mm/s).

        This is ``d r1/d phi1`` with the roller point fixed and ``d phi2/d phi1 = i21``.
        """
        p0 = np.asarray(p0, dtype=float)
        x0, y0, z0 = p0[..., 0], p0[..., 1], p0[..., 2]
        c1, s1, c2, s2 = np.cos(phi1), np.sin(phi1), np.cos(phi2), np.sin(phi2)
        a, k = self.a, self.i21
        xn = a - (a + x0) * c2 + y0 * s2
        dxn = k * ((a + x0) * s2 + y0 * c2)
        dzn = k * ((a + x0) * c2 - y0 * s2)
        vx = -xn * s1 - z0 * c1 + dxn * c1
        vy = xn * c1 - z0 * s1 + dxn * s1
        return np.stack([vx, vy, self.hand * dzn], axis=-1)

    def wheel_angle(self, phi1: Floats, roller: Floats = 0, roller_count: int = 1) -> FloatArray:
        """Wheel angle of roller(s) ``roller`` at worm angle ``phi1``, right-hand model, rad.

        Roller ``j`` sits ``2 pi j / Z2`` ahead of roller 0 (``roller_count`` = Z2); the
        result broadcasts ``phi1`` against ``roller`` and is wrapped to (-pi, pi].
        """
        phi2 = (
            self.i21 * np.asarray(phi1, dtype=float) + 2 * np.pi * np.asarray(roller) / roller_count
        )
        return np.pi - np.mod(np.pi - phi2, 2 * np.pi)

    # -- meshing ------------------------------------------------------------------------------
    def meshing_function(self, u: Floats, theta: Floats, phi2: Floats) -> FloatArray:
        """Meshing function Phi of eq. (16) (mm/s at 1 rad/s)."""
        return (
            -u * np.cos(theta) * np.cos(phi2)
            + u * np.sin(theta) * np.sin(phi2)
            - self.a * self.i21 * np.sin(theta)
        )

    def theta(self, u: Floats, phi2: Floats, flank: str = Flank.A) -> FloatArray:
        """Contact angle on the roller, closed form of eq. (19), rad."""
        u = np.asarray(u, dtype=float)
        th = np.arctan2(u * np.cos(phi2), u * np.sin(phi2) - self.a * self.i21)
        return th + _flank_offset(flank)

    def roller_point(self, theta: Floats, u: Floats) -> FloatArray:
        """Roller surface point ``(R cos t, R sin t, u)`` in ``S0``."""
        theta, u = np.broadcast_arrays(np.asarray(theta, float), np.asarray(u, float))
        return np.stack([self.R * np.cos(theta), self.R * np.sin(theta), u], axis=-1)

    @staticmethod
    def roller_normal(theta: Floats) -> FloatArray:
        """Outward unit normal of the roller in ``S0``."""
        theta = np.asarray(theta, dtype=float)
        return np.stack([np.cos(theta), np.sin(theta), np.zeros_like(theta)], axis=-1)

    def contact_point(
        self, u: Floats, phi1: Floats, phi2: Floats, flank: str = Flank.A
    ) -> FloatArray:
        """Contact point in ``S1`` of the roller at wheel angle ``phi2``, worm angle ``phi1``.

        Angles in rad, the point in mm.
        """
        return self.to_worm(self.roller_point(self.theta(u, phi2, flank), u), phi1, phi2)

    # -- the worm flank as an explicit surface r1(u, phi1) ----------------------------------
    def flank_points(self, u: Floats, phi1: Floats, flank: str = Flank.A) -> FloatArray:
        """Worm flank points of eq. (22), shape broadcast(u, phi1) + (3,), mm.

        Args:
            u: Roller coordinate, mm.
            phi1: Worm angle, rad; the generating roller sits at ``phi2 = i21 phi1``.
            flank: ``"A"`` or ``"B"``.
        """
        phi2 = self.i21 * np.asarray(phi1, dtype=float)
        return self.contact_point(u, phi1, phi2, flank)

    def flank_normals(self, u: Floats, phi1: Floats, flank: str = Flank.A) -> FloatArray:
        """Unit normal of the flank: the roller's outward normal, pointing into worm material."""
        u, phi1 = np.broadcast_arrays(np.asarray(u, float), np.asarray(phi1, float))
        phi2 = self.i21 * phi1
        return self.vector_to_worm(self.roller_normal(self.theta(u, phi2, flank)), phi1, phi2)

    def theta_derivatives(self, u: Floats, phi2: Floats) -> tuple[FloatArray, FloatArray]:
        """Partial derivatives ``(d theta/d u, d theta/d phi2)`` of eq. (19), both flanks alike."""
        u = np.asarray(u, dtype=float)
        c2, s2 = np.cos(phi2), np.sin(phi2)
        k = self.a * self.i21
        x, y = u * s2 - k, u * c2
        d = x * x + y * y
        return -k * c2 / d, (-u * u + k * u * s2) / d

    def flank_derivatives(
        self, u: Floats, phi1: Floats, flank: str = Flank.A
    ) -> tuple[FloatArray, FloatArray]:
        """Tangent vectors ``(r_u, r_phi1)`` of the flank surface, analytic, shape (..., 3)."""
        u, phi1 = np.broadcast_arrays(np.asarray(u, float), np.asarray(phi1, float))
        phi2 = self.i21 * phi1
        th = self.theta(u, phi2, flank)
        th_u, th_p2 = self.theta_derivatives(u, phi2)
        r_th = self.vector_to_worm(
            np.stack([-self.R * np.sin(th), self.R * np.cos(th), np.zeros_like(th)], -1), phi1, phi2
        )
        e_u = self.vector_to_worm(np.broadcast_to([0.0, 0.0, 1.0], th.shape + (3,)), phi1, phi2)
        v = self.relative_velocity(self.roller_point(th, u), phi1, phi2)
        r_u = e_u + r_th * th_u[..., None]
        r_p = v + r_th * (self.i21 * th_p2)[..., None]
        return r_u, r_p

    def regularity(self, u: Floats, phi1: Floats, flank: str = Flank.A) -> FloatArray:
        """``|r_u x r_phi1|`` (mm^2/rad): zero on the first-kind limit line (undercut)."""
        r_u, r_p = self.flank_derivatives(u, phi1, flank)
        return np.linalg.norm(np.cross(r_u, r_p), axis=-1)

    def second_kind_function(self, u: Floats, phi2: Floats, flank: str = Flank.A) -> FloatArray:
        """``Phi_t / i21 = u sin(theta + phi2)`` on the contact line; 0 on the second-kind limit."""
        return u * np.sin(self.theta(u, phi2, flank) + phi2)
