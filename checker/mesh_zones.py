"""Fine tessellation where the wheel can reach the worm, coarse where it provably cannot.

Every point of a checked wheel part (roller, pin, disk) has roller coordinate ``u >= u_min``
and, in the nominal drive, lies at ``y_n = u`` in the worm's fixed frame, so at worm radius
``r >= u >= u_min``; assembly errors bring it at most :func:`assembly_reach` closer. The
cycle (:mod:`.cycle`) therefore already ignores every worm vertex and triangle below the
radius ``u_min - tol - reach`` (candidate vertices, the triangle test, the boolean sector).

A face of the worm's B-rep may hence be meshed coarsely when an upper bound of its largest
worm radius lies below :attr:`MeshZones.radius` (that radius less :data:`ZONE_MARGIN`):

* the bound (:func:`face_radius_bound`): a B-spline or Bezier face lies in the convex hull of
  the poles of its surface cut to the face's parameter box (``Segment``; positive weights for a
  rational one), and the worm radius ``hypot(x, y)`` is convex, so its largest value over the
  hull is that of a pole; the face's vertex/edge tolerance is added (edge nodes lie on the edge
  curves, within that tolerance of the surface). Other surface kinds are never coarse;
* every triangle BRepMesh makes of such a face has its nodes on the face (or its edges), and a
  triangle's largest radius is that of a corner (convexity again): so at ANY deflection no
  coarse triangle reaches the radius the check looks at, and every figure of the check is the
  one of the all-fine mesh. The fine faces are meshed first, at the fine deflection; the
  coarse pass keeps their triangulations (BRepMesh re-meshes only faces whose deflection is
  coarser than asked) and reuses their edge nodes, so the mesh stays closed.

:func:`zoned_tessellation` verifies these facts after meshing (every fine face keeps the
triangulation of the fine pass, every coarse node lies below the radius, the mesh is closed)
and meshes the whole shape finely if one fails. The triangles are those of the worm file's
own B-rep in both zones.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from ..contact.errors import AssemblyErrors
    from ..geometry.design import Design
    from ..geometry.wheel import WheelLayout

ZONE_MARGIN = 1e-3  # mm below the check's radius: float32 node output, transform round-off
COARSE_DEFLECTION = 0.2  # mm, linear deflection of the unreachable faces
COARSE_ANGULAR = 0.5  # rad, angular deflection of the unreachable faces


def checked_wheel(design: Design, errors: AssemblyErrors) -> WheelLayout:
    """The wheel the check places: the design's, rollers resized by the radius error (the
    largest of them when they differ between rollers: it bounds every roller, and
    :func:`roller_radii` gives each its own)."""
    from ..geometry.wheel import WheelLayout

    radii = errors.per_roller("roller_radius", design.z2)
    return replace(WheelLayout.of(design), R=design.R + float(np.max(radii)))


def roller_radii(design: Design, errors: AssemblyErrors | None) -> np.ndarray | None:
    """(Z2,) each model roller's radius, mm, when the radius errors differ between rollers
    (model order, as the check numbers its rollers: :meth:`.placement.Placement.of`);
    ``None`` when every roller has the same."""
    from ..contact.placement import Placement

    if errors is None or not isinstance(errors.roller_radius, tuple):
        return None
    placement = Placement.of(design, errors)
    if placement.roller_dR is None:
        return None
    return design.R + np.asarray(placement.roller_dR, dtype=float)


def assembly_reach(errors: AssemblyErrors, wheel: WheelLayout) -> float:
    """Bound (mm) on how much closer to the worm axis ``errors`` bring any wheel point.

    Nominally a wheel point at roller coordinate ``u`` lies at ``y_n = u``: the centre-distance
    shift moves it by at most ``|da|``, a wheel moving in by ``-w``, the tilt by at most
    ``|gamma|`` times its distance from the ``x_n`` axis (at most ``hypot(back, outer)``).
    The worm's axial shift, the roller radius and index errors and the phase error keep ``u``.
    """
    from ..contact.placement import ARCMIN

    return (
        abs(errors.centre_distance)
        + max(0.0, -errors.wheel_axial)
        + abs(errors.shaft_angle) * ARCMIN * math.hypot(wheel.back, wheel.outer_radius)
    )


@dataclass(frozen=True)
class MeshZones:
    """Where the worm needs its fine tessellation.

    Attributes:
        radius: Worm radius below which no checked part comes at any step, with the assembly
            errors, less the check's tolerance: ``u_min - tol - reach``, mm.
        coarse: Linear deflection of the faces wholly below ``radius - ZONE_MARGIN``, mm.
        angular: Angular deflection of those faces, rad.
    """

    radius: float
    coarse: float = COARSE_DEFLECTION
    angular: float = COARSE_ANGULAR

    @classmethod
    def of(
        cls, design: Design, errors: AssemblyErrors | None, tol: float, coarse: float | None = None
    ) -> MeshZones:
        """The zones of a check.

        Args:
            design: The drive the worm is checked against.
            errors: The check's assembly errors (``None``: nominal).
            tol: The check's tolerance, mm.
            coarse: Linear deflection of the unreachable faces, mm (default
                :data:`COARSE_DEFLECTION`).

        Returns:
            The zones: coarse below ``u_min - tol - reach`` less :data:`ZONE_MARGIN`.
        """
        from ..contact.errors import AssemblyErrors

        errors = AssemblyErrors() if errors is None else errors
        wheel = checked_wheel(design, errors)
        radius = wheel.u_min - tol - assembly_reach(errors, wheel)
        return cls(radius, COARSE_DEFLECTION if coarse is None else coarse)

    @property
    def limit(self) -> float:
        """Largest face radius bound a coarse face may have, mm."""
        return self.radius - ZONE_MARGIN


ZonesSource = MeshZones | Callable[[], MeshZones | None] | None
"""Zones, a function giving them once the design is known (called after the STEP read), or
``None`` for an all-fine mesh."""


def _poles(surface) -> np.ndarray | None:
    """(n, 3) poles of a B-spline / Bezier surface; ``None`` for a rational one with a
    non-positive weight (no convex hull property) or another kind."""
    if not hasattr(surface, "Poles") or not hasattr(surface, "NbUPoles"):
        return None
    nu, nv = surface.NbUPoles(), surface.NbVPoles()
    if surface.IsURational() or surface.IsVRational():
        if min(surface.Weight(i, j) for i in range(1, nu + 1) for j in range(1, nv + 1)) <= 0:
            return None
    return np.array(
        [surface.Pole(i, j).Coord() for i in range(1, nu + 1) for j in range(1, nv + 1)]
    )


def face_radius_bound(face) -> float:
    """Upper bound of the worm radius ``hypot(x, y)`` over a B-rep face, mm.

    The poles of the face's surface cut to its parameter box, placed by the face's location,
    plus its largest vertex or edge tolerance (see the module docstring); ``inf`` when no
    such bound holds (planes, cylinders, other analytic or offset surfaces).
    """
    from OCP.BRep import BRep_Tool
    from OCP.BRepTools import BRepTools
    from OCP.GeomAbs import GeomAbs_BezierSurface, GeomAbs_BSplineSurface
    from OCP.GeomAdaptor import GeomAdaptor_Surface
    from OCP.TopAbs import TopAbs_VERTEX
    from OCP.TopLoc import TopLoc_Location

    from ..cad.assembly import matrix

    loc = TopLoc_Location()
    adaptor = GeomAdaptor_Surface(BRep_Tool.Surface_s(face, loc))
    kind = adaptor.GetType()
    if kind == GeomAbs_BSplineSurface:
        surface = adaptor.BSpline().Copy()
    elif kind == GeomAbs_BezierSurface:
        surface = adaptor.Bezier().Copy()
    else:
        return math.inf
    u0, u1, v0, v1 = BRepTools.UVBounds_s(face)
    a0, a1, b0, b1 = surface.Bounds()
    lo_u, hi_u, lo_v, hi_v = max(u0, a0), min(u1, a1), max(v0, b0), min(v1, b1)
    if (
        hi_u > lo_u and hi_v > lo_v and not (surface.IsUPeriodic() or surface.IsVPeriodic())
    ):  # a cut of a periodic surface may wrap: then the whole surface's poles
        surface.Segment(lo_u, hi_u, lo_v, hi_v)
    poles = _poles(surface)
    if poles is None:
        return math.inf
    if not loc.IsIdentity():
        m = matrix(loc.Transformation())
        poles = poles @ m[:3, :3].T + m[:3, 3]
    tol = BRep_Tool.MaxTolerance_s(face, TopAbs_VERTEX)  # >= edge and face tolerances
    return float(np.hypot(poles[:, 0], poles[:, 1]).max()) + tol


def split_faces(shape, zones: MeshZones) -> tuple[list, list]:
    """``(fine, coarse)`` faces of ``shape``: coarse ones have :func:`face_radius_bound`
    below :attr:`MeshZones.limit`."""
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopoDS import TopoDS

    from ..cad.surfaces import subshapes

    fine: list[Any] = []
    coarse: list[Any] = []
    for f in subshapes(shape, TopAbs_FACE):
        face = TopoDS.Face_s(f)
        (coarse if face_radius_bound(face) < zones.limit else fine).append(face)
    return fine, coarse


def _triangulation_keys(faces: list) -> list:
    """``(nodes, triangles, deflection)`` of each face's triangulation (``None`` if none)."""
    from OCP.BRep import BRep_Tool
    from OCP.TopLoc import TopLoc_Location

    out = []
    for face in faces:
        tri = BRep_Tool.Triangulation_s(face, TopLoc_Location())
        out.append(None if tri is None else (tri.NbNodes(), tri.NbTriangles(), tri.Deflection()))
    return out


