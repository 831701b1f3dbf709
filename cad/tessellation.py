"""Triangle meshes of B-rep shapes (BRepMesh).

"Mesh" in this project always means triangles; gear meshing lives in
:mod:`rollerworm.geometry.meshing`. Array functions on triangle meshes:
:mod:`rollerworm.geometry.triangles`.
"""

from __future__ import annotations

import os
import tempfile

import numpy as np
from OCP.BRep import BRep_Tool
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.IMeshTools import IMeshTools_MeshAlgoType, IMeshTools_Parameters
from OCP.Message import Message_ProgressRange
from OCP.StlAPI import StlAPI_Writer
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS

from ..geometry.triangles import drop_cancelling_pairs, open_edge_count, unique_rows, welded
from .assembly import matrix
from .surfaces import subshapes

# rad. Coarser lets BRepMesh miss the linear deflection: at 0.5 a triangle of the sample worm
# meshed at 0.005 mm lay 0.0106 mm off the B-rep; at 0.1 a large worm meshes 7x slower
ANGULAR_DEFLECTION = 0.2

MESH_ALGORITHM = IMeshTools_MeshAlgoType.IMeshTools_MeshAlgoType_Delabella
"""BRepMesh's triangulation of each face's parameter domain. OCCT's Delabella algorithm
(since 7.6) meshed the sample's STEP worm at 5 um in 0.62-0.73 s where its default (Watson)
took 1.0-1.2 s, with as many triangles (109,526 against 109,396), the same deviation from
the faces and a closed mesh; the refinement to the deflections is BRepMesh's own either way."""


def mesh_faces(shape, tolerance: float, angular: float, parallel: bool) -> None:
    """Triangulate the faces of ``shape`` that have no triangulation at least this fine (BRepMesh
    keeps the others).

    Args:
        shape: Any shape with faces.
        tolerance: Linear deflection, mm (absolute).
        angular: Angular deflection, rad.
        parallel: Mesh the faces on OCCT's thread pool (``False`` in a forked child, see
            :mod:`rollerworm.parallel.fork`).
    """
    params = IMeshTools_Parameters()
    params.Deflection = tolerance
    params.Angle = angular
    params.Relative = False
    params.InParallel = parallel
    params.MeshAlgo = MESH_ALGORITHM
    BRepMesh_IncrementalMesh(shape, params, Message_ProgressRange())


def tessellate(
    shape, tolerance: float = 0.01, angular: float = ANGULAR_DEFLECTION, parallel: bool = True
):
    """Triangulate a shape; vertices welded where faces share edge nodes.

    The triangles leave OCCT through its binary STL writer (one C++ loop; reading the nodes
    one OCP call each took 0.6 s of the 5 um worm's 2.2 s), so the vertices are float32 values
    (4e-6 mm resolution at 50 mm); they are welded by their coordinates, as an STL reader
    does. Where the welded mesh is not closed (two nodes of a sliver closer than float32
    resolution become one, or a face has no triangles), the nodes are read exactly instead.

    Args:
        shape: Any shape with faces.
        tolerance: Linear deflection, mm.
        angular: Angular deflection, rad.
        parallel: See :func:`mesh_faces`.

    Returns:
        (vertices (n, 3) float, triangles (m, 3) int) with outward winding.
    """
    mesh_faces(shape, tolerance, angular, parallel)
    corners = _stl_corners(shape)
    if corners is not None:
        # as the exact path: a 1e-9 mm grid, so a node at 1e-14 and one at 1e-15 are one
        v, t = welded(np.round(corners.astype(np.float64), 9))
        t = _cleaned(t)
        if open_edge_count(t) == 0:
            return v, t
    return _exact_nodes(shape)


def _cleaned(t: np.ndarray) -> np.ndarray:
    """Triangles without repeated corners and without cancelling pairs."""
    t = t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]
    return drop_cancelling_pairs(t)


def _stl_corners(shape) -> np.ndarray | None:
    """(m, 3, 3) float32 triangle corners of the shape's triangulation by OCCT's binary STL
    writer (faces' orientation and location applied), or ``None`` if it writes nothing."""
    scratch = "/dev/shm" if os.access("/dev/shm", os.W_OK) else None  # memory, not the disk
    fd, path = tempfile.mkstemp(suffix=".stl", dir=scratch)
    os.close(fd)
    try:
        writer = StlAPI_Writer()
        writer.ASCIIMode = False
        if not writer.Write(shape, path):
            return None
        raw = np.fromfile(path, np.uint8)
    finally:
        os.unlink(path)
    if len(raw) < 84:
        return None
    n = int(raw[80:84].view("<u4")[0])
    if n == 0 or len(raw) != 84 + 50 * n:  # record: normal, 3 corners (float32), attribute
        return None
    return raw[84:].reshape(n, 50)[:, 12:48].copy().view("<f4").reshape(n, 3, 3)


def _exact_nodes(shape):
    """:func:`tessellate`'s result from the nodes of each face, read one by one (float64)."""
    verts, tris, offset = [], [], 0
    for f in subshapes(shape, TopAbs_FACE):
        face = TopoDS.Face_s(f)
        loc = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(face, loc)
        if tri is None:
            continue
        nodes = np.array([tri.Node(i).Coord() for i in range(1, tri.NbNodes() + 1)])
        if not loc.IsIdentity():  # in numpy: a third fewer OCP calls per node
            m = matrix(loc.Transformation())
            nodes = nodes @ m[:3, :3].T + m[:3, 3]
        t = np.array([tri.Triangle(i).Get() for i in range(1, tri.NbTriangles() + 1)]) - 1
        if face.Orientation() == TopAbs_REVERSED:
            t = t[:, ::-1]
        verts.append(nodes)
        tris.append(t + offset)
        offset += len(nodes)
    v = np.concatenate(verts)
    # edge nodes are shared exactly between neighbouring faces: weld identical coordinates
    uniq, inverse, _ = unique_rows(np.round(v, 9))
    return uniq, _cleaned(inverse[np.concatenate(tris)])
