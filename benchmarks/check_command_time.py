"""Wall time of ``rollerworm check CONFIG --worm worm.step --steps 360``, whole process, old
against new (issue 16: target 3 s).

Builds the sample once (``--formats step``, not timed) for its ``worm.step``, then runs the
check ``--runs`` times in a fresh interpreter and prints each time, the median and the target.
With ``--baseline PYTHON`` (an interpreter whose ``rollerworm`` is the old code) the old check
runs interleaved with the new one, on the same file, and the ratio new / old is printed.
``benchmarks/check_time.py`` times the check in-process, with its figures.

    /work/venv/bin/python benchmarks/check_command_time.py [CONFIG] [--runs N] [--steps N]
        [--baseline PYTHON]
"""

from __future__ import annotations

import argparse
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
    args = parser.parse_args()
    codes = (
        {"new": sys.executable}
        if args.baseline is None
        else {"old": args.baseline, "new": sys.executable}
    )
    times = {k: [] for k in codes}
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
        ]
        for k in range(args.runs):
            for label, python in codes.items():
                start = time.perf_counter()
                code = subprocess.run([python, *cmd], cwd=tmp).returncode
                times[label].append(time.perf_counter() - start)
                print(f"run {k + 1} {label}: {times[label][-1]:.2f} s (exit {code})", flush=True)
    medians = {label: statistics.median(t) for label, t in times.items()}
    print(f"\nrollerworm check --steps {args.steps}, whole process, median of {args.runs}:")
    for label, m in medians.items():
        print(f"  {label}: {m:.2f} s (runs {', '.join(f'{t:.2f}' for t in times[label])})")
    if "old" in medians:
        print(f"  ratio new / old: {medians['new'] / medians['old']:.2f}")
    met = medians["new"] <= TARGET_S
    print(f"target <= {TARGET_S:g} s: {'met' if met else 'MISSED'} ({medians['new']:.2f} s)")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
