"""Interference and backlash check of a worm mesh against the roller wheel over a mesh cycle.

The worm angle runs over one wheel pitch (worm angle ``2 pi / Z1``) in ``steps`` steps (over a
whole wheel turn, ``steps * Z2``, when the rollers differ: index errors, radius errors that
differ between rollers, each roller then checked with its own); at each step every roller, its
pin and the wheel disk are placed by the drive kinematics
(``phi2 = i21 phi1 + 2 pi j / Z2 + phase error``, eq. 22) and checked two ways:

* exact parts against the worm mesh vertices (:mod:`.clearance`): penetration depth per part,
  rollers touching each flank, and the free angular play of the wheel in closed form;
* intersection volume of each part, shrunk by the tolerance, with the worm solid: rollers whose
  bounding box misses the worm's are skipped, and so is every part that the exact triangle test
  of :mod:`.prefilter` proves disjoint from the worm mesh (its volume is then exactly zero, so
  no detection is lost). A roller or pin the test cannot rule out gets its volume exactly from
  the worm triangles the test found (:mod:`.prism_volume`, no boolean), so a step where rollers
  enter the worm costs little more than a clean one; the wheel disk goes to a manifold3d boolean
  (:mod:`.interference`). ``prefilter=False`` sends every part whose box meets the worm to
  manifold3d (the slow reference method; same figures to round-off).

Rollers are named by the number of their CAD part (``roller_01`` = 1, see
:func:`~rollerworm.geometry.wheel.roller_number`), for either hand.

When a worm interferes, the same worm is checked at :data:`HAND_PROBE_STEPS` steps against the
design of the opposite hand; if that passes, :attr:`CheckResult.hint` says so (a worm built or
exported with the wrong hand).

Pass criteria, with ``tol`` the tessellation tolerance (mm):

* no interference: every vertex penetration depth ``<= tol`` and every shrunk-part volume zero;
* backlash: the largest free play over the cycle ``<= max_backlash``, whose default is

      max_backlash = 2 (tol + c) / (a * s_min)   [rad]

  A flank offset ``g`` opens a play ``g / (a |sin theta|)`` (``a |sin theta|`` is the moment arm
  of the contact normal about the wheel axis); ``tol`` on each of the two flanks with the
  smallest arm of the working zone, ``s_min = min |sin theta|`` over the active contact points
  of both flanks, is the play a correctly enveloped worm can show from tessellation alone. A
  printed worm's flanks lie its print clearance ``c`` inside eq. (22) by design (0 for a
  machined worm); the play that opens is :func:`clearance_play_arcsec`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from ..contact.errors import AssemblyErrors
from ..geometry.choices import Layout, hand_of_sign
from ..geometry.design import Design
from ..geometry.envelope import FLANKS
from ..geometry.meshing import working_zone
from ..geometry.params import DriveParams
from ..geometry.rules import as_design
from ..geometry.units import ARCSEC, finite_or_none
from ..geometry.wheel import WheelLayout, roller_number
from .clearance import CandidateVertices, step_clearance
from .defaults import DEFAULT_STEPS, DEFAULT_TOLERANCE, check_arguments
from .interference import OVERLAP_EPS_MM3, WormWedges, placed_parts, step_volumes
from .mesh_zones import MeshZones, assembly_reach, checked_wheel, roller_radii
from .prefilter import MARGIN, WormTriangles, flag_disk, flag_rollers
from .prism_volume import Prism, part_volumes
from .wheel_solids import PART_KINDS, roller_affine, roller_solids, shrunk_bounds
from .worm_mesh import WormMesh, WormSource, rebuilt, worm_mesh

if TYPE_CHECKING:
    from ..parallel.fresh import FreshProcess

HAND_PROBE_STEPS = 4  # steps of the opposite-hand check of an interfering worm
_WEDGES = 12  # angular wedges the worm is split into for the booleans
_UNITS = {"penetration": "mm", "volume": "mm^3", "backlash": "arcsec"}


@dataclass(frozen=True)
class Finding:
    """The worst case of one criterion.

    Attributes:
        what: ``"penetration"`` (mm), ``"volume"`` (mm^3) or ``"backlash"`` (arcsec).
        step: Step index.
        phi1_deg: Worm angle of the step, degrees.
        roller: Number of the CAD roller (``roller_01`` = 1), ``None`` for the wheel disk or
            when no roller limits the play.
        part: Part kind (``roller``, ``pin``, ``wheel``).
        amount: The value, in the unit of ``what``.
    """

    what: str
    step: int
    phi1_deg: float
    roller: int | None
    part: str
    amount: float

    def where(self) -> str:
        """``at step S (phi1 = X deg), roller N`` (``pin N``, ``wheel``): the CAD part's name."""
        who = "wheel" if self.roller is None else f"{self.part} {self.roller}"
        return f"at step {self.step} (phi1 = {self.phi1_deg:.3f} deg), {who}"

    def describe(self) -> str:
        """One line for the terminal."""
        if self.what == "backlash" and self.amount < 0:
            return (
                f"interference: the wheel has no free position; overlap "
                f"{-self.amount:.5g} arcsec {self.where()}"
            )
        return f"{self.what} {self.amount:.5g} {_UNITS[self.what]} {self.where()}"

    def to_dict(self) -> dict:
        """JSON-ready fields."""
        return dict(
            what=self.what,
            step=self.step,
            phi1_deg=self.phi1_deg,
            roller=self.roller,
            part=self.part,
            amount=self.amount,
        )


