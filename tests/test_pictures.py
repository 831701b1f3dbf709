"""Pictures: the z-buffer renderer, ``preview.png`` and ``sweep.png``."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rollerworm.figures.meshing import plot_study
from rollerworm.figures.raster import CUT_SHADE, Camera, Part, render
from rollerworm.geometry.performance import QUANTITIES
from rollerworm.geometry.study import PairMean, StudyPoint, StudyResult

RED, BLUE = (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)


def _box(lo, hi):
    """Axis-aligned box, triangles wound outwards."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    v = np.array(
        [
            [(lo, hi)[i][0], (lo, hi)[j][1], (lo, hi)[k][2]]
            for i in (0, 1)
            for j in (0, 1)
            for k in (0, 1)
        ]
    )
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    t = np.array([tri for a, b, c, d in quads for tri in ((a, b, c), (a, c, d))])
    return v, t


def _sphere(centre, radius, n=24):
    """UV sphere, triangles wound outwards."""
    th, ph = np.meshgrid(
        np.linspace(0, np.pi, n + 1), np.linspace(0, 2 * np.pi, 2 * n + 1), indexing="ij"
    )
    v = np.stack([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)], -1)
    v = (radius * v + centre).reshape(-1, 3)
    idx = np.arange(len(v)).reshape(n + 1, 2 * n + 1)
    a, b, c, d = idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]
    t = np.concatenate(
        [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)]
    )
    t = t[(t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2])]
    # outward: the normal of each triangle points away from the centre
    p = v[t]
    normal = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    inward = np.einsum("ij,ij->i", normal, p.mean(1) - centre) < 0
    t[inward] = t[inward][:, ::-1]
    return v, t


# looking along +z from z < 0, 10 pixels per mm, the origin at the centre of a 60 x 60 image
VIEW = dict(direction=(0, 0, 1), up=(0, 1, 0), centre=(0, 0, 0), height=6.0)
CENTRE, SIDE, CORNER = (30, 30), (30, 45), (2, 2)  # (row, column): x = 0, x = 1.5 mm, outside


def _scene(box_z, sphere_z):
    return [
        Part(*_box((-1, -1, box_z), (1, 1, box_z + 1)), RED),
        Part(*_sphere(np.array([0, 0, sphere_z]), 2.0), BLUE),
    ]


@pytest.mark.parametrize("order", [1, -1])
def test_the_nearer_surface_hides_the_farther_whatever_the_order(order):
    box_in_front = render(_scene(-2, 3)[::order], Camera(**VIEW), 60, 60)
    sphere_in_front = render(_scene(5, -3)[::order], Camera(**VIEW), 60, 60)
    red, blue = (0, 1)[::order]  # part indices
    assert box_in_front.part[CENTRE[0] * 2, CENTRE[1] * 2] == red  # supersampled buffers
    assert box_in_front.part[SIDE[0] * 2, SIDE[1] * 2] == blue  # beside the box: the sphere
    assert sphere_in_front.part[CENTRE[0] * 2, CENTRE[1] * 2] == blue
    for frame, front in ((box_in_front, 0), (sphere_in_front, 2)):
        colour = frame.image[CENTRE]
        assert colour[front] > 0.5 and colour[1] < 0.3 and colour[2 - front] < 0.3
        assert frame.image[CORNER] == pytest.approx([1, 1, 1])  # background
    # the box face towards the eye is lit evenly: every pixel on it has one colour
    face = box_in_front.image[25:35, 25:35]
    assert np.ptp(face.reshape(-1, 3), axis=0).max() < 1e-6


def test_a_section_removes_the_near_side_and_shows_the_cut_darker():
    # keep z >= -0.5 (normal -z, offset 0.5): the box (z in [-2, -1]) is cut away entirely
    cut_box = render(_scene(-2, 3), Camera(**VIEW, section=((0, 0, -1), 0.5)), 60, 60)
    assert cut_box.part[60, 60] == 1
    # keep z >= 3: the front half of the sphere goes, its inside shows unlit, darker blue
    cut_sphere = render(_scene(-2, 3), Camera(**VIEW, section=((0, 0, -1), -3.0)), 60, 60)
    assert cut_sphere.image[SIDE] == pytest.approx(np.array(BLUE) * CUT_SHADE, abs=1e-6)


def test_sample_preview_shows_the_rollers_in_mesh_and_names_the_design(tmp_path):
    from cad_samples import built
    from matplotlib.image import imread

    from rollerworm.export.png import png_of_rgb, write_png
    from rollerworm.figures import preview

    design, model = built("paper-a75-z20")
    _, _, items = preview.layout(design, model.phi1)
    title = items[0].text
    for text in ("a = 75 mm", "Z1/Z2 = 1/20", "R = 7 mm", "right-hand", "single layout"):
        assert text in title
    write_png(tmp_path / "preview.png", png_of_rgb(preview.preview_image(model)))
    image = imread(tmp_path / "preview.png")[..., :3]
    w1, w2 = preview.PANEL_INCHES["whole"][0], preview.PANEL_INCHES["mesh"][0]
    close_up = image[:, round(image.shape[1] * w1 / (w1 + w2)) :]
    r, g, b = close_up[..., 0], close_up[..., 1], close_up[..., 2]
    orange = ((r - b > 0.3) & (r > g) & (g > b)).sum()
    # at least three rollers in mesh, each showing a quarter of its end face, with the worm's
    # length spread over no more than 1.2 panel widths
    px_per_mm = close_up.shape[1] / (1.2 * design.worm_length)
    assert orange > 3 * math.pi * design.R**2 / 4 * px_per_mm**2
    # the whole drive: every roller not behind the worm shows (the worm hides at most 5)
    meshes = preview.placed_meshes(model, preview.tolerance(design))
    frames = preview.render_panels(design, meshes, supersample=1)
    names = [name for name, _, _ in meshes]
    seen = np.bincount(frames["whole"].part[frames["whole"].part >= 0], minlength=len(names))
    rollers = [k for k, name in enumerate(names) if name.startswith("roller")]
    assert sum(seen[k] > 50 for k in rollers) >= design.z2 - 5


