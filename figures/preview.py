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

import math

import numpy as np

from ..cad.assembly import part_rgb
from ..cad.tessellation import tessellate
from ..geometry.choices import hand_of_sign
from ..geometry.design import Design
from .raster import CUT_SHADE, Camera, Part, render

DPI = 110  # dots per inch of preview.png (pipelines.build writes it at this resolution)
PANEL_INCHES = {"whole": (5.6, 5.0), "mesh": (6.4, 5.0)}  # (width, height)
WHEEL_AXIS = np.array([0.0, 1.0, 0.0])  # in Sn, from the worm towards the disk (cad.assembly)
_ANGULAR = 0.5  # rad, tessellation angular deflection of the preview meshes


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


def preview_figure(model, worm_mesh=None, parallel: bool = True):
    """The preview figure of a drive model (Agg canvas; save it at :data:`DPI`).

    Args:
        model: A :class:`~rollerworm.cad.model.DriveModel`.
        worm_mesh: Optional worm triangulation in S1 (see :func:`placed_meshes`).
        parallel: See :func:`~rollerworm.cad.tessellation.tessellate`.
    """
    from matplotlib.patches import Patch

    from .canvas import new_figure

    design = model.design
    frames = render_panels(design, placed_meshes(model, tolerance(design), worm_mesh, parallel))
    (w1, h), (w2, _) = PANEL_INCHES["whole"], PANEL_INCHES["mesh"]
    top, bottom = 0.7, 0.3  # inches: title, legend
    width, height = w1 + w2, h + top + bottom
    fig = new_figure(width, height, layout=None)
    for x0, w, panel, label in (
        (0, w1, "whole", "whole drive"),
        (w1, w2, "mesh", "mesh zone: wheel disk left out, pins cut at its face"),
    ):
        ax = fig.add_axes((x0 / width, bottom / height, w / width, h / height))
        ax.imshow(frames[panel].image, interpolation="none")  # one image pixel per dot
        ax.set_axis_off()
        ax.set_title(label, fontsize=10)
    fig.suptitle(
        title(design) + f", worm angle {math.degrees(model.phi1):g} deg",
        fontsize=12,
        y=1 - 0.08 / height,
        va="top",
    )
    handles = [Patch(color=part_colour(n), label=n) for n in ("worm", "roller", "pin", "disk")]
    r, g, b = (CUT_SHADE * c for c in part_colour("pin"))
    handles.append(Patch(color=(r, g, b), label="section (part colour, darker)"))
    fig.legend(handles=handles, loc="lower center", ncols=5, fontsize=9, frameon=False)
    return fig
