"""Array functions on triangle meshes: volume, watertightness, the float32 corners of an STL.

A mesh is ``vertices`` (n, 3) float in mm and ``triangles`` (m, 3) int vertex indices, wound
outwards. "Mesh" in this project always means triangles; gear meshing is
:mod:`rollerworm.geometry.meshing`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Ints = NDArray[np.int64]


def unique_rows(rows: np.ndarray) -> tuple[np.ndarray, Ints, Ints]:
    """Distinct rows of a 2-D array in lexicographic order, as ``np.unique(rows, axis=0)``.

    Same values, order, inverse and first indices as ``np.unique(rows, axis=0,
    return_index=True, return_inverse=True)``, by one ``np.lexsort`` instead of a sort of
    structured rows (4-5x faster on the 10^5-row meshes of a build).

    Args:
        rows: (n, c) array.

    Returns:
        (unique (k, c), inverse (n,) int: ``unique[inverse] == rows``, first (k,) int: the
        smallest index of each unique row in ``rows``).
    """
    a = np.asarray(rows)
    if len(a) == 0:
        return a.copy(), np.zeros(0, np.int64), np.zeros(0, np.int64)
    order = np.lexsort(a.T[::-1])  # stable: equal rows keep their input order
    s = a[order]
    new = np.ones(len(a), bool)
    new[1:] = (s[1:] != s[:-1]).any(axis=1)
    inverse = np.empty(len(a), np.int64)
    inverse[order] = np.cumsum(new) - 1
    return s[new], inverse, order[new]


def drop_cancelling_pairs(triangles: np.ndarray) -> np.ndarray:
    """Remove pairs of triangles on the same three vertices with opposite winding.

    At a sharp wedge edge (the groove leaving the end face at ~11 deg) BRepMesh can give both
    faces the same ear between three consecutive edge nodes: a zero-volume pocket whose chord
    is then an edge of four triangles, so the mesh is not watertight. Dropping the pair moves
    no vertex and leaves the enclosed volume unchanged.

    Args:
        triangles: (m, 3) vertex indices.

    Returns:
        The triangles without such pairs.
    """
    t = np.asarray(triangles)
    if len(t) == 0:
        return t
    start = np.argmin(t, axis=1)[:, None]
    rotated = np.take_along_axis(t, (start + np.arange(3)) % 3, axis=1)  # smallest index first
    _, group, _ = unique_rows(np.sort(t, axis=1))
    count = np.bincount(group)
    reversed_ = np.bincount(group, weights=rotated[:, 1] > rotated[:, 2], minlength=len(count))
    return t[~((count == 2) & (reversed_ == 1))[group]]


def mesh_volume(vertices: np.ndarray, triangles: np.ndarray) -> float:
    """Signed volume of a closed triangle mesh (divergence theorem), mm^3."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def _separated_float32(
    vertices: np.ndarray,
) -> tuple[NDArray[np.float32], NDArray[np.float32], Ints]:
    """float32 vertices, coincident ones moved apart: (points (n, 3), unique (n, 3), inverse (n,)),
    ``unique`` the points in lexicographic order and ``unique[inverse] == points``."""
    points = np.asarray(vertices).astype(np.float32)
    for _ in range(64):  # each pass separates one member of every coincident group
        unique, inverse, first = unique_rows(points)
        repeated = first[inverse] != np.arange(len(points))
        if not repeated.any():
            return points, unique, inverse
        points[repeated, 0] = np.nextafter(points[repeated, 0], np.float32(np.inf))
    raise ValueError("float32 vertices still coincide after 64 separating passes")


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
    return _separated_float32(vertices)[0][np.asarray(triangles)]


def float32_welded(vertices: np.ndarray, triangles: np.ndarray) -> tuple[NDArray[np.float32], Ints]:
    """The mesh as an STL reader reads back its :func:`float32_triangles` file, welded.

    The triangles equal those of ``welded(float32_triangles(vertices, triangles))``, found on
    the n points instead of the 3m corners (the corners are the points, every point distinct);
    vertices no triangle uses are kept.

    Returns:
        (vertices (n, 3) float32 in lexicographic order, triangles (m, 3) int).
    """
    _, unique, inverse = _separated_float32(vertices)
    return unique, inverse[np.asarray(triangles)]


def welded(corners: np.ndarray) -> tuple[np.ndarray, Ints]:
    """Vertices and triangles of (m, 3, 3) corners joined by equal coordinates (an STL reader)."""
    vertices, inverse, _ = unique_rows(corners.reshape(-1, 3))
    return vertices, inverse.reshape(-1, 3)


def open_edge_count(triangles: np.ndarray) -> int:
    """Directed edges of a triangle mesh that do not have exactly one oppositely directed twin.

    Zero means the mesh is closed and consistently oriented (watertight: every edge is shared
    by exactly two triangles, traversed once each way).

    Args:
        triangles: (m, 3) vertex indices.
    """
    t = np.asarray(triangles, dtype=np.int64)
    if len(t) == 0:
        return 0
    edges = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    n = int(t.max()) + 1
    keys, counts = np.unique(edges[:, 0] * n + edges[:, 1], return_counts=True)
    single = keys[counts == 1]  # sorted
    if len(single) == 0:
        return int((counts != 1).sum() + len(edges))
    reverse = edges[:, 1] * n + edges[:, 0]
    twin = single[np.minimum(np.searchsorted(single, reverse), len(single) - 1)] == reverse
    return int((counts != 1).sum() + (~twin).sum())
