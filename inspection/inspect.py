"""Inspection of a measured worm: deviations from eq. (22), their maps, the drive they predict.

:func:`inspect` takes measured points (:mod:`.measured`) through

1. **assignment**: a plan's point belongs to the flank its row names, its Newton start the
   plan's ``(u, q)``; an unlabelled point to the flank of its nearest flank sample (a k-d tree
   over every flank of every start and section, :mod:`.edges`);
2. **feet and deviations** (:mod:`.feet`): the closest point on the exact flank, the signed
   normal deviation (+ = material added), the probe radius taken off;
3. **registration** (:mod:`.registration`) of the rigid motion the mode allows;
4. **deviation maps**: per flank of each start and section, a Legendre polynomial of total
   degree ``degree`` over ``(u, q)`` (:class:`~rollerworm.geometry.flank_maps.FlankMap`) fitted
   by least squares over the box of that flank's points;
5. **outliers**: a point whose residual from its map lies more than :data:`OUTLIER_K` robust
   standard deviations (``1.4826 MAD`` of all residuals, at least :data:`NOISE_FLOOR_MM`) from
   the median is rejected; steps 3-5 repeat until the rejected set stays the same. Rejected
   points are listed (``deviations.csv``, status ``outlier``), never dropped silently; an
   unlabelled point whose foot is not on a flank at least ``margin`` from its edges, or more
   than ``far_mm`` off it, is ``off_flank`` (a scan's tip, ends and groove bottom);
6. **equivalent errors** (:mod:`.equivalent`) and **the predicted drive**: the tca on the
   worm of eq. (22) moved by the maps (``tca(..., worm_deviation=...)``) beside the tca of the
   worm as designed, both under the same assembly errors.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from ..contact.errors import ErrorsArgument, errors_from_mapping
from ..contact.tca import DEFAULT_STEPS, TcaResult, tca
from ..geometry.arrays import FloatArray
from ..geometry.design import Design
from ..geometry.errors import ArgumentError, DesignError
from ..geometry.flank_maps import DEFAULT_DEGREE, FlankKey, FlankMap, WormDeviation, term_count
from ..geometry.html_table import html_table
from ..geometry.params import DriveParams
from ..geometry.rules import as_design
from ..geometry.units import finite_or_none
from .defaults import DEFAULT_FAR_MM, DEFAULT_MARGIN_MM, INSPECT_RANGES, Register
from .edges import FlankSamples, sample_flank
from .equivalent import StartErrors, shape_columns, start_errors
from .feet import feet
from .flanks import NominalFlank, key_text, nominal_flanks
from .measured import Measured
from .registration import RigidMotion, gauss_newton_step

OUTLIER_K = 5.0
"""Residuals farther than this many robust standard deviations from the median are outliers."""
NOISE_FLOOR_MM = 1e-4
"""The robust standard deviation is taken as at least this (mm), so a perfect measurement keeps
its points."""
PLAN_MATCH_MM = 1e-3
"""A plan row's nominal point must lie this close to the design's flank at its ``(u, q)``, mm."""
MAX_ROUNDS = 8
_GN_ITERATIONS = 60


class Status:
    """What became of a measured point (the ``status`` column of ``deviations.csv``)."""

    OK = "ok"
    OUTLIER = "outlier"
    OFF_FLANK = "off_flank"


@dataclass(frozen=True)
class FlankReport:
    """One flank of one start and section, as measured.

    Attributes:
        key: ``(section, flank, start)``.
        points: Points the map was fitted to.
        outliers: Points of this flank rejected.
        mean_um: Mean deviation, um (+ = material added).
        peak_to_peak_um: Largest minus smallest deviation, um.
        map_rms_um: RMS of the points' residuals from the map, um.
        map_peak_to_peak_um: The map's own peak-to-peak over its points, um.
        map: The fitted map, or ``None`` when the flank was not measured.
    """

    key: FlankKey
    points: int
    outliers: int
    mean_um: float
    peak_to_peak_um: float
    map_rms_um: float
    map_peak_to_peak_um: float
    map: FlankMap | None


@dataclass(frozen=True, eq=False)
class InspectionResult:
    """Outcome of :func:`inspect`; per-point arrays follow the measurement's order.

    Attributes:
        source: The measured file (or ``"points"``).
        register: The registration mode.
        motion: Measured coordinates to the design frame.
        key: (n,) each point's flank.
        u, q: (n,) its foot's parameters.
        registered: (n, 3) the points moved by :attr:`motion`, mm.
        feet: (n, 3) their feet on eq. (22), mm.
        deviation_mm: (n,) signed normal deviation, probe radius taken off (+ = material added).
        map_mm: (n,) the flank's map there (0 where the flank has none).
        status: (n,) :class:`Status` of each point.
        rows: (n,) each point's row in the file.
        ids: Plan ids (``None`` for a cloud).
        not_measured: Plan ids left blank.
        noise_um: Robust standard deviation of the residuals from the maps, um.
        flanks: Per flank of each start and section.
        starts: Equivalent errors per start and section.
        deviation: The maps, as the tca takes them.
        predicted: tca of the measured worm.
        nominal: tca of the worm as designed, same errors.
        max_backlash_arcsec: The play allowed (``None``: not checked).
        probe_radius_mm: The probe radius taken off, mm.
        degree: Total degree of the maps.
    """

    source: str
    register: Register
    motion: RigidMotion
    key: tuple[FlankKey, ...]
    u: FloatArray
    q: FloatArray
    registered: FloatArray
    feet: FloatArray
    deviation_mm: FloatArray
    map_mm: FloatArray
    status: NDArray[np.str_]
    rows: NDArray[np.intp]
    ids: tuple[str, ...] | None
    not_measured: tuple[str, ...]
    noise_um: float
    flanks: tuple[FlankReport, ...]
    starts: tuple[StartErrors, ...]
    deviation: WormDeviation
    predicted: TcaResult
    nominal: TcaResult
    max_backlash_arcsec: float | None
    probe_radius_mm: float
    degree: int

    @property
    def verdict(self) -> str:
        """``interference`` (the predicted drive jams), ``play`` (more backlash than allowed)
        or ``pass``, as ``rollerworm check`` judges."""
        if self.predicted.jammed:
            return "interference"
        limit = self.max_backlash_arcsec
        if limit is not None and self.predicted.backlash_max_arcsec > limit:
            return "play"
        return "pass"

    def _repr_html_(self) -> str:
        """Each flank's deviation, the equivalent errors, the predicted drive and the verdict
        as a table, for Jupyter."""
        rows: list[tuple[str, object]] = [
            (key_text(f.key, 2), f"mean {f.mean_um:+.3f} um, p-p {f.peak_to_peak_um:.3f} um")
            for f in self.flanks
            if f.points
        ]
        rows += [
            (f"start {s.start} (section {s.section})",
             f"cutter radius error {s.cutter_radius_error_um:+.3f} um, lead "
             f"{s.lead_error_um_per_turn:+.3f} um/turn")
            for s in self.starts
        ]  # fmt: skip
        p = self.predicted
        rows += [
            ("predicted backlash (arcsec)", f"{p.backlash_min_arcsec:.4g} .. "
             f"{p.backlash_max_arcsec:.4g}"),
            ("outlier rows", ", ".join(map(str, self.outliers)) or "none"),
            ("verdict", self.verdict),
        ]  # fmt: skip
        return html_table("rollerworm inspect", rows)

    @property
    def outliers(self) -> list[int]:
        """File rows of the points rejected as outliers."""
        return [int(r) for r in self.rows[self.status == Status.OUTLIER]]


def _check_plan_rows(measured: Measured, flanks: list[NominalFlank], sections: int):
    assert measured.keys is not None and measured.u is not None and measured.q is not None
    assert measured.nominal is not None
    index_of = {f.key: k for k, f in enumerate(flanks)}
    for k, key in enumerate(measured.keys):
        if key not in index_of:
            raise DesignError(
                f"measured file {measured.source!r} row {measured.rows[k]}: "
                f"{key_text(key, 2)} is not a flank of this worm ({sections} section(s), "
                f"starts 0..{max(s for _, _, s in index_of)})",
                "measured",
            )
    key_index = np.array([index_of[key] for key in measured.keys])
    for i, flank in enumerate(flanks):
        key, mine = flank.key, key_index == i
        if not mine.any():
            continue
        off = np.linalg.norm(
            flank.points(measured.u[mine], measured.q[mine]) - measured.nominal[mine], axis=1
        )
        worst = int(np.argmax(off))
        if off[worst] > PLAN_MATCH_MM:
            row = measured.rows[np.nonzero(mine)[0][worst]]
            raise DesignError(
                f"measured file {measured.source!r} row {row}: its nominal point is "
                f"{off[worst]:.4g} mm from {key_text(key, sections)} of this design at its "
                "u, q (a plan of another design?)",
                "measured",
            )


class _NearestSample:
    """The flank samples of every flank of every start and section in one k-d tree."""

    def __init__(self, samples: list[FlankSamples]):
        self.owner = np.concatenate(
            [np.full(int(s.exists.sum()), k) for k, s in enumerate(samples)]
        )
        self.u = np.concatenate([s.u[s.exists] for s in samples])
        self.q = np.concatenate([s.q[s.exists] for s in samples])
        self.tree = cKDTree(np.concatenate([s.points[s.exists] for s in samples]))

    def query(self, points: FloatArray) -> tuple[FloatArray, NDArray[np.intp]]:
        """``(distance, sample)`` of each point's nearest sample."""
        distance, near = self.tree.query(points)
        return distance, near


