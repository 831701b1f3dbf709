"""Rollers followed across a parameter study: which per-pair means belong to one roller.

The pair labels of a study (entry, pair k, exit) count the rollers in mesh, so one label can
name rollers a pitch apart at neighbouring swept values; a track follows one physical roller
by its wheel angle instead. Used by the sweep's figure (:mod:`rollerworm.figures.meshing`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import pairwise

import numpy as np

from .envelope import FLANKS
from .study import PairMean, StudyResult


@dataclass(frozen=True)
class RollerTrack:
    """One roller position followed across the swept values on one flank.

    Attributes:
        flank: ``"A"`` or ``"B"``.
        values: Swept values, ascending.
        pairs: The :class:`~rollerworm.geometry.study.PairMean` at each value.
    """

    flank: str
    values: tuple
    pairs: tuple[PairMean, ...]

    @property
    def phi2(self) -> float:
        """Mean wheel angle of the roller over the track, rad."""
        return float(np.mean([pm.phi2 for pm in self.pairs]))


def tracking_band(result: StudyResult) -> float:
    """Largest wheel-angle change (rad) still read as the same roller between two values: half
    the smallest gap between two rollers in mesh at any value (10 deg if no value has two)."""
    diffs = [np.diff(np.unique([pm.phi2 for pm in p.pairs])) for p in result.points]
    gaps = np.concatenate([g for g in diffs if len(g)] or [np.array([math.radians(20)])])
    return float(gaps.min()) / 2


def roller_tracks(result: StudyResult, band: float | None = None) -> list[RollerTrack]:
    """Group each flank's per-pair means by physical roller position (wheel angle phi2).

    The pair labels (entry, pair k, exit) count the rollers in mesh, so the same label can name
    rollers a pitch apart at neighbouring values; a track instead follows one roller: between
    neighbouring feasible values a pair continues the track whose last wheel angle is nearest,
    if within ``band``. An infeasible value ends every track.

    Args:
        result: A parameter study.
        band: Largest wheel-angle change between neighbouring values, rad; default
            :func:`tracking_band`.

    Returns:
        Tracks sorted by flank, then wheel angle; a roller seen at a single value is a track of
        one point.
    """
    band = tracking_band(result) if band is None else band
    points = sorted(result.points, key=lambda p: p.value)
    tracks = []
    for flank in FLANKS:
        ended: list[list[tuple[float, PairMean]]] = []  # each a list of (value, PairMean)
        running: list[list[tuple[float, PairMean]]] = []
        for point in points:
            now = [pm for pm in point.pairs if pm.flank == flank]
            # nearest first: each pair continues at most one track, each track takes one pair
            links = sorted(
                (abs(pm.phi2 - track[-1][1].phi2), i, j)
                for i, pm in enumerate(now)
                for j, track in enumerate(running)
            )
            paired: dict[int, int] = {}
            continued: dict[int, int] = {}
            for gap, i, j in links:
                if gap <= band and i not in paired and j not in continued:
                    paired[i], continued[j] = j, i
            ended += [track for j, track in enumerate(running) if j not in continued]
            running = [
                running[paired[i]] + [(point.value, pm)] if i in paired else [(point.value, pm)]
                for i, pm in enumerate(now)
            ]
        tracks += [
            RollerTrack(flank, tuple(v for v, _ in t), tuple(pm for _, pm in t))
            for t in ended + running
        ]
    return sorted(tracks, key=lambda t: (t.flank, t.phi2))


def track_positions(tracks: list[RollerTrack], band: float) -> list[int]:
    """Index of each track's roller position, ascending in wheel angle; tracks of either flank
    within ``band`` of each other share it."""
    order = sorted(range(len(tracks)), key=lambda k: tracks[k].phi2)
    position, count, last = [0] * len(tracks), -1, -math.inf
    for k in order:
        if tracks[k].phi2 - last > band:
            count += 1
        position[k], last = count, tracks[k].phi2
    return position


def pair_count_changes(result: StudyResult) -> list[tuple[float, int, int]]:
    """``(x, before, after)`` midway between neighbouring feasible values whose number of
    rollers in mesh differs."""
    ok = sorted((p for p in result.points if p.feasible), key=lambda p: p.value)
    return [
        ((a.value + b.value) / 2, a.n_pairs, b.n_pairs)
        for a, b in pairwise(ok)
        if a.n_pairs != b.n_pairs
    ]
