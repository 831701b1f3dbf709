"""The measured worm (``rollerworm probe-plan``, ``rollerworm inspect``): round trips under a
known rigid motion, a cutter too large against the tca's undersize rollers (an offset envelope
is the envelope of the offset roller), one flank's offset, a start's lead error, bad files."""

from __future__ import annotations

import csv
import json
import math
import sys

import numpy as np
import pytest
from conftest import SAMPLE, SAMPLES

import rollerworm
from rollerworm.cli import main
from rollerworm.contact.rollers import Rollers
from rollerworm.contact.tca import tca
from rollerworm.geometry.flank_maps import FlankMap, WormDeviation, term_count
from rollerworm.inspection.defaults import Register
from rollerworm.inspection.flanks import nominal_flanks
from rollerworm.inspection.inspect import Status, inspect, measured_points
from rollerworm.inspection.measured import MEASURED_COLUMNS
from rollerworm.inspection.plan import probe_plan
from rollerworm.inspection.registration import RigidMotion, rotation
from rollerworm.inspection.simulate import WormErrors, simulated_measurement

STEPS = 60
PLACEMENT = RigidMotion(rotation(np.array([0.002, -0.003, 0.01])), np.array([0.1, -0.2, 0.3]))
"""A part placed 0.37 mm and 0.6 deg away from the design frame."""


@pytest.fixture(scope="module")
def design():
    return rollerworm.resolve(rollerworm.load_params(SAMPLE))


@pytest.fixture(scope="module")
def plan(design):
    return probe_plan(design)


def test_a_map_recovers_a_polynomial_of_its_degree_exactly():
    rng = np.random.default_rng(3)
    u, q = rng.uniform(9, 15, 200), rng.uniform(-8, 8, 200)
    truth = 1e-3 * (0.5 + 0.2 * u - 0.01 * u * u + 0.03 * q * u - 0.002 * q * q)
    m = FlankMap.fit(u, q, truth, degree=2)
    assert np.abs(m.value(u, q) - truth).max() < 1e-12
    assert term_count(2) == len(m.coefficients) == 6
    # one degree less cannot: the test can fail
    assert np.abs(FlankMap.fit(u, q, truth, degree=1).value(u, q) - truth).max() > 1e-5


def test_the_start_a_roller_stands_in_is_the_groove_its_contact_point_lies_in():
    """Rollers.start against geometry: roller j's contact point at worm angle phi1 lies on the
    physical flank of its start (start k = start 0 turned by 2 pi k / Z1)."""
    d = rollerworm.resolve(rollerworm.load_params(SAMPLES / "z1-2.toml"))
    env = d.envelope
    phi1 = np.array([0.0, 0.4, 1.3])
    rollers = Rollers.of(d, phi1)
    for k in range(len(rollers.j)):
        psi = rollers.psi[k]
        point = env.contact_point(12.0, phi1[rollers.step[k]], psi)  # physical, S1
        s = rollers.start[k]
        turn = 2 * math.pi * s / d.z1
        own = env.contact_point(12.0, rollers.p[k], psi)  # start 0 at generating angle p
        c, sn = math.cos(turn), math.sin(turn)
        on_start = np.array([c * own[0] - sn * own[1], sn * own[0] + c * own[1], own[2]])
        assert np.linalg.norm(point - on_start) < 1e-9
    assert set(rollers.start) == {0, 1}


def test_a_uniform_map_is_the_undersize_rollers_tca_exactly(design):
    """Material taken off both flanks evenly is the envelope of a larger roller, which meets a
    roller of R as the flank of R meets one of R - delta."""
    dev = WormDeviation({(0, f, 0): FlankMap((0, 1), (0, 1), 0, (-0.005,)) for f in "AB"}, 1)
    measured = tca(design, steps=STEPS, worm_deviation=dev)
    undersize = tca(design, {"roller_radius": -0.005}, steps=STEPS)
    assert np.abs(measured.backlash_arcsec - undersize.backlash_arcsec).max() < 1e-6
    assert measured.backlash_min_arcsec == pytest.approx(27.502, abs=1e-3)


def test_the_plans_own_points_moved_rigidly_inspect_to_zero_and_give_the_motion_back(design, plan):
    assert len(plan) == 120 and plan.edge_mm.min() >= plan.margin_mm - 1e-9
    m = simulated_measurement(design, plan, placement=PLACEMENT)
    r = inspect(design, m, steps=STEPS)
    assert np.abs(r.deviation_mm).max() < 1e-6
    found = r.motion.inverse()
    assert np.abs(found.translation - PLACEMENT.translation).max() < 1e-9
    assert np.abs(found.rotation - PLACEMENT.rotation).max() < 1e-9
    assert r.verdict == "pass" and abs(r.predicted.backlash_max_arcsec) < 1e-6
    # without registration the same points are off by the motion: the test can fail
    off = inspect(design, m, register=Register.NONE, steps=2, far_mm=5.0)
    assert np.abs(off.deviation_mm).max() > 0.05