@dataclass(frozen=True, eq=False)
class CheckResult:
    """Outcome of :func:`check`; per-step arrays have one entry per step.

    Attributes:
        passed: No interference and backlash within the limit.
        interference: Some part penetrates deeper than the tolerance.
        backlash_exceeded: The largest free play exceeds the limit.
        backlash_arcsec: Largest free wheel play over the cycle, arcsec.
        penetration_mm: Deepest vertex penetration into a true part, mm.
        volume_mm3: Largest intersection volume of a shrunk part, mm^3.
        tolerance_mm: Tessellation tolerance, mm.
        max_backlash_arcsec: Backlash limit applied, arcsec.
        phase_error_arcsec: Wheel phase error applied, arcsec.
        worst_penetration, worst_volume: Where the worst values occur; ``None`` when no worm
            vertex lies inside a part (penetration) or every volume is zero.
        worst_backlash: Where the largest play occurs; a negative amount means the wheel has
            no free position at any step (the least overlap over the cycle, arcsec).
        phi1: Worm angle per step, rad.
        upper_arcsec, lower_arcsec: Forward / backward wheel turn to first contact, arcsec.
        step_backlash_arcsec: ``upper - lower`` per step, arcsec.
        step_penetration_mm: Part kind -> deepest penetration per step, mm.
        step_volume_mm3: Part kind -> largest part volume per step, mm^3.
        rollers_in_contact: Rollers touching the worm (either flank) per step.
        flank_contacts: (steps, 2) rollers touching flank A / B per step.
        passive_contacts: Split layout: rollers touching the passive flank of a section
            (flank B on section A at ``z1 < 0``, flank A on section B), per step; zeros else.
        rollers_tested: Rollers tested per step (bounding box meets the worm): triangle test,
            then the volume if that cannot rule out contact.
        boolean_parts: Parts (roller, pin, wheel) sent to manifold3d per step.
        clipped_parts: Rollers and pins whose volume was computed from the worm triangles
            (:mod:`.prism_volume`) per step.
        worm_source: Where the worm came from.
        hint: For an interfering worm that passes against the opposite hand: a sentence saying
            so; else empty.
        clearance_play_arcsec: Range of the play the design's print clearance opens
            (:func:`clearance_play_arcsec`); ``(0, 0)`` for a machined worm.
        assembly_errors: The assembly errors the wheel was placed with, name -> value in the
            unit of :class:`~rollerworm.contact.errors.AssemblyErrors` (all zero: nominal).
        pitches: Wheel pitches the steps cover: 1, or Z2 (a whole wheel turn) when the rollers
            differ.
    """

    passed: bool
    interference: bool
    backlash_exceeded: bool
    backlash_arcsec: float
    penetration_mm: float
    volume_mm3: float
    tolerance_mm: float
    max_backlash_arcsec: float
    phase_error_arcsec: float
    worst_penetration: Finding | None
    worst_volume: Finding | None
    worst_backlash: Finding
    phi1: np.ndarray
    upper_arcsec: np.ndarray
    lower_arcsec: np.ndarray
    step_backlash_arcsec: np.ndarray
    step_penetration_mm: dict
    step_volume_mm3: dict
    rollers_in_contact: np.ndarray
    flank_contacts: np.ndarray
    passive_contacts: np.ndarray
    rollers_tested: np.ndarray
    boolean_parts: np.ndarray
    clipped_parts: np.ndarray
    worm_source: str = field(default="")
    hint: str = field(default="")
    clearance_play_arcsec: tuple[float, float] = field(default=(0.0, 0.0))
    assembly_errors: dict = field(default_factory=dict)
    pitches: int = 1

    @property
    def span(self) -> str:
        """What the steps cover, in words: "one wheel pitch" or "a whole wheel turn"."""
        return "one wheel pitch" if self.pitches == 1 else "a whole wheel turn"

    def failures(self) -> list[Finding]:
        """Findings that make the check fail, worst first per criterion."""
        out = []
        if self.penetration_mm > self.tolerance_mm and self.worst_penetration is not None:
            out.append(self.worst_penetration)
        if self.volume_mm3 > OVERLAP_EPS_MM3 and self.worst_volume is not None:
            out.append(self.worst_volume)
        if self.backlash_exceeded or (self.interference and self.backlash_arcsec < 0):
            out.append(self.worst_backlash)
        return out

    def describe(self, what: str) -> str:
        """The summary of one criterion (``penetration``, ``volume``, ``backlash``).

        A penetration or volume that does not occur reads ``none``; a negative backlash is
        read as the overlap of a wheel with no free position.
        """
        limit = f"limit {self.max_backlash_arcsec:.2f} arcsec"
        f = {
            "penetration": self.worst_penetration,
            "volume": self.worst_volume,
            "backlash": self.worst_backlash,
        }[what]
        if f is None:
            return (
                "none (no worm vertex inside a part)"
                if what == "penetration"
                else "none (no part meets the worm)"
            )
        if what == "backlash" and f.amount < 0:
            if self.interference:
                return f"{f.describe()}; {limit}"
            return (
                f"{f.amount:.2f} arcsec: no free position, overlap {-f.amount:.2g} arcsec "
                f"within the tolerance ({limit}) {f.where()}"
            )
        note = {
            "backlash": f" ({limit})",
            "penetration": (
                f", within the {self.tolerance_mm:g} mm tolerance"
                if f.amount <= self.tolerance_mm
                else ""
            ),
        }.get(what, "")
        return f"{f.amount:.5g} {_UNITS[what]} {f.where()}{note}"

    def to_dict(self) -> dict:
        """JSON-ready summary with every step's numbers (``roller``: CAD roller number)."""

        def finding(f):
            return None if f is None else f.to_dict()

        steps = []
        for k in range(len(self.phi1)):
            steps.append(
                dict(
                    step=k,
                    phi1_deg=math.degrees(self.phi1[k]),
                    upper_arcsec=finite_or_none(self.upper_arcsec[k]),
                    lower_arcsec=finite_or_none(self.lower_arcsec[k]),
                    backlash_arcsec=finite_or_none(self.step_backlash_arcsec[k]),
                    penetration_mm={p: float(v[k]) for p, v in self.step_penetration_mm.items()},
                    volume_mm3={p: float(v[k]) for p, v in self.step_volume_mm3.items()},
                    rollers_in_contact=int(self.rollers_in_contact[k]),
                    flank_contacts=dict(zip(FLANKS, map(int, self.flank_contacts[k]))),
                    passive_contacts=int(self.passive_contacts[k]),
                    rollers_tested=int(self.rollers_tested[k]),
                    boolean_parts=int(self.boolean_parts[k]),
                    clipped_parts=int(self.clipped_parts[k]),
                )
            )
        return dict(
            passed=self.passed,
            interference=self.interference,
            backlash_exceeded=self.backlash_exceeded,
            backlash_arcsec=finite_or_none(self.backlash_arcsec),
            max_backlash_arcsec=self.max_backlash_arcsec,
            penetration_mm=self.penetration_mm,
            volume_mm3=self.volume_mm3,
            tolerance_mm=self.tolerance_mm,
            phase_error_arcsec=self.phase_error_arcsec,
            worm_source=self.worm_source,
            hint=self.hint or None,
            clearance_play_arcsec=list(self.clearance_play_arcsec),
            assembly_errors=dict(self.assembly_errors),
            worst_penetration=finding(self.worst_penetration),
            worst_volume=finding(self.worst_volume),
            worst_backlash=finding(self.worst_backlash),
            steps=steps,
        )


