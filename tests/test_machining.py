"""Machining the worm by the generating method: the program is read back and verified.

* The frames: at A = 0 the worm frame lies on the machine as the issue fixes it, positive A turns
  the blank right-handed about +X, and a cutter put on the path touches the analytic flank of
  eq. (22) (the Envelope's own mapping, a second route) at exactly R from its axis.
* Virtual machining: ``worm.ngc`` is parsed with ``gcodeparser`` (PyPI), every move replayed
  with the controller's linear interpolation in X, Y, Z, A, and the surface the cutter leaves
  is found along the normal line of random working-zone points of the exact flank
  (:func:`rollerworm.machining.simulate.machined_offsets`: exact line-versus-cylinder entry,
  minimised over the continuous motion). The flank must lie within ``--tolerance`` and nothing
  may be cut deeper. The default run does the seed sample against eq. (22); the proofs do the
  four samples of the issue against the B-rep worm's faces.
* LinuxCNC's standalone interpreter ``rs274`` runs every sample's program without error, and its
  canonical ``STRAIGHT_FEED`` end points are the planned positions to 1e-4 mm / 1e-4 deg.
* The interpolation bound: at the chosen step the error measured between program points is
  within the tolerance, at twice the step it is not.
"""

from __future__ import annotations

import functools
import json
import math
import os
import re
import shutil
import subprocess

import numpy as np
import pytest
from conftest import SAMPLE, SAMPLES
from gcodeparser import parse_gcode_lines

from rollerworm.cli import main
from rollerworm.geometry.meshing import active_mask, reach_angle
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve
from rollerworm.machining.frames import (
    blank_angle_deg,
    cutter_axis,
    machine_to_worm,
    worm_to_machine,
)
from rollerworm.machining.interpolation import groove_floor, max_step, sagitta, sampled_flank_error
from rollerworm.machining.ngc import feed_count, program_text
from rollerworm.machining.options import CuttingOptions
from rollerworm.machining.simulate import machined_offsets
from rollerworm.machining.toolpath import cycle_minutes, plan

ISSUE_SAMPLES = ["paper-a75-z20", "z1-2", "left-hand", "split"]
TOL = 0.002  # mm, the default --tolerance


@functools.cache
def _design(name: str):
    return resolve(load_params(SAMPLES / f"{name}.toml"))


def replay(text: str, diameters: dict):
    """Machine positions after every G0/G1 move and the cutter radius of each move.

    Modal: an axis not written keeps its value; moves before all four axes are known (the
    first safe-height retract) are skipped. ``T n`` selects, ``M6`` changes the tool.
    """
    pos, tool, selected, out, radii = {}, None, None, [], []
    for line in parse_gcode_lines(text):
        cmd = line.command
        if cmd[0] == "T":
            selected = cmd[1]
        elif cmd == ("M", 6):
            tool = selected
        elif cmd in (("G", 0), ("G", 1)):
            pos.update({k: float(v) for k, v in line.params.items() if k in "XYZA"})
            if len(pos) == 4:
                if out:
                    radii.append(diameters[tool] / 2)
                out.append([pos["X"], pos["Y"], pos["Z"], pos["A"]])
    return np.array(out), np.array(radii)


def flank_samples(design, flank: str, n: int, z_range=None, seed: int = 0):
    """Random exact flank points (S1) with unit directions out of the material.

    Uniform in (u, phi1) over the roller body and the reach; kept inside the tip cylinder and
    the axial range (default: the working zone of ``flank``), off the end chamfers of that
    section (:func:`rollerworm.geometry.flank_samples.random_flank_points` draws the same way,
    but returns no normals).
    """
    rng = np.random.default_rng(seed)
    env = design.envelope
    got_p, got_m, got = [], [], 0
    chamfer = design.params.worm_chamfer + 0.1
    while got < n:
        u = rng.uniform(design.u_min, design.u_max, 8 * n)
        phi1 = rng.uniform(-1, 1, 8 * n) * reach_angle(design) / env.i21
        p = env.flank_points(u, phi1, flank)
        if z_range is None:
            keep = active_mask(design, p, flank, u)
        else:
            keep = (
                (np.hypot(p[:, 0], p[:, 1]) <= design.tip_radius)
                & (p[:, 2] >= z_range[0])
                & (p[:, 2] <= z_range[1])
            )
        # off the end chamfers of the point's section (a split worm's sections have four ends)
        z_lo, z_hi = design.flank_z_range(flank) if z_range is None else z_range
        to_end = np.minimum(p[:, 2] - z_lo, z_hi - p[:, 2])
        keep &= (to_end > chamfer) | (np.hypot(p[:, 0], p[:, 1]) < design.tip_radius - chamfer)
        got_p.append(p[keep])
        got_m.append(-env.flank_normals(u, phi1, flank)[keep])
        got += int(keep.sum())
    return np.concatenate(got_p)[:n], np.concatenate(got_m)[:n]


