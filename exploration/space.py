"""The searched design space of ``rollerworm explore``: ``SPACE.toml`` read and checked.

A space file holds one entry per searched design key (keys not in it come from CONFIG)::

    roller_radius = [5.0, 9.0]                           # a range (float)
    roller_count = [18, 22]                              # integers: both ends are integers
    worm_tip_radius = {range = [14.0, 20.0], step = 0.5} # a stepped range
    layout = {choices = ["single", "split"]}             # a set of choices

Every end, step and choice is checked against the key's own type and range (the design
file's rules, :mod:`rollerworm.geometry.params`) before anything runs; an unknown key, an
empty or reversed range, a step that does not divide its range or a malformed entry raises
:class:`~rollerworm.geometry.errors.DesignError` with one line naming the key.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..geometry.errors import DesignError
from ..geometry.params import DriveParams
from ..geometry.toml_file import read_toml

_FORMS = "use [lo, hi], {range = [lo, hi], step = s} or {choices = [...]}"


@dataclass(frozen=True)
class Dimension:
    """One searched key.

    Attributes:
        key: The design key (a field of :class:`~rollerworm.geometry.params.DriveParams`).
        low: Lower end of a range (``None`` for choices), in the key's unit.
        high: Upper end of a range, inclusive (``None`` for choices).
        step: Step of a stepped range (``None``: continuous, or every integer).
        integer: The range takes integers only (both ends, and the step, are integers).
        choices: The values of a set of choices (empty for a range).
    """

    key: str
    low: float | int | None = None
    high: float | int | None = None
    step: float | int | None = None
    integer: bool = False
    choices: tuple = ()

    def describe(self) -> dict:
        """JSON-ready form, as written in ``explore.json`` and kept with the study."""
        if self.choices:
            return {"key": self.key, "choices": list(self.choices)}
        return {
            "key": self.key,
            "range": [self.low, self.high],
            "step": self.step,
            "integer": self.integer,
        }


@dataclass(frozen=True)
class Space:
    """The searched keys, in the order of the space file.

    Attributes:
        dimensions: One :class:`Dimension` per key.
        source: Where the space came from (the file name), for messages.
    """

    dimensions: tuple[Dimension, ...]
    source: str = ""

    @property
    def keys(self) -> tuple[str, ...]:
        """The searched keys."""
        return tuple(d.key for d in self.dimensions)

    def describe(self) -> list[dict]:
        """JSON-ready list of the dimensions."""
        return [d.describe() for d in self.dimensions]


def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _fail(where: str, key: str, message: str):
    raise DesignError(f"{where}: {key} {message}", key)


def _check_value(base: DriveParams, where: str, key: str, value, what: str) -> None:
    """The key's own validation (type, range) of one end or choice."""
    try:
        base.replace(**{key: value})
    except DesignError as exc:
        _fail(where, key, f"{what} {value!r} is not a valid value: {exc}")


def _range(base: DriveParams, where: str, key: str, ends, step) -> Dimension:
    if not isinstance(ends, list) or len(ends) != 2 or not all(_is_number(x) for x in ends):
        _fail(where, key, f"= {ends!r}: a range is two numbers [lo, hi]; {_FORMS}")
    lo, hi = ends
    if not all(math.isfinite(x) for x in ends):
        _fail(where, key, f"range {ends!r} must have finite ends")
    if lo > hi:
        _fail(where, key, f"range [{lo!r}, {hi!r}] is reversed (lo > hi)")
    if lo == hi:
        _fail(
            where,
            key,
            f"range [{lo!r}, {hi!r}] is empty (lo = hi); set the key in CONFIG to fix it",
        )
    for name, x in (("low end", lo), ("high end", hi)):
        _check_value(base, where, key, x, name)
    integer = isinstance(lo, int) and isinstance(hi, int)
    if step is not None:
        if not _is_number(step) or not math.isfinite(step) or step <= 0:
            _fail(where, key, f"step {step!r} must be a positive number")
        integer = integer and isinstance(step, int)
        count = (hi - lo) / step
        if count < 1 - 1e-9:
            _fail(where, key, f"step {step!r} is longer than the range [{lo!r}, {hi!r}]")
        if abs(count - round(count)) > 1e-9 * max(1.0, count):
            _fail(
                where,
                key,
                f"step {step!r} does not divide the range [{lo!r}, {hi!r}] ({count:.6g} steps)",
            )
    return Dimension(key, lo, hi, step, integer)


def _choices(base: DriveParams, where: str, key: str, choices) -> Dimension:
    if not isinstance(choices, list) or not choices:
        _fail(where, key, f"choices {choices!r} must be a non-empty list")
    if any(isinstance(c, (list, dict)) for c in choices):
        _fail(where, key, f"choices {choices!r} must be single values")
    if len(set(map(repr, choices))) != len(choices):
        _fail(where, key, f"choices {choices!r} repeat a value")
    for c in choices:
        _check_value(base, where, key, c, "choice")
    return Dimension(key, choices=tuple(choices))


def space_from_mapping(
    values: Mapping[str, Any], base: DriveParams, source: str = "SPACE"
) -> Space:
    """Check a parsed space file against the design keys.

    Args:
        values: Key -> ``[lo, hi]``, ``{"range": [lo, hi], "step": s}`` or
            ``{"choices": [...]}``.
        base: The design of CONFIG; each end and choice must be a valid value of its key.
        source: Name used in messages (the ``--space`` file).

    Returns:
        The :class:`Space`.

    Raises:
        DesignError: One line naming the key: unknown key, malformed entry, a value its key
            does not accept, an empty or reversed range, a bad step, no keys at all.
    """
    where = f"--space {source!r}"
    if not values:
        raise DesignError(f"{where} names no design key to search; {_FORMS}", "--space")
    known = DriveParams.keys()
    dims = []
    for key, entry in values.items():
        if key not in known:
            raise DesignError(
                f"{where}: unknown design key {key!r}; known: {', '.join(known)}", key
            )
        if isinstance(entry, dict):
            extra = sorted(set(entry) - {"range", "step", "choices"})
            if extra or ("range" in entry) == ("choices" in entry):
                what = f"unknown field {extra[0]!r}" if extra else "give one of range or choices"
                _fail(where, key, f"= {entry!r}: {what}; {_FORMS}")
            if "choices" in entry:
                if "step" in entry:
                    _fail(where, key, "choices take no step")
                dims.append(_choices(base, where, key, entry["choices"]))
            else:
                dims.append(_range(base, where, key, entry["range"], entry.get("step")))
        else:
            dims.append(_range(base, where, key, entry, None))
    return Space(tuple(dims), source)


def load_space(path: str | Path, base: DriveParams) -> Space:
    """Read and check a ``SPACE.toml`` file (see the module docstring).

    Raises:
        DesignError: The file is missing, unreadable, not TOML, or not a valid space.
    """
    values = read_toml(path, "--space", "--space")
    return space_from_mapping(values, base, str(path))
