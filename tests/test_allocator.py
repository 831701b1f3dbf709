"""The C allocator's thresholds (``parallel/allocator.py``): freed memory kept in the heap
once steady, given back beyond 8 MiB once loose (glibc; in a fresh interpreter, whose heap no
other test has touched)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from rollerworm.parallel.allocator import _libc_function

PROBE = """
import numpy as np
from rollerworm.parallel import allocator

def rss_mib():
    for line in open("/proc/self/status"):
        if line.startswith("VmRSS"):
            return int(line.split()[1]) / 1024

def churn():  # 3 x 16 MB made and dropped: the resident set it leaves behind, MiB
    before = rss_mib()
    arrays = [np.ones(2_000_000) for _ in range(3)]
    del arrays
    return rss_mib() - before

assert allocator.steady_allocator()
churn()  # the heap grows once
kept = churn() + rss_mib()
allocator.loose_allocator()
print(kept - rss_mib(), churn())
"""


@pytest.mark.skipif(_libc_function("mallopt") is None, reason="not glibc")
def test_freed_memory_is_kept_once_steady_and_given_back_once_loose():
    out = subprocess.run(
        [sys.executable, "-c", PROBE], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    released, left = map(float, out.split())
    # steady: the 48 MB stay in the heap; loose: they go back, and the next 48 MB too
    assert released > 36
    assert left < 4


def test_the_c_library_lookup_answers_none_for_a_missing_function():
    assert _libc_function("no_such_function_in_any_libc") is None
