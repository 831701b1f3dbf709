"""``preview.png``: the drive at its worm angle, whole and as a close-up of the mesh zone.

Left panel: the whole drive, seen from the worm's side of the wheel, so the rollers on the
disk face and the worm across the rim are both in view. Right panel: the mesh zone, the worm
and the rollers within its reach with the wheel disk left out and the pins cut at the disk
face (a section normal to the wheel axis), looking onto the worm down the roller axes: every
roller standing in a groove shows against the worm threads. The title holds a, Z1/Z2, R,
hand and layout.

Renderer: the numpy z-buffer of :mod:`rollerworm.figures.raster`. Chosen because

- it resolves occlusion per pixel, so a roller in a groove is hidden exactly where the worm is
  in front of it; matplotlib's ``mplot3d`` sorts whole polygons by depth (the old preview:
  rollers drawn over or under the disk at random, streaks of far faces on the disk);
- it needs nothing beyond numpy, so it renders on a fresh headless machine. VTK 9 (installed
  with cadquery) renders offscreen only through a system OpenGL driver (``libEGL`` or
  ``libOSMesa`` of Mesa, which its PyPI wheel does not carry; with ``DISPLAY`` unset it falls
  back to EGL), and pyrender needs OpenGL as well;
- the output is deterministic, so tests can assert pixel colours.

The triangles are a coarse tessellation (the preview is read at screen resolution), rendered
twice the panel size and averaged down.
"""

from __future__ import annotations

import importlib.metadata
import math
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from ..cad.colours import part_rgb
from ..cad.tessellation import tessellate
from ..geometry.choices import hand_of_sign
from ..geometry.design import Design
from .raster import BACKGROUND, CUT_SHADE, Camera, Part, render

DPI = 110  # dots per inch of preview.png (pipelines.build writes it at this resolution)
PANEL_INCHES = {"whole": (5.6, 5.0), "mesh": (6.4, 5.0)}  # (width, height)
WHEEL_AXIS = np.array([0.0, 1.0, 0.0])  # in Sn, from the worm towards the disk (cad.assembly)
_ANGULAR = 0.5  # rad, tessellation angular deflection of the preview meshes
TITLE_INCHES, LEGEND_INCHES = 0.7, 0.3  # the bands above and below the panels
SUPTITLE_INCHES = 0.08  # the title's top below the image's top edge
TITLE_PT, CAPTION_PT, LEGEND_PT = 12.0, 10.0, 9.0  # font sizes
CAPTION_PAD_PT = 6.0  # a panel caption's baseline above the panel


def placed_meshes(model, tolerance: float, worm_mesh=None, parallel: bool = True):
    """(name, vertices, triangles) of every part in the fixed frame Sn, tessellated coarsely.

    Args:
        model: A :class:`~rollerworm.cad.model.DriveModel`.
        tolerance: Linear deflection, mm.
        worm_mesh: ``(vertices, triangles)`` of the worm in S1 to use instead of tessellating
            it (an STL triangulation made already: finer than needed, but free).
        parallel: See :func:`~rollerworm.cad.tessellation.tessellate`.
    """
    from ..cad.assembly import matrix, wheel_placement, worm_placement
    from ..cad.wheel import wheel_meshes

    def moved(mesh, trsf):
        m = matrix(trsf)
        return mesh[0] @ m[:3, :3].T + m[:3, 3], mesh[1]

    if worm_mesh is None:
        worm_mesh = tessellate(model.worm_solid.shape, tolerance, _ANGULAR, parallel)
    out = [("worm", *moved(worm_mesh, worm_placement(model.phi1)))]
    wheel_t = wheel_placement(model.design, model.phi1)
    out += [
        (name, *moved((v, t), wheel_t))
        for name, v, t in wheel_meshes(model.wheel_parts, tolerance, _ANGULAR, parallel)
    ]
    return out


def part_colour(name: str) -> tuple[float, float, float]:
    """Colour of a part by its name (``worm``, ``disk``, ``roller_07``, ``pin_07``), sRGB."""
    return part_rgb(name)


def title(design: Design) -> str:
    """The preview's title: a, Z1/Z2, R, hand and layout."""
    hand = hand_of_sign(design.hand)
    return (
        f"a = {design.a:g} mm, Z1/Z2 = {design.z1}/{design.z2}, R = {design.R:g} mm, "
        f"{hand}-hand worm, {design.layout} layout"
    )


def tolerance(design: Design) -> float:
    """Linear deflection of the preview tessellation, mm: coarse, read at screen resolution."""
    return max(0.3, design.R / 20)


def _pixels(panel: str) -> tuple[int, int]:
    w, h = PANEL_INCHES[panel]
    return round(w * DPI), round(h * DPI)


def _framed(direction, up, points: np.ndarray, panel: str, margin: float, section=None):
    """The camera of ``panel`` whose image holds ``points`` with ``margin`` (fraction) around."""
    basis = Camera(direction, up, (0, 0, 0), 1.0).basis()
    extent = points @ basis[:2].T
    lo, hi = extent.min(0), extent.max(0)
    w, h = _pixels(panel)
    height = (1 + 2 * margin) * max(hi[1] - lo[1], (hi[0] - lo[0]) * h / w)
    return Camera(
        tuple(direction), tuple(up), tuple(basis[:2].T @ ((lo + hi) / 2)), height, section
    )


