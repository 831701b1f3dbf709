"""Checks of command-line options shared by the commands.

Every command validates its options (and resolves the design) before it creates anything, so
a bad input leaves no output folder and no file behind. The options of a library function are
checked by the library (its table of ranges, e.g. ``rollerworm.load.analysis.load_inputs``),
whose :class:`~rollerworm.geometry.errors.ArgumentError` names the Python argument and is
shown with the option by :mod:`.flags`; the checks here, of options that belong to the command
line alone, raise :class:`~rollerworm.geometry.errors.DesignError` whose ``parameter`` is the
option name.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import os
import sys
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..export.folder import locked_dir
from ..geometry.errors import DesignError
from ..geometry.numbers import checked_number

if TYPE_CHECKING:
    from ..contact.errors import AssemblyErrors

PHI1_LIMIT_DEG = 360.0
"""``--phi1`` must lie in ``[-PHI1_LIMIT_DEG, PHI1_LIMIT_DEG]`` degrees (one worm turn)."""


def number_option(
    value: Any,
    option: str,
    lo: float | None = None,
    hi: float | None = None,
    *,
    lo_open: bool = False,
    unit: str = "",
) -> float:
    """Check a numeric option is finite and inside ``lo``..``hi``.

    Args:
        value: The parsed option value.
        option: Option name for the message, e.g. ``"--tolerance"``.
        lo: Smallest allowed value (``None``: unbounded).
        hi: Largest allowed value, inclusive (``None``: unbounded).
        lo_open: ``lo`` itself is not allowed.
        unit: Unit shown in the message.

    Returns:
        ``value`` as a float.

    Raises:
        DesignError: Naming ``option`` when the value is NaN, infinite or out of range.
    """
    return checked_number(value, option, lo, hi, lo_open=lo_open, unit=unit)


def whole_number(value: Any, argument: str) -> int:
    """``value`` (an option's text) as an int.

    Raises:
        ArgumentError: Naming ``argument`` (shown as its flag) when it is not a whole number.
    """
    from ..geometry.errors import ArgumentError

    try:
        number = float(str(value))
    except ValueError:
        raise ArgumentError(argument, value, "is not a whole number") from None
    if not number.is_integer():
        raise ArgumentError(argument, value, "is not a whole number")
    return int(number)


def phi1_deg(value: Any) -> float:
    """Check a worm angle ``--phi1`` in degrees: finite and within one turn either way.

    Returns:
        The angle, degrees.

    Raises:
        DesignError: Naming ``--phi1``.
    """
    return number_option(value, "--phi1", -PHI1_LIMIT_DEG, PHI1_LIMIT_DEG, unit="deg")


def check_out_dir(text: str | os.PathLike) -> Path:
    """Check ``--out`` can become an output folder, creating nothing.

    The folder may exist (then it must be a writable folder) or be missing (then its nearest
    existing ancestor must be a writable folder, so ``mkdir -p`` will succeed).

    Returns:
        The path.

    Raises:
        DesignError: Naming ``--out`` when it is a file, lies under a file, or is not writable.
    """
    path = Path(text)
    shown = f"--out {str(text)!r}"
    try:
        if path.exists():
            if not path.is_dir():
                raise DesignError(f"{shown} is a file, not a folder", "--out")
            anchor = path
        else:
            anchor = path.parent
            while not anchor.exists() and anchor != anchor.parent:
                anchor = anchor.parent
            if not anchor.is_dir():
                raise DesignError(
                    f"{shown} cannot be created: {str(anchor)!r} is a file, not a folder", "--out"
                )
    except OSError as exc:
        raise DesignError(f"{shown} cannot be used: {exc.strerror or exc}", "--out") from None
    if not os.access(anchor, os.W_OK | os.X_OK):
        raise DesignError(f"{shown} is not writable ({str(anchor)!r})", "--out")
    return path


def hold_out(
    text: str | os.PathLike[str] | None, command: str
) -> contextlib.AbstractContextManager[Path | None]:
    """The lock a command holds on its ``--out`` folder from before its first file until after
    its last (:func:`rollerworm.export.folder.locked_dir`); nothing when ``--out`` is not given.

    Entering it creates the folder (removed again if the command leaves it empty without
    writing); call it after every option is checked (:func:`check_out_dir`).

    Args:
        text: The ``--out`` option, ``None`` when the command writes no folder.
        command: The command's name, shown to a command refused meanwhile, e.g. ``"build"``.

    Raises:
        FolderInUseError: On entering, naming ``--out`` and the other command holding it
            (``ArgumentError``, exit 2); nothing in the folder was touched.
    """
    if text is None:
        return contextlib.nullcontext()
    return locked_dir(text, f"rollerworm {command}")


@contextlib.contextmanager
def progress_bar(quiet: bool, total: int, desc: str, unit: str) -> Iterator[Any]:
    """A tqdm progress bar on stderr while the work runs, closed after it.

    Yields ``None`` (no bar) with ``--quiet``, when stderr is not a terminal, or in CI
    (``CI=true``), so logs hold no bar.
    """
    if quiet or not sys.stderr.isatty() or os.environ.get("CI") == "true":
        yield None
        return
    from tqdm import tqdm

    bar = tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False)
    try:
        yield bar
    finally:
        bar.close()


def study_param(name: str) -> type:
    """The kind (``int`` or ``float``) of the design key ``--param`` names.

    Raises:
        DesignError: Naming ``--param`` when ``name`` is not a numeric design key.
    """
    from ..geometry.study import numeric_keys

    keys = numeric_keys()
    if name not in keys:
        raise DesignError(
            f"--param {name!r} is not a numeric design key; use one of {', '.join(keys)}", "--param"
        )
    return keys[name]


def study_values(text: str, name: str) -> tuple[float | int, ...]:
    """Parse ``--values``: ``start:stop:step`` (stop included) or a comma list.

    Args:
        text: The option text, e.g. ``"5:11:1"`` or ``"20,25,30"``.
        name: The swept key; integer keys (``roller_count``) need integer values.

    Returns:
        The values in the given order, ``int`` for integer keys, else ``float``.

    Raises:
        DesignError: Naming ``--values`` for bad syntax, a non-positive step, an empty or
            over-long (> 1000) range, or non-integers for an integer key; naming ``--param``
            for a key that is not numeric.
    """
    kind = study_param(name)

    def number(s: str) -> float:
        try:
            x = float(s)
        except ValueError:
            raise DesignError(
                f"--values {text!r}: {s.strip()!r} is not a number", "--values"
            ) from None
        if not math.isfinite(x):
            raise DesignError(f"--values {text!r}: {s.strip()!r} is not finite", "--values")
        return x

    parts = text.split(":")
    if len(parts) == 3:
        start, stop, step = (number(s) for s in parts)
        if step <= 0 or stop < start:
            raise DesignError(f"--values {text!r}: needs start <= stop and step > 0", "--values")
        count = math.floor((stop - start) / step + 1e-9) + 1
        if count > 1000:
            raise DesignError(f"--values {text!r} gives {count} values (at most 1000)", "--values")
        values = [start + k * step for k in range(count)]
    elif len(parts) == 1 and text.strip():
        values = [number(s) for s in text.split(",")]
    else:
        raise DesignError(f"--values {text!r}: use start:stop:step or a comma list", "--values")
    if kind is int:
        if any(abs(v - round(v)) > 1e-9 for v in values):
            raise DesignError(f"--values {text!r}: {name} needs integers", "--values")
        return tuple(int(round(v)) for v in values)
    return tuple(round(v, 12) for v in values)


def error_option(parser: argparse.ArgumentParser) -> None:
    """Add ``--error NAME=VALUE`` (repeatable): an assembly error of the wheel placement.

    The names, units and ranges: :class:`rollerworm.contact.errors.AssemblyErrors`. Read them
    back with :func:`assembly_errors`.
    """
    from ..contact.errors import AssemblyErrors

    names = ", ".join(f"{n} ({AssemblyErrors.unit(n)})" for n in AssemblyErrors.names())
    parser.add_argument(
        "--error",
        dest="errors",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help=f"assembly error (repeatable): {names}; all default 0",
    )


def parse_errors(texts: Iterable[str]) -> AssemblyErrors:
    """Parse ``NAME=VALUE`` strings (the ``--error`` option) into ``AssemblyErrors``.

    A name given twice takes its last value, like ``--set``; each value is checked as it comes
    (:func:`rollerworm.contact.errors.check_error`).

    Raises:
        DesignError: Naming ``--error`` for a text without ``NAME=``.
        ArgumentError: Naming ``errors`` (unknown name) or ``errors["NAME"]`` (not a number,
            NaN/inf, out of range); :func:`rollerworm.cli.flags.render` shows it as
            ``--error NAME=VALUE (UNIT) ...``.
    """
    from ..contact.errors import check_error, errors_from_mapping

    values: dict[str, Any] = {}
    for text in texts:
        name, sep, raw = str(text).partition("=")
        name, raw = name.strip(), raw.strip()
        if not sep or not name:
            raise DesignError(f"--error expects NAME=VALUE, got {text!r}", "--error")
        check_error(name, raw)
        values[name] = raw
    return errors_from_mapping(values)


def assembly_errors(args: argparse.Namespace) -> AssemblyErrors:
    """The :class:`~rollerworm.contact.errors.AssemblyErrors` of the parsed ``--error`` options.

    Raises:
        DesignError, ArgumentError: One line naming the error, its value and its range
            (:func:`parse_errors`).
    """
    return parse_errors(getattr(args, "errors", []) or [])


def cluster_options(parser: argparse.ArgumentParser, work: str) -> None:
    """Add ``--scheduler ADDRESS`` and ``--workers N``: where ``work`` runs (the project's Dask
    executor, :class:`rollerworm.exploration.executor.Executor`). Read back with
    :func:`cluster_choice`."""
    parser.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help=f"existing dask scheduler running the {work}, e.g. tcp://10.0.0.5:8786 "
        "(default: a local cluster)",
    )
    parser.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="worker processes of the local cluster (default: one per core)",
    )


def cluster_choice(args: argparse.Namespace, work: str) -> tuple[str | None, int | None]:
    """``(scheduler, workers)`` of :func:`cluster_options`, checked.

    Raises:
        DesignError: Naming ``--workers`` when given with ``--scheduler`` or out of 1..256.
        ArgumentError: Naming ``scheduler`` when it is not an address.
    """
    from ..exploration.executor import check_scheduler_address

    workers = None
    if args.workers is not None:
        if args.scheduler:
            raise DesignError(
                "--workers sets the local cluster's size; with --scheduler the "
                f"cluster's own workers run the {work}",
                "--workers",
            )
        workers = int(number_option(args.workers, "--workers", 1, 256))
    scheduler = check_scheduler_address(args.scheduler) if args.scheduler else None
    return scheduler, workers
