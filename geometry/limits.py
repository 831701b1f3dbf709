"""Validity limits of the worm flank: undercut (first-kind limit line), thread land, length.

* First-kind limit line: ``r_u x r_phi1 = 0`` on the flank. Its orientation-signed, normalised
  form ``s = (r_u x r_phi1) . n / (|r_u| |r_phi1|)`` keeps one sign on the regular part and
  changes sign across the line; the flank is folded (undercut) where the sign has flipped.
* Thread land: on the tip cylinder, the axial distance between a groove pass and the next
  one (next start, or the next turn for Z1 = 1) at the same angular position.
* Thread cut-through: below the tip a flank point must also stay outside the roller of every
  other pass (the other starts, and the same start one roller pitch or more away), by a wall
  of ``CUT_WALL R``. Near the worm ends the roller axis passes ``a (1 - cos phi2)`` beside
  the worm axis, so a large roller can cut the neighbouring pass's flank there although the
  tip land is wide.
* Length rule: the worm may extend axially up to the first point where either limit is
  violated in the working zone, and no further than the rollers reach.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray

from .arrays import FloatArray, Floats
from .choices import Layout
from .design import Design, describe_value
from .envelope import FLANKS, turned_about_axis
from .errors import DesignError
from .meshing import WorkingZone, reach_angle, working_zone

_LENGTH_MARGIN = 0.5  # mm kept between a violation and the worm end face
FOLD_MARGIN = 0.01  # x R: the groove keeps its flanks this far above the first-kind limit line
END_MARGIN = 0.04  # x R: the groove is cut by a roller lengthened this far below its end u_min


class ViolationKind(StrEnum):
    """What a :class:`Violation` breaks: the first-kind limit line or the thread land."""

    UNDERCUT = "undercut"
    LAND = "land"


@dataclass(frozen=True, order=True)
class Violation:
    """A place on the worm where a flank breaks a validity limit (nearest the centre first).

    Attributes:
        distance: Axial distance ``|z1|`` from the worm centre, mm.
        reason: What is wrong there, for the user.
        kind: ``"undercut"`` (first-kind limit line) or ``"land"`` (thread too thin or cut
            through).
    """

    distance: float
    reason: str
    kind: ViolationKind


def signed_regularity(design: Design, u: Floats, phi1: Floats, flank: str) -> FloatArray:
    """Normalised regularity ``s`` in [-1, 1], positive on the regular side of the limit line."""
    env = design.envelope
    r_u, r_p = env.flank_derivatives(u, phi1, flank)
    n = env.flank_normals(u, phi1, flank)
    s = np.einsum("...i,...i", np.cross(r_u, r_p), n)
    s = s / (np.linalg.norm(r_u, axis=-1) * np.linalg.norm(r_p, axis=-1))
    # Orientation reference: a point high on the roller in the middle of the mesh is regular.
    ref = np.einsum(
        "...i,...i",
        np.cross(*env.flank_derivatives(design.u_max, 0.0, flank)),
        env.flank_normals(design.u_max, 0.0, flank),
    )
    return s * np.sign(ref)


def limit_line(
    design: Design, phi2: Floats, flank: str, n_u: int = 2001, u_from: float = 0.0
) -> FloatArray:
    """First-kind limit line: the highest ``u`` (mm) at which the flank is singular, per ``phi2``.

    Args:
        design: The drive.
        phi2: Wheel angles (rad), shape (m,).
        flank: ``"A"`` or ``"B"``.
        n_u: Samples on ``0 < u <= u_max`` used to bracket the sign change, refined linearly.
        u_from: Only a limit line above this ``u`` (mm) is wanted: the samples below it (but
            the one just below) are skipped, the others are the same, and so is the result.

    Returns:
        Array (m,) of ``u`` values; NaN where the flank is regular for all ``u_from < u <=
        u_max``.
    """
    phi2 = np.atleast_1d(np.asarray(phi2, dtype=float))
    u = np.linspace(1e-3, design.u_max, n_u)
    u = u[max(0, int(np.searchsorted(u, u_from)) - 1) :]
    s = signed_regularity(design, u[None, :], phi2[:, None] / design.i21, flank)
    out = np.full(phi2.shape, np.nan)
    for i, row in enumerate(s):
        bad = np.nonzero(row <= 0)[0]
        if bad.size == 0:
            continue
        k = bad.max()
        if k + 1 < u.size:  # linear refinement between the last singular and first regular sample
            out[i] = u[k] + (u[k + 1] - u[k]) * (-row[k]) / (row[k + 1] - row[k])
        else:
            out[i] = u[k]
    return out


def second_kind_line(design: Design, phi2: Floats) -> FloatArray:
    """Second-kind limit line ``Phi = 0, Phi_t = 0``: ``u = a i21 sin(phi2)`` (mm).

    From eq. (24) ``Phi_t`` vanishes on the contact line where ``sin(theta + phi2) = 0``;
    substituting the closed-form theta of eq. (19) leaves ``u = a i21 sin(phi2)``.
    """
    return design.a * design.i21 * np.sin(np.asarray(phi2, dtype=float))


def second_kind_in_zone(design: Design) -> bool:
    """Whether the second-kind limit line crosses the roller working length at an engaged angle."""
    zone = working_zone(design, n_phi2=241, n_u=21)
    rows = np.any(np.stack([zone.active[f].any(1) for f in FLANKS]), axis=0)
    u = second_kind_line(design, zone.phi2[rows])
    return bool(np.any((u >= design.u_min) & (u <= design.u_max)))


def _undercut_points(
    design: Design, zone: WorkingZone
) -> list[tuple[float, float, float, str, float]]:
    """Zone points (ignoring the worm length) where the flank is folded: (z, phi2, u, flank, s)."""
    bad: list[tuple[float, float, float, str, float]] = []
    for flank in FLANKS:
        reach = (
            np.hypot(zone.points[flank][..., 0], zone.points[flank][..., 1]) <= design.tip_radius
        )
        s = signed_regularity(design, zone.u[None, :], zone.phi2[:, None] / design.i21, flank)
        idx = np.argwhere(reach & (s <= 0))
        for i, j in idx:
            bad.append(
                (
                    float(zone.points[flank][i, j, 2]),
                    float(zone.phi2[i]),
                    float(zone.u[j]),
                    flank,
                    float(s[i, j]),
                )
            )
    return bad


def undercut_margin(design: Design, zone: WorkingZone | None = None) -> float:
    """Smallest distance along ``u`` (mm) from the active working zone down to the limit line.

    Positive: the whole working zone is regular. Where the flank has no limit line at a wheel
    angle, the distance to ``u = 0`` is used.
    """
    zone = zone or working_zone(design, n_phi2=241)
    margin = math.inf
    for flank in FLANKS:
        rows = zone.active[flank].any(1)
        if not rows.any():
            continue
        lim = limit_line(design, zone.phi2[rows], flank, n_u=801)
        lowest = np.array([zone.u[m].min() for m in zone.active[flank][rows]])
        margin = min(margin, float(np.min(lowest - np.nan_to_num(lim, nan=0.0))))
    return margin


def tip_curves(
    design: Design, n_phi2: int = 1441, n_u: int = 801
) -> dict[str, tuple[FloatArray, FloatArray]]:
    """Intersection of each flank with the tip cylinder, for the generating roller's sweep.

    Returns:
        Flank -> (psi, z): unwrapped angle about the worm axis (rad) and axial position (mm),
        NaN where the roller's flank does not reach the tip radius.
    """
    env = design.envelope
    reach = reach_angle(design)
    phi2 = np.linspace(-reach, reach, n_phi2)
    u = np.linspace(1e-3, design.u_max, n_u)
    out: dict[str, tuple[FloatArray, FloatArray]] = {}
    for flank in FLANKS:
        pts = env.flank_points(u[None, :], phi2[:, None] / env.i21, flank)
        rho = np.hypot(pts[..., 0], pts[..., 1])
        above = rho >= design.tip_radius
        k = np.argmax(above, axis=1)  # first sample at or beyond the tip radius
        rows = np.arange(phi2.size)
        ok = above[rows, k] & (k > 0)
        k = np.maximum(k, 1)
        r0, r1 = rho[rows, k - 1], rho[rows, k]
        t = (design.tip_radius - r0) / np.where(ok, r1 - r0, 1.0)
        ok &= u[k - 1] + t * (u[k] - u[k - 1]) >= design.u_min
        p = pts[rows, k - 1] + t[:, None] * (pts[rows, k] - pts[rows, k - 1])
        # unwrapped angle: phi1 + angle in the fixed frame (y_n = u > 0 keeps it continuous)
        phi1 = phi2 / env.i21
        xn = p[:, 0] * np.cos(phi1) + p[:, 1] * np.sin(phi1)
        yn = -p[:, 0] * np.sin(phi1) + p[:, 1] * np.cos(phi1)
        psi = np.where(ok, phi1 + np.arctan2(yn, xn), np.nan)
        z = np.where(ok, p[:, 2], np.nan)
        out[flank] = (psi, z)
    return out


def tip_land_profile(design: Design) -> tuple[FloatArray, FloatArray]:
    """Axial thread land at the tip between neighbouring groove passes.

    It does not depend on the worm length, so the length rule and the summary share one
    evaluation per design (cached; the arrays are read-only).

    Returns:
        (z_mid, land): position of the land's middle along the worm axis and its width, mm.
        Negative land means neighbouring grooves overlap (no thread left).
    """
    return _tip_land_profile(design.with_length(0.0))


@functools.lru_cache(maxsize=16)
def _tip_land_profile(design: Design) -> tuple[FloatArray, FloatArray]:
    curves = tip_curves(design)
    spans: list[tuple[FloatArray, FloatArray]] = []
    for flank in FLANKS:
        psi, z = curves[flank]
        ok = ~np.isnan(psi)
        spans.append((psi[ok], z[ok]))
    lo_psi = max(s[0].min() for s in spans if s[0].size) if all(s[0].size for s in spans) else 0
    hi_psi = min(s[0].max() for s in spans) if all(s[0].size for s in spans) else 0
    period = 2 * math.pi / design.z1
    if hi_psi - lo_psi <= period:
        return np.array([]), np.array([])
    grid = np.linspace(lo_psi, hi_psi - period, 2000)

    def groove(at: FloatArray) -> tuple[FloatArray, FloatArray]:
        za = np.interp(at, *spans[0])
        zb = np.interp(at, *spans[1])
        return np.minimum(za, zb), np.maximum(za, zb)

    lo1, hi1 = groove(grid)
    lo2, hi2 = groove(grid + period)
    land = np.maximum(lo2 - hi1, lo1 - hi2)
    z_mid = np.where(lo2 - hi1 >= lo1 - hi2, (lo2 + hi1) / 2, (lo1 + hi2) / 2)
    if design.layout == Layout.SPLIT:
        land = land - design.params.flank_relief
    z_mid.flags.writeable = land.flags.writeable = False
    return z_mid, land


def min_tip_land(design: Design) -> float:
    """Smallest thread land at the tip inside the worm length, mm (inf if no full turn fits)."""
    z_mid, land = tip_land_profile(design)
    inside = np.abs(z_mid) <= design.worm_length / 2
    return float(land[inside].min()) if inside.any() else math.inf


def violations(design: Design) -> tuple[list[Violation], WorkingZone]:
    """Every limit violation along the worm, ignoring its length, nearest the centre first.

    Returns:
        (found, zone): ``found`` lists the :class:`Violation` found, nearest the centre
        first; ``zone`` is the working zone sampled for it.
    """
    zone = working_zone(design, n_phi2=481, n_u=81)
    found = []
    for z, phi2, u, flank, _ in _undercut_points(design, zone):
        found.append(
            Violation(
                abs(z),
                f"flank {flank} is undercut at z1 = {z:.2f} mm "
                f"(phi2 = {math.degrees(phi2):.1f} deg, u = {u:.2f} mm lies "
                f"below the first-kind limit line)",
                ViolationKind.UNDERCUT,
            )
        )
    found += _roller_end_undercut(design)
    found += _thread_cut_through(design, zone)
    z_mid, land = tip_land_profile(design)
    thin = land < design.min_thread_land
    for z, w in zip(z_mid[thin], land[thin], strict=True):
        found.append(
            Violation(
                abs(float(z)),
                f"the thread at the tip is {w:.3f} mm wide at "
                f"z1 = {z:.2f} mm, below min_thread_land "
                f"{design.min_thread_land:.3f} mm (pointed thread)",
                ViolationKind.LAND,
            )
        )
    found.sort()
    return found, zone


def _roller_end_undercut(design: Design, n_phi2: int = 241) -> list[Violation]:
    """Places where the roller body below the working zone passes a first-kind limit line.

    Below the limit line a flank folds back: the true groove there is wider than the envelope
    (undercut) and the groove is built only down to ``limit + FOLD_MARGIN R``. Where that
    floor is above ``u_min`` while the roller's end lies inside the blank (radius below the
    tip), the roller end would hit the worm, so the worm must end before that point.

    Returns:
        A :class:`Violation` (kind ``"undercut"``) per wheel angle where it happens, at the
        smallest axial distance of such a roller point inside the tip cylinder.
    """
    reach = reach_angle(design)
    phi2 = np.linspace(-reach, reach, n_phi2)
    env, R = design.envelope, design.R
    ring = np.linspace(0.0, 2 * math.pi, 73)[:-1]
    found = []
    for flank in FLANKS:
        floor = limit_line(design, phi2, flank, n_u=801) + FOLD_MARGIN * R
        for p2, top in zip(phi2, floor, strict=True):
            if not top > design.u_min:
                continue
            u = np.linspace(design.u_min, min(top, design.u_max), 6)[:, None]
            local = np.stack(np.broadcast_arrays(R * np.cos(ring), R * np.sin(ring), u), -1)
            pts = env.to_worm(local, p2 / env.i21, p2)
            inside = np.hypot(pts[..., 0], pts[..., 1]) < design.tip_radius
            if inside.any():
                z = float(np.abs(pts[..., 2][inside]).min())
                found.append(
                    Violation(
                        z,
                        f"flank {flank} is undercut up to u = {top:.2f} mm at "
                        f"phi2 = {math.degrees(p2):.1f} deg, above the roller "
                        f"end u_min = {design.u_min:.2f} mm, where the roller "
                        f"end is inside the blank at z1 = {z:.2f} mm (it would "
                        f"hit the worm)",
                        ViolationKind.UNDERCUT,
                    )
                )
    return found


def _smallest(d: FloatArray) -> FloatArray:
    """Per row of ``d`` (n, m), samples of a smooth function at evenly spaced instants (inf
    where it is not defined): its least value, the parabola through the least sample and its
    two neighbours where both are defined (exact for a quadratic), else the least sample."""
    k = np.argmin(d, axis=1)
    rows = np.arange(len(d))
    d0 = d[rows, k]
    lo, hi = np.maximum(k - 1, 0), np.minimum(k + 1, d.shape[1] - 1)
    dm, dp = d[rows, lo], d[rows, hi]
    with np.errstate(invalid="ignore", divide="ignore"):  # inf - inf where undefined
        curv = dp - 2 * d0 + dm
        ok = (k > 0) & (k < d.shape[1] - 1) & np.isfinite(dm) & np.isfinite(dp) & (curv > 0)
        vertex = d0 - (dp - dm) ** 2 / (8 * curv)
    return np.where(ok, np.minimum(d0, vertex), d0)


CUT_ROWS_BELOW = 4  # flank rows sampled between the lengthened roller's end and u_min
CUT_STRIDE = 4  # the coarse pass of the cut-through test takes every 4th point each way
# x R: the wall the cut-through test keeps between neighbouring grooves below the tip. The
# test samples roller positions and flank points, and where two grooves graze it finds their
# meeting late: on the random run's three-start worm (a = 179.89, Z2 = 21, R = 16.016) a test
# 4 x denser each way found it 0.9 mm nearer the middle. With this wall that worm ends 0.7 mm
# inside that point, and the seven such designs of the run are sewn from their faces
CUT_WALL = 0.002


def _thread_cut_through(design: Design, zone: WorkingZone, n_phi2: int = 721) -> list[Violation]:
    """Flank points inside the blank that the roller of another pass reaches.

    Every roller position the wheel passes through (``|phi2| <= reach``, ``n_phi2`` of them,
    each worm start) is tried against the flank points inside the tip cylinder, except the
    generating roller's own pass within half a roller pitch of the point's wheel angle (the
    envelope touches it there). The roller is taken as cut by the CAD groove, lengthened by
    ``END_MARGIN R`` below ``u_min``, and so is the flank: its points run from that end to
    ``u_max`` at the zone's wheel angles. The split layout's relief thins the thread further.

    A coarse pass takes every ``CUT_STRIDE``-th point each way and finds the cut nearest the
    worm's middle at ``|z| = z_c``; every point of the grid with ``z_c - band <= |z| <= z_c`` is
    then tested, the band widened until the cut nearest the middle lies inside it. ``band``
    starts at twice the axial travel of the roller over one coarse row. The coarse pass
    alone, as until the 1,000-design run, found the cut 0.5-0.8 mm too far out on two- and
    three-start worms with large rollers (a = 65.43, Z1 = 2, Z2 = 34, R = 4.899: at 12.894
    mm, the whole grid at 12.117 mm), so their default worm ended where the neighbouring
    grooves cross and could not be sewn.

    Returns:
        A :class:`Violation` (kind ``"land"``) per cut point.
    """
    env, R = design.envelope, design.R
    reach = reach_angle(design)
    phi2 = np.linspace(-reach, reach, n_phi2)
    origin = env.to_worm(np.zeros((n_phi2, 3)), phi2 / env.i21, phi2)
    axis = env.vector_to_worm(np.broadcast_to([0.0, 0.0, 1.0], (n_phi2, 3)), phi2 / env.i21, phi2)
    u_lo = design.u_min - END_MARGIN * R
    relief = design.params.flank_relief if design.layout == Layout.SPLIT else 0.0
    wall = relief + CUT_WALL * R
    own = np.pi / design.z2
    spacing = (zone.u[-1] - zone.u[0]) / max(1, len(zone.u) - 1)
    below = u_lo + (design.u_min - u_lo) * np.arange(CUT_ROWS_BELOW) / CUT_ROWS_BELOW
    u = np.concatenate([below, zone.u]) if design.u_min - u_lo > 0.1 * spacing else zone.u
    pp, uu = np.meshgrid(zone.phi2, u, indexing="ij")

    def gaps(pts: FloatArray, at_phi2: FloatArray) -> FloatArray:
        """Distance (mm) of each point (n, 3) from the nearest other roller, less R."""
        gap = np.full(len(pts), np.inf)
        for k in range(design.z1):
            q = turned_about_axis(pts, -2 * np.pi * k / design.z1)  # into start k's frame
            for lo in range(0, len(q), 256):
                r = q[lo : lo + 256, None, :] - origin[None]
                t = np.einsum("npi,pi->np", r, axis)
                radial = np.linalg.norm(r - t[..., None] * axis[None], axis=-1)
                reach_it = (t >= u_lo) & (t <= design.u_max)
                if k == 0:
                    reach_it &= np.abs(phi2[None, :] - at_phi2[lo : lo + 256, None]) > own
                part = _smallest(np.where(reach_it, radial - R, np.inf))
                gap[lo : lo + 256] = np.minimum(gap[lo : lo + 256], part)
        return gap

    def cuts(flank: str, pts: FloatArray, at: NDArray[np.intp]) -> list[Violation]:
        """The violations among the flank's grid points ``at`` (k, 2): (phi2, u) indices."""
        pts, at_phi2, at_u = pts[at[:, 0], at[:, 1]], zone.phi2[at[:, 0]], u[at[:, 1]]
        gap = gaps(pts, at_phi2) if len(pts) else np.zeros(0)
        where = "at z1 = {:.2f} mm (phi2 = {:.1f} deg, u = {:.2f} mm)"
        return [
            Violation(
                abs(float(p[2])),
                f"the roller of the neighbouring pass cuts flank {flank} "
                f"{where.format(p[2], math.degrees(p2), h)} by {relief - g:.3f} mm: "
                "the thread is cut through below the tip"
                if g < relief
                else f"the roller of the neighbouring pass comes within {g - relief:.4f} mm "
                f"of flank {flank} {where.format(p[2], math.degrees(p2), h)}: the thread "
                f"is all but cut through below the tip (it keeps {wall - relief:.4f} mm, "
                f"{CUT_WALL:g} R)",
                ViolationKind.LAND,
            )
            for p, p2, h, g in zip(pts, at_phi2, at_u, gap, strict=True)
            if g < wall
        ]

    step = CUT_STRIDE * float(np.diff(zone.phi2).max(initial=0.0))
    band = 2 * design.a * step  # the roller's axis moves a dphi2 cos phi2 along the worm
    found = []
    for flank in FLANKS:
        pts = env.flank_points(uu, pp / env.i21, flank)
        inside = np.hypot(pts[..., 0], pts[..., 1]) <= design.tip_radius
        coarse = np.zeros(inside.shape, bool)
        coarse[::CUT_STRIDE, ::CUT_STRIDE] = True
        listed = cuts(flank, pts, np.argwhere(coarse & inside))
        if not listed:
            continue
        z_c = min(v.distance for v in listed)
        width = band
        z = np.abs(pts[..., 2])
        while True:
            more = cuts(flank, pts, np.argwhere(inside & ~coarse & (z >= z_c - width) & (z <= z_c)))
            nearest = min((v.distance for v in more), default=z_c)
            if nearest > z_c - width + 0.25 * band or width >= z_c:
                break
            width *= 2
        found += listed + more
    return found