def cameras(design: Design, meshes) -> dict[str, Camera]:
    """The two views, framed on the parts in Sn (worm axis z, wheel centre at x = a).

    ``whole`` looks from below the roller face with the worm nearest and the wheel centre up
    the image; ``mesh`` looks onto the worm down the roller axes, tilted to show the rollers'
    sides, with everything beyond the disk face cut away, framed on
    :func:`mesh_zone_parts`.

    Args:
        design: The drive.
        meshes: (name, vertices, triangles) of :func:`placed_meshes`.

    Returns:
        ``{"whole": Camera, "mesh": Camera}``.
    """
    disk = next(v for name, v, _ in meshes if name == "disk")
    face = float((disk @ WHEEL_AXIS).min())  # the disk face the rollers stand on
    zone = [v for name, v, _ in meshes if name in mesh_zone_parts(design, meshes)]
    up = (1.0, 0.0, 0.0)
    return {
        "whole": _framed(
            (0.6, 0.7, -0.3), up, np.concatenate([v for _, v, _ in meshes]), "whole", 0.02
        ),
        "mesh": _framed(
            (-0.4, -0.85, 0.25),
            up,
            np.concatenate(zone),
            "mesh",
            0.03,
            section=(tuple(WHEEL_AXIS), face + 0.02 * design.R),
        ),
    }


def mesh_zone_parts(design: Design, meshes) -> list[str]:
    """Names of the parts in the close-up, in the order of ``meshes``: the worm and each roller
    (with its pin) whose centre lies within a roller radius of the worm's ends and tip."""
    worm = next(v for name, v, _ in meshes if name == "worm")
    reach = np.abs(worm[:, 2]).max() + design.R
    near = {
        name
        for name, v, _ in meshes
        if name.startswith("roller")
        and abs(v[:, 2].mean()) < reach
        and abs(v[:, 0].mean()) < design.tip_radius + design.R
    }
    near |= {name.replace("roller", "pin") for name in near}
    return [name for name, _, _ in meshes if name == "worm" or name in near]


def render_panels(design: Design, meshes, supersample: int = 2) -> dict:
    """Both panels of the preview: ``{"whole": Frame, "mesh": Frame}``.

    Args:
        design: The drive.
        meshes: (name, vertices, triangles) of :func:`placed_meshes`.
        supersample: Rendering at this many times the panel size, averaged down.

    Returns:
        The :class:`~rollerworm.figures.raster.Frame` of each panel; a frame's part index ``k``
        is ``meshes[k]`` in ``whole`` and the k-th of :func:`mesh_zone_parts` in ``mesh``.
    """
    frames, every = {}, {name: Part(v, t, part_colour(name)) for name, v, t in meshes}
    for panel, camera in cameras(design, meshes).items():
        shown = every if panel == "whole" else mesh_zone_parts(design, meshes)
        parts = [every[name] for name in shown]
        frames[panel] = render(
            parts, camera, *_pixels(panel), supersample=supersample, back_bias=2 * tolerance(design)
        )
    return frames


@dataclass(frozen=True)
class Label:
    """One line of text on the preview.

    Attributes:
        text: The text.
        x: Anchor's distance from the image's left edge, pixels.
        y: Anchor's distance from the image's top edge, pixels.
        size_pt: Font size, points (at :data:`DPI`).
        anchor: Pillow text anchor (``"mt"``: middle, top; ``"ms"``: middle, baseline;
            ``"lm"``: left, middle).
    """

    text: str
    x: float
    y: float
    size_pt: float
    anchor: str


@dataclass(frozen=True)
class Swatch:
    """One legend entry: a filled rectangle and its label.

    Attributes:
        box: ``(left, top, right, bottom)`` of the rectangle, pixels.
        rgb: Its colour, sRGB in [0, 1].
        label: The entry's text, left of the rectangle's right edge by the text pad.
    """

    box: tuple[float, float, float, float]
    rgb: tuple[float, float, float]
    label: Label


def _px(points: float) -> float:
    """Points to pixels at :data:`DPI`."""
    return points * DPI / 72


