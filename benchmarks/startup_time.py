"""Benchmark: start-up of the command line, whole process, median of 5 (target: info < 1 s).

``rollerworm --help`` and ``rollerworm info`` of the sample, each as a fresh process, against
the same run's baseline of a bare ``python -c pass`` (the interpreter's own start), so the
figures show what rollerworm adds.

Run: python benchmarks/startup_time.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

SAMPLE = str(Path(__file__).resolve().parent.parent / "samples" / "paper-a75-z20.toml")
CASES = {
    "python -c pass": [sys.executable, "-c", "pass"],
    "rollerworm --help": [sys.executable, "-m", "rollerworm.cli", "--help"],
    "rollerworm info": [sys.executable, "-m", "rollerworm.cli", "info", SAMPLE],
    "rollerworm info (bad --set)": [
        sys.executable,
        "-m",
        "rollerworm.cli",
        "info",
        SAMPLE,
        "--set",
        "roller_radius=12",
    ],
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    runs = {name: [] for name in CASES}
    for _ in range(args.repeats):  # interleaved: a load change hits every case alike
        for name, cmd in CASES.items():
            start = time.perf_counter()
            subprocess.run(cmd, capture_output=True)
            runs[name].append(time.perf_counter() - start)
    base = statistics.median(runs["python -c pass"])
    for name, times in runs.items():
        med = statistics.median(times)
        print(
            f"{name:28s} median {med:.3f} s ({min(times):.3f}-{max(times):.3f}), "
            f"{med - base:+.3f} s over the bare interpreter"
        )
    info = statistics.median(runs["rollerworm info"])
    print(f"info target < 1 s: {'met' if info < 1 else 'MISSED'} ({info:.3f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
