"""The worm section assembled from its faces: trimmed groove faces and blank faces, sewn.

No Boolean operation: each groove face (``cad/worm.groove_faces``, the B-spline fits of eq.
(22)'s grid) keeps its part inside the turned blank, bounded by trim curves that
:mod:`rollerworm.cad.trim` solves on the face exactly; the blank's planes, cylinder and
cones keep their parts outside the grooves (:mod:`rollerworm.cad.arrangement`). Every
edge gets its pcurve on each of its faces from the same points and parameter (cubic splines
within ``trim.TOLERANCE`` of both surfaces), so sewing at SEW_TOLERANCE closes one shell.
Why this replaced the Boolean cut, and how it was checked against it: ``docs/model.md``
section 15.
"""

from __future__ import annotations

import math
from functools import partial

import numpy as np
from OCP.BRep import BRep_Tool
from OCP.BRepBuilderAPI import (
    BRepBuilderAPI_MakeEdge,
    BRepBuilderAPI_MakeFace,
    BRepBuilderAPI_MakeWire,
)
from OCP.BRepLib import BRepLib
from OCP.Geom import Geom_BSplineSurface, Geom_ConicalSurface, Geom_CylindricalSurface, Geom_Plane
from OCP.Geom2d import Geom2d_BSplineCurve, Geom2d_Circle, Geom2d_Line
from OCP.gp import gp_Ax2d, gp_Ax3, gp_Dir, gp_Dir2d, gp_Pnt, gp_Pnt2d
from OCP.TColgp import TColgp_Array1OfPnt2d
from OCP.TColStd import TColStd_Array1OfInteger, TColStd_Array1OfReal
from OCP.TopoDS import TopoDS

from ..geometry.errors import InternalError
from ..geometry.meridian import FaceKind, Meridian
from ..parallel import fork
from ..parallel.blas import one_blas_thread
from ..parallel.processes import processes_wanted
from . import arrangement as ar
from . import surfaces as sf
from . import trim as tr
from .patch import Patch, orient


def patch_of(face) -> Patch:
    """The B-spline surface of a groove face as a numpy :class:`Patch`."""
    bs = BRep_Tool.Surface_s(face)
    if not isinstance(bs, Geom_BSplineSurface):
        raise InternalError("a groove face is not a B-spline surface")
    n_u, n_v = bs.NbUPoles(), bs.NbVPoles()
    poles = np.array(
        [[bs.Pole(i, j).Coord() for j in range(1, n_v + 1)] for i in range(1, n_u + 1)]
    )
    ku, kv = bs.UKnotSequence(), bs.VKnotSequence()
    return Patch(
        poles,
        np.array([ku.Value(i) for i in range(1, ku.Length() + 1)]),
        np.array([kv.Value(i) for i in range(1, kv.Length() + 1)]),
        bs.UDegree(),
        bs.VDegree(),
    )


def _spline2d(par: np.ndarray, pts: np.ndarray):
    """Geom2d curve of :func:`rollerworm.cad.trim.interp` (the same spline) on ``par``."""
    if len(pts) == 2:
        d = pts[1] - pts[0]
        length = float(np.hypot(*d))
        line = Geom2d_Line(gp_Pnt2d(*map(float, pts[0])), gp_Dir2d(*map(float, d / length)))
        return line, 0.0, length
    sp = tr.interp(par, pts)
    knots, mults = np.unique(sp.t, return_counts=True)
    poles = TColgp_Array1OfPnt2d(1, len(sp.c))
    for i, c in enumerate(sp.c):
        poles.SetValue(i + 1, gp_Pnt2d(float(c[0]), float(c[1])))
    kn = TColStd_Array1OfReal(1, len(knots))
    mu = TColStd_Array1OfInteger(1, len(knots))
    for i, (k, m) in enumerate(zip(knots, mults, strict=True)):
        kn.SetValue(i + 1, float(k))
        mu.SetValue(i + 1, int(m))
    return Geom2d_BSplineCurve(poles, kn, mu, sp.k), float(par[0]), float(par[-1])


def _edge(surface, pts2: np.ndarray, par: np.ndarray):
    curve, p0, p1 = _spline2d(par, pts2)
    mk = BRepBuilderAPI_MakeEdge(curve, surface, p0, p1)
    if not mk.IsDone():
        raise InternalError(f"an edge of the worm could not be made (error {mk.Error()})")
    return mk.Edge()


