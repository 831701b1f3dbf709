"""What every figure of rollerworm shares: a pyplot-free Agg figure, the flank line styles, the
pair colours, axis labels, and the figure's PNG bytes for :func:`rollerworm.export.png.write_png`.
"""

from __future__ import annotations

import contextlib
import io
from collections.abc import Iterator
from typing import Any, Literal

from matplotlib import colormaps
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..geometry.performance import LABELS, UNITS

FLANK_STYLE = {"A": "-", "B": "--"}
"""Line style of each flank in every figure: flank A solid, flank B dashed."""

DPI = 130
"""Dots per inch of the PNG files unless a figure states its own."""


def new_figure(
    width: float,
    height: float,
    layout: Literal["constrained", "compressed", "tight"] | None = "constrained",
) -> Figure:
    """A figure of ``width`` x ``height`` inches on an Agg canvas (no pyplot state)."""
    fig = Figure(figsize=(width, height), layout=layout)
    FigureCanvasAgg(fig)
    return fig


def axis_label(name: str) -> str:
    """``"LABEL (UNIT)"`` of a meshing quantity (:data:`~rollerworm.geometry.performance.UNITS`)."""
    return f"{LABELS[name]} ({UNITS[name]})"


def pair_colour(pair: int, n_pairs: int) -> Any:
    """RGBA colour of pair ``pair`` (1-based) of ``n_pairs`` in mesh (viridis)."""
    return colormaps["viridis"](0.85 * (pair - 1) / max(1, n_pairs - 1))


_RESOLUTION = [DPI]  # the dots per inch of png_bytes without its own: png_resolution's stack


@contextlib.contextmanager
def png_resolution(dpi: int) -> Iterator[None]:
    """Render every figure at ``dpi`` dots per inch inside the block (unless it states its own):
    the report's pictures are drawn at the page's width, not the files' 130 dpi."""
    _RESOLUTION.append(dpi)
    try:
        yield
    finally:
        _RESOLUTION.pop()


def png_bytes(figure: Figure, dpi: int | None = None) -> bytes:
    """The figure rendered as a PNG file's bytes at ``dpi`` dots per inch (default
    :data:`DPI`, or that of the enclosing :func:`png_resolution`)."""
    dpi = _RESOLUTION[-1] if dpi is None else dpi
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi)
    return buffer.getvalue()
