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

import functools
import itertools

import numpy as np
import numpy.typing as npt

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
        self._cells: dict[tuple[int, ...], list[tuple[list[float], int]]] = {}
        self.count = 0

    def id(self, point: FloatArray) -> int:
        """The id of ``point`` (a new one when no earlier point lies within ``tol``)."""
        return self.ids(np.asarray(point, float)[None])[0]

    def ids(self, points: FloatArray) -> list[int]:
        """The ids of the rows of ``points`` (n, d), as n calls of :meth:`id` in row order give
        them, with the grid cells found in one numpy step."""
        p = np.asarray(points, float)
        if not np.isfinite(p).all():
            raise ValueError("a point with a coordinate that is not finite has no id")
        cells = np.floor(p / self.tol).astype(np.int64)
        near = (cells[:, None, :] + _offsets(p.shape[1])).tolist()  # (n, 3**d, d)
        return [self._id(*row) for row in zip(p.tolist(), cells.tolist(), near)]

    def _id(self, point: list[float], cell: list[int], near: list[list[int]]) -> int:
        """The id of ``point`` in the grid cell ``cell``, ``near`` the cells searched."""
        for other_cell in near:
            for other, k in self._cells.get(tuple(other_cell), ()):
                if max(abs(a - b) for a, b in zip(other, point)) <= self.tol:
                    return k
        self._cells.setdefault(tuple(cell), []).append((point, self.count))
        self.count += 1
        return self.count - 1


@functools.cache
def _offsets(dimension: int) -> npt.NDArray[np.int64]:
    """The offsets (3**dimension, dimension) of a grid cell's neighbours and itself, in the
    order they are searched."""
    offsets = np.array(list(itertools.product((-1, 0, 1), repeat=dimension)), np.int64)
    offsets.setflags(write=False)
    return offsets
