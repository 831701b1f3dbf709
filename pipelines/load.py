"""The pipeline of ``rollerworm load``: the load analysis at an operating point and its files
``load.csv``, ``load.json`` and ``load.png``.

``load.csv`` has one row per slice node of every loaded contact line at every worm angle of
the cycle; ``load.json`` the per-pair forces and shares, the extremes, efficiency both ways,
the roller life and the warnings; ``load.png`` pressure and film along each pair's contact line
at the worm angle of the largest pressure, and the load share over the mesh cycle.
Definitions: :mod:`rollerworm.load.analysis`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..contact.errors import AssemblyErrors
from ..contact.tca import check_errors
from ..export.csv_file import write_csv
from ..export.folder import ensure_writable_dir
from ..export.json_file import write_json
from ..export.png import write_png
from ..geometry.choices import RollerSpin
from ..geometry.design import Design
from ..geometry.params import DriveParams
from ..geometry.performance import pair_label
from ..geometry.rules import as_design
from ..geometry.wheel import roller_number
from ..load.analysis import DEFAULT_SLICES, DEFAULT_STEPS, LoadResult, load_analysis

LOAD_COLUMNS = (
    "pair",
    "phi1_deg",
    "phi2_deg",
    "u_mm",
    "flank",
    "line_load_N_per_mm",
    "hertz_pressure_MPa",
    "half_width_mm",
    "film_thickness_um",
    "film_parameter",
    "sliding_velocity_mm_s",
    "roller",
)


def load_rows(design: Design, result: LoadResult):
    """Rows of ``load.csv`` in the order of :data:`LOAD_COLUMNS` (film empty where unloaded).

    ``roller`` is the number of the CAD part (``roller_01`` = 1), as in ``analysis.csv``.
    """
    for st in result.steps:
        for k, line in enumerate(st.lines):
            q = st.sharing.line_loads[k]
            speed = np.linalg.norm(line.sliding, axis=-1) * result.omega1
            for i in range(line.u.size):
                loaded = q[i] > 0
                yield (
                    line.pair,
                    math.degrees(st.phi1),
                    math.degrees(line.phi2),
                    float(line.u[i]),
                    line.flank,
                    float(q[i]),
                    float(st.pressure[k][i]),
                    float(st.half_width[k][i]),
                    float(st.film[k][i] * 1e3) if loaded else None,
                    float(st.film_parameter[k][i]) if loaded else None,
                    float(speed[i]),
                    roller_number(design, line.roller),
                )


def load_summary(design: Design, result: LoadResult) -> dict:
    """The content of ``load.json``."""
    p = design.params
    steps = []
    for st in result.steps:
        n_pairs = max(line.pair for line in st.lines)
        steps.append(
            {
                "phi1_deg": math.degrees(st.phi1),
                "wheel_lag_arcsec": math.degrees(st.sharing.lag) * 3600,
                "pairs": [
                    {
                        "pair": line.pair,
                        "label": pair_label(line.pair, n_pairs),
                        "roller": roller_number(design, line.roller),
                        "flank": line.flank,
                        "phi2_deg": math.degrees(line.phi2),
                        "force_N": float(f),
                        "share": float(s),
                        "length_mm": line.length,
                        "ends": list(line.ends),
                    }
                    for line, f, s in zip(st.lines, st.sharing.forces, st.sharing.shares)
                    if f > 0
                ],
            }
        )
    life = None if result.life is None else dataclasses.asdict(result.life)
    return {
        "torque_Nm": result.torque_nm,
        "worm_speed_rpm": result.speed_rpm,
        "wheel_speed_rpm": result.speed_rpm * design.i21,
        "roller_spin": result.roller_spin,
        "materials": {
            "worm_youngs_modulus_MPa": p.worm_youngs_modulus,
            "worm_poisson_ratio": p.worm_poisson_ratio,
            "roller_youngs_modulus_MPa": p.roller_youngs_modulus,
            "roller_poisson_ratio": p.roller_poisson_ratio,
            "contact_modulus_MPa": result.e_star,
        },
        "lubricant": {
            "viscosity_Pa_s": p.lubricant_viscosity,
            "pressure_viscosity_per_GPa": p.lubricant_pressure_viscosity,
        },
        "roughness_um": {"worm": p.worm_roughness, "roller": p.roller_roughness},
        "friction_coefficient": p.friction_coefficient,
        "allowable_contact_pressure_MPa": p.allowable_contact_pressure,
        "hertz_pressure_max_MPa": result.hertz_pressure_max_mpa,
        "hertz_pressure_max_at": dataclasses.asdict(result.pressure_max),
        "film_thickness_min_um": result.film_thickness_min_um,
        "film_thickness_min_at": dataclasses.asdict(result.film_min),
        "film_parameter_min": result.film_parameter_min,
        "efficiency_worm_driving": result.efficiency_worm_driving,
        "efficiency_wheel_driving": result.efficiency_wheel_driving,
        "friction_power_W": result.friction_power_w,
        "roller_life": life,
        "assembly_errors": result.errors,
        "backlash_arcsec": None
        if result.backlash_arcsec is None
        else {"min": min(result.backlash_arcsec), "max": max(result.backlash_arcsec)},
        "steps": steps,
        "warnings": list(result.warnings),
    }


def write_load(out: str | Path, design: Design, result: LoadResult) -> list[Path]:
    """Write ``load.csv``, ``load.json`` and ``load.png`` into ``out``.

    Returns:
        The paths written.
    """
    from ..figures.canvas import png_bytes
    from ..figures.load import plot_load

    out = ensure_writable_dir(out)
    paths = [out / "load.csv", out / "load.json", out / "load.png"]
    write_csv(paths[0], LOAD_COLUMNS, load_rows(design, result))
    write_json(paths[1], load_summary(design, result))
    write_png(paths[2], png_bytes(plot_load(result)))
    return paths


@dataclass(frozen=True)
class LoadRun:
    """What ``rollerworm load`` computed and wrote.

    Attributes:
        design: The resolved drive.
        result: The load analysis.
        paths: ``load.csv``, ``load.json``, ``load.png``.
    """

    design: Design
    result: LoadResult
    paths: tuple[Path, ...]


def run_load(
    params: DriveParams | Design,
    torque_nm: float,
    speed_rpm: float,
    out: str | Path,
    errors: AssemblyErrors | None = None,
    roller_spin: str = RollerSpin.FIXED,
    steps: int = DEFAULT_STEPS,
    slices: int = DEFAULT_SLICES,
    progress: Callable[[], Any] | None = None,
) -> LoadRun:
    """Resolve the design, run the load analysis, write its three files into ``out``.

    Args:
        params: The drive's parameters, or its resolved design.
        torque_nm: Wheel (output) torque, N m.
        speed_rpm: Worm speed, 1/min.
        out: Output folder (created).
        errors: Assembly errors (``None``: nominal).
        roller_spin: ``"fixed"`` or ``"rolling"``.
        steps: Worm angles over one mesh cycle.
        slices: Slices per contact line.
        progress: Called once per finished worm angle.

    Raises:
        DesignError: The design, or errors the design cannot take.
    """
    design = as_design(params)
    errors = errors if errors is not None else AssemblyErrors()
    if not errors.is_zero:
        check_errors(design, errors)
    result = load_analysis(
        design,
        torque_nm,
        speed_rpm,
        errors=errors,
        roller_spin=roller_spin,
        steps=steps,
        slices=slices,
        progress=progress,
    )
    return LoadRun(design, result, tuple(write_load(out, design, result)))
