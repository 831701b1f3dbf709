"""Seconds of inspecting 10,000 measured points on the seed drive (issue 26: at most 5 s after
import on 2 cores).

A probe plan of 5,000 points on each flank of the sample worm, measured on a worm cut with a
cutter 5 um too large, placed 0.37 mm and 0.6 deg away from the design frame, with 0.5 um of
Gaussian noise (:func:`rollerworm.inspection.simulate.simulated_measurement`), then
:func:`rollerworm.inspection.inspect.inspect` with full registration and the predicted tca at
360 steps, ``--runs`` times in this process after the imports. Beside it, in the same run, the
baseline: the tca of the worm as designed at 360 steps alone (which ``inspect`` also runs), and
the parts of the inspection (feet and registration, the tca of the measured worm). Medians and
the ratios to the baseline.

    python benchmarks/inspect_time.py [--runs 5] [--points 5000]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from rollerworm.contact.tca import tca
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.inspection.inspect import inspect
from rollerworm.inspection.plan import probe_plan
from rollerworm.inspection.registration import RigidMotion, rotation
from rollerworm.inspection.simulate import WormErrors, simulated_measurement

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "samples" / "paper-a75-z20.toml"
TARGET_S = 5.0


def _median(func, runs: int) -> tuple[float, list[float], object]:
    times, out = [], None
    for _ in range(runs):
        t0 = time.perf_counter()
        out = func()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times, out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--points", type=int, default=5000, help="points per flank")
    args = parser.parse_args()
    design = resolve(load_params(SAMPLE))
    t0 = time.perf_counter()
    plan = probe_plan(design, points=args.points)
    print(f"plan of {len(plan)} points: {time.perf_counter() - t0:.2f} s (not timed below)")
    placement = RigidMotion(rotation(np.array([0.002, -0.003, 0.01])), np.array([0.1, -0.2, 0.3]))
    measured = simulated_measurement(
        design, plan, WormErrors(cutter_delta=0.005), placement, 5e-4, seed=1
    )
    base, _, _ = _median(lambda: tca(design, steps=360), args.runs)
    print(f"baseline: tca of the worm as designed, 360 steps   median {base:6.3f} s")
    whole, times, result = _median(lambda: inspect(design, measured, steps=360), args.runs)
    assert result is not None
    dev = result.deviation  # type: ignore[attr-defined]
    measured_tca, _, _ = _median(lambda: tca(design, steps=360, worm_deviation=dev), args.runs)
    print(f"  of it: tca of the measured worm, 360 steps       median {measured_tca:6.3f} s "
          f"(x{measured_tca / base:.2f} of the baseline)")  # fmt: skip
    rest = whole - measured_tca - base
    print(f"  of it: feet, registration, maps (the rest)       about  {rest:6.3f} s")
    print(
        f"inspect {len(plan)} points, full registration, tca  median {whole:6.3f} s of "
        f"{args.runs} (min {min(times):.3f}), x{whole / base:.2f} of the baseline; target "
        f"{TARGET_S:g} s: {'met' if whole <= TARGET_S else 'NOT met'}"
    )
    means = ", ".join(f"{f.mean_um:+.3f}" for f in result.flanks)  # type: ignore[attr-defined]
    print(f"flank means {means} um (cutter 5 um too large), noise {result.noise_um:.3f} um")  # type: ignore[attr-defined]
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