def _face(surface, edges, hole=None):
    wire = BRepBuilderAPI_MakeWire()
    for e in edges:
        wire.Add(e)
        if not wire.IsDone():
            raise InternalError("the edges of a worm face do not join into a wire")
    mk = BRepBuilderAPI_MakeFace(surface, wire.Wire(), True)
    if hole is not None:
        mk.Add(hole)
    if not mk.IsDone():
        raise InternalError("a worm face could not be made from its wire")
    face = mk.Face()
    BRepLib.BuildCurves3d_s(face, 1e-7)
    return face


class _Blank:
    """The OCCT surfaces of the meridian's faces and the map to their parameters."""

    def __init__(self, m: Meridian):
        self.m = m
        self.surfaces: dict[int, object] = {}
        self.v_scale: dict[int, tuple[float, float]] = {}  # (z of v = 0, 1/cos) per cone
        for i in range(len(m)):
            (ra, za), (rb, zb) = m.edge(i)
            kind = m.kind(i)
            if kind is FaceKind.PLANE:
                ax = gp_Ax3(gp_Pnt(0, 0, za), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0))
                self.surfaces[i] = Geom_Plane(ax)
            elif kind is FaceKind.CYLINDER:
                ax = gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0))
                self.surfaces[i] = Geom_CylindricalSurface(ax, ra)
                self.v_scale[i] = (0.0, 1.0)
            elif kind is FaceKind.CONE:
                ang = math.atan2(rb - ra, zb - za)
                ax = gp_Ax3(gp_Pnt(0, 0, za), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0))
                self.surfaces[i] = Geom_ConicalSurface(ax, ang, ra)
                self.v_scale[i] = (za, 1.0 / math.cos(ang))

    def uv(self, i: int, q: np.ndarray) -> np.ndarray:
        """Surface parameters of the 2D coordinates ``q`` (n, 2) of face ``i``."""
        if i not in self.v_scale:
            return q
        z0, k = self.v_scale[i]
        return np.stack([q[:, 0], (q[:, 1] - z0) * k], -1)

    def face(self, i: int, piece: ar.Piece, hole_radius: float):
        surface = self.surfaces[i]
        edges = []
        for curve, fwd in piece.boundary:
            if curve.kind is ar.CurveKind.ARC:
                assert curve.arc is not None  # every arc carries its circle
                radius, a, b = curve.arc
                circle = Geom2d_Circle(gp_Ax2d(gp_Pnt2d(0, 0), gp_Dir2d(1, 0)), radius)
                e = BRepBuilderAPI_MakeEdge(circle, surface, a, b).Edge()
                edges.append(e if fwd else e.Reversed())
                continue
            pts = self.uv(i, curve.pts if fwd else curve.pts[::-1])
            if curve.kind is ar.CurveKind.RUN:
                assert curve.run is not None  # every run carries its trim curve
                par = curve.run.par
                edges.append(_edge(surface, pts, par if fwd else par[-1] - par[::-1]))
            else:
                edges.append(_edge(surface, pts, np.array([0.0, 1.0])))
        hole = None
        if piece.holds_axis and hole_radius > 0:
            circle = Geom2d_Circle(gp_Ax2d(gp_Pnt2d(0, 0), gp_Dir2d(1, 0)), hole_radius)
            wire = BRepBuilderAPI_MakeWire()
            for a in tr.CUTS:
                wire.Add(BRepBuilderAPI_MakeEdge(circle, surface, a, a + math.pi).Edge())
            hole = TopoDS.Wire_s(wire.Wire().Reversed())
        return _face(surface, edges, hole)


def trimmed_face(surface, ring) -> object:
    """The face of a groove surface bounded by one ring of runs (``cad/trim.Trim.rings``)."""
    edges = []
    for run in ring:
        if run.side is not None or len(run.st) == 2:
            edges.append(_edge(surface, run.st[[0, -1]], np.array([0.0, 1.0])))
        else:
            edges.append(_edge(surface, run.st, run.par))
    return _face(surface, edges)


