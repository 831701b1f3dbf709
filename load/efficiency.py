"""Mesh efficiency from Coulomb friction over the contact lines.

With the slice loads of :mod:`rollerworm.load.sharing` (friction included in the moment
balance), the friction power is the integral of friction force times sliding speed over the
contact lines, ``P_f = sum mu q |v_s| ds``; the normal force does no work on the sliding
velocity (``n . v_s = 0``). The wheel's power is ``T omega2 = T i21 omega1``.

* worm driving: ``eta = T omega2 / (T omega2 + P_f)``;
* wheel driving (motion reversed, the same flank loaded): ``eta' = (T omega2 - P_f) / (T omega2)``,
  negative when the drive is self-locking.

Powers here are per unit worm speed (N mm/s at 1 rad/s); they scale with ``omega1``.
"""

from __future__ import annotations

import numpy as np

from .sharing import Sharing
from .slices import LineSlices


def friction_power(lines: tuple[LineSlices, ...], sharing: Sharing, friction: float) -> float:
    """``sum mu q |v_s| ds`` over every slice, N mm/s at a worm speed of 1 rad/s."""
    return float(
        sum(
            np.sum(friction * q * np.linalg.norm(line.sliding, axis=-1) * line.weights)
            for line, q in zip(lines, sharing.line_loads, strict=False)
        )
    )


def worm_driving(output_power: float, loss: float) -> float:
    """Efficiency with the worm driving: ``P_out / (P_out + P_f)``."""
    return output_power / (output_power + loss) if output_power + loss > 0 else 1.0


def wheel_driving(input_power: float, loss: float) -> float:
    """Efficiency with the wheel driving: ``(P_in - P_f) / P_in``."""
    return (input_power - loss) / input_power if input_power > 0 else 1.0
