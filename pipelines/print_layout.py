"""Parts on the 3D printer's build plate: each STL in its print orientation, in mm.

The build plate is the plane ``z = 0``, parts above it, centred on the z axis. Orientation
rules (a large flat face down, no overhang that needs support where it can be avoided):

* worm: standing on an end face, axis vertical (the worm frame S1 moved up by half the
  worm length); the threads then overhang by the flank angle only;
* wheel disk (with hub): lying on its front face, the flat face the rollers stand on, hub up
  (in the wheel frame S2 that face is already the lowest);
* roller and pin: standing on an end face (one of each; print ``roller_count`` of each).
"""

from __future__ import annotations

import numpy as np


def on_plate(vertices: np.ndarray) -> np.ndarray:
    """Vertices (n, 3) moved onto the plate (lowest point at ``z = 0``), centred on the z axis.

    Every part's print orientation is already its frame's (see the module docstring).
    """
    v = np.asarray(vertices, dtype=float)
    lo, hi = v.min(0), v.max(0)
    return v - np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]])
