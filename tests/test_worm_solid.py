"""The worm B-rep: one valid solid whose flanks are the analytic envelope of eq. (22)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from cad_samples import audited, built, sample, worm_of  # noqa: F401  (fixture)

from rollerworm.cad import audit
from rollerworm.cad import surfaces as sf
from rollerworm.cad.tessellation import tessellate
from rollerworm.cad.trim import TOLERANCE
from rollerworm.geometry.flank_samples import random_flank_points


def test_worm_is_exactly_one_valid_solid(sample):
    name, _, model = sample
    from OCP.TopAbs import TopAbs_SOLID

    result = audited(name)
    assert result.solids == 1 and result.valid
    # the audit's count, by a second route
    assert len(sf.subshapes(model.worm_solid.shape, TopAbs_SOLID)) == 1


@pytest.mark.proof
def test_worm_has_no_self_intersection(sample):
    # BOPAlgo_CheckerSI, the slowest check of a worm: hence the proof set
    assert not audit.self_intersects(sample[2].worm_solid.shape)


def test_worm_has_tight_tolerances(sample):
    # a wrong boolean shows as edge tolerances of mm (docs/model.md section 7)
    assert audited(sample[0]).max_tolerance_mm < 1e-4


def test_step_round_trip_keeps_the_volume(sample):
    result = audited(sample[0])
    assert result.step_solids == 1
    assert result.step_volume_mm3 == pytest.approx(sf.volume(sample[2].worm_solid.shape), rel=1e-6)
    assert abs(result.step_volume_mm3 - result.volume_mm3) <= result.step_volume_bound_mm3


def test_stl_is_watertight_manifold_and_matches_brep_volume(sample, tmp_path):
    import manifold3d
    import trimesh

    from rollerworm.export.stl import write_stl

    name, _, model = sample
    result = audited(name)
    volume = sf.volume(model.worm_solid.shape)
    assert result.stl_open_edges == 0 and result.passed, result.failures
    assert result.stl_volume_mm3 == pytest.approx(volume, rel=1e-3)
    # the file as written, read back by two other libraries
    write_stl(tmp_path / "worm.stl", *result.triangulation)
    mesh = trimesh.load(tmp_path / "worm.stl")
    assert mesh.is_watertight
    man = manifold3d.Manifold(
        manifold3d.Mesh(mesh.vertices.astype(np.float32), mesh.faces.astype(np.uint32))
    )
    assert man.status() == manifold3d.Error.NoError
    assert mesh.volume == pytest.approx(volume, rel=1e-3)
    assert man.volume() == pytest.approx(volume, rel=1e-3)
    assert mesh.volume == pytest.approx(result.stl_volume_mm3, rel=1e-9)


def test_flanks_lie_within_one_micron_of_random_analytic_points(sample):
    name, design, model = sample
    pts, labels = random_flank_points(design, 1000, seed=7)
    assert len(pts) >= 2000 and set(labels) == {"A", "B"}
    result = audited(name)
    assert result.flank_points == len(pts)
    assert result.max_flank_deviation_mm <= 1e-3
    # the audit's distance, measured again at the first hundred points
    dist = audit.distances_to_faces(model.worm_solid.shape, pts[:100])
    assert np.isfinite(dist).all() and dist.max() <= result.max_flank_deviation_mm


def test_the_audit_fails_a_worm_that_is_not_the_envelope():
    # the envelope of a roller 0.03 mm smaller is the true flank offset by 0.03 mm (normal)
    from rollerworm.cad.audit import audit_worm

    design, _ = built("paper-a75-z20")
    narrow = worm_of("paper-a75-z20", ("roller_radius=6.97",))  # shared with test_check
    result = audit_worm(design, narrow, flank_points=50)
    assert not result.passed
    assert result.max_flank_deviation_mm == pytest.approx(0.03, rel=0.02)
    assert result.failures == (
        f"flank deviation {result.max_flank_deviation_mm * 1000:.3f} um > 1 um",
    )


def test_groove_reaches_below_the_roller_end_and_above_the_tip(sample):
    _, design, model = sample
    # the groove bottom is below the roller's free end, and the worm is no wider than the tip
    assert model.worm_solid.bottom_min_radius < design.u_min
    v, _ = tessellate(model.worm_solid.shape, 0.005, 0.1)  # nodes lie on the faces
    # to float32 resolution (the nodes leave OCCT through its STL writer) and the trim curves'
    # accuracy: an edge of the sewn worm lies within trim.TOLERANCE of both its faces
    eps = 2 * float(np.spacing(np.float32(max(design.tip_radius, design.worm_length / 2))))
    assert np.hypot(v[:, 0], v[:, 1]).max() <= design.tip_radius + eps + TOLERANCE
    assert v[:, 2].max() - v[:, 2].min() == pytest.approx(
        design.worm_length, abs=eps + 2 * TOLERANCE
    )


def _boundary_samples(shape, n=300, seed=3):
    """``n`` random tessellation nodes of ``shape`` (they lie on its faces)."""
    v, _ = tessellate(shape, 0.05, 0.5)
    return v[np.random.default_rng(seed).choice(len(v), min(n, len(v)), replace=False)]


def test_left_hand_worm_is_the_mirror_of_the_right_hand_worm():
    # Compared point-wise both ways instead of by a Boolean cut: the cut of two coincident
    # B-reps whose faces run opposite ways (a mirror) is not robust in OCCT.
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt, gp_Trsf

    right = built("paper-a75-z20")[1].worm_solid.shape
    left = built("left-hand")[1].worm_solid.shape
    mirror = gp_Trsf()
    mirror.SetMirror(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)))
    mirrored = BRepBuilderAPI_Transform(right, mirror, True).Shape()
    assert sf.volume(left) == pytest.approx(sf.volume(right), rel=1e-6)
    assert sf.area(left) == pytest.approx(sf.area(mirrored), rel=1e-6)
    # every sampled boundary point of each lies on the other's boundary: almost all nodes
    # agree to ~1e-9 mm, isolated nodes by up to ~1.3e-3 mm (not yet explained: edge nodes
    # or a local foot of the projection); a wrong hand is off by mm
    assert audit.distances_to_faces(mirrored, _boundary_samples(left)).max() < 0.01
    assert audit.distances_to_faces(left, _boundary_samples(mirrored)).max() < 0.01


@pytest.mark.proof  # 16 s: with the proofs, to keep the default set under 5 min
def test_two_start_worm_is_symmetric_under_half_turn():
    # point-wise like the mirror test (a Boolean of the turned copy takes ~2 min)
    design, model = built("z1-2")
    shape = model.worm_solid.shape
    pts = _boundary_samples(shape, n=120)

    def turned(angle):
        c, s = math.cos(angle), math.sin(angle)
        return np.stack(
            [c * pts[:, 0] - s * pts[:, 1], s * pts[:, 0] + c * pts[:, 1], pts[:, 2]], -1
        )

    half_turn = audit.distances_to_faces(shape, turned(math.pi))
    assert np.median(half_turn) < 1e-6
    assert np.quantile(half_turn, 0.95) < 1e-3
    # a quarter turn is not a symmetry of a two-start worm: the flank points leave the
    # boundary (the tip, bore and end faces are symmetric under any turn)
    assert np.mean(audit.distances_to_faces(shape, turned(math.pi / 2)) > 0.01) > 0.3


def test_split_sections_relieve_the_passive_flank():
    design, model = built("split")
    relief = design.params.flank_relief
    env = design.envelope
    shape = model.worm_solid.shape
    for flank, z_range in (("B", design.flank_z_range("A")), ("A", design.flank_z_range("B"))):
        # the passive flank of this section: its analytic surface offset by the relief
        u = np.linspace(design.u_min, design.u_max, 40)
        phi1 = np.linspace(-1, 1, 400) * math.pi * 2.5
        uu, pp = np.meshgrid(u, phi1)
        p = env.flank_points(uu, pp, flank)
        keep = (
            (np.hypot(p[..., 0], p[..., 1]) < design.tip_radius - 0.5)
            & (p[..., 2] > z_range[0] + 1)
            & (p[..., 2] < z_range[1] - 1)
        )
        moved = (p + relief * env.flank_normals(uu, pp, flank))[keep][::7][:200]
        assert len(moved) > 50
        assert audit.distances_to_faces(shape, moved).max() <= 1e-3


def _roller_overlaps(design, worm_shape, shrink=0.01, positions=12):
    """Volume (mm^3) shared by the worm and each (shrunk) roller body, per roller position.

    Returns a list of (phi2 in degrees, overlap) over ``positions`` worm angles in one pitch
    and every roller of the wheel, i.e. wheel angles spaced 360 / (Z2 positions) deg.
    """
    import manifold3d as mf
    import trimesh

    env = design.envelope
    v, t = tessellate(worm_shape, 0.002, 0.1)
    worm = mf.Manifold(mf.Mesh(v.astype(np.float32), t.astype(np.uint32)))
    cyl = trimesh.creation.cylinder(
        radius=design.R - shrink, height=design.u_max - design.u_min, sections=256
    )
    cyl.apply_translation([0, 0, (design.u_max + design.u_min) / 2])
    faces = cyl.faces if design.hand > 0 else cyl.faces[:, ::-1]
    out = []
    for phi1 in np.linspace(0, 2 * np.pi / design.z1, positions, endpoint=False):
        for j in range(design.z2):
            phi2 = env.wheel_angle(phi1, j, design.z2)
            vv = env.to_worm(cyl.vertices, phi1, phi2)
            roller = mf.Manifold(mf.Mesh(vv.astype(np.float32), faces.astype(np.uint32)))
            out.append((math.degrees(phi2), (worm ^ roller).volume()))
    return out


@pytest.mark.proof  # 12-38 s a sample: with the proofs, to keep the default set under 5 min
@pytest.mark.parametrize("name", ["paper-a75-z20", "split", "a110-z30-r9"])
def test_rollers_do_not_penetrate_the_worm(name):
    # the groove is the swept volume of the whole roller body, free end included
    design, model = built(name)
    overlaps = _roller_overlaps(design, model.worm_solid.shape)
    worst = max(overlaps, key=lambda x: x[1])
    assert worst[1] < 1e-3, f"roller at phi2 = {worst[0]:.1f} deg overlaps {worst[1]:.4g} mm^3"


def test_groove_bottom_radius_is_the_virtual_roller_end(sample):
    # the chord of the end disk sweeps the cylinder rho = u_end: the smallest groove radius
    from rollerworm.geometry.limits import END_MARGIN

    _, design, model = sample
    assert model.worm_solid.bottom_min_radius == pytest.approx(
        design.u_min - END_MARGIN * design.R, abs=1e-6
    )


@pytest.mark.proof  # 11 s: with the proofs, to keep the default set under 5 min
def test_volume_is_integrated_accurately_enough_to_survive_the_step_round_trip(tmp_path):
    # a split worm of the random-design run: OCCT's default integration gave 127,337.6 mm^3
    # here and 127,352.4 mm^3 for its STEP copy (1.2e-4 apart); both are 127,349.05 adaptively
    import cadquery as cq

    from rollerworm.cad.worm import build_worm
    from rollerworm.export.step import write_step_shape
    from rollerworm.geometry.params import params_from_mapping
    from rollerworm.geometry.rules import resolve

    design = resolve(
        params_from_mapping(
            dict(
                centre_distance=102.465,
                worm_starts=1,
                roller_count=48,
                roller_radius=5.76,
                throat_coefficient=0.2504,
                hand="right",
                layout="split",
            )
        )
    )
    shape = build_worm(design).shape
    write_step_shape(tmp_path / "worm.step", shape, "worm")
    back = cq.importers.importStep(str(tmp_path / "worm.step")).solids().vals()
    assert len(back) == 1
    assert sf.volume(back[0].wrapped) == pytest.approx(sf.volume(shape), rel=1e-8)
