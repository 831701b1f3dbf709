"""The mesh array functions of ``geometry/triangles.py`` against numpy's own and a brute force."""

import numpy as np
import pytest

from rollerworm.geometry.triangles import (
    drop_cancelling_pairs,
    float32_triangles,
    float32_welded,
    open_edge_count,
    unique_rows,
    welded,
)


@pytest.mark.parametrize("dtype", [np.float64, np.float32, np.int64])
def test_unique_rows_equals_numpys_unique_along_axis_0(dtype):
    rows = np.random.default_rng(3).integers(-4, 5, (20000, 3)).astype(dtype)
    if dtype != np.int64:
        rows[7] = [-0.0, 1, 2]  # -0.0 and 0.0 are one value, as in numpy
        rows[8] = [0.0, 1, 2]
    unique, inverse, first = unique_rows(rows)
    expect, expect_first, expect_inverse = np.unique(
        rows, axis=0, return_index=True, return_inverse=True
    )
    assert np.array_equal(unique, expect)
    assert np.array_equal(inverse, expect_inverse.reshape(-1))
    assert np.array_equal(first, expect_first)
    assert len(unique_rows(rows[:0])[0]) == 0


def _cube():
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    t = np.array([tri for a, b, c, d in quads for tri in ((a, b, c), (a, c, d))])
    return v, t


def test_float32_welded_gives_the_triangles_a_reader_welds_from_the_corners():
    v, t = _cube()
    v = np.concatenate([v, v[:1] + 1e-9])  # a vertex that float32 rounds onto vertex 0
    t = np.concatenate([t, [[8, 1, 2]]])
    corners = float32_triangles(v, t)
    expect_v, expect_t = welded(corners)
    got_v, got_t = float32_welded(v, t)
    assert np.array_equal(got_v[got_t], expect_v[expect_t])  # the same corners, same topology
    assert len(got_v) == 9  # the near-coincident vertex stays apart, as in the file
    assert open_edge_count(got_t) == open_edge_count(expect_t) > 0


def test_open_edges_of_a_closed_mesh_and_of_one_with_a_hole_and_a_flipped_face():
    v, t = _cube()
    assert open_edge_count(t) == 0
    assert open_edge_count(t[1:]) == 3  # a missing triangle: its three edges lose their twins
    flipped = t.copy()
    flipped[0] = flipped[0, ::-1]
    # three directed edges now twice (3) and six edges without a reverse twin (6)
    assert open_edge_count(flipped) == 9
    assert open_edge_count(t[:0]) == 0


def test_cancelling_pairs_go_and_nothing_else():
    v, t = _cube()
    pocket = np.array([[0, 5, 6], [0, 6, 5]])  # the same ear twice, opposite windings
    kept = drop_cancelling_pairs(np.concatenate([t, pocket]))
    assert np.array_equal(kept, np.concatenate([t, pocket])[: len(t)])