def _coarse_nodes_below(coarse: list, zones: MeshZones) -> bool:
    """True if every coarse face has a triangulation and all its nodes lie below the radius
    :attr:`MeshZones.limit` (the fact the soundness rests on, verified)."""
    from OCP.BRep import BRep_Tool
    from OCP.TopLoc import TopLoc_Location

    from ..cad.assembly import matrix

    for face in coarse:
        loc = TopLoc_Location()
        tri = BRep_Tool.Triangulation_s(face, loc)
        if tri is None:
            return False
        nodes = np.array([tri.Node(i).Coord() for i in range(1, tri.NbNodes() + 1)])
        if not loc.IsIdentity():
            m = matrix(loc.Transformation())
            nodes = nodes @ m[:3, :3].T + m[:3, 3]
        if np.hypot(nodes[:, 0], nodes[:, 1]).max() >= zones.limit:
            return False
    return True


@dataclass(frozen=True)
class ZonedMesh:
    """A tessellation of a shape in two zones.

    Attributes:
        vertices: (n, 3) float, mm.
        triangles: (m, 3) int, outward winding.
        fine_faces: Faces meshed at the fine deflection.
        coarse_faces: Faces meshed at the coarse deflection (0 when the zones did not hold
            and everything was meshed finely).
    """

    vertices: np.ndarray
    triangles: np.ndarray
    fine_faces: int
    coarse_faces: int


