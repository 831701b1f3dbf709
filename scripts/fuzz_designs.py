"""Random designs over the documented parameter space: each builds a sound worm or is refused.

Every case runs in its own Python process with a timeout, started by a task on the
exploration's executor (:class:`rollerworm.exploration.executor.Executor`: a dask local cluster
of ``--jobs`` workers, or ``--scheduler ADDRESS``, whose workers need this script at the same
path). A case is

* **built**: the design resolves, the B-rep worm builds and passes the worm audit
  :func:`rollerworm.cad.audit.audit_worm` (one solid, valid, STEP volume round trip within
  1e-4 mm x area, B-rep volume within deflection x area of a watertight STL, flank within
  1 um of random analytic points of eq. (22), optionally no self-intersection by
  BOPAlgo_CheckerSI) and ``rollerworm check`` over a mesh cycle (no roller, pin or wheel
  penetrates, backlash under the default limit);
* **refused**: :func:`~rollerworm.geometry.rules.resolve` or the worm construction raises
  :class:`~rollerworm.geometry.errors.DesignError` with a reason;
* **failed**: a CAD check fails, or any other exception / crash;
* **hung**: the process did not finish within the timeout.

Usage (opt-in; the default test run uses ~10 designs via ``tests/test_random_designs.py``)::

    python scripts/fuzz_designs.py --count 300 [--seed 2026] [--timeout 300] [--jobs 2]
        [--scheduler ADDRESS] [--no-self-intersection] [--json fuzz-summary.json]

prints the counts, every refusal reason with its count, every failure and hang, and writes a
JSON summary with each case's parameters and outcome (reproduce one case with ``--one``).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import re
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

from rollerworm.export.atomic import atomic_path

# documented valid space (issue 6). The roller radius is drawn as a fraction of the largest
# radius the wheel holds without colliding rollers at the rule gap 0.2 R,
# R_max = 2 a sin(pi / Z2) / 2.2; fractions above 1 probe that refusal.
SPACE = {
    "centre_distance": (40.0, 200.0),
    "worm_starts": (1, 3),
    "roller_count": (15, 60),
    "roller_radius_fraction": (0.3, 1.1),
    "throat_coefficient": (0.1, 0.5),
    "hand": ("right", "left"),
    "layout": ("single", "split"),
}
DEFAULT_SEED = 2026
DEFAULT_TIMEOUT_S = 300.0
FLANK_POINTS = 300  # random analytic points per flank measured for the deviation
CHECK_STEPS = 24  # mesh-cycle steps of the interference / backlash check per design
# STL and check meshes: 0.05 mm (a fine 3D-printing tolerance) and a check at 0.1 mm that reuses
# that triangulation (OCCT keeps it). At `rollerworm build`'s 0.01 mm a 250 mm worm spends
# ~3 min meshing, which made the 300-design run take hours; the flank's accuracy is measured
# at 1 um by the random analytic points, and the five samples' tests use 0.01 mm.
STL_TOLERANCE_MM = 0.05
CHECK_TOLERANCE_MM = 2 * STL_TOLERANCE_MM


def max_roller_radius(a: float, z2: int) -> float:
    """Largest roller radius whose neighbours keep the rule gap 0.2 R: chord pitch / 2.2, mm."""
    return 2 * a * math.sin(math.pi / z2) / 2.2


def design_values(
    a: float, z1: int, z2: int, r_fraction: float, k1: float, hand: str, layout: str
) -> dict:
    """Configuration keys of one point of :data:`SPACE` (lengths rounded to 1 um)."""
    return dict(
        centre_distance=round(a, 3),
        worm_starts=int(z1),
        roller_count=int(z2),
        roller_radius=round(r_fraction * max_roller_radius(a, z2), 3),
        throat_coefficient=round(k1, 4),
        hand=hand,
        layout=layout,
    )


def random_values(rng) -> dict:
    """One random design of :data:`SPACE` from a ``random.Random``."""
    s = SPACE
    return design_values(
        rng.uniform(*s["centre_distance"]),
        rng.randint(*s["worm_starts"]),
        rng.randint(*s["roller_count"]),
        rng.uniform(*s["roller_radius_fraction"]),
        rng.uniform(*s["throat_coefficient"]),
        rng.choice(s["hand"]),
        rng.choice(s["layout"]),
    )


def _lap(figures: dict, name: str, since: float) -> float:
    now = time.perf_counter()
    figures[f"{name}_seconds"] = round(now - since, 2)
    return now


def _refused(stage: str, exc, started: float) -> dict:
    return dict(
        status="refused",
        stage=stage,
        parameter=exc.parameter,
        reason=str(exc),
        seconds=round(time.perf_counter() - started, 2),
    )


def run_case(
    values: dict, seed: int = 0, flank_points: int = FLANK_POINTS, self_intersection: bool = True
) -> dict:
    """Resolve, build and check one design in this process.

    Args:
        values: Configuration keys.
        seed: Seed of the random flank points.
        flank_points: Random analytic points per flank.
        self_intersection: Also run BOPAlgo_CheckerSI (the slowest check).

    Returns:
        ``status`` (built / refused / failed) with the measured figures, or the refusal's
        stage (``design`` or ``cad``), parameter and reason, or the failed checks.
    """
    started = time.perf_counter()
    from rollerworm.geometry.errors import DesignError
    from rollerworm.geometry.params import params_from_mapping
    from rollerworm.geometry.rules import resolve

    try:
        design = resolve(params_from_mapping(values))
    except DesignError as exc:
        return _refused("design", exc, started)

    from rollerworm.cad.audit import audit_worm
    from rollerworm.cad.worm import build_worm

    built_at = time.perf_counter()
    try:
        shape = build_worm(design).shape
    except DesignError as exc:
        return _refused("cad", exc, started)
    figures = {
        "worm_length_mm": design.worm_length,
        "build_seconds": round(time.perf_counter() - built_at, 2),
    }
    stage = time.perf_counter()
    audit = audit_worm(
        design,
        shape,
        flank_points=flank_points,
        seed=seed,
        step=True,
        stl_tolerance=STL_TOLERANCE_MM,
        self_intersection=self_intersection,
    )
    _lap(figures, "audit", stage)
    figures.update(audit.figures())
    failed = list(audit.failures)
    from rollerworm.checker.cycle import check

    checked_at = time.perf_counter()
    mesh_check = check(design, shape, steps=CHECK_STEPS, tolerance=CHECK_TOLERANCE_MM)
    figures["check_seconds"] = round(time.perf_counter() - checked_at, 2)
    figures.update(
        check_penetration_mm=mesh_check.penetration_mm,
        check_volume_mm3=mesh_check.volume_mm3,
        check_backlash_arcsec=mesh_check.backlash_arcsec,
    )
    failed += [f"check: {f.describe()}" for f in mesh_check.failures()]
    figures["seconds"] = round(time.perf_counter() - started, 2)
    return dict(status="failed" if failed else "built", failed=failed, **figures)


def run_in_subprocess(
    values: dict,
    seed: int = 0,
    timeout: float = DEFAULT_TIMEOUT_S,
    flank_points: int = FLANK_POINTS,
    self_intersection: bool = True,
) -> dict:
    """:func:`run_case` in a fresh interpreter; ``hung`` after ``timeout`` seconds.

    Returns:
        The case result plus ``values`` and ``seed``; a crash or uncaught exception is
        ``failed`` with the end of its stderr.
    """
    with tempfile.TemporaryDirectory() as tmp:
        result_file = Path(tmp) / "result.json"
        cmd = [
            sys.executable,
            str(Path(__file__).resolve()),
            "--one",
            json.dumps(values),
            "--seed",
            str(seed),
            "--flank-points",
            str(flank_points),
            "--result",
            str(result_file),
        ] + ([] if self_intersection else ["--no-self-intersection"])
        started = time.perf_counter()
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            result = dict(status="hung", timeout_s=timeout)
        else:
            if result_file.is_file():
                result = json.loads(result_file.read_text())
            else:
                tail = (proc.stderr or proc.stdout).strip().splitlines()[-5:]
                result = dict(
                    status="failed", failed=[f"exit code {proc.returncode}"], error="\n".join(tail)
                )
        result.setdefault("seconds", round(time.perf_counter() - started, 2))
    return dict(values=values, seed=seed, **result)


def reason_kind(result: dict) -> str:
    """A refusal reason without its numbers, to count refusals of the same kind."""
    text = re.sub(r"(?<![\w.])-?\d+(\.\d+)?(e[+-]?\d+)?(?!\w)", "#", result["reason"])
    return f"{result['stage']}: {text}"


def summarize(results: list[dict]) -> dict:
    """Counts per status, refusal kinds with counts and examples, failures and hangs."""
    counts = collections.Counter(r["status"] for r in results)
    kinds = collections.Counter(reason_kind(r) for r in results if r["status"] == "refused")
    examples = {}
    for r in results:
        if r["status"] == "refused":
            examples.setdefault(reason_kind(r), dict(values=r["values"], reason=r["reason"]))
    return dict(
        count=len(results),
        **{k: counts.get(k, 0) for k in ("built", "refused", "failed", "hung")},
        refusal_kinds=[dict(kind=k, count=n, example=examples[k]) for k, n in kinds.most_common()],
        failures=[r for r in results if r["status"] in ("failed", "hung")],
    )


def _one(args) -> int:
    values = json.loads(args.one)
    try:
        result = run_case(values, args.seed, args.flank_points, args.self_intersection)
    except Exception:  # noqa: BLE001 - a crash of the product is the finding
        result = dict(status="failed", failed=["exception"], error=traceback.format_exc())
    text = json.dumps(result, default=float)
    if args.result:
        Path(args.result).write_text(text)
    else:
        print(text)
    return 0


def _write_summary(args, results: list[dict]) -> dict:
    summary = summarize(results)
    summary.update(
        seed=args.seed,
        timeout_s=args.timeout,
        requested=args.count,
        self_intersection=args.self_intersection,
        cases=results,
    )
    with atomic_path(Path(args.json)) as tmp:
        tmp.write_text(json.dumps(summary, indent=1, default=float) + "\n")
    return summary


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=300, help="number of random designs")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED)
    parser.add_argument(
        "--timeout",
        type=float,
        default=DEFAULT_TIMEOUT_S,
        help="seconds per design before it counts as hung",
    )
    parser.add_argument("--flank-points", type=int, default=FLANK_POINTS)
    parser.add_argument("--json", default="fuzz-summary.json", help="summary file")
    parser.add_argument(
        "--jobs", type=int, default=2, help="designs run at once (workers of the local cluster)"
    )
    parser.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on an existing dask cluster instead of a local one",
    )
    parser.add_argument(
        "--no-self-intersection",
        dest="self_intersection",
        action="store_false",
        help="skip BOPAlgo_CheckerSI (the slowest check)",
    )
    parser.add_argument("--one", metavar="JSON", help=argparse.SUPPRESS)
    parser.add_argument("--result", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.one:
        return _one(args)

    import random

    from rollerworm.exploration.executor import Executor

    rng = random.Random(args.seed)
    designs = [random_values(rng) for _ in range(args.count)]
    with Executor(args.scheduler, None if args.scheduler else max(1, args.jobs)) as executor:
        futures = [
            executor.submit(
                run_in_subprocess,
                values,
                args.seed + k,
                args.timeout,
                args.flank_points,
                args.self_intersection,
            )
            for k, values in enumerate(designs)
        ]
        results = []
        for k, future in enumerate(futures):
            r = future.result()
            results.append(r)
            if r["status"] == "hung":
                extra = f"no result within {args.timeout:g} s"
            else:
                extra = (
                    r.get("reason")
                    or "; ".join(r.get("failed", []))
                    or f"deviation {r.get('max_flank_deviation_mm', float('nan')) * 1000:.3f} um"
                )
            print(
                f"[{k + 1}/{args.count}] {r['status']:8s} {r['seconds']:6.1f} s  "
                f"{json.dumps(r['values'])}  {extra[:160]}",
                flush=True,
            )
            summary = _write_summary(args, results)  # after every case: a stopped run keeps it
    print(
        f"\n{summary['count']} designs (seed {args.seed}): {summary['built']} built, "
        f"{summary['refused']} refused, {summary['failed']} failed, {summary['hung']} hung"
    )
    for kind in summary["refusal_kinds"]:
        print(f"  refused x{kind['count']:3d}  {kind['kind']}")
    for r in summary["failures"]:
        print(
            f"  {r['status'].upper()}  {json.dumps(r['values'])}  "
            f"{'; '.join(r.get('failed', []))} {r.get('error', '')[-300:]}"
        )
    print(f"wrote {args.json}")
    return 0 if summary["failed"] == summary["hung"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
