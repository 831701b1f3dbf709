"""Run the worked examples of the documentation and write their output to ``docs/examples/``.

Every command output shown on the documentation site is a file ``docs/examples/<id>.txt``
written by this script and included by the pages (``--8<-- "docs/examples/<id>.txt"``,
pymdownx.snippets); nobody types an output into a page. Each file holds the command line
(``$ rollerworm ...``) followed by what the command printed on stdout (and, for an example
that shows a refused input, its one line on stderr), so a changed output or a changed option
shows in the diff of the committed files. ``tests/test_docs_examples.py`` runs the cheap
examples again and compares; the expensive ones are marked ``proof`` there.

    python scripts/docs_examples.py                 # run every example, rewrite the files
    python scripts/docs_examples.py info tca-json   # only these ids
    python scripts/docs_examples.py --cheap         # only the examples the default tests re-run
    python scripts/docs_examples.py --check         # compare, not write; exit 1 on a difference

Rules that keep the files stable:

* ``{out}`` in an example's arguments is a fresh temporary folder for the run; the files show
  it as ``out/<id>`` (the command line and every path the command prints).
* timings and ports are masked (``MASKS``): every ``in <number> s`` (the line ``rollerworm
  build`` prints) becomes ``in <t> s``, the local dask cluster's ``tcp://127.0.0.1:PORT`` of
  ``rollerworm explore`` becomes ``tcp://127.0.0.1:<port>``; no other example prints a time.
* an example with ``lines`` shows an excerpt: the first that many lines of the output, then a
  line ``...`` (``tca --json`` also prints every step's row after the summary).
* the comparison (:func:`compare`) goes token by token: words and punctuation must be equal
  (runs of blanks count as one blank, so a column that widens is not a difference); numbers
  are parsed and must be equal after rounding to the digits the committed text prints them
  with (``0.12834`` accepts 0.128335..0.128345; a float printed with more than 10 significant
  digits, Python's full ``repr`` in ``--json`` output, is compared at 10 of them).

The commands run as ``python -m rollerworm.cli`` with this interpreter, from the repository
root, so the documented relative paths (``samples/...``) are the ones used, with ``CI=true``
(no progress bars) and ``COLUMNS=100`` (argparse wraps ``--help`` at that width).
"""

from __future__ import annotations

import argparse
import math
import os
import re
import shlex
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
EXAMPLES_DIR = REPO / "docs" / "examples"
SAMPLE = "samples/paper-a75-z20.toml"
WORKED_ERRORS = ["--error", "centre_distance=0.02", "--error", "shaft_angle=2"]


@dataclass(frozen=True)
class Example:
    """One documented command: its file id, its arguments after ``rollerworm``, its cost."""

    id: str
    argv: tuple[str, ...]
    proof: bool = False  # expensive: the tests re-run it only with ``pytest -m proof``
    exit_code: int = 0  # the exit code the example shows (2: a refused input)
    stderr: bool = False  # show stderr after stdout (the one-line error of a refused input)
    lines: int | None = None  # an excerpt: the first this many lines, then a line "..."


EXAMPLES: tuple[Example, ...] = (
    Example("info", ("info", SAMPLE)),
    Example(
        "info-refused", ("info", SAMPLE, "--set", "roller_radius=12"), exit_code=2, stderr=True
    ),
    Example("tca-json", ("tca", SAMPLE, *WORKED_ERRORS, "--steps", "36", "--json"), lines=30),
    Example("analyze", ("analyze", SAMPLE, "--out", "{out}")),
    Example("tca", ("tca", SAMPLE, *WORKED_ERRORS), proof=True),
    Example("tca-split", ("tca", "samples/split.toml", *WORKED_ERRORS), proof=True),
    Example("tca-sensitivity", ("tca", SAMPLE, "--sensitivity"), proof=True),
    Example("check", ("check", SAMPLE, "--steps", "24"), proof=True),
    Example(
        "load", ("load", SAMPLE, "--torque", "100", "--speed", "300", "--out", "{out}"), proof=True
    ),
    Example("machine", ("machine", SAMPLE, "--out", "{out}"), proof=True),
    Example("stiffness", ("stiffness", SAMPLE, "--torque", "100", "--out", "{out}"), proof=True),
    Example(
        "stiffness-play",
        (
            "stiffness",
            SAMPLE,
            "--torque",
            "100",
            "--error",
            "roller_radius=-0.005",
            "--out",
            "{out}",
        ),
        proof=True,
    ),
    Example("probe-plan", ("probe-plan", SAMPLE, "--out", "{out}"), proof=True),
    Example(
        "inspect",
        (
            "inspect",
            SAMPLE,
            "--measured",
            "samples/measured-a75-z20.csv",
            "--probe-radius",
            "1",
            "--out",
            "{out}",
        ),
        proof=True,
    ),
    Example(
        "sweep",
        ("sweep", SAMPLE, "--param", "roller_radius", "--values", "5:8:1", "--out", "{out}"),
        proof=True,
    ),
    Example("build", ("build", SAMPLE, "--out", "{out}"), proof=True),
    Example(
        "report",
        ("report", SAMPLE, "--out", "{out}", "--torque", "50", "--speed", "30"),
        proof=True,
    ),
    Example(
        "explore",
        (
            "explore",
            SAMPLE,
            "--space",
            "samples/explore-a75-z20.toml",
            "--trials",
            "16",
            "--workers",
            "2",
            "--verify",
            "1",
            "--out",
            "{out}",
        ),
        proof=True,
    ),
)