def _assign(
    measured: Measured, nearest: _NearestSample | None, moved: FloatArray
) -> tuple[NDArray[np.intp], FloatArray, FloatArray]:
    """Each point's flank index and Newton start: the plan's, or the nearest flank sample's to
    the point where it is placed so far (``moved``)."""
    if nearest is None:
        assert measured.u is not None and measured.q is not None
        return np.zeros(0, np.intp), measured.u.copy(), measured.q.copy()
    _, near = nearest.query(moved)
    return nearest.owner[near], nearest.u[near], nearest.q[near]


def fit_maps(
    key_index: NDArray[np.intp],
    flanks: list[NominalFlank],
    u: FloatArray,
    q: FloatArray,
    d: FloatArray,
    use: NDArray[np.bool_],
    degree: int,
) -> dict[FlankKey, FlankMap]:
    """Per flank with points in ``use``, its map over the box of those points."""
    maps = {}
    for k, flank in enumerate(flanks):
        mine = use & (key_index == k)
        if mine.sum() >= term_count(degree):
            maps[flank.key] = FlankMap.fit(u[mine], q[mine], d[mine], degree)
    return maps


def _map_values(
    key_index: NDArray[np.intp],
    flanks: list[NominalFlank],
    maps: dict[FlankKey, FlankMap],
    u: FloatArray,
    q: FloatArray,
) -> FloatArray:
    out = np.zeros(len(u))
    for k, flank in enumerate(flanks):
        mine = key_index == k
        if flank.key in maps and mine.any():
            out[mine] = maps[flank.key].value(u[mine], q[mine])
    return out


