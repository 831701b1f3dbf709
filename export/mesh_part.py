"""A named part as a triangle mesh: what the 3MF and GLB writers take."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class MeshPart:
    """One named part as a triangle mesh, for the 3MF and GLB writers.

    Attributes:
        name: Part name as in STEP (``worm``, ``disk``, ``roller_01`` ..).
        kind: The part's kind (``worm``, ``disk``, ``roller``, ``pin``): one GLB material each.
        rgb: The kind's base colour, linear RGB in 0..1 (glTF's ``baseColorFactor``).
        vertices: (n, 3) vertex coordinates in the part's frame, mm.
        triangles: (m, 3) vertex indices, outward winding, closed.
        placement: 4x4 matrix from the part's frame to the file's frame (column vectors).
    """

    name: str
    kind: str
    rgb: tuple[float, float, float]
    vertices: np.ndarray
    triangles: np.ndarray
    placement: np.ndarray = field(default_factory=lambda: np.eye(4))