# -- frames and kinematics ----------------------------------------------------------------------


def test_worm_frame_lies_on_the_machine_at_a_zero_and_positive_a_is_right_handed_about_x():
    e = np.eye(3)
    # x1 -> Y, y1 -> Z, z1 -> X at A = 0
    assert np.allclose(worm_to_machine(e, 0.0), [[0, 1, 0], [0, 0, 1], [1, 0, 0]])
    # +90 deg right-handed about +X takes +Y to +Z and +Z to -Y
    assert np.allclose(worm_to_machine(e[0], 90.0), [0, 0, 1])
    assert np.allclose(worm_to_machine(e[1], 90.0), [0, -1, 0])
    rng = np.random.default_rng(3)
    p, a = rng.normal(size=(50, 3)), rng.uniform(-720, 720, 50)
    assert np.allclose(machine_to_worm(worm_to_machine(p, a), a), p, atol=1e-12)
    # a proper rotation (cyclic permutation): the machine frame is right-handed too
    assert np.linalg.det(worm_to_machine(e, 0.0)) == pytest.approx(1.0)


@pytest.mark.parametrize("name", ISSUE_SAMPLES)
def test_cutter_on_the_path_touches_every_contact_point_at_the_roller_radius(name):
    """Eq. (22) contact points, turned onto the machine at A = -(phi1 + start), lie on the
    cutter of the program (radius R about (X, Y), above its end face) -- any start, both
    hands."""
    d = _design(name)
    env = d.envelope
    rng = np.random.default_rng(5)
    u = rng.uniform(d.u_min, d.u_max, 400)
    phi1 = rng.uniform(-1, 1, 400) * reach_angle(d) / env.i21
    start = rng.integers(0, d.z1, 400)
    x, y = cutter_axis(d, env.i21 * phi1)
    a = blank_angle_deg(phi1, start, d.z1)
    turn = 2 * np.pi * start / d.z1  # start k is start 1 turned by 2 pi k / Z1 about z1

    def turned(v):
        return np.stack(
            [
                np.cos(turn) * v[:, 0] - np.sin(turn) * v[:, 1],
                np.sin(turn) * v[:, 0] + np.cos(turn) * v[:, 1],
                v[:, 2],
            ],
            -1,
        )

    for flank in "AB":
        m = worm_to_machine(turned(env.flank_points(u, phi1, flank)), a)
        assert np.allclose(np.hypot(m[:, 0] - x, m[:, 1] - y), d.R, atol=1e-9)
        assert np.allclose(m[:, 2], u, atol=1e-9)  # Z of the point = its roller coordinate
        # the flank normal is horizontal on the machine: the cutter's side generates it
        n = worm_to_machine(turned(env.flank_normals(u, phi1, flank)), a)
        assert np.abs(n[:, 2]).max() < 1e-12
        # and points from the cutter axis through the contact point (the cylinder's normal)
        radial = np.stack([m[:, 0] - x, m[:, 1] - y], -1) / d.R
        assert np.allclose(n[:, :2], radial, atol=1e-9)


# -- the interpolation bound --------------------------------------------------------------------


@pytest.mark.parametrize("name", ["paper-a75-z20", "z1-2"])
def test_interpolation_error_within_tolerance_at_the_step_and_beyond_it_at_twice_the_step(name):
    d = _design(name)
    tp = plan(d)
    fin = next(p for p in tp.passes if p.kind == "finishing")
    measured = sampled_flank_error(d, fin.phi1)
    assert measured <= TOL
    assert measured <= tp.error_bound + 1e-12 <= TOL + 1e-12
    assert measured == pytest.approx(tp.flank_error)
    # the same span at twice the step
    h2 = 2 * max_step(d, TOL)
    n = math.ceil((fin.phi1[-1] - fin.phi1[0]) / h2) + 1
    assert sampled_flank_error(d, np.linspace(fin.phi1[0], fin.phi1[-1], n)) > TOL


