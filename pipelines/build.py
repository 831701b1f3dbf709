"""Every file of ``rollerworm build``: solids as STEP/STL/GLB/3MF, the preview and ``report.json``.

Files and their frames (frames in :mod:`rollerworm.cad.model`), all in mm:

* ``worm.step`` (S1): one product ``worm``, coloured; ``wheel.step`` (S2): assembly ``wheel``
  of ``disk``, ``roller_01`` .., ``pin_01`` ..; ``assembly.step`` (Sn, at ``phi1``):
  assembly ``drive`` of the instances ``worm`` and ``wheel``.
* ``worm.stl``, ``wheel.stl`` (the disk with its hub), ``roller.stl``, ``pin.stl``: one closed
  mesh each, every part once, on the 3D printer's build plate in its print orientation
  (:mod:`rollerworm.pipelines.print_layout`: the worm standing on an end face, the disk on the face
  the rollers stand on, roller and pin on an end face); ``report.json`` ``print_parts`` says how
  many of each to print.
* ``worm.3mf`` (S1), ``wheel.3mf`` (S2), ``assembly.3mf`` (Sn, at ``phi1``): one named mesh
  object per part (``worm``, ``disk``, ``roller_01`` .., ``pin_01`` ..), unit millimeter, each
  a separate build item, so a slicer lists the printable parts one by one.
* ``assembly.glb`` (Sn, at ``phi1``): root node ``drive`` turning Sn's z axis to glTF's +y;
  under it one node and one closed mesh per part, named as in STEP, each mesh in its part's
  frame (S1, S2) and placed by its node; materials named by part kind (``worm``, ``disk``,
  ``roller``, ``pin``).
* ``preview.png`` and ``report.json``.

All meshes use the ``stl_tolerance`` deflection, and each part is meshed once: the worm's one
triangulation (:func:`rollerworm.cad.audit.mesh_worm`) is what the audit checks and what the
STL, 3MF and GLB files hold, the wheel's meshes serve all three formats too (the preview alone
draws its own coarse meshes). A forked child process audits the worm's B-rep, draws the
preview and writes the STEP files while this one meshes the parts and writes the mesh files
(:mod:`rollerworm.parallel.fork`; the design rules and the worm's grooves run in a child too,
while this process loads OCP; BLAS keeps to one thread per process,
:mod:`rollerworm.parallel.blas`). Every file is written atomically and
``report.json`` last, so a folder without it is not a finished build. A file that cannot be
written completely (full disk, I/O error) raises :class:`~rollerworm.export.atomic.OutputError`
after every file of the build is removed from ``out``: no file is left under a final name.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..export.atomic import OutputError
from ..export.folder import ensure_writable_dir, locked_dir
from ..export.glb import write_glb
from ..export.json_file import write_json
from ..export.mesh_part import MeshPart
from ..export.png import png_of_rgb, write_png
from ..export.step import write_assembly, write_step_shape
from ..export.stl import write_stl
from ..export.threemf import write_3mf
from ..geometry.groove import section_grooves
from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from ..geometry.summary import describe
from ..parallel import fork
from ..parallel.allocator import loose_allocator, release_freed_memory, steady_allocator
from ..parallel.blas import one_blas_thread
from .print_layout import on_plate

if TYPE_CHECKING:  # OCP loads only once the design rules run (write_build)
    from ..cad.audit import WormMesh

DEFAULT_FORMATS = ("step", "stl", "glb")  # of "step", "stl", "3mf", "glb"
MESH_FORMATS = {"stl", "3mf", "glb"}
DEVIATION_POINTS = 150  # random analytic points per flank measured in every build


def build_steps(formats) -> list[str]:
    """Names of the stages :func:`write_build` reports to its progress callback, in order
    (``mesh``: the worm and wheel triangulations, with any mesh format)."""
    mesh = ["mesh"] if set(formats) & MESH_FORMATS else []
    return ["design", "worm", "wheel", *mesh, "checks"] + sorted(formats) + ["preview", "report"]


def build_files(formats) -> list[str]:
    """Names of the files :func:`write_build` writes for ``formats``, in writing order."""
    per_format = {
        "step": ["worm.step", "wheel.step", "assembly.step"],
        "stl": ["worm.stl", "wheel.stl", "roller.stl", "pin.stl"],
        "3mf": ["worm.3mf", "wheel.3mf", "assembly.3mf"],
        "glb": ["assembly.glb"],
    }
    return (
        ["preview.png"]
        + [n for f, group in per_format.items() if f in formats for n in group]
        + ["report.json"]
    )


def write_build(
    params: DriveParams,
    out: str | Path,
    phi1_deg: float = 0.0,
    stl_tolerance: float = 0.01,
    formats=DEFAULT_FORMATS,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Build the solids and write every file of a build; returns the report.

    The design is resolved and the solids built before ``out`` is created, so a design the
    rules or the CAD refuse leaves no folder.

    Args:
        params: Validated drive parameters.
        out: Output folder, mm units in every file.
        phi1_deg: Worm angle of the assembly, degrees (checked by the caller).
        stl_tolerance: Linear tessellation tolerance, mm (checked by the caller).
        formats: Any of ``"step"``, ``"stl"``, ``"3mf"``, ``"glb"``.
        progress: Called with the name of each finished stage (see :func:`build_steps`).

    Returns:
        The contents of ``report.json``.

    Raises:
        DesignError: Invalid design, or an output folder that cannot be written.
        OutputError: A file could not be written completely; every file of the build has
            been removed from ``out``.
    """
    timings, t0 = {}, time.perf_counter()
    start = t0

    def done(name):
        nonlocal start
        timings[f"{name}_s"] = round(time.perf_counter() - start, 3)
        start = time.perf_counter()
        if progress:
            progress(name)

    # glibc keeps the numpy temporaries of the design rules, the grooves and the worm's faces
    # in its heap instead of mapping each afresh (the child inherits it): a build of the sample
    # faulted 120,000 pages in, not 210,000; loose again before the meshing (_write). Set for
    # the build alone: the check kept 11 MiB more at its peak so (439 against 428 MiB)
    steady_allocator()
    with one_blas_thread():
        # the design rules and the worm's grooves (numpy) on the other core, while OCP loads
        job = fork.start(partial(design_and_grooves, params))
        from ..cad.model import build

        design, grooves = job.join()
        done("design")
        summary = fork.start(partial(describe, design))  # the report's summary, meanwhile
        try:
            model = build(design, phi1_deg, grooves)
            done("worm_and_wheel")
            with locked_dir(out, "rollerworm.pipelines.build.write_build"):
                return _write(
                    model,
                    summary,
                    out,
                    phi1_deg,
                    stl_tolerance,
                    formats,
                    timings,
                    t0,
                    done,
                    progress,
                )
        finally:
            summary.discard()  # reaps the child when the build failed before it was needed


