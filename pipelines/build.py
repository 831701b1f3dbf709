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

All meshes use the ``stl_tolerance`` deflection. The preview and the STEP files are written by
a forked child process while this one audits the worm and writes the meshes
(:mod:`rollerworm.parallel.fork`; the design rules run in a child too, while this process loads
OCP). Every file is written atomically and
``report.json`` last, so a folder without it is not a finished build. A file that cannot be
written completely (full disk, I/O error) raises :class:`~rollerworm.export.atomic.OutputError`
after every file of the build is removed from ``out``: no file is left under a final name.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import replace
from functools import partial
from pathlib import Path

import numpy as np

from ..export.atomic import OutputError
from ..export.folder import ensure_writable_dir
from ..export.glb import write_glb
from ..export.json_file import write_json
from ..export.mesh_part import MeshPart
from ..export.png import write_png
from ..export.step import write_assembly, write_step_shape
from ..export.stl import write_stl
from ..export.threemf import write_3mf
from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from ..geometry.summary import describe
from ..parallel import fork
from .print_layout import on_plate

DEFAULT_FORMATS = ("step", "stl", "glb")  # of "step", "stl", "3mf", "glb"
MESH_FORMATS = {"stl", "3mf", "glb"}
DEVIATION_POINTS = 150  # random analytic points per flank measured in every build


def build_steps(formats) -> list[str]:
    """Names of the stages :func:`write_build` reports to its progress callback, in order."""
    return ["design", "worm", "wheel", "checks"] + sorted(formats) + ["preview", "report"]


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

    job = fork.start(partial(resolve, params))  # the design rules run on the other core
    from ..cad.model import build  # while OCP loads here

    design = job.join()
    done("design")
    summary = fork.start(partial(describe, design))  # the report's summary, meanwhile
    try:
        model = build(design, phi1_deg)
        done("worm_and_wheel")
        return _write(
            model, summary, out, phi1_deg, stl_tolerance, formats, timings, t0, done, progress
        )
    finally:
        summary.discard()  # reaps the child when the build failed before it was needed


def _write(
    model, summary, out, phi1_deg, stl_tolerance, formats, timings, t0, done, progress
) -> dict:
    """Every file of :func:`write_build` once the solids exist; returns the report."""
    design = model.design
    # created only once the solids exist: a design the CAD refuses leaves no folder
    out = ensure_writable_dir(out)
    report_path = out / "report.json"
    report_path.unlink(missing_ok=True)  # a stale report must not vouch for new files
    if progress:
        progress("wheel")
    names = build_files(formats)
    try:
        # the preview and the STEP files need only the solids: a child writes them meanwhile
        side = fork.start(partial(_write_preview_and_step, out, model, formats))
        try:
            audit, figures = _checks(design, model, phi1_deg, stl_tolerance, formats)
            done("checks")
            _write_meshes(out, model, audit, stl_tolerance, formats, figures, done)
        finally:
            side_timings = side.join()
        for name, seconds in side_timings.items():  # the child's stages, as they ran there
            timings[f"{name}_s"] = seconds
            if progress:
                progress(name)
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


def _checks(design, model, phi1_deg: float, stl_tolerance: float, formats):
    """The worm audit and the solids' figures of ``report.json``: ``(audit, figures)``."""
    from ..cad import surfaces as sf
    from ..cad.audit import audit_worm

    worm, parts = model.worm_solid.shape, model.wheel_parts
    meshes = bool(set(formats) & MESH_FORMATS)
    audit = audit_worm(
        design, worm, flank_points=DEVIATION_POINTS, stl_tolerance=stl_tolerance if meshes else None
    )
    return audit, {
        "worm_volume_mm3": audit.volume_mm3,
        "worm_face_count": audit.face_count,
        "worm_valid": audit.valid,
        "worm_max_tolerance_mm": audit.max_tolerance_mm,
        "groove_bottom_min_radius_mm": model.worm_solid.bottom_min_radius,
        "split_neck_radius_mm": model.worm_solid.neck_radius,
        "max_flank_deviation_mm": audit.max_flank_deviation_mm,
        "max_flank_deviation_points": audit.flank_points,
        "wheel_disk_volume_mm3": sf.volume(parts.disk),
        "roller_volume_mm3": sf.volume(parts.rollers[0]),
        "pin_volume_mm3": sf.volume(parts.pins[0]),
        "wheel_face_count": sum(sf.face_count(s) for _, s in parts.named()),
        "wheel_solid_count": len(parts.named()),
        "assembly_phi1_deg": phi1_deg,
        "assembly_phi2_deg": math.degrees(design.hand * design.i21 * math.radians(phi1_deg)),
        "worm_audit": audit.figures(),
    }


def _write_preview_and_step(out: Path, model, formats) -> dict[str, float]:
    """Write ``preview.png`` and, with ``"step"`` in ``formats``, the STEP files; returns the
    seconds of each stage (``preview``, ``step``).

    Runs in the child of :func:`rollerworm.parallel.fork.start`: serial OCCT calls only.
    """
    from ..figures.canvas import png_bytes
    from ..figures.preview import DPI, preview_figure

    start, seconds = time.perf_counter(), {}
    write_png(out / "preview.png", png_bytes(preview_figure(model, parallel=False), dpi=DPI))
    seconds["preview"] = round(time.perf_counter() - start, 3)
    if "step" in formats:
        start = time.perf_counter()
        write_step_shape(out / "worm.step", model.worm_solid.shape, "worm")
        write_assembly(out / "wheel.step", model.wheel_tree)
        write_assembly(out / "assembly.step", model.assembly_tree)
        seconds["step"] = round(time.perf_counter() - start, 3)
    return seconds


def _write_meshes(
    out: Path, model, audit, tolerance: float, formats, figures: dict, done: Callable[[str], None]
) -> None:
    """Write the STL, 3MF and GLB files of ``formats`` (see :func:`build_files`); the STL
    figures go into ``figures``."""
    if not set(formats) & MESH_FORMATS:
        return
    from ..cad.wheel import wheel_meshes as meshes_of

    parts = model.wheel_parts
    worm_mesh = mesh_part("worm", *audit.triangulation)
    wheel_meshes = [mesh_part(*m) for m in meshes_of(parts, tolerance)]
    if "stl" in formats:
        figures["worm_stl_triangles"] = audit.stl_triangles
        figures["worm_stl_volume_mm3"] = audit.stl_volume_mm3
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


def mesh_part(name: str, vertices: np.ndarray, triangles: np.ndarray) -> MeshPart:
    """The named part's mesh with its kind and colour (:mod:`rollerworm.cad.assembly`)."""
    from ..cad.assembly import part_kind, part_linear_rgb

    return MeshPart(name, part_kind(name), part_linear_rgb(name), vertices, triangles)
