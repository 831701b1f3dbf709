"""What the faster build does differently gives the same files and figures (issue 16).

Each test sets the new code beside an independent reference: cadquery's own STEP assembly
writer, trimesh's glTF reader and writer, exact OCCT distances, per-part tessellation, the
Boolean cut with one tool per worm start.
"""

from __future__ import annotations

import math
import os
from dataclasses import replace

import numpy as np
import pytest
from cad_samples import SAMPLES_DIR, built
from test_startup import _probe

from rollerworm.cad import surfaces as sf
from rollerworm.geometry.meridian import chamfered_tube

SAMPLE = str(SAMPLES_DIR / "paper-a75-z20.toml")


# --- STEP assemblies without cadquery --------------------------------------------------------


def _step_tree(path):
    """Every product and instance of a STEP file as read by OCCT's XCAF reader: nested tuples
    (instance name, product name, colour (sRGB, 6 digits) or None, placement (3x4, 9 digits),
    the children or the solid's face count and bounding box (mm, 6 digits))."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib
    from OCP.Quantity import Quantity_Color, Quantity_TypeOfColor
    from OCP.TDF import TDF_Label, TDF_LabelSequence
    from OCP.XCAFDoc import XCAFDoc_ColorType
    from test_files import _free_labels, _xcaf

    from rollerworm.cad.step_io import label_name

    doc, tool, colours = _xcaf(path)

    def node(label, placement):
        product = TDF_Label()
        if tool.IsReference_s(label):
            tool.GetReferredShape_s(label, product)
        else:
            product = label
        colour = Quantity_Color()
        rgb = (
            tuple(round(c, 6) for c in colour.Values(Quantity_TypeOfColor.Quantity_TOC_sRGB))
            if colours.GetColor_s(product, XCAFDoc_ColorType.XCAFDoc_ColorSurf, colour)
            else None
        )
        if tool.IsAssembly_s(product):
            seq = TDF_LabelSequence()
            tool.GetComponents_s(product, seq, False)
            body = tuple(
                node(seq.Value(i), tool.GetLocation_s(seq.Value(i)).Transformation())
                for i in range(1, seq.Length() + 1)
            )
        else:  # the solid's faces and bounding box, mm: cheaper than its volume, as telling
            shape = tool.GetShape_s(product)
            box = Bnd_Box()
            BRepBndLib.Add_s(shape, box)
            body = (sf.face_count(shape), tuple(round(x, 6) + 0.0 for x in box.Get()))
        where = tuple(
            round(placement.Value(i, j), 9) + 0.0 for i in range(1, 4) for j in range(1, 5)
        )
        return label_name(label), label_name(product), rgb, where, body

    from OCP.gp import gp_Trsf

    (top,) = _free_labels(tool)
    return node(top, gp_Trsf()), doc


@pytest.mark.parametrize("which", ["wheel", "assembly"])
def test_assembly_step_reads_back_as_cadquerys_own_writer_gives_it(which, tmp_path):
    """The OCP tree writer and cadquery's ``toCAF`` (the writer before) give STEP files with the
    same products, instance names, colours, placements and solids."""
    from cadquery.occ_impl.assembly import toCAF

    from rollerworm.cad.step_io import write_step
    from rollerworm.export.step import write_assembly

    _, model = built("paper-a75-z20")
    model = type(model)(model.design, model.worm_solid, model.wheel_parts, math.radians(23.0))
    tree = model.wheel_tree if which == "wheel" else model.assembly_tree
    ours, theirs = tmp_path / "ours.step", tmp_path / "theirs.step"
    write_assembly(ours, tree)
    cq_assembly = model.wheel if which == "wheel" else model.assembly
    _, doc = toCAF(cq_assembly, coloredSTEP=True)
    write_step(theirs, doc)
    (mine, _), (ref, _) = _step_tree(ours), _step_tree(theirs)
    assert mine[1] == ("wheel" if which == "wheel" else "drive")
    # toCAF leaves a sub-assembly's instance unnamed, which the reader shows by its entity
    # number (the old writer named it after its product afterwards; the new one does it too)
    if which == "assembly":
        ref = ref[:4] + (tuple((c[1],) + c[1:] if c[0].isdigit() else c for c in ref[4]),)
    assert mine == ref
    # and a cadquery Assembly handed to write_assembly goes through the same tree
    write_assembly(tmp_path / "via.step", cq_assembly)
    assert _step_tree(tmp_path / "via.step")[0] == mine


# --- GLB without trimesh ---------------------------------------------------------------------


def _parts():
    from rollerworm.pipelines.build import mesh_part

    box_v = np.array([[x, y, z] for x in (0, 1) for y in (0, 2) for z in (0, 3)], float)
    box_t = np.array(
        [
            [0, 1, 3],
            [0, 3, 2],
            [4, 6, 7],
            [4, 7, 5],
            [0, 4, 5],
            [0, 5, 1],
            [2, 3, 7],
            [2, 7, 6],
            [0, 2, 6],
            [0, 6, 4],
            [1, 5, 7],
            [1, 7, 3],
        ]
    )
    q = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))[0]
    turn = np.eye(4)  # a proper rotation and a translation
    turn[:3, :3] = q * np.sign(np.linalg.det(q))
    turn[:3, 3] = [75.0, 1.5, -2.0]
    return [
        mesh_part("worm", box_v * 10 + 0.123456789, box_t),
        replace(mesh_part("roller_01", box_v + 5, box_t), placement=turn),
        replace(mesh_part("roller_02", box_v - 5, box_t), placement=turn @ turn),
        replace(mesh_part("disk", box_v * 3, box_t), placement=turn @ turn @ turn),
    ]


def _scene(path):
    import trimesh

    scene = trimesh.load(path)
    return {
        node: (
            scene.graph[node][0],
            scene.geometry[g].vertices,
            scene.geometry[g].faces,
            scene.geometry[g].visual.material.name,
            tuple(scene.geometry[g].visual.material.baseColorFactor),
        )
        for node in scene.graph.nodes_geometry
        for g in [scene.graph[node][1]]
    }


def test_glb_reads_back_with_trimesh_exactly_as_trimeshs_own_writer_gives_it(tmp_path):
    """The hand-written GLB and trimesh's export of the same parts (the writer before) are
    the same scene to trimesh's reader: nodes, world placements, float32 vertices, triangles,
    material names and linear base colours."""
    import trimesh
    from OCP.Quantity import Quantity_TypeOfColor
    from trimesh.visual import TextureVisuals
    from trimesh.visual.material import PBRMaterial

    from rollerworm.cad.assembly import part_colour
    from rollerworm.cad.colours import part_kind
    from rollerworm.export.glb import _GLTF_Y_UP, write_glb

    parts = _parts()
    write_glb(tmp_path / "ours.glb", parts, root="drive")
    scene = trimesh.Scene()  # the writer of before, verbatim
    scene.graph.update(frame_from=scene.graph.base_frame, frame_to="drive", matrix=_GLTF_Y_UP)
    for part in parts:
        rgb = part_colour(part.name).GetRGB().Values(Quantity_TypeOfColor.Quantity_TOC_RGB)
        material = PBRMaterial(
            name=part_kind(part.name),
            metallicFactor=0.3,
            roughnessFactor=0.5,
            baseColorFactor=[*rgb, 1.0],
        )
        mesh = trimesh.Trimesh(
            part.vertices.astype(np.float32),
            part.triangles,
            process=False,
            visual=TextureVisuals(material=material),
        )
        scene.add_geometry(
            mesh,
            node_name=part.name,
            geom_name=part.name,
            parent_node_name="drive",
            transform=part.placement,
        )
    (tmp_path / "theirs.glb").write_bytes(scene.export(file_type="glb"))
    ours, theirs = _scene(tmp_path / "ours.glb"), _scene(tmp_path / "theirs.glb")
    assert sorted(ours) == sorted(theirs) == sorted(p.name for p in parts)
    for name, (m, v, t, material, colour) in ours.items():
        m2, v2, t2, material2, colour2 = theirs[name]
        assert np.allclose(m, m2, atol=1e-12) and np.array_equal(v, v2)
        assert np.array_equal(t, t2) and material == material2 == part_kind(name)
        assert colour == colour2
    part = parts[1]  # and the world placement is the part's, below the z-up turn
    assert np.allclose(ours["roller_01"][0], _GLTF_Y_UP @ part.placement, atol=1e-12)


# --- the audit's distances --------------------------------------------------------------------


def test_face_distances_equal_occts_exact_distances():
    """distances_to_faces (one projector and classifier per face) against
    BRepExtrema_DistShapeShape point by point: analytic flank points, points pushed 0.02 mm
    off the flank and points beyond the worm's end (the exact fallback)."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape
    from OCP.gp import gp_Pnt
    from OCP.TopAbs import TopAbs_SHELL

    from rollerworm.cad.audit import distances_to_faces
    from rollerworm.geometry.flank_samples import random_flank_points

    d, model = built("paper-a75-z20")
    worm = model.worm_solid.shape
    (shell,) = sf.subshapes(worm, TopAbs_SHELL)  # to a solid, an inside point is at 0
    pts, _ = random_flank_points(d, 4, seed=5)
    off = pts + 0.02 * np.random.default_rng(1).normal(size=pts.shape) / math.sqrt(3)
    beyond = np.array([[0.0, 0.0, d.worm_length / 2 + 0.7], [d.tip_radius + 0.01, 0, 0]])
    points = np.concatenate([pts, off, beyond])
    exact = [
        BRepExtrema_DistShapeShape(
            BRepBuilderAPI_MakeVertex(gp_Pnt(*map(float, p))).Vertex(), shell
        ).Value()
        for p in points
    ]
    assert distances_to_faces(worm, points) == pytest.approx(exact, abs=1e-9)


