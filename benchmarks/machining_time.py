"""Benchmark: the sample's machining program generated after import (target <= 1 s).

Each run is a fresh process, so no cache of an earlier run helps: it imports rollerworm, then
times reading the design file and resolving the design (the design rules, which every command
runs), then planning every pass (:func:`rollerworm.plan_machining`, which also measures the
interpolation error) and writing the RS274/NGC text in memory. Printed: the medians of the runs
(total and both parts), the spread, the program's size and the estimated cycle time.

Run: python benchmarks/machining_time.py [--repeats 5] [--design samples/paper-a75-z20.toml]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

SAMPLE = Path(__file__).resolve().parent.parent / "samples" / "paper-a75-z20.toml"

_CHILD = r"""
import json, sys, time
import rollerworm
from rollerworm.machining.ngc import program_text
from rollerworm.machining.toolpath import cycle_minutes
t0 = time.perf_counter()
design = rollerworm.resolve(rollerworm.load_params(sys.argv[1]))
t1 = time.perf_counter()
toolpath = rollerworm.plan_machining(design)
text = program_text(toolpath)
t2 = time.perf_counter()
print(json.dumps({"seconds": t2 - t0, "program": t2 - t1, "resolve": t1 - t0,
                  "bytes": len(text), "points": toolpath.point_count(),
                  "cycle_min": cycle_minutes(toolpath.moves()), "passes": len(toolpath.passes)}))
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--design", default=str(SAMPLE))
    args = parser.parse_args()
    runs = [
        json.loads(
            subprocess.run(
                [sys.executable, "-c", _CHILD, args.design],
                check=True,
                capture_output=True,
                text=True,
            ).stdout
        )
        for _ in range(args.repeats)
    ]
    r = runs[0]
    for key, what in (
        ("seconds", "design file to program text"),
        ("resolve", "of which resolving the design (rollerworm.resolve)"),
        ("program", "of which planning and writing the program"),
    ):
        times = sorted(run[key] for run in runs)
        print(
            f"{what}: {statistics.median(times):.3f} s (median of {len(times)}, "
            f"runs {times[0]:.3f}-{times[-1]:.3f} s)"
        )
    print(f"target: the sample's program <= 1 s after import ({Path(args.design).name})")
    print(
        f"program: {r['passes']} passes, {r['points']} points, {r['bytes']} bytes; "
        f"estimated cycle time {r['cycle_min']:.1f} min"
    )


if __name__ == "__main__":
    main()
