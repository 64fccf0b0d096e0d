"""Scalar, range, seed-spread, trend and comparison scores in [0, 1] (docs/validation.md).

Non-finite inputs raise ``ValueError`` (the scorecard turns that into a scored 0, status
``invalid``), so NaN or Inf can never pass.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats


def _finite(value, name: str) -> float:
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} is not finite: {value!r}")
    return value


def _finite_array(values, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=float).ravel()
    if array.size == 0:
        raise ValueError(f"{name} is empty")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} contains NaN or Inf")
    return array


def decay(error_ratio: float, zero_at: float = 3.0) -> float:
    """Score of an error of ``error_ratio`` tolerances: 1 up to 1, linear to 0 at ``zero_at``
    (the common decay: ``(zero_at - e) / (zero_at - 1)`` in between)."""
    error_ratio = _finite(error_ratio, "error ratio")
    if zero_at <= 1.0:
        raise ValueError("zero_at must exceed 1")
    if error_ratio <= 1.0:
        return 1.0
    return float(max(0.0, (zero_at - error_ratio) / (zero_at - 1.0)))


def _interval_gap(a_lo: float, a_hi: float, b_lo: float, b_hi: float) -> float:
    """Distance between intervals [a_lo, a_hi] and [b_lo, b_hi] (0 when they overlap)."""
    return max(0.0, b_lo - a_hi, a_lo - b_hi)


def scalar_score(
    simulated: float, reference: float, tolerance: float, zero_at: float = 3.0
) -> float:
    """``decay(|simulated - reference| / tolerance)``; ``tolerance`` [unit of the values] is
    absolute, and zero means exact (1 if equal, else 0)."""
    simulated = _finite(simulated, "simulated value")
    reference = _finite(reference, "reference value")
    tolerance = _finite(tolerance, "tolerance")
    if tolerance < 0:
        raise ValueError("negative tolerance")
    if tolerance == 0.0:
        return 1.0 if simulated == reference else 0.0
    return decay(abs(simulated - reference) / tolerance, zero_at)


def seed_interval(values, central: float = 0.9) -> tuple[float, float]:
    """Central interval of a seed distribution: the (1-c)/2 and (1+c)/2 quantiles (linear)."""
    array = _finite_array(values, "seed values")
    if not 0.0 < central <= 1.0:
        raise ValueError("central must be in (0, 1]")
    lo, hi = np.quantile(array, [(1.0 - central) / 2.0, (1.0 + central) / 2.0])
    return float(lo), float(hi)


def seed_spread_score(
    values, reference: float, tolerance: float, zero_at: float = 3.0, central: float = 0.9
) -> float:
    """``decay(d / tolerance)`` of the distance ``d`` from the reference to the seeds'
    central interval (:func:`seed_interval`); one seed reduces this to :func:`scalar_score`."""
    reference = _finite(reference, "reference value")
    tolerance = _finite(tolerance, "tolerance")
    lo, hi = seed_interval(values, central)
    gap = _interval_gap(reference, reference, lo, hi)
    if tolerance == 0.0:
        return 1.0 if gap == 0.0 else 0.0
    return decay(gap / tolerance, zero_at)


def _scaled(value: float, log: bool) -> float:
    if not log:
        return value
    return math.log10(value) if value > 0 else -math.inf


def range_score(
    simulated: float | tuple[float, float],
    lo: float | None,
    hi: float | None,
    *,
    widen: float = 0.0,
    decay_width: float | None = None,
    log: bool = False,
) -> float:
    """``max(0, 1 - d / decay_width)`` of the distance ``d`` from a value (or a seed interval
    ``(lo, hi)``) to the range [lo, hi] (``None`` = open end) widened by ``widen``.
    ``decay_width`` defaults to half the range width; with ``log=True`` everything is in
    decades of log10."""
    if isinstance(simulated, tuple):
        s_lo, s_hi = (_finite(v, "simulated interval") for v in simulated)
    else:
        s_lo = s_hi = _finite(simulated, "simulated value")
    if log and (s_lo <= 0 or s_hi <= 0):
        raise ValueError("log range score needs positive simulated values")
    if lo is None and hi is None:
        raise ValueError("range open at both ends")
    r_lo = -math.inf if lo is None else _scaled(lo, log)
    r_hi = math.inf if hi is None else _scaled(hi, log)
    s_lo, s_hi = _scaled(s_lo, log), _scaled(s_hi, log)
    r_lo, r_hi = r_lo - widen, r_hi + widen
    width = r_hi - r_lo
    if decay_width is None:
        if not math.isfinite(width):
            raise ValueError("an open range needs an explicit decay_width")
        decay_width = 0.5 * width
    if decay_width <= 0:
        raise ValueError("decay_width must be positive")
    gap = _interval_gap(s_lo, s_hi, r_lo, r_hi)
    return float(max(0.0, 1.0 - gap / decay_width))


def range_set_score(
    values,
    lo: float | None,
    hi: float | None,
    *,
    widen: float = 0.0,
    decay_width: float | None = None,
    log: bool = False,
) -> float:
    """Mean :func:`range_score` of a set of values (e.g. every simulated dominant frequency)."""
    array = _finite_array(values, "simulated values")
    kwargs = {"widen": widen, "decay_width": decay_width, "log": log}
    return float(np.mean([range_score(float(v), lo, hi, **kwargs) for v in array]))


@dataclass(frozen=True)
class TrendStatistic:
    """A trend statistic, its p-value (reported, not scored) and the number of points."""

    statistic: str
    value: float
    p_value: float
    n: int


def trend_statistic(x, y, statistic: str = "spearman") -> TrendStatistic:
    """``spearman`` rho, ``pearson`` r or ``slope`` (least-squares slope over its standard
    error, a t statistic) of ``y`` against ``x``; at least 3 points, neither constant."""
    x = _finite_array(x, "trend x")
    y = _finite_array(y, "trend y")
    if x.size != y.size:
        raise ValueError(f"trend x and y differ in length: {x.size} vs {y.size}")
    if x.size < 3:
        raise ValueError("a trend needs at least 3 points")
    if np.ptp(x) == 0 or np.ptp(y) == 0:
        raise ValueError("a constant series has no trend")
    if statistic in ("spearman", "pearson"):
        result = (stats.spearmanr if statistic == "spearman" else stats.pearsonr)(x, y)
        value, p_value = float(result.statistic), float(result.pvalue)
    elif statistic == "slope":
        fit = stats.linregress(x, y)
        value = math.copysign(math.inf, fit.slope) if fit.stderr == 0 else fit.slope / fit.stderr
        value, p_value = float(value), float(fit.pvalue)
    else:
        raise ValueError(f"unknown trend statistic {statistic!r}")
    return TrendStatistic(statistic, value, p_value, int(x.size))


def trend_score(
    x, y, expected: str = "increasing", statistic: str = "spearman", full_strength: float = 0.5
) -> float:
    """``clip(sign * statistic / full_strength, 0, 1)`` of :func:`trend_statistic`, sign +1
    for ``expected="increasing"``, -1 for ``"decreasing"`` (for ``slope`` a t of 2 is a natural
    ``full_strength``)."""
    if expected not in ("increasing", "decreasing"):
        raise ValueError("expected must be 'increasing' or 'decreasing'")
    if full_strength <= 0:
        raise ValueError("full_strength must be positive")
    sign = 1.0 if expected == "increasing" else -1.0
    value = trend_statistic(x, y, statistic).value
    return float(min(1.0, max(0.0, sign * value / full_strength)))


def comparison_score(
    a: float,
    b: float,
    op: str = ">",
    margin: float = 0.1,
    scale: str = "relative",
    offset: float = 0.0,
) -> float:
    """``clip(0.5 + d / (2 margin), 0, 1)`` of the claim "A > B" (or "A < B") with ``d = a' -
    b'`` (``b' - a'``) of ``a' = a - offset``, ``b' = b - offset`` (``offset=1`` compares DIFs by
    their dynamic increments), divided by ``max(|a'|, |b'|)`` when ``scale="relative"``."""
    a = _finite(a, "comparison operand a") - offset
    b = _finite(b, "comparison operand b") - offset
    if op not in (">", "<"):
        raise ValueError("op must be '>' or '<'")
    if margin <= 0:
        raise ValueError("margin must be positive")
    difference = a - b if op == ">" else b - a
    if scale == "relative":
        denominator = max(abs(a), abs(b))
        difference = 0.0 if denominator == 0 else difference / denominator
    elif scale != "abs":
        raise ValueError("scale must be 'relative' or 'abs'")
    return float(min(1.0, max(0.0, 0.5 + difference / (2.0 * margin))))