# --- the wheel meshed once per part kind ------------------------------------------------------


def test_turned_roller_and_pin_meshes_lie_on_their_own_solids():
    """Every vertex of the turned copies of roller 1's and pin 1's mesh lies on the B-rep of
    its own roller / pin (to float32 resolution: the nodes leave OCCT as float32), and each
    mesh encloses its part's volume."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape
    from OCP.gp import gp_Pnt

    from rollerworm.cad.wheel import wheel_meshes
    from rollerworm.geometry.triangles import mesh_volume

    d, model = built("paper-a75-z20")
    meshes = wheel_meshes(model.wheel_parts, 0.01)
    shapes = dict(model.wheel_parts.named())
    assert [m[0] for m in meshes] == list(shapes)
    for name in ("roller_07", "pin_13", "disk"):
        _, v, t = next(m for m in meshes if m[0] == name)
        worst = max(
            BRepExtrema_DistShapeShape(
                BRepBuilderAPI_MakeVertex(gp_Pnt(*map(float, p))).Vertex(), shapes[name]
            ).Value()
            for p in v[:: max(1, len(v) // 40)]
        )
        # a wrong turn would put them millimetres off
        assert worst < 2 * np.spacing(np.float32(np.abs(v).max())), name
        # a closed mesh within 0.01 mm of the faces: volume within 0.01 mm x area
        assert abs(mesh_volume(v, t) - sf.volume(shapes[name])) <= 0.01 * sf.area(shapes[name])


# --- the multi-start cut ----------------------------------------------------------------------


@pytest.mark.proof
def test_multi_start_worm_cut_with_one_compound_tool_equals_one_tool_per_start():
    """The two-start sample's grooves cut as one compound tool (the new way) and as one tool per
    start (the old way, 6x slower): the same faces, volume and area."""
    import rollerworm.cad.worm as cw
    from rollerworm.geometry.groove import sample_groove

    d, model = built("z1-2")
    ((z_range, offsets),) = d.sections()
    shell = sf.sew_solid(cw.groove_faces(sample_groove(d, offsets, z_range)))
    tools = [shell] + [sf.rotated_z(shell, 2 * math.pi * k / d.z1) for k in range(1, d.z1)]
    blank = sf.revolved(
        chamfered_tube(d.tip_radius, cw._turned_bore(d), *z_range, d.params.worm_chamfer)
    )
    old = sf.single_solid(sf.boolean("cut", [blank], tools), "old")
    # the compound cut of the Boolean fallback (the model's worm is sewn from its faces)
    new = cw._section(d, z_range, offsets, cw.SAMPLINGS[0])[0]
    assert sf.face_count(new) == sf.face_count(old)
    assert sf.volume(model.worm_solid.shape) == pytest.approx(sf.volume(old), rel=1e-6)
    assert sf.volume(new) == pytest.approx(sf.volume(old), rel=1e-9)
    assert sf.area(new) == pytest.approx(sf.area(old), rel=1e-6)


@pytest.mark.proof
def test_an_invalid_compound_cut_is_redone_with_one_tool_per_start():
    """The design of the 300-design run (seed 2026, case seed 2061) whose compound cut comes out
    invalid, at the length the cut-through rule gave it until the 1,000-design run: the
    fallback's cut is redone with one tool per start, and is the worm. At the length the rule
    gives it now, 0.86 mm shorter, it is sewn from its faces."""
    from rollerworm.cad.audit import audit_worm
    from rollerworm.cad.surfaces import is_valid
    from rollerworm.cad.worm import build_worm
    from rollerworm.geometry.params import params_from_mapping
    from rollerworm.geometry.rules import resolve

    resolved = resolve(
        params_from_mapping(
            dict(
                centre_distance=131.174,
                worm_starts=3,
                roller_count=32,
                roller_radius=9.774,
                throat_coefficient=0.153,
                hand="left",
                layout="single",
            )
        )
    )
    import rollerworm.cad.worm as cw

    sewn = build_worm(resolved)
    assert resolved.worm_length == pytest.approx(37.1274, abs=1e-4)
    assert sewn.construction == "assembled from its faces"
    design = resolved.with_length(37.984800714179876)  # the rule's length until then

    # the Boolean fallback: the compound cut is redone per start, valid, 59 faces
    ((z_range, offsets),) = design.sections()
    cut = cw._section(design, z_range, offsets, cw.SAMPLINGS[0])[0]
    assert is_valid(cut) and sf.face_count(cut) == 59
    # this design's sampled groove intersects itself near the worm end (its bottom crosses
    # flank B on the end plane, docs/model.md section 15): its faces cannot be sewn without
    # that intersection's cut, in any band layout, so the build falls back to the Boolean and
    # says where
    worm = build_worm(design)
    plane = "on the blank's plane at z = 18.992 mm, in (x, y): two trim curves cross near"
    assert worm.construction == (
        "Boolean cut of the blank by the groove (groove continued 0.5 deg, 25 columns), "
        f"after assembled from its faces: {plane} (10.104, 14.712); "
        f"assembled from its faces (groove continued 1.7 deg, 25 columns): {plane} "
        "(10.077, 14.690); "
        f"assembled from its faces (groove continued 2.9 deg, 25 columns): {plane} "
        "(10.077, 14.690)"
    )
    shape = worm.shape
    assert is_valid(shape)
    assert sf.volume(shape) == pytest.approx(sf.volume(cut), rel=1e-6)
    audit = audit_worm(design, shape, flank_points=100, stl_tolerance=0.05)
    assert audit.passed, audit.failures


# --- the forked writer ------------------------------------------------------------------------


def test_forked_work_returns_its_result_and_raises_its_error_in_the_parent():
    from rollerworm.export.atomic import OutputError
    from rollerworm.parallel import fork

    def fails():
        raise OutputError("cannot write x.step: No space left on device")

    assert fork.start(lambda: {"pid": os.getpid()}).join()["pid"] != os.getpid()
    with pytest.raises(OutputError, match="No space left"):
        fork.start(fails).join()
    assert fork.start(lambda: 7, fork=False).join() == 7  # where there is no fork


@pytest.mark.proof  # a whole build: CI runs it with the proofs
def test_a_failing_step_file_of_the_child_removes_every_file_of_the_build(tmp_path, monkeypatch):
    """The STEP files are written in the forked child: its failure is the build's, one line,
    exit 1, and the mesh files the parent wrote meanwhile are removed too."""
    from test_files import _fake_step_writer

    from rollerworm.cli import main

    _fake_step_writer(monkeypatch, status_ok=False, cut=0.6)
    out = tmp_path / "out"
    assert main(["build", SAMPLE, "--out", str(out), "--quiet", "--formats", "step,stl"]) == 1
    assert list(out.iterdir()) == []


@pytest.mark.proof  # a whole build in a fresh process: CI runs it with the proofs
def test_build_and_check_load_neither_cadquery_nor_trimesh(tmp_path):
    """The whole build (STEP, STL, GLB) and a check of its STEP worm run on OCP alone; the
    build's parent process does not load matplotlib either (its child draws the preview)."""
    # a whole build: a generous timeout, for a machine shared by several test runs
    heavy = _probe(["build", SAMPLE, "--out", str(tmp_path), "--quiet"], timeout=900)
    assert heavy["code"] == 0
    assert not {"cadquery", "trimesh", "vtk", "matplotlib"} & set(heavy["heavy"]), heavy
    assert (tmp_path / "preview.png").stat().st_size > 0
    heavy = _probe(
        ["check", SAMPLE, "--worm", str(tmp_path / "worm.step"), "--steps", "2", "--quiet"],
        timeout=900,
    )
    assert heavy["code"] == 0 and not {"cadquery", "trimesh", "vtk"} & set(heavy["heavy"])
