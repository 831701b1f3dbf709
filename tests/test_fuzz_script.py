"""``scripts/fuzz_designs.py`` as a run (issue 24): deterministic, resumable, with a tally.

Case ``i`` of a seed depends on ``(seed, i)`` alone, whatever the order or worker count; every
finished case goes to a journal at once, and a rerun after an interruption runs only the
missing cases; a journal of other settings is refused. The case runner here is a stand-in
(instant, its outcome a function of the case), except in the one real run on a local cluster.
"""

from __future__ import annotations

import concurrent.futures
import json
import random
import threading
from pathlib import Path
from typing import Any

import pytest
from run_cases import fuzz

SEED = 7
COUNT = 20


def settings_of(*args: str) -> Any:
    """The settings ``main`` would take from these arguments."""
    return fuzz._settings(fuzz._parser().parse_args(["--seed", str(SEED), *args]))


class ThreadExecutor:
    """The executor's two methods on a thread pool, so a stand-in runner needs no cluster."""

    def __init__(self, workers: int) -> None:
        self.pool = concurrent.futures.ThreadPoolExecutor(workers)

    def submit(self, fn, *args):
        return self.pool.submit(fn, *args)

    def as_completed(self, futures):
        return concurrent.futures.as_completed(list(futures))


class Recorder:
    """A stand-in case runner: outcome by index (``seed - run seed``), each call recorded."""

    def __init__(self, run_seed: int) -> None:
        self.run_seed = run_seed
        self.calls: list[int] = []
        self.lock = threading.Lock()

    def __call__(self, values, seed, timeout, *options):
        index = seed - self.run_seed
        with self.lock:
            self.calls.append(index)
        if index == 3:
            raise RuntimeError("worker lost")  # a task error, like KilledWorker
        status = fuzz.STATUSES[index % 4]
        result = dict(values=values, seed=seed, status=status, wall_seconds=1.0 + index)
        if status == "built":
            result.update(max_flank_deviation_mm=1e-4 * index, failed=[])
        elif status == "refused":
            result.update(stage="design", parameter="roller_radius", reason=f"R {index} mm")
        elif status == "failed":
            result.update(failed=["flank deviation"], error="")
        else:
            result.update(timeout_s=timeout)
        return result


def run(journal_path: Path, settings, runner, workers: int = 2) -> dict[int, dict]:
    """Run (or continue) the journal's run with ``runner``; its finished cases by index."""
    progress = fuzz.Progress(settings.count, settings.count, 5, quiet=True)
    with fuzz.Journal(journal_path, settings) as journal:
        fuzz.run_pending(ThreadExecutor(workers), settings, journal, progress, runner)
        return dict(journal.done)


def journal_indices(path: Path) -> list[int]:
    return [json.loads(line)["index"] for line in path.read_text().splitlines()[1:]]


def test_case_parameters_depend_only_on_seed_and_index():
    forward = {i: fuzz.case_values(SEED, i) for i in range(COUNT)}
    order = list(range(COUNT))
    random.Random(1).shuffle(order)
    assert {i: fuzz.case_values(SEED, i) for i in reversed(order)} == forward
    assert len({json.dumps(v, sort_keys=True) for v in forward.values()}) == COUNT
    assert fuzz.case_values(SEED + 1, 0) != forward[0]
    s = fuzz.SPACE
    for v in forward.values():
        assert s["centre_distance"][0] <= v["centre_distance"] <= s["centre_distance"][1]
        assert s["worm_starts"][0] <= v["worm_starts"] <= s["worm_starts"][1]
        assert s["roller_count"][0] <= v["roller_count"] <= s["roller_count"][1]
        assert v["hand"] in s["hand"] and v["layout"] in s["layout"]
        assert type(v["centre_distance"]) is float and type(v["worm_starts"]) is int


@pytest.mark.parametrize("workers", [1, 2])
def test_cases_run_with_their_own_parameters_whatever_the_worker_count(tmp_path, workers):
    settings = settings_of("--count", str(COUNT))
    done = run(tmp_path / "j.jsonl", settings, Recorder(SEED), workers)
    assert sorted(done) == list(range(COUNT))
    for i, case in done.items():
        assert case["values"] == fuzz.case_values(SEED, i)
        assert case["seed"] == fuzz.case_seed(SEED, i)
    assert done[3]["status"] == "failed" and "worker lost" in done[3]["error"]


