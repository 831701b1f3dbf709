"""Figure of ``rollerworm tolerance``: the sampled backlash and transmission error with the
targets and quantiles, and each tolerance's contribution."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..tolerance.run import Output, SampleResult, Target

_PANELS = (
    (Output.BACKLASH_MAX, "largest backlash (arcsec)", Target.BACKLASH_MAX),
    (Output.BACKLASH_MIN, "smallest backlash (arcsec; < 0: jams)", None),
    (Output.TE_PP_A, "TE peak-to-peak, flank A (arcsec)", Target.TE_PEAK_TO_PEAK),
)


def plot_tolerance(results: Sequence[SampleResult], document: dict[str, Any]) -> Figure:
    """Histograms of the sampled outputs (quantiles dashed, targets red) and the contribution
    bars of each output, by toleranced error.

    Args:
        results: The samples.
        document: ``tolerance.json``'s content (quantiles, yields, contributions).
    """
    fig = Figure(figsize=(13, 7.5), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 2)
    n = len(results)
    for ax, (output, label, target) in zip(axes.flat[:3], _PANELS):
        y = np.array([r.outputs[output.value] for r in results])
        y = y[np.isfinite(y)]
        ax.hist(y, bins=max(10, min(60, n // 20)), color="tab:blue", alpha=0.75)
        for key, q in document["quantiles_arcsec"][output.value].items():
            ax.axvline(q["value"], color="k", ls="--", lw=0.8)
            ax.annotate(key, (q["value"], 0.98), xycoords=("data", "axes fraction"), fontsize=7,
                        ha="right", va="top", rotation=90)  # fmt: skip
        if target is not None and target.value in document["yield"]:
            got = document["yield"][target.value]
            ax.axvline(got["limit_arcsec"], color="tab:red", lw=1.5)
            ax.set_title(
                f"target {got['limit_arcsec']:g} arcsec: yield {100 * got['value']:.1f} % "
                f"(95 %: {100 * got['interval_95'][0]:.1f}-{100 * got['interval_95'][1]:.1f})",
                fontsize=9,
            )
        if output is Output.BACKLASH_MIN:
            ax.axvline(0.0, color="tab:red", lw=1.0)
            jam = document["jam_fraction"]["value"]
            ax.set_title(f"jammed: {100 * jam:.2f} % of {n} samples", fontsize=9)
        ax.set_xlabel(label)
        ax.set_ylabel("samples")
        ax.grid(alpha=0.3)
    ax = axes.flat[3]
    shares = document["contributions"]
    outputs = [o for o in (Output.BACKLASH_MAX, Output.BACKLASH_MIN, Output.TE_PP_A) if o in shares]
    errors = sorted({e for o in outputs for e in shares[o]["by_error"]})
    width = 0.8 / max(1, len(outputs))
    for k, o in enumerate(outputs):
        values = [shares[o]["by_error"].get(e, 0.0) for e in errors]
        r2 = shares[o]["r2"]
        ax.barh(np.arange(len(errors)) + k * width, values, height=width,
                label=f"{o.value} (R^2 {r2:.2f})" if r2 is not None else o.value)  # fmt: skip
    ax.set_yticks(np.arange(len(errors)) + 0.4 - width / 2, errors)
    ax.set_xlabel("share of the output's variance (standardised regression, SRC r)")
    if outputs:
        ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3, axis="x")
    ax.set_title(
        "what drives each output" if outputs else document.get("contributions_note", ""),
        fontsize=9,
    )
    return fig
