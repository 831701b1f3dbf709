"""Parameter studies of the meshing quantities (the paper's Fig. 10-13; the CLI's ``sweep``).

For each value of one design key the drive is re-resolved with every other key unchanged,
the mesh is analysed at a reference worm angle, and each pair's quantities are averaged over
its active contact line (arc-length weighted, as the paper plots "the mean on the
instantaneous contact line"). A value whose design raises
:class:`~rollerworm.geometry.errors.DesignError` is kept as an infeasible point with the reason.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

from .choices import Flank, RollerSpin
from .errors import DesignError
from .params import DriveParams
from .performance import QUANTITIES, analyze_mesh, check_analysis_inputs, pair_label
from .rules import resolve

PAPER_PARAMETERS = ("roller_radius", "throat_coefficient", "centre_distance", "roller_count")
"""Keys the paper studies (sections 3.2-3.5); any other numeric key may be swept too."""


def numeric_keys() -> dict[str, type]:
    """Design keys a study can vary: name -> ``int`` or ``float``."""
    return {
        f.name: f.metadata["kind"]
        for f in dataclasses.fields(DriveParams)
        if f.metadata["kind"] in (int, float)
    }


@dataclass(frozen=True)
class PairMean:
    """One pair's quantities averaged over its active contact line on one flank.

    Attributes:
        pair: 1 = entry ... ``n_pairs`` = exit.
        label: ``"entry"``, ``"pair k"`` or ``"exit"``.
        flank: ``"A"`` or ``"B"``.
        phi2: Wheel angle of the roller, rad.
        means: Mapping of :data:`~rollerworm.geometry.performance.QUANTITIES` to the mean.
    """

    pair: int
    label: str
    flank: Flank
    phi2: float
    means: dict[str, float]


@dataclass(frozen=True)
class StudyPoint:
    """Result of one swept value.

    Attributes:
        value: Value of the swept key.
        feasible: ``False`` when the design raised :class:`DesignError`.
        reason: The error message of an infeasible point, else ``""``.
        n_pairs: Rollers in mesh at the reference angle (0 when infeasible).
        pairs: Per pair and flank means (empty when infeasible).
    """

    value: float | int
    feasible: bool
    reason: str
    n_pairs: int
    pairs: tuple[PairMean, ...]


@dataclass(frozen=True)
class StudyResult:
    """A parameter study.

    Attributes:
        param: Swept key.
        phi1: Reference worm angle, rad.
        roller_spin: ``"fixed"`` or ``"rolling"``.
        points: One :class:`StudyPoint` per value, in the given order.
    """

    param: str
    phi1: float
    roller_spin: RollerSpin
    points: tuple[StudyPoint, ...]


def evaluate_point(
    params: DriveParams,
    name: str,
    value: float,
    phi1: float = 0.0,
    roller_spin: str = RollerSpin.FIXED,
) -> StudyPoint:
    """Resolve the design with ``name = value`` and average each pair's quantities.

    Args:
        params: Base parameters.
        name: Key to change.
        value: Its value.
        phi1: Reference worm angle, rad.
        roller_spin: ``"fixed"`` or ``"rolling"``.

    Returns:
        The :class:`StudyPoint`; infeasible (with the reason) when the design is refused.
    """
    try:
        design = resolve(params.replace(**{name: value}))
    except DesignError as exc:
        return StudyPoint(value, False, str(exc), 0, ())
    analysis = analyze_mesh(design, phi1, roller_spin)
    pairs = tuple(
        PairMean(
            line.pair,
            pair_label(line.pair, analysis.n_pairs),
            line.flank,
            line.phi2,
            {q: line.mean(q) for q in QUANTITIES},
        )
        for line in analysis.lines
    )
    return StudyPoint(value, True, "", analysis.n_pairs, pairs)


def _evaluate(job: tuple[DriveParams, str, float, float, str]) -> StudyPoint:
    return evaluate_point(*job)


def run_study(
    params: DriveParams,
    name: str,
    values: Sequence[float],
    phi1: float = 0.0,
    roller_spin: str = RollerSpin.FIXED,
    workers: int | None = None,
    progress: Callable[[], None] | None = None,
) -> StudyResult:
    """Evaluate every value of a parameter study.

    Resolving a design (its length rule and undercut checks) dominates the cost, so points
    run in parallel processes (``fork``) when there are several.

    Args:
        params: Base parameters.
        name: Swept key (see :data:`PAPER_PARAMETERS`).
        values: Values of ``name``.
        phi1: Reference worm angle, rad.
        roller_spin: ``"fixed"`` or ``"rolling"``.
        workers: Processes; default ``os.cpu_count()``; 1 runs in this process.
        progress: Called once per finished point (e.g. a progress bar update).

    Returns:
        The :class:`StudyResult` with the points in the order of ``values``.

    Raises:
        DesignError: ``name`` is not a numeric key, no values were given, or ``phi1`` /
            ``roller_spin`` is invalid (checked before any point is evaluated); the
            parameter named is the argument's.
    """
    if name not in numeric_keys():
        raise DesignError(
            f"name {name!r} is not a numeric design key; use one of {', '.join(numeric_keys())}",
            "name",
        )
    check_analysis_inputs(phi1, roller_spin)
    if not values:
        raise DesignError("values is empty", "values")
    jobs = [(params, name, v, phi1, roller_spin) for v in values]
    workers = min(len(jobs), workers or os.cpu_count() or 1)
    results: list[StudyPoint] = []
    if workers <= 1:
        for job in jobs:
            results.append(_evaluate(job))
            if progress:
                progress()
    else:
        import multiprocessing

        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")) as pool:
            for point in pool.map(_evaluate, jobs):
                results.append(point)
                if progress:
                    progress()
    return StudyResult(name, float(phi1), RollerSpin(roller_spin), tuple(results))
