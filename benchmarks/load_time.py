"""Benchmark: ``rollerworm load`` of the sample after import (target <= 3 s).

Every package the command uses (rollerworm, numpy, matplotlib through the load files) is
imported first; then the whole command runs in this process, ``--repeats`` times: the design
resolved, 24 worm angles x 40 slices per contact line loaded three times (frictionless, worm
and wheel driving), ``load.csv``, ``load.json`` and ``load.png`` written. Also timed: the
analysis alone (``load_analysis``, no files) and, for scale, the same command under an
assembly error (``centre_distance=0.02``: the contact analysis' gaps at every angle).

Run: python benchmarks/load_time.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

SAMPLE = Path(__file__).resolve().parent.parent / "samples" / "paper-a75-z20.toml"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    import rollerworm.figures.load  # noqa: F401  (matplotlib)
    import rollerworm.pipelines.load  # noqa: F401  (the pipeline and its writers)
    from rollerworm.cli import main as cli
    from rollerworm.geometry.params import load_params
    from rollerworm.geometry.rules import resolve
    from rollerworm.load.analysis import load_analysis

    design = resolve(load_params(SAMPLE))
    command, analysis, with_error = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.repeats):
            start = time.perf_counter()
            assert (
                cli(
                    [
                        "load",
                        str(SAMPLE),
                        "--torque",
                        "100",
                        "--speed",
                        "300",
                        "--out",
                        f"{tmp}/{k}",
                        "--quiet",
                    ]
                )
                == 0
            )
            command.append(time.perf_counter() - start)
            start = time.perf_counter()
            load_analysis(design, 100.0, 300.0)
            analysis.append(time.perf_counter() - start)
            start = time.perf_counter()
            load_analysis(design, 100.0, 300.0, errors={"centre_distance": 0.02})
            with_error.append(time.perf_counter() - start)
    for label, times in (
        ("rollerworm load (command, files written)", command),
        ("load_analysis alone", analysis),
        ("load_analysis, centre_distance=0.02", with_error),
    ):
        print(
            f"{label}: median {statistics.median(times):.3f} s of {len(times)} "
            f"(min {min(times):.3f}, max {max(times):.3f})"
        )
    print(f"target: command <= 3 s -> {'met' if statistics.median(command) <= 3 else 'missed'}")


if __name__ == "__main__":
    main()
