"""Wall time of ``rollerworm.export.check.check`` on the sample: 360 steps, median of 3.

Usage: ``python benchmarks/check_time.py [WORM.stl] [--steps N] [--repeat K]``. Without a worm
file it hobs one with ``benchmarks/hobbing_baseline.py`` (N = 1440, not timed). Prints every
run's time, the median and the check's figures.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from rollerworm.export.check import check
from rollerworm.geometry.design import resolve
from rollerworm.geometry.params import load_params

sys.path.insert(0, str(Path(__file__).resolve().parent))
import hobbing_baseline  # noqa: E402


def main(argv=None) -> int:
    """Time the check and print the figures."""
    ap = argparse.ArgumentParser()
    ap.add_argument("worm", nargs="?")
    ap.add_argument("--steps", type=int, default=360)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--tolerance", type=float, default=0.01)
    args = ap.parse_args(argv)
    design = resolve(load_params(hobbing_baseline.SAMPLE))
    worm = args.worm
    if worm is None:
        worm = str(Path(tempfile.mkdtemp()) / "hobbed.stl")
        hobbing_baseline.to_trimesh(hobbing_baseline.hobbed_worm(design, 1440, 128)).export(worm)
    times = []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        result = check(design, worm, steps=args.steps, tolerance=args.tolerance)
        times.append(time.perf_counter() - t0)
        print(f"run {len(times)}: {times[-1]:.2f} s", flush=True)
    print(f"median of {args.repeat}: {statistics.median(times):.2f} s for {args.steps} steps "
          f"(target <= 20 s)")
    print(f"passed {result.passed}  backlash {result.backlash_arcsec:.2f} arcsec "
          f"(limit {result.max_backlash_arcsec:.2f})  penetration {result.penetration_mm:.4f} mm  "
          f"volume {result.volume_mm3:.3g} mm^3")
    return 0


if __name__ == "__main__":
    sys.exit(main())
