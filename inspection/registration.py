"""The rigid motion that takes the measured points onto the design's worm frame.

A scanner (and a CMM without the worm's datums) places the part anywhere; the fit finds the
rigid motion ``Y = Rot X + t`` minimising the sum of squared normal deviations of the moved
points from their feet on the exact flanks (point-to-plane Gauss-Newton: at each step the
deviation of point ``i`` changes by ``(Y_i x nu_i) . w + nu_i . dt`` for a small turn ``w`` and
shift ``dt``; the feet are found again after each step). :class:`Register` chooses which of the
six degrees of freedom are fitted:

* ``none``: the measurement is already in the worm frame (a CMM aligned to the worm's datums);
* ``axis``: the worm axis is fitted (shifts along x and y, tilts about x and y), the turn about
  the axis and the axial position stay as measured (the datum end face and angular datum);
* ``full``: all six. The flank is not a screw surface (its lead shrinks as ``cos phi2`` off mid
  mesh), so the turn about the axis and the axial shift are both observable.

The thread's own shape errors are fitted alongside the motion and not applied (the common
offset of both flanks and the lead of each start, and each start's turn but the first's:
:func:`.equivalent.shape_columns`), so the motion takes out only what a rigid motion explains.
A turn of the whole worm about its axis, or an axial shift, is absorbed by ``full``: a flank
offset on one side only then shows as half of it on both sides (the thread thicker by the
offset, its place not measured), which for a single-start worm changes nothing the drive feels
but the phase of its transmission error.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry.arrays import FloatArray
from ..geometry.units import ARCSEC
from .defaults import Register

# columns of the Jacobian (w_x, w_y, w_z, t_x, t_y, t_z) fitted by each mode
DEGREES = {Register.NONE: (), Register.AXIS: (0, 1, 3, 4), Register.FULL: (0, 1, 2, 3, 4, 5)}


def rotation(w: FloatArray) -> FloatArray:
    """The rotation matrix of rotation vector ``w`` (rad), Rodrigues' formula."""
    angle = float(np.linalg.norm(w))
    if angle < 1e-300:
        return np.eye(3)
    k = np.asarray(w) / angle
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross


@dataclass(frozen=True)
class RigidMotion:
    """``Y = rotation X + translation``: measured coordinates to the design's worm frame.

    Attributes:
        rotation: 3x3 rotation matrix.
        translation: (3,) mm.
    """

    rotation: FloatArray
    translation: FloatArray

    @classmethod
    def identity(cls) -> RigidMotion:
        return cls(np.eye(3), np.zeros(3))

    def apply(self, points: FloatArray) -> FloatArray:
        """The points (n, 3) moved, mm."""
        return points @ self.rotation.T + self.translation

    def then(self, w: FloatArray, dt: FloatArray) -> RigidMotion:
        """This motion followed by the small turn ``w`` (rad) about the origin and shift ``dt``."""
        rot = rotation(w)
        return RigidMotion(rot @ self.rotation, rot @ self.translation + dt)

    def inverse(self) -> RigidMotion:
        """The part's placement: design frame to measured coordinates."""
        rt = self.rotation.T
        return RigidMotion(rt, -rt @ self.translation)

    def rotation_vector(self) -> FloatArray:
        """Axis times angle (rad) of :attr:`rotation`."""
        r = self.rotation
        angle = math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))
        v = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
        if angle < 1e-12:
            return 0.5 * v
        return v * angle / (2 * math.sin(angle))

    def summary(self) -> dict[str, object]:
        """The part's placement found (its inverse of this motion) for ``inspect.json``."""
        placed = self.inverse()
        return {
            "translation_mm": [float(x) for x in placed.translation],
            "rotation_vector_arcsec": [float(x) / ARCSEC for x in placed.rotation_vector()],
        }


def gauss_newton_step(
    moved: FloatArray,
    directions: FloatArray,
    deviation: FloatArray,
    mode: Register,
    shape: FloatArray | None = None,
) -> tuple[FloatArray, FloatArray]:
    """``(w, dt)``: the small motion that best cancels the ``deviation`` (mm) of the ``moved``
    points with normals ``directions`` (least squares over the degrees ``mode`` fits).

    Args:
        moved, directions, deviation: The points (n, 3), their normals, their deviations.
        mode: Which degrees are fitted.
        shape: (n, m) deviation patterns fitted alongside but not applied (the thread's
            thickness and lead, :func:`.equivalent.shape_columns`), so that the motion takes
            out only what a rigid motion explains: a uniform offset of both flanks, say, is
            not partly turned into a tilt.
    """
    cols = DEGREES[mode]
    step = np.zeros(6)
    if cols:
        jac = np.concatenate([np.cross(moved, directions), directions], axis=1)[:, cols]
        if shape is not None and shape.size:
            jac = np.concatenate([jac, -shape], axis=1)
        scale = np.maximum(np.linalg.norm(jac, axis=0), 1e-300)
        sol, *_ = np.linalg.lstsq(jac / scale, -deviation, rcond=None)
        step[list(cols)] = (sol / scale)[: len(cols)]
    return step[:3], step[3:]
