"""Where the wheel, its rollers and the worm flanks sit under assembly errors, in the model frame.

Everything is computed in the right-hand model of ``docs/model.md`` (a left hand is the mirror
``z_n -> -z_n``). The user's errors are physical; for a left hand the mirror turns the shaft
angle, the worm's axial shift, the split shift and the section ranges over; centre distance,
wheel axial shift, roller radius and index are unchanged (roller 01 is model roller 0 for either
hand, and "ahead" is the wheel's turning sense for a worm turning ``+phi1``).

The wheel is moved rigidly in ``Sn``: a wheel point ``X`` of the nominal assembly goes to
``Rx(-gamma) X + (da, w, 0)`` (``gamma`` the shaft-angle error, ``da`` the centre-distance error,
``w`` the wheel's axial shift): its axis ``(0, 1, 0)`` becomes ``(0, cos gamma, -sin gamma)``,
at ``90 deg + gamma`` to the worm axis. The worm is moved by ``dz`` along its axis.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..geometry.choices import Layout
from ..geometry.design import Design
from ..geometry.envelope import FLANKS
from ..geometry.flank_maps import WormDeviation
from ..geometry.limits import END_MARGIN
from ..geometry.units import ARCSEC
from .errors import AssemblyErrors

ARCMIN = 60 * ARCSEC
"""Radians per arcminute."""


@dataclass(frozen=True)
class Placement:
    """The error motion of wheel and worm in the model frame (right hand), mm and rad.

    Attributes:
        da: Wheel axis shift along ``x_n`` (centre distance error), mm.
        w: Wheel shift along its axis ``y_n``, + = rollers withdraw, mm.
        gamma: Wheel axis turned by ``Rx(-gamma)`` about ``x_n``, rad (model sign).
        dz: Worm shift along ``z_n``, mm (model sign).
        dR: Roller radius error of every roller, mm (0 when :attr:`roller_dR` is given).
        index: Model roller 0 placed this much ahead, rad (0 when :attr:`roller_index` is).
        roller_dR: Per model roller ``j`` its radius error, mm; ``None``: every roller's is
            :attr:`dR`.
        roller_index: Per model roller ``j`` how far it sits ahead, rad; ``None``: model
            roller 0 alone, by :attr:`index`.
    """

    da: float = 0.0
    w: float = 0.0
    gamma: float = 0.0
    dz: float = 0.0
    dR: float = 0.0
    index: float = 0.0
    roller_dR: tuple[float, ...] | None = None
    roller_index: tuple[float, ...] | None = None

    @classmethod
    def of(cls, design: Design, errors: AssemblyErrors) -> Placement:
        """The model-frame motion of the physical ``errors`` for ``design``'s hand.

        A per-roller error is taken to the model rollers (model roller ``j`` is the wheel's
        roller ``hand j mod Z2``, :func:`rollerworm.geometry.wheel.roller_number`); radius
        errors equal on every roller are the scalar form.

        Raises:
            ArgumentError: A per-roller error without one value per roller
                (:meth:`AssemblyErrors.per_roller`).
        """
        h = design.hand
        model = (h * np.arange(design.z2)) % design.z2  # physical roller of model roller j
        d_r: float = 0.0
        per_r: tuple[float, ...] | None = None
        if isinstance(errors.roller_radius, tuple):
            radii = errors.per_roller("roller_radius", design.z2)[model]
            if np.all(radii == radii[0]):
                d_r = float(radii[0])
            else:
                per_r = tuple(float(v) for v in radii)
        else:
            d_r = errors.roller_radius
        index: float = 0.0
        per_index: tuple[float, ...] | None = None
        if isinstance(errors.roller_index, tuple):
            turns = errors.per_roller("roller_index", design.z2)[model] * ARCSEC
            per_index = tuple(float(v) for v in turns)
        else:
            index = errors.roller_index * ARCSEC
        return cls(
            da=errors.centre_distance,
            w=errors.wheel_axial,
            gamma=h * errors.shaft_angle * ARCMIN,
            dz=h * errors.worm_axial,
            dR=d_r,
            index=index,
            roller_dR=per_r,
            roller_index=per_index,
        )

    @property
    def indexed(self) -> bool:
        """Some roller sits away from its nominal place (an index error)."""
        return bool(self.index) or self.roller_index is not None

    @property
    def whole_turn(self) -> bool:
        """The rollers differ, so an analysis must cover a whole wheel turn, not one pitch."""
        return self.indexed or self.roller_dR is not None

    def index_of(self, j: NDArray[np.intp]) -> NDArray[np.float64]:
        """How far each model roller ``j`` sits ahead of its nominal place, rad."""
        j = np.asarray(j)
        if self.roller_index is not None:
            return np.asarray(self.roller_index)[j]
        return np.where(j == 0, self.index, 0.0)

    def radius_error_of(self, j: NDArray[np.intp]) -> NDArray[np.float64] | float:
        """Radius error of each model roller ``j``, mm (one number when all are equal)."""
        if self.roller_dR is None:
            return self.dR
        return np.asarray(self.roller_dR)[np.asarray(j)]

    def to_wheel(self, points: NDArray[np.float64]) -> NDArray[np.float64]:
        """Points (..., 3) of ``Sn`` mapped to where they sit relative to the nominal wheel.

        The inverse of the wheel's error motion, ``Rx(gamma) (X - (da, w, 0))``.
        """
        x = points[..., 0] - self.da
        y = points[..., 1] - self.w
        z = points[..., 2]
        c, s = math.cos(self.gamma), math.sin(self.gamma)
        return np.stack([x, c * y - s * z, s * y + c * z], axis=-1)

    def wheel_motion(self) -> NDArray[np.float64]:
        """Affine 3x4 ``[A | t]`` of the wheel's error motion in ``Sn`` (model frame)."""
        c, s = math.cos(self.gamma), math.sin(self.gamma)
        rot = np.array([[1.0, 0, 0], [0, c, s], [0, -s, c]])  # Rx(-gamma)
        return np.column_stack([rot, [self.da, self.w, 0.0]])


