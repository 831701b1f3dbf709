"""Atomic file output: write to a temporary name in the target folder, then ``os.replace``."""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path

from ..geometry.errors import RollerwormError


class OutputError(RollerwormError, OSError):
    """A file could not be written completely (disk full, I/O error, a writer that failed).

    The message is one line naming the file and the reason. The command line exits 1 on it:
    the environment failed, not the input.
    """


@contextlib.contextmanager
def atomic_path(path):
    """Yield a temporary path next to ``path``; move it onto ``path`` if the block succeeds.

    The temporary name keeps the suffix (``.png``, ``.csv`` ...) so writers that infer the
    format from it still work. A reader never sees a half-written file: on success the file,
    non-empty and flushed to the disk (``fsync``, where a full disk may first report itself),
    appears complete via ``os.replace`` (atomic within one file system); on an exception the
    temporary file is removed and ``path`` is left untouched.

    Args:
        path: Final file path (``str`` or ``Path``); its folder must exist.

    Yields:
        The temporary ``Path`` to write.

    Raises:
        OutputError: The block raised an ``OSError`` (ENOSPC ...), or left the file missing
            or empty; the message names ``path``.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}-{secrets.token_hex(4)}.tmp{path.suffix}")
    try:
        yield tmp
        if not tmp.is_file() or tmp.stat().st_size == 0:
            raise OSError(f"the writer left {'an empty' if tmp.is_file() else 'no'} file")
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except OutputError:
        raise
    except OSError as exc:
        raise OutputError(f"cannot write {path}: {exc.strerror or exc}") from exc
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
