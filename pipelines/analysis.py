"""The pipelines of ``analyze`` and ``sweep``: the meshing analysis at one worm angle, the
parameter study, and their files (per-point CSV tables and their plots).

``analysis.csv`` has one row per contact-line sample of every roller in mesh;
``sweep.csv`` one row per studied value, pair and flank (one row per infeasible value, with
its reason). Definitions of the quantities: :mod:`rollerworm.geometry.performance`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..export.csv_file import write_csv
from ..export.folder import ensure_writable_dir
from ..export.png import write_png
from ..geometry.design import Design
from ..geometry.params import DriveParams, key_unit
from ..geometry.performance import QUANTITIES, UNITS, MeshAnalysis, analyze_mesh, pair_label
from ..geometry.rules import as_design
from ..geometry.study import StudyResult, run_study
from ..geometry.wheel import roller_number

ANALYSIS_COLUMNS = (
    "pair",
    "phi1_deg",
    "phi2_deg",
    "u_mm",
    "theta_deg",
    "flank",
    "induced_curvature_per_mm",
    "lubrication_angle_deg",
    "entrainment_velocity_mm_s",
    "sliding_velocity_mm_s",
    "pair_label",
    "roller",
    "roller_spin_rad_s",
    "x1_mm",
    "y1_mm",
    "z1_mm",
)


SWEEP_COLUMNS = (
    "param",
    "value",
    "feasible",
    "reason",
    "n_pairs",
    "pair",
    "pair_label",
    "flank",
    "phi2_deg",
    *(f"mean_{q}_{UNITS[q].replace('1/mm', 'per_mm').replace('/', '_')}" for q in QUANTITIES),
)


def analysis_rows(analysis: MeshAnalysis, design: Design):
    """Rows of ``analysis.csv`` in the order of :data:`ANALYSIS_COLUMNS`.

    ``roller`` is the number of the CAD part (``roller_01`` = 1) of the roller in mesh, for
    either hand (:func:`~rollerworm.geometry.wheel.roller_number`).
    """
    for line in analysis.lines:
        label = pair_label(line.pair, analysis.n_pairs)
        for k in range(line.u.size):
            yield (
                line.pair,
                math.degrees(line.phi1),
                math.degrees(line.phi2),
                float(line.u[k]),
                math.degrees(float(line.theta[k])),
                line.flank,
                float(line.values["induced_curvature"][k]),
                float(line.values["lubrication_angle"][k]),
                float(line.values["entrainment_velocity"][k]),
                float(line.values["sliding_velocity"][k]),
                label,
                roller_number(design, line.roller),
                line.spin,
                *map(float, line.points[k]),
            )


def study_rows(result: StudyResult):
    """Rows of ``sweep.csv`` in the order of :data:`SWEEP_COLUMNS`."""
    for point in result.points:
        if not point.feasible:
            yield (
                result.param,
                point.value,
                "false",
                point.reason,
                0,
                None,
                None,
                None,
                None,
                *(None for _ in QUANTITIES),
            )
            continue
        for pm in point.pairs:
            yield (
                result.param,
                point.value,
                "true",
                "",
                point.n_pairs,
                pm.pair,
                pm.label,
                pm.flank,
                math.degrees(pm.phi2),
                *(pm.means[q] for q in QUANTITIES),
            )


def write_analysis(out: str | Path, design: Design, analysis: MeshAnalysis) -> list[Path]:
    """Write ``analysis.csv``, ``contact_lines.png`` and ``performance.png`` into ``out``.

    Returns:
        The paths written.
    """
    from ..figures.canvas import png_bytes
    from ..figures.meshing import plot_contact_lines, plot_performance

    out = ensure_writable_dir(out)
    paths = [out / "analysis.csv", out / "contact_lines.png", out / "performance.png"]
    write_csv(paths[0], ANALYSIS_COLUMNS, analysis_rows(analysis, design))
    write_png(paths[1], png_bytes(plot_contact_lines(design, analysis)))
    write_png(paths[2], png_bytes(plot_performance(analysis)))
    return paths


def write_study(out: str | Path, result: StudyResult, unit: str = "") -> list[Path]:
    """Write ``sweep.csv`` and ``sweep.png`` of a parameter study into ``out``.

    Args:
        out: Output folder (created).
        result: The study.
        unit: Unit of the studied key, for the axis label.

    Returns:
        The paths written.
    """
    from ..figures.canvas import png_bytes
    from ..figures.meshing import plot_study

    out = ensure_writable_dir(out)
    paths = [out / "sweep.csv", out / "sweep.png"]
    write_csv(paths[0], SWEEP_COLUMNS, study_rows(result))
    write_png(paths[1], png_bytes(plot_study(result, unit)))
    return paths


@dataclass(frozen=True)
class AnalyzeRun:
    """What ``rollerworm analyze`` computed and wrote.

    Attributes:
        design: The resolved drive.
        analysis: The meshing quantities at the worm angle.
        paths: ``analysis.csv``, ``contact_lines.png``, ``performance.png``.
    """

    design: Design
    analysis: MeshAnalysis
    paths: tuple[Path, ...]


def run_analyze(
    params: DriveParams | Design, phi1: float, roller_spin: str, out: str | Path
) -> AnalyzeRun:
    """Resolve the design, analyse the mesh at worm angle ``phi1`` (rad), write the files."""
    design = as_design(params)
    analysis = analyze_mesh(design, phi1, roller_spin)
    return AnalyzeRun(design, analysis, tuple(write_analysis(out, design, analysis)))


@dataclass(frozen=True)
class SweepRun:
    """What ``rollerworm sweep`` computed and wrote.

    Attributes:
        result: The parameter study.
        paths: ``sweep.csv``, ``sweep.png``.
    """

    result: StudyResult
    paths: tuple[Path, ...]


def run_sweep(
    params: DriveParams,
    param: str,
    values: tuple[float | int, ...],
    phi1: float,
    roller_spin: str,
    out: str | Path,
    progress: Callable[[], Any] | None = None,
) -> SweepRun:
    """Study the meshing quantities over ``values`` of the design key ``param`` at worm angle
    ``phi1`` (rad); write ``sweep.csv`` and ``sweep.png`` into ``out``."""
    result = run_study(params, param, values, phi1, roller_spin, progress=progress)
    return SweepRun(result, tuple(write_study(out, result, key_unit(param))))
