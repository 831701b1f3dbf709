"""The faces of one blank face between the grooves: a planar arrangement of its curves.

Pure numpy, mm and rad. A blank face (plane, cylinder or cone of the
:class:`~rollerworm.geometry.meridian.Meridian`) is cut by the trim runs of the groove faces
that end on it. In the face's 2D coordinates -- ``(x, y)`` on a plane, ``(theta, z)`` on a
cylinder or cone, theta within ``[CUTS[0], CUTS[0] + 2 pi]`` -- the runs, the face's own
boundary circles and, on a revolved face, the cut lines ``theta = CUTS`` (so that no face
wraps around the axis) form a planar graph. Its bounded faces are found by walking each
half-edge's next half-edge clockwise at the end node; a face is land (kept) when it lies
outside the groove next to its runs, judged by the groove's outward normal there, and a
face without runs takes the class of its neighbour across a cut line.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np

from ..geometry.arrays import FloatArray
from ..geometry.errors import InternalError
from ..geometry.meridian import FaceKind, Meridian
from ..geometry.point_ids import PointIds
from .trim import CUTS


class CurveKind(enum.Enum):
    """What a curve of the arrangement is."""

    RUN = "trim curve"  # a trim run of a groove face
    LINE = (
        "line"  # a straight line in the 2D coordinates: a cut line or a circle of a revolved face
    )
    ARC = "arc"  # a circle arc of a plane face, centred on the axis


@dataclass(frozen=True)
class TrimCurve:
    """A trim run as the blank face sees it: points (n, 3), the pcurves' parameter (n,), the
    groove's outward normals ``dS/ds x dS/dt`` (not unit) at the points (n, 3), in the world
    frame (the start turned)."""

    xyz: FloatArray
    par: FloatArray
    normals: FloatArray


@dataclass(frozen=True)
class Curve:
    """One curve of the arrangement, in the face's 2D coordinates.

    Attributes:
        kind: Run, straight line or arc.
        pts: Points (n, 2) along it (for an arc: a polyline of it).
        run: The trim curve (runs only).
        arc: ``(radius, theta0, theta1)`` (arcs only), rad, counter-clockwise.
    """

    kind: CurveKind
    pts: FloatArray
    run: TrimCurve | None = None
    arc: tuple[float, float, float] | None = None


@dataclass(frozen=True)
class Piece:
    """A land face: its boundary as (curve, forward) in counter-clockwise order, and whether
    it holds the bore circle (plane faces of a bored blank)."""

    boundary: tuple[tuple[Curve, bool], ...]
    holds_axis: bool


def faces(
    curves: list[Curve], scale: FloatArray
) -> list[tuple[list[tuple[int, bool]], FloatArray]]:
    """Bounded faces (counter-clockwise) of a planar graph whose curves meet at their ends only.

    Args:
        curves: The curves; ends closer than 1e-6 (scaled) are one node.
        scale: Per-coordinate scale to lengths (mm per unit), for angles and areas.

    Returns:
        Per face its half-edges (curve index, forward) and its boundary polygon.

    Raises:
        InternalError: The walk does not close (curves that cross or a dangling end).
    """
    crossing = _crossing(curves, scale)
    if crossing is not None:
        a, b, near = crossing
        x, y = near / scale
        what = sorted({curves[a].kind.value, curves[b].kind.value})
        if what == ["trim curve"]:
            # the groove meeting itself or a neighbouring start's, or a face's fit hooking
            # across its neighbour's (docs/model.md section 15): the curves do not say which
            raise InternalError(f"two trim curves cross near ({x:.3f}, {y:.3f})")
        other = next(k for k in what if k != "trim curve")
        raise InternalError(f"a trim curve crosses a {other} near ({x:.3f}, {y:.3f})")
    nodes = PointIds(1e-6)
    ends = [(nodes.id(c.pts[0] * scale), nodes.id(c.pts[-1] * scale)) for c in curves]
    leaving: dict[int, list[tuple[float, int, bool]]] = {}
    for ci, c in enumerate(curves):
        for fwd in (True, False):
            node = ends[ci][0 if fwd else 1]
            leaving.setdefault(node, []).append((_leaving_angle(c, fwd, scale), ci, fwd))
    for lst in leaving.values():
        lst.sort()
    used: set[tuple[int, bool]] = set()
    out = []
    for ci in range(len(curves)):
        for fwd in (True, False):
            face: list[tuple[int, bool]] = []
            h = (ci, fwd)
            while h not in used:
                used.add(h)
                face.append(h)
                at = leaving[ends[h[0]][1 if h[1] else 0]]
                back = next(i for i, (_, cj, fj) in enumerate(at) if cj == h[0] and fj != h[1])
                _, cn, fn = at[back - 1]  # the next half-edge clockwise from the way back
                h = (cn, fn)
            if not face:
                continue
            if h != face[0]:
                raise InternalError("the faces of a blank face do not close (crossing curves)")
            poly = np.concatenate([curves[c].pts if f else curves[c].pts[::-1] for c, f in face])
            if _area(curves, face, poly * scale) > 0:
                out.append((face, poly))
    return out


def _area(curves: list[Curve], face: list[tuple[int, bool]], q: FloatArray) -> float:
    """Signed area of a face (positive counter-clockwise) from its boundary polygon ``q``
    (scaled), with the circular segments between its arcs and their chords added: a sliver
    between an arc and a trim curve nearly tangent to it lies partly outside the chords."""
    area = 0.5 * float(np.sum(q[:, 0] * np.roll(q[:, 1], -1) - np.roll(q[:, 0], -1) * q[:, 1]))
    for ci, fwd in face:
        c = curves[ci]
        if c.arc is not None:
            radius, a, b = c.arc
            n = len(c.pts) - 1
            step = (b - a) / n  # the polyline's steps are equal
            segments = 0.5 * radius**2 * n * (step - math.sin(step))
            area += segments if fwd else -segments
    return area


def _leaving_angle(c: Curve, forward: bool, scale: FloatArray) -> float:
    """Direction (rad, scaled coordinates) in which curve ``c`` leaves its start (``forward``)
    or its end node.

    An arc's is its exact tangent, not its first chord's: a trim curve that leaves the same node
    nearly tangent to the circle leaves it inside the disc, so its own first chord turns inward
    from the tangent, but it may well turn less than the arc's 0.05 rad chord does (seen: 8 of
    143 random designs, which the walk then misordered at the node and the sewing left with
    13-14 free edges).
    """
    if c.kind is CurveKind.ARC:
        assert c.arc is not None  # every arc carries its circle
        _, a, b = c.arc
        return (
            math.atan2(math.cos(a), -math.sin(a))
            if forward
            else math.atan2(-math.cos(b), math.sin(b))
        )
    p0, p1 = (c.pts[0], c.pts[1]) if forward else (c.pts[-1], c.pts[-2])
    d = (p1 - p0) * scale
    return math.atan2(d[1], d[0])


def _crossing(
    curves: list[Curve], scale: FloatArray, tol: float = 1e-6
) -> tuple[int, int, FloatArray] | None:
    """The first pair of curves that cross (the scaled 2D coordinates) and a point of the
    crossing (scaled), or ``None``.

    Polylines: segments with an end within ``tol`` of the other's end (curves meeting at a
    node) are not tested; elsewhere a crossing is a strict change of side both ways. A groove
    shell that intersects itself (near a worm end, its bottom across a flank: the three-start
    left-hand worm a = 131.174, Z2 = 32, R = 9.774) gives trim curves that cross; its faces
    cannot be sewn into the worm without cutting them along that intersection, which is the
    Boolean's work. An arc is tested as its circle, not its polyline, whose chords a trim curve
    nearly tangent to the circle crosses harmlessly: a trim curve crosses it where it goes more
    than ``tol`` outside the circle.
    """
    pts = [c.pts * scale for c in curves]
    lo = np.array([p.min(0) for p in pts])
    hi = np.array([p.max(0) for p in pts])
    for a in range(len(curves)):
        for b in range(a + 1, len(curves)):
            if np.any(lo[a] > hi[b] + tol) or np.any(lo[b] > hi[a] + tol):
                continue
            arcs = [k for k in (a, b) if curves[k].kind is CurveKind.ARC]
            if arcs:
                if len(arcs) == 2:
                    continue  # arcs of one circle meet at their ends only
                arc = curves[arcs[0]].arc
                assert arc is not None  # every arc carries its circle
                other = pts[b if arcs[0] == a else a]
                outside = np.flatnonzero(np.hypot(other[:, 0], other[:, 1]) > arc[0] + tol)
                if len(outside):
                    return a, b, other[outside[0]]
                continue
            at = _polylines_cross(pts[a], pts[b], tol)
            if at is not None:
                return a, b, at
    return None


def _polylines_cross(p: FloatArray, q: FloatArray, tol: float) -> FloatArray | None:
    """The middle of a segment of polyline ``p`` that crosses one of ``q``, or ``None`` (see
    :func:`_crossing`)."""
    p0, p1 = p[:-1, None, :], p[1:, None, :]
    q0, q1 = q[None, :-1, :], q[None, 1:, :]

    def side(a, b, c):  # sign of the turn a -> b -> c
        return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (
            c[..., 0] - a[..., 0]
        )

    cross = (side(p0, p1, q0) * side(p0, p1, q1) < 0) & (side(q0, q1, p0) * side(q0, q1, p1) < 0)
    if not cross.any():
        return None
    touching = np.zeros(cross.shape, bool)
    for u in (p0, p1):
        for v in (q0, q1):
            touching |= np.max(np.abs(u - v), axis=-1) <= tol
    found = np.argwhere(cross & ~touching)
    if not len(found):
        return None
    i = found[0, 0]
    return 0.5 * (p[i] + p[i + 1])


def _is_land(m: Meridian, i: int, curves: list[Curve], face: list[tuple[int, bool]]) -> bool:
    """Land when the face's inward direction on the blank face points out of the groove next
    to its runs: the sum over three points of every run of the inward unit direction dotted
    with the groove's normal, weighted by its length |dS/ds x dS/dt| (a pinched groove face's
    normal, of no length, has no say)."""
    vote = 0.0
    for ci, fwd in face:
        run = curves[ci].run
        if run is None:
            continue
        n = len(run.xyz)
        for k in {n // 4, n // 2, (3 * n) // 4}:
            a, b = max(k - 1, 0), min(k + 1, n - 1)
            tangent = (run.xyz[b] - run.xyz[a]) * (1.0 if fwd else -1.0)
            inward = np.cross(m.param_normal(i, run.xyz[k]), tangent)
            length = np.linalg.norm(inward)
            if length > 0:
                vote += float(inward @ run.normals[k]) / length
    return vote > 0


def revolved_pieces(m: Meridian, i: int, runs: list[TrimCurve]) -> list[Piece]:
    """Land faces of the cylinder or cone of meridian edge ``i`` cut by ``runs``.

    The runs are already split at the cut lines (:func:`rollerworm.cad.trim.split_at_cuts`).
    """
    (_, za), (_, zb) = m.edge(i)
    w_lo, w_hi = min(za, zb), max(za, zb)
    cuts = (CUTS[0], CUTS[1], CUTS[0] + 2 * math.pi)
    curves: list[Curve] = []
    on_w: dict[float, list[float]] = {w_lo: list(cuts), w_hi: list(cuts)}
    on_cut: dict[int, list[float]] = {k: [w_lo, w_hi] for k in range(3)}
    for run in runs:
        q = m.coords(i, run.xyz)
        middle = q[len(q) // 2, 0] if len(q) > 2 else 0.5 * (q[0, 0] + q[-1, 0])
        q[:, 0] -= 2 * math.pi * math.floor((middle - CUTS[0]) / (2 * math.pi))
        curves.append(Curve(CurveKind.RUN, q, run))
        for p in (q[0], q[-1]):
            for w in (w_lo, w_hi):
                if abs(p[1] - w) < 1e-7:
                    on_w[w].append(float(p[0]))
            for k, c in enumerate(cuts):
                if abs(p[0] - c) < 1e-7:
                    on_cut[k].append(float(p[1]))
    for k, c in enumerate(cuts):
        ws = sorted(on_cut[k])
        curves += [
            Curve(CurveKind.LINE, np.array([[c, a], [c, b]]))
            for a, b in zip(ws, ws[1:])
            if b - a > 1e-9
        ]
    for w, ths in on_w.items():
        ths = sorted(ths)
        curves += [
            Curve(CurveKind.LINE, np.array([[a, w], [b, w]]))
            for a, b in zip(ths, ths[1:])
            if b - a > 1e-9
        ]
    scale = np.array([max(m.edge(i)[0][0], m.edge(i)[1][0]), 1.0])
    found = [face for face, _ in faces(curves, scale)]
    land = _classified(m, i, curves, found)
    return [
        Piece(tuple((curves[c], f) for c, f in face), False)
        for face, ok in zip(found, land, strict=True)
        if ok
    ]


def _classified(m: Meridian, i: int, curves: list[Curve], found: list) -> list[bool]:
    """Land or not for each face of a revolved face. A face with runs is judged by them
    (:func:`_is_land`); one without (a stretch wholly in a groove or wholly land, e.g. the half
    of a chamfer cone that a wide groove covers) takes the class of a neighbour across a cut
    line, which no groove boundary follows; lines theta = CUTS[0] and CUTS[0] + 2 pi are one."""
    by_segment: dict[frozenset[int], list[int]] = {}
    ends = PointIds(1e-9)
    for k, face in enumerate(found):
        for ci, _ in face:
            c = curves[ci]
            if c.kind is CurveKind.LINE and abs(c.pts[0, 0] - c.pts[-1, 0]) < 1e-12:
                theta = float(np.mod(c.pts[0, 0] - CUTS[0], 2 * math.pi))
                theta = 0.0 if min(theta, 2 * math.pi - theta) < 1e-9 else theta
                segment = frozenset(ends.id(np.array([theta, w])) for w in c.pts[[0, -1], 1])
                by_segment.setdefault(segment, []).append(k)
    neighbours: dict[int, set[int]] = {k: set() for k in range(len(found))}
    for ks in by_segment.values():
        for a in ks:
            neighbours[a].update(b for b in ks if b != a)
    land: dict[int, bool] = {}
    for k, face in enumerate(found):
        if any(curves[ci].run is not None for ci, _ in face):
            land[k] = _is_land(m, i, curves, face)
    todo = list(land)
    while todo:
        k = todo.pop()
        for b in neighbours[k]:
            if b not in land:
                land[b] = land[k]
                todo.append(b)
    return [land.get(k, True) for k in range(len(found))]


def plane_pieces(m: Meridian, i: int, runs: list[TrimCurve]) -> list[Piece]:
    """Land faces of the end plane of meridian edge ``i`` cut by ``runs``.

    The outer circle is split at the runs' ends and at the cut angles (so its arcs meet the
    cone's or cylinder's circle edge for edge); the bore circle, when there is one, becomes a
    hole of the face that contains the axis.
    """
    (ra, _), (rb, _) = m.edge(i)
    r_out = max(ra, rb)
    curves: list[Curve] = []
    ends = list(CUTS)
    for run in runs:
        q = run.xyz[:, :2].copy()
        curves.append(Curve(CurveKind.RUN, q, run))
        for p in (q[0], q[-1]):
            if abs(math.hypot(*p) - r_out) < 1e-6:
                ends.append(math.atan2(p[1], p[0]))
    ends = sorted(float(np.mod(a - CUTS[0], 2 * math.pi) + CUTS[0]) for a in ends)
    for a, b in zip(ends, ends[1:] + [ends[0] + 2 * math.pi]):
        t = np.linspace(a, b, max(3, math.ceil((b - a) / 0.05)))
        pts = np.stack([r_out * np.cos(t), r_out * np.sin(t)], -1)
        curves.append(Curve(CurveKind.ARC, pts, arc=(r_out, a, b)))
    pieces = []
    for face, poly in faces(curves, np.array([1.0, 1.0])):
        if not any(curves[c].run is not None for c, _ in face) or _is_land(m, i, curves, face):
            pieces.append(
                Piece(tuple((curves[c], f) for c, f in face), _contains(poly, (0.0, 0.0)))
            )
    return pieces


def _contains(poly: FloatArray, p: tuple[float, float]) -> bool:
    """Point in polygon (even-odd rule)."""
    x, y = poly[:, 0], poly[:, 1]
    x2, y2 = np.roll(x, -1), np.roll(y, -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        cross = ((y > p[1]) != (y2 > p[1])) & (p[0] < x + (p[1] - y) * (x2 - x) / (y2 - y))
    return bool(cross.sum() % 2)


def pieces_of(m: Meridian, i: int, runs: list[TrimCurve]) -> list[Piece]:
    """Land faces of blank face ``i`` (plane, cylinder or cone; the axis has none)."""
    kind = m.kind(i)
    if kind is FaceKind.AXIS:
        return []
    try:
        if kind is FaceKind.PLANE:
            return plane_pieces(m, i, runs)
        return revolved_pieces(m, i, runs)
    except InternalError as exc:
        (ra, za), (rb, zb) = m.edge(i)
        where = f"z = {za:.3f} mm" if kind is FaceKind.PLANE else f"r = {ra:g}-{rb:g} mm"
        coords = "(x, y)" if kind is FaceKind.PLANE else "(theta, z)"
        raise InternalError(f"on the blank's {kind.value} at {where}, in {coords}: {exc}") from exc
