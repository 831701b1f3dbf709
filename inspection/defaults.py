"""Defaults, allowed ranges and the registration choice of ``probe-plan`` and ``inspect``, in a
module light enough for the command line's ``--help`` (no scipy, no contact analysis)."""

from __future__ import annotations

from enum import StrEnum

from ..geometry.flank_maps import DEFAULT_DEGREE, term_count
from ..geometry.numbers import Range

DEFAULT_POINTS = 60
"""Points per flank of each start and section unless stated."""
DEFAULT_MARGIN_MM = 0.5
"""Least distance of a plan point (or a scan's counted point) from a flank's edges, mm."""
DEFAULT_PROBE_RADIUS_MM = 1.0
"""A 2 mm ruby ball, the common CMM stylus for gear flanks."""
DEFAULT_FAR_MM = 1.0
"""A point farther than this from its flank after registration is not on it, mm."""

PLAN_RANGES = {
    "points": Range(term_count(DEFAULT_DEGREE), 5000),
    "margin": Range(0.0, 10.0, unit="mm"),
    "probe_radius": Range(0.0, 10.0, unit="mm"),
}
"""Allowed values of :func:`.plan.probe_plan`'s arguments (``points`` per flank: enough for the
deviation map's coefficients)."""

INSPECT_RANGES = {
    "probe_radius": Range(0.0, 10.0, unit="mm"),
    "degree": Range(0, 8),
    "margin": Range(0.0, 10.0, unit="mm"),
    "far_mm": Range(0.0, 100.0, lo_open=True, unit="mm"),
}
"""Allowed values of :func:`.inspect.inspect`'s numeric arguments."""


class Register(StrEnum):
    """Which rigid degrees of freedom of the measured part are fitted
    (:mod:`.registration`)."""

    NONE = "none"
    AXIS = "axis"
    FULL = "full"
