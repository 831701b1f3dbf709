"""The worm audit: measurements of B-rep quality that trust nothing of the construction.

One solid, BRepCheck validity, edge tolerances, the STEP round trip, a watertight STL whose
volume matches the B-rep's, and the deviation of the faces from the analytic flank of eq. (22)
at random points. :func:`audit_worm` runs them with one set of criteria for ``build``, the
random-design script and the tests.
"""

from __future__ import annotations

import enum
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from OCP.Bnd import Bnd_Box
from OCP.BOPAlgo import BOPAlgo_CheckerSI
from OCP.BRep import BRep_Tool
from OCP.BRepBndLib import BRepBndLib
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
from OCP.BRepExtrema import BRepExtrema_DistShapeShape
from OCP.BRepTools import BRepTools
from OCP.BRepTopAdaptor import BRepTopAdaptor_FClass2d
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.gp import gp_Pnt, gp_Pnt2d
from OCP.TopAbs import TopAbs_FACE, TopAbs_IN, TopAbs_ON, TopAbs_SOLID
from OCP.TopoDS import TopoDS
from OCP.TopTools import TopTools_ListOfShape

from ..geometry.design import Design
from ..geometry.flank_samples import random_flank_points
from ..geometry.triangles import float32_welded, mesh_volume, open_edge_count
from . import step_io
from . import surfaces as sf
from .tessellation import tessellate


def self_intersects(shape) -> bool:
    """True when BOPAlgo_CheckerSI finds a self-interference in ``shape``."""
    args = TopTools_ListOfShape()
    args.Append(shape)
    checker = BOPAlgo_CheckerSI()
    checker.SetArguments(args)
    checker.SetRunParallel(True)
    checker.Perform()
    return bool(checker.HasErrors())


def distances_to_faces(shape, points: np.ndarray, box_margin: float = 0.05) -> np.ndarray:
    """Distance of each point to the nearest face of ``shape`` (trimmed face, not its surface).

    Candidate faces are those whose bounding box (grown by ``box_margin`` mm) holds the
    point; each candidate's surface is projected on and the foot accepted only if the face
    classifier puts its parameters inside the face. The nearest such foot bounds the distance
    from above; a point with no foot within ``box_margin`` (its nearest point is on an edge, or
    it lies off the worm) is measured exactly with BRepExtrema_DistShapeShape.

    One projector and one classifier per face are set up once and reused for every point
    (``GeomAPI_ProjectPointOnSurf.Init`` / ``Perform`` on the face's parameter range,
    ``BRepTopAdaptor_FClass2d``): constructing them per point re-sampled the B-spline surface
    and the face boundary each time, 4x slower in all.
    """
    faces, box_list = [], []
    for f in sf.subshapes(shape, TopAbs_FACE):
        face = TopoDS.Face_s(f)
        box = Bnd_Box()
        BRepBndLib.Add_s(face, box)
        box.Enlarge(box_margin)
        faces.append(face)
        box_list.append(box.Get())
    boxes = np.array(box_list)
    points = np.asarray(points, dtype=float)
    # candidate faces of every point at once: (points, faces) inside the grown boxes
    near = np.all(
        (points[:, None, :] >= boxes[None, :, :3]) & (points[:, None, :] <= boxes[None, :, 3:]),
        axis=-1,
    )
    projectors = {}

    def projector(k):
        if k not in projectors:
            proj = GeomAPI_ProjectPointOnSurf()
            proj.Init(BRep_Tool.Surface_s(faces[k]), *BRepTools.UVBounds_s(faces[k]))
            projectors[k] = proj, BRepTopAdaptor_FClass2d(faces[k], 1e-7)
        return projectors[k]

    out = np.full(len(points), np.inf)
    for i, p in enumerate(points):
        gp = gp_Pnt(*map(float, p))
        for k in np.flatnonzero(near[i]):
            proj, inside = projector(k)
            proj.Perform(gp)
            if proj.NbPoints() == 0:
                continue
            if inside.Perform(gp_Pnt2d(*proj.LowerDistanceParameters())) in (TopAbs_IN, TopAbs_ON):
                out[i] = min(out[i], proj.LowerDistance())
        if not out[i] <= box_margin:
            ext = BRepExtrema_DistShapeShape(BRepBuilderAPI_MakeVertex(gp).Vertex(), shape)
            out[i] = ext.Value()
    return out


