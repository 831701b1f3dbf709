"""The rollers within reach over a pitch and each worm surface's first contact with them.

Shared by the whole-worm analysis (:mod:`.tca`) and the split worm's adjustment (:mod:`.split`):
:class:`Rollers` lists the (step, roller) pairs that can touch, :func:`surface_turns` solves one
worm surface against all of them (:mod:`.gap`) and picks, per step, the roller touching first.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry.design import Design
from ..geometry.meshing import reach_angle
from .gap import Turn, TurnProblem, min_turn
from .placement import Placement, Surface

REACH_MARGIN = math.radians(3.0)
"""Rollers this far (rad) beyond the nominal reach are tried too."""


@dataclass(frozen=True)
class Rollers:
    """The (step, roller) pairs within reach, flattened (model roller index ``j``).

    Attributes:
        step: (n,) step of each pair.
        j: (n,) model roller index of each pair.
        p: (n,) worm angle at which roller 0 stands where the roller stands, rad.
        psi: (n,) nominal wheel angle of the roller (index error included), rad.
    """

    step: NDArray[np.intp]
    j: NDArray[np.intp]
    p: NDArray[np.float64]
    psi: NDArray[np.float64]

    @classmethod
    def of(cls, design: Design, phi1: NDArray[np.float64], index: float = 0.0) -> Rollers:
        """Rollers at worm angles ``phi1``; model roller 0 placed ``index`` (rad) ahead."""
        env = design.envelope
        phi2 = env.wheel_angle(phi1[:, None], np.arange(design.z2)[None, :], design.z2)
        k, j = np.nonzero(np.abs(phi2) <= reach_angle(design) + REACH_MARGIN)
        nominal = phi2[k, j]
        return cls(k, j, nominal / design.i21, nominal + np.where(j == 0, index, 0.0))


SurfaceTurns = tuple[NDArray[np.float64], NDArray[np.intp], Turn, NDArray[np.intp]]
"""``(best, pick, turn, model_roller)`` of :func:`surface_turns`."""


def surface_turns(
    design: Design,
    placement: Placement,
    surface: Surface,
    rollers: Rollers,
    steps: int,
    pitches: int = 1,
) -> SurfaceTurns:
    """Per step: the best turn over the rollers on one surface.

    The rollers are solved once over the first pitch, without the index error. Over a whole
    wheel turn (``pitches = Z2``) the roller standing at first-pitch roller ``m``'s place in
    pitch ``m`` is roller 0, whose index error shifts its turn exactly by the error.

    Returns:
        ``(best, pick, turn, model_roller)``: ``best`` (pitches * steps,) smallest ``g`` (rad),
        ``pick`` the item index making it (-1 none), the :class:`~.gap.Turn` of the items, and
        the model roller index of the picked item per step.
    """
    prob = TurnProblem(design, placement, surface, rollers.p, rollers.psi)
    t = min_turn(prob)
    best = np.full(pitches * steps, np.inf)
    pick = np.full(pitches * steps, -1)
    model = np.full(pitches * steps, -1)
    for m in range(pitches):
        g = t.g
        if placement.index:
            g = np.where(rollers.j == m % design.z2, g - prob.sign * placement.index, g)
        b = np.full(steps, np.inf)
        np.minimum.at(b, rollers.step, g)
        hit = np.isfinite(g) & (g == b[rollers.step])
        sl = slice(m * steps, (m + 1) * steps)
        pk = np.full(steps, -1)
        pk[rollers.step[hit]] = np.nonzero(hit)[0]
        best[sl], pick[sl] = b, pk
        model[sl] = np.where(pk >= 0, np.mod(rollers.j[pk] - m, design.z2), -1)
    return best, pick, t, model
