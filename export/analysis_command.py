"""``rollerworm analyze``: meshing quantities along every contact line at one worm angle.

Writes into ``--out``: ``analysis.csv`` (one row per active contact-line sample),
``contact_lines.png`` and ``performance.png``. See
:mod:`rollerworm.geometry.performance` for the definitions.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from ..geometry.errors import DesignError
from ..geometry.performance import ROLLER_SPINS, MeshAnalysis, pair_label
from .options import check_out_dir, phi1_deg

ANALYSIS_COLUMNS = (
    "pair", "phi1_deg", "phi2_deg", "u_mm", "theta_deg", "flank",
    "induced_curvature_per_mm", "lubrication_angle_deg", "entrainment_velocity_mm_s",
    "sliding_velocity_mm_s", "pair_label", "roller", "roller_spin_rad_s",
    "x1_mm", "y1_mm", "z1_mm",
)


def add_mesh_options(parser: argparse.ArgumentParser) -> None:
    """Options shared by ``analyze`` and ``sweep``: ``--out``, ``--phi1``, ``--roller-spin``."""
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument("--phi1", type=float, default=0.0, metavar="DEG",
                        help="worm angle of the analysis, deg (default 0: a roller at mid mesh)")
    parser.add_argument("--roller-spin", choices=ROLLER_SPINS, default="fixed",
                        help="fixed on the wheel (paper) or rolling freely on its pin")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm analyze``."""
    add_mesh_options(parser)


def output_dir(text: str) -> Path:
    """Create the output folder ``text`` if needed.

    Raises:
        DesignError: Naming ``--out`` when it is a file or cannot be created.
    """
    path = Path(text)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        raise DesignError(f"--out {text!r} is not a folder", "--out") from None
    except OSError as exc:
        raise DesignError(f"--out {text!r} cannot be created: {exc.strerror}", "--out") from None
    return path


def phi1_radians(deg: float) -> float:
    """``--phi1`` in radians.

    Raises:
        DesignError: Naming ``--phi1`` when it is NaN, infinite or outside [-360, 360] deg
            (see :func:`.options.phi1_deg`).
    """
    from ..geometry.performance import check_mesh_options

    deg = phi1_deg(deg)
    check_mesh_options(deg, ROLLER_SPINS[0])
    return math.radians(deg)


def analysis_rows(analysis: MeshAnalysis):
    """Rows of ``analysis.csv`` in the order of :data:`ANALYSIS_COLUMNS`."""
    for line in analysis.lines:
        label = pair_label(line.pair, analysis.n_pairs)
        for k in range(line.u.size):
            yield (line.pair, math.degrees(line.phi1), math.degrees(line.phi2),
                   float(line.u[k]), math.degrees(float(line.theta[k])), line.flank,
                   float(line.values["induced_curvature"][k]),
                   float(line.values["lubrication_angle"][k]),
                   float(line.values["entrainment_velocity"][k]),
                   float(line.values["sliding_velocity"][k]),
                   label, line.roller, line.spin, *map(float, line.points[k]))


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm analyze``: write ``analysis.csv``, ``contact_lines.png``, ``performance.png``."""
    from ..geometry.design import resolve
    from ..geometry.performance import QUANTITIES, analyze_mesh
    from .performance_plots import plot_contact_lines, plot_performance, save_figure
    from .tables import write_csv

    # every input is checked before the output folder is created
    phi1 = phi1_radians(args.phi1)
    check_out_dir(args.out)
    design = resolve(params)
    analysis = analyze_mesh(design, phi1, args.roller_spin)
    out = output_dir(args.out)
    write_csv(out / "analysis.csv", ANALYSIS_COLUMNS, analysis_rows(analysis))
    save_figure(plot_contact_lines(design, analysis), out / "contact_lines.png")
    save_figure(plot_performance(analysis), out / "performance.png")
    if not args.quiet:
        print(f"{analysis.n_pairs} rollers in mesh at phi1 = {args.phi1:g} deg "
              f"(roller {args.roller_spin}); means over the active contact lines:")
        print(f"{'pair':8s} {'flank':5s} {'phi2 deg':>9s} " + " ".join(
            f"{q[:12]:>12s}" for q in QUANTITIES))
        for line in analysis.lines:
            print(f"{pair_label(line.pair, analysis.n_pairs):8s} {line.flank:5s} "
                  f"{math.degrees(line.phi2):9.2f} "
                  + " ".join(f"{line.mean(q):12.5g}" for q in QUANTITIES))
        print(f"wrote {out / 'analysis.csv'}, contact_lines.png, performance.png")
    return 0
