"""Undercut (first-kind limit line), regularity of the sample, thread land, mesh count."""

import math

import numpy as np
import pytest
from conftest import SAMPLE
from run_cases import run_case

from rollerworm.geometry import limits, meshing
from rollerworm.geometry.errors import DesignError
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve


def _numeric_normal_sign(env, u, phi2, flank, h=1e-5):
    """Sign of (r_u x r_phi1) . n with r_u, r_phi1 by central differences (second method)."""
    p1 = phi2 / env.i21
    r_u = (env.flank_points(u + h, p1, flank) - env.flank_points(u - h, p1, flank)) / (2 * h)
    r_p = (env.flank_points(u, p1 + h, flank) - env.flank_points(u, p1 - h, flank)) / (2 * h)
    return np.sign(np.einsum("...i,...i", np.cross(r_u, r_p), env.flank_normals(u, p1, flank)))


@pytest.mark.parametrize("flank, phi2_deg", [("A", 0), ("A", 20), ("A", 40), ("B", 0), ("B", 10)])
def test_limit_line_is_where_finite_difference_normal_flips(sample_design, flank, phi2_deg):
    env = sample_design.envelope
    lim = limits.limit_line(sample_design, [math.radians(phi2_deg)], flank)[0]
    below = _numeric_normal_sign(env, lim - 0.02, math.radians(phi2_deg), flank)
    above = _numeric_normal_sign(env, lim + 0.02, math.radians(phi2_deg), flank)
    assert below == -above


@pytest.mark.parametrize("phi2_deg, notes_u", [(0, 4.0), (20, 7.5), (40, 10.8)])
def test_flank_a_undercut_zone_matches_the_documented_values(sample_design, phi2_deg, notes_u):
    """docs/model.md section 5: flank A singular below about 4 / 7.5 / 10.8 mm.

    At phi2 = 0 / 20 / 40 deg.

    The exact first-kind line lies within 20 % below those rounded figures (3.55, 6.13, 9.22 mm):
    singular at 0.8 x the figure, regular from 1.2 x the figure up, on a grid of u.
    """
    phi1 = math.radians(phi2_deg) / sample_design.i21
    s_low = limits.signed_regularity(sample_design, np.linspace(0.5, 0.8 * notes_u, 20), phi1, "A")
    s_high = limits.signed_regularity(sample_design, np.linspace(1.2 * notes_u, 20, 40), phi1, "A")
    assert s_low.min() < 0 and s_low[-1] < 0
    assert s_high.min() > 0
    lim = limits.limit_line(sample_design, [math.radians(phi2_deg)], "A")[0]
    assert 0.8 * notes_u < lim < notes_u


def test_flank_a_limit_line_rises_with_wheel_angle(sample_design):
    lim = limits.limit_line(sample_design, np.radians([0, 10, 20, 30, 40]), "A")
    assert np.all(np.diff(lim) > 0)


def test_flank_b_is_singular_only_below_4_mm_around_minus10_to_20_deg(sample_design):
    phi2 = np.radians(np.arange(-40, 41, 2))
    lim = limits.limit_line(sample_design, phi2, "B")
    inside = (phi2 >= math.radians(-10)) & (phi2 <= math.radians(20))
    assert np.all(lim[inside] > 1.0)  # singular somewhere at small u there
    assert np.nanmax(lim) < 4.0  # never above 4 mm
    assert np.all(np.isnan(lim[phi2 <= math.radians(-20)]))  # regular everywhere further out


def test_sample_is_regular_over_its_whole_working_zone(sample_design):
    zone = meshing.working_zone(sample_design, n_phi2=361, n_u=61)
    for flank in "AB":
        act = zone.active[flank]
        assert act.sum() > 1000
        s = limits.signed_regularity(
            sample_design, zone.u[None, :], zone.phi2[:, None] / sample_design.i21, flank
        )
        # |r_u x r_phi| / (|r_u| |r_phi|) bounded away from 0 (the singular line has 0)
        assert s[act].min() > 0.2
    assert limits.undercut_margin(sample_design) > 1.0


