"""How many processes a piece of work may use: the caller's choice, else the environment's.

The mesh-cycle check splits its steps over two processes (:mod:`rollerworm.parallel.fresh`).
That is right on a workstation and wrong where something else already spreads work over the
cores: inside a dask worker (``rollerworm explore --verify``, a user's own cluster), each
worker is one process among many, and forking a second one per task only contends for them.
"""

from __future__ import annotations

import os
import sys

PROCESSES_ENV = "ROLLERWORM_PROCESSES"
"""Environment variable: ``1`` keeps the check in one process, ``2`` lets it start a second."""

ALLOWED = (1, 2)
"""The process counts a caller may ask for."""


def in_dask_worker() -> bool:
    """Whether this code runs in a task of a dask.distributed worker.

    Looked up without importing dask: a process that never imported ``distributed`` is no
    worker.
    """
    worker = sys.modules.get("distributed.worker")
    if worker is None:
        return False
    try:
        worker.get_worker()
    except ValueError:  # distributed's answer outside a worker's task
        return False
    return True


def processes_wanted(requested: int | None = None) -> int:
    """The processes a piece of work may use: 1 or 2.

    Args:
        requested: The caller's choice (1 or 2), or ``None`` to take
            :data:`PROCESSES_ENV`, and when that is unset, 1 inside a dask worker
            (:func:`in_dask_worker`) and 2 elsewhere.

    Raises:
        ValueError: ``requested`` or the environment variable is not 1 or 2; the message
            names which.
    """
    if requested is not None:
        if requested not in ALLOWED or isinstance(requested, bool):
            raise ValueError(f"processes {requested!r} must be 1 or 2")
        return int(requested)
    text = os.environ.get(PROCESSES_ENV)
    if text is not None and text.strip():
        if text.strip() not in ("1", "2"):
            raise ValueError(f"{PROCESSES_ENV}={text!r} must be 1 or 2")
        return int(text)
    return 1 if in_dask_worker() else 2
