"""Reading a TOML input file (design, search space, tolerances) with one-line errors."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any

from .errors import DesignError


def read_toml(path: str | Path, label: str, parameter: str | None) -> dict[str, Any]:
    """The tables of a TOML file.

    Args:
        path: The file.
        label: How the messages name it: ``"config file"``, ``"--space"``.
        parameter: The parameter a :class:`DesignError` names (``None``: none).

    Raises:
        DesignError: One line: the file is missing, unreadable or not valid TOML.
    """
    path = Path(path)
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DesignError(f"{label} {str(path)!r} does not exist", parameter) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise DesignError(f"{label} {str(path)!r} cannot be read: {exc}", parameter) from None
    except tomllib.TOMLDecodeError as exc:
        raise DesignError(f"{label} {str(path)!r} is not valid TOML: {exc}", parameter) from None
