"""The print profile: ``print_clearance`` moves every worm flank into the worm."""

from __future__ import annotations

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR, worm_of

from rollerworm.cad import audit
from rollerworm.geometry.flank_samples import random_flank_points
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.geometry.summary import describe

CLEARANCE = 0.2


@pytest.fixture(scope="module")
def printed():
    design = resolve(
        load_params(SAMPLES_DIR / "paper-a75-z20.toml", [f"print_clearance={CLEARANCE}"])
    )
    return design, worm_of("paper-a75-z20", (f"print_clearance={CLEARANCE}",))


@pytest.mark.proof  # 17 s: with the proofs, to keep the default set under 5 min
def test_the_flanks_of_a_printed_worm_lie_the_clearance_inside_eq_22(printed):
    design, shape = printed
    nominal = resolve(load_params(SAMPLES_DIR / "paper-a75-z20.toml"))
    exact, _ = random_flank_points(nominal, 30, seed=3)
    # the analytic flank is now outside the worm by the clearance (measured along the normal)
    dist = audit.distances_to_faces(shape, exact)
    assert np.allclose(dist, CLEARANCE, atol=2e-3)
    # and the worm audit measures the flank as built: within 1 um of eq. (22) moved inwards
    result = audit.audit_worm(design, shape, flank_points=30, seed=4)
    assert result.passed, result.failures
    assert result.max_flank_deviation_mm <= 1e-3


def test_the_clearance_is_in_the_summary_and_zero_by_default(printed):
    design, _ = printed
    assert describe(design)["print_clearance_mm"] == CLEARANCE
    assert (
        describe(resolve(load_params(SAMPLES_DIR / "paper-a75-z20.toml")))["print_clearance_mm"]
        == 0.0
    )


def test_split_sections_add_the_clearance_to_the_relief():
    design = resolve(load_params(SAMPLES_DIR / "split.toml", ["print_clearance=0.15"]))
    relief = design.params.flank_relief
    (_, section_a), (_, section_b) = design.sections()
    assert section_a == pytest.approx({"A": 0.15, "B": relief + 0.15})
    assert section_b == pytest.approx({"A": relief + 0.15, "B": 0.15})
    plain = resolve(load_params(SAMPLES_DIR / "split.toml"))
    assert [off for _, off in plain.sections()] == [{"B": relief}, {"A": relief}]


def test_check_of_a_printed_worm_reports_the_play_its_clearance_opens(printed):
    from rollerworm.checker.cycle import ARCSEC, check, default_max_backlash_arcsec
    from rollerworm.geometry.meshing import working_zone

    design, shape = printed
    result = check(design, shape, steps=12, tolerance=0.01)
    # the moment arms a |sin theta| of the working zone, derived here
    zone = working_zone(design, n_phi2=181, n_u=31)
    uu, pp = np.meshgrid(zone.u, zone.phi2)
    arms = np.concatenate(
        [
            design.a * np.abs(np.sin(design.envelope.theta(uu, pp, f)))[zone.active[f]]
            for f in ("A", "B")
        ]
    )
    lo, hi = 2 * CLEARANCE / arms.max() / ARCSEC, 2 * CLEARANCE / arms.min() / ARCSEC
    assert result.clearance_play_arcsec == pytest.approx((lo, hi), rel=1e-9)
    # the play the check measures lies in that range (widened by the tessellation's 2 tol)
    assert 0.9 * lo <= result.backlash_arcsec <= hi + 2 * 0.01 / arms.min() / ARCSEC
    assert not result.interference and result.passed
    assert result.max_backlash_arcsec == pytest.approx(
        2 * (0.01 + CLEARANCE) / arms.min() / ARCSEC, rel=1e-9
    )
    # against the machined worm's limit the same worm has too much play
    nominal = resolve(load_params(SAMPLES_DIR / "paper-a75-z20.toml"))
    strict = check(
        design,
        shape,
        steps=12,
        tolerance=0.01,
        max_backlash_arcsec=default_max_backlash_arcsec(nominal, 0.01),
    )
    assert strict.backlash_exceeded and not strict.passed