def test_sagitta_bound_is_the_largest_chord_deviation_of_the_cutter_axis():
    """Second method: the distance of the exact axis from the chord between two program points,
    sampled densely, peaks at the closed-form sagitta (at mid step)."""
    d = _design("paper-a75-z20")
    h = max_step(d, TOL)
    assert sagitta(d, h) == pytest.approx(TOL, rel=1e-12)
    for phi_a in (-10.0, 0.0, 7.0):
        t = np.linspace(0, 1, 2001)
        x, y = cutter_axis(d, d.i21 * (phi_a + t * h))
        xa, ya = cutter_axis(d, d.i21 * np.array([phi_a, phi_a + h]))
        chord = np.stack([xa[0] + t * (xa[1] - xa[0]), ya[0] + t * (ya[1] - ya[0])], -1)
        dev = np.hypot(x - chord[:, 0], y - chord[:, 1])
        assert dev.max() == pytest.approx(TOL, rel=1e-5)
        assert t[dev.argmax()] == pytest.approx(0.5, abs=1e-3)


# -- the simulator on a case with a known answer -------------------------------------------------


def test_simulator_finds_the_known_cut_of_a_straight_slot():
    """A cutter of radius 5, end face at Z = 1, moved along X at Y = 0, A = 0: a slot
    |Y| <= 5, Z >= 1. Points beside and below it, measured along known lines."""
    positions = np.array([[-20.0, 0.0, 1.0, 0.0], [20.0, 0.0, 1.0, 0.0]])
    radii = np.array([5.0])
    # machine (X, Y, Z) = worm (z1, x1, y1): worm point (x1, y1, z1) = (Y, Z, X)
    pts = np.array(
        [
            [5.3, 3.0, 0.0],  # 0.3 beside the wall: s_b = +0.3 along -Y
            [4.8, 3.0, 2.0],  # 0.2 inside: s_b = -0.2
            [2.0, 0.6, 0.0],  # below the floor by 0.4, measured upwards
            [9.0, 3.0, 0.0],
        ]
    )  # far from the slot
    dirs = np.array([[-1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0], [-1.0, 0, 0]])
    s = machined_offsets(pts, dirs, positions, radii, window=1.0)
    assert s[:3] == pytest.approx([0.3, -0.2, 0.4], abs=1e-12)
    assert np.isinf(s[3])


def test_simulator_finds_the_minimum_over_the_continuous_motion(paper_run, monkeypatch):
    """The refined minimum does not depend on how densely the motion is sampled first
    (twice as dense sampling gives the same surface to round-off)."""
    import rollerworm.machining.simulate as simulate

    d = _design("paper-a75-z20")
    text = (paper_run / "worm.ngc").read_text()
    p, m = flank_samples(d, "B", 100, seed=14)
    coarse = machined(d, text, {1: 14.0}, p, m)
    monkeypatch.setattr(simulate, "SUB_DEG", simulate.SUB_DEG / 2)
    monkeypatch.setattr(simulate, "SUB_MM", simulate.SUB_MM / 2)
    assert np.abs(machined(d, text, {1: 14.0}, p, m) - coarse).max() < 1e-9


def test_blank_is_the_chamfered_tip_cylinder_with_the_split_neck():
    from rollerworm.machining.blank import in_blank

    for name in ("paper-a75-z20", "split"):
        d = _design(name)
        tip, half, c = d.tip_radius, d.worm_length / 2, d.params.worm_chamfer
        pts = np.array(
            [
                [0, 0, -10],
                [tip - 1e-9, 0, -10],
                [tip + 1e-6, 0, -10],
                [0, tip - c / 2 - 1e-6, -(half - c / 2)],  # inside the chamfer cone
                [0, tip - c / 2 + 1e-3, -(half - c / 2)],  # cut away by the chamfer
                [0, 0, -half - 1e-6],
            ]
        )
        assert in_blank(d, pts).tolist() == [True, True, False, True, False, False]
        if d.layout == "split":  # the gap holds the neck below the groove floor only
            g = d.split_gap / 2
            assert in_blank(
                d, np.array([[0, 8.0, 0], [0, 9.5, 0], [0, 12, -g - 0.1]])
            ).tolist() == [True, False, True]


# -- virtual machining ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("machine")
    assert main(["machine", str(SAMPLE), "--out", str(out), "--quiet"]) == 0
    return out