@dataclass(frozen=True)
class Surface:
    """One worm flank of one worm section, in the model frame.

    Attributes:
        flank: ``"A"`` or ``"B"``.
        section: 0 for a single worm or split section A, 1 for split section B.
        offset: How far the flank lies inside eq. (22), mm: print clearance, plus the relief of
            a split section's passive flank. It is the envelope of a roller of radius
            ``R + offset`` (an offset of an envelope is the envelope of the offset roller).
        z_lo, z_hi: Axial extent of the section in the worm frame (model), before any shift, mm.
        shift: Axial shift of the section (worm error, and the split shift for section B), mm.
        passive: The flank is a split section's relieved flank.
        deviation: A measured worm's deviation maps (the flank is eq. (22) with ``offset``
            moved by them along its normal), ``None`` for the worm as designed.
    """

    flank: str
    section: int
    offset: float
    z_lo: float
    z_hi: float
    shift: float
    passive: bool
    deviation: WormDeviation | None = None


def worm_surfaces(
    design: Design,
    placement: Placement,
    split_shift: float = 0.0,
    deviation: WormDeviation | None = None,
) -> list[Surface]:
    """Every worm flank that a roller can meet, with its section, offset and shift.

    Args:
        design: The drive.
        placement: The model-frame error motion (its ``dz`` shifts the whole worm).
        split_shift: Physical axial shift of split section B against section A, + = ``+z``, mm.
        deviation: A measured worm: its flanks are eq. (22) with the split relief but without
            the print clearance (a measurement states where the flank is), moved by the maps.
    """
    h = design.hand
    clearance = design.params.print_clearance if deviation is not None else 0.0
    out: list[Surface] = []
    for index, ((lo, hi), offsets) in enumerate(design.sections()):
        if h < 0:
            lo, hi = -hi, -lo
        shift = placement.dz + (h * split_shift if index == 1 else 0.0)
        for flank in FLANKS:
            passive = design.layout == Layout.SPLIT and flank != FLANKS[index]
            offset = float(offsets.get(flank, 0.0)) - clearance
            out.append(Surface(flank, index, offset, lo, hi, shift, passive, deviation))
    return out


def generation_u_range(design: Design) -> tuple[float, float]:
    """Range of the flank parameter ``u`` (mm) on the built worm: groove floor to the tip.

    The flank faces reach down to the groove floor ``u_min - END_MARGIN R``; a flank point at
    ``u`` lies at least ``u`` from the worm axis, so none above the tip radius is on the worm.
    """
    return design.u_min - END_MARGIN * design.R, design.tip_radius


def worm_frame_affine(placement: Placement, phi1: float, hand: int) -> NDArray[np.float64]:
    """Affine 3x4 ``[A | t]`` moving nominal wheel points, given in the physical worm frame
    ``S1`` at worm angle ``phi1`` (rad), to where the errors put them relative to the worm.

    The wheel's error motion and the worm's axial shift (moving the worm by ``dz`` moves the
    wheel by ``-dz`` relative to it), mirrored for a left hand (``hand = -1``), conjugated by
    the worm's turn ``Rz(phi1)``. The mesh-cycle check uses it to place its wheel parts.
    """
    mirror = np.diag([1.0, 1.0, float(hand)])
    motion = placement.wheel_motion()
    rot = mirror @ motion[:, :3] @ mirror
    shift = mirror @ (motion[:, 3] - np.array([0.0, 0.0, placement.dz]))
    c, s = math.cos(phi1), math.sin(phi1)
    turn = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.column_stack([turn @ rot @ turn.T, turn @ shift])
