"""rollerworm in users' repositories: the pre-commit hook (``.pre-commit-hooks.yaml``,
``rollerworm-hook``) and the GitHub composite action (``action.yml``), each checked by the tool
that runs it: pre-commit's own manifest check and ``try-repo`` on a temporary repository,
check-jsonschema's built-in GitHub Actions schema."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import SAMPLE, SAMPLES

from rollerworm.cli.hook import _split, file_kind, main

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


def test_the_hook_manifest_is_valid_for_pre_commit():
    proc = subprocess.run(
        [str(BIN / "pre-commit"), "validate-manifest", str(ROOT / ".pre-commit-hooks.yaml")],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_the_action_is_valid_for_github_actions(tmp_path):
    check = [str(BIN / "check-jsonschema"), "--builtin-schema", "vendor.github-actions"]
    assert subprocess.run([*check, str(ROOT / "action.yml")], capture_output=True).returncode == 0
    broken = tmp_path / "action.yml"  # the test can fail: an action without `runs`
    text = (ROOT / "action.yml").read_text()
    broken.write_text(text[: text.index("runs:")])
    assert subprocess.run([*check, str(broken)], capture_output=True).returncode == 1


def test_the_hook_sorts_files_by_directive_or_keys(tmp_path):
    assert file_kind(SAMPLE) == "design"
    assert file_kind(SAMPLES / "tolerances-split.toml") == "tolerances"
    assert file_kind(SAMPLES / "explore-a75-z20.toml") == "space"
    assert file_kind(ROOT / "pyproject.toml") is None
    bare = tmp_path / "bare.toml"
    bare.write_text("centre_distance = 75.0\nroller_count = 20\nroller_radius = 7.0\n")
    assert file_kind(bare) == "design"
    options, files = _split(["--steps", "24", "--error=centre_distance=0.01", "a.toml", "b.toml"])
    assert options == ["--steps", "24", "--error=centre_distance=0.01"]
    assert files == ["a.toml", "b.toml"]


def test_the_hook_passes_valid_files_and_fails_a_refused_one(tmp_path, capsys):
    valid = [SAMPLES / "tolerances-split.toml", SAMPLES / "explore-a75-z20.toml"]
    assert main([str(f) for f in valid] + [str(ROOT / "pyproject.toml")]) == 0
    out = capsys.readouterr().out
    assert "tolerances file valid" in out and "space file valid" in out and "pyproject" not in out
    bad = tmp_path / "bad.toml"
    bad.write_text("#:schema ../schemas/tolerances.schema.json\nworm_axial = {tolerance = -1}\n")
    assert main([str(bad)]) == 1
    assert "bad.toml: refused:" in capsys.readouterr().out


@pytest.mark.proof
def test_pre_commit_try_repo_passes_a_good_design_and_fails_an_interfering_one(
    tmp_path, sample_build
):
    """A user's repository holds the sample (checked against the worm it builds) and a drive
    whose rollers were made 20 um larger after its worm STEP went to the shop."""
    repo = tmp_path / "user"
    repo.mkdir()
    shutil.copy(SAMPLE, repo / "good.toml")
    text = SAMPLE.read_text().replace("roller_radius = 7.0 ", "roller_radius = 7.02")
    (repo / "drive.toml").write_text(text)
    shutil.copy(sample_build / "worm.step", repo / "drive.step")
    names = ("GIT_AUTHOR_NAME", "GIT_AUTHOR_EMAIL", "GIT_COMMITTER_NAME", "GIT_COMMITTER_EMAIL")
    env = {**os.environ, "PRE_COMMIT_HOME": str(tmp_path / "cache"), **dict.fromkeys(names, "t")}
    for argv in (["init", "-q"], ["add", "."], ["commit", "-qm", "designs"]):
        subprocess.run(["git", *argv], cwd=repo, check=True, env=env)

    def try_repo(*files: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [str(BIN / "pre-commit"), "try-repo", str(ROOT), "rollerworm-check", "--files",
             *files, "--verbose"],
            cwd=repo, capture_output=True, text=True, env=env, timeout=1800,
        )  # fmt: skip

    good = try_repo("good.toml")
    assert good.returncode == 0, good.stdout[-3000:] + good.stderr[-3000:]
    assert "good.toml: check passed" in good.stdout
    bad = try_repo("drive.toml")
    assert bad.returncode == 1, bad.stdout[-3000:]
    assert "FAIL interference" in bad.stdout and "drive.toml: check failed" in bad.stdout
