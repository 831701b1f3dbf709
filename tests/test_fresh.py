"""The second process that is a fresh interpreter (``parallel/fresh.py``)."""

from __future__ import annotations

import functools
import math
import os

import pytest

from rollerworm.parallel import fresh


def test_the_work_runs_there_and_its_result_comes_back():
    p = fresh.start()
    p.run(functools.partial(math.comb, 30, 12))
    assert p.result() == 86493225
    p.discard()  # after the result: nothing left to stop


def test_the_work_runs_in_another_process_with_one_process_allowed():
    p = fresh.start()
    p.run(functools.partial(os.getenv, "ROLLERWORM_PROCESSES"))
    assert p.result() == "1"  # it is the second of two: no third
    p = fresh.start()
    p.run(os.getpid)
    assert p.result() != os.getpid()


def test_the_works_error_is_raised_here():
    p = fresh.start()
    p.run(functools.partial(int, "x"))
    with pytest.raises(ValueError, match="invalid literal"):
        p.result()


def test_a_process_stopped_before_its_work_says_so():
    p = fresh.start()
    p.discard()
    with pytest.raises(RuntimeError, match="ended with status .* and no result"):
        p.result()


def test_the_preloaded_function_s_module_is_imported_before_the_work_arrives():
    import tomllib

    imported = functools.partial(eval, "'tomllib' in __import__('sys').modules")
    p = fresh.start()
    p.run(imported)
    assert p.result() is False  # a bare interpreter has not imported it
    p = fresh.start(tomllib.loads)
    p.run(imported)
    assert p.result() is True
    p = fresh.start(tomllib.loads)
    p._proc.stdin.close()  # no work after the preload: it ends by itself, status 0, no result
    with pytest.raises(RuntimeError, match="ended with status 0 and no result"):
        p.result()
