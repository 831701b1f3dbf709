"""Figure of ``rollerworm tca``: transmission error, backlash, contacts on the developed roller."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..contact.tca import TcaResult
from ..geometry.design import Design


def plot_tca(design: Design, result: TcaResult, nominal: TcaResult | None = None) -> Figure:
    """Transmission error and backlash against the worm angle; contacts on the developed roller.

    Args:
        design: The drive.
        result: The analysis with errors.
        nominal: The same analysis without errors (drawn thin, grey), or ``None``.
    """
    fig = Figure(figsize=(13, 5.2), layout="constrained")
    FigureCanvasAgg(fig)
    ax_te, ax_roll = fig.subplots(1, 2, width_ratios=[1.6, 1])
    deg = np.degrees(result.phi1)
    if nominal is not None:
        nd = np.degrees(nominal.phi1)
        ax_te.plot(
            nd, nominal.te_arcsec["A"], color="0.6", lw=0.8, label="nominal: TE A, B, backlash"
        )
        ax_te.plot(nd, nominal.te_arcsec["B"], color="0.6", lw=0.8, ls="--")
    ax_te.plot(deg, result.te_arcsec["A"], color="tab:blue", label="TE flank A")
    ax_te.plot(deg, result.te_arcsec["B"], color="tab:orange", ls="--", label="TE flank B")
    ax_te.plot(
        deg,
        result.backlash_arcsec,
        color="tab:red" if result.jammed else "tab:green",
        lw=2,
        label="backlash" + (" (< 0: overlap, jams)" if result.jammed else ""),
    )
    ax_te.axhline(0.0, color="k", lw=0.5)
    ax_te.set_xlabel("worm angle phi1 (deg)")
    ax_te.set_ylabel("arcsec")
    applied = result.errors.text()
    shift = f", split shift {result.split_shift_mm:g} mm" if result.split_shift_mm else ""
    ax_te.set_title(f"transmission error and backlash (errors: {applied}{shift})", fontsize=9)
    ax_te.legend(fontsize=8, loc="best")
    ax_te.grid(alpha=0.3)

    for flank, colour, marker in (("A", "tab:blue", "o"), ("B", "tab:orange", "s")):
        th, u, edge = result.theta_deg[flank], result.u_mm[flank], result.edge[flank]
        ok = np.isfinite(th)
        arc = np.radians(th) * design.R
        if np.any(ok & ~edge):
            ax_roll.scatter(
                arc[ok & ~edge],
                u[ok & ~edge],
                s=6,
                color=colour,
                marker=marker,
                label=f"flank {flank}",
            )
        if np.any(ok & edge):
            ax_roll.scatter(
                arc[ok & edge],
                u[ok & edge],
                s=14,
                color=colour,
                marker="x",
                lw=0.8,
                label=f"flank {flank}, edge contact",
            )
    for level, name in ((design.u_min, "roller end"), (design.u_max, "wheel face")):
        ax_roll.axhline(level, color="k", lw=0.8)
        ax_roll.text(-math.pi * design.R, level, f" {name}", va="bottom", fontsize=8)
    ax_roll.axhline(design.tip_radius, color="0.5", lw=0.8, ls=":")
    ax_roll.text(
        -math.pi * design.R,
        design.tip_radius,
        " worm tip radius",
        va="bottom",
        fontsize=8,
        color="0.4",
    )
    ax_roll.set_xlim(-math.pi * design.R, math.pi * design.R)
    ax_roll.set_ylim(design.u_min - 0.5, design.u_max + 0.3 * (design.u_max - design.u_min))
    ax_roll.set_xlabel("theta R on the developed roller (mm)")
    ax_roll.set_ylabel("u along the roller (mm)")
    ax_roll.set_title("first contacts on the developed roller (x: edge contact)", fontsize=9)
    ax_roll.legend(fontsize=8, loc="upper center", ncols=2)
    ax_roll.grid(alpha=0.3)
    return fig