@functools.lru_cache(maxsize=16)
def _arm_range(design: Design) -> tuple[float, float]:
    """Smallest and largest ``|sin theta|`` over the active working zone of both flanks.

    Cached: the backlash limit and the print clearance's play ask for it in one check.
    """
    zone = working_zone(design, n_phi2=181, n_u=31)
    env = design.envelope
    uu, pp = np.meshgrid(zone.u, zone.phi2)
    s = np.concatenate([np.abs(np.sin(env.theta(uu, pp, f)))[zone.active[f]] for f in FLANKS])
    return float(s.min()), float(s.max())


def clearance_play_arcsec(design: Design) -> tuple[float, float]:
    """Range of the wheel play (arcsec) that the print clearance ``c`` opens by design.

    Each flank lies ``c`` inside eq. (22), so the free play is ``2 c / (a |sin theta|)`` with
    the moment arm of the contact that closes it: between ``2 c / (a s_max)`` and
    ``2 c / (a s_min)`` over the working zone. ``(0, 0)`` without a clearance.
    """
    c = design.params.print_clearance
    if not c:
        return 0.0, 0.0
    s_min, s_max = _arm_range(design)
    return 2 * c / (design.a * s_max) / ARCSEC, 2 * c / (design.a * s_min) / ARCSEC


