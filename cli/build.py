"""``rollerworm build CONFIG --out DIR``: worm and wheel solids, STEP/STL/GLB/3MF, report.

The files and their frames: :mod:`rollerworm.pipelines.build`.
"""

from __future__ import annotations

import sys

from ..geometry.errors import DesignError
from .options import check_out_dir, hold_out, number_option, phi1_deg

DEFAULT_FORMATS = "step,stl,glb"
FORMATS = ("step", "stl", "3mf", "glb")


def add_arguments(parser) -> None:
    """Options of ``rollerworm build``."""
    parser.add_argument("--out", required=True, help="output folder (created if missing)")
    parser.add_argument(
        "--phi1",
        type=float,
        default=0.0,
        metavar="DEG",
        help="worm angle of the assembly, degrees (default 0)",
    )
    parser.add_argument(
        "--stl-tolerance",
        type=float,
        default=0.01,
        metavar="MM",
        help="linear deflection of STL/3MF/GLB tessellation, mm (default 0.01)",
    )
    parser.add_argument(
        "--formats",
        default=DEFAULT_FORMATS,
        help=f"comma list of {', '.join(FORMATS)} (default {DEFAULT_FORMATS})",
    )


def formats_option(text: str) -> set[str]:
    """The formats of ``--formats``.

    Raises:
        DesignError: Naming ``--formats`` for an unknown or empty list.
    """
    chosen = {f.strip().lower() for f in text.split(",") if f.strip()}
    bad = sorted(chosen - set(FORMATS))
    if bad or not chosen:
        raise DesignError(
            f"--formats {text!r}: unknown format {bad[0] if bad else '(none)'}; "
            f"choose from {', '.join(FORMATS)}",
            "--formats",
        )
    return chosen


def run(args, params) -> int:
    """``rollerworm build``: write the solids and the report into ``--out``; 0 when the worm
    passes its audit (:func:`rollerworm.cad.audit.audit_worm`), 1 when it does not."""
    # every option is checked before anything is created or removed; the folder is locked
    # from before its first file until after its last
    chosen = formats_option(args.formats)
    tolerance = number_option(
        args.stl_tolerance, "--stl-tolerance", 0.0, 10.0, lo_open=True, unit="mm"
    )
    angle = phi1_deg(args.phi1)
    check_out_dir(args.out)
    with hold_out(args.out, "build"):
        from tqdm import tqdm

        from ..pipelines.build import build_steps, write_build

        bar = tqdm(
            total=len(build_steps(chosen)),
            disable=args.quiet or not sys.stderr.isatty(),
            unit="step",
            desc="build",
        )

        def progress(name):
            bar.set_postfix_str(name)
            bar.update()

        try:
            report = write_build(params, args.out, angle, tolerance, chosen, progress)
        finally:
            bar.close()
    if not args.quiet:
        print(
            f"wrote {len(report['files'])} files to {args.out} in "
            f"{report['timings']['total_s']:.1f} s (worm {report['worm_volume_mm3']:.1f} mm^3, "
            f"{report['worm_face_count']} faces, flank deviation "
            f"{report['max_flank_deviation_mm'] * 1000:.3f} um)"
        )
    audit = report["worm_audit"]
    if not audit["passed"]:
        # the files stay for inspection; report.json says what failed
        print(
            f"rollerworm build: FAIL worm audit: {'; '.join(audit['failures'])} "
            f"(report.json worm_audit)",
            file=sys.stderr,
        )
        return 1
    return 0
