"""Start-up: ``import rollerworm``, ``--help``, ``info`` and every bad-input exit stay light.

Each case runs in a fresh interpreter and reports which of the heavy packages it imported;
none of OCP, cadquery, manifold3d, trimesh or matplotlib may load before real CAD work starts.
(Start-up times are printed by ``benchmarks/startup_time.py``.)
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

SAMPLE = str(Path(__file__).resolve().parents[1] / "samples" / "paper-a75-z20.toml")
HEAVY = ("OCP", "cadquery", "manifold3d", "trimesh", "matplotlib", "build123d", "vtk")
PROBE = """
import json, sys
from rollerworm.cli import main
try:
    code = main(json.loads(sys.argv[1]))
except SystemExit as exc:
    code = exc.code
heavy = sorted({m.split('.')[0] for m in sys.modules} & set(json.loads(sys.argv[2])))
print(json.dumps({"code": code, "heavy": heavy}), file=sys.stderr)
"""


def _probe(argv: list[str], timeout: float = 120) -> dict:
    proc = subprocess.run(
        [sys.executable, "-c", PROBE, json.dumps(argv), json.dumps(HEAVY)],
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    return json.loads(proc.stderr.strip().splitlines()[-1])


def test_import_rollerworm_loads_no_cad_package():
    code = (
        "import sys, rollerworm; rollerworm.resolve; rollerworm.describe\n"
        f"print(sorted({{m.split('.')[0] for m in sys.modules}} & {set(HEAVY)!r}))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    assert out.strip() == "[]"


def test_the_lazy_api_names_still_load_cad_on_use():
    code = "import sys, rollerworm; rollerworm.build; print('OCP' in sys.modules)"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    assert out.strip() == "True"  # the probe can see a heavy import


@pytest.mark.parametrize(
    "argv, code",
    [
        (["--help"], 0),
        (["build", "--help"], 0),
        (["check", "--help"], 0),
        (["info", SAMPLE], 0),
        (["info", SAMPLE, "--json"], 0),
        (["info", SAMPLE, "--set", "roller_radius=12"], 2),
        (["build", SAMPLE, "--out", "/nonexistent-root-file/x/y", "--phi1", "nan"], 2),
        (["build", SAMPLE, "--out", "{tmp}", "--formats", "obj"], 2),
        (["check", SAMPLE, "--steps", "0"], 2),
        (["check", SAMPLE, "--worm", "/no/such.step"], 2),
        (["analyze", SAMPLE, "--out", "{tmp}", "--roller-spin", "skid"], 2),
        (["sweep", SAMPLE, "--param", "hand", "--values", "1,2", "--out", "{tmp}"], 2),
        (["frobnicate"], 2),
    ],
)
def test_help_info_and_bad_input_exit_without_cad_packages(argv, code, tmp_path):
    result = _probe([a.replace("{tmp}", str(tmp_path / "out")) for a in argv])
    assert result == {"code": code, "heavy": []}


@pytest.mark.parametrize(
    "argv", [["build", "--help"], ["build", SAMPLE, "--out", "/nonexistent-root-file/x"]]
)
def test_a_command_imports_its_own_module_and_no_other_command(argv):
    from rollerworm.cli import _COMMANDS

    commands = [f"rollerworm.cli.{name.replace('-', '_')}" for name in _COMMANDS]
    code = (
        "import contextlib, io, sys\n"
        "from rollerworm.cli import main\n"
        "with contextlib.redirect_stdout(io.StringIO()), contextlib.suppress(SystemExit):\n"
        f"    main({argv!r})\n"
        f"print(sorted(set(sys.modules) & set({commands!r})))\n"
        "print('rollerworm.geometry.performance' in sys.modules)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    # ``analyze`` (and with it ``geometry.performance``, 0.18 s) once loaded before every build
    assert out.split("\n")[:2] == ["['rollerworm.cli.build']", "False"]


def test_every_command_name_loads_its_own_module():
    from rollerworm.cli import _COMMANDS, _command_module

    for name in _COMMANDS:
        assert _command_module(name).__name__ == f"rollerworm.cli.{name.replace('-', '_')}"


@pytest.mark.parametrize("module", ["rollerworm.pipelines.build", "rollerworm.pipelines.check"])
def test_the_pipelines_load_ocp_only_once_they_run(module):
    # ``build`` and ``check`` start their design rules in a child while this process loads
    # OCP: imported before, OCP would put its second on the critical path
    code = f"import sys, {module}; print('OCP' in sys.modules)"
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    ).stdout
    assert out.strip() == "False"


def test_every_public_name_loads_and_is_listed():
    import rollerworm

    names = set(rollerworm.__all__)
    assert names == set(rollerworm._NUMPY_NAMES) | set(rollerworm._LAZY) | {
        "ArgumentError",
        "DesignError",
        "InternalError",
        "RollerwormError",
    }
    for name in sorted(names):
        assert getattr(rollerworm, name) is not None, name
    assert rollerworm.plan_machining.__name__ == "plan"
