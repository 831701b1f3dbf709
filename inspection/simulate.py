"""A simulated measurement of a probe plan: known flank errors, placement and noise.

What the tests, the benchmark and the README's worked loop measure: each plan point moved to
where a worm with the stated errors has it, the part placed by a rigid motion, Gaussian noise
added, the probe ball's centre reported. The errors are built the other way from how
:mod:`.inspect` finds them (explicit points, not normal offsets of a map):

* ``cutter_delta``: the flank of a roller of radius ``R + delta``: eq. (22)'s contact angle does
  not depend on ``R`` (eq. 19), so that flank's point at the same ``(u, q)`` is ``r + delta n``
  exactly (``n`` into the material);
* ``flank_offsets``: ``(section, flank, start)`` -> material added on that flank, mm;
* ``lead_errors``: ``(section, start)`` -> lead error ``L`` (mm per turn) of that thread: its
  points moved along the axis by ``L (q - q_mean) / (2 pi)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..geometry.design import Design
from ..geometry.flank_maps import FlankKey
from .flanks import nominal_flanks
from .measured import Measured
from .plan import ProbePlan
from .registration import RigidMotion


@dataclass(frozen=True)
class WormErrors:
    """The errors of a simulated worm (see the module docstring).

    Attributes:
        cutter_delta: Cutter radius too large by this, mm (both flanks lose it).
        flank_offsets: ``(section, flank, start)`` -> material added, mm.
        lead_errors: ``(section, start)`` -> lead error, mm per turn.
    """

    cutter_delta: float = 0.0
    flank_offsets: dict[FlankKey, float] = field(default_factory=dict)
    lead_errors: dict[tuple[int, int], float] = field(default_factory=dict)


def simulated_measurement(
    design: Design,
    plan: ProbePlan,
    errors: WormErrors = WormErrors(),
    placement: RigidMotion | None = None,
    noise_mm: float = 0.0,
    probe_radius: float = 0.0,
    seed: int = 0,
) -> Measured:
    """The plan's points as a CMM would report them on a worm with ``errors``.

    Args:
        design: The drive.
        plan: The probe plan.
        errors: The worm's errors.
        placement: Where the part sits: design frame to measured coordinates (``None``: in
            the design frame).
        noise_mm: Standard deviation of the Gaussian noise on each coordinate, mm.
        probe_radius: The ball's radius; the ball's centre is reported, mm.
        seed: Seed of the noise.
    """
    by_key = {f.key: f for f in nominal_flanks(design)}
    pts = plan.points.copy()
    for key, flank in by_key.items():
        mine = np.array([k == key for k in plan.key])
        if not mine.any():
            continue
        u, q = plan.u[mine], plan.q[mine]
        nu = flank.directions(u, q)
        offset = errors.flank_offsets.get(key, 0.0) - errors.cutter_delta
        moved = flank.points(u, q) + offset * nu
        lead = errors.lead_errors.get((key[0], key[2]), 0.0)
        if lead:
            starts = np.array([k[0] == key[0] and k[2] == key[2] for k in plan.key])
            q_mean = float(plan.q[starts].mean())
            moved[:, 2] += lead * (q - q_mean) / (2 * np.pi)
        pts[mine] = moved + probe_radius * nu
    if placement is not None:
        pts = placement.apply(pts)
    if noise_mm:
        pts = pts + np.random.default_rng(seed).normal(0.0, noise_mm, pts.shape)
    return Measured(
        "simulated",
        pts,
        np.arange(1, len(pts) + 1),
        tuple(plan.ids),
        plan.key,
        plan.u.copy(),
        plan.q.copy(),
        plan.points.copy(),
    )
