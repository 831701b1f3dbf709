"""Zoned tessellation of a checked B-rep worm (:mod:`rollerworm.checker.mesh_zones`).

The sample's CAD worm, written to STEP and read back as ``rollerworm check --worm`` reads it.
Soundness: every coarse face's radius bound lies below the radius the check reaches (and is a
true bound: no surface point of the face's parameter box lies above it); assembly errors that
bring the rollers deeper reclassify the faces they can reach; the check of the zoned mesh gives
the all-fine mesh's figures, also when rollers enter the worm.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR, worm_of

from rollerworm.checker import mesh_zones
from rollerworm.checker.cycle import check
from rollerworm.checker.mesh_zones import (
    ZONE_MARGIN,
    MeshZones,
    face_radius_bound,
    split_faces,
    zoned_tessellation,
)
from rollerworm.checker.worm_mesh import load_worm
from rollerworm.contact.errors import errors_from_mapping
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

TOL = 0.01  # mm, the check's default tolerance
NAME = "paper-a75-z20"


@pytest.fixture(scope="module")
def sample(tmp_path_factory):
    """(design, STEP path of its CAD worm, the worm's B-rep read back from that file)."""
    from rollerworm.cad.step_io import step_solids
    from rollerworm.export.step import write_step_shape

    path = tmp_path_factory.mktemp("zones") / "worm.step"
    write_step_shape(path, worm_of(NAME), "worm")
    return resolve(load_params(SAMPLES_DIR / f"{NAME}.toml")), path, step_solids(path)[0]


@pytest.fixture(scope="module")
def fine_mesh(sample):
    """The all-fine mesh of the sample's STEP worm (``tol / 2`` everywhere)."""
    return load_worm(sample[1], TOL)


def _surface_radii(face, n: int = 41) -> np.ndarray:
    """Worm radii of the face's surface on an ``n`` x ``n`` grid of its parameter box, mm."""
    from OCP.BRep import BRep_Tool
    from OCP.BRepTools import BRepTools
    from OCP.TopLoc import TopLoc_Location

    loc = TopLoc_Location()
    surface = BRep_Tool.Surface_s(face, loc)
    trsf = loc.Transformation()
    u0, u1, v0, v1 = BRepTools.UVBounds_s(face)
    out = []
    for u in np.linspace(u0, u1, n):
        for v in np.linspace(v0, v1, n):
            p = surface.Value(float(u), float(v)).Transformed(trsf)
            out.append(math.hypot(p.X(), p.Y()))
    return np.array(out)


def test_coarse_faces_lie_below_the_reach(sample):
    """The nominal zones make the groove-bottom faces coarse, each with a true radius bound
    (no surface point above it, and within 50 um of the sampled largest radius) below the
    radius the check reaches; every face with a point in reach is fine."""
    design, _, shape = sample
    zones = MeshZones.of(design, None, TOL)
    assert zones.radius == pytest.approx(design.u_min - TOL)
    fine, coarse = split_faces(shape, zones)
    assert len(coarse) >= 10
    for face in coarse:
        bound, radii = face_radius_bound(face), _surface_radii(face)
        assert bound < zones.limit
        assert radii.max() <= bound + 1e-9
        assert bound - radii.max() < 0.05
    for face in fine:
        assert face_radius_bound(face) >= zones.limit


def test_assembly_errors_reclassify_the_faces(sample):
    """Errors that bring the wheel closer lower the radius by their reach, and every face
    whose bound the lowered radius passes becomes fine; a centre distance 0.3 mm short
    brings the roller ends below the groove bottom: no face is coarse."""
    design, _, shape = sample
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopoDS import TopoDS

    from rollerworm.cad.surfaces import subshapes

    bounds = np.array([face_radius_bound(TopoDS.Face_s(f)) for f in subshapes(shape, TopAbs_FACE)])
    nominal = MeshZones.of(design, None, TOL).radius
    previous = None
    for da in (0.0, -0.02, -0.1, -0.3):
        zones = MeshZones.of(design, errors_from_mapping({"centre_distance": da}), TOL)
        assert zones.radius == pytest.approx(nominal - abs(da))
        fine, coarse = split_faces(shape, zones)
        assert len(coarse) == int(np.sum(bounds < zones.radius - ZONE_MARGIN))
        if previous is not None:
            assert len(coarse) <= previous
        previous = len(coarse)
    assert previous == 0
    # the shaft angle's reach: the tilt times the wheel's largest distance from x_n
    tilted = MeshZones.of(design, errors_from_mapping({"shaft_angle": -2.0}), TOL)
    assert nominal - 0.06 < tilted.radius < nominal - 0.04


@pytest.mark.proof  # 9-15 s: the default set keeps under 5 min
def test_zoned_check_equals_the_fine_check(sample, fine_mesh):
    """`check` of the STEP file (zoned) against the all-fine mesh: the same figures, far fewer
    triangles; a zoned mesh cannot be checked where it is coarse."""
    design, path, _ = sample
    zones = MeshZones.of(design, None, TOL)
    zoned = load_worm(path, TOL, zones)
    assert zoned.coarse_below == zones.limit
    assert len(zoned.faces) < 0.8 * len(fine_mesh.faces)
    above = np.hypot(*fine_mesh.vertices[:, :2].T) >= zones.radius
    mine = np.hypot(*zoned.vertices[:, :2].T) >= zones.radius
    assert above.sum() == mine.sum()  # the fine faces' triangulation is today's
    a, b = check(design, worm=fine_mesh), check(design, worm=path)
    assert a.passed and b.passed
    assert b.penetration_mm == pytest.approx(a.penetration_mm, abs=TOL / 2)
    assert b.volume_mm3 == a.volume_mm3 == 0.0
    play = 2 * (TOL / 2) / design.a / (math.pi / 180 / 3600)  # arcsec a TOL/2 offset opens
    assert np.allclose(b.step_backlash_arcsec, a.step_backlash_arcsec, atol=play)
    assert np.array_equal(b.flank_contacts, a.flank_contacts)
    with pytest.raises(ValueError, match="coarse below"):
        check(design, worm=zoned, steps=4, errors={"centre_distance": -0.1})


@pytest.mark.proof  # 5-18 s: the default set keeps under 5 min
def test_interference_in_the_groove_bottom_is_detected(sample, fine_mesh):
    """Rollers 0.3 mm too close reach the groove bottom: the zoned check meshes it finely and
    finds the interference the all-fine check finds."""
    design, path, _ = sample
    errors = {"centre_distance": -0.3}
    a = check(design, worm=fine_mesh, steps=24, errors=errors, processes=1)
    b = check(design, worm=path, steps=24, errors=errors, processes=1)
    assert a.interference and b.interference
    assert b.penetration_mm == pytest.approx(a.penetration_mm, abs=TOL / 2)
    assert b.volume_mm3 == pytest.approx(a.volume_mm3, rel=1e-6, abs=1e-9)


@pytest.mark.proof  # 10 s: the default set keeps under 5 min
def test_failed_verification_meshes_everything_finely(sample, fine_mesh, monkeypatch):
    """If the coarse nodes were not all below the radius, the whole worm is meshed finely."""
    from OCP.BRepTools import BRepTools

    design, _, shape = sample
    monkeypatch.setattr(mesh_zones, "_coarse_nodes_below", lambda coarse, zones: False)
    BRepTools.Clean_s(shape)
    out = zoned_tessellation(shape, TOL / 2, MeshZones.of(design, None, TOL))
    BRepTools.Clean_s(shape)
    assert out.coarse_faces == 0
    # the raw all-fine triangulation (the manifold of ``fine_mesh`` drops the 2 triangles of
    # the sewn worm that are degenerate in float32)
    from rollerworm.cad.tessellation import ANGULAR_DEFLECTION, tessellate

    _, reference = tessellate(shape, TOL / 2, ANGULAR_DEFLECTION)
    BRepTools.Clean_s(shape)
    assert len(out.triangles) == len(reference)
    assert 0 <= len(reference) - len(fine_mesh.faces) <= 4
