"""Figures of ``rollerworm machine``: the tool path and the machine frames."""

from __future__ import annotations

import math

import numpy as np

from ..geometry.choices import Flank, Layout
from ..geometry.design import Design
from ..geometry.envelope import FLANKS
from ..geometry.limits import tip_curves
from ..machining.frames import cutter_axis
from ..machining.passes import PassKind
from ..machining.toolpath import Toolpath
from .canvas import new_figure

_KIND_COLOUR = {
    PassKind.ROUGHING: "tab:orange",
    PassKind.FINISHING: "tab:blue",
    PassKind.RELIEF: "tab:green",
}


def _blank_outline(ax, design: Design, vertical: float):
    half = design.worm_length / 2
    ax.add_patch(_rect(-half, -vertical, 2 * half, 2 * vertical))


def _rect(x, y, w, h, **kw):
    from matplotlib.patches import Rectangle

    return Rectangle((x, y), w, h, facecolor=kw.get("face", "0.85"), edgecolor="0.4", lw=0.8)


def plot_toolpath(toolpath: Toolpath):
    """``toolpath.png``: the path in the machine frame and the worm it cuts."""
    d = toolpath.design
    fig = new_figure(13, 8.5)
    axes = fig.subplots(2, 2)
    half = d.worm_length / 2
    # (1) top view: cutter axis path on its circle about the wheel axis, cutter outlines
    ax = axes[0, 0]
    _blank_outline(ax, d, d.tip_radius)
    fin = next(p for p in toolpath.passes if p.kind == PassKind.FINISHING)
    phi2 = np.linspace(-math.pi / 2, math.pi / 2, 400)
    x, y = cutter_axis(d, phi2)
    ax.plot(x, y, color="0.6", lw=0.7, ls=":", label=f"roller-axis circle (radius a = {d.a:g} mm)")
    ax.plot(
        fin.points[:, 0],
        fin.points[:, 1],
        ".-",
        color="tab:blue",
        ms=3,
        lw=0.8,
        label="cutter axis, program points",
    )
    t = np.linspace(0, 2 * math.pi, 100)
    for k in np.linspace(0, len(fin.points) - 1, 7).astype(int):
        ax.plot(
            fin.points[k, 0] + d.R * np.cos(t),
            fin.points[k, 1] + d.R * np.sin(t),
            color="tab:blue",
            lw=0.6,
            alpha=0.6,
        )
    ax.set_aspect("equal")
    ax.set_xlim(-half - 2 * d.R, half + 2 * d.R)
    ax.set_ylim(-d.tip_radius - 2, float(fin.points[:, 1].max()) + d.R + 8)
    ax.annotate(
        f"wheel axis at Y = {d.a:g} mm",
        (0, ax.get_ylim()[1]),
        xytext=(0, -14),
        textcoords="offset points",
        ha="center",
        fontsize=8,
        arrowprops=dict(arrowstyle="->", color="0.4"),
    )
    ax.set_xlabel("X = worm axis (mm)")
    ax.set_ylabel("Y (mm)")
    ax.set_title("top view (looking down Z): blank and finishing cutter path")
    ax.legend(fontsize=7, loc="lower right", framealpha=0.9)
    # (2) A against X for every pass
    ax = axes[0, 1]
    for p in sorted(toolpath.passes, key=lambda p: p.kind != PassKind.ROUGHING):  # finishing on top
        ax.plot(p.points[:, 0], p.points[:, 3], color=_KIND_COLOUR[p.kind], lw=0.8)
    for kind, c in _KIND_COLOUR.items():
        if any(p.kind == kind for p in toolpath.passes):
            ax.plot([], [], color=c, label=kind)
    ax.axvspan(-half, half, color="0.9", zorder=0)
    ax.set_xlabel("X (mm)")
    ax.set_ylabel("A (deg)")
    ax.set_title(f"blank angle A along the passes ({d.z1} start{'s' if d.z1 > 1 else ''})")
    ax.legend(fontsize=8)
    # (3) Z of every pass: the roughing levels and the floor
    ax = axes[1, 0]
    for p in toolpath.passes:
        ax.plot(p.points[:, 0], p.points[:, 2], color=_KIND_COLOUR[p.kind], lw=0.8)
    ax.axhline(d.tip_radius, color="0.3", lw=0.8, ls="--")
    ax.annotate(
        "blank surface (tip radius)",
        (-half, d.tip_radius),
        fontsize=8,
        textcoords="offset points",
        xytext=(2, 3),
    )
    ax.axvspan(-half, half, color="0.9", zorder=0)
    ax.set_xlabel("X (mm)")
    ax.set_ylabel("Z, cutter end face (mm)")
    ax.set_title(
        f"end-face levels (stepdown {toolpath.options.stepdown:g} mm, "
        f"stock {toolpath.options.stock:g} mm)"
    )
    # (4) the worm it cuts: its tip surface developed, the groove between the flank edges
    ax = axes[1, 1]
    curves = tip_curves(d)
    for k in range(d.z1):
        for flank, style in zip(FLANKS, ("-", "--")):
            psi, z = curves[flank]
            ang = np.degrees(psi + 2 * math.pi * k / d.z1)
            wrapped = np.mod(ang, 360.0)
            keep = np.abs(z) <= half
            zz = np.where(keep, z, np.nan)
            brk = np.concatenate([[False], np.abs(np.diff(wrapped)) > 180])
            zz = np.where(brk, np.nan, zz)
            ax.plot(
                zz,
                wrapped,
                style,
                color="tab:red" if flank == Flank.A else "tab:purple",
                lw=0.8,
                label=f"flank {flank} at the tip" if k == 0 else None,
            )
    if d.layout == Layout.SPLIT:
        ax.axvspan(-d.split_gap / 2, d.split_gap / 2, color="0.85", zorder=0)
        ax.annotate("gap", (0, 5), ha="center", fontsize=8)
    ax.set_xlim(-half, half)
    ax.set_ylim(0, 360)
    ax.set_xlabel("X = z1 (mm)")
    ax.set_ylabel("angle about the worm axis in worm.step (deg)")
    ax.set_title("the worm it cuts: groove edges on the tip, developed")
    ax.legend(fontsize=8, loc="upper right")
    fig.suptitle(
        f"rollerworm machine: a = {d.a:g} mm, Z1/Z2 = {d.z1}/{d.z2}, R = {d.R:g} mm, "
        f"{'right' if d.hand > 0 else 'left'} hand, {d.layout}; "
        f"{toolpath.point_count()} points, step {math.degrees(toolpath.step):.2f} deg"
    )
    return fig


