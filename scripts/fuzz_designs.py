"""Random designs over the documented parameter space: each builds a sound worm or is refused.

Every case runs in its own Python process with a timeout, started by a task on the
exploration's executor (:class:`rollerworm.exploration.executor.Executor`: a dask local cluster
of ``--jobs`` workers, or ``--scheduler ADDRESS``, whose workers need this script at the same
path). A case is

* **built**: the design resolves, the B-rep worm builds and passes the worm audit
  :func:`rollerworm.cad.audit.audit_worm` (one solid, valid, STEP volume round trip within
  1e-4 mm x area, B-rep volume within deflection x area of a watertight STL, flank within
  1 um of random analytic points of eq. (22), optionally no self-intersection by
  BOPAlgo_CheckerSI) and, unless ``--no-check``, ``rollerworm check`` over a mesh cycle (no
  roller, pin or wheel penetrates, backlash under the default limit);
* **refused**: :func:`~rollerworm.geometry.rules.resolve` or the worm construction raises
  :class:`~rollerworm.geometry.errors.DesignError` with a reason;
* **failed**: a CAD check fails, or any other exception / crash;
* **hung**: the process did not finish within the timeout.

Case ``i`` of seed ``s`` depends on ``(s, i)`` alone (:func:`case_values`), so a run is the
same whatever the worker count or the order in which cases finish. Each finished case is
appended to a JSON-lines journal (``--resume FILE``, by default the ``--json`` path with
``.journal.jsonl``) and flushed to the disk at once; rerunning the same command after an
interruption runs only the cases missing from it, and a journal of other settings is refused.

Usage (opt-in; the default test run uses ~10 designs via ``tests/test_random_designs.py``)::

    python scripts/fuzz_designs.py --count 1000 [--seed 2026] [--timeout 300] [--jobs 2]
        [--scheduler ADDRESS] [--no-self-intersection] [--no-check] [--json fuzz-summary.json]
        [--stl-tolerance 0.05] [--resume JOURNAL] [--fresh] [--every 10] [--quiet]

prints a progress line every ``--every`` cases and each failure or hang as it happens, then the
tally: built / refused by reason kind / failed / hung, the slowest case, the largest flank
deviation, the median and 95th percentile time per case; the JSON summary has the same and
every case (sorted by index) with its parameters and outcome. Reproduce one case in-process
with ``--one 'VALUES_JSON' --seed CASE_SEED`` (both are in the summary's case).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import IO, Any, NamedTuple

import numpy as np

from rollerworm.export.atomic import atomic_path
from rollerworm.geometry.errors import RollerwormError

# documented valid space (issue 6). The roller radius is drawn as a fraction of the largest
# radius the wheel holds without colliding rollers at the rule gap 0.2 R,
# R_max = 2 a sin(pi / Z2) / 2.2; fractions above 1 probe that refusal.
SPACE = {
    "centre_distance": (40.0, 200.0),
    "worm_starts": (1, 3),
    "roller_count": (15, 60),
    "roller_radius_fraction": (0.3, 1.1),
    "throat_coefficient": (0.1, 0.5),
    "hand": ("right", "left"),
    "layout": ("single", "split"),
}
GENERATOR = "numpy.random.default_rng([seed, index]) v1"
"""Names how :func:`case_values` draws; a journal of another generator is refused."""
DEFAULT_SEED = 2026
DEFAULT_TIMEOUT_S = 300.0
DEFAULT_EVERY = 10  # cases per progress line
FLANK_POINTS = 300  # random analytic points per flank measured for the deviation
CHECK_STEPS = 24  # mesh-cycle steps of the interference / backlash check per design
# STL and check meshes: 0.05 mm (a fine 3D-printing tolerance) and a check at 0.1 mm that reuses
# that triangulation (OCCT keeps it). At `rollerworm build`'s 0.01 mm a 250 mm worm spends
# ~3 min meshing, which made the 300-design run take hours; the flank's accuracy is measured
# at 1 um by the random analytic points, and the five samples' tests use 0.01 mm.
STL_TOLERANCE_MM = 0.05  # --stl-tolerance; the check's is twice it
JOURNAL_KIND = "rollerworm fuzz_designs journal"
STATUSES = ("built", "refused", "failed", "hung")
PROCESSES_ENV = "ROLLERWORM_PROCESSES"  # rollerworm.parallel.processes.PROCESSES_ENV

Result = dict[str, Any]


class Settings(NamedTuple):
    """What decides a run's cases and their outcomes; a journal records and checks them.

    Attributes:
        seed: Seed of the run (case ``i`` draws from ``(seed, i)``).
        count: Number of cases.
        timeout: Seconds per case before it counts as hung.
        flank_points: Random analytic points per flank.
        self_intersection: Run BOPAlgo_CheckerSI.
        check: Run ``rollerworm check`` over a mesh cycle.
        stl_tolerance: Deflection of the audited triangulation, mm.
        generator: :data:`GENERATOR`.
    """

    seed: int
    count: int
    timeout: float
    flank_points: int
    self_intersection: bool
    check: bool
    stl_tolerance: float = STL_TOLERANCE_MM
    generator: str = GENERATOR

    def differences(self, other: dict[str, Any]) -> list[str]:
        """``name X (here Y)`` for each setting in which a journal's ``other`` differs."""
        shown = {k: repr(v) for k, v in other.items()}
        return [
            f"{k} {shown.get(k, 'unset')} (here {v!r})"
            for k, v in self._asdict().items()
            if k not in other or other[k] != v
        ]


