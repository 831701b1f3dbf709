"""``rollerworm tolerance``: samples analysed by the exact tca on the Dask executor, checked
against the tca at the band's ends, across worker counts, and for bad input."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from rollerworm.cli import main
from rollerworm.contact.tca import tca
from rollerworm.pipelines.tolerance import run_tolerance
from rollerworm.tolerance.spec import spec_from_mapping

SAMPLE = "samples/paper-a75-z20.toml"
STEPS = 6


def test_one_uniform_error_stays_between_the_tca_at_its_band_ends(sample_params, sample_design):
    # the roller radius error: the backlash falls monotonically as the rollers grow (the
    # centre distance would not do: the nominal drive is the largest backlash of that family)
    spec = spec_from_mapping({"roller_radius": {"tolerance": 0.004, "distribution": "uniform"}})
    run = run_tolerance(sample_params, spec, 12, seed=3, steps=STEPS, workers=1)
    ends = [tca(sample_design, {"roller_radius": d}, steps=STEPS) for d in (-0.004, 0.004)]
    lo = min(e.backlash_max_arcsec for e in ends)
    hi = max(e.backlash_max_arcsec for e in ends)
    got = np.array([r.outputs["backlash_max_arcsec"] for r in run.results])
    assert np.all((lo - 1e-9 <= got) & (got <= hi + 1e-9))
    assert got.std() > 0.1 * (hi - lo)  # spread over the band, not one value
    # each sample is the tca of its own errors
    first = run.results[0]
    again = tca(sample_design, {"roller_radius": float(first.values[0])}, steps=STEPS)
    assert first.outputs["backlash_max_arcsec"] == again.backlash_max_arcsec
    assert run.document["samples"] == 12 and "contributions_note" not in run.document
    # one input: the linear fit explains the backlash nearly fully (it is nearly linear in dR)
    shares = run.document["contributions"]["backlash_max_arcsec"]
    assert shares["by_error"]["roller_radius"] == pytest.approx(shares["r2"])
    assert shares["r2"] > 0.95


@pytest.mark.proof  # 5-18 s: the default set keeps under 5 min
def test_a_split_worm_is_adjusted_within_its_range_and_the_rest_recorded():
    from rollerworm.geometry.params import load_params

    params = load_params("samples/split.toml", ["split_adjustment=0.004"])
    spec = spec_from_mapping({"roller_radius": {"tolerance": 0.005, "distribution": "uniform"}})
    run = run_tolerance(params, spec, 8, seed=5, steps=STEPS, workers=1)
    inside = [r for r in run.results if not r.beyond_adjustment]
    beyond = [r for r in run.results if r.beyond_adjustment]
    assert inside and beyond  # 5 um of radius needs about 7 um of shift
    for r in inside:  # moved until the tightest place has no play: nowhere binding
        assert r.split_shift_mm == r.needed_shift_mm
        assert abs(r.outputs["backlash_min_arcsec"]) < 0.01 and not r.jammed
    for r in beyond:  # stopped at the range's end: play at the tightest place, or overlap
        assert abs(r.split_shift_mm) == 0.004 < abs(r.needed_shift_mm)
        assert abs(r.outputs["backlash_min_arcsec"]) > 0.05
    doc = run.document["beyond_adjustment_fraction"]
    assert doc["value"] == len(beyond) / 8
    assert doc["interval_95"][0] < doc["value"] < doc["interval_95"][1]


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


@pytest.mark.proof
def test_the_samples_do_not_depend_on_the_number_of_workers(tmp_path):
    tol = tmp_path / "tol.toml"
    tol.write_text(
        "centre_distance = {tolerance = 0.01}\nroller_index = {tolerance = 10, per_roller = true}\n"
    )
    files = []
    for workers in (1, 2):
        out = tmp_path / f"w{workers}"
        argv = ["tolerance", SAMPLE, "--tolerances", str(tol), "--samples", "10", "--seed", "5"]
        argv += ["--steps", "4", "--workers", str(workers), "--out", str(out), "--quiet"]
        assert main(argv) == 0
        files.append(_rows(out / "samples.csv"))
    assert files[0] == files[1]
    header = files[0][0]
    assert header[:3] == ["sample", "centre_distance", "roller_index_01"]
    assert len(files[0]) == 11 and [r[0] for r in files[0][1:]] == [str(i) for i in range(10)]


@pytest.mark.parametrize(
    "tolerances, extra, message",
    [
        ("centre_distanse = {tolerance = 0.01}", [], "'centre_distanse' is not an assembly error"),
        ("centre_distance = {tolerance = -0.01}", [], "is out of range (0, 1]"),
        ("centre_distance = {tolerance = 0.01}", ["--samples", "0"], "--samples 0 is out of range"),
        ("centre_distance = {tolerance = 0.01}", ["--target", "play=10"],
         "--target 'play' is not a target quantity"),
        ("centre_distance = {tolerance = 0.01}", ["--target", "backlash_max=-1"],
         "--target backlash_max=-1 arcsec must be a positive number"),
        ("centre_distance = {tolerance = 0.01}", ["--scheduler", "not an address"],
         "--scheduler 'not an address' is not a scheduler address"),
    ],
)  # fmt: skip
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, capsys, tolerances, extra, message):
    tol = tmp_path / "tol.toml"
    tol.write_text(tolerances + "\n")
    out = tmp_path / "out"
    argv = ["tolerance", SAMPLE, "--tolerances", str(tol), "--samples", "4", "--out", str(out)]
    code = main(argv + extra)
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and message in err[0], err
    assert not out.exists()
