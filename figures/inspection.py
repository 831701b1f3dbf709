"""Figures of ``rollerworm probe-plan`` and ``rollerworm inspect``: the plan on the developed
flanks and on the worm, each flank's deviation map with its points, the predicted drive."""

from __future__ import annotations

import math

import numpy as np

from ..geometry.design import Design
from ..geometry.flank_maps import FlankKey
from ..inspection.edges import sample_flank
from ..inspection.flanks import key_text, nominal_flanks
from ..inspection.inspect import InspectionResult, Status
from ..inspection.plan import ProbePlan
from .canvas import FLANK_STYLE, new_figure


def _grid(n: int) -> tuple[int, int]:
    cols = min(n, 2 if n <= 4 else 4)
    return math.ceil(n / cols), cols


def _mask(plan_keys: tuple[FlankKey, ...], key: FlankKey) -> np.ndarray:
    return np.array([k == key for k in plan_keys])


def plot_probe_plan(design: Design, plan: ProbePlan):
    """Left: each flank developed over its parameters (``q`` along the thread, ``u`` up the
    flank), its existing region shaded and the plan's points; right: the worm's flanks in 3D
    with the points."""
    flanks = nominal_flanks(design)
    sections = len(design.sections())
    rows, cols = _grid(len(flanks))
    fig = new_figure(5.0 * cols + 8.0, max(3.2 * rows, 4.6) + 0.6)
    outer = fig.add_gridspec(1, 2, width_ratios=[5.0 * cols, 8.0])
    left = outer[0].subgridspec(rows, cols)
    ax3 = fig.add_subplot(outer[1], projection="3d")
    for k, flank in enumerate(flanks):
        ax = fig.add_subplot(left[k // cols, k % cols])
        smp = sample_flank(flank, spacing=0.5)
        ax.contourf(
            np.degrees(smp.q), smp.u, smp.exists.astype(float), levels=[0.5, 1.5], colors=["0.88"]
        )
        mine = _mask(plan.key, flank.key)
        ax.plot(np.degrees(plan.q[mine]), plan.u[mine], ".", ms=3, color="C3")
        ax.axhspan(*flank.zone_u, color="C0", alpha=0.07)
        ax.set_title(f"{key_text(flank.key, sections)}: {int(mine.sum())} points", fontsize=9)
        ax.set_xlabel("generating worm angle q (deg)", fontsize=8)
        ax.set_ylabel("u (mm)", fontsize=8)
        ax.tick_params(labelsize=7)
        pts, edge = smp.points[smp.exists][::4], smp.edges
        # the worm lying along the picture's width, its axis z drawn horizontally: each flank
        # a faint cloud, its edges (tip, groove bottom, ends) dark
        ax3.scatter(pts[:, 2], pts[:, 0], pts[:, 1], s=1.5, color="0.6", alpha=0.25, lw=0,
                    depthshade=False)  # fmt: skip
        ax3.scatter(edge[:, 2], edge[:, 0], edge[:, 1], s=0.4, color="0.2", lw=0,
                    depthshade=False)  # fmt: skip
    ax3.scatter(plan.points[:, 2], plan.points[:, 0], plan.points[:, 1], s=9, color="C3",
                depthshade=False)  # fmt: skip
    ax3.set(xlabel="z (mm, worm axis)", ylabel="x (mm)", zlabel="y (mm)")
    ax3.set_box_aspect((design.worm_length / (2 * design.tip_radius), 1, 1))
    ax3.view_init(elev=20, azim=-60)
    ax3.set_title(
        f"{len(plan)} points, {plan.margin_mm:g} mm from every edge, "
        f"probe radius {plan.probe_radius_mm:g} mm",
        fontsize=9,
    )
    fig.suptitle("probe plan: points on the developed flanks (shaded: the flank on the worm; "
                 "blue band: the roller body) and on the worm", fontsize=10)  # fmt: skip
    return fig


def plot_deviation_maps(result: InspectionResult, design: Design):
    """Each measured flank's deviation map over ``(q, u)`` with its points coloured by their
    deviation on the same scale (outliers circled)."""
    sections = len(design.sections())
    reports = [f for f in result.flanks if f.map is not None]
    rows, cols = _grid(max(len(reports), 1))
    fig = new_figure(5.2 * cols, 3.6 * rows + 0.5)
    used = result.status == Status.OK
    dev_um = 1000 * result.deviation_mm
    # the scale spans the measured deviations (a worm 5 um thin all over would be one colour on
    # a scale centred on zero, its +-0.5 um pattern invisible)
    lo, hi = np.percentile(dev_um[used], [0.5, 99.5]) if used.any() else (-1.0, 1.0)
    if hi - lo < 1e-3:
        lo, hi = lo - 0.5, hi + 0.5
    levels = np.linspace(lo, hi, 21)
    image = None
    for k, rep in enumerate(reports):
        assert rep.map is not None
        ax = fig.add_subplot(rows, cols, k + 1)
        uu, qq = np.meshgrid(np.linspace(*rep.map.u_range, 40), np.linspace(*rep.map.q_range, 80))
        image = ax.contourf(
            np.degrees(qq), uu, 1000 * rep.map.value(uu, qq), levels=levels, cmap="viridis",
            extend="both",
        )  # fmt: skip
        mine = np.array([key == rep.key for key in result.key])
        ok, bad = mine & used, mine & (result.status == Status.OUTLIER)
        ax.scatter(np.degrees(result.q[ok]), result.u[ok], c=dev_um[ok], cmap="viridis",
                   vmin=lo, vmax=hi, s=14, edgecolors="w", linewidths=0.6)  # fmt: skip
        if bad.any():
            ax.scatter(np.degrees(result.q[bad]), result.u[bad], s=30, facecolors="none",
                       edgecolors="k", label="outlier")  # fmt: skip
            ax.legend(fontsize=7, loc="upper right")
        ax.set_title(
            f"{key_text(rep.key, sections)}: mean {rep.mean_um:+.2f} um, map p-p "
            f"{rep.map_peak_to_peak_um:.2f} um, residual rms {rep.map_rms_um:.2f} um",
            fontsize=8,
        )
        ax.set_xlabel("generating worm angle q (deg)", fontsize=8)
        ax.set_ylabel("u (mm)", fontsize=8)
        ax.tick_params(labelsize=7)
    if image is not None:
        fig.colorbar(image, ax=fig.axes, label="normal deviation (um, + = material added)")
    fig.suptitle(f"deviation maps (Legendre, total degree {result.degree}), {result.register.value}"
                 f" registration, noise {result.noise_um:.2f} um", fontsize=10)  # fmt: skip
    return fig


def plot_inspect(result: InspectionResult):
    """Predicted transmission error of each flank and backlash beside the worm as designed."""
    fig = new_figure(12, 4.4)
    ax_te, ax_bl = fig.subplots(1, 2)
    for name, res, colour in (("as designed", result.nominal, "0.5"), ("measured", result.predicted,
                                                                        "C3")):  # fmt: skip
        deg = np.degrees(res.phi1)
        for flank in ("A", "B"):
            ax_te.plot(deg, res.te_arcsec[flank], FLANK_STYLE[flank], color=colour, lw=1.2,
                       label=f"{name}, flank {flank}")  # fmt: skip
        ax_bl.plot(deg, res.backlash_arcsec, "-", color=colour, lw=1.4, label=name)
    ax_te.set(xlabel="worm angle (deg)", ylabel="transmission error (arcsec)",
              title="transmission error")  # fmt: skip
    ax_bl.axhline(0.0, color="k", lw=0.6)
    if result.max_backlash_arcsec is not None:
        ax_bl.axhline(result.max_backlash_arcsec, color="C1", ls=":", label="allowed play")
    p = result.predicted
    ax_bl.set(xlabel="worm angle (deg)", ylabel="backlash (arcsec; < 0: overlap)",
              title=f"backlash {p.backlash_min_arcsec:.2f} .. {p.backlash_max_arcsec:.2f} arcsec, "
              f"verdict: {result.verdict}")  # fmt: skip
    for ax in (ax_te, ax_bl):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    return fig
