"""One candidate of ``rollerworm explore``: design resolution and analysis, on any worker.

:func:`evaluate_trial` is the task a dask worker runs. It never raises for a design that
cannot work: a :class:`~rollerworm.geometry.errors.DesignError` (from the design rules or from
an objective) or an :class:`~rollerworm.geometry.errors.ArgumentError` (an operating point the
load analysis refuses) makes the trial *infeasible* and keeps the reason; any other exception
makes it *failed* with the exception's type and message.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from enum import StrEnum

from ..geometry.errors import ArgumentError, DesignError
from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from .objectives import Goal, TrialSettings, evaluate_goals


class Outcome(StrEnum):
    """How a trial ended (its value is what ``trials.csv`` and ``explore.json`` show)."""

    COMPLETE = "complete"
    INFEASIBLE = "infeasible"
    FAILED = "failed"


COMPLETE, INFEASIBLE, FAILED = Outcome.COMPLETE, Outcome.INFEASIBLE, Outcome.FAILED
STATES = tuple(Outcome)


@dataclass(frozen=True)
class TrialResult:
    """The outcome of one trial.

    Attributes:
        number: Trial number in the study (0-based, the order of proposal).
        params: Searched key -> value.
        state: ``"complete"``, ``"infeasible"`` (the design is refused) or ``"failed"``.
        values: One value per goal (in the goals' order) when complete, else ``None``.
        reason: Why it is infeasible or failed (the ``DesignError`` message), else ``""``.
        seconds: Wall time of the evaluation on its worker, s.
    """

    number: int
    params: dict
    state: Outcome
    values: tuple[float, ...] | None = None
    reason: str = ""
    seconds: float = 0.0

    def same_outcome(self, other: TrialResult) -> bool:
        """Same number, parameters, state, values and reason (the wall time aside)."""
        return (self.number, self.params, self.state, self.values, self.reason) == (
            other.number,
            other.params,
            other.state,
            other.values,
            other.reason,
        )


def design_params(base: DriveParams, params: dict) -> DriveParams:
    """CONFIG's parameters with the searched values set."""
    return base.replace(**params)


def evaluate_trial(
    number: int, base: DriveParams, params: dict, goals: tuple[Goal, ...], settings: TrialSettings
) -> TrialResult:
    """Resolve the design of one candidate and compute its objectives.

    Args:
        number: Trial number.
        base: CONFIG's parameters.
        params: Searched key -> value of this candidate.
        goals: The objectives.
        settings: Their operating point.

    Returns:
        The :class:`TrialResult`; infeasible with the reason for a refused design or a
        non-finite objective, failed for any other exception.
    """
    started = time.perf_counter()

    def result(state, values=None, reason=""):
        return TrialResult(
            number, dict(params), state, values, reason, round(time.perf_counter() - started, 4)
        )

    try:
        design = resolve(design_params(base, params))
        values = evaluate_goals(design, goals, settings)
    except (DesignError, ArgumentError) as exc:  # a design or an operating point refused
        return result(INFEASIBLE, reason=str(exc))
    except Exception as exc:  # noqa: BLE001 - the trial records it; the search goes on
        return result(FAILED, reason=f"{type(exc).__name__}: {exc}")
    bad = [g.name for g, v in zip(goals, values) if not math.isfinite(v)]
    if bad:
        return result(INFEASIBLE, reason=f"objective {bad[0]} is not finite for this design")
    return result(COMPLETE, values)
