"""Shared fixtures: the bundled sample design."""

from pathlib import Path

import pytest

from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

SAMPLES = Path(__file__).resolve().parent.parent / "samples"
SAMPLE = SAMPLES / "paper-a75-z20.toml"


@pytest.fixture(scope="session")
def sample_params():
    return load_params(SAMPLE)


@pytest.fixture(scope="session")
def sample_design(sample_params):
    return resolve(sample_params)


@pytest.fixture(scope="session")
def sample_build(tmp_path_factory):
    """Folder of ``rollerworm build`` of the sample with every format, at phi1 = 5 deg (once)."""
    from rollerworm.cli import main

    out = tmp_path_factory.mktemp("sample-build")
    assert (
        main(
            [
                "build",
                str(SAMPLE),
                "--out",
                str(out),
                "--quiet",
                "--phi1",
                "5",
                "--formats",
                "step,stl,3mf,glb",
            ]
        )
        == 0
    )
    return out
