"""Tolerant point ids (``geometry/point_ids.py``) and the crossing test of the blank faces'
arrangement (``cad/arrangement.py``), on cases with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from rollerworm.cad import arrangement as ar
from rollerworm.geometry.point_ids import PointIds


def test_values_a_rounding_step_apart_are_one_point():
    # the 15.707963 mm worm's half length and its trim curve's end, 4e-15 apart, fell on two
    # sides of a 6-decimal rounding step (-7.853981 and -7.853982)
    w, w_run = -7.8539815, -7.8539815 - 4.4e-15
    assert round(w, 6) != round(w_run, 6)  # the rounding that split them
    ids = PointIds(1e-6)
    assert ids.id(np.array([4.37, w])) == ids.id(np.array([4.37, w_run]))


def test_points_farther_apart_than_the_tolerance_are_two():
    ids = PointIds(1e-6)
    a = ids.id(np.array([0.0, 0.0, 0.0]))
    assert ids.id(np.array([0.0, 0.0, 1e-6])) == a  # within tol in every coordinate
    assert ids.id(np.array([0.0, 0.0, 3e-6])) != a
    assert ids.id(np.array([-9e-7, 9e-7, 0.0])) == a  # across a cell boundary
    assert ids.count == 2


def test_a_batch_of_points_gets_the_ids_of_one_call_a_point():
    ids = PointIds(1e-6)
    points = [[0.0, 0.0, 0.0], [0.0, 0.0, 1e-6], [0.0, 0.0, 3e-6], [-9e-7, 9e-7, 0.0]]
    assert ids.ids(np.array(points)) == [0, 0, 1, 0]
    assert ids.id(np.array([0.0, 0.0, 2.5e-6])) == 1
    with pytest.raises(ValueError, match="not finite"):
        ids.ids(np.array([[0.0, np.nan, 0.0]]))


def test_a_tolerance_must_be_positive():
    with pytest.raises(ValueError, match="tol 0"):
        PointIds(0.0)


def _run(points):
    return ar.Curve(ar.CurveKind.RUN, np.asarray(points, float))


def test_crossing_polylines_are_found_and_curves_meeting_at_a_node_are_not():
    x = [_run([[0, 0], [1, 1], [2, 2]]), _run([[0, 2], [1, 1.5], [2, 0]])]
    found = ar._crossing(x, np.ones(2))
    assert found is not None and found[:2] == (0, 1)
    # the crossing lies on the second segment of the first polyline: (1.5, 1.5) is its middle
    assert found[2] == pytest.approx([1.5, 1.5])
    # meeting at a shared end (a node), within round-off, is no crossing
    v = [_run([[0, 0], [1, 1]]), _run([[1 + 1e-15, 1 - 1e-15], [2, 0]])]
    assert ar._crossing(v, np.ones(2)) is None
    # nor are polylines that pass each other
    assert ar._crossing([_run([[0, 0], [2, 0]]), _run([[0, 1], [2, 1e-3]])], np.ones(2)) is None


def _arc(radius, a, b):
    t = np.linspace(a, b, max(3, int(np.ceil((b - a) / 0.05))))
    pts = np.stack([radius * np.cos(t), radius * np.sin(t)], -1)
    return ar.Curve(ar.CurveKind.ARC, pts, arc=(radius, a, b))


def test_a_trim_curve_nearly_tangent_to_the_circle_is_walked_by_the_exact_tangent():
    # a trim curve across the disc r = 40 from angle 0 to 0.1, at most 2.5 um inside the circle:
    # inside the true circle, but outside the chords of the arcs' polylines (0.05 rad steps,
    # 12.5 um sagitta); ordered by those chords at its ends, the walk misordered the curves
    s = np.linspace(0.0, 0.1, 30)
    radius = 40 - s * (0.1 - s)
    run = _run(np.stack([radius * np.cos(s), radius * np.sin(s)], -1))
    lens, rest = _arc(40.0, 0.0, 0.1), _arc(40.0, 0.1, 2 * np.pi)
    curves = [lens, rest, run]
    assert ar._crossing(curves, np.ones(2)) is None
    found = sorted(sorted(face) for face, _ in ar.faces(curves, np.ones(2)))
    # the sliver between the trim curve and its arc, and the rest of the disc
    assert found == [[(0, True), (2, False)], [(1, True), (2, True)]]


def test_a_trim_curve_outside_the_circle_crosses_the_arc():
    s = np.linspace(0.0, 0.1, 30)
    radius = 40 + s * (0.1 - s)
    run = _run(np.stack([radius * np.cos(s), radius * np.sin(s)], -1))
    found = ar._crossing([_arc(40.0, 0.0, 0.1), run], np.ones(2))
    assert found is not None and found[:2] == (0, 1)
    assert np.hypot(*found[2]) > 40 + 1e-6
    with pytest.raises(ar.InternalError, match=r"a trim curve crosses a arc near \(40"):
        ar.faces([_arc(40.0, 0.0, 0.1), _arc(40.0, 0.1, 2 * np.pi), run], np.ones(2))


def test_crossing_trim_curves_stop_the_face_walk_with_the_place():
    x = [_run([[0, 0], [1, 1], [2, 2]]), _run([[0, 2], [1, 1.5], [2, 0]])]
    with pytest.raises(ar.InternalError, match=r"two trim curves cross near \(1\.500, 1\.500\)"):
        ar.faces(x, np.ones(2))