def test_one_flank_offset_shows_on_that_flank_alone_and_moves_its_te(design, plan):
    m = simulated_measurement(design, plan, WormErrors(flank_offsets={(0, "A", 0): 0.003}))
    r = inspect(design, m, register="axis", steps=STEPS)
    means = {f.key[1]: f.mean_um for f in r.flanks}
    assert means["A"] == pytest.approx(3.0, abs=0.05)
    assert means["B"] == pytest.approx(0.0, abs=0.05)
    # flank A stands proud by 3 um: its rollers meet it as rollers 3 um oversize meet eq. (22)
    oversize = tca(design, {"roller_radius": 0.003}, steps=STEPS)
    assert np.abs(r.predicted.te_arcsec["A"] - oversize.te_arcsec["A"]).max() < 0.05
    assert np.abs(r.predicted.te_arcsec["B"]).max() < 0.05
    assert r.verdict == "interference"
    # full registration takes the thread's place out: half the offset on each flank
    full = inspect(design, m, steps=2)
    assert [round(f.mean_um, 2) for f in full.flanks] == [1.5, 1.5]
    assert full.starts[0].cutter_radius_error_um == pytest.approx(-1.5, abs=0.01)


def test_a_lead_error_on_one_start_of_a_two_start_worm_shows_on_that_start():
    d = rollerworm.resolve(rollerworm.load_params(SAMPLES / "z1-2.toml"))
    plan = probe_plan(d)
    m = simulated_measurement(d, plan, WormErrors(lead_errors={(0, 1): 0.010}), noise_mm=2e-4)
    r = inspect(d, m, steps=12)
    lead = {s.start: s.lead_error_um_per_turn for s in r.starts}
    assert lead[1] == pytest.approx(10.0, abs=0.5)
    assert abs(lead[0]) < 0.5
    assert all(abs(s.cutter_radius_error_um) < 0.1 for s in r.starts)
    # the starts differ: the predicted drive covers a whole worm turn (2 pitches)
    assert len(r.predicted.phi1) == 2 * 12


def test_an_unlabelled_cloud_is_assigned_to_its_flanks_and_a_gross_outlier_is_listed(design, plan):
    m = simulated_measurement(design, plan, WormErrors(cutter_delta=0.002), noise_mm=2e-4)
    pts = m.points.copy()
    pts[7] += 0.05 * plan.directions[7]  # a chip on the flank: 50 um proud
    far = np.array([[0.0, 0.0, 0.0]])  # on the axis: on no flank
    r = inspect(design, measured_points(np.concatenate([pts, far])), steps=2)
    assert r.outliers == [8]
    assert r.status[-1] == Status.OFF_FLANK
    assert [round(f.mean_um, 1) for f in r.flanks] == [-2.0, -2.0]


def _write_measured(path, plan_csv, points, blank=()):
    rows = list(csv.reader(open(plan_csv)))
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(rows[0] + list(MEASURED_COLUMNS))
        for k, (r, p) in enumerate(zip(rows[1:], points, strict=True)):
            w.writerow(r + (["", "", ""] if k in blank else [f"{x:.6f}" for x in p]))


@pytest.mark.proof
def test_the_command_line_loop_plan_measure_inspect(tmp_path, design, plan, capsys):
    assert main(["probe-plan", str(SAMPLE), "--out", str(tmp_path / "plan"), "--quiet"]) == 0
    plan_csv = tmp_path / "plan" / "probe_plan.csv"
    m = simulated_measurement(design, plan, WormErrors(cutter_delta=0.005), probe_radius=1.0)
    _write_measured(tmp_path / "m.csv", plan_csv, m.points, blank={3})
    out = tmp_path / "insp"
    code = main(["inspect", str(SAMPLE), "--measured", str(tmp_path / "m.csv"), "--out",
                 str(out), "--probe-radius", "1", "--steps", "24"])  # fmt: skip
    text = capsys.readouterr().out
    assert code == 0 and "cutter radius error +5.00 um" in text
    for name in ("inspect.json", "deviations.csv", "deviation_map.png", "inspect.png"):
        assert (out / name).stat().st_size > 0
    rows = list(csv.DictReader(open(out / "deviations.csv")))
    assert len(rows) == len(plan) - 1
    assert all(abs(float(r["deviation_um"]) + 5.0) < 1e-3 for r in rows)
    # more play than allowed fails like check
    code = main(["inspect", str(SAMPLE), "--measured", str(tmp_path / "m.csv"), "--out",
                 str(tmp_path / "i2"), "--probe-radius", "1", "--steps", "6",
                 "--max-backlash-arcsec", "10", "--quiet"])  # fmt: skip
    assert code == 1


