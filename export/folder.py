"""The output folder of a command: created, checked to take a new file, and locked while written.

One process at a time writes into a folder: :func:`locked_dir` holds the exclusive
``fcntl.flock`` of the folder's lock file :data:`LOCK_NAME` for as long as its block runs, and
a second process that finds it held is refused at once (:class:`FolderInUseError`) without
touching any file of the folder. The kernel drops the lock when its process dies, so a lock
file a killed process left behind blocks no one. The lock is re-entrant within a process: the
command line holds it around a pipeline, and the pipeline's own :func:`locked_dir` or
:func:`ensure_writable_dir` of the same folder passes.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import sys
import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..geometry.errors import ArgumentError, DesignError

LOCK_NAME = ".rollerworm.lock"
"""The lock file in a folder being written: one line of JSON, the holder's ``pid`` and
``command``; removed when the holder releases it."""

_HOLDER_WAIT_S = 0.5
"""Longest wait, s, for a holder that has just taken the lock to write its name into it."""

_OPEN_ATTEMPTS = 100
"""Lock files opened at most while their holders keep releasing them (each try then finds
the file it opened removed)."""


@dataclass(frozen=True)
class LockHolder:
    """The process holding an output folder's lock.

    Attributes:
        pid: Its process id.
        command: What it runs, e.g. ``"rollerworm build"``.
    """

    pid: int
    command: str

    def describe(self) -> str:
        """``"rollerworm build (pid 1234)"``."""
        return f"{self.command} (pid {self.pid})"


class FolderInUseError(ArgumentError):
    """An output folder whose lock another process holds.

    ``str(exc)`` is ``out 'DIR' is in use by rollerworm build (pid 1234); wait for it or choose
    another folder``; the command line shows ``--out`` in place of ``out``
    (:mod:`rollerworm.cli.flags`) and exits 2.

    Attributes:
        holder: The holder, ``None`` when its lock file named none.
    """

    def __init__(self, folder: str, holder: LockHolder | None, argument: str = "out"):
        self.holder = holder
        who = holder.describe() if holder else "another process"
        super().__init__(
            argument, folder, f"is in use by {who}; wait for it or choose another folder"
        )

    def __reduce__(self) -> tuple[Any, ...]:
        return type(self), (self.value, self.holder, self.argument)


@dataclass
class _Hold:
    """This process's hold on one folder's lock (mutable: :func:`ensure_writable_dir` marks it
    kept).

    Attributes:
        fd: The open lock file, flocked.
        pid: The process that took it (a forked child inherits the record, not the duty to
            release it).
        created: Folders :func:`locked_dir` created for it, outermost first.
        kept: :func:`ensure_writable_dir` was asked for the folder: it stays when released,
            even empty.
    """

    fd: int
    pid: int
    created: list[Path] = field(default_factory=list)
    kept: bool = False


_HELD: dict[tuple[int, int], _Hold] = {}
"""This process's holds by the folder's ``(st_dev, st_ino)`` (one registry for all its threads:
the holder is the process)."""


def ensure_writable_dir(path: str | Path) -> Path:
    """Create ``path`` if needed and check a file can be created in it and no one else writes it.

    Under a :func:`locked_dir` of the same folder the folder is kept when the lock is released;
    without one, a folder another process holds locked is refused (the check does not hold the
    lock: a caller that writes for long takes :func:`locked_dir` around the writing).

    Args:
        path: The output folder.

    Returns:
        The folder.

    Raises:
        DesignError: (parameter ``out``) the folder cannot be created or written.
        FolderInUseError: (argument ``out``) another process holds the folder's lock.
    """
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path, prefix=".probe-"):
            pass
    except OSError as exc:
        raise _unwritable(path, exc) from None
    hold = _HELD.get(_key(path))
    if hold is not None:
        hold.kept = True
    else:
        _refuse_if_held(path)
    return path


@contextlib.contextmanager
def locked_dir(
    path: str | os.PathLike[str], command: str | None = None, argument: str = "out"
) -> Iterator[Path]:
    """Create ``path`` if needed and hold its exclusive lock while the block runs.

    The lock is ``fcntl.flock(LOCK_EX | LOCK_NB)`` on ``path/.rollerworm.lock``, which names
    this process (pid, ``command``) while it holds it and is removed on release. Folders this
    call created are removed again on release when they are empty and no
    :func:`ensure_writable_dir` asked for them, so a refused input leaves no folder. A nested
    call of the same process on the same folder passes at once.

    Args:
        path: The output folder; shown as given in the messages.
        command: What the holder runs, shown to a refused process, e.g. ``"rollerworm build"``
            (default: ``python`` and the script's name).
        argument: The argument or option naming the folder in a message.

    Yields:
        The folder.

    Raises:
        FolderInUseError: Another process holds the lock; no file of the folder was touched.
        DesignError: The folder cannot be created, or its lock file cannot be made or locked.
    """
    folder = Path(path)
    created = _make_dirs(folder, argument)
    key = _key(folder)
    if key in _HELD:  # nested: the outer block of this process holds it and releases it
        yield folder
        return
    try:
        fd = _acquire(folder, LockHolder(os.getpid(), command or _this_command()), argument)
    except BaseException:
        _remove_empty(created)
        raise
    hold = _HELD[key] = _Hold(fd, os.getpid(), created)
    try:
        yield folder
    finally:
        _release(folder, key, hold)


def _unwritable(path: Path, exc: OSError, argument: str = "out") -> DesignError:
    return DesignError(
        f"output folder {str(path)!r} is not a writable folder: {exc.strerror or exc}", argument
    )


def _this_command() -> str:
    return f"python {Path(sys.argv[0]).name}" if sys.argv and sys.argv[0] else "python"


def _key(folder: Path) -> tuple[int, int]:
    st = os.stat(folder)
    return st.st_dev, st.st_ino


def _make_dirs(folder: Path, argument: str) -> list[Path]:
    """``mkdir -p folder``; returns the folders it created, outermost first."""
    created: list[Path] = []
    try:
        for p in [p for p in (folder, *folder.parents) if not p.exists()][::-1]:
            with contextlib.suppress(FileExistsError):  # made meanwhile by another process
                p.mkdir()
                created.append(p)
        if not folder.is_dir():
            raise NotADirectoryError(20, "not a folder")
    except OSError as exc:
        _remove_empty(created)
        raise _unwritable(folder, exc, argument) from None
    return created


def _remove_empty(created: list[Path]) -> None:
    """Remove the folders ``created`` (outermost first) that are empty, innermost first."""
    for p in reversed(created):
        try:
            p.rmdir()
        except OSError:  # not empty: a file of this run or of another process is in it
            return


def _acquire(folder: Path, holder: LockHolder, argument: str) -> int:
    """Open, flock and sign ``folder``'s lock file; returns its descriptor.

    Raises:
        FolderInUseError: Another process holds it; the file is left as it was.
        DesignError: The lock file cannot be opened or locked.
    """
    lock_path = folder / LOCK_NAME
    for _ in range(_OPEN_ATTEMPTS):
        try:
            fd = os.open(lock_path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise _unwritable(folder, exc, argument) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            other = _read_holder(fd)
            os.close(fd)
            raise FolderInUseError(str(folder), other, argument) from None
        except OSError as exc:
            os.close(fd)
            raise DesignError(
                f"output folder {str(folder)!r} cannot be locked: {exc.strerror or exc}", argument
            ) from None
        if _is_current(fd, lock_path):
            line = json.dumps({"pid": holder.pid, "command": holder.command}) + "\n"
            os.ftruncate(fd, 0)
            os.pwrite(fd, line.encode(), 0)
            return fd
        os.close(fd)  # its holder removed it between our open and flock: open the new one
    raise DesignError(
        f"output folder {str(folder)!r} cannot be locked: it keeps changing", argument
    )


def _release(folder: Path, key: tuple[int, int], hold: _Hold) -> None:
    """Give up ``hold``: remove the lock file (still locked, so no one takes the old one
    meanwhile), close it, and remove the empty folders it created unless they are kept."""
    if hold.pid != os.getpid():  # a forked child leaving the block: the parent releases
        return
    del _HELD[key]
    lock_path = folder / LOCK_NAME
    try:
        if _is_current(hold.fd, lock_path):
            lock_path.unlink()
    finally:
        os.close(hold.fd)
    if not hold.kept:
        _remove_empty(hold.created)


def _is_current(fd: int, lock_path: Path) -> bool:
    """Whether ``lock_path`` still names the open file ``fd``."""
    try:
        st = os.stat(lock_path)
    except FileNotFoundError:
        return False
    own = os.fstat(fd)
    return (st.st_dev, st.st_ino) == (own.st_dev, own.st_ino)


def _read_holder(fd: int) -> LockHolder | None:
    """The holder a locked file names, waiting up to :data:`_HOLDER_WAIT_S` for a holder
    that has just taken it to write its line."""
    deadline = time.monotonic() + _HOLDER_WAIT_S
    while True:
        try:
            data = json.loads(os.pread(fd, 4096, 0))
            return LockHolder(int(data["pid"]), str(data["command"]))
        except (ValueError, KeyError, TypeError):
            if time.monotonic() > deadline:
                return None
            time.sleep(0.01)


def _refuse_if_held(path: Path) -> None:
    """Raise :class:`FolderInUseError` when another process holds ``path``'s lock; touches no
    file (a missing lock file is a free folder, a lock file no one holds stays as it is)."""
    try:
        fd = os.open(path / LOCK_NAME, os.O_RDONLY | os.O_CLOEXEC)
    except OSError:  # no lock file (a free folder), or one this process may not read
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        raise FolderInUseError(str(path), _read_holder(fd)) from None
    except OSError:  # a file system that cannot lock a read-only file: nothing to tell
        return
    finally:
        os.close(fd)  # also releases the lock the free file gave this probe
