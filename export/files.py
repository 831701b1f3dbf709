"""Atomic file writers: each file is written under a temporary name in its folder, then
moved into place with ``os.replace``, so an interrupted build never leaves a file that looks
finished.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import numpy as np

from ..geometry.errors import DesignError
from .atomic import atomic_path


def ensure_writable_dir(path: str | Path) -> Path:
    """Create ``path`` if needed and check a file can be created in it.

    Raises:
        DesignError: (parameter ``--out``) the folder cannot be created or written.
    """
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path, prefix=".probe-"):
            pass
    except OSError as exc:
        raise DesignError(f"--out {str(path)!r} is not a writable folder: {exc.strerror or exc}",
                          "--out") from None
    return path


def write_json(target: Path, data: dict) -> None:
    """Write ``data`` as indented JSON."""
    with atomic_path(target) as tmp:
        tmp.write_text(json.dumps(data, indent=2, default=float) + "\n", encoding="utf-8")


def float32_triangles(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Triangle corners as a binary STL stores them (float32), with every vertex kept distinct.

    An STL reader welds corners by their coordinates. Two mesh vertices closer than float32
    resolution (~4e-7 mm at 5 mm, ~4e-6 mm at 50 mm) would round to one point; where they are
    not joined by an edge (two sides of a sliver face) that welds two sheets along an edge and
    the file is no longer watertight. Each such vertex is moved by one float32 step instead, so
    the file has exactly the mesh's topology.

    Args:
        vertices: (n, 3) vertex coordinates, mm.
        triangles: (m, 3) vertex indices.

    Returns:
        (m, 3, 3) float32 corners.
    """
    points = np.asarray(vertices).astype(np.float32)
    for _ in range(64):  # each pass separates one member of every coincident group
        _, first, inverse = np.unique(points, axis=0, return_index=True, return_inverse=True)
        repeated = first[inverse.reshape(-1)] != np.arange(len(points))
        if not repeated.any():
            break
        points[repeated, 0] = np.nextafter(points[repeated, 0], np.float32(np.inf))
    return points[np.asarray(triangles)]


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


def write_step_shape(target: Path, shape, name: str) -> None:
    """Write one shape to STEP (AP214) with its product name."""
    import cadquery as cq

    assy = cq.Assembly(name=f"{name}_part")
    assy.add(cq.Shape.cast(shape), name=name)
    write_assembly(target, assy)


def write_assembly(target: Path, assembly) -> None:
    """Write a cadquery assembly; the format follows the suffix (.step, .glb)."""
    with atomic_path(target) as tmp:
        kind = {".step": "STEP", ".glb": "GLTF", ".gltf": "GLTF"}[target.suffix.lower()]
        assembly.export(str(tmp), exportType=kind)


def write_3mf(target: Path, shape, tolerance: float) -> None:
    """Write a shape to 3MF with the given linear tessellation tolerance (mm)."""
    import cadquery as cq

    with atomic_path(target) as tmp:
        cq.exporters.export(cq.Shape.cast(shape), str(tmp), tolerance=tolerance,
                            angularTolerance=0.2)


def write_png(target: Path, figure) -> None:
    """Save a matplotlib figure as PNG."""
    with atomic_path(target) as tmp:
        figure.savefig(tmp, dpi=110)
