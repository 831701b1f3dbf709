"""The probe plan: where a coordinate measuring machine touches each flank of the worm.

For every flank of every start and section (:func:`.flanks.nominal_flanks`) the candidates are
the flank's samples (:func:`.edges.sample_flank`) that lie in the working zone (the roller
body ``u_min .. u_max``, wheel angles within reach, on the worm), at least ``margin`` from every
edge of the flank (tip, groove bottom, section ends), and where a probe ball of ``probe_radius``
resting on the point along its normal clears every other flank sample (the opposite flank of
the groove, the neighbouring thread). From them ``points`` are laid in rows of constant ``u``
(:func:`grid_points`): as many rows as the spacing ``sqrt(area / points)`` gives the zone's
width, at least ``degree + 1`` of them, each row's points evenly along its arc length. So the
plan covers the zone evenly, its largest gap (:attr:`ProbePlan.coverage_mm`: every candidate
lies within it of a plan point) shrinking like ``1 / sqrt(points)``, and every term of a
flank's deviation map (:class:`~rollerworm.geometry.flank_maps.FlankMap`) is pinned down; the
conditioning of each map's fit at the plan's points is reported (:attr:`ProbePlan.condition`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from ..geometry.arrays import FloatArray
from ..geometry.design import Design
from ..geometry.errors import ArgumentError
from ..geometry.flank_maps import DEFAULT_DEGREE, FlankKey, FlankMap
from .defaults import DEFAULT_MARGIN_MM, DEFAULT_POINTS, DEFAULT_PROBE_RADIUS_MM, PLAN_RANGES
from .edges import FlankSamples, sample_flank
from .flanks import NominalFlank, key_text, nominal_flanks


@dataclass(frozen=True)
class ProbePlan:
    """The points a CMM should touch, one row each.

    Attributes:
        key: (n,) ``(section, flank, start)`` of each point.
        u, q: (n,) flank parameters, mm and rad.
        points: (n, 3) nominal positions, physical worm frame, mm.
        directions: (n, 3) unit normals out of the material (the probe approaches against it).
        edge_mm: (n,) distance to the flank's nearest edge, mm.
        margin_mm: The edge clearance asked for, mm.
        probe_radius_mm: The probe ball's radius the plan was cleared for, mm.
        coverage_mm: Key -> the largest distance from a candidate to the nearest plan point, mm.
        condition: Key -> condition number of the deviation map's fit at the plan's points.
    """

    key: tuple[FlankKey, ...]
    u: FloatArray
    q: FloatArray
    points: FloatArray
    directions: FloatArray
    edge_mm: FloatArray
    margin_mm: float
    probe_radius_mm: float
    coverage_mm: dict[FlankKey, float]
    condition: dict[FlankKey, float]

    def __len__(self) -> int:
        return len(self.key)

    @property
    def ids(self) -> list[str]:
        """Point ids: ``A0-001`` (flank, start, number), ``SB-B0-001`` on split section B."""
        out, count = [], dict[FlankKey, int]()
        for k in self.key:
            count[k] = count.get(k, 0) + 1
            prefix = "SB-" if k[0] == 1 else ""
            out.append(f"{prefix}{k[1]}{k[2]}-{count[k]:03d}")
        return out


def grid_points(
    u: FloatArray, q: FloatArray, pts: FloatArray, n: int, min_rows: int
) -> NDArray[np.intp]:
    """Indices of about ``n`` of the candidates in rows of constant ``u``, evenly spaced in mm.

    The rows' number follows from the spacing ``h = sqrt(area / n)`` that ``n`` points give
    the region (at least ``min_rows``, so that a map's ``u^2`` term is pinned down); the
    rows sit evenly from the lowest to the highest candidate ``u`` whose row is at least half
    as long as the longest, and each row's points evenly along its arc length (a gap in a row
    adds none), their count in proportion to the row's length.
    """
    arc = {}
    for level in np.unique(u):
        row = np.nonzero(u == level)[0]
        row = row[np.argsort(q[row])]
        steps = np.linalg.norm(np.diff(pts[row], axis=0), axis=1)
        if len(steps):  # a row cut by a gap: the gap adds no length
            steps = np.where(steps > 3 * np.median(steps), 0.0, steps)
        arc[level] = (row, np.concatenate([[0.0], np.cumsum(steps)]))
    longest = max(a[-1] for _, a in arc.values())
    # rows as long as half the longest: a row clipped to a few pieces would bunch its points
    levels = np.array([level for level, (_, a) in arc.items() if a[-1] >= 0.5 * longest])
    width = float(levels[-1] - levels[0])
    area = width * float(np.mean([a[-1] for _, a in arc.values()]))
    h = np.sqrt(max(area, 1e-9) / n)
    rows = max(min_rows, int(round(width / h)) + 1)
    chosen = levels[np.unique(np.rint(np.linspace(0, len(levels) - 1, rows)).astype(int))]
    lengths = np.array([arc[level][1][-1] for level in chosen])
    counts = np.maximum(1, np.round(n * lengths / lengths.sum())).astype(int)
    counts[-1] += n - counts.sum()  # exactly n points
    out = []
    for level, count in zip(chosen, counts, strict=True):
        row, s = arc[level]
        count = max(1, min(int(count), len(row)))
        targets = (np.arange(count) + 0.5) * s[-1] / count
        out.append(row[np.unique(np.searchsorted(s, targets).clip(0, len(row) - 1))])
    return np.concatenate(out)


def _candidates(
    flank: NominalFlank, samples: FlankSamples, others: cKDTree, margin: float, probe: float
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """``(u, q, points, edge distance)`` of the flank's samples a probe may touch."""
    u, q, pts = samples.u, samples.q, samples.points
    ok = samples.exists & flank.in_zone(pts, u, q)
    u, q, pts = u[ok], q[ok], pts[ok]
    edge = samples.edge_distance(pts)
    keep = edge >= margin
    if probe > 0 and keep.any():
        centre = pts[keep] + probe * flank.directions(u[keep], q[keep])
        clear, _ = others.query(centre)
        keep[np.nonzero(keep)[0]] = clear >= probe * (1 - 1e-3)
    return u[keep], q[keep], pts[keep], edge[keep]


