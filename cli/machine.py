"""``rollerworm machine``: the 4-axis G-code that cuts the worm by the generating method.

Writes into ``--out``: ``worm.ngc`` (RS274/NGC for LinuxCNC), ``setup.md``, ``machining.json``
and ``toolpath.png`` (:mod:`rollerworm.pipelines.machine`). The tool path follows from the
kinematics alone (:mod:`rollerworm.machining`).
"""

from __future__ import annotations

import argparse

from ..machining.options import (
    DEFAULT_FEED,
    DEFAULT_RPM,
    DEFAULT_STEPDOWN,
    DEFAULT_STOCK,
    DEFAULT_TOLERANCE,
    FEED_RANGE,
    RPM_RANGE,
    TOLERANCE_RANGE,
)
from .options import check_out_dir, hold_out


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm machine``."""
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument(
        "--tool-diameter",
        type=float,
        default=None,
        metavar="MM",
        help="roughing end mill diameter, at most the roller diameter 2R "
        "(default 2R; finishing always uses 2R)",
    )
    parser.add_argument(
        "--stepdown",
        type=float,
        default=DEFAULT_STEPDOWN,
        metavar="MM",
        help=f"roughing depth per level, > 0 (default {DEFAULT_STEPDOWN:g})",
    )
    parser.add_argument(
        "--stock",
        type=float,
        default=DEFAULT_STOCK,
        metavar="MM",
        help="bottom stock the roughing leaves for finishing, 0 to less than "
        f"the groove depth (default {DEFAULT_STOCK:g})",
    )
    parser.add_argument(
        "--feed",
        type=float,
        default=DEFAULT_FEED,
        metavar="MM_PER_MIN",
        help=f"feed of the cutter relative to the blank, {FEED_RANGE[0]:g} to "
        f"{FEED_RANGE[1]:g} (default {DEFAULT_FEED:g})",
    )
    parser.add_argument(
        "--rpm",
        type=float,
        default=DEFAULT_RPM,
        metavar="N",
        help=f"spindle speed, {RPM_RANGE[0]:g} to {RPM_RANGE[1]:g} (default {DEFAULT_RPM:g})",
    )
    parser.add_argument(
        "--tolerance",
        type=float,
        default=DEFAULT_TOLERANCE,
        metavar="MM",
        help="largest flank error of the interpolation between program points, "
        f"> 0 and <= {TOLERANCE_RANGE[1]:g} (default {DEFAULT_TOLERANCE:g})",
    )


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm machine``: plan the passes and write the program and its set-up sheet."""
    from ..machining.options import CuttingOptions, check_ranges

    # every input is checked before the output folder is created; the options that need no
    # resolved design first, so a mistyped option is refused at once
    options = CuttingOptions(
        args.tool_diameter, args.stepdown, args.stock, args.feed, args.rpm, args.tolerance
    )
    check_ranges(options, params.roller_radius)
    check_out_dir(args.out)
    from ..pipelines.machine import run_machine

    with hold_out(args.out, "machine"):
        done = run_machine(params, options, args.out, str(args.config))
    paths, s = done.paths, done.summary
    if not args.quiet:
        print(
            f"{len(s['passes'])} passes, {s['program_points']} program points, step "
            f"{s['step_deg']:.3f} deg; interpolation flank error "
            f"{s['interpolation_flank_error_mm'] * 1000:.2f} um (tolerance "
            f"{s['tolerance_mm'] * 1000:g} um); estimated cycle time "
            f"{s['cycle_time_min']:.1f} min"
        )
        print(f"wrote {paths[0]}, {', '.join(p.name for p in paths[1:])}")
    return 0
