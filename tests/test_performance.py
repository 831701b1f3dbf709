"""Meshing quantities checked against independent constructions (not against the code itself).

* induced curvature: the normal gap between the worm flank and the roller, found by
  intersecting the line ``P + s q + t n`` with each analytic surface (Newton on
  ``Envelope.flank_points`` for the worm, the quadratic of the cylinder for the roller) and
  fitting ``gap(s) = k s^2 / 2 + ...``;
* lubrication angle and sliding: finite differences of roller points in time and of the
  contact line along ``u``;
* entrainment velocity: tracking the contact line between two close instants.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rollerworm.geometry import meshing
from rollerworm.geometry.envelope import Envelope
from rollerworm.geometry.errors import DesignError
from rollerworm.geometry.params import params_from_mapping
from rollerworm.geometry.performance import analyze_mesh, point_quantities, rolling_spin
from rollerworm.geometry.rules import resolve

DESIGNS = {
    "paper a75 z20 R7": dict(centre_distance=75.0, roller_count=20, roller_radius=7.0),
    "a110 z30 R9": dict(centre_distance=110.0, roller_count=30, roller_radius=9.0),
    "a75 z1=2 z40 R5": dict(
        centre_distance=75.0, worm_starts=2, roller_count=40, roller_radius=5.0
    ),
    "a60 z24 R5 k0.25 left": dict(
        centre_distance=60.0,
        roller_count=24,
        roller_radius=5.0,
        throat_coefficient=0.25,
        hand="left",
    ),
}


@pytest.fixture(scope="module")
def designs():
    return {name: resolve(params_from_mapping(values)) for name, values in DESIGNS.items()}


def _zone_samples(design, count, rng):
    """Random (u, phi2, flank) contact points inside the design's working zone."""
    zone = meshing.working_zone(design, n_phi2=181, n_u=41)
    out = []
    for flank in ("A", "B"):
        idx = np.argwhere(zone.active[flank])
        pick = idx[rng.choice(len(idx), count // 2, replace=False)]
        du = zone.u[1] - zone.u[0]
        u = zone.u[pick[:, 1]] + rng.uniform(-0.4, 0.4, len(pick)) * du
        out.append((np.clip(u, design.u_min, design.u_max), zone.phi2[pick[:, 0]], flank))
    return out


# --- calibration -------------------------------------------------------------------------


def test_calibration_point_to_four_digits():
    env = Envelope(75.0, 1 / 20, 7.0)
    assert math.degrees(env.theta(12.0, 0.0, "A")) == pytest.approx(107.35, abs=0.005)
    q = point_quantities(env, 12.0, 0.0, "A")
    assert round(float(q["induced_curvature"]), 5) == 0.15135
    assert round(float(q["lubrication_angle"]), 2) == 70.88


# --- induced curvature against the gap between the two surfaces ------------------------------


def _worm_line_hits(env, flank, u0, p0, base, q, n, s):
    """t such that flank_points(u, phi1) = base + s q + t n, by Newton from (u0, p0, 0)."""
    shape = s.shape
    u = np.broadcast_to(u0[:, None], shape).copy()
    p = np.broadcast_to(p0[:, None], shape).copy()
    t = np.zeros(shape)
    target = base[:, None, :] + s[..., None] * q[:, None, :]
    nn = np.broadcast_to(n[:, None, :], shape + (3,))
    for _ in range(30):
        res = env.flank_points(u, p, flank) - target - t[..., None] * nn
        r_u, r_p = env.flank_derivatives(u, p, flank)
        jac = np.stack([r_u, r_p, -nn], axis=-1)
        step = np.linalg.solve(jac, -res[..., None])[..., 0]
        u, p, t = u + step[..., 0], p + step[..., 1], t + step[..., 2]
        if np.max(np.abs(step)) < 1e-15:
            break
    assert np.max(np.abs(env.flank_points(u, p, flank) - target - t[..., None] * nn)) < 1e-11
    return t


def _roller_line_hits(env, phi1, phi2, base, q, n, s):
    """t such that base + s q + t n lies on the roller cylinder (root nearest 0)."""
    origin = env.to_worm(np.zeros(3), phi1, phi2)
    axis = env.vector_to_worm(np.array([0.0, 0.0, 1.0]), phi1, phi2)

    def perp(v):
        return v - np.einsum("...i,...i", v, axis[:, None, :])[..., None] * axis[:, None, :]

    w = perp(base[:, None, :] + s[..., None] * q[:, None, :] - origin[:, None, :])
    m = perp(np.broadcast_to(n[:, None, :], w.shape))
    a2 = np.einsum("...i,...i", m, m)
    b2 = 2 * np.einsum("...i,...i", w, m)
    c2 = np.einsum("...i,...i", w, w) - env.R**2
    disc = np.sqrt(b2 * b2 - 4 * a2 * c2)
    # numerically stable roots; keep the one nearest t = 0
    qq = -0.5 * (b2 + np.sign(b2) * disc)
    roots = np.stack([qq / a2, c2 / qq])
    return np.take_along_axis(roots, np.argmin(np.abs(roots), 0)[None], 0)[0]


def test_induced_curvature_equals_gap_fit_at_random_points_of_four_designs(designs):
    rng = np.random.default_rng(5)
    s = np.linspace(-0.08, 0.08, 17)
    s = s[s != 0]
    worst, count = 0.0, 0
    for design in designs.values():
        env = design.envelope
        for u, phi2, flank in _zone_samples(design, 30, rng):
            p = phi2 / env.i21
            base = env.flank_points(u, p, flank)
            n = env.flank_normals(u, p, flank)
            r_u, _ = env.flank_derivatives(u, p, flank)
            t_hat = r_u / np.linalg.norm(r_u, axis=-1, keepdims=True)
            q = np.cross(n, t_hat)
            ss = np.broadcast_to(s, (u.size, s.size))
            gap = _worm_line_hits(env, flank, u, p, base, q, n, ss) - _roller_line_hits(
                env, p, phi2, base, q, n, ss
            )
            basis = np.stack([s**k for k in range(2, 7)], axis=1)
            coef = np.linalg.lstsq(basis, gap.T, rcond=None)[0]
            k_gap = np.abs(2 * coef[0])
            k = point_quantities(env, u, phi2, flank)["induced_curvature"]
            worst = max(worst, float(np.max(np.abs(k - k_gap) / k_gap)))
            count += u.size
    assert count >= 100
    assert worst <= 1e-4


# --- lubrication angle, sliding and entrainment from finite differences ------------------------


def _fd_roller_velocity(env, u, phi1, phi2, flank, spin=0.0, dt=1e-5):
    """Velocity (S1) of the roller material point at the contact, by central differences."""
    th = env.theta(u, phi2, flank)
    pos = [
        env.to_worm(
            env.roller_point(th + sgn * spin * dt, u), phi1 + sgn * dt, phi2 + sgn * env.i21 * dt
        )
        for sgn in (1, -1)
    ]
    return (pos[0] - pos[1]) / (2 * dt)


def _fd_line_tangent(env, u, phi1, phi2, flank, h=1e-5):
    d = env.contact_point(u + h, phi1, phi2, flank) - env.contact_point(u - h, phi1, phi2, flank)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def _random_rollers(design, rng, count=40):
    """Random contact points of real rollers j at real worm angles phi1 (not only roller 0)."""
    out = []
    for u, phi2, flank in _zone_samples(design, count, rng):
        j = rng.integers(0, design.z2, u.size)
        phi1 = (phi2 - 2 * np.pi * j / design.z2) / design.i21
        out.append((u, phi1, phi2, flank))
    return out


def test_lubrication_angle_and_sliding_match_finite_difference_kinematics(designs):
    rng = np.random.default_rng(11)
    for design in designs.values():
        env = design.envelope
        for u, phi1, phi2, flank in _random_rollers(design, rng):
            v = _fd_roller_velocity(env, u, phi1, phi2, flank)  # worm points are at rest in S1
            t = _fd_line_tangent(env, u, phi1, phi2, flank)
            cos_mu = np.abs(np.einsum("...i,...i", v, t)) / np.linalg.norm(v, axis=-1)
            mu_ref = np.degrees(np.arccos(np.clip(cos_mu, 0, 1)))
            q = point_quantities(env, u, phi2, flank)
            assert np.all((q["lubrication_angle"] >= 0) & (q["lubrication_angle"] <= 90))
            np.testing.assert_allclose(q["lubrication_angle"], mu_ref, atol=1e-5)
            np.testing.assert_allclose(q["sliding_velocity"], np.linalg.norm(v, axis=-1), rtol=1e-8)


def _tracked_contact_velocity(env, u, phi1, phi2, flank, t_hat, dt=1e-5):
    """Velocity of the contact point across the line: where the line is at phi1 +- dt."""
    base = env.contact_point(u, phi1, phi2, flank)
    moved = []
    for sgn in (1, -1):
        w = u.copy()
        args = (phi1 + sgn * dt, phi2 + sgn * env.i21 * dt, flank)
        for _ in range(8):  # the point of the moved line in the plane through P normal to t
            g = np.einsum("...i,...i", env.contact_point(w, *args) - base, t_hat)
            dg = (
                np.einsum(
                    "...i,...i",
                    env.contact_point(w + 1e-6, *args) - env.contact_point(w - 1e-6, *args),
                    t_hat,
                )
                / 2e-6
            )
            w = w - g / dg
        moved.append(env.contact_point(w, *args))
    return (moved[0] - moved[1]) / (2 * dt)


def test_entrainment_velocity_matches_tracked_contact_line(designs):
    rng = np.random.default_rng(3)
    for design in designs.values():
        env = design.envelope
        for u, phi1, phi2, flank in _random_rollers(design, rng, 20):
            t = _fd_line_tangent(env, u, phi1, phi2, flank)
            n = env.vector_to_worm(env.roller_normal(env.theta(u, phi2, flank)), phi1, phi2)
            q_dir = np.cross(n, t)
            v_roller = _fd_roller_velocity(env, u, phi1, phi2, flank)
            v_contact = _tracked_contact_velocity(env, u, phi1, phi2, flank, t)
            # worm material at rest in S1: ((0 - v_c) + (v_roller - v_c)) / 2 across the line
            ref = np.abs(np.einsum("...i,...i", 0.5 * v_roller - v_contact, q_dir))
            got = point_quantities(env, u, phi2, flank)["entrainment_velocity"]
            np.testing.assert_allclose(got, ref, rtol=1e-6, atol=1e-8)


def test_rolling_spin_cancels_circumferential_sliding_at_mid_line(designs):
    design = designs["paper a75 z20 R7"]
    env = design.envelope
    analysis = analyze_mesh(design, 0.3, roller_spin="rolling")
    for line in analysis.lines:
        u_mid = np.array(0.5 * (line.u.min() + line.u.max()))
        phi1 = analysis.phi1
        v = _fd_roller_velocity(env, u_mid, phi1, line.phi2, line.flank, spin=line.spin)
        th = env.theta(u_mid, line.phi2, line.flank)
        e_theta = env.vector_to_worm(np.array([-np.sin(th), np.cos(th), 0.0]), phi1, line.phi2)
        axis = env.vector_to_worm(np.array([0.0, 0.0, 1.0]), phi1, line.phi2)
        assert abs(np.dot(v, e_theta)) < 1e-8
        # what is left is the component along the roller axis, which spin cannot change
        fixed = _fd_roller_velocity(env, u_mid, phi1, line.phi2, line.flank)
        assert np.linalg.norm(v) == pytest.approx(abs(np.dot(fixed, axis)), rel=1e-7)
        q = point_quantities(env, u_mid, line.phi2, line.flank, line.spin)
        assert float(q["sliding_velocity"]) == pytest.approx(np.linalg.norm(v), rel=1e-7)
    assert rolling_spin(env, 12.0, 0.0, "A") == pytest.approx(
        -np.dot(
            _fd_roller_velocity(env, np.array(12.0), 0.0, 0.0, "A"),
            env.vector_to_worm(
                np.array(
                    [-np.sin(env.theta(12.0, 0.0, "A")), np.cos(env.theta(12.0, 0.0, "A")), 0.0]
                ),
                0.0,
                0.0,
            ),
        )
        / env.R,
        rel=1e-8,
    )


# --- pairs in mesh -----------------------------------------------------------------------------


def test_pairs_are_the_rollers_in_mesh_numbered_from_entry(designs):
    design = designs["paper a75 z20 R7"]
    for phi1 in (0.0, 0.4, 2.0):
        analysis = analyze_mesh(design, phi1)
        flags = meshing.rollers_in_mesh(design, phi1)[0]
        expected = np.nonzero(flags.any(-1))[0]
        phi2 = design.envelope.wheel_angle(phi1, expected, design.z2)
        expected = expected[np.argsort(phi2)]
        by_pair = {}
        for line in analysis.lines:
            by_pair.setdefault(line.pair, line.roller)
            assert line.roller == by_pair[line.pair]
            assert np.all(np.isfinite(list(line.values.values())))
        assert analysis.n_pairs == len(expected)
        assert [by_pair[k] for k in sorted(by_pair)] == list(expected)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(phi1=float("nan")), "phi1"),
        (dict(roller_spin="sliding"), "roller_spin"),
    ],
)
def test_bad_analysis_input_names_the_argument(designs, kwargs, name):
    with pytest.raises(DesignError) as err:
        analyze_mesh(designs["paper a75 z20 R7"], **kwargs)
    assert err.value.parameter == name
