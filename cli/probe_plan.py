"""``rollerworm probe-plan CONFIG --out DIR``: the points a CMM touches on every worm flank.

Writes ``probe_plan.csv``, ``probe_plan.md`` (the frame and datums for the metrologist) and
``probe_plan.png`` (:mod:`rollerworm.pipelines.inspection`); the method:
:mod:`rollerworm.inspection.plan`, ``docs/model.md`` section 18.
"""

from __future__ import annotations

import argparse

from ..inspection.defaults import DEFAULT_MARGIN_MM, DEFAULT_POINTS, DEFAULT_PROBE_RADIUS_MM
from .options import check_out_dir, hold_out, whole_number


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm probe-plan``."""
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument(
        "--points",
        default=DEFAULT_POINTS,
        metavar="N",
        help=f"points on each flank of each start and section (default {DEFAULT_POINTS})",
    )
    parser.add_argument(
        "--margin",
        default=DEFAULT_MARGIN_MM,
        metavar="MM",
        help=f"least distance from the flank's edges, mm (default {DEFAULT_MARGIN_MM:g})",
    )
    parser.add_argument(
        "--probe-radius",
        default=DEFAULT_PROBE_RADIUS_MM,
        metavar="MM",
        help="radius of the probe ball that must reach every point without touching another "
        f"flank, mm (default {DEFAULT_PROBE_RADIUS_MM:g})",
    )


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm probe-plan``: make the plan, write its files."""
    from ..inspection.defaults import PLAN_RANGES
    from ..pipelines.inspection import run_probe_plan

    points = int(PLAN_RANGES["points"].check(whole_number(args.points, "points"), "points"))
    margin = PLAN_RANGES["margin"].check(args.margin, "margin")
    probe = PLAN_RANGES["probe_radius"].check(args.probe_radius, "probe_radius")
    out = check_out_dir(args.out)
    with hold_out(out, "probe-plan"):
        done = run_probe_plan(params, out, points, margin, probe)
    if not args.quiet:
        plan = done.plan
        print(
            f"probe plan: {len(plan)} points on {len(plan.coverage_mm)} flanks, "
            f"{plan.margin_mm:g} mm from every edge, probe radius {plan.probe_radius_mm:g} mm; "
            f"largest gap {max(plan.coverage_mm.values()):.2f} mm"
        )
        print(f"wrote {done.paths[0]}, {', '.join(p.name for p in done.paths[1:])}")
    return 0
