"""Benchmark: ``rollerworm sweep`` of the paper's roller radius study (R = 5..11 mm, 7 designs).

The study runs as a whole command in a fresh process (Python start and imports included), as
a user runs it; the baseline of the same run is ``rollerworm info`` of the sample (one design
resolved), so the ratio shows the study's cost per design against the fixed start-up. Target:
under 10 s on this 2-core machine.

Run: python benchmarks/study_time.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SAMPLE = Path(__file__).resolve().parent.parent / "samples" / "paper-a75-z20.toml"
CLI = [sys.executable, "-m", "rollerworm.cli"]


def _run(args: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(CLI + args, check=True, capture_output=True)
    return time.perf_counter() - start


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    study, info = [], []
    for _ in range(args.repeats):  # interleaved, so a load change hits both alike
        with tempfile.TemporaryDirectory() as out:
            study.append(
                _run(
                    [
                        "sweep",
                        str(SAMPLE),
                        "--param",
                        "roller_radius",
                        "--values",
                        "5:11:1",
                        "--out",
                        out,
                        "--quiet",
                    ]
                )
            )
        info.append(_run(["info", str(SAMPLE)]))
    s, i = statistics.median(study), statistics.median(info)
    print(
        f"sweep roller_radius 5:11:1 : median {s:.2f} s over {len(study)} runs "
        f"({min(study):.2f}-{max(study):.2f}); target < 10 s: {'met' if s < 10 else 'MISSED'}"
    )
    print(f"info (baseline)            : median {i:.2f} s; sweep/info = {s / i:.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
