"""The worm's construction: sewn from its faces, the Boolean cut and its fallback samplings.

The family a = 150, Z1 = 1, Z2 = 120, R = 3.5 with ``worm_length`` 15.0 to 16.0 mm made
OCCT's cut come out as 0 solids with the default groove sampling; every worm of it must now
build (sewn from its faces), pass the audit and say how it was made; the Boolean cut with its
samplings (``cad.worm.SAMPLINGS``) stays the fallback.
"""

from __future__ import annotations

import numpy as np
import pytest
from cad_samples import boolean_worm
from run_cases import run_case

from rollerworm.cad import surfaces as sf
from rollerworm.cad import worm as cad_worm
from rollerworm.cad.audit import audit_worm
from rollerworm.geometry.errors import InternalError
from rollerworm.geometry.params import load_params, params_from_mapping
from rollerworm.geometry.rules import resolve

FAMILY = ["centre_distance=150", "roller_count=120", "roller_radius=3.5"]


def family(length: float):
    return resolve(load_params("samples/paper-a75-z20.toml", FAMILY + [f"worm_length={length}"]))


@pytest.mark.proof
@pytest.mark.parametrize("length", [15.4])
def test_the_family_that_came_out_empty_builds_and_passes_the_audit(length):
    design = family(length)
    with pytest.raises(InternalError, match="0 solids instead of one"):
        boolean_worm(design, cad_worm.SAMPLINGS[0])  # the Boolean's failure
    worm = cad_worm.build_worm(design)
    assert worm.construction == "assembled from its faces"
    # the sewn worm is the cut that works (the second sampling): same volume within 1e-6
    assert sf.volume(worm.shape) == pytest.approx(
        sf.volume(boolean_worm(design, cad_worm.SAMPLINGS[1]).shape), rel=1e-6
    )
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


@pytest.mark.proof  # 5-18 s: the default set keeps under 5 min
def test_a_length_whose_half_sits_on_a_rounding_step_is_sewn():
    # the growth grid's two-turn worm: its half length -7.8539815 and the trim curves' ends
    # (4e-15 off) were rounded to two nodes of the chamfer's face walk, which then lost both
    # trim curves (15 free edges) and the Boolean fallback made the worm
    design = family(15.707963)
    worm = cad_worm.build_worm(design)
    assert worm.construction == "assembled from its faces"
    assert sf.is_valid(worm.shape)
    # the cut that worked for it (the second sampling) is the same solid
    cut = boolean_worm(design, cad_worm.SAMPLINGS[1]).shape
    assert sf.volume(worm.shape) == pytest.approx(sf.volume(cut), rel=1e-6)


TANGENT = dict(
    centre_distance=123.524,
    worm_starts=1,
    roller_count=40,
    roller_radius=2.893,
    throat_coefficient=0.2686,
    hand="left",
    layout="single",
)
"""Case 103 of the 1,000-design run (seed 2026): on the end plane z = -58.129 mm a trim curve
leaves the outer circle nearly tangent to it, turning inward less than the circle's polyline
chords; ordered by those chords, the face walk misordered the node and the worm fell back to
the Boolean (8 of 143 random designs did)."""


def test_a_trim_curve_nearly_tangent_to_the_end_circle_is_sewn():
    worm = cad_worm.build_worm(resolve(params_from_mapping(TANGENT)))
    assert worm.construction == "assembled from its faces"
    assert sf.is_valid(worm.shape)


@pytest.mark.proof
def test_the_worm_sewn_past_a_nearly_tangent_trim_curve_is_the_boolean_cut():
    design = resolve(params_from_mapping(TANGENT))
    worm = cad_worm.build_worm(design)
    cut = boolean_worm(design).shape
    assert sf.volume(worm.shape) == pytest.approx(sf.volume(cut), rel=1e-6)


