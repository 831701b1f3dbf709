"""Measurements of B-rep quality: validity, self-intersection, tessellation, flank deviation.

These are used by ``report.json`` and by the tests; none of them trusts the construction:
deviations are measured against the analytic flank of eq. (22) at random points.
"""

from __future__ import annotations

import numpy as np
from OCP.Bnd import Bnd_Box
from OCP.BOPAlgo import BOPAlgo_CheckerSI
from OCP.BRep import BRep_Tool
from OCP.BRepBndLib import BRepBndLib
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
from OCP.BRepClass import BRepClass_FaceClassifier
from OCP.BRepExtrema import BRepExtrema_DistShapeShape
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.gp import gp_Pnt, gp_Pnt2d
from OCP.TopAbs import TopAbs_FACE, TopAbs_IN, TopAbs_ON, TopAbs_REVERSED
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS
from OCP.TopTools import TopTools_ListOfShape

from ..geometry.design import Design
from ..geometry.envelope import FLANKS, turned_about_axis
from ..geometry.mesh import active_mask
from .surfaces import subshapes


def is_valid(shape) -> bool:
    """BRepCheck_Analyzer verdict."""
    return bool(BRepCheck_Analyzer(shape).IsValid())


def self_intersects(shape) -> bool:
    """True when BOPAlgo_CheckerSI finds a self-interference in ``shape``."""
    args = TopTools_ListOfShape()
    args.Append(shape)
    checker = BOPAlgo_CheckerSI()
    checker.SetArguments(args)
    checker.SetRunParallel(True)
    checker.Perform()
    return bool(checker.HasErrors())


# rad. Coarser lets BRepMesh miss the linear deflection: at 0.5 a triangle of the sample worm
# meshed at 0.005 mm lay 0.0106 mm off the B-rep; at 0.1 a large worm meshes 7x slower
ANGULAR_DEFLECTION = 0.2


def tessellate(shape, tolerance: float = 0.01, angular: float = ANGULAR_DEFLECTION):
    """Triangulate a shape; vertices welded where faces share edge nodes.

    Args:
        shape: Any shape with faces.
        tolerance: Linear deflection, mm.
        angular: Angular deflection, rad.

    Returns:
        (vertices (n, 3) float, triangles (m, 3) int) with outward winding.
    """
    BRepMesh_IncrementalMesh(shape, tolerance, False, angular, True)
    verts, tris, offset = [], [], 0
    for f in subshapes(shape, TopAbs_FACE):
        face = TopoDS.Face_s(f)
        loc = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(face, loc)
        if tri is None:
            continue
        trsf = loc.Transformation()
        nodes = np.array([tri.Node(i).Transformed(trsf).Coord() for i in range(1, tri.NbNodes() + 1)])
        t = np.array([tri.Triangle(i).Get() for i in range(1, tri.NbTriangles() + 1)]) - 1
        if face.Orientation() == TopAbs_REVERSED:
            t = t[:, ::-1]
        verts.append(nodes)
        tris.append(t + offset)
        offset += len(nodes)
    v = np.concatenate(verts)
    # edge nodes are shared exactly between neighbouring faces: weld identical coordinates
    uniq, inverse = np.unique(np.round(v, 9), axis=0, return_inverse=True)
    t = inverse.reshape(-1)[np.concatenate(tris)]
    t = t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]
    return uniq, drop_cancelling_pairs(t)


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
    _, group, count = np.unique(np.sort(t, axis=1), axis=0, return_inverse=True,
                                return_counts=True)
    group = group.reshape(-1)
    reversed_ = np.bincount(group, weights=rotated[:, 1] > rotated[:, 2], minlength=len(count))
    return t[~((count == 2) & (reversed_ == 1))[group]]


def mesh_volume(vertices: np.ndarray, triangles: np.ndarray) -> float:
    """Signed volume of a closed triangle mesh (divergence theorem), mm^3."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def _in_chamfer(design: Design, points, flank: str):
    """Points cut away by the end chamfer of the section that carries ``flank``."""
    z_lo, z_hi = design.flank_z_range(flank)
    to_end = np.minimum(points[..., 2] - z_lo, z_hi - points[..., 2])
    rho = np.hypot(points[..., 0], points[..., 1])
    return rho > design.tip_radius - (design.params.worm_chamfer - to_end)


def random_flank_points(design: Design, n: int, seed: int = 0):
    """Random analytic flank points in the working zone of each exact flank.

    Points are drawn uniformly in (u, phi1) over the roller working length and the wheel
    angles that reach the worm, kept where :func:`~rollerworm.geometry.mesh.active_mask`
    holds and outside the end chamfers, and spread over the worm starts. Returns (points (k, 3), flank labels (k,)).
    """
    rng = np.random.default_rng(seed)
    env = design.envelope
    from ..geometry.mesh import reach_angle

    reach = reach_angle(design)
    pts, labels = [], []
    for flank in FLANKS:
        got = 0
        while got < n:
            u = rng.uniform(design.u_min, design.u_max, 4 * n)
            phi1 = rng.uniform(-reach, reach, 4 * n) / env.i21
            p = env.flank_points(u, phi1, flank)
            keep = active_mask(design, p, flank, u) & ~_in_chamfer(design, p, flank)
            p = p[keep][: n - got]
            p = turned_about_axis(p, 2 * np.pi * rng.integers(0, design.z1, len(p)) / design.z1)
            pts.append(p)
            labels += [flank] * len(p)
            got += len(p)
    return np.concatenate(pts), np.array(labels)


def distances_to_faces(shape, points: np.ndarray, box_margin: float = 0.05) -> np.ndarray:
    """Distance of each point to the nearest face of ``shape`` (trimmed face, not its surface).

    Candidate faces are those whose bounding box (grown by ``box_margin`` mm) holds the
    point; each candidate's surface is projected on and the foot accepted only if the face
    classifier puts its parameters inside the face. The nearest such foot bounds the distance
    from above; a point with no foot within ``box_margin`` (its nearest point is on an edge, or
    it lies off the worm) is measured exactly with BRepExtrema_DistShapeShape.
    """
    faces = []
    for f in subshapes(shape, TopAbs_FACE):
        face = TopoDS.Face_s(f)
        box = Bnd_Box()
        BRepBndLib.Add_s(face, box)
        box.Enlarge(box_margin)
        faces.append((face, BRep_Tool.Surface_s(face), np.array(box.Get())))
    out = np.full(len(points), np.inf)
    for i, p in enumerate(points):
        gp = gp_Pnt(*map(float, p))
        for face, surf, b in faces:
            if np.any(p < b[:3]) or np.any(p > b[3:]):
                continue
            proj = GeomAPI_ProjectPointOnSurf(gp, surf)
            if proj.NbPoints() == 0:
                continue
            uu, vv = proj.LowerDistanceParameters()
            state = BRepClass_FaceClassifier(face, gp_Pnt2d(uu, vv), 1e-7).State()
            if state in (TopAbs_IN, TopAbs_ON):
                out[i] = min(out[i], proj.LowerDistance())
        if not out[i] <= box_margin:
            ext = BRepExtrema_DistShapeShape(BRepBuilderAPI_MakeVertex(gp).Vertex(), shape)
            out[i] = ext.Value()
    return out


def max_flank_deviation(design: Design, worm_shape, n: int = 1000, seed: int = 0) -> float:
    """Largest distance (mm) from ``n`` random analytic points per flank to the worm faces."""
    pts, _ = random_flank_points(design, n, seed)
    return float(distances_to_faces(worm_shape, pts).max())
