"""The worm solid: the sampled groove of eq. (22) as B-spline faces, cut from the blank.

Frame: the worm frame ``S1`` of eq. (22) at ``phi1 = 0`` -- worm axis ``z``, worm centred on
``z = 0``; the roller that generates the groove sits at wheel angle ``phi2 = i21 phi1``.

Construction (``docs/model.md`` section 7): each start's groove
(:func:`rollerworm.geometry.groove.sample_groove`) becomes ONE closed shell: flank A, flank B,
bottom and top faces per band of at most half a worm turn, plus two end caps; the bottom and
the caps are split into five faces along the profile rows of its pieces (rim arc, rounded
kink, chord, rounded kink, rim arc), so that no face has a curvature ridge running diagonally
across it (such faces tessellate into ~10^5 triangles each). Neighbouring faces interpolate
the same boundary grid line with uniform parameters, so their edges coincide and sewing closes
the shell with no free edge. The grooves of all starts are then removed from the blank in one
Boolean cut (fresh arguments) whose one tool is the compound of the grooves, so OCCT does not
intersect the grooves with each other; a multi-start cut that comes out invalid (BRepCheck) is
redone with one tool per start. Split layout: section A (``z < -gap/2``) keeps flank A exact
and moves flank B by ``flank_relief`` along its normal into the worm material, section B the
opposite; the sections are joined by a neck below the groove bottom. A bore feature
(:mod:`rollerworm.geometry.mounting`: keyway, double-D flat, set screw hole) is cut with its
bore from the blank turned solid, in one more Boolean cut after the grooves (fresh arguments);
a plain bore is turned with the blank. A cut that does not give one valid solid is redone
with the next groove sampling of :data:`SAMPLINGS` (``docs/model.md`` section 15).

That cut is the fallback: :func:`build_worm` first assembles each section from its trimmed
faces (:mod:`rollerworm.cad.worm_faces`), with the first :data:`FACE_SAMPLINGS` samplings.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from itertools import pairwise
from typing import Any

from ..geometry import mounting
from ..geometry.design import Design
from ..geometry.errors import DesignError, InternalError
from ..geometry.groove import (
    ANGLE_MARGIN,
    N_PHI,
    N_S,
    Groove,
    cap_grid,
    sample_groove,
    split_neck_radius,
)
from ..geometry.meridian import Meridian, chamfered_tube
from . import surfaces as sf
from .worm_faces import section_solid


@dataclass(frozen=True)
class WormSolid:
    """The worm B-rep and the figures of its construction.

    Attributes:
        shape: The worm solid (``TopoDS_Solid``) in the worm frame S1.
        grooves: The sampled groove of each section (one entry; two for a split worm).
        bottom_min_radius: True smallest radius of the groove bottom inside the worm, mm.
        neck_radius: Radius of the neck joining split sections, mm (None for one section).
        construction: How the solid was made, for ``report.json`` (the fallbacks tried).
    """

    shape: object
    grooves: tuple
    bottom_min_radius: float
    neck_radius: float | None
    construction: str


def groove_faces(groove: Groove) -> list:
    """B-spline faces of the closed groove shell: flanks, top and bottom pieces per band, caps."""
    faces = []
    for band in groove.flanks:
        a, b = band["A"], band["B"]
        rows = band["bottom_rows"]
        faces += [
            sf.bspline_face(a),
            sf.bspline_face(b),
            sf.bspline_face(sf.ruled_grid(a[-1], b[-1], N_S)),
        ]
        # one bottom face per profile piece (rim, rounded kink, chord, ...): a face whose
        # curvature peaks run along its iso-lines tessellates into few triangles
        faces += [sf.bspline_face(band["bottom"][r0 : r1 + 1]) for r0, r1 in pairwise(rows)]
    first, last = groove.flanks[0], groove.flanks[-1]
    for band, j in ((first, 0), (last, -1)):
        cap = cap_grid(band["A"][:, j], band["B"][:, j], band["bottom"][:, j])
        rows = band["bottom_rows"]  # split like the bottom, so the cap edges match its faces
        faces += [sf.bspline_face(cap[r0 : r1 + 1]) for r0, r1 in pairwise(rows)]
    return faces


def _section(design: Design, z_range, offsets, sampling: GrooveSampling):
    """One worm section: its blank minus the grooves of every start, and the sampled groove."""
    groove = sample_groove(design, offsets, z_range, sampling.margin, sampling.columns)
    shell = sf.sew_solid(groove_faces(groove))
    grooves = [shell] + [
        sf.rotated_z(shell, 2 * math.pi * k / design.z1) for k in range(1, design.z1)
    ]
    blank = _blank(design, z_range)
    # ONE tool, the compound of every start's groove: OCCT intersects the faces of different
    # arguments pairwise but not those within one, and the grooves of different starts never
    # meet in the blank (a thread land separates them, rules.py). As separate tools, every
    # pair of their helical bands (boxes overlapping, surfaces millimetres apart) went through
    # a B-spline / B-spline intersection that finds nothing: 2 starts 6x slower than 1
    cut = sf.boolean("cut", [blank], [sf.compound(grooves)])
    if design.z1 > 1:
        if not sf.is_valid(cut):
            # seen once in 300 random designs (a = 131.2, Z1 = 3, R = 9.77, k1 = 0.153): the
            # compound cut came out invalid (77 faces, open seams) where one tool per start
            # gives the valid 59-face worm; that slow cut (9x) is the fallback
            cut = sf.boolean("cut", [_blank(design, z_range)], grooves)  # fresh arguments
    return cut, groove


def _meridian(design: Design, z_range: tuple[float, float]) -> Meridian:
    """The meridian polygon of a section's turned blank: tip cylinder, chamfers, plain bore."""
    z0, z1 = z_range
    tip, chamfer = design.tip_radius, design.params.worm_chamfer
    return Meridian(tuple(chamfered_tube(tip, _turned_bore(design), z0, z1, chamfer)))


