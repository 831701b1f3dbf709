"""Bore features: DIN 6885-1 keyways, double-D flat, set screw hole -- sizes, refusals, B-rep."""

from __future__ import annotations

import math

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR, worm_of

from rollerworm.geometry import mounting
from rollerworm.geometry.errors import DesignError
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.geometry.summary import describe

PAPER = SAMPLES_DIR / "paper-a75-z20.toml"
BORE = ("worm_bore_diameter=8",)


# DIN 6885-1 (1968), table 1, typed from the standard: d over..up to -> b, h, t1, t2 (mm)
@pytest.mark.parametrize(
    "d, row",
    [
        (6.01, (2, 2, 1.2, 1.0)),
        (8.0, (2, 2, 1.2, 1.0)),
        (8.01, (3, 3, 1.8, 1.4)),
        (10.0, (3, 3, 1.8, 1.4)),
        (12.0, (4, 4, 2.5, 1.8)),
        (17.0, (5, 5, 3.0, 2.3)),
        (22.0, (6, 6, 3.5, 2.8)),
        (22.5, (8, 7, 4.0, 3.3)),
        (30.0, (8, 7, 4.0, 3.3)),
        (30.01, (10, 8, 5.0, 3.3)),
        (44.0, (12, 8, 5.0, 3.3)),
        (58.0, (16, 10, 6.0, 4.3)),
        (95.0, (25, 14, 9.0, 5.4)),
        (95.5, (28, 16, 10.0, 6.4)),
        (230.0, (50, 28, 17.0, 11.4)),
    ],
)
def test_din6885_rows_at_their_range_boundaries(d, row):
    # "over d_lo up to d_hi": the upper bound belongs to the row, the lower one does not
    got = mounting.din6885_row(d)
    assert (got.b, got.h, got.t1, got.t2) == row
    assert got.d_over < d <= got.d_upto


@pytest.mark.parametrize("d", [6.0, 5.0, 230.01, 300.0])
def test_din6885_has_no_row_outside_6_to_230_mm(d):
    assert mounting.din6885_row(d) is None


@pytest.mark.parametrize(
    "bore, size, drill",
    [
        (8.0, 4.0, 3.3),
        (7.9, 3.0, 2.5),
        (6.0, 3.0, 2.5),
        (10.0, 5.0, 4.2),
        (12.0, 6.0, 5.0),
        (16.0, 8.0, 6.8),
        (3.2, 1.6, 1.25),
        (48.0, 24.0, 21.0),
        (200.0, 24.0, 21.0),
    ],
)
def test_set_screw_is_the_largest_iso_size_up_to_half_the_bore(bore, size, drill):
    # tap drills of ISO 2306 for the coarse threads of ISO 261
    assert mounting.setscrew_size(bore)[::2] == (size, drill)


def test_no_set_screw_below_a_3_2_mm_bore():
    assert mounting.setscrew_size(3.1) is None


def _keyway_area(r, b, t):
    """Cross-section removed by a hub keyway b x t beyond a bore of radius r, mm^2: the
    rectangle b x (t + r - c) outside the chord at c = sqrt(r^2 - b^2/4), minus the bore's
    circular segment beyond that chord."""
    c = math.sqrt(r * r - b * b / 4)
    return b * (t + r - c) - _segment(r, c)


def _segment(r, c):
    """Area of the segment of a circle of radius r beyond a chord at distance c, mm^2."""
    return r * r * math.acos(c / r) - c * math.sqrt(r * r - c * c)


def _design(*overrides, path=PAPER):
    return resolve(load_params(path, list(overrides)))


def _worm_volume(*overrides, sample="paper-a75-z20"):
    from rollerworm.cad import surfaces as sf

    return sf.volume(worm_of(sample, tuple(overrides)))


@pytest.mark.proof  # 9 s each: the default set keeps under 5 min
@pytest.mark.parametrize("sample", ["paper-a75-z20", "split"])
def test_worm_keyway_removes_the_analytic_prism(sample):
    design = _design(*BORE, path=SAMPLES_DIR / f"{sample}.toml")
    plain = _worm_volume(*BORE, sample=sample)
    keyed = _worm_volume(*BORE, "worm_bore_feature=keyway", sample=sample)
    # 8 mm bore: DIN 6885-1 row 6..8, b = 2, hub keyway depth t2 = 1.0 mm, through the worm
    expected = _keyway_area(4.0, 2.0, 1.0) * design.worm_length
    assert plain - keyed == pytest.approx(expected, rel=1e-6)