def _arrow(ax, start, end, text, colour="k"):
    ax.annotate("", end, start, arrowprops=dict(arrowstyle="->", color=colour, lw=1.4))
    ax.annotate(text, end, textcoords="offset points", xytext=(4, 4), color=colour, fontsize=10)


def plot_machine_frames(design: Design, phi2_deg: float | None = None):
    """The machine set-up of the generating method, for the README: three views of the blank
    on the A axis, the cutter on the roller axis at wheel angle ``phi2_deg`` and the axes.

    Args:
        design: The drive drawn (proportions of the sample).
        phi2_deg: Wheel angle of the cutter position shown, deg (default: where the roller
            next to the middle one stands, 360 / Z2).
    """
    from matplotlib.patches import Circle, FancyArrowPatch, Rectangle

    d = design
    fig = new_figure(14, 5.2)
    axes = fig.subplots(1, 3)
    half, tip, R = d.worm_length / 2, d.tip_radius, d.R
    phi2 = math.radians(360.0 / d.z2 if phi2_deg is None else phi2_deg)
    xc, yc = (float(v) for v in cutter_axis(d, phi2))
    floor = d.u_min - 0.04 * R
    top = tip + 2.5 * R
    # front view, looking along -Y: X right, Z up
    ax = axes[0]
    ax.add_patch(Rectangle((-half, -tip), 2 * half, 2 * tip, fc="0.85", ec="0.4"))
    ax.add_patch(Rectangle((xc - R, floor), 2 * R, top - floor, fc="tab:blue", ec="k", alpha=0.6))
    ax.plot([-half - 12, half + 12], [0, 0], "k-.", lw=0.7)
    _arrow(ax, (0, 0), (22, 0), "")
    ax.annotate(
        "X (= z_n, worm axis)",
        (22, 0),
        textcoords="offset points",
        xytext=(0, -14),
        fontsize=10,
        ha="center",
    )
    _arrow(ax, (0, 0), (0, 18), "Z (= y_n)")
    ax.add_patch(
        FancyArrowPatch(
            (half + 8, -6),
            (half + 8, 6),
            connectionstyle="arc3,rad=-0.6",
            arrowstyle="->",
            mutation_scale=12,
            color="tab:red",
        )
    )
    ax.annotate("+A", (half + 11, -2), color="tab:red", fontsize=10)
    ax.plot([0], [0], "ko", ms=4)
    ax.annotate("work zero", (0, 0), textcoords="offset points", xytext=(-52, 5), fontsize=8)
    ax.annotate(
        f"cutter D = 2R = {2 * R:g} mm\nend face at the groove floor",
        (xc + R, floor + 2),
        textcoords="offset points",
        xytext=(6, 0),
        fontsize=8,
    )
    ax.set_xlim(-half - 15, half + 18)
    ax.set_ylim(-tip - 8, top + 4)
    ax.set_title("front view (Y away from you): blank on the A axis")
    # end view, looking along -X (X towards the viewer): Y right, Z up
    ax = axes[1]
    ax.add_patch(Circle((0, 0), tip, fc="0.85", ec="0.4"))
    ax.add_patch(Rectangle((yc - R, floor), 2 * R, top - floor, fc="tab:blue", ec="k", alpha=0.6))
    _arrow(ax, (0, 0), (tip + 6, 0), "Y (= x_n); x1 at A = 0")
    _arrow(ax, (0, 0), (0, tip + 6), "Z; y1 at A = 0")
    ax.add_patch(
        FancyArrowPatch(
            (0.75 * tip, -0.75 * tip),
            (0.75 * tip, 0.75 * tip),
            connectionstyle="arc3,rad=0.45",
            arrowstyle="->",
            mutation_scale=14,
            color="tab:red",
        )
    )
    ax.annotate(
        "+A: right-handed about +X\n(+Y turns towards +Z)",
        (tip * 0.9, -tip * 0.9),
        color="tab:red",
        fontsize=8,
    )
    ax.set_xlim(-tip - 6, tip + 22)
    ax.set_ylim(-tip - 6, top + 4)
    ax.set_title("end view (X towards you)")
    # top view, looking down Z: the wheel's roller circle and the cutter on it
    ax = axes[2]
    ax.add_patch(Rectangle((-half, -tip), 2 * half, 2 * tip, fc="0.85", ec="0.4"))
    t = np.linspace(-math.pi / 2.2, math.pi / 2.2, 300)
    x, y = cutter_axis(d, t)
    ax.plot(x, y, ":", color="0.4", lw=0.8)
    for k in range(-3, 4):
        xr, yr = (float(v) for v in cutter_axis(d, 2 * math.pi * k / d.z2))
        ax.add_patch(Circle((xr, yr), R, fc="none", ec="0.5", lw=0.6))
    ax.add_patch(Circle((xc, yc), R, fc="tab:blue", ec="k", alpha=0.6))
    _arrow(ax, (0, 0), (18, 0), "X")
    _arrow(ax, (0, 0), (0, 18), "Y")
    ax.annotate(
        f"wheel axis (Z) at Y = a = {d.a:g} mm; cutter axis = roller axis at\n"
        f"phi2 = i21 phi1: X = a sin phi2, Y = a (1 - cos phi2), A = -phi1",
        (0, min(d.a, 0.9 * half)),
        ha="center",
        fontsize=8,
    )
    ax.set_xlim(-half - 10, half + 10)
    ax.set_ylim(-tip - 6, min(d.a, 0.9 * half) + 8)
    ax.set_title("top view (Z towards you): path on the roller circle", fontsize=11)
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.suptitle(
        "rollerworm machine: a vertical mill with a rotary A axis along X "
        "(X = z_n, Y = x_n, Z = y_n)"
    )
    return fig
