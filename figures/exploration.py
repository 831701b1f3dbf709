"""Figure of ``rollerworm explore``: the objectives of every trial and the Pareto front."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from ..exploration.objectives import Goal
from ..exploration.trial import COMPLETE, FAILED, INFEASIBLE, TrialResult
from .canvas import new_figure


def plot_pareto(
    results: Sequence[TrialResult],
    goals: Sequence[Goal],
    front: Sequence[TrialResult],
    best: Sequence[TrialResult] = (),
) -> Figure:
    """The front: a scatter for two objectives, a matrix of scatters for more, the values
    against the trial number for one.

    Args:
        results: Every trial (only complete ones are drawn).
        goals: The objectives.
        front: The Pareto front's trials.
        best: The verified (or first) designs of the ranked front, labelled by rank.

    Returns:
        A matplotlib figure.
    """
    complete = [r for r in results if r.state == COMPLETE]
    counts = {s: sum(r.state == s for r in results) for s in (COMPLETE, INFEASIBLE, FAILED)}
    title = (
        f"{len(results)} trials: {counts[COMPLETE]} complete, {counts[INFEASIBLE]} "
        f"infeasible, {counts[FAILED]} failed; {len(front)} on the Pareto front"
    )
    n = len(goals)
    # (trials, goals) even with no trial complete: an empty plot, not a reshape error
    values = np.array([r.values for r in complete], dtype=float).reshape(len(complete), n)
    front_v = np.array([r.values for r in front], dtype=float).reshape(len(front), n)
    best_v = np.array([r.values for r in best], dtype=float).reshape(len(best), n)
    integral = [
        bool(len(values)) and bool(np.all(values[:, k] == np.round(values[:, k]))) for k in range(n)
    ]

    def panel(ax, i, j):
        ax.scatter(values[:, j], values[:, i], s=12, c="0.7", label="complete trials")
        # two objectives: the front is a curve; in a projection of more it is not
        order = np.argsort(front_v[:, j], kind="stable")
        ax.plot(
            front_v[order, j],
            front_v[order, i],
            "o--" if n == 2 else "o",
            c="tab:blue",
            ms=5,
            lw=0.8,
            label="Pareto front",
        )
        for rank, (x, y) in enumerate(best_v[:, [j, i]], start=1):
            ax.plot(x, y, "*", c="tab:red", ms=13, label="best (rank)" if rank == 1 else None)
            ax.annotate(
                str(rank),
                (x, y),
                xytext=(4, 4 + 8 * (rank - 1)),
                textcoords="offset points",
                color="tab:red",
                fontsize=9,
            )
        for axis, k in ((ax.xaxis, j), (ax.yaxis, i)):
            if integral[k]:  # a count: integer ticks
                axis.set_major_locator(MaxNLocator(integer=True))
        ax.grid(alpha=0.3)

    if n == 1:
        fig = new_figure(7, 4.5)
        ax = fig.subplots()
        ax.scatter(
            [r.number for r in complete], values[:, 0], s=12, c="0.6", label="complete trials"
        )
        ax.plot([r.number for r in best], best_v[:, 0], "*", c="tab:red", ms=13, label="best")
        ax.set(xlabel="trial", ylabel=goals[0].label)
        ax.legend(fontsize=8)
    elif n == 2:
        fig = new_figure(7.5, 6)
        ax = fig.subplots()
        panel(ax, 1, 0)
        ax.set(xlabel=goals[0].label, ylabel=goals[1].label)
        ax.legend(fontsize=8)
    else:
        fig = new_figure(3.2 * n, 3.0 * n)
        axes = fig.subplots(n, n, squeeze=False)
        for i in range(n):
            for j in range(n):
                ax = axes[i, j]
                if i == j:
                    edges = np.histogram_bin_edges(values[:, i], bins=15)
                    ax.hist(values[:, i], bins=edges, color="0.75")
                    ax.hist(front_v[:, i], bins=edges, color="tab:blue", alpha=0.7)
                    ax.set_title(goals[i].label, fontsize=9)
                    if integral[i]:
                        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
                else:
                    panel(ax, i, j)
                if i == n - 1:
                    ax.set_xlabel(goals[j].label, fontsize=8)
                if j == 0 and i != j:
                    ax.set_ylabel(goals[i].label, fontsize=8)
                ax.tick_params(labelsize=7)
        axes[0, 1].legend(fontsize=7, framealpha=0.6)
    fig.suptitle(title, fontsize=10)
    if not complete:
        fig.text(
            0.5,
            0.5,
            "no trial is complete: nothing to plot (trials.csv gives the reasons)",
            ha="center",
            va="center",
            fontsize=12,
            color="tab:red",
            bbox=dict(facecolor="white", edgecolor="tab:red"),
        )
    return fig