def _culprit(design: Design, kind: str) -> str:
    p = design.params
    if kind == ViolationKind.LAND:
        return "roller_radius"
    for key in ("roller_u_min", "worm_root_radius", "worm_reference_radius"):
        if key in p.explicit_keys:
            return key
    return "throat_coefficient"


def longest_valid_length(
    design: Design, found: tuple[list[Violation], WorkingZone] | None = None
) -> float:
    """Worm length rule: longest symmetric worm with a regular zone and a thread land, mm.

    Args:
        design: The drive (its worm length is ignored).
        found: Result of :func:`violations`, when already computed.

    Raises:
        DesignError: Even a worm one axial pitch long would be undercut or pointed.
    """
    listed, zone = found or violations(design)
    z_reach = max(
        float(
            np.abs(
                zone.points[f][..., 2][
                    np.hypot(zone.points[f][..., 0], zone.points[f][..., 1]) <= design.tip_radius
                ]
            ).max()
        )
        for f in FLANKS
    )
    half = z_reach
    if listed:
        half = min(half, listed[0].distance - _LENGTH_MARGIN)
    if 2 * half < design.axial_pitch:
        name = _culprit(design, listed[0].kind)
        raise DesignError(
            f"{name} {describe_value(design, name)} gives no usable worm: {listed[0].reason}", name
        )
    return 2 * half


def check_working_zone(
    design: Design, found: tuple[list[Violation], WorkingZone] | None = None
) -> None:
    """Refuse a worm whose length reaches an undercut or pointed-thread zone.

    Args:
        design: The drive.
        found: Result of :func:`violations`, when already computed.

    Raises:
        DesignError: Naming ``worm_length`` (or the geometric culprit) with the reason.
    """
    listed, _ = found or violations(design)
    inside = [f for f in listed if f.distance <= design.worm_length / 2]
    if inside:
        first = inside[0]
        if "worm_length" in design.params.explicit_keys:
            longest = 2 * (first.distance - _LENGTH_MARGIN)
            raise DesignError(
                f"worm_length {design.worm_length:g} mm is too long: "
                f"{first.reason}; the longest valid worm is {longest:.1f} mm",
                "worm_length",
            )
        name = _culprit(design, first.kind)
        raise DesignError(f"{name} {describe_value(design, name)}: {first.reason}", name)
