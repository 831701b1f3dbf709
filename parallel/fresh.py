"""Work in a second process that is a fresh interpreter, not a fork.

A fork copies the parent's memory but not its threads, so a library whose thread pool was
running in the parent is left in the child with locks no thread will release. manifold3d runs
on TBB's pool: a CI run's forked child of the mesh-cycle check waited forever in manifold3d's
bounding box. A fresh interpreter has pools of its own. It is started early (:func:`start`)
and sent at once the function its work will call, so the imports of that function's module
(0.4 s for the check's) pass while the caller prepares the work, and is then sent the work: a
picklable callable (a module-level function with its arguments, e.g. a ``functools.partial``).
It runs with one BLAS thread and ``ROLLERWORM_PROCESSES=1`` (it is the second of two
processes).

Protocol: two pickles on stdin, the function to import (or ``None``) and the callable; one
pickle on stdout, ``(True, result)`` or ``(False, exception)``.
"""

from __future__ import annotations

import os
import pickle
import subprocess
import sys
import traceback
from collections.abc import Callable
from typing import Any

from .processes import PROCESSES_ENV


class FreshProcess:
    """A started interpreter: :meth:`run` sends it the work, :meth:`result` waits for it."""

    def __init__(self, preload: Callable | None = None) -> None:
        env = {**os.environ, PROCESSES_ENV: "1", "OPENBLAS_NUM_THREADS": "1"}
        self._proc = subprocess.Popen(
            [sys.executable, "-c", "from rollerworm.parallel.fresh import main; main()"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            env=env,
        )
        self._send(preload, close=False)

    def _send(self, obj: object, close: bool) -> None:
        assert self._proc.stdin is not None
        try:
            self._proc.stdin.write(pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL))
            self._proc.stdin.flush()
            if close:
                self._proc.stdin.close()
        except BrokenPipeError:  # it died at start-up: result() says how
            pass

    def run(self, work: Callable[[], Any]) -> None:
        """Send the work (the process starts on it at once)."""
        self._send(work, close=True)

    def result(self) -> Any:
        """The work's result.

        Raises:
            The work's exception, or ``RuntimeError`` when the process ended without a result.
        """
        assert self._proc.stdout is not None
        data = self._proc.stdout.read()
        status = self._proc.wait()
        if not data:
            raise RuntimeError(f"the second process ended with status {status} and no result")
        ok, value = pickle.loads(data)
        if not ok:
            raise value
        return value

    def discard(self) -> None:
        """Stop the process (its result is not wanted, or was taken already)."""
        if self._proc.stdin is not None and not self._proc.stdin.closed:
            self._proc.stdin.close()
        self._proc.kill()
        self._proc.wait()


def start(preload: Callable | None = None) -> FreshProcess:
    """Start a fresh interpreter; give it its work with :meth:`FreshProcess.run`.

    Args:
        preload: A module-level function whose module it imports at once, before its work
            arrives (the function the work will call).
    """
    return FreshProcess(preload)


def main() -> None:
    """The interpreter's entry point: the preloaded function's module imported, then the work
    from stdin, its result (or error) to stdout."""
    try:
        pickle.load(sys.stdin.buffer)  # unpickling a function imports its module
        work = pickle.load(sys.stdin.buffer)
    except EOFError:  # stopped before it was given work
        return
    try:
        message = pickle.dumps((True, work()), protocol=pickle.HIGHEST_PROTOCOL)
    except BaseException as exc:  # noqa: BLE001 - every failure goes to the parent
        try:
            message = pickle.dumps((False, exc))
        except Exception:  # noqa: BLE001 - an exception that does not pickle
            message = pickle.dumps((False, RuntimeError(traceback.format_exc())))
    sys.stdout.buffer.write(message)
    sys.stdout.buffer.flush()
