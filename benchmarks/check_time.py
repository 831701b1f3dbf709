"""Wall time of ``rollerworm.checker.cycle.check`` on the sample: 360 steps, median of 3.

Usage: ``python benchmarks/check_time.py [WORM.step|.stl] [--steps N] [--repeat K] [--baseline K]
[--failing-radius R]``. Without a worm file it builds the sample's CAD worm and writes it to
STEP (not timed); each timed run reads and tessellates that file, as ``rollerworm check --worm
worm.step`` does. Prints every run's time, the median and the check's figures, and same-run
baselines (the machine may be shared, so compare ratios): the cost of one step's boolean of the
old method (worm wedges of the sector with all parts of the step, median of 10) and, unless
``--baseline 0``, the boolean-only method (``prefilter=False``: every part whose box meets the
worm goes to manifold3d) timed ``--baseline`` times, with a check that both give the same
figures.

The interfering case (unless ``--failing-radius 0``): the worm built with ``roller_radius=R``
(default 6.97, a groove too narrow) checked against the sample, timed ``--repeat`` times in
the same run, interleaved with the passing worm; prints its median, its figures, the ratio
failing / passing of the medians (the target is 1: an interfering worm is checked as fast as a
passing one) and, with ``--baseline``, that its figures equal the boolean-only method's.

A STEP worm is also read all fine and zoned (:mod:`rollerworm.checker.mesh_zones`, issue 24):
both read + mesh times, triangle counts, and whether the all-fine mesh's check has the same
figures as the zoned check's.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from rollerworm.checker.cycle import check
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

sys.path.insert(0, str(Path(__file__).resolve().parent))
import hobbing_baseline  # noqa: E402


def main(argv=None) -> int:
    """Time the check and print the figures."""
    ap = argparse.ArgumentParser()
    ap.add_argument("worm", nargs="?")
    ap.add_argument("--steps", type=int, default=360)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--tolerance", type=float, default=0.01)
    ap.add_argument(
        "--baseline", type=int, default=1, help="runs of the boolean-only method (0: skip)"
    )
    ap.add_argument(
        "--failing-radius",
        type=float,
        default=6.97,
        help="roller radius of the interfering worm, mm (0: skip that case)",
    )
    args = ap.parse_args(argv)
    design = resolve(load_params(hobbing_baseline.SAMPLE))
    worm = args.worm if args.worm is not None else _step_worm(design)
    failing = None
    if args.failing_radius:
        failing = _step_worm(
            resolve(
                load_params(hobbing_baseline.SAMPLE, (f"roller_radius={args.failing_radius:g}",))
            )
        )
    times, bad_times = [], []
    for _ in range(args.repeat):
        result, t = _timed(design, worm, args)
        times.append(t)
        print(f"run {len(times)}: {t:.2f} s", flush=True)
        if failing is not None:
            bad, t = _timed(design, failing, args)
            bad_times.append(t)
            print(f"interfering run {len(bad_times)}: {t:.2f} s", flush=True)
    med = statistics.median(times)
    print(
        f"median of {args.repeat}: {med:.2f} s for {args.steps} steps "
        f"(target <= 20 s); {int(result.boolean_parts.sum())} parts went to manifold3d, "
        f"{int(result.rollers_tested.sum())} roller poses tested"
    )
    _figures(result)
    if failing is not None:
        bad_med = statistics.median(bad_times)
        print(
            f"interfering worm (roller_radius={args.failing_radius:g}): median of "
            f"{args.repeat}: {bad_med:.2f} s; {int(bad.clipped_parts.sum())} parts' volumes "
            f"from the clipped triangles, {int(bad.boolean_parts.sum())} to manifold3d"
        )
        _figures(bad)
        print(f"ratio interfering / passing (medians, same run): {bad_med / med:.2f} (target 1)")
    if str(worm).lower().endswith((".step", ".stp")):
        _zones(design, worm, result, args)
    one = _one_boolean(design, worm, args.tolerance)
    print(
        f"baseline: one step's boolean of the old method (sector wedges ^ tested parts) "
        f"{one * 1e3:.1f} ms median of 10; the check costs {med / one:.0f} of them"
    )
    if args.baseline > 0:
        old = []
        for _ in range(args.baseline):
            t0 = time.perf_counter()
            ref = check(design, worm, steps=args.steps, tolerance=args.tolerance, prefilter=False)
            old.append(time.perf_counter() - t0)
            print(f"boolean-only run {len(old)}: {old[-1]:.2f} s", flush=True)
        print(
            f"baseline: boolean-only method median of {args.baseline}: "
            f"{statistics.median(old):.2f} s ({int(ref.boolean_parts.sum())} parts to manifold3d)"
            f"; speed-up {statistics.median(old) / med:.1f}x; same figures: {_same(result, ref)}"
        )
        if failing is not None:
            t0 = time.perf_counter()
            ref = check(
                design, failing, steps=args.steps, tolerance=args.tolerance, prefilter=False
            )
            print(
                f"baseline: interfering worm, boolean-only method: "
                f"{time.perf_counter() - t0:.2f} s ({int(ref.boolean_parts.sum())} parts to "
                f"manifold3d); same figures: {_same(bad, ref)} (largest volume difference "
                f"{_volume_difference(bad, ref):.2g} mm^3)"
            )
    return 0


def _step_worm(design) -> Path:
    """The design's CAD worm written to a temporary STEP file (not timed)."""
    from rollerworm.cad.worm import build_worm
    from rollerworm.export.step import write_step_shape

    path = Path(tempfile.mkdtemp()) / "worm.step"
    write_step_shape(path, build_worm(design).shape, "worm")
    return path


