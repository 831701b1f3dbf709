"""The sampled groove of the worm: grids of points on its boundary, ready to become B-spline faces.

Pure numpy, worm frame ``S1`` (mm, rad). The groove of one start is the volume swept by a
roller lengthened below its free end; its boundary is sampled in bands of at most half a worm
turn in ``phi1`` (flank A, flank B, bottom and top per band, plus two end caps), each of
``N_PHI`` columns, or twice the intervals where the fit needs them (:func:`band_columns`).
Neighbouring bands share their boundary column exactly, so the faces fitted to them meet edge
to edge.
Why it is built this way, and what fails otherwise: ``docs/model.md`` section 7.

Rules, relative to the roller radius R:

* groove top at ``u_top = tip + TOP_ABOVE_TIP R``: every point of it lies outside the tip
  cylinder (a point at roller coordinate u is at least u from the worm axis);
* groove bottom: the exact swept boundary of the end of a roller lengthened to
  ``u_end = u_min - END_MARGIN R`` (:mod:`rollerworm.geometry.groove_bottom`), raised smoothly
  where the lengthened flank would reach its first-kind limit line (kept ``FOLD_MARGIN`` R above
  it; only flank A near the worm ends);
* wheel angles covered: every ``phi2`` at which the roller can touch the blank of the
  section, i.e. ``|phi2| <= reach_angle`` and the roller axially within R of the section.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .arrays import FloatArray
from .design import Design
from .envelope import FLANKS
from .errors import DesignError
from .groove_bottom import bottom_profiles, piece_rows
from .limits import END_MARGIN, FOLD_MARGIN, limit_line
from .meshing import reach_angle

TOP_ABOVE_TIP = 0.05  # x R: groove top above the tip radius
ANGLE_MARGIN = math.radians(0.5)  # groove continued beyond the last touching wheel angle
BAND_ANGLE = math.pi  # largest phi1 span of one face: half a worm turn
N_U, N_PHI = 15, 25  # grid rows along u, grid columns per band (fit < 1 um, see tests)
FIT_TOLERANCE = 1e-4  # mm: a band's columns are doubled until its estimated fit error is below
# at most once: for the random design of fit_error twice the intervals brought its flank from
# 1.85 to 0.09 um off eq. (22), and four times made its faces ring more and a trim curve fail
MAX_DOUBLINGS = 1
N_S = 5  # grid rows across the ruled top face
N_B = 33  # grid rows across the bottom profile (flank A to flank B)
ROUND = 0.2  # x R: arc length over which the profile's kinks are rounded
FLOOR_WIDTH = 0.01  # x R: width of the smooth maximum that raises the floor over a limit line
NECK_BELOW_BOTTOM = 0.1  # x R: the split worm's neck radius below the groove bottom


@dataclass(frozen=True)
class Groove:
    """Sampled groove of one start: one band of grids per half worm turn (worm frame, mm).

    Attributes:
        phi1: Worm angles of the band columns, rad, one array (m,) per band.
        flanks: Per band, ``{"A": (N_U, m, 3), "B": ..., "bottom": (N_B, m, 3)}``: flank
            grids (relief applied) and the bottom grid from flank A's to flank B's first row;
            ``"bottom_rows"``: first/last row of each bottom face (all rows for one face).
        offsets: Flank -> normal offset applied to it, mm (0 for an exact flank).
    """

    phi1: tuple[FloatArray, ...]
    flanks: tuple[dict[str, Any], ...]
    offsets: dict[str, float]

    def bottom_min_radius(self, z_range: tuple[float, float]) -> float:
        """Smallest distance of the groove bottom from the worm axis within ``z_range``, mm."""
        best = math.inf
        for band in self.flanks:
            pts = band["bottom"]
            inside = (pts[..., 2] >= z_range[0]) & (pts[..., 2] <= z_range[1])
            if inside.any():
                best = min(best, float(np.hypot(pts[..., 0], pts[..., 1])[inside].min()))
        return best


def _smooth_max(a: FloatArray, b: FloatArray, width: float) -> FloatArray:
    m = np.maximum(a, b)
    return m + width * np.log(np.exp((a - m) / width) + np.exp((b - m) / width))


def groove_phi2_range(
    design: Design, z_range: tuple[float, float], margin: float = ANGLE_MARGIN
) -> tuple[float, float]:
    """Wheel angles (rad, right-hand model) at which the roller can touch the section blank.

    A roller at ``phi2`` has its axis at ``a sin phi2`` along the worm axis (mirrored for a
    left hand) and cannot reach the blank when it is more than R beyond the section, nor
    when its near side is outside the tip circle (``reach_angle``). The range is widened by
    ``margin`` (rad) at both ends.
    """
    zn = sorted(design.hand * z for z in z_range)
    reach = reach_angle(design)
    lo = math.asin(max(-1.0, min(1.0, (zn[0] - design.R) / design.a)))
    hi = math.asin(max(-1.0, min(1.0, (zn[1] + design.R) / design.a)))
    return max(lo, -reach) - margin, min(hi, reach) + margin


def u_rows(design: Design, phi2: np.ndarray) -> np.ndarray:
    """Roller heights of the flank grid's rows in each column.

    Args:
        design: The drive.
        phi2: (m,) wheel angles of the columns, rad.

    Returns:
        (N_U, m) roller coordinates ``u``, mm, evenly from the groove floor (above the roller
        end and the limit lines) to above the worm tip, per column.

    Raises:
        DesignError: The floor leaves no groove depth (``roller_u_min`` too high).
    """
    R = design.R
    base = design.u_min - END_MARGIN * R
    floor = np.full(phi2.shape, base)
    # a limit line more than 40 widths below the floor moves it by e^-40 of a width: nothing
    u_from = base - FOLD_MARGIN * R - 40 * FLOOR_WIDTH * R
    for flank in FLANKS:
        lim = np.nan_to_num(limit_line(design, phi2, flank, n_u=801, u_from=u_from), nan=0.0)
        floor = _smooth_max(floor, lim + FOLD_MARGIN * R, FLOOR_WIDTH * R)
    top = design.tip_radius + TOP_ABOVE_TIP * R
    if np.any(floor >= top - 0.1 * R):
        raise DesignError(
            "roller_u_min leaves no groove depth: the flank is undercut up to "
            f"u = {floor.max():.2f} mm near the worm ends",
            "roller_u_min",
        )
    t = np.linspace(0.0, 1.0, N_U)[:, None]
    return floor[None] + t * (top - floor)[None]


def _flank_grid(
    env: Any, u: FloatArray, phi1: FloatArray, flank: str, offsets: Mapping[str, float]
) -> FloatArray:
    """Flank points (N_U, m, 3) at rows ``u`` (N_U, m) and columns ``phi1`` (m,), offset."""
    pts = env.flank_points(u, phi1[None, :], flank)
    if offsets.get(flank, 0.0):
        pts = pts + offsets[flank] * env.flank_normals(u, phi1[None, :], flank)
    return pts


def midpoint_cubic(p: FloatArray) -> FloatArray:
    """The cubic through the four nearest of evenly spaced points, at each interval's middle.

    Args:
        p: (..., m, k) values at m >= 4 evenly spaced parameters (axis -2).

    Returns:
        (..., m - 1, k): Lagrange's weights (-1, 9, 9, -1) / 16 inside, (5, 15, -5, 1) / 16
        at both ends; exact for a cubic polynomial of the parameter.
    """
    out = np.empty(p.shape[:-2] + (p.shape[-2] - 1, p.shape[-1]))
    out[..., 1:-1, :] = 9 * (p[..., 1:-2, :] + p[..., 2:-1, :]) - p[..., :-3, :] - p[..., 3:, :]
    out[..., 0, :] = 5 * p[..., 0, :] + 15 * p[..., 1, :] - 5 * p[..., 2, :] + p[..., 3, :]
    out[..., -1, :] = 5 * p[..., -1, :] + 15 * p[..., -2, :] - 5 * p[..., -3, :] + p[..., -4, :]
    return out / 16


def fit_error(
    design: Design, offsets: Mapping[str, float], phi1: FloatArray, u: FloatArray
) -> float:
    """Estimated error of the flank faces' fit between a band's columns, mm.

    The faces interpolate the grid with uniform parameters (``cad/surfaces.bspline_face``),
    so between two columns they follow, to fourth order, the cubic through the four nearest
    columns of each row (one-sided at the band's ends). That cubic at each interval's middle
    is compared with eq. (22) at the row's own ``u`` there, along the flank normal. Where the
    groove floor rises over the limit line (:func:`u_rows`) the rows bend sharply between two
    columns: a random design (a = 144.973, Z1 = 2, Z2 = 19, R = 8.944, k1 = 0.1415, left)
    had its flank 1.85 um off eq. (22) there with 25 columns, and an estimate of 3.1 um. Near
    such a bend the face rings more than the estimate says (79 um in that band's last
    interval, beyond the blank), so ``FIT_TOLERANCE`` is a tenth of the audit's bound.

    Args:
        design: The drive.
        offsets: Flank -> normal offset, mm.
        phi1: (2m - 1,) worm angles, rad: the band's m >= 4 evenly spaced columns (even
            indices) and the middles of their intervals (odd indices).
        u: (N_U, 2m - 1) the rows there (:func:`u_rows`), mm.

    Returns:
        The largest estimated distance over both flanks and every row, mm.
    """
    env = design.envelope
    worst = 0.0
    for flank in FLANKS:
        pts = _flank_grid(env, u, phi1, flank, offsets)
        exact = pts[:, 1::2]
        cubic = midpoint_cubic(pts[:, ::2])
        normal = env.flank_normals(u[:, 1::2], phi1[None, 1::2], flank)
        error = np.abs(np.einsum("ijk,ijk->ij", cubic - exact, normal))
        if np.isfinite(error).any():
            worst = max(worst, float(np.nanmax(error)))
    return worst


def band_columns(
    design: Design, offsets: Mapping[str, float], lo: float, hi: float, columns: int
) -> tuple[FloatArray, FloatArray]:
    """One band's columns from ``lo`` to ``hi`` (worm angles, rad) and their rows.

    ``columns`` evenly spaced columns, their intervals halved (at most ``MAX_DOUBLINGS``
    times) until :func:`fit_error` is within ``FIT_TOLERANCE``; each halving makes the
    middles already evaluated columns. The band's end columns, shared with its neighbours,
    stay where they are.

    Returns:
        The columns (m,), rad, and the rows there, (N_U, m) roller coordinates ``u``, mm.
    """
    i21 = design.envelope.i21
    phi = np.linspace(lo, hi, 2 * columns - 1)
    u = u_rows(design, i21 * phi)
    for _ in range(MAX_DOUBLINGS):
        if fit_error(design, offsets, phi, u) <= FIT_TOLERANCE:
            break
        finer = np.linspace(lo, hi, 2 * len(phi) - 1)
        rows = np.empty((N_U, len(finer)))
        rows[:, ::2] = u
        rows[:, 1::2] = u_rows(design, i21 * finer[1::2])
        phi, u = finer, rows
    return phi[::2], u[:, ::2]


def band_edges(
    design: Design, z_range: tuple[float, float], margin: float = ANGLE_MARGIN
) -> FloatArray:
    """Worm angles (rad) where the groove's bands of at most ``BAND_ANGLE`` begin and end, over
    the wheel angles that touch ``z_range`` (:func:`groove_phi2_range`)."""
    i21 = design.envelope.i21
    p2_lo, p2_hi = groove_phi2_range(design, z_range, margin)
    lo, hi = p2_lo / i21, p2_hi / i21
    return np.linspace(lo, hi, max(1, math.ceil((hi - lo) / BAND_ANGLE - 1e-9)) + 1)


def sample_groove(
    design: Design,
    offsets: Mapping[str, float],
    z_range: tuple[float, float],
    margin: float = ANGLE_MARGIN,
    columns: int = N_PHI,
) -> Groove:
    """Sample the groove of start 0 over the wheel angles that touch ``z_range``.

    Args:
        design: The drive.
        offsets: Flank -> offset along the flank normal into the worm material, mm.
        z_range: Axial extent of the worm section, mm.
        margin: Wheel angle (rad) by which the groove continues beyond the last roller
            position that touches the section; the groove there lies outside the blank.
        columns: Grid columns per band, at least 4; more where the fit needs them
            (:func:`band_columns`).

    Returns:
        The banded grids; neighbouring bands share their boundary column exactly.
    """
    env = design.envelope
    edges = band_edges(design, z_range, margin)
    sampled = [
        band_columns(design, offsets, lo, hi, columns)
        for lo, hi in zip(edges[:-1], edges[1:], strict=True)
    ]
    cols = [phi1 for phi1, _ in sampled]
    # the bottom profiles of all columns in one call: their row alignment is groove-wide,
    # so the columns that neighbouring bands share come out identical
    phi_all = np.concatenate([cols[0]] + [c[1:] for c in cols[1:]])
    rows = np.concatenate([sampled[0][1]] + [u[:, 1:] for _, u in sampled[1:]], axis=1)
    bottom_all, aligned = bottom_profiles(
        env, rows[0], env.i21 * phi_all, N_B, offsets, ROUND * design.R, with_alignment=True
    )
    bottom_all = env.to_worm(bottom_all, phi_all[None, :], env.i21 * phi_all[None, :])
    phis: list[FloatArray] = []
    bands: list[dict[str, Any]] = []
    j0 = 0
    for phi1 in cols:
        m = len(phi1)
        u = rows[:, j0 : j0 + m]
        grids: dict[str, Any] = {f: _flank_grid(env, u, phi1, f, offsets) for f in FLANKS}
        bottom = bottom_all[:, j0 : j0 + m].copy()
        bottom[0], bottom[-1] = grids["A"][0], grids["B"][0]  # the shared edges, exactly
        grids["bottom"] = bottom
        grids["bottom_rows"] = piece_rows(N_B) if aligned else [0, N_B - 1]
        phis.append(phi1)
        bands.append(grids)
        j0 += m - 1
    return Groove(tuple(phis), tuple(bands), dict(offsets))


def cap_grid(a_col: np.ndarray, b_col: np.ndarray, bottom_col: np.ndarray) -> np.ndarray:
    """Coons grid (N_B, N_U, 3) of an end cap: flank columns, bottom profile, straight top."""
    w = np.linspace(0.0, 1.0, len(bottom_col))[:, None, None]
    t = np.linspace(0.0, 1.0, len(a_col))[None, :, None]
    ruled = (1 - w) * a_col[None] + w * b_col[None]
    return ruled + (1 - t) * (bottom_col[:, None] - ruled[:, :1])


def section_grooves(design: Design) -> tuple[Groove, ...]:
    """The sampled groove of each worm section (:meth:`Design.sections`, each with its flank
    offsets), as the B-rep worm is built from them (:func:`rollerworm.cad.worm.build_worm`).

    Pure numpy: ``rollerworm build`` samples them in the child that resolves the design, while
    its own process loads OCP.
    """
    return tuple(sample_groove(design, offsets, z_range) for z_range, offsets in design.sections())


@functools.lru_cache(maxsize=16)
def groove_bottom_min_radius(design: Design) -> float:
    """Smallest radius of the sampled groove bottom inside the worm length, mm.

    Over the grooves of every section (:meth:`Design.sections`, each with its flank offsets),
    as the B-rep worm's grooves are sampled (:func:`sample_groove`). Cached per design.
    """
    half = design.worm_length / 2
    return min(g.bottom_min_radius((-half, half)) for g in section_grooves(design))


def split_neck_radius(design: Design, bottom_min_radius: float | None = None) -> float:
    """Radius of the neck that joins the two sections of a split worm across the gap, mm.

    The neck is a cylinder ``NECK_BELOW_BOTTOM R`` below the groove bottom's smallest radius
    inside the worm, so no groove of either section reaches it; the B-rep worm
    (``cad/worm.py``) and the turned blank of the machining program
    (:mod:`rollerworm.machining.blank`) both use it.

    Args:
        design: The drive (the rule is only used for ``layout = "split"``).
        bottom_min_radius: The smallest groove-bottom radius (mm) when already known (the
            sampled grooves of the B-rep worm); default :func:`groove_bottom_min_radius`.

    Returns:
        The neck radius, mm.
    """
    if bottom_min_radius is None:
        bottom_min_radius = groove_bottom_min_radius(design)
    return bottom_min_radius - NECK_BELOW_BOTTOM * design.R