class _Feet:
    """Feet of every point, flank by flank, warm-started from the last ones."""

    def __init__(self, flanks, key_index, u, q, probe):
        self.flanks, self.key_index, self.probe = flanks, key_index, probe
        self.u, self.q = u.copy(), q.copy()
        n = len(u)
        self.points, self.directions = np.zeros((n, 3)), np.zeros((n, 3))
        self.d, self.converged = np.zeros(n), np.zeros(n, bool)

    def update(self, moved: FloatArray) -> None:
        for k, flank in enumerate(self.flanks):
            mine = self.key_index == k
            if not mine.any():
                continue
            f = feet(flank, moved[mine], self.u[mine], self.q[mine], self.probe)
            self.u[mine], self.q[mine], self.points[mine] = f.u, f.q, f.points
            self.directions[mine], self.d[mine], self.converged[mine] = (
                f.directions,
                f.deviation,
                f.converged,
            )


def _register(
    measured: FloatArray,
    ft: _Feet,
    use: NDArray[np.bool_],
    mode: Register,
    motion: RigidMotion,
    thread: NDArray[np.intp],
) -> RigidMotion:
    """Gauss-Newton on the rigid motion over the points in ``use`` (feet of all updated)."""
    for _ in range(_GN_ITERATIONS):
        moved = motion.apply(measured)
        ft.update(moved)
        if mode == Register.NONE or not use.any():
            return motion
        shape = shape_columns(
            thread[use], moved[use], ft.directions[use], ft.q[use], mode != Register.FULL
        )
        w, dt = gauss_newton_step(moved[use], ft.directions[use], ft.d[use], mode, shape)
        motion = motion.then(w, dt)
        if np.linalg.norm(w) * 100.0 + np.linalg.norm(dt) < 1e-11:
            break
    ft.update(motion.apply(measured))
    return motion


