"""The worm B-rep: one valid solid whose flanks are the analytic envelope of eq. (22)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rollerworm.cad import checks
from rollerworm.cad import surfaces as sf
from cad_samples import built, sample  # noqa: F401  (fixture)


def test_worm_is_exactly_one_valid_solid(sample):
    _, _, model = sample
    from OCP.TopAbs import TopAbs_SOLID

    assert len(sf.subshapes(model.worm_solid.shape, TopAbs_SOLID)) == 1
    assert checks.is_valid(model.worm_solid.shape)


def test_worm_has_no_self_intersection_and_tight_tolerances(sample):
    shape = sample[2].worm_solid.shape
    assert not checks.self_intersects(shape)
    # a wrong boolean shows as edge tolerances of mm (model-notes section 5)
    assert sf.max_tolerance(shape) < 1e-4


def test_step_round_trip_keeps_the_volume(sample, tmp_path):
    import cadquery as cq

    from rollerworm.export.files import write_step_shape

    shape = sample[2].worm_solid.shape
    write_step_shape(tmp_path / "worm.step", shape, "worm")
    back = cq.importers.importStep(str(tmp_path / "worm.step")).solids().vals()
    assert len(back) == 1
    assert sf.volume(back[0].wrapped) == pytest.approx(sf.volume(shape), rel=1e-6)


def test_stl_is_watertight_manifold_and_matches_brep_volume(sample, tmp_path):
    import manifold3d
    import trimesh

    from rollerworm.export.files import write_stl

    shape = sample[2].worm_solid.shape
    write_stl(tmp_path / "worm.stl", *checks.tessellate(shape, 0.005, 0.1))
    mesh = trimesh.load(tmp_path / "worm.stl")
    assert mesh.is_watertight
    man = manifold3d.Manifold(manifold3d.Mesh(mesh.vertices.astype(np.float32),
                                              mesh.faces.astype(np.uint32)))
    assert man.status() == manifold3d.Error.NoError
    assert mesh.volume == pytest.approx(sf.volume(shape), rel=1e-3)
    assert man.volume() == pytest.approx(sf.volume(shape), rel=1e-3)


def test_flanks_lie_within_one_micron_of_random_analytic_points(sample):
    _, design, model = sample
    pts, labels = checks.random_flank_points(design, 1000, seed=7)
    assert len(pts) >= 2000 and set(labels) == {"A", "B"}
    dist = checks.distances_to_faces(model.worm_solid.shape, pts)
    assert np.isfinite(dist).all()
    assert dist.max() <= 1e-3


def test_groove_reaches_below_the_roller_end_and_above_the_tip(sample):
    _, design, model = sample
    # the groove bottom is below the roller's free end, and the worm is no wider than the tip
    assert model.worm_solid.bottom_min_radius < design.u_min
    v, _ = checks.tessellate(model.worm_solid.shape, 0.005, 0.1)  # nodes lie on the faces
    assert np.hypot(v[:, 0], v[:, 1]).max() <= design.tip_radius + 1e-6
    assert v[:, 2].max() - v[:, 2].min() == pytest.approx(design.worm_length, abs=1e-6)


def _boundary_samples(shape, n=300, seed=3):
    """``n`` random tessellation nodes of ``shape`` (they lie on its faces)."""
    v, _ = checks.tessellate(shape, 0.05, 0.5)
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
    assert checks.distances_to_faces(mirrored, _boundary_samples(left)).max() < 0.01
    assert checks.distances_to_faces(left, _boundary_samples(mirrored)).max() < 0.01


def test_two_start_worm_is_symmetric_under_half_turn():
    # point-wise like the mirror test (a Boolean of the turned copy takes ~2 min)
    design, model = built("z1-2")
    shape = model.worm_solid.shape
    pts = _boundary_samples(shape, n=200)

    def turned(angle):
        c, s = math.cos(angle), math.sin(angle)
        return np.stack([c * pts[:, 0] - s * pts[:, 1], s * pts[:, 0] + c * pts[:, 1],
                         pts[:, 2]], -1)

    assert np.median(checks.distances_to_faces(shape, turned(math.pi))) < 1e-6
    assert np.quantile(checks.distances_to_faces(shape, turned(math.pi)), 0.95) < 1e-3
    # a quarter turn is not a symmetry of a two-start worm: the flank points leave the
    # boundary (the tip, bore and end faces are symmetric under any turn)
    assert np.mean(checks.distances_to_faces(shape, turned(math.pi / 2)) > 0.01) > 0.3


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
        keep = ((np.hypot(p[..., 0], p[..., 1]) < design.tip_radius - 0.5)
                & (p[..., 2] > z_range[0] + 1) & (p[..., 2] < z_range[1] - 1))
        moved = (p + relief * env.flank_normals(uu, pp, flank))[keep][::7][:200]
        assert len(moved) > 50
        assert checks.distances_to_faces(shape, moved).max() <= 1e-3


def _roller_overlaps(design, worm_shape, shrink=0.01, positions=12):
    """Volume (mm^3) shared by the worm and each (shrunk) roller body, per roller position.

    Returns a list of (phi2 in degrees, overlap) over ``positions`` worm angles in one pitch
    and every roller of the wheel, i.e. wheel angles spaced 360 / (Z2 positions) deg.
    """
    import manifold3d as mf
    import trimesh

    env = design.envelope
    v, t = checks.tessellate(worm_shape, 0.002, 0.1)
    worm = mf.Manifold(mf.Mesh(v.astype(np.float32), t.astype(np.uint32)))
    cyl = trimesh.creation.cylinder(radius=design.R - shrink, height=design.u_max - design.u_min,
                                    sections=256)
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


@pytest.mark.parametrize("name", ["paper-a75-z20", "a110-z30-r9", "split"])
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
        design.u_min - END_MARGIN * design.R, abs=1e-6)


def test_volume_is_integrated_accurately_enough_to_survive_the_step_round_trip(tmp_path):
    # a split worm of the random-design run: OCCT's default integration gave 127,337.6 mm^3
    # here and 127,352.4 mm^3 for its STEP copy (1.2e-4 apart); both are 127,349.05 adaptively
    import cadquery as cq

    from rollerworm.cad.worm import build_worm
    from rollerworm.export.files import write_step_shape
    from rollerworm.geometry.design import resolve
    from rollerworm.geometry.params import params_from_mapping

    design = resolve(params_from_mapping(dict(
        centre_distance=102.465, worm_starts=1, roller_count=48, roller_radius=5.76,
        throat_coefficient=0.2504, hand="right", layout="split")))
    shape = build_worm(design).shape
    write_step_shape(tmp_path / "worm.step", shape, "worm")
    back = cq.importers.importStep(str(tmp_path / "worm.step")).solids().vals()
    assert len(back) == 1
    assert sf.volume(back[0].wrapped) == pytest.approx(sf.volume(shape), rel=1e-8)