class JournalError(Exception):
    """A journal that cannot be continued by this run; ``str(exc)`` is one line."""


def max_roller_radius(a: float, z2: int) -> float:
    """Largest roller radius whose neighbours keep the rule gap 0.2 R: chord pitch / 2.2, mm."""
    return 2 * a * math.sin(math.pi / z2) / 2.2


def design_values(
    a: float, z1: int, z2: int, r_fraction: float, k1: float, hand: str, layout: str
) -> dict[str, Any]:
    """Configuration keys of one point of :data:`SPACE` (lengths rounded to 1 um)."""
    return dict(
        centre_distance=round(float(a), 3),
        worm_starts=int(z1),
        roller_count=int(z2),
        roller_radius=round(float(r_fraction * max_roller_radius(a, z2)), 3),
        throat_coefficient=round(float(k1), 4),
        hand=str(hand),
        layout=str(layout),
    )


def case_values(seed: int, index: int) -> dict[str, Any]:
    """The design of case ``index`` of a run of ``seed``: a function of the two alone.

    Args:
        seed: The run's seed (non-negative).
        index: The case's index (non-negative).

    Returns:
        Its configuration keys (:func:`design_values`).
    """
    rng = np.random.default_rng([seed, index])
    s = SPACE

    def integer(key: str) -> int:
        return int(rng.integers(*s[key], endpoint=True))

    def choice(key: str) -> str:
        return str(s[key][int(rng.integers(len(s[key])))])

    return design_values(
        rng.uniform(*s["centre_distance"]),
        integer("worm_starts"),
        integer("roller_count"),
        rng.uniform(*s["roller_radius_fraction"]),
        rng.uniform(*s["throat_coefficient"]),
        choice("hand"),
        choice("layout"),
    )


def case_seed(seed: int, index: int) -> int:
    """Seed of case ``index``'s random flank points."""
    return seed + index


def _lap(figures: dict[str, Any], name: str, since: float) -> float:
    """Store the seconds since ``since`` as ``figures[name + "_seconds"]``; return now."""
    now = time.perf_counter()
    figures[f"{name}_seconds"] = round(now - since, 2)
    return now


def _refused(stage: str, exc: Any, started: float) -> Result:
    return dict(
        status="refused",
        stage=stage,
        parameter=exc.parameter,
        reason=str(exc),
        seconds=round(time.perf_counter() - started, 2),
    )