def _roller_frame(env, pts, phi1, phi2):
    """Inverse of Envelope.to_worm for the right-hand model."""
    c1, s1, c2, s2 = np.cos(phi1), np.sin(phi1), np.cos(phi2), np.sin(phi2)
    xn = pts[..., 0] * c1 + pts[..., 1] * s1
    yn = -pts[..., 0] * s1 + pts[..., 1] * c1
    x = env.a - xn
    return np.stack([x * c2 + pts[..., 2] * s2 - env.a, -x * s2 + pts[..., 2] * c2, yn], -1)


def _deepest_roller_intrusion(d, pts, n_sweep=4001, u_from=None):
    """Second method for 'no roller cuts the flank': sweep the physical roller body (from
    ``u_from``, default ``u_min``) of every worm start over the whole mesh and return, per
    point, how deep it ever lies inside it, mm. The generating roller itself only touches its
    point (depth ~0)."""
    if len(pts) > 2000:
        return np.concatenate(
            [
                _deepest_roller_intrusion(d, p, n_sweep, u_from)
                for p in np.array_split(pts, len(pts) // 2000 + 1)
            ]
        )
    u_from = d.u_min if u_from is None else u_from
    env = d.envelope
    sweep = np.linspace(-meshing.reach_angle(d), meshing.reach_angle(d), n_sweep)
    pts = pts * np.array([1.0, 1.0, d.hand])  # the right-hand model's frame
    depth = np.full(len(pts), -np.inf)
    for k in range(d.z1):
        c, s = math.cos(2 * math.pi * k / d.z1), math.sin(2 * math.pi * k / d.z1)
        turned = np.stack(
            [c * pts[:, 0] + s * pts[:, 1], -s * pts[:, 0] + c * pts[:, 1], pts[:, 2]], -1
        )  # into the frame of start k
        q = _roller_frame(env, turned[None], sweep[:, None] / env.i21, sweep[:, None])
        on_roller = (q[..., 2] >= u_from) & (q[..., 2] <= d.u_max)
        depth = np.maximum(
            depth, np.where(on_roller, d.R - np.hypot(q[..., 0], q[..., 1]), -np.inf).max(0)
        )
    return depth


def test_no_working_flank_point_is_cut_away_by_the_roller_elsewhere(sample_design):
    """No undercut: no active flank point ever lies inside the roller (beyond 1e-6 mm)."""
    zone = meshing.working_zone(sample_design, n_phi2=61, n_u=15)
    for flank in "AB":
        pts = zone.points[flank][zone.active[flank]]
        assert _deepest_roller_intrusion(sample_design, pts).max() < 1e-6


CUT_THROUGH = dict(
    centre_distance=131.174,
    worm_starts=3,
    roller_count=32,
    roller_radius=9.774,
    throat_coefficient=0.153,
    hand="left",
)  # found by the random-design run


def test_worm_ends_before_the_neighbouring_pass_cuts_through_the_thread_below_the_tip():
    """Three starts, R / a = 0.075: near the worm ends a roller of the next start cuts into the
    flank below the tip although the tip land is wide. The worm must end before that: every
    working flank point of the resolved worm stays outside every roller position, while the
    61 mm worm the tip-land rule alone allowed has points cut by over 0.1 mm."""
    from rollerworm.geometry.errors import DesignError
    from rollerworm.geometry.params import params_from_mapping

    d = resolve(params_from_mapping(CUT_THROUGH))
    assert limits.min_tip_land(d.with_length(61.0)) > d.min_thread_land
    for design, worst in ((d, None), (d.with_length(61.0), 0.1)):
        zone = meshing.working_zone(design, n_phi2=241, n_u=21)
        pts = np.concatenate([zone.points[f][zone.active[f]] for f in "AB"])
        depth = _deepest_roller_intrusion(design, pts, n_sweep=2001)
        if worst is None:
            assert depth.max() < 1e-6
        else:
            assert depth.max() > worst
    with pytest.raises(DesignError) as err:
        resolve(params_from_mapping(dict(CUT_THROUGH, worm_length=61.0), {"worm_length"}))
    assert err.value.parameter == "worm_length" and "cut through" in str(err.value)


GRAZING = 388
"""Case of the 1,000-design run (a = 179.89, Z1 = 3, R = 16.016): near the worm ends the
neighbouring grooves graze."""


@pytest.mark.proof  # 6 s: the dense second method
def test_the_worm_ends_before_the_neighbouring_grooves_meet_where_they_graze():
    """The CAD groove's roller (lengthened END_MARGIN R) of the other passes, swept at 4,001
    positions against its flank from that end up (a grid 2 x denser than the rule's): no
    point inside the resolved worm lies in it, while the worm the coarse pass alone allowed
    (69.737 mm) has points in it near its ends, where its grooves could not be sewn."""
    from rollerworm.geometry.envelope import FLANKS
    from rollerworm.geometry.params import params_from_mapping

    d = resolve(params_from_mapping(run_case(GRAZING)))
    u_lo = d.u_min - limits.END_MARGIN * d.R
    old_half = 69.737 / 2
    assert d.worm_length / 2 < old_half - 1.0  # 67.500 mm
    reach = meshing.reach_angle(d)
    phi2 = np.linspace(-reach, reach, 961)
    u = np.linspace(u_lo, d.u_max, 121)
    deepest = {}
    for flank in FLANKS:
        pts = d.envelope.flank_points(u[None, :], phi2[:, None] / d.envelope.i21, flank)
        pts = pts.reshape(-1, 3)
        keep = (
            (np.hypot(pts[:, 0], pts[:, 1]) <= d.tip_radius)
            & (np.abs(pts[:, 2]) >= d.worm_length / 2 - 3.0)
            & (np.abs(pts[:, 2]) <= old_half)
        )
        pts = pts[keep]
        depth = _deepest_roller_intrusion(d, pts, n_sweep=4001, u_from=u_lo)
        # the generating roller touches its own point: depth ~0 (within the sweep's spacing)
        inside = np.abs(pts[:, 2]) <= d.worm_length / 2
        deepest[flank] = (depth[inside].max(), depth[~inside].max())
    # measured: 6e-14 mm inside (the generating roller's touch), 6.9 um beyond it on flank B
    assert max(inner for inner, _ in deepest.values()) < 1e-6
    assert max(outer for _, outer in deepest.values()) > 3e-3


def test_thread_land_of_sample_matches_pitch_minus_groove_width_at_centre(sample_design):
    """At the worm centre the land is about the pitch 2 pi a / Z2 less the groove's tip width."""
    z_mid, land = limits.tip_land_profile(sample_design)
    centre = land[np.argmin(np.abs(z_mid))]
    assert 0 < centre < sample_design.axial_pitch - 2 * sample_design.R + 1.0
    assert limits.min_tip_land(sample_design) >= sample_design.min_thread_land


def test_pointed_thread_near_the_ends_sets_the_worm_length():
    """a = 75, R = 7, Z2 = 30: the land shrinks towards the worm ends (docs/model.md section 6); the
    length rule stops the worm where it reaches min_thread_land, an explicit longer worm is
    refused naming worm_length."""
    from rollerworm.geometry.errors import DesignError

    keys = ["roller_count=30", "min_roller_gap=0", "min_thread_land=0.5"]
    d = resolve(load_params(SAMPLE, keys))
    z_mid, land = limits.tip_land_profile(d)
    centre = land[np.argmin(np.abs(z_mid))]
    assert centre > 1.0
    assert limits.min_tip_land(d) == pytest.approx(0.5, abs=0.1)
    assert d.worm_length < 2.5 * d.axial_pitch
    with pytest.raises(DesignError) as err:
        resolve(load_params(SAMPLE, keys + ["worm_length=60"]))
    assert err.value.parameter == "worm_length" and "pointed thread" in str(err.value)


SMALL = [
    "centre_distance=40.0",
    "roller_count=15",
    "roller_radius=2.27",
    "throat_coefficient=0.1",
]  # a drive the random-design run found (issue 6)


def test_worm_ends_before_roller_ends_meet_the_undercut_below_the_working_zone():
    """Small drive: flank A's limit line rises above u_min at phi2 > 25 deg, where the
    roller end is still inside the blank; the worm must end before the roller gets there."""
    from rollerworm.geometry.errors import DesignError

    d = resolve(load_params(SAMPLE, SMALL))
    env, R = d.envelope, d.R
    lim = limits.limit_line(d, np.radians([20.0, 30.0]), "A", n_u=801)
    assert lim[0] < d.u_min < lim[1]  # the body dips below the line only at the larger angle
    # independent: the roller end rim (u = u_min) at 30 deg has points inside the tip radius,
    # the nearest at |z1| = a sin(30 deg) - R cos(...) -- it must lie beyond the worm end
    ring = np.linspace(0, 2 * math.pi, 721)
    rim = np.stack([R * np.cos(ring), R * np.sin(ring), np.full_like(ring, d.u_min)], -1)
    p = env.to_worm(rim, math.radians(30.0) / env.i21, math.radians(30.0))
    inside = np.hypot(p[:, 0], p[:, 1]) < d.tip_radius
    assert inside.any() and np.abs(p[inside, 2]).min() > d.worm_length / 2
    # and the worm is not shorter than needed: the nearest such rim point over all wheel
    # angles whose limit line is above u_min, less the 0.5 mm end margin
    nearest = np.inf
    for p2 in np.radians(np.linspace(-40.0, 40.0, 801)):
        lines = [limits.limit_line(d, [p2], f, n_u=801)[0] for f in ("A", "B")]
        if not np.nanmax(lines + [-np.inf]) + limits.FOLD_MARGIN * R > d.u_min:
            continue
        q = env.to_worm(rim, p2 / env.i21, p2)
        ins = np.hypot(q[:, 0], q[:, 1]) < d.tip_radius
        if ins.any():
            nearest = min(nearest, float(np.abs(q[ins, 2]).min()))
    assert nearest - 0.5 - 0.3 <= d.worm_length / 2 < nearest
    with pytest.raises(DesignError) as err:
        resolve(load_params(SAMPLE, SMALL + ["worm_length=40"]))
    assert err.value.parameter == "worm_length" and "roller end" in str(err.value)


def test_no_land_anywhere_is_refused_naming_roller_radius():
    from rollerworm.geometry.errors import DesignError

    with pytest.raises(DesignError) as err:
        resolve(load_params(SAMPLE, ["roller_count=32", "min_roller_gap=0"]))
    assert err.value.parameter == "roller_radius" and "thread" in str(err.value)


def _count_by_root_finding(d, phi1):
    """Second method for rollers in mesh: find contact angles on each roller by bisection of
    the meshing function (no closed form), then test the points against the blank."""
    env = d.envelope
    u = np.linspace(d.u_min, d.u_max, 200)
    n = 0
    for j in range(d.z2):
        phi2 = env.wheel_angle(phi1, j, d.z2)
        touching = False
        for lo0, hi0 in ((-np.pi / 2 + 1e-9, np.pi / 2), (np.pi / 2, 3 * np.pi / 2 - 1e-9)):
            th_lo, th_hi = np.full_like(u, lo0), np.full_like(u, hi0)
            f_lo = env.meshing_function(u, th_lo, phi2)
            for _ in range(60):
                mid = (th_lo + th_hi) / 2
                f_mid = env.meshing_function(u, mid, phi2)
                left = np.sign(f_mid) == np.sign(f_lo)
                th_lo, f_lo = np.where(left, mid, th_lo), np.where(left, f_mid, f_lo)
                th_hi = np.where(left, th_hi, mid)
            p = env.to_worm(env.roller_point(th_lo, u), phi1, phi2)
            rho = np.hypot(p[:, 0], p[:, 1])
            inside = (rho <= d.tip_radius) & (np.abs(p[:, 2]) <= d.worm_length / 2)
            touching |= bool(np.any(inside[1:] & inside[:-1]))
        n += touching
    return n


def test_rollers_in_mesh_agree_with_root_finding_count(sample_design):
    phi1 = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    fast = meshing.rollers_in_mesh(sample_design, phi1).any(-1).sum(-1)
    assert [_count_by_root_finding(sample_design, p) for p in phi1] == list(fast)


def test_paper_five_pairs_claim_for_the_sample(sample_design):
    """The paper claims 5 pairs; with our tip radius (r1 + R/2) and reach-limited worm the
    sample alternates between 4 and 5 rollers in mesh over a pitch."""
    count = meshing.rollers_in_mesh_over_pitch(sample_design)
    assert (count.min, count.max) == (4, 5)
    # a taller tooth (tip radius r1 + R) reaches further: 5 or 6
    taller = resolve(load_params(SAMPLE, ["worm_tip_radius=19"]))
    assert meshing.rollers_in_mesh_over_pitch(taller).max >= 5


def test_other_starts_are_the_first_groove_rotated():
    d = resolve(load_params(SAMPLE, ["worm_starts=2", "roller_count=40", "roller_radius=4"]))
    env = d.envelope
    u = np.linspace(d.u_min, d.u_max, 7)
    phi1 = 0.3
    for j in (1, 3):
        p = env.contact_point(u, phi1, env.wheel_angle(phi1, j, d.z2), "A")
        shift = 2 * np.pi * j / d.z1
        q = env.flank_points(u, phi1 + shift, "A")
        c, s = np.cos(-shift), np.sin(-shift)
        q = np.stack([c * q[:, 0] - s * q[:, 1], s * q[:, 0] + c * q[:, 1], q[:, 2]], -1)
        assert np.allclose(p, q, atol=1e-9)


def test_second_kind_line_satisfies_both_conditions(sample_design):
    """On u = a i21 sin(phi2) the contact satisfies Phi = 0 and Phi_t (eq. 24) = 0."""
    env = sample_design.envelope
    phi2 = np.radians(np.linspace(5, 60, 12))
    u = limits.second_kind_line(sample_design, phi2)
    found = 0
    for flank in "AB":
        th = env.theta(u, phi2, flank)
        phi_t = u * np.cos(th) * np.sin(phi2) + u * np.sin(th) * np.cos(phi2)
        found += np.sum(np.abs(phi_t) < 1e-9)
        assert np.abs(env.meshing_function(u, th, phi2)).max() < 1e-12
    assert found == 2 * phi2.size  # both flanks: theta_B = theta_A + pi
    assert limits.second_kind_in_zone(sample_design) is False


def _fewest_on_a_flank(design, steps=499, n_u=251):
    """Fewest rollers on either flank over a pitch, sampled finer than the rule (odd steps)."""
    phi1 = np.linspace(0.0, 2 * np.pi / design.z1, steps, endpoint=False)
    lines = meshing.contact_lines(design, phi1, n_u)
    return min(
        int(
            np.any(lines[f]["active"][..., 1:] & lines[f]["active"][..., :-1], axis=-1)
            .sum(-1)
            .min()
        )
        for f in ("A", "B")
    )


@pytest.mark.parametrize("length", [5.0, 12.0, 20.0, 30.0, 60.0])
def test_a_worm_too_short_to_keep_a_roller_on_each_flank_is_refused(sample_params, length):
    from rollerworm.geometry.design import Design

    base = resolve(sample_params)
    fewest = _fewest_on_a_flank(Design(**{**base.__dict__, "worm_length": length}))
    if fewest >= 1:
        design = resolve(sample_params.replace(worm_length=length))
        assert design.worm_length == length
        assert any("only one roller" in w for w in design.warnings) == (fewest < 2)
    else:
        with pytest.raises(DesignError) as err:
            resolve(sample_params.replace(worm_length=length))
        assert err.value.parameter == "worm_length"
        assert "without a roller in mesh" in str(err.value)


def test_the_five_millimetre_worm_of_the_issue_is_refused(sample_params):
    with pytest.raises(DesignError, match="worm_length 5 mm leaves flank A without a roller"):
        resolve(sample_params.replace(worm_length=5.0))
