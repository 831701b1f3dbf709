"""Figure of ``rollerworm load``: pressure and film along the lines, load share over the cycle."""

from __future__ import annotations

import math

import numpy as np

from ..geometry.performance import pair_label
from ..load.analysis import LoadResult
from .canvas import FLANK_STYLE, new_figure, pair_colour


def plot_load(result: LoadResult):
    """Pressure and film along each pair's line at the worst angle; load share over the cycle.

    Flank A solid, flank B dashed, as in the other plots.
    """
    fig = new_figure(15, 4.6)
    ax_p, ax_h, ax_s = fig.subplots(1, 3)
    worst = min(
        result.steps, key=lambda st: abs(math.degrees(st.phi1) - result.pressure_max.phi1_deg)
    )
    n_pairs = max(line.pair for line in worst.lines)
    for k, line in enumerate(worst.lines):
        q = worst.sharing.line_loads[k]
        if not np.any(q > 0):
            continue
        colour = pair_colour(line.pair, n_pairs)
        label = f"{pair_label(line.pair, n_pairs)}, flank {line.flank}"
        style = dict(color=colour, ls=FLANK_STYLE[line.flank], label=label)
        ax_p.plot(line.u, worst.pressure[k], **style)
        ax_h.plot(line.u, np.where(q > 0, worst.film[k] * 1e3, np.nan), **style)
    ax_p.set(
        xlabel="roller coordinate u (mm)",
        ylabel="Hertz pressure (MPa)",
        title=f"pressure along the lines, phi1 = {math.degrees(worst.phi1):.1f} deg",
    )
    ax_h.set(
        xlabel="roller coordinate u (mm)",
        ylabel="minimum film thickness (um)",
        title="lubricant film (Dowson-Higginson)",
    )
    for ax in (ax_p, ax_h):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    # every roller passes the same way through the mesh: its share against its wheel angle
    for flank, line_style in FLANK_STYLE.items():
        pts = sorted(
            (math.degrees(line.phi2), share)
            for st in result.steps
            for line, share in zip(st.lines, st.sharing.shares)
            if line.flank == flank and share > 0
        )
        if pts:
            x, y = zip(*pts)
            ax_s.plot(x, y, line_style, marker=".", label=f"flank {flank}")
    ax_s.set(
        xlabel="wheel angle of the roller phi2 (deg)",
        ylabel="share of the total normal force",
        title="load share of a roller through the mesh cycle",
        ylim=(0, 1.05),
    )
    ax_s.grid(alpha=0.3)
    ax_s.legend(fontsize=7)
    fig.suptitle(
        f"load at {result.torque_nm:g} N m, worm {result.speed_rpm:g} rpm "
        f"(roller {result.roller_spin}): max pressure "
        f"{result.hertz_pressure_max_mpa:.0f} MPa, min film "
        f"{result.film_thickness_min_um:.3f} um, Lambda min "
        f"{result.film_parameter_min:.2f}"
    )
    return fig
