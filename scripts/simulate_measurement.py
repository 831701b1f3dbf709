"""Write a simulated CMM measurement of a design's probe plan: what a metrologist would return.

The plan is the one ``rollerworm probe-plan CONFIG --points N`` writes; each row gets the
measured columns ``x_measured_mm, y_measured_mm, z_measured_mm`` of a worm with the stated
errors (:func:`rollerworm.inspection.simulate.simulated_measurement`): a cutter too large,
one flank's offset, a start's lead error, Gaussian noise, the probe ball's centre reported.
``samples/measured-a75-z20.csv`` was written by

    python scripts/simulate_measurement.py samples/paper-a75-z20.toml \\
        --out samples/measured-a75-z20.csv --cutter-delta 0.005 --noise 0.0005 \\
        --probe-radius 1 --seed 1

Options: ``--points N`` (per flank, as ``probe-plan``), ``--flank-offset A=MM`` (material added
on flank A of start 0, section 0), ``--lead START=MM`` (lead error per turn of that start).
"""

from __future__ import annotations

import argparse

from rollerworm.export.csv_file import write_csv
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.inspection.defaults import DEFAULT_POINTS
from rollerworm.inspection.measured import MEASURED_COLUMNS, PLAN_COLUMNS
from rollerworm.inspection.plan import probe_plan
from rollerworm.inspection.simulate import WormErrors, simulated_measurement
from rollerworm.pipelines.inspection import plan_rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config")
    parser.add_argument("--out", required=True)
    parser.add_argument("--points", type=int, default=DEFAULT_POINTS)
    parser.add_argument("--cutter-delta", type=float, default=0.0, help="mm")
    parser.add_argument("--flank-offset", action="append", default=[], metavar="FLANK=MM")
    parser.add_argument("--lead", action="append", default=[], metavar="START=MM")
    parser.add_argument("--noise", type=float, default=0.0, help="mm, per coordinate")
    parser.add_argument("--probe-radius", type=float, default=0.0, help="mm")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    design = resolve(load_params(args.config))
    plan = probe_plan(design, args.points)
    offsets = {}
    for text in args.flank_offset:
        flank, value = text.split("=")
        offsets[(0, flank, 0)] = float(value)
    leads = {(0, int(s)): float(v) for s, v in (t.split("=") for t in args.lead)}
    errors = WormErrors(args.cutter_delta, offsets, leads)
    m = simulated_measurement(
        design, plan, errors, None, args.noise, args.probe_radius, seed=args.seed
    )
    rows = (
        [*row, *(f"{x:.5f}" for x in point)]
        for row, point in zip(plan_rows(plan, len(design.sections())), m.points, strict=True)
    )
    write_csv(args.out, (*PLAN_COLUMNS, *MEASURED_COLUMNS), rows)
    print(f"wrote {args.out}: {len(plan)} points")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