def inspect(
    design: Design | DriveParams,
    measured: Measured,
    register: Register | str = Register.FULL,
    probe_radius: float = 0.0,
    errors: ErrorsArgument = None,
    steps: int = DEFAULT_STEPS,
    split_shift: float = 0.0,
    degree: int = DEFAULT_DEGREE,
    margin: float = DEFAULT_MARGIN_MM,
    far_mm: float = DEFAULT_FAR_MM,
    max_backlash_arcsec: float | None = None,
) -> InspectionResult:
    """Inspect a measured worm against ``design`` and predict its drive.

    Args:
        design: The drive as designed.
        measured: The points (:func:`.measured.read_measured`).
        register: ``none``, ``axis`` or ``full`` (:class:`Register`).
        probe_radius: Probe ball radius taken off along the normal, mm (0: points are surface
            points, e.g. a scan).
        errors: Assembly errors of the predicted drive (as :func:`~rollerworm.contact.tca.tca`).
        steps: Worm angles per wheel pitch of the tca.
        split_shift: Split worm: section B's shift in the predicted drive, mm.
        degree: Total degree of the deviation maps.
        margin: An unlabelled point's foot must lie this far inside its flank's edges, mm.
        far_mm: Farthest a point may lie from its flank after registration, mm.
        max_backlash_arcsec: Play the verdict allows (``None``: only interference fails).

    Returns:
        The frozen :class:`InspectionResult`.

    Raises:
        ArgumentError: An argument out of :data:`INSPECT_RANGES`, a bad register mode.
        DesignError: Naming the measured file and row: a plan row of another design or a flank
            the worm does not have, a labelled point farther than ``far_mm`` from its flank
            after registration, a flank with fewer points than its map needs, no point on any
            flank.
    """
    design = as_design(design)
    try:
        mode = Register(register)
    except ValueError:
        raise ArgumentError(
            "register", register, f"is not one of {', '.join(r.value for r in Register)}"
        ) from None
    probe_radius = INSPECT_RANGES["probe_radius"].check(probe_radius, "probe_radius")
    degree = int(INSPECT_RANGES["degree"].check(degree, "degree"))
    margin = INSPECT_RANGES["margin"].check(margin, "margin")
    far_mm = INSPECT_RANGES["far_mm"].check(far_mm, "far_mm")
    errors = errors_from_mapping(errors)
    flanks = nominal_flanks(design)
    sections = len(design.sections())
    pts = measured.points
    motion = RigidMotion.identity()
    samples: list[FlankSamples] = []
    nearest = None
    if measured.labelled:
        _check_plan_rows(measured, flanks, sections)
        index_of = {f.key: k for k, f in enumerate(flanks)}
        assert measured.keys is not None
        key_index = np.array([index_of[k] for k in measured.keys], dtype=np.intp)
        _, u0, q0 = _assign(measured, None, pts)
    else:
        samples = [sample_flank(f) for f in flanks]
        nearest = _NearestSample(samples)
        gap, _ = nearest.query(pts)
        if mode == Register.FULL and float(np.median(gap)) > far_mm:
            # a whole scan anywhere along and across the axis (a print on its plate): its
            # bounding box's centre goes to the worm's (the tip cylinder and the end faces
            # bound both)
            motion = RigidMotion(np.eye(3), -0.5 * (pts.min(axis=0) + pts.max(axis=0)))
        key_index, u0, q0 = _assign(measured, nearest, motion.apply(pts))
    keys = [flanks[k].key for k in key_index]
    thread = np.array([section * design.z1 + start for section, _, start in keys], dtype=np.intp)
    ft = _Feet(flanks, key_index, u0, q0, probe_radius)
    on_flank = np.ones(len(pts), bool)
    use = on_flank.copy()
    maps: dict[FlankKey, FlankMap] = {}
    map_mm = np.zeros(len(pts))
    sigma = NOISE_FLOOR_MM

    def classify() -> NDArray[np.bool_]:
        """An unlabelled point's foot on its flank, inside its edges, near enough."""
        on = ft.converged & (np.abs(ft.d) <= far_mm)
        for k, smp in enumerate(samples):
            mine = key_index == k
            if mine.any():
                inside = flanks[k].exists(ft.points[mine], ft.u[mine])
                on[mine] &= inside & (smp.edge_distance(ft.points[mine]) >= margin)
        if not on.any():
            raise DesignError(
                f"measured file {measured.source!r}: no point lies on a flank of this worm "
                f"(within {far_mm:g} mm, {margin:g} mm inside its edges)",
                "measured",
            )
        return on

    if not measured.labelled:
        ft.update(motion.apply(pts))
        on_flank = use = classify()
    for _ in range(MAX_ROUNDS):
        motion = _register(pts, ft, use, mode, motion, thread)
        if not measured.labelled:
            on_flank = classify()
        maps = fit_maps(key_index, flanks, ft.u, ft.q, ft.d, use & on_flank, degree)
        map_mm = _map_values(key_index, flanks, maps, ft.u, ft.q)
        residual = ft.d - map_mm
        base = residual[use & on_flank]
        med = float(np.median(base))
        sigma = max(1.4826 * float(np.median(np.abs(base - med))), NOISE_FLOOR_MM)
        new = on_flank & (np.abs(residual - med) <= OUTLIER_K * sigma)
        if np.array_equal(new, use):
            break
        use = new
    if measured.labelled:
        far = np.abs(ft.d) > far_mm
        if far.any():
            k = int(np.argmax(np.abs(ft.d)))
            raise DesignError(
                f"measured file {measured.source!r} row {measured.rows[k]}: point "
                f"{measured.ids[k] if measured.ids else ''} lies {abs(ft.d[k]):.4g} mm from "
                f"{key_text(keys[k], sections)} after registration (more than {far_mm:g} mm: "
                "not a point of this flank)",
                "measured",
            )
    for k, flank in enumerate(flanks):
        n = int(np.sum(use & (key_index == k)))
        if 0 < n < term_count(degree):
            raise DesignError(
                f"measured file {measured.source!r}: {key_text(flank.key, sections)} has {n} "
                f"usable points, fewer than the {term_count(degree)} its deviation map of degree "
                f"{degree} needs",
                "measured",
            )
    status = np.where(use, Status.OK, np.where(on_flank, Status.OUTLIER, Status.OFF_FLANK)).astype(
        str
    )
    reports = []
    for k, flank in enumerate(flanks):
        mine = use & (key_index == k)
        d = ft.d[mine]
        m = maps.get(flank.key)
        reports.append(
            FlankReport(
                flank.key,
                int(mine.sum()),
                int(np.sum((status == Status.OUTLIER) & (key_index == k))),
                1000 * float(d.mean()) if len(d) else float("nan"),
                1000 * float(np.ptp(d)) if len(d) else float("nan"),
                1000 * float(np.sqrt(np.mean((d - map_mm[mine]) ** 2))) if len(d) else float("nan"),
                1000 * float(np.ptp(map_mm[mine])) if len(d) else float("nan"),
                m,
            )
        )
    moved = motion.apply(pts)
    starts = []
    for section in range(sections):
        mine = use & np.array([key[0] == section for key in keys])
        starts += start_errors(
            section,
            np.array([key[2] for key in keys])[mine],
            moved[mine],
            ft.directions[mine],
            ft.q[mine],
            ft.d[mine],
            design.z1,
        )
    deviation = WormDeviation(maps, design.z1)
    predicted = tca(design, errors, steps, split_shift, worm_deviation=deviation)
    nominal = tca(design, errors, steps, split_shift)
    return InspectionResult(
        measured.source,
        mode,
        motion,
        tuple(keys),
        ft.u,
        ft.q,
        moved,
        ft.points,
        ft.d,
        map_mm,
        status,
        measured.rows,
        measured.ids,
        measured.not_measured,
        1000 * sigma,
        tuple(reports),
        tuple(starts),
        deviation,
        predicted,
        nominal,
        max_backlash_arcsec,
        probe_radius,
        degree,
    )


