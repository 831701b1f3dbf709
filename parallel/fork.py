"""Run independent work in a forked child process, on the second core.

``rollerworm build`` has two such pieces: the design rules (numpy) can run while this process
loads OCP, and the work that depends only on the finished B-rep solids (the worm's B-rep
audit, the preview and the STEP files need nothing of the triangulations, the STL, 3MF or GLB)
can run while this process meshes the parts and writes the mesh files. OCP holds the GIL in
every call, so threads cannot overlap that work; a forked child inherits the solids (copy on
write, no serialisation) and sends back only its result (pickled: the design, the audit's
figures, the stage timings).

The child must not start OCCT's parallel algorithms (``BRepMesh`` in parallel, parallel
Booleans): the worker threads of OCCT's thread pool belong to the parent and do not exist in
the child, whose pool would wait for them forever. Nor may it call manifold3d, which runs on
TBB's thread pool: a CI run's child waited forever in manifold3d on a lock a pool thread of
the parent had held at the fork (the check's second process is a fresh interpreter for that:
:mod:`rollerworm.parallel.fresh`). Work given to :func:`start` therefore uses
only serial OCCT calls (the preview tessellates with ``parallel=False``; BRepCheck, the
integrals, the projections and STEP writing are serial) and numpy / Pillow.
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
            here, at once. The child runs only the work's numpy or serial OCCT calls and a
            pickle: no lock another thread of this process may hold (a dask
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


@dataclass(frozen=True)
class TaskQueue:
    """Task numbers ``0 .. n - 1`` handed out once each, in order, to whichever process asks
    first: this one or a child forked after :func:`task_queue` (work stealing between two
    branches of unknown length, e.g. on a loaded machine).

    The numbers are bytes in a pipe whose write end is closed: a one-byte read takes the next
    one for this process alone (the kernel hands each byte to one reader), an empty pipe reads
    as its end.

    Attributes:
        read_fd: The pipe's read end, shared by the processes.
    """

    read_fd: int

    def claim(self) -> int | None:
        """The next unclaimed task number, ``None`` when every task has been claimed."""
        data = os.read(self.read_fd, 1)
        return data[0] if data else None

    def close(self) -> None:
        """Close this process's end (each process that holds it, once)."""
        os.close(self.read_fd)


MAX_TASKS = 256
"""The most tasks a :class:`TaskQueue` holds: one byte each."""


def task_queue(n: int) -> TaskQueue:
    """A :class:`TaskQueue` of ``n`` tasks (at most :data:`MAX_TASKS`); fork after making it to
    share it.

    Raises:
        ValueError: ``n`` is not in 0 .. MAX_TASKS.
    """
    if not 0 <= n <= MAX_TASKS:
        raise ValueError(f"a task queue holds 0 to {MAX_TASKS} tasks, not {n}")
    read_fd, write_fd = os.pipe()
    try:
        os.write(write_fd, bytes(range(n)))  # 256 bytes: within the pipe's buffer
    finally:
        os.close(write_fd)
    return TaskQueue(read_fd)