@functools.cache
def _worm(name: str):
    """The B-rep worm of a sample (the worm alone: the proofs need no wheel)."""
    from rollerworm.cad.worm import build_worm

    return build_worm(_design(name)).shape


def machined(design, text: str, diameters: dict, points, directions, window=0.5):
    positions, radii = replay(text, diameters)
    return machined_offsets(points, directions, positions, radii, window)


def test_virtual_machining_cuts_the_exact_flank_of_the_seed_worm(paper_run):
    d = _design("paper-a75-z20")
    text = (paper_run / "worm.ngc").read_text()
    tools = {
        t["number"]: t["diameter_mm"]
        for t in json.loads((paper_run / "machining.json").read_text())["tools"]
    }
    for flank in "AB":
        p, m = flank_samples(d, flank, 2000, seed=11)
        s = machined(d, text, tools, p, m)
        assert np.isfinite(s).all()
        assert np.abs(s).max() <= TOL, flank  # within the tolerance of eq. (22)
        assert -s.min() <= TOL  # nothing cut deeper
        # the error is the interpolation's, not zero: the simulation sees it
        assert np.abs(s).max() > 0.2 * TOL
    # the same program with a cutter 0.01 mm too large overcuts by that much: the check can fail
    p, m = flank_samples(d, "A", 300, seed=12)
    s = machined(d, text, {k: v + 0.02 for k, v in tools.items()}, p, m)
    assert -s.min() == pytest.approx(0.01, abs=TOL)


def test_roughing_with_a_smaller_cutter_leaves_the_stock_on_both_flanks():
    d = _design("paper-a75-z20")
    tp = plan(d, CuttingOptions(tool_diameter=13.0, stepdown=2.0, stock=0.3))
    rough = [p for p in tp.passes if p.kind == "roughing"]
    levels = [p.level for p in rough]
    assert np.all(-np.diff([d.tip_radius] + levels) <= 2.0 + 1e-12)
    assert levels[-1] == pytest.approx(float(groove_floor(d, d.i21 * rough[-1].phi1).min()) + 0.3)
    text = program_text(tp)
    # replay the roughing part only (up to the tool change to the finishing cutter)
    text = text[: text.index("T2 M6")]
    assert tp.tools == {1: 13.0, 2: 14.0}
    for flank in "AB":
        p, m = flank_samples(d, flank, 300, seed=13)
        p_high = np.hypot(p[:, 0], p[:, 1]) > levels[-1] + 0.5  # above the last level
        s = machined(d, text, tp.tools, p[p_high], m[p_high], window=1.0)
        assert s == pytest.approx(np.full(len(s), 0.5), abs=TOL)


@pytest.mark.proof
@pytest.mark.parametrize("name", ISSUE_SAMPLES)
def test_virtual_machining_matches_the_brep_worm(name, tmp_path):
    """The machined flank within the tolerance of the B-rep worm's faces at 2,000 working-zone
    points per flank, nothing cut deeper; a split worm's passive flanks relieved by at least
    ``flank_relief``."""
    from rollerworm.cad.audit import distances_to_faces

    d = _design(name)
    assert main(["machine", str(SAMPLES / f"{name}.toml"), "--out", str(tmp_path), "--quiet"]) == 0
    text = (tmp_path / "worm.ngc").read_text()
    tools = {
        t["number"]: t["diameter_mm"]
        for t in json.loads((tmp_path / "machining.json").read_text())["tools"]
    }
    worm = _worm(name)
    for flank in "AB":
        p, m = flank_samples(d, flank, 2000, seed=21)
        s = machined(d, text, tools, p, m)
        assert np.isfinite(s).all() and -s.min() <= TOL
        dist = distances_to_faces(worm, p + s[:, None] * m)
        assert dist.max() <= TOL, (flank, dist.max())
    if d.layout == "split":
        for z_range, offsets in d.sections():
            passive = next(iter(offsets))
            p, m = flank_samples(d, passive, 2000, z_range=z_range, seed=22)
            depth = -machined(d, text, tools, p, m)
            assert depth.min() >= d.params.flank_relief
            assert depth.max() <= d.params.flank_relief + 0.02


