"""The one check of a user-given number: finite and inside a range, or a one-line error.

:class:`Range` is one allowed interval with its unit and reason; each subsystem keeps its
arguments' ranges in one table of them (``contact.tca.TCA_RANGES``, ``load.analysis.LOAD_RANGES``,
``machining.options.CUTTING_RANGES``), which its library checks and the command line both use.

Two front ends share :func:`number_problem`:

* :func:`checked_argument` raises :class:`~rollerworm.geometry.errors.ArgumentError` naming a
  Python argument (``steps``, ``errors["centre_distance"]``): the library's checks;
* :func:`checked_number` raises :class:`~rollerworm.geometry.errors.DesignError` with a
  ``shown`` prefix: command-line options that belong to no library function (``--phi1``,
  ``--tolerance`` of ``check``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from .errors import ArgumentError, DesignError


@dataclass(frozen=True)
class Range:
    """An allowed interval of a number, its unit and why its bound is there.

    Attributes:
        lo: Smallest allowed value (``None``: unbounded).
        hi: Largest allowed value (``None``: unbounded).
        lo_open: ``lo`` itself is not allowed.
        hi_open: ``hi`` itself is not allowed.
        unit: Unit shown after the value (``""``: none).
        why: Reason appended to an out-of-range message, e.g. ``"at most 2R"``.
    """

    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    unit: str = ""
    why: str = ""

    def contains(self, x: float) -> bool:
        """``x`` (a finite float) lies inside the range."""
        too_low = self.lo is not None and (x <= self.lo if self.lo_open else x < self.lo)
        too_high = self.hi is not None and (x >= self.hi if self.hi_open else x > self.hi)
        return not (too_low or too_high)

    def text(self) -> str:
        """The interval as shown in messages, e.g. ``"(0, 1e+07]"``, ``"[-1, inf)"``."""
        left = "(" if self.lo_open else "["
        lo_s = "-inf" if self.lo is None else f"{self.lo:g}"
        hi_s = "inf)" if self.hi is None else f"{self.hi:g}{')' if self.hi_open else ']'}"
        return f"{left}{lo_s}, {hi_s}"

    def check(self, value: Any, argument: str) -> float:
        """``value`` as a float inside the range, or an :class:`ArgumentError` naming
        ``argument``."""
        return checked_argument(value, argument, self)


def number_problem(value: Any, allowed: Range) -> tuple[float, str | None]:
    """``(float(value), None)`` when ``value`` is a finite number inside ``allowed``.

    Otherwise ``(nan, reason)``: ``"is not a number"``, ``"must be a finite number"`` or
    ``"is out of range [lo, hi] (why)"``, the end of a one-line message.
    """
    if isinstance(value, bool):
        return math.nan, "is not a number"
    try:
        x = float(value)
    except (TypeError, ValueError, OverflowError):
        return math.nan, "is not a number"
    if not math.isfinite(x):
        return math.nan, "must be a finite number"
    if not allowed.contains(x):
        return math.nan, (
            f"is out of range {allowed.text()}" + (f" ({allowed.why})" if allowed.why else "")
        )
    return x, None


def checked_argument(
    value: Any, argument: str, allowed: Range, *, value_text: str | None = None
) -> float:
    """``value`` as a float, checked finite and inside ``allowed``, for a library argument.

    Args:
        value: The number, or the text of one.
        argument: The Python argument as a caller writes it (``steps``, ``options.feed``).
        allowed: The range, its unit and reason.
        value_text: How the value is shown (default its ``repr``).

    Returns:
        The value, a float.

    Raises:
        ArgumentError: Naming ``argument``, the value (and unit) and the reason.
    """
    x, reason = number_problem(value, allowed)
    if reason is not None:
        raise ArgumentError(argument, value, reason, allowed.unit, value_text=value_text)
    return x


def checked_number(
    value: Any,
    name: str,
    lo: float | None = None,
    hi: float | None = None,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
    unit: str = "",
    why: str = "",
    shown: str | None = None,
) -> float:
    """``value`` as a float, checked finite and inside ``lo``..``hi``, or a DesignError.

    Args:
        value: The number, or the text of one.
        name: The parameter named by the error (``DesignError.parameter``).
        lo: Smallest allowed value (``None``: unbounded).
        hi: Largest allowed value (``None``: unbounded).
        lo_open: ``lo`` itself is not allowed.
        hi_open: ``hi`` itself is not allowed.
        unit: Unit shown after the value.
        why: Reason appended to an out-of-range message, e.g. ``"at most 2R"``.
        shown: How the value is shown at the start of the message (default
            ``"NAME VALUE UNIT"``).

    Returns:
        The value, a float.

    Raises:
        DesignError: When the value is not a number, not finite or out of range; one line
            naming ``name``, the value and the allowed range.
    """
    if shown is None:
        shown = f"{name} {value!r}{' ' + unit if unit else ''}"
    x, reason = number_problem(value, Range(lo, hi, lo_open, hi_open, unit, why))
    if reason is not None:
        raise DesignError(f"{shown} {reason}", name)
    return x
