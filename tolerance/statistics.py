"""Statistics of a tolerance run: quantiles with their sampling error, yields, contributions.

* **Quantile and its sampling error.** The ``p`` quantile of ``N`` samples is interpolated
  between order statistics (``numpy.quantile``'s default). Its distribution-free interval takes
  the order statistics of ranks ``N p -+ z sqrt(N p (1 - p))``, the normal approximation of the
  binomial count of samples below the true quantile (Hahn & Meeker, *Statistical Intervals*,
  Wiley 1991, section 5.2; Conover, *Practical Nonparametric Statistics*, 3rd ed., Wiley 1999,
  section 3.2). With ``z = 1`` the interval holds the true quantile with about 68 % confidence
  and its half-width is the quoted sampling error; for a smooth distribution it shrinks as
  ``1 / sqrt(N)``.
* **Yield.** The fraction of samples meeting a target, with the Wilson score interval at 95 %
  (Wilson, *J. Am. Stat. Assoc.* 22 (1927) 209-212), which stays inside [0, 1] at a yield of
  100 %.
* **Contributions.** Which tolerance drives an output, by a variance decomposition of the
  least-squares linear fit of the output on the sampled numbers: the standardised regression
  coefficients ``SRC_i = b_i s_i / s_y`` (Saltelli et al., *Global Sensitivity Analysis: The
  Primer*, Wiley 2008, section 1.2.5), and each number's share ``SRC_i r_i`` of the explained
  variance (``r_i`` its correlation with the output: Pratt's measure, Pratt 1987, "Dividing the
  indivisible", *Proc. 2nd Int. Tampere Conf. in Statistics* 245-260; Thomas, Hughes & Zumbo,
  *Soc. Indic. Res.* 45 (1998) 253-275). The shares sum to the fit's ``R^2`` exactly (the
  normal equations give ``R^2 = sum SRC_i r_i``), and for independent inputs each is the
  input's first-order Sobol index of the linear part; a per-roller error's share is the sum over
  its rollers. ``R^2`` says how much of the output the linear view explains: near 1 for a
  nearly linear response, lower where the response bends (jam thresholds, a roller taking
  over the contact).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..geometry.arrays import FloatArray

WILSON_Z = 1.959963984540054
"""The normal quantile of a two-sided 95 % interval."""


@dataclass(frozen=True)
class Quantile:
    """The ``p`` quantile of a sample and its distribution-free interval.

    Attributes:
        p: The probability, 0..1.
        value: The quantile.
        low, high: The interval's ends (order statistics), about 68 % confidence; the
            sample's own end where the interval reaches beyond it.
        samples: How many samples it is of.
        resolved: The interval lies inside the sample (its ranks are 1..N): too few samples
            for a quantile this far out leave it open.
    """

    p: float
    value: float
    low: float
    high: float
    samples: int
    resolved: bool = True

    @property
    def sampling_error(self) -> float | None:
        """Half the interval's width: the quantile's sampling error (one standard error);
        ``None`` when the interval is open (:attr:`resolved`)."""
        return 0.5 * (self.high - self.low) if self.resolved else None


def quantile(values: FloatArray, p: float, z: float = 1.0) -> Quantile:
    """The ``p`` quantile of ``values`` with its interval (module docstring).

    Raises:
        ValueError: No values, or ``p`` outside [0, 1].
    """
    x = np.sort(np.asarray(values, float))
    n = len(x)
    if n == 0 or not 0.0 <= p <= 1.0:
        raise ValueError(f"quantile of {n} values at p = {p}")
    half = z * math.sqrt(n * p * (1 - p))
    lo_rank, hi_rank = math.floor(n * p - half), math.ceil(n * p + half) - 1
    resolved = 0 <= lo_rank and hi_rank <= n - 1
    lo = min(max(lo_rank, 0), n - 1)
    hi = min(max(hi_rank, 0), n - 1)
    return Quantile(p, float(np.quantile(x, p)), float(x[lo]), float(x[hi]), n, resolved)


@dataclass(frozen=True)
class Yield:
    """The fraction of samples meeting a target, with its Wilson 95 % interval.

    Attributes:
        fraction: Passing samples over all, 0..1.
        low, high: The interval.
        samples: How many samples.
    """

    fraction: float
    low: float
    high: float
    samples: int


def yield_of(passed: Sequence[bool] | np.ndarray) -> Yield:
    """The :class:`Yield` of a pass/fail array (module docstring).

    Raises:
        ValueError: No samples.
    """
    ok = np.asarray(passed, bool)
    n = len(ok)
    if n == 0:
        raise ValueError("yield of no samples")
    f = float(ok.mean())
    z2 = WILSON_Z**2
    centre = (f + z2 / (2 * n)) / (1 + z2 / n)
    half = WILSON_Z * math.sqrt(f * (1 - f) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return Yield(f, max(0.0, centre - half), min(1.0, centre + half), n)


@dataclass(frozen=True)
class Contributions:
    """Variance shares of an output by the least-squares linear fit (module docstring).

    Attributes:
        r2: The fit's coefficient of determination; ``nan`` when the output does not vary.
        src: Per input column its standardised regression coefficient (0 for a constant one).
        share: Per input column its share ``SRC r`` of the output's variance.
        groups: Group name -> the sum of its columns' shares, in first-seen order.
    """

    r2: float
    src: FloatArray
    share: FloatArray
    groups: dict[str, float]


def contributions(x: FloatArray, y: FloatArray, groups: Sequence[str]) -> Contributions:
    """The contributions of the input columns ``x`` (n, k) to the output ``y`` (n,).

    Args:
        x: Sampled inputs, one column each.
        y: The output of each sample.
        groups: Per column the group it belongs to (a per-roller error's columns share one).

    Raises:
        ValueError: Shapes that do not match, or no more samples than varying columns + 1.
    """
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if x.ndim != 2 or x.shape[0] != len(y) or x.shape[1] != len(groups):
        raise ValueError(f"inputs {x.shape}, output {y.shape} and {len(groups)} groups")
    n, k = x.shape
    s_x = x.std(axis=0)
    s_y = float(y.std())
    varying = s_x > 0
    src = np.zeros(k)
    share = np.zeros(k)
    names = list(dict.fromkeys(groups))
    if s_y == 0 or not varying.any():
        return Contributions(math.nan, src, share, {g: 0.0 for g in names})
    if n <= int(varying.sum()) + 1:
        raise ValueError(f"{n} samples cannot fit {int(varying.sum())} varying inputs")
    zx = (x[:, varying] - x[:, varying].mean(axis=0)) / s_x[varying]
    zy = (y - y.mean()) / s_y
    beta, *_ = np.linalg.lstsq(zx, zy, rcond=None)
    r = zx.T @ zy / n
    src[varying] = beta
    share[varying] = beta * r
    r2 = float(share.sum())
    by_group = {g: 0.0 for g in names}
    for g, s in zip(groups, share, strict=True):
        by_group[g] += float(s)
    return Contributions(r2, src, share, by_group)
