"""3MF (3D Manufacturing Format core specification) files of named meshes, written atomically."""

from __future__ import annotations

import zipfile
from pathlib import Path
from xml.sax.saxutils import escape

import numpy as np

from .atomic import atomic_path
from .mesh_part import MeshPart

_3MF_CONTENT_TYPES = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    '<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
    '<Default Extension="rels" '
    'ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
    '<Default Extension="model" '
    'ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>'
    "</Types>\n"
)
_3MF_RELS = (
    '<?xml version="1.0" encoding="UTF-8"?>\n'
    '<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
    '<Relationship Target="/3D/3dmodel.model" Id="rel0" '
    'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>'
    "</Relationships>\n"
)


def write_3mf(target: Path, parts: list[MeshPart]) -> None:
    """Write parts to a 3MF file (core spec, unit millimeter): one named mesh object and one
    build item per part, each placed by its ``placement``, so a slicer lists them as separate
    printable objects."""
    objects, items = [], []
    for k, part in enumerate(parts, start=1):
        v = np.asarray(part.vertices, dtype=float)
        t = np.asarray(part.triangles, dtype=np.int64)
        objects.append(
            f'<object id="{k}" name="{escape(part.name)}" type="model"><mesh><vertices>'
            + ('<vertex x="%.9g" y="%.9g" z="%.9g"/>' * len(v)) % tuple(v.ravel())
            + "</vertices><triangles>"
            + ('<triangle v1="%d" v2="%d" v3="%d"/>' * len(t)) % tuple(t.ravel())
            + "</triangles></mesh></object>\n"
        )
        # 3MF transforms act on row vectors: the 3x4 matrix is the transposed placement
        transform = " ".join(f"{x:.12g}" for x in np.asarray(part.placement)[:3, :4].T.ravel())
        items.append(
            f'<item objectid="{k}" transform="{transform}" partnumber="{escape(part.name)}"/>'
        )
    model = (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<model unit="millimeter" xml:lang="en-US" '
        'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">\n'
        '<metadata name="Application">rollerworm</metadata>\n<resources>\n'
        + "".join(objects)
        + "</resources>\n<build>"
        + "".join(items)
        + "</build>\n</model>\n"
    )
    with atomic_path(target) as tmp, zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("[Content_Types].xml", _3MF_CONTENT_TYPES)
        z.writestr("_rels/.rels", _3MF_RELS)
        z.writestr("3D/3dmodel.model", model)