@pytest.mark.proof
def test_a_trim_curve_that_would_not_converge_gives_up_at_once_and_another_layout_sews():
    # the random run's case 511 took 14.7 GB in 900 s halving a trim curve's spacing; now the
    # faces give up at trim.MAX_POINTS, and the groove sampled with its columns elsewhere
    # (continued 1.7 deg) is sewn, audited
    case_511 = {"centre_distance": 131.862, "worm_starts": 1, "roller_count": 28,
                "roller_radius": 11.196, "throat_coefficient": 0.4748, "hand": "left",
                "layout": "split"}  # fmt: skip
    design = resolve(params_from_mapping(case_511))
    worm = cad_worm.build_worm(design)
    assert worm.construction.startswith(
        "assembled from its faces (groove continued 1.7 deg, 25 columns); the two sections fused"
    )
    assert "a trim curve of the worm does not converge to its faces within 4096 points" in (
        worm.construction
    )
    report = audit_worm(design, worm.shape, flank_points=50)
    assert report.passed, report.failures


@pytest.mark.proof
def test_no_way_left_is_an_internal_error(monkeypatch):
    design = family(15.4)

    def fail(*args):
        raise InternalError("forced for the test")

    monkeypatch.setattr(cad_worm, "section_solid", fail)
    monkeypatch.setattr(cad_worm, "SAMPLINGS", cad_worm.SAMPLINGS[:1])
    with pytest.raises(InternalError) as info:
        cad_worm.build_worm(design)
    assert "assembled from its faces: forced for the test" in str(info.value)
    assert "(groove continued 0.5 deg, 25 columns): the worm came out as 0 solids" in str(
        info.value
    )


@pytest.mark.proof
def test_every_length_of_the_family_is_sewn_from_its_faces_on_one_line():
    """15.0 to 16.0 mm in 0.1 mm steps: each sewn, valid, and the volumes linear in the
    length (the groove's section is the same at every z of the worm's middle)."""
    lengths = [round(15.0 + 0.1 * k, 1) for k in range(11)]
    volumes = []
    for length in lengths:
        worm = cad_worm.build_worm(family(length))
        assert worm.construction == "assembled from its faces"
        assert sf.is_valid(worm.shape)
        volumes.append(sf.volume(worm.shape))
    fit = np.polyfit(lengths, volumes, 1)
    assert np.abs(np.polyval(fit, lengths) - volumes).max() < 1e-6 * max(volumes)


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
    assert worm.construction.startswith("assembled from its faces; the two sections fused")
    assert audit_worm(design, worm.shape).passed


GRAZING_GROOVES = (714, 388)
"""Cases of the 1,000-design run whose default worm ended where the neighbouring grooves
graze: their trim curves crossed on an end plane and the Boolean fallback gave 2 solids (714)
or a wrong worm (388, a flank 226 um off). The cut-through rule now ends them inside."""


@pytest.mark.proof  # 10 s each
@pytest.mark.parametrize("case", GRAZING_GROOVES)
def test_a_worm_whose_neighbouring_grooves_graze_near_its_ends_is_sewn(case):
    design = resolve(params_from_mapping(run_case(case)))
    worm = cad_worm.build_worm(design)
    assert worm.construction == "assembled from its faces"
    report = audit_worm(design, worm.shape, flank_points=100, step=True)
    assert report.passed, report.failures


@pytest.mark.proof  # 40 s
def test_a_worm_end_where_one_band_layout_rings_is_sewn_in_the_next():
    """Case 558 of the 1,000-design run: with the default sampling, the rounded kink's face
    rings 0.44 um below the floor between the two columns around the end plane, and its trim
    curve there hooks across the chord piece's (docs/model.md section 15); with the groove
    continued 1.7 deg the columns lie elsewhere and the faces sew. A third layout (2.9 deg)
    gives the same worm."""
    design = resolve(params_from_mapping(run_case(558)))
    ((z_range, offsets),) = design.sections()
    with pytest.raises(InternalError, match="two trim curves cross near"):
        cad_worm._sewn_section(design, z_range, offsets, cad_worm.SAMPLINGS[0])
    worm = cad_worm.build_worm(design)
    assert worm.construction.startswith(
        "assembled from its faces (groove continued 1.7 deg, 25 columns), after assembled "
        "from its faces: on the blank's plane at z = 44.281 mm"
    )
    report = audit_worm(design, worm.shape, flank_points=100, step=True, stl_tolerance=0.01)
    assert report.passed, report.failures
    other, _ = cad_worm._sewn_section(design, z_range, offsets, cad_worm.SAMPLINGS[2])
    assert sf.is_valid(other)
    assert sf.volume(other) == pytest.approx(sf.volume(worm.shape), rel=1e-6)
