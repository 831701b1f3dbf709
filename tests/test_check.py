"""``rollerworm check``: interference and backlash of worm meshes against the roller wheel.

Worms come from ONE fixture, :func:`worm_for`. Until the CAD worm exists it hobs them with the
benchmark baseline (``benchmarks/hobbing_baseline.py``, N positions, cached in the pytest
cache); to switch to the CAD worm make it return ``None`` (the checker then builds the worm
from the design with the CAD function) or the CAD solid.

Expected values are derived independently of the checker, from the analytic drive:
* a worm hobbed with radius ``R - e`` is the envelope of that roller; the nominal roller's
  envelope is its offset by ``e``, so the nominal roller penetrates by ``e`` (normal);
* a groove wider by ``e`` opens a play ``e / (a |sin theta|)`` per flank (moment arm of the
  contact normal about the wheel axis), bounded by the arms of the working zone;
* a phase error ``d`` moves a contact by ``a |sin theta| d`` along its normal;
* a centre distance error ``da`` moves a roller at ``phi2`` by ``da (1 - cos phi2, 0, sin phi2)``.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
from pathlib import Path

import numpy as np
import pytest

from rollerworm.cli import main
from rollerworm.export.check import ARCSEC, check
from rollerworm.geometry.design import resolve
from rollerworm.geometry.mesh import working_zone
from rollerworm.geometry.params import load_params

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "samples" / "paper-a75-z20.toml"
SPLIT = ROOT / "samples" / "split.toml"
HOB_N = int(os.environ.get("ROLLERWORM_TEST_HOB_N", "720"))  # scallop ~9 um at 720
# cutter polygon segments: circumscribed, widens the groove by R (1/cos(pi/n) - 1) = 3.7 um at 96
HOB_SEGMENTS = int(os.environ.get("ROLLERWORM_TEST_HOB_SEGMENTS", "96"))
TOL = 0.015  # mm, above the hobbed worm's deviation from eq. 22 at HOB_N, HOB_SEGMENTS
STEPS = 12


def _baseline():
    spec = importlib.util.spec_from_file_location("hobbing_baseline",
                                                  ROOT / "benchmarks" / "hobbing_baseline.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="session")
def worm_for(request, tmp_path_factory):
    """worm_for(config, *overrides) -> STL path of that design's worm (the single switch).

    Hobbed worms are kept in the pytest cache (``-p no:cacheprovider``: a session temp dir),
    keyed by the config, the overrides, HOB_N, HOB_SEGMENTS and the hobbing code.
    """
    cache_plugin = getattr(request.config, "cache", None)
    cache = (Path(cache_plugin.mkdir("hobbed-worms")) if cache_plugin is not None
             else tmp_path_factory.mktemp("hobbed-worms"))
    hob = _baseline()
    code = (ROOT / "benchmarks" / "hobbing_baseline.py").read_text()

    def make(config, *overrides):
        key = repr((Path(config).read_text(), overrides, HOB_N, HOB_SEGMENTS, code))
        key = hashlib.sha1(key.encode()).hexdigest()
        path = cache / f"{key[:16]}.stl"
        if not path.exists():
            design = resolve(load_params(config, overrides))
            hob.to_trimesh(hob.hobbed_worm(design, HOB_N, segments=HOB_SEGMENTS)).export(path)
        return path

    return make


def _design(config=SAMPLE, *overrides):
    return resolve(load_params(config, overrides))


def _arms(design):
    """a |sin theta| over the active working zone of both flanks, mm."""
    zone = working_zone(design, n_phi2=181, n_u=31)
    uu, pp = np.meshgrid(zone.u, zone.phi2)
    return np.concatenate([design.a * np.abs(np.sin(design.envelope.theta(uu, pp, f)))[zone.active[f]]
                           for f in ("A", "B")])


def test_sample_worm_passes_with_backlash_under_default_limit(worm_for):
    design = _design()
    result = check(design, worm_for(SAMPLE), steps=STEPS, tolerance=TOL)
    assert result.passed, result.failures()
    assert result.backlash_arcsec < result.max_backlash_arcsec
    # default limit is 2 tol / (a s_min), recomputed here from the zone's moment arms
    assert result.max_backlash_arcsec == pytest.approx(2 * TOL / _arms(design).min() / ARCSEC,
                                                       rel=0.02)
    assert result.penetration_mm <= TOL and result.volume_mm3 == 0.0
    # the paper's sample has 4-5 rollers in mesh, both flanks engaged at every step
    assert set(result.rollers_in_contact) <= {3, 4, 5, 6}
    assert np.all(result.flank_contacts > 0)


def test_narrow_groove_fails_as_interference_by_the_radius_difference(worm_for):
    result = check(_design(), worm_for(SAMPLE, "roller_radius=6.97"), steps=STEPS, tolerance=TOL)
    assert result.interference and not result.passed
    assert result.worst_penetration.part == "roller"
    assert result.penetration_mm == pytest.approx(0.03, abs=0.01)
    assert result.volume_mm3 > 0


def test_wide_groove_fails_as_backlash_within_moment_arm_bounds(worm_for):
    design = _design()
    result = check(design, worm_for(SAMPLE, "roller_radius=7.05"), steps=STEPS, tolerance=TOL)
    assert result.backlash_exceeded and not result.interference
    arms = _arms(design)
    lo, hi = 2 * 0.05 / arms.max() / ARCSEC, 2 * 0.05 / arms.min() / ARCSEC
    assert 0.8 * lo <= result.backlash_arcsec <= 1.1 * hi


def test_wrong_centre_distance_fails_as_interference(worm_for):
    worm = worm_for(SAMPLE)
    wrong = _design(SAMPLE, "centre_distance=75.05")
    result = check(wrong, worm, steps=STEPS, tolerance=TOL)
    assert result.interference and not result.passed
    # first-order normal displacement of the nominal contacts, max over the working zone
    design, da = _design(), 0.05
    zone = working_zone(design, n_phi2=181, n_u=31)
    uu, pp = np.meshgrid(zone.u, zone.phi2)
    shift = []
    for f in ("A", "B"):
        # roller normal at the contact, fixed frame (phi1 = 0: S1 = Sn)
        n = design.envelope.vector_to_worm(
            np.stack([np.cos(design.envelope.theta(uu, pp, f)),
                      np.sin(design.envelope.theta(uu, pp, f)), 0 * uu], -1), 0.0, pp)
        d = da * ((1 - np.cos(pp)) * n[..., 0] + np.sin(pp) * n[..., 2])
        shift.append(d[zone.active[f]])
    expected = np.concatenate(shift).max()
    assert result.penetration_mm == pytest.approx(expected, abs=TOL)


def test_wheel_phase_error_fails_as_interference_by_the_moment_arm(worm_for):
    design = _design()
    phase = 200.0
    result = check(design, worm_for(SAMPLE), steps=STEPS, tolerance=TOL, phase_error_arcsec=phase)
    assert result.interference and not result.passed
    arms = _arms(design)
    assert arms.min() * phase * ARCSEC - TOL <= result.penetration_mm <= arms.max() * phase * ARCSEC + TOL


def test_split_sections_touch_only_their_working_flank_with_zero_backlash(worm_for):
    design = _design(SPLIT)
    result = check(design, worm_for(SPLIT), steps=STEPS, tolerance=TOL)
    assert result.passed, result.failures()
    assert np.all(result.passive_contacts == 0)
    assert np.all(result.flank_contacts > 0)  # flank A on section A, flank B on section B
    assert abs(result.backlash_arcsec) <= result.max_backlash_arcsec


def test_cli_exit_codes_and_json(worm_for, capsys):
    import json

    ok = main(["check", str(SAMPLE), "--worm", str(worm_for(SAMPLE)), "--steps", "3",
               "--tolerance", str(TOL), "--json", "--quiet"])
    data = json.loads(capsys.readouterr().out)
    assert ok == 0 and data["passed"] and len(data["steps"]) == 3
    bad = main(["check", str(SAMPLE), "--worm", str(worm_for(SAMPLE)), "--steps", "3",
                "--tolerance", str(TOL), "--phase-error-arcsec", "200", "--quiet"])
    err = capsys.readouterr().err
    assert bad == 1 and "penetration" in err and "roller" in err and "step" in err
    assert main(["check", str(SAMPLE), "--worm", "missing.stl"]) == 2
