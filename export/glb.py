"""Binary glTF 2.0 (GLB) files of named, placed meshes, written atomically."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from ..geometry.triangles import float32_triangles
from .atomic import atomic_path
from .mesh_part import MeshPart

# glTF is y-up: the root node turns the z axis of the file's frame to +y (x stays)
_GLTF_Y_UP = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])
_GLTF_FLOAT, _GLTF_UINT32 = 5126, 5125  # accessor component types (glTF 2.0, section 3.6.2)
_GLTF_VERTICES, _GLTF_INDICES = 34962, 34963  # buffer view targets


def write_glb(target: Path, parts: list[MeshPart], root: str) -> bytes:
    """Write :func:`glb_bytes` of the parts to ``target`` (atomically); returns the bytes."""
    data = glb_bytes(parts, root)
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
    return data


def glb_bytes(parts: list[MeshPart], root: str) -> bytes:
    """Parts as a binary glTF 2.0 file: under one root node ``root`` (turning z up to glTF's
    +y), one node and one mesh per part, both named like the part and placed by its
    ``placement``; one material per part kind, named by the kind (``worm``, ``disk``,
    ``roller``, ``pin``), its base colour the part's ``rgb``.

    Made directly (numpy and json; Khronos, glTF 2.0 specification, 2021, sections 3 and
    4.4 "GLB file format"): trimesh, which wrote it before, costs ~0.7 s to import.
    """
    chunks: list[bytes] = []
    views: list[dict[str, int]] = []
    accessors: list[dict[str, Any]] = []
    meshes: list[dict[str, Any]] = []
    materials: dict[str, dict[str, Any]] = {}
    offset = 0

    def add(data: np.ndarray, target_kind: int, **accessor: Any) -> int:
        nonlocal offset
        raw = data.tobytes()
        views.append(dict(buffer=0, byteOffset=offset, byteLength=len(raw), target=target_kind))
        chunks.append(raw + b"\0" * (-len(raw) % 4))  # every view starts 4-byte aligned
        offset += len(chunks[-1])
        accessors.append(dict(bufferView=len(views) - 1, **accessor))
        return len(accessors) - 1

    children: list[int] = []
    nodes: list[dict[str, Any]] = [
        dict(name=root, matrix=_column_major(_GLTF_Y_UP), children=children)
    ]
    for part in parts:
        kind = part.kind
        if kind not in materials:
            materials[kind] = dict(
                name=kind,
                pbrMetallicRoughness=dict(
                    baseColorFactor=[*part.rgb, 1.0], metallicFactor=0.3, roughnessFactor=0.5
                ),
            )
        # glTF stores float32: keep vertices distinct there, as in the STL, so it stays closed
        vertices = float32_triangles(part.vertices, np.arange(len(part.vertices)))
        position = add(
            vertices,
            _GLTF_VERTICES,
            componentType=_GLTF_FLOAT,
            count=len(vertices),
            type="VEC3",
            min=vertices.min(0).tolist(),
            max=vertices.max(0).tolist(),
        )
        indices = add(
            np.asarray(part.triangles, dtype=np.uint32).ravel(),
            _GLTF_INDICES,
            componentType=_GLTF_UINT32,
            count=int(np.size(part.triangles)),
            type="SCALAR",
        )
        meshes.append(
            dict(
                name=part.name,
                primitives=[
                    dict(
                        attributes=dict(POSITION=position),
                        indices=indices,
                        material=list(materials).index(kind),
                        mode=4,
                    )
                ],
            )
        )
        children.append(len(nodes))
        nodes.append(
            dict(name=part.name, mesh=len(meshes) - 1, matrix=_column_major(part.placement))
        )
    gltf = dict(
        asset=dict(version="2.0", generator="rollerworm"),
        scene=0,
        scenes=[dict(nodes=[0])],
        nodes=nodes,
        meshes=meshes,
        materials=list(materials.values()),
        accessors=accessors,
        bufferViews=views,
        buffers=[dict(byteLength=offset)],
    )
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary = b"".join(chunks)
    header = np.array([0x46546C67, 2, 12 + 8 + len(text) + 8 + len(binary)], dtype="<u4")
    return b"".join(
        [
            header.tobytes(),
            np.array([len(text), 0x4E4F534A], dtype="<u4").tobytes(),
            text,
            np.array([len(binary), 0x004E4942], dtype="<u4").tobytes(),
            binary,
        ]
    )


def _column_major(m: np.ndarray) -> list[float]:
    """A 4x4 matrix as glTF stores it: 16 numbers, column by column."""
    return [float(x) for x in np.asarray(m, dtype=float).T.ravel()]
