"""The multi-objective search: optuna proposes, dask evaluates, in fixed batches.

The study lives in a SQLite file (``study.db`` in ``--out``), so an interrupted run resumes
where it stopped. Trials are proposed by optuna's ask-and-tell interface in batches of a fixed
size: the whole batch is asked (every parameter fixed at once), evaluated on the cluster in
any order, and told in trial order before the next batch is asked. Each proposal uses a
sampler seeded from the study seed and the trial number, so what it proposes depends only on
the seed, the batch size and the results of the earlier batches: the same seed gives the same
trials on one worker, on two and on a cluster, and a resumed run gives the trials the
uninterrupted one would have (trials asked but not told when it stopped are evaluated again
with their stored parameters).

Sampler: optuna's multi-objective TPE (``TPESampler(multivariate=True)``; Ozaki, Tanigaki,
Watanabe, Onishi, "Multiobjective tree-structured Parzen estimator for computationally
expensive optimization problems", GECCO 2020), random for the first
:data:`STARTUP_TRIALS` complete trials (``SearchSpec.startup_trials``). Infeasible and failed
trials are told as failed (optuna's ``FAIL``), which the sampler leaves out; their state and
reason are kept as a user attribute. The SQLite file is written in write-ahead-log mode
(``study.db-wal`` beside it while the study is open).
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

from ..geometry.errors import DesignError
from ..geometry.params import DriveParams
from .executor import task_error
from .objectives import DIRECTIONS, Goal, TrialSettings
from .space import Dimension, Space
from .trial import COMPLETE, FAILED, Outcome, TrialResult, evaluate_trial

STUDY_NAME = "explore"
STORAGE_FILE = "study.db"
DEFAULT_BATCH = 8
STARTUP_TRIALS = 10
_IDENTITY = "rollerworm_search"
_OUTCOME = "rollerworm_outcome"


@dataclass(frozen=True)
class SearchSpec:
    """Everything that decides which trials a search proposes.

    Attributes:
        base: CONFIG's parameters (keys not searched).
        space: The searched keys.
        goals: The objectives and their directions.
        settings: The objectives' operating point.
        seed: Seed of the sampler.
        batch: Trials proposed at once; the proposals depend on it, not on the workers.
        startup_trials: Complete trials sampled at random before TPE takes over.
    """

    base: DriveParams
    space: Space
    goals: tuple[Goal, ...]
    settings: TrialSettings = TrialSettings()
    seed: int = 0
    batch: int = DEFAULT_BATCH
    startup_trials: int = STARTUP_TRIALS

    def identity(self) -> dict:
        """JSON-ready record of the spec, kept with the study to refuse a mismatched resume."""
        return {
            "config": {k: getattr(self.base, k) for k in self.base.keys()},
            "space": self.space.describe(),
            "objectives": [g.text for g in self.goals],
            "settings": asdict(self.settings),
            "seed": self.seed,
            "batch": self.batch,
            "startup_trials": self.startup_trials,
        }


def distribution(dim: Dimension):
    """The optuna distribution of one searched key."""
    from optuna.distributions import CategoricalDistribution, FloatDistribution, IntDistribution

    if dim.choices:
        return CategoricalDistribution(dim.choices)
    assert dim.low is not None and dim.high is not None  # a range, not choices
    if dim.integer:
        return IntDistribution(int(dim.low), int(dim.high), step=int(dim.step or 1))
    return FloatDistribution(float(dim.low), float(dim.high), step=dim.step)


def _sampler(spec: SearchSpec, number: int):
    """The sampler proposing trial ``number``: seeded by the study seed and the number."""
    import optuna

    return optuna.samplers.TPESampler(
        seed=(spec.seed * 1_000_003 + number) % 2**32,
        multivariate=True,
        n_startup_trials=spec.startup_trials,
    )


def _quiet_optuna():
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)


def _connect(path: Path):
    """A SQLite connection in write-ahead-log mode with ``synchronous=NORMAL``: a commit
    costs no fsync (a crash of the program loses nothing committed; a power loss at most the
    last commits, whose trials a resumed run evaluates again)."""
    import sqlite3

    connection = sqlite3.connect(path, timeout=30, check_same_thread=False)
    connection.execute("PRAGMA journal_mode=WAL")
    connection.execute("PRAGMA synchronous=NORMAL")
    return connection


def _storage(path: Path):
    import optuna

    path = Path(path).resolve()
    return optuna.storages.RDBStorage(
        f"sqlite:///{path}", engine_kwargs={"creator": lambda: _connect(path)}
    )


def check_resumable(path: str | Path, spec: SearchSpec) -> bool:
    """Whether ``path`` holds a study to resume, checking it is this search's.

    Returns:
        ``True`` for a study of the same spec, ``False`` when there is no study file.

    Raises:
        DesignError: Naming ``--out`` when the file holds a study of another search (the
            first differing field named) or is not a study.
    """
    path = Path(path)
    if not path.exists():
        return False
    import optuna

    _quiet_optuna()
    try:
        study = optuna.load_study(study_name=STUDY_NAME, storage=_storage(path))
    except Exception as exc:  # noqa: BLE001 - a foreign or damaged file
        raise DesignError(
            f"--out: {str(path)!r} is not a rollerworm study ({exc}); give a new --out", "--out"
        ) from None
    stored = study.user_attrs.get(_IDENTITY)
    mine = json.loads(json.dumps(spec.identity()))
    if stored != mine:
        field = next((k for k in mine if (stored or {}).get(k) != mine[k]), "identity")
        raise DesignError(
            f"--out: {str(path.parent)!r} holds a study with other {field} "
            f"({json.dumps((stored or {}).get(field))[:120]}); resume with the "
            "same options or give a new --out",
            "--out",
        )
    return True


def _outcome_key(number: int) -> str:
    """The study's user attribute holding trial ``number``'s outcome."""
    return f"{_OUTCOME}:{number}"


def _result(trial, outcomes: dict) -> TrialResult:
    """The :class:`TrialResult` stored with a finished optuna trial.

    Args:
        trial: The finished trial.
        outcomes: The study's user attributes (:func:`_outcome_key` of each told trial; a
            study of an earlier version kept the outcome in the trial's own attributes).
    """
    attrs = outcomes.get(_outcome_key(trial.number), trial.user_attrs.get(_OUTCOME, {}))
    state = Outcome(attrs.get("state", COMPLETE if trial.values else FAILED))
    return TrialResult(
        trial.number,
        dict(trial.params),
        state,
        tuple(trial.values) if state == COMPLETE else None,
        attrs.get("reason", ""),
        attrs.get("seconds", 0.0),
    )


def stored_results(study) -> list[TrialResult]:
    """The :class:`TrialResult` of every finished trial of an optuna ``study``, by number."""
    outcomes = study.user_attrs
    return [_result(t, outcomes) for t in study.get_trials(deepcopy=False) if t.state.is_finished()]


def run_search(
    spec: SearchSpec,
    trials: int,
    storage: str | Path,
    executor,
    progress: Callable[[TrialResult], None] | None = None,
    on_batch: Callable[[list[TrialResult]], None] | None = None,
) -> list[TrialResult]:
    """Run (or resume) the search until ``trials`` trials are finished.

    Args:
        spec: What to search.
        trials: Total number of trials of the study.
        storage: The SQLite file of the study (created if missing).
        executor: Runs the evaluations (:class:`~rollerworm.exploration.executor.Executor`).
        progress: Called with each trial as it is told (first with those a resumed study
            already holds, by number).
        on_batch: Called with every finished trial (by number) after each batch.

    Returns:
        Every finished trial of the study, by number.
    """
    import optuna
    from optuna.trial import TrialState

    _quiet_optuna()
    study = optuna.create_study(
        study_name=STUDY_NAME,
        storage=_storage(Path(storage)),
        load_if_exists=True,
        directions=[DIRECTIONS[g.direction] for g in spec.goals],
    )
    if _IDENTITY not in study.user_attrs:
        study.set_user_attr(_IDENTITY, spec.identity())
    dists = {d.key: distribution(d) for d in spec.space.dimensions}
    done = {r.number: r for r in stored_results(study)}
    if progress:
        for n in sorted(done):
            progress(done[n])
    size = spec.batch
    for start in range(0, trials, size):
        stop = min(start + size, trials)
        if all(n in done for n in range(start, stop)):
            continue
        asked = len(study.get_trials(deepcopy=False))
        while asked < stop:
            study.sampler = _sampler(spec, asked)
            study.ask(fixed_distributions=dists)
            asked += 1
        batch = [t for t in study.get_trials(deepcopy=False)[start:stop] if t.number not in done]
        futures = {
            executor.submit(
                evaluate_trial, t.number, spec.base, dict(t.params), spec.goals, spec.settings
            ): t
            for t in batch
        }
        results = {}
        for future in executor.as_completed(futures):
            t = futures[future]
            error = task_error(future)
            results[t.number] = (
                future.result()
                if error is None
                else TrialResult(t.number, dict(t.params), FAILED, reason=error)
            )
        for t in batch:  # told in trial order: the next batch sees the same study
            r = results[t.number]
            # one user attribute of the study, one commit, keyed by the trial's number
            study.set_user_attr(
                _outcome_key(t.number), {"state": r.state, "reason": r.reason, "seconds": r.seconds}
            )
            if r.state == COMPLETE and r.values is not None:
                study.tell(t.number, list(r.values))
            else:
                study.tell(t.number, state=TrialState.FAIL)
            done[t.number] = r
            if progress:
                progress(r)
        if on_batch:
            on_batch([done[n] for n in sorted(done)])
    return [done[n] for n in sorted(done)]
