"""``rollerworm explore``: multi-objective search over the design space on dask.distributed.

``rollerworm explore CONFIG --space SPACE.toml --trials N --out DIR [--objective NAME[:max|min]
...] [--scheduler ADDRESS] [--workers N] [--verify K] [--seed S] [--batch B] [--torque NM]
[--speed RPM]``. Keys not in the space come from CONFIG. Writes into ``--out``: ``study.db``
(the optuna study; running again with the same options resumes it), ``trials.csv``,
``pareto.png``, ``best/*.toml`` and ``explore.json``
(:mod:`rollerworm.pipelines.explore`). Exit 0; 1 when a design verified with
``--verify`` fails its build, audit or check; 2 for a bad input.
"""

from __future__ import annotations

import argparse

from .options import check_out_dir, cluster_choice, cluster_options, hold_out, number_option

TRIALS_LIMIT = 100_000


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rollerworm explore``."""
    from ..exploration.objectives import DEFAULT_OBJECTIVES, OBJECTIVES
    from ..exploration.search import DEFAULT_BATCH

    parser.add_argument(
        "--space",
        required=True,
        metavar="SPACE.toml",
        help="searched keys: key = [lo, hi], {range = [lo, hi], step = s} or {choices = [...]}",
    )
    parser.add_argument(
        "--trials",
        required=True,
        type=int,
        metavar="N",
        help="trials of the study in total (a resumed study runs up to N)",
    )
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (created)")
    parser.add_argument(
        "--objective",
        action="append",
        default=[],
        metavar="NAME[:max|min]",
        help=f"objective (repeatable): {', '.join(OBJECTIVES)}; default "
        f"{' '.join(DEFAULT_OBJECTIVES)}",
    )
    cluster_options(parser, "trials")
    parser.add_argument(
        "--verify",
        type=int,
        default=0,
        metavar="K",
        help="build and check the K best designs of the Pareto front",
    )
    parser.add_argument("--seed", type=int, default=0, help="seed of the sampler (default 0)")
    parser.add_argument(
        "--batch",
        type=int,
        default=DEFAULT_BATCH,
        metavar="B",
        help=f"trials proposed at once (default {DEFAULT_BATCH}); the trials "
        "depend on the seed and B, not on the workers",
    )
    parser.add_argument(
        "--torque",
        type=float,
        metavar="NM",
        help="wheel torque, N m (for hertz_pressure_max, film_parameter_min)",
    )
    parser.add_argument(
        "--speed",
        type=float,
        metavar="RPM",
        help="worm speed, rpm (for hertz_pressure_max, film_parameter_min)",
    )


def _count(value: int, option: str, lo: int, hi: int) -> int:
    return int(number_option(value, option, lo, hi))


def run(args: argparse.Namespace, params) -> int:
    """``rollerworm explore``: search, rank, verify, write the files."""
    from ..exploration.objectives import TrialSettings, parse_goals
    from ..exploration.search import STORAGE_FILE, SearchSpec, check_resumable
    from ..exploration.space import load_space

    # every input is checked before the output folder is created
    trials = _count(args.trials, "--trials", 1, TRIALS_LIMIT)
    verify = _count(args.verify, "--verify", 0, trials)
    seed = _count(args.seed, "--seed", 0, 2**31 - 1)
    batch = _count(args.batch, "--batch", 1, 1000)
    scheduler, workers = cluster_choice(args, "trials")
    from ..load.analysis import LOAD_RANGES

    # the load objectives' operating point: the load analysis's own ranges
    torque = (
        None if args.torque is None else LOAD_RANGES["torque_nm"].check(args.torque, "torque_nm")
    )
    speed = None if args.speed is None else LOAD_RANGES["speed_rpm"].check(args.speed, "speed_rpm")
    settings = TrialSettings(torque, speed)
    space = load_space(args.space, params)
    goals = parse_goals(args.objective, settings)
    out = check_out_dir(args.out)
    spec = SearchSpec(params, space, goals, settings, seed, batch)
    from ..pipelines.explore import explore

    with hold_out(out, "explore"):  # study.db is read (resumed) and written under the lock
        resumed = check_resumable(out / STORAGE_FILE, spec)
        result = explore(
            spec, trials, out, scheduler, workers, verify, args.quiet, source=str(args.config)
        )
    if not args.quiet:
        s = result.summary
        t = s["trials"]
        print(
            f"{'resumed; ' if resumed else ''}{t['finished']} trials on {s['workers']} "
            f"workers ({s['scheduler']}): {t['complete']} complete, {t['infeasible']} "
            f"infeasible, {t['failed']} failed; {len(result.ranked)} on the Pareto front"
        )
        names = [g.name for g in goals]
        for entry in s["pareto_front"][:5]:
            shown = ", ".join(
                f"{k} = {v:.5g}" if isinstance(v, float) else f"{k} = {v}"
                for k, v in entry["params"].items()
            )
            values = ", ".join(f"{n} = {entry['values'][n]:.4g}" for n in names)
            print(f"  {entry['rank']}. trial {entry['number']}: {shown}; {values}")
        for v in result.verified:
            verdict = "passed" if v.passed else "FAILED: " + "; ".join(v.failures)
            print(f"  verified rank {v.rank} (trial {v.number}): {verdict}")
        print(
            f"wrote {out / 'trials.csv'}, pareto.png, {len(result.ranked)} designs in best/, "
            "explore.json"
        )
    return 0 if all(v.passed for v in result.verified) else 1
