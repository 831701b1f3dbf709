"""``--verify K``: the K best designs of the Pareto front built and checked on the cluster.

Each verification is one task: :func:`rollerworm.cad.model.build` (worm and wheel solids),
the worm audit :func:`rollerworm.cad.audit.audit_worm` (one valid solid, STEP round trip,
watertight STL, flank against eq. (22)) and the mesh-cycle check
:func:`rollerworm.checker.cycle.check` at the defaults of ``rollerworm check`` on the worm as
built. A design passes when the audit and the check both pass.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from ..checker.defaults import DEFAULT_STEPS, DEFAULT_TOLERANCE
from ..geometry.errors import DesignError
from ..geometry.params import DriveParams
from .executor import task_error
from .trial import TrialResult, design_params

FLANK_POINTS = 300
"""Random analytic points per flank of the audit (as the random-design run)."""


@dataclass(frozen=True)
class Verification:
    """The build and check of one design.

    Attributes:
        number: Trial number of the design.
        rank: Its place in the ranked Pareto front (1 = first).
        passed: Built, audited and checked without a failure.
        failures: One line per failed criterion (or the error that stopped the build).
        audit: The audit's figures (:meth:`~rollerworm.cad.audit.WormAudit.figures`).
        check: The check's main figures (passed, penetration, volume, backlash and limit).
        seconds: Wall time on the worker, s.
    """

    number: int
    rank: int
    passed: bool
    failures: tuple[str, ...]
    audit: dict
    check: dict
    seconds: float


def verify_design(
    number: int,
    rank: int,
    base: DriveParams,
    params: dict,
    steps: int = DEFAULT_STEPS,
    tolerance: float = DEFAULT_TOLERANCE,
) -> Verification:
    """Build, audit and check one design (the task a worker runs).

    Args:
        number: Trial number.
        rank: Place in the ranked front.
        base: CONFIG's parameters.
        params: The trial's searched values.
        steps: Check steps over one wheel pitch.
        tolerance: STL deflection of the audit and tolerance of the check, mm.

    Returns:
        The :class:`Verification`; a design the CAD refuses fails with the reason.
    """
    from ..cad.audit import audit_worm
    from ..cad.model import build
    from ..checker.cycle import check
    from ..geometry.rules import resolve

    started = time.perf_counter()

    def result(failures, audit=None, checked=None):
        return Verification(
            number,
            rank,
            not failures,
            tuple(failures),
            audit or {},
            checked or {},
            round(time.perf_counter() - started, 2),
        )

    try:
        design = resolve(design_params(base, params))
        model = build(design)
    except DesignError as exc:
        return result([f"refused: {exc}"])
    worm = model.worm_solid.shape
    audit = audit_worm(design, worm, flank_points=FLANK_POINTS, step=True, stl_tolerance=tolerance)
    cycle = check(design, worm, steps=steps, tolerance=tolerance)
    checked = dict(
        passed=cycle.passed,
        steps=steps,
        tolerance_mm=tolerance,
        penetration_mm=cycle.penetration_mm,
        volume_mm3=cycle.volume_mm3,
        backlash_arcsec=cycle.backlash_arcsec,
        max_backlash_arcsec=cycle.max_backlash_arcsec,
    )
    failures = [f"audit: {f}" for f in audit.failures]
    failures += [f"check: {f.describe()}" for f in cycle.failures()]
    return result(failures, audit.figures(), checked)


def verify_best(
    executor,
    base: DriveParams,
    ranked: list[TrialResult],
    k: int,
    steps: int = DEFAULT_STEPS,
    tolerance: float = DEFAULT_TOLERANCE,
    progress: Callable[[Verification], object] | None = None,
) -> list[Verification]:
    """Verify the first ``k`` designs of the ranked front on the executor's workers.

    Args:
        executor: The :class:`~rollerworm.exploration.executor.Executor` that runs them.
        base: CONFIG's parameters.
        ranked: The ranked Pareto front.
        k: How many of its first designs to verify.
        steps: Check steps over one wheel pitch.
        tolerance: Check tolerance, mm.
        progress: Called with each :class:`Verification` as it finishes.

    Returns:
        One :class:`Verification` per design, in rank order.
    """
    futures = {
        executor.submit(verify_design, r.number, rank, base, dict(r.params), steps, tolerance): (
            rank,
            r,
        )
        for rank, r in enumerate(ranked[:k], start=1)
    }
    out = []
    for future in executor.as_completed(futures):
        rank, r = futures[future]
        error = task_error(future)
        out.append(
            future.result()
            if error is None
            else Verification(r.number, rank, False, (error,), {}, {}, 0.0)
        )
        if progress:
            progress(out[-1])
    return sorted(out, key=lambda v: v.rank)
