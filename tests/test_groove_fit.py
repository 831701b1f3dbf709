"""The groove's columns: the fit-error estimate, the bands it refines, and two designs of the
1,000-design run (``tests/run_cases.py``) that failed their audit (a flank 1.85 um off, a worm
inside out)."""

from __future__ import annotations

import numpy as np
import pytest
from run_cases import run_case

from rollerworm.cad import surfaces as sf
from rollerworm.cad.audit import audit_worm, distances_to_faces
from rollerworm.cad.worm import build_worm
from rollerworm.geometry import groove as G
from rollerworm.geometry.envelope import FLANKS
from rollerworm.geometry.limits import limit_line
from rollerworm.geometry.params import load_params, params_from_mapping
from rollerworm.geometry.rules import resolve

RAISED = run_case(999)
"""Near one worm end its floor rises 1.8 mm over the limit line within four columns; with 25
columns its sewn flank lay 1.85 um off eq. (22) (a = 144.973, Z1 = 2, Z2 = 19, R = 8.944)."""

INSIDE_OUT = run_case(434)
"""OCCT's classifier of the point at infinity called it inside out (a = 106.803, Z1 = 1)."""


def test_the_midpoint_cubic_is_exact_for_cubics_and_fourth_order_otherwise():
    t = np.linspace(0.0, 1.0, 9)
    mid = 0.5 * (t[1:] + t[:-1])
    cubic = lambda x: 2 - x + 3 * x**2 - 5 * x**3  # noqa: E731
    got = G.midpoint_cubic(cubic(t)[:, None])[:, 0]
    np.testing.assert_allclose(got, cubic(mid), rtol=0, atol=1e-14)
    # an inner interval's error is 3 h^4 f''''/128 (Lagrange's remainder at the middle):
    # for exp, f'''' = exp at the interval, so the error over h^4 tends to 3/128 exp(mid)
    for n in (17, 33):
        t = np.linspace(0.0, 1.0, n)
        h = t[1] - t[0]
        mid = 0.5 * (t[1:] + t[:-1])
        err = (np.exp(mid) - G.midpoint_cubic(np.exp(t)[:, None])[:, 0])[1:-1]
        np.testing.assert_allclose(err / h**4, 3 / 128 * np.exp(mid[1:-1]), rtol=0.02)


def _band(design, k, columns):
    """Band ``k``'s ``columns`` columns and interval middles, and the rows there."""
    edges = G.band_edges(design, (-design.worm_length / 2, design.worm_length / 2))
    phi = np.linspace(edges[k], edges[k + 1], 2 * columns - 1)
    return phi, G.u_rows(design, design.envelope.i21 * phi)


def _face_error_in_the_working_length(design, phi, u):
    """The worm's own fit (a B-spline face through the band's flank grid) against eq. (22)
    at the middles of the intervals, where u >= u_min: the largest distance, mm."""
    env = design.envelope
    worst = 0.0
    for flank in FLANKS:
        face = sf.bspline_face(env.flank_points(u[:, ::2], phi[None, ::2], flank))
        mids = env.flank_points(u[:, 1::2], phi[None, 1::2], flank)
        dist = distances_to_faces(face, mids.reshape(-1, 3)).reshape(mids.shape[:2])
        worst = max(worst, float(dist[u[:, 1::2] >= design.u_min].max()))
    return worst


def test_the_estimate_flags_the_band_whose_faces_miss_the_flank():
    # second method: the faces themselves. Measured: with 25 columns the estimate is 3.1 um
    # and the face 79 um off in the working length (its last interval, where the floor's bend
    # lies within one column); with 49, 0.48 um and 0.62 um. Near that bend the estimate is
    # low (the global interpolation rings), so it decides on a tenth of the audit's bound
    design = resolve(params_from_mapping(RAISED))
    coarse, fine = _band(design, 3, G.N_PHI), _band(design, 3, 2 * G.N_PHI - 1)
    assert G.fit_error(design, {}, *coarse) > 10 * G.FIT_TOLERANCE
    assert _face_error_in_the_working_length(design, *coarse) > 10e-3
    assert _face_error_in_the_working_length(design, *fine) < 1e-3
    # a band of the sample: estimate and faces both far inside the tolerance
    sample = resolve(load_params("samples/paper-a75-z20.toml"))
    band = _band(sample, 0, G.N_PHI)
    assert G.fit_error(sample, {}, *band) < G.FIT_TOLERANCE
    assert _face_error_in_the_working_length(sample, *band) < G.FIT_TOLERANCE


