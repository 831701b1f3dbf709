"""The enveloping equation: meshing condition, normals, closed-form theta, eq. (22)."""

import numpy as np
import pytest

from rollerworm.geometry.envelope import Envelope

DESIGNS = [
    Envelope(75, 1 / 20, 7),
    Envelope(110, 1 / 30, 9),
    Envelope(75, 2 / 40, 5),
    Envelope(75, 1 / 20, 7, hand=-1),
]


def _random_contacts(env, n=10_000, seed=0):
    rng = np.random.default_rng(seed)
    u = rng.uniform(4.0, 25.0, n)
    phi2 = rng.uniform(-0.8, 0.8, n)
    return u, phi2, phi2 / env.i21


def _rotz(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def _worm_point_by_matrices(env, p0, phi1, phi2):
    """Second route to eq. (22): chain the corrected 4x4 matrices of eq. (1)-(3), (7)."""
    a = env.a
    m_02 = np.eye(4)
    m_02[0, 3] = -a  # O0 at (a, 0, 0) in S2 (eq. 10)
    m_2m = np.eye(4)
    m_2m[:3, :3] = _rotz(-phi2)
    m_mn = np.array([[-1, 0, 0, a], [0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 1.0]])
    m_1n = np.eye(4)
    m_1n[:3, :3] = _rotz(phi1)
    m_10 = m_1n @ np.linalg.inv(m_mn) @ np.linalg.inv(m_2m) @ np.linalg.inv(m_02)
    p = m_10 @ np.append(p0, 1.0)
    return p[:3] * np.array([1, 1, env.hand])


@pytest.mark.parametrize("env", DESIGNS)
def test_meshing_residual_and_parallel_normals_at_random_contacts(env):
    u, phi2, phi1 = _random_contacts(env)
    for flank in "AB":
        th = env.theta(u, phi2, flank)
        p0 = env.roller_point(th, u)
        n = env.vector_to_worm(env.roller_normal(th), phi1, phi2)
        v = env.relative_velocity(p0, phi1, phi2)
        assert np.abs(np.einsum("ij,ij->i", n, v)).max() <= 1e-9
        r_u, r_p = env.flank_derivatives(u, phi1, flank)
        worm_n = np.cross(r_u, r_p)
        worm_n /= np.linalg.norm(worm_n, axis=1)[:, None]
        assert np.linalg.norm(np.cross(worm_n, n), axis=1).max() <= 1e-9


@pytest.mark.parametrize("env", DESIGNS[:3])
def test_closed_form_theta_solves_meshing_equation_17(env):
    u, phi2, _ = _random_contacts(env, seed=1)
    for flank in "AB":
        th = env.theta(u, phi2, flank)
        phi = (
            -u * np.cos(th) * np.cos(phi2)
            + u * np.sin(th) * np.sin(phi2)
            - env.a * env.i21 * np.sin(th)
        )
        assert np.abs(phi).max() <= 1e-10
    # and it is the only solution besides theta + pi: eq. (17) is a sinusoid in theta
    grid = np.linspace(-np.pi, np.pi, 20001)
    phi = env.meshing_function(12.0, grid, 0.1)
    roots = grid[:-1][np.sign(phi[:-1]) != np.sign(phi[1:])]
    expect = np.sort(np.mod([env.theta(12.0, 0.1, "A"), env.theta(12.0, 0.1, "B")], 2 * np.pi))
    assert np.allclose(np.sort(np.mod(roots, 2 * np.pi)), expect, atol=1e-3)


def test_calibration_theta_is_107_35_deg():
    assert np.degrees(Envelope(75, 1 / 20, 7).theta(12.0, 0.0, "A")) == pytest.approx(
        107.354, abs=1e-3
    )


@pytest.mark.parametrize("env", DESIGNS)
def test_eq22_points_match_corrected_matrix_chain(env):
    u, phi2, phi1 = _random_contacts(env, n=50, seed=2)
    th = env.theta(u, phi2, "A")
    p0 = env.roller_point(th, u)
    fast = env.to_worm(p0, phi1, phi2)
    for i in range(len(u)):
        assert np.allclose(
            fast[i], _worm_point_by_matrices(env, p0[i], phi1[i], phi2[i]), atol=1e-9
        )


@pytest.mark.parametrize("env", DESIGNS)
def test_eq22_points_satisfy_envelope_condition_by_finite_differences(env):
    """(r_theta x r_u) . r_phi1 = 0 for the roller family, derivatives by central differences."""
    u, phi2, phi1 = _random_contacts(env, n=2000, seed=3)
    h = 1e-5
    for flank in "AB":
        th = env.theta(u, phi2, flank)

        def fam(t, uu, p1):
            return env.to_worm(env.roller_point(t, uu), p1, env.i21 * p1)

        r_t = (fam(th + h, u, phi1) - fam(th - h, u, phi1)) / (2 * h)
        r_u = (fam(th, u + h, phi1) - fam(th, u - h, phi1)) / (2 * h)
        r_p = (fam(th, u, phi1 + h) - fam(th, u, phi1 - h)) / (2 * h)
        cond = np.einsum("ij,ij->i", np.cross(r_t, r_u), r_p)
        scale = np.linalg.norm(r_t, axis=1) * np.linalg.norm(r_p, axis=1)
        assert np.abs(cond / scale).max() <= 1e-7
        # a wrong theta (off by 1 degree) violates it clearly
        th_bad = th + np.radians(1)
        r_t = (fam(th_bad + h, u, phi1) - fam(th_bad - h, u, phi1)) / (2 * h)
        r_p = (fam(th_bad, u, phi1 + h) - fam(th_bad, u, phi1 - h)) / (2 * h)
        bad = np.einsum("ij,ij->i", np.cross(r_t, r_u), r_p) / scale
        assert np.median(np.abs(bad)) > 1e-3


@pytest.mark.parametrize("env", DESIGNS)
def test_analytic_flank_derivatives_match_finite_differences(env):
    u, _, phi1 = _random_contacts(env, n=500, seed=4)
    h = 1e-6
    for flank in "AB":
        r_u, r_p = env.flank_derivatives(u, phi1, flank)
        fd_u = (env.flank_points(u + h, phi1, flank) - env.flank_points(u - h, phi1, flank)) / (
            2 * h
        )
        fd_p = (env.flank_points(u, phi1 + h, flank) - env.flank_points(u, phi1 - h, flank)) / (
            2 * h
        )
        assert np.abs(r_u - fd_u).max() <= 1e-6
        assert np.abs(r_p - fd_p).max() <= 1e-5 * max(1.0, np.abs(r_p).max())


def test_meshing_function_equals_minus_normal_velocity():
    env = DESIGNS[0]
    rng = np.random.default_rng(5)
    th, u, phi2 = (
        rng.uniform(-np.pi, np.pi, 100),
        rng.uniform(5, 20, 100),
        rng.uniform(-0.7, 0.7, 100),
    )
    n = env.vector_to_worm(env.roller_normal(th), phi2 / env.i21, phi2)
    v = env.relative_velocity(env.roller_point(th, u), phi2 / env.i21, phi2)
    assert np.allclose(np.einsum("ij,ij->i", n, v), -env.meshing_function(u, th, phi2), atol=1e-12)


def test_left_hand_is_mirror_image_of_right_hand():
    right, left = DESIGNS[0], DESIGNS[3]
    u, _, phi1 = _random_contacts(right, n=100, seed=6)
    pr, pl = right.flank_points(u, phi1, "B"), left.flank_points(u, phi1, "B")
    assert np.allclose(pl, pr * [1, 1, -1])


def test_turning_about_the_axis_is_a_rotation_of_the_x_y_plane():
    from rollerworm.geometry.envelope import turned_about_axis

    p = np.array([[1.0, 0.0, 5.0], [0.0, 2.0, -1.0]])
    assert np.allclose(turned_about_axis(p, np.pi / 2), [[0.0, 1.0, 5.0], [-2.0, 0.0, -1.0]])
    assert np.allclose(
        turned_about_axis(p, np.array([np.pi, -np.pi / 2])), [[-1.0, 0.0, 5.0], [2.0, 0.0, -1.0]]
    )
    back = turned_about_axis(turned_about_axis(p, 0.7), -0.7)
    assert np.allclose(back, p, atol=1e-15)
