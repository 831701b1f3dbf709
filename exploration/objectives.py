"""The objectives ``rollerworm explore`` can optimise, by name (the documented registry).

Each objective maps a resolved design to one number. Those that share an expensive
intermediate (the contact lines over a pitch, the load analysis) compute it once per trial
through :class:`Measures`.

==========================  =====  ========  ============================================
name                        unit   default   definition
==========================  =====  ========  ============================================
``rollers_in_mesh_min``     --     max       fewest rollers in mesh (either flank) over one
                                             wheel pitch, 360 worm angles
                                             (:func:`~rollerworm.geometry.meshing.rollers_in_mesh_over_pitch`)
``lubrication_angle_mean``  deg    max       arc-length weighted mean lubrication angle over
                                             every active contact line at :data:`N_PHI1`
                                             worm angles spread over one pitch
``induced_curvature_max``   1/mm   min       largest induced normal curvature on those lines
``worm_length``             mm     min       the resolved worm length (rule or CONFIG)
``backlash_sensitivity``    --     min       ``rollerworm.contact.sensitivity.sensitivity(design)
                                             .max_backlash_sensitivity``
``hertz_pressure_max``      MPa    min       ``rollerworm.load.analysis.load_analysis(design,
                                             torque, speed).hertz_pressure_max_mpa``
``film_parameter_min``      --     max       ``... .film_parameter_min`` (same call)
==========================  =====  ========  ============================================

The lubrication angle and the induced curvature are those of
:mod:`rollerworm.geometry.performance` (``docs/model.md`` section 4), with the roller fixed on
the wheel as in the seed paper. The last three call the contact and load subsystems,
imported when a trial first needs them. The load objectives need ``--torque`` and ``--speed``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..geometry.choices import RollerSpin
from ..geometry.design import Design
from ..geometry.errors import DesignError
from ..geometry.meshing import rollers_in_mesh_over_pitch
from ..geometry.performance import analyze_mesh

N_PHI1 = 8
"""Worm angles, evenly spread over one wheel pitch, at which the contact lines are analysed."""

DIRECTIONS: dict[str, Literal["maximize", "minimize"]] = {"max": "maximize", "min": "minimize"}


@dataclass(frozen=True)
class TrialSettings:
    """Operating point of the objectives that need one.

    Attributes:
        torque_nm: Wheel output torque, N m (load objectives only).
        speed_rpm: Worm speed, rpm (load objectives only).
        roller_spin: ``"fixed"`` (the paper's model) or ``"rolling"``.
    """

    torque_nm: float | None = None
    speed_rpm: float | None = None
    roller_spin: str = RollerSpin.FIXED


class Measures:
    """The quantities of one design that objectives read, each computed on first use."""

    def __init__(self, design: Design, settings: TrialSettings):
        self.design = design
        self.settings = settings

    @functools.cached_property
    def analyses(self):
        """:func:`~rollerworm.geometry.performance.analyze_mesh` at :data:`N_PHI1` worm angles."""
        pitch = 2 * math.pi / self.design.z1
        return [
            analyze_mesh(self.design, pitch * k / N_PHI1, self.settings.roller_spin)
            for k in range(N_PHI1)
        ]

    @functools.cached_property
    def lines(self):
        """Every active contact line of :attr:`analyses`."""
        return [line for analysis in self.analyses for line in analysis.lines]

    @functools.cached_property
    def load(self):
        """The load analysis at the settings' torque and speed (issue 15's module)."""
        from ..load.analysis import load_analysis

        return load_analysis(
            self.design,
            self.settings.torque_nm,
            self.settings.speed_rpm,
            errors=None,
            roller_spin=self.settings.roller_spin,
        )

    @functools.cached_property
    def sensitivity(self):
        """The assembly-error sensitivity (issue 13's module)."""
        from ..contact.sensitivity import sensitivity

        return sensitivity(self.design)


def _lubrication_angle_mean(m: Measures) -> float:
    total = weight = 0.0
    for line in m.lines:
        length = float(np.linalg.norm(np.diff(line.points, axis=0), axis=-1).sum())
        if length > 0:
            total += line.mean("lubrication_angle") * length
            weight += length
    return total / weight if weight > 0 else float("nan")


def _induced_curvature_max(m: Measures) -> float:
    return max(
        (float(line.values["induced_curvature"].max()) for line in m.lines if line.u.size),
        default=float("nan"),
    )


@dataclass(frozen=True)
class Objective:
    """One registered objective.

    Attributes:
        name: Its name on the command line.
        unit: Unit of its value (``""``: dimensionless).
        direction: Default direction, ``"max"`` or ``"min"``.
        label: Axis label.
        compute: Design measures -> value.
        needs_load: Needs ``--torque`` and ``--speed``.
    """

    name: str
    unit: str
    direction: str
    label: str
    compute: Callable[[Measures], float]
    needs_load: bool = False


OBJECTIVES = {
    o.name: o
    for o in (
        Objective(
            "rollers_in_mesh_min",
            "",
            "max",
            "fewest rollers in mesh",
            lambda m: float(rollers_in_mesh_over_pitch(m.design).min),
        ),
        Objective(
            "lubrication_angle_mean",
            "deg",
            "max",
            "mean lubrication angle",
            _lubrication_angle_mean,
        ),
        Objective(
            "induced_curvature_max",
            "1/mm",
            "min",
            "largest induced curvature",
            _induced_curvature_max,
        ),
        Objective("worm_length", "mm", "min", "worm length", lambda m: float(m.design.worm_length)),
        Objective(
            "backlash_sensitivity",
            "",
            "min",
            "largest backlash sensitivity",
            lambda m: float(m.sensitivity.max_backlash_sensitivity),
        ),
        Objective(
            "hertz_pressure_max",
            "MPa",
            "min",
            "largest Hertz pressure",
            lambda m: float(m.load.hertz_pressure_max_mpa),
            needs_load=True,
        ),
        Objective(
            "film_parameter_min",
            "",
            "max",
            "smallest film parameter",
            lambda m: float(m.load.film_parameter_min),
            needs_load=True,
        ),
    )
}

DEFAULT_OBJECTIVES = (
    "rollers_in_mesh_min:max",
    "lubrication_angle_mean:max",
    "induced_curvature_max:min",
)


@dataclass(frozen=True)
class Goal:
    """An objective with the direction of this search.

    Attributes:
        name: Objective name (a key of :data:`OBJECTIVES`).
        direction: ``"max"`` or ``"min"``.
    """

    name: str
    direction: str

    @property
    def objective(self) -> Objective:
        return OBJECTIVES[self.name]

    @property
    def label(self) -> str:
        """Axis label with unit and direction: ``mean lubrication angle (deg), max``."""
        o = self.objective
        return f"{o.label}{f' ({o.unit})' if o.unit else ''}, {self.direction}"

    @property
    def text(self) -> str:
        """``name:direction``, as on the command line."""
        return f"{self.name}:{self.direction}"


def parse_goals(texts, settings: TrialSettings) -> tuple[Goal, ...]:
    """Check ``--objective NAME[:max|min]`` options (default :data:`DEFAULT_OBJECTIVES`).

    Args:
        texts: The option values (empty: the defaults).
        settings: The operating point; load objectives need its torque and speed.

    Returns:
        The goals, in the given order.

    Raises:
        DesignError: Naming ``--objective`` (unknown name or direction, repeated objective)
            or ``--torque`` / ``--speed`` (needed and not given).
    """
    goals: list[Goal] = []
    for text in texts or DEFAULT_OBJECTIVES:
        name, sep, direction = text.partition(":")
        name = name.strip()
        if name not in OBJECTIVES:
            raise DesignError(
                f"--objective {text!r}: unknown objective {name!r}; use one of "
                f"{', '.join(OBJECTIVES)}",
                "--objective",
            )
        objective = OBJECTIVES[name]
        direction = direction.strip() if sep else objective.direction
        if direction not in DIRECTIONS:
            raise DesignError(
                f"--objective {text!r}: direction {direction!r} is not max or min", "--objective"
            )
        if any(g.name == name for g in goals):
            raise DesignError(f"--objective {name} is given twice", "--objective")
        if objective.needs_load:
            for option, value in (
                ("--torque", settings.torque_nm),
                ("--speed", settings.speed_rpm),
            ):
                if value is None:
                    raise DesignError(f"objective {name} needs {option}", option)
        goals.append(Goal(name, direction))
    return tuple(goals)


def evaluate_goals(design: Design, goals, settings: TrialSettings) -> tuple[float, ...]:
    """The value of every goal's objective for one resolved design (in the goals' order)."""
    measures = Measures(design, settings)
    return tuple(goal.objective.compute(measures) for goal in goals)
