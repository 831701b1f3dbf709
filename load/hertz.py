"""Hertz line contact of two elastic cylinders: half-width and maximum pressure.

Two bodies whose gap across the contact line is ``k s^2 / 2`` (``k`` the relative curvature
across the line, ``R' = 1/k``) pressed together by a line load ``q`` (N/mm) touch on a strip of
half-width ``b`` with the semi-elliptical pressure ``p(x) = p0 sqrt(1 - x^2/b^2)``:

    b  = sqrt(4 q R' / (pi E*)),        p0 = sqrt(q E* / (pi R')) = 2 q / (pi b),
    1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2

(K. L. Johnson, *Contact Mechanics*, Cambridge University Press 1985, section 4.3, the
two-dimensional Hertz contact of cylinders). Units: N, mm, MPa.
"""

from __future__ import annotations

import numpy as np

from ..geometry.arrays import FloatArray, Floats


def effective_modulus(e1: float, nu1: float, e2: float, nu2: float) -> float:
    """Contact modulus ``E*`` of two materials, MPa: ``1/E* = sum (1 - nu^2) / E``.

    Args:
        e1, e2: Young's moduli, MPa.
        nu1, nu2: Poisson's ratios.
    """
    return 1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2)


def half_width(line_load: Floats, curvature: Floats, e_star: float) -> FloatArray:
    """Hertz half-width ``b`` of a line contact, mm.

    Args:
        line_load: Load per unit length ``q``, N/mm (>= 0).
        curvature: Relative curvature across the line ``1/R'``, 1/mm (> 0).
        e_star: Contact modulus ``E*``, MPa.
    """
    return np.sqrt(4.0 * np.asarray(line_load, float) / (np.pi * e_star * np.asarray(curvature)))


def max_pressure(line_load: Floats, curvature: Floats, e_star: float) -> FloatArray:
    """Hertz maximum pressure ``p0`` of a line contact, MPa (arguments as :func:`half_width`)."""
    return np.sqrt(np.asarray(line_load, float) * e_star * np.asarray(curvature) / np.pi)
