"""Peak memory (RSS) of ``rollerworm build`` and ``rollerworm check`` on the sample.

Each measurement runs the command in a fresh child process and reads the child's peak
resident set size from ``resource.getrusage(RUSAGE_CHILDREN)`` after it exits (``ru_maxrss``
is the largest peak among the waited-for descendants, so each run is measured in its own
intermediate process; ``build``'s forked file writer is one of them, so the figure is the
larger of its two processes). Three runs each, median reported, beside the peak RSS of a bare
``python -c "import cadquery"`` of the same run as the baseline. With ``--baseline PYTHON``
(an interpreter whose ``rollerworm`` is the old code) every command also runs under it,
interleaved, and the table gives old, new and new / old:

    /work/venv/bin/python benchmarks/memory.py [CONFIG] [--runs N] [--baseline PYTHON]

Commands measured: ``rollerworm build CONFIG --out TMP --quiet`` and
``rollerworm check CONFIG --quiet`` (360 steps, the default).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "samples" / "paper-a75-z20.toml"

_PROBE = """
import json, resource, subprocess, sys, time
start = time.perf_counter()
code = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL).returncode
seconds = time.perf_counter() - start
peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss  # KiB on Linux
print(json.dumps(dict(code=code, peak_mib=peak_kib / 1024, seconds=seconds)))
"""


def peak_rss(cmd: list[str], cwd=None) -> dict:
    """Run ``cmd`` as the only child of a fresh probe process; its peak RSS (MiB) and time.

    The probe isolates the measurement: ``RUSAGE_CHILDREN`` of this process would carry the
    largest child seen so far over to later runs.
    """
    out = subprocess.run(
        [sys.executable, "-c", _PROBE, *cmd], capture_output=True, text=True, check=True, cwd=cwd
    )
    return json.loads(out.stdout)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "config", nargs="?", default=str(SAMPLE), type=lambda p: str(Path(p).resolve())
    )
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument(
        "--baseline",
        metavar="PYTHON",
        default=None,
        help="interpreter running the old code, measured interleaved",
    )
    args = parser.parse_args()
    codes = (
        {"new": sys.executable}
        if args.baseline is None
        else {"old": args.baseline, "new": sys.executable}
    )
    with tempfile.TemporaryDirectory() as tmp:

        def cases(python):
            cli = [python, "-m", "rollerworm.cli"]
            return {
                "rollerworm build --quiet": [*cli, "build", args.config, "--out", tmp, "--quiet"],
                "rollerworm check --quiet (360 steps)": [*cli, "check", args.config, "--quiet"],
            }

        base = [
            peak_rss([sys.executable, "-c", "import cadquery"])["peak_mib"]
            for _ in range(args.runs)
        ]
        medians = {}
        for name in cases(sys.executable):
            runs = {label: [] for label in codes}
            for _ in range(args.runs):
                for label, python in codes.items():
                    # in tmp: from the repository, ``-m`` would import its rollerworm/ folder
                    runs[label].append(peak_rss(cases(python)[name], cwd=tmp))
                    if runs[label][-1]["code"] not in (0, 1):  # check exits 1 on a failure
                        print(
                            f"{name} ({label}): exit code {runs[label][-1]['code']}",
                            file=sys.stderr,
                        )
                        return 2
            for label, rs in runs.items():
                medians[name, label] = statistics.median(r["peak_mib"] for r in rs)
                peaks = ", ".join(f"{r['peak_mib']:.0f}" for r in rs)
                secs = statistics.median(r["seconds"] for r in rs)
                print(
                    f"{name:38s} {label}: peak RSS median {medians[name, label]:7.1f} MiB "
                    f"(runs {peaks} MiB; {secs:.1f} s)",
                    flush=True,
                )
    base = statistics.median(base)
    label = 'python -c "import cadquery"'
    print(f"{label:38s}      peak RSS median {base:7.1f} MiB")
    for (name, label), value in medians.items():
        line = (
            f"{name:38s} {label}: {value - base:+7.1f} MiB over the cadquery import "
            f"baseline ({value / base:.2f}x)"
        )
        if label == "new" and (name, "old") in medians:
            line += f"; new / old {value / medians[name, 'old']:.2f}"
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