def _blank(design: Design, z_range: tuple[float, float]):
    """The turned blank of a section (``z_range``, mm) as a solid."""
    return sf.revolved(_meridian(design, z_range).vertices)


def _sewn_section(
    design: Design, z_range, offsets, sampling: GrooveSampling, groove: Groove | None = None
):
    """One worm section assembled from its faces (no Boolean), and the sampled groove
    (``groove``: sampled already with ``sampling``, e.g. by
    :func:`~rollerworm.geometry.groove.section_grooves`)."""
    if groove is None:
        groove = sample_groove(design, offsets, z_range, sampling.margin, sampling.columns)
    solid = section_solid(groove_faces(groove), _meridian(design, z_range), design.z1)
    return solid, groove


def _turned_bore(design: Design) -> float:
    """Bore radius turned with the blank, mm: the plain bore; 0 when a bore feature is cut."""
    plain = mounting.worm_feature(design) is None
    return design.params.worm_bore_diameter / 2 if plain else 0.0


def bore_tools(design: Design, z0: float, z1: float) -> list:
    """Solids whose cut makes the bore with its feature (worm frame, ``z0 .. z1``, mm).

    Keyway: the bore cylinder and the keyway box; double-D flat: the bore's cross-section
    between the two flats; set screw: the bore cylinder and the tap-drill hole at ``z = 0``
    from the axis out beyond the tip. Keyway and hole point along ``WORM_FEATURE_ANGLE``.
    Empty for a plain or no bore (turned with the blank instead).
    """
    f = mounting.worm_feature(design)
    r = design.params.worm_bore_diameter / 2
    if f is None:
        return []
    if isinstance(f, mounting.DoubleFlat):
        return [sf.double_d_prism(r, r - f.depth, z0, z1)]
    if isinstance(f, mounting.Keyway):
        feature = sf.keyway_prism(f.bottom_radius, f.width, z0, z1)
    else:
        assert isinstance(f, mounting.SetScrew)  # the three kinds of mounting.worm_feature
        feature = sf.radial_cylinder(f.tap_drill / 2, 0.0, design.tip_radius + design.R, 0.0)
    return [sf.cylinder_z(r, z0, z1), sf.rotated_z(feature, mounting.WORM_FEATURE_ANGLE)]


@dataclass(frozen=True)
class GrooveSampling:
    """How the groove is sampled for the Boolean cut.

    Attributes:
        margin: Wheel angle by which the groove continues beyond the last roller position
            that touches the blank, rad (the groove there lies outside the blank).
        columns: Grid columns per band of half a worm turn.
    """

    margin: float = ANGLE_MARGIN
    columns: int = N_PHI

    def describe(self) -> str:
        """The sampling in words, for ``report.json``."""
        return f"groove continued {math.degrees(self.margin):.1f} deg, {self.columns} columns"


# tried in this order until the cut gives one valid solid; every one makes the same worm (the
# flanks fit eq. (22) within 1 um each way, the groove beyond the rollers' reach lies outside
# the blank), but each lays the bands' shared columns elsewhere: OCCT's cut of some short worms
# came out empty or invalid with one layout and whole with the next, seemingly at random
SAMPLINGS = (
    GrooveSampling(),
    *(GrooveSampling(margin=math.radians(deg)) for deg in (1.7, 2.9, 1.1, 2.3, 4.1)),
    GrooveSampling(columns=21),
    GrooveSampling(columns=29),
)


FACE_SAMPLINGS = 3
"""How many of :data:`SAMPLINGS` (the first) the assembly from the faces is tried with before
the Boolean cut. Of the 1,000-design run's 8 designs whose faces failed with the first, the
second sewed 7 (the third, tried on 6 of them, sewed those too), and no sampling sewed the
eighth (case 510: its trim curves cross at the same place, within 0.1 mm, in all 8 layouts),
so more would only delay its cut (each try costs about a build of the faces)."""