def run_case(
    values: dict[str, Any],
    seed: int = 0,
    flank_points: int = FLANK_POINTS,
    self_intersection: bool = True,
    mesh_check: bool = True,
    stl_tolerance: float = STL_TOLERANCE_MM,
) -> Result:
    """Resolve, build and check one design in this process.

    Args:
        values: Configuration keys.
        seed: Seed of the random flank points.
        flank_points: Random analytic points per flank.
        self_intersection: Also run BOPAlgo_CheckerSI (the slowest check).
        mesh_check: Also run ``rollerworm check`` over a mesh cycle.
        stl_tolerance: Deflection of the audited triangulation, mm; the check's is twice it
            (and reuses that triangulation).

    Returns:
        ``status`` (built / refused / failed) with the measured figures (``resolve_seconds``,
        ``build_seconds``, ``audit_seconds``, ``check_seconds``, ``seconds``), or the
        refusal's stage (``design`` or ``cad``), parameter and reason, or the failed checks.
    """
    started = time.perf_counter()
    from rollerworm.geometry.errors import DesignError
    from rollerworm.geometry.params import params_from_mapping
    from rollerworm.geometry.rules import resolve

    try:
        design = resolve(params_from_mapping(values))
    except DesignError as exc:
        return _refused("design", exc, started)
    figures: dict[str, Any] = {"worm_length_mm": design.worm_length}
    stage = _lap(figures, "resolve", started)

    from rollerworm.cad.audit import audit_worm
    from rollerworm.cad.worm import build_worm

    try:
        worm = build_worm(design)
    except DesignError as exc:
        return _refused("cad", exc, started)
    shape = worm.shape
    figures["worm_construction"] = worm.construction
    stage = _lap(figures, "build", stage)
    audit = audit_worm(
        design,
        shape,
        flank_points=flank_points,
        seed=seed,
        step=True,
        stl_tolerance=stl_tolerance,
        self_intersection=self_intersection,
    )
    stage = _lap(figures, "audit", stage)
    figures.update(audit.figures())
    failed = list(audit.failures)
    if mesh_check:
        failed += _mesh_check(design, shape, 2 * stl_tolerance, figures)
        _lap(figures, "check", stage)
    figures["seconds"] = round(time.perf_counter() - started, 2)
    return dict(status="failed" if failed else "built", failed=failed, **figures)


def _mesh_check(design: Any, shape: Any, tolerance: float, figures: dict[str, Any]) -> list[str]:
    """Run ``rollerworm check`` on the worm; store its figures, return its failures."""
    from rollerworm.checker.cycle import check

    result = check(design, shape, steps=CHECK_STEPS, tolerance=tolerance)
    figures.update(
        check_penetration_mm=result.penetration_mm,
        check_volume_mm3=result.volume_mm3,
        check_backlash_arcsec=result.backlash_arcsec,
    )
    return [f"check: {f.describe()}" for f in result.failures()]


def _case_command(
    values: dict[str, Any],
    seed: int,
    flank_points: int,
    self_intersection: bool,
    mesh_check: bool,
    stl_tolerance: float,
    result_file: Path,
) -> list[str]:
    """The command line running one case in a fresh interpreter (``--one``)."""
    options = [
        ("--no-self-intersection", not self_intersection),
        ("--no-check", not mesh_check),
    ]
    return [
        sys.executable,
        str(Path(__file__).resolve()),
        "--one",
        json.dumps(values),
        "--seed",
        str(seed),
        "--flank-points",
        str(flank_points),
        "--stl-tolerance",
        repr(stl_tolerance),
        "--result",
        str(result_file),
    ] + [flag for flag, wanted in options if wanted]


def _case_environment() -> dict[str, str]:
    """This environment, with the check kept in one process unless the caller chose.

    A case is one of ``--jobs`` running at once, as in a dask worker, where the check's second
    process would only contend for the cores (:mod:`rollerworm.parallel.processes`).
    """
    return {**os.environ, PROCESSES_ENV: os.environ.get(PROCESSES_ENV) or "1"}


def run_in_subprocess(
    values: dict[str, Any],
    seed: int = 0,
    timeout: float = DEFAULT_TIMEOUT_S,
    flank_points: int = FLANK_POINTS,
    self_intersection: bool = True,
    mesh_check: bool = True,
    stl_tolerance: float = STL_TOLERANCE_MM,
) -> Result:
    """:func:`run_case` in a fresh interpreter; ``hung`` after ``timeout`` seconds.

    Returns:
        The case result plus ``values``, ``seed`` and ``wall_seconds`` (the whole process);
        a crash or uncaught exception is ``failed`` with the end of its stderr.
    """
    with tempfile.TemporaryDirectory() as tmp:
        result_file = Path(tmp) / "result.json"
        cmd = _case_command(
            values, seed, flank_points, self_intersection, mesh_check, stl_tolerance, result_file
        )
        started = time.perf_counter()
        try:
            proc = subprocess.run(
                cmd, capture_output=True, text=True, timeout=timeout, env=_case_environment()
            )
        except subprocess.TimeoutExpired:
            result: Result = dict(status="hung", timeout_s=timeout)
        else:
            if result_file.is_file():
                result = json.loads(result_file.read_text())
            else:
                tail = (proc.stderr or proc.stdout).strip().splitlines()[-5:]
                result = dict(
                    status="failed", failed=[f"exit code {proc.returncode}"], error="\n".join(tail)
                )
        wall = round(time.perf_counter() - started, 2)
    result.setdefault("seconds", wall)
    return dict(values=values, seed=seed, wall_seconds=wall, **result)


