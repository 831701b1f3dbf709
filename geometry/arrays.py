"""Array type aliases of the numeric layers (``numpy.typing``)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
"""An array of float64 values (lengths in mm, angles in rad, ... as documented where used)."""
BoolArray = NDArray[np.bool_]
IntArray = NDArray[np.intp]
Floats = float | NDArray[Any]
"""A scalar or an array of values, broadcast against the other arguments."""

__all__ = ["ArrayLike", "BoolArray", "FloatArray", "Floats", "IntArray"]
