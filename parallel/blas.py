"""One BLAS thread per process while rollerworm runs its own two processes.

numpy's OpenBLAS starts a thread per core and its threads spin while they wait for work. When
rollerworm runs two processes of its own (:mod:`rollerworm.parallel.fork`), each process's
BLAS threads then take the core the other process is working on: the sample worm's trim
curves took 0.75 s on two processes and 0.72 s on one, against 0.48 s on two processes with
one BLAS thread each. The limit is set with threadpoolctl (the library scikit-learn uses for
this) and lifted when the work is done, so a caller's own numpy keeps its threads; a child
forked meanwhile inherits it.
"""

from __future__ import annotations

from contextlib import AbstractContextManager
from typing import Any


def one_blas_thread() -> AbstractContextManager[Any]:
    """A context in which this process's BLAS (and a child's forked in it) uses one thread."""
    from threadpoolctl import threadpool_limits

    return threadpool_limits(limits=1, user_api="blas")
