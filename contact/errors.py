"""Assembly errors of the drive: six named deviations from the nominal placement, with ranges.

The names are fixed (users and CI scripts rely on them). All are given in the worm's fixed
frame ``Sn`` (worm axis ``z_n``, wheel axis parallel to ``y_n`` through ``(a, 0, 0)``);
``docs/model.md`` section 10 derives how each one moves the wheel and its rollers.

The two roller errors (:data:`PER_ROLLER`) may also be given per roller: a sequence of one
value per roller, ``roller_01`` first (each cam follower's own diameter deviation, each pin
hole's own pitch error). Its length is checked against the wheel by
:func:`rollerworm.contact.tca.check_errors`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..geometry.errors import ArgumentError
from ..geometry.numbers import Range, number_problem

ErrorValue = float | tuple[float, ...]
"""One assembly error's value: a number, or (:data:`PER_ROLLER`) one number per roller."""
PER_ROLLER = ("roller_radius", "roller_index")
"""The errors that may be given per roller."""


def _plain(value: ErrorValue) -> float | list[float]:
    """A value as JSON writes it: a float, or a per-roller list of floats."""
    return [float(v) for v in value] if isinstance(value, tuple) else float(value)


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
        roller_radius: Every roller's radius is ``R + value``, mm (the worm is unchanged); or
            per roller, a tuple of Z2 values (``roller_01`` first). Range [-0.5, 0.5] mm.
        roller_index: Roller 01 alone sits this much ahead on the wheel, arcsec; or per roller,
            a tuple of Z2 values, each roller that much ahead of its nominal place (``roller_01``
            first). Range [-600, 600] arcsec.
    """

    centre_distance: float = _e(
        "mm", 1.0, "wheel axis moved along x_n, + = farther from the worm axis"
    )
    shaft_angle: float = _e("arcmin", 60.0, "wheel axis turned about x_n: axes at 90 deg + value")
    worm_axial: float = _e("mm", 1.0, "worm moved along its axis, + = +z_n")
    wheel_axial: float = _e("mm", 1.0, "wheel moved along its axis, + = rollers withdraw")
    roller_radius: ErrorValue = _e(
        "mm", 0.5, "every roller radius R + value (worm unchanged); or a list, one per roller"
    )
    roller_index: ErrorValue = _e(
        "arcsec", 600.0, "roller 01 alone placed this much ahead; or a list, one per roller"
    )

    @classmethod
    def names(cls) -> tuple[str, ...]:
        """The error names, in declaration order."""
        return tuple(f.name for f in dataclasses.fields(cls))

    @classmethod
    def unit(cls, name: str) -> str:
        """Unit of error ``name`` (``"mm"``, ``"arcmin"`` or ``"arcsec"``)."""
        return str(_FIELDS[name].metadata["unit"])

    @classmethod
    def doc(cls, name: str) -> str:
        """One line on what error ``name`` moves."""
        return str(_FIELDS[name].metadata["doc"])

    @classmethod
    def limit(cls, name: str) -> float:
        """Largest allowed ``|value|`` of error ``name``, in its unit."""
        return float(_FIELDS[name].metadata["limit"])

    @property
    def is_zero(self) -> bool:
        """Every error is zero (the nominal drive)."""
        return not any(np.any(getattr(self, n)) for n in self.names())

    def as_dict(self) -> dict[str, float | list[float]]:
        """Name -> value in its unit (every name; a per-roller error as a list)."""
        return {n: _plain(getattr(self, n)) for n in self.names()}

    def text(self) -> str:
        """The errors applied, as the commands print them: ``centre_distance=0.02, roller_radius
        =-0.005 (roller_05)``; ``"none"`` for the nominal drive. A per-roller error names its
        rollers when at most three differ from zero, else gives its range (or its one value)."""
        parts = []
        for name in self.names():
            value = getattr(self, name)
            if not isinstance(value, tuple):
                if value:
                    parts.append(f"{name}={value:g}")
                continue
            nonzero = [(k, v) for k, v in enumerate(value) if v]
            if nonzero and len(set(value)) == 1:
                parts.append(f"{name}={value[0]:g} on every roller")
            elif len(nonzero) <= 3:
                parts += [f"{name}={v:g} (roller_{k + 1:02d})" for k, v in nonzero]
            else:
                parts.append(f"{name} per roller {min(value):g} to {max(value):g}")
        return ", ".join(parts) or "none"

    def per_roller(self, name: str, z2: int) -> NDArray[np.float64]:
        """Error ``name`` (one of :data:`PER_ROLLER`) of each roller, ``roller_01`` first, in its
        unit: a scalar radius error is every roller's, a scalar index error roller 01's alone.

        Raises:
            ArgumentError: Naming ``errors["NAME"]`` when a per-roller form has not ``z2``
                values.
        """
        value = getattr(self, name)
        if isinstance(value, tuple):
            if len(value) != z2:
                raise ArgumentError(
                    error_argument(name),
                    value,
                    f"has {len(value)} values; the wheel has {z2} rollers (give one value, or "
                    f"one per roller)",
                    f"({AssemblyErrors.unit(name)})",
                    ",".join(f"{v:g}" for v in value),
                )
            return np.array(value, float)
        if name == "roller_radius":
            return np.full(z2, float(value))
        return np.where(np.arange(z2) == 0, float(value), 0.0)

    def replace(self, **changes: ErrorValue) -> AssemblyErrors:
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


def check_error(name: str, value: Any) -> ErrorValue:
    """Validate one assembly error value (:data:`ERROR_RANGES`).

    Args:
        name: Error name (one of :meth:`AssemblyErrors.names`).
        value: The value in the error's unit (a number, or the text of a number); for the
            errors of :data:`PER_ROLLER` also a sequence of them, or their text separated by
            commas (``"0.002,0,-0.001"``), one per roller.

    Returns:
        The value as a float, or a per-roller value as a tuple of floats.

    Raises:
        ArgumentError: Naming ``errors`` when the name is unknown (``value`` is the name), or
            ``errors["NAME"]`` when a value is not a finite number inside its range, or a list
            is given for an error that takes one value; one line, e.g.
            ``errors["centre_distance"] 1000.0 (mm) is out of range [-1, 1]``.
    """
    if name not in _FIELDS:
        raise ArgumentError(
            "errors", name, "is not an assembly error; known: " + ", ".join(_FIELDS)
        )
    allowed = ERROR_RANGES[name]
    items = _items(value)
    if items is not None:
        if name not in PER_ROLLER:
            raise ArgumentError(
                error_argument(name),
                value,
                "takes one value (only " + " and ".join(PER_ROLLER) + " take one per roller)",
                f"({allowed.unit})",
                str(value),
            )
        if not items:
            raise ArgumentError(error_argument(name), value, "has no values", f"({allowed.unit})")
        out = []
        for k, item in enumerate(items):
            x, reason = number_problem(item, allowed)
            if reason is not None:
                raise ArgumentError(
                    error_argument(name),
                    item,
                    f"{reason} (the value of roller_{k + 1:02d})",
                    f"({allowed.unit})",
                    str(item),
                )
            out.append(x)
        return tuple(out)
    x, reason = number_problem(value, allowed)
    if reason is not None:
        raise ArgumentError(error_argument(name), value, reason, f"({allowed.unit})", str(value))
    return x


def _items(value: Any) -> list[Any] | None:
    """The values of a per-roller form (a sequence, or text with commas), or ``None``."""
    if isinstance(value, str):
        text = value.strip()
        if text.startswith("[") and text.endswith("]"):
            text = text[1:-1]
            return [t.strip() for t in text.split(",")] if text.strip() else []
        return [t.strip() for t in text.split(",")] if "," in text else None
    if isinstance(value, (list, tuple, np.ndarray)):
        return list(value)
    return None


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
    checked: dict[str, Any] = {n: check_error(n, v) for n, v in values.items()}
    return AssemblyErrors(**checked)
