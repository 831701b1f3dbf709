"""Peak memory (RSS) of ``rollerworm build`` and ``rollerworm check`` on the sample.

Each measurement runs the command in a fresh child process and reads the child's peak
resident set size from ``resource.getrusage(RUSAGE_CHILDREN)`` after it exits (``ru_maxrss``
is the largest peak among the waited-for children, so each run is measured in its own
intermediate process). Three runs each, median reported, beside the peak RSS of a bare
``python -c "import cadquery"`` of the same run as the baseline:

    /work/venv/bin/python benchmarks/memory.py [CONFIG] [--runs N]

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


def peak_rss(cmd: list[str]) -> dict:
    """Run ``cmd`` as the only child of a fresh probe process; its peak RSS (MiB) and time.

    The probe isolates the measurement: ``RUSAGE_CHILDREN`` of this process would carry the
    largest child seen so far over to later runs.
    """
    out = subprocess.run([sys.executable, "-c", _PROBE, *cmd], capture_output=True,
                         text=True, check=True)
    return json.loads(out.stdout)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", nargs="?", default=str(SAMPLE))
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    cli = [sys.executable, "-m", "rollerworm.cli"]
    with tempfile.TemporaryDirectory() as tmp:
        cases = {
            'python -c "import cadquery"': [sys.executable, "-c", "import cadquery"],
            "rollerworm build --quiet": [*cli, "build", args.config, "--out", tmp, "--quiet"],
            "rollerworm check --quiet (360 steps)": [*cli, "check", args.config, "--quiet"],
        }
        medians = {}
        for name, cmd in cases.items():
            runs = []
            for _ in range(args.runs):
                runs.append(peak_rss(cmd))
                if runs[-1]["code"] not in (0, 1):  # check exits 1 on a failed check
                    print(f"{name}: exit code {runs[-1]['code']}", file=sys.stderr)
                    return 2
            medians[name] = statistics.median(r["peak_mib"] for r in runs)
            peaks = ", ".join(f"{r['peak_mib']:.0f}" for r in runs)
            secs = statistics.median(r["seconds"] for r in runs)
            print(f"{name:40s} peak RSS median {medians[name]:7.1f} MiB  "
                  f"(runs {peaks} MiB; {secs:.1f} s)", flush=True)
    base = medians['python -c "import cadquery"']
    for name, value in medians.items():
        if not name.startswith("python"):
            print(f"{name:40s} {value - base:+7.1f} MiB over the cadquery import baseline "
                  f"({value / base:.2f}x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