def default_max_backlash_arcsec(design: Design, tol: float) -> float:
    """Backlash limit ``2 (tol + c) / (a s_min)`` in arcsec (see the module docstring).

    Args:
        design: The drive; ``c`` is its print clearance (0 for a machined worm).
        tol: Tessellation tolerance, mm.

    Returns:
        The limit, arcsec.
    """
    s_min, _ = _arm_range(design)
    return 2 * (tol + design.params.print_clearance) / (design.a * s_min) / ARCSEC


@dataclass(frozen=True, eq=False)
class _Worm:
    """What the cycle needs of the worm and the wheel, independent of the hand.

    Attributes:
        mesh: The worm mesh.
        geom: The wheel parts.
        cand: Worm vertices that can meet the wheel.
        solids: Per roller its shrunk part solids (:func:`.wheel_solids.roller_solids`).
        wedges: The worm for the booleans.
        bounds: Containing solids of revolution (:func:`.wheel_solids.shrunk_bounds`).
        tris: Bucketed worm triangles, ``None`` when the triangle test cannot apply.
        prisms: Per roller: part kind -> :class:`.prism_volume.Prism` of its shrunk roller
            and pin.
        reach: How much closer to the worm axis assembly errors can bring a wheel point, mm
            (0 without errors): the worm is taken that much further in.
        radii: (Z2,) each roller's radius when they differ, mm (``geom`` has the largest);
            ``None``: every roller's is ``geom.R``.
    """

    mesh: WormMesh
    geom: WheelLayout
    cand: CandidateVertices
    solids: tuple[dict, ...]
    wedges: WormWedges
    bounds: dict
    tris: WormTriangles | None
    prisms: tuple[dict, ...]
    reach: float = 0.0
    radii: np.ndarray | None = None

    @classmethod
    def of(
        cls,
        mesh: WormMesh,
        geom: WheelLayout,
        tol: float,
        prefilter: bool,
        reach: float = 0.0,
        radii: np.ndarray | None = None,
    ) -> _Worm:
        wedges = WormWedges.split(mesh.solid, mesh.vertices, _WEDGES)
        solids = roller_solids(geom, tol, radii)
        tris: WormTriangles | None = None
        prisms: tuple[dict, ...] = ()
        # the triangle test proves disjointness (and the prisms' top faces lie outside the
        # worm) only for parts reaching outside the worm (u_max); it flags the triangles near
        # the largest roller (geom's), and each roller's prism takes its own volume
        if prefilter and geom.u_max - reach > wedges.r_max + MARGIN:
            tris = WormTriangles.of(mesh.vertices, mesh.faces, geom.u_min - tol - reach)
            made: dict[int, dict] = {}
            for part in solids:
                if id(part) not in made:
                    made[id(part)] = {k: Prism.of(part[k]) for k in ("roller", "pin")}
            prisms = tuple(made[id(part)] for part in solids)
        return cls(
            mesh,
            geom,
            CandidateVertices.of(mesh.vertices, geom, tol + reach),
            solids,
            wedges,
            shrunk_bounds(geom, tol),
            tris,
            prisms,
            reach,
            radii,
        )


