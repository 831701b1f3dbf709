"""The figures of a machining plan that ``setup.md`` and ``machining.json`` report."""

from __future__ import annotations

import math
from typing import Any, cast

from ..geometry.choices import Layout, hand_of_sign
from .passes import groove_depth
from .toolpath import MoveKind, Toolpath, cycle_minutes

FLUTE_MARGIN = 0.5  # mm of flute beyond the deepest groove
HOLDER_CLEARANCE = 2.0  # mm between the tool holder and the blank's top


def machining_summary(toolpath: Toolpath, program: str) -> dict[str, Any]:
    """Every figure of the plan, JSON-ready (mm, deg, min, 1/min).

    Args:
        toolpath: The plan.
        program: Its RS274/NGC text (for the size).
    """
    d, o = toolpath.design, toolpath.options
    depth = groove_depth(d)
    flute = depth + FLUTE_MARGIN
    moves = toolpath.moves()
    return {
        "blank": {
            "diameter_mm": 2 * d.tip_radius,
            "length_mm": d.worm_length,
            "end_chamfer_mm": d.params.worm_chamfer,
            "bore_diameter_mm": d.params.worm_bore_diameter,
            "split_gap_mm": d.split_gap if d.layout == Layout.SPLIT else None,
        },
        "work_zero": "worm axis, middle of the worm; X along the worm axis, Z up from the "
        "worm axis to the cutter end face",
        "a_axis": "positive A turns the blank right-handed about +X; at A = 0 the worm frame "
        "of worm.step lies on the machine (x1 -> Y, y1 -> Z, z1 -> X); blank angle "
        "A = -(phi1 + 360 k / Z1) deg for worm angle phi1 and start k",
        "hand": hand_of_sign(d.hand),
        "layout": d.layout,
        "worm_starts": d.z1,
        "tools": [
            {
                "number": n,
                "diameter_mm": dia,
                "min_flute_length_mm": flute,
                "min_stick_out_mm": depth + HOLDER_CLEARANCE,
                "use": "roughing and finishing"
                if len(toolpath.tools) == 1
                else ("roughing" if n == 1 else "finishing"),
            }
            for n, dia in toolpath.tools.items()
        ],
        "groove_depth_mm": depth,
        "flank_stock_mm": d.R - cast(float, o.tool_diameter) / 2,
        "passes": [
            {
                "kind": p.kind,
                "start": p.start + 1,
                "tool": p.tool,
                "level_mm": p.level,
                "axial_shift_mm": p.shift,
                "points": len(p.points),
            }
            for p in toolpath.passes
        ],
        "stepdown_mm": o.stepdown,
        "stock_mm": o.stock,
        "spindle_rpm": o.rpm,
        "feed_mm_per_min": o.feed,
        "safe_z_mm": toolpath.safe_z,
        "tolerance_mm": o.tolerance,
        "step_deg": math.degrees(toolpath.step),
        "interpolation_error_bound_mm": toolpath.error_bound,
        "interpolation_flank_error_mm": toolpath.flank_error,
        "interpolation_floor_error_mm": toolpath.floor_error,
        "program_points": toolpath.point_count(),
        "program_bytes": len(program.encode()),
        "cycle_time_min": cycle_minutes(moves),
        "feed_time_min": sum(m.minutes for m in moves if m.kind == MoveKind.FEED),
    }
