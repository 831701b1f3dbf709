"""The worm assembled from its faces (``cad/worm_faces.py``), against independent results.

* the numpy B-spline patch against OCCT's own evaluation of the same surface;
* the patch orientation against OCCT's sewing and ``OrientClosedSolid``;
* a trim with a known answer: a flat square cut by a cylinder is the square less four circle
  segments (area in closed form), its trim curves on the circle;
* the sewn worm of every sample against the Boolean cut of the same blank by the same groove
  (volume and area; measured 1e-9 to 5e-9 apart), one valid solid, BRepCheck and CheckerSI
  clean (CheckerSI in the proof set: it takes a minute a worm), its groove faces the very
  surfaces of the groove (the flank unchanged: 0 um).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from cad_samples import boolean_worm, built
from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_BSplineSurface
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopoDS import TopoDS

from rollerworm.cad import surfaces as sf
from rollerworm.cad import trim as tr
from rollerworm.cad import worm as cad_worm
from rollerworm.cad import worm_faces as wf
from rollerworm.cad.audit import self_intersects
from rollerworm.cad.patch import orient
from rollerworm.geometry.errors import InternalError
from rollerworm.geometry.groove import sample_groove
from rollerworm.geometry.meridian import FaceKind, Meridian, chamfered_tube
from rollerworm.parallel.blas import one_blas_thread
from rollerworm.parallel.processes import PROCESSES_ENV

ALL = ["paper-a75-z20", "left-hand", "split", "z1-2", "a110-z30-r9"]


def _groove(name):
    d, _ = built(name)
    z_range, offsets = d.sections()[0]
    return d, cad_worm.groove_faces(sample_groove(d, offsets, z_range))


def test_the_numpy_patch_is_occts_surface():
    _, faces = _groove("paper-a75-z20")
    rng = np.random.default_rng(7)
    for face in faces[3:12]:
        patch = wf.patch_of(face)
        surface = BRep_Tool.Surface_s(face)
        s0, s1, t0, t1 = patch.bounds
        s, t = rng.uniform(s0, s1, 20), rng.uniform(t0, t1, 20)
        P, Ps, Pt = patch.derivatives(s, t)
        for k in range(20):
            from OCP.gp import gp_Pnt, gp_Vec

            p, du, dv = gp_Pnt(), gp_Vec(), gp_Vec()
            surface.D1(float(s[k]), float(t[k]), p, du, dv)
            assert np.allclose(P[k], p.Coord(), atol=1e-10)
            assert np.allclose(Ps[k], du.Coord(), atol=1e-8)
            assert np.allclose(Pt[k], dv.Coord(), atol=1e-8)
        assert np.allclose(patch.points(s, t), P)


@pytest.mark.parametrize("name", ["paper-a75-z20", "left-hand"])
def test_patch_orientation_agrees_with_occts_sewing(name):
    _, faces = _groove(name)
    patches = [wf.patch_of(f) for f in faces]
    signs = orient(patches)
    solid = sf.sew_solid(faces)  # sewn, then BRepLib.OrientClosedSolid
    centres = np.array([p.points(np.array([0.5]), np.array([0.5]))[0] for p in patches])
    seen = 0
    for f in sf.subshapes(solid, TopAbs_FACE):
        f = TopoDS.Face_s(f)
        q = np.array(BRep_Tool.Surface_s(f).Value(0.5, 0.5).Coord())
        j = int(np.linalg.norm(centres - q, axis=1).argmin())
        assert signs[j] == (-1.0 if f.Orientation() == TopAbs_REVERSED else 1.0)
        seen += 1
    assert seen == len(faces)


def test_a_patch_whose_parameters_are_swapped_gets_the_opposite_sign():
    # swapping s and t reverses the natural normal dS/ds x dS/dt; the order of the patches
    # is no part of the answer
    _, faces = _groove("paper-a75-z20")
    patches = [wf.patch_of(f) for f in faces]
    signs = orient(patches)
    swapped = {0, 5, len(patches) - 1}
    flipped = [
        replace(
            p,
            poles=p.poles.transpose(1, 0, 2),
            s_knots=p.t_knots,
            t_knots=p.s_knots,
            s_degree=p.t_degree,
            t_degree=p.s_degree,
        )
        if j in swapped
        else p
        for j, p in enumerate(patches)
    ]
    assert orient(flipped[::-1])[::-1] == tuple(
        -s if j in swapped else s for j, s in enumerate(signs)
    )


def test_every_patch_is_trimmed_once_however_the_tasks_are_shared(monkeypatch):
    # more patches than the queue has tasks: task k trims the patches k, k + n, ..
    d, faces = _groove("paper-a75-z20")
    patches = [wf.patch_of(f) for f in faces]
    m = cad_worm._meridian(d, d.sections()[0][0])
    monkeypatch.setenv(PROCESSES_ENV, "2")
    signs, trims = wf._oriented_trims(patches, m)  # two processes, a task a patch
    assert signs == orient(patches)
    monkeypatch.setattr(wf.fork, "MAX_TASKS", 10)
    queue = wf.fork.task_queue(10)
    try:
        with one_blas_thread():  # as the two processes trim: BLAS's threads move the last bit
            done = wf._trim_claimed(queue, patches, m)  # this process alone
    finally:
        queue.close()
    assert sorted(done) == list(range(len(patches)))
    for j, cut in enumerate(trims):
        assert (cut.whole, len(cut.rings)) == (done[j].whole, len(done[j].rings))
        for ring, again in zip(cut.rings, done[j].rings, strict=True):
            assert all(np.array_equal(a.st, b.st) for a, b in zip(ring, again, strict=True))


def _flat_square_face(half: float):
    """A planar bicubic B-spline face z = 0 over [-half, half]^2 (grid interpolated)."""
    x = np.linspace(-half, half, 9)
    grid = np.stack([*np.meshgrid(x, x, indexing="ij"), np.zeros((9, 9))], -1)
    return sf.bspline_face(grid)


def test_a_flat_square_trimmed_by_a_cylinder_is_the_square_less_four_segments():
    half, radius = 10.0, 12.0
    face = _flat_square_face(half)
    patch = wf.patch_of(face)
    m = Meridian(tuple(chamfered_tube(radius, 0.0, -5.0, 5.0, 0.0)))
    cut = tr.trim(patch, m, 9, 9)
    assert not cut.whole and len(cut.rings) == 1
    ring = cut.rings[0]
    arcs = [run for run in ring if run.side is None]
    assert len(arcs) == 4 and {m.kind(run.label) for run in arcs} == {FaceKind.CYLINDER}
    for run in arcs:
        assert np.abs(np.hypot(run.xyz[:, 0], run.xyz[:, 1]) - radius).max() < 1e-10
        assert np.abs(run.xyz[:, 2]).max() < 1e-12
    surface = BRep_Tool.Surface_s(face)
    trimmed = wf.trimmed_face(surface, ring)
    segment = radius**2 * math.acos(half / radius) - half * math.sqrt(radius**2 - half**2)
    expected = math.pi * radius**2 - 4 * segment  # the disk less the four corner segments
    # the trim curves lie within TOLERANCE of the circle: the area within that strip
    arcs_length = 4 * radius * 2 * (math.pi / 4 - math.acos(half / radius))
    assert sf.area(trimmed) == pytest.approx(expected, abs=tr.TOLERANCE * arcs_length)


def test_a_square_inside_the_blank_is_kept_whole_and_one_outside_is_dropped():
    patch = wf.patch_of(_flat_square_face(5.0))
    assert tr.trim(patch, Meridian(tuple(chamfered_tube(12.0, 0.0, -5.0, 5.0, 0.0))), 9, 9).whole
    away = tr.trim(patch, Meridian(tuple(chamfered_tube(12.0, 0.0, 1.0, 5.0, 0.0))), 9, 9)
    assert not away.whole and not away.rings


def _same_as_the_cut(name, self_intersection=False):
    d, model = built(name)
    worm = model.worm_solid
    assert worm.construction.startswith("assembled from its faces")
    assert "Boolean cut of the blank" not in worm.construction
    assert sf.is_valid(worm.shape)
    reference = boolean_worm(d).shape
    assert sf.volume(worm.shape) == pytest.approx(sf.volume(reference), rel=1e-6)
    assert sf.area(worm.shape) == pytest.approx(sf.area(reference), rel=1e-6)
    if self_intersection:  # 50 to 160 s a worm (OCCT intersects every pair of faces)
        assert not self_intersects(worm.shape)
    # every B-spline face of the worm lies on one of the groove's surfaces, unchanged
    groove = {}
    for z_range, offsets in d.sections():
        for face in cad_worm.groove_faces(sample_groove(d, offsets, z_range)):
            p = wf.patch_of(face)
            groove[p.poles.shape] = groove.get(p.poles.shape, []) + [p.poles]
    n_bspline = 0
    for f in sf.subshapes(worm.shape, TopAbs_FACE):
        surface = BRep_Tool.Surface_s(TopoDS.Face_s(f))
        if not isinstance(surface, Geom_BSplineSurface):
            continue
        n_bspline += 1
        poles = wf.patch_of(TopoDS.Face_s(f)).poles
        best = min(np.abs(_turned_back(poles, q, d.z1)).max() for q in groove.get(poles.shape, []))
        assert best < 1e-9
    assert n_bspline > 0


def _turned_back(poles, reference, starts):
    """Smallest pole difference between ``poles`` and ``reference`` turned by any start."""
    best = None
    for k in range(starts):
        a = 2 * math.pi * k / starts
        rot = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
        diff = poles - reference @ rot.T
        if best is None or np.abs(diff).max() < np.abs(best).max():
            best = diff
    return best


def test_the_sample_worm_is_sewn_from_its_faces_and_equals_the_boolean_cut():
    _same_as_the_cut("paper-a75-z20")


@pytest.mark.proof
@pytest.mark.parametrize("name", ALL[1:])
def test_every_sample_worm_is_sewn_from_its_faces_and_equals_the_boolean_cut(name):
    _same_as_the_cut(name)


@pytest.mark.proof
@pytest.mark.parametrize("name", ["paper-a75-z20", "split"])
def test_the_sewn_worm_does_not_intersect_itself(name):
    """BOPAlgo_CheckerSI finds no self-intersection (single and split layout; the other
    samples measured clean once, docs/model.md section 15)."""
    _same_as_the_cut(name, self_intersection=True)


def test_a_failed_assembly_falls_back_to_the_boolean_cut_and_says_so(monkeypatch):
    d, _ = built("paper-a75-z20")

    def fail(*args):
        raise InternalError("forced for the test")

    monkeypatch.setattr(cad_worm, "section_solid", fail)
    worm = cad_worm.build_worm(d)
    assert worm.construction.startswith("Boolean cut of the blank by the groove (groove continued")
    assert worm.construction.endswith(
        "after assembled from its faces: forced for the test; "
        "assembled from its faces (groove continued 1.7 deg, 25 columns): forced for the test; "
        "assembled from its faces (groove continued 2.9 deg, 25 columns): forced for the test"
    )
    assert sf.is_valid(worm.shape)


def test_no_edge_of_the_sewn_worm_is_looser_than_the_sewing_tolerance():
    _, model = built("paper-a75-z20")
    assert sf.max_tolerance(model.worm_solid.shape) <= sf.SEW_TOLERANCE
