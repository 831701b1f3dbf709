"""The turned blank the program starts from: tip cylinder, length, end chamfers, split neck, bore.

The same blank as the B-rep worm's before its grooves are cut (``cad/worm.py``): a cylinder of
the tip radius over each worm section, its ends chamfered by ``worm_chamfer`` (45 deg), the
sections of a split worm joined by the neck of
:func:`~rollerworm.geometry.groove.split_neck_radius` across the gap, and the plain bore. Bore
features (keyway, flats, set screw) are not part of it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..geometry.arrays import BoolArray
from ..geometry.choices import Layout
from ..geometry.design import Design
from ..geometry.groove import split_neck_radius


def in_blank(design: Design, points: ArrayLike) -> BoolArray:
    """Whether worm-frame points (..., 3) lie inside the turned blank (boundary included)."""
    p = np.asarray(points, dtype=float)
    rho = np.hypot(p[..., 0], p[..., 1])
    z = p[..., 2]
    c = design.params.worm_chamfer
    inside = np.zeros(rho.shape, dtype=bool)
    for z_range, _ in design.sections():
        to_end = np.minimum(z - z_range[0], z_range[1] - z)
        inside |= (
            (to_end >= 0) & (rho <= design.tip_radius) & (rho <= design.tip_radius - c + to_end)
        )
    if design.layout == Layout.SPLIT:
        neck = split_neck_radius(design)
        g = design.split_gap / 2
        inside |= (np.abs(z) <= g) & (rho <= neck)
    return inside & (rho >= design.params.worm_bore_diameter / 2)
