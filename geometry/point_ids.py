"""Ids of points equal within a tolerance: the nodes of a graph whose curves meet at ends that
agree only to round-off.

A rounding to a grid is not such a test: two values a few ulp apart fall on two sides of a
rounding step whenever they straddle one (-7.8539815 and -7.8539815 - 4e-15 rounded to 6
decimals are -7.853981 and -7.853982; a 15.707963 mm worm's chamfer lost its trim curves so).
Here a point takes the id of any earlier point within ``tol`` in every coordinate (the grid
cell of ``tol`` and its neighbours are searched), so the answer does not depend on where the
values lie.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from .arrays import FloatArray


class PointIds:
    """Hands out ids: equal for points within ``tol`` of each other in every coordinate.

    Points closer than ``tol`` to two earlier points that are farther apart take the first's
    id; callers use a ``tol`` far below the spacing of distinct points.
    """

    def __init__(self, tol: float) -> None:
        """Args:
        tol: Largest coordinate difference of points that are one, in their units."""
        if not tol > 0:
            raise ValueError(f"tol {tol!r} must be positive")
        self.tol = tol
        self._cells: dict[tuple[int, ...], list[tuple[FloatArray, int]]] = {}
        self.count = 0

    def id(self, point: FloatArray) -> int:
        """The id of ``point`` (a new one when no earlier point lies within ``tol``)."""
        p = np.asarray(point, float)
        cell = tuple(int(math.floor(c / self.tol)) for c in p)
        for offset in itertools.product((-1, 0, 1), repeat=len(cell)):
            for other, k in self._cells.get(tuple(a + b for a, b in zip(cell, offset)), ()):
                if float(np.max(np.abs(other - p))) <= self.tol:
                    return k
        self._cells.setdefault(cell, []).append((p, self.count))
        self.count += 1
        return self.count - 1
