"""The pipeline of ``rollerworm check``: the design and the worm to check, then the mesh cycle.

With a worm file, the design rules run in a forked child (:mod:`rollerworm.parallel.fork`)
while this process reads and tessellates the worm, two independent pieces of about a second
each; a design error is reported first. The check itself: :mod:`rollerworm.checker.cycle`.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING

from ..checker.defaults import DEFAULT_STEPS, DEFAULT_TOLERANCE
from ..contact.errors import AssemblyErrors
from ..geometry.design import Design
from ..geometry.errors import DesignError
from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from ..parallel import fork

if TYPE_CHECKING:
    from ..checker.cycle import CheckResult
    from ..checker.worm_mesh import WormMesh


def design_and_worm(
    params: DriveParams,
    worm_file: str | Path | None,
    tolerance: float,
    errors: AssemblyErrors | None = None,
) -> tuple[DriveParams | Design, WormMesh | None]:
    """The design and the worm mesh of a check.

    Args:
        params: The drive's parameters.
        worm_file: A worm solid (.step/.stp or .stl), or ``None`` to build it from the design
            (the check then resolves the design itself).
        tolerance: Tessellation tolerance of the worm file, mm.
        errors: The assembly errors of the check: the worm's faces no part can reach with
            them are meshed coarsely (:mod:`rollerworm.checker.mesh_zones`).

    Returns:
        ``(design, mesh)``; ``(params, None)`` without a worm file.

    Raises:
        DesignError: The design (first), or an unreadable worm file.
    """
    if worm_file is None:
        return params, None
    from ..checker.mesh_zones import MeshZones
    from ..checker.worm_mesh import worm_mesh

    job = fork.start(partial(resolve, params))
    try:
        # the zones need the design only once the file is read, before it is meshed
        mesh = worm_mesh(
            worm_file, None, tolerance, lambda: MeshZones.of(job.join(), errors, tolerance)
        )
    except DesignError:
        job.join()  # the design's own error, if it has one, comes first
        raise
    return job.join(), mesh


def run_check(
    params: DriveParams,
    worm_file: str | Path | None = None,
    steps: int = DEFAULT_STEPS,
    tolerance: float = DEFAULT_TOLERANCE,
    max_backlash_arcsec: float | None = None,
    phase_error_arcsec: float = 0.0,
    errors: AssemblyErrors | None = None,
    prefilter: bool = True,
    progress: bool = False,
    processes: int | None = None,
) -> CheckResult:
    """The mesh-cycle check of a worm (a file, or built from the design) against its wheel.

    Arguments as :func:`rollerworm.checker.cycle.check`, with ``worm_file`` for its worm.

    Raises:
        DesignError: The design or the worm file.
        ArgumentError: An argument out of its range.
    """
    from ..checker.cycle import check, splits, start_worker
    from ..checker.defaults import check_arguments

    two = check_arguments(steps, tolerance, max_backlash_arcsec, phase_error_arcsec, processes)
    # the check's second process imports its modules while the worm file is read here
    worker = start_worker() if worm_file is not None and splits(steps, two) else None
    try:
        design, worm = design_and_worm(params, worm_file, tolerance, errors)
    except BaseException:
        if worker is not None:
            worker.discard()
        raise
    return check(
        design,
        worm=worm,
        steps=steps,
        tolerance=tolerance,
        max_backlash_arcsec=max_backlash_arcsec,
        phase_error_arcsec=phase_error_arcsec,
        progress=progress,
        prefilter=prefilter,
        errors=errors,
        processes=processes,
        worker=worker,
    )