@pytest.mark.proof  # 9-15 s: the default set keeps under 5 min
def test_double_d_flats_add_the_two_segments():
    design = _design(*BORE)
    plain = _worm_volume(*BORE)
    flat = _worm_volume(*BORE, "worm_bore_feature=flat")
    # flat depth 0.1 x 8 = 0.8 mm: flats at 3.2 mm from the axis on both sides
    assert flat - plain == pytest.approx(2 * _segment(4.0, 3.2) * design.worm_length, rel=1e-6)


@pytest.mark.proof  # 5-18 s: the default set keeps under 5 min
def test_set_screw_hole_is_drilled_from_the_bore_to_the_groove_bottom():
    design = _design(*BORE)
    plain = _worm_volume(*BORE)
    drilled = _worm_volume(*BORE, "worm_bore_feature=setscrew")
    # M4 tap drill 3.3 mm, radial on +y at z = 0, from the 4 mm bore to the groove bottom,
    # the cylinder rho = u_min - 0.04 R swept by the roller end: the hole's volume between two
    # coaxial cylinders, integrated across the hole's width
    rho, r, bottom = 3.3 / 2, 4.0, design.u_min - 0.04 * design.R
    x = np.linspace(-rho, rho, 200_001)
    chord = 2 * np.sqrt(np.maximum(rho * rho - x * x, 0.0))
    expected = np.trapezoid(chord * (np.sqrt(bottom**2 - x * x) - np.sqrt(r * r - x * x)), x)
    assert plain - drilled == pytest.approx(expected, rel=1e-5)


@pytest.mark.proof  # a whole worm audit with STEP and STL copies (~8 s)
def test_set_screw_worm_passes_the_worm_audit():
    # the hole must break no flank: the analytic flank points stay on the faces, and the
    # STEP and STL copies hold one closed solid
    from rollerworm.cad.audit import audit_worm

    overrides = (*BORE, "worm_bore_feature=setscrew")
    result = audit_worm(
        _design(*overrides),
        worm_of("paper-a75-z20", overrides),
        flank_points=150,
        seed=3,
        step=True,
        stl_tolerance=0.01,
    )
    assert result.passed, result.failures
    assert result.valid and result.solids == 1 and result.stl_open_edges == 0


def test_wheel_hub_keyway_removes_the_analytic_prism():
    from rollerworm.cad import surfaces as sf
    from rollerworm.cad.wheel import build_wheel

    plain = build_wheel(_design("wheel_bore_diameter=16"))
    keyed = build_wheel(_design("wheel_bore_diameter=16", "wheel_bore_feature=keyway"))
    # 16 mm bore: DIN 6885-1 row 12..17, b = 5, t2 = 2.3 mm, through disk and hub (2 x 1.5 R)
    expected = _keyway_area(8.0, 5.0, 2.3) * 2 * 1.5 * 7.0
    assert sf.volume(plain.disk) - sf.volume(keyed.disk) == pytest.approx(expected, rel=1e-6)
    assert [sf.volume(s) for s in keyed.rollers[:2]] == pytest.approx(
        [sf.volume(s) for s in plain.rollers[:2]], rel=1e-12
    )


