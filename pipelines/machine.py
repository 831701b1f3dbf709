"""The pipeline of ``rollerworm machine``: the generating tool path of the worm and its files
``worm.ngc``, ``setup.md``, ``machining.json``,
``toolpath.png``; and the picture of the machine frames in the docs
(:func:`write_machine_frames`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..export.folder import ensure_writable_dir
from ..export.json_file import write_json
from ..export.png import write_png
from ..export.text import write_text
from ..geometry.design import Design
from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from ..machining.ngc import program_text
from ..machining.options import CuttingOptions
from ..machining.summary import machining_summary
from ..machining.toolpath import Toolpath, plan

FILES = ("worm.ngc", "setup.md", "machining.json", "toolpath.png")


def program_header(design: Design) -> list[str]:
    """Comment lines naming the drive at the top of ``worm.ngc``."""
    return [
        f"drive: a = {design.a:g} mm, Z1 = {design.z1}, Z2 = {design.z2}, R = {design.R:g} mm, "
        f"{'right' if design.hand > 0 else 'left'} hand, {design.layout} layout",
        f"blank: diameter {2 * design.tip_radius:.3f} mm, length {design.worm_length:.3f} mm",
    ]


def setup_text(s: dict, source: str) -> str:
    """``setup.md``: what the machinist needs before pressing cycle start."""
    b = s["blank"]
    lines = [
        f"# Machining set-up: worm of {source}",
        "",
        "Generating method on a vertical mill with a rotary A axis along machine X "
        "(rollerworm machine). Program: `worm.ngc` (RS274/NGC, LinuxCNC).",
        "",
        "## Blank",
        "",
        f"* turned to diameter {b['diameter_mm']:.3f} mm (the worm's tip), length "
        f"{b['length_mm']:.3f} mm, end chamfers {b['end_chamfer_mm']:g} mm, as `worm.step`",
    ]
    if b["bore_diameter_mm"]:
        lines.append(f"* bore {b['bore_diameter_mm']:g} mm (and its feature) as `worm.step`")
    if b["split_gap_mm"]:
        lines.append(
            f"* split layout: the neck of the {b['split_gap_mm']:g} mm gap between the "
            "sections turned as in `worm.step` before milling"
        )
    lines += [
        f"* {s['hand']}-hand, {s['worm_starts']} start(s), {s['layout']} layout",
        "",
        "## Work zero and axes",
        "",
        f"* work zero (G54): {s['work_zero']}",
        f"* A axis: {s['a_axis']}",
        "* check the sense before cutting: after `G0 A90` from A0 a mark at the top of the "
        "blank (+Z) must face -Y; if it faces +Y, the rotary axis turns the other way and "
        "the program would cut the opposite hand",
        f"* rapid moves at Z{s['safe_z_mm']:.3f} (above the blank)",
        "",
        "## Tools (flat end mills)",
        "",
        "| T | diameter (mm) | use | min flute length (mm) | min stick-out (mm) |",
        "|---|---|---|---|---|",
    ]
    lines += [
        f"| {t['number']} | {t['diameter_mm']:g} | {t['use']} | "
        f"{t['min_flute_length_mm']:.2f} | {t['min_stick_out_mm']:.2f} |"
        for t in s["tools"]
    ]
    lines += [
        "",
        f"Groove depth {s['groove_depth_mm']:.3f} mm; roughing leaves "
        f"{s['flank_stock_mm']:.3f} mm on each flank and {s['stock_mm']:g} mm on the bottom.",
        "",
        "## Passes",
        "",
        "| # | kind | start | tool | Z level (mm) | axial shift (mm) | points |",
        "|---|---|---|---|---|---|---|",
    ]
    lines += [
        f"| {k + 1} | {p['kind']} | {p['start']} | T{p['tool']} | {p['level_mm']:.3f} | "
        f"{p['axial_shift_mm']:+.4f} | {p['points']} |"
        for k, p in enumerate(s["passes"])
    ]
    lines += [
        "",
        "## Cutting data and estimate",
        "",
        f"* spindle {s['spindle_rpm']:g} 1/min, feed {s['feed_mm_per_min']:g} mm/min "
        "(cutter end-face centre relative to the blank; inverse time G93)",
        f"* step between program points {s['step_deg']:.3f} deg of A; interpolation "
        f"flank error {s['interpolation_flank_error_mm'] * 1000:.2f} um measured, "
        f"{s['interpolation_error_bound_mm'] * 1000:.2f} um bound "
        f"(tolerance {s['tolerance_mm'] * 1000:g} um)",
        f"* {s['program_points']} program points, {s['program_bytes']} bytes",
        f"* estimated cycle time {s['cycle_time_min']:.1f} min "
        f"({s['feed_time_min']:.1f} min cutting; rapids, tool changes at assumed rates; "
        "no acceleration)",
        "",
    ]
    return "\n".join(lines)


def write_machining(out: str | Path, toolpath: Toolpath, source: str) -> tuple[list[Path], dict]:
    """Write the four files of ``rollerworm machine`` into ``out``.

    Args:
        out: Output folder (created).
        toolpath: The plan.
        source: Name of the design file (for the titles).

    Returns:
        The paths written and the summary figures.
    """
    from ..figures.canvas import png_bytes
    from ..figures.machining import plot_toolpath

    out = ensure_writable_dir(out)
    paths = [out / name for name in FILES]
    text = program_text(toolpath, program_header(toolpath.design))
    summary = machining_summary(toolpath, text)
    write_text(paths[0], text, encoding="ascii")
    write_text(paths[1], setup_text(summary, source))
    write_json(paths[2], {"design": source, **summary})
    write_png(paths[3], png_bytes(plot_toolpath(toolpath)))
    return paths, summary


def write_machine_frames(path: str | Path, design: Design) -> Path:
    """Write the machine frames of ``design`` to ``path`` (PNG).

    The figure: :func:`rollerworm.figures.machining.plot_machine_frames`.
    """
    from ..figures.canvas import png_bytes
    from ..figures.machining import plot_machine_frames

    path = Path(path)
    write_png(path, png_bytes(plot_machine_frames(design)))
    return path


@dataclass(frozen=True)
class MachineRun:
    """What ``rollerworm machine`` planned and wrote.

    Attributes:
        toolpath: The passes and program points.
        paths: ``worm.ngc``, ``setup.md``, ``machining.json``, ``toolpath.png``.
        summary: The figures of ``machining.json`` (without its ``design`` key).
    """

    toolpath: Toolpath
    paths: tuple[Path, ...]
    summary: dict[str, Any]


def run_machine(
    params: DriveParams, options: CuttingOptions, out: str | Path, source: str
) -> MachineRun:
    """Resolve the design, plan the generating passes, write the program and its set-up sheet.

    Args:
        params: The drive's parameters.
        options: Cutting options (checked against the design here).
        out: Output folder (created).
        source: Name of the design file, for the titles.

    Raises:
        DesignError: A design the generating method does not cut.
        ArgumentError: A cutting option out of range.
    """
    toolpath = plan(resolve(params), options)
    paths, summary = write_machining(out, toolpath, source)
    return MachineRun(toolpath, tuple(paths), summary)
