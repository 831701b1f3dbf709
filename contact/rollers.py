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
    def of(
        cls, design: Design, phi1: NDArray[np.float64], placement: Placement | None = None
    ) -> Rollers:
        """Rollers at worm angles ``phi1``; each placed as ``placement``'s index errors say
        (:meth:`~.placement.Placement.index_of`; ``None``: nominally)."""
        env = design.envelope
        phi2 = env.wheel_angle(phi1[:, None], np.arange(design.z2)[None, :], design.z2)
        k, j = np.nonzero(np.abs(phi2) <= reach_angle(design) + REACH_MARGIN)
        nominal = phi2[k, j]
        index = 0.0 if placement is None else placement.index_of(j)
        return cls(k, j, nominal / design.i21, nominal + index)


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

    The rollers are solved over the first pitch, without the index errors. Over a whole wheel
    turn (``pitches = Z2``) the roller standing at first-pitch roller ``j``'s place in pitch
    ``m`` is model roller ``j - m`` (mod Z2), whose index error shifts its turn exactly by the
    error; with per-roller radius errors the first pitch's rollers are solved once for each
    distinct radius, and each pitch takes the solve of the radius of the roller standing there.

    Returns:
        ``(best, pick, turn, model_roller)``: ``best`` (pitches * steps,) smallest ``g`` (rad),
        ``pick`` the item index making it (-1 none), the :class:`~.gap.Turn` of the items
        (radius after radius, when the radii differ), and the model roller index of the picked
        item per step.
    """
    n = len(rollers.j)
    radii = None
    if placement.roller_dR is not None:  # the items solved once per distinct roller radius
        values, radii = np.unique(np.asarray(placement.roller_dR), return_inverse=True)
        dR = np.repeat(values, n)
        p, psi = np.tile(rollers.p, len(values)), np.tile(rollers.psi, len(values))
        prob = TurnProblem(design, placement, surface, p, psi, dR)
    else:
        prob = TurnProblem(design, placement, surface, rollers.p, rollers.psi)
    t = min_turn(prob)
    best = np.full(pitches * steps, np.inf)
    pick = np.full(pitches * steps, -1)
    model = np.full(pitches * steps, -1)
    for m in range(pitches):
        standing = np.mod(rollers.j - m, design.z2)
        items = np.arange(n) if radii is None else radii[standing] * n + np.arange(n)
        g = t.g[items]
        if placement.indexed:
            g = g - prob.sign * placement.index_of(standing)
        b = np.full(steps, np.inf)
        np.minimum.at(b, rollers.step, g)
        hit = np.isfinite(g) & (g == b[rollers.step])
        sl = slice(m * steps, (m + 1) * steps)
        pk = np.full(steps, -1)
        pk[rollers.step[hit]] = np.nonzero(hit)[0]
        best[sl], pick[sl] = b, np.where(pk >= 0, items[np.maximum(pk, 0)], -1)
        model[sl] = np.where(pk >= 0, standing[np.maximum(pk, 0)], -1)
    return best, pick, t, model
