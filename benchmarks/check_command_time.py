"""Wall time of ``rollerworm check CONFIG --worm worm.step --steps 360``, whole process, old
against new (issue 16: target 3 s).

Builds the sample once (``--formats step``, not timed) for its ``worm.step``, then runs the
check ``--runs`` times in a fresh interpreter and prints each time, the median and the target.
With ``--baseline PYTHON`` (an interpreter whose ``rollerworm`` is the old code) the old check
runs interleaved with the new one, on the same file, and the ratio new / old is printed.
``benchmarks/check_time.py`` times the check in-process, with its figures.

    /work/venv/bin/python benchmarks/check_command_time.py [CONFIG] [--runs N] [--steps N]
        [--baseline PYTHON] [--old-tree DIR] [--new-tree DIR] [--error NAME=VALUE ...] [--floor]

``--old-tree DIR`` / ``--new-tree DIR`` put a copy of the repository first on ``PYTHONPATH``
for the old / new runs (``--old-tree`` alone: the old code with this interpreter); every run's
peak RSS (``/usr/bin/time``, the largest process) is printed with its time when that exists.
``--error`` passes assembly errors to the check.

``--floor`` also times, in a fresh interpreter each run, what any check of a STEP worm with
OCCT must do before its first step: import OCP, read the file (``step_solids``) and mesh the
faces a roller can reach at the check's ``tol / 2`` (``mesh_faces``, both cores). The design's
nominal zones are resolved there untimed (``--error`` can only add faces to mesh finely), and
the interpreter's own start is not counted. The floor is printed with its ratio to the old
check: the ratio the new one cannot go below unless OCCT's import, reader or mesher gets faster.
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
    parser.add_argument("--floor", action="store_true", help="also time the OCCT floor")
    parser.add_argument("--floor-of", nargs=2, metavar=("CONFIG", "STEP"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.floor_of:
        print(json.dumps(floor_seconds(*args.floor_of)))
        return 0
    codes = (
        {"new": sys.executable}
        if args.baseline is None and args.old_tree is None
        else {"old": args.baseline or sys.executable, "new": sys.executable}
    )
    trees = {"old": args.old_tree, "new": args.new_tree}
    timer = Path("/usr/bin/time")
    times: dict[str, list[float]] = {k: [] for k in codes}
    floors: dict[str, list[float]] = {}  # phase of floor_seconds -> its time in every run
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
            if args.floor:
                out = subprocess.run(
                    [sys.executable, __file__, "--floor-of", args.config, f"{tmp}/worm.step"],
                    cwd=tmp,
                    env=dict(os.environ, PYTHONPATH=str(Path(trees["new"] or ROOT).resolve())),
                    check=True,
                    capture_output=True,
                    text=True,
                ).stdout
                phases = json.loads(out)
                for key, value in phases.items():
                    floors.setdefault(key, []).append(value)
                print(
                    f"run {k + 1} floor: {phases['floor']:.2f} s (import {phases['import']:.2f}, "
                    f"read {phases['read']:.2f}, mesh {phases['mesh']:.2f})",
                    flush=True,
                )
    medians = {label: statistics.median(t) for label, t in times.items()}
    print(f"\nrollerworm check --steps {args.steps}, whole process, median of {args.runs}:")
    for label, m in medians.items():
        print(f"  {label}: {m:.2f} s (runs {', '.join(f'{t:.2f}' for t in times[label])})")
        if rss[label]:
            print(f"  {label} peak RSS: median {statistics.median(rss[label]):.1f} MiB")
    if "old" in medians:
        print(f"  ratio new / old: {medians['new'] / medians['old']:.2f}")
    if args.floor:
        mid = {key: statistics.median(v) for key, v in floors.items()}
        print(
            f"  OCCT floor: {mid['floor']:.2f} s (import {mid['import']:.2f}, read "
            f"{mid['read']:.2f}, mesh of the reachable faces {mid['mesh']:.2f})"
        )
        for label in [k for k in ("old", "new") if k in medians]:
            print(f"  ratio floor / {label}: {mid['floor'] / medians[label]:.2f}")
    met = medians["new"] <= TARGET_S
    print(f"target <= {TARGET_S:g} s: {'met' if met else 'MISSED'} ({medians['new']:.2f} s)")
    return 0 if met else 1


def floor_seconds(config: str, step: str) -> dict[str, float]:
    """The OCCT floor of a check of ``step`` (see the module docstring), s, by phase."""
    start = time.perf_counter()
    from rollerworm.cad.step_io import step_solids

    imported = time.perf_counter()
    (worm,) = step_solids(step)
    read = time.perf_counter()
    from rollerworm.cad.surfaces import compound
    from rollerworm.cad.tessellation import ANGULAR_DEFLECTION, mesh_faces
    from rollerworm.checker.defaults import DEFAULT_TOLERANCE
    from rollerworm.checker.mesh_zones import MeshZones, split_faces
    from rollerworm.geometry.params import load_params
    from rollerworm.geometry.rules import resolve

    zones = MeshZones.of(resolve(load_params(config)), None, DEFAULT_TOLERANCE)
    fine, _ = split_faces(worm, zones)
    meshing = time.perf_counter()
    mesh_faces(compound(fine), DEFAULT_TOLERANCE / 2, ANGULAR_DEFLECTION, True)
    meshed = time.perf_counter()
    phases = {"import": imported - start, "read": read - imported, "mesh": meshed - meshing}
    return {**phases, "floor": sum(phases.values())}


if __name__ == "__main__":
    sys.exit(main())
