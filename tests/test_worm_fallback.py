"""The worm's Boolean cut and its fallback samplings (``cad.worm.SAMPLINGS``).

The family a = 150, Z1 = 1, Z2 = 120, R = 3.5 with ``worm_length`` 15.0 to 16.0 mm made
OCCT's cut come out as 0 solids with the default groove sampling; every worm of it must now
build, pass the audit and say which sampling made it.
"""

from __future__ import annotations

import pytest

from rollerworm.cad import surfaces as sf
from rollerworm.cad import worm as cad_worm
from rollerworm.cad.audit import audit_worm
from rollerworm.geometry.errors import InternalError
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

FAMILY = ["centre_distance=150", "roller_count=120", "roller_radius=3.5"]


def family(length: float):
    return resolve(load_params("samples/paper-a75-z20.toml", FAMILY + [f"worm_length={length}"]))


@pytest.mark.proof
@pytest.mark.parametrize("length", [15.4])
def test_the_family_that_came_out_empty_builds_and_passes_the_audit(length):
    design = family(length)
    with pytest.raises(InternalError, match="0 solids instead of one"):
        cad_worm._cut_worm(design, cad_worm.SAMPLINGS[0])  # the failure the fallback is for
    worm = cad_worm.build_worm(design)
    assert "after groove continued 0.5 deg, 25 columns" in worm.construction
    result = audit_worm(design, worm.shape, step=True)
    assert result.passed, result.failures
    # the volume, by a second route: interpolated between two lengths that build at once (the
    # volume grows linearly, 1,659.9 mm^3 per mm: the groove's section is the same at every z
    # of the worm's middle; measured 2.9e-6 off)
    volumes = {}
    for other in (14.0, 17.0):
        shape = cad_worm.build_worm(family(other)).shape
        volumes[other] = sf.volume(shape)
    predicted = volumes[14.0] + (volumes[17.0] - volumes[14.0]) * (length - 14.0) / 3.0
    assert sf.volume(worm.shape) == pytest.approx(predicted, rel=2e-5)


@pytest.mark.proof
def test_no_sampling_left_is_an_internal_error(monkeypatch):
    design = family(15.4)
    monkeypatch.setattr(cad_worm, "SAMPLINGS", cad_worm.SAMPLINGS[:1])
    with pytest.raises(InternalError) as info:
        cad_worm.build_worm(design)
    assert "groove continued 0.5 deg, 25 columns: the worm came out as 0 solids" in str(info.value)


def test_every_sampling_is_distinct_and_the_default_comes_first():
    first = cad_worm.SAMPLINGS[0]
    assert first == cad_worm.GrooveSampling()
    assert len(set(cad_worm.SAMPLINGS)) == len(cad_worm.SAMPLINGS)


@pytest.mark.proof
def test_a_split_worm_whose_merged_fuse_was_invalid_builds_valid():
    # case 86 of the 1,000-design run (seed 2026): the sections and their unmerged fuse with
    # the neck are valid, UnifySameDomain's merge of the fuse was not (BRepCheck)
    from rollerworm.geometry.params import params_from_mapping

    design = resolve(
        params_from_mapping(
            {
                "centre_distance": 112.973,
                "worm_starts": 2,
                "roller_count": 55,
                "roller_radius": 2.134,
                "throat_coefficient": 0.4953,
                "hand": "right",
                "layout": "split",
            }
        )
    )
    worm = cad_worm.build_worm(design)
    assert sf.is_valid(worm.shape)
    assert worm.construction.endswith("(groove continued 0.5 deg, 25 columns)")
    assert audit_worm(design, worm.shape).passed
