"""Wall time of ``rollerworm check CONFIG --worm worm.step --steps 360``, whole process, old
against new (issue 16: target 3 s).

Builds the sample once (``--formats step``, not timed) for its ``worm.step``, then runs the
check ``--runs`` times in a fresh interpreter and prints each time, the median and the target.
With ``--baseline PYTHON`` (an interpreter whose ``rollerworm`` is the old code) the old check
runs interleaved with the new one, on the same file, and the ratio new / old is printed.
``benchmarks/check_time.py`` times the check in-process, with its figures.

    /work/venv/bin/python benchmarks/check_command_time.py [CONFIG] [--runs N] [--steps N]
        [--baseline PYTHON] [--old-tree DIR] [--new-tree DIR] [--error NAME=VALUE ...]

``--old-tree DIR`` / ``--new-tree DIR`` put a copy of the repository first on ``PYTHONPATH``
for the old / new runs (``--old-tree`` alone: the old code with this interpreter); every run's
peak RSS (``/usr/bin/time``, the largest process) is printed with its time when that exists.
``--error`` passes assembly errors to the check.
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

TARGET_S = 3.0
ROOT = Path(__file__).resolve().parents[1]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "config",
        nargs="?",
        default=str(ROOT / "samples" / "paper-a75-z20.toml"),
        type=lambda p: str(Path(p).resolve()),
    )
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--steps", type=int, default=360)
    parser.add_argument("--baseline", metavar="PYTHON", default=None)
    parser.add_argument("--old-tree", metavar="DIR", default=None)
    parser.add_argument("--new-tree", metavar="DIR", default=None)
    parser.add_argument("--error", action="append", default=[], metavar="NAME=VALUE")
    args = parser.parse_args()
    codes = (
        {"new": sys.executable}
        if args.baseline is None and args.old_tree is None
        else {"old": args.baseline or sys.executable, "new": sys.executable}
    )
    trees = {"old": args.old_tree, "new": args.new_tree}
    timer = Path("/usr/bin/time")
    times: dict[str, list[float]] = {k: [] for k in codes}
    rss: dict[str, list[float]] = {k: [] for k in codes}
    with tempfile.TemporaryDirectory() as tmp:
        # run in tmp: from the repository, ``-m`` would import its rollerworm/ folder
        subprocess.run(
            [
                sys.executable,
                "-m",
                "rollerworm.cli",
                "build",
                args.config,
                "--out",
                tmp,
                "--formats",
                "step",
                "--quiet",
            ],
            check=True,
            cwd=tmp,
        )
        cmd = [
            "-m",
            "rollerworm.cli",
            "check",
            args.config,
            "--worm",
            f"{tmp}/worm.step",
            "--steps",
            str(args.steps),
            "--quiet",
            *(f"--error={e}" for e in args.error),
        ]
        for k in range(args.runs):
            for label, python in codes.items():
                env = dict(os.environ)
                if trees[label]:
                    env["PYTHONPATH"] = str(Path(trees[label]).resolve())
                peak = Path(tmp) / "rss"
                wrap = [str(timer), "-f", "%M", "-o", str(peak)] if timer.exists() else []
                start = time.perf_counter()
                code = subprocess.run([*wrap, python, *cmd], cwd=tmp, env=env).returncode
                times[label].append(time.perf_counter() - start)
                mib = ""
                if wrap:
                    rss[label].append(int(peak.read_text().split()[-1]) / 1024)
                    mib = f", peak RSS {rss[label][-1]:.1f} MiB"
                print(
                    f"run {k + 1} {label}: {times[label][-1]:.2f} s (exit {code}{mib})", flush=True
                )
    medians = {label: statistics.median(t) for label, t in times.items()}
    print(f"\nrollerworm check --steps {args.steps}, whole process, median of {args.runs}:")
    for label, m in medians.items():
        print(f"  {label}: {m:.2f} s (runs {', '.join(f'{t:.2f}' for t in times[label])})")
        if rss[label]:
            print(f"  {label} peak RSS: median {statistics.median(rss[label]):.1f} MiB")
    if "old" in medians:
        print(f"  ratio new / old: {medians['new'] / medians['old']:.2f}")
    met = medians["new"] <= TARGET_S
    print(f"target <= {TARGET_S:g} s: {'met' if met else 'MISSED'} ({medians['new']:.2f} s)")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