def test_every_roughing_cutter_lies_inside_the_finishing_cutter_of_the_same_instant():
    """Roughing and finishing share the nodes, X, Y and A; the roughing end face is higher and
    its radius smaller. Linear interpolation keeps that between the nodes, so the finishing
    passes alone remove everything the program removes (what the check proof relies on)."""
    for name in ("paper-a75-z20", "z1-2"):
        d = _design(name)
        tp = plan(d, CuttingOptions(tool_diameter=2 * d.R - 2.0, stepdown=1.5))
        fin = {p.start: p for p in tp.passes if p.kind == "finishing"}
        for p in (p for p in tp.passes if p.kind == "roughing"):
            f = fin[p.start]
            assert np.array_equal(p.points[:, [0, 1, 3]], f.points[:, [0, 1, 3]])
            assert np.all(p.points[:, 2] >= f.points[:, 2] + tp.options.stock - 1e-12)
        assert tp.tools[1] < tp.tools[2] == 2 * d.R


# about 65-135 s a sample: the worm tessellated at 1 um, 3e5 vertices moved. The left hand,
# the mirror of the seed, is left to the faces test above (CI within 20 min)
@pytest.mark.proof
@pytest.mark.parametrize("name", ["paper-a75-z20", "z1-2", "split"])
def test_the_simulated_worm_passes_check_at_the_tolerance(name):
    """The B-rep worm tessellated at tol / 2 (as ``check`` does for STEP), every vertex moved
    onto the surface the finishing pass leaves (and, for split, its relief passes), checked at
    ``tol`` over 12 steps.

    The groove bottom is not compared with the B-rep: the B-rep rounds the bottom profile's
    kinks inside the roller's end disk (``geometry/groove_bottom.py``), the sharp-cornered cutter
    does not, so the machined bottom lies up to 0.04 mm deeper there (0.28 mm below the roller end).
    """
    import rollerworm
    from rollerworm.cad.tessellation import tessellate
    from rollerworm.machining.blank import in_blank
    from rollerworm.machining.simulate import machined_mesh

    d = _design(name)
    tp = plan(d)
    text = program_text(tp)
    finishing = "T9 M6\n" + text[text.index("(finishing pass") :]  # the finishing cutter, 2R
    positions, radii = replay(finishing, {9: 2 * d.R})
    vertices, faces = tessellate(_worm(name), TOL / 2)
    moved, s = machined_mesh(vertices, faces, positions, radii, in_blank=lambda p: in_blank(d, p))
    assert np.isfinite(s).sum() > 0.5 * len(s)  # the groove's vertices were measured

    class Mesh:  # what rollerworm.check accepts: vertices and faces
        pass

    worm = Mesh()
    worm.vertices, worm.faces = moved, np.asarray(faces)
    result = rollerworm.check(d, worm=worm, tolerance=TOL, steps=12)
    assert result.passed, result
    assert result.penetration_mm <= TOL and result.volume_mm3 == 0


# -- LinuxCNC's interpreter ---------------------------------------------------------------------


def _rs274():
    path = shutil.which("rs274")
    if path is None:
        if os.environ.get("CI"):
            pytest.fail("rs274 (Debian package linuxcnc-uspace) is missing in CI")
        pytest.skip("rs274 not installed (apt-get install linuxcnc-uspace); CI installs it")
    return path


_FEED = re.compile(r"STRAIGHT_FEED\(([^)]*)\)")


