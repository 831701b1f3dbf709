"""The pipeline of ``rollerworm explore``: start the executor, search, rank the front, verify,
write the files ``trials.csv``, ``pareto.png``, ``best/*.toml`` and ``explore.json``.

:func:`explore` is what ``rollerworm explore`` runs and the public ``rollerworm.explore``.
While it runs, ``explore.json`` (status ``running``, the dashboard address) and
``trials.csv`` are rewritten after every batch; at the end they, ``pareto.png`` and
``best/*.toml`` hold the final state (``interrupted`` after Ctrl-C: run again to resume).
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..exploration.executor import Executor
from ..exploration.objectives import Goal
from ..exploration.pareto import ranked_front
from ..exploration.search import STORAGE_FILE, SearchSpec, run_search
from ..exploration.trial import COMPLETE, FAILED, INFEASIBLE, TrialResult
from ..exploration.verify import Verification, verify_best
from ..export.csv_file import write_csv
from ..export.folder import ensure_writable_dir
from ..export.json_file import write_json
from ..export.png import write_png
from ..export.text import write_text
from ..geometry.params import DriveParams

SUMMARY_NAME = "explore.json"
"""The summary file of an exploration."""


def trials_columns(keys: Sequence[str], goals: Sequence[Goal]) -> tuple[str, ...]:
    """Header of ``trials.csv``: number, state, the searched keys, the objectives, reason, time."""
    return ("number", "state", *keys, *(g.name for g in goals), "reason", "seconds")


def write_trials(
    path: str | Path, keys: Sequence[str], goals: Sequence[Goal], results: Iterable[TrialResult]
) -> Path:
    """Write ``trials.csv``: one row per trial, by number (empty objective cells unless
    complete).

    Returns:
        The path written.
    """

    def rows():
        for r in sorted(results, key=lambda r: r.number):
            values = r.values or (None,) * len(goals)
            yield (
                r.number,
                r.state,
                *(r.params.get(k) for k in keys),
                *values,
                r.reason,
                r.seconds,
            )

    write_csv(path, trials_columns(keys, goals), rows())
    return Path(path)


def _toml_value(value) -> str:
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string for the design file's values
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    text = repr(float(value))
    return text if any(c in text for c in ".en") else f"{text}.0"


def design_toml(values: dict, comments=()) -> str:
    """A design file (TOML, flat keys in the order of the design keys) with leading comments."""
    lines = [f"# {c}" for c in comments]
    lines += [f"{k} = {_toml_value(values[k])}" for k in DriveParams.keys() if k in values]
    return "\n".join(lines) + "\n"


def best_name(rank: int, number: int) -> str:
    """File name of the design of trial ``number`` at place ``rank`` of the front."""
    return f"{rank:02d}-trial-{number:04d}.toml"


def write_best(
    folder: str | Path,
    config_values: dict[str, Any],
    ranked: Sequence[TrialResult],
    goals: Sequence[Goal],
    source: str = "",
) -> list[Path]:
    """Write the ranked Pareto front as ready-to-build design files ``best/NN-trial-NNNN.toml``.

    Each file holds the keys CONFIG sets and the trial's searched values; design files of an
    earlier run of the same folder that are no longer on the front are removed.

    Args:
        folder: The ``best`` folder (created).
        config_values: Key -> value of the keys CONFIG (and ``--set``) gives.
        ranked: The front's trials, best first.
        goals: The objectives.
        source: Named in the header comment (the CONFIG file).

    Returns:
        The paths written, in rank order.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for rank, r in enumerate(ranked, start=1):
        path = folder / best_name(rank, r.number)
        comments = [
            f"rollerworm explore: rank {rank} of {len(ranked)} on the Pareto front, "
            f"trial {r.number}{f' (from {source})' if source else ''}"
        ]
        comments += [f"{g.name} = {v:.6g} ({g.direction})" for g, v in zip(goals, r.values or ())]
        write_text(path, design_toml({**config_values, **r.params}, comments))
        paths.append(path)
    for stale in set(folder.glob("*-trial-*.toml")) - set(paths):
        stale.unlink()
    return paths


def write_exploration(
    out: str | Path,
    keys: Sequence[str],
    goals: Sequence[Goal],
    results: Sequence[TrialResult],
    ranked: Sequence[TrialResult],
    best: Sequence[TrialResult],
    config_values: dict[str, Any],
    summary: dict[str, Any],
    source: str = "",
) -> list[Path]:
    """Write every file of a finished exploration into ``out``.

    Args:
        out: The output folder (exists).
        keys: The searched keys.
        goals: The objectives.
        results: Every trial.
        ranked: The ranked Pareto front.
        best: The designs marked on the plot (the verified ones, or the first few).
        config_values: Key -> value of the keys CONFIG gives.
        summary: The content of ``explore.json``.
        source: The CONFIG file, named in the design files.

    Returns:
        The paths written: ``trials.csv``, ``pareto.png``, the design files, ``explore.json``.
    """
    from ..figures.canvas import png_bytes
    from ..figures.exploration import plot_pareto

    out = Path(out)
    paths = [write_trials(out / "trials.csv", keys, goals, results)]
    write_png(out / "pareto.png", png_bytes(plot_pareto(results, goals, ranked, best)))
    paths.append(out / "pareto.png")
    paths += write_best(out / "best", config_values, ranked, goals, source)
    write_json(out / SUMMARY_NAME, summary)
    return paths + [out / SUMMARY_NAME]


