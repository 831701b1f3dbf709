"""Random analytic points on the working flanks, the reference for every flank-deviation measure."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .arrays import BoolArray, FloatArray
from .design import Design
from .envelope import FLANKS, turned_about_axis
from .meshing import active_mask, reach_angle


def _in_chamfer(design: Design, points: FloatArray, flank: str) -> BoolArray:
    """Points cut away by the end chamfer of the section that carries ``flank``."""
    z_lo, z_hi = design.flank_z_range(flank)
    to_end = np.minimum(points[..., 2] - z_lo, z_hi - points[..., 2])
    rho = np.hypot(points[..., 0], points[..., 1])
    return rho > design.tip_radius - (design.params.worm_chamfer - to_end)


def random_flank_points(
    design: Design, n: int, seed: int = 0
) -> tuple[FloatArray, NDArray[np.str_]]:
    """Random analytic flank points in the working zone of each working flank, as built.

    The flank is eq. (22) moved into the worm by :meth:`Design.flank_offset` (the print
    clearance; 0 for a machined worm). Points are drawn uniformly in (u, phi1) over the roller
    working length and the wheel angles that reach the worm, kept where
    :func:`~rollerworm.geometry.meshing.active_mask` holds and outside the end chamfers, and
    spread over the worm starts. Returns (points (k, 3), flank labels (k,)).
    """
    rng = np.random.default_rng(seed)
    env = design.envelope
    reach = reach_angle(design)
    pts: list[FloatArray] = []
    labels: list[str] = []
    for flank in FLANKS:
        got = 0
        while got < n:
            u = rng.uniform(design.u_min, design.u_max, 4 * n)
            phi1 = rng.uniform(-reach, reach, 4 * n) / env.i21
            p = env.flank_points(u, phi1, flank)
            if design.flank_offset(flank):  # the working flank as built (print clearance)
                p = p + design.flank_offset(flank) * env.flank_normals(u, phi1, flank)
            keep = active_mask(design, p, flank, u) & ~_in_chamfer(design, p, flank)
            p = p[keep][: n - got]
            p = turned_about_axis(p, 2 * np.pi * rng.integers(0, design.z1, len(p)) / design.z1)
            pts.append(p)
            labels += [flank] * len(p)
            got += len(p)
    return np.concatenate(pts), np.array(labels)
