"""``rollerworm check``: interference and backlash of worm meshes against the roller wheel.

Worms are the product's own CAD worms, written to STEP and read back by the checker (the path a
machined worm's model takes), from ONE fixture, :func:`worm_for`; the API tests share each
file's mesh (:func:`mesh_for`).

Expected values are derived independently of the checker, from the analytic drive:
* a worm built for radius ``R - e`` is the envelope of that roller; the nominal roller's
  envelope is its offset by ``e``, so the nominal roller penetrates by ``e`` (normal);
* a groove wider by ``e`` opens a play ``e / (a |sin theta|)`` per flank (moment arm of the
  contact normal about the wheel axis), bounded by the arms of the working zone;
* a phase error ``d`` moves a contact by ``a |sin theta| d`` along its normal;
* a centre distance error ``da`` moves a roller at ``phi2`` by ``da (1 - cos phi2, 0, sin phi2)``.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR, worm_of

from rollerworm.checker.cycle import ARCSEC, DEFAULT_TOLERANCE, check
from rollerworm.cli import main
from rollerworm.geometry.meshing import working_zone
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

SAMPLE = SAMPLES_DIR / "paper-a75-z20.toml"
SPLIT = SAMPLES_DIR / "split.toml"
TOL = DEFAULT_TOLERANCE
STEPS = 12


@pytest.fixture(scope="session")
def worm_for(tmp_path_factory):
    """worm_for(config, *overrides) -> STEP path of that design's CAD worm, built once a session.

    The solids come from :func:`cad_samples.worm_of`, shared with the CAD tests.
    """
    from rollerworm.export.step import write_step_shape

    folder = tmp_path_factory.mktemp("cad-worms")
    made: dict = {}

    def make(config: Path, *overrides: str) -> Path:
        key = (Path(config).stem, overrides)
        if key not in made:
            made[key] = folder / f"worm{len(made)}.step"
            write_step_shape(made[key], worm_of(*key), "worm")
        return made[key]

    return make


@pytest.fixture(scope="session")
def mesh_for(worm_for):
    """mesh_for(config, *overrides) -> the checker's mesh of :func:`worm_for`'s STEP file at
    ``TOL``, read once a session (each read triangulates the file again, ~2 s); the CLI tests
    pass the file itself."""
    from rollerworm.checker.worm_mesh import load_worm

    @functools.cache
    def read(config: Path, *overrides: str):
        return load_worm(worm_for(config, *overrides), TOL)

    return read


def _design(config=SAMPLE, *overrides):
    return resolve(load_params(config, overrides))


def _arms(design):
    """a |sin theta| over the active working zone of both flanks, mm."""
    zone = working_zone(design, n_phi2=181, n_u=31)
    uu, pp = np.meshgrid(zone.u, zone.phi2)
    return np.concatenate(
        [
            design.a * np.abs(np.sin(design.envelope.theta(uu, pp, f)))[zone.active[f]]
            for f in ("A", "B")
        ]
    )


def test_sample_worm_passes_with_backlash_under_default_limit(mesh_for):
    design = _design()
    result = check(design, mesh_for(SAMPLE), steps=STEPS, tolerance=TOL)
    assert result.passed, result.failures()
    assert result.backlash_arcsec < result.max_backlash_arcsec
    # default limit is 2 tol / (a s_min), recomputed here from the zone's moment arms
    assert result.max_backlash_arcsec == pytest.approx(
        2 * TOL / _arms(design).min() / ARCSEC, rel=0.02
    )
    assert result.penetration_mm <= TOL and result.volume_mm3 == 0.0
    # the paper's sample has 4-5 rollers in mesh, both flanks engaged at every step
    assert set(result.rollers_in_contact) <= {3, 4, 5, 6}
    assert np.all(result.flank_contacts > 0)


@pytest.mark.proof  # 9-15 s: the default set keeps under 5 min
def test_narrow_groove_fails_as_interference_by_the_radius_difference(mesh_for):
    result = check(_design(), mesh_for(SAMPLE, "roller_radius=6.97"), steps=STEPS, tolerance=TOL)
    assert result.interference and not result.passed
    assert result.worst_penetration.part == "roller"
    assert result.penetration_mm == pytest.approx(0.03, abs=0.003)
    assert result.volume_mm3 > 0


@pytest.mark.proof  # 10 s: the default set keeps under 5 min
def test_wide_groove_fails_as_backlash_within_moment_arm_bounds(mesh_for):
    design = _design()
    result = check(design, mesh_for(SAMPLE, "roller_radius=7.05"), steps=STEPS, tolerance=TOL)
    assert result.backlash_exceeded and not result.interference
    arms = _arms(design)
    lo, hi = 2 * 0.05 / arms.max() / ARCSEC, 2 * 0.05 / arms.min() / ARCSEC
    assert 0.8 * lo <= result.backlash_arcsec <= 1.1 * hi


def test_wrong_centre_distance_fails_as_interference(mesh_for):
    worm = mesh_for(SAMPLE)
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
            np.stack(
                [
                    np.cos(design.envelope.theta(uu, pp, f)),
                    np.sin(design.envelope.theta(uu, pp, f)),
                    0 * uu,
                ],
                -1,
            ),
            0.0,
            pp,
        )
        d = da * ((1 - np.cos(pp)) * n[..., 0] + np.sin(pp) * n[..., 2])
        shift.append(d[zone.active[f]])
    expected = np.concatenate(shift).max()
    assert result.penetration_mm == pytest.approx(expected, abs=TOL)


def test_wheel_phase_error_fails_as_interference_by_the_moment_arm(mesh_for):
    design = _design()
    phase = 200.0
    result = check(design, mesh_for(SAMPLE), steps=STEPS, tolerance=TOL, phase_error_arcsec=phase)
    assert result.interference and not result.passed
    arms = _arms(design)
    assert (
        arms.min() * phase * ARCSEC - TOL
        <= result.penetration_mm
        <= arms.max() * phase * ARCSEC + TOL
    )


def test_the_same_index_on_every_roller_is_a_wheel_phase_error(mesh_for):
    # per-roller index errors, all 60 arcsec: every roller ahead by the same turn, which is
    # what the wheel phase error does (a second route through the check's placement)
    design = _design()
    worm = mesh_for(SAMPLE)
    indexed = check(design, worm, steps=STEPS, tolerance=TOL,
                    errors={"roller_index": [60.0] * design.z2})  # fmt: skip
    phased = check(design, worm, steps=STEPS, tolerance=TOL, phase_error_arcsec=60.0)
    assert indexed.interference and phased.interference
    # an index error covers a whole wheel turn; with every roller alike each pitch repeats
    z2 = indexed.pitches
    assert z2 == design.z2 and phased.pitches == 1
    assert np.allclose(
        indexed.step_backlash_arcsec, np.tile(phased.step_backlash_arcsec, z2), atol=1e-6
    )
    for kind in phased.step_penetration_mm:
        assert np.allclose(
            indexed.step_penetration_mm[kind], np.tile(phased.step_penetration_mm[kind], z2),
            atol=1e-9,
        )  # fmt: skip
        assert np.allclose(
            indexed.step_volume_mm3[kind], np.tile(phased.step_volume_mm3[kind], z2),
            rtol=1e-6, atol=1e-9,
        )  # fmt: skip


def test_one_undersize_roller_opens_play_where_the_tca_says_and_an_oversize_one_jams(mesh_for):
    # roller_05 20 um undersize on a 30 mm worm, where at some worm angles one roller alone
    # holds a flank: over a whole wheel turn the check's free turns leave the wheel at least
    # the tca's exact room and at most the mesh tolerance over the arm more (as for the scalar
    # errors, test_tca.py), so play opens only where roller_05 is in mesh
    from rollerworm.checker.cycle import _arm_range
    from rollerworm.contact.tca import tca

    design, worm = _design(SAMPLE, "worm_length=30"), mesh_for(SAMPLE, "worm_length=30")
    radii = [0.0] * design.z2
    radii[4] = -0.020
    result = check(design, worm, steps=STEPS, tolerance=TOL, errors={"roller_radius": radii})
    exact = tca(design, {"roller_radius": radii}, steps=STEPS)
    assert result.pitches == design.z2 and len(result.phi1) == STEPS * design.z2
    assert np.array_equal(result.phi1, exact.phi1)
    bound = TOL / (design.a * _arm_range(design)[0]) / ARCSEC
    up = result.upper_arcsec - exact.te_arcsec["A"]
    lo = exact.te_arcsec["B"] - result.lower_arcsec
    assert np.all(up >= -0.01) and np.all(up <= bound), up
    assert np.all(lo >= -0.01) and np.all(lo <= bound), lo
    play = exact.backlash_arcsec > 1.0
    assert 0 < play.sum() < len(play)
    assert result.passed == (exact.backlash_max_arcsec <= result.max_backlash_arcsec)
    # the same roller 20 um oversize: the check finds it, and only it, inside the worm
    radii[4] = +0.020
    jam = check(design, worm, steps=STEPS, tolerance=TOL, errors={"roller_radius": radii})
    assert jam.interference and jam.worst_penetration.roller == 5
    assert 0.020 - 2 * TOL < jam.penetration_mm < 0.020 + TOL
    assert jam.worst_volume.roller == 5


def test_equal_radii_in_list_form_are_the_scalar_radius_check(mesh_for):
    design, worm = _design(), mesh_for(SAMPLE)
    listed = check(design, worm, steps=STEPS, tolerance=TOL,
                   errors={"roller_radius": [-0.004] * design.z2})  # fmt: skip
    scalar = check(design, worm, steps=STEPS, tolerance=TOL, errors={"roller_radius": -0.004})
    assert listed.pitches == scalar.pitches == 1
    assert np.array_equal(listed.step_backlash_arcsec, scalar.step_backlash_arcsec)
    assert np.array_equal(listed.upper_arcsec, scalar.upper_arcsec)


@pytest.mark.proof  # 9-15 s: the default set keeps under 5 min
def test_split_sections_touch_only_their_working_flank_with_zero_backlash(mesh_for):
    design = _design(SPLIT)
    result = check(design, mesh_for(SPLIT), steps=STEPS, tolerance=TOL)
    assert result.passed, result.failures()
    assert np.all(result.passive_contacts == 0)
    assert np.all(result.flank_contacts > 0)  # flank A on section A, flank B on section B
    assert abs(result.backlash_arcsec) <= result.max_backlash_arcsec


@pytest.mark.proof  # 10 s: the default set keeps under 5 min
def test_cli_exit_codes_and_json(worm_for, capsys):
    import json

    from rollerworm.contact.errors import AssemblyErrors

    ok = main(
        [
            "check",
            str(SAMPLE),
            "--worm",
            str(worm_for(SAMPLE)),
            "--steps",
            "3",
            "--tolerance",
            str(TOL),
            "--json",
            "--quiet",
        ]
    )
    data = json.loads(capsys.readouterr().out)
    assert ok == 0 and data["passed"] and len(data["steps"]) == 3
    names = AssemblyErrors.names()
    assert data["assembly_errors"] == dict.fromkeys(names, 0.0)  # nominal, every name listed
    main(
        [
            "check",
            str(SAMPLE),
            "--worm",
            str(worm_for(SAMPLE)),
            "--steps",
            "3",
            "--tolerance",
            str(TOL),
            "--json",
            "--quiet",
            "--error",
            "centre_distance=0.02",
            "--error",
            "shaft_angle=-2",
        ]
    )
    applied = json.loads(capsys.readouterr().out)["assembly_errors"]
    assert applied == dict.fromkeys(names, 0.0) | {"centre_distance": 0.02, "shaft_angle": -2.0}
    bad = main(
        [
            "check",
            str(SAMPLE),
            "--worm",
            str(worm_for(SAMPLE)),
            "--steps",
            "3",
            "--tolerance",
            str(TOL),
            "--phase-error-arcsec",
            "200",
            "--quiet",
        ]
    )
    err = capsys.readouterr().err
    assert bad == 1 and "penetration" in err and "roller" in err and "step" in err
    assert main(["check", str(SAMPLE), "--worm", "missing.stl"]) == 2


@pytest.mark.proof  # 400 exact distances to the B-rep (~11 s)
def test_step_worm_is_tessellated_within_half_the_tolerance(worm_for):
    from rollerworm.cad.audit import distances_to_faces
    from rollerworm.cad.step_io import step_solids
    from rollerworm.checker.worm_mesh import load_worm

    path = worm_for(SAMPLE)
    mesh = load_worm(path, TOL)
    (shape,) = step_solids(path)
    rng = np.random.default_rng(3)
    picks = rng.choice(len(mesh.faces), 400, replace=False)
    # triangle centroids are where a chord is farthest from a smooth face; their distance to
    # the trimmed B-rep faces by projection (BRepExtrema where no foot is found)
    centroids = mesh.vertices[mesh.faces[picks]].mean(1)
    dist = distances_to_faces(shape, centroids)
    assert max(dist) <= TOL / 2 * 1.05
    assert np.median(dist) > 1e-5  # the mesh is no finer than asked: the measure can fail


@pytest.mark.proof  # a second design's worm built and checked (~9 s)
def test_small_drive_worm_clears_its_rollers_over_the_cycle(mesh_for):
    # a = 40, R = 2.27: before the length rule counted the roller-end undercut, this worm was
    # 42.9 mm long and its roller ends penetrated it by 0.26 mm at phi2 ~ 31 deg
    keys = (
        "centre_distance=40.0",
        "roller_count=15",
        "roller_radius=2.27",
        "throat_coefficient=0.1",
    )
    result = check(_design(SAMPLE, *keys), mesh_for(SAMPLE, *keys), steps=24)
    assert result.passed, result.failures()
    assert result.penetration_mm < 1e-4 and result.volume_mm3 == 0.0


@pytest.mark.proof  # the worm built in-process and tessellated (~13 s)
def test_api_builds_the_design_worm_when_no_worm_is_given():
    import rollerworm

    result = rollerworm.check(rollerworm.load_params(SAMPLE), steps=3)
    assert result.passed and result.worm_source == "design"
    assert result.backlash_arcsec < result.max_backlash_arcsec


LEFT = SAMPLES_DIR / "left-hand.toml"


def _cad_rollers(design, phi1):
    """CAD roller name -> (centre, unit axis) of the built wheel placed at worm angle ``phi1``
    by the CAD assembly (frame Sn, as in test_wheel_assembly)."""
    from OCP.BRepGProp import BRepGProp
    from OCP.gp import gp_Dir
    from OCP.GProp import GProp_GProps

    from rollerworm.cad.assembly import wheel_placement
    from rollerworm.cad.wheel import build_wheel

    t = wheel_placement(design, phi1)
    axis = np.array(gp_Dir(0, 0, 1).Transformed(t).Coord())
    out = {}
    for name, solid in build_wheel(design).named():
        if name.startswith("roller"):
            props = GProp_GProps()
            BRepGProp.VolumeProperties_s(solid, props)
            out[name] = (np.array(props.CentreOfMass().Transformed(t).Coord()), axis)
    return out


def _to_fixed(points, phi1):
    """Worm-frame (S1) points at worm angle ``phi1`` in the fixed frame Sn."""
    c, s = np.cos(phi1), np.sin(phi1)
    x, y, z = np.asarray(points, float).T
    return np.stack([x * c + y * s, -x * s + y * c, z], -1)


@pytest.mark.parametrize("config", [SAMPLE, pytest.param(LEFT, marks=pytest.mark.proof)])
def test_the_roller_named_is_the_cad_roller_the_worm_enters(mesh_for, config):
    """The penetration finding names the CAD part whose placed solid holds the deepest vertex.

    A centre distance 0.05 mm too large makes the penetration vary from roller to roller (the
    shift ``da (1 - cos phi2, 0, sin phi2)`` is odd in phi2), so the deepest roller is unique
    and is not the mirror of the right-hand numbering.
    """
    wrong = _design(config, "centre_distance=75.05")
    worm = mesh_for(config)
    result = check(wrong, worm, steps=STEPS, tolerance=TOL)
    f = result.worst_penetration
    assert f.part == "roller" and 1 <= f.roller <= wrong.z2
    phi1 = np.radians(f.phi1_deg)
    v = _to_fixed(worm.vertices, phi1)
    half = (wrong.u_max - wrong.u_min) / 2
    depth = {}
    for name, (c, axis) in _cad_rollers(wrong, phi1).items():
        w = v - c
        s = w @ axis
        d = np.linalg.norm(w - s[:, None] * axis, axis=1)
        inside = np.minimum(wrong.R - d, half - np.abs(s))
        depth[name] = inside.max()
    deepest = max(depth, key=depth.get)
    assert deepest == f"roller_{f.roller:02d}"
    assert depth[deepest] == pytest.approx(f.amount, abs=1e-6)
    if config == LEFT:  # the right-hand model's index would name the mirror, clearly less deep
        mirrored = f"roller_{(1 - f.roller) % wrong.z2 + 1:02d}"
        assert depth[mirrored] < depth[deepest] - 1e-3


def test_analysis_csv_roller_is_the_cad_roller_the_contact_line_lies_on(tmp_path):
    """Every contact point of a row lies on the lateral surface of the CAD roller it names."""
    import csv

    out = tmp_path / "an"
    assert main(["analyze", str(LEFT), "--out", str(out), "--phi1", "20", "--quiet"]) == 0
    design = _design(LEFT)
    rollers = _cad_rollers(design, np.radians(20.0))
    with open(out / "analysis.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    named = {int(r["roller"]) for r in rows}
    assert len(named) >= 3 and named != {1}
    for r in rows:
        c, axis = rollers[f"roller_{int(r['roller']):02d}"]
        p = [[float(r["x1_mm"]), float(r["y1_mm"]), float(r["z1_mm"])]]
        w = _to_fixed(p, np.radians(20.0))[0] - c
        # the CSV keeps 8 digits; another roller's axis is millimetres away
        assert np.linalg.norm(w - (w @ axis) * axis) == pytest.approx(design.R, abs=1e-5)


@pytest.mark.proof  # 10 s: the default set keeps under 5 min
def test_cli_prints_no_placeholder_for_what_does_not_occur(worm_for, capsys):
    # a groove 0.05 mm wider: no worm vertex enters a part, no part meets the worm
    assert (
        main(
            [
                "check",
                str(SAMPLE),
                "--worm",
                str(worm_for(SAMPLE, "roller_radius=7.05")),
                "--steps",
                "3",
                "--tolerance",
                str(TOL),
            ]
        )
        == 1
    )
    out = capsys.readouterr().out
    assert "max penetration         none (no worm vertex inside a part)" in out
    assert "max intersection volume none (no part meets the worm)" in out
    assert "roller 0" not in out and "step 0" not in out.split("max backlash")[0]
    import json

    main(
        [
            "check",
            str(SAMPLE),
            "--worm",
            str(worm_for(SAMPLE, "roller_radius=7.05")),
            "--steps",
            "3",
            "--tolerance",
            str(TOL),
            "--json",
        ]
    )
    data = json.loads(capsys.readouterr().out)
    assert data["worst_penetration"] is None and data["worst_volume"] is None
    assert 1 <= data["worst_backlash"]["roller"] <= 20


@pytest.mark.proof  # 5-18 s: the default set keeps under 5 min
def test_negative_backlash_is_explained_as_no_free_position(worm_for, capsys):
    assert (
        main(
            [
                "check",
                str(SAMPLE),
                "--worm",
                str(worm_for(SAMPLE, "roller_radius=6.97")),
                "--steps",
                "3",
                "--tolerance",
                str(TOL),
            ]
        )
        == 1
    )
    cap = capsys.readouterr()
    line = next(x for x in cap.out.splitlines() if x.startswith("max backlash"))
    # the worm enters every roller in mesh by 0.03 mm: the play is an overlap of
    # 2 x 0.03 mm over the moment arms, between 2 e / arm_max and 2 e / arm_min arcsec
    overlap = float(line.split("overlap ")[1].split()[0])
    arms = _arms(_design())
    assert 0.8 * 2 * 0.03 / arms.max() / ARCSEC <= overlap <= 1.1 * 2 * 0.03 / arms.min() / ARCSEC
    assert "interference: the wheel has no free position; overlap" in line
    assert "-" not in line.split("overlap")[0]
    assert "FAIL interference: the wheel has no free position" in cap.err
    assert "hint" not in cap.err  # a narrow groove is not a wrong hand


@pytest.mark.proof  # 13 s: with the proofs, to keep the default set under 5 min
def test_worm_of_the_wrong_hand_gets_a_hint(worm_for, mesh_for, capsys):
    # the sample's right-hand worm against the left-hand drive, and the converse
    assert main(["check", str(LEFT), "--worm", str(worm_for(SAMPLE)), "--steps", "3"]) == 1
    err = capsys.readouterr().err
    assert "hint: the worm looks right-handed: the design says left; check `hand`" in err
    result = check(_design(SAMPLE), mesh_for(LEFT), steps=3)
    assert result.interference
    assert result.hint == "the worm looks left-handed: the design says right; check `hand`"
    assert check(_design(LEFT), mesh_for(LEFT), steps=3).hint == ""


@pytest.mark.parametrize(
    "config,overrides,phase",
    [
        (SAMPLE, ("roller_radius=6.97",), 0.0),
        pytest.param(LEFT, (), 200.0, marks=pytest.mark.proof),
    ],
)
def test_interfering_worm_volumes_need_no_boolean_and_equal_the_booleans(
    mesh_for, config, overrides, phase
):
    """The clipped-triangle volumes equal manifold3d's booleans of the same shrunk parts."""
    design = _design(config)
    worm = mesh_for(config, *overrides)
    fast = check(design, worm, steps=4, tolerance=TOL, phase_error_arcsec=phase)
    ref = check(design, worm, steps=4, tolerance=TOL, phase_error_arcsec=phase, prefilter=False)
    assert fast.interference and fast.volume_mm3 > 1e-3
    assert fast.boolean_parts.sum() == 0 and fast.clipped_parts.sum() >= 4 * 3
    # manifold3d's intersection (a ^ b) is itself good to ~2e-6 relative: on the sample's
    # Delabella mesh it gave 0.09124341 mm^3 for a roller where the clipped triangles give
    # 0.0912432537 and manifold3d's own b - (b - a) gives 0.0912432537 (to 1e-13 mm^3)
    for kind in ref.step_volume_mm3:
        assert np.allclose(
            fast.step_volume_mm3[kind], ref.step_volume_mm3[kind], rtol=1e-5, atol=1e-12
        )
    assert (fast.worst_volume.step, fast.worst_volume.roller) == (
        ref.worst_volume.step,
        ref.worst_volume.roller,
    )


