"""Growth of the worm's B-rep build time with the worm's turns and starts (issue 16).

Designs: one drive family (default ``a = 150 mm, Z2 = 120, R = 3.5 mm``, the sample's other
keys) with ``worm_starts = Z1`` in 1..4 and ``worm_length = turns x Z1 x axial pitch`` for
``turns`` in 1..6, i.e. every start's thread makes ``turns`` turns on the worm; a length the
design rules refuse is listed with the reason. Each design is built in its own interpreter
(``build_worm``, the B-rep work: groove sampling, faces, sewing, the Boolean cut), median of
``--runs``; printed per design: the time, the worm's faces, the time per face and per thread
turn (``turns x Z1``), and the ratio of the time per turn to the smallest design's, which
stays near 1 when the time grows linearly. With ``--baseline PYTHON`` the old code builds
each design too, interleaved, and the table gets its time and the ratio new / old.

    /work/venv/bin/python benchmarks/build_growth.py [--runs N] [--baseline PYTHON]
        [--turns 1,2,3,4,5,6] [--starts 1,2,3,4] [--set key=value ...]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "samples" / "paper-a75-z20.toml"
FAMILY = ("centre_distance=150", "roller_count=120", "roller_radius=3.5")

_PROBE = r"""
import json, math, sys, time
from rollerworm.geometry.errors import DesignError
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
config, runs, turns, starts, *sets = sys.argv[1:]
runs, turns, starts = int(runs), int(turns), int(starts)
try:
    base = resolve(load_params(config, [*sets, f"worm_starts={starts}"]))
    pitch = 2 * math.pi * base.a / base.z2
    design = resolve(load_params(config, [*sets, f"worm_starts={starts}",
                                          f"worm_length={turns * starts * pitch:.6f}"]))
except DesignError as exc:
    print(json.dumps(dict(refused=str(exc).splitlines()[0][:110])))
    sys.exit(0)
from rollerworm.cad.worm import build_worm, groove_faces
from rollerworm.cad import surfaces as sf
times = []
for _ in range(runs):
    t0 = time.perf_counter()
    worm = build_worm(design)
    times.append(time.perf_counter() - t0)
tool_faces = sum(len(groove_faces(g)) for g in worm.grooves) * starts
print(json.dumps(dict(seconds=sorted(times)[len(times) // 2], faces=sf.face_count(worm.shape),
                      tool_faces=tool_faces, length=design.worm_length)))
"""


def probe(python: str, config: str, runs: int, turns: int, starts: int, sets) -> dict:
    """Build one design in a fresh ``python``; its median time (s) and face counts."""
    with (
        tempfile.TemporaryDirectory() as cwd
    ):  # not the repository: -c would import its rollerworm/
        out = subprocess.run(
            [python, "-c", _PROBE, config, str(runs), str(turns), str(starts), *sets],
            capture_output=True,
            text=True,
            cwd=cwd,
        )
    if out.returncode:
        return dict(refused=f"exit {out.returncode}: {out.stderr.strip().splitlines()[-1][:100]}")
    return json.loads(out.stdout)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(SAMPLE))
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--baseline", metavar="PYTHON", default=None)
    ap.add_argument("--turns", default="1,2,3,4,5,6")
    ap.add_argument("--starts", default="1,2,3,4")
    ap.add_argument(
        "--set",
        dest="sets",
        action="append",
        default=None,
        metavar="KEY=VALUE",
        help=f"design family (default {' '.join(FAMILY)})",
    )
    args = ap.parse_args()
    sets = tuple(args.sets) if args.sets else FAMILY
    config = str(Path(args.config).resolve())
    print(f"family: {config} --set {' --set '.join(sets)}; build_worm, median of {args.runs}")
    head = (
        f"{'Z1':>3s} {'turns':>5s} {'L mm':>7s} {'faces':>6s} {'new s':>7s} "
        f"{'ms/face':>8s} {'s/turn':>7s} {'growth':>7s}"
    )
    if args.baseline:
        head += f" {'old s':>7s} {'new/old':>8s}"
    print(head, flush=True)
    base_per_turn = None
    for starts in map(int, args.starts.split(",")):
        for turns in map(int, args.turns.split(",")):
            new = probe(sys.executable, config, args.runs, turns, starts, sets)
            old = (
                probe(args.baseline, config, args.runs, turns, starts, sets)
                if args.baseline
                else None
            )
            if "refused" in new:
                print(f"{starts:3d} {turns:5d}  refused: {new['refused']}", flush=True)
                continue
            per_turn = new["seconds"] / (turns * starts)
            base_per_turn = base_per_turn or per_turn
            line = (
                f"{starts:3d} {turns:5d} {new['length']:7.1f} {new['faces']:6d} "
                f"{new['seconds']:7.2f} {1e3 * new['seconds'] / new['faces']:8.1f} "
                f"{per_turn:7.3f} {per_turn / base_per_turn:7.2f}"
            )
            if old is not None:
                line += (
                    f" {old['seconds']:7.2f} {new['seconds'] / old['seconds']:8.2f}"
                    if "seconds" in old
                    else f"  old: {old['refused']}"
                )
            print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
