"""Basic rating life of a catalogue roller's bearing from its load over a wheel revolution.

A roller carries load only while it passes through the mesh. Over one wheel revolution it
passes once, and the sampled mesh cycle (one roller pitch of worm angles, every roller in mesh
at each) is exactly that pass. With ``F_k`` the bearing's radial load and ``|omega_k|`` its
spin at sample ``k`` (equal worm-angle steps), the equivalent load of the variable duty is

    P = ( sum F_k^p |omega_k| / sum |omega_k| )^(1/p)

(ISO 281:2007, basic rating life under variable load; the same rule in the manufacturers'
catalogues, e.g. SKF *Rolling bearings* 17000 EN, 2018, "Equivalent dynamic bearing load:
fluctuating load"), and the basic rating life ``L10 = (C/P)^p`` million revolutions of the
bearing (``p = 10/3`` roller bearings, ``3`` ball bearings). The revolutions of the bearing per
wheel revolution are ``sum |omega_k| d phi1 / (2 pi)``, which converts ``L10`` to wheel
revolutions and, with the wheel speed, to hours. Axial load on the bearing and the friction
force are not in ``P`` (the axial part is reported).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry.arrays import ArrayLike
from ..geometry.catalogue import CatalogueRoller


@dataclass(frozen=True)
class RatingLife:
    """Rating life of a catalogue roller.

    Attributes:
        designation: The catalogue roller.
        equivalent_load: ``P``, N.
        peak_radial_load: Largest radial load over the pass, N.
        peak_axial_load: Largest axial load over the pass, N.
        bearing_revolutions_per_wheel_revolution: Turns of the roller per wheel turn.
        l10_million_revolutions: ``(C/P)^p``.
        l10_wheel_revolutions: L10 in wheel revolutions.
        l10_hours: L10 in hours at the analysed speed.
    """

    designation: str
    equivalent_load: float
    peak_radial_load: float
    peak_axial_load: float
    bearing_revolutions_per_wheel_revolution: float
    l10_million_revolutions: float
    l10_wheel_revolutions: float
    l10_hours: float


def rating_life(
    part: CatalogueRoller,
    radial: ArrayLike,
    axial: ArrayLike,
    spin: ArrayLike,
    step: float,
    wheel_rpm: float,
) -> RatingLife:
    """The rating life of ``part`` from its samples over one pass through the mesh.

    Args:
        part: The catalogue roller.
        radial: Radial bearing load at each sample, N.
        axial: Axial bearing load at each sample, N.
        spin: Roller spin at each sample, rad per rad of worm turn.
        step: Worm angle between samples, rad.
        wheel_rpm: Wheel speed, 1/min.
    """
    radial, spin = np.asarray(radial, float), np.abs(np.asarray(spin, float))
    p = part.life_exponent
    turns = float(np.sum(spin) * step / (2 * math.pi))
    if turns <= 0 or not np.any(radial > 0):
        load, l10 = 0.0, math.inf
    else:
        load = float((np.sum(radial**p * spin) / np.sum(spin)) ** (1 / p))
        l10 = (part.dynamic_load_rating / load) ** p
    wheel_revs = l10 * 1e6 / turns if turns > 0 else math.inf
    return RatingLife(
        part.designation,
        load,
        float(radial.max(initial=0.0)),
        float(np.max(np.abs(axial), initial=0.0)),
        turns,
        l10,
        wheel_revs,
        wheel_revs / (60.0 * wheel_rpm),
    )