# --- the journal --------------------------------------------------------------------------


def default_journal(summary_path: str | Path) -> Path:
    """The journal next to a summary: ``fuzz-summary.json`` -> ``fuzz-summary.journal.jsonl``."""
    path = Path(summary_path)
    return path.with_name(f"{path.stem}.journal.jsonl")


def _journal_lines(path: Path) -> list[str]:
    """The complete lines of a journal; a last line cut by a kill is dropped from the file."""
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1
    if end < len(data):
        with open(path, "r+b") as f:
            f.truncate(end)
    return data[:end].decode().splitlines()


def read_journal(path: Path, settings: Settings) -> dict[int, Result]:
    """The finished cases of a journal written with ``settings``, by index.

    A line cut by an interruption (the last one) is removed from the file.

    Raises:
        JournalError: The journal is not one, or was written with other settings, or holds a
            case whose parameters differ from :func:`case_values`.
    """
    lines = _journal_lines(path)
    try:
        header = json.loads(lines[0]) if lines else {}
    except json.JSONDecodeError:
        header = {}
    if header.get("journal") != JOURNAL_KIND:
        raise JournalError(f"{path} is not a fuzz_designs journal; delete it or pass --fresh")
    diff = settings.differences(header.get("settings", {}))
    if diff:
        raise JournalError(
            f"{path} was written with {', '.join(diff)}: rerun with those settings, "
            "pass --fresh to discard it, or use another --resume file"
        )
    done: dict[int, Result] = {}
    for line in lines[1:]:
        case = json.loads(line)
        index = case["index"]
        if not 0 <= index < settings.count or case["values"] != case_values(settings.seed, index):
            raise JournalError(f"{path}: case {index} is not this run's case {index}")
        done.setdefault(index, case)
    return done


class Journal:
    """An append-only JSON-lines file: a header of the settings, then one line per case.

    Every line is flushed and ``fsync``'d as it is written, so a killed run loses at most the
    case being written (:func:`read_journal` drops that partial line).
    """

    def __init__(self, path: Path, settings: Settings, fresh: bool = False) -> None:
        """Open ``path``, continuing it unless ``fresh``; :attr:`done` holds its cases.

        Raises:
            JournalError: See :func:`read_journal`.
        """
        self.path = path
        resume = path.is_file() and path.stat().st_size > 0 and not fresh
        self.done = read_journal(path, settings) if resume else {}
        self._file: IO[str] = open(path, "a" if resume else "w", encoding="utf-8")  # noqa: SIM115
        if not resume:
            self._write({"journal": JOURNAL_KIND, "settings": settings._asdict()})

    def _write(self, record: dict[str, Any]) -> None:
        self._file.write(json.dumps(record, default=float) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())

    def append(self, case: Result) -> None:
        """Record a finished case (with its ``index``) durably."""
        self._write(case)
        self.done[case["index"]] = case

    def close(self) -> None:
        """Close the file."""
        self._file.close()

    def __enter__(self) -> Journal:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# --- the tally ----------------------------------------------------------------------------


def reason_kind(result: Result) -> str:
    """A refusal reason without its numbers, to count refusals of the same kind."""
    text = re.sub(r"(?<![\w.])-?\d+(\.\d+)?(e[+-]?\d+)?(?!\w)", "#", result["reason"])
    return f"{result['stage']}: {text}"


def case_message(result: Result) -> str:
    """One line on a case's outcome: its reason, failures, or flank deviation."""
    if result["status"] == "hung":
        return f"no result within {result.get('timeout_s', float('nan')):g} s"
    if result["status"] == "refused":
        return result.get("reason", "")
    if result["status"] == "failed":
        error = result.get("error", "").strip().splitlines()[-1:]
        return "; ".join(list(result.get("failed", [])) + error)
    return f"deviation {result.get('max_flank_deviation_mm', float('nan')) * 1000:.3f} um"


def case_seconds(result: Result) -> float:
    """A case's time: its whole process when measured, else its in-process seconds."""
    return float(result.get("wall_seconds", result.get("seconds", 0.0)))


