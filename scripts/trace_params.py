"""Trace the walk of a build's parameters: which files receive them, how often each is entered.

Runs ``rollerworm build CONFIG --out DIR`` in this process (:func:`rollerworm.cli.main`) under
:func:`sys.setprofile` (and :func:`threading.setprofile` for threads it starts). On every
``call`` event of a function of a rollerworm module, the frame's arguments (its ``f_locals`` at
call time) are searched for the drive's parameters (a ``DriveParams``) or the resolved design
(a ``Design``), directly or one level down (:func:`held`: an argument whose ``__dict__`` or
dataclass fields hold one, e.g. ``self`` of an object built from the design; the items of a
tuple, list or dict; the arguments of a ``functools.partial`` or the closure of a function, the
work handed to a fork). Generated code (dataclass ``__init__``/``__hash__``) and generators
resuming are not counted; ``--no-own-methods`` also leaves out the methods of ``DriveParams``
and ``Design`` themselves. Such a call is counted:

* per file and per function (a *call*);
* as an *entry* ("stay") of the file when the nearest rollerworm frame above it is in another
  file (or there is none): the walk of the object arrives in the file; calls inside the same
  file are part of the same stay;
* as a *climb* when the caller's layer is below the callee's layer: a lower layer calls back
  up into a higher one with the object (e.g. ``cad/fork.py`` running a closure of
  ``export/build.py``). The layers, lowest first, are :data:`LAYERS`; a module's layer is the
  first part of its name below ``rollerworm`` (``rollerworm.export.build`` -> ``export``);
  layers not in the list (and so not placed) are named in the output and can be placed with
  ``--layers``.

The build forks child processes (:mod:`rollerworm.cad.fork`); the profile function survives
the fork, so each child counts its own calls from the fork on (reset by
:func:`os.register_at_fork`) and writes them to ``PID.json`` in a temporary folder just before
it leaves through :func:`os._exit`; the parent merges them after the build.

Run::

    /tmp/old/.venv/bin/python scripts/trace_params.py samples/paper-a75-z20.toml \\
        [--out DIR] [--layers parallel,geometry,...] [--file export/build.py] [--json FILE] \\
        [--no-own-methods]

The interpreter must be the one of the install to trace (its ``rollerworm`` is imported). The
output is a table per file (layer, functions entered with the object, entries, calls, climbs
into it), a table per function, and the line ``N stays in F files, C climbs back up to a higher
layer, FILE entered K times``.
"""

from __future__ import annotations

import argparse
import dataclasses
import dis
import functools
import importlib
import inspect
import json
import os
import sys
import tempfile
import threading
from collections import Counter
from pathlib import Path
from types import CodeType, FrameType, FunctionType
from typing import Any, NoReturn

LAYERS = [
    "parallel",
    "geometry",
    "contact",
    "load",
    "machining",
    "cad",
    "checker",
    "export",
    "figures",
    "pipelines",
    "exploration",
    "cli",
    "rollerworm",
]
"""Layers lowest first. ``parallel``, ``figures`` and ``pipelines`` are the refactor's new
layers (their place between the others is an assumption: set it with ``--layers``);
``rollerworm`` is the package's own ``__init__`` (the public API facade)."""

PARAMS_CLASS = "rollerworm.geometry.params:DriveParams"
DESIGN_CLASS = "rollerworm.geometry.design:Design"
PACKAGE = "rollerworm"
GENERATOR_FLAGS = inspect.CO_GENERATOR | inspect.CO_COROUTINE | inspect.CO_ASYNC_GENERATOR


def load_class(spec: str) -> type:
    """The class ``module:Name`` names."""
    module, _, name = spec.partition(":")
    return getattr(importlib.import_module(module), name)


def held(value: Any) -> list[Any]:
    """What an argument holds one level down: the items of a tuple, list, set or dict, the
    attributes (``__dict__`` or dataclass fields) of an object, the arguments of a
    :func:`functools.partial` and the closure cells of a function (work handed to a fork)."""
    if isinstance(value, (type, str, bytes, int, float)) or value is None:
        return []
    if isinstance(value, (tuple, list, set, frozenset)):
        return list(value)
    if isinstance(value, dict):
        return list(value.values())
    if isinstance(value, functools.partial):
        return [value.func, *value.args, *value.keywords.values()] + held(value.func)
    if isinstance(value, FunctionType):
        return [c.cell_contents for c in value.__closure__ or () if _filled(c)]
    attrs = getattr(value, "__dict__", None)
    found = list(attrs.values()) if isinstance(attrs, dict) else []
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        found += [getattr(value, f.name, None) for f in dataclasses.fields(value)]
    return found


