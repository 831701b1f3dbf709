"""The files of ``rollerworm build``: failed writes, 3MF and GLB contents, STEP names, colours."""

from __future__ import annotations

import errno
import math
import os
import pathlib
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR, built

from rollerworm.cad import surfaces as sf
from rollerworm.cli import main

SAMPLE = str(SAMPLES_DIR / "paper-a75-z20.toml")
PHI1 = 5.0  # deg: the assembly files place the worm and the wheel off their zero angles
NS = {"m": "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"}


def _part_names(z2: int) -> list[str]:
    width = max(2, len(str(z2)))
    return (
        ["disk"]
        + [f"roller_{j:0{width}d}" for j in range(1, z2 + 1)]
        + [f"pin_{j:0{width}d}" for j in range(1, z2 + 1)]
    )


@pytest.fixture(scope="module")
def mesh_build(sample_build):
    return sample_build  # built at PHI1 (conftest)


# --- failed writes ----------------------------------------------------------------------


def _fail_glb_half_written(monkeypatch):
    """Path.write_bytes of a GLB file writes half its data, then the disk is full (the PNG
    writer's write_bytes still works)."""
    write_bytes = pathlib.Path.write_bytes

    def full_disk(self, data):
        if self.suffix != ".glb":
            return write_bytes(self, data)
        with open(self, "wb") as fh:
            fh.write(data[: len(data) // 2])
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(pathlib.Path, "write_bytes", full_disk)


def test_disk_full_is_one_line_exit_1_and_leaves_no_file(tmp_path, capsys, monkeypatch):
    out = tmp_path / "out"
    (out).mkdir()
    (out / "report.json").write_text("{}")  # a stale build's report
    _fail_glb_half_written(monkeypatch)
    assert main(["build", SAMPLE, "--out", str(out), "--quiet", "--formats", "step,glb"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("rollerworm: error: ") and "assembly.glb" in err[0]
    assert "No space left on device" in err[0]
    # the complete STEP files written before the GLB are removed too: nothing looks finished
    assert list(out.iterdir()) == []


class _Status:
    def __init__(self, name):
        self.name = name


def _fake_step_writer(monkeypatch, status_ok: bool, cut: float):
    """Replace OCCT's STEP writer by one that writes a fraction ``cut`` of a STEP file."""
    from rollerworm.cad import step_io

    class Writer:
        def __init__(self, *args):
            pass

        def __getattr__(self, name):
            return lambda *args: None

        def Write(self, path):  # noqa: N802
            text = b"ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n" + b"#1=X();\n" * 100
            text += b"ENDSEC;\nEND-ISO-10303-21;\n"
            pathlib.Path(path).write_bytes(text[: int(len(text) * cut)])
            return (
                step_io.IFSelect_ReturnStatus.IFSelect_RetDone
                if status_ok
                else step_io.IFSelect_ReturnStatus.IFSelect_RetStop
            )

    monkeypatch.setattr(step_io, "STEPCAFControl_Writer", Writer)


@pytest.mark.parametrize(
    "status_ok, cut, reason",
    [
        (True, 0.6, "truncated"),  # reports success, stops mid-file: the trailer is missing
        (True, 0.0, "truncated"),  # reports success, writes nothing
        (False, 0.6, "failed"),  # reports failure
    ],
)
def test_step_writer_status_and_trailer_are_checked(tmp_path, monkeypatch, status_ok, cut, reason):
    import cadquery as cq

    from rollerworm.export.atomic import OutputError
    from rollerworm.export.step import write_step_shape

    _fake_step_writer(monkeypatch, status_ok, cut)
    with pytest.raises(OutputError, match=rf"worm\.step: .*{reason}") as caught:
        write_step_shape(tmp_path / "worm.step", cq.Solid.makeBox(1, 2, 3).wrapped, "worm")
    assert len(str(caught.value).splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_complete_step_file_passes_the_trailer_check(tmp_path, monkeypatch):
    import cadquery as cq

    from rollerworm.cad.step_io import step_complete
    from rollerworm.export.step import write_step_shape

    write_step_shape(tmp_path / "box.step", cq.Solid.makeBox(1, 2, 3).wrapped, "box")
    assert step_complete(tmp_path / "box.step")
    data = (tmp_path / "box.step").read_bytes()
    (tmp_path / "cut.step").write_bytes(data[: len(data) - 30])
    assert not step_complete(tmp_path / "cut.step")


@pytest.mark.proof  # a whole build into a small tmpfs (~13 s); the simulated one stays default
@pytest.mark.skipif(
    os.geteuid() != 0 or shutil.which("mount") is None,
    reason="mounting a tmpfs needs root (CI runs as root)",
)
def test_build_on_a_real_full_filesystem(tmp_path, capsys):
    """A 2 MB tmpfs as ``--out``: no STEP file (3.2-3.7 MB) fits; whichever of the two
    processes writes one first reports it (the audit and the STEP files go to whichever is
    free, ``parallel/fork.TaskQueue``)."""
    mnt = tmp_path / "tiny"
    mnt.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(mnt)]).returncode:
        pytest.skip("tmpfs mount refused (no CAP_SYS_ADMIN in this container)")
    try:
        assert main(["build", SAMPLE, "--out", str(mnt / "out"), "--quiet"]) == 1
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and re.search(r"/(worm|wheel|assembly)\.step: ", err[0]), err
        assert list((mnt / "out").iterdir()) == []
    finally:
        subprocess.run(["umount", str(mnt)], check=True)


# --- 3MF --------------------------------------------------------------------------------


def _read_3mf(path):
    """{object name: (vertices, triangles, 4x4 placement)} and the model's unit."""
    with zipfile.ZipFile(path) as z:
        assert "[Content_Types].xml" in z.namelist() and "_rels/.rels" in z.namelist()
        root = ET.fromstring(z.read("3D/3dmodel.model"))
    objects = {}
    for obj in root.iterfind(".//m:resources/m:object", NS):
        v = np.array([[float(x.get(k)) for k in "xyz"] for x in obj.iterfind(".//m:vertex", NS)])
        t = np.array(
            [[int(x.get(k)) for k in ("v1", "v2", "v3")] for x in obj.iterfind(".//m:triangle", NS)]
        )
        objects[obj.get("id")] = (obj.get("name"), v, t)
    parts = {}
    for item in root.iterfind(".//m:build/m:item", NS):
        name, v, t = objects[item.get("objectid")]
        # 3MF: row vectors, "m00 m01 m02 m10 .. m32"
        m = np.array([float(x) for x in item.get("transform").split()]).reshape(4, 3)
        placement = np.eye(4)
        placement[:3, :4] = m.T
        parts[name] = (v, t, placement)
    return parts, root.get("unit")


def _closed_volume(v, t):
    import trimesh

    mesh = trimesh.Trimesh(v, t, process=False)
    assert mesh.is_watertight
    return mesh.volume


def test_3mf_files_hold_every_part_named_in_mm_and_closed(mesh_build):
    d, model = built("paper-a75-z20")
    expected = {
        "worm.3mf": ["worm"],
        "wheel.3mf": _part_names(d.z2),
        "assembly.3mf": ["worm"] + _part_names(d.z2),
    }
    shapes = dict(model.wheel_parts.named(), worm=model.worm_solid.shape)
    for file, names in expected.items():
        parts, unit = _read_3mf(mesh_build / file)
        assert unit == "millimeter" and list(parts) == names, file
        for name, (v, t, _) in parts.items():
            # a mesh within 0.01 mm of the B-rep: its volume is within ~area x 0.01 mm
            assert _closed_volume(v, t) == pytest.approx(sf.volume(shapes[name]), rel=2e-3)


def test_assembly_3mf_places_worm_and_wheel_at_phi1(mesh_build):
    d, _ = built("paper-a75-z20")
    alone, _ = _read_3mf(mesh_build / "worm.3mf")
    wheel, _ = _read_3mf(mesh_build / "wheel.3mf")
    placed, _ = _read_3mf(mesh_build / "assembly.3mf")
    assert np.allclose(alone["worm"][2], np.eye(4)) and np.allclose(wheel["disk"][2], np.eye(4))
    c, s = math.cos(math.radians(PHI1)), math.sin(math.radians(PHI1))
    rz = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])  # Rz(-phi1)
    v, _, m = placed["worm"]
    assert np.allclose(v @ m[:3, :3].T + m[:3, 3], alone["worm"][0] @ rz.T, atol=1e-6)
    # the wheel axis (S2's z) is parallel to Sn's y through (a, 0, 0)
    v, _, m = placed["disk"]
    assert np.allclose(m[:3, :3] @ [0, 0, 1], [0, 1, 0], atol=1e-12)
    assert np.allclose(m[:3, 3], [d.a, 0, 0], atol=1e-9)


def test_3mf_is_read_by_lib3mf_in_strict_mode(mesh_build):
    lib3mf = pytest.importorskip("lib3mf")  # installed with build123d (the test extra)

    wrapper = lib3mf.get_wrapper()
    model = wrapper.CreateModel()
    reader = model.QueryReader("3mf")
    reader.SetStrictModeActive(True)
    reader.ReadFromFile(str(mesh_build / "assembly.3mf"))
    assert reader.GetWarningCount() == 0
    assert model.GetUnit() == lib3mf.ModelUnit.MilliMeter
    objects, names = model.GetMeshObjects(), []
    while objects.MoveNext():
        obj = objects.GetCurrentMeshObject()
        assert obj.IsManifoldAndOriented(), obj.GetName()
        names.append(obj.GetName())
    assert names[:3] == ["worm", "disk", "roller_01"]


# --- GLB --------------------------------------------------------------------------------


def test_glb_has_one_closed_named_mesh_per_part_and_named_materials(mesh_build):
    import trimesh

    d, model = built("paper-a75-z20")
    scene = trimesh.load(mesh_build / "assembly.glb")
    names = ["worm"] + _part_names(d.z2)
    assert sorted(scene.geometry) == sorted(names)
    assert sorted(scene.graph.nodes_geometry) == sorted(names)
    shapes = dict(model.wheel_parts.named(), worm=model.worm_solid.shape)
    for name, mesh in scene.geometry.items():
        assert mesh.is_watertight, name
        assert mesh.volume == pytest.approx(sf.volume(shapes[name]), rel=2e-3), name
        assert mesh.visual.material.name == name.split("_")[0]


def test_glb_places_the_parts_in_sn_with_z_up(mesh_build):
    """World coordinates of the glTF (y up) mapped back to Sn (z up): the worm axis is Sn's z,
    the disk's centre lies on the wheel axis through (a, 0, 0) parallel to y."""
    import trimesh
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    d, model = built("paper-a75-z20")
    scene = trimesh.load(mesh_build / "assembly.glb")
    to_sn = np.array([[1.0, 0, 0], [0, 0, -1], [0, 1, 0]])  # glTF (x, y, z) -> Sn: z_n = y

    def in_sn(node):
        m, geometry = scene.graph[node]
        v = trimesh.transform_points(scene.geometry[geometry].vertices, m)
        return v @ to_sn.T

    worm = in_sn("worm")
    own = scene.geometry["worm"].vertices  # S1
    assert np.allclose(worm[:, 2], own[:, 2], atol=1e-5)  # turned about the worm axis only
    angle = np.arctan2(worm[:, 1], worm[:, 0]) - np.arctan2(own[:, 1], own[:, 0])
    assert np.allclose(np.angle(np.exp(1j * angle)), -math.radians(PHI1), atol=1e-5)
    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(model.wheel_parts.disk, props)
    zc = props.CentreOfMass().Z()  # on S2's axis: (0, 0, zc) -> Sn (a, zc, 0)
    centre = trimesh.Trimesh(in_sn("disk"), scene.geometry["disk"].faces).center_mass
    assert np.allclose(centre, [d.a, zc, 0.0], atol=1e-2)


# --- STEP names and colours ---------------------------------------------------------------


def _xcaf(path):
    from OCP.IFSelect import IFSelect_ReturnStatus
    from OCP.STEPCAFControl import STEPCAFControl_Reader
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDocStd import TDocStd_Document
    from OCP.XCAFApp import XCAFApp_Application
    from OCP.XCAFDoc import XCAFDoc_DocumentTool

    doc = TDocStd_Document(TCollection_ExtendedString("XmlOcaf"))
    XCAFApp_Application.GetApplication_s().InitDocument(doc)
    reader = STEPCAFControl_Reader()
    reader.SetNameMode(True)
    reader.SetColorMode(True)
    assert reader.ReadFile(str(path)) == IFSelect_ReturnStatus.IFSelect_RetDone
    assert reader.Transfer(doc)
    return (
        doc,
        XCAFDoc_DocumentTool.ShapeTool_s(doc.Main()),
        XCAFDoc_DocumentTool.ColorTool_s(doc.Main()),
    )


def _free_labels(tool):
    from OCP.TDF import TDF_LabelSequence

    seq = TDF_LabelSequence()
    tool.GetFreeShapes(seq)
    return [seq.Value(i) for i in range(1, seq.Length() + 1)]


def test_worm_step_is_one_named_coloured_product(tmp_path):
    from OCP.Quantity import Quantity_Color, Quantity_TypeOfColor
    from OCP.XCAFDoc import XCAFDoc_ColorType

    from rollerworm.cad.colours import COLOURS
    from rollerworm.cad.step_io import label_name
    from rollerworm.export.step import write_step_shape

    _, model = built("paper-a75-z20")
    write_step_shape(tmp_path / "worm.step", model.worm_solid.shape, "worm")
    doc, tool, colours = _xcaf(tmp_path / "worm.step")  # noqa: F841 (keeps the labels alive)
    (label,) = _free_labels(tool)
    assert label_name(label) == "worm" and not tool.IsAssembly_s(label)
    colour = Quantity_Color()
    assert colours.GetColor_s(label, XCAFDoc_ColorType.XCAFDoc_ColorSurf, colour)
    assert colour.Values(Quantity_TypeOfColor.Quantity_TOC_sRGB) == pytest.approx(
        COLOURS["worm"], abs=1e-6
    )


def test_assembly_step_names_every_instance(tmp_path):
    from OCP.TDF import TDF_LabelSequence

    from rollerworm.cad.step_io import label_name
    from rollerworm.export.step import write_assembly

    d, model = built("paper-a75-z20")
    write_assembly(tmp_path / "assembly.step", model.assembly)
    doc, tool, _ = _xcaf(tmp_path / "assembly.step")  # noqa: F841 (keeps the labels alive)
    (top,) = _free_labels(tool)
    instances = TDF_LabelSequence()
    tool.GetComponents_s(top, instances, False)
    assert sorted(label_name(instances.Value(i)) for i in range(1, instances.Length() + 1)) == [
        "wheel",
        "worm",
    ]
    every = TDF_LabelSequence()
    tool.GetComponents_s(top, every, True)
    assert sorted(label_name(every.Value(i)) for i in range(1, every.Length() + 1)) == sorted(
        ["wheel", "worm"] + _part_names(d.z2)
    )
