"""A small z-buffer renderer of triangle meshes in numpy: exact occlusion, smooth shading.

Orthographic camera; every triangle is rasterised into a depth buffer (pixel centres, edge
functions), so the nearest surface wins at every pixel whatever the triangles' order; the work
is a few array passes over the covered pixels, with no Python loop over triangles. Shading is
Gouraud: each corner is lit with its normal averaged over the faces within a crease angle
(smooth cylinders, sharp rims), and the light interpolated across the triangle. An optional
section plane cuts the scene away in front of it; the inside of a cut solid shows its back
faces, drawn darker (:data:`CUT_SHADE` of the part colour) like a section face. Part
boundaries and depth steps are outlined. The image is rendered at ``supersample`` times the
size and averaged down (anti-aliasing).

Conventions: mm in the scene; ``image[row, column]`` with row 0 at the top; colours RGB in
[0, 1].
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

BACKGROUND = (1.0, 1.0, 1.0)
OUTLINE_SHADE = 0.25  # an outline pixel: this fraction of its colour
CUT_SHADE = 0.45  # a section face: this fraction of the part colour, unlit
CREASE_DEG = 35.0  # faces meeting at a sharper angle keep a sharp edge


@dataclass(frozen=True)
class Part:
    """One coloured triangle mesh.

    Attributes:
        vertices: (n, 3) vertex coordinates, mm.
        triangles: (m, 3) vertex indices, wound outwards.
        colour: RGB in [0, 1].
    """

    vertices: np.ndarray
    triangles: np.ndarray
    colour: tuple[float, float, float]

    @cached_property
    def normals(self) -> np.ndarray:
        """(m, 3, 3) corner normals of :func:`corner_normals` (computed once per part)."""
        return corner_normals(np.asarray(self.vertices, float), np.asarray(self.triangles))


@dataclass(frozen=True)
class Camera:
    """Orthographic view.

    Attributes:
        direction: Viewing direction, from the eye into the scene (any length).
        up: A vector that shows upwards on the image (not parallel to ``direction``).
        centre: Scene point at the image centre, mm.
        height: Scene height shown by the image, mm.
        section: Optional cut ``(normal, offset)``: points with ``normal . p > offset`` are
            removed (mm).
    """

    direction: tuple[float, float, float]
    up: tuple[float, float, float]
    centre: tuple[float, float, float]
    height: float
    section: tuple[tuple[float, float, float], float] | None = None

    def basis(self) -> np.ndarray:
        """Rows: image right, image up, viewing direction (orthonormal, right-handed)."""
        d = np.asarray(self.direction, float)
        d = d / np.linalg.norm(d)
        right = np.cross(d, np.asarray(self.up, float))
        right /= np.linalg.norm(right)
        return np.array([right, np.cross(right, d), d])


@dataclass(frozen=True)
class Light:
    """Shading: a key light, a fill light and ambient (directions towards the light, camera frame).

    Attributes:
        key: Direction of the key light in (right, up, towards the eye) coordinates.
        fill: Direction of the fill light, same frame.
        ambient: Ambient fraction of the colour.
        diffuse: Key-light diffuse fraction.
        fill_diffuse: Fill-light diffuse fraction.
        specular: Strength of the key light's highlight (white).
        shininess: Blinn exponent of the highlight.
    """

    key: tuple[float, float, float] = (-0.45, 0.6, 0.66)
    fill: tuple[float, float, float] = (0.6, -0.2, 0.77)
    ambient: float = 0.3
    diffuse: float = 0.6
    fill_diffuse: float = 0.2
    specular: float = 0.25
    shininess: float = 30.0


@dataclass(frozen=True)
class Frame:
    """Buffers of one rendering at the supersampled size.

    Attributes:
        image: (h, w, 3) RGB after averaging down to the requested size.
        part: (H, W) index of the part seen at each supersampled pixel, -1 for background.
        depth: (H, W) depth along the viewing direction, mm (inf for background).
    """

    image: np.ndarray
    part: np.ndarray
    depth: np.ndarray


def _scene(parts):
    verts, tris, owner, offset = [], [], [], 0
    for k, p in enumerate(parts):
        verts.append(np.asarray(p.vertices, float))
        tris.append(np.asarray(p.triangles, np.int64) + offset)
        owner.append(np.full(len(p.triangles), k))
        offset += len(p.vertices)
    return np.concatenate(verts), np.concatenate(tris), np.concatenate(owner)


def corner_normals(
    vertices: np.ndarray, triangles: np.ndarray, crease_deg: float = CREASE_DEG
) -> np.ndarray:
    """Unit normal at each triangle corner: area-weighted mean over the faces at that vertex
    whose normal is within ``crease_deg`` of the corner's own face.

    Args:
        vertices: (n, 3) mm.
        triangles: (m, 3) vertex indices, wound outwards.
        crease_deg: Largest angle between faces shaded as one smooth surface, degrees.

    Returns:
        (m, 3, 3) normals, ``[triangle, corner]``.
    """
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    area_n = np.cross(b - a, c - a)  # length: twice the area
    unit = area_n / np.maximum(np.linalg.norm(area_n, axis=1), 1e-300)[:, None]
    corner_vertex = triangles.reshape(-1)
    corner_face = np.repeat(np.arange(len(triangles)), 3)
    order = np.argsort(corner_vertex, kind="stable")
    start = np.searchsorted(corner_vertex[order], np.arange(len(vertices) + 1))
    valence = np.diff(start)[corner_vertex]  # faces at each corner's vertex
    # every (corner, face at the same vertex) pair
    pair_corner = np.repeat(np.arange(len(corner_vertex)), valence)
    first = np.repeat(start[corner_vertex], valence)
    local = np.arange(len(pair_corner)) - np.repeat(np.cumsum(valence) - valence, valence)
    pair_face = corner_face[order[first + local]]
    same = np.einsum("ij,ij->i", unit[corner_face[pair_corner]], unit[pair_face])
    weight = (same >= np.cos(np.radians(crease_deg)))[:, None] * area_n[pair_face]
    summed = np.zeros((len(corner_vertex), 3))
    for k in range(3):
        summed[:, k] = np.bincount(pair_corner, weights=weight[:, k], minlength=len(corner_vertex))
    summed /= np.maximum(np.linalg.norm(summed, axis=1), 1e-300)[:, None]
    return summed.reshape(-1, 3, 3)


def _signed_area(corners):
    """Twice the signed area of (m, 3, >=2) triangles in the image plane (x right, y down)."""
    x, y = corners[..., 0], corners[..., 1]
    return (x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 0]) - (x[:, 2] - x[:, 0]) * (y[:, 1] - y[:, 0])


def _planes(screen, *values):
    """Per triangle, the coefficients ``(A, B, C)`` of ``A x + B y + C`` at image point (x, y)
    for the three barycentric coordinates and for each per-corner quantity of ``values``
    (orthographic: every quantity linear on the triangle is linear on the image).

    Args:
        screen: (m, 3, >=2) image coordinates of the corners.
        values: Each (m, 3) per corner.

    Returns:
        (m, 3 + len(values), 3): rows b0, b1, b2, then the values; NaN for a triangle seen
        edge-on.
    """
    x, y = screen[..., 0], screen[..., 1]
    area = _signed_area(screen)
    area = np.where(np.abs(area) > 1e-9, area, np.nan)  # edge-on: covers no pixel centre
    coef = np.zeros((len(screen), 3 + len(values), 3))
    for k in range(3):  # b_k: edge function of the edge opposite corner k, over the area
        i, j = (k + 1) % 3, (k + 2) % 3
        coef[:, k, 0] = -(y[:, j] - y[:, i]) / area
        coef[:, k, 1] = (x[:, j] - x[:, i]) / area
        coef[:, k, 2] = -(coef[:, k, 0] * x[:, i] + coef[:, k, 1] * y[:, i])
    for row, value in enumerate(values, 3):  # linear in the barycentric coordinates
        coef[:, row] = np.einsum("mk,mkc->mc", value, coef[:, :3])
    return coef


def _at_pixels(coef, pixels, width):
    """Values ``A x + B y + C`` of (n, q, 3) coefficients at flat pixel indices (centres)."""
    x = (pixels % width + 0.5)[:, None]
    y = (pixels // width + 0.5)[:, None]
    return coef[..., 0] * x + coef[..., 1] * y + coef[..., 2]


def _rasterise(screen, clip, width, height):
    """Nearest surface at every pixel centre: depth (inf where none), the covered pixels, the
    triangle seen at each.

    Each triangle is cut into row spans: on the row through pixel centres at ``y``, every
    barycentric coordinate (and the section distance) is linear in ``x``, so the span where all
    are non-negative is exact and only covered pixels are visited.
    """
    coef = _planes(screen, screen[..., 2], *([] if clip is None else [clip]))
    y = screen[..., 1]
    y0 = np.clip(np.ceil(y.min(1) - 0.5), 0, height).astype(np.int64)
    y1 = np.clip(np.floor(y.max(1) - 0.5), -1, height - 1).astype(np.int64)
    # without a section no back face can be seen (closed solids): skip those
    drawn = np.isfinite(coef[:, 0, 0]) & ((clip is not None) | (_signed_area(screen) < 0))
    rows = np.where(drawn, y1 - y0 + 1, 0).clip(0)
    tri = np.repeat(np.arange(len(screen)), rows)
    row = y0[tri] + (np.arange(len(tri)) - np.repeat(np.cumsum(rows) - rows, rows))
    c = coef[tri]  # (spans, rows of _planes, 3)
    offset = c[..., 1] * (row + 0.5)[:, None] + c[..., 2]  # value = A x + offset on this row
    slope = c[..., 0]
    lo = np.full(len(tri), 0.5)
    hi = np.full(len(tri), width - 0.5)
    # inside: every barycentric >= 0 and, with a section, clip distance <= 0
    bounds = [(slope[:, k], offset[:, k]) for k in range(3)]
    if clip is not None:
        bounds.append((-slope[:, 4], -offset[:, 4]))
    for a, o in bounds:
        with np.errstate(divide="ignore", invalid="ignore"):
            edge = -o / a
        lo = np.where(a > 0, np.maximum(lo, edge), lo)
        hi = np.where(a < 0, np.minimum(hi, edge), hi)
        lo = np.where((a == 0) & (o < 0), width + 1.0, lo)  # never inside: an empty span
    first = np.ceil(np.minimum(lo, width + 1.0) - 0.5).astype(np.int32)
    count = np.clip(np.floor(np.maximum(hi, -1.0) - 0.5).astype(np.int32) - first + 1, 0, None)
    span = np.repeat(np.arange(len(tri), dtype=np.int32), count)
    px = first[span] + (
        np.arange(len(span), dtype=np.int32)
        - np.repeat((np.cumsum(count) - count).astype(np.int32), count)
    )
    depth = slope[:, 3][span] * (px + 0.5) + offset[:, 3][span]
    pix = (row * width)[span] + px
    zbuf = np.full(width * height, np.inf)  # same dtypes as pix, depth: ufunc.at's fast path
    np.minimum.at(zbuf, pix, depth)
    win = depth <= zbuf[pix]
    owner = np.full(width * height, -1, np.int32)
    owner[pix[win]] = tri[span[win]]
    hit = np.flatnonzero(owner >= 0)
    return zbuf, hit, owner[hit]


def _outline(part, depth, step):
    """Pixels on a part boundary, a silhouette or a depth step larger than ``step`` (mm), on
    the farther side of it (lines stay off the nearer part); ``depth`` finite everywhere."""
    edge = np.zeros(part.shape, bool)
    for axis in (0, 1):
        jump = (np.diff(part, axis=axis) != 0) | (np.abs(np.diff(depth, axis=axis)) > step)
        farther = np.diff(depth, axis=axis) >= 0  # the second pixel of the pair is farther
        tail = (slice(1, None), slice(None)) if axis == 0 else (slice(None), slice(1, None))
        head = (slice(None, -1), slice(None)) if axis == 0 else (slice(None), slice(None, -1))
        edge[tail] |= jump & farther
        edge[head] |= jump & ~farther
    return edge


def render(
    parts,
    camera: Camera,
    width: int,
    height: int,
    supersample: int = 2,
    light: Light = Light(),
    outline_step: float | None = None,
    back_bias: float = 0.0,
) -> Frame:
    """Render coloured triangle meshes.

    Args:
        parts: Sequence of :class:`Part`.
        camera: The view.
        width: Image width, pixels.
        height: Image height, pixels.
        supersample: Rendered at this many times the size in each direction, then averaged.
        light: Shading.
        outline_step: Depth step (mm) drawn as a line; default 1.5 % of the view height.
        back_bias: Back faces are drawn as if this much nearer (mm), so where the surfaces of
            two parts coincide within the tessellation tolerance (a roller's bore on its pin)
            a cut shows the section, not the other part's surface.

    Returns:
        The :class:`Frame`; ``image`` is (height, width, 3).
    """
    W, H = width * supersample, height * supersample
    vertices, triangles, owner = _scene(parts)
    basis = camera.basis()
    scale = H / camera.height  # pixels per mm
    cam = (vertices - np.asarray(camera.centre, float)) @ basis.T
    screen = np.stack([cam[:, 0] * scale + W / 2, H / 2 - cam[:, 1] * scale, cam[:, 2]], 1)
    clip = None
    if camera.section is not None:
        normal, offset = camera.section
        clip = (vertices @ np.asarray(normal, float) - offset)[triangles]
    corners = screen[triangles]
    # clockwise on the image (y down) = facing away: the inside of a cut solid
    back = _signed_area(corners) > 0
    corners[back, :, 2] -= back_bias
    depth, hit, t = _rasterise(corners, clip, W, H)
    # Gouraud: light each corner (normals in the camera frame, +z towards the eye), interpolate
    normals = np.concatenate([p.normals for p in parts]) @ basis.T * np.array([1, 1, -1])
    key, fill = (np.asarray(v, float) / np.linalg.norm(v) for v in (light.key, light.fill))
    half = (key + (0, 0, 1)) / np.linalg.norm(key + (0, 0, 1))
    lum = (
        light.ambient
        + light.diffuse * np.clip(normals @ key, 0, None)
        + light.fill_diffuse * np.clip(normals @ fill, 0, None)
    )
    spec = light.specular * np.clip(normals @ half, 0, None) ** light.shininess
    colour = np.array([p.colour for p in parts], float)[owner]
    lum, spec = _at_pixels(_planes(corners, lum, spec)[t, 3:], hit, W).T
    shaded = np.clip(colour[t] * lum[:, None] + spec[:, None], 0, 1)
    shaded[back[t]] = CUT_SHADE * colour[t[back[t]]]
    rgb = np.empty((H * W, 3), np.float32)
    rgb[:] = BACKGROUND
    rgb[hit] = shaded
    part = np.full(H * W, -1, np.int32)
    part[hit] = owner[t]
    part_px, depth_px, rgb_px = part.reshape(H, W), depth.reshape(H, W), rgb.reshape(H, W, 3)
    step = 0.015 * camera.height if outline_step is None else outline_step
    far = np.abs(cam[:, 2]).max() + 10 * step  # the background, for the depth steps
    rgb_px[_outline(part_px, np.minimum(depth_px, far).astype(np.float32), step)] *= OUTLINE_SHADE
    image = (
        sum(
            (
                rgb_px[i::supersample, j::supersample]
                for i in range(supersample)
                for j in range(supersample)
            ),
            np.zeros_like(rgb_px[::supersample, ::supersample]),
        )
        / supersample**2
    )
    return Frame(image=image, part=part_px, depth=depth_px)
