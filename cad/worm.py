"""The worm solid: enveloped flanks of eq. (22) as B-spline faces, cut from the blank.

Frame: the worm frame ``S1`` of eq. (22) at ``phi1 = 0`` -- worm axis ``z``, worm centred on
``z = 0``; the roller that generates the groove sits at wheel angle ``phi2 = i21 phi1``.

Construction (model-notes section 5): each start's groove is ONE closed shell, the volume
swept by a roller lengthened below its free end. Its faces are split into bands of at most
half a worm turn in ``phi1``: flank A, flank B, bottom and top per band, plus two end caps;
the bottom and the caps are split into five faces along the profile rows of its pieces (rim
arc, rounded kink, chord, rounded kink, rim arc), so that no face has a curvature ridge
running diagonally across it (such faces tessellate into ~10^5 triangles each).
Neighbouring faces interpolate the same boundary grid line with uniform parameters, so their
edges coincide and sewing closes the shell with no free edge. The grooves of all starts are
then removed from the blank in one Boolean cut (fresh arguments). Rules, relative to the
roller radius R:

* groove top at ``u_top = tip + 0.05 R``: every point of it lies outside the tip cylinder
  (a point at roller coordinate u is at least u from the worm axis);
* groove bottom: the exact swept boundary of the end of a roller lengthened to
  ``u_end = u_min - 0.04 R`` (:mod:`rollerworm.geometry.groove_bottom`): per instant the
  rim arc from flank A, the chord ``x_n = 0`` of the end disk (it sweeps the cylinder
  ``rho = u_end``, the smallest groove radius) and the rim arc to flank B; beyond
  ``phi2 = acos(1 - R/a)`` the half rim circle. The 0.04 R margin below the physical end
  covers the rounding of the profile's kinks (over 0.2 R of arc, inside the end disk) and
  the bicubic interpolation between grid rows. ``u_end`` is raised smoothly where the
  lengthened flank would reach its first-kind limit line (kept ``FOLD_MARGIN`` R above it;
  only flank A near the worm ends); the worm length rule ends the worm before that floor
  exceeds ``u_min`` with the roller end inside the blank
  (:func:`rollerworm.geometry.limits.violations`);
* wheel angles covered: every ``phi2`` at which the roller can touch the blank of the
  section, i.e. ``|phi2| <= reach_angle`` and the roller axially within R of the section;
* split layout: section A (``z < -gap/2``) keeps flank A exact and moves flank B by
  ``flank_relief`` along its normal into the worm material, section B the opposite; the
  sections are joined by a neck below the groove bottom.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from ..geometry.design import Design
from ..geometry.envelope import FLANKS
from ..geometry.errors import DesignError
from ..geometry.groove_bottom import bottom_profiles, piece_rows
from ..geometry.limits import END_MARGIN, FOLD_MARGIN, limit_line
from ..geometry.mesh import reach_angle
from . import surfaces as sf

TOP_ABOVE_TIP = 0.05    # x R: groove top above the tip radius
ANGLE_MARGIN = math.radians(0.5)  # groove continued beyond the last touching wheel angle
BAND_ANGLE = math.pi    # largest phi1 span of one face: half a worm turn
N_U, N_PHI = 15, 25     # grid rows along u, grid columns per band (fit < 1 um, see tests)
N_S = 5                 # grid rows across the ruled top face
N_B = 33                # grid rows across the bottom profile (flank A to flank B)
ROUND = 0.2             # x R: arc length over which the profile's kinks are rounded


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

    phi1: tuple
    flanks: tuple
    offsets: dict

    def bottom_min_radius(self, z_range: tuple[float, float]) -> float:
        """Smallest distance of the groove bottom from the worm axis within ``z_range``, mm."""
        best = math.inf
        for band in self.flanks:
            pts = band["bottom"]
            inside = (pts[..., 2] >= z_range[0]) & (pts[..., 2] <= z_range[1])
            if inside.any():
                best = min(best, float(np.hypot(pts[..., 0], pts[..., 1])[inside].min()))
        return best


@dataclass(frozen=True)
class WormSolid:
    """The worm B-rep and the figures of its construction.

    Attributes:
        shape: The worm solid (``TopoDS_Solid``) in the worm frame S1.
        grooves: The sampled groove of each section (one entry; two for a split worm).
        bottom_min_radius: True smallest radius of the groove bottom inside the worm, mm.
        neck_radius: Radius of the neck joining split sections, mm (None for one section).
    """

    shape: object
    grooves: tuple
    bottom_min_radius: float
    neck_radius: float | None


def _smooth_max(a, b, width):
    m = np.maximum(a, b)
    return m + width * np.log(np.exp((a - m) / width) + np.exp((b - m) / width))


def groove_phi2_range(design: Design, z_range: tuple[float, float]) -> tuple[float, float]:
    """Wheel angles (rad, right-hand model) at which the roller can touch the section blank.

    A roller at ``phi2`` has its axis at ``a sin phi2`` along the worm axis (mirrored for a
    left hand) and cannot reach the blank when it is more than R beyond the section, nor
    when its near side is outside the tip circle (``reach_angle``).
    """
    zn = sorted(design.hand * z for z in z_range)
    reach = reach_angle(design)
    lo = math.asin(max(-1.0, min(1.0, (zn[0] - design.R) / design.a)))
    hi = math.asin(max(-1.0, min(1.0, (zn[1] + design.R) / design.a)))
    return max(lo, -reach) - ANGLE_MARGIN, min(hi, reach) + ANGLE_MARGIN


def _u_rows(design: Design, phi2: np.ndarray) -> np.ndarray:
    """Roller coordinates (N_U, m) of the grid rows: groove bottom to groove top per column."""
    R = design.R
    floor = np.full(phi2.shape, design.u_min - END_MARGIN * R)
    for flank in FLANKS:
        lim = np.nan_to_num(limit_line(design, phi2, flank, n_u=801), nan=0.0)
        floor = _smooth_max(floor, lim + FOLD_MARGIN * R, 0.01 * R)
    top = design.tip_radius + TOP_ABOVE_TIP * R
    if np.any(floor >= top - 0.1 * R):
        raise DesignError("roller_u_min leaves no groove depth: the flank is undercut up to "
                          f"u = {floor.max():.2f} mm near the worm ends", "roller_u_min")
    t = np.linspace(0.0, 1.0, N_U)[:, None]
    return floor[None] + t * (top - floor)[None]


def sample_groove(design: Design, offsets: dict, z_range: tuple[float, float]) -> Groove:
    """Sample the groove of start 0 over the wheel angles that touch ``z_range``.

    Args:
        design: The drive.
        offsets: Flank -> offset along the flank normal into the worm material, mm.
        z_range: Axial extent of the worm section, mm.

    Returns:
        The banded grids; neighbouring bands share their boundary column exactly.
    """
    env = design.envelope
    p2_lo, p2_hi = groove_phi2_range(design, z_range)
    lo, hi = p2_lo / env.i21, p2_hi / env.i21
    n_bands = max(1, math.ceil((hi - lo) / BAND_ANGLE - 1e-9))
    edges = np.linspace(lo, hi, n_bands + 1)
    cols = [np.linspace(edges[k], edges[k + 1], N_PHI) for k in range(n_bands)]
    # the bottom profiles of all columns in one call: their row alignment is groove-wide,
    # so the columns that neighbouring bands share come out identical
    phi_all = np.concatenate([cols[0]] + [c[1:] for c in cols[1:]])
    u_all = _u_rows(design, env.i21 * phi_all)[0]
    bottom_all, aligned = bottom_profiles(env, u_all, env.i21 * phi_all, N_B, offsets,
                                          ROUND * design.R, with_alignment=True)
    bottom_all = env.to_worm(bottom_all, phi_all[None, :], env.i21 * phi_all[None, :])
    phis, bands = [], []
    for k, phi1 in enumerate(cols):
        u = _u_rows(design, env.i21 * phi1)
        grids = {}
        for flank in FLANKS:
            pts = env.flank_points(u, phi1[None, :], flank)
            if offsets.get(flank, 0.0):
                pts = pts + offsets[flank] * env.flank_normals(u, phi1[None, :], flank)
            grids[flank] = pts
        j0 = k * (N_PHI - 1)
        bottom = bottom_all[:, j0:j0 + N_PHI].copy()
        bottom[0], bottom[-1] = grids["A"][0], grids["B"][0]  # the shared edges, exactly
        grids["bottom"] = bottom
        grids["bottom_rows"] = piece_rows(N_B) if aligned else [0, N_B - 1]
        phis.append(phi1)
        bands.append(grids)
    return Groove(tuple(phis), tuple(bands), dict(offsets))


def _cap_grid(a_col: np.ndarray, b_col: np.ndarray, bottom_col: np.ndarray) -> np.ndarray:
    """Coons grid (N_B, N_U, 3) of an end cap: flank columns, bottom profile, straight top."""
    w = np.linspace(0.0, 1.0, len(bottom_col))[:, None, None]
    t = np.linspace(0.0, 1.0, len(a_col))[None, :, None]
    ruled = (1 - w) * a_col[None] + w * b_col[None]
    return ruled + (1 - t) * (bottom_col[:, None] - ruled[:, :1])


def groove_faces(groove: Groove) -> list:
    """B-spline faces of the closed groove shell: flanks, top and bottom pieces per band, caps."""
    faces = []
    for band in groove.flanks:
        a, b = band["A"], band["B"]
        rows = band["bottom_rows"]
        faces += [sf.bspline_face(a), sf.bspline_face(b),
                  sf.bspline_face(sf.ruled_grid(a[-1], b[-1], N_S))]
        # one bottom face per profile piece (rim, rounded kink, chord, ...): a face whose
        # curvature peaks run along its iso-lines tessellates into few triangles
        faces += [sf.bspline_face(band["bottom"][r0:r1 + 1]) for r0, r1 in pairwise(rows)]
    first, last = groove.flanks[0], groove.flanks[-1]
    for band, j in ((first, 0), (last, -1)):
        cap = _cap_grid(band["A"][:, j], band["B"][:, j], band["bottom"][:, j])
        rows = band["bottom_rows"]  # split like the bottom, so the cap edges match its faces
        faces += [sf.bspline_face(cap[r0:r1 + 1]) for r0, r1 in pairwise(rows)]
    return faces


def _rotated(shape, angle: float):
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt, gp_Trsf

    trsf = gp_Trsf()
    trsf.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), angle)
    return BRepBuilderAPI_Transform(shape, trsf, True).Shape()


def _blank_profile(r_out: float, r_in: float, z0: float, z1: float, chamfer: float):
    """(r, z) polygon of a (hollow) cylinder with both outer edges chamfered."""
    c = min(chamfer, 0.45 * (z1 - z0), 0.45 * (r_out - r_in))
    outer = ([(r_out - c, z0), (r_out, z0 + c), (r_out, z1 - c), (r_out - c, z1)] if c > 0
             else [(r_out, z0), (r_out, z1)])
    return [(r_in, z0)] + outer + [(r_in, z1)]


def _section(design: Design, z_range, offsets):
    """One worm section: its blank minus the grooves of every start, and the sampled groove."""
    groove = sample_groove(design, offsets, z_range)
    shell = sf.sew_solid(groove_faces(groove))
    tools = [shell] + [_rotated(shell, 2 * math.pi * k / design.z1) for k in range(1, design.z1)]
    bore = design.params.worm_bore_diameter / 2
    blank = sf.revolved(_blank_profile(design.tip_radius, bore, *z_range,
                                       design.params.worm_chamfer))
    return sf.boolean("cut", [blank], tools, oriented_boxes=design.z1 > 1), groove


def _section_offsets(design: Design) -> list[tuple[tuple[float, float], dict]]:
    """(z range, flank offsets) of each worm section."""
    if design.layout == "single":
        return [(design.flank_z_range("A"), {})]
    relief = design.params.flank_relief
    return [(design.flank_z_range("A"), {"B": relief}),
            (design.flank_z_range("B"), {"A": relief})]


def build_worm(design: Design) -> WormSolid:
    """Build the worm solid of a design.

    Args:
        design: A resolved drive.

    Returns:
        The worm as one valid solid with its construction figures.

    Raises:
        DesignError: The groove leaves no depth, the bore cuts the neck of a split worm, or
            the solid does not come out as one piece.
    """
    sections = [_section(design, z, off) for z, off in _section_offsets(design)]
    grooves = tuple(g for _, g in sections)
    half = design.worm_length / 2
    bottom = min(g.bottom_min_radius((-half, half)) for g in grooves)
    neck = None
    if len(sections) == 1:
        shape = sections[0][0]
    else:
        neck = bottom - 0.1 * design.R
        bore = design.params.worm_bore_diameter / 2
        if bore >= neck - 0.1 * design.R:
            raise DesignError(f"worm_bore_diameter {2 * bore:g} mm cuts through the neck of "
                              f"the split worm (neck radius {neck:.2f} mm)",
                              "worm_bore_diameter")
        g = design.split_gap / 2
        overlap = min(1.0, g / 2)
        neck_solid = sf.revolved(_blank_profile(neck, bore, -g - overlap, g + overlap, 0.0))
        shape = sf.boolean("fuse", [sections[0][0]], [sections[1][0], neck_solid])
    return WormSolid(sf.single_solid(shape, "the worm"), grooves, bottom, neck)
