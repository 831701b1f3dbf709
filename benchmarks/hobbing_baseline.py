"""Virtual hobbing: a reference worm mesh made by cutting a blank with the roller at N positions.

Benchmark code, not product code: the approach other worm tools take, set beside rollerworm's
B-rep worm (:mod:`rollerworm.cad.worm`): how long it takes and how close it comes to eq. (22).

The blank is a manifold3d cylinder of the tip radius and the worm length. The cutter is the
roller body (radius ``R``) from the root radius (``u = root_radius``, so the swept free end
leaves the root clearance of the design) to ``u_max``; its polygon is CIRCUMSCRIBED
(vertex radius ``R / cos(pi/n)``) so it contains the true cylinder and the hobbed groove is
never narrower than the true envelope. Cutter positions: ``n_positions`` worm angles per start
evenly over the wheel angles that reach the worm, ``phi2 = i21 phi1``.

Split layout: section A (``z1 < -gap/2``) is hobbed at the nominal phase and again with the
wheel turned by ``-flank_relief / (a - R)`` so flank B is relieved; section B likewise with the
opposite turn relieving flank A; a core cylinder of the root radius joins them.

Run ``python benchmarks/hobbing_baseline.py [config]`` for wall time and flank deviation.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import manifold3d as m3d
import numpy as np
import trimesh

from rollerworm.geometry.design import Design
from rollerworm.geometry.envelope import FLANKS
from rollerworm.geometry.meshing import active_mask, reach_angle
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

SAMPLE = Path(__file__).resolve().parents[1] / "samples" / "paper-a75-z20.toml"


def _segments(radius: float, tol: float) -> int:
    return max(8, math.ceil(math.pi / math.acos(1.0 - tol / radius)))


def _affine(design: Design, phi1: float, phi2: float) -> np.ndarray:
    """3x4 affine matrix roller frame S0 -> worm frame S1."""
    env = design.envelope
    pts = env.to_worm(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]), phi1, phi2)
    return np.column_stack([pts[1] - pts[0], pts[2] - pts[0], pts[3] - pts[0], pts[0]])


def _cutter_list(
    design: Design, n_positions: int, segments: int, phase: float, z_range: tuple | None = None
) -> list:
    """The placed cutter solids; with ``z_range``, only those whose box meets that z slab."""
    reach = reach_angle(design)
    # polygon vertices at R / cos(pi/n): the polygon contains the true cylinder
    radius = design.R / math.cos(math.pi / segments)
    u0 = design.root_radius
    body = m3d.Manifold.cylinder(design.u_max - u0, radius, radius, segments).translate((0, 0, u0))
    phi1 = np.linspace(-reach, reach, n_positions) / design.i21
    parts = []
    for k in range(design.z1):
        shift = 2 * math.pi * k / design.z1
        for p in phi1:
            mat = _affine(design, p + shift, design.i21 * p + phase)
            part = body.transform(mat)
            if z_range is not None:
                box = part.bounding_box()
                if box[5] < z_range[0] or box[2] > z_range[1]:
                    continue  # cannot touch the slab: leaves the cut unchanged
            parts.append(part)
    return parts


def _cutters(design: Design, n_positions: int, segments: int, phase: float) -> m3d.Manifold:
    return m3d.Manifold.batch_boolean(
        _cutter_list(design, n_positions, segments, phase), m3d.OpType.Add
    )


def hobbed_worm(
    design: Design, n_positions: int = 1440, segments: int = 128, tolerance: float = 0.002
) -> m3d.Manifold:
    """Worm of ``design`` cut from the blank by the roller at ``n_positions`` positions.

    Args:
        design: Resolved drive.
        n_positions: Cutter positions per worm start over the reach of the wheel.
        segments: Polygon segments of the cutter roller.
        tolerance: Chordal tolerance of the blank cylinder, mm.

    Returns:
        The worm solid (worm frame S1, axis z), a manifold3d ``Manifold``.
    """
    L, tip = design.worm_length, design.tip_radius
    blank = m3d.Manifold.cylinder(L, tip, tip, _segments(tip, tolerance), center=True)
    if design.layout == "single":
        return blank - _cutters(design, n_positions, segments, 0.0)
    eps = design.params.flank_relief / (design.a - design.R)
    g = design.split_gap / 2
    half = L / 2 - g
    core_r = design.root_radius
    # the core needs no cut: the cutter occupies y_n >= root radius (its end face is the plane
    # u = y_n = root radius, tangent to the core), so it meets the core polygon only on its
    # boundary
    core = m3d.Manifold.cylinder(L, core_r, core_r, _segments(core_r, tolerance), center=True)
    sections = []
    for sign, relieve in ((-1, -eps), (1, eps)):
        z0 = g if sign > 0 else -L / 2
        sec = m3d.Manifold.cylinder(half, tip, tip, _segments(tip, tolerance))
        sec = sec.translate((0, 0, z0))
        # each section is cut only by the cutters reaching its z range (the others miss it)
        cut = m3d.Manifold.batch_boolean(
            _cutter_list(design, n_positions, segments, 0.0, (z0, z0 + half))
            + _cutter_list(design, n_positions, segments, relieve, (z0, z0 + half)),
            m3d.OpType.Add,
        )
        sections.append(sec - cut)
    return m3d.Manifold.batch_boolean(sections + [core], m3d.OpType.Add)


def to_trimesh(worm: m3d.Manifold) -> trimesh.Trimesh:
    """manifold3d solid -> trimesh (no processing)."""
    mesh = worm.to_mesh()
    return trimesh.Trimesh(
        np.asarray(mesh.vert_properties)[:, :3], np.asarray(mesh.tri_verts), process=False
    )


def flank_deviation(
    design: Design, mesh: trimesh.Trimesh, n_u: int = 25, n_phi: int = 400, k: int = 16
) -> dict:
    """Signed distance of analytic flank points (eq. 22, working zone) to the mesh surface.

    The sign is positive where the mesh lies deeper in the worm material than the analytic
    flank (groove wider), negative where it protrudes. Candidate triangles are the ``k``
    nearest by centroid (scipy KD-tree), closest points by ``trimesh.triangles.closest_point``.

    Returns:
        Flank -> {"max_abs", "min", "max"} in mm.
    """
    from scipy.spatial import cKDTree

    env = design.envelope
    tree = cKDTree(mesh.triangles_center)
    reach = reach_angle(design)
    u = np.linspace(design.u_min, design.u_max, n_u)
    phi1 = np.linspace(-reach, reach, n_phi) / design.i21
    uu, pp = np.meshgrid(u, phi1)
    out = {}
    for flank in FLANKS:
        pts = env.flank_points(uu, pp, flank)
        nrm = env.flank_normals(uu, pp, flank)
        mask = active_mask(design, pts, flank, uu)
        pts, nrm = pts[mask], nrm[mask]
        _, idx = tree.query(pts, k=k)
        tris = mesh.triangles[idx.ravel()]
        cp = trimesh.triangles.closest_point(tris, np.repeat(pts, k, axis=0)).reshape(-1, k, 3)
        d = np.linalg.norm(cp - pts[:, None], axis=-1)
        best = cp[np.arange(len(pts)), d.argmin(1)]
        signed = np.einsum("ij,ij->i", best - pts, nrm)
        out[flank] = {
            "max_abs": float(np.abs(signed).max()),
            "min": float(signed.min()),
            "max": float(signed.max()),
        }
    return out


def main(argv: list[str] | None = None) -> int:
    """Print wall time, size and flank deviation for N = 90, 360, 1440 and for rollerworm."""
    argv = sys.argv[1:] if argv is None else argv
    design = resolve(load_params(argv[0] if argv else SAMPLE))
    print(f"{'method':>16s} {'time s':>8s} {'triangles':>10s} {'max |dev| um':>13s}")
    for n in (90, 360, 1440):
        t0 = time.perf_counter()
        worm = hobbed_worm(design, n)
        mesh = to_trimesh(worm)
        dt = time.perf_counter() - t0
        dev = flank_deviation(design, mesh)
        worst = max(v["max_abs"] for v in dev.values())
        print(
            f"{'hobbing N=' + str(n):>16s} {dt:8.2f} {len(mesh.faces):10d} {worst * 1e3:13.2f}  "
            + "  ".join(
                f"flank {f} [{v['min'] * 1e3:+.2f}, {v['max'] * 1e3:+.2f}] um"
                for f, v in dev.items()
            )
        )
    from rollerworm.cad import audit
    from rollerworm.cad.worm import build_worm

    t0 = time.perf_counter()
    shape = build_worm(design).shape
    dt = time.perf_counter() - t0
    # the B-rep is exact to its faces: distance of 2000 random analytic points per flank
    worst = audit.max_flank_deviation(design, shape, 2000, seed=0)
    print(
        f"{'rollerworm B-rep':>16s} {dt:8.2f} {'-':>10s} {worst * 1e3:13.4f}  "
        "(faces, not a mesh; its STL error is the --stl-tolerance chosen)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
