"""The whole generating tool path of a worm: passes, tools and the moves between them.

:func:`plan` turns a design and the cutting options into a :class:`Toolpath`; its
:meth:`Toolpath.moves` are the program's moves in order (rapid or feed, machine position, time),
from which :mod:`rollerworm.machining.ngc` writes the RS274/NGC text and
:func:`cycle_minutes` estimates the cycle time.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import cast

import numpy as np

from ..geometry.arrays import FloatArray
from ..geometry.design import Design
from ..geometry.errors import DesignError
from .frames import machine_to_worm
from .interpolation import floor_error, sagitta, sampled_flank_error
from .options import CuttingOptions, validate
from .passes import SAFE_HEIGHT, Pass, PassKind, groove_depth, plan_passes

RAPID_MM_PER_MIN = 5000.0  # assumed rapid rate of X, Y, Z for the cycle-time estimate
RAPID_DEG_PER_MIN = 3600.0  # assumed rapid rate of the A axis (10 rpm)
TOOL_CHANGE_MIN = 0.5  # assumed time of one tool change
APPROACH = 1.0  # mm: rapid down to this above the pass's first point, then feed
_LENGTH_SAMPLES = 8  # sub-points per segment for the feed path length


Position = tuple[float, float, float, float]
"""Machine position X, Y, Z (mm), A (deg)."""


class MoveKind(StrEnum):
    """What a :class:`Move` is: G0, G1 (inverse time) or a tool change."""

    RAPID = "rapid"
    FEED = "feed"
    TOOL = "tool"


@dataclass(frozen=True)
class Move:
    """One move of the program.

    Attributes:
        kind: ``"rapid"`` (G0), ``"feed"`` (G1, inverse time) or ``"tool"`` (tool change;
            ``position`` is ``None``).
        position: Machine position after the move: X, Y, Z (mm), A (deg).
        minutes: Time of the move (feed: as programmed; rapid and tool change: estimated).
        tool: Tool number in use (the new one for a tool change).
        note: Comment written before the move (empty for none).
    """

    kind: MoveKind
    position: Position | None
    minutes: float
    tool: int
    note: str = ""


@dataclass(frozen=True)
class Toolpath:
    """The planned machining of one worm.

    Attributes:
        design: The drive.
        options: Validated cutting options.
        passes: Every pass in machining order.
        tools: Tool number -> flat end mill diameter, mm.
        safe_z: Height of rapid moves above the worm axis, mm.
        step: Largest worm-angle step between program points, rad.
        error_bound: Sagitta bound of the interpolation's flank error at ``step``, mm.
        flank_error: Largest flank error measured between the finishing pass's points, mm.
        floor_error: Largest deviation of the interpolated groove bottom from the floor, mm.
    """

    design: Design
    options: CuttingOptions
    passes: tuple[Pass, ...]
    tools: dict[int, float]
    safe_z: float
    step: float
    error_bound: float
    flank_error: float
    floor_error: float

    def moves(self) -> list[Move]:
        """The program's moves in order, starting with the first tool change.

        Each pass: rapid at the safe height to its first point, rapid down to
        :data:`APPROACH` above it, feed down, feed through the points, rapid back up. Every
        pass starts and ends outside the blank, so these moves cut nothing.
        """
        feed = self.options.feed
        out: list[Move] = []
        pos: Position | None = None
        tool: int | None = None
        for p in self.passes:
            if p.tool != tool:
                tool = p.tool
                out.append(
                    Move(
                        MoveKind.TOOL,
                        None,
                        TOOL_CHANGE_MIN,
                        p.tool,
                        f"tool {p.tool}: flat end mill D{self.tools[p.tool]:g}",
                    )
                )
            x, y, z, a = map(float, p.points[0])
            note = (
                f"{p.kind} pass, start {p.start + 1}, "
                + {
                    PassKind.ROUGHING: f"level Z{p.level:.3f}",
                    PassKind.FINISHING: "groove floor",
                    PassKind.RELIEF: f"axial shift {p.shift:+.4f} mm",
                }[p.kind]
            )
            out.append(_rapid(pos, (x, y, self.safe_z, a), p.tool, note))
            out.append(_rapid(out[-1].position, (x, y, z + APPROACH, a), p.tool))
            out.append(Move(MoveKind.FEED, (x, y, z, a), APPROACH / feed, p.tool))
            minutes = _segment_minutes(p.points, feed)
            for k in range(1, len(p.points)):
                xk, yk, zk, ak = map(float, p.points[k])
                out.append(Move(MoveKind.FEED, (xk, yk, zk, ak), float(minutes[k - 1]), p.tool))
            x, y, _, a = cast(Position, out[-1].position)
            out.append(_rapid(out[-1].position, (x, y, self.safe_z, a), p.tool))
            pos = out[-1].position
        return out

    def point_count(self) -> int:
        """Number of feed (G1) points of the program: per pass the plunge onto its first point,
        then one move to each further point."""
        return sum(len(p.points) for p in self.passes)


def _rapid(start: Position | None, end: Position, tool: int, note: str = "") -> Move:
    if start is None:
        return Move(MoveKind.RAPID, end, 0.0, tool, note)
    d = np.abs(np.subtract(end, start))
    x, y, z, a = map(float, end)
    return Move(
        MoveKind.RAPID,
        (x, y, z, a),
        float(max(d[:3].max() / RAPID_MM_PER_MIN, d[3] / RAPID_DEG_PER_MIN)),
        tool,
        note,
    )


def _segment_minutes(points: FloatArray, feed: float) -> FloatArray:
    """Time (min) of each segment: the end-face centre's path relative to the blank over feed.

    The controller moves X, Y, Z, A linearly; the path is measured in the worm frame S1.
    """
    t = np.linspace(0.0, 1.0, _LENGTH_SAMPLES + 1)
    a, b = points[:-1], points[1:]
    sub = a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]
    worm = machine_to_worm(sub[..., :3], sub[..., 3])
    length = np.linalg.norm(np.diff(worm, axis=1), axis=-1).sum(axis=1)
    return length / feed


def cycle_minutes(moves: list[Move]) -> float:
    """Estimated cycle time, min: programmed feed times plus rapids and tool changes at the
    assumed rates (:data:`RAPID_MM_PER_MIN`, :data:`RAPID_DEG_PER_MIN`,
    :data:`TOOL_CHANGE_MIN`); acceleration is not modelled."""
    return float(sum(m.minutes for m in moves))


_DEFAULT_OPTIONS = CuttingOptions()


def plan(design: Design, options: CuttingOptions = _DEFAULT_OPTIONS) -> Toolpath:
    """Plan the machining of a design's worm by the generating method.

    Args:
        design: The drive.
        options: Cutting options; checked here (:func:`rollerworm.machining.options.validate`).

    Returns:
        The tool path.

    Raises:
        ArgumentError: An option out of range, naming its field (``feed``, ``stock`` ...).
        DesignError: A design the generating method does not cut (a print clearance; a split
            gap too small for the relief passes).
    """
    if design.params.print_clearance:
        raise DesignError(
            f"print_clearance {design.params.print_clearance:g} mm is for printed "
            "worms; the generating method cuts the exact flank (set it to 0)",
            "print_clearance",
        )
    options = validate(options, design.R, groove_depth(design))
    passes = tuple(plan_passes(design, options))
    tools = {1: cast(float, options.tool_diameter)}
    if max(p.tool for p in passes) == 2:
        tools[2] = 2 * design.R
    finishing = next(p for p in passes if p.kind == PassKind.FINISHING)
    step = float(np.diff(finishing.phi1).max())
    return Toolpath(
        design,
        options,
        passes,
        tools,
        design.tip_radius + SAFE_HEIGHT,
        step,
        sagitta(design, step),
        sampled_flank_error(design, finishing.phi1),
        max(floor_error(design, p.phi1) for p in passes if p.kind != PassKind.ROUGHING),
    )
