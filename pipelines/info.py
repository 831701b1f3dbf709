"""The pipeline of ``rollerworm info``: the resolved design's summary, the document that
``info --json`` prints and ``build`` puts at the head of ``report.json``."""

from __future__ import annotations

from typing import Any

from ..geometry.params import DriveParams
from ..geometry.rules import resolve
from ..geometry.summary import describe


def run_info(params: DriveParams) -> dict[str, Any]:
    """Every resolved dimension, the rollers in mesh, margins and warnings of the design.

    Raises:
        DesignError: The design rules refuse the parameters.
    """
    return describe(resolve(params))
