"""``rollerworm build`` meshes each part once, and writes ``preview.png`` without matplotlib.

The worm's one triangulation (``cad.audit.mesh_worm``) is what the audit checks and what the
STL, 3MF and GLB files hold; the preview is a z-buffer raster whose PNG, title and legend come
from Pillow.
"""

from __future__ import annotations

import io
import json
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR

SAMPLE = SAMPLES_DIR / "paper-a75-z20.toml"
FORMATS = ("step", "stl", "3mf", "glb")


@pytest.fixture(scope="module")
def counted_build(tmp_path_factory):
    """A whole build of the sample (every format) in this process, with every BRepMesh call of
    this process and every worm triangulation of :func:`mesh_worm` recorded:
    ``(out, report, meshings, worm_meshes, worm_shape)``."""
    from rollerworm.cad import audit, tessellation
    from rollerworm.geometry.params import load_params
    from rollerworm.pipelines import build

    meshings, worm_meshes, models, allocator = [], [], [], []
    real_mesh, real_worm, real_write, real_tasks = (
        tessellation.mesh_faces,
        audit.mesh_worm,
        build._write_meshes,
        build._shared_tasks,
    )
    real_steady, real_loose = build.steady_allocator, build.loose_allocator
    shared: list = []

    def counting_mesh(shape, tolerance, *args):
        meshings.append((shape, tolerance))
        return real_mesh(shape, tolerance, *args)

    def recording_worm(*args, **kwargs):
        worm_meshes.append(real_worm(*args, **kwargs))
        return worm_meshes[-1]

    def recording_tasks(*args):
        shared.extend(real_tasks(*args))
        return shared

    def recording_write(out, model, *args):
        models.append(model)
        allocator.append("meshes")
        return real_write(out, model, *args)

    def steady():
        allocator.append("steady")
        return real_steady()

    def loose():
        allocator.append("loose")
        real_loose()

    out = tmp_path_factory.mktemp("one-mesh")
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tessellation, "mesh_faces", counting_mesh)
        mp.setattr(audit, "mesh_worm", recording_worm)
        mp.setattr(build, "_write_meshes", recording_write)
        mp.setattr(build, "_shared_tasks", recording_tasks)
        mp.setattr(build, "steady_allocator", steady)
        mp.setattr(build, "loose_allocator", loose)
        told = []
        report = build.write_build(load_params(SAMPLE), out, 5.0, 0.01, FORMATS, told.append)
    assert len(told) == len(set(told)) == len(build.build_steps(FORMATS))  # the progress bar
    # freed memory kept in the heap for the design and the solids, handed back before meshing
    assert allocator == ["steady", "loose", "meshes"]
    # the shared tasks (audit parts, worm.step, wheel figures and STEP) ran in either process:
    # how many here depends on the machine's load
    assert len(shared) >= 4
    assert 0 <= report["timings"]["parent_tasks"] <= len(shared)
    for stage in ("checks", "preview", "step", "mesh", "stl", "3mf", "glb"):
        assert report["timings"][f"{stage}_s"] > 0
    return out, report, meshings, worm_meshes, models[0].worm_solid.shape


def test_this_process_meshes_the_worm_once_and_each_wheel_solid_once(counted_build):
    _, _, meshings, worm_meshes, worm = counted_build
    assert len(worm_meshes) == 1
    on_worm = [tol for shape, tol in meshings if shape.IsSame(worm)]
    assert on_worm == [0.01]
    assert len(meshings) == 4  # the worm, the disk, roller 1, pin 1 (the other rollers: turned)


def test_the_audit_checks_the_triangulation_the_mesh_files_hold(counted_build):
    from rollerworm.geometry.triangles import float32_triangles
    from rollerworm.pipelines.print_layout import on_plate

    out, report, _, (mesh,), _ = counted_build
    audit = report["worm_audit"]
    assert audit["passed"], audit["failures"]
    assert audit["stl_tolerance_mm"] == 0.01
    assert audit["stl_triangles"] == report["worm_stl_triangles"] == len(mesh.triangles)
    assert audit["stl_volume_mm3"] == report["worm_stl_volume_mm3"] == mesh.volume_mm3
    # worm.stl: exactly the audited triangles, moved onto the plate, in float32
    raw = (out / "worm.stl").read_bytes()
    n = int(np.frombuffer(raw[80:84], "<u4")[0])
    records = np.frombuffer(
        raw[84:], np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
    )
    assert n == len(records) == len(mesh.triangles)
    expected = float32_triangles(on_plate(mesh.vertices), mesh.triangles)
    assert np.array_equal(records["v"], expected)
    # worm.3mf: the same vertices and triangles
    with zipfile.ZipFile(out / "worm.3mf") as z:
        model = z.read("3D/3dmodel.model").decode()
    assert model.count("<triangle ") == len(mesh.triangles)
    assert model.count("<vertex ") == len(mesh.vertices)
    # assembly.glb: the worm mesh's index accessor holds the same triangles
    glb = (out / "assembly.glb").read_bytes()
    length = int(np.frombuffer(glb[12:16], "<u4")[0])
    gltf = json.loads(glb[20 : 20 + length])
    worm = next(m for m in gltf["meshes"] if m["name"] == "worm")
    indices = gltf["accessors"][worm["primitives"][0]["indices"]]
    assert indices["count"] == 3 * len(mesh.triangles)


