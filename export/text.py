"""Text files (G-code, Markdown, TOML) written atomically."""

from __future__ import annotations

from pathlib import Path

from .atomic import atomic_path


def write_text(target: Path, text: str, encoding: str = "utf-8") -> None:
    """Write ``text`` to ``target`` in ``encoding`` (``"ascii"`` for RS274/NGC programs)."""
    with atomic_path(target) as tmp:
        tmp.write_text(text, encoding=encoding)
