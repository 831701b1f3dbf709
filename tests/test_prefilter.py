"""The check's triangle test over blocks of steps against the exact test on every triangle.

:func:`rollerworm.checker.prefilter.flag_rollers` narrows the worm triangles down by a grid
query per roller and block of steps and a bound from the triangles' corners before the exact
test; the exact test alone, run on every triangle of the mesh at each step, is the reference:
the same triangles must come out, each once, in the mesh's order.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

from rollerworm.checker.prefilter import MARGIN, WormTriangles, _exact_hits, flag_rollers

RADII = {"roller": 6.99, "pin": 3.49}
SLABS = {"roller": (9.56, 16.55), "pin": (9.56, 27.04)}


def _turn(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation about the unit ``axis`` by ``angle`` (rad)."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def _worm() -> WormTriangles:
    """A stand-in worm: a closed cylinder of radius 10 mm along z, finely divided."""
    mesh = trimesh.creation.cylinder(radius=10.0, height=60.0, sections=96)
    mesh = mesh.subdivide().subdivide()
    return WormTriangles.of(np.asarray(mesh.vertices), np.asarray(mesh.faces), r_min=9.0)


def _steps(rng: np.random.Generator, n: int) -> list[dict[int, np.ndarray]]:
    """``n`` steps of three rollers whose axes point out of the worm along +y (their lower
    ends 0.44 mm inside its surface), moving along z and tilting a little from step to step."""
    base = np.column_stack([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # z_r = y
    steps = []
    for k in range(n):
        mats = {}
        for j, z0 in enumerate((-20.0, 0.0, 20.0)):
            axis = rng.normal(size=3)
            rot = _turn(axis / np.linalg.norm(axis), rng.uniform(0.0, 0.05)) @ base
            origin = np.array([rng.uniform(-3, 3), rng.uniform(-0.3, 0.3), z0 + 0.4 * k])
            mats[j] = np.column_stack([rot, origin])
        steps.append(mats)
    return steps


@pytest.mark.parametrize("seed", [0, 1])
def test_the_blocks_find_the_triangles_the_exact_test_finds_on_every_triangle(seed):
    tris = _worm()
    steps = _steps(np.random.default_rng(seed), 12)
    batched = flag_rollers(tris, steps, RADII, SLABS)
    every = np.arange(len(tris.tri))
    u_hi = min(max(s[1] for s in SLABS.values()), tris.r_max + MARGIN)
    found = 0
    for k, mats in enumerate(steps):
        assert set(batched[k]) == set(mats)
        for j, mat in mats.items():
            ref = _exact_hits(tris, every, mat, RADII, SLABS, u_hi)
            for kind in RADII:
                got = batched[k][j][kind]
                assert got.shape == ref[kind].shape, (k, j, kind)
                np.testing.assert_allclose(got, ref[kind], rtol=0, atol=1e-12)
                found += len(got)
    assert found > 1000  # the rollers do reach into the worm: the test is not of empty sets


def test_a_roller_clear_of_the_worm_is_flagged_by_nothing():
    tris = _worm()
    steps = _steps(np.random.default_rng(2), 4)
    for mats in steps:
        for mat in mats.values():
            mat[1, 3] += 1.5  # lower ends 0.4 mm or more outside the worm's surface, tilted
    batched = flag_rollers(tris, steps, RADII, SLABS)
    assert all(len(t) == 0 for step in batched for hits in step.values() for t in hits.values())