def test_bands_are_refined_only_where_the_fit_needs_it():
    sample = resolve(load_params("samples/paper-a75-z20.toml"))
    assert {len(p) for g in G.section_grooves(sample) for p in g.phi1} == {G.N_PHI}
    design = resolve(params_from_mapping(RAISED))
    (groove,) = G.section_grooves(design)
    widths = [len(p) for p in groove.phi1]
    assert widths == [G.N_PHI, G.N_PHI, 2 * G.N_PHI - 1, 2 * G.N_PHI - 1]
    # the refined band's columns hold the unrefined ones (every second), and the bands still
    # share their end columns exactly
    phi, _ = _band(design, 3, G.N_PHI)
    np.testing.assert_array_equal(groove.phi1[3][::2], phi[::2])
    for a, b in zip(groove.phi1, groove.phi1[1:], strict=False):
        assert a[-1] == b[0]
    for k in range(3):
        np.testing.assert_array_equal(groove.flanks[k]["A"][:, -1], groove.flanks[k + 1]["A"][:, 0])


def test_a_limit_line_from_a_height_is_the_whole_scans_above_it():
    design = resolve(params_from_mapping(RAISED))
    phi2 = np.linspace(-0.9, 0.9, 61)
    cut = design.u_min - 1.0
    whole = limit_line(design, phi2, "A", n_u=801)
    part = limit_line(design, phi2, "A", n_u=801, u_from=cut)
    above = whole > cut
    assert above.sum() >= 5 and (whole < cut).sum() >= 5  # the line crosses the cut
    np.testing.assert_array_equal(part[above], whole[above])
    assert np.isnan(part[whole < cut - design.u_max / 800]).all()
    # flank B of this drive has no limit line: none either way
    assert np.isnan(limit_line(design, phi2, "B", n_u=801, u_from=cut)).all()
    assert np.isnan(limit_line(design, phi2, "B", n_u=801)).all()


@pytest.mark.proof  # 10 s
def test_the_design_whose_floor_rises_sharply_builds_within_its_audit():
    design = resolve(params_from_mapping(RAISED))
    worm = build_worm(design)
    assert worm.construction == "assembled from its faces"
    report = audit_worm(design, worm.shape, flank_points=300, seed=2026 + 999)
    assert report.passed, report.failures
    # 0.09 um measured (1.85 um with 25 columns in every band)
    assert report.max_flank_deviation_mm < 0.3e-3


@pytest.mark.proof  # 15 s
def test_the_worm_that_came_out_inside_out_is_outward_in_memory_and_in_its_step_file():
    from OCP.BRepClass3d import BRepClass3d_SolidClassifier
    from OCP.TopAbs import TopAbs_OUT, TopAbs_SOLID
    from OCP.TopoDS import TopoDS

    design = resolve(params_from_mapping(INSIDE_OUT))
    worm = build_worm(design)
    (solid,) = sf.subshapes(worm.shape, TopAbs_SOLID)
    assert sf.volume(worm.shape) > 6e5  # -612,119 mm^3 before
    assert sf.faces_up(worm.shape, design.worm_length / 2)
    assert not sf.faces_up(worm.shape, -design.worm_length / 2)  # the bottom faces -z
    # the classifier that OrientClosedSolid and the STEP reader's ShapeFix use gets it right
    # now that the top end plane's faces come first (it said IN before)
    classifier = BRepClass3d_SolidClassifier(TopoDS.Solid_s(solid))
    classifier.PerformInfinitePoint(1e-7)
    assert classifier.State() == TopAbs_OUT
    report = audit_worm(design, worm.shape, flank_points=50, step=True)
    assert report.passed, report.failures
    assert report.step_volume_mm3 == pytest.approx(sf.volume(worm.shape), rel=1e-9)


def test_the_nearest_approach_between_samples_is_the_parabolas_vertex():
    from rollerworm.geometry.limits import _smallest

    t = np.linspace(-1.0, 1.0, 21)
    centre = np.array([0.0137, -0.31, 1.2])  # the last one's minimum lies past the samples
    d = 3.0 * (t[None, :] - centre[:, None]) ** 2 - 0.5
    got = _smallest(d)
    np.testing.assert_allclose(got[:2], -0.5, rtol=0, atol=1e-12)  # a quadratic: exact
    assert got[2] == d[2].min()  # at the end sample: no parabola
    # undefined neighbours (inf) leave the least sample
    d[0, 11] = np.inf
    assert _smallest(d[:1])[0] == np.min(d[0])


def test_sewing_turns_a_shell_outward_by_its_top_plane():
    from OCP.TopAbs import TopAbs_FACE

    cylinder = sf.cylinder_z(3.0, -1.0, 2.0)
    faces = sf.subshapes(cylinder, TopAbs_FACE)
    exact = np.pi * 9.0 * 3.0
    for given in (faces, [f.Reversed() for f in faces]):
        solid = sf.sew_solid(given, what="the cylinder", top_z=2.0)
        assert sf.volume(solid) == pytest.approx(exact, rel=1e-9)
        assert sf.faces_up(solid, 2.0) and not sf.faces_up(solid, -1.0)
    with pytest.raises(Exception, match="no face of the shape lies on the plane z = 1 mm"):
        sf.faces_up(cylinder, 1.0)