def test_the_cycle_split_over_two_processes_equals_the_serial_cycle(mesh_for, monkeypatch):
    from rollerworm.checker import cycle

    design = _design()
    worm = mesh_for(SAMPLE, "roller_radius=6.97")  # interfering: depths and volumes at steps
    steps = 8
    monkeypatch.setattr(cycle, "PARALLEL_STEPS", steps)  # the split from 8 steps on
    from rollerworm.parallel import fresh

    started = []
    start = fresh.start
    monkeypatch.setattr(fresh, "start", lambda *a: started.append(1) or start(*a))
    split = check(design, worm, steps=steps, tolerance=TOL)
    assert started  # the second process computed its half (a fresh interpreter)
    monkeypatch.setattr(cycle, "PARALLEL_STEPS", steps + 1)
    serial = check(design, worm, steps=steps, tolerance=TOL)
    assert split.volume_mm3 > 0 and split.penetration_mm > TOL
    for name in (
        "upper_arcsec",
        "lower_arcsec",
        "rollers_in_contact",
        "flank_contacts",
        "rollers_tested",
        "boolean_parts",
        "clipped_parts",
    ):
        assert np.array_equal(getattr(split, name), getattr(serial, name)), name
    for kind in serial.step_volume_mm3:
        assert np.array_equal(split.step_volume_mm3[kind], serial.step_volume_mm3[kind])
        assert np.array_equal(split.step_penetration_mm[kind], serial.step_penetration_mm[kind])
    assert split.worst_volume == serial.worst_volume and split.hint == serial.hint