def measured_points(points: FloatArray, source: str = "points") -> Measured:
    """An unlabelled :class:`~.measured.Measured` of ``points`` (n, 3), mm, for the library."""
    pts = np.asarray(points, float).reshape(-1, 3)
    return Measured(source, pts, np.arange(1, len(pts) + 1))


def summary(result: InspectionResult, sections: int) -> dict[str, Any]:
    """What ``inspect.json`` holds besides the design: deviations, errors, the drives."""
    return {
        "source": result.source,
        "register": result.register.value,
        "part_placement": result.motion.summary(),
        "probe_radius_mm": result.probe_radius_mm,
        "points": int(len(result.status)),
        "used": int(np.sum(result.status == Status.OK)),
        "outlier_rows": result.outliers,
        "off_flank": int(np.sum(result.status == Status.OFF_FLANK)),
        "not_measured_ids": list(result.not_measured),
        "noise_um": result.noise_um,
        "map_degree": result.degree,
        "flanks": [
            {
                "flank": key_text(f.key, sections),
                "section": f.key[0],
                "side": str(f.key[1]),
                "start": f.key[2],
                "points": f.points,
                "outliers": f.outliers,
                "mean_um": finite_or_none(f.mean_um),
                "peak_to_peak_um": finite_or_none(f.peak_to_peak_um),
                "map_rms_um": finite_or_none(f.map_rms_um),
                "map_peak_to_peak_um": finite_or_none(f.map_peak_to_peak_um),
                "map": None
                if f.map is None
                else {
                    "u_range_mm": list(f.map.u_range),
                    "q_range_rad": list(f.map.q_range),
                    "degree": f.map.degree,
                    "legendre_coefficients_mm": list(f.map.coefficients),
                },
            }
            for f in result.flanks
        ],
        "equivalent_errors": [
            {
                "section": s.section,
                "start": s.start,
                "points": s.points,
                "cutter_radius_error_um": s.cutter_radius_error_um,
                "index_error_arcsec": s.index_error_arcsec,
                "angular_position_arcsec": s.angular_position_arcsec,
                "lead_error_um_per_turn": s.lead_error_um_per_turn,
            }
            for s in result.starts
        ],
        "predicted": result.predicted.summary(),
        "as_designed": result.nominal.summary(),
        "verdict": result.verdict,
        "max_backlash_arcsec": result.max_backlash_arcsec,
    }
