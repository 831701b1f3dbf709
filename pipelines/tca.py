"""The pipeline of ``rollerworm tca``: the analysis under the given assembly errors, the
nominal one beside it, the sensitivities on request; ``tca.csv`` (one row per worm angle),
``tca.png``, ``sensitivity.csv`` and ``tca.json``, whose document :func:`tca_document` is also
what ``--json`` prints.

The analysis: :mod:`rollerworm.contact.tca`.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..contact.errors import AssemblyErrors
from ..contact.sensitivity import Sensitivity, sensitivity
from ..contact.tca import DEFAULT_STEPS, TcaResult, check_errors, check_split_shift, tca
from ..export.csv_file import write_csv
from ..export.folder import ensure_writable_dir
from ..export.json_file import write_json
from ..export.png import write_png
from ..geometry.design import Design
from ..geometry.envelope import FLANKS
from ..geometry.params import DriveParams
from ..geometry.rules import as_design
from ..geometry.units import finite_or_none

TCA_COLUMNS = (
    "step",
    "phi1_deg",
    "te_A_arcsec",
    "te_B_arcsec",
    "backlash_arcsec",
    "roller_A",
    "roller_B",
    "u_A_mm",
    "u_B_mm",
    "theta_A_deg",
    "theta_B_deg",
    "edge_A",
    "edge_B",
    "edge_kind_A",
    "edge_kind_B",
)
SENSITIVITY_COLUMNS = (
    "error",
    "unit",
    "backlash_max_plus",
    "backlash_max_minus",
    "backlash_min_plus",
    "backlash_min_minus",
    "te_pp_A",
    "te_pp_B",
)


def tca_rows(result: TcaResult) -> Iterator[list[Any]]:
    """Rows of ``tca.csv`` in the order of :data:`TCA_COLUMNS` (empty cells: no contact)."""
    for k, p in enumerate(result.phi1):
        row: list[Any] = [
            k,
            math.degrees(p),
            finite_or_none(result.te_arcsec["A"][k]),
            finite_or_none(result.te_arcsec["B"][k]),
            finite_or_none(result.backlash_arcsec[k]),
        ]
        row += [int(result.roller[f][k]) or None for f in FLANKS]
        row += [finite_or_none(result.u_mm[f][k]) for f in FLANKS]
        row += [finite_or_none(result.theta_deg[f][k]) for f in FLANKS]
        row += [str(bool(result.edge[f][k])).lower() for f in FLANKS]
        row += [result.edge_kind[f][k] for f in FLANKS]
        yield row


def tca_document(result: TcaResult, sensitivity: Sensitivity | None = None) -> dict[str, Any]:
    """``tca.json`` (and ``--json``): the summary, every step, the sensitivity table if any."""
    doc: dict[str, Any] = result.summary()
    doc["columns"] = list(TCA_COLUMNS)
    doc["steps_table"] = [list(r) for r in tca_rows(result)]
    if sensitivity is not None:
        doc["sensitivity"] = dict(
            rows=sensitivity.rows(), max_backlash_sensitivity=sensitivity.max_backlash_sensitivity
        )
    return doc


def write_tca(
    out: str | Path,
    design: Design,
    result: TcaResult,
    nominal: TcaResult | None = None,
    sensitivity: Sensitivity | None = None,
) -> list[Path]:
    """Write ``tca.csv``, ``tca.png``, ``sensitivity.csv`` (if given) and ``tca.json`` (last).

    Returns:
        The paths written.
    """
    from ..figures.canvas import png_bytes
    from ..figures.tca import plot_tca

    out = ensure_writable_dir(out)
    paths = [out / "tca.csv", out / "tca.png"]
    write_csv(paths[0], TCA_COLUMNS, tca_rows(result))
    write_png(paths[1], png_bytes(plot_tca(design, result, nominal)))
    if sensitivity is not None:
        paths.append(out / "sensitivity.csv")
        write_csv(
            paths[-1],
            SENSITIVITY_COLUMNS,
            ([r[c] for c in SENSITIVITY_COLUMNS] for r in sensitivity.rows()),
        )
    paths.append(out / "tca.json")
    write_json(paths[-1], tca_document(result, sensitivity))
    return paths


@dataclass(frozen=True)
class TcaRun:
    """What ``rollerworm tca`` computed and wrote.

    Attributes:
        design: The resolved drive.
        result: The analysis under the errors.
        sensitivity: The sensitivities at the nominal drive, or ``None``.
        paths: The files written (empty without ``out``).
        document: ``tca.json``'s content, also what ``--json`` prints.
    """

    design: Design
    result: TcaResult
    sensitivity: Sensitivity | None
    paths: tuple[Path, ...]
    document: dict[str, Any]


def run_tca(
    params: DriveParams | Design,
    errors: AssemblyErrors | None = None,
    steps: int = DEFAULT_STEPS,
    split_shift: float = 0.0,
    with_sensitivity: bool = False,
    out: str | Path | None = None,
) -> TcaRun:
    """Resolve the design, run the tooth contact analysis, write the files into ``out``.

    Args:
        params: The drive's parameters, or its resolved design.
        errors: The assembly errors (``None``: nominal).
        steps: Worm angle steps over one wheel pitch.
        split_shift: Split worm: axial shift of section B against A, mm.
        with_sensitivity: Also compute the sensitivities at the nominal drive.
        out: Folder of ``tca.csv``, ``tca.png``, ``tca.json`` (``None``: write nothing).

    Raises:
        DesignError: The design, or errors the design cannot take.
        ArgumentError: ``steps`` or ``split_shift`` out of range.
    """
    design = as_design(params)
    errors = errors if errors is not None else AssemblyErrors()
    check_errors(design, errors)
    check_split_shift(split_shift, design.layout)
    result = tca(design, errors, steps=steps, split_shift=split_shift)
    sens = sensitivity(design, steps=steps) if with_sensitivity else None
    paths: list[Path] = []
    if out is not None:
        # without errors or a shift the analysis is the nominal one: drawn once
        same = errors.is_zero and split_shift == 0.0
        nominal = None if same else tca(design, None, steps=steps, find_shift=False)
        paths = write_tca(out, design, result, nominal, sens)
    return TcaRun(design, result, sens, tuple(paths), tca_document(result, sens))
