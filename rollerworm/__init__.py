"""rollerworm: design, analysis and CAD solids of the end-face roller enveloping worm drive.

The import package. Its subpackages are the layer folders at the top of the repository, linked
in here (``rollerworm/geometry -> ../geometry``), each importing only from the ones before it::

    geometry     (numpy: parameters, envelope, design rules, limits, meshing, groove sampling)
    contact      (numpy: tooth contact analysis under assembly errors)
    load         (numpy: load sharing, Hertz pressure, lubricant film, efficiency, roller life)
    machining    (numpy: the 4-axis generating tool path and its RS274/NGC program)
    cad          (OCP/cadquery B-rep of worm, wheel, assembly; the worm audit)
    checker      (manifold3d: the mesh-cycle interference and backlash check)
    export       (the file writers: STEP, STL, 3MF, GLB, CSV, JSON, PNG, text; atomic)
    exploration  (optuna on dask.distributed: multi-objective design search)
    figures      (every picture: matplotlib figures and the numpy renderer of the preview)
    pipelines    (each command's work and the files it writes: build, check, tca, load ...)
    cli          (argument parsing and printing, one module per command)

Below them all, ``parallel`` (standard library only) runs independent work in a forked child.

The numpy layers are imported here; CAD, the checker and the exploration load on first use, so
``import rollerworm`` stays light::

    import rollerworm
    params = rollerworm.load_params("samples/paper-a75-z20.toml", ["roller_radius=7.5"])
    design = rollerworm.resolve(params)
    rollerworm.describe(design)["rollers_in_mesh"]
    rollerworm.tca(design, errors={"centre_distance": 0.02}).backlash_min_arcsec
"""

from __future__ import annotations

from typing import Any

from .contact.errors import AssemblyErrors
from .contact.tca import TcaResult, tca
from .geometry.design import Design
from .geometry.envelope import Envelope
from .geometry.errors import ArgumentError, DesignError, InternalError, RollerwormError
from .geometry.params import DriveParams, load_params, params_from_mapping
from .geometry.rules import resolve
from .geometry.summary import describe
from .load.analysis import LoadResult, load_analysis
from .machining.options import CuttingOptions
from .machining.toolpath import Toolpath
from .machining.toolpath import plan as plan_machining

__version__ = "0.1.0"

_LAZY = ("build", "DriveModel", "check", "CheckResult", "explore")
"""Public names of the CAD, check and exploration layers, imported on first access."""

__all__ = [
    "AssemblyErrors",
    "ArgumentError",
    "CuttingOptions",
    "Design",
    "DesignError",
    "DriveParams",
    "Envelope",
    "InternalError",
    "LoadResult",
    "RollerwormError",
    "TcaResult",
    "Toolpath",
    "describe",
    "load_analysis",
    "load_params",
    "params_from_mapping",
    "plan_machining",
    "resolve",
    "tca",
    *_LAZY,
]


def __getattr__(name: str) -> Any:
    """Load the CAD, check and exploration entry points on first use (after checking the
    installed OCP)."""
    if name not in _LAZY:
        raise AttributeError(f"module 'rollerworm' has no attribute {name!r}")
    from .cad.environment import ocp_problem

    problem = ocp_problem()
    if problem:
        raise ImportError(f"rollerworm: {problem}")
    if name in ("build", "DriveModel"):
        from .cad import model

        return getattr(model, name)
    if name in ("check", "CheckResult"):
        from .checker import cycle

        return getattr(cycle, name)
    from .pipelines.explore import explore

    return explore


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