def max_flank_deviation(design: Design, worm_shape, n: int = 1000, seed: int = 0) -> float:
    """Largest distance (mm) from ``n`` random analytic points per flank to the worm faces."""
    pts, _ = random_flank_points(design, n, seed)
    return float(distances_to_faces(worm_shape, pts).max())


MAX_DEVIATION_MM = 1e-3
"""Largest allowed distance of an analytic working-flank point from the worm faces, mm."""

STEP_SHIFT_MM = 1e-4
"""Mean face shift (mm) the STEP round trip may cause: ``|dV| <= STEP_SHIFT_MM x area``.

Scale-free like the STL bound: a 2 mm roller on a 10^6 mm^3 worm re-read 1.02e-6 relative
smaller, a mean face shift of 1.6e-5 mm with converged integration.
"""


@dataclass(frozen=True)
class WormAudit:
    """What :func:`audit_worm` measured (``None``: that check was not asked for).

    Attributes:
        solids: Solids in the shape (must be 1).
        valid: BRepCheck_Analyzer verdict.
        max_tolerance_mm: Largest vertex/edge/face tolerance; a wrong boolean shows as mm.
        volume_mm3: B-rep volume.
        area_mm2: B-rep surface area.
        face_count: Faces of the B-rep.
        max_flank_deviation_mm: Largest distance of the random analytic flank points.
        flank_points: Random analytic points measured (both flanks).
        step_solids: Solids read back from STEP.
        step_volume_mm3: Their volume.
        stl_tolerance_mm: Linear deflection the checked triangulation was made at, mm.
        stl_triangles: Its triangle count.
        stl_open_edges: Directed edges without one opposite twin (0: watertight).
        stl_volume_mm3: Its enclosed volume.
        self_intersects: BOPAlgo_CheckerSI verdict.
        failures: One line per failed criterion; empty when the worm is sound.
        triangulation: ``(vertices (n, 3), triangles (m, 3))`` of the checked
            :class:`WormMesh` (in ``rollerworm build``, the one its mesh files hold).
    """

    solids: int
    valid: bool
    max_tolerance_mm: float
    volume_mm3: float
    area_mm2: float
    face_count: int
    max_flank_deviation_mm: float
    flank_points: int
    step_solids: int | None = None
    step_volume_mm3: float | None = None
    stl_tolerance_mm: float | None = None
    stl_triangles: int | None = None
    stl_open_edges: int | None = None
    stl_volume_mm3: float | None = None
    self_intersects: bool | None = None
    failures: tuple[str, ...] = ()
    triangulation: tuple | None = None

    @property
    def passed(self) -> bool:
        """Every criterion asked for holds."""
        return not self.failures

    @property
    def step_volume_bound_mm3(self) -> float:
        """Largest allowed STEP round-trip volume change, ``STEP_SHIFT_MM x area``."""
        return STEP_SHIFT_MM * self.area_mm2

    @property
    def stl_volume_bound_mm3(self) -> float | None:
        """Largest allowed STL volume difference, ``deflection x area``.

        Every node lies on the faces and every triangle within the deflection of them, so the
        enclosed volumes differ by at most that slab.
        """
        return None if self.stl_tolerance_mm is None else self.stl_tolerance_mm * self.area_mm2

    def with_mesh(self, mesh: WormMesh) -> WormAudit:
        """This audit with the triangulation checked: watertight, and its volume within
        ``mesh.tolerance_mm x area`` of the B-rep's (:attr:`stl_volume_bound_mm3`).

        Raises:
            ValueError: The audit has a triangulation checked already.
        """
        if self.stl_tolerance_mm is not None:
            raise ValueError("the audit has checked a triangulation already")
        failures = list(self.failures)
        if mesh.open_edges:
            failures.append(f"STL not watertight: {mesh.open_edges} open edges")
        bound = mesh.tolerance_mm * self.area_mm2
        if not abs(mesh.volume_mm3 - self.volume_mm3) <= bound:
            failures.append(
                f"STL volume {mesh.volume_mm3:.6g} vs B-rep {self.volume_mm3:.6g} mm^3, "
                f"more than deflection x area = {bound:.4g} mm^3 apart"
            )
        return replace(
            self,
            stl_tolerance_mm=mesh.tolerance_mm,
            stl_triangles=int(len(mesh.triangles)),
            stl_open_edges=mesh.open_edges,
            stl_volume_mm3=mesh.volume_mm3,
            failures=tuple(failures),
            triangulation=(mesh.vertices, mesh.triangles),
        )

    def figures(self) -> dict:
        """The measured values as a flat, JSON-ready dict (no triangulation)."""
        out = {k: v for k, v in self.__dict__.items() if k not in ("triangulation", "failures")}
        out.update(
            step_volume_bound_mm3=self.step_volume_bound_mm3,
            stl_volume_bound_mm3=self.stl_volume_bound_mm3,
            passed=self.passed,
            failures=list(self.failures),
        )
        return out


