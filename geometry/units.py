"""Unit constants and value helpers shared by every layer (no dependency beyond ``math``)."""

from __future__ import annotations

import math
from typing import SupportsFloat

ARCSEC: float = math.pi / (180 * 3600)
"""Radians per arcsecond."""


def finite_or_none(x: SupportsFloat) -> float | None:
    """``float(x)``, or ``None`` when it is NaN or infinite (an empty cell or JSON ``null``).

    Args:
        x: a number (Python or numpy scalar), in any unit; the unit is kept.

    Returns:
        The value as a Python ``float``, or ``None`` if it is not finite.
    """
    value = float(x)
    return value if math.isfinite(value) else None
