"""First-order response of transmission error and backlash to the assembly errors.

A second method beside the exact solve of :mod:`.gap`, and the source of the sensitivities.
On the nominal contact lines (closed form of eq. 19, the working zone of
:func:`rollerworm.geometry.meshing.contact_lines`), in the physical fixed frame ``Sn``, each
error moves the roller surface at a contact point ``r`` with normal ``n`` by the normal amount

    delta_n = n . (dr + w x r) - dz n_z + dR  (+ i arm for roller 01)

(``dr = (da, dw, 0)`` and ``w = -gamma e_x`` the wheel's small rigid motion, ``dz`` the worm's
axial shift, ``dR`` the roller radius error, ``i`` the index error of roller 01). Turning the
wheel by ``delta`` moves the point along ``n`` by ``delta arm``, ``arm = n . dr/dphi2 = a sin
theta`` (the moment arm of the contact normal, negative on flank B), so the point touches at
``delta = (c - delta_n) / arm`` with ``c`` the flank's nominal offset (print clearance). The
first contact is the smallest such turn over flank A's points and the largest over flank B's.
The response is positively homogeneous in the errors: ``te(t e) = t te(e)`` for ``t > 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry.arrays import FloatArray
from ..geometry.choices import flank_sign
from ..geometry.design import Design
from ..geometry.envelope import FLANKS, turned_about_axis
from ..geometry.meshing import reach_angle
from ..geometry.units import ARCSEC
from .errors import AssemblyErrors, ErrorsArgument, errors_from_mapping
from .placement import ARCMIN, Placement

UNIT_ERRORS = {
    "centre_distance": 0.001,
    "shaft_angle": 1.0,
    "worm_axial": 0.001,
    "wheel_axial": 0.001,
    "roller_radius": 0.001,
    "roller_index": 1.0,
}
"""The unit of each sensitivity: 1 um for lengths, 1 arcmin (shaft angle), 1 arcsec (index)."""
UNIT_NAMES = {
    "centre_distance": "um",
    "shaft_angle": "arcmin",
    "worm_axial": "um",
    "wheel_axial": "um",
    "roller_radius": "um",
    "roller_index": "arcsec",
}


@dataclass(frozen=True)
class LinearTca:
    """First-order transmission error per step (arcsec), flank -> (steps,)."""

    phi1: FloatArray
    te_arcsec: dict[str, FloatArray]

    @property
    def backlash_arcsec(self) -> FloatArray:
        """``te_A - te_B`` per step, arcsec."""
        return self.te_arcsec["A"] - self.te_arcsec["B"]


_KINDS = ("centre_distance", "shaft_angle", "worm_axial", "wheel_axial", "roller_radius")


@dataclass(frozen=True, eq=False)
class LinearModel:
    """The nominal contact lines of one pitch, ready for the first-order response.

    For every contact sample (and every crossing of the working zone's boundary between two
    samples, interpolated) of every roller within reach, the turn to contact is
    ``turn0 + sum_e value_e * coef[e]`` (rad), linear in the errors.

    Attributes:
        phi1: (steps,) worm angles of the first pitch, rad.
        step, j: (n,) step and model roller of each roller line.
        turn0: Flank -> (n, m) turn of the nominal drive (flank offset over the arm), rad.
        coef: Flank -> error name -> (n, m) turn per unit of the error (its unit of
            :class:`AssemblyErrors`), rad.
        valid: Flank -> (n, m) the sample is in the working zone (or is a zone crossing).
    """

    design: Design
    phi1: FloatArray
    step: NDArray[np.intp]
    j: NDArray[np.intp]
    turn0: dict[str, FloatArray]
    coef: dict[str, dict[str, FloatArray]]
    valid: dict[str, NDArray[np.bool_]]

    @classmethod
    def of(cls, design: Design, steps: int = 360, n_u: int = 400) -> LinearModel:
        """The contact lines of ``design`` at ``steps`` worm angles, ``n_u`` samples each."""
        env = design.envelope
        phi1 = np.arange(steps) * (2 * math.pi / design.z1) / steps
        phi2_all = env.wheel_angle(phi1[:, None], np.arange(design.z2)[None, :], design.z2)
        k, j = np.nonzero(np.abs(phi2_all) <= reach_angle(design) + 1e-9)
        p1, phi2 = phi1[k][:, None], phi2_all[k, j][:, None]
        u = np.linspace(design.u_min, design.u_max, n_u)
        unit: dict[str, tuple[FloatArray | None, FloatArray | None, float]] = {
            "centre_distance": (np.array([1.0, 0, 0]), None, 0.0),
            "wheel_axial": (np.array([0, 1.0, 0]), None, 0.0),
            "worm_axial": (np.array([0, 0, -1.0]), None, 0.0),
            "shaft_angle": (None, np.array([-ARCMIN, 0, 0]), 0.0),
            "roller_radius": (None, None, 1.0),
        }
        turn0: dict[str, FloatArray] = {}
        coef: dict[str, dict[str, FloatArray]] = {}
        valid: dict[str, NDArray[np.bool_]] = {}
        for flank in FLANKS:
            th = env.theta(u, phi2, flank)
            p0 = env.roller_point(th, np.broadcast_to(u, th.shape))
            r1 = env.to_worm(p0, p1, phi2)
            r_n = turned_about_axis(r1, -p1)
            n_n = turned_about_axis(env.vector_to_worm(env.roller_normal(th), p1, phi2), -p1)
            # d r / d phi2 of the roller point (the wheel turning ahead), in Sn
            h = 1e-6
            dp = (env.to_worm(p0, p1, phi2 + h) - env.to_worm(p0, p1, phi2 - h)) / (2 * h)
            arm = np.sum(n_n * turned_about_axis(dp, -p1), axis=-1)
            z_lo, z_hi = design.flank_z_range(flank)
            margin = np.minimum.reduce(
                [
                    design.tip_radius - np.hypot(r1[..., 0], r1[..., 1]),
                    r1[..., 2] - z_lo,
                    z_hi - r1[..., 2],
                ]
            )
            inside = margin >= 0
            # the zone's boundary between two samples: interpolate to the margin's zero
            cross = inside[:, 1:] != inside[:, :-1]
            t = np.clip(
                margin[:, :-1] / np.where(cross, margin[:, :-1] - margin[:, 1:], 1.0), 0.0, 1.0
            )

            def with_edges(x: FloatArray, t: FloatArray = t) -> FloatArray:
                return np.concatenate([x, x[:, :-1] + t * (x[:, 1:] - x[:, :-1])], axis=1)

            turn0[flank] = with_edges(np.broadcast_to(design.flank_offset(flank) / arm, arm.shape))
            coef[flank] = {}
            for name, (move, rot, radial) in unit.items():
                d_n = np.full(arm.shape, radial)
                if move is not None:
                    d_n = d_n + n_n @ move
                if rot is not None:
                    d_n = d_n + np.sum(n_n * np.cross(rot, r_n), axis=-1)
                coef[flank][name] = with_edges(-d_n / arm)
            valid[flank] = np.concatenate([inside, cross], axis=1)
        return cls(design, phi1, k, j, turn0, coef, valid)

    def response(self, errors: ErrorsArgument = None) -> LinearTca:
        """First-order transmission error under ``errors`` (module docstring)."""
        e = errors_from_mapping(errors)
        placement = Placement.of(self.design, e)
        steps, z2 = len(self.phi1), self.design.z2
        pitches = z2 if placement.whole_turn else 1  # as tca: every roller passes every place
        values = {**e.as_dict(), "roller_radius": placement.dR}
        te: dict[str, FloatArray] = {}
        for flank in FLANKS:
            sign = flank_sign(flank)
            turn = self.turn0[flank].copy()
            for name in _KINDS:
                value = values[name]
                if value:
                    turn += value * self.coef[flank][name]
            line = np.min(np.where(self.valid[flank], sign * turn, np.inf), axis=1)
            best = np.full(pitches * steps, np.inf)
            for m in range(pitches):
                # model roller j - m stands where first-pitch roller j stands
                standing = np.mod(self.j - m, z2)
                g = line
                if placement.roller_dR is not None:
                    radius = np.asarray(placement.radius_error_of(standing))[:, None]
                    moved = turn + radius * self.coef[flank]["roller_radius"]
                    g = np.min(np.where(self.valid[flank], sign * moved, np.inf), axis=1)
                if placement.indexed:
                    g = g - sign * placement.index_of(standing)
                b = np.full(steps, np.inf)
                np.minimum.at(b, self.step, g)
                best[m * steps : (m + 1) * steps] = b
            te[flank] = sign * best / ARCSEC
        phi1 = np.arange(pitches * steps) * (2 * math.pi / self.design.z1) / steps
        return LinearTca(phi1, te)


def linear_tca(
    design: Design, errors: ErrorsArgument = None, steps: int = 360, n_u: int = 400
) -> LinearTca:
    """First-order transmission error and backlash under small ``errors`` (module docstring).

    The contact lines are sampled at ``n_u`` points along the roller body; where a line leaves
    the working zone (worm tip, worm or section end) between two samples, the turn is
    interpolated to the crossing of the zone's margin, so the result is second-order accurate
    in the sample spacing. With index errors or per-roller radius errors that differ it covers
    a whole wheel turn, as :func:`rollerworm.contact.tca.tca` does.

    Args:
        design: The drive.
        errors: Name -> value, :class:`AssemblyErrors` or ``None``.
        steps: Worm angles per wheel pitch.
        n_u: Samples along each roller's contact line.
    """
    return LinearModel.of(design, steps, n_u).response(errors)


@dataclass(frozen=True)
class Sensitivity:
    """Sensitivities of backlash and peak-to-peak TE to each assembly error at the nominal drive.

    Each entry is per unit error (:data:`UNIT_ERRORS`: arcsec per um for lengths, per arcmin for
    the shaft angle, per arcsec for the index), one-sided: ``"+"`` for a positive error, ``"-"``
    for a negative one (the response has a kink at zero: first contact is a minimum over
    points).

    Attributes:
        backlash_max: Name -> {"+", "-"} change of the largest backlash over the cycle.
        backlash_min: Name -> {"+", "-"} change of the smallest backlash (negative: overlap).
        te_peak_to_peak: Name -> {"A", "B"} peak-to-peak TE per unit error (same both signs).
        max_backlash_sensitivity: ``max |d backlash / d error|`` over the kinds, both signs and
            both the largest and the smallest backlash, in the units above: the backlash (play
            or overlap) that the worst unit error opens.
        units: Name -> unit of the error (``um``, ``arcmin``, ``arcsec``).
    """

    backlash_max: dict[str, dict[str, float]]
    backlash_min: dict[str, dict[str, float]]
    te_peak_to_peak: dict[str, dict[str, float]]
    max_backlash_sensitivity: float
    units: dict[str, str]

    def rows(self) -> list[dict[str, str | float]]:
        """One table row per error kind."""
        return [
            dict(
                error=n,
                unit=self.units[n],
                backlash_max_plus=self.backlash_max[n]["+"],
                backlash_max_minus=self.backlash_max[n]["-"],
                backlash_min_plus=self.backlash_min[n]["+"],
                backlash_min_minus=self.backlash_min[n]["-"],
                te_pp_A=self.te_peak_to_peak[n]["A"],
                te_pp_B=self.te_peak_to_peak[n]["B"],
            )
            for n in self.units
        ]


def sensitivity(design: Design, steps: int = 90) -> Sensitivity:
    """d(backlash)/d(error) and d(TE p-p)/d(error) at the nominal drive, per error kind.

    The first-order response (:func:`linear_tca`) is exactly the one-sided derivative of the
    exact analysis; ``tests/test_tca.py`` checks it against :func:`rollerworm.contact.tca.tca`.
    """
    model = LinearModel.of(design, steps)
    b0 = model.response(None).backlash_arcsec
    bmax: dict[str, dict[str, float]] = {}
    bmin: dict[str, dict[str, float]] = {}
    tpp: dict[str, dict[str, float]] = {}
    for name, unit in UNIT_ERRORS.items():
        bmax[name], bmin[name] = {}, {}
        for sign, key in ((1.0, "+"), (-1.0, "-")):
            lin = model.response(AssemblyErrors(**{name: sign * unit}))
            b = lin.backlash_arcsec
            bmax[name][key] = float(b.max() - b0.max())
            bmin[name][key] = float(b.min() - b0.min())
            if sign > 0:
                tpp[name] = {f: float(np.ptp(v)) for f, v in lin.te_arcsec.items()}
    for table in (bmax, bmin, tpp):  # round-off of a zero response reads 0
        for d in table.values():
            d.update({k: 0.0 if abs(v) < 1e-9 else v for k, v in d.items()})
    worst = max(abs(v) for table in (bmax, bmin) for d in table.values() for v in d.values())
    return Sensitivity(bmax, bmin, tpp, float(worst), dict(UNIT_NAMES))