def design_and_grooves(params: DriveParams):
    """The resolved design and its worm sections' sampled grooves (numpy only: the work a
    forked child does while this process loads OCP)."""
    design = resolve(params)
    return design, section_grooves(design)


def _write(
    model, summary, out, phi1_deg, stl_tolerance, formats, timings, t0, done, progress
) -> dict:
    """Every file of :func:`write_build` once the solids exist; returns the report.

    Two branches on the two cores. This process meshes the worm once on OCCT's thread pool
    (:func:`~rollerworm.cad.audit.mesh_worm`, 2 s of CPU on the sample), meshes the wheel and
    writes the STL, 3MF and GLB files from those meshes; a forked child draws the preview
    (1.0 s) and writes ``assembly.step`` (0.35 s). The work that needs only the B-rep solids and
    may run in either process, the worm's B-rep audit (1.2 s) and the other two STEP files
    (0.3 s), is a :class:`~rollerworm.parallel.fork.TaskQueue` both processes take tasks from
    once their own branch is done, so neither waits for the other while work is left, whatever
    the machine's load (``timings["parent_tasks"]``: how many of them ran here). The mesh
    checks are then added to the B-rep audit (:meth:`~rollerworm.cad.audit.WormAudit.with_mesh`).
    """
    # created only once the solids exist: a design the CAD refuses leaves no folder
    out = ensure_writable_dir(out)
    report_path = out / "report.json"
    report_path.unlink(missing_ok=True)  # a stale report must not vouch for new files
    if progress:
        progress("wheel")
    names = build_files(formats)
    from ..cad.audit import AuditPart, audit_of

    try:
        tasks = _shared_tasks(out, model, phi1_deg, formats)
        queue = fork.task_queue(len(tasks))
        try:
            # the steady thresholds (write_build) kept the worm's freed temporaries in the
            # heap, and would keep BRepMesh's threads' too: loose, the
            # meshing peaks at 373-390 MiB, not 379-406 (glibc's own thresholds: 381-398; with
            # a trim threshold of 32 MiB 377-408, of 128 KiB 371-388 and 30,000 more faults)
            loose_allocator()
            side = fork.start(partial(_side_branch, out, model, queue, tasks, formats))
            try:
                mesh_figures = _write_meshes(out, model, stl_tolerance, formats, done)
                # BRepMesh's threads leave tens of MiB freed in their malloc arenas: trimmed
                # first, the B-rep audit fits under the meshing's peak (448 MiB untrimmed
                # against 432 MiB on the sample)
                release_freed_memory()
                results, seconds = _run_claimed(queue, tasks)
            finally:
                side_results, side_seconds = side.join()
        finally:
            queue.close()
        timings["parent_tasks"] = int(seconds["claimed"])  # of len(tasks); the child ran the rest
        results.update(side_results)
        for name in ("checks", "preview", "step"):  # wherever they ran
            if name in seconds or name in side_seconds:
                timings[f"{name}_s"] = round(seconds.get(name, 0) + side_seconds.get(name, 0), 3)
                if progress:
                    progress(name)
        audit = audit_of({k: v for p in AuditPart for k, v in results[p.value].items()})
        figures = _report_figures(audit, model, results["wheel"])
        if mesh_figures.mesh is not None:
            audit = audit.with_mesh(mesh_figures.mesh)
        figures["worm_audit"] = audit.figures()
        figures.update(mesh_figures.figures)
        timings["total_s"] = round(time.perf_counter() - t0, 3)
        report = {**summary.join(), **figures, "files": names, "timings": timings}
        write_json(report_path, report)
    except OutputError:
        for name in names:
            (out / name).unlink(missing_ok=True)
        raise
    if progress:
        progress("report")
    return report


