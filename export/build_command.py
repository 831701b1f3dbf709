"""``rollerworm build CONFIG --out DIR``: worm and wheel solids, STEP/STL/GLB/3MF, report.

Files (frames in :mod:`rollerworm.cad.model`): ``worm.step`` (S1), ``wheel.step`` (S2),
``assembly.step`` and ``assembly.glb`` (Sn, at ``--phi1``), ``worm.stl``, ``wheel.stl``,
optional ``worm.3mf``, ``preview.png`` and ``report.json``. Every file is written atomically
and ``report.json`` last, so a folder without it is not a finished build.
"""

from __future__ import annotations

import math
import sys
import time

import numpy as np

from ..geometry.errors import DesignError
from . import options
from .options import check_out_dir, number_option

FORMATS = ("step", "stl", "3mf", "glb")
DEFAULT_FORMATS = "step,stl,glb"
DEVIATION_POINTS = 150  # random analytic points per flank measured in every build


def add_arguments(parser) -> None:
    """Options of ``rollerworm build``."""
    parser.add_argument("--out", required=True, help="output folder (created if missing)")
    parser.add_argument("--phi1", type=float, default=0.0, metavar="DEG",
                        help="worm angle of the assembly, degrees (default 0)")
    parser.add_argument("--stl-tolerance", type=float, default=0.01, metavar="MM",
                        help="linear deflection of STL/3MF/GLB tessellation, mm (default 0.01)")
    parser.add_argument("--formats", default=DEFAULT_FORMATS,
                        help=f"comma list of {', '.join(FORMATS)} (default {DEFAULT_FORMATS})")


def _formats(text: str) -> set[str]:
    chosen = {f.strip().lower() for f in text.split(",") if f.strip()}
    bad = sorted(chosen - set(FORMATS))
    if bad or not chosen:
        raise DesignError(f"--formats {text!r}: unknown format {bad[0] if bad else '(none)'}; "
                          f"choose from {', '.join(FORMATS)}", "--formats")
    return chosen


def _placed_meshes(model, tolerance: float):
    """Coarse triangle meshes of every assembly part in the fixed frame Sn, for the preview."""
    from ..cad import checks
    from ..cad.assembly import wheel_placement, worm_placement

    def moved(shape, trsf):
        v, t = checks.tessellate(shape, tolerance, 0.5)
        m = np.array([[trsf.Value(i, j) for j in range(1, 5)] for i in range(1, 4)])
        return v @ m[:, :3].T + m[:, 3], t

    out = [("worm", *moved(model.worm_solid.shape, worm_placement(model.phi1)))]
    wheel_t = wheel_placement(model.design, model.phi1)
    out += [(name, *moved(s, wheel_t)) for name, s in model.wheel_parts.named()]
    return out


def _preview(model):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from ..cad.assembly import COLOURS

    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    allv = []
    for name, v, t in _placed_meshes(model, max(0.3, model.design.R / 20)):
        colour = COLOURS.get(name.split("_")[0], (0.7, 0.7, 0.7))
        ax.add_collection3d(Poly3DCollection(v[t], facecolors=colour, edgecolor="none",
                                             alpha=1.0, shade=True))
        allv.append(v)
    allv = np.concatenate(allv)
    lo, hi = allv.min(0), allv.max(0)
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2
    for setter, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid):
        setter(m - half, m + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=25, azim=-60)
    ax.set_title(f"a = {model.design.a:g} mm, Z1/Z2 = {model.design.z1}/{model.design.z2}, "
                 f"phi1 = {math.degrees(model.phi1):g} deg")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    return fig