def _case_ref(result: Result, **extra: Any) -> dict[str, Any]:
    """A case named by index (when known) and parameters, with ``extra`` figures."""
    return dict(index=result.get("index"), **extra, values=result.get("values"))


def _refusal_kinds(results: list[Result]) -> list[dict[str, Any]]:
    """Refusals grouped by :func:`reason_kind`, most frequent first, each with an example."""
    refused = [r for r in results if r["status"] == "refused"]
    kinds = collections.Counter(reason_kind(r) for r in refused)
    examples: dict[str, dict[str, Any]] = {}
    for r in refused:
        examples.setdefault(reason_kind(r), dict(values=r["values"], reason=r["reason"]))
    return [dict(kind=k, count=n, example=examples[k]) for k, n in kinds.most_common()]


def _deviation(results: list[Result]) -> dict[str, Any] | None:
    """The built case of the largest flank deviation, in um, or ``None``."""
    built = [r for r in results if r["status"] == "built" and "max_flank_deviation_mm" in r]
    if not built:
        return None
    worst = max(built, key=lambda r: r["max_flank_deviation_mm"])
    return _case_ref(worst, um=round(worst["max_flank_deviation_mm"] * 1000, 4))


def _times(results: list[Result]) -> dict[str, Any]:
    """Slowest case and the median and 95th percentile seconds per case."""
    if not results:
        return dict(slowest=None, seconds_median=None, seconds_p95=None)
    seconds = [case_seconds(r) for r in results]
    slowest = results[int(np.argmax(seconds))]
    return dict(
        slowest=_case_ref(slowest, seconds=case_seconds(slowest)),
        seconds_median=round(float(np.median(seconds)), 2),
        seconds_p95=round(float(np.percentile(seconds, 95)), 2),
    )


def summarize(results: list[Result]) -> dict[str, Any]:
    """The tally of finished cases.

    Returns:
        ``count``, counts per status, ``refusal_kinds`` (kind, count, example), ``failures``
        (each failed or hung case: index, status, parameters, message), ``slowest`` (index,
        seconds, parameters), ``max_flank_deviation`` (index, um, parameters; over built
        cases), ``fallbacks`` (worms sewn from their faces, and the cases that needed the
        Boolean fallback), ``seconds_median`` and ``seconds_p95``.
    """
    counts = collections.Counter(r["status"] for r in results)
    failures = [
        _case_ref(r, status=r["status"], message=case_message(r))
        for r in results
        if r["status"] in ("failed", "hung")
    ]
    return dict(
        count=len(results),
        **{k: counts.get(k, 0) for k in STATUSES},
        refusal_kinds=_refusal_kinds(results),
        failures=failures,
        max_flank_deviation=_deviation(results),
        fallbacks=_fallbacks(results),
        **_times(results),
    )


def _fallbacks(results: list[Result]) -> dict[str, Any]:
    """How the worms that were made were made: ``sewn`` (assembled from their faces) and the
    cases whose worm needed the Boolean fallback (index, construction)."""
    made = [r for r in results if "worm_construction" in r]
    cut = [r for r in made if not r["worm_construction"].startswith("assembled from its faces")]
    return dict(
        sewn=len(made) - len(cut),
        boolean=[dict(index=r["index"], construction=r["worm_construction"]) for r in cut],
    )


def tally_lines(summary: dict[str, Any], seed: int) -> list[str]:
    """The tally as printed at the end of a run."""
    lines = [
        f"{summary['count']} designs (seed {seed}): "
        + ", ".join(f"{summary[k]} {k}" for k in STATUSES)
    ]
    lines += [f"  refused x{k['count']:4d}  {k['kind']}" for k in summary["refusal_kinds"]]
    lines += [
        f"  {f['status'].upper():6s} case {f['index']}  {json.dumps(f['values'])}  "
        f"{f['message'][:300]}"
        for f in summary["failures"]
    ]
    ways = summary["fallbacks"]
    lines.append(
        f"worms sewn from their faces: {ways['sewn']}, by the Boolean fallback: "
        f"{len(ways['boolean'])}"
    )
    lines += [f"  FALLBACK case {c['index']}: {c['construction'][:300]}" for c in ways["boolean"]]
    if summary["slowest"]:
        s = summary["slowest"]
        lines.append(f"slowest: case {s['index']}, {s['seconds']:.1f} s  {json.dumps(s['values'])}")
        lines.append(
            f"time per case: median {summary['seconds_median']:.1f} s, "
            f"95th percentile {summary['seconds_p95']:.1f} s"
        )
    if summary["max_flank_deviation"]:
        d = summary["max_flank_deviation"]
        lines.append(
            f"largest flank deviation: {d['um']:.3f} um, case {d['index']}  "
            f"{json.dumps(d['values'])}"
        )
    return lines