@dataclass(frozen=True)
class WormMesh:
    """The one triangulation of a worm: the audit checks it and the mesh files are written
    from it (``rollerworm build`` meshes its worm once).

    Attributes:
        tolerance_mm: Linear deflection BRepMesh was asked for, mm.
        vertices: (n, 3) vertex coordinates in S1, mm (float32 values, see
            :func:`~rollerworm.cad.tessellation.tessellate`).
        triangles: (m, 3) vertex indices, outward winding.
        open_edges: Directed edges without one opposite twin once the mesh is stored as an STL
            file stores it (float32 corners) and welded back as a reader does (0: watertight).
        volume_mm3: Enclosed volume of that stored mesh, mm^3.
    """

    tolerance_mm: float
    vertices: np.ndarray
    triangles: np.ndarray
    open_edges: int
    volume_mm3: float


def mesh_worm(shape, tolerance: float, parallel: bool = True) -> WormMesh:
    """Triangulate a worm once for the audit and every mesh file.

    One deflection serves both: the writers need ``tolerance`` (``stl_tolerance``), and the
    audit's STL criterion ``|V_mesh - V_brep| <= deflection x area`` holds for a mesh of any
    deflection as long as the bound uses the deflection the mesh was made at
    (:attr:`WormMesh.tolerance_mm`, which :meth:`WormAudit.with_mesh` uses), so the audit needs
    no triangulation of its own; a finer one would only tighten its bound at 2x the BRepMesh
    time per halving.

    Args:
        shape: The worm (``TopoDS_Shape``) in S1.
        tolerance: Linear deflection, mm.
        parallel: See :func:`~rollerworm.cad.tessellation.tessellate`.
    """
    v, t = tessellate(shape, tolerance, parallel=parallel)
    # as the STL file stores it (float32 corners) and a reader welds it back
    v32, t32 = float32_welded(v, t)
    return WormMesh(
        float(tolerance), v, t, open_edge_count(t32), mesh_volume(v32.astype(float), t32)
    )


class AuditPart(enum.Enum):
    """The B-rep measurements of :func:`audit_worm` that need nothing but the shape (and the
    design), each of which may run on its own, in either process of ``rollerworm build``.

    ``TOPOLOGY``: solids, BRepCheck validity, largest tolerance, faces; ``VOLUME``;
    ``AREA``; ``FLANK``: the deviation from the analytic flank at random points.
    """

    TOPOLOGY = "topology"
    VOLUME = "volume"
    AREA = "area"
    FLANK = "flank"


def measure_part(
    part: AuditPart, design: Design, shape, flank_points: int = 1000, seed: int = 0
) -> dict[str, Any]:
    """One part of the audit's B-rep measurements, as the fields of :class:`WormAudit` it
    fills (serial OCCT calls only).

    Args:
        part: Which measurement.
        design: The drive the worm was built for.
        shape: The worm (``TopoDS_Shape``) in the worm frame S1.
        flank_points: Random analytic points per flank (``FLANK``).
        seed: Seed of those points (``FLANK``).
    """
    if part is AuditPart.TOPOLOGY:
        return dict(
            solids=len(sf.subshapes(shape, TopAbs_SOLID)),
            valid=sf.is_valid(shape),
            max_tolerance_mm=sf.max_tolerance(shape),
            face_count=sf.face_count(shape),
        )
    if part is AuditPart.VOLUME:
        return dict(volume_mm3=sf.volume(shape))
    if part is AuditPart.AREA:
        return dict(area_mm2=sf.area(shape))
    pts, _ = random_flank_points(design, flank_points, seed)
    return dict(
        max_flank_deviation_mm=float(distances_to_faces(shape, pts).max()),
        flank_points=len(pts),
    )


