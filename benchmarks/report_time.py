"""Wall time of ``rollerworm report`` on the sample against ``rollerworm build`` in the same run.

Issue 27's target: the report of the sample in at most 1.5x the time of ``build`` alone. Runs
``build CONFIG`` and ``report CONFIG`` (whole processes, Python start included), interleaved
build then report, ``--runs`` times each, so both see the same machine state; prints each
pair, the medians, their ratio, the CPU time of each command's processes and the report's
size:

    python benchmarks/report_time.py [CONFIG] [--runs N] [--env NAME=VALUE ...]

``--env`` sets a variable for the report runs only, e.g. ``ROLLERWORM_PROCESSES=1`` (the
check's steps in this process alone).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_RATIO = 1.5
ROOT = Path(__file__).resolve().parents[1]


def timed(command: str, config: str, env: dict[str, str]) -> tuple[float, float, int]:
    """One whole-process command into a fresh folder: (wall s, CPU s of its processes, bytes
    of its ``report.html`` or 0)."""
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        # run in the output folder: from the repository, ``-m`` would import its rollerworm/
        child = subprocess.Popen(
            [sys.executable, "-m", "rollerworm.cli", command, config, "--out", out, "--quiet"],
            cwd=out,
            env={**os.environ, **env},
        )
        _, status, use = os.wait4(child.pid, 0)
        seconds = time.perf_counter() - start
        if os.waitstatus_to_exitcode(status) not in (0, 1):
            raise subprocess.CalledProcessError(os.waitstatus_to_exitcode(status), command)
        page = Path(out) / "report.html"
        size = page.stat().st_size if page.exists() else 0
    return seconds, use.ru_utime + use.ru_stime, size


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", nargs="?", default=str(ROOT / "samples/paper-a75-z20.toml"))
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--env", action="append", default=[], metavar="NAME=VALUE")
    args = parser.parse_args()
    env = dict(e.split("=", 1) for e in args.env)
    config = str(Path(args.config).resolve())
    rows = []
    for k in range(args.runs):
        build = timed("build", config, {})
        report = timed("report", config, env)
        rows.append((build, report))
        print(
            f"run {k + 1}: build {build[0]:.2f} s (CPU {build[1]:.1f} s), report "
            f"{report[0]:.2f} s (CPU {report[1]:.1f} s), ratio {report[0] / build[0]:.2f}",
            flush=True,
        )
    b = statistics.median(r[0][0] for r in rows)
    r = statistics.median(r[1][0] for r in rows)
    print(
        f"median build {b:.2f} s, report {r:.2f} s: ratio {r / b:.2f} (target {TARGET_RATIO}); "
        f"CPU build {statistics.median(x[0][1] for x in rows):.1f} s, report "
        f"{statistics.median(x[1][1] for x in rows):.1f} s; report.html "
        f"{rows[-1][1][2] / 1e6:.2f} MB"
    )


if __name__ == "__main__":
    main()
