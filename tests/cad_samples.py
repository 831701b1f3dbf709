"""Sample drives for the CAD tests: each is resolved and built once per test session."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import pytest

SAMPLES_DIR = Path(__file__).resolve().parents[1] / "samples"
CAD_SAMPLES = ["paper-a75-z20", "a110-z30-r9", "z1-2", "left-hand", "split"]


@lru_cache(maxsize=None)
def built(name: str):
    """The resolved design and DriveModel of a sample (cached for the session)."""
    from rollerworm.cad.model import build
    from rollerworm.geometry.design import resolve
    from rollerworm.geometry.params import load_params

    design = resolve(load_params(SAMPLES_DIR / f"{name}.toml"))
    return design, build(design)


@pytest.fixture(scope="module", params=CAD_SAMPLES)
def sample(request):
    """(name, design, model) for every sample drive."""
    design, model = built(request.param)
    return request.param, design, model
