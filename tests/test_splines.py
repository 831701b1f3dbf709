"""``cad/splines.py`` against scipy's B-splines (a second implementation of the same maths)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline, make_interp_spline

from rollerworm.cad.splines import basis, interpolating


@pytest.mark.parametrize("n", [2, 3, 4, 5, 9, 40])
def test_interpolation_is_scipys_not_a_knot_spline(n):
    rng = np.random.default_rng(n)
    x = np.r_[0.0, np.sort(rng.uniform(0.1, 10.0, n - 1))]
    y = rng.normal(size=(n, 2))
    ours, theirs = interpolating(x, y), make_interp_spline(x, y, k=min(3, n - 1))
    assert np.array_equal(ours.t, theirs.t)
    xs = np.linspace(0.0, x[-1], 57)
    assert np.abs(ours(xs) - theirs(xs)).max() < 1e-12 * max(1.0, np.abs(y).max()) * n
    assert np.abs(ours(x) - y).max() < 1e-12 * n  # it interpolates


def test_basis_and_its_derivative_are_scipys_with_a_double_knot():
    t = np.r_[0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1]
    xs = np.linspace(0.0, 1.0, 101)
    reference = BSpline(t, np.eye(len(t) - 4), 3)
    assert np.abs(basis(t, 3, xs) - reference(xs)).max() < 1e-14
    assert np.abs(basis(t, 3, xs, 1) - reference.derivative(1)(xs)).max() < 1e-12
    assert np.allclose(basis(t, 3, xs).sum(1), 1.0)  # a partition of unity