def check(
    params_or_design: DriveParams | Design,
    worm: WormSource = None,
    steps: int = DEFAULT_STEPS,
    tolerance: float = DEFAULT_TOLERANCE,
    max_backlash_arcsec: float | None = None,
    phase_error_arcsec: float = 0.0,
    progress: bool = False,
    prefilter: bool = True,
    errors: Mapping[str, float] | AssemblyErrors | None = None,
    processes: int | None = None,
    worker: FreshProcess | None = None,
) -> CheckResult:
    """Check a worm against the roller wheel of a design over one mesh cycle.

    Args:
        params_or_design: ``DriveParams`` or resolved ``Design`` giving the wheel and its
            placement (centre distance, ratio, hand, roller and wheel dimensions).
        worm: Worm source (see :func:`.worm_source.worm_mesh`): ``None`` builds it from the
            design with the CAD function; a path (.stl/.step), a manifold3d solid, a trimesh
            or a :class:`WormMesh`.
        steps: Worm angle steps over one wheel pitch (worm angle ``2 pi / Z1``); the check
            covers ``steps * Z2`` of them, a whole wheel turn, when ``errors`` make the rollers
            differ (an index error, radius errors that differ between rollers).
        tolerance: Tessellation tolerance of the parts and allowed penetration, mm.
        max_backlash_arcsec: Backlash limit, arcsec; default :func:`default_max_backlash_arcsec`.
        phase_error_arcsec: Wheel angle error added to the kinematic wheel angle, arcsec.
        progress: Show a tqdm progress bar on stderr.
        prefilter: Skip the boolean of parts the exact triangle test proves disjoint from the
            worm and compute the others' volumes from the triangles (same result, much
            faster); ``False`` runs the boolean for every tested part.
        errors: Assembly errors of the wheel placement (name -> value or an
            :class:`~rollerworm.contact.errors.AssemblyErrors`; ``rollerworm tca`` has the same):
            the wheel is moved, the worm shifted, the rollers resized and roller 01 turned ahead
            over the cycle, as :mod:`rollerworm.contact.placement` defines them.
        processes: 2 splits the steps (from :data:`PARALLEL_STEPS` of them) over this process
            and a second one (a fresh interpreter: :mod:`rollerworm.parallel.fresh`), 1 keeps
            them here;
            ``None`` takes the environment variable ``ROLLERWORM_PROCESSES``, else 1 inside a
            dask worker and 2 elsewhere
            (:func:`rollerworm.parallel.processes.processes_wanted`). The result is the same.
        worker: That second process, started already (:func:`start_worker`, e.g. before the
            worm file was read, so its imports pass meanwhile); the check stops it when done.
            ``None``: the check starts its own when it splits.

    Returns:
        The :class:`CheckResult`.

    Raises:
        DesignError: Invalid design, unreadable worm, no worm available.
        ArgumentError: An argument out of its range (:func:`.defaults.check_arguments`).
    """
    try:
        two = check_arguments(steps, tolerance, max_backlash_arcsec, phase_error_arcsec, processes)
        design = as_design(params_or_design)
        split = splits(steps, two)
        if worker is None and split:
            worker = start_worker()  # its imports pass while the worm is meshed here
        return _checked(
            design, worm, steps, tolerance, max_backlash_arcsec, phase_error_arcsec, progress,
            prefilter, errors, worker if split else None,
        )  # fmt: skip
    finally:
        if worker is not None:
            worker.discard()  # a worker given no job (an error before it) is stopped


def splits(steps: int, processes: int) -> bool:
    """Whether a check of ``steps`` steps on ``processes`` processes (1 or 2) runs half of
    them in a second process."""
    return processes == 2 and steps >= PARALLEL_STEPS


def start_worker() -> FreshProcess:
    """A second process for :func:`check`, importing what its steps need (0.4 s) at once."""
    from ..parallel import fresh

    return fresh.start(job_steps)


