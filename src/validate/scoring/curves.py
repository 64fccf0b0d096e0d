"""Curve comparisons: ISO/TS 18571 rating, Sprague-Geers errors, log-spectral and pointwise
(formulas and cross-checks in docs/validation.md).

:func:`iso18571` follows the reference implementation of TU Graz (PyPI
objective-rating-metrics 1.3) step for step, so that both give the same numbers on the same
samples (tests/validate/test_scoring_iso18571.py): R = 0.4 Z + 0.2 E_P + 0.2 E_M + 0.2 E_S
(corridor, phase, magnitude, slope). It deviates from the standard in the
sampling only: the standard asks for both signals at 10 kHz, but our records are seconds long
(10 kHz would make the DTW band hundreds of MB) and many x axes are not time, so
:func:`common_grid` resamples both curves linearly onto ``n_samples`` uniform points (default
2000) over their overlap; at that n the overall rating is within about 0.01 of its
fine-sampling value. Curves already on one common uniform grid are used as they are (how the
10 kHz cross-check runs).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vbisim.signals import pearson

DEFAULT_N_SAMPLES = 2000


# ----------------------------------------------------------------------------- grids


def _as_curve(x, y, name: str) -> tuple[np.ndarray, np.ndarray]:
    x = np.asarray(x, dtype=float).ravel()
    y = np.asarray(y, dtype=float).ravel()
    if x.size != y.size:
        raise ValueError(f"{name}: x and y differ in length ({x.size} vs {y.size})")
    if x.size < 2:
        raise ValueError(f"{name}: a curve needs at least 2 points")
    if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
        raise ValueError(f"{name} contains NaN or Inf")
    order = np.argsort(x, kind="stable")
    return x[order], y[order]


def _same_uniform_grid(x1: np.ndarray, x2: np.ndarray) -> bool:
    if x1.size != x2.size or x1.size < 3:
        return False
    step = np.diff(x1)
    scale = max(abs(x1[-1] - x1[0]), 1e-300)
    uniform = np.allclose(step, step[0], rtol=1e-6, atol=1e-9 * scale)
    return uniform and np.allclose(x1, x2, rtol=0.0, atol=1e-6 * abs(step[0]))


def common_grid(ref_x, ref_y, cmp_x, cmp_y, n_samples: int | None = None):
    """Both curves on one uniform grid over the overlap of their x ranges.

    Returns ``(x, ref, cmp)``. With ``n_samples=None`` curves already on one common uniform
    grid are returned unchanged, others resampled linearly to ``DEFAULT_N_SAMPLES`` points.
    """
    rx, ry = _as_curve(ref_x, ref_y, "reference curve")
    cx, cy = _as_curve(cmp_x, cmp_y, "comparison curve")
    if n_samples is None and _same_uniform_grid(rx, cx):
        return rx, ry, cy
    n = DEFAULT_N_SAMPLES if n_samples is None else int(n_samples)
    if n < 10:
        raise ValueError("n_samples must be at least 10")
    lo, hi = max(rx[0], cx[0]), min(rx[-1], cx[-1])
    if not hi > lo:
        raise ValueError(
            f"the curves do not overlap in x ([{rx[0]}, {rx[-1]}] vs [{cx[0]}, {cx[-1]}])"
        )
    x = np.linspace(lo, hi, n)
    return x, np.interp(x, rx, ry), np.interp(x, cx, cy)


def _on_common_grid(ref_x, ref_y, cmp_x, cmp_y, n_samples, normalise):
    """:func:`common_grid`; ``normalise="peak"`` divides each curve by its own peak |y| (a shape
    comparison when the two curves' quantities or units differ)."""
    x, ref, cmp = common_grid(ref_x, ref_y, cmp_x, cmp_y, n_samples)
    if normalise is None:
        return x, ref, cmp
    if normalise != "peak":
        raise ValueError(f"unknown normalise {normalise!r}")
    peaks = [float(np.max(np.abs(y))) for y in (ref, cmp)]
    if 0.0 in peaks:
        raise ValueError("cannot normalise an all-zero curve")
    return x, ref / peaks[0], cmp / peaks[1]


# ----------------------------------------------------------------------------- ISO/TS 18571


@dataclass(frozen=True)
class Iso18571Parameters:
    """Parameters of ISO/TS 18571 (defaults = the standard's values)."""

    k_z: float = 2.0
    k_p: float = 1.0
    k_m: float = 1.0
    eps_m: float = 0.5
    eps_s: float = 2.0
    eps_p: float = 0.2
    a_0: float = 0.05
    b_0: float = 0.5
    w_z: float = 0.4
    w_p: float = 0.2
    w_m: float = 0.2
    w_s: float = 0.2
    dtw_band: float = 0.1


@dataclass(frozen=True)
class Iso18571Rating:
    """Sub-ratings and overall rating [0..1]; ``shift`` [samples, + = comparison shifted left],
    ``rho`` the correlation at that shift, ``n`` the number of samples rated."""

    corridor: float
    phase: float
    magnitude: float
    slope: float
    overall: float
    shift: int
    rho: float
    n: int

    def as_dict(self) -> dict[str, float]:
        ratings = ("corridor", "phase", "magnitude", "slope", "overall")
        return {f"iso_{k}": getattr(self, k) for k in ratings} | {
            "iso_shift_samples": float(self.shift)
        }


def _corridor_rating(ref: np.ndarray, cmp: np.ndarray, p: Iso18571Parameters) -> float:
    t_norm = float(np.max(np.abs(ref)))
    inner, outer = p.a_0 * t_norm, p.b_0 * t_norm
    diff = np.abs(ref - cmp)
    if outer == inner:  # all-zero reference: only an exact match scores
        return float(np.mean(diff == 0.0))
    with np.errstate(invalid="ignore"):
        rating = ((outer - diff) / (outer - inner)) ** p.k_z
    rating[diff < inner] = 1.0
    rating[diff > outer] = 0.0
    return float(np.mean(rating))


def _best_shift(ref: np.ndarray, cmp: np.ndarray, p: Iso18571Parameters):
    """(shift, rho, truncated ref, truncated cmp) of the largest correlation; shift > 0: the
    comparison moved left. ``max`` keeps the first maximum: on ties the smaller shift, left
    before right."""
    shifts = [(0, ref, cmp)]
    for k in range(1, int(np.floor(ref.size * round(p.eps_p, 2))) + 1):
        shifts += [(k, ref[:-k], cmp[k:]), (-k, ref[k:], cmp[:-k])]
    rhos = [pearson(r, c) for _, r, c in shifts]
    best = max(range(len(shifts)), key=rhos.__getitem__)
    return shifts[best][0], rhos[best], shifts[best][1], shifts[best][2]


#: The DTW steps back, in the order the backtrack prefers on ties: (i-1, j), (i, j-1), diagonal.
_DTW_STEPS = ((1, 0), (0, 1), (1, 1))


def dtw_align(x: np.ndarray, y: np.ndarray, band: int) -> tuple[np.ndarray, np.ndarray]:
    """Indices ``(ix, iy)`` of the DTW path aligning ``x`` with ``y`` (equal lengths).

    Squared-difference cost, steps (-1, 0), (0, -1), (-1, -1) of weight 1, cells with
    ``|i - j| <= band``. The cumulative cost is filled one anti-diagonal at a time in a band
    array (memory n x (2 band + 3)); the backtrack takes the first minimum in the order
    (i-1, j), (i, j-1), (i-1, j-1), as dtwalign does.
    """
    n = x.size
    if y.size != n:
        raise ValueError("dtw_align needs equal-length sequences")
    band = max(int(band), 0)
    # cumulative[i + 1, k + 1] holds D(i, j) with k = j - i + band; the rest stays inf.
    cumulative = np.full((n + 1, 2 * band + 3), np.inf)
    cumulative[1, band + 1] = (x[0] - y[0]) ** 2
    for s in range(1, 2 * n - 1):
        i_lo = max(0, s - (n - 1), (s - band + 1) // 2)
        i_hi = min(n - 1, s, (s + band) // 2)
        if i_lo > i_hi:
            continue
        i = np.arange(i_lo, i_hi + 1)
        j = s - i
        k = j - i + band
        cost = (x[i] - y[j]) ** 2
        from_up = cumulative[i, k + 2]  # D(i-1, j)
        from_left = cumulative[i + 1, k]  # D(i, j-1)
        from_diag = cumulative[i, k + 1]  # D(i-1, j-1)
        cumulative[i + 1, k + 1] = cost + np.minimum(np.minimum(from_up, from_left), from_diag)

    def value(i: int, j: int) -> float:
        if i < 0 or j < 0 or abs(i - j) > band:
            return math.inf
        return cumulative[i + 1, j - i + band + 1]

    i = j = n - 1
    path_i, path_j = [i], [j]
    while i > 0 or j > 0:
        candidates = (value(i - 1, j), value(i, j - 1), value(i - 1, j - 1))
        if all(math.isinf(c) for c in candidates):
            break
        di, dj = _DTW_STEPS[int(np.argmin(candidates))]
        i, j = i - di, j - dj
        path_i.append(i)
        path_j.append(j)
    return np.array(path_i[::-1]), np.array(path_j[::-1])


def _l1_rating(cmp: np.ndarray, ref: np.ndarray, eps: float, k: float = 1.0) -> float:
    """((eps - e) / eps)^k of the relative L1 error e = ||cmp - ref||_1 / ||ref||_1 (0 from
    e = eps on; an all-zero reference: 1 only for an all-zero comparison)."""
    denominator = np.sum(np.abs(ref))
    if denominator == 0.0:
        return 1.0 if np.all(cmp == 0.0) else 0.0
    error = np.sum(np.abs(cmp - ref)) / denominator
    return 0.0 if error >= eps else float(((eps - error) / eps) ** k)


def _smoothed_derivative(y: np.ndarray, dx: float) -> np.ndarray:
    derivative = np.gradient(y, dx)
    smoothed = np.zeros_like(derivative)
    for index, width in enumerate((1, 3, 5, 7)):
        smoothed[index] = np.mean(derivative[:width])
        smoothed[-index - 1] = np.mean(derivative[-width:])
    smoothed[4:-4] = np.convolve(derivative, np.ones(9) / 9.0, mode="valid")
    return smoothed


def iso18571_uniform(
    reference, comparison, dx: float = 1e-4, params: Iso18571Parameters | None = None
) -> Iso18571Rating:
    """ISO/TS 18571 rating of two equal-length curves sampled on one uniform grid.

    ``reference``/``comparison``: sample values [any unit, the same for both]; ``dx``: the
    sample spacing [x unit] (it cancels out of every rating; kept for the derivatives).
    At least 20 samples (the slope filter is 9 wide and the phase search 20 % of the record).
    """
    p = params or Iso18571Parameters()
    ref = np.asarray(reference, dtype=float).ravel()
    cmp = np.asarray(comparison, dtype=float).ravel()
    if ref.shape != cmp.shape:
        raise ValueError(f"curves differ in length: {ref.size} vs {cmp.size}")
    if ref.size < 20:
        raise ValueError("ISO/TS 18571 needs at least 20 samples")
    if not (np.all(np.isfinite(ref)) and np.all(np.isfinite(cmp))):
        raise ValueError("curve contains NaN or Inf")
    corridor = _corridor_rating(ref, cmp, p)
    shift, rho, ref_s, cmp_s = _best_shift(ref, cmp, p)
    threshold = ref.size * round(p.eps_p, 2)
    phase = float(max(0.0, (threshold - abs(shift)) / threshold) ** p.k_p)
    ic, ir = dtw_align(cmp_s, ref_s, int(np.ceil(p.dtw_band * cmp_s.size)) - 1)
    magnitude = _l1_rating(cmp_s[ic], ref_s[ir], p.eps_m, p.k_m)
    slope = _l1_rating(_smoothed_derivative(cmp_s, dx), _smoothed_derivative(ref_s, dx), p.eps_s)
    overall = p.w_z * corridor + p.w_p * phase + p.w_m * magnitude + p.w_s * slope
    return Iso18571Rating(corridor, phase, magnitude, slope, overall, shift, rho, ref.size)


def iso18571(
    ref_x,
    ref_y,
    cmp_x,
    cmp_y,
    *,
    n_samples: int | None = None,
    normalise: str | None = None,
    params: Iso18571Parameters | None = None,
) -> Iso18571Rating:
    """ISO/TS 18571 rating of a comparison (simulated) curve against a reference curve, on
    one uniform grid (:func:`_on_common_grid`; the module docstring says why not 10 kHz)."""
    x, ref, cmp = _on_common_grid(ref_x, ref_y, cmp_x, cmp_y, n_samples, normalise)
    return iso18571_uniform(ref, cmp, dx=float(x[1] - x[0]), params=params)


# ----------------------------------------------------------------------------- Sprague-Geers


@dataclass(frozen=True)
class SpragueGeers:
    """Sprague-Geers magnitude, phase and comprehensive errors [1] (0 = identical)."""

    magnitude: float
    phase: float
    comprehensive: float

    def as_dict(self) -> dict[str, float]:
        return {f"sg_{k}": getattr(self, k) for k in ("magnitude", "phase", "comprehensive")}


def sprague_geers(
    ref_x, ref_y, cmp_x, cmp_y, *, n_samples: int | None = None, normalise: str | None = None
) -> SpragueGeers:
    """Sprague-Geers errors of the comparison curve c against the reference m on one grid:
    M = sqrt(I_cc / I_mm) - 1, P = arccos(I_mc / sqrt(I_mm I_cc)) / pi, C = sqrt(M^2 + P^2),
    I_ab the trapezoidal integral of a b."""
    x, m, c = _on_common_grid(ref_x, ref_y, cmp_x, cmp_y, n_samples, normalise)
    i_mm = np.trapezoid(m * m, x)
    i_cc = np.trapezoid(c * c, x)
    i_mc = np.trapezoid(m * c, x)
    if i_mm <= 0.0 or i_cc <= 0.0:
        raise ValueError("Sprague-Geers needs curves that are not identically zero")
    magnitude = math.sqrt(i_cc / i_mm) - 1.0
    cosine = min(1.0, max(-1.0, i_mc / math.sqrt(i_mm * i_cc)))
    phase = math.acos(cosine) / math.pi
    return SpragueGeers(magnitude, phase, math.hypot(magnitude, phase))


# ----------------------------------------------------------------------------- spectra, points


def log_spectral_error(
    ref_x, ref_y, cmp_x, cmp_y, *, n_samples: int = 200, normalise: str | None = None
) -> float:
    """RMS of log10(cmp / ref) [decades] over the common positive x band, on a log grid.

    For spectra (PSDs): both curves are interpolated linearly in log10-log10 coordinates onto
    ``n_samples`` log-spaced points of the overlap of their x ranges (points with x <= 0 or
    y <= 0 are dropped first). 0.3 decade is a factor 2.
    """
    curves = []
    for name, x, y in (("reference", ref_x, ref_y), ("comparison", cmp_x, cmp_y)):
        x, y = _as_curve(x, y, f"{name} spectrum")
        keep = (x > 0) & (y > 0)
        if keep.sum() < 2:
            raise ValueError(f"{name} spectrum has fewer than 2 positive points")
        x, y = x[keep], y[keep]
        if normalise == "peak":
            y = y / y.max()
        curves.append((np.log10(x), np.log10(y)))
    (rlx, rly), (clx, cly) = curves
    lo, hi = max(rlx[0], clx[0]), min(rlx[-1], clx[-1])
    if not hi > lo:
        raise ValueError("the spectra do not overlap in x")
    grid = np.linspace(lo, hi, n_samples)
    difference = np.interp(grid, clx, cly) - np.interp(grid, rlx, rly)
    return float(np.sqrt(np.mean(difference**2)))


@dataclass(frozen=True)
class PointwiseComparison:
    """Reference points inside the simulated x range, with the simulated values there."""

    x: np.ndarray
    reference: np.ndarray
    simulated: np.ndarray
    n_outside: int


def pointwise(ref_x, ref_y, sim_x, sim_y) -> PointwiseComparison:
    """The simulated curve interpolated (linearly) at each reference point within its x range."""
    rx, ry = _as_curve(ref_x, ref_y, "reference points")
    sx, sy = _as_curve(sim_x, sim_y, "simulated curve")
    inside = (rx >= sx[0]) & (rx <= sx[-1])
    return PointwiseComparison(
        rx[inside], ry[inside], np.interp(rx[inside], sx, sy), int((~inside).sum())
    )
