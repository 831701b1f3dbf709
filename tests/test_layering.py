"""The layers import one way: parallel -> geometry -> contact -> load -> machining -> tolerance ->
inspection -> cad -> checker -> export -> exploration -> figures -> report -> pipelines -> cli (and
the package face).

Every module's imports are read from its source (``ast``), so a lazy import inside a function
counts as much as one at the top. A layer may import from its own layer and the ones before it,
never from one after it; each layer may import only the third-party packages listed for it.
Three more rules keep the arrows visible and one way:

* no import circle among the modules of one layer (lazy imports included);
* no private name (``_x``) taken from another module, by ``from .m import _x`` or ``m._x``;
* no import of the package's own modules by a string (``importlib.import_module``,
  ``__import__``, ``importlib.util.find_spec``), which the rules above could not see.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYERS = (
    "parallel",
    "geometry",
    "contact",
    "load",
    "machining",
    "tolerance",
    "inspection",
    "cad",
    "checker",
    "export",
    "exploration",
    "figures",
    "report",
    "pipelines",
    "cli",
)
# third-party packages each layer may import (the standard library is always allowed)
THIRD_PARTY = {
    "parallel": set(),
    "geometry": {"numpy"},
    "contact": {"numpy"},
    "load": {"numpy"},
    "machining": {"numpy"},
    "tolerance": {"numpy"},
    # scipy's k-d tree finds the nearest flank samples; trimesh reads a scanned PLY/STL
    "inspection": {"numpy", "scipy", "trimesh"},
    # contourpy's filled contours find the part of a groove face inside the blank (cad/trim.py)
    # ocp_vscode: rollerworm.show's viewer, optional (cad/viewer.py says how to install it)
    "cad": {"numpy", "contourpy", "OCP", "cadquery", "build123d", "ocp_vscode"},
    "checker": {"numpy", "OCP", "cadquery", "manifold3d", "trimesh", "tqdm"},
    "export": {"numpy", "PIL"},
    "exploration": {"numpy", "optuna", "dask", "distributed", "tqdm"},
    "figures": {"numpy", "matplotlib", "mpl_toolkits", "PIL"},
    # the page of report.html: the standard library only (its JavaScript is package data)
    "report": set(),
    "pipelines": {"numpy", "tqdm"},
    "cli": {"numpy", "tqdm"},
}
KNOWN_THIRD_PARTY = {
    "numpy",
    "OCP",
    "cadquery",
    "build123d",
    "manifold3d",
    "trimesh",
    "matplotlib",
    "mpl_toolkits",
    "tqdm",
    "vtk",
    "scipy",
    "contourpy",
    "PIL",
    "optuna",
    "dask",
    "distributed",
    "ocp_vscode",
}


def imported_modules(source: str, module: str) -> list[tuple[int, str]]:
    """(line, absolute dotted name) of every import in ``source`` of package module ``module``."""
    out = []
    package = module.rsplit(".", 1)[0] if not module.endswith("__init__") else module
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
            else:
                name = node.module
            out.append((node.lineno, name))
    return out


def layer_violations(layer: str, module: str, source: str) -> list[str]:
    """Imports in ``source`` (module ``rollerworm.<layer>...``) that break the layering."""
    bad = []
    allowed_layers = LAYERS[: LAYERS.index(layer) + 1]
    for line, name in imported_modules(source, module):
        top = name.split(".")[0]
        if top == "rollerworm":
            parts = name.split(".")
            target = parts[1] if len(parts) > 1 else "rollerworm"
            if target not in allowed_layers:
                bad.append(f"{module}:{line} imports {name} (layer {target} is above {layer})")
        elif top in KNOWN_THIRD_PARTY and top not in THIRD_PARTY[layer]:
            bad.append(f"{module}:{line} imports {top}, which the {layer} layer may not use")
    return bad


def package_modules():
    """(layer, dotted module name, path) of every module of the layers."""
    for layer in LAYERS:
        for path in sorted((ROOT / layer).rglob("*.py")):
            rel = path.relative_to(ROOT).with_suffix("")
            yield layer, ".".join(("rollerworm",) + rel.parts), path


def test_every_module_imports_only_from_its_layer_and_below():
    bad = []
    for layer, module, path in package_modules():
        bad += layer_violations(layer, module, path.read_text())
    assert not bad, "\n".join(bad)


def test_the_layers_hold_the_modules():
    # a guard for the test itself: it reads real modules of every layer
    found = {layer for layer, _, _ in package_modules()}
    assert found == set(LAYERS)
    assert sum(1 for _ in package_modules()) > 40


@pytest.mark.parametrize(
    "layer, source, culprit",
    [
        ("geometry", "import cadquery as cq\n", "cadquery"),
        ("geometry", "def f():\n    from OCP.gp import gp_Pnt\n", "OCP"),
        ("geometry", "from ..cad.worm import build_worm\n", "rollerworm.cad.worm"),
        ("geometry", "import matplotlib.pyplot\n", "matplotlib"),
        ("cad", "from ..checker.cycle import check\n", "rollerworm.checker.cycle"),
        ("cad", "import manifold3d\n", "manifold3d"),
        ("checker", "from ..export import files\n", "rollerworm.export"),
        ("export", "from ..cli.options import phi1_deg\n", "rollerworm.cli.options"),
        ("contact", "from ..cad.model import build\n", "rollerworm.cad.model"),
        ("contact", "from ..load import hertz\n", "rollerworm.load"),
        ("load", "import matplotlib\n", "matplotlib"),
        ("machining", "from ..checker.cycle import check\n", "rollerworm.checker.cycle"),
        ("machining", "import trimesh\n", "trimesh"),
        ("exploration", "from ..cli import main\n", "rollerworm.cli"),
        ("geometry", "import optuna\n", "optuna"),
    ],
)
def test_a_module_breaking_the_layers_is_caught(layer, source, culprit):
    bad = layer_violations(layer, f"rollerworm.{layer}.probe", source)
    assert len(bad) == 1 and culprit in bad[0]


@pytest.mark.parametrize(
    "layer, source",
    [
        ("geometry", "import numpy as np\nfrom .envelope import Envelope\nimport math\n"),
        ("cad", "from ..geometry.design import Design\nfrom OCP.gp import gp_Pnt\n"),
        ("cli", "from ..export.build import write_build\nfrom ..checker.cycle import check\n"),
        ("load", "from ..contact.errors import AssemblyErrors\nfrom ..geometry import meshing\n"),
        (
            "exploration",
            "import optuna\nfrom distributed import Client\nfrom ..export import build\n",
        ),
    ],
)
def test_imports_down_the_chain_are_allowed(layer, source):
    assert layer_violations(layer, f"rollerworm.{layer}.probe", source) == []


def test_geometry_module_importing_cadquery_fails_the_layering_check(tmp_path):
    # the check applied to a real file placed in the geometry folder's position
    probe = tmp_path / "geometry" / "probe.py"
    probe.parent.mkdir()
    probe.write_text((ROOT / "geometry" / "envelope.py").read_text() + "\nimport cadquery\n")
    bad = layer_violations("geometry", "rollerworm.geometry.probe", probe.read_text())
    assert bad == [
        f"rollerworm.geometry.probe:{probe.read_text().count(chr(10))} imports "
        "cadquery, which the geometry layer may not use"
    ]


# --- the three rules inside the package: circles, private names, string imports ---------------


def _runtime_nodes(tree: ast.AST):
    """Every node of ``tree`` but those under ``if TYPE_CHECKING:`` (imports for the type
    checker alone, which make no circle at run time)."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            stack.extend(node.orelse)
            continue
        stack.extend(ast.iter_child_nodes(node))


