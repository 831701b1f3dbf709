"""Benchmark: analysis-only exploration trials per minute on 1 and 2 dask workers.

Each run is a whole search (``run_search``: optuna asks, the trials run on a local cluster,
results told in batches) of ``--trials`` trials over the sample's roller radius and throat
coefficient (a space without refused designs, so every trial costs a design resolution and
its analysis), on a cluster started and warmed up beforehand (each worker has imported the
package and evaluated one design), so the figures are the search's steady rate. The
baseline of the same run is the same trials evaluated directly in this process
(``evaluate_trial`` in a loop); the overhead per trial is the 1-worker time per trial minus
the direct one. Runs are interleaved (direct, 1 worker, 2 workers), so a change of the
machine's load hits all alike. Target: 2 workers >= 1.7x the trials per minute of 1. The
workers' own time per trial, alone and beside a second worker, and the load average show
whether the two cores were free for them.

Run: python benchmarks/explore_scaling.py [--trials 24] [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

SAMPLE = Path(__file__).resolve().parent.parent / "samples" / "paper-a75-z20.toml"
SPACE = {"roller_radius": [5.0, 9.0], "throat_coefficient": [0.14, 0.2]}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=24)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()

    from rollerworm.exploration.executor import Executor
    from rollerworm.exploration.objectives import TrialSettings, parse_goals
    from rollerworm.exploration.search import SearchSpec, run_search
    from rollerworm.exploration.space import space_from_mapping
    from rollerworm.exploration.trial import COMPLETE, evaluate_trial
    from rollerworm.geometry.params import load_params

    params = load_params(SAMPLE)
    goals = parse_goals([], TrialSettings())
    spec = SearchSpec(params, space_from_mapping(SPACE, params), goals, TrialSettings(), seed=1)
    clusters = {n: Executor(workers=n) for n in (1, 2)}
    times = {"direct": [], 1: [], 2: []}
    busy = {1: [], 2: []}  # worker time per trial, as the workers measured it
    load_before = os.getloadavg()[0]

    def search(workers):
        with tempfile.TemporaryDirectory() as tmp:
            return run_search(spec, args.trials, Path(tmp) / "study.db", clusters[workers])

    try:
        for executor in clusters.values():  # every worker imports and resolves once
            futures = [
                executor.submit(evaluate_trial, -1, params, {}, goals, TrialSettings())
                for _ in range(executor.workers)
            ]
            assert all(f.result().state == COMPLETE for f in futures)
        reference = search(1)  # the trials (untimed: optuna's first import and tables)
        assert all(r.state == COMPLETE for r in reference), "the space should hold no refusals"
        for _ in range(args.repeats):
            start = time.perf_counter()
            direct = [
                evaluate_trial(r.number, params, r.params, goals, TrialSettings())
                for r in reference
            ]
            times["direct"].append(time.perf_counter() - start)
            assert all(a.same_outcome(b) for a, b in zip(direct, reference))
            for workers in (1, 2):
                start = time.perf_counter()
                trials = search(workers)
                times[workers].append(time.perf_counter() - start)
                busy[workers].append(statistics.mean(r.seconds for r in trials))
                assert all(a.same_outcome(b) for a, b in zip(trials, reference))
    finally:
        for executor in clusters.values():
            executor.close()
    med = {k: statistics.median(v) for k, v in times.items()}
    rate = {k: 60 * args.trials / v for k, v in med.items()}
    n = args.trials
    print(
        f"{n} analysis trials, batch {spec.batch}, median of {args.repeats} runs (s): "
        + ", ".join(
            f"{k if k == 'direct' else f'{k} worker'}: {med[k]:.2f} "
            f"({min(times[k]):.2f}-{max(times[k]):.2f})"
            for k in times
        )
    )
    print(
        f"trials per minute: direct {rate['direct']:.1f}, 1 worker {rate[1]:.1f}, "
        f"2 workers {rate[2]:.1f}; 2 / 1 workers = {rate[2] / rate[1]:.2f}x "
        f"(target >= 1.7x: {'met' if rate[2] / rate[1] >= 1.7 else 'MISSED'})"
    )
    print(
        f"per trial: direct {1000 * med['direct'] / n:.0f} ms, 1 worker {1000 * med[1] / n:.0f} "
        f"ms; overhead {1000 * (med[1] - med['direct']) / n:.0f} ms per trial "
        f"({100 * (med[1] / med['direct'] - 1):.1f} %)"
    )
    b1, b2 = statistics.median(busy[1]), statistics.median(busy[2])
    print(
        f"a trial on its worker: {1000 * b1:.0f} ms alone, {1000 * b2:.0f} ms beside a second "
        f"worker ({b2 / b1:.2f}x: 1.0 when the two cores are free); load average "
        f"{load_before:.1f} before, {os.getloadavg()[0]:.1f} after"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
