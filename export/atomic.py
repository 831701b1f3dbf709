"""Atomic file output: write to a temporary name in the target folder, then ``os.replace``."""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path


@contextlib.contextmanager
def atomic_path(path):
    """Yield a temporary path next to ``path``; move it onto ``path`` if the block succeeds.

    The temporary name keeps the suffix (``.png``, ``.csv`` ...) so writers that infer the
    format from it still work. A reader never sees a half-written file: on success the file
    appears complete via ``os.replace`` (atomic within one file system); on an exception the
    temporary file is removed and ``path`` is left untouched.

    Args:
        path: Final file path (``str`` or ``Path``); its folder must exist.

    Yields:
        The temporary ``Path`` to write.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}-{secrets.token_hex(4)}.tmp{path.suffix}")
    try:
        yield tmp
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
