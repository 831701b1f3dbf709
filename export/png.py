"""PNG files written atomically from their bytes.

A figure's bytes: :func:`rollerworm.figures.canvas.png_bytes`.
"""

from __future__ import annotations

from pathlib import Path

from .atomic import atomic_path


def write_png(target: Path, data: bytes) -> None:
    """Write the bytes of a PNG image to ``target``.

    Raises:
        ValueError: ``data`` does not start with the PNG signature.
    """
    if not data.startswith(b"\x89PNG\r\n\x1a\n"):
        raise ValueError("write_png takes the bytes of a PNG image")
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
