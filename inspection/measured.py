"""Reading a measurement: the probe plan with measured coordinates, or an unlabelled point cloud.

Three forms (``docs/commands/inspect.md``):

* the plan's CSV (``rollerworm probe-plan``) with the columns ``x_measured_mm``,
  ``y_measured_mm``, ``z_measured_mm`` added: each row is matched to its plan point by the plan's
  own columns; a row left blank was not measured;
* a CSV of ``id`` and the three measured columns only, matched by ``id`` to a plan given beside
  it;
* an unlabelled point cloud: a CSV with columns ``x``, ``y``, ``z`` (or ``x_mm`` ...), or a
  scanned mesh (PLY or STL, read by trimesh; its vertices are the points).

Every problem is one line naming the file and the row (:class:`DesignError`).
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ..geometry.arrays import FloatArray
from ..geometry.choices import Flank
from ..geometry.errors import DesignError
from ..geometry.flank_maps import FlankKey

PLAN_COLUMNS = (
    "id",
    "section",
    "flank",
    "start",
    "u_mm",
    "q_rad",
    "x_mm",
    "y_mm",
    "z_mm",
    "nx",
    "ny",
    "nz",
    "edge_mm",
)
"""The columns of ``probe_plan.csv``; ``section`` is ``A`` or ``B`` (split) or ``-``."""
MEASURED_COLUMNS = ("x_measured_mm", "y_measured_mm", "z_measured_mm")
"""The columns a metrologist adds to the plan."""
CLOUD_COLUMNS = (("x", "y", "z"), ("x_mm", "y_mm", "z_mm"))


@dataclass(frozen=True)
class Measured:
    """Measured points, labelled by a plan or not.

    Attributes:
        source: The file, as messages name it.
        points: (n, 3) measured coordinates, mm.
        rows: (n,) the file's row of each point (1 = the first data row; for a mesh, the vertex).
        ids: The plan's id of each point; ``None`` for a cloud.
        keys: ``(section, flank, start)`` of each point; ``None`` for a cloud.
        u, q: (n,) the plan's flank parameters of each point; ``None`` for a cloud.
        nominal: (n, 3) the plan's nominal positions; ``None`` for a cloud.
        not_measured: Ids of plan rows left blank.
    """

    source: str
    points: FloatArray
    rows: NDArray[np.intp]
    ids: tuple[str, ...] | None = None
    keys: tuple[FlankKey, ...] | None = None
    u: FloatArray | None = None
    q: FloatArray | None = None
    nominal: FloatArray | None = None
    not_measured: tuple[str, ...] = ()

    @property
    def labelled(self) -> bool:
        return self.keys is not None


def _fail(source: str, where: str, what: str) -> DesignError:
    return DesignError(f"measured file {source!r}{where}: {what}", "measured")


def _read_table(path: Path, label: str) -> tuple[list[str], list[list[str]]]:
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            table = [r for r in csv.reader(fh) if r and any(c.strip() for c in r)]
    except FileNotFoundError:
        raise DesignError(f"{label} {str(path)!r} does not exist", "measured") from None
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise DesignError(f"{label} {str(path)!r} cannot be read: {exc}", "measured") from None
    if not table:
        raise _fail(str(path), "", "is empty")
    return [c.strip() for c in table[0]], table[1:]


def _number(source: str, row: int, column: str, text: str) -> float:
    try:
        x = float(text)
    except ValueError:
        raise _fail(source, f" row {row}", f"{column} {text!r} is not a number") from None
    if not np.isfinite(x):
        raise _fail(source, f" row {row}", f"{column} {text!r} is not finite")
    return x


def _plan_key(source: str, row: int, cells: dict[str, str]) -> FlankKey:
    section = {"-": 0, "A": 0, "B": 1}.get(cells["section"])
    flank = cells["flank"]
    if section is None or flank not in (Flank.A, Flank.B):
        raise _fail(source, f" row {row}", f"section {cells['section']!r} / flank {flank!r} "
                    "is not a plan's (section -, A or B; flank A or B)")  # fmt: skip
    start = _number(source, row, "start", cells["start"])
    return section, Flank(flank), int(start)


def _plan_rows(path: Path, label: str) -> dict[str, tuple[int, dict[str, str]]]:
    """The rows of a plan CSV by id (row number, cells)."""
    header, rows = _read_table(path, label)
    missing = [c for c in PLAN_COLUMNS if c not in header]
    if missing:
        raise _fail(str(path), "", f"has no {', '.join(missing)} column (a probe_plan.csv?)")
    out: dict[str, tuple[int, dict[str, str]]] = {}
    for k, r in enumerate(rows, start=1):
        cells = dict(zip(header, (c.strip() for c in r), strict=False))
        if cells.get("id", "") in out:
            raise _fail(str(path), f" row {k}", f"id {cells['id']!r} appears twice")
        out[cells.get("id", "")] = (k, cells)
    return out


def read_measured(path: str | Path, plan: str | Path | None = None) -> Measured:
    """The measurement in ``path`` (see the module docstring).

    Args:
        path: CSV, PLY or STL file.
        plan: The probe plan's CSV, for a CSV of ids and measured coordinates only.

    Raises:
        DesignError: One line naming the file (and the row): unreadable, no x/y/z columns, a
            value that is not a number, an id that matches no plan point, an id twice.
    """
    path = Path(path)
    source = str(path)
    if path.suffix.lower() in (".ply", ".stl"):
        return _read_mesh(path)
    header, rows = _read_table(path, "measured file")
    if "id" not in header:
        for names in CLOUD_COLUMNS:
            if all(n in header for n in names):
                cols = [header.index(n) for n in names]
                cloud = np.array(
                    [
                        [
                            _number(source, k, n, r[c] if c < len(r) else "")
                            for n, c in zip(names, cols, strict=True)
                        ]  # fmt: skip
                        for k, r in enumerate(rows, start=1)
                    ]
                ).reshape(-1, 3)
                return Measured(source, cloud, np.arange(1, len(cloud) + 1))
        raise _fail(source, "", "has no x, y, z columns (a point cloud) and no id column (a plan)")
    missing = [c for c in MEASURED_COLUMNS if c not in header]
    if missing:
        raise _fail(source, "", f"has no measured {', '.join(missing)} column")
    has_plan = all(c in header for c in PLAN_COLUMNS)
    if not has_plan and plan is None:
        raise _fail(source, "", "has ids but not the plan's columns: give the plan (--plan)")
    planned = _plan_rows(Path(plan), "plan file") if plan is not None else {}
    seen: set[str] = set()
    ids: list[str] = []
    keys: list[FlankKey] = []
    u: list[float] = []
    q: list[float] = []
    nominal: list[list[float]] = []
    pts: list[list[float]] = []
    numbers: list[int] = []
    blank: list[str] = []
    for k, r in enumerate(rows, start=1):
        cells = dict(zip(header, (c.strip() for c in r), strict=False))
        pid = cells.get("id", "")
        if pid in seen:
            raise _fail(source, f" row {k}", f"id {pid!r} appears twice")
        seen.add(pid)
        if plan is not None:
            if pid not in planned:
                raise _fail(source, f" row {k}", f"id {pid!r} matches no point of {str(plan)!r}")
            cells = {**planned[pid][1], **{c: cells.get(c, "") for c in MEASURED_COLUMNS}}
        values = [cells.get(c, "") for c in MEASURED_COLUMNS]
        if not any(values):
            blank.append(pid)
            continue
        keys.append(_plan_key(source, k, cells))
        ids.append(pid)
        u.append(_number(source, k, "u_mm", cells["u_mm"]))
        q.append(_number(source, k, "q_rad", cells["q_rad"]))
        nominal.append([_number(source, k, c, cells[c]) for c in ("x_mm", "y_mm", "z_mm")])
        pts.append(
            [_number(source, k, c, v) for c, v in zip(MEASURED_COLUMNS, values, strict=True)]
        )
        numbers.append(k)
    if not pts:
        raise _fail(source, "", "has no measured point")
    return Measured(
        source,
        np.array(pts, float),
        np.array(numbers),
        tuple(ids),
        tuple(keys),
        np.array(u),
        np.array(q),
        np.array(nominal, float),
        tuple(blank),
    )


def _read_mesh(path: Path) -> Measured:
    import trimesh

    try:
        mesh = trimesh.load(str(path), force="mesh", process=False)
    except FileNotFoundError:
        raise DesignError(f"measured file {str(path)!r} does not exist", "measured") from None
    except Exception as exc:  # trimesh raises many kinds on a bad file
        raise _fail(str(path), "", f"cannot be read as a mesh: {exc}") from None
    pts: FloatArray = np.unique(np.asarray(mesh.vertices, dtype=np.float64), axis=0)  # type: ignore[attr-defined]
    if len(pts) == 0:
        raise _fail(str(path), "", "has no vertices")
    return Measured(str(path), pts, np.arange(1, len(pts) + 1))
