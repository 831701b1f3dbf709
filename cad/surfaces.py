"""Point grids to B-spline faces, sewing, solids of revolution, prisms, shape measurements (OCP).

Every function here is independent of the drive: it turns numpy arrays into OCP shapes and
measures shapes. Lengths in mm.
"""

from __future__ import annotations

import numpy as np
from OCP.Approx import Approx_IsoParametric
from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Surface
from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut, BRepAlgoAPI_Fuse
from OCP.BRepBuilderAPI import (
    BRepBuilderAPI_MakeEdge,
    BRepBuilderAPI_MakeFace,
    BRepBuilderAPI_MakePolygon,
    BRepBuilderAPI_MakeSolid,
    BRepBuilderAPI_MakeWire,
    BRepBuilderAPI_Sewing,
    BRepBuilderAPI_Transform,
)
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.BRepGProp import BRepGProp
from OCP.BRepLib import BRepLib
from OCP.BRepPrimAPI import (
    BRepPrimAPI_MakeBox,
    BRepPrimAPI_MakeCylinder,
    BRepPrimAPI_MakePrism,
    BRepPrimAPI_MakeRevol,
)
from OCP.GC import GC_MakeArcOfCircle
from OCP.GeomAbs import GeomAbs_Plane
from OCP.GeomAPI import GeomAPI_PointsToBSplineSurface
from OCP.gp import gp_Ax1, gp_Ax2, gp_Dir, gp_Pnt, gp_Trsf, gp_Vec
from OCP.GProp import GProp_GProps
from OCP.TColgp import TColgp_Array2OfPnt
from OCP.TopAbs import (
    TopAbs_EDGE,
    TopAbs_FACE,
    TopAbs_REVERSED,
    TopAbs_SHELL,
    TopAbs_SOLID,
    TopAbs_VERTEX,
)
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Shape, TopoDS_Shell
from OCP.TopTools import TopTools_ListOfShape

from ..geometry.errors import InternalError

SEW_TOLERANCE = 1e-4  # mm, neighbouring faces share grid lines, so their edges agree this well


def bspline_face(grid: np.ndarray):
    """Interpolate a point grid with a bicubic B-spline surface; a face bounded by its limits.

    The parameters are uniform (iso-parametric) in both directions, so two faces built from
    grids that share a boundary row (same points, same count) get the SAME boundary curve --
    the cubic spline through those points -- and sew without gaps. (A tolerance-driven
    approximation picks its own parameters and knots per face, and fails to follow grids
    whose rows turn sharply, such as the groove bottom.)

    Args:
        grid: Points (n_u, n_v, 3), mm, n_u and n_v >= 2; rows and columns are iso-lines.

    Returns:
        ``TopoDS_Face`` whose four edges are the surface's boundary iso-curves.
    """
    n_u, n_v, _ = grid.shape
    arr = TColgp_Array2OfPnt(1, n_u, 1, n_v)
    for i, row in enumerate(np.asarray(grid, float).tolist(), 1):
        for j, point in enumerate(row, 1):
            arr.SetValue(i, j, gp_Pnt(*point))
    fit = GeomAPI_PointsToBSplineSurface()
    fit.Interpolate(arr, Approx_IsoParametric)
    if not fit.IsDone():
        raise InternalError("the B-spline surface fit of a groove face failed")
    return BRepBuilderAPI_MakeFace(fit.Surface(), 1e-7).Face()


def ruled_grid(lower: np.ndarray, upper: np.ndarray, n: int = 5) -> np.ndarray:
    """Grid (n, m, 3) of straight segments from ``lower[j]`` to ``upper[j]`` (each (m, 3))."""
    s = np.linspace(0.0, 1.0, n)[:, None, None]
    return (1 - s) * lower[None] + s * upper[None]


def sew_solid(faces, tol: float = SEW_TOLERANCE, what: str = "the groove", top_z=None):
    """Sew faces into one closed shell and make an outward-oriented solid of it.

    Args:
        faces: The faces.
        tol: Sewing tolerance, mm.
        what: The shell in words, for the error message.
        top_z: The solid's top end plane ``z`` (mm), if it has one: then the shell is turned
            outward by its face there, which must face ``+z`` (:func:`faces_up`). Otherwise
            OCCT's ``OrientClosedSolid`` decides, by classifying a point at infinity with a
            ray, and it can count wrong: a sewn worm section of the random run (a = 106.803,
            Z1 = 1, Z2 = 56, R = 2.562) came out inside out (volume -612,119 mm^3).

    Raises:
        InternalError: The faces leave free edges or do not form exactly one shell.
    """
    sew = BRepBuilderAPI_Sewing(tol)
    for f in faces:
        sew.Add(f)
    sew.Perform()
    if sew.NbFreeEdges() or sew.NbMultipleEdges():
        raise InternalError(
            f"sewing {what} left {sew.NbFreeEdges()} free and "
            f"{sew.NbMultipleEdges()} multiple edges"
        )
    shells = subshapes(sew.SewedShape(), TopAbs_SHELL)
    if len(shells) != 1:
        raise InternalError(f"sewing {what} gave {len(shells)} shells, expected 1")
    shell = TopoDS.Shell_s(shells[0])
    if top_z is None:
        solid = BRepBuilderAPI_MakeSolid(shell).Solid()
        BRepLib.OrientClosedSolid_s(solid)
        return solid
    if not faces_up(shell, top_z):
        turned = TopoDS_Shell()
        builder = BRep_Builder()
        builder.MakeShell(turned)
        for face in subshapes(shell, TopAbs_FACE):
            builder.Add(turned, face.Reversed())
        turned.Closed(True)
        shell = turned
    return BRepBuilderAPI_MakeSolid(shell).Solid()