def _filled(cell: Any) -> bool:
    """A closure cell holds a value (an unfilled cell raises on reading it)."""
    try:
        _ = cell.cell_contents
    except ValueError:
        return False
    return True


def module_file(module: str) -> str:
    """The file of a rollerworm module relative to the package: ``rollerworm.export.build`` ->
    ``export/build.py`` (a package's ``__init__.py`` keeps its name)."""
    parts = module.split(".")[1:]
    return "/".join(parts) + ".py" if parts else "__init__.py"


def module_layer(module: str) -> str:
    """The layer of a rollerworm module: the first part of its name below the package."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else PACKAGE


class Tracer:
    """The profile function and its counts.

    Attributes:
        classes: The traced classes (``DriveParams``, ``Design``).
        own_methods: Count the traced classes' own methods (``self`` is the object);
            ``False`` looks only at their other arguments.
        order: Layer name -> rank, lowest first.
        calls: ``(file, function)`` -> calls with the object.
        entries: ``file`` -> entries (stays) with the object.
        climbs: ``(caller file, callee file)`` -> climbs.
        unplaced: Layers met that are not in ``order``.
    """

    def __init__(
        self, classes: tuple[type, ...], layers: list[str], own_methods: bool = True
    ) -> None:
        self.classes = classes
        self.own_methods = own_methods
        self.order = {name: k for k, name in enumerate(layers)}
        self.calls: Counter[tuple[str, str]] = Counter()
        self.entries: Counter[str] = Counter()
        self.climbs: Counter[tuple[str, str]] = Counter()
        self.unplaced: set[str] = set()
        self._modules: dict[CodeType, str | None] = {}
        self._starts: dict[CodeType, int] = {}

    def reset(self) -> None:
        """Forget every count (a forked child counts only its own calls)."""
        self.calls.clear()
        self.entries.clear()
        self.climbs.clear()
        self.unplaced.clear()

    def module_of(self, frame: FrameType) -> str | None:
        """The rollerworm module a frame's code belongs to, ``None`` for other code."""
        code = frame.f_code
        try:
            return self._modules[code]
        except KeyError:
            name = frame.f_globals.get("__name__", "")
            module = name if name == PACKAGE or name.startswith(PACKAGE + ".") else None
            if code.co_filename.startswith("<"):  # generated (dataclass __init__, __hash__)
                module = None
            self._modules[code] = module
            return module

    def holds_object(self, value: Any) -> bool:
        """``value`` is a traced object or holds one (one level down, see :func:`held`)."""
        return isinstance(value, self.classes) or any(
            isinstance(v, self.classes) for v in held(value)
        )

    def first_entry(self, frame: FrameType) -> bool:
        """The ``call`` event starts the function, not a generator or coroutine resuming
        (those give a ``call`` event at every ``next``): the frame stands at its first
        ``RESUME`` instruction."""
        code = frame.f_code
        if not code.co_flags & GENERATOR_FLAGS:
            return True
        start = self._starts.get(code)
        if start is None:
            start = next((i.offset for i in dis.get_instructions(code) if i.opname == "RESUME"), 0)
            self._starts[code] = start
        return frame.f_lasti <= start

    def receives_object(self, frame: FrameType) -> bool:
        """One of the frame's arguments is (or holds) a traced object; the items of
        ``*args`` and the values of ``**kwargs`` count as arguments of their own."""
        code = frame.f_code
        names = list(code.co_varnames[: code.co_argcount + code.co_kwonlyargcount])
        rest = code.co_varnames[len(names) :]
        packed = [rest[k] for k, flag in enumerate(f for f in (0x04, 0x08) if code.co_flags & f)]
        local = frame.f_locals
        values = [local.get(n) for n in names]
        if (
            not self.own_methods
            and values
            and isinstance(values[0], self.classes)
            and code.co_qualname.startswith(type(values[0]).__name__ + ".")
        ):
            values = values[1:]
        for name in packed:
            pack = local.get(name)
            values += list(pack.values()) if isinstance(pack, dict) else list(pack or ())
        return any(self.holds_object(v) for v in values)

    def caller_module(self, frame: FrameType) -> str | None:
        """The module of the nearest rollerworm frame above ``frame``."""
        back = frame.f_back
        while back is not None:
            module = self.module_of(back)
            if module is not None:
                return module
            back = back.f_back
        return None

    def rank(self, module: str) -> int | None:
        """The rank of a module's layer; ``None`` (and noted) when it is not placed."""
        layer = module_layer(module)
        if layer not in self.order:
            self.unplaced.add(layer)
            return None
        return self.order[layer]

    def profile(self, frame: FrameType, event: str, arg: Any) -> None:
        """The :func:`sys.setprofile` function: count calls that receive a traced object."""
        if event != "call":
            return
        module = self.module_of(frame)
        if module is None or not self.first_entry(frame) or not self.receives_object(frame):
            return
        callee = module_file(module)
        self.calls[(callee, frame.f_code.co_qualname)] += 1
        caller = self.caller_module(frame)
        if caller is None or module_file(caller) != callee:
            self.entries[callee] += 1
        if caller is not None and module_file(caller) != callee:
            low, high = self.rank(caller), self.rank(module)
            if low is not None and high is not None and low < high:
                self.climbs[(module_file(caller), callee)] += 1

    def as_dict(self) -> dict[str, Any]:
        """The counts, as JSON-ready lists."""
        return {
            "calls": [[f, fn, n] for (f, fn), n in self.calls.items()],
            "entries": dict(self.entries),
            "climbs": [[a, b, n] for (a, b), n in self.climbs.items()],
            "unplaced": sorted(self.unplaced),
        }

    def merge(self, counts: dict[str, Any]) -> None:
        """Add the counts of another process (:meth:`as_dict`)."""
        for f, fn, n in counts["calls"]:
            self.calls[(f, fn)] += n
        self.entries.update(counts["entries"])
        for a, b, n in counts["climbs"]:
            self.climbs[(a, b)] += n
        self.unplaced.update(counts["unplaced"])