def build_files(params, out, phi1_deg: float = 0.0, stl_tolerance: float = 0.01,
                formats: str = DEFAULT_FORMATS, quiet: bool = True) -> dict:
    """Build the solids and write every file of a build; returns the report.

    Args:
        params: Validated drive parameters.
        out: Output folder, mm units in every file.
        phi1_deg: Worm angle of the assembly, degrees.
        stl_tolerance: Linear tessellation tolerance, mm.
        formats: Comma list of file formats.
        quiet: No progress bar.

    Returns:
        The contents of ``report.json``.

    Raises:
        DesignError: Invalid design, option or output folder.
    """
    from tqdm import tqdm

    from ..cad import checks
    from ..cad import surfaces as sf
    from ..cad.model import build
    from ..geometry.design import describe, resolve
    from . import files

    # every option and the design are checked before anything is created or removed
    chosen = _formats(formats)
    stl_tolerance = number_option(stl_tolerance, "--stl-tolerance", 0.0, 10.0, lo_open=True,
                                  unit="mm")
    phi1_deg = options.phi1_deg(phi1_deg)
    check_out_dir(out)
    steps = ["design", "worm", "wheel", "checks"] + sorted(chosen) + ["preview", "report"]
    bar = tqdm(total=len(steps), disable=quiet or not sys.stderr.isatty(), unit="step",
               desc="build")
    timings, t0 = {}, time.perf_counter()

    def done(name, start):
        timings[f"{name}_s"] = round(time.perf_counter() - start, 3)
        bar.set_postfix_str(name)
        bar.update()

    start = time.perf_counter()
    design = resolve(params)
    done("design", start)
    start = time.perf_counter()
    model = build(design, phi1_deg)
    done("worm_and_wheel", start)
    # created only once the solids exist: a design the CAD refuses leaves no folder
    out = files.ensure_writable_dir(out)
    report_path = out / "report.json"
    report_path.unlink(missing_ok=True)  # a stale report must not vouch for new files
    bar.update()
    worm = model.worm_solid.shape
    start = time.perf_counter()
    parts = model.wheel_parts
    figures = {
        "worm_volume_mm3": sf.volume(worm),
        "worm_face_count": sf.face_count(worm),
        "worm_valid": checks.is_valid(worm),
        "worm_max_tolerance_mm": sf.max_tolerance(worm),
        "groove_bottom_min_radius_mm": model.worm_solid.bottom_min_radius,
        "split_neck_radius_mm": model.worm_solid.neck_radius,
        "max_flank_deviation_mm": checks.max_flank_deviation(design, worm, DEVIATION_POINTS),
        "max_flank_deviation_points": 2 * DEVIATION_POINTS,
        "wheel_disk_volume_mm3": sf.volume(parts.disk),
        "roller_volume_mm3": sf.volume(parts.rollers[0]),
        "pin_volume_mm3": sf.volume(parts.pins[0]),
        "wheel_face_count": sum(sf.face_count(s) for _, s in parts.named()),
        "wheel_solid_count": len(parts.named()),
        "assembly_phi1_deg": phi1_deg,
        "assembly_phi2_deg": math.degrees(design.hand * design.i21 * math.radians(phi1_deg)),
    }
    done("checks", start)
    written = []
    # preview first: its coarse tessellation must not reuse the fine STL triangulation
    start = time.perf_counter()
    fig = _preview(model)
    files.write_png(out / "preview.png", fig)
    import matplotlib.pyplot as plt

    plt.close(fig)
    written.append("preview.png")
    done("preview", start)
    if "step" in chosen:
        start = time.perf_counter()
        files.write_step_shape(out / "worm.step", worm, "worm")
        files.write_assembly(out / "wheel.step", model.wheel)
        files.write_assembly(out / "assembly.step", model.assembly)
        written += ["worm.step", "wheel.step", "assembly.step"]
        done("step", start)
    if "stl" in chosen:
        start = time.perf_counter()
        v, t = checks.tessellate(worm, stl_tolerance)
        figures["worm_stl_triangles"] = int(len(t))
        figures["worm_stl_volume_mm3"] = checks.mesh_volume(v, t)
        files.write_stl(out / "worm.stl", v, t)
        wheel_meshes = [checks.tessellate(s, stl_tolerance) for _, s in parts.named()]
        offsets = np.cumsum([0] + [len(m[0]) for m in wheel_meshes[:-1]])
        files.write_stl(out / "wheel.stl", np.concatenate([m[0] for m in wheel_meshes]),
                        np.concatenate([m[1] + o for m, o in zip(wheel_meshes, offsets)]))
        written += ["worm.stl", "wheel.stl"]
        done("stl", start)
    if "3mf" in chosen:
        start = time.perf_counter()
        files.write_3mf(out / "worm.3mf", worm, stl_tolerance)
        written.append("worm.3mf")
        done("3mf", start)
    if "glb" in chosen:
        start = time.perf_counter()
        files.write_assembly(out / "assembly.glb", model.assembly)
        written.append("assembly.glb")
        done("glb", start)
    timings["total_s"] = round(time.perf_counter() - t0, 3)
    report = {**describe(design), **figures, "files": written + ["report.json"],
              "timings": timings}
    files.write_json(report_path, report)
    bar.update()
    bar.close()
    return report


def run(args, params) -> int:
    """``rollerworm build``: write the solids and the report into ``--out``."""
    report = build_files(params, args.out, args.phi1, args.stl_tolerance, args.formats,
                         args.quiet)
    if not args.quiet:
        print(f"wrote {len(report['files'])} files to {args.out} in "
              f"{report['timings']['total_s']:.1f} s (worm {report['worm_volume_mm3']:.1f} mm^3, "
              f"{report['worm_face_count']} faces, flank deviation "
              f"{report['max_flank_deviation_mm'] * 1000:.3f} um)")
    return 0