def test_an_audit_given_a_mesh_checks_that_mesh_and_makes_none(monkeypatch):
    from cad_samples import built

    from rollerworm.cad import audit, tessellation

    design, model = built("paper-a75-z20")
    mesh = audit.mesh_worm(model.worm_solid.shape, 0.02)
    monkeypatch.setattr(tessellation, "mesh_faces", None)  # no meshing now
    result = audit.audit_worm(design, model.worm_solid.shape, flank_points=20, mesh=mesh)
    assert result.passed, result.failures
    assert result.triangulation[0] is mesh.vertices and result.triangulation[1] is mesh.triangles
    assert result.stl_tolerance_mm == 0.02 and result.stl_triangles == len(mesh.triangles)
    assert result.stl_volume_bound_mm3 == pytest.approx(0.02 * result.area_mm2)
    with pytest.raises(ValueError, match="already"):
        result.with_mesh(mesh)


def test_an_open_or_wrong_volume_mesh_fails_the_audit():
    from dataclasses import replace

    from rollerworm.cad.audit import WormAudit, WormMesh

    brep = WormAudit(1, True, 1e-7, 1000.0, 500.0, 10, 1e-4, 20)
    v, t = np.zeros((3, 3)), np.array([[0, 1, 2]])
    good = WormMesh(0.01, v, t, 0, 1004.0)  # within 0.01 x 500 = 5 mm^3
    assert brep.with_mesh(good).passed
    failures = brep.with_mesh(replace(good, open_edges=3, volume_mm3=1006.0)).failures
    assert len(failures) == 2
    assert "3 open edges" in failures[0] and "deflection x area" in failures[1]


def test_png_of_rgb_round_trips_through_pillow():
    from PIL import Image

    from rollerworm.export.png import SIGNATURE, png_of_rgb

    pixels = np.full((40, 70, 3), 255, np.uint8)
    pixels[10:20, 5:50] = (200, 30, 10)
    data = png_of_rgb(pixels)
    assert data.startswith(SIGNATURE)
    back = np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))
    assert back.shape == (40, 70, 3) and np.array_equal(back, pixels)
    with pytest.raises(ValueError, match="uint8"):
        png_of_rgb(pixels.astype(float))


# a fresh interpreter building the sample (~10 s): the proof set keeps the default set < 5 min
@pytest.mark.proof
def test_the_preview_is_written_without_matplotlib(tmp_path):
    """In a fresh interpreter: the sample's preview drawn and written, matplotlib never
    imported; the image has the preview's size, the panels' parts and dark text in the title
    band and the legend band."""
    code = f"""
import sys
from pathlib import Path
from rollerworm.cad.model import build
from rollerworm.export.png import png_of_rgb, write_png
from rollerworm.figures.preview import preview_image
from rollerworm.geometry.params import load_params
from rollerworm.geometry.rules import resolve

model = build(resolve(load_params({str(SAMPLE)!r})), 5.0)
write_png(Path({str(tmp_path / "preview.png")!r}), png_of_rgb(preview_image(model, parallel=False)))
print("matplotlib" in sys.modules, any(m.startswith("matplotlib.") for m in sys.modules))
"""
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        cwd=tmp_path,
        timeout=600,
    )
    assert done.stdout.split() == ["False", "False"], done.stderr
    from PIL import Image

    from rollerworm.figures import preview

    image = np.asarray(Image.open(tmp_path / "preview.png").convert("RGB")).astype(int)
    (width, height), corners, _ = preview.layout(*_design_and_angle())
    assert image.shape == (height, width, 3) == (660, 1320, 3)
    top = corners["whole"][1]
    dark = image.max(axis=2) < 100
    assert dark[: top // 2].sum() > 500  # the title
    assert dark[top // 2 : top].sum() > 300  # the panel captions
    assert dark[top + round(preview.PANEL_INCHES["whole"][1] * preview.DPI) :].sum() > 300
    panels = image[top : top + 550]
    assert (np.abs(panels - 255).max(axis=2) > 30).mean() > 0.2  # the drive, not background


def _design_and_angle():
    import math

    from rollerworm.geometry.params import load_params
    from rollerworm.geometry.rules import resolve

    return resolve(load_params(SAMPLE)), math.radians(5.0)


def test_a_task_queue_hands_each_task_to_one_process():
    from rollerworm.parallel import fork

    queue = fork.task_queue(40)
    try:
        child = fork.start(lambda: [k for k in iter(queue.claim, None)])
        here = [k for k in iter(queue.claim, None)]
        there = child.join()
    finally:
        queue.close()
    assert sorted(here + there) == list(range(40))
    assert here == sorted(here) and there == sorted(there)  # each takes them in order
    with pytest.raises(ValueError, match="0 to 256"):
        fork.task_queue(257)
