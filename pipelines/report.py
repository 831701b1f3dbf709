"""The pipeline of ``rollerworm report``: one self-contained ``report.html`` of a design.

What the page holds, and where it comes from:

* the 3D view: the assembly built by :func:`rollerworm.cad.model.build`, meshed at
  :data:`VIEW_TOLERANCE` and embedded as a GLB (also written as ``assembly.glb``);
* the design table (:func:`rollerworm.geometry.design.key_values`), limits and warnings
  (:func:`rollerworm.geometry.summary.describe`);
* the check's verdict: the mesh cycle of that same worm's B-rep
  (:func:`rollerworm.checker.cycle.check`) under the given errors;
* the meshing analysis, the tca (nominal beside the errors), and with a torque the load and
  the stiffness loop: each command's own pipeline writes its own files into a sub-folder
  (``analyze/``, ``tca/``, ``load/``, ``stiffness/``), and the page shows their pictures and
  figures; with a tolerance file, ``tolerance/`` too. Their pictures are drawn at
  :data:`FIGURE_DPI`, the page's width, where the commands draw theirs at 130 dpi.

The analyses are numpy and matplotlib only, so they run in a forked child
(:mod:`rollerworm.parallel.fork`) while this process builds, meshes and checks the solids
(the check on two processes, as ``rollerworm check``); the design rules run in a child while
this process loads OCP and the checker, as in ``rollerworm build``. The tolerance run, on its
own Dask cluster, follows the check. The page is written last and atomically: a folder
without ``report.html`` is not a finished report.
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

from ..contact.errors import AssemblyErrors
from ..export.folder import ensure_writable_dir, locked_dir
from ..export.text import write_text
from ..geometry.design import Design
from ..geometry.params import DriveParams
from ..parallel import fork
from ..parallel.blas import one_blas_thread
from ..report.page import View, report_html
from .build import design_and_grooves
from .report_sections import report_sections

if TYPE_CHECKING:
    from ..checker.cycle import CheckResult
    from ..tolerance.spec import ToleranceSpec

VIEW_TOLERANCE = 0.02  # mm, the 3D view's mesh deflection (the sample: 56,000 worm triangles)
FIGURE_DPI = 90  # the pictures at the page's width (1,080-1,350 pixels), not the files' 130
TCA_STEPS = 360
REPORT_STAGES = ("design", "solids", "check", "analyses", "tolerance", "page")
PART_KINDS = {"worm": "worm", "disk": "wheel disk", "roller": "rollers", "pin": "pins"}


@dataclass(frozen=True)
class ReportRun:
    """What ``rollerworm report`` computed and wrote.

    Attributes:
        design: The resolved drive.
        path: ``report.html``.
        size_bytes: Its size.
        check: The check's result.
        files: Every file written, ``report.html`` last.
        timings: Seconds of each stage (``total_s`` the whole).
    """

    design: Design
    path: Path
    size_bytes: int
    check: CheckResult
    files: tuple[Path, ...]
    timings: dict[str, float]


def write_report(
    params: DriveParams,
    out: str | Path,
    source: str = "",
    torque_nm: float | None = None,
    speed_rpm: float | None = None,
    errors: AssemblyErrors | None = None,
    tolerances: ToleranceSpec | None = None,
    samples: int = 200,
    seed: int = 0,
    steps: int = TCA_STEPS,
    progress: Callable[[str], None] | None = None,
) -> ReportRun:
    """Analyse, build and check the design; write ``report.html`` and its sub-folders.

    Args:
        params: The drive.
        out: The report's folder (created).
        source: The design file's name, shown under the title.
        torque_nm: Wheel torque of the load and stiffness sections, N m (``None``: neither).
        speed_rpm: Worm speed of the load section, 1/min (given with ``torque_nm``).
        errors: Assembly errors of the check, the tca and the load (``None``: nominal).
        tolerances: A tolerance file's content for the tolerance section (``None``: none).
        samples: Tolerance samples (each analysed at the tolerance command's default steps).
        seed: The tolerance run's seed.
        steps: Worm angles per wheel pitch of the tca and the check.
        progress: Called with the name of each finished stage (:data:`REPORT_STAGES`).

    Returns:
        The :class:`ReportRun`.

    Raises:
        DesignError: The design, or errors the design cannot take.
        ArgumentError: A torque, speed, sample count or step count out of range.
        OutputError: A file could not be written completely.
    """
    timings: dict[str, float] = {}
    t0 = start = time.perf_counter()

    def done(stage: str) -> None:
        nonlocal start
        timings[f"{stage}_s"] = round(time.perf_counter() - start, 3)
        start = time.perf_counter()
        if progress is not None:
            progress(stage)

    errors = errors if errors is not None else AssemblyErrors()
    with one_blas_thread():
        # the design rules and the grooves on the other core, first, while this process checks
        # the arguments and loads OCP and the checker (as in build)
        job = fork.start(partial(design_and_grooves, params))
        try:
            from ..contact.tca import check_errors, check_steps

            steps = check_steps(steps)
            if torque_nm is not None:
                from ..load.analysis import load_inputs

                load_inputs(torque_nm, speed_rpm)
            from ..cad.model import build
            from ..checker import cycle  # noqa: F401 - loaded while the design resolves
        except BaseException:
            job.discard()
            raise
        design, grooves = job.join()
        if not errors.is_zero:
            check_errors(design, errors)
        done("design")
        with locked_dir(out, "rollerworm.pipelines.report.write_report"):
            out = ensure_writable_dir(out)
            page = out / "report.html"
            page.unlink(missing_ok=True)  # a stale page must not vouch for new sub-folders
            analyses = fork.start(
                partial(_analyses, design, out, torque_nm, speed_rpm, errors, steps)
            )
            try:
                model = build(design, 0.0, grooves)
                done("solids")
                checked, view = _check_and_view(model, out, errors, steps)
                done("check")
            finally:
                summary, files = analyses.join()
            done("analyses")
            tolerance_doc = None
            if tolerances is not None:
                from ..pipelines.tolerance import run_tolerance

                run = run_tolerance(params, tolerances, samples, seed, out=out / "tolerance")
                tolerance_doc = run.document
                files += run.paths
                done("tolerance")
            sections = report_sections(
                design, summary, out, checked, errors, torque_nm, tolerance_doc
            )
            title = (
                f"rollerworm report: a = {design.a:g} mm, Z1 = {design.z1}, Z2 = {design.z2}, "
                f"R = {design.R:g} mm"
            )
            subtitle = f"design file {source}" if source else "design given in Python"
            if not errors.is_zero:
                subtitle += f"; assembly errors {errors.text()}"
            write_text(page, report_html(title, subtitle, sections, view))
            done("page")
    timings["total_s"] = round(time.perf_counter() - t0, 3)
    paths = (*files, out / "assembly.glb", page)
    return ReportRun(design, page, page.stat().st_size, checked, paths, timings)


def _analyses(
    design: Design,
    out: Path,
    torque_nm: float | None,
    speed_rpm: float | None,
    errors: AssemblyErrors,
    steps: int,
) -> tuple[dict[str, Any], list[Path]]:
    """The commands' own pipelines, each into its sub-folder (the forked child's work: numpy
    and matplotlib only); returns the design's summary (:func:`describe`) and the files
    written."""
    from ..figures.canvas import png_resolution
    from ..geometry.summary import describe
    from .analysis import run_analyze
    from .tca import run_tca

    with png_resolution(FIGURE_DPI):
        paths = list(run_analyze(design, 0.0, "fixed", out / "analyze").paths)
        paths += run_tca(design, errors, steps, out=out / "tca").paths
        if torque_nm is not None and speed_rpm is not None:
            from .load import run_load
            from .stiffness import run_stiffness

            # at the load and stiffness commands' own defaults (24 worm angles, 20 torques)
            paths += run_load(design, torque_nm, speed_rpm, out / "load", errors).paths
            paths += run_stiffness(design, torque_nm, out / "stiffness", errors).paths
    return describe(design), paths


def part_rates(model) -> dict[str, float]:
    """Turn of the worm's and the wheel's parts about their own z axis per radian of worm
    angle, read off the assembly's placements (:attr:`rollerworm.cad.model.DriveModel.placements`)
    at worm angles 0 and 1 rad: the view turns each part's node by ``rate * phi1``."""
    at0 = model.placements
    at1 = replace(model, phi1=1.0).placements
    rates = {}
    for part in ("worm", "wheel"):
        turn = np.linalg.solve(at0[part], at1[part])  # at0 @ Rz(rate) = at1
        rates[part] = math.atan2(turn[1, 0], turn[0, 0])
    return rates