def install(tracer: Tracer, folder: Path) -> None:
    """Profile this process and every child it forks; a child saves its counts on ``os._exit``.

    Args:
        tracer: The tracer.
        folder: Where a child writes ``PID.json``.
    """
    real_exit = os._exit
    parent = os.getpid()

    def exit_with_counts(status: int) -> NoReturn:
        if os.getpid() != parent:
            sys.setprofile(None)
            (folder / f"{os.getpid()}.json").write_text(json.dumps(tracer.as_dict()))
        real_exit(status)

    os._exit = exit_with_counts
    os.register_at_fork(after_in_child=tracer.reset)
    threading.setprofile(tracer.profile)
    sys.setprofile(tracer.profile)


def layer_label(tracer: Tracer, file: str) -> str:
    """The layer of a file, as shown in the table."""
    layer = file.split("/")[0] if "/" in file else PACKAGE
    return layer if layer in tracer.order else f"{layer} (unplaced)"


def print_rows(heads: tuple[str, ...], rows: list[tuple[str, ...]]) -> None:
    """An aligned table; columns after the first two right-aligned."""
    widths = [
        max(len(h), *(len(r[k]) for r in rows)) if rows else len(h) for k, h in enumerate(heads)
    ]
    for row in (heads, tuple("-" * w for w in widths), *rows):
        print(
            "  ".join(
                c.ljust(w) if k < 3 else c.rjust(w)
                for k, (c, w) in enumerate(zip(row, widths, strict=False))
            )
        )