def test_interrupted_run_resumes_with_each_case_run_once(tmp_path):
    settings = settings_of("--count", str(COUNT))
    full = run(tmp_path / "full.jsonl", settings, Recorder(SEED))
    # an interrupted run: the header, 7 cases in finishing order, a line cut by the kill
    lines = (tmp_path / "full.jsonl").read_text().splitlines(keepends=True)
    partial = tmp_path / "partial.jsonl"
    partial.write_text("".join(lines[:8]) + lines[8][:25])
    first = journal_indices(tmp_path / "full.jsonl")[:7]
    rerun = Recorder(SEED)
    resumed = run(partial, settings, rerun)
    assert sorted(rerun.calls) == sorted(set(range(COUNT)) - set(first))
    assert sorted(journal_indices(partial)) == list(range(COUNT))  # each once, none cut
    assert resumed == full
    # a third run has nothing left to do
    idle = Recorder(SEED)
    assert run(partial, settings, idle) == full and idle.calls == []


def test_summary_lists_cases_by_index_and_the_tally(tmp_path, capsys):
    journal = tmp_path / "s.journal.jsonl"
    run(journal, settings_of("--count", "8"), Recorder(SEED))
    out = tmp_path / "s.json"
    code = fuzz.main(["--seed", str(SEED), "--count", "8", "--json", str(out)])  # all done
    summary = json.loads(out.read_text())
    assert code == 1  # cases failed and hung
    assert [c["index"] for c in summary["cases"]] == list(range(8)) and summary["complete"]
    assert (summary["built"], summary["refused"], summary["failed"], summary["hung"]) == (
        2,
        2,
        3,
        1,
    )
    assert summary["refusal_kinds"][0]["kind"] == "design: R # mm"
    assert summary["refusal_kinds"][0]["count"] == 2
    assert [(f["index"], f["status"]) for f in summary["failures"]] == [
        (2, "failed"),
        (3, "failed"),
        (6, "failed"),
        (7, "hung"),
    ]
    assert summary["failures"][0]["values"] == fuzz.case_values(SEED, 2)
    assert summary["slowest"]["index"] == 7 and summary["slowest"]["seconds"] == 8.0
    assert summary["max_flank_deviation"]["index"] == 4
    assert summary["max_flank_deviation"]["um"] == pytest.approx(0.4)
    assert summary["seconds_median"] == 4.0 and summary["seconds_p95"] == pytest.approx(7.65)
    printed = capsys.readouterr().out
    assert "8 designs (seed 7): 2 built, 2 refused, 3 failed, 1 hung" in printed
    assert "slowest: case 7, 8.0 s" in printed and "0.400 um, case 4" in printed


@pytest.mark.parametrize(
    "change, named",
    [(["--seed", "8"], "seed"), (["--count", "9"], "count"), (["--no-check"], "check")],
)
def test_journal_of_other_settings_is_refused_in_one_line(tmp_path, capsys, change, named):
    journal = tmp_path / "j.jsonl"
    run(journal, settings_of("--count", "8"), Recorder(SEED))
    before = journal.read_bytes()
    argv = ["--seed", str(SEED), "--count", "8", "--resume", str(journal)]
    argv += ["--json", str(tmp_path / "x.json")]
    assert fuzz.main(argv + change) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"{named} " in err and str(journal) in err
    assert journal.read_bytes() == before


def test_summary_groups_refusals_by_reason_without_numbers():
    results = [
        dict(status="refused", stage="design", values={}, reason="roller_radius 9 mm collide"),
        dict(status="refused", stage="design", values={}, reason="roller_radius 11.5 mm collide"),
        dict(status="built", values={}),
        dict(status="hung", values={}, timeout_s=5.0),
    ]
    s = fuzz.summarize(results)
    assert (s["count"], s["built"], s["refused"], s["failed"], s["hung"]) == (4, 1, 2, 0, 1)
    first = dict(values={}, reason="roller_radius 9 mm collide")
    assert s["refusal_kinds"] == [
        dict(kind="design: roller_radius # mm collide", count=2, example=first)
    ]
    assert [(f["status"], f["message"]) for f in s["failures"]] == [
        ("hung", "no result within 5 s")
    ]


# a dask LocalCluster twice (~10 s): the proof set keeps the default set < 5 min
@pytest.mark.proof
def test_real_runs_on_one_and_two_workers_draw_the_same_cases(tmp_path):
    # every case times out at once: the executor, subprocesses, journal and summary for real
    def parameters(jobs: str) -> list:
        out = tmp_path / f"jobs{jobs}.json"
        argv = ["--seed", str(SEED), "--count", "2", "--timeout", "0.3", "--jobs", jobs]
        assert fuzz.main(argv + ["--json", str(out), "--quiet"]) == 1
        cases = json.loads(out.read_text())["cases"]
        assert [c["status"] for c in cases] == ["hung", "hung"]
        return [(c["index"], c["values"], c["seed"]) for c in cases]

    one, two = parameters("1"), parameters("2")
    assert one == two and two[1][1] == fuzz.case_values(SEED, 1)
