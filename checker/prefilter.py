"""Exact test of which placed wheel parts the worm mesh can meet, and with which triangles.

A manifold3d boolean costs milliseconds on a 1e5-triangle worm, while at a clean step no shrunk
part touches the worm at all. This module proves that cheaply, per part, from the worm TRIANGLES
(not only the vertices), so no part that could have a non-empty volume is ever skipped; for a
roller or pin it cannot rule out it returns the triangles that may meet it, every one of them,
from which :mod:`.prism_volume` computes the volume exactly:

* every shrunk part (:meth:`~.wheel_solids.shrunk_solids`) lies inside a true
  solid of revolution ``Q``: the roller and pin polygons inside the cylinder of radius
  ``R - tol`` / ``pin_radius - tol`` about the roller axis over their ``u`` range, the disk
  polygon inside the annulus ``bore + tol <= rho <= outer - tol`` about the wheel axis over
  ``u_max + tol <= u <= top - tol``;
* a triangle meets a cylinder of radius ``r`` about an axis, ``u0 <= u <= u1``, only if the
  part of the triangle inside that slab comes closer than ``r`` to the axis line. First the
  whole triangle is tested (its ``u`` range overlaps the slab, and the exact 2-D distance from
  the axis point to the triangle projected on the plane normal to the axis is ``< r``), then the
  survivors clipped to the slab (exact distance of the clipped polygon). The disk is tested the
  first way, with the largest distance from the wheel axis taken at a vertex;
* every part reaches ``u = u_max`` or beyond, where the worm radius is ``>= u > r_max`` (a wheel
  point at roller coordinate ``u`` lies at ``y_n = u``), i.e. outside the worm. A connected part
  with a point outside the worm and no worm triangle meeting it lies wholly outside the worm,
  so its intersection volume is exactly zero.

Hence a part is *flagged* (its volume computed) unless no worm triangle can meet its ``Q``
(a triangle inside ``Q`` meets it too); the test is conservative (a margin of :data:`MARGIN`
mm; the disk by slab overlap, not clipping) and only ever flags too many. When
``u_max <= r_max`` the third point fails and every part whose box meets the worm is flagged
(the boolean-only method). Broad phase: the triangles that can reach the wheel at all (some
vertex at worm radius ``>= u_min - tol``) are bucketed once on a grid of worm axial position and
polar angle; a roller's query covers the grid cells of its bounding boxes (cut at
``u = r_max``) over a block of neighbouring steps (:func:`flag_rollers`), and a bound from the
triangles' corners (a triangle's points lie at least ``sqrt(min |v_i|^2 - L^2 / 3)`` from an
axis at distances ``|v_i|`` from its corners, ``L`` its longest edge) drops, at every step of
the block at once, the triangles too far from the roller's axis for the exact test.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

MARGIN = 1e-6  # mm added to every radius: round-off of the transforms, never fewer booleans
# mm added to every bound of flag_rollers' batched tests: their transforms round off
# differently from the exact per-step test's, and they must keep all that it keeps
_BATCH_SLACK = 1e-9
_NEXT = np.array([1, 2, 0])


def _point_triangle_distance_2d(px, py, tri) -> np.ndarray:
    """Distance from the point ``(px, py)`` to 2-D triangles ``tri`` (n, 3, 2), exact.

    Degenerate (segment-like) triangles are handled: the inside test needs three cross products
    of one strict sign, so only the edge distances count for them.
    """
    x = tri[..., 0] - px
    y = tri[..., 1] - py
    x1, y1 = x[:, _NEXT], y[:, _NEXT]
    ex, ey = x1 - x, y1 - y
    ll = ex * ex + ey * ey
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.clip(np.where(ll > 0, -(x * ex + y * ey) / ll, 0.0), 0.0, 1.0)
    dx, dy = x + t * ex, y + t * ey
    d = np.sqrt((dx * dx + dy * dy).min(axis=1))
    cross = x * ey - y * ex  # sign of the origin relative to each directed edge
    inside = np.all(cross > 0, axis=1) | np.all(cross < 0, axis=1)
    return np.where(inside, 0.0, d)


def _segment_distance_2d(ax, ay, bx, by) -> np.ndarray:
    """Distance from the origin to 2-D segments ``a b`` (arrays of any equal shape)."""
    ex, ey = bx - ax, by - ay
    ll = ex * ex + ey * ey
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.clip(np.where(ll > 0, -(ax * ex + ay * ey) / ll, 0.0), 0.0, 1.0)
    dx, dy = ax + t * ex, ay + t * ey
    return np.sqrt(dx * dx + dy * dy)


def _slab_axis_distance(loc: np.ndarray, u0: float, u1: float) -> np.ndarray:
    """Exact distance from the z axis to the part of each triangle (n, 3, 3) in ``u0 <= z <= u1``.

    The clipped triangle is the convex hull of its vertices inside the slab and the points where
    its edges cross ``z = u0`` and ``z = u1``; its distance to the axis is 0 when the axis
    pierces the triangle inside the slab, else the smallest distance from the axis to a segment
    between two of those points (the hull's edges are among them). ``inf`` if the triangle
    misses the slab.
    """
    z = loc[..., 2]
    pts, ok = [loc[..., :2]], [(z >= u0) & (z <= u1)]
    a, b = loc, np.roll(loc, -1, axis=1)
    za, zb = a[..., 2], b[..., 2]
    for plane in (u0, u1):
        cross = (za - plane) * (zb - plane) < 0
        with np.errstate(invalid="ignore", divide="ignore"):
            t = np.where(cross, (plane - za) / (zb - za), 0.0)
        pts.append(a[..., :2] + t[..., None] * (b[..., :2] - a[..., :2]))
        ok.append(cross)
    p = np.concatenate(pts, axis=1)  # (n, 9, 2)
    v = np.concatenate(ok, axis=1)
    i, j = np.triu_indices(p.shape[1])
    d = _segment_distance_2d(p[:, i, 0], p[:, i, 1], p[:, j, 0], p[:, j, 1])
    d = np.where(v[:, i] & v[:, j], d, np.inf).min(axis=1)
    # the axis pierces the triangle at barycentric weights of the origin in the projection
    x, y = loc[..., 0], loc[..., 1]
    x1, y1 = np.roll(x, -1, axis=1), np.roll(y, -1, axis=1)
    c = x * y1 - y * x1  # twice the signed area of (origin, v_k, v_k+1)
    area = c.sum(axis=1)
    inside = np.all(c > 0, axis=1) | np.all(c < 0, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        # weight of vertex k is the area opposite to it: (origin, v_k+1, v_k+2)
        w = np.roll(c, -1, axis=1) / area[:, None]
        z_hit = (w * z).sum(axis=1)
    pierce = inside & (z_hit >= u0) & (z_hit <= u1)
    return np.where(pierce, 0.0, d)


@dataclass(frozen=True)
class WormTriangles:
    """Worm triangles that can reach the wheel, bucketed on a (z, polar angle) grid.

    Attributes:
        tri: (n, 3, 3) vertex coordinates, worm frame, mm.
        r_max: Largest worm radius of the mesh, mm.
        z0, dz, nz: Grid origin, cell size and cell count along the worm axis, mm.
        npsi: Cells over the polar angle ``[0, 2 pi)``.
        start, ids: CSR lists: cell ``c = iz * npsi + ip`` holds ``ids[start[c]:start[c+1]]``.
        points: (m, 3) the mesh's vertices, mm.
        corner: (n, 3) each triangle's corners in ``points``: ``tri == points[corner]``.
        edge2: (n,) the square of each triangle's longest edge, mm^2.
    """

    tri: np.ndarray
    r_max: float
    z0: float
    dz: float
    nz: int
    npsi: int
    start: np.ndarray
    ids: np.ndarray
    points: np.ndarray
    corner: np.ndarray
    edge2: np.ndarray

    @classmethod
    def of(
        cls, vertices: np.ndarray, faces: np.ndarray, r_min: float, dz: float = 2.0, npsi: int = 36
    ) -> WormTriangles:
        """Bucket the triangles of ``vertices[faces]`` having a vertex at worm radius ``>= r_min``.

        A triangle lies inside the disk of its largest vertex radius (convexity), so the others
        stay below ``r_min`` everywhere.
        """
        r_all = np.hypot(vertices[:, 0], vertices[:, 1])
        keep = r_all[faces].max(axis=1) >= r_min
        points = np.ascontiguousarray(vertices, dtype=np.float64)
        corner = np.ascontiguousarray(faces[keep], dtype=np.intp)
        tri = points[corner]
        n = len(tri)
        zlo, zhi = tri[..., 2].min(1), tri[..., 2].max(1)
        z0 = float(zlo.min()) if n else 0.0
        nz = max(1, int(math.ceil(((float(zhi.max()) if n else 0.0) - z0) / dz)) + 1)
        iz0 = np.clip(((zlo - z0) // dz).astype(np.intp), 0, nz - 1)
        iz1 = np.clip(((zhi - z0) // dz).astype(np.intp), 0, nz - 1)
        # polar span: relative to vertex 0; a triangle whose projection contains (or nearly
        # contains) the worm axis, or spans a wide angle, goes into every angle cell
        psi = np.arctan2(tri[..., 1], tri[..., 0])
        rel = np.mod(psi - psi[:, :1] + math.pi, 2 * math.pi) - math.pi
        lo, hi = psi[:, 0] + rel.min(1), psi[:, 0] + rel.max(1)
        near_axis = _point_triangle_distance_2d(0.0, 0.0, tri[..., :2]) < 1e-3
        wide = near_axis | (hi - lo > math.pi / 2)
        cell = 2 * math.pi / npsi
        ip0 = np.floor(lo / cell).astype(np.intp)
        ip1 = np.floor(hi / cell).astype(np.intp)
        ip0[wide], ip1[wide] = 0, npsi - 1
        nzc, npc = iz1 - iz0 + 1, ip1 - ip0 + 1
        count = nzc * npc
        owner = np.repeat(np.arange(n), count)
        k = np.arange(owner.size) - np.repeat(np.cumsum(count) - count, count)
        cz = iz0[owner] + k // npc[owner]
        cp = np.mod(ip0[owner] + k % npc[owner], npsi)
        cells = cz * npsi + cp
        order = np.argsort(cells, kind="stable")
        start = np.searchsorted(cells[order], np.arange(nz * npsi + 1))
        r_max = float(r_all.max()) if len(r_all) else 0.0
        edge2 = ((tri - tri[:, _NEXT]) ** 2).sum(axis=2).max(axis=1)
        return cls(
            tri, r_max, z0, float(dz), nz, npsi, start, owner[order], points, corner, edge2,
        )  # fmt: skip

    def near_box(self, box: np.ndarray) -> np.ndarray:
        """Ids of the triangles in the grid cells meeting the box ``[[min xyz], [max xyz]]``.

        May repeat an id (triangles spanning several cells): harmless for the tests; callers
        that sum over the triangles take ``np.unique``.
        """
        iz0 = max(0, int((box[0, 2] - self.z0) // self.dz))
        iz1 = min(self.nz - 1, int((box[1, 2] - self.z0) // self.dz))
        if iz1 < iz0:
            return np.zeros(0, np.intp)
        (x0, y0), (x1, y1) = box[0, :2], box[1, :2]
        cell = 2 * math.pi / self.npsi
        if x0 <= 0 <= x1 and y0 <= 0 <= y1:
            ips: range | list[int] = range(self.npsi)
        else:
            ang = np.arctan2([y0, y0, y1, y1], [x0, x1, x0, x1])
            rel = np.mod(ang - ang[0] + math.pi, 2 * math.pi) - math.pi
            lo, hi = ang[0] + rel.min(), ang[0] + rel.max()
            ip0, ip1 = math.floor(lo / cell), math.floor(hi / cell)
            ips = [i % self.npsi for i in range(ip0, min(ip1, ip0 + self.npsi - 1) + 1)]
        chunks = [
            self.ids[self.start[c] : self.start[c + 1]]
            for iz in range(iz0, iz1 + 1)
            for c in (iz * self.npsi + ip for ip in ips)
        ]
        return np.concatenate(chunks) if chunks else np.zeros(0, np.intp)

    def local(self, ids: np.ndarray | slice, mat: np.ndarray) -> np.ndarray:
        """Triangles ``ids`` in the frame of the rigid affine ``mat`` (3x4, frame -> worm)."""
        return _into_frame(self.tri[ids], mat)


def _into_frame(points: np.ndarray, mat: np.ndarray) -> np.ndarray:
    """Worm-frame points (..., 3) in the frame of the rigid affine ``mat`` (3x4, frame -> worm)."""
    return (points - mat[:, 3]) @ mat[:, :3]  # orthogonal: the inverse is the transpose


def _cylinder_box(mat: np.ndarray, radius: float, u0: float, u1: float) -> np.ndarray:
    """Worm-frame box of a cylinder of ``radius`` about the frame's z axis, ``u0 <= z <= u1``."""
    rot, t = mat[:, :3], mat[:, 3]
    ends = np.stack([rot[:, 2] * u0 + t, rot[:, 2] * u1 + t])
    ext = radius * np.sqrt(np.maximum(0.0, 1.0 - rot[:, 2] ** 2))
    return np.array([ends.min(0) - ext, ends.max(0) + ext])


def flag_rollers(
    tris: WormTriangles, steps: Sequence[dict], radii: dict, slabs: dict
) -> list[dict]:
    """The worm triangles that may meet the coaxial roller-frame cylinders (roller, pin), at
    several steps at once.

    Steps close in worm angle share the work: for each roller, one grid query covers its boxes
    at every step, and the tests below run on all (step, triangle) pairs in a few array
    operations, with :data:`_BATCH_SLACK` added to every bound so that they keep every
    triangle the exact test keeps. The few triangles left (none at a clean step) are tested
    exactly, per step, by :func:`_exact_hits`.

    Args:
        tris: The bucketed worm triangles.
        steps: Per step: roller index -> 3x4 rigid affine (roller frame -> worm frame).
        radii: Part kind -> cylinder radius containing the shrunk part, mm.
        slabs: Part kind -> (u0, u1) range of the part along the roller axis, mm.

    Returns:
        Per step: roller index -> {part kind: (k, 3, 3) triangles in the roller frame, each
        once, in the order of the worm mesh, that meet the part's cylinder (within
        :data:`MARGIN`)}; a part is *flagged* when its array is not empty. Every worm triangle
        meeting the part is among them.
    """
    none = np.zeros((0, 3, 3))
    out = [{j: dict.fromkeys(radii, none) for j in mats} for mats in steps]
    r_out = max(radii.values()) + MARGIN
    u_lo = min(s[0] for s in slabs.values())
    # no worm point has y_n = u above r_max: the cylinders' box stops there
    u_hi = min(max(s[1] for s in slabs.values()), tris.r_max + MARGIN)
    if u_hi < u_lo:
        return out
    seen = np.zeros(len(tris.tri), bool)
    vseen = np.zeros(len(tris.points), bool)
    slot = np.zeros(len(tris.points), np.intp)
    eps = _BATCH_SLACK
    for j in sorted({j for mats in steps for j in mats}):
        at = [k for k, mats in enumerate(steps) if j in mats]
        mat = np.stack([steps[k][j] for k in at])  # (S, 3, 4)
        boxes = np.stack([_cylinder_box(m, r_out, u_lo, u_hi) for m in mat])
        # each id once, in order: a mask instead of np.unique (which sorts or hashes them)
        seen[tris.near_box(np.array([boxes[:, 0].min(0), boxes[:, 1].max(0)]))] = True
        ids = np.flatnonzero(seen)
        seen[ids] = False
        if not ids.size:
            continue
        rot, shift = mat[:, :, :3], mat[:, :, 3]
        # the triangles' corners at every step, each corner once; a point p of a triangle
        # with corners v_i is sum(l_i v_i) (l_i >= 0, sum 1), so in the projection on the
        # plane normal to the axis |p|^2 = sum(l_i |v_i|^2) - sum_{i<j}(l_i l_j |v_i - v_j|^2)
        # >= min |v_i|^2 - L^2 / 3 with L its longest edge (sum l_i l_j <= 1/3)
        corner = tris.corner[ids]
        vseen[corner] = True
        vids = np.flatnonzero(vseen)
        vseen[vids] = False
        slot[vids] = np.arange(vids.size)
        v = (tris.points[vids][None] - shift[:, None]) @ rot  # (S, V, 3)
        r2, z = v[..., 0] ** 2 + v[..., 1] ** 2, v[..., 2]
        a, b, c = slot[corner].T  # np.minimum of three, not min(axis=2): 3x faster
        step, tri = np.nonzero(
            (np.minimum(np.minimum(r2[:, a], r2[:, b]), r2[:, c]) - tris.edge2[ids] / 3
             < (r_out + eps) ** 2)
            & (np.maximum(np.maximum(z[:, a], z[:, b]), z[:, c]) >= u_lo - eps)
            & (np.minimum(np.minimum(z[:, a], z[:, b]), z[:, c]) <= u_hi + eps)
        )  # fmt: skip
        if not step.size:
            continue
        loc = (tris.tri[ids[tri]] - shift[step][:, None]) @ rot[step]  # (P, 3, 3)
        zlo, zhi = loc[..., 2].min(1), loc[..., 2].max(1)
        d = _point_triangle_distance_2d(0.0, 0.0, loc[..., :2])
        maybe = np.zeros(step.size, bool)
        for kind, r in radii.items():
            u0, u1 = slabs[kind]
            hit = np.flatnonzero((d < r + MARGIN + eps) & (zhi >= u0 - eps) & (zlo <= u1 + eps))
            if hit.size:
                near_axis = _slab_axis_distance(loc[hit], u0 - eps, u1 + eps) < r + MARGIN + eps
                maybe[hit[near_axis]] = True
        for k in np.unique(step[maybe]):
            kept = np.sort(ids[tri[maybe & (step == k)]])
            out[at[k]][j] = _exact_hits(tris, kept, steps[at[k]][j], radii, slabs, u_hi)
    return out


def _exact_hits(
    tris: WormTriangles,
    ids: np.ndarray,
    mat: np.ndarray,
    radii: dict,
    slabs: dict,
    u_hi: float,
) -> dict:
    """Part kind -> the triangles ``ids`` (ascending) that meet that part's cylinder in the
    frame of ``mat``, exactly (:func:`flag_rollers`' last test, for one roller at one step)."""
    none = np.zeros((0, 3, 3))
    hits = dict.fromkeys(radii, none)
    u_lo = min(s[0] for s in slabs.values())
    loc = tris.local(ids, mat)
    zlo, zhi = loc[..., 2].min(1), loc[..., 2].max(1)
    sel = (zhi >= u_lo) & (zlo <= u_hi)
    if not sel.any():
        return hits
    loc, zlo, zhi = loc[sel], zlo[sel], zhi[sel]
    d = _point_triangle_distance_2d(0.0, 0.0, loc[..., :2])
    for kind, r in radii.items():
        u0, u1 = slabs[kind]
        hit = np.nonzero((d < r + MARGIN) & (zhi >= u0) & (zlo <= u1))[0]
        if hit.size:  # exact: only the part of the triangle inside the slab
            hit = hit[_slab_axis_distance(loc[hit], u0, u1) < r + MARGIN]
        hits[kind] = loc[hit]
    return hits


def flag_disk(
    tris: WormTriangles,
    mat: np.ndarray,
    centre_xy: tuple,
    r_in: float,
    r_out: float,
    u0: float,
    u1: float,
) -> bool:
    """Whether the worm may meet the annulus ``r_in <= rho <= r_out``, ``u0 <= u <= u1``.

    Args:
        tris: The bucketed worm triangles.
        mat: 3x4 rigid affine of a roller frame (its z axis along the wheel axis).
        centre_xy: The wheel axis in that frame, mm.
        r_in, r_out: Annulus radii about the wheel axis, mm.
        u0, u1: Annulus range along the axis, mm.
    """
    if tris.r_max < u0 - MARGIN:
        return False  # worm points have |y_n| <= r_max < u for every disk point
    if not len(tris.tri):
        return False
    loc = tris.local(slice(None), mat)
    zlo, zhi = loc[..., 2].min(1), loc[..., 2].max(1)
    cx, cy = centre_xy
    d_min = _point_triangle_distance_2d(cx, cy, loc[..., :2])
    d_max = np.hypot(loc[..., 0] - cx, loc[..., 1] - cy).max(1)
    return bool(
        np.any((zhi >= u0) & (zlo <= u1) & (d_min < r_out + MARGIN) & (d_max > r_in - MARGIN))
    )
