"""``rollerworm sweep``: a parameter study of the per-pair mean meshing quantities.

Writes ``sweep.csv`` (one row per value, pair and flank; one row per infeasible value with
its reason) and ``sweep.png`` (the paper's Fig. 10-13 layout) into ``--out``.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys

from ..geometry.performance import QUANTITIES, UNITS
from .analysis_command import add_mesh_options, output_dir, phi1_radians
from .options import check_out_dir

SWEEP_COLUMNS = (
    "param", "value", "feasible", "reason", "n_pairs", "pair", "pair_label", "flank",
    "phi2_deg",
    *(f"mean_{q}_{UNITS[q].replace('1/mm', 'per_mm').replace('/', '_')}" for q in QUANTITIES),
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm sweep``."""
    parser.add_argument("--param", required=True,
                        help="design key to vary, e.g. roller_radius, throat_coefficient, "
                             "centre_distance, roller_count")
    parser.add_argument("--values", required=True, metavar="START:STOP:STEP|V1,V2,...",
                        help="values: inclusive range start:stop:step or a comma list")
    add_mesh_options(parser)


def sweep_rows(result):
    """Rows of ``sweep.csv`` in the order of :data:`SWEEP_COLUMNS`."""
    for point in result.points:
        if not point.feasible:
            yield (result.param, point.value, "false", point.reason, 0, None, None, None,
                   None, *(None for _ in QUANTITIES))
            continue
        for pm in point.pairs:
            yield (result.param, point.value, "true", "", point.n_pairs, pm.pair, pm.label,
                   pm.flank, math.degrees(pm.phi2), *(pm.means[q] for q in QUANTITIES))


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm sweep``: write ``sweep.csv`` and ``sweep.png``."""
    from ..geometry.params import DriveParams
    from ..geometry.sweep import parse_values, run_sweep
    from .performance_plots import plot_sweep, save_figure
    from .tables import write_csv

    # every input is checked before the output folder is created
    values = parse_values(args.values, args.param)
    phi1 = phi1_radians(args.phi1)
    check_out_dir(args.out)
    bar = None
    if not args.quiet and sys.stderr.isatty():
        from tqdm import tqdm

        bar = tqdm(total=len(values), desc=f"sweep {args.param}", unit="design", file=sys.stderr)
    try:
        result = run_sweep(params, args.param, values, phi1, args.roller_spin,
                           progress=bar.update if bar else None)
    finally:
        if bar:
            bar.close()
    out = output_dir(args.out)
    write_csv(out / "sweep.csv", SWEEP_COLUMNS, sweep_rows(result))
    unit = {f.name: f.metadata["unit"] for f in dataclasses.fields(DriveParams)}[args.param]
    save_figure(plot_sweep(result, unit), out / "sweep.png")
    if not args.quiet:
        bad = [p for p in result.points if not p.feasible]
        print(f"{len(result.points) - len(bad)} feasible, {len(bad)} infeasible values of "
              f"{args.param}; wrote {out / 'sweep.csv'}, sweep.png")
        for p in bad:
            print(f"  infeasible {args.param} = {p.value:g}: {p.reason}")
    return 0
