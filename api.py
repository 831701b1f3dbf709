"""Public API of rollerworm, re-exported by the package root (see ``rollerworm.__doc__``)."""


from __future__ import annotations

import importlib

from .geometry.design import Design, describe, resolve
from .geometry.envelope import Envelope
from .geometry.errors import DesignError
from .geometry.params import DriveParams, load_params, params_from_mapping

__version__ = "0.1.0"

# public name -> module that defines it (imported on first access)
_LAZY = {
    "build": "rollerworm.cad.model",
    "DriveModel": "rollerworm.cad.model",
    "check": "rollerworm.export.check",
    "CheckResult": "rollerworm.export.check",
}

__all__ = ["Design", "DesignError", "DriveParams", "Envelope", "describe", "load_params",
           "params_from_mapping", "resolve", *_LAZY]


def __getattr__(name: str):
    """Load the CAD and check entry points on first use."""
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'rollerworm' has no attribute {name!r}")