def zoned_tessellation(
    shape: Any, deflection: float, zones: MeshZones, parallel: bool = True
) -> ZonedMesh:
    """Triangulate ``shape``: reachable faces at ``deflection``, the others coarsely.

    Args:
        shape: An OCP shape (the worm, axis ``z``, worm frame).
        deflection: Fine linear deflection, mm (the check's ``tol / 2``).
        zones: Where the check can reach (:class:`MeshZones`).
        parallel: Mesh on OCCT's thread pool (see :func:`rollerworm.cad.tessellation.tessellate`).

    Returns:
        The :class:`ZonedMesh` (the same as :func:`~rollerworm.cad.tessellation.tessellate`
        at ``deflection`` wherever the check looks).
    """
    from OCP.BRepTools import BRepTools

    from ..cad.surfaces import compound
    from ..cad.tessellation import ANGULAR_DEFLECTION, mesh_faces, tessellate
    from ..geometry.triangles import open_edge_count

    fine, coarse = split_faces(shape, zones)
    if coarse and zones.coarse > deflection:
        mesh_faces(compound(fine), deflection, ANGULAR_DEFLECTION, parallel)
        kept = _triangulation_keys(fine)
        v, t = tessellate(shape, zones.coarse, zones.angular, parallel)
        # the coarse pass kept every fine face's triangulation, no coarse node is in reach and
        # the faces share their edge nodes (a closed mesh, as the all-fine one)
        if (
            _triangulation_keys(fine) == kept
            and _coarse_nodes_below(coarse, zones)
            and open_edge_count(t) == 0
        ):
            return ZonedMesh(v, t, len(fine), len(coarse))
        BRepTools.Clean_s(shape)
    v, t = tessellate(shape, deflection, ANGULAR_DEFLECTION, parallel)
    return ZonedMesh(v, t, len(fine) + len(coarse), 0)