def build_worm(design: Design, grooves: tuple[Groove, ...] | None = None) -> WormSolid:
    """Build the worm solid of a design.

    Each section is assembled from its faces (:func:`rollerworm.cad.worm_faces.section_solid`:
    trimmed groove faces and blank faces sewn, no Boolean). Should that fail, or give a solid
    BRepCheck rejects, it is assembled again from the groove sampled as in the next of the
    first :data:`FACE_SAMPLINGS` of ``SAMPLINGS``: a worm end that falls where one band's fit
    rings a fraction of a micrometre (a face's trim curve then hooks across its neighbour's on
    the end plane, or the sewn solid fails BRepCheck) lies elsewhere in another band layout
    (``docs/model.md`` section 15). Only when these fail is the Boolean cut of the blank by
    the groove the fallback, tried with every sampling in order until it gives one valid solid
    (OCCT's cut of some short worms came out empty or invalid with the first sampling and
    whole with another: a = 150, Z2 = 120, R = 3.5, worm length 15.0 to 16.0 mm).
    ``construction`` names the way used and the failures before it.

    Args:
        design: A resolved drive.
        grooves: The sections' sampled grooves, if sampled already
            (:func:`~rollerworm.geometry.groove.section_grooves` of ``design``, e.g. in another
            process); sampled here when ``None``.

    Returns:
        The worm as one valid solid with its construction figures.

    Raises:
        DesignError: The groove leaves no depth, or the bore or its feature cuts the neck of
            a split worm.
        InternalError: Neither the faces nor any sampling of the cut gave one valid solid.
    """
    failed: list[str] = []
    if grooves is not None and len(grooves) != len(design.sections()):
        raise ValueError(
            f"grooves holds {len(grooves)} grooves for {len(design.sections())} sections"
        )
    ways: list[tuple[str, Callable[..., Any]]] = [
        (
            "assembled from its faces" + (f" ({sampling.describe()})" if k else ""),
            lambda i, z, off, k=k, sampling=sampling: _sewn_section(
                design, z, off, sampling, grooves[i] if grooves and not k else None
            ),
        )
        for k, sampling in enumerate(SAMPLINGS[:FACE_SAMPLINGS])  # grooves: the first's
    ]
    ways += [
        (
            f"Boolean cut of the blank by the groove ({sampling.describe()})",
            lambda i, z, off, sampling=sampling: _section(design, z, off, sampling),
        )
        for sampling in SAMPLINGS
    ]
    for how, make_section in ways:
        try:
            worm = _worm(design, make_section)
        except DesignError:
            raise
        except InternalError as exc:
            failed.append(f"{how}: {exc}")
            continue
        except Exception as exc:  # noqa: BLE001 - any failure of a way is the next way's turn
            failed.append(f"{how}: {type(exc).__name__}: {exc}")
            continue
        if not sf.is_valid(worm.shape):  # BRepCheck: 0.05 s on the sample worm
            failed.append(f"{how}: the solid is not valid (BRepCheck)")
            continue
        joins = _joins(design)
        if joins:
            how += f"; {joins}"
        if failed:
            how += f", after {'; '.join(failed)}"
        return replace(worm, construction=how)
    raise InternalError("the worm could not be made: " + "; ".join(failed))


def _joins(design: Design) -> str:
    """What is added to the sections by Boolean operations on simple solids, in words."""
    parts = []
    if len(design.sections()) > 1:
        parts.append("the two sections fused with the neck (Boolean fuse)")
    feature = mounting.worm_feature(design)
    if feature is not None:
        parts.append(f"the bore with its {feature.kind} cut (Boolean cut)")
    return "; ".join(parts)


def _worm(design: Design, make_section) -> WormSolid:
    """The worm from its sections (``make_section(index, z_range, offsets) -> (solid,
    groove)``): one section, or two joined by the neck; then the bore feature cut."""
    sections = [make_section(i, z, off) for i, (z, off) in enumerate(design.sections())]
    grooves = tuple(g for _, g in sections)
    half = design.worm_length / 2
    bottom = min(g.bottom_min_radius((-half, half)) for g in grooves)
    neck = None
    if len(sections) == 1:
        shape = sections[0][0]
    else:
        neck = split_neck_radius(design, bottom)
        bore = design.params.worm_bore_diameter / 2
        feature = mounting.worm_feature(design)
        reach = feature.outer_radius if feature is not None else bore
        if reach >= neck - 0.1 * design.R:
            what = (
                f" with its {feature.kind} (radius {reach:.2f} mm)"
                if feature is not None and reach > bore
                else ""
            )
            raise DesignError(
                f"worm_bore_diameter {2 * bore:g} mm{what} cuts through the neck "
                f"of the split worm (neck radius {neck:.2f} mm)",
                "worm_bore_diameter",
            )
        g = design.split_gap / 2
        overlap = min(1.0, g / 2)
        neck_solid = sf.revolved(
            chamfered_tube(neck, _turned_bore(design), -g - overlap, g + overlap, 0.0)
        )
        shape = sf.boolean("fuse", [sections[0][0]], [sections[1][0], neck_solid])
    tools = bore_tools(design, -half - 1.0, half + 1.0)
    if tools:  # the bore feature: one more cut, after the grooves, on fresh arguments
        shape = sf.boolean("cut", [shape], tools)
    return WormSolid(sf.single_solid(shape, "the worm"), grooves, bottom, neck, "")
