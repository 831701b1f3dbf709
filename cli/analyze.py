"""``rollerworm analyze``: meshing quantities along every contact line at one worm angle.

Writes into ``--out``: ``analysis.csv`` (one row per active contact-line sample),
``contact_lines.png`` and ``performance.png`` (:mod:`rollerworm.pipelines.analysis`). See
:mod:`rollerworm.geometry.performance` for the definitions.
"""

from __future__ import annotations

import argparse
import math

from ..geometry.performance import ROLLER_SPINS
from .options import check_out_dir, hold_out, phi1_deg


def add_mesh_options(parser: argparse.ArgumentParser) -> None:
    """Options shared by ``analyze`` and ``sweep``: ``--out``, ``--phi1``, ``--roller-spin``."""
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument(
        "--phi1",
        type=float,
        default=0.0,
        metavar="DEG",
        help="worm angle of the analysis, deg (default 0: a roller at mid mesh)",
    )
    parser.add_argument(
        "--roller-spin",
        choices=ROLLER_SPINS,
        default="fixed",
        help="fixed on the wheel (paper) or rolling freely on its pin",
    )


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm analyze``."""
    add_mesh_options(parser)


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm analyze``: write ``analysis.csv`` and the two pictures; print the means."""
    from ..geometry.performance import LABELS, QUANTITIES, UNITS, pair_label

    # every input is checked before the output folder is created (and before the plotting
    # package loads: a refused run stays fast)
    phi1 = math.radians(phi1_deg(args.phi1))
    check_out_dir(args.out)
    from ..pipelines.analysis import run_analyze

    with hold_out(args.out, "analyze"):
        done = run_analyze(params, phi1, args.roller_spin, args.out)
    analysis, paths = done.analysis, done.paths
    if not args.quiet:
        print(
            f"{analysis.n_pairs} rollers in mesh at phi1 = {args.phi1:g} deg "
            f"(roller {args.roller_spin}); means over the active contact lines:"
        )
        heads = ["pair", "flank", "wheel angle (deg)"] + [
            f"{LABELS[q]} ({UNITS[q]})" for q in QUANTITIES
        ]
        rows = [
            [pair_label(line.pair, analysis.n_pairs), line.flank, f"{math.degrees(line.phi2):.2f}"]
            + [f"{line.mean(q):.5g}" for q in QUANTITIES]
            for line in analysis.lines
        ]
        widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(heads)]
        for row in [heads] + rows:
            print(
                "  ".join(
                    c.ljust(w) if k < 2 else c.rjust(w) for k, (c, w) in enumerate(zip(row, widths))
                )
            )
        print(f"wrote {paths[0]}, {', '.join(p.name for p in paths[1:])}")
    return 0
