"""Wall time of ``rollerworm build`` on the sample, Python start included.

Runs ``rollerworm build samples/paper-a75-z20.toml --out TMP --quiet`` five times in a fresh
interpreter and prints each time, the median and the 10 s target.

    /work/venv/bin/python benchmarks/build_time.py [CONFIG] [--runs N]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 10.0
ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", nargs="?", default=str(ROOT / "samples" / "paper-a75-z20.toml"))
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    times = []
    for k in range(args.runs):
        with tempfile.TemporaryDirectory() as out:
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "rollerworm.cli", "build", args.config,
                            "--out", out, "--quiet"], check=True)
            times.append(time.perf_counter() - start)
        print(f"run {k + 1}: {times[-1]:.2f} s")
    median = statistics.median(times)
    print(f"median of {len(times)}: {median:.2f} s (target <= {TARGET_S:g} s: "
          f"{'met' if median <= TARGET_S else 'MISSED'})")
    return 0 if median <= TARGET_S else 1


if __name__ == "__main__":
    sys.exit(main())
