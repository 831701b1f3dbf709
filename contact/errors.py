"""Assembly errors of the drive: six named deviations from the nominal placement, with ranges.

The names are fixed (users and CI scripts rely on them). All are given in the worm's fixed
frame ``Sn`` (worm axis ``z_n``, wheel axis parallel to ``y_n`` through ``(a, 0, 0)``);
``docs/model.md`` section 10 derives how each one moves the wheel and its rollers.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from ..geometry.errors import ArgumentError
from ..geometry.numbers import Range, number_problem


def _e(unit: str, limit: float, doc: str) -> Any:
    """Field of an assembly error: default 0, allowed range ``[-limit, limit]`` in ``unit``."""
    return field(default=0.0, metadata=dict(unit=unit, limit=limit, doc=doc))


@dataclass(frozen=True)
class AssemblyErrors:
    """Deviations of the real assembly from the nominal drive (all 0: the nominal drive).

    Attributes:
        centre_distance: The wheel axis moved along ``x_n``, mm; + = farther from the worm axis.
            Range [-1, 1] mm.
        shaft_angle: The wheel axis turned about ``x_n`` (the common perpendicular), arcmin; the
            angle between the axes is 90 deg + value. Range [-60, 60] arcmin.
        worm_axial: The worm moved along its axis, mm; + = ``+z_n``. Range [-1, 1] mm.
        wheel_axial: The wheel moved along its own axis, mm; + = away from the worm axis (the
            rollers withdraw). Range [-1, 1] mm.
        roller_radius: Every roller's radius is ``R + value``, mm (the worm is unchanged).
            Range [-0.5, 0.5] mm.
        roller_index: Roller 01 alone sits this much ahead on the wheel, arcsec.
            Range [-600, 600] arcsec.
    """

    centre_distance: float = _e(
        "mm", 1.0, "wheel axis moved along x_n, + = farther from the worm axis"
    )
    shaft_angle: float = _e("arcmin", 60.0, "wheel axis turned about x_n: axes at 90 deg + value")
    worm_axial: float = _e("mm", 1.0, "worm moved along its axis, + = +z_n")
    wheel_axial: float = _e("mm", 1.0, "wheel moved along its axis, + = rollers withdraw")
    roller_radius: float = _e("mm", 0.5, "every roller radius R + value (worm unchanged)")
    roller_index: float = _e("arcsec", 600.0, "roller 01 alone placed this much ahead")

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The error names, in declaration order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    @classmethod
    def unit(cls, name: str) -> str:
        """Unit of error ``name`` (``"mm"``, ``"arcmin"`` or ``"arcsec"``)."""
        return str(_FIELDS[name].metadata["unit"])

    @classmethod
    def limit(cls, name: str) -> float:
        """Largest allowed ``|value|`` of error ``name``, in its unit."""
        return float(_FIELDS[name].metadata["limit"])

    @property
    def is_zero(self) -> bool:
        """Every error is zero (the nominal drive)."""
        return not any(getattr(self, n) for n in self.names())

    def as_dict(self) -> dict[str, float]:
        """Name -> value in its unit (every name)."""
        return {n: float(getattr(self, n)) for n in self.names()}

    def replace(self, **changes: float) -> AssemblyErrors:
        """Copy with ``changes`` applied and validated."""
        return errors_from_mapping({**self.as_dict(), **changes})


_FIELDS = {f.name: f for f in dataclasses.fields(AssemblyErrors)}

ERROR_RANGES: dict[str, Range] = {
    n: Range(-AssemblyErrors.limit(n), AssemblyErrors.limit(n), unit=AssemblyErrors.unit(n))
    for n in AssemblyErrors.names()
}
"""Allowed value of each assembly error, in its unit: ``[-limit, limit]``."""

ErrorsArgument = Mapping[str, Any] | AssemblyErrors | None
"""What the library takes as ``errors``: name -> value, an :class:`AssemblyErrors` or ``None``."""


def error_argument(name: str) -> str:
    """How a caller writes the assembly error ``name``: ``errors["centre_distance"]``."""
    return f'errors["{name}"]'


def check_error(name: str, value: Any) -> float:
    """Validate one assembly error value (:data:`ERROR_RANGES`).

    Args:
        name: Error name (one of :meth:`AssemblyErrors.names`).
        value: The value in the error's unit (a number, or the text of a number).

    Returns:
        The value as a float.

    Raises:
        ArgumentError: Naming ``errors`` when the name is unknown (``value`` is the name), or
            ``errors["NAME"]`` when the value is not a finite number inside its range; one
            line, e.g. ``errors["centre_distance"] 1000.0 (mm) is out of range [-1, 1]``.
    """
    if name not in _FIELDS:
        raise ArgumentError(
            "errors", name, "is not an assembly error; known: " + ", ".join(_FIELDS)
        )
    allowed = ERROR_RANGES[name]
    x, reason = number_problem(value, allowed)
    if reason is not None:
        raise ArgumentError(error_argument(name), value, reason, f"({allowed.unit})", str(value))
    return x


def errors_from_mapping(values: ErrorsArgument) -> AssemblyErrors:
    """Validated :class:`AssemblyErrors` from a name -> value mapping (missing names are 0).

    An :class:`AssemblyErrors` or ``None`` (no errors) passes through.

    Raises:
        ArgumentError: As :func:`check_error`.
    """
    if values is None:
        return AssemblyErrors()
    if isinstance(values, AssemblyErrors):
        return values
    return AssemblyErrors(**{n: check_error(n, v) for n, v in values.items()})