STEP = 18.0  # deg, roller pitch of Z2 = 20
# the paper's roller_radius sweep at phi1 = 0 (wheel angles of the rollers in mesh, deg, per
# flank) and its rollers in mesh; at R = 7 a fourth roller (36 deg) meshes on flank B
SWEEP = {
    5: ([-18, 0, 18], [-18, 0, 18], 3),
    6: ([-18, 0, 18], [-18, 0, 18], 3),
    7: ([-18, 0, 18], [-18, 0, 18, 36], 4),
    8: ([-18, 0, 18], [-18, 0, 18], 3),
    9: ([-18, 0], [0, 18], 3),
}


def _study():
    """A study whose means encode the roller: mean = phi2 in deg + value / 10."""
    points = []
    for value, (a, b, n) in SWEEP.items():
        pairs = []
        for flank, angles in (("A", a), ("B", b)):
            for k, deg in enumerate(angles, 1):
                label = "entry" if k == 1 else "exit" if k == len(angles) else f"pair {k}"
                pairs.append(
                    PairMean(
                        k,
                        label,
                        flank,
                        math.radians(deg),
                        {q: deg + value / 10 for q in QUANTITIES},
                    )
                )
        points.append(StudyPoint(value, True, "", n, tuple(pairs)))
    return StudyResult("roller_radius", 0.0, "fixed", tuple(points))


def _curves(ax):
    """(x, y) of the data lines of an axis (the vertical markers left out)."""
    out = []
    for line in ax.lines:
        x, y = np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)
        if not (len(x) == 2 and x[0] == x[1] and y[0] != y[1]):
            out.append((x, y))
    return out


def test_sweep_curves_follow_one_roller_each():
    fig = plot_study(_study(), "mm")
    assert len(fig.axes) == len(QUANTITIES)
    for ax in fig.axes:
        curves = _curves(ax)
        # one curve per roller and flank: A at -18, 0, 18; B at -18, 0, 18, 36
        assert len(curves) == 7
        for x, y in curves:
            # a line never joins two rollers: its wheel angles (y - x / 10) agree
            assert np.ptp(y - x / 10) < STEP / 2
        lone = [x for x, y in curves if len(x) == 1]
        assert [list(x) for x in lone] == [[7.0]]  # the 36 deg roller, only at R = 7
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert any("phi2 = +36 deg" in t for t in legend)


def test_sweep_marks_where_the_rollers_in_mesh_change():
    fig = plot_study(_study(), "mm")
    for ax in fig.axes:
        marks = sorted(
            float(line.get_xdata()[0])
            for line in ax.lines
            if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1]
        )
        assert marks == [6.5, 7.5]  # 3 -> 4 between R = 6 and 7, 4 -> 3 between 7 and 8
        texts = [t.get_text() for t in ax.texts]
        assert any("3 \u2192 4" in t for t in texts) and any("4 \u2192 3" in t for t in texts)


def test_tracks_follow_a_roller_whose_wheel_angle_drifts_and_stop_at_an_infeasible_value():
    from rollerworm.geometry.tracks import roller_tracks

    def point(z2, ks):  # rollers k pitches from the centre at Z2 = z2, flank A only
        pairs = tuple(PairMean(1, "entry", "A", 2 * math.pi * k / z2, {}) for k in ks)
        return StudyPoint(z2, True, "", len(ks), pairs)

    # Z2 = 18, 20, 22: pitch 20, 18, 16.4 deg; a fourth roller at 2 pitches only at Z2 = 22;
    # Z2 = 24 refused, Z2 = 26 a fresh start
    points = (
        point(18, (-1, 0, 1)),
        point(20, (-1, 0, 1)),
        point(22, (-1, 0, 1, 2)),
        StudyPoint(24, False, "refused", 0, ()),
        point(26, (0,)),
    )
    tracks = roller_tracks(StudyResult("roller_count", 0.0, "fixed", points))
    got = sorted(
        (t.values, tuple(round(math.degrees(pm.phi2), 1) for pm in t.pairs)) for t in tracks
    )
    assert got == sorted(
        [
            ((18, 20, 22), (-20.0, -18.0, -16.4)),
            ((18, 20, 22), (0.0,) * 3),
            ((18, 20, 22), (20.0, 18.0, 16.4)),
            ((22,), (32.7,)),
            ((26,), (0.0,)),
        ]
    )
