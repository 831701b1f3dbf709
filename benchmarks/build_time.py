"""Wall time of ``rollerworm build`` on the sample, Python start included, old against new.

Runs ``rollerworm build CONFIG --out TMP --quiet`` (all default files) ``--runs`` times in a
fresh interpreter and prints each time, the median and the target (4 s, issue 16). With
``--baseline PYTHON`` (an interpreter whose ``rollerworm`` is the old code, e.g. a venv with a
checkout of an earlier commit) the old and the new build run interleaved, old then new, so
both see the same machine state; it prints both medians, their ratio, and the medians of each
phase from ``report.json`` ``timings`` and of the CPU time of the build's processes (``cpu_s``;
the new build runs on two cores, so its wall time is below its CPU time on a quiet machine) and
of the peak resident set of its processes (``peak_rss_mib``, the largest one, as
``/usr/bin/time`` reports it); ``after_solids_s`` is ``total_s`` less the design and the solids:

    /work/venv/bin/python benchmarks/build_time.py [CONFIG] [--runs N] [--baseline PYTHON]
        [--set KEY=VALUE ...]

``--set`` passes design overrides to every build, e.g. the large three-start class of issue 16:
``--set centre_distance=150 --set roller_count=45 --set roller_radius=8 --set worm_starts=3``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 4.0
ROOT = Path(__file__).resolve().parents[1]


def timed_build(python: str, config: str, extra=()) -> tuple[float, dict]:
    """One whole-process build: (wall time s, report.json ``timings`` with ``cpu_s``, the CPU
    time of the build's processes, which a loaded machine inflates far less than the wall time,
    and ``peak_rss_mib``, the largest resident set of any of them, MiB)."""
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        # run in the output folder: from the repository, ``-m`` would import its rollerworm/
        child = subprocess.Popen(
            [python, "-m", "rollerworm.cli", "build", config, "--out", out, "--quiet", *extra],
            cwd=out,
        )
        _, status, use = os.wait4(child.pid, 0)  # this build's processes only
        seconds = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)
        if child.returncode:
            raise subprocess.CalledProcessError(child.returncode, child.args)
        timings = json.loads((Path(out) / "report.json").read_text())["timings"]
        # what follows the solids (the audit, the meshes, the preview, the files): the part of
        # the build this benchmark's comparisons of issue 24 are about, apart from the worm's
        timings["after_solids_s"] = timings["total_s"] - timings["design_s"]
        timings["after_solids_s"] -= timings["worm_and_wheel_s"]
        timings["cpu_s"] = use.ru_utime + use.ru_stime
        timings["peak_rss_mib"] = use.ru_maxrss / 1024  # Linux: KiB
    return seconds, timings


def phase_table(reports: dict[str, list[dict]]) -> list[str]:
    """Lines of the per-phase medians (s) of each code's reports, phases in report order."""
    names = list(dict.fromkeys(k for runs in reports.values() for r in runs for k in r))
    head = f"{'phase':24s}" + "".join(f"{label:>10s}" for label in reports)
    lines = [head]
    for k in names:
        cells = []
        for runs in reports.values():
            vals = [r[k] for r in runs if k in r]
            cells.append(f"{statistics.median(vals):10.3f}" if vals else f"{'-':>10s}")
        lines.append(f"{k:24s}" + "".join(cells))
    return lines


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "config",
        nargs="?",
        default=str(ROOT / "samples" / "paper-a75-z20.toml"),
        type=lambda p: str(Path(p).resolve()),
    )
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument(
        "--baseline",
        metavar="PYTHON",
        default=None,
        help="interpreter running the old code, timed interleaved with this one",
    )
    parser.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument(
        "--target",
        type=float,
        default=TARGET_S,
        help=f"target median, s (default {TARGET_S:g}: the sample; 15 for the three-start class)",
    )
    args = parser.parse_args()
    extra = [x for kv in args.sets for x in ("--set", kv)]
    codes = (
        {"new": sys.executable}
        if args.baseline is None
        else {"old": args.baseline, "new": sys.executable}
    )
    times = {k: [] for k in codes}
    reports = {k: [] for k in codes}
    for k in range(args.runs):
        for label, python in codes.items():
            seconds, timings = timed_build(python, args.config, extra)
            times[label].append(seconds)
            reports[label].append(timings)
            print(
                f"run {k + 1} {label}: {seconds:.2f} s (CPU {timings['cpu_s']:.2f} s, "
                f"peak RSS {timings['peak_rss_mib']:.0f} MiB)",
                flush=True,
            )
    medians = {label: statistics.median(t) for label, t in times.items()}
    print(f"\nwhole process, median of {args.runs}:")
    for label, m in medians.items():
        print(f"  {label}: {m:.2f} s (runs {', '.join(f'{t:.2f}' for t in times[label])})")
    if "old" in medians:
        print(f"  ratio new / old: {medians['new'] / medians['old']:.2f}")
    print("\nphases (report.json timings, median, s):")
    print("\n".join("  " + line for line in phase_table(reports)))
    met = medians["new"] <= args.target
    print(f"\ntarget <= {args.target:g} s: {'met' if met else 'MISSED'} ({medians['new']:.2f} s)")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
