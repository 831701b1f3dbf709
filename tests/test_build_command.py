"""``rollerworm build``: files, report, atomic writes and one-line errors."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR

from rollerworm.cad import surfaces as sf
from rollerworm.cli import main

SAMPLE = str(SAMPLES_DIR / "paper-a75-z20.toml")


@pytest.fixture(scope="module")
def build_dir(sample_build):
    return sample_build  # every format, at phi1 = 5 deg (conftest)


def test_build_writes_every_file_and_no_temporaries(build_dir):
    names = {p.name for p in build_dir.iterdir()}
    assert names == {
        "worm.step",
        "wheel.step",
        "assembly.step",
        "worm.stl",
        "wheel.stl",
        "roller.stl",
        "pin.stl",
        "worm.3mf",
        "wheel.3mf",
        "assembly.3mf",
        "assembly.glb",
        "preview.png",
        "report.json",
    }
    assert set(json.loads((build_dir / "report.json").read_text())["files"]) == names
    assert all(p.stat().st_size > 0 for p in build_dir.iterdir())


def test_report_holds_design_summary_and_measured_figures(build_dir):
    from rollerworm.geometry.params import load_params
    from rollerworm.geometry.rules import resolve
    from rollerworm.geometry.summary import describe

    report = json.loads((build_dir / "report.json").read_text())
    summary = describe(resolve(load_params(SAMPLE)))
    assert set(summary) <= set(report)
    assert report["worm_length_mm"] == pytest.approx(summary["worm_length_mm"])
    assert report["max_flank_deviation_mm"] <= 1e-3
    assert report["worm_face_count"] > 4 and report["wheel_solid_count"] == 41
    # the sample's worm is sewn from its faces: no Boolean, no fallback named
    assert report["worm_construction"] == "assembled from its faces"
    assert report["assembly_phi2_deg"] == pytest.approx(5 / 20)
    assert report["timings"]["total_s"] > 0


def test_stl_file_volume_matches_step_volume(build_dir):
    import cadquery as cq
    import trimesh

    mesh = trimesh.load(build_dir / "worm.stl")
    step = cq.importers.importStep(str(build_dir / "worm.step")).solids().vals()
    assert mesh.is_watertight and len(step) == 1
    assert mesh.volume == pytest.approx(sf.volume(step[0].wrapped), rel=1e-3)


def test_preview_is_a_png_image(build_dir):
    from matplotlib.image import imread

    img = imread(build_dir / "preview.png")
    assert img.ndim == 3 and img.shape[0] > 100 and np.ptp(img[..., :3]) > 0.2


def test_unwritable_out_is_a_one_line_error(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["build", SAMPLE, "--out", str(blocker / "sub"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--out" in err[0]


@pytest.mark.parametrize(
    "args, word",
    [
        (["--set", "roller_radius=-1"], "roller_radius"),
        (["--formats", "step,obj"], "--formats"),
        (["--stl-tolerance", "0"], "--stl-tolerance"),
    ],
)
def test_bad_input_fails_before_anything_is_written(tmp_path, capsys, args, word):
    out = tmp_path / "out"
    assert main(["build", SAMPLE, "--out", str(out), "--quiet", *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and word in err[0]
    assert not (out / "report.json").exists()


def test_failed_write_leaves_no_file_that_looks_finished(tmp_path):
    from rollerworm.export.atomic import atomic_path

    target = tmp_path / "worm.step"
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_stl_stays_watertight_when_float32_merges_close_vertices(tmp_path):
    import trimesh

    from rollerworm.export.stl import write_stl

    box = trimesh.creation.box(extents=(100.0, 100.0, 100.0))
    v, f = box.vertices.copy(), box.faces.copy()
    # split one edge at a point 1e-7 mm from its corner (float32 spacing at 50 mm: 3.8e-6 mm)
    a, b = f[0, 0], f[0, 1]
    split = len(v)
    v = np.vstack([v, v[a] + (v[b] - v[a]) * 1e-7 / np.linalg.norm(v[b] - v[a])])
    faces = []
    for tri in f:
        t = list(tri)
        if a in t and b in t:
            i, j = t.index(a), t.index(b)
            first, second = list(t), list(t)
            first[j], second[i] = split, split
            faces += [first, second]
        else:
            faces.append(t)
    fine = trimesh.Trimesh(v, np.array(faces), process=False)
    assert fine.is_watertight and len(fine.faces) == 14
    write_stl(tmp_path / "box.stl", fine.vertices, fine.faces)
    back = trimesh.load(tmp_path / "box.stl")
    assert back.is_watertight
    assert back.volume == pytest.approx(1e6, rel=1e-6)


def test_tessellation_drops_a_doubled_ear_but_keeps_the_closed_mesh():
    """A triangle meshed by both faces of a sharp edge, wound both ways, makes the edge a
    4-triangle edge (random design a = 121.06, Z1 = 2); the pair is dropped, nothing else."""
    import trimesh

    from rollerworm.geometry.triangles import drop_cancelling_pairs

    box = trimesh.creation.box(extents=(10.0, 20.0, 30.0))
    x, y = box.faces[0, :2]
    w = next(k for k in range(8) if not np.any(np.all(np.isin(box.faces, [x, y, k]), axis=1)))
    doubled = np.vstack([box.faces, [[x, y, w]], [[x, w, y]]])  # on the existing edge x-y
    assert not trimesh.Trimesh(box.vertices, doubled, process=False).is_watertight
    kept = drop_cancelling_pairs(doubled)
    assert len(kept) == len(box.faces)
    assert sorted(map(tuple, np.sort(kept, 1))) == sorted(map(tuple, np.sort(box.faces, 1)))
    back = trimesh.Trimesh(box.vertices, kept, process=False)
    assert back.is_watertight and back.volume == pytest.approx(6000.0, rel=1e-12)


def plate_area(vertices, triangles, tol=1e-6):
    """Area (mm^2) of the triangles lying on the plate z = 0 (within ``tol`` mm)."""
    tri = np.asarray(vertices)[np.asarray(triangles)]
    flat = np.all(np.abs(tri[..., 2]) <= tol, axis=1)
    cross = np.cross(tri[flat, 1] - tri[flat, 0], tri[flat, 2] - tri[flat, 0])
    return float(np.linalg.norm(cross, axis=1).sum() / 2)


def test_every_stl_lies_on_the_build_plate_flat_face_down(build_dir):
    import trimesh

    from rollerworm.geometry.params import load_params
    from rollerworm.geometry.rules import resolve
    from rollerworm.geometry.wheel import WheelLayout

    d = resolve(load_params(SAMPLE))
    w = WheelLayout.of(d)
    report = json.loads((build_dir / "report.json").read_text())
    assert report["print_parts"] == {"worm.stl": 1, "wheel.stl": 1, "roller.stl": 20, "pin.stl": 20}
    # the face on the plate, analytic: disk front face minus the pin holes, roller ring, pin
    plate = {
        "wheel.stl": math.pi * (w.outer_radius**2 - w.bore_radius**2 - w.z2 * w.pin_radius**2),
        "roller.stl": math.pi * (w.R**2 - w.pin_radius**2),
        "pin.stl": math.pi * w.pin_radius**2,
    }
    heights = {
        "worm.stl": d.worm_length,
        "wheel.stl": 2 * w.thickness,
        "roller.stl": w.u_max - w.u_min,
        "pin.stl": w.back - w.u_min,
    }
    for name, height in heights.items():
        mesh = trimesh.load(build_dir / name)
        assert mesh.is_watertight and mesh.volume > 0, name
        lo, hi = mesh.bounds
        assert lo[2] == pytest.approx(0.0, abs=1e-6) and hi[2] == pytest.approx(height, abs=1e-4)
        assert (lo[:2] + hi[:2]) == pytest.approx([0.0, 0.0], abs=1e-4), name  # centred
        area = plate_area(mesh.vertices, mesh.faces)
        if name in plate:  # polygons inscribed in the circles: area within the chord error
            assert area == pytest.approx(plate[name], rel=2e-3), name
        else:  # the worm's end face: the blank's face inside the chamfer, less the grooves
            assert 0.3 * math.pi * d.tip_radius**2 < area < math.pi * d.tip_radius**2
    # the disk lies on the face the rollers stand on: its hub points up
    disk = trimesh.load(build_dir / "wheel.stl")
    assert plate_area(disk.vertices, disk.faces) > 4 * math.pi * w.hub_radius**2


@pytest.mark.proof  # a whole build (~8 s)
def test_build_exits_1_and_keeps_its_files_when_the_worm_audit_fails(tmp_path, monkeypatch, capsys):
    # the real audit with a flank bound below the worm's measured deviation (~1e-6 mm)
    monkeypatch.setattr("rollerworm.cad.audit.MAX_DEVIATION_MM", 1e-12)
    out = tmp_path / "out"
    assert main(["build", SAMPLE, "--out", str(out), "--quiet", "--formats", "step"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("rollerworm build: FAIL worm audit: flank deviation")
    report = json.loads((out / "report.json").read_text())
    assert not report["worm_audit"]["passed"] and (out / "worm.step").is_file()
