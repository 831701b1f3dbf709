"""Defaults and argument ranges of the mesh-cycle check, in a module light enough for the
command line's ``--help`` (it loads neither manifold3d nor OCP)."""

from __future__ import annotations

import os

from ..geometry.errors import ArgumentError
from ..geometry.numbers import Range
from ..parallel.processes import PROCESSES_ENV, processes_wanted

DEFAULT_TOLERANCE = 0.01  # mm: tessellation tolerance and allowed penetration
DEFAULT_STEPS = 360  # worm angle steps over one wheel pitch
MAX_STEPS = 100_000  # more would run for hours

CHECK_RANGES = {
    "steps": Range(1, MAX_STEPS),
    "tolerance": Range(0.0, 10.0, lo_open=True, unit="mm"),
    "max_backlash_arcsec": Range(0.0, unit="arcsec"),
    "phase_error_arcsec": Range(unit="arcsec"),
}
"""The ranges of :func:`rollerworm.checker.cycle.check`'s numeric arguments."""


def check_arguments(
    steps: int,
    tolerance: float,
    max_backlash_arcsec: float | None = None,
    phase_error_arcsec: float = 0.0,
    processes: int | None = None,
) -> int:
    """Check the arguments of :func:`rollerworm.checker.cycle.check` before any work.

    Returns:
        The processes the check will use (:func:`~rollerworm.parallel.processes.processes_wanted`).

    Raises:
        ArgumentError: Naming the argument (``steps`` not an integer in 1..:data:`MAX_STEPS`,
            a number out of its :data:`CHECK_RANGES` range, ``processes`` not 1 or 2, or the
            environment variable ``ROLLERWORM_PROCESSES`` not 1 or 2).
    """
    if isinstance(steps, bool) or not isinstance(steps, int):
        raise ArgumentError("steps", steps, "is not a whole number")
    CHECK_RANGES["steps"].check(steps, "steps")
    CHECK_RANGES["tolerance"].check(tolerance, "tolerance")
    if max_backlash_arcsec is not None:
        CHECK_RANGES["max_backlash_arcsec"].check(max_backlash_arcsec, "max_backlash_arcsec")
    CHECK_RANGES["phase_error_arcsec"].check(phase_error_arcsec, "phase_error_arcsec")
    try:
        return processes_wanted(processes)
    except ValueError:
        if processes is not None:
            raise ArgumentError("processes", processes, "must be 1 or 2") from None
        raise ArgumentError(
            PROCESSES_ENV, os.environ.get(PROCESSES_ENV), "must be 1 or 2"
        ) from None
