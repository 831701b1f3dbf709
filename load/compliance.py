"""Normal compliance of a line contact: Palmgren's law for a cylinder on a raceway.

A. Palmgren, *Ball and Roller Bearing Engineering*, 3rd ed., SKF Industries, Philadelphia
1959: the approach of a steel roller of effective length ``l`` under the load ``Q`` is

    delta = 3.84e-5 Q^0.9 / l^0.8           (delta mm, Q N, l mm; steel on steel),

the law rolling-bearing analysis slices rollers with (T. A. Harris, M. N. Kotzalas, *Rolling
Bearing Analysis*, 5th ed., 2007, ch. 6 and the slicing technique). With the uniform line
load ``q = Q/l`` it reads ``delta = 3.84e-5 q^0.9 l^0.1``. rollerworm uses it in its
dimensionally consistent form

    delta = c (q / E*)^0.9 l^0.1,     c = 3.84e-5 E*_steel^0.9,

``E*_steel`` the contact modulus of the steel the constant was fitted for (E = 207 GPa,
nu = 0.3, ``docs/model.md`` section 11), so that other materials scale with their ``E*``; for
steel it is Palmgren's law exactly. Applied slice by slice, ``q(s)`` is the local line load
and ``l`` the length of the whole contact line, so the result converges as the slices shrink.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry.arrays import FloatArray, Floats
from .hertz import effective_modulus

PALMGREN_CONSTANT = 3.84e-5
"""Palmgren's constant, mm N^-0.9 mm^0.8 (steel)."""
LOAD_EXPONENT = 0.9
LENGTH_EXPONENT = 0.1  # of the line-load form: -0.8 + 0.9
STEEL_E_STAR = effective_modulus(207000.0, 0.3, 207000.0, 0.3)
"""Contact modulus of the bearing steel behind Palmgren's constant, MPa."""


@dataclass(frozen=True)
class PalmgrenLine:
    """Palmgren's line-contact law for a contact modulus ``e_star`` (MPa)."""

    e_star: float

    @property
    def coefficient(self) -> float:
        """Dimensionless ``c = 3.84e-5 E*_steel^0.9``."""
        return PALMGREN_CONSTANT * STEEL_E_STAR**LOAD_EXPONENT

    def approach(self, line_load: Floats, length: float) -> FloatArray:
        """Approach ``delta`` (mm) under the line load ``q`` (N/mm) on a line of ``length`` mm."""
        q = np.maximum(np.asarray(line_load, float), 0.0)
        return self.coefficient * (q / self.e_star) ** LOAD_EXPONENT * length**LENGTH_EXPONENT

    def line_load(self, approach: Floats, length: float) -> FloatArray:
        """Line load ``q`` (N/mm) at the approach ``delta`` (mm; none where ``delta <= 0``)."""
        d = np.maximum(np.asarray(approach, float), 0.0)
        return self.e_star * (d / (self.coefficient * length**LENGTH_EXPONENT)) ** (
            1.0 / LOAD_EXPONENT
        )

    def stiffness(self, approach: Floats, length: float) -> FloatArray:
        """``dq/d delta`` (N/mm^2) at the approach ``delta``."""
        d = np.maximum(np.asarray(approach, float), 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            k = self.line_load(d, length) / (LOAD_EXPONENT * d)
        return np.where(d > 0, k, 0.0)
