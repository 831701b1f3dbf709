"""Command line: ``rollerworm info|build|check|analyze|sweep|tca|load|machine|explore|tolerance
|stiffness|probe-plan|inspect|report``; one module per command.

Every command takes a design file, ``--set key=value`` overrides and ``--quiet``. A user
mistake (bad key, bad value, invalid design, unreadable file) prints one line on stderr and
exits 2; there is never a traceback for it. A bug (an ``InternalError`` or any unexpected
exception) exits 3 with one line and where to report it (:func:`main`).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from types import ModuleType
from typing import Any

from ..export.atomic import OutputError
from ..geometry.errors import DesignError, InternalError, RollerwormError

# command name -> its help; the command's module (:func:`_command_module`) provides
# ``add_arguments(parser)`` and ``run(args, params) -> int``
_COMMANDS: dict[str, str] = {
    "info": "resolved dimensions, rollers in mesh, undercut margin",
    "build": "worm and wheel solids, STEP/STL/GLB, report",
    "check": "interference and backlash of worm and roller wheel over a mesh cycle",
    "analyze": "contact lines, curvature, lubrication angle, velocities along the mesh",
    "sweep": "parameter study of the meshing quantities",
    "tca": "transmission error and backlash under assembly errors",
    "load": "load sharing, Hertz pressure, film, efficiency, roller life",
    "machine": "4-axis G-code cutting the worm by the generating method",
    "explore": "multi-objective design search on dask (optuna)",
    "tolerance": "Monte Carlo tolerance analysis on dask: backlash, TE, yields",
    "stiffness": "torque-twist loop: lost motion, backlash, torsional rigidity",
    "probe-plan": "points a CMM touches on every worm flank, with the frame",
    "inspect": "measured worm against the design: deviation maps, predicted drive",
    "report": "one self-contained report.html: 3D view, design, check, analyses",
}


NEEDS_CAD = (
    "build",
    "check",
    "report",
)  # commands that load OCP: the installed OCP is checked first
DESCRIPTION = (
    "Design, analysis and CAD solids of the end-face roller enveloping worm drive. "
    "Commands: " + ", ".join(_COMMANDS) + "."
)


class _Parser(argparse.ArgumentParser):
    """argparse that raises instead of exiting, so errors share the one-line format."""

    def error(self, message):  # noqa: D102
        # the CLI prefixes "rollerworm: error: "; name the command once after it
        raise DesignError(f"{self.prog.removeprefix('rollerworm').strip() or 'usage'}: {message}")


def _command_module(name: str) -> ModuleType:
    """The module of the command ``name`` (a key of ``_COMMANDS``), imported now; each import
    is written out, an arrow the layering rules see (tests/test_layering.py)."""
    if name == "info":
        from . import info

        return info
    if name == "build":
        from . import build

        return build
    if name == "check":
        from . import check

        return check
    if name == "analyze":
        from . import analyze

        return analyze
    if name == "sweep":
        from . import sweep

        return sweep
    if name == "tca":
        from . import tca

        return tca
    if name == "load":
        from . import load

        return load
    if name == "machine":
        from . import machine

        return machine
    if name == "explore":
        from . import explore

        return explore
    if name == "tolerance":
        from . import tolerance

        return tolerance
    if name == "stiffness":
        from . import stiffness

        return stiffness
    if name == "probe-plan":
        from . import probe_plan

        return probe_plan
    if name == "inspect":
        from . import inspect

        return inspect
    from . import report  # name == "report"

    return report


class _Commands(argparse._SubParsersAction):
    """The command argument: once argparse has read the command's name, the command's module is
    imported and adds its options, so a run imports the one command module it runs (``analyze``
    alone pulled in ``geometry.performance``, 0.18 s, before every ``build``)."""

    def __call__(
        self,
        parser: argparse.ArgumentParser,
        namespace: argparse.Namespace,
        values: str | Sequence[Any] | None,
        option_string: str | None = None,
    ) -> None:
        assert isinstance(values, list)  # nargs=PARSER: the command's name, then its arguments
        command = self._name_parser_map.get(values[0])
        if command is not None and command.get_default("_module") is None:  # an unknown name
            # is left to argparse's own error, which lists every command
            module = _command_module(values[0])
            module.add_arguments(command)
            command.set_defaults(_module=module)
        super().__call__(parser, namespace, values, option_string)


def _parser() -> argparse.ArgumentParser:
    root = _Parser(
        prog="rollerworm",
        description=DESCRIPTION,
        epilog="Run 'rollerworm COMMAND --help' for the options of a command.",
    )
    sub = root.add_subparsers(dest="command", required=True, parser_class=_Parser, action=_Commands)
    for name, help_text in _COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.add_argument("config", help="design file (TOML), e.g. samples/paper-a75-z20.toml")
        p.add_argument(
            "--set",
            dest="overrides",
            action="append",
            default=[],
            metavar="KEY=VALUE",
            help="override a design key (repeatable)",
        )
        p.add_argument("--quiet", action="store_true", help="no progress output")
    return root


REPORT_TO = "to the rollerworm project's issue tracker"
"""Where an internal error (exit 3) is reported (the project has no public address yet)."""

DEBUG_VARIABLE = "ROLLERWORM_DEBUG"
"""``ROLLERWORM_DEBUG=1`` prints the traceback of an internal error too."""


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``rollerworm`` console script; returns the exit code.

    Exit codes: 0 success; 2 a user mistake (``DesignError``: bad key, value or design, an
    ``--out`` that is not a writable folder; ``ArgumentError``: a bad option, named by its flag
    (:func:`rollerworm.cli.flags.message`), or an ``--out`` folder another command is writing
    (``FolderInUseError``); ``ClusterError``: a ``--scheduler`` that cannot be reached or has
    no worker); 1 a file that could not be written
    completely (``OutputError``: disk full, I/O error; no file is left half-written, and
    ``build`` removes every file of the build), a broken CAD installation before ``build`` or
    ``check`` (:func:`rollerworm.cad.environment.ocp_problem`), or a ``check`` that fails;
    3 an internal error (``InternalError``: the program or the CAD kernel failed on an input
    that passed every check, or any other unexpected exception), printed as
    ``rollerworm: internal error: ...`` and a second line saying where to report it, the
    traceback only when ``ROLLERWORM_DEBUG=1``; 130 interrupted; 141 stdout closed by its
    reader (``| head``), quietly. Errors 1 and 2 print one line
    ``rollerworm: error: ...``.
    """
    from ..geometry.params import load_params

    try:
        args = _parser().parse_args(argv)
        params = load_params(args.config, args.overrides)
        if args.command in NEEDS_CAD:
            from ..cad.environment import ocp_problem

            problem = ocp_problem()
            if problem:
                print(f"rollerworm: error: {problem}", file=sys.stderr)
                return 1
        return int(args._module.run(args, params))
    except InternalError as exc:
        return _internal_error(exc)
    except (RollerwormError, OutputError) as exc:
        from .flags import message

        # one line, even when the reason quotes a multi-line library message
        print(f"rollerworm: error: {message(exc)}", file=sys.stderr)
        return 1 if isinstance(exc, OutputError) else 2
    except KeyboardInterrupt:
        print("rollerworm: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return _closed_pipe()
    except Exception as exc:  # noqa: BLE001 - a bug: reported as one, never as a raw traceback
        return _internal_error(exc)


def _closed_pipe() -> int:
    """The reader of stdout went away (``rollerworm info ... | head``): stop quietly with the
    exit code a shell gives a program killed by SIGPIPE, 141, as ``cat`` and ``ls`` do.

    Python's own advice (the ``signal`` module's "Note on SIGPIPE"): point stdout at
    ``/dev/null`` so the interpreter's flush at exit does not raise again.
    """
    import os

    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    return 141


def _internal_error(exc: Exception) -> int:
    """Print an internal error: its line, where to report it and, with ``ROLLERWORM_DEBUG=1``,
    the traceback before them; returns the exit code 3."""
    import os

    from .flags import one_line

    if os.environ.get(DEBUG_VARIABLE) == "1":
        import traceback

        traceback.print_exception(exc, file=sys.stderr)
    text, kind = one_line(str(exc)), type(exc).__name__
    if not isinstance(exc, InternalError):  # a bug that raised no rollerworm error: name it
        text = f"{kind}: {text}" if text else kind
    print(f"rollerworm: internal error: {text or kind}", file=sys.stderr)
    print(
        f"please report this {REPORT_TO} with the design file and the output of 'rollerworm info'",
        file=sys.stderr,
    )
    return 3


def console() -> None:
    """The ``rollerworm`` console script: :func:`main`, then leave without tearing down.

    Every file is complete and closed when :func:`main` returns, so the process runs the
    ``atexit`` handlers, flushes its streams and ends at once: freeing the B-rep and mesh
    objects one by one at interpreter shutdown took 0.3 s after a ``build`` of the sample.
    """
    import atexit
    import os

    code = main()
    atexit._run_exitfuncs()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


if __name__ == "__main__":
    console()
