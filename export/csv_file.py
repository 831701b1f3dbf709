"""CSV tables written atomically."""

from __future__ import annotations

import csv
from collections.abc import Iterable, Sequence

from .atomic import atomic_path


def _cell(value) -> str:
    if isinstance(value, float):
        return f"{value:.9g}"
    return "" if value is None else str(value)


def write_csv(path, header: Sequence[str], rows: Iterable[Sequence]) -> None:
    """Write a CSV file atomically; floats get 9 significant digits, ``None`` an empty cell.

    Args:
        path: Output file.
        header: Column names.
        rows: One sequence per row, in the order of ``header``.
    """
    with atomic_path(path) as tmp:
        with open(tmp, "w", newline="", encoding="utf-8") as fh:
            writer = csv.writer(fh)
            writer.writerow(header)
            for row in rows:
                writer.writerow([_cell(v) for v in row])
