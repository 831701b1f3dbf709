"""PNG files written atomically from their bytes.

A matplotlib figure's bytes: :func:`rollerworm.figures.canvas.png_bytes`; an RGB array's:
:func:`png_of_rgb` (Pillow, no matplotlib).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from .atomic import atomic_path

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_of_rgb(pixels: np.ndarray, compress_level: int = 6) -> bytes:
    """The bytes of a PNG image of ``(height, width, 3)`` 8-bit sRGB pixels.

    Args:
        pixels: ``image[row, column]``, row 0 at the top, ``uint8``.
        compress_level: zlib level 0-9 (6: matplotlib's and Pillow's default).

    Raises:
        ValueError: ``pixels`` is not a ``(h, w, 3)`` ``uint8`` array.
    """
    from PIL import Image

    pixels = np.asarray(pixels)
    if pixels.dtype != np.uint8 or pixels.ndim != 3 or pixels.shape[2] != 3:
        raise ValueError(
            f"png_of_rgb takes (h, w, 3) uint8 pixels, not {pixels.dtype} {pixels.shape}"
        )
    buffer = io.BytesIO()
    Image.fromarray(pixels, "RGB").save(buffer, format="PNG", compress_level=compress_level)
    return buffer.getvalue()


def write_png(target: Path, data: bytes) -> None:
    """Write the bytes of a PNG image to ``target``.

    Raises:
        ValueError: ``data`` does not start with the PNG signature.
    """
    if not data.startswith(SIGNATURE):
        raise ValueError("write_png takes the bytes of a PNG image")
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