def probe_plan(
    design: Design,
    points: int = DEFAULT_POINTS,
    margin: float = DEFAULT_MARGIN_MM,
    probe_radius: float = DEFAULT_PROBE_RADIUS_MM,
) -> ProbePlan:
    """The probe plan of ``design``'s worm (see the module docstring).

    Args:
        design: The drive.
        points: Points per flank of each start and section.
        margin: Least distance of a point from the flank's edges, mm.
        probe_radius: Radius of the probe ball that must reach each point, mm.

    Raises:
        ArgumentError: An argument out of :data:`PLAN_RANGES`, or a margin or probe so large
            that a flank keeps fewer candidates than ``points``.
    """
    points = int(PLAN_RANGES["points"].check(points, "points"))
    margin = PLAN_RANGES["margin"].check(margin, "margin")
    probe_radius = PLAN_RANGES["probe_radius"].check(probe_radius, "probe_radius")
    flanks = nominal_flanks(design)
    samples = [sample_flank(f) for f in flanks]
    every = np.concatenate([s.points[s.exists] for s in samples])
    others = cKDTree(every)
    rows: list[tuple[FlankKey, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]] = []
    coverage, condition = {}, {}
    for flank, smp in zip(flanks, samples, strict=True):
        u, q, pts, edge = _candidates(flank, smp, others, margin, probe_radius)
        if len(u) < points:
            raise ArgumentError(
                "margin",
                margin,
                f"leaves {len(u)} places to probe on {key_text(flank.key, len(design.sections()))}"
                f" with a {probe_radius:g} mm probe, fewer than points = {points}",
                "mm",
                f"{margin:g}",
            )
        pick = grid_points(u, q, pts, points, DEFAULT_DEGREE + 1)
        gap, _ = cKDTree(pts[pick]).query(pts)
        coverage[flank.key] = float(gap.max())
        u, q = u[pick], q[pick]
        # the map's box is the probed region's, as inspection fits it (:func:`.inspect.fit_maps`)
        box = FlankMap((u.min(), u.max()), (q.min(), q.max()), DEFAULT_DEGREE, ())
        condition[flank.key] = box.condition(u, q)
        rows.append((flank.key, u, q, pts[pick], flank.directions(u, q), edge[pick]))
    u_all, q_all, p_all, d_all, e_all = (np.concatenate([r[k] for r in rows]) for k in range(1, 6))
    return ProbePlan(
        tuple(key for key, u, *_ in rows for _ in u),
        u_all,
        q_all,
        p_all,
        d_all,
        e_all,
        margin,
        probe_radius,
        coverage,
        condition,
    )