COMMANDS = (
    "info",
    "build",
    "check",
    "analyze",
    "sweep",
    "tca",
    "load",
    "machine",
    "explore",
    "tolerance",
    "stiffness",
    "probe-plan",
    "inspect",
    "report",
)
# every command's --help, shown on its page as the option reference (argparse wraps at COLUMNS)
EXAMPLES += tuple(Example(f"{command}-help", (command, "--help")) for command in COMMANDS)

BY_ID = {example.id: example for example in EXAMPLES}

# (pattern, replacement) applied to every output before it is written or compared
MASKS: tuple[tuple[re.Pattern[str], str], ...] = (
    (re.compile(r"\bin \d+(?:\.\d+)? s\b"), "in <t> s"),  # build: "wrote 10 files to DIR in 10.6 s"
    (re.compile(r"tcp://127\.0\.0\.1:\d+"), "tcp://127.0.0.1:<port>"),  # explore's local cluster
)

# a number: not glued to a word or a dot before it (so "a75", "roller_01", "1..4"'s 4 stay words)
_NUMBER = re.compile(r"(?<![\w.])[-+]?\d+(?:\.(\d+))?(?:[eE]([-+]?\d+))?(?![\w.]*\w)")
# a full repr (--json) is compared at 10 significant digits: its 11th and 12th vary with the CPU
# (the tca's JSON differed at 1e-11 relative between two machines of this workplace)
_MAX_SIGNIFICANT = 10
# ... and to _REPR_FLOOR absolute: a difference of two such values (a peak-to-peak) keeps their
# absolute round-off only; the tca's angles, radians up to 2 pi, carry 2 pi eps = 1.4e-15 rad =
# 3e-10 arcsec, and an AMD EPYC printed the 0.2778 arcsec peak-to-peak 3.8e-10 off another CPU's
_REPR_FLOOR = 1e-9


def command_line(example: Example) -> str:
    """The command as the documentation shows it (``{out}`` as ``out/<id>``)."""
    shown = [arg.replace("{out}", f"out/{example.id}") for arg in example.argv]
    return "rollerworm " + shlex.join(shown)


def mask(text: str) -> str:
    """Apply :data:`MASKS` (timings) to an output."""
    for pattern, replacement in MASKS:
        text = pattern.sub(replacement, text)
    return text


def run_example(example: Example, python: str = sys.executable) -> str:
    """Run one example from the repository root; return the text of its ``docs/examples`` file.

    Raises ``RuntimeError`` when the command's exit code is not the example's.
    """
    with tempfile.TemporaryDirectory(prefix=f"docs-{example.id}-") as tmp:
        out = str(Path(tmp) / "out")
        argv = [arg.replace("{out}", out) for arg in example.argv]
        proc = subprocess.run(
            [python, "-m", "rollerworm.cli", *argv],
            cwd=REPO,
            capture_output=True,
            text=True,
            env={**os.environ, "CI": "true", "COLUMNS": "100"},
        )
        if proc.returncode != example.exit_code:
            raise RuntimeError(
                f"{example.id}: `{command_line(example)}` exited "
                f"{proc.returncode}, expected {example.exit_code}:\n"
                f"{proc.stdout}{proc.stderr}"
            )
        output = proc.stdout + (proc.stderr if example.stderr else "")
        output = output.replace(out, f"out/{example.id}")
    shown = output.rstrip().split("\n")
    if example.lines is not None and len(shown) > example.lines:
        output = "\n".join(shown[: example.lines] + ["..."])
    return mask(f"$ {command_line(example)}\n{output.rstrip()}\n")