def test_a_worm_file_s_check_starts_its_second_process_before_reading_the_file(
    worm_for, monkeypatch, tmp_path
):
    from rollerworm.checker import cycle, worm_mesh
    from rollerworm.geometry.errors import DesignError
    from rollerworm.parallel import fresh
    from rollerworm.pipelines.check import run_check

    params = load_params(SAMPLE)
    step = worm_for(SAMPLE, "roller_radius=6.97")
    monkeypatch.setattr(cycle, "PARALLEL_STEPS", 8)
    events, workers = [], []
    start, mesh = fresh.start, worm_mesh.worm_mesh

    def started(*a):
        events.append("worker")
        workers.append(start(*a))
        return workers[-1]

    monkeypatch.setattr(fresh, "start", started)
    monkeypatch.setattr(worm_mesh, "worm_mesh", lambda *a: events.append("read") or mesh(*a))
    split = run_check(params, step, steps=8)
    assert events == ["worker", "read"]  # one second process, its imports beside the read
    serial = run_check(params, step, steps=8, processes=1)
    assert events == ["worker", "read", "read"]
    assert split.volume_mm3 > 0 and np.array_equal(split.upper_arcsec, serial.upper_arcsec)
    assert split.step_volume_mm3["roller"].tolist() == serial.step_volume_mm3["roller"].tolist()
    (tmp_path / "bad.step").write_text("not a STEP file")
    with pytest.raises(DesignError):
        run_check(params, tmp_path / "bad.step", steps=8)
    assert len(workers) == 2 and all(w._proc.poll() is not None for w in workers)  # none left


