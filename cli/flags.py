"""Python argument -> command-line option: the one place the CLI renames the library's errors.

The library names a bad argument as a Python caller writes it
(:class:`~rollerworm.geometry.errors.ArgumentError`: ``steps 0 is out of range [1, 100000]``,
``errors["centre_distance"] 5.0 (mm) is out of range [-1, 1]``); the command line shows the
same mistake with the option the user typed (``--steps 0 is out of range [1, 100000]``,
``--error centre_distance=5 (mm) is out of range [-1, 1]``). :data:`FLAGS` holds the table,
:func:`render` the message.
"""

from __future__ import annotations

import re
from typing import Any, Protocol

FLAGS: dict[str, str] = {
    # contact (tca)
    "steps": "--steps",
    "split_shift": "--split-shift",
    "errors": "--error",
    # load
    "torque_nm": "--torque",
    "speed_rpm": "--speed",
    "roller_spin": "--roller-spin",
    "slices": "--slices",
    # machining: the fields of CuttingOptions
    "tool_diameter": "--tool-diameter",
    "stepdown": "--stepdown",
    "stock": "--stock",
    "feed": "--feed",
    "rpm": "--rpm",
    "tolerance": "--tolerance",
    # check
    "max_backlash_arcsec": "--max-backlash-arcsec",
    "phase_error_arcsec": "--phase-error-arcsec",
    "worm": "--worm",
    # explore
    "scheduler": "--scheduler",
    "workers": "--workers",
    "trials": "--trials",
    "verify": "--verify",
    "seed": "--seed",
    "batch": "--batch",
    # tolerance
    "samples": "--samples",
    "targets": "--target",
    "torque": "--torque",
    "speed": "--speed",
    # stiffness
    "points": "--points",
    "rigid": "--rigid",
    # probe-plan, inspect
    "margin": "--margin",
    "probe_radius": "--probe-radius",
    "register": "--register",
    "degree": "--map-degree",
    "far_mm": "--far",
    "measured": "--measured",
    # analyze, build, stiffness; every command writing a folder
    "phi1_deg": "--phi1",
    "stl_tolerance": "--stl-tolerance",
    "out": "--out",
}
"""Python argument -> option. One assembly error ``errors["NAME"]`` is ``--error NAME=VALUE``
(:func:`render`), one target ``targets["NAME"]`` is ``--target NAME=VALUE``; ``errors`` alone
(an unknown error name) is ``--error``."""

_ERROR_KEY = re.compile(r'(errors|targets)\["(\w+)"\]')
_KEYED = {"errors": "--error", "targets": "--target"}


class NamedProblem(Protocol):
    """What :func:`render` reads: an ``ArgumentError`` or a ``ClusterError``."""

    argument: str
    value: Any
    reason: str

    @property
    def shown_value(self) -> str: ...


def flag(argument: str) -> str:
    """The option of a Python argument (:data:`FLAGS`); one no option sets (an environment
    variable such as ``ROLLERWORM_PROCESSES``) is shown as it is."""
    return FLAGS.get(argument, argument)


def render(exc: NamedProblem) -> str:
    """The command line's message for a library error naming a Python argument.

    ``--OPTION VALUE [UNIT] REASON``; one assembly error as ``--error NAME=VALUE [UNIT]
    REASON``; an unknown assembly error name as ``--error: unknown assembly error 'NAME';
    known: ...``.
    """
    key = _ERROR_KEY.fullmatch(exc.argument)
    if key:
        return f"{_KEYED[key[1]]} {key[2]}={exc.shown_value} {exc.reason}"
    if exc.argument == "errors":
        from ..contact.errors import AssemblyErrors

        return f"--error: unknown assembly error {exc.value!r}; known: " + ", ".join(
            AssemblyErrors.names()
        )
    return f"{flag(exc.argument)} {exc.shown_value} {exc.reason}"


def message(exc: BaseException) -> str:
    """The one line the command line prints for ``exc`` (after ``rollerworm: error: ``).

    An :class:`~rollerworm.geometry.errors.ArgumentError` or a
    :class:`~rollerworm.exploration.executor.ClusterError` is :func:`render`-ed; any other
    error is its text. A multi-line text is joined by ``; ``.
    """
    from ..exploration.executor import ClusterError
    from ..geometry.errors import ArgumentError

    return one_line(render(exc) if isinstance(exc, (ArgumentError, ClusterError)) else str(exc))


def one_line(text: str) -> str:
    """``text`` on one line: its non-blank lines, stripped, joined by ``; ``."""
    return "; ".join(line.strip() for line in text.splitlines() if line.strip())
