"""JSON documents written atomically."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from .atomic import atomic_path


def write_json(target: Path, data: dict[str, Any]) -> None:
    """Write ``data`` as indented JSON."""
    with atomic_path(target) as tmp:
        tmp.write_text(json.dumps(data, indent=2, default=float) + "\n", encoding="utf-8")