def legend_entries(centre_x: float, bottom: float) -> list[Swatch]:
    """The legend: one swatch per part kind and one for the section faces, in a row centred on
    ``centre_x`` whose lower edge is ``bottom`` (pixels from the top), spaced as matplotlib's
    frameless ``fig.legend(loc="lower center")`` spaced the old preview's (handles 2.0 x 0.7
    font sizes, text pad 0.8, column spacing 2.0, border pads 0.5 + 0.4)."""
    fs = _px(LEGEND_PT)
    names = [(n, part_colour(n)) for n in ("worm", "roller", "pin", "disk")]
    r, g, b = (CUT_SHADE * c for c in part_colour("pin"))
    names.append(("section (part colour, darker)", (r, g, b)))
    widths = [_font(LEGEND_PT).getlength(n) for n, _ in names]
    handle, pad, spacing = 2.0 * fs, 0.8 * fs, 2.0 * fs
    total = sum(handle + pad + w for w in widths) + spacing * (len(names) - 1)
    row = bottom - (0.5 + 0.4) * fs - 0.6 * fs  # the row's centre line: half a text line up
    x, out = centre_x - total / 2, []
    for (name, rgb), w in zip(names, widths, strict=True):
        box = (x, row - 0.35 * fs, x + handle, row + 0.35 * fs)
        out.append(Swatch(box, rgb, Label(name, x + handle + pad, row, LEGEND_PT, "lm")))
        x += handle + pad + w + spacing
    return out


def layout(design: Design, phi1: float) -> tuple[tuple[int, int], dict[str, tuple[int, int]], list]:
    """Where everything of the preview goes, in pixels at :data:`DPI`.

    The image is the two panels side by side (:data:`PANEL_INCHES`) with
    :data:`TITLE_INCHES` above them for the title and the panels' captions and
    :data:`LEGEND_INCHES` below them for the legend.

    Args:
        design: The drive.
        phi1: Worm angle, rad.

    Returns:
        ``(width, height)`` of the image, the top-left corner of each panel, and the
        :class:`Label` and :class:`Swatch` items drawn over the white background.
    """
    (w1, h), (w2, _) = PANEL_INCHES["whole"], PANEL_INCHES["mesh"]
    width, height = round((w1 + w2) * DPI), round((h + TITLE_INCHES + LEGEND_INCHES) * DPI)
    top = round(TITLE_INCHES * DPI)
    corners = {"whole": (0, top), "mesh": (round(w1 * DPI), top)}
    caption_y = top - _px(CAPTION_PAD_PT)  # matplotlib's axes title: baseline 6 pt above
    items: list = [
        Label(
            title(design) + f", worm angle {math.degrees(phi1):g} deg",
            width / 2,
            SUPTITLE_INCHES * DPI,
            TITLE_PT,
            "mt",
        ),
        Label("whole drive", w1 * DPI / 2, caption_y, CAPTION_PT, "ms"),
        Label(
            "mesh zone: wheel disk left out, pins cut at its face",
            (w1 + w2 / 2) * DPI,
            caption_y,
            CAPTION_PT,
            "ms",
        ),
    ]
    items += legend_entries(width / 2, height)
    return (width, height), corners, items


@cache
def _font(size_pt: float):
    """DejaVu Sans (matplotlib's default font, found in its package data without importing
    matplotlib) at ``size_pt`` points; Pillow's own default font where that file is missing."""
    from PIL import ImageFont

    try:  # the installed distribution's file, located without importing the package
        dist = importlib.metadata.distribution("matplotlib")
        path = Path(str(dist.locate_file("matplotlib/mpl-data/fonts/ttf/DejaVuSans.ttf")))
    except importlib.metadata.PackageNotFoundError:
        path = None
    if path is not None and path.is_file():
        return ImageFont.truetype(str(path), _px(size_pt))
    return ImageFont.load_default(_px(size_pt))


def _rgb8(rgb) -> tuple[int, int, int]:
    """sRGB in [0, 1] as 8-bit channel values."""
    r, g, b = (int(round(255 * min(max(float(c), 0.0), 1.0))) for c in rgb)
    return r, g, b


def preview_image(model, worm_mesh=None, parallel: bool = True) -> np.ndarray:
    """The preview of a drive model: ``(height, width, 3)`` 8-bit sRGB at :data:`DPI`.

    The panels are the z-buffer frames, one image pixel per pixel; the title, captions and
    legend are drawn with Pillow (no matplotlib: its import was 0.7 s of a build's 1.5 s
    preview).

    Args:
        model: A :class:`~rollerworm.cad.model.DriveModel`.
        worm_mesh: Optional worm triangulation in S1 (see :func:`placed_meshes`).
        parallel: See :func:`~rollerworm.cad.tessellation.tessellate`.
    """
    from PIL import Image, ImageDraw

    design = model.design
    frames = render_panels(design, placed_meshes(model, tolerance(design), worm_mesh, parallel))
    size, corners, items = layout(design, model.phi1)
    canvas = Image.new("RGB", size, _rgb8(BACKGROUND))
    for panel, corner in corners.items():
        pixels = np.clip(np.rint(frames[panel].image * 255), 0, 255).astype(np.uint8)
        canvas.paste(Image.fromarray(pixels, "RGB"), corner)
    draw = ImageDraw.Draw(canvas)
    for item in items:
        if isinstance(item, Swatch):
            draw.rectangle(tuple(round(c) for c in item.box), fill=_rgb8(item.rgb))
            item = item.label
        draw.text(
            (item.x, item.y),
            item.text,
            fill=(0, 0, 0),
            font=_font(item.size_pt),
            anchor=item.anchor,
        )
    return np.asarray(canvas)
