"""Working zone of the flanks and the rollers in mesh.

A flank point ``r1(u, phi1)`` takes part in the mesh when ``u`` lies on the physical roller
(``u_min <= u <= u_max``), the point lies inside the worm blank (radius up to the tip radius;
above the root holds automatically since the radius is at least ``u``) and inside the axial
extent of the worm section that carries that flank. A roller is in mesh when its contact line
on either flank has such a part of positive length.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .arrays import BoolArray, FloatArray, Floats
from .design import Design
from .envelope import FLANKS, Envelope


def reach_angle(design: Design) -> float:
    """Largest |phi2| (rad) at which the roller's near side still reaches the tip circle."""
    c = 1.0 - (design.tip_radius + design.R) / design.a
    return math.acos(max(-1.0, c))


def active_mask(
    design: Design, points: FloatArray, flank: str, u: Floats | None = None
) -> BoolArray:
    """Boolean mask of contact points (..., 3) in the working zone of ``flank``.

    Args:
        design: The drive.
        points: Contact points in the worm frame, mm.
        flank: ``"A"`` or ``"B"``.
        u: Roller coordinates of the points; checked against the roller length when given.
    """
    rho = np.hypot(points[..., 0], points[..., 1])
    z_lo, z_hi = design.flank_z_range(flank)
    mask = (rho <= design.tip_radius) & (points[..., 2] >= z_lo) & (points[..., 2] <= z_hi)
    if u is not None:
        mask &= (u >= design.u_min) & (u <= design.u_max)
    return mask


@dataclass(frozen=True)
class WorkingZone:
    """Flank samples over the wheel angles that can reach the worm.

    Attributes:
        phi2: Wheel angles of the generating roller, rad, shape (m,).
        u: Roller coordinates, mm, shape (n,), spanning the roller working length.
        points: Flank -> points (m, n, 3) in the worm frame.
        active: Flank -> mask (m, n) of points in the working zone.
    """

    phi2: FloatArray
    u: FloatArray
    points: dict[str, FloatArray]
    active: dict[str, BoolArray]

    @property
    def phi2_min(self) -> float:
        """Smallest wheel angle with any active contact, rad."""
        cols = np.any(np.stack([m.any(1) for m in self.active.values()]), axis=0)
        return float(self.phi2[cols].min()) if cols.any() else 0.0

    @property
    def phi2_max(self) -> float:
        """Largest wheel angle with any active contact, rad."""
        cols = np.any(np.stack([m.any(1) for m in self.active.values()]), axis=0)
        return float(self.phi2[cols].max()) if cols.any() else 0.0


def working_zone(design: Design, n_phi2: int = 721, n_u: int = 121) -> WorkingZone:
    """Sample both flanks over ``|phi2| <= reach`` and the roller working length."""
    reach = reach_angle(design)
    phi2 = np.linspace(-reach, reach, n_phi2)
    u = np.linspace(design.u_min, design.u_max, n_u)
    env = design.envelope
    uu, pp = np.meshgrid(u, phi2)
    points: dict[str, FloatArray] = {}
    active: dict[str, BoolArray] = {}
    for flank in FLANKS:
        pts = env.flank_points(uu, pp / env.i21, flank)
        points[flank] = pts
        active[flank] = active_mask(design, pts, flank)
    return WorkingZone(phi2, u, points, active)


@dataclass(frozen=True)
class MeshCount:
    """Rollers in mesh sampled over one wheel pitch.

    Attributes:
        phi1: Worm angles sampled, rad.
        count: Rollers in mesh (either flank) at each worm angle.
        by_flank: Flank -> {"min", "max"} rollers touching that flank.
    """

    phi1: FloatArray
    count: np.ndarray
    by_flank: dict[str, dict[str, int]]

    @property
    def min(self) -> int:
        return int(self.count.min())

    @property
    def max(self) -> int:
        return int(self.count.max())


def contact_lines(design: Design, phi1: Floats, n_u: int = 200) -> dict[str, Any]:
    """Contact lines of every roller at worm angle(s) ``phi1``.

    Args:
        design: The drive.
        phi1: Worm angle(s), rad, shape (k,) or scalar.
        n_u: Samples along the roller working length.

    Returns:
        dict with ``u`` (n_u,), ``phi2`` (k, Z2) wheel angle of each roller (right-hand
        model), and per flank ``points`` (k, Z2, n_u, 3), ``theta`` (k, Z2, n_u) and
        ``active`` (k, Z2, n_u).
    """
    env = design.envelope
    phi1 = np.atleast_1d(np.asarray(phi1, dtype=float))
    rollers = np.arange(design.z2)
    phi2 = env.wheel_angle(phi1[:, None], rollers[None, :], design.z2)
    u = np.linspace(design.u_min, design.u_max, n_u)
    out: dict[str, Any] = {"u": u, "phi2": phi2}
    for flank in FLANKS:
        th, pts = _line(env, u, phi1[:, None, None], phi2[..., None], flank)
        out[flank] = {"points": pts, "theta": th, "active": active_mask(design, pts, flank)}
    return out


def _line(
    env: Envelope, u: FloatArray, phi1: Floats, phi2: Floats, flank: str
) -> tuple[FloatArray, FloatArray]:
    """Contact angles and worm-frame points of contact lines.

    ``u`` (n,) against ``phi2`` (..., 1).
    """
    th = env.theta(u, phi2, flank)
    return th, env.to_worm(env.roller_point(th, np.broadcast_to(u, th.shape)), phi1, phi2)


def rollers_in_mesh(design: Design, phi1: Floats, n_u: int = 200) -> BoolArray:
    """Boolean (k, Z2, 2): roller j touches flank A / B at worm angle ``phi1[k]``.

    A roller counts on a flank when at least two neighbouring samples of its contact line
    are in the working zone (a contact line of positive length). Only rollers within the
    reach angle are sampled: beyond it no roller point comes inside the tip cylinder.
    """
    env = design.envelope
    phi1 = np.atleast_1d(np.asarray(phi1, dtype=float))
    phi2 = env.wheel_angle(phi1[:, None], np.arange(design.z2)[None, :], design.z2)
    near = np.abs(phi2) <= reach_angle(design) + 1e-9
    k, j = np.nonzero(near)
    u = np.linspace(design.u_min, design.u_max, n_u)
    flags = np.zeros(phi2.shape + (len(FLANKS),), dtype=bool)
    for f, flank in enumerate(FLANKS):
        _, pts = _line(env, u, phi1[k][:, None], phi2[k, j][:, None], flank)
        act = active_mask(design, pts, flank)
        flags[k, j, f] = np.any(act[:, 1:] & act[:, :-1], axis=-1)
    return flags


@functools.lru_cache(maxsize=16)
def rollers_in_mesh_over_pitch(design: Design, samples: int = 360) -> MeshCount:
    """Count rollers in mesh over one wheel pitch (worm angle 0 .. 2 pi / Z1).

    Cached per design: the rules and the summary ask for the same count.
    """
    phi1 = np.linspace(0.0, 2 * np.pi / design.z1, samples, endpoint=False)
    flags = rollers_in_mesh(design, phi1)
    count = flags.any(-1).sum(-1)
    by_flank: dict[str, dict[str, int]] = {
        f: {"min": int(flags[..., i].sum(-1).min()), "max": int(flags[..., i].sum(-1).max())}
        for i, f in enumerate(FLANKS)
    }
    phi1.flags.writeable = count.flags.writeable = False  # shared by the cache
    return MeshCount(phi1, count, by_flank)