@pytest.mark.parametrize("name", ISSUE_SAMPLES)
def test_linuxcnc_interpreter_runs_the_program_and_feeds_end_where_planned(name, tmp_path):
    rs274 = _rs274()
    d = _design(name)
    tp = plan(d, CuttingOptions(tool_diameter=2 * d.R - 1.0))  # two tools, two tool changes
    (tmp_path / "worm.ngc").write_text(program_text(tp))
    (tmp_path / "tool.tbl").write_text(
        "".join(f"T{n} P{n} D{dia:g} Z0 ;flat end mill\n" for n, dia in tp.tools.items())
    )
    run = subprocess.run(
        [rs274, "-t", "tool.tbl", "-g", "worm.ngc"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr
    assert "error" not in (run.stdout + run.stderr).lower()
    assert "PROGRAM_END" in run.stdout
    got = np.array([[float(v) for v in m.split(",")] for m in _FEED.findall(run.stdout)])
    want = np.array([m.position for m in tp.moves() if m.kind == "feed"])
    assert got.shape == (len(want), 6) and len(want) == tp.point_count()
    assert np.abs(got[:, :3] - want[:, :3]).max() <= 1e-4  # mm
    assert np.abs(got[:, 3] - want[:, 3]).max() <= 1e-4  # deg
    assert np.all(got[:, 4:] == 0)  # B and C untouched
    assert run.stdout.count("CHANGE_TOOL(") == 2


# -- the command ----------------------------------------------------------------------------------


def test_machine_command_files_agree_with_the_program(paper_run):
    names = sorted(p.name for p in paper_run.iterdir())
    assert names == ["machining.json", "setup.md", "toolpath.png", "worm.ngc"]
    data = json.loads((paper_run / "machining.json").read_text())
    text = (paper_run / "worm.ngc").read_text()
    assert data["program_points"] == feed_count(text) and data["program_bytes"] == len(text)
    # cutting time: the sum of the inverse-time feeds' minutes, read back from the file
    minutes = sum(
        1 / float(line.params["F"]) for line in parse_gcode_lines(text) if line.command == ("G", 1)
    )
    assert data["feed_time_min"] == pytest.approx(minutes, rel=1e-4)
    # a second route to the finishing pass's time: the end-face centre's speed relative to the
    # blank, Envelope.relative_velocity of the roller-axis point at the floor, integrated
    d = _design("paper-a75-z20")
    fin = next(p for p in plan(d).passes if p.kind == "finishing")
    phi = np.linspace(fin.phi1[0], fin.phi1[-1], 20001)
    floor = groove_floor(d, d.i21 * phi)
    p0 = np.stack([np.zeros_like(phi), np.zeros_like(phi), floor], -1)
    speed = np.linalg.norm(d.envelope.relative_velocity(p0, phi, d.i21 * phi), axis=-1)
    length = np.sum(0.5 * (speed[1:] + speed[:-1]) * np.diff(phi))
    moves = plan(d).moves()  # the finishing pass is last: its feeds, then the retract
    assert length / data["feed_mm_per_min"] == pytest.approx(
        sum(m.minutes for m in moves[-len(fin.points) : -1]), rel=2e-3
    )
    assert data["interpolation_flank_error_mm"] <= data["tolerance_mm"] == TOL
    assert data["cycle_time_min"] > data["feed_time_min"] > 0
    setup = (paper_run / "setup.md").read_text()
    assert "| 1 | 14 | roughing and finishing |" in setup
    assert f"{data['cycle_time_min']:.1f} min" in setup
    assert "G93" in text and "M30" in text and text.startswith("%\n")


@pytest.mark.parametrize(
    "argv, option",
    [
        (["--tool-diameter", "14.5"], "--tool-diameter"),
        (["--tool-diameter", "0"], "--tool-diameter"),
        (["--stepdown", "0"], "--stepdown"),
        (["--stepdown", "-1"], "--stepdown"),
        (["--tolerance", "0"], "--tolerance"),
        (["--tolerance", "nan"], "--tolerance"),
        (["--feed", "0.5"], "--feed"),
        (["--feed", "20000"], "--feed"),
        (["--rpm", "10"], "--rpm"),
        (["--rpm", "inf"], "--rpm"),
        (["--stock", "-0.1"], "--stock"),
        (["--stock", "7"], "--stock"),
        (["--feed", "fast"], "--feed"),
    ],
)
def test_bad_machine_options_exit_2_with_one_line_and_no_files(argv, option, tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["machine", str(SAMPLE), "--out", str(out), "--quiet", *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("rollerworm: error: ") and option in err[0]
    assert argv[1] in err[0] or argv[1] in ("0", "0.5") and "range" in err[0]
    assert not out.exists()


def test_a_printed_worm_is_refused_naming_print_clearance(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["machine", str(SAMPLE), "--set", "print_clearance=0.2", "--out", str(out)]) == 2
    assert "print_clearance" in capsys.readouterr().err and not out.exists()


def test_cycle_time_counts_rapids_and_tool_changes():
    d = _design("z1-2")
    tp = plan(d, CuttingOptions(tool_diameter=8.0))
    moves = tp.moves()
    assert sum(m.kind == "tool" for m in moves) == 2
    assert cycle_minutes(moves) == pytest.approx(sum(m.minutes for m in moves))
    # both starts: start 2 is start 1 indexed by -360 / Z1 in A
    fin = [p for p in tp.passes if p.kind == "finishing"]
    assert [p.start for p in fin] == [0, 1]
    assert np.allclose(fin[1].points[:, 3] - fin[0].points[:, 3], -180.0)
    assert np.allclose(fin[1].points[:, :3], fin[0].points[:, :3])