@dataclass(frozen=True)
class Task:
    """One piece of the work either process of :func:`_write` may run.

    Attributes:
        stage: The stage its seconds count to (``checks``, ``step``).
        key: Its result's key (unique).
        work: The work (serial OCCT calls only: the child may run it).
    """

    stage: str
    key: str
    work: Callable[[], Any]


def _shared_tasks(out: Path, model, phi1_deg: float, formats) -> list[Task]:
    """The work either process of :func:`_write` may run, longest first: the parts of the
    worm's B-rep audit (:class:`~rollerworm.cad.audit.AuditPart`, 0.05 to 0.5 s each on the
    sample), the wheel's figures and, with ``"step"`` in ``formats``, the worm's and the
    wheel's STEP files. In pieces, so the two processes finish within a piece of each other.
    ``assembly.step`` is the child's alone (:func:`_side_branch`): written here, after the
    meshes, it raised this process's peak memory by 18 MiB."""
    from ..cad.audit import AuditPart, measure_part

    shape = model.worm_solid.shape

    def audit(part: AuditPart) -> Task:
        work = partial(measure_part, part, model.design, shape, DEVIATION_POINTS)
        return Task("checks", part.value, work)

    tasks = [audit(AuditPart.VOLUME), audit(AuditPart.FLANK)]
    if "step" in formats:
        tasks.append(
            Task("step", "worm.step", partial(write_step_shape, out / "worm.step", shape, "worm"))
        )
    tasks += [
        audit(AuditPart.AREA),
        Task("checks", "wheel", partial(_wheel_figures, model, phi1_deg)),
    ]
    if "step" in formats:
        tasks.append(
            Task(
                "step", "wheel.step", partial(write_assembly, out / "wheel.step", model.wheel_tree)
            )
        )
    return tasks + [audit(AuditPart.TOPOLOGY)]


def _run_claimed(queue: fork.TaskQueue, tasks: list[Task]) -> tuple[dict, dict[str, float]]:
    """Run the tasks this process claims from ``queue`` until none is left: ``(results by
    task key, seconds by stage)`` (``seconds["claimed"]``: how many tasks ran here)."""
    results: dict[str, Any] = {}
    seconds = {"claimed": 0.0}
    while (k := queue.claim()) is not None:
        task = tasks[k]
        start = time.perf_counter()
        results[task.key] = task.work()
        seconds[task.stage] = seconds.get(task.stage, 0.0) + time.perf_counter() - start
        seconds["claimed"] += 1
    return results, seconds


def _report_figures(audit, model, wheel: dict) -> dict:
    """The solids' figures of ``report.json`` from the worm's audit and the wheel's figures."""
    return {
        "worm_volume_mm3": audit.volume_mm3,
        "worm_face_count": audit.face_count,
        "worm_valid": audit.valid,
        "worm_max_tolerance_mm": audit.max_tolerance_mm,
        "groove_bottom_min_radius_mm": model.worm_solid.bottom_min_radius,
        "split_neck_radius_mm": model.worm_solid.neck_radius,
        "worm_construction": model.worm_solid.construction,
        "max_flank_deviation_mm": audit.max_flank_deviation_mm,
        "max_flank_deviation_points": audit.flank_points,
        **wheel,
    }


