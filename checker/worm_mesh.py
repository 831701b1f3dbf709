"""Where the checked worm comes from: a mesh file, a solid in memory, or the design.

The checker works on one tessellated worm (:class:`WormMesh`) in the worm frame ``S1`` (axis
``z1``, mm). Sources:

* ``.stl`` (or any mesh format trimesh reads): used as is; its own tessellation tolerance is
  whatever the file was written with;
* ``.step`` / ``.stp``: read with OCP's STEP reader and tessellated with an absolute chordal
  deflection ``tol / 2`` (given zones, :mod:`.mesh_zones`: the faces no wheel part can reach
  coarser, with the same check figures);
* a manifold3d ``Manifold``, a ``trimesh.Trimesh`` or a cadquery/OCP shape in memory;
* nothing: the worm is built from the design (:func:`rollerworm.cad.worm.build_worm`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union

import manifold3d as m3d
import numpy as np

from ..geometry.errors import DesignError
from .mesh_zones import MeshZones, ZonesSource

if TYPE_CHECKING:
    from ..geometry.design import Design


@dataclass(frozen=True)
class WormMesh:
    """A watertight worm mesh.

    Attributes:
        vertices: (n, 3) float, worm frame, mm.
        faces: (m, 3) int triangles.
        solid: The same mesh as a manifold3d solid.
        source: Human-readable origin (file name, "design", "memory").
        coarse_below: Worm radius (mm) below which faces of the B-rep may have been meshed
            coarser than ``tol / 2`` (:mod:`.mesh_zones`); ``-inf``: every face at ``tol / 2``.
            A check may use the mesh only if no part comes within this radius.
    """

    vertices: np.ndarray
    faces: np.ndarray
    solid: m3d.Manifold
    source: str
    coarse_below: float = -math.inf

    @property
    def bounds(self) -> np.ndarray:
        """Axis-aligned bounds ``[[xmin, ymin, zmin], [xmax, ymax, zmax]]``, mm."""
        return np.array([self.vertices.min(0), self.vertices.max(0)])


def _from_arrays(vertices, faces, source: str) -> WormMesh:
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.uint32)
    if len(faces) == 0 or vertices.ndim != 2 or vertices.shape[1] != 3:
        raise DesignError(f"worm {source} holds no triangle mesh", None)
    mesh = m3d.Mesh(vert_properties=vertices.astype(np.float32), tri_verts=faces)
    mesh.merge()
    solid = m3d.Manifold(mesh)
    if solid.status() != m3d.Error.NoError or solid.is_empty():
        raise DesignError(
            f"worm {source} is not a closed manifold solid ({solid.status().name})", None
        )
    return _canonical(solid, source)


def _from_manifold(solid: m3d.Manifold, source: str) -> WormMesh:
    if solid.is_empty():
        raise DesignError(f"worm {source} is empty", None)
    return _canonical(solid, source)


def _canonical(solid: m3d.Manifold, source: str) -> WormMesh:
    """The mesh of ``solid``, with the solid rebuilt from that mesh's own arrays
    (:func:`rebuilt`), so a second process given the arrays has the very same solid."""
    out = solid.to_mesh()
    vertices = np.asarray(out.vert_properties, dtype=np.float64)[:, :3]
    return rebuilt(vertices, np.asarray(out.tri_verts), source)


def rebuilt(
    vertices: np.ndarray, faces: np.ndarray, source: str, coarse_below: float = -math.inf
) -> WormMesh:
    """The worm mesh of these arrays as they are (no merge: the arrays of a
    :class:`WormMesh`), its solid built from them; the same arrays give the same solid in any
    process (``rollerworm.parallel.fresh``)."""
    mesh = m3d.Mesh(  # writable copies: manifold3d takes no read-only array
        vert_properties=np.array(vertices, dtype=np.float32, order="C"),
        tri_verts=np.array(faces, dtype=np.uint32, order="C"),
    )
    return WormMesh(vertices, faces, m3d.Manifold(mesh), source, coarse_below)


def _from_shape(shape, tol: float, source: str, zones: ZonesSource = None) -> WormMesh:
    if hasattr(shape, "solids") and hasattr(shape, "vals"):  # a cadquery Workplane
        return _from_solids([s.wrapped for s in shape.solids().vals()], tol, source, zones)
    if hasattr(shape, "wrapped"):  # a cadquery Shape: its OCP shape
        shape = shape.wrapped
    from ..cad.tessellation import tessellate

    if zones is not None and not isinstance(zones, MeshZones):
        zones = zones()  # the design is known only now (it resolves while the file is read)
    # absolute deflection: cadquery's Shape.tessellate meshes with a *relative* deflection,
    # which left 1-2 mm triangles 15 um off a worm flank at tol / 2 = 5 um
    if zones is None:
        verts, tris = tessellate(shape, tol / 2)
    else:
        from .mesh_zones import zoned_tessellation

        zoned = zoned_tessellation(shape, tol / 2, zones)
        mesh = _from_arrays(zoned.vertices, zoned.triangles, source)
        return replace(mesh, coarse_below=zones.limit) if zoned.coarse_faces else mesh
    return _from_arrays(verts, tris, source)


def _from_solids(solids: list, tol: float, source: str, zones: ZonesSource = None) -> WormMesh:
    from ..cad.surfaces import compound

    if not solids:
        raise DesignError(f"worm {source} holds no solid", None)
    return _from_shape(solids[0] if len(solids) == 1 else compound(solids), tol, source, zones)


def load_worm(path: str | Path, tol: float, zones: ZonesSource = None) -> WormMesh:
    """Read a worm from a mesh or STEP file.

    Args:
        path: ``.stl``/``.obj``/``.ply``/... (trimesh) or ``.step``/``.stp`` (OCP).
        tol: Check tolerance, mm; STEP faces are tessellated with ``tol / 2``.
        zones: Where the check cannot reach (:class:`.mesh_zones.MeshZones`, or a function
            returning them, called after the STEP file is read): the faces there are meshed
            coarsely. ``None``: every face at ``tol / 2``. Ignored for mesh files.

    Returns:
        The worm mesh.

    Raises:
        DesignError: Missing or unreadable file, or not a closed solid.
    """
    path = Path(path)
    if not path.is_file():
        raise DesignError(f"worm file {str(path)!r} does not exist", None)
    try:
        if path.suffix.lower() in (".step", ".stp"):
            from ..cad.step_io import step_solids

            return _from_solids(step_solids(path), tol, path.name, zones)
        import trimesh

        mesh: Any = trimesh.load(str(path), force="mesh", process=True)
    except DesignError:
        raise
    except Exception as exc:  # noqa: BLE001 - any reader failure is a user input problem
        raise DesignError(f"worm file {str(path)!r} cannot be read: {exc}", None) from None
    return _from_arrays(mesh.vertices, mesh.faces, path.name)


WormSource = Union["WormMesh", str, Path, m3d.Manifold, Any, None]
"""What :func:`worm_mesh` accepts: a :class:`WormMesh`, a path (.stl/.step/.stp), a manifold3d
solid, a ``trimesh.Trimesh`` or a cadquery/OCP shape (``Any``: neither package is typed), or
``None`` to build the worm of the design."""


def worm_mesh(
    worm: WormSource, design: Design | None, tol: float, zones: ZonesSource = None
) -> WormMesh:
    """Turn any accepted worm source into a :class:`WormMesh`.

    Args:
        worm: ``None`` (build from ``design`` with the CAD function), a path, a
            :class:`WormMesh`, a manifold3d ``Manifold``, a ``trimesh.Trimesh`` or a
            cadquery/OCP shape.
        design: The drive (used only when ``worm`` is ``None``).
        tol: Check tolerance, mm.
        zones: For a STEP file or a B-rep shape: where the check cannot reach, meshed
            coarsely (see :func:`load_worm`); ``None``: all at ``tol / 2``.

    Returns:
        The worm mesh.

    Raises:
        DesignError: The source cannot be read, or the design's worm cannot be built.
    """
    if isinstance(worm, WormMesh):
        return worm
    if isinstance(worm, (str, Path)):
        return load_worm(worm, tol, zones)
    if isinstance(worm, m3d.Manifold):
        return _from_manifold(worm, "memory")
    if worm is None:
        from ..cad.worm import build_worm

        if design is None:
            raise DesignError("no worm given and no design to build it from", None)
        return _from_shape(build_worm(design).shape, tol, "design", zones)
    if hasattr(worm, "vertices") and hasattr(worm, "faces"):
        return _from_arrays(worm.vertices, worm.faces, "memory")
    return _from_shape(worm, tol, "memory", zones)
