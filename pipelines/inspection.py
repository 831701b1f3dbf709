"""The pipelines of ``rollerworm probe-plan`` and ``rollerworm inspect``: from the design (and
the measurement) to their files.

``probe-plan``: ``probe_plan.csv`` (one row a point), ``probe_plan.png``, ``probe_plan.md`` (the
frame convention for the metrologist). ``inspect``: ``inspect.json``, ``deviations.csv`` (one row a
measured point), ``deviation_map.png``, ``inspect.png``. The model: :mod:`rollerworm.inspection`.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..contact.errors import AssemblyErrors
from ..export.csv_file import write_csv
from ..export.folder import ensure_writable_dir
from ..export.json_file import write_json
from ..export.png import write_png
from ..export.text import write_text
from ..geometry.design import Design
from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from ..inspection.flanks import key_text
from ..inspection.inspect import InspectionResult, inspect, summary
from ..inspection.measured import MEASURED_COLUMNS, PLAN_COLUMNS, read_measured
from ..inspection.plan import ProbePlan, probe_plan

DEVIATION_COLUMNS = (
    "row",
    "id",
    "flank",
    "section",
    "side",
    "start",
    "u_mm",
    "q_rad",
    "x_mm",
    "y_mm",
    "z_mm",
    "deviation_um",
    "map_um",
    "residual_um",
    "status",
)


def _section_text(key: tuple, sections: int) -> str:
    return "AB"[key[0]] if sections > 1 else "-"


def plan_rows(plan: ProbePlan, sections: int) -> Iterator[list[Any]]:
    """Rows of ``probe_plan.csv`` in the order of :data:`PLAN_COLUMNS`."""
    for k, pid in enumerate(plan.ids):
        key = plan.key[k]
        yield [pid, _section_text(key, sections), str(key[1]), key[2], plan.u[k], plan.q[k],
               *plan.points[k], *plan.directions[k], plan.edge_mm[k]]  # fmt: skip


def plan_note(design: Design, plan: ProbePlan) -> str:
    """``probe_plan.md``: the frame, the datums and what each column means."""
    sections = len(design.sections())
    lo, hi = -design.worm_length / 2, design.worm_length / 2
    lines = [
        "# Probe plan",
        "",
        f"Worm: a = {design.a:g} mm, Z1 = {design.z1}, Z2 = {design.z2}, R = {design.R:g} mm, "
        f"{'right' if design.hand > 0 else 'left'} hand, {design.layout.value} layout, length "
        f"{design.worm_length:g} mm, tip radius {design.tip_radius:g} mm.",
        "",
        "## Frame and datums",
        "",
        "- **z axis (primary datum A): the worm axis**, from the bearing seats (or the tip "
        "cylinder), pointing from end face E- to end face E+.",
        f"- **Origin**: on the axis, midway between the worm's end faces: E- at z = {lo:g} mm, "
        f"E+ at z = {hi:g} mm. Set z from **end face E+ (secondary datum B)**: z = {hi:g} mm "
        "on it.",
        "- **Angle (tertiary datum C)**: x axis through the worm as built by `rollerworm build` "
        "(its STEP is in this frame). With `rollerworm inspect --register full` (the default) "
        "the angle and the axial position need only be rough (within 10 degrees and 3 mm: "
        "measured on the sample; 20 degrees and 5 mm are too far): the fit finds them. With "
        "`--register axis` the axis is fitted and datums B and C are taken as measured; with "
        "`--register none` all three are.",
        "- Units mm; right-handed frame."
        + (
            f" Each start k is start 0 turned by 360 k / {design.z1} deg about z."
            if design.z1 > 1
            else ""
        ),
        "",
        "## Points",
        "",
        f"{len(plan)} points: {len(plan) // max(len(plan.coverage_mm), 1)} on every flank of "
        f"every start{' and section' if sections > 1 else ''}, at least {plan.margin_mm:g} mm "
        "from the flank's edges (tip, groove bottom, ends), each reachable by a probe ball of "
        f"radius {plan.probe_radius_mm:g} mm along its normal without touching another flank.",
        "Approach each point along minus its normal (nx, ny, nz points out of the material, into "
        "the groove). Report the ball's centre (then give `inspect --probe-radius`) or the "
        "compensated surface point (`--probe-radius 0`).",
        "",
        "Add the columns " + ", ".join(f"`{c}`" for c in MEASURED_COLUMNS) + " to "
        "`probe_plan.csv` (leave a row blank if the point was not measured), or return a CSV "
        "of `id` and those three columns and give the plan with `--plan`.",
        "",
        "| flank | points | largest gap between points (mm) | map fit conditioning |",
        "|---|---|---|---|",
    ]
    for key, gap in plan.coverage_mm.items():
        n = sum(1 for k in plan.key if k == key)
        lines.append(f"| {key_text(key, sections)} | {n} | {gap:.2f} | {plan.condition[key]:.1f} |")
    lines += [
        "",
        "The points lie in rows of constant u over the admissible part of each flank's "
        "working zone (the roller body, wheel angles within reach), at least three rows, each "
        "row's points evenly along its length: the largest gap shrinks as 1/sqrt(points), and "
        "the conditioning (1 is ideal) says how well the points pin down the deviation map "
        "`inspect` fits (a Legendre polynomial over u and q).",
        "",
        "Columns: " + ", ".join(f"`{c}`" for c in PLAN_COLUMNS) + ". `section` is `-` on a "
        "single worm, `A` or `B` on a split one; `u_mm`, `q_rad` are the point's flank "
        "parameters (u along the generating roller, q the generating worm angle, eq. 22); "
        "`edge_mm` its distance to the nearest edge.",
        "",
    ]
    return "\n".join(lines)


@dataclass(frozen=True)
class PlanRun:
    """What ``rollerworm probe-plan`` computed and wrote."""

    design: Design
    plan: ProbePlan
    paths: tuple[Path, ...]


def run_probe_plan(
    params: DriveParams,
    out: str | Path,
    points: int,
    margin: float,
    probe_radius: float,
) -> PlanRun:
    """Resolve the design, make its probe plan, write the three files into ``out``."""
    from ..figures.canvas import png_bytes
    from ..figures.inspection import plot_probe_plan

    design = resolve(params)
    plan = probe_plan(design, points, margin, probe_radius)
    out = ensure_writable_dir(out)
    paths = (out / "probe_plan.csv", out / "probe_plan.md", out / "probe_plan.png")
    write_csv(paths[0], PLAN_COLUMNS, plan_rows(plan, len(design.sections())))
    write_text(paths[1], plan_note(design, plan))
    write_png(paths[2], png_bytes(plot_probe_plan(design, plan)))
    return PlanRun(design, plan, paths)


def deviation_rows(result: InspectionResult, sections: int) -> Iterator[list[Any]]:
    """Rows of ``deviations.csv`` in the order of :data:`DEVIATION_COLUMNS`."""
    for k, key in enumerate(result.key):
        dev, mp = 1000 * result.deviation_mm[k], 1000 * result.map_mm[k]
        yield [int(result.rows[k]), result.ids[k] if result.ids else None,
               key_text(key, sections), _section_text(key, sections),
               str(key[1]), key[2],
               result.u[k], result.q[k], *result.registered[k], dev, mp, dev - mp,
               str(result.status[k])]  # fmt: skip


def inspect_document(design: Design, result: InspectionResult) -> dict[str, Any]:
    """The content of ``inspect.json``."""
    doc = summary(result, len(design.sections()))
    doc["design"] = {
        "centre_distance_mm": design.a,
        "worm_starts": design.z1,
        "roller_count": design.z2,
        "roller_radius_mm": design.R,
        "layout": design.layout.value,
        "print_clearance_mm": design.params.print_clearance,
    }
    doc["conventions"] = {
        "deviation": "normal deviation from eq. (22) (split relief included, print clearance "
        "not), + = material added (the flank stands proud towards the groove)",
        "cutter_radius_error": "dR of a cutter (roller) that would leave the thread: -(common "
        "offset of both flanks)",
        "index_error": "the start's turn about the axis less the mean over the starts, arcsec "
        "of worm angle",
        "lead_error": "axial lead error of the start's thread, um per worm turn",
        "part_placement": "the measured part's placement found: design frame to measured "
        "coordinates, translation and rotation vector",
    }
    return doc


@dataclass(frozen=True)
class InspectRun:
    """What ``rollerworm inspect`` computed and wrote."""

    design: Design
    result: InspectionResult
    paths: tuple[Path, ...]


def run_inspect(
    params: DriveParams,
    measured: str | Path,
    out: str | Path,
    plan: str | Path | None = None,
    errors: AssemblyErrors | None = None,
    **options: Any,
) -> InspectRun:
    """Resolve the design, read and inspect the measurement, write the four files into ``out``.

    Args:
        params: The drive's parameters.
        measured: The measured file (:func:`~rollerworm.inspection.measured.read_measured`).
        out: Output folder (created).
        plan: The probe plan's CSV, for a measurement of ids and coordinates only.
        errors: Assembly errors of the predicted drive.
        **options: :func:`~rollerworm.inspection.inspect.inspect`'s keyword arguments.
    """
    from ..figures.canvas import png_bytes
    from ..figures.inspection import plot_deviation_maps, plot_inspect

    design = resolve(params)
    points = read_measured(measured, plan)
    result = inspect(design, points, errors=errors, **options)
    out = ensure_writable_dir(out)
    paths = (
        out / "inspect.json",
        out / "deviations.csv",
        out / "deviation_map.png",
        out / "inspect.png",
    )
    write_json(paths[0], inspect_document(design, result))
    write_csv(paths[1], DEVIATION_COLUMNS, deviation_rows(result, len(design.sections())))
    write_png(paths[2], png_bytes(plot_deviation_maps(result, design)))
    write_png(paths[3], png_bytes(plot_inspect(result)))
    return InspectRun(design, result, paths)