def write_summary(path: Path, settings: Settings, done: dict[int, Result]) -> dict[str, Any]:
    """Write the JSON summary of the finished cases (sorted by index) atomically."""
    cases = [done[i] for i in sorted(done)]
    summary = summarize(cases)
    summary.update(
        settings=settings._asdict(),
        seed=settings.seed,
        requested=settings.count,
        complete=len(cases) == settings.count,
        cases=cases,
    )
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(summary, indent=1, default=float) + "\n")
    return summary


# --- the run ------------------------------------------------------------------------------


class Progress:
    """Progress lines: every ``every`` cases, and each failure or hang at once."""

    def __init__(self, total: int, pending: int, every: int, quiet: bool) -> None:
        self.total, self.pending, self.every, self.quiet = total, pending, every, quiet
        self.started = time.perf_counter()
        self.ran = 0

    def case(self, result: Result, done: dict[int, Result]) -> None:
        """Report one finished case (``done`` includes it)."""
        self.ran += 1
        if self.quiet:
            return
        if result["status"] in ("failed", "hung"):
            print(
                f"  {result['status'].upper()} case {result['index']}  "
                f"{json.dumps(result['values'])}  {case_message(result)[:200]}",
                flush=True,
            )
        if self.ran % self.every == 0 or self.ran == self.pending:
            print(self.line(done), flush=True)

    def line(self, done: dict[int, Result]) -> str:
        """``[done/total] counts; minutes elapsed and left (at this run's rate so far)``."""
        counts = collections.Counter(r["status"] for r in done.values())
        elapsed = time.perf_counter() - self.started
        left = elapsed / self.ran * (self.pending - self.ran)
        return (
            f"[{len(done)}/{self.total}] "
            + ", ".join(f"{counts.get(k, 0)} {k}" for k in STATUSES)
            + f"; {elapsed / 60:.1f} min elapsed, ~{left / 60:.0f} min left"
        )


Runner = Callable[..., Result]


def run_pending(
    executor: Any,
    settings: Settings,
    journal: Journal,
    progress: Progress,
    runner: Runner = run_in_subprocess,
) -> None:
    """Run every case missing from ``journal`` on ``executor``, journaling each as it ends.

    Args:
        executor: Has ``submit(fn, *args)`` and ``as_completed(futures)``
            (:class:`~rollerworm.exploration.executor.Executor`).
        settings: The run.
        journal: Its journal; finished cases are skipped, new ones appended.
        progress: Reports each finished case.
        runner: Runs one case: ``runner(values, seed, timeout, flank_points,
            self_intersection, mesh_check, stl_tolerance)`` (:func:`run_in_subprocess`).
    """
    from rollerworm.exploration.executor import task_error

    s = settings
    futures = {
        executor.submit(
            runner,
            case_values(s.seed, i),
            case_seed(s.seed, i),
            s.timeout,
            s.flank_points,
            s.self_intersection,
            s.check,
            s.stl_tolerance,
        ): i
        for i in pending_indices(s, journal.done)
    }
    for future in executor.as_completed(futures):
        index = futures[future]
        error = task_error(future)
        result = future.result() if error is None else _task_failure(s, index, error)
        result = dict(index=index, **result)
        journal.append(result)
        progress.case(result, journal.done)


def pending_indices(settings: Settings, done: Iterable[int]) -> list[int]:
    """The indices of the run's cases not in ``done``, in order."""
    finished = set(done)
    return [i for i in range(settings.count) if i not in finished]


def _task_failure(settings: Settings, index: int, error: str) -> Result:
    """A case whose task itself failed (its worker died, ``KilledWorker``)."""
    return dict(
        values=case_values(settings.seed, index),
        seed=case_seed(settings.seed, index),
        status="failed",
        failed=["task"],
        error=error,
    )