def module_imports(module: str, source: str) -> list[tuple[int, str, list[str]]]:
    """(line, absolute module, names taken) of every run-time import of ``source``; for
    ``import a.b`` the names are empty, for ``from m import x, y`` they are ``["x", "y"]``."""
    out = []
    package = module.rsplit(".", 1)[0] if not module.endswith("__init__") else module
    for node in _runtime_nodes(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(node.lineno, alias.name, []) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
            else:
                name = node.module
            out.append((node.lineno, name, [alias.name for alias in node.names]))
    return out


def private_imports(module: str, source: str) -> list[str]:
    """Private names (``_x``, not dunders) that ``source`` takes from another module of the
    package: ``from .tca import _Rollers`` or ``tca._surface_turns`` on an imported module."""
    bad, modules = [], {}
    for line, name, names in module_imports(module, source):
        if not name.startswith("rollerworm"):
            continue
        for taken in names:
            if taken.startswith("_") and not taken.startswith("__"):
                bad.append(f"{module}:{line} imports the private {name}.{taken}")
            else:
                modules[taken] = f"{name}.{taken}"
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("rollerworm"):
                    modules[alias.asname or alias.name.split(".")[0]] = alias.name
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in modules
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
        ):
            bad.append(
                f"{module}:{node.lineno} uses the private {modules[node.value.id]}.{node.attr}"
            )
    return bad


STRING_IMPORTERS = {"import_module", "__import__", "find_spec"}