def report(tracer: Tracer, processes: int, focus: str | None) -> dict[str, Any]:
    """Print the tables and the totals line; return the figures.

    Args:
        tracer: The merged counts.
        processes: Processes traced (the parent and its children).
        focus: The file the totals line names (default: the most entered one).

    Returns:
        The figures (also written with ``--json``).
    """
    functions: dict[str, list[str]] = {}
    calls_per_file: Counter[str] = Counter()
    for (file, fn), n in tracer.calls.items():
        functions.setdefault(file, []).append(fn)
        calls_per_file[file] += n
    climbs_in: Counter[str] = Counter()
    for (_, callee), n in tracer.climbs.items():
        climbs_in[callee] += n
    files = sorted(functions, key=lambda f: (-tracer.entries[f], f))
    print_rows(
        (
            "file",
            "layer",
            "functions entered with params/design",
            "functions",
            "times entered",
            "calls",
            "climbs in",
        ),
        [
            (
                f,
                layer_label(tracer, f),
                ", ".join(sorted(functions[f]))[:70],
                str(len(functions[f])),
                str(tracer.entries[f]),
                str(calls_per_file[f]),
                str(climbs_in[f]),
            )
            for f in files
        ],
    )
    print()
    print_rows(
        ("file", "function", "", "calls"),
        [
            (f, fn, "", str(n))
            for (f, fn), n in sorted(tracer.calls.items(), key=lambda kv: (-kv[1], kv[0]))
        ],
    )
    if tracer.climbs:
        print("\nclimbs (caller layer below the callee's):")
        print_rows(
            ("from", "to", "", "climbs"),
            [(a, b, "", str(n)) for (a, b), n in sorted(tracer.climbs.items())],
        )
    if tracer.unplaced:
        print(
            f"\nlayers not placed (no climbs counted for them; place with --layers): "
            f"{', '.join(sorted(tracer.unplaced))}"
        )
    stays = sum(tracer.entries.values())
    climbs = sum(tracer.climbs.values())
    target = focus or (files[0] if files else "-")
    print(f"\n{processes} processes traced (the build and its forked children)")
    print(
        f"{stays} stays in {len(files)} files, {climbs} climb{'' if climbs == 1 else 's'} "
        "back up to a higher layer, "
        f"{target} entered {tracer.entries[target]} times"
    )
    return {
        "stays": stays,
        "files": len(files),
        "climbs": climbs,
        "processes": processes,
        "entries": dict(tracer.entries),
        "calls": {f: calls_per_file[f] for f in files},
        "functions": {f: sorted(fns) for f, fns in functions.items()},
        "climb_pairs": [[a, b, n] for (a, b), n in tracer.climbs.items()],
        "unplaced_layers": sorted(tracer.unplaced),
    }


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    """The command line of this script."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("config", help="design file, e.g. samples/paper-a75-z20.toml")
    p.add_argument("--out", help="build folder (default: a temporary one, removed)")
    p.add_argument(
        "--layers",
        default=",".join(LAYERS),
        help="comma list of layers, lowest first (default: %(default)s)",
    )
    p.add_argument("--file", help="the file the totals line names (default: most entered)")
    p.add_argument("--params-class", default=PARAMS_CLASS, help="module:Class of the params")
    p.add_argument("--design-class", default=DESIGN_CLASS, help="module:Class of the design")
    p.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    p.add_argument(
        "--no-own-methods",
        action="store_true",
        help="do not count the methods of DriveParams and Design themselves "
        "(their self); only functions that are handed the object",
    )
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    """Trace one build; print the tables; return the build's exit code."""
    args = parse_args(argv)
    classes = (load_class(args.params_class), load_class(args.design_class))
    from rollerworm.cli import main as rollerworm_main

    tracer = Tracer(
        classes,
        [x.strip() for x in args.layers.split(",") if x.strip()],
        own_methods=not args.no_own_methods,
    )
    with tempfile.TemporaryDirectory() as tmp:
        out = args.out or str(Path(tmp) / "build")
        counts = Path(tmp) / "counts"
        counts.mkdir()
        real_exit = os._exit
        install(tracer, counts)
        try:
            code = rollerworm_main(["build", args.config, "--out", out, "--quiet"])
        finally:
            sys.setprofile(None)
            threading.setprofile(None)
            os._exit = real_exit
        children = sorted(counts.glob("*.json"))
        for path in children:
            tracer.merge(json.loads(path.read_text()))
        print(f"rollerworm build {args.config}: exit {code}\n")
        figures = report(tracer, 1 + len(children), args.file)
    if args.json:
        args.json.write_text(json.dumps(figures, indent=1), encoding="utf-8")
    return code


if __name__ == "__main__":
    sys.exit(main())