def audit_of(figures: dict[str, Any]) -> WormAudit:
    """The audit of the B-rep measurements of every :class:`AuditPart` (:func:`measure_part`),
    with the failures they show (no STEP, self-intersection or mesh check)."""
    failures = []
    if figures["solids"] != 1:
        failures.append(f"{figures['solids']} solids instead of one")
    if not figures["valid"]:
        failures.append("BRepCheck finds the shape invalid")
    dev = figures["max_flank_deviation_mm"]
    if not dev <= MAX_DEVIATION_MM:
        failures.append(f"flank deviation {dev * 1000:.3f} um > {MAX_DEVIATION_MM * 1000:g} um")
    return WormAudit(**figures, failures=tuple(failures))


def audit_worm(
    design: Design,
    shape,
    *,
    flank_points: int = 1000,
    seed: int = 0,
    step: bool | str | Path = False,
    stl_tolerance: float | None = None,
    self_intersection: bool = False,
    mesh: WormMesh | None = None,
) -> WormAudit:
    """Measure a worm B-rep against every soundness criterion.

    Criteria: exactly one solid; BRepCheck valid; the flank within :data:`MAX_DEVIATION_MM` of
    ``flank_points`` random analytic points per flank; with ``step``, one solid read back whose
    volume is within :data:`STEP_SHIFT_MM` x area; with ``stl_tolerance`` or ``mesh``, a
    watertight triangulation whose volume is within deflection x area
    (:meth:`WormAudit.with_mesh`); with ``self_intersection``, no self-interference
    (BOPAlgo_CheckerSI, the slowest check).

    Without a triangulation the audit uses only serial OCCT calls (BRepCheck, the integrals,
    the projections, the STEP round trip), so it may run in a forked child
    (:mod:`rollerworm.parallel.fork`) and get its mesh checks there after, with
    :meth:`WormAudit.with_mesh`.

    Args:
        design: The drive the worm was built for.
        shape: The worm (``TopoDS_Shape``) in the worm frame S1.
        flank_points: Random analytic points per flank.
        seed: Seed of those points.
        step: ``True`` writes a temporary STEP file and reads it back; a path reads back that
            (already written) file; ``False`` skips the round trip.
        stl_tolerance: Linear deflection of the triangulation checked, mm; ``None`` skips it
            (unless ``mesh`` is given). The triangulation is made with :func:`mesh_worm`.
        self_intersection: Also run BOPAlgo_CheckerSI.
        mesh: A triangulation of ``shape`` made already (:func:`mesh_worm`, e.g. the one the
            STL, 3MF and GLB files are written from), checked instead of making one;
            ``stl_tolerance`` is then ignored, the mesh's own deflection counts.

    Returns:
        The :class:`WormAudit`.
    """
    figures: dict[str, Any] = {}
    for part in AuditPart:
        figures.update(measure_part(part, design, shape, flank_points, seed))
    out = dict(figures)
    failures = list(audit_of(figures).failures)
    volume, area = figures["volume_mm3"], figures["area_mm2"]
    if step is not False:
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "worm.step" if step is True else Path(step)
            if step is True:
                step_io.write_part_step(path, shape, "worm")
            back = step_io.step_solids(path)
        out["step_solids"] = len(back)
        out["step_volume_mm3"] = step_io.volume_of(back)
        bound = STEP_SHIFT_MM * area
        if len(back) != 1 or not abs(out["step_volume_mm3"] - volume) <= bound:
            failures.append(
                f"STEP round trip: {len(back)} solids, volume "
                f"{out['step_volume_mm3']:.6g} vs {volume:.6g} mm^3, more than "
                f"{STEP_SHIFT_MM:g} mm x area = {bound:.4g} mm^3 apart"
            )
    if self_intersection:
        out["self_intersects"] = self_intersects(shape)
        if out["self_intersects"]:
            failures.append("BOPAlgo_CheckerSI finds a self-intersection")
    audit = WormAudit(**out, failures=tuple(failures))
    if mesh is None and stl_tolerance is not None:
        mesh = mesh_worm(shape, stl_tolerance)
    return audit if mesh is None else audit.with_mesh(mesh)
