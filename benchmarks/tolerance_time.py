"""Seconds per tolerance sample (one exact tca each), by the kind of tolerance file, and the
projected wall time of 10,000 samples on 2 workers (issue 25: at most 10 minutes).

Each variant analyses ``--samples`` samples of the seed drive in this process
(:func:`rollerworm.tolerance.run.analyse_sample`), ``--runs`` times; the median per sample is
printed with the projection ``10,000 x median / 2`` (the Dask run's samples are independent,
so two workers halve it, less the cluster's start).

    python benchmarks/tolerance_time.py [--samples 6] [--runs 3] [--steps 12 24]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.tolerance.run import analyse_sample
from rollerworm.tolerance.spec import load_tolerances, spec_from_mapping

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 600.0
SAMPLES = 10_000

SCALARS = {
    "centre_distance": {"tolerance": 0.010},
    "shaft_angle": {"tolerance": 1.0},
    "worm_axial": {"tolerance": 0.010},
    "wheel_axial": {"tolerance": 0.010},
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=6)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--steps", type=int, nargs="+", default=[12, 24])
    args = parser.parse_args()
    design = resolve(load_params(ROOT / "samples" / "paper-a75-z20.toml"))
    variants = {
        "scalar errors only": spec_from_mapping(
            {**SCALARS, "roller_radius": {"tolerance": 0.0025}}
        ),
        "+ per-roller index": spec_from_mapping(
            {**SCALARS, "roller_index": {"tolerance": 8, "per_roller": True}}
        ),
        "the sample file (per-roller radius and index)": load_tolerances(
            ROOT / "samples" / "tolerances-a75-z20.toml"
        ),
    }
    for steps in args.steps:
        for name, spec in variants.items():
            per: list[float] = []
            for run in range(args.runs):
                t = time.perf_counter()
                for i in range(args.samples):
                    analyse_sample(design, spec, run, i, steps)
                per.append((time.perf_counter() - t) / args.samples)
            med = statistics.median(per)
            projected = SAMPLES * med / 2
            print(
                f"steps {steps:3d}  {name:48s} {med:6.3f} s/sample (runs "
                + ", ".join(f"{p:.3f}" for p in per)
                + f"); 10,000 on 2 workers ~ {projected / 60:5.1f} min "
                f"({'within' if projected <= TARGET_S else 'over'} the 10 min target)"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