@pytest.mark.parametrize(
    "overrides, name, words",
    [
        (["worm_bore_feature=keyway"], "worm_bore_feature", "needs a bore"),
        (
            ["wheel_bore_diameter=0", "wheel_bore_feature=keyway"],
            "wheel_bore_feature",
            "needs a bore",
        ),
        (
            [*BORE, "worm_bore_feature=keyway", "worm_keyway_depth=3"],
            "worm_keyway_depth",
            "thin a wall",
        ),
        (
            ["worm_bore_diameter=12.5", "worm_bore_feature=keyway"],
            "worm_bore_diameter",
            "thin a wall",
        ),
        (["wheel_bore_feature=keyway"], "wheel_bore_diameter", "hub radius"),
        (
            [*BORE, "worm_bore_feature=keyway", "worm_keyway_width=8"],
            "worm_keyway_width",
            "not narrower than the bore",
        ),
        (
            ["wheel_bore_diameter=5", "wheel_bore_feature=keyway"],
            "wheel_bore_diameter",
            "DIN 6885-1",
        ),
        ([*BORE, "worm_bore_feature=flat", "worm_flat_depth=2.5"], "worm_flat_depth", "too deep"),
        (
            [*BORE, "worm_bore_feature=flat", "worm_keyway_width=3"],
            "worm_keyway_width",
            "is set but",
        ),
        (
            [*BORE, "worm_bore_feature=setscrew", "worm_setscrew_size=3.5"],
            "worm_setscrew_size",
            "ISO 261",
        ),
        (["worm_bore_diameter=12", "worm_bore_feature=setscrew"], "worm_bore_diameter", "thread"),
        (
            [*BORE, "worm_bore_feature=setscrew", "worm_setscrew_size=5"],
            "worm_setscrew_size",
            "thread",
        ),
        (["worm_bore_diameter=3", "worm_bore_feature=setscrew"], "worm_bore_diameter", "too small"),
    ],
)
def test_bore_features_that_leave_too_little_are_refused_naming_the_key(overrides, name, words):
    with pytest.raises(DesignError) as err:
        _design(*overrides)
    assert err.value.parameter == name
    message = str(err.value)
    assert message.startswith(name) and words in message and "\n" not in message


def test_set_screw_wider_than_the_groove_is_refused():
    # z1-2: R = 4.5 mm; a 12 mm bore takes M6, whose 5 mm tap drill would cut the flanks
    with pytest.raises(DesignError) as err:
        _design(
            "worm_bore_diameter=12", "worm_bore_feature=setscrew", path=SAMPLES_DIR / "z1-2.toml"
        )
    assert err.value.parameter == "worm_bore_diameter" and "break a flank" in str(err.value)


def test_keyway_outside_the_table_is_accepted_with_both_sizes_given():
    design = _design(
        "wheel_bore_diameter=5",
        "wheel_bore_feature=keyway",
        "wheel_keyway_width=1.5",
        "wheel_keyway_depth=0.8",
    )
    f = mounting.wheel_feature(design)
    assert (f.width, f.depth, f.row, f.rule) == (1.5, 0.8, None, "override")


def test_describe_holds_the_resolved_features(sample_design):
    assert describe(sample_design)["worm_bore_feature"] == {"kind": "none"}
    assert describe(sample_design)["wheel_bore_feature"] == {"kind": "none"}
    info = describe(
        _design(
            *BORE, "worm_bore_feature=keyway", "wheel_bore_diameter=16", "wheel_bore_feature=keyway"
        )
    )
    worm, wheel = info["worm_bore_feature"], info["wheel_bore_feature"]
    assert (worm["kind"], worm["width_mm"], worm["depth_mm"], worm["bottom_radius_mm"]) == (
        "keyway",
        2.0,
        1.0,
        5.0,
    )
    assert worm["key_mm"] == [2.0, 2.0] and worm["shaft_keyseat_depth_t1_mm"] == 1.2
    assert worm["length_mm"] == pytest.approx(info["worm_length_mm"])
    assert (wheel["width_mm"], wheel["depth_mm"], wheel["din6885_row_mm"]) == (5.0, 2.3, [12, 17])
    assert wheel["length_mm"] == pytest.approx(2 * info["wheel_thickness_mm"])


def test_describe_holds_flat_and_set_screw():
    flat = describe(_design(*BORE, "worm_bore_feature=flat"))["worm_bore_feature"]
    assert (flat["flat_depth_mm"], flat["across_flats_mm"]) == pytest.approx((0.8, 6.4))
    screw = describe(_design(*BORE, "worm_bore_feature=setscrew"))["worm_bore_feature"]
    assert (screw["thread"], screw["tap_drill_diameter_mm"]) == ("M4", pytest.approx(3.3))
