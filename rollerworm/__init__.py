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

Below them all, ``parallel`` (standard library and threadpoolctl) runs independent work in a
forked child.

Every public name loads on first use (the CAD, the checker and the exploration only then load
OCP, manifold3d or dask), so ``import rollerworm`` stays light::

    import rollerworm
    params = rollerworm.load_params("samples/paper-a75-z20.toml", ["roller_radius=7.5"])
    design = rollerworm.resolve(params)
    rollerworm.describe(design)["rollers_in_mesh"]
    rollerworm.tca(design, errors={"centre_distance": 0.02}).backlash_min_arcsec
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .geometry.errors import ArgumentError, DesignError, InternalError, RollerwormError

if TYPE_CHECKING:  # the names below load on first use (__getattr__)
    from .cad.model import DriveModel, build
    from .cad.viewer import show
    from .checker.cycle import CheckResult, check
    from .contact.errors import AssemblyErrors
    from .contact.tca import TcaResult, tca
    from .geometry.design import Design
    from .geometry.envelope import Envelope
    from .geometry.params import DriveParams, load_params, params_from_mapping
    from .geometry.rules import resolve
    from .geometry.summary import describe
    from .inspection.defaults import Register
    from .inspection.inspect import InspectionResult, inspect
    from .inspection.measured import read_measured
    from .inspection.plan import ProbePlan, probe_plan
    from .load.analysis import LoadResult, load_analysis
    from .load.stiffness import StiffnessResult, stiffness
    from .machining.options import CuttingOptions
    from .machining.toolpath import Toolpath
    from .machining.toolpath import plan as plan_machining
    from .pipelines.explore import explore

__version__ = "0.1.0"

_NUMPY_NAMES = {
    "AssemblyErrors": ("contact.errors", "AssemblyErrors"),
    "TcaResult": ("contact.tca", "TcaResult"),
    "tca": ("contact.tca", "tca"),
    "Design": ("geometry.design", "Design"),
    "Envelope": ("geometry.envelope", "Envelope"),
    "DriveParams": ("geometry.params", "DriveParams"),
    "load_params": ("geometry.params", "load_params"),
    "params_from_mapping": ("geometry.params", "params_from_mapping"),
    "resolve": ("geometry.rules", "resolve"),
    "describe": ("geometry.summary", "describe"),
    "InspectionResult": ("inspection.inspect", "InspectionResult"),
    "inspect": ("inspection.inspect", "inspect"),
    "read_measured": ("inspection.measured", "read_measured"),
    "ProbePlan": ("inspection.plan", "ProbePlan"),
    "probe_plan": ("inspection.plan", "probe_plan"),
    "Register": ("inspection.defaults", "Register"),
    "LoadResult": ("load.analysis", "LoadResult"),
    "load_analysis": ("load.analysis", "load_analysis"),
    "StiffnessResult": ("load.stiffness", "StiffnessResult"),
    "stiffness": ("load.stiffness", "stiffness"),
    "CuttingOptions": ("machining.options", "CuttingOptions"),
    "Toolpath": ("machining.toolpath", "Toolpath"),
    "plan_machining": ("machining.toolpath", "plan"),
}
"""Public names of the numpy layers: (module, name), imported on first access, so a command
that needs none of them (``rollerworm build`` starts its design rules in a child at once)
does not wait for them (0.2 s)."""

_LAZY = {
    "build": ("cad.model", "build"),
    "DriveModel": ("cad.model", "DriveModel"),
    "check": ("checker.cycle", "check"),
    "CheckResult": ("checker.cycle", "CheckResult"),
    "explore": ("pipelines.explore", "explore"),
    "show": ("cad.viewer", "show"),
}
"""Public names of the CAD, check and exploration layers, imported on first access (after
checking the installed OCP)."""

__all__ = [
    "ArgumentError",
    "AssemblyErrors",
    "CuttingOptions",
    "Design",
    "DesignError",
    "DriveParams",
    "Envelope",
    "InspectionResult",
    "InternalError",
    "LoadResult",
    "ProbePlan",
    "Register",
    "RollerwormError",
    "StiffnessResult",
    "TcaResult",
    "Toolpath",
    "describe",
    "inspect",
    "load_analysis",
    "load_params",
    "params_from_mapping",
    "plan_machining",
    "probe_plan",
    "read_measured",
    "resolve",
    "stiffness",
    "tca",
    "build",
    "DriveModel",
    "check",
    "CheckResult",
    "explore",
    "show",
]


def _modules() -> dict[str, Any]:
    """The modules of the numpy layers' public names, by their names in :data:`_NUMPY_NAMES`."""
    from .contact import errors, tca
    from .geometry import design, envelope, params, rules, summary
    from .inspection import defaults, inspect, measured, plan
    from .load import analysis, stiffness
    from .machining import options, toolpath

    return {
        "contact.errors": errors,
        "contact.tca": tca,
        "geometry.design": design,
        "geometry.envelope": envelope,
        "geometry.params": params,
        "geometry.rules": rules,
        "geometry.summary": summary,
        "inspection.inspect": inspect,
        "inspection.measured": measured,
        "inspection.plan": plan,
        "inspection.defaults": defaults,
        "load.analysis": analysis,
        "load.stiffness": stiffness,
        "machining.options": options,
        "machining.toolpath": toolpath,
    }


def _cad_module(module: str) -> Any:
    """The module of a CAD, check or exploration entry point in :data:`_LAZY` (after
    checking the installed OCP); only that one loads (the check loads manifold3d, the
    exploration dask)."""
    from .cad.environment import ocp_problem

    problem = ocp_problem()
    if problem:
        raise ImportError(f"rollerworm: {problem}")
    if module == "cad.model":
        from .cad import model

        return model
    if module == "checker.cycle":
        from .checker import cycle

        return cycle
    if module == "cad.viewer":
        from .cad import viewer

        return viewer
    from .pipelines import explore

    return explore


def __getattr__(name: str) -> Any:
    """Load a public name on first use."""
    if name in _NUMPY_NAMES:
        module, attribute = _NUMPY_NAMES[name]
        value = getattr(_modules()[module], attribute)
    elif name in _LAZY:
        module, attribute = _LAZY[name]
        value = getattr(_cad_module(module), attribute)
    else:
        raise AttributeError(f"module 'rollerworm' has no attribute {name!r}")
    globals()[name] = value  # found directly from now on
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_NUMPY_NAMES) | set(_LAZY))


NOTEBOOK_TYPES = (
    ("rollerworm.geometry.design", "Design"),
    ("rollerworm.contact.tca", "TcaResult"),
    ("rollerworm.inspection.inspect", "InspectionResult"),
)
"""Classes shown in notebooks as their table and a thumbnail (:mod:`.figures.notebook`)."""


def _notebook_html(obj: Any) -> str:
    from .figures.notebook import notebook_html

    return notebook_html(obj)


def register_notebook_display(formatter: Any) -> None:
    """Show designs, tca results and inspections as their table with a thumbnail in
    ``formatter``, an IPython HTML formatter (``get_ipython().display_formatter.formatters
    ["text/html"]``). Done on ``import rollerworm`` inside IPython; by name, so nothing is
    imported until an object is shown (matplotlib only then)."""
    for module, name in NOTEBOOK_TYPES:
        formatter.for_type_by_name(module, name, _notebook_html)


def _register_in_ipython() -> None:
    """:func:`register_notebook_display` in the running IPython shell, if any (IPython is not
    imported when it is not running already)."""
    import sys

    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None else None
    if shell is not None:
        register_notebook_display(shell.display_formatter.formatters["text/html"])


_register_in_ipython()