@pytest.mark.parametrize(
    "content, message",
    [
        ("a,b\n1,2\n", "has no x, y, z columns"),
        ("x,y,z\n1,2,oops\n", "row 1: z 'oops' is not a number"),
        ("id,x_measured_mm,y_measured_mm,z_measured_mm\nA0-001,1,2,3\n", "give the plan (--plan)"),
    ],
)
def test_bad_measured_files_give_one_line_naming_file_and_row(tmp_path, capsys, content, message):
    bad = tmp_path / "bad.csv"
    bad.write_text(content)
    out = tmp_path / "o"
    assert main(["inspect", str(SAMPLE), "--measured", str(bad), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0] and "bad.csv" in err[0]
    assert not out.exists()


def test_plan_ids_and_too_few_points_are_refused(tmp_path, design, plan, capsys):
    assert main(["probe-plan", str(SAMPLE), "--out", str(tmp_path / "p"), "--quiet"]) == 0
    plan_csv = tmp_path / "p" / "probe_plan.csv"
    ids = tmp_path / "ids.csv"
    ids.write_text("id,x_measured_mm,y_measured_mm,z_measured_mm\nZ9-999,1,2,3\n")
    assert main(["inspect", str(SAMPLE), "--measured", str(ids), "--plan", str(plan_csv),
                 "--out", str(tmp_path / "o")]) == 2  # fmt: skip
    assert "row 1: id 'Z9-999' matches no point" in capsys.readouterr().err
    m = simulated_measurement(design, plan)
    few = {k for k in range(len(plan)) if plan.key[k][1] == "A"} - {0, 1, 2}
    _write_measured(tmp_path / "few.csv", plan_csv, m.points, blank=few)
    assert main(["inspect", str(SAMPLE), "--measured", str(tmp_path / "few.csv"), "--out",
                 str(tmp_path / "o")]) == 2  # fmt: skip
    assert "flank A start 0 has 3 usable points, fewer than the 6" in capsys.readouterr().err
    far = m.points.copy()
    far[5] += 2.0 * plan.directions[5]
    _write_measured(tmp_path / "far.csv", plan_csv, far)
    assert main(["inspect", str(SAMPLE), "--measured", str(tmp_path / "far.csv"), "--out",
                 str(tmp_path / "o")]) == 2  # fmt: skip
    assert "row 6: point A0-006 lies" in capsys.readouterr().err


@pytest.mark.proof
def test_a_cutter_5um_too_large_with_noise_inspects_to_minus_5um_and_the_undersize_tca(design):
    """10,000 points of the exact flank of R + 5 um with 0.5 um of Gaussian noise, the part
    placed away from the design frame and registered: -5 um +- 0.3 on each flank, and the
    predicted backlash is ``tca --error roller_radius=-0.005``'s within 0.5 arcsec."""
    plan = probe_plan(design, points=5000)
    undersize = tca(design, {"roller_radius": -0.005}, steps=90)
    for seed in (1, 2):
        m = simulated_measurement(
            design, plan, WormErrors(cutter_delta=0.005), PLACEMENT, 5e-4, seed=seed
        )
        r = inspect(design, m, steps=90)
        for f in r.flanks:
            assert f.mean_um == pytest.approx(-5.0, abs=0.3)
        assert r.noise_um == pytest.approx(0.5, abs=0.05)
        diff = np.abs(r.predicted.backlash_arcsec - undersize.backlash_arcsec).max()
        assert diff < 0.5


@pytest.mark.proof
def test_a_printed_worm_stl_inspects_to_its_print_clearance(tmp_path):
    """The STL of a build with print_clearance = 0.1: its vertices on the flanks lie 0.1 mm
    inside eq. (22) (within the STL tolerance)."""
    out = tmp_path / "print"
    assert main(["build", str(SAMPLE), "--set", "print_clearance=0.1", "--out", str(out),
                 "--formats", "stl", "--quiet"]) == 0  # fmt: skip
    stl = out / "worm.stl"
    params = rollerworm.load_params(SAMPLE, ["print_clearance=0.1"])
    r = inspect(params, rollerworm.read_measured(stl), steps=12)
    assert all(f.points > 500 for f in r.flanks)
    for f in r.flanks:
        assert f.mean_um == pytest.approx(-100.0, abs=1.0)
    assert r.predicted.backlash_min_arcsec > 500  # 0.1 mm of play on each flank


def test_nominal_flanks_cover_every_start_and_section():
    d = rollerworm.resolve(rollerworm.load_params(SAMPLES / "split.toml"))
    keys = [f.key for f in nominal_flanks(d)]
    assert keys == [(0, "A", 0), (0, "B", 0), (1, "A", 0), (1, "B", 0)]
    relief = d.params.flank_relief
    radii = {f.key: f.envelope.R for f in nominal_flanks(d)}
    assert radii[(0, "B", 0)] == pytest.approx(d.R + relief)
    assert radii[(0, "A", 0)] == pytest.approx(d.R)


@pytest.mark.proof
def test_a_split_worm_measured_thin_needs_the_undersize_rollers_shift():
    """Both sections 3 um thin on every flank: the measured worm's zero-backlash shift is the
    design's with rollers 3 um undersize (the same geometry)."""
    d = rollerworm.resolve(rollerworm.load_params(SAMPLES / "split.toml"))
    thin = FlankMap((0, 1), (0, 1), 0, (-0.003,))
    dev = WormDeviation({(s, f, 0): thin for s in (0, 1) for f in "AB"}, 1)
    measured = tca(d, steps=24, worm_deviation=dev)
    undersize = tca(d, {"roller_radius": -0.003}, steps=24)
    assert measured.zero_backlash_shift_mm == pytest.approx(
        undersize.zero_backlash_shift_mm, abs=1e-7
    )
    assert measured.zero_backlash_shift_mm > 0.005  # section B moves in to take 3 um out


def test_a_flank_left_unmeasured_is_taken_as_designed_and_the_json_stays_strict(
    tmp_path, design, plan
):
    assert main(["probe-plan", str(SAMPLE), "--out", str(tmp_path / "p"), "--quiet"]) == 0
    m = simulated_measurement(design, plan, WormErrors(cutter_delta=0.003))
    flank_b = {k for k in range(len(plan)) if plan.key[k][1] == "B"}
    _write_measured(tmp_path / "m.csv", tmp_path / "p" / "probe_plan.csv", m.points, flank_b)
    out = tmp_path / "i"
    assert main(["inspect", str(SAMPLE), "--measured", str(tmp_path / "m.csv"), "--out",
                 str(out), "--steps", "6", "--register", "none", "--quiet"]) == 0  # fmt: skip

    def no_nan(token):
        raise AssertionError(f"{token} in inspect.json")

    doc = json.loads((out / "inspect.json").read_text(), parse_constant=no_nan)
    by_side = {f["side"]: f for f in doc["flanks"]}
    assert by_side["B"]["map"] is None and by_side["B"]["mean_um"] is None
    assert by_side["A"]["mean_um"] == pytest.approx(-3.0, abs=1e-3)  # 10 nm digits
    assert len(doc["not_measured_ids"]) == len(flank_b)


def test_designs_and_results_show_themselves_in_a_notebook(design, plan):
    """``_repr_html_``: a table with the figures and the verdict, every text escaped."""
    shown = design._repr_html_()
    assert shown.startswith("<table><caption>rollerworm design</caption>")
    assert "<td>75</td>" in shown and "1 / 20 (ratio 20)" in shown
    t = tca(design, {"roller_radius": -0.005}, steps=6)._repr_html_()
    assert "27.5" in t and "free" in t
    jam = tca(design, {"centre_distance": 0.02}, steps=6)._repr_html_()
    assert "jams (overlap)" in jam
    m = simulated_measurement(design, plan, WormErrors(cutter_delta=0.005))
    r = inspect(design, m, steps=6)._repr_html_()
    assert "cutter radius error +5.000 um" in r and "<td>pass</td>" in r


def test_show_says_how_to_install_the_viewer_and_sends_a_shape_to_it(monkeypatch):
    import types

    monkeypatch.setitem(sys.modules, "ocp_vscode", None)  # not installed
    with pytest.raises(rollerworm.DesignError, match="pip install ocp_vscode"):
        rollerworm.show(object())
    sent = []
    fake = types.ModuleType("ocp_vscode")
    fake.show = lambda obj: sent.append(obj) or "shown"
    monkeypatch.setitem(sys.modules, "ocp_vscode", fake)
    shape = object()
    assert rollerworm.show(shape) == "shown" and sent == [shape]
