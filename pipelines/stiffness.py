"""The pipeline of ``rollerworm stiffness``: the torque-twist loop at the rated torque and its
files ``stiffness.csv`` (one row per loop point), ``stiffness.json`` (:func:`stiffness_document`,
also what ``--json`` prints) and ``stiffness.png`` (the loop, the figures, the shares).

The model: :mod:`rollerworm.load.stiffness`.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..contact.errors import AssemblyErrors
from ..export.csv_file import write_csv
from ..export.folder import ensure_writable_dir
from ..export.json_file import write_json
from ..export.png import write_png
from ..geometry.design import Design
from ..geometry.params import DriveParams
from ..geometry.rules import as_design
from ..load.stiffness import (
    DEFAULT_POINTS,
    LOST_MOTION_FRACTION,
    RIGIDITY_RANGE,
    StiffnessResult,
    share_names,
    stiffness,
)

STIFFNESS_COLUMNS = ("point", "branch", "torque_Nm", "angle_arcsec")


def stiffness_rows(result: StiffnessResult) -> Iterator[list[Any]]:
    """Rows of ``stiffness.csv`` in the order of :data:`STIFFNESS_COLUMNS`."""
    for k, p in enumerate(result.loop):
        yield [k, p.branch.value, p.torque_nm, p.angle_arcsec]


def stiffness_document(design: Design, result: StiffnessResult) -> dict[str, Any]:
    """The content of ``stiffness.json``."""
    names = share_names()
    return {
        "rated_torque_Nm": result.torque_nm,
        "phi1_deg": result.phi1_deg,
        "assembly_errors": result.errors,
        "split_shift_mm": result.split_shift_mm,
        "play_at_worm_angle_arcsec": result.play_arcsec,
        "backlash_arcsec": result.backlash_arcsec,
        "lost_motion_arcsec": result.lost_motion_arcsec,
        "lost_motion_torque_Nm": LOST_MOTION_FRACTION * result.torque_nm,
        "torsional_rigidity_Nm_per_arcmin": {
            "+": result.rigidity(1),
            "-": result.rigidity(-1),
            "range_of_rated_torque": list(RIGIDITY_RANGE),
        },
        "slopes": [
            {
                "from_fraction": s.lo,
                "to_fraction": s.hi,
                "direction": "+" if s.direction > 0 else "-",
                "Nm_per_arcmin": s.nm_per_arcmin,
                "Nm_per_rad": s.nm_per_rad,
            }
            for s in result.slopes
        ],
        "twist_at_rated_torque_arcsec": result.twist_at_rated_arcsec,
        "shares_at_rated_torque": result.shares,
        "share_meanings": dict(names),
        "compliances": result.compliances,
        "definitions": {
            "backlash": "the loop's width at zero torque",
            "lost_motion": "twist between the loop's midpoints at "
            f"+-{100 * LOST_MOTION_FRACTION:g} % of the rated torque (Nabtesco RV, Spinea "
            "TwinSpin catalogues)",
            "torsional_rigidity": "b/a: torque step from 50 % to 100 % of the rated torque over "
            "the twist it causes (Nabtesco RV catalogue)",
            "twist": "wheel angle from flank B's first contact without load, arcsec; + = the "
            "wheel turned back under a + torque (the worm held)",
        },
        "design": {
            "worm_bearing_span_mm": design.worm_bearing_span,
            "pin_diameter_mm": design.pin_diameter,
            "worm_root_diameter_mm": 2 * design.root_radius,
        },
    }


def write_stiffness(out: str | Path, design: Design, result: StiffnessResult) -> list[Path]:
    """Write ``stiffness.csv``, ``stiffness.json`` and ``stiffness.png`` into ``out``.

    Returns:
        The paths written.
    """
    from ..figures.canvas import png_bytes
    from ..figures.stiffness import plot_stiffness

    out = ensure_writable_dir(out)
    paths = [out / "stiffness.csv", out / "stiffness.json", out / "stiffness.png"]
    write_csv(paths[0], STIFFNESS_COLUMNS, stiffness_rows(result))
    write_json(paths[1], stiffness_document(design, result))
    write_png(paths[2], png_bytes(plot_stiffness(result)))
    return paths


@dataclass(frozen=True)
class StiffnessRun:
    """What ``rollerworm stiffness`` computed and wrote.

    Attributes:
        design: The resolved drive.
        result: The loop and its figures.
        paths: ``stiffness.csv``, ``stiffness.json``, ``stiffness.png``.
    """

    design: Design
    result: StiffnessResult
    paths: tuple[Path, ...]


def run_stiffness(
    params: DriveParams | Design,
    torque_nm: float,
    out: str | Path,
    errors: AssemblyErrors | None = None,
    split_shift: float = 0.0,
    points: int = DEFAULT_POINTS,
    phi1_deg: float = 0.0,
    rigid: Collection[str] = (),
    progress: Callable[[], Any] | None = None,
) -> StiffnessRun:
    """Resolve the design, take the loop, write its three files into ``out``.

    Args:
        params: The drive's parameters, or its resolved design.
        torque_nm: Rated wheel torque, N m.
        out: Output folder (created).
        errors: Assembly errors (``None``: nominal).
        split_shift: Axial shift of split section B, mm.
        points: Torques from 0 to the rated torque on each quarter of the loop.
        phi1_deg: Worm angle of the test, deg.
        rigid: Parts taken as rigid (``worm_shaft``, ``pins``).
        progress: Called once per solved torque.

    Raises:
        ArgumentError, DesignError: As :func:`rollerworm.load.stiffness.stiffness`.
    """
    design = as_design(params)
    result = stiffness(
        design,
        torque_nm,
        errors=errors,
        split_shift=split_shift,
        points=points,
        phi1_deg=phi1_deg,
        rigid=rigid,
        progress=progress,
    )
    return StiffnessRun(design, result, tuple(write_stiffness(out, design, result)))
