"""Binary STL of a triangle mesh, written atomically."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..geometry.triangles import float32_triangles
from .atomic import atomic_path


def write_stl(target: Path, vertices: np.ndarray, triangles: np.ndarray) -> None:
    """Write a binary STL of a triangle mesh (mm) that stays watertight in float32."""
    tri = float32_triangles(vertices, triangles)
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-30)
    rec = np.zeros(len(tri), dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    rec["n"], rec["v"] = normal, tri
    with atomic_path(target) as tmp, open(tmp, "wb") as fh:
        fh.write(b"rollerworm binary STL".ljust(80, b" "))
        fh.write(np.uint32(len(tri)).tobytes())
        fh.write(rec.tobytes())
