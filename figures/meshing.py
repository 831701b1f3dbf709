"""Figures of the meshing analysis: contact lines, quantities along the lines, sweeps.

Each function returns a :class:`matplotlib.figure.Figure` (Agg canvas, no pyplot state), so
callers can inspect it or turn it into PNG bytes with :func:`rollerworm.figures.canvas.png_bytes`.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib import colormaps
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from ..geometry.design import Design
from ..geometry.envelope import FLANKS
from ..geometry.meshing import working_zone
from ..geometry.performance import QUANTITIES, MeshAnalysis, pair_label
from ..geometry.study import StudyResult
from ..geometry.tracks import pair_count_changes, roller_tracks, track_positions, tracking_band
from .canvas import FLANK_STYLE, axis_label, new_figure, pair_colour

_BREAK = np.full((1, 2), np.nan)  # between two lines drawn as one


def plot_contact_lines(design: Design, analysis: MeshAnalysis, n_family: int = 41) -> Figure:
    """Contact lines on the developed roller (two developments) and on the worm.

    Thin grey lines: the contact lines a roller carries over the whole working zone (one per
    wheel angle, ``n_family`` of them), i.e. the contact zone of Fig. 6-9 of the paper.
    Coloured: the pairs in mesh at ``analysis.phi1``; flank A solid, flank B dashed.

    Args:
        design: The drive analysed.
        analysis: Result of :func:`~rollerworm.geometry.performance.analyze_mesh`.
        n_family: Wheel angles sampled for the grey family.

    Returns:
        Figure with axes (theta R, u), (x4, y4) of eq. (21) and worm (z1, angle).
    """
    fig = new_figure(15, 5)
    ax_dev, ax_21, ax_worm = fig.subplots(1, 3)
    env = design.envelope
    zone = working_zone(design, n_phi2=n_family, n_u=81)
    family = "contact lines over the working zone"
    for flank in FLANKS:
        # the family as one line per flank and axis, its lines apart at NaN: one artist, not
        # 41, to draw and to keep the legend off (a fifth of the figure's time)
        dev, eq21 = [], []
        for i, phi2 in enumerate(zone.phi2):
            act = zone.active[flank][i]
            if act.sum() < 2:
                continue
            u = zone.u[act]
            th = np.mod(env.theta(u, phi2, flank), 2 * np.pi)
            dev += [np.column_stack([th * design.R, u]), _BREAK]
            eq21 += [np.column_stack([u * np.sin(th), u * np.cos(th)]), _BREAK]
        if dev:
            style = dict(color="0.8", lw=0.6, ls=FLANK_STYLE[flank], label=family)
            ax_dev.plot(*np.concatenate(dev).T, **style)
            ax_21.plot(*np.concatenate(eq21).T, **style)
            family = "_nolegend_"
    for line in analysis.lines:
        colour = pair_colour(line.pair, analysis.n_pairs)
        label = (
            f"{pair_label(line.pair, analysis.n_pairs)} "
            f"(phi2 = {math.degrees(line.phi2):+.1f} deg), flank {line.flank}"
        )
        th = np.mod(line.theta, 2 * np.pi)
        style = dict(color=colour, lw=2, ls=FLANK_STYLE[line.flank], label=label)
        ax_dev.plot(th * design.R, line.u, **style)
        ax_21.plot(line.u * np.sin(th), line.u * np.cos(th), **style)
        psi = np.degrees(np.arctan2(line.points[:, 1], line.points[:, 0]))
        ax_worm.plot(line.points[:, 2], psi, **style)
    ax_dev.set(
        xlabel="developed roller circumference theta R (mm)",
        ylabel="u along roller axis (mm)",
        xlim=(0, 2 * np.pi * design.R),
        title="roller surface, developed (theta R, u)",
    )
    ax_21.set(
        xlabel="x4 = u sin(theta) (mm)",
        ylabel="y4 = u cos(theta) (mm)",
        title="roller surface, paper eq. (21)",
    )
    ax_21.set_aspect("equal", adjustable="datalim")
    ax_worm.set(
        xlabel="z1 along worm axis (mm)",
        ylabel="angle about worm axis (deg)",
        title=f"worm flank at phi1 = {math.degrees(analysis.phi1):.1f} deg",
    )
    for ax in (ax_dev, ax_21, ax_worm):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc="best")
    return fig


def plot_performance(analysis: MeshAnalysis) -> Figure:
    """Each meshing quantity along the contact line of every pair (flank A solid, B dashed).

    Args:
        analysis: Result of :func:`~rollerworm.geometry.performance.analyze_mesh`.

    Returns:
        Figure with one axis per quantity of :data:`QUANTITIES`, against ``u`` (mm).
    """
    fig = new_figure(12, 8)
    axes = fig.subplots(2, 2).ravel()
    for ax, name in zip(axes, QUANTITIES):
        for line in analysis.lines:
            ax.plot(
                line.u,
                line.values[name],
                color=pair_colour(line.pair, analysis.n_pairs),
                ls=FLANK_STYLE[line.flank],
                label=f"{pair_label(line.pair, analysis.n_pairs)}, flank {line.flank}",
            )
        ax.set(xlabel="position along contact line: u on roller axis (mm)", ylabel=axis_label(name))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(
        f"meshing quantities at phi1 = {math.degrees(analysis.phi1):.1f} deg, "
        f"roller {analysis.roller_spin}, worm at 1 rad/s"
    )
    return fig


def plot_study(result: StudyResult, unit: str = "") -> Figure:
    """Per-roller means against the swept value, like the paper's Fig. 10-13.

    One curve per roller and flank (:func:`roller_tracks`), coloured by roller position, the
    legend giving its wheel angle and the paper's names it had (entry, pair k, exit); flank A
    solid, flank B dashed. Dotted vertical lines mark where the number of rollers in mesh
    changes. Infeasible values are not plotted; they are listed in the title.

    Args:
        result: Result of :func:`~rollerworm.geometry.study.run_study`.
        unit: Unit of the swept key, for the x label.

    Returns:
        Figure with one axis per quantity of :data:`QUANTITIES` and one legend.
    """
    fig = new_figure(12, 8.5)
    axes = fig.subplots(2, 2).ravel()
    band = tracking_band(result)
    tracks = roller_tracks(result, band)
    positions = track_positions(tracks, band)
    palette = colormaps["tab10"].colors  # type: ignore[attr-defined]  # a ListedColormap
    changes = pair_count_changes(result)
    for ax, name in zip(axes, QUANTITIES):
        for track, position in zip(tracks, positions):
            ax.plot(
                track.values,
                [pm.means[name] for pm in track.pairs],
                marker="o",
                ms=4,
                ls=FLANK_STYLE[track.flank],
                color=palette[position % len(palette)],
            )
        for x, before, after in changes:
            ax.axvline(x, color="0.4", ls=":", lw=1)
            ax.annotate(
                f"{before} \u2192 {after} rollers in mesh",
                (x, 1),
                xycoords=("data", "axes fraction"),
                xytext=(2, -3),
                textcoords="offset points",
                va="top",
                fontsize=7,
                rotation=90,
                color="0.3",
            )
        ax.set(
            xlabel=f"{result.param}" + (f" ({unit})" if unit else ""),
            ylabel=f"mean {axis_label(name)}",
        )
        ax.grid(alpha=0.3)
    entries = []
    for position in sorted(set(positions)):
        mine = [t for t, p in zip(tracks, positions) if p == position]
        phi2 = round(math.degrees(np.mean([t.phi2 for t in mine])))
        names = ", ".join(dict.fromkeys(pm.label for t in mine for pm in t.pairs))
        angle = f"{phi2:+d}" if phi2 else "0"
        entries.append(
            (
                Line2D([], [], color=palette[position % len(palette)], marker="o", ms=4),
                f"roller at phi2 = {angle} deg ({names})",
            )
        )
    entries += [(Line2D([], [], color="k", ls=FLANK_STYLE[f]), f"flank {f}") for f in FLANKS]
    if changes:
        entries.append((Line2D([], [], color="0.4", ls=":"), "rollers in mesh change"))
    fig.legend(*zip(*entries), loc="outside lower center", ncols=min(4, len(entries)), fontsize=8)
    bad = [p.value for p in result.points if not p.feasible]
    title = (
        f"sweep of {result.param} at phi1 = {math.degrees(result.phi1):.1f} deg, "
        f"roller {result.roller_spin}: mean over each roller's contact line"
    )
    if bad:
        title += "\ninfeasible (not plotted): " + ", ".join(f"{v:g}" for v in bad)
    fig.suptitle(title)
    return fig
