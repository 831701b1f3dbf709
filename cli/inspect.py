"""``rollerworm inspect CONFIG --measured FILE --out DIR``: the measured worm against eq. (22)
and the drive it makes.

Prints each flank's deviation, the equivalent errors (cutter radius, index, lead) and the
predicted backlash and transmission error beside the design's; writes ``inspect.json``,
``deviations.csv``, ``deviation_map.png`` and ``inspect.png``
(:mod:`rollerworm.pipelines.inspection`); ``--json`` prints ``inspect.json``'s document. Exits
1 when the predicted drive jams (or has more play than ``--max-backlash-arcsec``), like
``check``. The method: :mod:`rollerworm.inspection.inspect`, ``docs/model.md`` section 18.
"""

from __future__ import annotations

import argparse
import json

from ..geometry.flank_maps import DEFAULT_DEGREE
from ..inspection.defaults import DEFAULT_FAR_MM, DEFAULT_MARGIN_MM, Register
from .options import assembly_errors, check_out_dir, error_option, hold_out, whole_number


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm inspect``."""
    parser.add_argument(
        "--measured",
        required=True,
        metavar="FILE",
        help="probe_plan.csv with x_measured_mm, y_measured_mm, z_measured_mm added; a CSV of "
        "id and those (with --plan); or a point cloud: CSV of x, y, z, or a PLY/STL scan",
    )
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument(
        "--plan", metavar="FILE", help="the probe plan, for a measured file of ids only"
    )
    parser.add_argument(
        "--register",
        default=Register.FULL.value,
        choices=[r.value for r in Register],
        help="fit the part's placement: none (measured in the worm frame), axis (the axis "
        "only; angle and axial position from the datums), full (all six, default)",
    )
    parser.add_argument(
        "--probe-radius",
        default=0.0,
        metavar="MM",
        help="probe ball radius taken off along the normal, mm (default 0: surface points)",
    )
    error_option(parser)
    parser.add_argument(
        "--steps", default=360, metavar="N", help="worm angles per wheel pitch (default 360)"
    )
    parser.add_argument(
        "--split-shift",
        default=0.0,
        metavar="MM",
        help="split worm: section B's axial shift in the predicted drive, mm (default 0)",
    )
    parser.add_argument(
        "--map-degree",
        default=DEFAULT_DEGREE,
        metavar="N",
        help=f"total degree of each flank's deviation map (default {DEFAULT_DEGREE})",
    )
    parser.add_argument(
        "--margin",
        default=DEFAULT_MARGIN_MM,
        metavar="MM",
        help="a scan's points count only this far inside a flank's edges, mm "
        f"(default {DEFAULT_MARGIN_MM:g})",
    )
    parser.add_argument(
        "--far",
        default=DEFAULT_FAR_MM,
        metavar="MM",
        help="a point farther than this from its flank is not on it, mm "
        f"(default {DEFAULT_FAR_MM:g})",
    )
    parser.add_argument(
        "--max-backlash-arcsec",
        default=None,
        metavar="ARCSEC",
        help="fail (exit 1) when the predicted play exceeds this (default: only interference)",
    )
    parser.add_argument("--json", action="store_true", help="print inspect.json's document")


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm inspect``: inspect, print, write; 0 pass / 1 interference or play."""
    from pathlib import Path

    from ..checker.defaults import CHECK_RANGES
    from ..contact.tca import check_split_shift, check_steps
    from ..inspection.defaults import INSPECT_RANGES
    from ..pipelines.inspection import inspect_document, run_inspect

    probe = INSPECT_RANGES["probe_radius"].check(args.probe_radius, "probe_radius")
    degree = INSPECT_RANGES["degree"].check(whole_number(args.map_degree, "degree"), "degree")
    margin = INSPECT_RANGES["margin"].check(args.margin, "margin")
    far = INSPECT_RANGES["far_mm"].check(args.far, "far_mm")
    steps = check_steps(whole_number(args.steps, "steps"))
    shift = check_split_shift(args.split_shift, params.layout)
    limit = None
    if args.max_backlash_arcsec is not None:
        limit = CHECK_RANGES["max_backlash_arcsec"].check(
            args.max_backlash_arcsec, "max_backlash_arcsec"
        )
    errors = assembly_errors(args)
    for name, path in (("measured", args.measured), ("plan", args.plan)):
        if path is not None and not Path(path).is_file():
            from ..geometry.errors import DesignError

            raise DesignError(f"--{name} {path!r} does not exist", f"--{name}")
    out = check_out_dir(args.out)
    with hold_out(out, "inspect"):
        done = run_inspect(
            params,
            args.measured,
            out,
            args.plan,
            errors,
            register=args.register,
            probe_radius=probe,
            steps=steps,
            split_shift=shift,
            degree=int(degree),
            margin=margin,
            far_mm=far,
            max_backlash_arcsec=limit,
        )
    r, design = done.result, done.design
    if args.json:
        print(json.dumps(inspect_document(design, r), indent=1, default=float))
    elif not args.quiet:
        _print(r, len(design.sections()))
        print(f"wrote {done.paths[0]}, {', '.join(p.name for p in done.paths[1:])}")
    return 0 if r.verdict == "pass" else 1


def _print(r, sections: int) -> None:
    from ..inspection.flanks import key_text
    from ..inspection.inspect import Status

    used = int((r.status == Status.OK).sum())
    print(
        f"inspected {len(r.status)} points ({used} used, {len(r.outliers)} outliers, "
        f"{int((r.status == Status.OFF_FLANK).sum())} off the flanks), {r.register.value} "
        f"registration, noise {r.noise_um:.2f} um"
    )
    if r.outliers:
        print("  outliers (file rows): " + ", ".join(str(x) for x in r.outliers[:20])
              + (" ..." if len(r.outliers) > 20 else ""))  # fmt: skip
    for f in r.flanks:
        if f.points:
            print(
                f"  {key_text(f.key, sections)}: mean {f.mean_um:+.2f} um, peak-to-peak "
                f"{f.peak_to_peak_um:.2f} um, map residual rms {f.map_rms_um:.2f} um"
            )
    for s in r.starts:
        where = f"section {'AB'[s.section]} " if sections > 1 else ""
        index = f"index error {s.index_error_arcsec:+.1f} arcsec, " if r.deviation.z1 > 1 else ""
        print(
            f"  {where}start {s.start}: cutter radius error {s.cutter_radius_error_um:+.2f} um, "
            f"{index}lead error {s.lead_error_um_per_turn:+.2f} um/turn"
        )
    p, n = r.predicted, r.nominal
    print(
        f"  predicted backlash {p.backlash_min_arcsec:.2f} .. {p.backlash_max_arcsec:.2f} arcsec "
        f"(as designed {n.backlash_min_arcsec:.2f} .. {n.backlash_max_arcsec:.2f}); TE p-p "
        + ", ".join(
            f"{f} {v:.2f} ({n.te_peak_to_peak_arcsec[f]:.2f})"
            for f, v in p.te_peak_to_peak_arcsec.items()
        )
        + " arcsec"
    )
    if p.zero_backlash_shift_mm is not None:
        print(f"  split: section B shift for zero play {1000 * p.zero_backlash_shift_mm:+.2f} um")
    print(f"verdict: {r.verdict}")