def _checked(
    design: Design,
    worm: WormSource,
    steps: int,
    tolerance: float,
    max_backlash_arcsec: float | None,
    phase_error_arcsec: float,
    progress: bool,
    prefilter: bool,
    errors,
    worker: FreshProcess | None,
) -> CheckResult:
    """:func:`check` of a resolved design, with its second process ``worker`` (or none)."""
    from ..contact.errors import errors_from_mapping

    errors = errors_from_mapping(errors)
    # a B-rep worm: the faces no part can reach meshed coarsely (same figures, mesh_zones)
    zones = MeshZones.of(design, errors, tolerance)
    mesh: WormMesh = worm_mesh(worm, design, tolerance, zones)
    if mesh.coarse_below > zones.limit:
        raise ValueError(
            f"the worm mesh is coarse below radius {mesh.coarse_below:.4f} mm, where this "
            f"check reaches from {zones.radius:.4f} mm: mesh it for these assembly errors"
        )
    limit = (
        default_max_backlash_arcsec(design, tolerance)
        if max_backlash_arcsec is None
        else float(max_backlash_arcsec)
    )
    wheel = checked_wheel(design, errors)
    radii = roller_radii(design, errors)
    reach = assembly_reach(errors, wheel)
    if worker is not None:  # it prepares its worm while this process prepares the same
        phi1, phase, placement = _step_inputs(design, steps, phase_error_arcsec, errors)
        job = StepJob(
            design, mesh.vertices, mesh.faces, mesh.source, wheel, tolerance, prefilter,
            reach, phi1, phase, placement, np.arange(1, len(phi1), 2), radii,
        )  # fmt: skip
        worker.run(functools.partial(job_steps, job))
    setup = _Worm.of(mesh, wheel, tolerance, prefilter, reach, radii)
    result = _cycle(
        design, setup, steps, tolerance, limit, phase_error_arcsec, progress, errors, worker
    )
    if result.interference:
        # the mirror image has the same dimensions (the rules are symmetric): no re-resolve
        other = replace(
            design,
            hand=-design.hand,
            params=replace(design.params, hand=hand_of_sign(-design.hand)),
        )
        probe = _cycle(
            other, setup, HAND_PROBE_STEPS, tolerance, limit, phase_error_arcsec, False, errors
        )
        if probe.passed:
            result = replace(
                result,
                hint=(
                    f"the worm looks {hand_of_sign(other.hand)}-handed: the design says "
                    f"{hand_of_sign(design.hand)}; check `hand`"
                ),
            )
    return result


def _misplaced(mats: dict, placement, design: Design, phi1: float, phi2_0: float) -> dict:
    """The parts' affine poses (``S0`` -> ``S1``) moved by the assembly errors."""
    from ..contact.placement import worm_frame_affine

    err = worm_frame_affine(placement, phi1, design.hand)
    ahead = placement.index_of(np.arange(design.z2))
    pitch = 2 * math.pi / design.z2
    out = {}
    for j, m in mats.items():
        if ahead[j]:  # the roller sits its index error ahead (the disk is round)
            m = roller_affine(design, phi1, phi2_0 + j * pitch + ahead[j])
        out[j] = np.column_stack([err[:, :3] @ m[:, :3], err[:, :3] @ m[:, 3] + err[:, 3]])
    return out


PARALLEL_STEPS = 48
"""From this many steps on, :func:`check` runs every second step in a second process."""

STEP_BLOCK = 16
"""Steps whose rollers :func:`~.prefilter.flag_rollers` tests together (neighbours in worm
angle: a roller's boxes at those steps overlap, so one grid query serves them)."""


