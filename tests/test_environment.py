"""The check of the installed OCP (build123d's cadquery-ocp-novtk overwriting cadquery's OCP)."""

from __future__ import annotations

import base64
import hashlib

from conftest import SAMPLE

from rollerworm.cad.environment import ocp_problem
from rollerworm.cli import main

SO = "OCP/OCP.cpython-311-x86_64-linux-gnu.so"


def _dist(site, name, version, files):
    """A dist-info folder whose RECORD lists ``files`` (path -> bytes as installed)."""
    info = site / f"{name.replace('-', '_')}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
    rows = []
    for path, data in files.items():
        digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
        rows.append(f"{path},sha256={digest},{len(data)}")
    (info / "RECORD").write_text("\n".join(rows) + "\n")


def test_an_ocp_overwritten_by_the_novtk_wheel_is_named_with_its_repair(tmp_path):
    _dist(tmp_path, "cadquery-ocp", "7.9.3.1.1", {SO: b"x" * 1000})
    _dist(tmp_path, "cadquery-ocp-novtk", "7.9.3.1.1", {SO: b"y" * 600})
    (tmp_path / "OCP").mkdir()
    (tmp_path / SO).write_bytes(b"y" * 600)  # the no-VTK build unpacked last
    problem = ocp_problem([str(tmp_path)])
    assert problem.startswith(
        "the OCP of cadquery-ocp 7.9.3.1.1 was overwritten by cadquery-ocp-novtk 7.9.3.1.1"
    )
    assert "pip install --force-reinstall --no-deps cadquery-ocp==7.9.3.1.1" in problem
    assert "\n" not in problem


def test_an_intact_ocp_passes(tmp_path):
    _dist(tmp_path, "cadquery-ocp", "7.9.3.1.1", {SO: b"x" * 1000})
    (tmp_path / "OCP").mkdir()
    (tmp_path / SO).write_bytes(b"x" * 1000)
    assert ocp_problem([str(tmp_path)]) is None
    assert ocp_problem([str(tmp_path / "nothing-here")]) is None  # no cadquery-ocp at all


def test_this_environment_has_an_intact_ocp():
    # the README's set-up commands, in either order, must leave cadquery's OCP in place
    assert ocp_problem() is None


def test_the_cli_refuses_to_start_cad_work_on_a_broken_ocp(monkeypatch, capsys, tmp_path):
    import rollerworm.cad.environment as environment

    monkeypatch.setattr(environment, "ocp_problem", lambda: "the OCP is broken; repair: X")
    assert main(["build", str(SAMPLE), "--out", str(tmp_path / "out")]) == 1
    assert capsys.readouterr().err == "rollerworm: error: the OCP is broken; repair: X\n"
    assert not (tmp_path / "out").exists()
