"""The C allocator's heap (glibc, Linux): freed memory kept for reuse, or handed back at will.

A tolerance sample allocates and frees numpy arrays of 0.1-2 MB a few thousand times. In a
Dask worker (the task runs in a thread pool, with the worker's event loop beside it) glibc's
malloc gave that memory back to the system after each free and took it again at the next
allocation: 2,700-3,100 page faults a sample against 2 in a plain process, and the sample took
1.04-1.2x as long (``benchmarks/tolerance_time.py``). Fixing the thresholds (``mallopt``; the
``MALLOC_*_`` environment variables passed through the nanny did not change it) keeps it in the
heap: 14-18 page faults a sample. ``rollerworm build`` fixes them too, until it meshes
(:func:`rollerworm.pipelines.build.write_build`): the sample's build faulted 210,000 pages in,
120,000 so. Elsewhere (no glibc) this module does nothing.
"""

from __future__ import annotations

import ctypes
from typing import Any

M_TRIM_THRESHOLD = -1  # glibc's mallopt parameters (malloc.h)
M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024
"""Allocations from this size on are mapped on their own (glibc's largest dynamic value)."""
TRIM_THRESHOLD_BYTES = 256 * 1024 * 1024
"""Free memory at the heap's top is given back to the system only beyond this."""
LOOSE_TRIM_THRESHOLD_BYTES = 8 * 1024 * 1024
"""Free memory at a heap's top is given back beyond this once loose (:func:`loose_allocator`)."""


def _libc_function(name: str) -> Any:
    """The C library's function ``name`` (of the library this process runs on), or ``None``
    when there is no such function (not glibc)."""
    try:
        return getattr(ctypes.CDLL(None), name)
    except (OSError, AttributeError):
        return None


def steady_allocator() -> bool:
    """Set the thresholds in this process; ``True`` if the C library took them."""
    mallopt = _libc_function("mallopt")
    return bool(
        mallopt
        and mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)
        and mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES)
    )


def loose_allocator() -> None:
    """Give freed memory at a heap's top back beyond :data:`LOOSE_TRIM_THRESHOLD_BYTES` from
    now on, and give back what is free now (:func:`release_freed_memory`)."""
    mallopt = _libc_function("mallopt")
    if mallopt:
        mallopt(M_TRIM_THRESHOLD, LOOSE_TRIM_THRESHOLD_BYTES)
    release_freed_memory()


def release_freed_memory() -> None:
    """Hand the heap memory freed so far back to the system (glibc ``malloc_trim``, whatever
    the thresholds; nothing elsewhere)."""
    trim = _libc_function("malloc_trim")
    if trim:
        trim(0)
