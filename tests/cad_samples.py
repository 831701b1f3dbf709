"""Sample drives for the CAD tests: each is resolved and built once per test session."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import pytest

SAMPLES_DIR = Path(__file__).resolve().parents[1] / "samples"
CAD_SAMPLES = ["paper-a75-z20", "a110-z30-r9", "z1-2", "left-hand", "split"]


@cache
def built(name: str):
    """The resolved design and DriveModel of a sample (cached for the session)."""
    from rollerworm.cad.model import build
    from rollerworm.geometry.params import load_params
    from rollerworm.geometry.rules import resolve

    design = resolve(load_params(SAMPLES_DIR / f"{name}.toml"))
    return design, build(design)


@cache
def worm_of(name: str, overrides: tuple[str, ...] = ()):
    """The worm solid (``TopoDS_Solid``) of a sample with ``--set`` overrides, built once."""
    if not overrides:
        return built(name)[1].worm_solid.shape
    from rollerworm.cad.worm import build_worm
    from rollerworm.geometry.params import load_params
    from rollerworm.geometry.rules import resolve

    return build_worm(resolve(load_params(SAMPLES_DIR / f"{name}.toml", overrides))).shape


@cache
def audited(name: str):
    """The worm audit of a sample (cached for the session): 1000 random analytic points per
    flank, the STEP round trip and a triangulation at 0.005 mm."""
    from rollerworm.cad.audit import audit_worm

    design, model = built(name)
    return audit_worm(
        design,
        model.worm_solid.shape,
        flank_points=1000,
        seed=7,
        step=True,
        stl_tolerance=AUDIT_STL_TOLERANCE,
    )


AUDIT_STL_TOLERANCE = 0.005  # mm


# every sample in the proof set; the default set keeps three (one of each hand, the split
# layout) to stay under five minutes on two cores
DEFAULT_SAMPLES = ("paper-a75-z20", "left-hand", "split")


@pytest.fixture(
    scope="module",
    params=[
        name if name in DEFAULT_SAMPLES else pytest.param(name, marks=pytest.mark.proof)
        for name in CAD_SAMPLES
    ],
)
def sample(request):
    """(name, design, model) for every sample drive."""
    design, model = built(request.param)
    return request.param, design, model


def boolean_worm(design, sampling=None):
    """The worm made the fallback's way: each section the blank cut by its groove (Boolean),
    with ``sampling`` (default: the first of ``cad/worm.SAMPLINGS``)."""
    from rollerworm.cad import worm as cad_worm

    way = cad_worm.SAMPLINGS[0] if sampling is None else sampling
    return cad_worm._worm(design, lambda i, z, off: cad_worm._section(design, z, off, way))