def _tokens(text: str) -> list[tuple[str, str]]:
    """Split a text into ("num", token) and ("text", token) items; blanks collapse to one."""
    items: list[tuple[str, str]] = []
    pos = 0
    for match in _NUMBER.finditer(text):
        items.append(("text", text[pos : match.start()]))
        items.append(("num", match.group(0)))
        pos = match.end()
    items.append(("text", text[pos:]))
    out = []
    for kind, token in items:
        if kind == "text":
            token = re.sub(r"\s+", " ", token)
            if token in ("", " "):  # blanks between two numbers: separate them, nothing else
                token = " " if token else ""
            if not token:
                continue
        out.append((kind, token))
    return out


def _unit(token: str) -> float:
    """Half of a unit in the last printed digit of a number token (the rounding tolerance)."""
    match = _NUMBER.fullmatch(token)
    decimals = len(match.group(1) or "")
    exponent = int(match.group(2) or 0)
    value = abs(float(token))
    unit = 10.0 ** (exponent - decimals)
    digits = re.sub(r"\D", "", token.split("e")[0].split("E")[0]).lstrip("0")
    if len(digits) > _MAX_SIGNIFICANT and value > 0:
        unit = max(10.0 ** (math.floor(math.log10(value)) - _MAX_SIGNIFICANT + 1), 2 * _REPR_FLOOR)
    return 0.5 * unit


def compare(expected: str, actual: str) -> list[str]:
    """Differences between a committed example output and a fresh one; empty when they agree.

    Words must match exactly (blank runs count as one blank); each number of ``actual`` must
    equal the number of ``expected`` after rounding to the digits ``expected`` prints it with.
    """
    want, got = _tokens(expected), _tokens(actual)
    problems = []
    for i, ((wkind, wtok), (gkind, gtok)) in enumerate(zip(want, got)):
        if wkind != gkind:
            problems.append(f"token {i}: expected {wtok!r}, got {gtok!r}")
        elif wkind == "text":
            if wtok != gtok:
                problems.append(f"token {i}: expected text {wtok!r}, got {gtok!r}")
        elif abs(float(gtok) - float(wtok)) > _unit(wtok) * (1 + 1e-9):
            problems.append(f"token {i}: expected {wtok}, got {gtok} (differs in a printed digit)")
        if len(problems) >= 10:
            break
    if len(want) != len(got):
        problems.append(f"expected {len(want)} tokens, got {len(got)}")
    return problems


def example_path(example: Example) -> Path:
    """The committed output file of an example."""
    return EXAMPLES_DIR / f"{example.id}.txt"


def main(argv: list[str] | None = None) -> int:
    """Write (or with ``--check`` compare) the example outputs; returns the exit code."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("ids", nargs="*", help=f"example ids (default all): {', '.join(BY_ID)}")
    parser.add_argument("--cheap", action="store_true", help="only the examples not marked proof")
    parser.add_argument("--check", action="store_true", help="compare, do not write")
    args = parser.parse_args(argv)
    unknown = [i for i in args.ids if i not in BY_ID]
    if unknown:
        parser.error(f"unknown example id {', '.join(unknown)}; known: {', '.join(BY_ID)}")
    chosen = [BY_ID[i] for i in args.ids] if args.ids else list(EXAMPLES)
    if args.cheap:
        chosen = [e for e in chosen if not e.proof]
    EXAMPLES_DIR.mkdir(parents=True, exist_ok=True)
    failed = 0
    for example in chosen:
        text = run_example(example)
        path = example_path(example)
        if args.check:
            committed = path.read_text() if path.exists() else ""
            problems = compare(committed, text)
            print(f"{example.id}: {'differs' if problems else 'ok'}")
            for problem in problems:
                print(f"  {problem}")
            failed += bool(problems)
        else:
            path.write_text(text)
            print(f"wrote {path.relative_to(REPO)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