def string_imports(module: str, source: str) -> list[str]:
    """Calls that import by a string (``importlib.import_module(...)``, ``__import__``,
    ``importlib.util.find_spec``) anywhere in ``source``: each hides an arrow from the rules."""
    bad = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name in STRING_IMPORTERS:
                bad.append(f"{module}:{node.lineno} imports by a string ({name})")
    return bad


def layer_circles(layer: str, sources: dict[str, str]) -> list[list[str]]:
    """The import circles among the modules ``sources`` (dotted name -> source) of one layer:
    each circle once, as the list of its modules from the smallest name round."""
    prefix = f"rollerworm.{layer}"
    graph = {}
    for module, source in sources.items():
        own = module.removesuffix(".__init__")
        targets = set()
        for _, name, names in module_imports(module, source):
            if name != prefix and not name.startswith(prefix + "."):
                continue
            # ``from . import fork`` names a module by the name it takes
            candidates = [f"{name}.{n}" for n in names] + [name]
            for c in candidates:
                if c in sources or c + ".__init__" in sources:
                    targets.add(c)
                    break
        graph[own] = targets - {own}
    circles, seen = [], set()

    def walk(node, path):
        for nxt in sorted(graph.get(node, ())):
            if nxt == path[0]:
                cycle = path[:]
                k = cycle.index(min(cycle))
                key = tuple(cycle[k:] + cycle[:k])
                if key not in seen:
                    seen.add(key)
                    circles.append(list(key))
            elif nxt not in path and nxt > path[0]:
                walk(nxt, path + [nxt])

    for start in sorted(graph):
        walk(start, [start])
    return circles


def test_no_layer_holds_an_import_circle():
    by_layer = {}
    for layer, module, path in package_modules():
        by_layer.setdefault(layer, {})[module] = path.read_text()
    circles = {layer: layer_circles(layer, sources) for layer, sources in by_layer.items()}
    assert {k: v for k, v in circles.items() if v} == {}


def test_no_module_takes_a_private_name_or_imports_by_a_string():
    bad = []
    for _, module, path in package_modules():
        source = path.read_text()
        bad += private_imports(module, source) + string_imports(module, source)
    face = ROOT / "rollerworm" / "__init__.py"
    bad += string_imports("rollerworm.__init__", face.read_text())
    assert not bad, "\n".join(bad)


def test_an_import_circle_inside_a_layer_is_caught():
    sources = {
        "rollerworm.contact.tca": "def f():\n    from .split import zero_shift\n",
        "rollerworm.contact.split": "from .tca import tca\n",
        "rollerworm.contact.gap": "from .tca import tca\n",
    }
    assert layer_circles("contact", sources) == [
        ["rollerworm.contact.split", "rollerworm.contact.tca"]
    ]
    sources["rollerworm.contact.split"] = "import math\n"
    assert layer_circles("contact", sources) == []
    # an import for the type checker alone makes no circle at run time
    sources["rollerworm.contact.split"] = (
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .tca import tca\n"
    )
    assert layer_circles("contact", sources) == []


def test_a_three_module_circle_through_a_package_import_is_caught():
    sources = {
        "rollerworm.cad.__init__": "",
        "rollerworm.cad.a": "from . import b\n",
        "rollerworm.cad.b": "from .c import x\n",
        "rollerworm.cad.c": "from rollerworm.cad import a\n",
    }
    assert layer_circles("cad", sources) == [
        ["rollerworm.cad.a", "rollerworm.cad.b", "rollerworm.cad.c"]
    ]


@pytest.mark.parametrize(
    "source, culprit",
    [
        ("from .tca import _surface_turns\n", "rollerworm.contact.tca._surface_turns"),
        ("from . import tca\nx = tca._Rollers\n", "rollerworm.contact.tca._Rollers"),
        ("import rollerworm.contact.tca as t\ny = t._private\n", "rollerworm.contact.tca._private"),
    ],
)
def test_a_private_name_from_another_module_is_caught(source, culprit):
    bad = private_imports("rollerworm.contact.split", source)
    assert len(bad) == 1 and culprit in bad[0]


def test_public_names_and_dunders_pass_the_private_name_rule():
    source = "from .tca import tca, TcaResult\nfrom . import tca as t\nv = t.__doc__\n"
    assert private_imports("rollerworm.contact.split", source) == []


@pytest.mark.parametrize(
    "source",
    [
        "import importlib\nm = importlib.import_module('rollerworm.load.analysis')\n",
        "import importlib.util\nok = importlib.util.find_spec('rollerworm.load')\n",
        "m = __import__('rollerworm.cad.model')\n",
    ],
)
def test_a_string_import_is_caught(source):
    assert len(string_imports("rollerworm.exploration.objectives", source)) == 1
