"""``rollerworm report CONFIG --out DIR [--torque NM --speed RPM] [--error NAME=VALUE ...]
[--tolerances TOL.toml --samples N]``: one self-contained ``report.html``.

The page opens from the file system with no network: the 3D view of the assembly (orbit,
zoom, part visibility, a worm-angle slider, a section of the mesh zone), the design table,
limits and warnings, the check's verdict, the meshing analysis, the tca and, when asked for,
the load, the stiffness loop and the tolerance analysis (:mod:`rollerworm.pipelines.report`).
Each command's own files go into a sub-folder of ``DIR``. Exit 1 when the check fails
(interference or play above the limit), as ``rollerworm check``.
"""

from __future__ import annotations

import argparse
import sys

from ..geometry.errors import DesignError
from .options import assembly_errors, check_out_dir, error_option, hold_out, number_option


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm report``."""
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument(
        "--torque", type=float, default=None, metavar="NM",
        help="wheel torque of the load and stiffness sections, N m (with --speed)",
    )  # fmt: skip
    parser.add_argument(
        "--speed", type=float, default=None, metavar="RPM",
        help="worm speed of the load section, 1/min (with --torque)",
    )  # fmt: skip
    error_option(parser)
    parser.add_argument(
        "--tolerances", default=None, metavar="TOL.toml",
        help="add the tolerance section: the file of `rollerworm tolerance`",
    )  # fmt: skip
    parser.add_argument(
        "--samples", type=int, default=None, metavar="N",
        help="assemblies of the tolerance section (default 200; with --tolerances)",
    )  # fmt: skip
    parser.add_argument("--seed", type=int, default=0, help="seed of the samples (default 0)")


def _check_pairs(args: argparse.Namespace) -> None:
    """Refuse a torque without a speed (or the other way round), and samples without a file.

    Raises:
        DesignError: Naming the option (``--speed``, ``--torque``, ``--samples``).
    """
    if (args.torque is None) != (args.speed is None):
        missing, given = ("--speed", "--torque") if args.speed is None else ("--torque", "--speed")
        raise DesignError(
            f"{missing} must be given with {given}: the load section needs both (the "
            "stiffness loop takes the torque)",
            missing,
        )
    if args.samples is not None and args.tolerances is None:
        raise DesignError("--samples needs --tolerances TOL.toml", "--samples")


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm report``: write the page; 0 when the check passes, 1 when it fails."""
    from ..pipelines.report import REPORT_STAGES, write_report

    # every option is checked before the folder is created
    _check_pairs(args)
    errors = assembly_errors(args)
    torque, speed = (
        None if value is None else number_option(value, flag, 0.0, lo_open=True, unit=unit)
        for value, flag, unit in (
            (args.torque, "--torque", "N m"),
            (args.speed, "--speed", "1/min"),
        )
    )
    spec, samples = None, 200
    if args.tolerances is not None:
        from ..pipelines.tolerance import check_samples
        from ..tolerance.spec import load_tolerances

        samples = check_samples(args.samples if args.samples is not None else 200)
        spec = load_tolerances(args.tolerances)
    seed = int(number_option(args.seed, "--seed", 0, 2**31 - 1))
    check_out_dir(args.out)
    with hold_out(args.out, "report"):
        from tqdm import tqdm

        stages = [s for s in REPORT_STAGES if s != "tolerance" or spec is not None]
        bar = tqdm(
            total=len(stages), disable=args.quiet or not sys.stderr.isatty(), unit="step",
            desc="report",
        )  # fmt: skip

        def progress(name: str) -> None:
            bar.set_postfix_str(name)
            bar.update()

        try:
            done = write_report(
                params, args.out, args.config or "", torque, speed, errors, spec, samples, seed,
                progress=progress,
            )  # fmt: skip
        finally:
            bar.close()
    result = done.check
    if not args.quiet:
        print(
            f"wrote {done.path} ({done.size_bytes / 1e6:.1f} MB) in "
            f"{done.timings['total_s']:.1f} s; check {'passes' if result.passed else 'FAILS'}"
        )
    for finding in result.failures():
        print(f"rollerworm report: FAIL {finding.describe()}", file=sys.stderr)
    return 0 if result.passed else 1