@dataclass(frozen=True)
class Exploration:
    """The outcome of :func:`explore`.

    Attributes:
        trials: Every finished trial, by number.
        ranked: The Pareto front, most balanced design first.
        verified: The verifications of the first ``verify`` designs of ``ranked``.
        paths: Files written.
        summary: The content of ``explore.json``.
    """

    trials: tuple[TrialResult, ...]
    ranked: tuple[TrialResult, ...]
    verified: tuple[Verification, ...]
    paths: tuple[Path, ...]
    summary: dict


def _show_progress(quiet: bool) -> bool:
    return not quiet and os.environ.get("CI", "").lower() != "true"


def _counts(results) -> dict:
    return {s: sum(r.state == s for r in results) for s in (COMPLETE, INFEASIBLE, FAILED)}


def _summary(
    spec: SearchSpec,
    requested: int,
    results,
    ranked,
    verified,
    executor_info: dict,
    status: str,
    started: float,
    source: str,
) -> dict:
    names = [g.name for g in spec.goals]
    front = [
        dict(
            rank=rank,
            number=r.number,
            params=r.params,
            values=dict(zip(names, r.values)),
            file=f"best/{best_name(rank, r.number)}",
        )
        for rank, r in enumerate(ranked, start=1)
    ]
    return dict(
        status=status,
        **executor_info,
        config=source,
        space=spec.space.describe(),
        objectives=[g.text for g in spec.goals],
        seed=spec.seed,
        batch=spec.batch,
        settings=spec.identity()["settings"],
        trials_requested=requested,
        trials=dict(finished=len(results), **_counts(results)),
        pareto_front=front,
        verified=[
            dict(
                rank=v.rank,
                number=v.number,
                passed=v.passed,
                failures=list(v.failures),
                check=v.check,
                audit=v.audit,
                seconds=v.seconds,
            )
            for v in verified
        ],
        study=STORAGE_FILE,
        seconds=round(time.perf_counter() - started, 2),
    )


def explore(
    spec: SearchSpec,
    trials: int,
    out: str | Path,
    scheduler: str | None = None,
    workers: int | None = None,
    verify: int = 0,
    quiet: bool = False,
    source: str = "",
) -> Exploration:
    """Run (or resume) an exploration and write its files into ``out``.

    Args:
        spec: What to search (:class:`~rollerworm.exploration.search.SearchSpec`).
        trials: Total trials of the study.
        out: Output folder (created); holds the study, so a second call resumes.
        scheduler: Address of an existing dask scheduler; ``None`` runs a local cluster.
        workers: Workers of the local cluster (default one per core).
        verify: Designs of the ranked front to build and check.
        quiet: No progress bars (also silent when the environment sets ``CI=true``).
        source: The CONFIG file, for the summary and the design files.

    Returns:
        The :class:`Exploration`.
    """
    started = time.perf_counter()
    out = ensure_writable_dir(out)
    keys = spec.space.keys
    config_values = {k: getattr(spec.base, k) for k in spec.base.explicit_keys}
    show = _show_progress(quiet)
    with Executor(scheduler, workers) as executor:
        info = dict(
            scheduler=executor.address, dashboard=executor.dashboard, workers=executor.workers
        )

        def snapshot(results, ranked=(), verified=(), status="running"):
            return _summary(spec, trials, results, ranked, verified, info, status, started, source)

        write_json(out / SUMMARY_NAME, snapshot([]))
        bar = None
        if show:
            from tqdm import tqdm

            bar = tqdm(total=trials, desc="explore", unit="trial", file=sys.stderr)
        tally = {COMPLETE: 0, INFEASIBLE: 0, FAILED: 0}

        def progress(r: TrialResult):
            tally[r.state] += 1
            if bar is not None:
                bar.update()
                bar.set_postfix(
                    done=tally[COMPLETE], infeasible=tally[INFEASIBLE], failed=tally[FAILED]
                )

        latest: list[TrialResult] = []

        def on_batch(results):
            latest[:] = results
            write_trials(out / "trials.csv", keys, spec.goals, results)
            write_json(out / SUMMARY_NAME, snapshot(results))

        try:
            results = run_search(spec, trials, out / STORAGE_FILE, executor, progress, on_batch)
        except KeyboardInterrupt:
            write_json(out / SUMMARY_NAME, snapshot(latest, status="interrupted"))
            raise
        finally:
            if bar is not None:
                bar.close()
        ranked = ranked_front(results, spec.goals)
        verified = []
        if verify:
            vbar = None
            if show:
                from tqdm import tqdm

                vbar = tqdm(
                    total=min(verify, len(ranked)), desc="verify", unit="design", file=sys.stderr
                )
            try:
                verified = verify_best(
                    executor,
                    spec.base,
                    ranked,
                    verify,
                    # one step a verified design (tqdm's update takes a count, not the record)
                    progress=(lambda _done: vbar.update()) if vbar else None,
                )
            finally:
                if vbar is not None:
                    vbar.close()
    best = [next(r for r in ranked if r.number == v.number) for v in verified] or ranked[:3]
    summary = snapshot(results, ranked, verified, "finished")
    paths = write_exploration(
        out, keys, spec.goals, results, ranked, best, config_values, summary, source
    )
    return Exploration(tuple(results), tuple(ranked), tuple(verified), tuple(paths), summary)
