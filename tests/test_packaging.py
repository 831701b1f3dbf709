"""The import package as users get it: a wheel (``pip install .``) and the editable install.

The wheel is built from this checkout and installed into a temporary folder; a fresh
interpreter imports every module from there, not from the checkout, and runs a command. A
layer folder that holds modules but is missing from the package fails here.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import rollerworm

ROOT = Path(__file__).resolve().parents[1]
NOT_PACKAGED = {"tests", "benchmarks", "scripts", "docs", "samples", "build", "dist"}


def source_modules() -> set[str]:
    """Dotted names of every module the package must ship, read from the checkout's folders."""
    out = set()
    for path in ROOT.glob("*/**/*.py"):
        rel = path.relative_to(ROOT)
        if rel.parts[0] in NOT_PACKAGED or rel.parts[0].startswith("."):
            continue
        parts = rel.with_suffix("").parts
        out.add(".".join(("rollerworm",) + (parts[1:] if parts[0] == "rollerworm" else parts)))
    return out


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    # built from a copy, so setuptools' build/ and egg-info folders stay out of the checkout
    tree = tmp_path_factory.mktemp("tree") / "rollerworm"
    shutil.copytree(
        ROOT,
        tree,
        ignore=shutil.ignore_patterns(
            ".git", ".venv", "build", "dist", "*.egg-info", "__pycache__", "out*", ".hypothesis"
        ),
    )
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(tree)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    (path,) = out.glob("rollerworm-*.whl")
    return path


def wheel_modules(path: Path) -> set[str]:
    names = zipfile.ZipFile(path).namelist()
    return {n[:-3].replace("/", ".") for n in names if n.endswith(".py")}


def test_the_wheel_ships_every_module_of_every_layer(wheel):
    shipped = {m.removesuffix(".__init__") for m in wheel_modules(wheel)}
    wanted = {m.removesuffix(".__init__") for m in source_modules()}
    assert wanted - shipped == set()
    assert {
        "rollerworm.geometry.envelope",
        "rollerworm.cad.worm",
        "rollerworm.checker.cycle",
        "rollerworm.export.glb",
        "rollerworm.pipelines.build",
        "rollerworm.cli",
    } <= shipped


def unlinked_layers(root: Path) -> set[str]:
    """Top-level folders of ``root`` holding an ``__init__.py`` that ``root/rollerworm`` does
    not link in (``rollerworm/NAME -> ../NAME``): layers the package would not ship."""
    layers = {
        init.parent.name
        for init in root.glob("*/__init__.py")
        if init.parent.name not in NOT_PACKAGED | {"rollerworm"}
        and not init.parent.name.startswith(".")
    }
    linked = {
        p.name
        for p in (root / "rollerworm").iterdir()
        if p.is_symlink() and p.resolve() == (root / p.name).resolve()
    }
    return layers - linked


def test_every_layer_folder_is_linked_into_the_package():
    assert unlinked_layers(ROOT) == set()
    assert len(list((ROOT / "rollerworm").iterdir())) > 10


def test_a_layer_folder_without_a_link_is_reported_missing(tmp_path):
    for name in ("rollerworm", "geometry", "tca", "notes"):
        (tmp_path / name).mkdir()
    for name in ("rollerworm", "geometry", "tca"):
        (tmp_path / name / "__init__.py").write_text("")
    (tmp_path / "rollerworm" / "geometry").symlink_to("../geometry")
    assert unlinked_layers(tmp_path) == {"tca"}  # notes/ holds no __init__.py


def test_installed_wheel_imports_and_runs_without_the_checkout(wheel, tmp_path):
    site = tmp_path / "site"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--no-deps",
            "-q",
            "--target",
            str(site),
            str(wheel),
        ],
        check=True,
        capture_output=True,
        timeout=300,
    )
    code = (
        "import importlib, sys, rollerworm\n"
        f"names = {sorted(m.removesuffix('.__init__') for m in wheel_modules(wheel))!r}\n"
        "files = [importlib.import_module(n).__file__ for n in names "
        "if not n.endswith('__main__')]\n"
        f"assert all(f.startswith({str(site)!r}) for f in files), files\n"
        "from rollerworm.cli import main\n"
        f"sys.exit(main(['info', {str(ROOT / 'samples' / 'paper-a75-z20.toml')!r}, '--json']))\n"
    )
    env = {**os.environ, "PYTHONPATH": str(site)}
    proc = subprocess.run(
        [sys.executable, "-c", code],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert '"worm_length_mm": 100.6' in proc.stdout


def test_this_suite_runs_on_the_checkout_itself():
    # the editable install maps the package onto the checkout's folders
    assert Path(rollerworm.__file__).resolve() == ROOT / "rollerworm" / "__init__.py"
    import rollerworm.geometry.envelope as env

    assert Path(env.__file__).resolve() == ROOT / "geometry" / "envelope.py"
