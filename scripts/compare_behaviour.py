"""Prove that two ``rollerworm`` executables behave the same: a refactor changed no behaviour.

What it proves
--------------
Every command of the CLI (``info --json``, ``build``, ``check`` with and without ``--worm`` and
with ``--error``, ``analyze``, ``sweep``, ``tca`` with and without ``--error``, ``load`` with and
without ``--error``, ``machine`` and a small ``explore``) is run on every sample design
(``samples/*.toml`` except the search-space file ``samples/explore-*.toml``, which is passed to
``explore --space``) once with the OLD and once with the NEW executable, each into its own
folder, with the same settings and the same copied input files. Then, for every run:

* the exit codes are equal;
* the set of files written is equal;
* every JSON file and every ``--json`` stdout agree value by value (recursively; numbers to a
  relative tolerance of 1e-9 and an absolute one of 1e-12; each difference is reported with its
  path, e.g. ``report.json:worm_audit.failures[0]``);
* every CSV cell agrees (numeric cells to the same tolerance);
* text files (``.ngc``, ``.md``, ``.toml``) and the text stdout agree line by line (numbers
  inside a line to the same tolerance);
* STEP files agree once the ``FILE_NAME`` header statement (it holds the time stamp) is
  dropped: the header line by line, every shape entity by its number, and the colour of every
  styled entity. OCCT numbers and orders the colour entities at the end of ``wheel.step`` and
  ``assembly.step`` differently from one run to the next of the same code (same entities,
  other order), so those are compared by what they say (which entity gets which colour);
* STL files agree by triangle count, volume, area and bounding box (numpy); GLB files by their
  JSON chunk (value by value) and the size of their binary chunk; the optuna ``study.db`` by
  every table's rows (SQLite; JSON cells decoded); other binary files (PNG, 3MF) by size.

Keys named like timings (``timings``, ``*_s``, ``seconds``, ``elapsed``, ``duration``,
``datetime_*``; but not a unit per second such as ``*_mm_s`` or ``*_Pa_s``) and the
run-specific addresses of ``explore`` (``scheduler``, ``dashboard``) are ignored, and so is
the output folder inside any string (it is replaced by ``<OUT>``); every ignored key and
masked text pattern is listed in the output. A few bad inputs per command
(bad option values, an unknown key, ``--steps 0`` ...) are run too: their exit codes and the
files they write (none) must agree; their stderr messages are compared and printed
separately under "messages changed", which does not count as a difference, since messages are
allowed to change.

How to run it
-------------
::

    /tmp/old/.venv/bin/python scripts/compare_behaviour.py --old /tmp/old/.venv/bin/rollerworm \\
        --new /work/main/.venv/bin/rollerworm --out /tmp/cmp [--quick]

``--quick`` runs the paper sample only; ``--only REGEX`` the runs whose name matches;
``--compare-only`` runs nothing and compares the runs already in ``--out`` again. The old and
the new side run in parallel (two processes at a time), each run with ``CI=true`` (no progress
bars), ``PYTHONHASHSEED=0`` and ``MPLBACKEND=Agg``; the whole set (97 runs per side) took
17 minutes on two busy cores, ``--quick`` (45 runs) 4 minutes. ``explore`` runs 4 trials with
``--workers 1 --batch 2 --seed 0``, which repeat exactly (its times and dask addresses are
ignored). The script needs numpy: run it with a venv's python (any of the two). The output folder
holds ``old/`` and ``new/`` (one folder per run with ``stdout.txt``, ``stderr.txt``,
``exit_code.txt`` and the ``out/`` folder the command wrote), ``inputs/`` (the copied samples
and the bad-input files both sides read) and ``differences.json``. Prints a table per run and
the line ``N values compared, D differ``; exit 1 if any value differs, else 0.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import re
import shutil
import sqlite3
import struct
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

REL_TOL = 1e-9
ABS_TOL = 1e-12
QUICK_SAMPLE = "paper-a75-z20"
SPACE_GLOB = "explore-*.toml"
TOLERANCE_GLOB = "tolerances-*.toml"  # tolerance files, not designs
OUT_MARK = "<OUT>"

IGNORED_KEY = re.compile(
    r"^(timings?|elapsed\w*|durations?|seconds|\w+_s|\w+_seconds|datetime_\w+|scheduler|"
    r"dashboard)$"
)
"""Key (and CSV column) names whose values are not compared: times and run addresses."""

NOT_SECONDS = re.compile(r"_(mm|m|um|rad|deg|pa|mpa|n|rpm)_s$", re.IGNORECASE)
"""``*_s`` keys that are a unit per second (``sliding_velocity_mm_s``) or pascal seconds
(``viscosity_Pa_s``), not a time: these are compared."""


def ignored_key(name: str) -> bool:
    """A key or column that :data:`IGNORED_KEY` names and :data:`NOT_SECONDS` does not keep."""
    return bool(IGNORED_KEY.match(name)) and not NOT_SECONDS.search(name)


TEXT_MASKS: tuple[tuple[str, re.Pattern[str], str], ...] = (
    ("build's run time 'in X s'", re.compile(r"\bin \d+(\.\d+)? s\b"), "in <T> s"),
    (
        "dask addresses tcp://HOST:PORT, http://HOST:PORT/...",
        re.compile(r"\b(tcp|http)://[\w.\-]+:\d+[\w/]*"),
        "<ADDRESS>",
    ),
)
"""Masks applied to stdout/stderr text before comparing: (description, pattern, replacement)."""

NUMBER = re.compile(
    r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?"
    r"|(?<![A-Za-z_])[-+]?(?:nan|inf)\b"
)
TEXT_SUFFIXES = {".ngc", ".md", ".toml", ".txt"}
SQLITE_SIDECARS = ("-wal", "-shm", "-journal")


# --------------------------------------------------------------------------- the runs


@dataclass(frozen=True)
class Case:
    """One command line, run once per side.

    Attributes:
        name: Unique id, also the folder name of the run.
        command: The rollerworm command (the table's first column).
        sample: The sample design's stem, or ``-`` for a run that needs none.
        argv: The arguments after ``rollerworm``, with placeholders ``{sample}``, ``{out}``,
            ``{worm}`` (this side's ``build`` of the same sample), ``{space}`` and
            ``{inputs}`` (the copied input folder).
        json_stdout: The stdout is JSON and is compared value by value.
        bad: A refused input: its stderr is compared as a message.
    """

    name: str
    command: str
    sample: str
    argv: tuple[str, ...]
    json_stdout: bool = False
    bad: bool = False


def sample_cases(sample: str) -> list[Case]:
    """The good runs of every command on one sample design (small, deterministic settings).

    Args:
        sample: The sample's file stem, e.g. ``paper-a75-z20``.

    Returns:
        The cases in run order (``build`` before the ``check --worm`` that reads its worm).
    """
    steps48 = ("--steps", "48")
    small_load = ("--torque", "100", "--speed", "300", "--steps", "6", "--slices", "10")
    error = ("--error", "centre_distance=0.02")
    rows: list[tuple[str, str, tuple[str, ...], bool]] = [
        ("info", "info", ("--json",), True),
        ("build", "build", ("--out", "{out}", "--formats", "step,stl,3mf,glb"), False),
        ("check-design", "check", steps48, False),
        ("check-worm", "check", (*steps48, "--worm", "{worm}", "--json"), True),
        ("check-error", "check", (*steps48, *error, "--json"), True),
        ("analyze", "analyze", ("--out", "{out}"), False),
        (
            "sweep",
            "sweep",
            ("--param", "throat_coefficient", "--values", "0.15:0.17:0.01", "--out", "{out}"),
            False,
        ),
        ("tca", "tca", ("--steps", "36", "--json"), True),
        (
            "tca-error",
            "tca",
            (
                "--steps",
                "36",
                *error,
                "--error",
                "shaft_angle=2",
                "--sensitivity",
                "--out",
                "{out}",
                "--json",
            ),
            True,
        ),
        ("load", "load", (*small_load, "--out", "{out}"), False),
        (
            "load-error",
            "load",
            (*small_load, *error, "--roller-spin", "rolling", "--out", "{out}"),
            False,
        ),
        ("machine", "machine", ("--out", "{out}"), False),
        (
            "explore",
            "explore",
            (
                "--space",
                "{space}",
                "--trials",
                "4",
                "--batch",
                "2",
                "--workers",
                "1",
                "--seed",
                "0",
                "--out",
                "{out}",
            ),
            False,
        ),
    ]
    return [
        Case(f"{name}-{sample}", command, sample, (command, "{sample}", *args), js)
        for name, command, args, js in rows
    ]


BAD_FILES = {
    "misspelt.toml": "centre_distance = 75.0\nroller_count = 20\nroller_radius = 7.0\n"
    "roller_radious = 7.5\n",
    "garbage.stl": "this is not an STL file\n",
    "blocker": "a file where a folder is expected\n",
    "space-unknown-key.toml": "roller_radious = [5.0, 10.0]\n",
    "space-reversed.toml": "roller_radius = [10.0, 5.0]\n",
}
"""Files the bad inputs read, written into ``inputs/bad/``."""


def bad_cases(sample: str) -> list[Case]:
    """A few refused inputs per command (bad option values, unknown keys, zero steps ...).

    Args:
        sample: The sample design the options are given with.

    Returns:
        The bad-input cases.
    """
    bad = "{inputs}/bad"
    out = ("--out", "{out}")
    rows: list[tuple[str, tuple[str, ...]]] = [
        ("no-command", ()),
        ("unknown-command", ("frobnicate", "{sample}")),
        ("info-unknown-key", ("info", f"{bad}/misspelt.toml")),
        ("info-missing-file", ("info", f"{bad}/missing.toml")),
        ("info-set-not-a-number", ("info", "{sample}", "--set", "roller_radius=abc")),
        ("info-set-no-equals", ("info", "{sample}", "--set", "roller_radius")),
        ("build-phi1-400", ("build", "{sample}", *out, "--phi1", "400")),
        ("build-unknown-format", ("build", "{sample}", *out, "--formats", "step,obj")),
        ("build-negative-stl-tolerance", ("build", "{sample}", *out, "--stl-tolerance", "-1")),
        ("build-out-is-a-file", ("build", "{sample}", "--out", f"{bad}/blocker")),
        ("build-colliding-rollers", ("build", "{sample}", *out, "--set", "roller_radius=12")),
        ("check-steps-0", ("check", "{sample}", "--steps", "0")),
        ("check-unknown-error", ("check", "{sample}", "--error", "bogus=1")),
        ("check-missing-worm", ("check", "{sample}", "--worm", f"{bad}/missing.step")),
        ("check-garbage-worm", ("check", "{sample}", "--worm", f"{bad}/garbage.stl")),
        ("analyze-unknown-roller-spin", ("analyze", "{sample}", *out, "--roller-spin", "skid")),
        ("analyze-phi1-nan", ("analyze", "{sample}", *out, "--phi1", "nan")),
        (
            "sweep-zero-step",
            ("sweep", "{sample}", "--param", "roller_radius", "--values", "5:11:0", *out),
        ),
        ("sweep-text-param", ("sweep", "{sample}", "--param", "hand", "--values", "1,2", *out)),
        ("tca-steps-0", ("tca", "{sample}", "--steps", "0")),
        ("tca-error-out-of-range", ("tca", "{sample}", "--error", "centre_distance=5")),
        ("tca-split-shift-single", ("tca", "{sample}", "--split-shift", "0.01")),
        ("load-torque-0", ("load", "{sample}", "--torque", "0", "--speed", "300", *out)),
        (
            "load-steps-1",
            ("load", "{sample}", "--torque", "1", "--speed", "300", "--steps", "1", *out),
        ),
        (
            "load-unknown-error",
            ("load", "{sample}", "--torque", "1", "--speed", "300", "--error", "bogus=1", *out),
        ),
        ("machine-tolerance-0", ("machine", "{sample}", *out, "--tolerance", "0")),
        ("machine-feed-0", ("machine", "{sample}", *out, "--feed", "0")),
        ("machine-tool-too-large", ("machine", "{sample}", *out, "--tool-diameter", "100")),
        ("explore-trials-0", ("explore", "{sample}", "--space", "{space}", "--trials", "0", *out)),
        (
            "explore-unknown-space-key",
            (
                "explore",
                "{sample}",
                "--space",
                f"{bad}/space-unknown-key.toml",
                "--trials",
                "2",
                *out,
            ),
        ),
        (
            "explore-reversed-range",
            ("explore", "{sample}", "--space", f"{bad}/space-reversed.toml", "--trials", "2", *out),
        ),
        (
            "explore-workers-0",
            ("explore", "{sample}", "--space", "{space}", "--trials", "2", "--workers", "0", *out),
        ),
    ]
    return [
        Case(
            f"bad-{name}",
            argv[0] if argv else "-",
            sample if "{sample}" in argv else "-",
            argv,
            bad=True,
        )
        for name, argv in rows
    ]


@dataclass(frozen=True)
class Side:
    """One executable and the folder its runs write into.

    Attributes:
        label: ``old`` or ``new``.
        exe: Path of the ``rollerworm`` executable.
        root: Folder of this side's runs.
    """

    label: str
    exe: Path
    root: Path

    def run_dir(self, case: Case) -> Path:
        """The folder of one run (stdout, stderr, exit code, ``out/``)."""
        return self.root / case.name

    def out_dir(self, case: Case) -> Path:
        """The ``--out`` folder of one run."""
        return self.run_dir(case) / "out"


def fill(case: Case, side: Side, inputs: Path, space: Path) -> list[str]:
    """The argv of ``case`` on ``side`` with every placeholder replaced.

    Args:
        case: The run.
        side: The side it runs on.
        inputs: The copied input folder.
        space: The explore search-space file.

    Returns:
        The arguments after the executable.
    """
    worm = side.root / f"build-{case.sample}" / "out" / "worm.step"
    values = {
        "sample": str(inputs / f"{case.sample}.toml"),
        "out": str(side.out_dir(case)),
        "worm": str(worm),
        "space": str(space),
        "inputs": str(inputs),
    }
    return [arg.format(**values) for arg in case.argv]


def run_side(
    side: Side, cases: list[Case], inputs: Path, space: Path, env: dict[str, str]
) -> float:
    """Run every case on one side, one after the other; save stdout, stderr and exit code.

    Args:
        side: The executable and its folder.
        cases: The runs, in order.
        inputs: The copied input folder.
        space: The explore search-space file.
        env: The environment of every run.

    Returns:
        The wall time in seconds.
    """
    start = time.perf_counter()
    for case in cases:
        folder = side.run_dir(case)
        folder.mkdir(parents=True)
        proc = subprocess.run(
            [str(side.exe), *fill(case, side, inputs, space)],
            cwd=folder,
            env=env,
            stdin=subprocess.DEVNULL,
            capture_output=True,
            text=True,
            errors="replace",
        )
        (folder / "stdout.txt").write_text(proc.stdout, encoding="utf-8")
        (folder / "stderr.txt").write_text(proc.stderr, encoding="utf-8")
        (folder / "exit_code.txt").write_text(f"{proc.returncode}\n", encoding="utf-8")
    return time.perf_counter() - start


# --------------------------------------------------------------------------- comparing


@dataclass
class Tally:
    """What the comparison of one run found.

    Attributes:
        files: Files compared.
        values: Values compared (leaves of JSON, CSV cells, lines, sizes, exit codes ...).
        differences: ``(where, old, new)`` of each value that differs.
        messages: ``(where, old, new)`` of each stderr message that changed (bad inputs).
        ignored: Paths of the values skipped by :data:`IGNORED_KEY`.
    """

    files: int = 0
    values: int = 0
    differences: list[tuple[str, str, str]] = field(default_factory=list)
    messages: list[tuple[str, str, str]] = field(default_factory=list)
    ignored: set[str] = field(default_factory=set)

    def check(self, same: bool, where: str, old: object, new: object) -> None:
        """Count one compared value; record it when it differs."""
        self.values += 1
        if not same:
            self.differences.append((where, short(old), short(new)))


def short(value: object, limit: int = 160) -> str:
    """``repr`` of a value cut to ``limit`` characters for the report."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def numbers_close(a: float, b: float) -> bool:
    """Equal within :data:`REL_TOL` / :data:`ABS_TOL`; NaN equals NaN."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return math.isclose(a, b, rel_tol=REL_TOL, abs_tol=ABS_TOL)


def as_number(text: str) -> float | None:
    """The float a text cell holds, or None when it is not a number."""
    try:
        return float(text)
    except ValueError:
        return None


def key_path(path: str, key: object) -> str:
    """``path`` extended by a mapping key or a list index."""
    if isinstance(key, int):
        return f"{path}[{key}]"
    return f"{path}{key}" if not path or path.endswith(":") else f"{path}.{key}"


def generic_key(path: str) -> str:
    """A path with its list indices folded (``[3]`` -> ``[*]``), for the list of ignored keys."""
    return re.sub(r"\[\d+\]", "[*]", path)


def mask(text: str, out_roots: tuple[str, ...]) -> str:
    """Replace a side's own folder by :data:`OUT_MARK` in a string."""
    for root in out_roots:
        text = text.replace(root, OUT_MARK)
    return text


def compare_values(
    old: object, new: object, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """Compare two decoded JSON values recursively, counting every leaf.

    Args:
        old: The old side's value.
        new: The new side's value.
        where: The path of the value, e.g. ``report.json:timings``.
        tally: Where the counts go.
        roots: The two sides' folders, masked in strings.
    """
    if isinstance(old, dict) and isinstance(new, dict):
        tally.check(
            set(old) == set(new),
            f"{where} (keys)",
            sorted(set(old) - set(new)),
            sorted(set(new) - set(old)),
        )
        for key in old:
            if key not in new:
                continue
            path = key_path(where, key)
            if ignored_key(str(key)):
                tally.ignored.add(generic_key(path))
                continue
            compare_values(old[key], new[key], path, tally, roots)
    elif isinstance(old, list) and isinstance(new, list):
        tally.check(len(old) == len(new), f"{where} (length)", len(old), len(new))
        for k, (a, b) in enumerate(zip(old, new, strict=False)):
            compare_values(a, b, key_path(where, k), tally, roots)
    elif isinstance(old, bool) or isinstance(new, bool) or old is None or new is None:
        tally.check(old is new or old == new and type(old) is type(new), where, old, new)
    elif isinstance(old, (int, float)) and isinstance(new, (int, float)):
        tally.check(numbers_close(float(old), float(new)), where, old, new)
    elif isinstance(old, str) and isinstance(new, str):
        tally.check(mask(old, roots) == mask(new, roots), where, old, new)
    else:
        tally.check(old == new, f"{where} (type)", old, new)


def compare_lines(
    old: list[str], new: list[str], where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """Compare two texts line by line; numbers inside a line to the tolerance.

    Args:
        old: The old side's lines.
        new: The new side's lines.
        where: The file or stream the lines come from.
        tally: Where the counts go.
        roots: The two sides' folders, masked in the lines.
    """
    tally.check(len(old) == len(new), f"{where} (line count)", len(old), len(new))
    for k, (a, b) in enumerate(zip(old, new, strict=False), start=1):
        a, b = mask(a, roots), mask(b, roots)
        tally.check(a == b or lines_close(a, b), f"{where}:{k}", a, b)


def lines_close(a: str, b: str) -> bool:
    """Two lines equal but for numbers that agree to the tolerance."""
    if NUMBER.sub("#", a) != NUMBER.sub("#", b):
        return False
    xs, ys = NUMBER.findall(a), NUMBER.findall(b)
    return all(numbers_close(float(x), float(y)) for x, y in zip(xs, ys, strict=False))


def compare_json_text(old: str, new: str, where: str, tally: Tally, roots: tuple[str, str]) -> None:
    """Parse two JSON texts and compare them value by value (a parse error is a difference)."""
    try:
        a, b = json.loads(old), json.loads(new)
    except json.JSONDecodeError as exc:
        tally.check(old == new, f"{where} (not JSON: {exc.msg})", old[:80], new[:80])
        return
    compare_values(a, b, where, tally, roots)


def compare_json_file(
    old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """A JSON file, value by value."""
    compare_json_text(
        old.read_text(encoding="utf-8"), new.read_text(encoding="utf-8"), f"{where}:", tally, roots
    )


def compare_csv_file(
    old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """A CSV file, cell by cell; the columns :data:`IGNORED_KEY` names are skipped."""
    a = list(csv.reader(io.StringIO(old.read_text(encoding="utf-8"))))
    b = list(csv.reader(io.StringIO(new.read_text(encoding="utf-8"))))
    header = a[0] if a else []
    tally.check(len(a) == len(b), f"{where} (row count)", len(a), len(b))
    for r, (row_a, row_b) in enumerate(zip(a, b, strict=False)):
        tally.check(
            len(row_a) == len(row_b), f"{where} row {r} (cell count)", len(row_a), len(row_b)
        )
        for c, (x, y) in enumerate(zip(row_a, row_b, strict=False)):
            column = header[c] if c < len(header) else str(c)
            if r and ignored_key(column):
                tally.ignored.add(f"{where} column {column}")
                continue
            nx, ny = as_number(x), as_number(y)
            same = (
                numbers_close(nx, ny)
                if nx is not None and ny is not None
                else mask(x, roots) == mask(y, roots)
            )
            tally.check(same, f"{where} row {r} column {column}", x, y)


def compare_text_file(
    old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """A text file (G-code, Markdown, TOML), line by line."""
    compare_lines(
        old.read_text(encoding="utf-8").splitlines(),
        new.read_text(encoding="utf-8").splitlines(),
        where,
        tally,
        roots,
    )


STEP_FILE_NAME = re.compile(r"FILE_NAME\s*\(.*?\)\s*;", re.DOTALL)
STEP_STATEMENT = re.compile(r"#(\d+)\s*=\s*(.*?);\s*$", re.DOTALL)
STEP_REF = re.compile(r"#(\d+)")
STEP_STYLE = {
    "MECHANICAL_DESIGN_GEOMETRIC_PRESENTATION_REPRESENTATION",
    "STYLED_ITEM",
    "PRESENTATION_STYLE_ASSIGNMENT",
    "SURFACE_STYLE_USAGE",
    "SURFACE_SIDE_STYLE",
    "SURFACE_STYLE_FILL_AREA",
    "FILL_AREA_STYLE",
    "FILL_AREA_STYLE_COLOUR",
    "COLOUR_RGB",
    "DRAUGHTING_PRE_DEFINED_COLOUR",
    "CURVE_STYLE",
    "OVER_RIDING_STYLED_ITEM",
}
"""Entities of a STEP file's colour section. OCCT writes them in an order that changes from
run to run of the same code (the same entities, other numbers), so they are compared by what
they say: which entity gets which colour (:func:`step_colours`)."""


def step_parts(path: Path) -> tuple[list[str], dict[int, str], dict[int, str]]:
    """A STEP file split into its header lines (``FILE_NAME`` dropped), its shape entities and
    its colour entities (number -> text with whitespace folded)."""
    text = path.read_text(encoding="utf-8", errors="replace")
    head, _, data = STEP_FILE_NAME.sub("FILE_NAME(<dropped>);", text, count=1).partition("DATA;")
    shapes: dict[int, str] = {}
    styles: dict[int, str] = {}
    for chunk in re.split(r";\s*\n", data):
        found = STEP_STATEMENT.match(chunk.strip() + ";")
        if found:
            body = " ".join(found.group(2).split())
            kind = body.split("(", 1)[0].strip()
            (styles if kind in STEP_STYLE else shapes)[int(found.group(1))] = body
    return head.splitlines(), shapes, styles


def step_colours(styles: dict[int, str]) -> list[list[object]]:
    """Each styled entity's number with the colours its style chain leads to, sorted."""

    def colours(ref: int, seen: set[int]) -> list[str]:
        body = styles.get(ref)
        if body is None or ref in seen:
            return []
        seen.add(ref)
        if body.startswith(("COLOUR_RGB", "DRAUGHTING_PRE_DEFINED_COLOUR")):
            return [STEP_REF.sub("#", body)]
        return [c for r in STEP_REF.findall(body) for c in colours(int(r), seen)]

    items = []
    for body in styles.values():
        if body.startswith("STYLED_ITEM"):
            refs = [int(r) for r in STEP_REF.findall(body)]
            items.append([refs[-1], sorted(c for r in refs[:-1] for c in colours(r, set()))])
    return sorted(items, key=repr)


def compare_step_file(
    old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """A STEP file: header lines (``FILE_NAME`` dropped, it holds the time stamp), every shape
    entity by number, and the colour of every styled entity (:data:`STEP_STYLE`)."""
    (head_a, shapes_a, styles_a), (head_b, shapes_b, styles_b) = step_parts(old), step_parts(new)
    tally.ignored.add(".step FILE_NAME header statement (time stamp)")
    tally.ignored.add(".step numbering and order of the colour entities (compared by meaning)")
    compare_lines(head_a, head_b, f"{where} header", tally, roots)
    tally.check(
        len(shapes_a) == len(shapes_b), f"{where} (entity count)", len(shapes_a), len(shapes_b)
    )
    for number, body in shapes_a.items():
        other = shapes_b.get(number, "")
        tally.check(body == other or lines_close(body, other), f"{where}:#{number}", body, other)
    compare_values(step_colours(styles_a), step_colours(styles_b), f"{where}:colours", tally, roots)


def stl_triangles(path: Path) -> np.ndarray:
    """The triangles of an STL file (binary or ASCII), shape ``(n, 3, 3)``."""
    data = path.read_bytes()
    if len(data) >= 84:
        (count,) = struct.unpack_from("<I", data, 80)
        if 84 + 50 * count == len(data):
            record = np.dtype([("normal", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
            return np.frombuffer(data, dtype=record, count=count, offset=84)["v"].astype(float)
    text = data.decode("ascii", errors="replace")
    coords = [
        float(x)
        for line in text.splitlines()
        if line.strip().startswith("vertex")
        for x in line.split()[1:4]
    ]
    return np.asarray(coords, dtype=float).reshape(-1, 3, 3)


def stl_figures(path: Path) -> dict[str, float | list[float]]:
    """Triangle count, volume, area and bounding box of an STL file."""
    tri = stl_triangles(path)
    if len(tri) == 0:
        return {"triangles": 0}
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    volume = float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6)
    return {
        "triangles": len(tri),
        "volume_mm3": volume,
        "area_mm2": float(np.linalg.norm(cross, axis=1).sum() / 2),
        "bbox_min": tri.reshape(-1, 3).min(axis=0).tolist(),
        "bbox_max": tri.reshape(-1, 3).max(axis=0).tolist(),
    }


def compare_stl_file(
    old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """An STL file by triangle count, volume, area and bounding box."""
    compare_values(stl_figures(old), stl_figures(new), f"{where}:", tally, roots)


def glb_parts(path: Path) -> tuple[object, int]:
    """The JSON chunk (decoded) and the binary chunk's length of a GLB file."""
    data = path.read_bytes()
    doc, binary, offset = None, 0, 12
    while offset + 8 <= len(data):
        length, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8 : offset + 8 + length]
        if kind == 0x4E4F534A:  # "JSON"
            doc = json.loads(chunk.decode("utf-8"))
        else:
            binary += length
        offset += 8 + length
    return doc, binary


def compare_glb_file(
    old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """A GLB file by its JSON chunk value by value and its binary chunk's size."""
    (doc_a, bin_a), (doc_b, bin_b) = glb_parts(old), glb_parts(new)
    compare_values(doc_a, doc_b, f"{where}:json:", tally, roots)
    tally.check(bin_a == bin_b, f"{where}:binary chunk size", bin_a, bin_b)


def sqlite_dump(path: Path) -> dict[str, list[dict[str, object]]]:
    """Every table of an SQLite file (read from a copy with its WAL), rows sorted.

    Text cells holding JSON objects or lists are decoded, so their keys are compared (and
    their time keys ignored) like any JSON.
    """
    with tempfile.TemporaryDirectory() as tmp:
        for suffix in ("", *SQLITE_SIDECARS):
            if Path(f"{path}{suffix}").exists():
                shutil.copy2(f"{path}{suffix}", Path(tmp) / f"db{suffix}")
        con = sqlite3.connect(Path(tmp) / "db")
        try:
            tables = [
                r[0]
                for r in con.execute(
                    "SELECT name FROM sqlite_master WHERE type='table' ORDER BY name"
                )
            ]
            dump = {}
            for table in tables:
                cur = con.execute(f'SELECT * FROM "{table}"')
                names = [d[0] for d in cur.description]
                rows = sorted(cur.fetchall(), key=repr)
                dump[table] = [
                    {n: decoded(v) for n, v in zip(names, row, strict=True)} for row in rows
                ]
        finally:
            con.close()
    return dump


def decoded(value: object) -> object:
    """A cell's value, its JSON decoded when it is a text holding an object or a list."""
    if isinstance(value, str) and value[:1] in "{[":
        try:
            return json.loads(value)
        except json.JSONDecodeError:
            return value
    return value


def compare_sqlite_file(
    old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]
) -> None:
    """An SQLite file (optuna's ``study.db``), table by table and row by row."""
    compare_values(sqlite_dump(old), sqlite_dump(new), f"{where}:", tally, roots)


def compare_size(old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]) -> None:
    """A binary file by its size."""
    a, b = old.stat().st_size, new.stat().st_size
    tally.check(a == b, f"{where} (size)", a, b)


def compare_nothing(old: Path, new: Path, where: str, tally: Tally, roots: tuple[str, str]) -> None:
    """A file compared only by its presence (SQLite's WAL/shared-memory sidecars)."""
    tally.ignored.add(f"contents of SQLite sidecar files ({', '.join(SQLITE_SIDECARS)})")


Comparer = Callable[[Path, Path, str, Tally, tuple[str, str]], None]


def comparer_for(path: Path) -> Comparer:
    """The comparison for a file, chosen by its name."""
    name = path.name.lower()
    if name.endswith(SQLITE_SIDECARS):
        return compare_nothing
    by_suffix: dict[str, Comparer] = {
        ".json": compare_json_file,
        ".csv": compare_csv_file,
        ".step": compare_step_file,
        ".stp": compare_step_file,
        ".stl": compare_stl_file,
        ".glb": compare_glb_file,
        ".db": compare_sqlite_file,
        ".sqlite": compare_sqlite_file,
    }
    if path.suffix.lower() in TEXT_SUFFIXES:
        return compare_text_file
    return by_suffix.get(path.suffix.lower(), compare_size)


def files_under(folder: Path) -> set[str]:
    """Relative paths of every file under ``folder`` (empty when it does not exist)."""
    if not folder.is_dir():
        return set()
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()}


def masked_stream(path: Path, roots: tuple[str, str]) -> list[str]:
    """A saved stdout/stderr with the sides' folders and :data:`TEXT_MASKS` masked."""
    text = mask(path.read_text(encoding="utf-8"), roots)
    for _, pattern, replacement in TEXT_MASKS:
        text = pattern.sub(replacement, text)
    return text.splitlines()


def compare_case(case: Case, old: Side, new: Side) -> Tally:
    """Compare one run of both sides: exit code, streams and every file written.

    Args:
        case: The run.
        old: The old side.
        new: The new side.

    Returns:
        The tally of the run.
    """
    tally = Tally()
    a_dir, b_dir = old.run_dir(case), new.run_dir(case)
    roots = (str(old.root), str(new.root))
    codes = [(d / "exit_code.txt").read_text().strip() for d in (a_dir, b_dir)]
    tally.check(codes[0] == codes[1], "exit code", *codes)
    a_out, b_out = (
        masked_stream(a_dir / "stdout.txt", roots),
        masked_stream(b_dir / "stdout.txt", roots),
    )
    if case.json_stdout and codes[0] == "0":
        compare_json_text("\n".join(a_out), "\n".join(b_out), "stdout:", tally, roots)
    else:
        compare_lines(a_out, b_out, "stdout", tally, roots)
    a_err, b_err = (
        masked_stream(a_dir / "stderr.txt", roots),
        masked_stream(b_dir / "stderr.txt", roots),
    )
    if a_err != b_err:
        tally.messages.append(("stderr", "\n".join(a_err), "\n".join(b_err)))
    a_files, b_files = files_under(old.out_dir(case)), files_under(new.out_dir(case))
    tally.check(
        a_files == b_files, "files written", sorted(a_files - b_files), sorted(b_files - a_files)
    )
    for rel in sorted(a_files & b_files):
        tally.files += 1
        comparer_for(Path(rel))(old.out_dir(case) / rel, new.out_dir(case) / rel, rel, tally, roots)
    return tally


# --------------------------------------------------------------------------- the report


def print_table(cases: list[Case], tallies: list[Tally]) -> None:
    """The per-run table: command, sample, case, files, values, differences, messages."""
    heads = ("command", "sample", "run", "files", "values", "differ", "msgs changed")
    rows = [
        (
            c.command,
            c.sample,
            c.name,
            str(t.files),
            str(t.values),
            str(len(t.differences)),
            str(len(t.messages)),
        )
        for c, t in zip(cases, tallies, strict=False)
    ]
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(heads)]
    for row in (heads, tuple("-" * w for w in widths), *rows):
        print(
            "  ".join(
                c.rjust(w) if k >= 3 else c.ljust(w)
                for k, (c, w) in enumerate(zip(row, widths, strict=False))
            )
        )


def print_findings(
    title: str, cases: list[Case], found: Iterator[tuple[Case, list]], limit: int
) -> None:
    """Print ``(where, old, new)`` findings per run, at most ``limit`` per run."""
    items = [(c, f) for c, f in found if f]
    if not items:
        return
    print(f"\n{title}:")
    for case, findings in items:
        print(f"  {case.name}:")
        for where, a, b in findings[:limit]:
            print(f"    {where}\n      old: {a}\n      new: {b}")
        if len(findings) > limit:
            print(f"    ... {len(findings) - limit} more (differences.json)")


def write_json_report(
    path: Path, cases: list[Case], tallies: list[Tally], ignored: list[str]
) -> None:
    """``differences.json``: every difference and changed message of every run."""
    doc = {
        "ignored": ignored,
        "runs": [
            {
                "run": c.name,
                "command": c.command,
                "sample": c.sample,
                "files": t.files,
                "values": t.values,
                "differences": [dict(where=w, old=a, new=b) for w, a, b in t.differences],
                "messages_changed": [dict(where=w, old=a, new=b) for w, a, b in t.messages],
            }
            for c, t in zip(cases, tallies, strict=False)
        ],
    }
    path.write_text(json.dumps(doc, indent=1), encoding="utf-8")


# --------------------------------------------------------------------------- main


def prepare_inputs(samples: Path, inputs: Path, quick: bool) -> tuple[list[str], Path]:
    """Copy the sample designs and write the bad-input files both sides read.

    Args:
        samples: The folder holding ``*.toml`` designs, the ``explore-*.toml`` space and the
            ``tolerances-*.toml`` tolerance files.
        inputs: The folder to fill.
        quick: Only the paper sample.

    Returns:
        The sample stems to run and the copied search-space file.
    """
    inputs.mkdir(parents=True)
    spaces = sorted(samples.glob(SPACE_GLOB))
    if not spaces:
        raise SystemExit(f"no {SPACE_GLOB} search-space file in {samples}")
    for path in samples.glob("*.toml"):
        shutil.copy2(path, inputs / path.name)
    (inputs / "bad").mkdir()
    for name, text in BAD_FILES.items():
        (inputs / "bad" / name).write_text(text, encoding="utf-8")
    inputs_only = set(spaces) | set(samples.glob(TOLERANCE_GLOB))
    designs = sorted(p.stem for p in samples.glob("*.toml") if p not in inputs_only)
    if quick:
        designs = [QUICK_SAMPLE]
    return designs, inputs / spaces[0].name


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    """The command line of this script."""
    here = Path(__file__).resolve().parent.parent
    p = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--old", required=True, type=Path, help="the old rollerworm executable")
    p.add_argument("--new", required=True, type=Path, help="the new rollerworm executable")
    p.add_argument(
        "--out",
        required=True,
        type=Path,
        help="working folder (emptied first): old/, new/, inputs/, differences.json",
    )
    p.add_argument("--quick", action="store_true", help=f"only the sample {QUICK_SAMPLE}")
    p.add_argument(
        "--samples",
        type=Path,
        default=here / "samples",
        help="folder of the sample designs (default: this repository's samples/)",
    )
    p.add_argument("--only", metavar="REGEX", help="run only the cases whose name matches")
    p.add_argument("--limit", type=int, default=20, help="differences printed per run")
    p.add_argument(
        "--compare-only",
        action="store_true",
        help="run nothing: compare the runs already in --out again",
    )
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    """Run every case on both sides, compare, print the tables; 1 if any value differs."""
    args = parse_args(argv)
    for exe in (args.old, args.new):
        if not os.access(exe, os.X_OK):
            raise SystemExit(f"not an executable: {exe}")
    out = args.out.resolve()
    if args.compare_only:
        designs = sorted(p.name.removeprefix("info-") for p in (out / "old").glob("info-*"))
        space = Path()
    else:
        if out.exists():
            shutil.rmtree(out)
        designs, space = prepare_inputs(args.samples, out / "inputs", args.quick)
    cases = [c for s in designs for c in sample_cases(s)] + bad_cases(QUICK_SAMPLE)
    if args.only:
        cases = [c for c in cases if re.search(args.only, c.name)]
    if args.compare_only:
        cases = [c for c in cases if (out / "old" / c.name / "exit_code.txt").exists()]
    old = Side("old", args.old.absolute(), out / "old")
    new = Side("new", args.new.absolute(), out / "new")
    env = {**os.environ, "CI": "true", "PYTHONHASHSEED": "0", "MPLBACKEND": "Agg"}
    env.pop("PYTHONPATH", None)
    print(
        f"{len(cases)} runs per side ({', '.join(designs)}); old {old.exe}, new {new.exe}",
        flush=True,
    )
    start = time.perf_counter()
    if not args.compare_only:
        with ThreadPoolExecutor(max_workers=2) as pool:
            walls = list(
                pool.map(lambda side: run_side(side, cases, out / "inputs", space, env), (old, new))
            )
        print(
            f"ran in {time.perf_counter() - start:.0f} s (old {walls[0]:.0f} s, new "
            f"{walls[1]:.0f} s of running)\n",
            flush=True,
        )

    tallies = [compare_case(c, old, new) for c in cases]
    print_table(cases, tallies)
    print_findings(
        "DIFFERENCES (behaviour)",
        cases,
        ((c, t.differences) for c, t in zip(cases, tallies, strict=False)),
        args.limit,
    )
    print_findings(
        "messages changed (stderr; allowed, not counted as differences)",
        cases,
        ((c, t.messages) for c, t in zip(cases, tallies, strict=False)),
        args.limit,
    )
    ignored = sorted(set().union(*(t.ignored for t in tallies)))
    masks = [f"text: {d} -> {r}" for d, _, r in TEXT_MASKS]
    masks.append(f"strings: each side's output folder -> {OUT_MARK}")
    print("\nignored (not compared):")
    for item in ignored + masks:
        print(f"  {item}")
    write_json_report(out / "differences.json", cases, tallies, ignored + masks)
    values = sum(t.values for t in tallies)
    differ = sum(len(t.differences) for t in tallies)
    messages = sum(len(t.messages) for t in tallies)
    print(
        f"\n{sum(t.files for t in tallies)} files, {messages} messages changed; "
        f"total {time.perf_counter() - start:.0f} s"
    )
    print(f"{values} values compared, {differ} differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