def faces_up(shape, z: float, tol: float = 1e-6) -> bool:
    """Whether the shape's planar face on ``z = z`` (mm) faces ``+z``, its orientation counted.

    Raises:
        InternalError: No planar face of the shape lies on that plane.
    """
    explorer = TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        face = TopoDS.Face_s(explorer.Current())
        adaptor = BRepAdaptor_Surface(face)
        if adaptor.GetType() == GeomAbs_Plane:
            plane = adaptor.Plane()
            # the surface's normal dS/du x dS/dv: the axis, or against it when the plane's
            # frame is left-handed (as on the bottom of OCCT's primitive cylinder)
            nz = plane.XAxis().Direction().Crossed(plane.YAxis().Direction()).Z()
            if abs(abs(nz) - 1.0) < 1e-9 and abs(plane.Location().Z() - z) <= tol:
                return (nz > 0) != (face.Orientation() == TopAbs_REVERSED)
        explorer.Next()
    raise InternalError(f"no face of the shape lies on the plane z = {z:g} mm")


def revolved(profile_rz) -> TopoDS_Shape:
    """Solid of revolution about the z axis of a closed (r, z) polygon (mm), r >= 0."""
    poly = BRepBuilderAPI_MakePolygon()
    for r, z in profile_rz:
        poly.Add(gp_Pnt(float(r), 0.0, float(z)))
    poly.Close()
    face = BRepBuilderAPI_MakeFace(poly.Wire(), True).Face()
    return BRepPrimAPI_MakeRevol(face, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1))).Shape()


def rotated_z(shape, angle: float) -> TopoDS_Shape:
    """Copy of ``shape`` turned by ``angle`` (rad) about the z axis."""
    trsf = gp_Trsf()
    trsf.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), angle)
    return BRepBuilderAPI_Transform(shape, trsf, True).Shape()


def translated(shape, offset) -> TopoDS_Shape:
    """Copy of ``shape`` moved by the vector ``offset`` (mm)."""
    trsf = gp_Trsf()
    trsf.SetTranslation(gp_Vec(*map(float, offset)))
    return BRepBuilderAPI_Transform(shape, trsf, True).Shape()


def _as_list(shapes) -> TopTools_ListOfShape:
    out = TopTools_ListOfShape()
    for s in shapes:
        out.Append(s)
    return out


def boolean(kind: str, arguments, tools) -> TopoDS_Shape:
    """One Boolean operation on fresh arguments (``"cut"`` or ``"fuse"``).

    OCCT intersects every face pair of different arguments or tools whose bounding boxes
    overlap, but not the faces within one argument or tool: tools known not to meet each
    other go in as one compound (:func:`compound`), see :func:`rollerworm.cad.worm._section`.

    Args:
        kind: ``"cut"`` or ``"fuse"``.
        arguments: Shapes operated on.
        tools: Shapes cut away or fused.

    Raises:
        InternalError: OCCT reports an error.
    """
    op = BRepAlgoAPI_Cut() if kind == "cut" else BRepAlgoAPI_Fuse()
    op.SetArguments(_as_list(arguments))
    op.SetTools(_as_list(tools))
    op.SetRunParallel(True)
    op.Build()
    if not op.IsDone():
        raise InternalError(f"the Boolean {kind} failed in OCCT")
    if kind == "fuse":
        whole = op.Shape()
        op.SimplifyResult()
        if not is_valid(op.Shape()):
            # merging the faces of one surface broke a valid fuse (the 1,000-design run's
            # case 86: a = 112.973, Z1 = 2, Z2 = 55, R = 2.134, split): keep it unmerged
            return whole
    return op.Shape()


def compound(shapes) -> TopoDS_Shape:
    """One compound holding ``shapes``."""
    out, builder = TopoDS_Compound(), BRep_Builder()
    builder.MakeCompound(out)
    for s in shapes:
        builder.Add(out, s)
    return out


def subshapes(shape, kind) -> list:
    """Distinct sub-shapes of one topological kind (TopAbs_SOLID, ...)."""
    out, seen = [], set()
    exp = TopExp_Explorer(shape, kind)
    while exp.More():
        s = exp.Current()
        key = s.__hash__()
        if key not in seen:
            seen.add(key)
            out.append(s)
        exp.Next()
    return out


VOLUME_REL_EPS = 1e-6  # relative error bound of the adaptive volume integration


