"""``rollerworm tca CONFIG [--error NAME=VALUE ...]``: tooth contact analysis under assembly errors.

Prints the backlash range, the peak-to-peak transmission error per flank, whether the assembly
jams or makes edge contact, the applied errors and, for a split worm, the zero-backlash shift of
section B; ``--json`` prints ``tca.json``'s document. ``--out DIR`` writes ``tca.csv``,
``tca.png`` and ``tca.json`` (:mod:`rollerworm.pipelines.tca`). ``--sensitivity`` adds the table of
d(backlash)/d(error) and d(TE p-p)/d(error) at the nominal drive. Method:
:mod:`rollerworm.contact.tca`.
"""

from __future__ import annotations

import argparse
import json

from ..contact.tca import DEFAULT_STEPS, check_split_shift, check_steps
from ..geometry.choices import Layout
from ..geometry.envelope import FLANKS
from .options import assembly_errors, check_out_dir, error_option, hold_out


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm tca``."""
    error_option(parser)
    parser.add_argument(
        "--steps",
        type=int,
        default=DEFAULT_STEPS,
        help=f"worm angle steps over one wheel pitch (default {DEFAULT_STEPS}; "
        "a whole wheel turn with index errors or radius errors that differ between rollers)",
    )
    parser.add_argument(
        "--split-shift",
        type=float,
        default=0.0,
        metavar="MM",
        help="split worm: axial shift of section B against section A, mm, + = +z (default 0)",
    )
    parser.add_argument(
        "--sensitivity",
        action="store_true",
        help="also print d(backlash)/d(error) and d(TE p-p)/d(error) at the "
        "nominal drive, per um / arcmin / arcsec",
    )
    parser.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help="write tca.csv, tca.png and tca.json into DIR (created)",
    )
    parser.add_argument(
        "--json",
        action="store_true",
        help="print tca.json's document (summary and every step) as JSON",
    )


def _check_options(args: argparse.Namespace):
    """Validate every option before any work; returns the errors.

    Raises:
        DesignError: Naming the option or the error.
    """
    errors = assembly_errors(args)
    check_steps(args.steps)
    check_split_shift(args.split_shift)
    if args.out is not None:
        check_out_dir(args.out)
    return errors


def _print_table(result, sens) -> None:
    te = result.te_peak_to_peak_arcsec
    lines = [
        (
            "backlash",
            f"{result.backlash_min_arcsec:.4f} .. {result.backlash_max_arcsec:.4f} "
            "arcsec"
            + ("  (negative: the parts overlap, the assembly jams)" if result.jammed else ""),
        ),
        ("TE peak-to-peak", f"flank A {te['A']:.4f} arcsec, flank B {te['B']:.4f} arcsec"),
        (
            "TE range",
            "  ".join(
                f"{f} {result.te_arcsec[f].min():.4f} .. {result.te_arcsec[f].max():.4f}"
                for f in FLANKS
            )
            + " arcsec",
        ),
        ("jammed", "yes" if result.jammed else "no"),
        ("edge contact", "yes" if result.edge_contact else "no"),
        (
            "errors",
            result.errors.text(),
        ),
        ("steps", f"{len(result.phi1)}"),
    ]
    if result.layout == Layout.SPLIT:
        lines.append(("split shift", f"{result.split_shift_mm:g} mm"))
    if result.zero_backlash_shift_mm is not None:
        lo, hi = result.shift_range_mm
        lines.append(
            (
                "zero-backlash shift",
                f"{result.zero_backlash_shift_mm:.5f} mm "
                f"(overlap-free up to {lo:.5f} mm, play-free from {hi:.5f} mm)",
            )
        )
    width = max(len(k) for k, _ in lines)
    for k, v in lines:
        print(f"{k.ljust(width)}  {v}")
    if sens is not None:
        print("sensitivity at the nominal drive (per unit error; + / - error):")
        heads = ["error", "unit", "d backlash max", "d backlash min", "d TE p-p A", "d TE p-p B"]
        rows = [
            [
                r["error"],
                r["unit"],
                f"{r['backlash_max_plus']:+.4g} / {r['backlash_max_minus']:+.4g}",
                f"{r['backlash_min_plus']:+.4g} / {r['backlash_min_minus']:+.4g}",
                f"{r['te_pp_A']:.4g}",
                f"{r['te_pp_B']:.4g}",
            ]
            for r in sens.rows()
        ]
        widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(heads)]
        for row in [heads] + rows:
            print("  ".join(c.ljust(w) for c, w in zip(row, widths)))
        print(
            f"largest |d backlash / d error|: {sens.max_backlash_sensitivity:.4g} arcsec per "
            "unit (um, arcmin, arcsec)"
        )


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm tca``: print the summary; write the files with ``--out``."""
    errors = _check_options(args)
    from ..pipelines.tca import run_tca

    with hold_out(args.out, "tca"):
        done = run_tca(params, errors, args.steps, args.split_shift, args.sensitivity, args.out)
    if args.json:
        print(json.dumps(done.document, indent=1))
    elif not args.quiet:
        _print_table(done.result, done.sensitivity)
        if done.paths:
            print(f"wrote {done.paths[0]}, {', '.join(p.name for p in done.paths[1:])}")
    return 0
