"""Run independent work in a forked child process, on the second core.

``rollerworm build`` has two such pieces: the design rules (numpy) can run while this process
loads OCP, and the files that depend only on the finished solids (the preview and the STEP
files need nothing of the worm audit, the STL, 3MF or GLB) can be written while this process
audits the worm and writes the meshes. OCP holds the GIL in every call, so threads cannot
overlap that work; a forked child inherits the solids (copy on write, no serialisation) and
sends back only its result (pickled: the design, the stage timings).

The child must not start OCCT's parallel algorithms (``BRepMesh`` in parallel, parallel
Booleans): the worker threads of OCCT's thread pool belong to the parent and do not exist in
the child, whose pool would wait for them forever. Work given to :func:`start` therefore uses
only serial OCCT calls (the preview tessellates with ``parallel=False``; STEP writing is
serial) and numpy / matplotlib.
"""

from __future__ import annotations

import os
import pickle
import sys
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any


@dataclass
class Forked:
    """A started piece of work; :meth:`join` waits for it and returns its result.

    Attributes:
        pid: The child's process id, ``None`` when the work ran in this process.
        result: The result of work that ran in this process.
        error: The exception of work that ran in this process.
    """

    pid: int | None
    read_fd: int | None = None
    result: Any = None
    error: BaseException | None = None

    def join(self) -> Any:
        """Wait for the work to finish; return its result or raise its exception.

        Raises:
            The exception the work raised (re-created from its pickle; a ``RuntimeError``
            with the child's traceback when it does not pickle), or ``RuntimeError`` when the
            child died without a word (killed by a signal).
        """
        if self.pid is None:
            if self.error is not None:
                raise self.error
            return self.result
        assert self.read_fd is not None  # a forked child's result comes through its pipe
        with os.fdopen(self.read_fd, "rb") as pipe:
            data = pipe.read()
        _, status = os.waitpid(self.pid, 0)
        self.pid = None
        if not data:
            raise RuntimeError(f"the file writer process ended with status {status} and no result")
        ok, value = pickle.loads(data)
        if ok:
            self.result = value
            return value
        self.error = value
        raise value

    def discard(self) -> None:
        """Wait for the work and drop its result or error (the caller is failing already)."""
        try:
            self.join()
        except BaseException:  # noqa: BLE001 - the caller's own exception is the one to raise
            pass


def start(work: Callable[[], Any], fork: bool | None = None) -> Forked:
    """Start ``work()`` in a forked child (or run it here, where there is no ``fork``).

    Args:
        work: The work; its result and any exception must pickle (an exception that does not
            comes back as ``RuntimeError`` with its traceback).
        fork: Fork (default: where the platform has ``os.fork``); ``False`` runs the work
            here, at once. The child runs only the work's numpy, manifold3d or serial OCCT
            calls and a pickle: no lock another thread of this process may hold (a dask
            worker's, tqdm's monitor) is taken there, and Python resets its own at the fork.

    Returns:
        The :class:`Forked` handle; call :meth:`Forked.join` exactly once.
    """
    if fork is None:
        fork = hasattr(os, "fork")
    if not fork:
        try:
            return Forked(None, result=work())
        except BaseException as exc:  # noqa: BLE001 - handed to join(), as a child's would be
            return Forked(None, error=exc)
    sys.stdout.flush()
    sys.stderr.flush()
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid:
        os.close(write_fd)
        return Forked(pid, read_fd)
    # the child: report, then leave without running the parent's exit handlers
    os.close(read_fd)
    status = 0
    try:
        try:
            message = pickle.dumps((True, work()))
        except BaseException as exc:  # noqa: BLE001 - every failure goes to the parent
            status = 1
            try:
                message = pickle.dumps((False, exc))
            except Exception:  # noqa: BLE001 - an exception that does not pickle
                message = pickle.dumps((False, RuntimeError(traceback.format_exc())))
        with os.fdopen(write_fd, "wb") as pipe:
            pipe.write(message)
    finally:
        os._exit(status)
