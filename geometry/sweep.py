"""Parameter studies of the meshing quantities (the paper's Fig. 10-13).

For each value of one design key the drive is re-resolved with every other key unchanged,
the mesh is analysed at a reference worm angle, and each pair's quantities are averaged over
its active contact line (arc-length weighted, as the paper plots "the mean on the
instantaneous contact line"). A value whose design raises
:class:`~rollerworm.geometry.errors.DesignError` is kept as an infeasible point with the reason.
"""

from __future__ import annotations

import dataclasses
import math
import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import Callable, Sequence

from .design import resolve
from .errors import DesignError
from .params import DriveParams
from .performance import QUANTITIES, analyze_mesh, check_mesh_options, pair_label

PAPER_PARAMETERS = ("roller_radius", "throat_coefficient", "centre_distance", "roller_count")
"""Keys the paper studies (sections 3.2-3.5); any other numeric key may be swept too."""


def _kind(name: str):
    fields = {f.name: f for f in dataclasses.fields(DriveParams)}
    if name not in fields or fields[name].metadata["kind"] not in (int, float):
        numeric = [k for k, f in fields.items() if f.metadata["kind"] in (int, float)]
        raise DesignError(f"--param {name!r} is not a numeric design key; use one of "
                          f"{', '.join(numeric)}", "--param")
    return fields[name].metadata["kind"]


def parse_values(text: str, name: str) -> tuple[float | int, ...]:
    """Parse ``--values``: ``start:stop:step`` (stop included) or a comma list.

    Args:
        text: The option text, e.g. ``"5:11:1"`` or ``"20,25,30"``.
        name: The swept key; integer keys (``roller_count``) need integer values.

    Returns:
        The values in the given order, ``int`` for integer keys, else ``float``.

    Raises:
        DesignError: Naming ``--values`` for bad syntax, a non-positive step, an empty or
            over-long (> 1000) range, or non-integers for an integer key; naming ``--param``
            for an unknown key.
    """
    kind = _kind(name)

    def number(s: str) -> float:
        try:
            x = float(s)
        except ValueError:
            raise DesignError(f"--values {text!r}: {s.strip()!r} is not a number", "--values") from None
        if not math.isfinite(x):
            raise DesignError(f"--values {text!r}: {s.strip()!r} is not finite", "--values")
        return x

    parts = text.split(":")
    if len(parts) == 3:
        start, stop, step = (number(s) for s in parts)
        if step <= 0 or stop < start:
            raise DesignError(f"--values {text!r}: needs start <= stop and step > 0", "--values")
        count = math.floor((stop - start) / step + 1e-9) + 1
        if count > 1000:
            raise DesignError(f"--values {text!r} gives {count} values (at most 1000)", "--values")
        values = [start + k * step for k in range(count)]
    elif len(parts) == 1 and text.strip():
        values = [number(s) for s in text.split(",")]
    else:
        raise DesignError(f"--values {text!r}: use start:stop:step or a comma list", "--values")
    if kind is int:
        if any(abs(v - round(v)) > 1e-9 for v in values):
            raise DesignError(f"--values {text!r}: {name} needs integers", "--values")
        return tuple(int(round(v)) for v in values)
    return tuple(round(v, 12) for v in values)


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
    flank: str
    phi2: float
    means: dict


@dataclass(frozen=True)
class SweepPoint:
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
class SweepResult:
    """A parameter study.

    Attributes:
        param: Swept key.
        phi1: Reference worm angle, rad.
        roller_spin: ``"fixed"`` or ``"rolling"``.
        points: One :class:`SweepPoint` per value, in the given order.
    """

    param: str
    phi1: float
    roller_spin: str
    points: tuple[SweepPoint, ...]


def evaluate_point(params: DriveParams, name: str, value, phi1: float = 0.0,
                   roller_spin: str = "fixed") -> SweepPoint:
    """Resolve the design with ``name = value`` and average each pair's quantities.

    Args:
        params: Base parameters.
        name: Key to change.
        value: Its value.
        phi1: Reference worm angle, rad.
        roller_spin: ``"fixed"`` or ``"rolling"``.

    Returns:
        The :class:`SweepPoint`; infeasible (with the reason) when the design is refused.
    """
    try:
        design = resolve(params.replace(**{name: value}))
    except DesignError as exc:
        return SweepPoint(value, False, str(exc), 0, ())
    analysis = analyze_mesh(design, phi1, roller_spin)
    pairs = tuple(PairMean(line.pair, pair_label(line.pair, analysis.n_pairs), line.flank,
                           line.phi2, {q: line.mean(q) for q in QUANTITIES})
                  for line in analysis.lines)
    return SweepPoint(value, True, "", analysis.n_pairs, pairs)


def _evaluate(job):
    return evaluate_point(*job)


def run_sweep(params: DriveParams, name: str, values: Sequence, phi1: float = 0.0,
              roller_spin: str = "fixed", workers: int | None = None,
              progress: Callable[[], None] | None = None) -> SweepResult:
    """Evaluate every value of a parameter study.

    Resolving a design (its length rule and undercut checks) dominates the cost, ~0.6 s per
    feasible point, so points run in parallel processes (``fork``) when there are several.

    Args:
        params: Base parameters.
        name: Swept key (see :data:`PAPER_PARAMETERS`).
        values: Values, e.g. from :func:`parse_values`.
        phi1: Reference worm angle, rad.
        roller_spin: ``"fixed"`` or ``"rolling"``.
        workers: Processes; default ``os.cpu_count()``; 1 runs in this process.
        progress: Called once per finished point (e.g. a progress bar update).

    Returns:
        The :class:`SweepResult` with the points in the order of ``values``.

    Raises:
        DesignError: ``name`` is not a numeric key, no values were given, or ``phi1`` /
            ``roller_spin`` is invalid (checked before any point is evaluated).
    """
    _kind(name)
    check_mesh_options(phi1, roller_spin)
    if not values:
        raise DesignError("--values gives no values", "--values")
    jobs = [(params, name, v, phi1, roller_spin) for v in values]
    workers = min(len(jobs), workers or os.cpu_count() or 1)
    results: list[SweepPoint] = []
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
    return SweepResult(name, float(phi1), roller_spin, tuple(results))