def volume(shape) -> float:
    """Volume of a solid or compound, mm^3, integrated adaptively to ``VOLUME_REL_EPS``.

    OCCT's default (fixed-order Gauss) integration was off by 1.2e-4 relative on a worm of the
    random-design run, and gave its STEP copy a different value; the adaptive one agreed to 4e-11.
    At 1e-6 it takes 0.28 s on the sample worm (0.47 s at 1e-7) and differs from the 1e-7 value
    by 1e-8 relative, far inside the audit's bounds (STEP 2.6e-5, STL 2.6e-3 relative).
    """
    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, props, VOLUME_REL_EPS)
    return props.Mass()


AREA_REL_EPS = 1e-3  # relative error bound of the adaptive area integration


def area(shape) -> float:
    """Surface area of a shape, mm^2, integrated adaptively to ``AREA_REL_EPS``.

    The area only scales the audit's volume bounds; at 1e-3 it takes 0.12 s on the sample worm
    (0.21 s at 1e-4, OCCT's fixed-order integration 0.37 s) and matches the 1e-4 value to 3e-9.
    """
    props = GProp_GProps()
    BRepGProp.SurfaceProperties_s(shape, props, AREA_REL_EPS)
    return props.Mass()


def is_valid(shape) -> bool:
    """BRepCheck_Analyzer's verdict on a shape."""
    return bool(BRepCheck_Analyzer(shape).IsValid())


def max_tolerance(shape) -> float:
    """Largest vertex, edge or face tolerance of a shape, mm."""
    tol = 0.0
    for kind, get in (
        (TopAbs_VERTEX, lambda s: BRep_Tool.Tolerance_s(TopoDS.Vertex_s(s))),
        (TopAbs_EDGE, lambda s: BRep_Tool.Tolerance_s(TopoDS.Edge_s(s))),
        (TopAbs_FACE, lambda s: BRep_Tool.Tolerance_s(TopoDS.Face_s(s))),
    ):
        for s in subshapes(shape, kind):
            tol = max(tol, get(s))
    return tol


def single_solid(shape, what: str):
    """The only solid of ``shape``.

    Raises:
        InternalError: The shape holds no solid or several: on a design that passed the rules
            this is the CAD kernel failing (a Boolean that came out empty), not the user's
            mistake.
    """
    solids = subshapes(shape, TopAbs_SOLID)
    if len(solids) != 1:
        raise InternalError(f"{what} came out as {len(solids)} solids instead of one")
    return TopoDS.Solid_s(solids[0])


def face_count(shape) -> int:
    """Number of faces of a shape."""
    return len(subshapes(shape, TopAbs_FACE))


# --- prisms for bore features (keyway, double-D flat, radial hole); mm, bore axis z ---


def keyway_prism(bottom_radius: float, width: float, z0: float, z1: float) -> TopoDS_Shape:
    """Box of a keyway on ``+x`` (mm): from the z axis to ``x = bottom_radius``, ``|y| <= width/2``.

    Starting at the axis, it crosses the bore's void, so a cut leaves exactly the keyway.
    """
    return BRepPrimAPI_MakeBox(
        gp_Pnt(0.0, -width / 2, z0), gp_Pnt(bottom_radius, width / 2, z1)
    ).Shape()


def cylinder_z(radius: float, z0: float, z1: float) -> TopoDS_Shape:
    """Solid cylinder of ``radius`` about the z axis from ``z0`` to ``z1`` (mm)."""
    return revolved([(0.0, z0), (radius, z0), (radius, z1), (0.0, z1)])


def radial_cylinder(radius: float, x0: float, x1: float, z: float) -> TopoDS_Shape:
    """Solid cylinder of ``radius`` on the x axis at height ``z``, from ``x0`` to ``x1`` (mm)."""
    axis = gp_Ax2(gp_Pnt(float(x0), 0.0, float(z)), gp_Dir(1, 0, 0))
    return BRepPrimAPI_MakeCylinder(axis, float(radius), float(x1 - x0)).Shape()


def double_d_prism(radius: float, half_width: float, z0: float, z1: float) -> TopoDS_Shape:
    """Prism of a circle of ``radius`` cut by the two flats ``x = +-half_width`` (mm), z0..z1."""
    c, r = float(half_width), float(radius)
    s = (r * r - c * c) ** 0.5
    pts = [gp_Pnt(c, -s, z0), gp_Pnt(c, s, z0), gp_Pnt(-c, s, z0), gp_Pnt(-c, -s, z0)]
    arcs = [
        GC_MakeArcOfCircle(pts[1], gp_Pnt(0, r, z0), pts[2]).Value(),
        GC_MakeArcOfCircle(pts[3], gp_Pnt(0, -r, z0), pts[0]).Value(),
    ]
    wire = BRepBuilderAPI_MakeWire()
    for edge in (
        BRepBuilderAPI_MakeEdge(pts[0], pts[1]),
        BRepBuilderAPI_MakeEdge(arcs[0]),
        BRepBuilderAPI_MakeEdge(pts[2], pts[3]),
        BRepBuilderAPI_MakeEdge(arcs[1]),
    ):
        wire.Add(edge.Edge())
    face = BRepBuilderAPI_MakeFace(wire.Wire(), True).Face()
    return BRepPrimAPI_MakePrism(face, gp_Vec(0, 0, float(z1 - z0))).Shape()
