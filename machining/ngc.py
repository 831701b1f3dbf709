"""The RS274/NGC program text (LinuxCNC dialect) of a tool path.

Metric, absolute, exact-path mode (``G61``: the controller does not blend corners, so the moves
are the straight lines in X, Y, Z, A the error bound assumes), inverse-time feed (``G93``: every
``G1`` carries ``F = 1 / minutes`` of its move, the only feed mode in which a simultaneous linear
and rotary move has a defined duration), tool change with length offset, spindle and coolant,
rapid retract and indexing between passes and starts, program end. Coordinates are written to
1e-4 mm and 1e-4 deg.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import cast

from .toolpath import MoveKind, Position, Toolpath

DIGITS = 4  # decimals of coordinates


def _xyza(position: Position | None) -> str:
    x, y, z, a = cast(Position, position)
    return f"X{x:.{DIGITS}f} Y{y:.{DIGITS}f} Z{z:.{DIGITS}f} A{a:.{DIGITS}f}"


def _comment(text: str) -> str:
    # RS274/NGC comments end at the first ")" and may not nest
    return "(" + text.replace("(", "[").replace(")", "]") + ")"


def program_text(toolpath: Toolpath, header: Sequence[str] = ()) -> str:
    """The whole program.

    Args:
        toolpath: The planned tool path.
        header: Extra comment lines after the title (design, frames ...).

    Returns:
        The program, ``%``-delimited, one block per line.
    """
    tp, o = toolpath, toolpath.options
    lines = [
        "%",
        _comment("rollerworm machine: end-face roller enveloping worm, generating method"),
    ]
    lines += [_comment(h) for h in header]
    lines += [
        _comment(
            "X = worm axis z_n, Y = x_n, Z = y_n (worm axis to the cutter end face), "
            "A = blank angle deg, positive right-handed about +X"
        ),
        _comment(
            "work zero: worm axis at the middle of the worm; at A0 the worm frame of "
            "worm.step lies on the machine: x1 -> Y, y1 -> Z, z1 -> X"
        ),
        "G21 G90 G94 G17 G40 G49 G80 G54",
        "G61",
    ]
    spindle = f"S{o.rpm:.0f} M3"
    feed_mode = None
    for m in tp.moves():
        if m.note:
            lines.append(_comment(m.note))
        if m.kind == MoveKind.TOOL:
            if feed_mode is not None:
                lines += ["M9", "M5", f"G0 Z{tp.safe_z:.{DIGITS}f}"]
            lines += [
                f"T{m.tool} M6",
                f"G43 H{m.tool}",
                spindle,
                "M8",
                f"G0 Z{tp.safe_z:.{DIGITS}f}",
            ]
            feed_mode = feed_mode or "G94"
        elif m.kind == MoveKind.RAPID:
            lines.append("G0 " + _xyza(m.position))
        else:
            if feed_mode != "G93":
                lines.append("G93")
                feed_mode = "G93"
            lines.append(f"G1 {_xyza(m.position)} F{1.0 / max(m.minutes, 1e-9):.5f}")
    lines += ["G94", "M9", "M5", f"G0 Z{tp.safe_z:.{DIGITS}f}", "G49", "M30", "%"]
    return "\n".join(lines) + "\n"


def feed_count(text: str) -> int:
    """Number of ``G1`` blocks of a program text."""
    return sum(1 for line in text.splitlines() if line.startswith("G1 "))
