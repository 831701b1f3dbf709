"""The triangulation of B-rep shapes: the fast path through OCCT's STL writer against the
exact node-by-node reading, and the fallback between them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rollerworm.cad import tessellation
from rollerworm.geometry.triangles import mesh_volume, open_edge_count


def _holed_cylinder():
    """A cylinder (r 10, h 30) with a spherical cavity (r 4) and a through hole (r 2) along
    x: curved faces, a reversed (inner) face, seam edges; and its volume, mm^3."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder, BRepPrimAPI_MakeSphere
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    body = BRepPrimAPI_MakeCylinder(10.0, 30.0).Shape()
    cavity = BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 22), 4.0).Shape()
    hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-20, 0, 8), gp_Dir(1, 0, 0)), 2.0, 40.0).Shape()
    shape = BRepAlgoAPI_Cut(BRepAlgoAPI_Cut(body, cavity).Shape(), hole).Shape()
    # the hole takes 2 sqrt(100 - y^2) of x over its cross-section; y = 2 sin(s) makes the
    # integrand smooth and periodic, where the trapezoidal rule converges spectrally
    s = np.linspace(-math.pi / 2, math.pi / 2, 4001)
    f = 2 * np.sqrt(100 - 4 * np.sin(s) ** 2) * 4 * np.cos(s) * 2 * np.cos(s)
    hole_volume = float(np.sum((f[1:] + f[:-1]) / 2) * (s[1] - s[0]))
    return shape, math.pi * 100 * 30 - 4 / 3 * math.pi * 4**3 - hole_volume


def _canonical(triangles: np.ndarray) -> np.ndarray:
    """(m, 3) vertex indices, each triangle started at its smallest index (the winding kept),
    rows sorted: equal for the same oriented triangles in any order."""
    t = np.asarray(triangles)
    start = np.argmin(t, axis=1)[:, None]
    rotated = np.take_along_axis(t, (start + np.arange(3)) % 3, axis=1)
    return rotated[np.lexsort(rotated.T[::-1])]


def test_fast_triangulation_is_the_exact_one_in_float32():
    shape, volume = _holed_cylinder()
    v, t = tessellation.tessellate(shape, 0.01, 0.2)
    ve, te = tessellation._exact_nodes(shape)  # the same BRepMesh triangulation, read exactly
    assert open_edge_count(t) == 0 and open_edge_count(te) == 0
    # one vertex per exact node, within float32 resolution of it (nearest by blocks of rows:
    # the whole (n, n, 3) difference would take 130 MB)
    nearest, gap = np.empty(len(ve), np.intp), np.empty(len(ve))
    for k in range(0, len(ve), 256):
        d = np.linalg.norm(ve[k : k + 256, None, :] - v[None, :, :], axis=2)
        nearest[k : k + 256], gap[k : k + 256] = d.argmin(1), d.min(1)
    assert len(v) == len(ve) and len(np.unique(nearest)) == len(v)
    assert gap.max() <= 2 * np.spacing(np.float32(30.0)) < 1e-5
    # the same triangles with the same winding
    assert np.array_equal(_canonical(t), _canonical(nearest[te]))
    assert mesh_volume(v, t) == pytest.approx(mesh_volume(ve, te), rel=1e-6)
    # and the solid's volume within deflection x area (area < 3,000 mm^2)
    assert abs(mesh_volume(v, t) - volume) <= 0.01 * 3000


def test_open_weld_falls_back_to_the_exact_nodes(monkeypatch):
    shape, _ = _holed_cylinder()
    tessellation.tessellate(shape, 0.02, 0.3)
    exact = tessellation._exact_nodes(shape)
    calls = []
    real = tessellation._stl_corners

    def open_corners(s):  # as if two float32-coincident nodes had welded: one triangle lost
        calls.append(1)
        return real(s)[1:]

    monkeypatch.setattr(tessellation, "_stl_corners", open_corners)
    v, t = tessellation.tessellate(shape, 0.02, 0.3)
    assert calls and np.array_equal(v, exact[0]) and np.array_equal(t, exact[1])
    monkeypatch.setattr(tessellation, "_stl_corners", lambda s: None)  # writer wrote nothing
    v, t = tessellation.tessellate(shape, 0.02, 0.3)
    assert np.array_equal(v, exact[0]) and np.array_equal(t, exact[1])


def test_triangles_lie_within_the_deflection_of_the_analytic_faces():
    """Every node on a face of the holed cylinder and every triangle's centroid and edge
    midpoint (where a chord sags most) within the linear deflection of it, measured against
    the closed-form faces rather than OCCT's projection."""
    shape, _ = _holed_cylinder()
    deflection = 0.01
    v, t = tessellation.tessellate(shape, deflection, 0.5)  # loose angle: the deflection rules

    def off(p):
        x, y, z = p.T
        return np.min(
            [
                np.abs(np.hypot(x, y) - 10) + np.clip(-z, 0, None) + np.clip(z - 30, 0, None),
                np.abs(np.abs(z - 15) - 15) + np.clip(np.hypot(x, y) - 10, 0, None),
                np.abs(np.linalg.norm(p - [0, 0, 22], axis=1) - 4),
                np.abs(np.hypot(y, z - 8) - 2),
            ],
            axis=0,
        )

    assert off(v).max() < 1e-5  # float32 nodes on the faces
    corners = v[t]
    midpoints = (corners + np.roll(corners, 1, axis=1)) / 2
    sag = off(np.concatenate([corners.mean(1), midpoints.reshape(-1, 3)]))
    assert sag.max() <= deflection * 1.001
    assert sag.max() > deflection / 4  # the mesh is not finer than asked (it was refined to it)