def _one(args: argparse.Namespace) -> int:
    values = json.loads(args.one)
    try:
        result = run_case(
            values,
            args.seed,
            args.flank_points,
            args.self_intersection,
            args.check,
            args.stl_tolerance,
        )
    except Exception:  # noqa: BLE001 - a crash of the product is the finding
        result = dict(status="failed", failed=["exception"], error=traceback.format_exc())
    text = json.dumps(result, default=float)
    if args.result:
        Path(args.result).write_text(text)
    else:
        print(text)
    return 0


def _non_negative(text: str) -> int:
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} is negative")
    return value


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} is not positive")
    return value


def _positive_float(text: str) -> float:
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"{value} is not positive")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add = parser.add_argument
    add("--count", type=_non_negative, default=300, help="number of random designs")
    add("--seed", type=_non_negative, default=DEFAULT_SEED)
    add("--timeout", type=float, default=DEFAULT_TIMEOUT_S, help="seconds per design before hung")
    add("--flank-points", type=_positive, default=FLANK_POINTS)
    add("--json", default="fuzz-summary.json", help="summary file")
    add(
        "--resume",
        metavar="JOURNAL",
        help="journal of finished cases, continued if it exists "
        "(default: the --json path with .journal.jsonl)",
    )
    add("--fresh", action="store_true", help="discard an existing journal and start over")
    add("--jobs", type=_positive, default=2, help="designs run at once (local cluster workers)")
    add("--scheduler", metavar="ADDRESS", help="run on an existing dask cluster")
    add(
        "--no-self-intersection",
        dest="self_intersection",
        action="store_false",
        help="skip BOPAlgo_CheckerSI (the slowest check)",
    )
    add("--no-check", dest="check", action="store_false", help="skip the mesh-cycle check")
    add(
        "--stl-tolerance",
        type=_positive_float,
        default=STL_TOLERANCE_MM,
        help="deflection of the audited triangulation, mm (the check's is twice it)",
    )
    add("--every", type=_positive, default=DEFAULT_EVERY, help="cases per progress line")
    add("--quiet", action="store_true", help="no progress lines, only the tally")
    add("--one", metavar="JSON", help=argparse.SUPPRESS)
    add("--result", help=argparse.SUPPRESS)
    return parser


def _settings(args: argparse.Namespace) -> Settings:
    return Settings(
        seed=args.seed,
        count=args.count,
        timeout=args.timeout,
        flank_points=args.flank_points,
        self_intersection=args.self_intersection,
        check=args.check,
        stl_tolerance=args.stl_tolerance,
    )


def main(argv: list[str] | None = None, runner: Runner = run_in_subprocess) -> int:
    """Run (or continue) a random-design run and print its tally.

    Args:
        argv: Command-line arguments (default ``sys.argv[1:]``).
        runner: Runs one case (see :func:`run_pending`).

    Returns:
        0 when no case failed or hung, 1 when one did or the run was interrupted, 2 when
        the journal cannot be continued or the scheduler not reached.
    """
    args = _parser().parse_args(argv)
    if args.one:
        return _one(args)
    settings = _settings(args)
    journal_path = Path(args.resume) if args.resume else default_journal(args.json)
    try:
        with Journal(journal_path, settings, fresh=args.fresh) as journal:
            pending = settings.count - len(journal.done)
            if not args.quiet:
                print(f"journal {journal_path}: {len(journal.done)} cases done, {pending} to run")
            progress = Progress(settings.count, pending, args.every, args.quiet)
            interrupted = pending > 0 and _run(args, settings, journal, progress, runner)
            summary = write_summary(Path(args.json), settings, journal.done)
    except (JournalError, RollerwormError) as exc:  # a journal or cluster unusable: one line
        print(f"fuzz_designs: {exc}", file=sys.stderr)
        return 2
    print("\n".join(["", *tally_lines(summary, settings.seed), f"wrote {args.json}"]))
    if interrupted:
        print(f"interrupted: rerun the same command to continue {journal_path}")
        return 1
    return 0 if summary["failed"] == summary["hung"] == 0 else 1


def _run(
    args: argparse.Namespace,
    settings: Settings,
    journal: Journal,
    progress: Progress,
    runner: Runner,
) -> bool:
    """Run the pending cases on the executor the arguments name; ``True`` if interrupted."""
    from rollerworm.exploration.executor import Executor

    workers = None if args.scheduler else args.jobs
    try:
        with Executor(args.scheduler, workers) as executor:
            run_pending(executor, settings, journal, progress, runner)
    except KeyboardInterrupt:
        return True
    return False


if __name__ == "__main__":
    sys.exit(main())