def _timed(design, worm, args):
    t0 = time.perf_counter()
    result = check(design, worm, steps=args.steps, tolerance=args.tolerance)
    return result, time.perf_counter() - t0


def _zones(design, worm, result, args) -> None:
    """The worm read all fine against zoned (:mod:`rollerworm.checker.mesh_zones`, what the
    check does): median read + mesh time of ``--repeat`` runs each, interleaved, triangle
    counts, and the check of the all-fine mesh against ``result`` (the zoned one's)."""
    from rollerworm.checker.mesh_zones import MeshZones
    from rollerworm.checker.worm_mesh import load_worm

    zones = MeshZones.of(design, None, args.tolerance)
    times: dict[str, list[float]] = {"all fine": [], "zoned": []}
    meshes = {}
    for _ in range(args.repeat):
        for label, z in (("all fine", None), ("zoned", zones)):
            t0 = time.perf_counter()
            meshes[label] = load_worm(worm, args.tolerance, z)
            times[label].append(time.perf_counter() - t0)
    for label, t in times.items():
        print(
            f"worm read + mesh, {label}: median {statistics.median(t):.2f} s, "
            f"{len(meshes[label].faces)} triangles"
        )
    fine = check(design, meshes["all fine"], steps=args.steps, tolerance=args.tolerance)
    print(f"all-fine mesh: same figures as the zoned check: {_same(result, fine)}")


def _figures(result) -> None:
    print(
        f"passed {result.passed}  backlash {result.backlash_arcsec:.2f} arcsec "
        f"(limit {result.max_backlash_arcsec:.2f})  penetration {result.penetration_mm:.4f} mm  "
        f"volume {result.volume_mm3:.6g} mm^3"
    )


def _volume_difference(result, ref) -> float:
    return max(
        float(np.abs(result.step_volume_mm3[k] - ref.step_volume_mm3[k]).max())
        for k in ref.step_volume_mm3
    )


def _same(result, ref) -> bool:
    """Same figures: backlash and penetration equal, volumes equal to round-off (1e-8 rel.;
    the boolean-only method sums booleans over plane-cut worm wedges)."""
    return (
        all(
            np.allclose(result.step_volume_mm3[k], ref.step_volume_mm3[k], rtol=1e-8, atol=1e-12)
            for k in ref.step_volume_mm3
        )
        and result.backlash_arcsec == ref.backlash_arcsec
        and result.penetration_mm == ref.penetration_mm
    )


def _one_boolean(design, worm, tol: float, repeat: int = 10) -> float:
    """Median wall time of one step's boolean of the old method at phi1 = 0: the sector wedges
    intersected with all tested parts composed (the call every step made before the prefilter)."""
    import manifold3d as m3d

    from rollerworm.checker.interference import WormWedges, _volume, placed_parts
    from rollerworm.checker.wheel_solids import roller_affine, roller_solids
    from rollerworm.checker.worm_mesh import worm_mesh
    from rollerworm.geometry.wheel import WheelLayout

    mesh = worm_mesh(worm, design, tol)
    geom = WheelLayout.of(design)
    wedges = WormWedges.split(mesh.solid, mesh.vertices)
    solids = roller_solids(geom, tol, None)  # per roller: none has its own radius here
    phi2 = float(design.envelope.wheel_angle(0.0, 0, design.z2))
    mats = {
        j: roller_affine(design, 0.0, phi2 + 2 * math.pi * j / design.z2) for j in range(design.z2)
    }
    rollers, wheel = placed_parts(wedges, solids, mats, mats[0])
    part = m3d.Manifold.compose(list(rollers.values()) + ([wheel] if wheel is not None else []))
    cells = wedges.sector(0.0, geom.u_min - tol)
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        _volume(cells, part)
        out.append(time.perf_counter() - t0)
    return statistics.median(out)


if __name__ == "__main__":
    sys.exit(main())