def _steps(
    design: Design,
    w: _Worm,
    phi1: np.ndarray,
    phase: float,
    tolerance: float,
    placement,
    which: np.ndarray,
    progress: bool,
) -> dict:
    """The figures of the steps ``which`` of the worm angles ``phi1`` (rad): name -> array over
    ``which`` (see :func:`_cycle` for their use)."""
    geom, tris, bounds = w.geom, w.tris, w.bounds
    if tris is not None:
        radii = {k: bounds[k][0] for k in ("roller", "pin")}
        slabs = {k: bounds[k][1:] for k in ("roller", "pin")}
    z2, pitch = design.z2, 2 * math.pi / design.z2
    n = len(which)
    f = dict(
        upper=np.empty(n),
        lower=np.empty(n),
        up_j=np.empty(n, int),
        lo_j=np.empty(n, int),
        in_contact=np.zeros(n, int),
        flank_contacts=np.zeros((n, 2), int),
        passive=np.zeros(n, int),
        tested=np.zeros(n, int),
        n_bool=np.zeros(n, int),
        n_clip=np.zeros(n, int),
    )
    for kind in PART_KINDS:
        f[f"pen_{kind}"], f[f"vol_{kind}"] = np.zeros(n), np.zeros(n)
        f[f"pen_j_{kind}"], f[f"vol_j_{kind}"] = np.zeros(n, int), np.zeros(n, int)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=n, desc="check", unit="step", leave=False)
    for block in range(0, n, STEP_BLOCK):
        ks = range(block, min(n, block + STEP_BLOCK))
        at = []  # per step of the block: the parts' poses and the parts whose box meets the worm
        for k in ks:
            p1 = float(phi1[which[k]])
            c = step_clearance(w.cand, design, geom, p1, phase, tolerance, placement, w.radii)
            f["upper"][k], f["lower"][k] = c.upper, c.lower
            f["up_j"][k], f["lo_j"][k] = c.upper_roller, c.lower_roller
            f["in_contact"][k] = int(c.touching.any(1).sum())
            f["flank_contacts"][k] = c.touching.sum(0)
            if design.layout == Layout.SPLIT:
                f["passive"][k] = int(
                    np.sum(c.touching[:, 1] & (c.touching_z[:, 1] < 0))
                    + np.sum(c.touching[:, 0] & (c.touching_z[:, 0] > 0))
                )
            for kind in PART_KINDS:
                j = int(np.argmax(c.depth[kind]))
                f[f"pen_j_{kind}"][k], f[f"pen_{kind}"][k] = j, c.depth[kind][j]
            phi2_0 = float(design.envelope.wheel_angle(p1, 0, z2)) + phase
            mats = dict(enumerate(roller_affine(design, p1, phi2_0 + np.arange(z2) * pitch)))
            if placement is not None:
                mats = _misplaced(mats, placement, design, p1, phi2_0)
            at.append((p1, mats, placed_parts(w.wedges, w.solids, mats, mats[0])))
        hits = None
        if tris is not None:
            hits = flag_rollers(
                tris, [{j: mats[j] for j in placed[0]} for _, mats, placed in at], radii, slabs
            )
        for i, (k, (p1, mats, placed)) in enumerate(zip(ks, at)):
            flags: tuple[dict[int, dict[str, bool]], bool] | None = None
            exact = None
            if hits is not None and tris is not None:
                exact, f["n_clip"][k] = part_volumes(w.prisms, hits[i], mats, z2)
                # rollers and pins have their volumes: only the disk may go to manifold3d
                flags = (
                    {},
                    placed[1] is not None
                    and flag_disk(tris, mats[0], (-geom.a, 0.0), *bounds["wheel"]),
                )
            v, f["tested"][k], f["n_bool"][k] = step_volumes(
                w.wedges,
                w.solids,
                mats,
                mats[0],
                z2,
                p1,
                geom.u_min - tolerance - w.reach,
                flags,
                placed,
            )
            if exact is not None:
                v.update(exact)
            for kind in PART_KINDS:
                j = int(np.argmax(v[kind]))
                f[f"vol_j_{kind}"][k], f[f"vol_{kind}"][k] = j, v[kind][j]
        if bar is not None:
            bar.update(len(ks))
    if bar is not None:
        bar.close()
    return f


@dataclass(frozen=True)
class StepJob:
    """The steps a second process runs (:func:`job_steps`), with what it needs to prepare
    them as the first process does.

    Attributes:
        design: The drive.
        vertices: The worm mesh's vertices (n, 3), mm.
        faces: Its triangles (m, 3); the solid is rebuilt from the two
            (:func:`~rollerworm.checker.worm_mesh.rebuilt`), as the first process's was.
        source: Where the mesh came from, for messages.
        geom: The checked wheel.
        tolerance: The check's tolerance, mm.
        prefilter: Whether the triangle prefilter is wanted.
        reach: The assembly errors' reach, mm.
        phi1: Every step's worm angle, rad.
        phase: The wheel's phase error, rad.
        placement: The assembly errors' placement, or ``None``.
        which: The steps to run.
        radii: Each roller's radius when they differ (:func:`.mesh_zones.roller_radii`).
    """

    design: Design
    vertices: np.ndarray
    faces: np.ndarray
    source: str
    geom: WheelLayout
    tolerance: float
    prefilter: bool
    reach: float
    phi1: np.ndarray
    phase: float
    placement: Any
    which: np.ndarray
    radii: np.ndarray | None = None


def job_steps(job: StepJob) -> dict:
    """The figures of a :class:`StepJob`'s steps (see :func:`_steps`), its worm prepared as
    :func:`check` prepares it."""
    mesh = rebuilt(job.vertices, job.faces, job.source)
    w = _Worm.of(mesh, job.geom, job.tolerance, job.prefilter, job.reach, job.radii)
    return _steps(
        job.design, w, job.phi1, job.phase, job.tolerance, job.placement, job.which, False
    )


def _step_inputs(design: Design, steps: int, phase_error_arcsec: float, errors):
    """``(phi1, phase, placement)`` of the check's steps: every step's worm angle (rad), the
    wheel's phase error (rad) and the assembly errors' placement (``None`` without).

    ``steps`` per wheel pitch over one pitch, or over a whole wheel turn (``steps * Z2``) when
    the rollers differ (:attr:`~rollerworm.contact.placement.Placement.whole_turn`: an index
    error, radius errors that differ), so that every roller passes every place, as in the tca.
    """
    placement = None
    pitches = 1
    if errors is not None and not errors.is_zero:
        from ..contact.placement import Placement

        placement = Placement.of(design, errors)
        pitches = design.z2 if placement.whole_turn else 1
    phi1 = np.arange(steps * pitches) * (2 * math.pi / design.z1) / steps
    return phi1, phase_error_arcsec * ARCSEC, placement