def _check_and_view(model, out: Path, errors: AssemblyErrors, steps: int) -> tuple[Any, View]:
    """The check of the model's worm B-rep, and the 3D view (written as ``assembly.glb`` too).

    The worm is meshed once, as the check meshes a worm file (at half the check's tolerance
    where a roller can reach it, coarser elsewhere: :mod:`rollerworm.checker.mesh_zones`), and
    the view shows that mesh: the view is the very worm that was checked.
    """
    from ..cad.wheel import wheel_meshes
    from ..checker.cycle import check
    from ..checker.defaults import DEFAULT_TOLERANCE
    from ..checker.mesh_zones import MeshZones
    from ..checker.worm_mesh import worm_mesh
    from ..export.glb import write_glb
    from .build import mesh_part

    design = model.design
    zones = MeshZones.of(design, errors, DEFAULT_TOLERANCE)
    worm = worm_mesh(model.worm_solid.shape, design, DEFAULT_TOLERANCE, zones)
    at = model.placements
    parts = [replace(mesh_part("worm", worm.vertices, worm.faces), placement=at["worm"])]
    parts += [
        replace(mesh_part(*m), placement=at["wheel"])
        for m in wheel_meshes(model.wheel_parts, VIEW_TOLERANCE)
    ]
    glb = write_glb(out / "assembly.glb", parts, root="drive")
    checked = check(design, worm=worm, steps=steps, errors=errors)
    return checked, _view(model, glb, parts[1])


def _view(model, glb: bytes, disk) -> View:
    """The 3D view of the GLB ``glb`` of the model, whose wheel disk's mesh is ``disk``."""
    at = model.placements
    design = model.design
    placed = disk.vertices @ at["wheel"][:3, :3].T + at["wheel"][:3, 3]
    face = float(placed[:, 1].min())  # the disk face the rollers stand on (Sn's y: wheel axis)
    rates = part_rates(model)
    settings = {
        "root": "drive",
        "worm_rate": rates["worm"],
        "wheel_rate": rates["wheel"],
        "kinds": PART_KINDS,
        # the plane across the roller axes, at the worm's reference radius by default: what
        # lies nearer the worm axis is cut away, showing the worm's section with the rollers'
        "section": {
            "normal": [0.0, 1.0, 0.0],
            "min": 0.0,
            "max": face,
            "default": design.reference_radius,
        },
    }
    caption = (
        "Drag to orbit, scroll to zoom; the worm-angle slider (or Turn) turns the worm and "
        f"the wheel with it by the ratio 1 : {design.z2 / design.z1:g}; the section plane cuts "
        "across the roller axes at the given distance from the worm axis (default: the "
        "worm's reference radius), takes away what lies nearer the worm axis and turns the "
        "camera to face the cut (Reset view turns it back)."
    )
    return View(glb, settings, caption)
