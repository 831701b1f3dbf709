"""The output folder of a command: created, and checked to take a new file."""

from __future__ import annotations

import tempfile
from pathlib import Path

from ..geometry.errors import DesignError


def ensure_writable_dir(path: str | Path) -> Path:
    """Create ``path`` if needed and check a file can be created in it.

    Raises:
        DesignError: (parameter ``out``) the folder cannot be created or written.
    """
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path, prefix=".probe-"):
            pass
    except OSError as exc:
        raise DesignError(
            f"output folder {str(path)!r} is not a writable folder: {exc.strerror or exc}", "out"
        ) from None
    return path