def _trim_claimed(queue: fork.TaskQueue, patches: list[Patch], m: Meridian) -> dict[int, tr.Trim]:
    """The trims inside the blank of meridian ``m`` of the patches this process claims from
    ``queue``, by patch index (task k: the patches k, k + n, k + 2 n, .. of n tasks)."""
    tasks = min(len(patches), fork.MAX_TASKS)
    done = {}
    while (k := queue.claim()) is not None:
        for j in range(k, len(patches), tasks):
            p = patches[j]
            done[j] = tr.trim(p, m, p.poles.shape[0], p.poles.shape[1])
    return done


def _oriented_trims(patches: list[Patch], m: Meridian) -> tuple[tuple[float, ...], list[tr.Trim]]:
    """The patches' signs (:func:`~rollerworm.cad.patch.orient`) and their trims inside the
    blank of meridian ``m``.

    Where the caller allows two processes (:func:`~rollerworm.parallel.processes.processes_wanted`)
    a forked child takes patches to trim from a shared queue (numpy and contourpy only, no OCCT
    call) while this process orients them, then both take what is left. The trims are 40 % of
    the sample worm's time; split by parity, this process's half took 0.16 s and the child's
    0.24 s.
    """
    queue = fork.task_queue(min(len(patches), fork.MAX_TASKS))
    try:
        if processes_wanted() < 2 or len(patches) < 4:
            signs, done = orient(patches), _trim_claimed(queue, patches, m)
        else:
            with one_blas_thread():
                child = fork.start(partial(_trim_claimed, queue, patches, m))
                try:
                    signs = orient(patches)
                    done = _trim_claimed(queue, patches, m)
                finally:
                    theirs = child.join()
            done |= theirs
    finally:
        queue.close()
    return signs, [done[j] for j in range(len(patches))]


def section_solid(faces: list, m: Meridian, starts: int):
    """One worm section: the blank of meridian ``m`` less the grooves of every start.

    Args:
        faces: The B-spline faces of start 0's closed groove (``cad/worm.groove_faces``).
        m: The blank's meridian polygon (``geometry.meridian.chamfered_tube``).
        starts: Number of worm starts; start k is start 0 turned by 2 pi k / starts.

    Returns:
        The section solid (``TopoDS_Solid``), oriented outward.

    Raises:
        InternalError: A face could not be trimmed or built, or sewing left free edges.
    """
    patches = [patch_of(f) for f in faces]
    signs, trims = _oriented_trims(patches, m)
    blank = _Blank(m)
    out = []
    runs: dict[int, list[ar.TrimCurve]] = {i: [] for i in range(len(m))}
    for k in range(starts):
        turn = 2 * math.pi * k / starts
        c, s = math.cos(turn), math.sin(turn)
        rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        for face, patch, sign, cut in zip(faces, patches, signs, trims, strict=True):
            if not cut.rings and not cut.whole:
                continue
            turned = TopoDS.Face_s(sf.rotated_z(face, turn)) if k else face
            if cut.whole:
                out.append(turned)
                continue
            surface = BRep_Tool.Surface_s(turned)
            for ring in cut.rings:
                split = []
                for run in ring:
                    revolved = run.side is None and m.kind(run.label) is not FaceKind.PLANE
                    split += tr.split_at_cuts(patch, m, run, turn) if revolved else [run]
                for run in split:
                    if run.side is None:
                        assert run.par is not None  # a trim run has its parameter
                        _, ps, pt = patch.derivatives(run.st[:, 0], run.st[:, 1])
                        n = sign * np.cross(ps, pt)
                        runs[run.label].append(ar.TrimCurve(run.xyz @ rot.T, run.par, n @ rot.T))
                out.append(trimmed_face(surface, split))
    hole = min(r for r, _ in m.vertices)
    top = max(z for _, z in m.vertices)
    # the top end plane's faces first: OCCT's classifier of the point at infinity (in
    # OrientClosedSolid, and in ShapeFix when a STEP file is read) casts its ray from the
    # first face, and from the top plane it leaves the worm without meeting another face
    first = [i for i in range(len(m)) if m.kind(i) is FaceKind.PLANE and m.edge(i)[0][1] == top]
    land = [
        blank.face(i, piece, hole)
        for i in first + [i for i in range(len(m)) if i not in first]
        for piece in ar.pieces_of(m, i, runs[i])
    ]
    return sf.sew_solid(land + out, what="the worm section", top_z=top)
