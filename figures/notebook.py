"""The small pictures of the notebook display: a design, a tca result and an inspection show
their table (their own ``_repr_html_``) with a thumbnail beside it.

The numpy layers cannot draw (no matplotlib there), so the thumbnails live here and
:mod:`rollerworm` registers :func:`notebook_html` with IPython's HTML formatter when it is
imported inside IPython (Jupyter, VS Code's notebooks).
"""

from __future__ import annotations

import base64
import math
from collections.abc import Callable
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..cad.colours import COLOURS
from ..contact.tca import TcaResult
from ..geometry.design import Design
from ..inspection.inspect import InspectionResult
from .canvas import FLANK_STYLE, new_figure, png_bytes

THUMBNAIL_DPI = 64  # 4.5 x 3 inches: 288 x 192 pixels


def design_thumbnail(design: Design):
    """The drive seen along the wheel axis: the disk, the rollers on their circle of radius a
    through the worm axis, and the worm (its tip outline, see-through: the rollers in mesh
    show in it) across them; mm."""
    from matplotlib.patches import Circle, Rectangle

    fig = new_figure(4.5, 3.0)
    ax = fig.subplots()
    a, R = design.a, design.R
    ax.add_patch(Circle((a, 0.0), a + 1.6 * R, color=COLOURS["disk"], alpha=0.85))
    for j in range(design.z2):
        angle = 2 * math.pi * j / design.z2
        centre = (a - a * math.cos(angle), a * math.sin(angle))
        ax.add_patch(Circle(centre, R, color=COLOURS["roller"], ec="k", lw=0.4))
    half = design.worm_length / 2
    ax.add_patch(
        Rectangle((-design.tip_radius, -half), 2 * design.tip_radius, 2 * half,
                  fc=(*COLOURS["worm"], 0.55), ec="k", lw=0.6, zorder=3)
    )  # fmt: skip
    ax.set_aspect("equal")
    ax.set_xlim(-design.tip_radius - R, 2 * a + 2 * R)
    ax.set_ylim(-a - 2 * R, a + 2 * R)
    ax.set_axis_off()
    ax.set_title(f"a {a:g} mm, Z1 {design.z1}, Z2 {design.z2}, R {R:g} mm", fontsize=9)
    return fig


def tca_thumbnail(result: TcaResult):
    """Transmission error of each flank and the backlash over the analysed worm angles."""
    fig = new_figure(4.5, 3.0)
    ax = fig.subplots()
    deg = np.degrees(result.phi1)
    for flank in ("A", "B"):
        ax.plot(deg, result.te_arcsec[flank], FLANK_STYLE[flank], color="C0", lw=1,
                label=f"TE {flank}")  # fmt: skip
    ax.plot(deg, result.backlash_arcsec, color="C3", lw=1.2, label="backlash")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("worm angle (deg)", fontsize=8)
    ax.set_ylabel("arcsec", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=7)
    ax.set_title("jams" if result.jammed else "turns freely", fontsize=9)
    return fig


def inspection_thumbnail(result: InspectionResult):
    """Predicted backlash of the measured worm beside the worm as designed."""
    fig = new_figure(4.5, 3.0)
    ax = fig.subplots()
    for name, res, colour in (("designed", result.nominal, "0.5"), ("measured", result.predicted,
                                                                    "C3")):  # fmt: skip
        ax.plot(np.degrees(res.phi1), res.backlash_arcsec, color=colour, lw=1.2, label=name)
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("worm angle (deg)", fontsize=8)
    ax.set_ylabel("backlash (arcsec)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.legend(fontsize=7)
    ax.set_title(f"verdict: {result.verdict}", fontsize=9)
    return fig


THUMBNAILS: dict[type, Callable[[Any], Figure]] = {
    Design: design_thumbnail,
    TcaResult: tca_thumbnail,
    InspectionResult: inspection_thumbnail,
}


def thumbnail_png(obj: Any) -> bytes:
    """The thumbnail of a design, tca result or inspection as PNG bytes.

    Raises:
        TypeError: For any other object.
    """
    for kind, draw in THUMBNAILS.items():
        if isinstance(obj, kind):
            return png_bytes(draw(obj), dpi=THUMBNAIL_DPI)
    raise TypeError(f"no thumbnail for {type(obj).__name__}")


def notebook_html(obj: Any) -> str:
    """The object's own table (``_repr_html_``) with its thumbnail to the right."""
    data = base64.b64encode(thumbnail_png(obj)).decode("ascii")
    picture = f"<img alt='thumbnail' src='data:image/png;base64,{data}'>"
    return (
        "<div style='display:flex;gap:16px;align-items:flex-start'>"
        f"<div>{obj._repr_html_()}</div><div>{picture}</div></div>"
    )