def _wheel_figures(model, phi1_deg: float) -> dict:
    """The wheel's and the assembly's figures of ``report.json``."""
    from ..cad import surfaces as sf

    parts, design = model.wheel_parts, model.design
    return {
        "wheel_disk_volume_mm3": sf.volume(parts.disk),
        "roller_volume_mm3": sf.volume(parts.rollers[0]),
        "pin_volume_mm3": sf.volume(parts.pins[0]),
        "wheel_face_count": sum(sf.face_count(s) for _, s in parts.named()),
        "wheel_solid_count": len(parts.named()),
        "assembly_phi1_deg": phi1_deg,
        "assembly_phi2_deg": math.degrees(design.hand * design.i21 * math.radians(phi1_deg)),
    }


def _side_branch(out: Path, model, queue: fork.TaskQueue, tasks, formats) -> tuple[dict, dict]:
    """The child's branch of :func:`_write`: ``preview.png`` and, with ``"step"`` in
    ``formats``, ``assembly.step``, then the tasks it claims from ``queue``; returns
    :func:`_run_claimed`'s ``(results, seconds)`` with the seconds of its own work.

    Runs in the child of :func:`rollerworm.parallel.fork.start`: serial OCCT calls only.
    """
    from ..figures.preview import preview_image

    start = time.perf_counter()
    write_png(out / "preview.png", png_of_rgb(preview_image(model, parallel=False)))
    preview = time.perf_counter() - start
    if "step" in formats:
        write_assembly(out / "assembly.step", model.assembly_tree)
    step = time.perf_counter() - start - preview
    results, seconds = _run_claimed(queue, tasks)
    seconds["preview"] = preview
    if "step" in formats:
        seconds["step"] = seconds.get("step", 0.0) + step
    return results, seconds


@dataclass(frozen=True)
class MeshFigures:
    """What :func:`_write_meshes` made besides the files.

    Attributes:
        mesh: The worm's one triangulation (``None`` when no mesh format was asked for).
        figures: The STL figures of ``report.json`` (``worm_stl_triangles`` ..).
    """

    mesh: WormMesh | None
    figures: dict


def _write_meshes(
    out: Path, model, tolerance: float, formats, done: Callable[[str], None]
) -> MeshFigures:
    """Mesh the worm once and the wheel once at ``tolerance`` (mm) and write the STL, 3MF and
    GLB files of ``formats`` (see :func:`build_files`) from those meshes."""
    if not set(formats) & MESH_FORMATS:
        return MeshFigures(None, {})
    from ..cad.audit import mesh_worm
    from ..cad.wheel import wheel_meshes as meshes_of

    parts = model.wheel_parts
    figures: dict[str, Any] = {}
    worm = mesh_worm(model.worm_solid.shape, tolerance)
    worm_mesh = mesh_part("worm", worm.vertices, worm.triangles)
    wheel_meshes = [mesh_part(*m) for m in meshes_of(parts, tolerance)]
    done("mesh")
    if "stl" in formats:
        figures["worm_stl_triangles"] = int(len(worm.triangles))
        figures["worm_stl_volume_mm3"] = worm.volume_mm3
        # each printable part once, on the build plate (rules: rollerworm.pipelines.print_layout)
        disk, roller, pin = wheel_meshes[0], wheel_meshes[1], wheel_meshes[1 + len(parts.rollers)]
        for name, mesh in (
            ("worm.stl", worm_mesh),
            ("wheel.stl", disk),
            ("roller.stl", roller),
            ("pin.stl", pin),
        ):
            write_stl(out / name, on_plate(mesh.vertices), mesh.triangles)
        figures["print_parts"] = {
            "worm.stl": 1,
            "wheel.stl": 1,
            "roller.stl": len(parts.rollers),
            "pin.stl": len(parts.pins),
        }
        done("stl")
    at = model.placements
    placed = [replace(worm_mesh, placement=at["worm"])] + [
        replace(m, placement=at["wheel"]) for m in wheel_meshes
    ]
    if "3mf" in formats:
        write_3mf(out / "worm.3mf", [worm_mesh])
        write_3mf(out / "wheel.3mf", wheel_meshes)
        write_3mf(out / "assembly.3mf", placed)
        done("3mf")
    if "glb" in formats:
        write_glb(out / "assembly.glb", placed, root="drive")
        done("glb")
    return MeshFigures(worm, figures)


def mesh_part(name: str, vertices: np.ndarray, triangles: np.ndarray) -> MeshPart:
    """The named part's mesh with its kind and colour (:mod:`rollerworm.cad.assembly`)."""
    from ..cad.assembly import part_linear_rgb
    from ..cad.colours import part_kind

    return MeshPart(name, part_kind(name), part_linear_rgb(name), vertices, triangles)