def _cycle(
    design: Design,
    w: _Worm,
    steps: int,
    tolerance: float,
    limit: float,
    phase_error_arcsec: float,
    progress: bool,
    errors=None,
    worker: FreshProcess | None = None,
) -> CheckResult:
    """The check of the prepared worm ``w`` against ``design`` at ``steps`` steps, every second
    one by the second process ``worker`` when there is one (sent its job by :func:`_checked`)."""
    phi1, phase, placement = _step_inputs(design, steps, phase_error_arcsec, errors)
    n = len(phi1)
    run = functools.partial(_steps, design, w, phi1, phase, tolerance, placement)
    if worker is not None:
        # the steps are independent: the second process (a fresh interpreter, not a fork:
        # parallel/fresh), sent its job already, takes every second one; this one shows the
        # progress of its half
        from ..parallel.blas import one_blas_thread

        with one_blas_thread():
            mine = run(np.arange(0, n, 2), progress)
        theirs = worker.result()
        f = {key: np.empty((n,) + mine[key].shape[1:], mine[key].dtype) for key in mine}
        for key in f:
            f[key][0::2], f[key][1::2] = mine[key], theirs[key]
    else:
        f = run(np.arange(n), progress)
    upper, lower, up_j, lo_j = f["upper"], f["lower"], f["up_j"], f["lo_j"]
    pen = {k: f[f"pen_{k}"] for k in PART_KINDS}
    vol = {k: f[f"vol_{k}"] for k in PART_KINDS}
    pen_j = {k: f[f"pen_j_{k}"] for k in PART_KINDS}
    vol_j = {k: f[f"vol_j_{k}"] for k in PART_KINDS}
    in_contact, flank_contacts, passive = f["in_contact"], f["flank_contacts"], f["passive"]
    tested, n_bool, n_clip = f["tested"], f["n_bool"], f["n_clip"]

    play = (upper - lower) / ARCSEC

    def number(j):
        return None if j < 0 else roller_number(design, j)

    def worst(what, table, rollers):
        kind = max(PART_KINDS, key=lambda q: table[q].max())
        s = int(np.argmax(table[kind]))
        if not table[kind][s] > 0:
            return None  # nothing occurs: no placeholder step or roller
        j = None if kind == "wheel" else number(int(rollers[kind][s]))
        return Finding(what, s, math.degrees(phi1[s]), j, kind, float(table[kind][s]))

    w_pen, w_vol = worst("penetration", pen, pen_j), worst("volume", vol, vol_j)
    s = int(np.argmax(play))
    w_play = Finding(
        "backlash",
        s,
        math.degrees(phi1[s]),
        number(int(up_j[s] if upper[s] <= -lower[s] else lo_j[s])),
        "roller",
        float(play[s]),
    )
    penetration = 0.0 if w_pen is None else w_pen.amount
    volume = 0.0 if w_vol is None else w_vol.amount
    interference = penetration > tolerance or volume > OVERLAP_EPS_MM3
    exceeded = not bool(np.all(play <= limit))
    return CheckResult(
        passed=not (interference or exceeded),
        interference=interference,
        backlash_exceeded=exceeded,
        backlash_arcsec=float(play.max()),
        penetration_mm=penetration,
        volume_mm3=volume,
        tolerance_mm=tolerance,
        max_backlash_arcsec=limit,
        phase_error_arcsec=phase_error_arcsec,
        worst_penetration=w_pen,
        worst_volume=w_vol,
        worst_backlash=w_play,
        phi1=phi1,
        upper_arcsec=upper / ARCSEC,
        lower_arcsec=lower / ARCSEC,
        step_backlash_arcsec=play,
        step_penetration_mm=pen,
        step_volume_mm3=vol,
        rollers_in_contact=in_contact,
        flank_contacts=flank_contacts,
        passive_contacts=passive,
        rollers_tested=tested,
        boolean_parts=n_bool,
        clipped_parts=n_clip,
        worm_source=w.mesh.source,
        clearance_play_arcsec=clearance_play_arcsec(design),
        assembly_errors=errors.as_dict() if errors is not None else {},
        pitches=round(n / steps),
    )
