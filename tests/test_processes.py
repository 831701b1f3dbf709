"""How many processes work may use (:mod:`rollerworm.parallel.processes`): the caller's
choice, the environment variable, and one process inside a dask worker's task."""

from __future__ import annotations

import pytest

from rollerworm.parallel.processes import PROCESSES_ENV, in_dask_worker, processes_wanted


def test_the_callers_choice_wins_over_the_environment(monkeypatch):
    monkeypatch.setenv(PROCESSES_ENV, "1")
    assert processes_wanted(2) == 2
    assert processes_wanted(1) == 1
    assert processes_wanted(None) == 1
    monkeypatch.setenv(PROCESSES_ENV, "2")
    assert processes_wanted(None) == 2


def test_two_processes_by_default_outside_a_worker(monkeypatch):
    monkeypatch.delenv(PROCESSES_ENV, raising=False)
    assert not in_dask_worker()
    assert processes_wanted() == 2


@pytest.mark.parametrize(
    "requested, env", [(0, None), (3, None), (True, None), (None, "two"), (None, "3")]
)
def test_anything_but_one_or_two_is_refused(requested, env, monkeypatch):
    if env is None:
        monkeypatch.delenv(PROCESSES_ENV, raising=False)
    else:
        monkeypatch.setenv(PROCESSES_ENV, env)
    with pytest.raises(ValueError, match="must be 1 or 2"):
        processes_wanted(requested)


def test_a_task_of_a_dask_worker_runs_in_one_process(monkeypatch):
    from distributed import Client, LocalCluster

    monkeypatch.delenv(PROCESSES_ENV, raising=False)
    with (
        LocalCluster(
            n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
        ) as cluster,
        Client(cluster) as client,
    ):
        inside = client.submit(lambda: (in_dask_worker(), processes_wanted())).result()
    assert inside == (True, 1)
    assert processes_wanted() == 2  # this thread is no worker's
