"""Benchmark: sampling 10^6 worm flank points from eq. (22) (target < 0.5 s).

Prints the median of several runs and, as a same-run baseline, the cost of the plain
trigonometry the map needs (one cos and one sin of each angle array), so a noisy shared
machine shows up in both figures alike.

Run: python benchmarks/flank_sampling.py
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

SAMPLE = Path(__file__).resolve().parent.parent / "samples" / "paper-a75-z20.toml"


def _time(fn, repeats=7):
    runs = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t)
    return statistics.median(runs), runs


def main() -> None:
    design = resolve(load_params(SAMPLE))
    env = design.envelope
    u = np.linspace(design.u_min, design.u_max, 1000)
    phi1 = np.linspace(-20.0, 20.0, 1000)
    uu, pp = np.meshgrid(u, phi1)

    points = lambda: env.flank_points(uu, pp, "A")  # noqa: E731
    trig = lambda: (np.cos(pp), np.sin(pp), np.cos(pp * env.i21), np.sin(pp * env.i21))  # noqa: E731
    normals = lambda: env.flank_normals(uu, pp, "A")  # noqa: E731
    n = uu.size
    med_p, runs_p = _time(points)
    med_t, _ = _time(trig)
    med_n, _ = _time(normals)
    print(
        f"flank points : {n:,} points, median {med_p:.3f} s over {len(runs_p)} runs "
        f"(min {min(runs_p):.3f}, max {max(runs_p):.3f}); target < 0.5 s: "
        f"{'met' if med_p < 0.5 else 'MISSED'}"
    )
    print(f"flank normals: {n:,} normals, median {med_n:.3f} s")
    print(
        f"baseline     : 4 trig arrays of {n:,}, median {med_t:.3f} s; "
        f"points/baseline = {med_p / med_t:.1f}x"
    )


if __name__ == "__main__":
    main()