def test_the_second_process_is_switched_off_by_argument_and_environment(mesh_for, monkeypatch):
    from rollerworm.checker import cycle
    from rollerworm.parallel import fresh

    design = _design()
    worm = mesh_for(SAMPLE, "roller_radius=6.97")
    monkeypatch.setattr(cycle, "PARALLEL_STEPS", 8)
    forked = []  # the second processes started
    start = fresh.start
    monkeypatch.setattr(fresh, "start", lambda *a: forked.append(1) or start(*a))
    two = check(design, worm, steps=8, tolerance=TOL, processes=2)
    assert len(forked) == 1
    one = check(design, worm, steps=8, tolerance=TOL, processes=1)
    monkeypatch.setenv("ROLLERWORM_PROCESSES", "1")
    env = check(design, worm, steps=8, tolerance=TOL)
    assert len(forked) == 1  # neither forked
    for result in (one, env):
        assert np.array_equal(result.upper_arcsec, two.upper_arcsec)
        assert np.array_equal(result.lower_arcsec, two.lower_arcsec)
        assert result.volume_mm3 == two.volume_mm3 and result.penetration_mm == two.penetration_mm
    monkeypatch.setenv("ROLLERWORM_PROCESSES", "2")
    check(design, worm, steps=8, tolerance=TOL)
    assert len(forked) == 2


@pytest.mark.parametrize(
    "kwargs, env, message",
    [
        ({"processes": 3}, None, "processes 3 must be 1 or 2"),
        ({}, "4", "ROLLERWORM_PROCESSES '4' must be 1 or 2"),
        ({"steps": 0}, None, "steps 0 is out of range [1, 100000]"),
        ({"tolerance": 0.0}, None, "tolerance 0.0 mm is out of range (0, 10]"),
    ],
)
def test_check_names_its_python_argument(kwargs, env, message, monkeypatch):
    from rollerworm.geometry.errors import ArgumentError

    if env is not None:
        monkeypatch.setenv("ROLLERWORM_PROCESSES", env)
    with pytest.raises(ArgumentError) as info:
        check(_design(), None, **kwargs)
    assert str(info.value) == message
